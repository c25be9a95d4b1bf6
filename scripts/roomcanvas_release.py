"""A RoomCanvas release: the versions that must agree, and the zip HACS installs.

HACS installs a release of this repository from the zip attached to it (``hacs.json``:
``zip_release`` and ``filename``), extracting it into ``custom_components/roomcanvas/``: the zip
holds the files of that folder at its top level, as git has them. One version names a release:
the integration's ``manifest.json``, the card's ``frontend/package.json`` (and its lock file),
the preprocessor's ``preprocess/pyproject.toml`` and the newest entry of ``CHANGELOG.md`` say
the same, and the tag is ``v`` and that version.

    scripts/release check [--tag vX.Y.Z]              the versions agree (and with the tag)
    scripts/release build [--tag vX.Y.Z] [--out DIR]  check, then write DIR/roomcanvas.zip and
                                                      DIR/notes.md (the changelog entry)

Only the standard library: the release workflow runs it on a bare Python (3.11 or newer).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tomllib
import zipfile
from collections.abc import Sequence
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
#: The integration's folder: what HACS installs.
INTEGRATION = Path("custom_components") / "roomcanvas"
#: The files that carry the release's version, and how to read each.
MANIFEST = INTEGRATION / "manifest.json"
CARD_PACKAGE = Path("frontend") / "package.json"
CARD_LOCK = Path("frontend") / "package-lock.json"
PREPROCESSOR_PROJECT = Path("preprocess") / "pyproject.toml"
CHANGELOG = Path("CHANGELOG.md")
HACS_JSON = Path("hacs.json")
#: Where ``build`` writes by default (ignored by git).
DEFAULT_OUT = Path("artifacts") / "release"
#: The changelog's version headings, "## [0.1.0] - 2026-12-21"; "## [Unreleased]" is not one.
_CHANGELOG_ENTRY = re.compile(r"^## \[(?P<version>\d[^\]]*)\]", re.MULTILINE)
#: The zip's entries carry this time (the earliest a zip can hold): the same files, the same zip.
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


class ReleaseError(Exception):
    """The release cannot be made; the message says why."""


def changelog_version(text: str) -> str | None:
    """The version of the newest released entry of a Keep a Changelog file, or None."""
    match = _CHANGELOG_ENTRY.search(text)
    return None if match is None else match["version"]


def changelog_notes(text: str, version: str) -> str:
    """The body of the changelog's entry for ``version`` (its lines up to the next entry)."""
    headings = list(re.finditer(r"^## \[(?P<version>[^\]]+)\].*$", text, re.MULTILINE))
    for index, heading in enumerate(headings):
        if heading["version"] == version:
            end = headings[index + 1].start() if index + 1 < len(headings) else len(text)
            body = text[heading.end() : end]
            # Link definitions ("[0.1.0]: https://...") belong to the file, not to the entry.
            lines = [line for line in body.splitlines() if not re.match(r"^\[[^\]]+\]: ", line)]
            return "\n".join(lines).strip() + "\n"
    raise ReleaseError(f"{CHANGELOG} has no entry for {version}")


def read(root: Path, path: Path) -> str:
    """The text of ``path`` in ``root``; ReleaseError when it is missing."""
    try:
        return (root / path).read_text("utf-8")
    except FileNotFoundError:
        raise ReleaseError(f"{path} is missing") from None


def versions(root: Path = REPO_ROOT) -> dict[str, str | None]:
    """The version each file of the release names (None: it names none)."""
    manifest = json.loads(read(root, MANIFEST))
    package = json.loads(read(root, CARD_PACKAGE))
    lock = json.loads(read(root, CARD_LOCK))
    project = tomllib.loads(read(root, PREPROCESSOR_PROJECT))
    return {
        str(MANIFEST): manifest.get("version"),
        str(CARD_PACKAGE): package.get("version"),
        # npm version writes both of the lock's.
        str(CARD_LOCK): lock.get("version"),
        f"{CARD_LOCK} (packages)": lock.get("packages", {}).get("", {}).get("version"),
        str(PREPROCESSOR_PROJECT): project.get("project", {}).get("version"),
        str(CHANGELOG): changelog_version(read(root, CHANGELOG)),
    }


