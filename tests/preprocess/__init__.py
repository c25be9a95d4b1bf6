"""Tests of the preprocessor."""
