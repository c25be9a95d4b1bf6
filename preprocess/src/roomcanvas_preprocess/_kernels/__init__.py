"""Compiled kernels of the preprocessor (built by setuptools from the C sources here)."""
