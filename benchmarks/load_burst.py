"""A burst of source state changes against a real Home Assistant server with the example home.

Run: ``.venv/bin/python benchmarks/load_burst.py [--rate R] [--seconds D] [--settle S]
[--port P] [--keep] [--no-control] [--without-recorder]``

Starts Home Assistant (``hass`` of this environment) on 127.0.0.1 in a temporary configuration
folder, as the demo does (``scripts/roomcanvas_demo``: configuration folder, owner, config flow
over HTTP), with this repository's integration and the helper integration ``bench_load``
(``benchmarks/bench_load``) linked in. The example home's sensors are bound (not simulated) to
plain entities set over the REST API, ``sensor.bench_<sensor>_<quantity>`` (with
``unit_of_measurement`` and ``device_class``) and ``binary_sensor.bench_<sensor>_contact``
(windows closed). Then:

1. quiet: for 5 s, every 50 ms, the client sets an unbound entity (``sensor.bench_unrelated``,
   ``POST /api/states``) and times until its websocket subscription (``subscribe_entities`` of
   that entity) delivers the change; it times websocket ``ping``/``pong`` round trips beside;
2. control burst (unless ``--no-control``): ``bench_load.burst`` sets as many unbound entities
   like the sources (``sensor.bench_free_*``), round-robin, to changing values at R changes per
   second for D seconds, on the server's event loop, while the client goes on timing as in 1:
   what the same load costs without RoomCanvas; then a settle time;
3. burst: the same on the bound measurement entities (the windows stay closed); a settle time;
4. the integration's entities (the ``sensor.*`` and ``binary_sensor.*`` of the home's config
   entry) are read, the entry is reloaded (it computes everything anew from the unchanged
   sources, with no load), and they are read again: both must be identical.

It prints the changes requested and set per second in each burst (all of them within D s and a
grace of 1 s: absorbed), the writes of the home's entities during the burst and the settle time
(``state_changed`` events; ``state_reported`` for writes that changed nothing; the most-written
entity's writes stand for the recomputations, since each writes all entities), Python's garbage
collections in the server in each burst and its settle time (a collection stops every thread:
the longest pause shows in the latencies), the latencies (p50, p99, max) quiet and during each
burst, and the room values after the burst against the reference. PASS/FAIL for three targets:
every change of the bound burst set at the rate asked for, an unrelated change's p99 during it at
most 100 ms (none lost), the values identical. Exit status 1 when one fails. About a minute and a
half (a minute without the control burst).

``--without-recorder`` runs the server without the recorder (and the history): the recorder keeps
every state change for the database, which makes the collections longer and more frequent.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import math
import shutil
import sys
import tempfile
import time
from collections.abc import AsyncIterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final

import aiohttp

# This repository's demo package (and through it, its integration), whichever the venv names.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

from roomcanvas_demo.common import DOMAIN, REQUEST_TIMEOUT_S, DemoError, say
from roomcanvas_demo.config_folder import prepare_config_dir, require_example_bundle
from roomcanvas_demo.http_api import HomeApi, Owner
from roomcanvas_demo.logs import LogReader, roomcanvas_problems
from roomcanvas_demo.onboarding import onboard, wait_until_running
from roomcanvas_demo.server import (
    HassServer,
    ensure_port_free,
    free_port,
    hass_version,
    require_frontend,
)
from roomcanvas_demo.setup_flow import wait_until_loaded
from roomcanvas_demo.socket_api import HomeSocket

REPO_ROOT: Final = Path(__file__).resolve().parents[1]
LOAD_DOMAIN: Final = "bench_load"
LOAD_COMPONENT: Final = REPO_ROOT / "benchmarks" / LOAD_DOMAIN
EXAMPLE_BUNDLE: Final = REPO_ROOT / "custom_components" / DOMAIN / "example" / "bundle.json"
UNRELATED: Final = "sensor.bench_unrelated"

#: Targets.
TARGET_P99_S: Final = 0.100
#: How long after the burst's end a change may still be set and count as absorbed.
GRACE_S: Final = 1.0
QUIET_S: Final = 5.0
SAMPLE_EVERY_S: Final = 0.050
#: How long a sample waits for its answer before it counts as lost.
SAMPLE_TIMEOUT_S: Final = 30.0

#: Per quantity: the source entity's attributes and the range of the burst's values.
QUANTITY_SOURCES: Final[dict[str, tuple[dict[str, str], float, float, str]]] = {
    "temperature": (
        {"unit_of_measurement": "°C", "device_class": "temperature"},
        18.0,
        24.0,
        "21.00",
    ),
    "humidity": ({"unit_of_measurement": "%", "device_class": "humidity"}, 35.0, 65.0, "50.00"),
    "pressure": (
        {"unit_of_measurement": "hPa", "device_class": "atmospheric_pressure"},
        990.0,
        1030.0,
        "1013.00",
    ),
}
CONTACT_ATTRIBUTES: Final = {"device_class": "window"}


@dataclass(frozen=True)
class Source:
    """A plain entity bound to one quantity of one of the bundle's sensors."""

    sensor: str
    quantity: str
    entity_id: str
    attributes: dict[str, str]
    initial: str
    low: float = 0.0
    high: float = 0.0

    @property
    def measured(self) -> bool:
        """Whether the burst changes it (measurements do; window contacts do not)."""
        return self.quantity in QUANTITY_SOURCES


