"""The command line: validate, build and info; exit codes, JSON output, progress on a terminal."""

from __future__ import annotations

import json
import os
import pty
import subprocess
import sys
from pathlib import Path

import pytest

from roomcanvas_preprocess.cli import main

from .plans import two_rooms, write_plan


def run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    code = main(argv)
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_validate_good_plan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_plan(tmp_path, two_rooms())
    code, out, err = run(["validate", str(path)], capsys)
    assert code == 0
    assert out.startswith(f"{path}: ok: 2 rooms")
    assert err == ""


def test_validate_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["validate", str(write_plan(tmp_path, two_rooms())), "--json"], capsys)
    assert code == 0
    summary = json.loads(out)
    assert summary["ok"] is True
    assert summary["rooms"] == 2
    assert summary["openings"] == 2


def test_bad_plan_exits_2_with_located_messages(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    plan = two_rooms()
    plan["rooms"][1]["colour"] = "blue"
    path = write_plan(tmp_path, plan)
    code, out, err = run(["validate", str(path)], capsys)
    assert code == 2
    assert out == ""
    first = err.splitlines()[0]
    assert first.startswith(f"{path}:")
    assert "room 'b': unknown key 'colour'" in first
    assert err.splitlines()[-1] == "1 problem found"


def test_bad_plan_json_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plan = two_rooms()
    plan["sensors"][0]["position"] = [2, -3, 1]
    code, out, _ = run(["build", str(write_plan(tmp_path, plan)), "-o", "x", "--json"], capsys)
    assert code == 2
    report = json.loads(out)
    assert report["ok"] is False
    (error,) = report["errors"]
    assert set(error) == {"file", "line", "column", "message"}
    assert "outside every room" in error["message"]
    assert not (tmp_path / "x").exists()


def test_build_and_info(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_dir = tmp_path / "bundle"
    code, out, _ = run(
        ["build", str(write_plan(tmp_path, two_rooms())), "-o", str(out_dir), "--json"], capsys
    )
    assert code == 0
    summary = json.loads(out)
    assert summary["statistics"]["model_triangles"] > 100
    assert set(summary["timings"]) >= {"check", "extrude", "ambient_occlusion", "gltf"}
    images = {f"distances-{field}.png" for field in ("s-a", "s-b", "outside")} | {
        "distance-mask.png"
    }
    assert sorted(p.name for p in out_dir.iterdir()) == sorted(
        {"bundle.json", "model.glb", "structure.gltf"} | images
    )
    code, out, _ = run(["info", str(out_dir)], capsys)
    assert code == 0
    assert "Room A" in out
    assert "12.00 m²" in out
    grid = summary["statistics"]
    document = json.loads((out_dir / "bundle.json").read_text())
    nx, ny, nz = document["distance_volumes"]["grid"]["dims"]
    assert f"distance grid: {nx} x {ny} x {nz} voxels (X, Y, Z) of 0.1 m" in out
    payload = sum(len((out_dir / name).read_bytes()) for name in images)
    per_field = payload / (nx * ny * nz * 3)
    assert grid["distance_payload_bytes"] == payload
    assert f"{payload} bytes: {per_field:.3f} bytes per voxel per field" in out
    code, out, _ = run(["info", str(out_dir), "--json"], capsys)
    assert json.loads(out)["bundle"]["rooms"][1]["id"] == "b"


def test_build_options_for_distances(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plan = str(write_plan(tmp_path, two_rooms()))
    quick = tmp_path / "quick"
    assert run(["build", plan, "-o", str(quick), "--no-distances"], capsys)[0] == 0
    assert sorted(p.name for p in quick.iterdir()) == ["bundle.json", "model.glb", "structure.gltf"]
    code, out, _ = run(["info", str(quick)], capsys)
    assert code == 0
    assert "distance volumes: none" in out
    coarse = tmp_path / "coarse"
    cache = tmp_path / "cache"
    argv = ["build", plan, "-o", str(coarse), "--voxel-size", "0.2", "--cache", str(cache)]
    code, out, _ = run([*argv, "--json"], capsys)
    assert code == 0
    assert json.loads(out)["distance_fields_computed"] == 3
    grid = json.loads((coarse / "bundle.json").read_text())["distance_volumes"]["grid"]
    assert grid["voxel_size"] == 0.2
    code, out, _ = run(argv, capsys)
    assert code == 0
    assert "(0 computed)" in out
    with pytest.raises(SystemExit) as exc:
        main(["build", plan, "-o", str(coarse), "--voxel-size", "0"])
    assert exc.value.code == 2
    assert "outside 0.02 to 1 m" in capsys.readouterr().err


def test_info_detects_a_tampered_bundle(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out_dir = tmp_path / "bundle"
    assert main(["build", str(write_plan(tmp_path, two_rooms())), "-o", str(out_dir), "-q"]) == 0
    capsys.readouterr()
    with (out_dir / "model.glb").open("ab") as handle:
        handle.write(b"\0\0\0\0")
    code, _, err = run(["info", str(out_dir)], capsys)
    assert code == 2
    assert "size or hash differs" in err
    code, _, err = run(["info", str(tmp_path / "nowhere")], capsys)
    assert code == 2
    assert "not a readable bundle" in err


def test_usage_errors_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["build"])
    assert exc.value.code == 2
    assert "required" in capsys.readouterr().err


def test_console_script_reports_without_traceback(tmp_path: Path) -> None:
    plan = two_rooms()
    plan["openings"][0]["width"] = "wide"
    result = subprocess.run(
        [
            sys.executable,
            "-m",
            "roomcanvas_preprocess.cli",
            "validate",
            str(write_plan(tmp_path, plan)),
        ],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert "opening 'door': 'width' must be a number" in result.stderr


def test_progress_is_shown_on_a_terminal_only(tmp_path: Path) -> None:
    plan = write_plan(tmp_path, two_rooms())
    command = [sys.executable, "-m", "roomcanvas_preprocess.cli", "build", str(plan), "-o"]
    quiet = subprocess.run(
        [*command, str(tmp_path / "a")], capture_output=True, text=True, check=True, timeout=120
    )
    assert quiet.stderr == ""
    leader, follower = pty.openpty()
    try:
        process = subprocess.run(
            [*command, str(tmp_path / "b")],
            stdout=subprocess.PIPE,
            stderr=follower,
            check=True,
            timeout=120,
        )
        os.close(follower)
        chunks = []
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:
                break
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(leader)
    terminal = b"".join(chunks).decode()
    assert "baking ambient occlusion" in terminal
    assert "voxelizing at 0.1 m" in terminal
    assert "computing 3 of 3 distance fields" in terminal
    assert "encoding 3 distance fields as PNG atlases" in terminal
    assert process.stdout.decode().startswith(f"built {tmp_path / 'b'}")
