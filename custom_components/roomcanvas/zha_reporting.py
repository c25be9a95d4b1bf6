"""Make ZigBee sensors report often enough for a live picture, through ZHA's zigpy application.

Many ZigBee sensors report a temperature only on a 0.5 K change or once an hour. This module sets
the ZCL attribute reporting (minimum and maximum interval, reportable change) of the measurement
clusters of chosen devices and says, per device and quantity, what the device answered.

zigpy arrives with ZHA; it is imported here lazily and only its stable device/cluster API is used
(``get_device``, ``endpoints``, ``in_clusters``, ``Cluster.configure_reporting``), so the
integration never pins a zigpy version of its own.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, Final

#: Measurement cluster, its measured-value attribute, and ZCL units per user unit
#: (0.01 °C per K, 0.01 % per %, 0.1 kPa = 1 hPa per hPa).
MEASUREMENT_CLUSTERS: Final[dict[str, tuple[int, int, float]]] = {
    "temperature": (0x0402, 0x0000, 100.0),
    "humidity": (0x0405, 0x0000, 100.0),
    "pressure": (0x0403, 0x0000, 1.0),
}
#: ZCL limits: intervals are 16-bit seconds; 0xFFFF as maximum interval turns reporting off.
MAX_INTERVAL_LIMIT: Final = 0xFFFE


@dataclass(frozen=True, slots=True)
class ReportingSettings:
    """How often a sensor should report: seconds, and changes in °C (K), % and hPa."""

    min_interval: int = 10
    max_interval: int = 900
    temperature_change: float = 0.1
    humidity_change: float = 1.0
    pressure_change: float = 1.0

    def __post_init__(self) -> None:
        """Refuse settings a ZigBee device cannot take."""
        if not 0 <= self.min_interval <= MAX_INTERVAL_LIMIT:
            raise ValueError(f"min_interval must be 0 to {MAX_INTERVAL_LIMIT} seconds")
        if not 1 <= self.max_interval <= MAX_INTERVAL_LIMIT:
            raise ValueError(f"max_interval must be 1 to {MAX_INTERVAL_LIMIT} seconds")
        if self.max_interval < self.min_interval:
            raise ValueError("max_interval must not be shorter than min_interval")
        for name in ("temperature_change", "humidity_change", "pressure_change"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be greater than 0")

    def reportable_change(self, quantity: str) -> int:
        """Return the reportable change of a quantity in the cluster's own units (at least 1)."""
        change = {
            "temperature": self.temperature_change,
            "humidity": self.humidity_change,
            "pressure": self.pressure_change,
        }[quantity]
        return max(1, round(change * MEASUREMENT_CLUSTERS[quantity][2]))


@dataclass(frozen=True, slots=True)
class ReportingTarget:
    """A ZigBee device, by IEEE address, and the quantities of it that RoomCanvas uses."""

    ieee: str
    name: str
    quantities: frozenset[str]


def _status_name(status: Any) -> str:
    name = getattr(status, "name", None)
    return str(name if name is not None else status).lower()


def _statuses(response: Any, attribute: int) -> str:
    """Return the status for ``attribute`` in a Configure Reporting answer, lower case.

    zigpy >= 0.92 answers ``{ZCLAttributeDef: Status}``, one status per requested attribute;
    older zigpy returns the device's ``Configure_Reporting_rsp`` (a list of status records).
    """
    if isinstance(response, Mapping):
        for definition, status in response.items():
            if getattr(definition, "id", definition) == attribute:
                return _status_name(status)
        return "no_answer"
    records: Any = response[0] if isinstance(response, list | tuple) else response
    if not isinstance(records, list | tuple):
        records = getattr(response, "status_records", [])
    if len(records) == 1 and _status_name(records[0].status) == "success":
        # A single SUCCESS record without an attribute id means all attributes succeeded.
        return "success"
    for record in records:
        if getattr(record, "attrid", None) == attribute:
            return _status_name(record.status)
    return "no_answer"


def _eui64(ieee: str) -> Any:
    from zigpy.types import EUI64  # noqa: PLC0415 - zigpy arrives with ZHA

    return EUI64.convert(ieee)


async def async_configure_reporting(
    application: Any,
    targets: Iterable[ReportingTarget],
    settings: ReportingSettings,
) -> dict[str, dict[str, Any]]:
    """Configure reporting on each target device; return what happened, keyed by IEEE address.

    ``application`` is ZHA's zigpy ``ControllerApplication``. Each device's answer holds its
    name and, per quantity, ``"success"``, the ZCL status the device gave (for example
    ``"unsupported_attribute"``), ``"no_cluster"`` when the device has no such measurement, or
    ``"error: …"`` when the request failed (a sleeping device that did not answer in time).
    """
    results: dict[str, dict[str, Any]] = {}
    for target in targets:
        outcome: dict[str, Any] = {"name": target.name, "quantities": {}}
        results[target.ieee] = outcome
        try:
            device = application.get_device(ieee=_eui64(target.ieee))
        except (KeyError, ValueError):
            outcome["error"] = "not_in_network"
            continue
        for quantity in sorted(target.quantities & MEASUREMENT_CLUSTERS.keys()):
            cluster_id, attribute, _unit = MEASUREMENT_CLUSTERS[quantity]
            cluster = _find_cluster(device.endpoints, cluster_id)
            if cluster is None:
                outcome["quantities"][quantity] = "no_cluster"
                continue
            try:
                response = await cluster.configure_reporting(
                    attribute,
                    settings.min_interval,
                    settings.max_interval,
                    settings.reportable_change(quantity),
                )
            except (TimeoutError, OSError, RuntimeError) as err:
                outcome["quantities"][quantity] = f"error: {str(err) or type(err).__name__}"
                continue
            outcome["quantities"][quantity] = _statuses(response, attribute)
    return results


def _find_cluster(endpoints: Mapping[int, Any], cluster_id: int) -> Any:
    for endpoint_id in sorted(endpoints):
        if endpoint_id == 0:  # ZDO
            continue
        cluster = getattr(endpoints[endpoint_id], "in_clusters", {}).get(cluster_id)
        if cluster is not None:
            return cluster
    return None