def example_sources() -> list[Source]:
    """One source per quantity of each sensor of the example home's bundle."""
    document = json.loads(EXAMPLE_BUNDLE.read_text("utf-8"))
    sources = []
    for sensor in document["sensors"]:
        name = sensor["sensor"].replace("-", "_")
        for quantity in sensor["quantities"]:
            if quantity in QUANTITY_SOURCES:
                attributes, low, high, initial = QUANTITY_SOURCES[quantity]
                entity_id = f"sensor.bench_{name}_{quantity}"
                sources.append(
                    Source(sensor["sensor"], quantity, entity_id, attributes, initial, low, high)
                )
            else:
                entity_id = f"binary_sensor.bench_{name}_{quantity}"
                sources.append(
                    Source(sensor["sensor"], quantity, entity_id, CONTACT_ATTRIBUTES, "off")
                )
    return sources


def install_load_component(config_dir: Path, recorder: bool) -> None:
    """Link ``bench_load`` into the configuration folder and set it up from configuration.yaml;
    without ``recorder``, take the recorder (and the history, which needs it) out of it."""
    (config_dir / "custom_components" / LOAD_DOMAIN).symlink_to(
        LOAD_COMPONENT, target_is_directory=True
    )
    path = config_dir / "configuration.yaml"
    lines = path.read_text("utf-8").splitlines()
    if not recorder:
        if "recorder:" not in lines:
            raise DemoError(f"{path} has no 'recorder:' to take out")
        kept: list[str] = []
        dropping = False
        for line in lines:
            if not line.startswith(" "):
                dropping = line in {"recorder:", "history:"}
            if not dropping:
                kept.append(line)
        lines = kept
    path.write_text("\n".join([*lines, f"{LOAD_DOMAIN}:", ""]), "utf-8")


async def add_bound_home(api: HomeApi, sources: list[Source]) -> dict[str, Any]:
    """Add the example home through the config flow, its sensors bound to ``sources``."""
    bindings: dict[str, dict[str, str]] = {}
    for source in sources:
        bindings.setdefault(source.sensor, {})[source.quantity] = source.entity_id
    result = await api.post("/api/config/config_entries/flow", {"handler": DOMAIN})
    for _ in range(len(bindings) + 10):
        kind = result.get("type")
        if kind == "create_entry":
            entry: dict[str, Any] = result["result"]
            return entry
        if kind != "form" or result.get("errors"):
            raise DemoError(f"the {DOMAIN} config flow stopped: {result}")
        step = result["step_id"]
        answer: dict[str, Any]
        if step == "user":
            answer = {"home": "example"}
        elif step == "example":
            answer = {"simulated": False}
        elif step == "sensor":
            answer = bindings[result["description_placeholders"]["sensor_id"]]
        elif step == "outdoor":
            answer = {"outdoor_priority": "sensors"}
        else:
            raise DemoError(f"the {DOMAIN} config flow asks step {step!r}, which has no answer")
        result = await api.post(f"/api/config/config_entries/flow/{result['flow_id']}", answer)
    raise DemoError(f"the {DOMAIN} config flow did not finish")


