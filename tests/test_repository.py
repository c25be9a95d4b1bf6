"""Offline checks of the repository's habits: the GitHub workflows (which cannot run here) call
what they claim, the release script builds the zip hacs.json names and refuses a tag other than
the manifest's version, the changelog leads with that version, both Playwrights are one release,
and the pre-commit hooks and .editorconfig match the tools' own settings."""

from __future__ import annotations

import configparser
import json
import re
import shutil
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path
from typing import Any

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
WORKFLOWS = REPO / ".github" / "workflows"
RELEASE = REPO / "scripts" / "roomcanvas_release.py"
MANIFEST = REPO / "custom_components" / "roomcanvas" / "manifest.json"


def load_json(path: Path) -> Any:
    return json.loads(path.read_text("utf-8"))


def workflow(name: str) -> dict[str, Any]:
    document: dict[Any, Any] = yaml.safe_load((WORKFLOWS / name).read_text("utf-8"))
    # YAML 1.1 reads the key "on" as True.
    document["on"] = document.pop(True, document.get("on"))
    return document


def steps(document: dict[str, Any]) -> list[dict[str, Any]]:
    return [step for job in document["jobs"].values() for step in job["steps"]]


def uses(document: dict[str, Any], action: str) -> list[dict[str, Any]]:
    """The steps that use ``action`` (``owner/name[/path]@ref``)."""
    return [step for step in steps(document) if step.get("uses") == action]


def runs(document: dict[str, Any]) -> str:
    return "\n".join(step.get("run", "") for step in steps(document))


def release(*args: str, root: Path = REPO) -> subprocess.CompletedProcess[str]:
    """Run the release script as ``scripts/release`` does."""
    return subprocess.run(
        [sys.executable, str(RELEASE), "--root", str(root), *args],
        capture_output=True,
        text=True,
        check=False,
    )


def manifest_version() -> str:
    version: str = load_json(MANIFEST)["version"]
    return version


# --- the workflows ------------------------------------------------------------------------------


def test_validate_workflow_runs_hassfest_and_the_hacs_action() -> None:
    document = workflow("validate.yml")
    assert {"push", "pull_request"} <= set(document["on"])
    assert uses(document, "home-assistant/actions/hassfest@master")
    (hacs,) = uses(document, "hacs/action@main")
    assert hacs["with"]["category"] == "integration"
    # Only checks the repository cannot pass yet are skipped, each with its reason.
    quality = yaml.safe_load(
        (REPO / "custom_components" / "roomcanvas" / "quality_scale.yaml").read_text("utf-8")
    )
    for ignored in str(hacs["with"].get("ignore", "")).split():
        assert quality["rules"][ignored]["status"] == "todo", ignored


def test_tests_workflow_runs_the_ci_command_with_chromium_from_apt() -> None:
    document = workflow("tests.yml")
    assert {"push", "pull_request"} <= set(document["on"])
    commands = runs(document)
    assert re.search(r"apt-get install -y\b[^\n]*(\\\n[^\n]*)*\bchromium\b", commands)
    assert re.search(r"^\S.*\s\.ci/run$", commands, re.MULTILINE), commands
    assert "playwright install" not in commands
    # .ci/run is the test command.
    assert (REPO / ".ci" / "run").read_text("utf-8").rstrip().endswith("exec scripts/test")
    # The Python scripts/setup looks for, and a Node.js the card's engines accept.
    (python,) = uses(document, "actions/setup-python@v6")
    assert python["with"]["python-version"] == "3.13"
    assert "python3.13" in (REPO / "scripts" / "setup").read_text("utf-8")
    (node,) = uses(document, "actions/setup-node@v6")
    engines = load_json(REPO / "frontend" / "package.json")["engines"]["node"]
    assert int(node["with"]["node-version"]) >= int(re.findall(r"\d+", engines)[0])


def test_release_workflow_builds_and_attaches_the_zip_hacs_installs() -> None:
    document = workflow("release.yml")
    assert document["on"] == {"push": {"tags": ["v*"]}}
    assert document["permissions"] == {"contents": "write"}
    commands = runs(document)
    assert 'scripts/release build --tag "$GITHUB_REF_NAME"' in commands
    hacs = load_json(REPO / "hacs.json")
    asset = f"artifacts/release/{hacs['filename']}"
    assert f'gh release upload "$TAG" {asset}' in commands
    assert f'gh release create "$TAG" {asset}' in commands
    assert "--notes-file artifacts/release/notes.md" in commands


# --- the release script -------------------------------------------------------------------------


