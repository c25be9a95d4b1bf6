"""Offline versions of what hassfest and the HACS action check (neither can run without a network).

- manifest.json: required keys, ``domain`` then ``name`` then the rest in alphabetical order,
  ``domain`` equal to the folder name, valid ``iot_class`` and ``integration_type``;
- hacs.json: only keys HACS knows, ``name`` present, a valid minimum Home Assistant version;
- translations/en.json: every config-flow step, form field, error, abort, selector option and
  exception translation key the code uses has a text;
- quality_scale.yaml: every Integration Quality Scale rule, each done, todo or exempt with a reason.
"""

from __future__ import annotations

import ast
import importlib.util
import json
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml
from awesomeversion import AwesomeVersion

from custom_components.roomcanvas import const

REPO = Path(__file__).resolve().parents[2]
INTEGRATION = REPO / "custom_components" / "roomcanvas"


def python_sources() -> list[Path]:
    """The integration's Python modules, its subpackages' too (not the card's build output)."""
    return sorted(p for p in INTEGRATION.rglob("*.py") if "frontend" not in p.parts)


IOT_CLASSES = {
    "assumed_state",
    "calculated",
    "cloud_polling",
    "cloud_push",
    "local_polling",
    "local_push",
}
INTEGRATION_TYPES = {
    "device",
    "entity",
    "hardware",
    "helper",
    "hub",
    "service",
    "system",
    "virtual",
}
MANIFEST_REQUIRED = {
    "domain",
    "name",
    "codeowners",
    "config_flow",
    "documentation",
    "integration_type",
    "iot_class",
    "issue_tracker",
    "requirements",
    "version",
}
HACS_KEYS = {
    "name",
    "content_in_root",
    "zip_release",
    "filename",
    "hide_default_branch",
    "country",
    "homeassistant",
    "persistent_directory",
    "render_readme",
    "hacs",
}
QUALITY_SCALE_RULES = {
    "bronze": [
        "action-setup",
        "appropriate-polling",
        "brands",
        "common-modules",
        "config-flow",
        "config-flow-test-coverage",
        "dependency-transparency",
        "docs-actions",
        "docs-conditions",
        "docs-high-level-description",
        "docs-installation-instructions",
        "docs-removal-instructions",
        "docs-triggers",
        "entity-event-setup",
        "entity-unique-id",
        "has-entity-name",
        "runtime-data",
        "test-before-configure",
        "test-before-setup",
        "unique-config-entry",
    ],
    "silver": [
        "action-exceptions",
        "config-entry-unloading",
        "docs-configuration-parameters",
        "docs-installation-parameters",
        "entity-unavailable",
        "integration-owner",
        "log-when-unavailable",
        "parallel-updates",
        "reauthentication-flow",
        "test-coverage",
    ],
    "gold": [
        "devices",
        "diagnostics",
        "discovery",
        "discovery-update-info",
        "docs-data-update",
        "docs-examples",
        "docs-known-limitations",
        "docs-supported-devices",
        "docs-supported-functions",
        "docs-troubleshooting",
        "docs-use-cases",
        "dynamic-devices",
        "entity-category",
        "entity-device-class",
        "entity-disabled-by-default",
        "entity-translations",
        "exception-translations",
        "icon-translations",
        "reconfiguration-flow",
        "repair-issues",
        "stale-devices",
    ],
    "platinum": ["async-dependency", "inject-websession", "strict-typing"],
}


def load_json(path: Path) -> Any:
    return json.loads(path.read_text(encoding="utf-8"))


# --- manifest.json -------------------------------------------------------------------------


def test_manifest_has_required_keys_and_hassfest_order() -> None:
    manifest = load_json(INTEGRATION / "manifest.json")
    missing = MANIFEST_REQUIRED - manifest.keys()
    assert not missing, f"manifest.json lacks {sorted(missing)}"
    keys = list(manifest)
    assert keys[:2] == ["domain", "name"], "manifest.json must start with domain, then name"
    assert keys[2:] == sorted(keys[2:]), (
        f"manifest.json keys after domain and name must be alphabetical: {keys[2:]}"
    )


def test_manifest_values_are_valid() -> None:
    manifest = load_json(INTEGRATION / "manifest.json")
    assert manifest["domain"] == INTEGRATION.name == const.DOMAIN
    assert manifest["iot_class"] in IOT_CLASSES
    assert manifest["iot_class"] == "calculated"
    assert manifest["integration_type"] in INTEGRATION_TYPES
    assert manifest["config_flow"] is True
    assert (INTEGRATION / "config_flow.py").is_file()
    assert AwesomeVersion(manifest["version"]).valid, "version must be a valid version string"
    for key in ("documentation", "issue_tracker"):
        assert manifest[key].startswith("https://"), f"{key} must be an https URL"
    assert manifest["codeowners"], "codeowners must name at least one owner"
    assert all(owner.startswith("@") for owner in manifest["codeowners"])
    for dependency in manifest.get("dependencies", []):
        assert importlib.util.find_spec(f"homeassistant.components.{dependency}"), dependency


