"""Builds the preprocessor's compiled kernel; all other metadata lives in pyproject.toml."""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "roomcanvas_preprocess._kernels._geodesic",
            sources=["src/roomcanvas_preprocess/_kernels/_geodesic.c"],
        )
    ]
)
