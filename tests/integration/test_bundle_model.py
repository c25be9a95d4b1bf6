"""The typed home of a bundle: read once from a checked bundle.json, the same values as the JSON."""

from __future__ import annotations

import copy
import dataclasses

import pytest

from custom_components.roomcanvas.bundle import load_bundle
from custom_components.roomcanvas.bundle_model import Opening, Room, Sensor, parse_home

from .conftest import EXAMPLE_BUNDLE


def test_the_example_home_reads_as_its_json_says() -> None:
    document = load_bundle(EXAMPLE_BUNDLE).document
    home = parse_home(document)
    assert home.name == document["name"]
    assert home.location.latitude == pytest.approx(document["location"]["latitude"])
    assert home.room_ids == [room["id"] for room in document["rooms"]]
    assert home.sensor_ids == [sensor["sensor"] for sensor in document["sensors"]]
    assert [level.id for level in home.levels] == [level["id"] for level in document["levels"]]
    assert [opening.id for opening in home.openings] == [o["id"] for o in document["openings"]]
    for room, entry in zip(home.rooms, document["rooms"], strict=True):
        assert room.name == entry["name"]
        assert room.outdoor is entry["outdoor"]
        assert room.area_name == (entry.get("ha_area") or entry["name"])
        assert len(room.polygon) == len(entry["polygon"])
    for sensor, entry in zip(home.sensors, document["sensors"], strict=True):
        assert sensor.quantities == tuple(entry["quantities"])
        assert sensor.room == entry.get("room")
        assert sensor.opening == entry.get("opening")
        assert sensor.position == pytest.approx(entry["position"])
    assert home.room(home.rooms[0].id) is home.rooms[0]
    assert home.sensor(home.sensors[-1].id) is home.sensors[-1]
    with pytest.raises(KeyError):
        home.room("no-such-room")
    with pytest.raises(KeyError):
        home.sensor("no-such-sensor")


def test_optional_fields_and_outside_are_none_not_missing() -> None:
    document = copy.deepcopy(load_bundle(EXAMPLE_BUNDLE).document)
    room = document["rooms"][0]
    room.pop("ha_area", None)
    room.pop("group", None)
    sensor = document["sensors"][0]
    for key in ("room", "opening", "level"):
        sensor.pop(key, None)
    document["openings"].append(
        {"id": "door-out", "type": "door", "rooms": [room["id"], None], "u_value": 2}
    )
    home = parse_home(document)
    assert home.rooms[0].ha_area is None and home.rooms[0].group is None
    assert home.rooms[0].area_name == room["name"]
    assert (home.sensors[0].room, home.sensors[0].opening, home.sensors[0].level) == (
        None,
        None,
        None,
    )
    assert home.openings[-1] == Opening("door-out", "door", (room["id"], None), 2.0)


def test_values_are_frozen() -> None:
    home = parse_home(load_bundle(EXAMPLE_BUNDLE).document)
    for value in (home, home.rooms[0], home.sensors[0], home.levels[0], home.location):
        field = dataclasses.fields(value)[0].name
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(value, field, None)
    assert isinstance(home.rooms[0], Room) and isinstance(home.sensors[0], Sensor)