async def call_service(api: HomeApi, service: str, data: dict[str, Any]) -> dict[str, Any]:
    """Call a ``bench_load`` service; return its response."""
    answer = await api.post(f"/api/services/{LOAD_DOMAIN}/{service}?return_response", data)
    response: dict[str, Any] = answer["service_response"]
    return response


async def wait_for_burst(api: HomeApi) -> None:
    """Wait until the burst has finished (it stops itself GRACE_S after its end at the latest)."""
    while True:
        report = await call_service(api, "report", {})
        if not report["burst"]["running"]:
            return
        await asyncio.sleep(0.2)


async def home_entities(api: HomeApi, entry_id: str) -> list[str]:
    """The sensor and binary sensor entities of the config entry ``entry_id``."""
    async with HomeSocket.connect(api) as socket_api:
        registry = await socket_api.call("config/entity_registry/list")
    return sorted(
        e["entity_id"]
        for e in registry
        if e.get("config_entry_id") == entry_id
        and e["entity_id"].split(".")[0] in {"sensor", "binary_sensor"}
    )


async def read_states(api: HomeApi, entity_ids: list[str]) -> dict[str, tuple[str, str]]:
    """Each entity's state and attributes (as sorted JSON) as the REST API has them."""
    wanted = set(entity_ids)
    return {
        s["entity_id"]: (s["state"], json.dumps(s["attributes"], sort_keys=True))
        for s in await api.get("/api/states")
        if s["entity_id"] in wanted
    }


# --- Timing unrelated events --------------------------------------------------------------------


class Probe:
    """A websocket connection of its own: subscribed to the unrelated entity, and pinging."""

    def __init__(self, ws: aiohttp.ClientWebSocketResponse) -> None:
        self._ws = ws
        self._next_id = 1
        self._answers: dict[int, asyncio.Future[float]] = {}
        self._states: dict[str, asyncio.Future[float]] = {}
        self._subscription = 0
        self._changes = 0

    @classmethod
    @contextlib.asynccontextmanager
    async def connect(cls, api: HomeApi) -> AsyncIterator[Probe]:
        """Open, authenticate and subscribe a connection, reading it until exit."""
        assert api.tokens is not None
        async with api.http.ws_connect(f"{api.base_url}/api/websocket") as ws:
            await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            await ws.send_json({"type": "auth", "access_token": api.tokens.access_token})
            answer = await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            if answer.get("type") != "auth_ok":
                raise DemoError(f"websocket authentication failed: {answer}")
            probe = cls(ws)
            reader = asyncio.create_task(probe._read())
            try:
                probe._subscription = probe._next_id
                await probe._request({"type": "subscribe_entities", "entity_ids": [UNRELATED]})
                yield probe
            finally:
                reader.cancel()
                with contextlib.suppress(asyncio.CancelledError):
                    await reader

    async def _request(self, message: dict[str, Any]) -> float:
        """Send ``message``; return the monotonic time its answer (result or pong) arrived."""
        message_id = self._next_id
        self._next_id += 1
        answer: asyncio.Future[float] = asyncio.get_running_loop().create_future()
        self._answers[message_id] = answer
        await self._ws.send_json({"id": message_id, **message})
        return await asyncio.wait_for(answer, SAMPLE_TIMEOUT_S)

    async def _read(self) -> None:
        async for message in self._ws:
            if message.type != aiohttp.WSMsgType.TEXT:
                continue
            arrived = time.monotonic()
            decoded = json.loads(message.data)
            for item in decoded if isinstance(decoded, list) else [decoded]:
                self._dispatch(item, arrived)

    def _dispatch(self, item: dict[str, Any], arrived: float) -> None:
        kind = item.get("type")
        if kind in {"pong", "result"}:
            answer = self._answers.pop(item.get("id", -1), None)
            if answer is not None and not answer.done():
                answer.set_result(arrived)
        elif kind == "event" and item.get("id") == self._subscription:
            event = item["event"]
            states = [
                compressed.get("s")
                for compressed in event.get("a", {}).values()
                if isinstance(compressed, dict)
            ]
            states += [
                change.get("+", {}).get("s")
                for change in event.get("c", {}).values()
                if isinstance(change, dict)
            ]
            for state in states:
                waiting = self._states.pop(str(state), None)
                if waiting is not None and not waiting.done():
                    waiting.set_result(arrived)

    async def ping(self) -> float:
        """One ping/pong round trip, in seconds."""
        sent = time.monotonic()
        return await self._request({"type": "ping"}) - sent

    async def unrelated_change(self, api: HomeApi) -> float:
        """Set the unrelated entity to a new value; seconds until the subscription delivered it."""
        self._changes += 1
        value = str(self._changes)
        delivered: asyncio.Future[float] = asyncio.get_running_loop().create_future()
        self._states[value] = delivered
        sent = time.monotonic()
        await api.post(f"/api/states/{UNRELATED}", {"state": value})
        return await asyncio.wait_for(delivered, SAMPLE_TIMEOUT_S) - sent


