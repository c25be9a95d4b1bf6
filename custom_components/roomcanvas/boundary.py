"""Windows as boundaries of a room's air, not as outdoor sensors.

Plain logic without Home Assistant, the one rule the room entities, the card's views, the bubble
and history playback all follow (the card runs the same formulas, checked against the shared
vectors in ``tests/vectors/boundaries.json``).

Every opening between an indoor room and outside (``null`` or an outdoor room such as a balcony)
is part of the room's boundary. What it adds to the room's field, as one more IDW source at the
geodesic distance of the bundle's ``outside`` field, depends on whether it is open:

- **closed** (its contact says so, or it has no contact): the temperature of the glass' inner
  surface, ``T_si = T_i - U · R_si · (T_i - T_e)``, from the room's air ``T_i``, the outdoor
  temperature ``T_e``, the opening's thermal transmittance ``U`` (W/m²K: ``u_value`` in the plan,
  by default 1.1 for a window, double glazing, and 1.8 for an exterior door) and the inner
  surface resistance ``R_si`` = 0.13 m²K/W (EN ISO 6946). A room with several closed openings
  takes their area-weighted mean. Glass is a surface, not a mass of air: its weight is
  ``CLOSED_GAIN`` times that of a sensor at the same distance, so it shapes the air along the
  glass and leaves the rest of the room to the sensors. Humidity does not pass closed glass: no
  source.
- **open** (any of the room's opening contacts says so, or it is a passage without a door):
  outdoor air, at a sensor's weight, for every quantity.

The room's air ``T_i`` is the room's own value, which itself depends on its boundary: the boundary
is an affine function of it (``b = slope · T_i + offset``), so the room value is solved in closed
form (see ``room_values.RoomAggregator``). The card gets the solved boundary value.

Outdoor sensors (on a balcony) reach the outdoor rooms only, like the outdoor value, which is the
outdoor rooms' "boundary" everywhere (slope 0, gain 1); indoor sensors reach the indoor rooms
only: closed glass and doors are the boundary between the two.

A room's air mixes within the room far more than through its doors, so a sensor of another room
weighs ``OTHER_ROOM_GAIN`` (one half) of a sensor of the room itself at the same geodesic
distance (``source_gain``); off every room (in the walls, under the floors) every sensor that
reaches there weighs in full. ``benchmarks/window_boundary.py`` shows how the half was chosen.

The paper's own rule (``RULE_OUTDOOR``): the outdoor value at every opening, at a sensor's weight,
open or closed, and outdoor sensors reach every room.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Final

#: Inner surface resistance, m²K/W (EN ISO 6946, horizontal heat flow).
R_SI: Final = 0.13
#: Thermal transmittance (W/m²K) of an opening without ``u_value``, by type.
DEFAULT_U_VALUES: Final = {"window": 1.1, "door": 1.8}
#: How much a closed opening's glass weighs against a sensor at the same distance.
CLOSED_GAIN: Final = 0.02
#: How much a sensor of another room weighs against one of the room itself at the same distance.
OTHER_ROOM_GAIN: Final = 0.5

RULE_BOUNDARY: Final = "boundary"
RULE_OUTDOOR: Final = "outdoor"
RULES: Final = (RULE_BOUNDARY, RULE_OUTDOOR)

TEMPERATURE: Final = "temperature"


@dataclass(frozen=True, slots=True)
class ExteriorOpening:
    """An opening between an indoor room and outside."""

    id: str
    room: str
    type: str
    area: float
    u_value: float

    @property
    def always_open(self) -> bool:
        """A passage has no door or glass to close."""
        return self.type == "passage"


def exterior_openings(document: Mapping[str, Any]) -> dict[str, list[ExteriorOpening]]:
    """The bundle's openings to outside, by the indoor room they belong to."""
    outdoor_rooms = {r["id"] for r in document["rooms"] if r.get("outdoor")}
    result: dict[str, list[ExteriorOpening]] = {}
    for opening in document.get("openings", []):
        sides = list(opening["rooms"])
        indoor = [r for r in sides if r is not None and r not in outdoor_rooms]
        outside = [r for r in sides if r is None or r in outdoor_rooms]
        if len(indoor) != 1 or len(outside) != 1:
            continue
        kind = str(opening["type"])
        u_value = opening.get("u_value")
        if u_value is None:
            u_value = DEFAULT_U_VALUES.get(kind, DEFAULT_U_VALUES["window"])
        area = float(opening.get("width", 1.0)) * float(opening.get("height", 1.0))
        result.setdefault(indoor[0], []).append(
            ExteriorOpening(str(opening["id"]), indoor[0], kind, max(area, 1e-6), float(u_value))
        )
    return result


