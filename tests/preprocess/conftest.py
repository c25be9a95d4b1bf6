"""Shared fixtures: the example plan and its bundle, built once per test run."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import pytest

from roomcanvas_preprocess.bundle import BuildResult, build, write_bundle

from .gltf_read import Document, read_gltf

REPO = Path(__file__).resolve().parents[2]
COMMITTED_EXAMPLE = REPO / "custom_components" / "roomcanvas" / "example"


def example_plan_path() -> Path:
    """The built-in example plan shipped with the preprocessor."""
    path = resources.files("roomcanvas_preprocess").joinpath("examples/potsdam-apartment.yaml")
    return Path(str(path))


@pytest.fixture(scope="session")
def example_plan() -> Path:
    """Path of the example plan."""
    return example_plan_path()


@pytest.fixture(scope="session")
def example_build(example_plan: Path) -> BuildResult:
    """The example home built in memory."""
    return build(example_plan)


@pytest.fixture(scope="session")
def example_dir(example_build: BuildResult, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The example bundle written to a temporary directory."""
    out = tmp_path_factory.mktemp("example") / "bundle"
    write_bundle(example_build.files, out)
    return out


@pytest.fixture(scope="session")
def model(example_dir: Path) -> Document:
    """The example's model.glb, parsed."""
    return read_gltf(example_dir / "model.glb")


@pytest.fixture(scope="session")
def structure(example_dir: Path) -> Document:
    """The example's structure.gltf, parsed."""
    return read_gltf(example_dir / "structure.gltf")