@dataclass
class Samples:
    """Latencies of one phase, in seconds; ``lost``: samples that never got their answer."""

    changes: list[float] = field(default_factory=list)
    pings: list[float] = field(default_factory=list)
    lost_changes: int = 0
    lost_pings: int = 0


async def sample(probe: Probe, api: HomeApi, stop: asyncio.Event) -> Samples:
    """Every SAMPLE_EVERY_S until ``stop`` is set, time an unrelated change and a ping; then
    wait for the answers still out."""
    samples = Samples()
    tasks: list[tuple[asyncio.Task[float], list[float], str]] = []
    next_at = time.monotonic()
    while not stop.is_set():
        change = asyncio.create_task(probe.unrelated_change(api))
        tasks.append((change, samples.changes, "change"))
        tasks.append((asyncio.create_task(probe.ping()), samples.pings, "ping"))
        next_at += SAMPLE_EVERY_S
        with contextlib.suppress(TimeoutError):
            await asyncio.wait_for(stop.wait(), max(0.0, next_at - time.monotonic()))
    for task, latencies, kind in tasks:
        try:
            latencies.append(await task)
        except (TimeoutError, DemoError, aiohttp.ClientError):
            if kind == "change":
                samples.lost_changes += 1
            else:
                samples.lost_pings += 1
    return samples


def percentile(values: list[float], share: float) -> float:
    """The nearest-rank percentile (``share`` in 0..1) of ``values``; NaN when empty."""
    if not values:
        return math.nan
    ordered = sorted(values)
    return ordered[max(0, math.ceil(share * len(ordered)) - 1)]


def latency_line(name: str, values: list[float], lost: int) -> str:
    """``name``: count, p50, p99, max in ms, and how many were lost."""
    ms = [v * 1000 for v in values]
    return (
        f"  {name:<34} n={len(ms):<4} p50 {percentile(ms, 0.5):8.1f} ms   "
        f"p99 {percentile(ms, 0.99):8.1f} ms   max {max(ms, default=math.nan):8.1f} ms"
        + (f"   lost {lost}" if lost else "")
    )


# --- The run ------------------------------------------------------------------------------------


