"""``roomcanvas.configure_reporting``: ZCL reporting of bound ZHA sensors (``zha_reporting.py``)."""

from __future__ import annotations

from typing import Any, cast

import voluptuous as vol
from homeassistant.core import HomeAssistant, ServiceCall, ServiceResponse
from homeassistant.exceptions import ServiceValidationError
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import entity_registry as er

from ..binding_candidates import device_ieee
from ..const import CONF_ZIGBEE, DOMAIN
from ..data import RoomCanvasConfigEntry, loaded_entries
from ..zha_reporting import ReportingSettings, ReportingTarget, async_configure_reporting
from .entry_lookup import ATTR_CONFIG_ENTRY_ID

SERVICE_CONFIGURE_REPORTING = "configure_reporting"

CONFIGURE_REPORTING_SCHEMA = vol.Schema(
    {
        vol.Optional(ATTR_CONFIG_ENTRY_ID): cv.string,
        vol.Optional("min_interval", default=10): vol.All(vol.Coerce(int), vol.Range(0, 65534)),
        vol.Optional("max_interval", default=900): vol.All(vol.Coerce(int), vol.Range(1, 65534)),
        vol.Optional("temperature_change", default=0.1): vol.All(
            vol.Coerce(float), vol.Range(min=0.01, max=10)
        ),
        vol.Optional("humidity_change", default=1.0): vol.All(
            vol.Coerce(float), vol.Range(min=0.01, max=50)
        ),
        vol.Optional("pressure_change", default=1.0): vol.All(
            vol.Coerce(float), vol.Range(min=1, max=100)
        ),
    }
)


def zigbee_application(hass: HomeAssistant) -> Any:
    """Return ZHA's zigpy ControllerApplication; raise ServiceValidationError without ZHA."""
    if "zha" not in hass.config.components:
        raise ServiceValidationError(translation_domain=DOMAIN, translation_key="zha_not_loaded")
    try:
        from homeassistant.components.zha.helpers import get_zha_gateway  # noqa: PLC0415

        return get_zha_gateway(hass).application_controller
    except (ImportError, ValueError, AttributeError) as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN, translation_key="zha_not_loaded"
        ) from err


def reporting_targets(
    hass: HomeAssistant, entries: list[RoomCanvasConfigEntry]
) -> list[ReportingTarget]:
    """Return the ZHA devices bound to the entries, with the quantities RoomCanvas reads."""
    entities = er.async_get(hass)
    devices = dr.async_get(hass)
    found: dict[str, tuple[str, set[str]]] = {}
    for entry in entries:
        remembered: dict[str, str] = dict(entry.options.get(CONF_ZIGBEE, {}))
        for per_quantity in entry.runtime_data.runtime.bindings.values():
            for quantity, entity_id in per_quantity.items():
                registered = entities.async_get(entity_id)
                device = (
                    devices.async_get(registered.device_id)
                    if registered is not None and registered.device_id
                    else None
                )
                ieee = device_ieee(device) if registered and registered.platform == "zha" else None
                ieee = ieee or remembered.get(entity_id)
                if ieee is None:
                    continue
                name = (device.name_by_user or device.name) if device else entity_id
                found.setdefault(ieee, (name or ieee, set()))[1].add(quantity)
    return [
        ReportingTarget(ieee, name, frozenset(quantities))
        for ieee, (name, quantities) in sorted(found.items())
    ]


async def async_handle_configure_reporting(call: ServiceCall) -> ServiceResponse:
    """Set ZCL reporting on every bound ZHA sensor; answer per device what succeeded."""
    hass = call.hass
    entry_id = call.data.get(ATTR_CONFIG_ENTRY_ID)
    entries = [e for e in loaded_entries(hass) if entry_id in (None, e.entry_id)]
    if not entries:
        raise ServiceValidationError(translation_domain=DOMAIN, translation_key="no_entry")
    application = zigbee_application(hass)
    try:
        settings = ReportingSettings(
            min_interval=call.data["min_interval"],
            max_interval=call.data["max_interval"],
            temperature_change=call.data["temperature_change"],
            humidity_change=call.data["humidity_change"],
            pressure_change=call.data["pressure_change"],
        )
    except ValueError as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="invalid_reporting",
            translation_placeholders={"detail": str(err)},
        ) from err
    targets = reporting_targets(hass, entries)
    results = await async_configure_reporting(application, targets, settings)
    return cast(ServiceResponse, {"devices": results})
