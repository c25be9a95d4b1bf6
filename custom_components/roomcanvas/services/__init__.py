"""Actions of RoomCanvas, one module each.

``roomcanvas.configure_reporting`` (``configure_reporting.py``: ZCL reporting of bound ZHA
sensors), ``roomcanvas.query`` (``query.py``: the climate history), ``roomcanvas.calibrate`` and
``roomcanvas.cancel_calibration`` (``calibrate.py``: a co-location calibration).
"""

from __future__ import annotations

from homeassistant.core import HomeAssistant, SupportsResponse

from ..const import DOMAIN
from .calibrate import (
    CALIBRATE_SCHEMA,
    CANCEL_CALIBRATION_SCHEMA,
    SERVICE_CALIBRATE,
    SERVICE_CANCEL_CALIBRATION,
    async_handle_calibrate,
    async_handle_cancel_calibration,
)
from .configure_reporting import (
    CONFIGURE_REPORTING_SCHEMA,
    SERVICE_CONFIGURE_REPORTING,
    async_handle_configure_reporting,
)
from .query import QUERY_SCHEMA, SERVICE_QUERY, async_handle_query

__all__ = [
    "CALIBRATE_SCHEMA",
    "CANCEL_CALIBRATION_SCHEMA",
    "CONFIGURE_REPORTING_SCHEMA",
    "QUERY_SCHEMA",
    "SERVICE_CALIBRATE",
    "SERVICE_CANCEL_CALIBRATION",
    "SERVICE_CONFIGURE_REPORTING",
    "SERVICE_QUERY",
    "async_register_services",
]


def async_register_services(hass: HomeAssistant) -> None:
    """Register the actions (once per Home Assistant run)."""
    hass.services.async_register(
        DOMAIN,
        SERVICE_QUERY,
        async_handle_query,
        schema=QUERY_SCHEMA,
        supports_response=SupportsResponse.ONLY,
    )
    hass.services.async_register(
        DOMAIN,
        SERVICE_CONFIGURE_REPORTING,
        async_handle_configure_reporting,
        schema=CONFIGURE_REPORTING_SCHEMA,
        supports_response=SupportsResponse.ONLY,
    )
    hass.services.async_register(
        DOMAIN,
        SERVICE_CALIBRATE,
        async_handle_calibrate,
        schema=CALIBRATE_SCHEMA,
        supports_response=SupportsResponse.OPTIONAL,
    )
    hass.services.async_register(
        DOMAIN,
        SERVICE_CANCEL_CALIBRATION,
        async_handle_cancel_calibration,
        schema=CANCEL_CALIBRATION_SCHEMA,
    )