@dataclass
class Phase:
    """One burst: the server's report on it and the client's latencies during it."""

    burst: dict[str, Any]
    #: Writes of the home's entities during the burst and the settle time, per entity.
    changed: dict[str, int]
    reported: dict[str, int]
    #: Garbage collections during the burst and the settle time, by generation.
    collections: dict[str, dict[str, float]]
    samples: Samples
    #: The runtime's own counts during the burst and the settle time (changes received,
    #: recomputations); empty when it does not count them.
    runtime: dict[str, int] = field(default_factory=dict)


@dataclass
class Outcome:
    """What the run measured."""

    quiet: Samples
    #: The same burst on unbound entities (None: not run).
    control: Phase | None
    bound: Phase
    after: dict[str, tuple[str, str]]
    reference: dict[str, tuple[str, str]]
    problems: list[str]


def burst_sources(sources: list[Source], bound: bool) -> list[dict[str, Any]]:
    """The burst's sources: the bound measurement entities, or as many unbound ones like them."""
    return [
        {
            "entity_id": s.entity_id if bound else s.entity_id.replace(".bench_", ".bench_free_"),
            "attributes": s.attributes,
            "low": s.low,
            "high": s.high,
        }
        for s in sources
        if s.measured
    ]


async def burst_phase(
    probe: Probe,
    api: HomeApi,
    sources: list[dict[str, Any]],
    watched: list[str],
    options: argparse.Namespace,
) -> Phase:
    """Run a burst over ``sources`` while timing unrelated changes; wait the settle time; return
    the burst's report (writes of ``watched`` and collections from its start to the end)."""
    watching = await call_service(api, "watch", {"entities": watched})
    stop = asyncio.Event()
    sampling = asyncio.create_task(sample(probe, api, stop))
    started = await call_service(
        api,
        "burst",
        {
            "sources": sources,
            "rate": options.rate,
            "seconds": options.seconds,
            "grace": GRACE_S,
        },
    )
    if not started.get("started"):
        raise DemoError(f"the burst did not start: {started}")
    await asyncio.sleep(options.seconds)
    await wait_for_burst(api)
    stop.set()
    samples = await sampling
    await asyncio.sleep(options.settle)
    report = await call_service(api, "report", {})
    return Phase(
        burst=report["burst"],
        changed=report["changed"],
        reported=report["reported"],
        collections=report["collections"],
        samples=samples,
        runtime={
            name: int(count) - int(watching.get("runtime", {}).get(name, 0))
            for name, count in report.get("runtime", {}).items()
        },
    )


async def measure(
    server: HassServer, options: argparse.Namespace, http: aiohttp.ClientSession
) -> Outcome:
    """Set the home up on the running server and measure (see the module docstring)."""
    api = HomeApi(http, server.base_url)
    owner = Owner.generated()
    owner.save(server.config_dir)
    await onboard(api, owner)
    async with HomeSocket.connect(api) as socket_api:
        await wait_until_running(socket_api)
    sources = example_sources()
    for source in sources:
        await api.post(
            f"/api/states/{source.entity_id}",
            {"state": source.initial, "attributes": source.attributes},
        )
    entry = await add_bound_home(api, sources)
    entry_id = entry["entry_id"]
    await wait_until_loaded(api, entry_id)
    entities = await home_entities(api, entry_id)
    say(f"the example home is loaded: {len(sources)} bound sources, {len(entities)} entities")

    load = f"{options.rate:g} changes/s for {options.seconds:g} s"
    async with Probe.connect(api) as probe:
        stop = asyncio.Event()
        quiet_task = asyncio.create_task(sample(probe, api, stop))
        await asyncio.sleep(QUIET_S)
        stop.set()
        quiet = await quiet_task
        control = None
        if not options.no_control:
            unbound = burst_sources(sources, bound=False)
            say(f"control burst: {load} over {len(unbound)} unbound entities")
            control = await burst_phase(probe, api, unbound, entities, options)
        bound = burst_sources(sources, bound=True)
        say(f"burst: {load} over {len(bound)} bound sources")
        loaded = await burst_phase(probe, api, bound, entities, options)

    after = await read_states(api, entities)
    say("reloading the entry for the quiet reference")
    await api.post(f"/api/config/config_entries/entry/{entry_id}/reload")
    await wait_until_loaded(api, entry_id)
    await asyncio.sleep(options.settle)
    reference = await read_states(api, entities)
    problems = [r.text for r in roomcanvas_problems(LogReader(server.log_path).flush())]
    return Outcome(
        quiet=quiet,
        control=control,
        bound=loaded,
        after=after,
        reference=reference,
        problems=problems,
    )


