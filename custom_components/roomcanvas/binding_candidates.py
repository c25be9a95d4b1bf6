"""Finding the entities that can be bound to a bundle's sensors, ZigBee (ZHA) devices first."""

from __future__ import annotations

from homeassistant.components.binary_sensor import BinarySensorDeviceClass
from homeassistant.components.sensor import SensorDeviceClass
from homeassistant.const import ATTR_DEVICE_CLASS
from homeassistant.core import HomeAssistant
from homeassistant.helpers import area_registry as ar
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er

from .bindings import Candidate, order_candidates
from .const import DOMAIN

#: Device classes of each quantity RoomCanvas reads.
QUANTITY_DEVICE_CLASSES: dict[str, tuple[str, set[str]]] = {
    "temperature": ("sensor", {SensorDeviceClass.TEMPERATURE}),
    "humidity": ("sensor", {SensorDeviceClass.HUMIDITY}),
    "pressure": ("sensor", {SensorDeviceClass.PRESSURE, SensorDeviceClass.ATMOSPHERIC_PRESSURE}),
    "contact": (
        "binary_sensor",
        {
            BinarySensorDeviceClass.WINDOW,
            BinarySensorDeviceClass.DOOR,
            BinarySensorDeviceClass.OPENING,
        },
    ),
}
ZIGBEE_CONNECTION = "zigbee"


def _quantity_of(domain: str, device_class: str | None) -> str | None:
    for quantity, (wanted_domain, classes) in QUANTITY_DEVICE_CLASSES.items():
        if domain == wanted_domain and device_class in classes:
            return quantity
    return None


def device_ieee(device: dr.DeviceEntry | None) -> str | None:
    """Return a ZHA device's IEEE address from its connections."""
    if device is None:
        return None
    for kind, value in device.connections:
        if kind == ZIGBEE_CONNECTION:
            return value
    return None


def find_candidates(hass: HomeAssistant) -> list[Candidate]:
    """Return every entity that measures a quantity RoomCanvas reads, ZigBee devices first.

    Our own room entities are left out (a room mean must not feed itself).
    """
    entities = er.async_get(hass)
    devices = dr.async_get(hass)
    areas = ar.async_get(hass)
    found: list[Candidate] = []
    for state in hass.states.async_all(("sensor", "binary_sensor")):
        entry = entities.async_get(state.entity_id)
        if entry is not None and entry.platform == DOMAIN:
            continue
        device_class = state.attributes.get(ATTR_DEVICE_CLASS)
        if entry is not None:
            device_class = entry.device_class or entry.original_device_class or device_class
        quantity = _quantity_of(state.domain, device_class)
        if quantity is None:
            continue
        device = devices.async_get(entry.device_id) if entry and entry.device_id else None
        area_id = (entry.area_id if entry else None) or (device.area_id if device else None)
        area = areas.async_get_area(area_id) if area_id else None
        found.append(
            Candidate(
                entity_id=state.entity_id,
                quantity=quantity,
                area=area.name if area else None,
                device_name=(device.name_by_user or device.name) if device else state.name,
                platform=entry.platform if entry else None,
                ieee=device_ieee(device) if entry and entry.platform == "zha" else None,
            )
        )
    return order_candidates(found)


def _zigbee_device(hass: HomeAssistant, ieee: str) -> dr.DeviceEntry | None:
    """Return ZHA's device with the IEEE address."""
    devices = dr.async_get(hass)
    connection = (ZIGBEE_CONNECTION, ieee)
    if not hasattr(devices, "async_get_device_by_connection"):
        # Before Home Assistant 2026.10 connections were unique across config entries.
        return devices.async_get_device(connections={connection})
    # Since then a connection is unique within a config entry: look in ZHA's.
    for zha in hass.config_entries.async_entries("zha"):
        device: dr.DeviceEntry | None = devices.async_get_device_by_connection(
            connection, zha.entry_id
        )
        if device is not None:
            return device
    return None


def find_zigbee_entity(hass: HomeAssistant, ieee: str, quantity: str) -> str | None:
    """Return the entity of a ZHA device (by IEEE address) that measures ``quantity``."""
    device = _zigbee_device(hass, ieee)
    if device is None:
        return None
    domain, classes = QUANTITY_DEVICE_CLASSES[quantity]
    for entry in er.async_entries_for_device(er.async_get(hass), device.id):
        device_class = entry.device_class or entry.original_device_class
        if entry.domain == domain and device_class in classes and not entry.disabled:
            return entry.entity_id
    return None
