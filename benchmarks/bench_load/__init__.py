"""The load of ``benchmarks/load_burst.py``, generated inside the Home Assistant it measures.

``load_burst.py`` links this folder into the configuration folder of the server it starts (as
``custom_components/bench_load``, with ``bench_load:`` in configuration.yaml). It does what a
ZigBee integration does under a flood of reports: sets the states of plain sensor entities on the
event loop, at a steady rate, so that the client is not what limits the load. Three services:

- ``bench_load.watch`` (``entities``): count, from now on, every write of these entities (the
  ``state_changed`` events, and the ``state_reported`` ones of a write that changed nothing),
  and Python's garbage collections (each stops every thread, the event loop's too);
- ``bench_load.burst`` (``sources``, ``rate``, ``seconds``, ``grace``): in the background, for
  ``seconds`` at ``rate`` changes per second, set the sources round-robin to values that differ
  from each one's previous value; changes that fall behind are caught up, at most ``BATCH`` at a
  time between two turns of the event loop, until ``seconds + grace`` have passed;
- ``bench_load.report``: how the last burst went (or that it is still running), the writes
  counted since ``watch``, per entity, and the collections per generation (count, longest).

Each source is ``{"entity_id", "attributes", "low", "high"}``: its values lie in [low, high].
"""

from __future__ import annotations

import asyncio
import gc
import time
from dataclasses import dataclass, field
from typing import Any, Final

import voluptuous as vol
from homeassistant.const import EVENT_STATE_CHANGED, EVENT_STATE_REPORTED
from homeassistant.core import (
    Event,
    EventStateChangedData,
    EventStateReportedData,
    HomeAssistant,
    ServiceCall,
    ServiceResponse,
    SupportsResponse,
    callback,
)
from homeassistant.helpers import config_validation as cv
from homeassistant.helpers.typing import ConfigType

DOMAIN: Final = "bench_load"
CONFIG_SCHEMA: Final = vol.Schema({DOMAIN: vol.Schema({})}, extra=vol.ALLOW_EXTRA)

#: The most changes set in one turn of the event loop when the burst has fallen behind: a ZigBee
#: integration, too, handles its backlog of reports one callback after the other.
BATCH: Final = 5
#: Steps between ``low`` and ``high``; a source's consecutive values are STRIDE steps apart
#: (modulo STEPS, which is prime), so no change repeats the value before it.
STEPS: Final = 101
STRIDE: Final = 37

SOURCE_SCHEMA: Final = vol.Schema(
    {
        vol.Required("entity_id"): cv.entity_id,
        vol.Required("attributes"): dict,
        vol.Required("low"): vol.Coerce(float),
        vol.Required("high"): vol.Coerce(float),
    }
)
WATCH_SCHEMA: Final = vol.Schema({vol.Required("entities"): cv.entity_ids})
BURST_SCHEMA: Final = vol.Schema(
    {
        vol.Required("sources"): vol.All([SOURCE_SCHEMA], vol.Length(min=1)),
        vol.Required("rate"): vol.All(vol.Coerce(float), vol.Range(min=1)),
        vol.Required("seconds"): vol.All(vol.Coerce(float), vol.Range(min=0.1)),
        vol.Optional("grace", default=1.0): vol.All(vol.Coerce(float), vol.Range(min=0)),
    }
)


def source_value(source: dict[str, Any], index: int, turn: int) -> str:
    """The state of source number ``index`` at its ``turn``-th change, as Home Assistant keeps
    it (a string with two decimals)."""
    low, high = float(source["low"]), float(source["high"])
    step = (turn * STRIDE + index * 11) % STEPS
    return f"{low + (high - low) * step / (STEPS - 1):.2f}"


@dataclass
class WriteCounter:
    """The writes of the watched entities: state_changed and state_reported, per entity."""

    entities: frozenset[str] = frozenset()
    changed: dict[str, int] = field(default_factory=dict)
    reported: dict[str, int] = field(default_factory=dict)

    def watch(self, entities: list[str]) -> None:
        """Count the writes of ``entities`` from zero."""
        self.entities = frozenset(entities)
        self.changed = dict.fromkeys(entities, 0)
        self.reported = dict.fromkeys(entities, 0)

    @callback
    def is_watched(self, data: EventStateChangedData | EventStateReportedData) -> bool:
        """Event filter: the event concerns a watched entity."""
        return data["entity_id"] in self.entities

    @callback
    def on_changed(self, event: Event[EventStateChangedData]) -> None:
        """A watched entity's state or attributes changed."""
        self.changed[event.data["entity_id"]] += 1

    @callback
    def on_reported(self, event: Event[EventStateReportedData]) -> None:
        """A watched entity was written with the state and attributes it had."""
        self.reported[event.data["entity_id"]] += 1


