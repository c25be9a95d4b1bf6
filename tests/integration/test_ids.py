"""Unique ids and device identifiers: built and read back in one place."""

from __future__ import annotations

import pytest

from custom_components.roomcanvas import ids


@pytest.mark.parametrize("home", ["example", "custom:flat", "custom:homes/flat:2026"])
def test_every_entity_id_reads_back_as_what_it_was_built_from(home: str) -> None:
    assert ids.parse_unique_id(ids.room_unique_id(home, "kitchen", "temperature")) == (
        ids.EntityId("room", "kitchen", "temperature")
    )
    assert ids.parse_unique_id(ids.room_unique_id(home, "kitchen", ids.WINDOW)) == (
        ids.EntityId("room", "kitchen", "window")
    )
    assert ids.parse_unique_id(ids.outside_unique_id(home, "humidity")) == (
        ids.EntityId("outside", "outside", "humidity")
    )
    assert ids.parse_unique_id(ids.simulated_unique_id(home, "s_kitchen", "pressure")) == (
        ids.EntityId("simulated", "s_kitchen", "pressure")
    )


def test_ids_keep_their_stored_form() -> None:
    """Entity and device registries hold these strings: they never change."""
    assert ids.room_unique_id("custom:flat", "bed", "humidity") == "custom:flat:bed:humidity"
    assert ids.outside_unique_id("example", "temperature") == "example:outside:temperature"
    assert ids.simulated_unique_id("example", "s1", "contact") == "example:simulated:s1:contact"
    assert ids.home_device_id("custom:flat") == "custom:flat"
    assert ids.room_device_id("custom:flat", "bed") == "custom:flat:bed"
    assert ids.simulation_device_id("example") == "example:simulated"
    assert ids.home_key(None, "0123abcd") == "0123abcd"
    assert ids.home_key("example", "0123abcd") == "example"


def test_entry_unique_id_is_one_per_bundle() -> None:
    assert ids.entry_unique_id("example", None) == "example"
    assert ids.entry_unique_id("custom", " /flat/ ") == "custom:flat"
    assert ids.entry_unique_id("custom", "homes/flat") == "custom:homes/flat"


@pytest.mark.parametrize("unique_id", ["", "flat", "flat:", ":x"])
def test_ids_of_others_are_not_read_as_ours(unique_id: str) -> None:
    assert ids.parse_unique_id(unique_id) is None