def throughput_line(name: str, burst: dict[str, Any]) -> str:
    """``name``: the changes set, in how long, at what rate, and how far behind it fell."""
    done, elapsed = int(burst["set"]), float(burst["elapsed_s"])
    return (
        f"  {name:<22} {done:>6} in {elapsed:5.2f} s: {done / max(elapsed, 1e-9):7.1f} /s"
        f"   (most behind schedule: {float(burst['max_lag_s']):.2f} s)"
    )


def collections_line(name: str, phase: Phase) -> str:
    """``name``: the garbage collections of each generation and the longest pause."""
    counts = ", ".join(
        f"gen {g}: {int(c['count'])} (longest {float(c['longest_s']) * 1000:.0f} ms)"
        for g, c in sorted(phase.collections.items())
    )
    return f"  {name:<14} {counts}"


def recomputations_line(bound: Phase, busiest: int) -> str:
    """How often the home was recomputed: the runtime's own count where it keeps one, else the
    writes of the most-written entity (each recomputation of a runtime without coalescing
    writes every entity)."""
    if "recomputations" in bound.runtime:
        received = bound.runtime.get("changes_received", 0)
        recomputations = bound.runtime["recomputations"]
        return (
            f"  the runtime received {received} source changes and recomputed {recomputations}"
            f" times = {recomputations / max(received, 1):.3f} per change"
        )
    return (
        f"  recomputations (writes of the most-written entity): {busiest}"
        f" = {busiest / max(int(bound.burst['set']), 1):.3f} per change set"
    )