def test_hacs_json_names_the_zip_the_release_builds(tmp_path: Path) -> None:
    hacs = load_json(REPO / "hacs.json")
    assert hacs["zip_release"] is True
    assert hacs["filename"] == "roomcanvas.zip"
    answer = release("build", "--out", str(tmp_path / "first"))
    assert answer.returncode == 0, answer.stderr
    built = tmp_path / "first" / hacs["filename"]
    # HACS extracts the zip into custom_components/roomcanvas/: its files at the top level, as
    # git has them (no caches).
    tracked = subprocess.run(
        ["git", "-C", str(REPO), "ls-files", "custom_components/roomcanvas"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    expected = sorted(
        str(Path(name).relative_to("custom_components/roomcanvas"))
        for name in tracked
        if (REPO / name).is_file()
    )
    with zipfile.ZipFile(built) as archive:
        names = archive.namelist()
        assert sorted(names) == expected
        assert json.loads(archive.read("manifest.json")) == load_json(MANIFEST)
    assert not any("__pycache__" in name or name.startswith("custom_components") for name in names)
    # The same files give the same zip.
    assert release("build", "--out", str(tmp_path / "again")).returncode == 0
    assert (tmp_path / "again" / hacs["filename"]).read_bytes() == built.read_bytes()
    notes = (tmp_path / "first" / "notes.md").read_text("utf-8")
    assert notes.strip() and "## [" not in notes


def test_release_refuses_a_tag_other_than_the_manifest_version() -> None:
    version = manifest_version()
    assert release("check", "--tag", f"v{version}").returncode == 0
    for tag in (version, "v0.0.0", f"v{version}.1"):
        answer = release("check", "--tag", tag)
        assert answer.returncode == 1, tag
        assert f"the tag {tag} is not v{version}" in answer.stderr
        answer = release("build", "--tag", tag, "--out", "/nonexistent/never-written")
        assert answer.returncode == 1, tag


@pytest.mark.parametrize(
    ("path", "old", "new"),
    [
        ("frontend/package.json", '"version": "{v}"', '"version": "9.9.9"'),
        ("frontend/package-lock.json", '"version": "{v}"', '"version": "9.9.9"'),
        ("preprocess/pyproject.toml", 'version = "{v}"', 'version = "9.9.9"'),
        ("CHANGELOG.md", "## [{v}]", "## [9.9.9] - 2099-01-01\n\n## [{v}]"),
    ],
)
def test_release_refuses_versions_that_differ(
    tmp_path: Path, path: str, old: str, new: str
) -> None:
    version = manifest_version()
    for name in (
        "custom_components/roomcanvas/manifest.json",
        "frontend/package.json",
        "frontend/package-lock.json",
        "preprocess/pyproject.toml",
        "CHANGELOG.md",
        "hacs.json",
    ):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(REPO / name, tmp_path / name)
    assert release("check", root=tmp_path).returncode == 0
    target = tmp_path / path
    text = target.read_text("utf-8")
    assert old.format(v=version) in text
    target.write_text(text.replace(old.format(v=version), new.format(v=version), 1), "utf-8")
    answer = release("check", root=tmp_path)
    assert answer.returncode == 1
    assert f"{path} says 9.9.9" in answer.stderr


def test_changelog_keeps_an_unreleased_section_above_the_manifest_version() -> None:
    text = (REPO / "CHANGELOG.md").read_text("utf-8")
    headings = re.findall(r"^## \[([^\]]+)\](?: - (\d{4}-\d\d-\d\d))?$", text, re.MULTILINE)
    assert headings[0] == ("Unreleased", "")
    assert headings[1][0] == manifest_version()
    assert all(date for _, date in headings[1:]), "every released entry has its date"
    for version, _ in headings:
        assert re.search(rf"^\[{re.escape(version)}\]: https://", text, re.MULTILINE), version


# --- one Playwright -----------------------------------------------------------------------------


def test_python_and_npm_playwright_are_one_release_that_downloads_no_browser() -> None:
    pins = re.findall(
        r"^playwright==(\S+)$", (REPO / "requirements_demo.txt").read_text("utf-8"), re.MULTILINE
    )
    package = load_json(REPO / "frontend" / "package.json")
    lock = load_json(REPO / "frontend" / "package-lock.json")
    dependencies = {**package.get("dependencies", {}), **package["devDependencies"]}
    assert pins == [dependencies["playwright-core"]]
    assert lock["packages"]["node_modules/playwright-core"]["version"] == pins[0]
    # playwright-core has no browser download; the full packages would fetch browsers.
    assert not {"playwright", "@playwright/test"} & dependencies.keys()


# --- pre-commit and .editorconfig ---------------------------------------------------------------


def test_pre_commit_hooks_are_local_and_call_the_repositorys_tools() -> None:
    config = yaml.safe_load((REPO / ".pre-commit-config.yaml").read_text("utf-8"))
    assert [repo["repo"] for repo in config["repos"]] == ["local"]
    hooks = {hook["id"]: hook for hook in config["repos"][0]["hooks"]}
    assert all(hook["language"] == "system" for hook in hooks.values())
    assert hooks["ruff-format"]["entry"] == ".venv/bin/ruff format"
    assert hooks["ruff-check"]["entry"].startswith(".venv/bin/ruff check")
    scripts = load_json(REPO / "frontend" / "package.json")["scripts"]
    for hook_id, script in (("prettier", "format:check"), ("eslint", "lint"), ("tsc", "typecheck")):
        assert hooks[hook_id]["entry"] == f"npm --prefix frontend run --silent {script}"
        assert script in scripts
    # mypy checks what scripts/test's mypy check does.
    test_command = (REPO / "scripts" / "test").read_text("utf-8").replace("\\\n", " ")
    (checked,) = re.findall(r'"\$venv/mypy" --strict ([^\n]+)', test_command)
    assert hooks["mypy"]["entry"].split() == [".venv/bin/mypy", "--strict", *checked.split()]


def test_editorconfig_matches_the_formatters() -> None:
    config = configparser.ConfigParser(inline_comment_prefixes=None)
    config.read_string((REPO / ".editorconfig").read_text("utf-8").replace("root = true", ""))
    assert config["*"]["end_of_line"] == "lf"
    assert config["*"]["insert_final_newline"] == "true"
    assert (config["*"]["indent_style"], config["*"]["indent_size"]) == ("space", "2")
    ruff = tomllib.loads((REPO / "pyproject.toml").read_text("utf-8"))["tool"]["ruff"]
    assert config["*.{py,pyi}"]["indent_size"] == "4"
    assert int(config["*.{py,pyi}"]["max_line_length"]) == ruff["line-length"]
    prettier = load_json(REPO / "frontend" / ".prettierrc.json")
    assert int(config["*.{ts,js,mjs,json,css,html}"]["max_line_length"]) == prettier["printWidth"]
