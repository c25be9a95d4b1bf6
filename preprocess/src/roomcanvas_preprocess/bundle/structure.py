"""The rooms, groups, labels and sensors as the structure file's nodes and bundle.json's
entries, in glTF axes."""

from __future__ import annotations

from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from ..gltf import StructureNode, rounded
from ..labels import LabelRect
from ..plan import Plan
from ..sensors import PlacedSensor


def gltf_point(x: float, y: float, z: float) -> list[float]:
    """Plan (x, y) metres and z above the ground to a rounded glTF-axes position."""
    return [rounded(x), rounded(z), rounded(-y)]


def gltf_vector(v: tuple[float, float, float]) -> list[float]:
    """A plan vector (x, y, z up) to a rounded glTF-axes vector (x, z, -y)."""
    return [rounded(v[0]), rounded(v[2]), rounded(-v[1])]


def room_extras(plan: Plan, room_id: str) -> dict[str, Any]:
    room = plan.room(room_id)
    level = plan.level(room.level)
    area = room.shape.area
    extras: dict[str, Any] = {
        "room": room.id,
        "name": room.name,
        "level": room.level,
        "outdoor": room.outdoor,
        "area_m2": rounded(area, 3),
        "volume_m3": rounded(area * level.height, 3),
    }
    if room.group is not None:
        extras["group"] = room.group
    if room.ha_area is not None:
        extras["ha_area"] = room.ha_area
    return extras


def room_groups(plan: Plan) -> dict[str, list[str]]:
    groups: dict[str, list[str]] = {}
    for room in plan.rooms:
        if room.group is not None:
            groups.setdefault(room.group, []).append(room.id)
    return dict(sorted(groups.items()))


def group_nodes(plan: Plan) -> list[StructureNode]:
    return [
        StructureNode(f"group.{group}", {"kind": "group", "group": group, "rooms": rooms})
        for group, rooms in room_groups(plan).items()
    ]


def label_nodes(labels: list[LabelRect]) -> list[StructureNode]:
    nodes = []
    counts: dict[str, int] = {}
    for label in labels:
        counts[label.room] = counts.get(label.room, 0) + 1
        direction = gltf_vector(label.direction)
        up = gltf_vector(label.up)
        forward = gltf_vector(label.forward)
        matrix = np.array([direction, up, forward], dtype=float).T
        quat = Rotation.from_matrix(matrix).as_quat()
        if quat[3] < 0:
            quat = -quat
        origin = gltf_point(*label.origin)
        nodes.append(
            StructureNode(
                f"label.{label.room}.{counts[label.room]}",
                {
                    "kind": "label",
                    "room": label.room,
                    "placement": label.placement,
                    "origin": origin,
                    "direction": direction,
                    "up": up,
                    "forward": forward,
                    "max_length": rounded(label.max_length, 4),
                    "height": rounded(label.height, 4),
                },
                translation=(origin[0], origin[1], origin[2]),
                rotation=(float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])),
            )
        )
    return nodes


def sensor_position(plan: Plan, placed: PlacedSensor) -> list[float]:
    sensor = placed.sensor
    floor = plan.level(sensor.level).elevation
    x, y, z = sensor.position
    return gltf_point(x, y, floor + z)


def sensor_nodes(plan: Plan, sensors: list[PlacedSensor]) -> list[StructureNode]:
    nodes = []
    for placed in sensors:
        position = sensor_position(plan, placed)
        nodes.append(
            StructureNode(
                f"sensor.{placed.sensor.id}",
                sensor_entry(plan, placed) | {"kind": "sensor"},
                translation=(position[0], position[1], position[2]),
            )
        )
    return nodes


def sensor_entry(plan: Plan, placed: PlacedSensor) -> dict[str, Any]:
    sensor = placed.sensor
    entry: dict[str, Any] = {
        "sensor": sensor.id,
        "name": sensor.name,
        "level": sensor.level,
        "quantities": list(sensor.quantities),
        "outdoor": sensor.outdoor,
        "position": sensor_position(plan, placed),
    }
    if placed.room is not None:
        entry["room"] = placed.room
    if sensor.opening is not None:
        entry["opening"] = sensor.opening
    return entry
