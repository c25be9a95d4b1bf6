"""model.glb and structure.gltf pass the Khronos glTF validator with no errors or warnings."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path
from typing import Any

import pytest

from .conftest import REPO

VALIDATOR = REPO / "frontend" / "node_modules" / "gltf-validator" / "module.mjs"
SCRIPT = Path(__file__).with_name("gltf_validate.mjs")


def validate(*files: Path) -> list[dict[str, Any]]:
    node = shutil.which("node")
    assert node is not None, "node is needed to run the glTF validator"
    assert VALIDATOR.is_file(), "run scripts/setup: frontend/node_modules has no gltf-validator"
    result = subprocess.run(
        [node, str(SCRIPT), str(VALIDATOR), *map(str, files)],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    reports: list[dict[str, Any]] = json.loads(result.stdout)
    return reports


@pytest.fixture(scope="module")
def reports(example_dir: Path) -> dict[str, dict[str, Any]]:
    found = validate(example_dir / "model.glb", example_dir / "structure.gltf")
    return {Path(r["file"]).name: r for r in found}


@pytest.mark.parametrize("name", ["model.glb", "structure.gltf"])
def test_validator_finds_no_errors_or_warnings(
    reports: dict[str, dict[str, Any]], name: str
) -> None:
    report = reports[name]
    assert report["errors"] == 0, report["messages"]
    assert report["warnings"] == 0, report["messages"]


def test_validator_sees_the_content(reports: dict[str, dict[str, Any]]) -> None:
    model = reports["model.glb"]["info"]
    assert model["version"] == "2.0"
    assert model["totalTriangleCount"] > 1000
    assert model["materialCount"] >= 5
    assert model["hasDefaultScene"]
    structure = reports["structure.gltf"]["info"]
    assert structure["totalTriangleCount"] > 0


def test_validator_catches_a_broken_file(tmp_path: Path, example_dir: Path) -> None:
    broken = tmp_path / "broken.glb"
    data = bytearray((example_dir / "model.glb").read_bytes())
    data[12:16] = (len(data)).to_bytes(4, "little")  # a JSON chunk longer than the file
    broken.write_bytes(bytes(data))
    (report,) = validate(broken)
    assert report["errors"] > 0
