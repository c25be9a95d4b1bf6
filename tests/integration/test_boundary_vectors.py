"""The shared boundary vectors: current, and what they say holds in the integration."""

from __future__ import annotations

import json
from typing import Any

import pytest

from .vector_files import VECTORS, assert_current, load_generator


def vectors() -> dict[str, Any]:
    content: dict[str, Any] = json.loads((VECTORS / "boundaries.json").read_text())
    return content


def test_boundary_vectors_are_current() -> None:
    generator = load_generator()
    assert_current(json.loads(generator.render(generator.build_boundaries())), vectors())


def case(name: str) -> dict[str, Any]:
    return next(c for c in vectors()["cases"] if c["name"] == name)


def test_the_vectors_cover_what_the_card_must_reproduce() -> None:
    closed = case("windows closed")
    # Closed glass: the room's air less U · R_si of the difference to outside, at a small weight.
    west = closed["live"]["rooms"]["west"]
    assert west["boundary"] == pytest.approx(west["value"] - 0.143 * (west["value"] - 4.0))
    assert west["boundary_gain"] == 0.02
    mixed = case("a °F source, offsets, a stale balcony (the weather's value outside)")
    assert mixed["live"]["sensors"]["e"]["value"] == pytest.approx(21.8)
    assert mixed["live"]["sensors"]["w"]["value"] == pytest.approx(20.9)
    assert mixed["live"]["sensors"]["b"] == {"problem": "stale", "value": None}
    assert mixed["live"]["outdoor"] == 5.0
    assert case("a Zigbee glitch is left out")["live"]["sensors"]["w"]["problem"] == "implausible"
    opened = case("the west window open")["live"]["rooms"]["west"]
    assert (opened["boundary"], opened["boundary_gain"]) == (4.0, 1.0)
    assert case("humidity behind closed glass")["live"]["rooms"]["west"]["boundary"] is None
    # A °F home: the same field in °F.
    fahrenheit = case("a °F home")
    assert fahrenheit["unit"] == "°F"
    assert fahrenheit["live"]["sensors"]["e"]["value"] == pytest.approx((22.9) * 1.8 + 32)
    # Behind closed glass no point is far below the coldest indoor sensor.
    coldest = min(closed["live"]["sensors"][s]["value"] for s in ("w", "e"))
    regions = vectors()["regions"]
    indoor = [
        v
        for voxel, v in zip(closed["voxels"], closed["expected"], strict=True)
        if regions[voxel] in (1, 2) and v is not None
    ]
    assert min(indoor) > coldest - 2.5