def check(root: Path = REPO_ROOT, tag: str | None = None) -> str:
    """The release's version, once every file (and ``tag``, if given) agrees; else ReleaseError."""
    found = versions(root)
    version = found[str(MANIFEST)]
    if not version:
        raise ReleaseError(f"{MANIFEST} names no version")
    differing = {path: value for path, value in found.items() if value != version}
    if differing:
        listed = ", ".join(f"{path} says {value}" for path, value in differing.items())
        raise ReleaseError(f"the versions differ: {MANIFEST} says {version}, {listed}")
    if tag is not None and tag != f"v{version}":
        raise ReleaseError(f"the tag {tag} is not v{version}, the version of {MANIFEST}")
    return version


def zip_name(root: Path = REPO_ROOT) -> str:
    """The file name hacs.json tells HACS to download; ReleaseError unless it asks for a zip."""
    hacs = json.loads(read(root, HACS_JSON))
    if hacs.get("zip_release") is not True or not hacs.get("filename"):
        raise ReleaseError(f"{HACS_JSON} does not ask for a zip release (zip_release, filename)")
    name: str = hacs["filename"]
    return name


def integration_files(root: Path = REPO_ROOT) -> list[Path]:
    """The integration's files as git has them (a folder outside git: every file but caches),
    relative to the integration's folder, sorted."""
    folder = root / INTEGRATION
    listed = subprocess.run(
        ["git", "-C", str(root), "ls-files", "-z", "--", str(INTEGRATION)],
        capture_output=True,
        check=False,
    )
    if listed.returncode == 0:
        paths = [root / name for name in listed.stdout.decode("utf-8").split("\0") if name]
    else:
        paths = [path for path in folder.rglob("*") if "__pycache__" not in path.parts]
    files = sorted(path.relative_to(folder) for path in paths if path.is_file())
    if Path("manifest.json") not in files:
        raise ReleaseError(f"{MANIFEST} is not among the integration's files")
    return files


def build_zip(root: Path, destination: Path) -> list[Path]:
    """Write the zip HACS extracts into ``custom_components/roomcanvas/``; return its files.

    The same files give the same bytes: entries sorted, one time, one mode.
    """
    files = integration_files(root)
    destination.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(destination, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as archive:
        for relative in files:
            entry = zipfile.ZipInfo(relative.as_posix(), date_time=_ZIP_TIME)
            entry.compress_type = zipfile.ZIP_DEFLATED
            entry.external_attr = 0o644 << 16
            archive.writestr(entry, (root / INTEGRATION / relative).read_bytes())
    return files


def build(root: Path = REPO_ROOT, out: Path | None = None, tag: str | None = None) -> Path:
    """Check the versions, then write the zip and the release notes into ``out``; return the zip."""
    version = check(root, tag)
    folder = root / DEFAULT_OUT if out is None else out
    destination = folder / zip_name(root)
    build_zip(root, destination)
    notes = changelog_notes(read(root, CHANGELOG), version)
    (folder / "notes.md").write_text(notes, "utf-8")
    return destination


def parse_args(argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Parse the command line."""
    parser = argparse.ArgumentParser(prog="release", description=(__doc__ or "").split("\n\n")[0])
    parser.add_argument("--root", type=Path, default=REPO_ROOT, help=argparse.SUPPRESS)
    commands = parser.add_subparsers(dest="command", required=True)
    checking = commands.add_parser("check", help="check that the versions agree")
    building = commands.add_parser("build", help="check, then build the zip and the notes")
    for command in (checking, building):
        command.add_argument(
            "--tag",
            default=os.environ.get("RELEASE_TAG") or None,
            help="the release's tag, vX.Y.Z (default: $RELEASE_TAG; none: not checked)",
        )
    building.add_argument(
        "--out", type=Path, help=f"folder of the zip and notes.md (default {DEFAULT_OUT})"
    )
    return parser.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> int:
    """Command-line entry point."""
    args = parse_args(argv)
    try:
        if args.command == "check":
            version = check(args.root, args.tag)
            print(f"release: every file says {version}" + (f", as {args.tag}" if args.tag else ""))
        else:
            destination = build(args.root, args.out, args.tag)
            with zipfile.ZipFile(destination) as archive:
                count = len(archive.namelist())
            print(f"release: {destination} ({count} files) and {destination.parent / 'notes.md'}")
    except ReleaseError as err:
        print(f"release: error: {err}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
