"""A week of history for the example home's simulated sensors, from the first start on.

When the example home starts with simulated sensors and the recorder has no statistics for them
yet, the thermal model is run over the past week (in the background, on the executor) and its
hourly means, minimums and maximums are imported as long-term statistics for every simulated
entity and every room mean entity, so the card's time bar and history graphs show a real week on
a new install. Nothing is imported twice.
"""

from __future__ import annotations

import logging
from collections import defaultdict
from datetime import datetime, timedelta
from functools import partial
from typing import Any

from homeassistant.components.recorder.models import StatisticMeanType, StatisticMetaData
from homeassistant.components.recorder.statistics import (
    async_import_statistics,
    get_metadata,
)
from homeassistant.const import PERCENTAGE, UnitOfPressure, UnitOfTemperature
from homeassistant.core import HomeAssistant
from homeassistant.helpers.recorder import get_instance
from homeassistant.util import dt as dt_util

from ..bundle import Bundle
from ..room_values import RoomAggregator
from .sensors import SimulatedHome
from .thermal_model import STEP_SECONDS

_LOGGER = logging.getLogger(__name__)

HISTORY = timedelta(days=7)
#: Room values are sampled every this many model steps (minutes) for the hourly statistics.
ROOM_SAMPLE_STEPS = 10
UNITS = {
    "temperature": UnitOfTemperature.CELSIUS,
    "humidity": PERCENTAGE,
    "pressure": UnitOfPressure.HPA,
}

type Samples = dict[str, dict[datetime, list[float]]]


def simulate_week(
    simulation: SimulatedHome,
    sensor_entities: dict[tuple[str, str], str],
    room_entities: dict[tuple[str, str], str],
    aggregator: RoomAggregator,
    end: datetime,
) -> Samples:
    """Run the model over the week before ``end`` (blocking); return values per entity and hour.

    ``sensor_entities`` maps (bundle sensor id, quantity) and ``room_entities`` (room id,
    quantity) to entity ids. The simulation's state is left at ``end``.
    """
    model = simulation.model
    start = end - HISTORY
    state = model.initial_state(start - timedelta(hours=12))
    state = model.run(state, start)
    simulation.data = state
    sensors = {s.id: s for s in simulation.home.sensors}
    outdoor_ids = [sid for sid, s in sensors.items() if s.outdoor]
    samples: Samples = defaultdict(lambda: defaultdict(list))
    steps = int((end - start).total_seconds() // STEP_SECONDS)
    for step in range(steps):
        hour = state.moment.replace(minute=0, second=0, microsecond=0)
        for (sensor_id, quantity), entity_id in sensor_entities.items():
            value = simulation.value(sensors[sensor_id], quantity)
            if isinstance(value, float):
                samples[entity_id][hour].append(value)
        if step % ROOM_SAMPLE_STEPS == 0 and room_entities:
            for quantity in {q for _room, q in room_entities}:
                values: dict[str, float | None] = {}
                for sensor_id, sensor in sensors.items():
                    if quantity in sensor.quantities:
                        value = simulation.value(sensor, quantity)
                        values[sensor_id] = float(value) if isinstance(value, float) else None
                outdoor = next((values[s] for s in outdoor_ids if values.get(s) is not None), None)
                # The windows the model has open are open boundaries, as live.
                open_states: dict[str, bool | None] = dict.fromkeys(state.open_windows, True)
                rooms = aggregator.compute(
                    values, outdoor, quantity=quantity, open_states=open_states
                )
                for room_id, room_value in rooms.items():
                    room_entity = room_entities.get((room_id, quantity))
                    if room_entity is not None and room_value.value is not None:
                        samples[room_entity][hour].append(room_value.value)
        state = model.step(state)
        simulation.data = state
    return samples


def statistic_metadata(entity_id: str, unit: str) -> StatisticMetaData:
    """Return recorder metadata for an entity's hourly means (valid across recorder versions)."""
    metadata: dict[str, Any] = {
        "mean_type": StatisticMeanType.ARITHMETIC,
        "has_sum": False,
        "name": None,
        "source": "recorder",
        "statistic_id": entity_id,
        "unit_of_measurement": unit,
    }
    fields = StatisticMetaData.__annotations__
    if "has_mean" in fields:
        metadata["has_mean"] = True
    if "unit_class" in fields:
        metadata["unit_class"] = None
    return metadata  # type: ignore[return-value]


async def async_backfill(
    hass: HomeAssistant,
    bundle: Bundle,
    sensor_entities: dict[tuple[str, str], str],
    room_entities: dict[tuple[str, str], str],
    aggregator: RoomAggregator,
) -> bool:
    """Import a simulated week of statistics unless there are some already; True when done."""
    if "recorder" not in hass.config.components:
        return False
    instance = get_instance(hass)
    entity_ids = set(sensor_entities.values()) | set(room_entities.values())
    # Statistics already stored (not merely possible, as list_statistic_ids would say).
    existing = await instance.async_add_executor_job(
        partial(get_metadata, hass, statistic_ids=entity_ids)
    )
    if existing:
        return False
    end = dt_util.utcnow().replace(minute=0, second=0, microsecond=0)
    # A model of its own: the live simulation goes on undisturbed (after a day the two agree,
    # as both forget where they started).
    simulation = SimulatedHome(hass, bundle, hass.config.time_zone)
    samples = await hass.async_add_executor_job(
        simulate_week, simulation, sensor_entities, room_entities, aggregator, end
    )
    quantities = {e: q for (_s, q), e in sensor_entities.items()}
    quantities |= {e: q for (_r, q), e in room_entities.items()}
    for entity_id, hours in samples.items():
        rows = [
            {"start": hour, "mean": sum(v) / len(v), "min": min(v), "max": max(v)}
            for hour, v in sorted(hours.items())
            if v and hour < end
        ]
        if rows:
            async_import_statistics(
                hass,
                statistic_metadata(entity_id, UNITS[quantities[entity_id]]),
                rows,  # type: ignore[arg-type]
            )
    _LOGGER.debug("Imported a simulated week of history for %d entities", len(samples))
    return True