def source_gain(
    rule: str,
    room: str | None,
    room_outdoor: bool,
    sensor_room: str | None,
    sensor_outdoor: bool,
) -> float:
    """A sensor's weight gain in a room (``None``: off every room); 0 where it does not reach.

    The paper's rule: 1 everywhere. Otherwise indoor sensors reach indoor rooms and the voxels
    off every room, outdoor sensors outdoor rooms only; a sensor placed in a room weighs
    ``OTHER_ROOM_GAIN`` in every other room.
    """
    if rule == RULE_OUTDOOR:
        return 1.0
    if room is None:
        return 0.0 if sensor_outdoor else 1.0
    if room_outdoor != sensor_outdoor:
        return 0.0
    if sensor_room is not None and sensor_room != room:
        return OTHER_ROOM_GAIN
    return 1.0


def glass_temperature(air: float, outdoor: float, u_value: float, r_si: float = R_SI) -> float:
    """The inner surface temperature of a closed opening (°C, or any affine unit)."""
    return air - u_value * r_si * (air - outdoor)


@dataclass(frozen=True, slots=True)
class Boundary:
    """What a room's openings add to its field: ``slope · air + offset`` at weight ``gain``.

    ``None`` as a whole (see ``room_boundary``) means the room's openings add nothing.
    """

    slope: float
    offset: float
    gain: float
    #: True when open air comes in, False behind closed glass.
    open: bool

    def value(self, air: float) -> float:
        """The boundary's value for the room's air value."""
        return self.slope * air + self.offset


def room_is_open(openings: list[ExteriorOpening], open_states: Mapping[str, bool | None]) -> bool:
    """Whether any of a room's openings lets outdoor air in (unknown counts as closed)."""
    return any(o.always_open or open_states.get(o.id) is True for o in openings)


def room_boundary(
    quantity: str,
    openings: list[ExteriorOpening],
    open_states: Mapping[str, bool | None],
    outdoor: float | None,
    rule: str = RULE_BOUNDARY,
) -> Boundary | None:
    """A room's boundary for one quantity, or None when its openings add nothing.

    ``open_states`` maps opening ids to True (open), False (closed) or None (unknown: closed).
    """
    if not openings or outdoor is None or not math.isfinite(outdoor):
        return None
    if rule == RULE_OUTDOOR or room_is_open(openings, open_states):
        return Boundary(0.0, outdoor, 1.0, True)
    if quantity != TEMPERATURE:
        return None
    area = sum(o.area for o in openings)
    k = sum(o.area * o.u_value for o in openings) / area * R_SI
    return Boundary(1.0 - k, k * outdoor, CLOSED_GAIN, False)


def outdoor_boundary(outdoor: float | None) -> Boundary | None:
    """An outdoor room's (or, under the paper's rule, every room's) boundary: outdoor air."""
    if outdoor is None or not math.isfinite(outdoor):
        return None
    return Boundary(0.0, outdoor, 1.0, True)


def opening_values(
    quantity: str,
    openings: list[ExteriorOpening],
    open_states: Mapping[str, bool | None],
    air: float | None,
    outdoor: float | None,
    *,
    rule: str = RULE_BOUNDARY,
) -> dict[str, float | None]:
    """Each opening's own value: outdoor air when open (or by the paper's rule), else its glass."""
    values: dict[str, float | None] = {}
    for opening in openings:
        if outdoor is None:
            values[opening.id] = None
        elif rule == RULE_OUTDOOR or opening.always_open or open_states.get(opening.id) is True:
            values[opening.id] = outdoor
        elif quantity != TEMPERATURE or air is None:
            values[opening.id] = None
        else:
            values[opening.id] = glass_temperature(air, outdoor, opening.u_value)
    return values