@dataclass
class CollectionTimer:
    """Python's garbage collections since ``reset``: count and longest pause per generation."""

    counts: dict[int, int] = field(default_factory=dict)
    longest_s: dict[int, float] = field(default_factory=dict)
    _started: float = 0.0

    def reset(self) -> None:
        """Count from zero."""
        self.counts = {}
        self.longest_s = {}

    def __call__(self, phase: str, info: dict[str, int]) -> None:
        """``gc.callbacks`` entry: called at the start and the stop of every collection."""
        if phase == "start":
            self._started = time.perf_counter()
            return
        generation = info["generation"]
        pause = time.perf_counter() - self._started
        self.counts[generation] = self.counts.get(generation, 0) + 1
        self.longest_s[generation] = max(self.longest_s.get(generation, 0.0), pause)

    def report(self) -> dict[str, Any]:
        """The collections as the ``report`` service answers them, by generation."""
        return {
            str(g): {"count": n, "longest_s": self.longest_s[g]}
            for g, n in sorted(self.counts.items())
        }


@dataclass
class Burst:
    """The last burst: what was asked and how far it got."""

    requested: int = 0
    rate: float = 0.0
    seconds: float = 0.0
    set: int = 0
    elapsed_s: float = 0.0
    max_lag_s: float = 0.0
    running: bool = False
    task: asyncio.Task[None] | None = None

    def report(self) -> dict[str, Any]:
        """The burst as the ``report`` service answers it."""
        return {
            "requested": self.requested,
            "rate": self.rate,
            "seconds": self.seconds,
            "set": self.set,
            "elapsed_s": self.elapsed_s,
            "max_lag_s": self.max_lag_s,
            "running": self.running,
        }


async def run_burst(
    hass: HomeAssistant, burst: Burst, sources: list[dict[str, Any]], grace: float
) -> None:
    """Set ``burst.requested`` changes at ``burst.rate`` per second (see the module docstring)."""
    loop = hass.loop
    start = loop.time()
    stop_at = start + burst.seconds + grace
    done = 0
    try:
        while done < burst.requested:
            now = loop.time()
            if now >= stop_at:
                break
            due = min(burst.requested, int((now - start) * burst.rate) + 1)
            if done < due:
                burst.max_lag_s = max(burst.max_lag_s, now - (start + done / burst.rate))
            for _ in range(min(due - done, BATCH)):
                index = done % len(sources)
                source = sources[index]
                hass.states.async_set(
                    source["entity_id"],
                    source_value(source, index, done // len(sources)),
                    source["attributes"],
                )
                done += 1
            burst.set = done
            burst.elapsed_s = loop.time() - start
            await asyncio.sleep(max(0.0, start + done / burst.rate - loop.time()))
    finally:
        burst.running = False


def runtime_counters(hass: HomeAssistant) -> dict[str, Any]:
    """The RoomCanvas runtimes' own counts, summed over loaded homes: source changes received
    and recomputations made (empty where the runtime does not count them)."""
    totals: dict[str, Any] = {}
    for entry in hass.config_entries.async_entries("roomcanvas"):
        runtime = getattr(getattr(entry, "runtime_data", None), "runtime", None)
        for name in ("changes_received", "recomputations"):
            value = getattr(runtime, name, None)
            if isinstance(value, int):
                totals[name] = totals.get(name, 0) + value
    return totals


async def async_setup(hass: HomeAssistant, config: ConfigType) -> bool:
    """Register the services and start listening for writes (of nothing yet)."""
    counter = WriteCounter()
    collections = CollectionTimer()
    burst = Burst()
    gc.callbacks.append(collections)
    hass.bus.async_listen(EVENT_STATE_CHANGED, counter.on_changed, counter.is_watched)
    hass.bus.async_listen(EVENT_STATE_REPORTED, counter.on_reported, counter.is_watched)

    @callback
    def watch(call: ServiceCall) -> ServiceResponse:
        counter.watch(list(call.data["entities"]))
        collections.reset()
        return {"entities": len(counter.entities), "runtime": runtime_counters(hass)}

    @callback
    def start_burst(call: ServiceCall) -> ServiceResponse:
        nonlocal burst
        if burst.running:
            return {"started": False, "reason": "a burst is running"}
        rate, seconds = float(call.data["rate"]), float(call.data["seconds"])
        burst = Burst(requested=round(rate * seconds), rate=rate, seconds=seconds, running=True)
        burst.task = hass.async_create_background_task(
            run_burst(hass, burst, list(call.data["sources"]), float(call.data["grace"])),
            f"{DOMAIN} burst",
        )
        return {"started": True, "requested": burst.requested}

    @callback
    def report(call: ServiceCall) -> ServiceResponse:
        return {
            "burst": burst.report(),
            "changed": dict(counter.changed),
            "reported": dict(counter.reported),
            "collections": collections.report(),
            "runtime": runtime_counters(hass),
        }

    only = SupportsResponse.ONLY
    hass.services.async_register(DOMAIN, "watch", watch, WATCH_SCHEMA, only)
    hass.services.async_register(DOMAIN, "burst", start_burst, BURST_SCHEMA, only)
    hass.services.async_register(DOMAIN, "report", report, vol.Schema({}), only)
    return True
