"""Plans that once broke a build, kept so they never do again."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from shapely.geometry import Polygon

from roomcanvas_preprocess.bundle import build

# A grid plan turned by 45°: the floor outline's nearly collinear vertices made GEOS's
# constrained triangulation and its precision snapping both fail.
ROTATED_ROOM = [[0.0, 0.0], [3.1466, 3.1466], [0.0354, 6.2579], [-3.1113, 3.1113]]
ROTATED_BALCONY = [[1.0607, -1.0607], [4.2073, 2.086], [3.1466, 3.1466], [0.0, 0.0]]
ROTATED_PLAN = f"""
version: 1
name: Random home
location: {{latitude: 0.0, longitude: 0.0}}
north_angle: 0
context: {{storeys_below: 0}}
levels: [{{id: main, elevation: 0.0, height: 2.4}}]
rooms:
  - {{id: r0c0, name: Room 0/0, group: living, polygon: {json.dumps(ROTATED_ROOM)}}}
  - {{id: balcony, name: Balcony, outdoor: true, polygon: {json.dumps(ROTATED_BALCONY)}}}
openings: []
sensors:
  - {{id: s-r0c0, name: Sensor r0c0, position: [0.0177, 3.1289, 0.5],
      quantities: [temperature, humidity]}}
  - {{id: outside, name: Outside, position: [2.139, 1.0076, 1.0], quantities: [temperature],
      outdoor: true}}
"""


def test_a_plan_turned_by_45_degrees_builds(tmp_path: Path) -> None:
    plan = tmp_path / "rotated.yaml"
    plan.write_text(ROTATED_PLAN, encoding="utf-8")
    result = build(plan)
    document = json.loads(result.files["bundle.json"])
    room = next(r for r in document["rooms"] if r["id"] == "r0c0")
    assert room["area_m2"] == pytest.approx(Polygon(ROTATED_ROOM).area, rel=0.01)
    assert result.statistics["model_triangles_by_kind"]["floor"] > 0
    assert result.statistics["model_triangles_by_kind"]["ceiling"] > 0
