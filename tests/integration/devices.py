"""Reading the device registry the same way on Home Assistant 2025.4 and 2026.12.

Since 2026.8 a device belongs to one config entry; from 2026.10 identifiers and connections are
looked up within a config entry (``async_get_device`` is deprecated, and an error when called
outside an integration, as tests do).
"""

from __future__ import annotations

from homeassistant.core import HomeAssistant
from homeassistant.helpers import device_registry as dr


def device_by_identifier(
    hass: HomeAssistant, entry_id: str, identifier: tuple[str, str]
) -> dr.DeviceEntry | None:
    """Return the config entry's device with the identifier."""
    registry = dr.async_get(hass)
    if hasattr(registry, "async_get_device_by_identifier"):
        device: dr.DeviceEntry | None = registry.async_get_device_by_identifier(
            identifier, entry_id
        )
        return device
    device = registry.async_get_device(identifiers={identifier})
    return device if device is not None and entry_id in device.config_entries else None


def owners(device: dr.DeviceEntry) -> set[str]:
    """Return the ids of the config entries a device belongs to."""
    if hasattr(device, "config_entry_id"):
        return {device.config_entry_id}
    return set(device.config_entries)
