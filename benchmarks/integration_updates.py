"""How long RoomCanvas's own code takes per source state change, and to set up the example home.

Run: ``.venv/bin/python benchmarks/integration_updates.py``

Part 1 builds a home of 10 rooms with 50 bound sensors (temperature and humidity each), starts
the runtime on a real Home Assistant core, and changes sensor states one at a time; it prints the
time spent in RoomCanvas's state-change handling (reading the sources, recomputing every room,
pushing to the entities' listeners) per change, as the median and the 95th percentile. Part 2
sets up the example home's config entry (bundle checks, distance fields, room weights,
entities) and prints how long that took. Target: under 0.2 ms per change.
"""

from __future__ import annotations

import asyncio
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from homeassistant import loader
from homeassistant.core import HomeAssistant
from pytest_homeassistant_custom_component.common import (
    MockConfigEntry,
    async_test_home_assistant,
)

from custom_components.roomcanvas.bundle import Bundle
from custom_components.roomcanvas.const import CONF_HOME, CONF_SIMULATED, DOMAIN, HOME_EXAMPLE
from custom_components.roomcanvas.room_values import RoomAggregator
from custom_components.roomcanvas.runtime import HomeRuntime
from custom_components.roomcanvas.sources import MEASURED_QUANTITIES

ROOMS = 10
SENSORS = 50
CHANGES = 2000


def synthetic_home() -> dict[str, Any]:
    """A bundle document: a row of 4 m × 4 m rooms, five sensors in each."""
    rooms = [
        {
            "id": f"room{r}",
            "name": f"Room {r}",
            "level": "l",
            "outdoor": False,
            "area_m2": 16.0,
            "volume_m3": 40.0,
            "polygon": [[4 * r, 0], [4 * r + 4, 0], [4 * r + 4, 4], [4 * r, 4]],
        }
        for r in range(ROOMS)
    ]
    sensors = [
        {
            "sensor": f"s{s}",
            "name": f"Sensor {s}",
            "room": f"room{s % ROOMS}",
            "quantities": ["temperature", "humidity"],
            "outdoor": False,
            "position": [4 * (s % ROOMS) + 2.0, 1.0, -2.0],
        }
        for s in range(SENSORS)
    ]
    return {
        "name": "Benchmark home",
        "location": {"latitude": 52.5, "longitude": 13.4},
        "rooms": rooms,
        "sensors": sensors,
        "openings": [],
        "levels": [{"id": "l", "elevation": 0.0, "height": 2.5}],
    }


async def per_change(hass: HomeAssistant) -> list[float]:
    document = synthetic_home()
    bundle = Bundle(directory=Path(tempfile.gettempdir()), document=document)
    bindings = {
        f"s{s}": {"temperature": f"sensor.t{s}", "humidity": f"sensor.h{s}"} for s in range(SENSORS)
    }
    for s in range(SENSORS):
        hass.states.async_set(f"sensor.t{s}", "20.0", {"unit_of_measurement": "°C"})
        hass.states.async_set(f"sensor.h{s}", "45", {"unit_of_measurement": "%"})
    aggregator = RoomAggregator(document)
    runtime = HomeRuntime(
        hass,
        bundle=bundle,
        bindings=bindings,
        outdoor_sources=[],
        stale_after=None,
        aggregators=dict.fromkeys(MEASURED_QUANTITIES, aggregator),
    )
    for _ in range(ROOMS * 2 + 2):  # the room and outside entities listening
        runtime.async_add_listener(lambda: None)
    timings: list[float] = []
    original = runtime.async_recompute

    def timed(now: Any = None, *, quantities: set[str] | None = None) -> None:
        started = time.perf_counter()
        original(now, quantities=quantities)
        timings.append(time.perf_counter() - started)

    runtime.async_recompute = timed  # type: ignore[method-assign]
    runtime.async_start()
    timings.clear()
    for change in range(CHANGES):
        sensor = change % SENSORS
        hass.states.async_set(
            f"sensor.t{sensor}", f"{20 + (change % 17) / 10:.1f}", {"unit_of_measurement": "°C"}
        )
        await hass.async_block_till_done()
    runtime.async_stop()
    return timings


async def example_setup(hass: HomeAssistant, config_dir: Path) -> float:
    entry = MockConfigEntry(
        domain=DOMAIN,
        title="Example home",
        unique_id=HOME_EXAMPLE,
        data={CONF_HOME: HOME_EXAMPLE},
        options={CONF_SIMULATED: True},
    )
    entry.add_to_hass(hass)
    started = time.perf_counter()
    assert await hass.config_entries.async_setup(entry.entry_id)
    await hass.async_block_till_done()
    return time.perf_counter() - started


REPO = Path(__file__).resolve().parents[1]
EXAMPLE_MANIFEST = REPO / "custom_components/roomcanvas/example/bundle.json"


async def main() -> None:
    config_dir = Path(tempfile.mkdtemp(prefix="roomcanvas-bench-"))
    document = json.loads(EXAMPLE_MANIFEST.read_text(encoding="utf-8"))
    fields = "with" if isinstance(document.get("distance_volumes"), dict) else "without"
    try:
        async with async_test_home_assistant(config_dir=str(config_dir)) as hass:
            timings = await per_change(hass)
            ms = sorted(t * 1000 for t in timings)
            print(
                f"per source state change, {SENSORS} bound sensors, {ROOMS} rooms: "
                f"median {statistics.median(ms):.3f} ms, p95 {ms[int(len(ms) * 0.95)]:.3f} ms "
                f"({len(ms)} changes)"
            )
        async with async_test_home_assistant(config_dir=str(config_dir)) as hass:
            # Let the loader find this repository's integration (custom integrations are off in
            # Home Assistant's test core until this is cleared).
            hass.data.pop(loader.DATA_CUSTOM_COMPONENTS, None)
            seconds = await example_setup(hass, config_dir)
            print(
                f"example home set-up ({fields} distance volumes, simulated sensors): "
                f"{seconds:.2f} s"
            )
            await hass.async_stop(force=True)
    finally:
        shutil.rmtree(config_dir, ignore_errors=True)


if __name__ == "__main__":
    asyncio.run(main())
