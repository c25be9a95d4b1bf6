"""End-to-end tests: a real Home Assistant server and a real browser."""
