"""bundle.json: the manifest of a bundle, with every file's size and SHA-256
(docs/bundle-format.md)."""

from __future__ import annotations

import hashlib
import math
from typing import Any

from .. import __version__
from ..gltf import rounded
from ..labels import LabelRect
from ..plan import Plan
from ..voxelize import is_exterior
from .check import Checked
from .structure import gltf_point, gltf_vector, room_extras, room_groups, sensor_entry

BUNDLE_FORMAT = "roomcanvas-bundle"
BUNDLE_VERSION = 1
MODEL_FILE = "model.glb"
STRUCTURE_FILE = "structure.gltf"
BUNDLE_FILE = "bundle.json"


def bundle_document(
    plan: Plan,
    checked: Checked,
    labels: list[LabelRect],
    files: dict[str, bytes],
    statistics: dict[str, Any],
    *,
    distance_description: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The bundle.json document (see docs/bundle-format.md)."""
    north = math.radians(plan.north_angle)
    # North is plan +y turned clockwise by north_angle; in glTF axes plan +y is -Z.
    north_plan = (math.sin(north), math.cos(north))
    rooms = []
    for room in plan.rooms:
        extras = room_extras(plan, room.id)
        entry = {
            "id": room.id,
            "name": room.name,
            "level": room.level,
            "outdoor": room.outdoor,
            "group": room.group,
            "ha_area": room.ha_area,
            "area_m2": extras["area_m2"],
            "volume_m3": extras["volume_m3"],
            "polygon": [[rounded(x), rounded(y)] for x, y in room.polygon],
        }
        rooms.append(entry)
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    openings = []
    for opening in checked.openings:
        cx, cy = opening.centre
        floor = checked.plan.level(opening.segment.level).elevation
        left, right = opening.rooms()
        described: dict[str, Any] = {
            "id": opening.id,
            "type": opening.opening.type,
            "rooms": [left, right],
            "level": opening.segment.level,
            "center": gltf_point(cx, cy, floor + (opening.sill + opening.lintel) / 2),
            "width": rounded(opening.width, 4),
            "height": rounded(opening.opening.height, 4),
            "sill": rounded(opening.sill, 4),
            "normal": gltf_vector((*opening.segment.left_normal, 0.0)),
        }
        # Windows and doors to outside are part of their room's thermal boundary.
        u_value = opening.opening.thermal_transmittance
        if u_value is not None and is_exterior(opening, outdoor):
            described["u_value"] = rounded(u_value, 4)
        openings.append(described)
    location: dict[str, Any] = {
        "latitude": plan.location.latitude,
        "longitude": plan.location.longitude,
    }
    if plan.location.elevation is not None:
        location["elevation"] = plan.location.elevation
    return {
        "format": BUNDLE_FORMAT,
        "version": BUNDLE_VERSION,
        "generator": {"name": "roomcanvas-preprocess", "version": __version__},
        "name": plan.name,
        "source_plan_sha256": plan.sha256,
        "coordinates": {
            "units": "m",
            "up": "+Y",
            "plan_x": "+X",
            "plan_y": "-Z",
            "ground": 0.0,
            "north_angle_deg": plan.north_angle,
            "north": [rounded(north_plan[0]), 0.0, rounded(-north_plan[1])],
        },
        "location": location,
        "context": {"storeys_below": plan.storeys_below},
        "levels": [
            {
                "id": level.id,
                "name": level.name,
                "elevation": level.elevation,
                "height": level.height,
                "slab_thickness": level.slab_thickness,
            }
            for level in plan.levels
        ],
        "rooms": rooms,
        "groups": [{"id": g, "rooms": r} for g, r in room_groups(plan).items()],
        "openings": openings,
        "sensors": [sensor_entry(plan, placed) for placed in checked.sensors],
        "files": {
            name: {"size": len(data), "sha256": hashlib.sha256(data).hexdigest()}
            for name, data in sorted(files.items())
        },
        "statistics": statistics,
        "distance_volumes": distance_description,
    }
