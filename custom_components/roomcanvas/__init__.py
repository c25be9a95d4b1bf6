"""RoomCanvas: the climate of a home in 3D, inside Home Assistant."""

from __future__ import annotations

import logging
from pathlib import Path

from homeassistant.const import Platform
from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ConfigEntryError, ConfigEntryNotReady
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers import device_registry as dr
from homeassistant.helpers import issue_registry as ir
from homeassistant.helpers.typing import ConfigType
from homeassistant.util.hass_dict import HassKey

from . import ids
from .boundary import RULE_BOUNDARY
from .bundle import Bundle, BundleError, load_checked
from .bundle_location import BundleLocationError, resolve_bundle_dir
from .bundle_model import parse_home
from .card_resource import (
    async_ensure_card_resource,
    async_register_card_static_path,
    async_remove_card_resource,
    card_url,
    card_version,
)
from .const import CONF_BUNDLE_PATH, CONF_HOME, DOMAIN
from .data import HomeOptions, RoomCanvasConfigEntry, RoomCanvasData
from .distance_fields import DistanceFields
from .entity import home_device_fields, home_key, our_entity_id, room_entity_ids
from .maintenance import (
    async_follow_renames,
    async_watch_missing,
    missing_issue_id,
    refind_zigbee_bindings,
)
from .room_values import RoomAggregator
from .runtime import HomeRuntime
from .services import async_register_services
from .simulation.backfill import async_backfill
from .simulation.sensors import SimulatedHome
from .sources import MEASURED_QUANTITIES
from .views import BundleFileView
from .websocket import async_register_websocket_commands

_LOGGER = logging.getLogger(__name__)

CONFIG_SCHEMA = cv.config_entry_only_config_schema(DOMAIN)
PLATFORMS = [Platform.BINARY_SENSOR, Platform.SENSOR]

_SET_UP: HassKey[bool] = HassKey(f"{DOMAIN}_set_up")


def bundle_issue_id(entry: RoomCanvasConfigEntry) -> str:
    """Return the id of the entry's repair issue for a bundle that cannot be used (one per
    entry, replaced at each failed set-up, removed when the bundle is found sound)."""
    return f"bundle_{entry.entry_id}"


async def async_setup(hass: HomeAssistant, config: ConfigType) -> bool:
    """Serve the card, the bundle files and the websocket commands; homes come from entries."""
    if not hass.data.get(_SET_UP):
        await async_register_card_static_path(hass)
        hass.http.register_view(BundleFileView())
        async_register_websocket_commands(hass)
        async_register_services(hass)
        hass.data[_SET_UP] = True
    return True


async def async_setup_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Set up a RoomCanvas home from a config entry.

    A bundle that cannot be found (it may come back: a network share) retries the set-up; one
    that cannot be used fails it, and one repair issue names the file and the fault (the bundle
    passed the checks when the entry was made: it changed since, or is checked more strictly
    now). Either way the entry shows the translated reason, and Configure (the options flow) or
    Reconfigure can point the home at another bundle.
    """
    try:
        bundle_dir = await hass.async_add_executor_job(
            resolve_bundle_dir,
            Path(hass.config.config_dir),
            entry.data[CONF_HOME],
            entry.data.get(CONF_BUNDLE_PATH),
        )
    except BundleLocationError as err:
        ir.async_delete_issue(hass, DOMAIN, bundle_issue_id(entry))
        raise ConfigEntryNotReady(
            translation_domain=DOMAIN,
            translation_key="bundle_unavailable",
            translation_placeholders={"detail": err.detail},
        ) from err
    try:
        bundle, fields = await hass.async_add_executor_job(load_checked, bundle_dir)
    except BundleError as err:
        _raise_bundle_issue(hass, entry, err)
        raise ConfigEntryError(
            translation_domain=DOMAIN,
            translation_key="bundle_invalid",
            translation_placeholders={"detail": str(err)},
        ) from err
    ir.async_delete_issue(hass, DOMAIN, bundle_issue_id(entry))
    if (repaired := refind_zigbee_bindings(hass, dict(entry.options))) is not None:
        # No reload: the new options are used right away.
        hass.config_entries.async_update_entry(entry, options=repaired)
    options = HomeOptions.from_options(entry.options)
    home = parse_home(bundle.document)
    aggregators = await hass.async_add_executor_job(
        build_aggregators, bundle, fields, options.idw_power, options.window_rule
    )
    runtime = HomeRuntime(
        hass,
        bundle=bundle,
        bindings=options.bindings,
        outdoor_sources=options.outdoor,
        stale_after=options.stale_after,
        aggregators=aggregators,
        calibration=options.calibration,
        config_entry=entry,
        home=home,
        coalesce=options.coalesce_seconds,
    )
    simulation: SimulatedHome | None = None
    if options.simulated:
        simulation = SimulatedHome(hass, bundle, hass.config.time_zone, entry, home)
        await simulation.async_start()
        entry.async_on_unload(simulation.async_stop)
    entry.runtime_data = RoomCanvasData(
        bundle=bundle, home=home, runtime=runtime, options=options, simulation=simulation
    )
    _remove_stale_devices(hass, entry)
    # The home's device first: room and simulated devices are attached to it.
    home_device = dr.async_get(hass).async_get_or_create(
        config_entry_id=entry.entry_id, **home_device_fields(entry)
    )
    entry.runtime_data.home_device_id = home_device.id
    await hass.config_entries.async_forward_entry_setups(entry, PLATFORMS)
    if simulation is not None:
        runtime.bindings = simulated_bindings(hass, entry)
    runtime.async_start()
    if simulation is not None:
        entry.async_create_background_task(
            hass,
            async_backfill(
                hass,
                bundle,
                {
                    (sid, quantity): entity_id
                    for sid, per in runtime.bindings.items()
                    for quantity, entity_id in per.items()
                    if quantity != "contact"
                },
                room_mean_entities(hass, entry),
                aggregators["temperature"],
            ),
            name="roomcanvas simulated history",
        )
    entry.async_on_unload(runtime.async_stop)
    entry.async_on_unload(async_follow_renames(hass, entry))
    entry.async_on_unload(async_watch_missing(hass, entry))
    await _async_register_card(hass)
    return True


def simulated_bindings(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry
) -> dict[str, dict[str, str]]:
    """Bind every bundle sensor to its simulated entities."""
    home = home_key(entry)
    bindings: dict[str, dict[str, str]] = {}
    for sensor in entry.runtime_data.home.sensors:
        for quantity in sensor.quantities:
            platform = "binary_sensor" if quantity == "contact" else "sensor"
            entity_id = our_entity_id(
                hass, platform, ids.simulated_unique_id(home, sensor.id, quantity)
            )
            if entity_id is not None:
                bindings.setdefault(sensor.id, {})[quantity] = entity_id
    return bindings


def room_mean_entities(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry
) -> dict[tuple[str, str], str]:
    """Return the room mean entities by (room id, quantity)."""
    keys = (("sensor", "temperature"), ("sensor", "humidity"))
    return {
        (room_id, quantity): entity_id
        for room_id, per in room_entity_ids(hass, entry, keys).items()
        for quantity, entity_id in per.items()
    }


def build_aggregators(
    bundle: Bundle, fields: DistanceFields | None, power: float, rule: str = RULE_BOUNDARY
) -> dict[str, RoomAggregator]:
    """Prepare the room values from the bundle's decoded distance fields, if any (blocking)."""
    aggregator = RoomAggregator(bundle.document, fields, power, rule)
    # The weights depend only on geometry: every quantity shares them.
    return dict.fromkeys(MEASURED_QUANTITIES, aggregator)


