"""What every action of RoomCanvas shares: the entry field and finding the entry it names."""

from __future__ import annotations

from homeassistant.core import HomeAssistant
from homeassistant.exceptions import ServiceValidationError

from ..const import DOMAIN
from ..data import EntryLookupError, RoomCanvasConfigEntry, loaded_entry

ATTR_CONFIG_ENTRY_ID = "config_entry_id"


def service_entry(hass: HomeAssistant, entry_id: str | None) -> RoomCanvasConfigEntry:
    """Return the loaded entry an action names (or the only one); raise ServiceValidationError."""
    try:
        return loaded_entry(hass, entry_id)
    except EntryLookupError as err:
        raise ServiceValidationError(
            translation_domain=DOMAIN,
            translation_key="ambiguous_entry" if err.key == "ambiguous_entry" else "no_entry",
        ) from err
