"""Reading the shared test vectors of tests/vectors/ and checking that they are current."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path
from types import ModuleType

VECTORS = Path(__file__).resolve().parents[1] / "vectors"

# numpy's sums and products may round the last bit differently on another CPU (SIMD width, FMA),
# so a fresh run is current when every number agrees to this relative precision.
REL_TOLERANCE = 1e-12


def load_generator() -> ModuleType:
    """tests/vectors/generate.py as a module."""
    spec = importlib.util.spec_from_file_location("vectors_generate", VECTORS / "generate.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def first_difference(fresh: object, stored: object, where: str = "") -> str | None:
    """Where ``fresh`` and ``stored`` differ (floats within rounding), or None when they agree."""
    if isinstance(fresh, bool) or isinstance(stored, bool):
        return None if fresh is stored else f"{where or '/'}: {fresh!r} != {stored!r}"
    if isinstance(fresh, int | float) and isinstance(stored, int | float):
        if math.isclose(fresh, stored, rel_tol=REL_TOLERANCE, abs_tol=0.0):
            return None
        return f"{where or '/'}: {fresh!r} != {stored!r}"
    if isinstance(fresh, dict) and isinstance(stored, dict):
        if fresh.keys() != stored.keys():
            return f"{where or '/'}: keys {sorted(fresh)} != {sorted(stored)}"
        for key in sorted(fresh):
            found = first_difference(fresh[key], stored[key], f"{where}/{key}")
            if found is not None:
                return found
        return None
    if isinstance(fresh, list) and isinstance(stored, list):
        if len(fresh) != len(stored):
            return f"{where or '/'}: {len(fresh)} items != {len(stored)}"
        for index, (a, b) in enumerate(zip(fresh, stored, strict=True)):
            found = first_difference(a, b, f"{where}/{index}")
            if found is not None:
                return found
        return None
    return None if fresh == stored else f"{where or '/'}: {fresh!r} != {stored!r}"


def assert_current(fresh: object, stored: object) -> None:
    """Fails with the first differing place and the command that rewrites the vectors."""
    found = first_difference(fresh, stored)
    assert found is None, f"{found}; run: .venv/bin/python tests/vectors/generate.py"