def test_requirements_never_fight_home_assistant_pins() -> None:
    """numpy and Pillow are declared, with lower bounds only: Home Assistant's own pins (numpy
    2.2.2 and Pillow 11.1.0 in 2025.4, 2.3.2 and 13.0.0 in 2026.12) satisfy them."""
    import homeassistant
    from packaging.requirements import Requirement

    manifest = load_json(INTEGRATION / "manifest.json")
    requirements = [Requirement(text) for text in manifest["requirements"]]
    assert sorted(r.name.lower() for r in requirements) == ["numpy", "pillow"]
    constraints = Path(homeassistant.__file__).parent / "package_constraints.txt"
    pins = {
        name.strip().lower(): version.strip()
        for line in constraints.read_text(encoding="utf-8").splitlines()
        if "==" in line and not line.startswith("#")
        for name, version in [line.split("==", 1)]
    }
    for requirement in requirements:
        assert requirement.specifier.contains(pins[requirement.name.lower()]), requirement
        assert all(spec.operator == ">=" for spec in requirement.specifier), requirement
    for pinned in (
        ("numpy", "2.2.2"),
        ("numpy", "2.3.2"),
        ("pillow", "11.1.0"),
        ("pillow", "13.0.0"),
    ):
        name, version = pinned
        assert any(r.specifier.contains(version) for r in requirements if r.name.lower() == name)


def test_manifest_dependencies_are_used() -> None:
    """Only dependencies the code uses: every listed component is imported somewhere."""
    manifest = load_json(INTEGRATION / "manifest.json")
    sources = "\n".join(path.read_text(encoding="utf-8") for path in python_sources())
    unused = [
        dependency
        for dependency in manifest.get("dependencies", []) + manifest.get("after_dependencies", [])
        if f"homeassistant.components.{dependency}" not in sources
        and f"homeassistant.components import {dependency}" not in sources
    ]
    assert not unused, f"manifest.json lists dependencies the code never uses: {unused}"


# --- hacs.json ------------------------------------------------------------------------------


def test_hacs_json_schema() -> None:
    hacs = load_json(REPO / "hacs.json")
    assert isinstance(hacs.get("name"), str) and hacs["name"]
    unknown = hacs.keys() - HACS_KEYS
    assert not unknown, f"hacs.json has keys HACS does not know: {sorted(unknown)}"
    minimum = AwesomeVersion(hacs["homeassistant"])
    assert minimum.valid
    assert minimum >= AwesomeVersion("2025.4.0")
    assert not hacs.get("content_in_root", False), "the integration lives in custom_components/"
    # HACS requires exactly one integration folder, holding every runtime file.
    folders = [p.name for p in (REPO / "custom_components").iterdir() if p.is_dir()]
    assert [f for f in folders if not f.startswith("__")] == [const.DOMAIN]


# --- translations ---------------------------------------------------------------------------


#: Module-level string constants of the module being read, besides those of const.py.
_local_constants: dict[str, str] = {}


def module_constants(tree: ast.Module) -> dict[str, str]:
    """Return the module-level ``NAME = "text"`` assignments of a module."""
    found: dict[str, str] = {}
    for node in tree.body:
        target = node.target if isinstance(node, ast.AnnAssign) else None
        if isinstance(node, ast.Assign) and len(node.targets) == 1:
            target = node.targets[0]
        value = getattr(node, "value", None)
        if (
            isinstance(target, ast.Name)
            and isinstance(value, ast.Constant)
            and isinstance(value.value, str)
        ):
            found[target.id] = value.value
    return found


def constant(node: ast.expr) -> str | None:
    """Resolve a string literal, a module-level constant or a name defined in const.py."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.Name):
        if node.id in _local_constants:
            return _local_constants[node.id]
        if isinstance(getattr(const, node.id, None), str):
            return str(getattr(const, node.id))
    return None


def keyword(call: ast.Call, name: str) -> str | None:
    for item in call.keywords:
        if item.arg == name:
            return constant(item.value)
    return None


def call_name(call: ast.Call) -> str:
    func = call.func
    if isinstance(func, ast.Attribute):
        return func.attr
    if isinstance(func, ast.Name):
        return func.id
    return ""


def flow_section(cls: ast.ClassDef) -> str | None:
    bases = {b.id if isinstance(b, ast.Name) else getattr(b, "attr", "") for b in cls.bases}
    if "ConfigFlow" in bases:
        return "config"
    if bases & {"OptionsFlow", "OptionsFlowWithReload", "OptionsFlowWithConfigEntry"}:
        return "options"
    if "ConfigSubentryFlow" in bases:
        return "config_subentries"
    return None


def used_translation_keys() -> Iterator[tuple[str, ...]]:
    """Yield the translation paths the integration's code needs, found by reading its source."""
    for path in python_sources():
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        _local_constants.clear()
        _local_constants.update(module_constants(tree))
        for node in ast.walk(tree):
            if isinstance(node, ast.Call):
                name = call_name(node)
                key = constant(node.args[0]) if node.args else None
                if name.endswith("Error") and key and re.fullmatch(r"[a-z_]+", key):
                    # Errors a flow shows by key (e.g. BundleLocationError("bundle_not_found")).
                    yield ("config", "error", key)
                if (key := keyword(node, "translation_key")) is not None:
                    if name == "SelectSelectorConfig":
                        yield ("selector", key, "options")
                    elif name.endswith("EntityDescription"):
                        # An entity's name, under its platform (the module's name).
                        yield ("entity", path.stem, key, "name")
                    elif name == "async_create_issue":
                        yield ("issues", key, "title")
                        yield ("issues", key, "description")
                    else:
                        yield ("exceptions", key, "message")
        for cls in (n for n in ast.walk(tree) if isinstance(n, ast.ClassDef)):
            section = flow_section(cls)
            # Steps shared by the config and the options flow live in a "...Steps" mixin.
            sections = ["config", "options"] if cls.name.endswith("Steps") else [section]
            for section in sections:
                if section is not None:
                    yield from flow_keys(cls, section)