def print_outcome(outcome: Outcome) -> bool:
    """Print the figures and the targets; return whether all targets pass."""
    bound, control = outcome.bound, outcome.control
    requested, rate = int(bound.burst["requested"]), float(bound.burst["rate"])
    seconds = float(bound.burst["seconds"])
    print("\nthroughput (state changes)")
    print(f"  {'requested':<22} {requested:>6} in {seconds:5.2f} s: {rate:7.1f} /s")
    print(throughput_line("set, bound sources", bound.burst))
    if control is not None:
        print(throughput_line("set, unbound (control)", control.burst))

    writes = {e: bound.changed[e] + bound.reported[e] for e in bound.changed}
    busiest = max(writes.values(), default=0)
    print(f"writes of the home's {len(writes)} entities during the burst and the settle time")
    print(
        f"  state_changed {sum(bound.changed.values())}, state_reported"
        f" {sum(bound.reported.values())} (the same value written again)"
    )
    print(recomputations_line(bound, busiest))
    if control is not None:
        stray = sum(control.changed.values()) + sum(control.reported.values())
        print(f"  during the control burst: {stray}")
    print("garbage collections in the server (every thread stops) during the burst and settle")
    print(collections_line("bound burst", bound))
    if control is not None:
        print(collections_line("control burst", control))

    print("\nlatency, every 50 ms (unrelated entity: REST POST until the websocket event)")
    phases = [("quiet", outcome.quiet)]
    if control is not None:
        phases.append(("control burst", control.samples))
    phases.append(("bound burst", bound.samples))
    for name, samples in phases:
        print(latency_line(f"unrelated change, {name}", samples.changes, samples.lost_changes))
    for name, samples in phases:
        print(latency_line(f"websocket ping, {name}", samples.pings, samples.lost_pings))

    print("\nhome entities after the burst vs the quiet reference (entry reloaded)")
    identical = outcome.after == outcome.reference and bool(outcome.after)
    for entity_id in sorted(set(outcome.after) | set(outcome.reference)):
        now = outcome.after.get(entity_id, ("missing", ""))
        ref = outcome.reference.get(entity_id, ("missing", ""))
        mark = "same" if now == ref else "DIFFERENT" + (" attributes" if now[0] == ref[0] else "")
        print(f"  {entity_id:<52} {now[0]:>10} {ref[0]:>10}  {mark}")
        if now != ref and now[0] == ref[0]:
            print(f"      after:     {now[1]}\n      reference: {ref[1]}")
    if outcome.problems:
        print("\nHome Assistant logged about RoomCanvas:")
        for problem in outcome.problems:
            print(f"  {problem}")

    loaded = bound.samples
    p99 = percentile(loaded.changes, 0.99)
    versus = (
        ""
        if control is None
        else f"; control burst {percentile(control.samples.changes, 0.99) * 1000:.1f} ms"
    )
    targets = [
        (
            f"all {requested} changes set at {rate:g}/s (within {GRACE_S:g} s grace)",
            int(bound.burst["set"]) == requested,
        ),
        (
            f"unrelated change p99 during the burst <= {TARGET_P99_S * 1000:.0f} ms, none lost"
            f" ({p99 * 1000:.1f} ms, {loaded.lost_changes} lost{versus})",
            p99 <= TARGET_P99_S and loaded.lost_changes == 0,
        ),
        ("entities after the burst identical to the quiet reference", identical),
    ]
    print()
    for name, passed in targets:
        print(f"{'PASS' if passed else 'FAIL'}  {name}")
    return all(passed for _, passed in targets)


async def run(server: HassServer, args: argparse.Namespace) -> bool:
    """Start the server, measure and print; stop the server."""
    try:
        say(f"starting Home Assistant in {server.config_dir} on {server.base_url}")
        timeout = aiohttp.ClientTimeout(total=REQUEST_TIMEOUT_S)
        async with aiohttp.ClientSession(timeout=timeout) as http:
            boot = await server.start_and_wait(http, say)
            say(f"Home Assistant answers after {boot:.1f} s")
            try:
                outcome = await measure(server, args, http)
            except (aiohttp.ClientError, TimeoutError) as err:
                raise server.failure(f"talking to Home Assistant failed: {err!r}") from err
        return print_outcome(outcome)
    finally:
        server.stop()


def main() -> int:
    """Parse the options and run; 0 when every target passes, 1 when one fails."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rate", type=float, default=1000.0, help="changes per second")
    parser.add_argument("--seconds", type=float, default=20.0, help="length of the burst")
    parser.add_argument("--settle", type=float, default=3.0, help="wait after the burst (s)")
    parser.add_argument("--port", type=int, default=0, help="0: a free port")
    parser.add_argument("--keep", action="store_true", help="keep the configuration folder")
    parser.add_argument(
        "--no-control", action="store_true", help="no burst on unbound entities first"
    )
    parser.add_argument(
        "--without-recorder", action="store_true", help="no recorder (nor history) on the server"
    )
    args = parser.parse_args()
    started = time.monotonic()
    folder = Path(tempfile.mkdtemp(prefix="roomcanvas-load-")).resolve()
    try:
        require_frontend()
        require_example_bundle()
        port = free_port() if args.port == 0 else args.port
        ensure_port_free(port)
        prepare_config_dir(folder, port, hass_version())
        install_load_component(folder, recorder=not args.without_recorder)
        passed = asyncio.run(run(HassServer(folder, port), args))
    except DemoError as err:
        print(f"load_burst: {err}", file=sys.stderr)
        return 2
    finally:
        if args.keep:
            say(f"kept {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)
    say(f"done in {time.monotonic() - started:.0f} s")
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