def _remove_stale_devices(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> None:
    """Take this entry off the devices of rooms that a rebuilt bundle no longer has.

    A device of this entry alone is removed. Before Home Assistant 2026.8 a device could belong
    to several config entries: one that others share only loses this entry, as before.
    """
    home = home_key(entry)
    wanted = {(DOMAIN, ids.home_device_id(home)), (DOMAIN, ids.simulation_device_id(home))} | {
        (DOMAIN, ids.room_device_id(home, room_id)) for room_id in entry.runtime_data.home.room_ids
    }
    registry = dr.async_get(hass)
    for device in dr.async_entries_for_config_entry(registry, entry.entry_id):
        if device.identifiers & wanted:
            continue
        if hasattr(device, "config_entry_id") or device.config_entries == {entry.entry_id}:
            registry.async_remove_device(device.id)
        else:
            registry.async_update_device(device.id, remove_config_entry_id=entry.entry_id)


async def async_remove_config_entry_device(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, device: dr.DeviceEntry
) -> bool:
    """Allow removing a device only when its room is gone from the bundle."""
    home = home_key(entry)
    kept = {ids.room_device_id(home, room_id) for room_id in entry.runtime_data.home.room_ids}
    kept.add(ids.home_device_id(home))
    return not any(domain == DOMAIN and key in kept for domain, key in device.identifiers)


def _raise_bundle_issue(
    hass: HomeAssistant, entry: RoomCanvasConfigEntry, err: BundleError
) -> None:
    """File (or replace) the entry's one repair issue for its bundle's fault."""
    ir.async_create_issue(
        hass,
        DOMAIN,
        bundle_issue_id(entry),
        is_fixable=False,
        is_persistent=False,
        severity=ir.IssueSeverity.ERROR,
        translation_key="bundle_invalid",
        translation_placeholders={"title": entry.title, "file": str(err.file), "detail": str(err)},
    )


async def _async_register_card(hass: HomeAssistant) -> None:
    try:
        version = await hass.async_add_executor_job(card_version)
    except OSError:
        _LOGGER.exception("The card's JavaScript is missing from the integration; reinstall it")
        return
    await async_ensure_card_resource(hass, card_url(version))


async def async_unload_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> bool:
    """Unload a RoomCanvas config entry."""
    return await hass.config_entries.async_unload_platforms(entry, PLATFORMS)


async def async_remove_entry(hass: HomeAssistant, entry: RoomCanvasConfigEntry) -> None:
    """Remove the entry's repair issues, and the card's resource with the last entry."""
    ir.async_delete_issue(hass, DOMAIN, bundle_issue_id(entry))
    ir.async_delete_issue(hass, DOMAIN, missing_issue_id(entry))
    others = [e for e in hass.config_entries.async_entries(DOMAIN) if e.entry_id != entry.entry_id]
    if not others:
        await async_remove_card_resource(hass)