def flow_keys(cls: ast.ClassDef, section: str) -> Iterator[tuple[str, ...]]:
    """Yield the steps, aborts and errors of one flow class."""
    for node in ast.walk(cls):
        if isinstance(node, ast.Call):
            if (step := keyword(node, "step_id")) is not None:
                yield (section, "step", step)
            if call_name(node) == "async_abort" and (reason := keyword(node, "reason")):
                yield (section, "abort", reason)
            if call_name(node) == "_abort_if_unique_id_configured":
                yield (section, "abort", "already_configured")
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Subscript):
            target = node.targets[0].value
            value = constant(node.value)
            if isinstance(target, ast.Name) and target.id == "errors" and value:
                yield (section, "error", value)


def test_translations_cover_every_step_error_and_abort() -> None:
    strings = load_json(INTEGRATION / "translations" / "en.json")
    needed = sorted(set(used_translation_keys()))
    assert ("config", "step", "user") in needed, "the source scan found no config flow steps"
    missing = []
    for path in needed:
        node: Any = strings
        for part in path:
            if not isinstance(node, dict) or part not in node:
                missing.append(".".join(path))
                break
            node = node[part]
    assert not missing, f"translations/en.json lacks {missing}"


def test_translated_steps_name_every_form_field() -> None:
    """Each form field of each step has a label, and every option of a selector has a text."""
    from custom_components.roomcanvas import flow_schemas

    strings = load_json(INTEGRATION / "translations" / "en.json")
    for section, step, schema in (
        ("config", "user", flow_schemas.USER_SCHEMA),
        ("config", "custom", flow_schemas.CUSTOM_SCHEMA),
        ("config", "reconfigure", flow_schemas.LOCATION_SCHEMA),
        ("options", "bundle", flow_schemas.LOCATION_SCHEMA),
        ("options", "settings", flow_schemas.SETTINGS_SCHEMA),
    ):
        steps = strings[section]["step"]
        for key, selector in schema.schema.items():
            assert str(key) in steps[step]["data"], f"step {step} has no label for {key}"
            config = getattr(selector, "config", {})
            if "translation_key" in config:
                options = strings["selector"][config["translation_key"]]["options"]
                assert set(config["options"]) <= options.keys()


def test_translations_are_complete_text() -> None:
    """Custom integrations cannot use strings.json references: every text is written out."""
    text = (INTEGRATION / "translations" / "en.json").read_text(encoding="utf-8")
    assert "[%key:" not in text
    assert not (INTEGRATION / "strings.json").exists()


# --- quality_scale.yaml ---------------------------------------------------------------------


def test_quality_scale_lists_every_rule() -> None:
    scale = yaml.safe_load((INTEGRATION / "quality_scale.yaml").read_text(encoding="utf-8"))
    rules = scale["rules"]
    every_rule = [rule for tier in QUALITY_SCALE_RULES.values() for rule in tier]
    assert sorted(rules) == sorted(every_rule)
    for rule, value in rules.items():
        status = value if isinstance(value, str) else value.get("status")
        assert status in {"done", "todo", "exempt"}, f"{rule}: unknown status {status!r}"
        if status == "exempt":
            assert isinstance(value, dict) and value.get("comment"), f"{rule}: exempt needs why"


def test_quality_scale_done_rules_have_their_files() -> None:
    scale = yaml.safe_load((INTEGRATION / "quality_scale.yaml").read_text(encoding="utf-8"))
    done = {r for r, v in scale["rules"].items() if v == "done"}
    assert "config-flow" in done and (INTEGRATION / "config_flow.py").is_file()
    assert "runtime-data" in done
    assert "entry.runtime_data" in (INTEGRATION / "__init__.py").read_text(encoding="utf-8")
