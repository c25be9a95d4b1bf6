"""The path a user takes, end to end: RoomCanvas added in a real Home Assistant, its card on a
dashboard, the dashboard open in a real browser.

One Home Assistant and one browser serve the whole module (see conftest.py); each test checks one
thing a user sees or relies on. Tests of what the home shows (legend, labels, more-info dialog,
history slider, the bundle's files behind authentication) belong in the browser and Home Assistant
sections below.

Over 500 lines: every test shares one Home Assistant server and one browser (a minute to start);
the sections below keep to one concern each.
"""

from __future__ import annotations

import asyncio
import hashlib
import io
import ipaddress
from decimal import ROUND_HALF_UP, Decimal
from typing import Any
from urllib.parse import urlsplit

import pytest
import roomcanvas_demo
from PIL import Image
from roomcanvas_demo import DemoError, DemoHome

from custom_components.roomcanvas.ids import EntityId, parse_unique_id

from .card_checks import (
    DRAW_TIMEOUT_S,
    MIN_DRAWN_SHARE,
    Series,
    assert_chips_in_place,
    backfilled_last_day,
    box_inside,
    chip_layout,
    example_bundle,
    is_frontend_error_report_source,
    next_frames,
    wait_for_drawing,
)
from .conftest import ARTIFACTS_DIR, DashboardPage

pytestmark = pytest.mark.asyncio(loop_scope="module")

# --- Home Assistant: the integration as the config flow set it up ------------------------------


async def test_entry_added_through_the_config_flow_is_loaded(home: DemoHome) -> None:
    entries = await home.api.get("/api/config/config_entries/entry?domain=roomcanvas")
    assert [(entry["title"], entry["state"]) for entry in entries] == [("Example home", "loaded")]
    assert entries[0]["entry_id"] == home.entry["entry_id"]


def listening_addresses(port: int) -> set[str]:
    """The local addresses with a TCP socket listening on ``port`` (from /proc/net/tcp{,6})."""
    found: set[str] = set()
    for table, size in (("/proc/net/tcp", 8), ("/proc/net/tcp6", 32)):
        with open(table, encoding="ascii") as lines:
            next(lines)
            for line in lines:
                local, state = line.split()[1], line.split()[3]
                address, port_hex = local.split(":")
                if state != "0A" or int(port_hex, 16) != port:  # 0A: LISTEN
                    continue
                raw = bytes.fromhex(address)
                # The kernel writes each 32-bit word in host (little-endian) order.
                words = b"".join(raw[i : i + 4][::-1] for i in range(0, size // 2, 4))
                found.add(str(ipaddress.ip_address(words)))
    return found


async def test_home_assistant_listens_on_loopback_only(home: DemoHome) -> None:
    assert listening_addresses(home.server.port) == {"127.0.0.1"}
    async with home.socket() as socket_api:
        version = await socket_api.call("get_config")
        if tuple(int(part) for part in version["version"].split(".")[:2]) >= (2026, 12):
            # Settings the server keeps itself: confirmed, not a trial that reverts to port
            # 8123 on every interface and asks for confirmation over the dashboard.
            http = await socket_api.call("http/config")
            assert http["active_config_type"] == "stable", http
            assert http["revert_at"] is None, http


async def test_no_integration_that_needs_the_internet_is_set_up(home: DemoHome) -> None:
    entries = await home.api.get("/api/config/config_entries/entry")
    domains = {entry["domain"] for entry in entries}
    assert "roomcanvas" in domains
    assert not domains & roomcanvas_demo.ONBOARDING_NETWORK_INTEGRATIONS


async def test_card_is_registered_as_a_dashboard_module(home: DemoHome) -> None:
    async with home.socket() as socket_api:
        resources = await socket_api.call("lovelace/resources")
    ours = [
        resource
        for resource in resources
        if urlsplit(resource["url"]).path == roomcanvas_demo.CARD_RESOURCE_PATH
    ]
    assert len(ours) == 1, resources
    assert ours[0]["type"] == "module"
    async with home.api.http.get(f"{home.base_url}{ours[0]['url']}") as response:
        assert response.status == 200
        assert "javascript" in response.content_type
        assert "roomcanvas-card" in await response.text()


async def test_dashboard_holds_the_card_in_its_first_view(home: DemoHome) -> None:
    async with home.socket() as socket_api:
        config = await socket_api.call("lovelace/config", url_path=home.dashboard_url_path)
    cards = roomcanvas_demo.dashboard_cards(config["views"][0])
    assert cards[0] == {"type": "custom:roomcanvas-card", "entry": home.entry["entry_id"]}


async def test_history_graph_shows_the_first_room_means_of_the_entry(home: DemoHome) -> None:
    async with home.socket() as socket_api:
        config = await socket_api.call("lovelace/config", url_path=home.dashboard_url_path)
        registry = await socket_api.call("config/entity_registry/list")
    room_means = [
        entity["entity_id"]
        for entity in registry
        if entity["config_entry_id"] == home.entry["entry_id"]
        and entity.get("translation_key") == "mean_temperature"
    ]
    graphs = [
        card
        for card in roomcanvas_demo.dashboard_cards(config["views"][0])
        if card["type"] == "history-graph"
    ]
    # The example home has a mean per room; the graph shows the first two.
    assert len(room_means) >= 2, registry
    assert [graph["entities"] for graph in graphs] == [room_means[:2]]


async def test_every_bundle_file_is_refused_without_a_token_and_served_with_one(
    home: DemoHome,
) -> None:
    async with home.socket() as socket_api:
        payload = await socket_api.call("roomcanvas/home", entry_id=home.entry["entry_id"])
    files: dict[str, str] = payload["files"]
    listed = payload["bundle"]["files"]
    assert files
    assert set(files) == set(listed)
    for name, url in files.items():
        async with home.api.http.get(f"{home.base_url}{url}") as response:
            assert response.status == 401, name
        async with home.api.http.get(
            f"{home.base_url}{url}",
            headers={"Authorization": f"Bearer {home.tokens.access_token}"},
        ) as response:
            assert response.status == 200, name
            body = await response.read()
        assert hashlib.sha256(body).hexdigest() == listed[name]["sha256"], name


#: Room means are rounded to 0.01 in their state; the snapshot of states may straddle one step.
MEAN_TOLERANCE = 0.02
#: How often the states are read again when one step of the simulation is half written.
STATE_SNAPSHOTS = 5


def room_mean_problems(
    states: dict[str, dict[str, Any]],
    means: dict[str, tuple[str, str]],
    simulated: dict[str, tuple[str, str]],
    outdoor: set[str],
    temperature_unit: str = "°C",
) -> list[str]:
    """What is wrong with the room means, judged by the simulated readings they come from.

    An indoor room's mean is a weighted mean of indoor readings, so it lies between the lowest
    and the highest of them; its ``sensor_mean`` is the mean of the readings it lists as its
    ``sources``. An outdoor room may also take the outside value: it lies between the lowest and
    the highest reading of all. A room with windows takes what they add, closed glass or open
    outdoor air, whose value its ``boundary`` attribute gives, as one more value to lie among.
    """
    problems: list[str] = []
    readings: dict[str, list[float]] = {}
    indoor: dict[str, list[float]] = {}
    for entity_id, (room, quantity) in simulated.items():
        value = float(states[entity_id]["state"])
        readings.setdefault(quantity, []).append(value)
        if room not in outdoor:
            indoor.setdefault(quantity, []).append(value)
    for entity_id, (room, quantity) in sorted(means.items()):
        state = states[entity_id]
        try:
            value = float(state["state"])
        except ValueError:
            problems.append(f"{entity_id} is {state['state']!r}, not a number")
            continue
        unit = state["attributes"]["unit_of_measurement"]
        if unit != {"temperature": temperature_unit, "humidity": "%"}[quantity]:
            problems.append(f"{entity_id} is in {unit}")
        pool = list(readings[quantity] if room in outdoor else indoor[quantity])
        if state["attributes"].get("boundary") is not None:
            # A window, closed (its glass) or open (outdoor air), is one more value the room
            # takes: on a cold day the room's value may lie below every indoor reading.
            pool.append(float(state["attributes"]["boundary"]))
        low, high = min(pool) - MEAN_TOLERANCE, max(pool) + MEAN_TOLERANCE
        if not low <= value <= high:
            problems.append(f"{entity_id} = {value} is outside its readings {low:.2f}-{high:.2f}")
        sources = state["attributes"]["sources"]
        if sources:
            mean = sum(float(states[source]["state"]) for source in sources) / len(sources)
            if abs(state["attributes"]["sensor_mean"] - mean) > MEAN_TOLERANCE:
                problems.append(
                    f"{entity_id}: sensor_mean {state['attributes']['sensor_mean']} is not the "
                    f"mean {mean:.2f} of its sources {sources}"
                )
    return problems


async def test_room_mean_entities_follow_the_readings_they_come_from(home: DemoHome) -> None:
    async with home.socket() as socket_api:
        registry = await socket_api.call("config/entity_registry/list")
    ours = [entity for entity in registry if entity["config_entry_id"] == home.entry["entry_id"]]
    # Unique ids name the room and quantity of a mean, the sensor and quantity of a simulated
    # reading (custom_components/roomcanvas/ids.py).
    parsed = {entity["entity_id"]: parse_unique_id(entity["unique_id"]) for entity in ours}
    means = {
        entity["entity_id"]: (parsed_id.subject, parsed_id.key)
        for entity in ours
        if entity.get("translation_key") in ("mean_temperature", "mean_humidity")
        and (parsed_id := parsed[entity["entity_id"]]) is not None
    }
    bundle = example_bundle()
    sensor_rooms = {sensor["sensor"]: sensor["room"] for sensor in bundle["sensors"]}
    simulated = {
        entity_id: (sensor_rooms[parsed_id.subject], parsed_id.key)
        for entity_id, parsed_id in parsed.items()
        if parsed_id is not None
        and parsed_id.kind == "simulated"
        and parsed_id.key in ("temperature", "humidity")
    }
    outdoor = {room["id"] for room in bundle["rooms"] if room["outdoor"]}
    rooms = {room["id"] for room in bundle["rooms"]}
    # Every room has a mean of each quantity its home measures.
    assert set(means.values()) == {
        (room, quantity) for room in rooms for quantity in ("temperature", "humidity")
    }
    assert {quantity for _, quantity in simulated.values()} == {"temperature", "humidity"}
    problems: list[str] = []
    for _ in range(STATE_SNAPSHOTS):
        states = {state["entity_id"]: state for state in await home.api.get("/api/states")}
        problems = room_mean_problems(states, means, simulated, outdoor, home.temperature_unit)
        if not problems:
            break
        await asyncio.sleep(1.0)
    assert problems == []


# --- The browser: the dashboard a user opens ---------------------------------------------------


async def test_dashboard_shows_the_card_not_an_error(desktop: DashboardPage) -> None:
    assert await desktop.card.count() == 1
    assert await desktop.page.evaluate("customElements.get('roomcanvas-card') !== undefined")
    assert await desktop.page.locator("hui-view hui-error-card").count() == 0
    assert await desktop.card.locator("[role=alert]").count() == 0


async def test_card_shows_the_unit_and_the_room_labels(
    home: DemoHome, desktop: DashboardPage
) -> None:
    await wait_for_drawing(desktop)
    unit = home.temperature_unit
    legend = await desktop.card.evaluate("card => card.shadowRoot.textContent")
    assert f"Temperature ({unit})" in legend
    # The labels the scene draws: each room's name and its mean in the user's unit.
    labels = await desktop.card.evaluate("card => card.sceneForTesting?.values?.rooms ?? null")
    assert labels is not None
    for room, name in (("living", "Living room"), ("kitchen", "Kitchen"), ("bedroom", "Bedroom")):
        assert labels[room]["name"] == name
        assert labels[room]["value"].endswith(unit), labels[room]
        float(labels[room]["value"].removesuffix(unit).strip())  # a number, not "–"


async def test_card_draws_its_canvas_on_desktop(desktop: DashboardPage) -> None:
    share = await wait_for_drawing(desktop)
    await desktop.screenshot()
    assert share >= MIN_DRAWN_SHARE, f"the card's canvas is blank ({share:.1%} drawn)"
    box = await desktop.canvas.bounding_box()
    assert box is not None
    assert box["width"] >= 300
    assert box["height"] >= 200


async def test_card_draws_its_canvas_on_a_phone(phone: DashboardPage) -> None:
    share = await wait_for_drawing(phone)
    await phone.screenshot()
    assert share >= MIN_DRAWN_SHARE, f"the card's canvas is blank ({share:.1%} drawn)"
    box = await phone.canvas.bounding_box()
    assert box is not None
    assert 300 <= box["width"] <= 390


async def assert_every_room_has_a_chip(dashboard: DashboardPage) -> None:
    """Every room of the demo home has a chip inside the canvas, and no two chips overlap."""
    layout = await chip_layout(dashboard)
    ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
    await dashboard.card.screenshot(path=str(ARTIFACTS_DIR / f"labels-{dashboard.name}.png"))
    assert_chips_in_place(layout)


async def test_every_room_has_a_chip_on_desktop(desktop: DashboardPage) -> None:
    await assert_every_room_has_a_chip(desktop)


async def test_every_room_has_a_chip_on_a_phone(phone: DashboardPage) -> None:
    await assert_every_room_has_a_chip(phone)


async def test_browser_console_has_no_roomcanvas_errors(
    desktop: DashboardPage, phone: DashboardPage
) -> None:
    # Once the cards have drawn (or given up), every error of their start is in.
    await wait_for_drawing(desktop)
    await wait_for_drawing(phone)
    errors = [
        error
        for error in desktop.console_errors + phone.console_errors
        if "roomcanvas" in error.lower()
    ]
    assert errors == []


async def test_dashboard_requests_nothing_beyond_home_assistant(
    home: DemoHome, desktop: DashboardPage, phone: DashboardPage
) -> None:
    await wait_for_drawing(desktop)
    await wait_for_drawing(phone)
    requested = desktop.requested_urls + phone.requested_urls
    assert any(urlsplit(url).path == roomcanvas_demo.CARD_RESOURCE_PATH for url in requested)
    elsewhere = {
        url
        for url in requested
        if urlsplit(url).scheme not in {"data", "blob"}
        and urlsplit(url).netloc != urlsplit(home.base_url).netloc
        and not is_frontend_error_report_source(url)
    }
    assert elsewhere == set(), desktop.console_errors + phone.console_errors


# --- The harness itself: the config-flow driver against the real flow --------------------------


async def test_flow_driver_stops_at_a_step_it_has_no_answer_for(home: DemoHome) -> None:
    with pytest.raises(DemoError, match="asks step 'user'"):
        await roomcanvas_demo.add_config_entry(home.api, {})


async def test_flow_driver_reports_a_refused_answer(home: DemoHome) -> None:
    answers = {"user": {"home": "custom"}, "custom": {"bundle_path": "no-such-home"}}
    with pytest.raises(DemoError, match=r"refused the answer to step 'custom'.*bundle_not_found"):
        await roomcanvas_demo.add_config_entry(home.api, answers)


async def test_flow_driver_returns_the_entry_that_exists_already(home: DemoHome) -> None:
    entry = await roomcanvas_demo.add_config_entry(home.api, roomcanvas_demo.EXAMPLE_HOME_ANSWERS)
    assert entry["entry_id"] == home.entry["entry_id"]


# --- Home Assistant's log after all of the above -----------------------------------------------


async def test_home_assistant_logged_no_roomcanvas_warnings_or_errors(
    home: DemoHome, desktop: DashboardPage, phone: DashboardPage
) -> None:
    problems = roomcanvas_demo.roomcanvas_problems(home.log_records())
    assert [record.text for record in problems] == []


async def test_tapping_a_room_opens_the_more_info_of_its_mean(
    home: DemoHome, desktop: DashboardPage
) -> None:
    await wait_for_drawing(desktop)
    point = await desktop.card.evaluate(
        """card => {
            const hook = card.sceneForTesting;
            const points = hook?.visibleFloorPoints('kitchen') ?? [];
            if (points.length === 0) return null;
            return hook.project(points[Math.floor(points.length / 2)]);
        }"""
    )
    assert point is not None, "the kitchen floor is not in view"
    box = await desktop.canvas.bounding_box()
    assert box is not None
    await desktop.page.mouse.click(box["x"] + point["x"], box["y"] + point["y"])
    async with home.socket() as socket_api:
        registry = await socket_api.call("config/entity_registry/list")
    kitchen = next(
        e["entity_id"]
        for e in registry
        if e["config_entry_id"] == home.entry["entry_id"]
        and parse_unique_id(e["unique_id"]) == EntityId("room", "kitchen", "temperature")
        and e["platform"] == "roomcanvas"
    )
    # Home Assistant's more-info dialog opens for the kitchen's mean temperature.
    await desktop.page.wait_for_function(
        """entityId => document.querySelector('home-assistant')?.shadowRoot
            ?.querySelector('ha-more-info-dialog')?._entityId === entityId""",
        arg=kitchen,
        timeout=10_000,
    )
    await desktop.page.keyboard.press("Escape")


def night_hours(
    end: float, rooms: Series, candidates: set[str], temperature_unit: str = "°C"
) -> tuple[str, float, float]:
    """A room of ``candidates`` and two night hours before ``end`` its mean differs at.

    Both moments have the sun more than 6° below the horizon, so the scene's light is the same
    at both and only the data can change the picture. The room and the two hours are the pair
    with the largest difference of the room's mean, among values inside 16-26 °C (61-79 °F):
    room values, so inside the card's default colour range too (it spans every indoor value of
    the history shown; beyond a range colours are clamped).
    """
    fahrenheit = temperature_unit == "°F"
    low, high = (61.0, 79.0) if fahrenheit else (16.0, 26.0)
    least = 0.3 * (1.8 if fahrenheit else 1.0)
    from custom_components.roomcanvas.sun import sun_position

    bundle = example_bundle()
    location = (bundle["location"]["latitude"], bundle["location"]["longitude"])
    best: tuple[float, str, float, float] = (0.0, "", 0.0, 0.0)
    for room, points in rooms.items():
        if room not in candidates:
            continue
        middles = [(s + e) / 2 for s, e in zip(points["start"], points["end"], strict=True)]
        elevations, _ = sun_position(middles, location[0], location[1])
        night = [
            (t, v)
            for t, v, elevation in zip(middles, points["value"], elevations, strict=True)
            if elevation < -6 and t < end - 3600 and low < v < high
        ]
        for t1, v1 in night:
            for t2, v2 in night:
                if abs(v1 - v2) > best[0]:
                    best = (abs(v1 - v2), room, t1, t2)
    difference, room, first, second = best
    assert difference >= least, (
        f"the night hours of {sorted(candidates)} differ by {difference:.2f} {temperature_unit}"
    )
    return room, first, second


async def test_moving_the_history_slider_changes_the_colours(
    home: DemoHome, desktop: DashboardPage
) -> None:
    await wait_for_drawing(desktop)
    # The card reads the history when the history bar opens: wait until it is all there.
    end, series = await backfilled_last_day(home)
    bar = desktop.card.locator("roomcanvas-time-bar")
    await bar.locator("button.history").click()
    slider = bar.locator("input.slider")
    await slider.wait_for(state="visible")
    # The rooms whose floor the view shows (with the history bar open, which may change the
    # canvas): only their colours can be seen to change.
    in_view: dict[str, list[dict[str, float]]] = await desktop.card.evaluate(
        """card => {
            const hook = card.sceneForTesting;
            const rooms = Object.keys(hook?.values?.rooms ?? {});
            return Object.fromEntries(rooms.map((room) => [
                room, (hook.visibleFloorPoints(room) ?? []).map((p) => hook.project(p)),
            ]));
        }"""
    )
    candidates = {room for room, points in in_view.items() if len(points) > 5}
    assert candidates, f"no room's floor is in view: {sorted(in_view)}"
    room, first, second = night_hours(end, series, candidates, home.temperature_unit)
    points = in_view[room]

    async def show(moment: float) -> tuple[str, list[tuple[int, int, int]]]:
        await slider.evaluate(
            """(slider, t) => {
                slider.value = String(t);
                slider.dispatchEvent(new Event('input', { bubbles: true }));
            }""",
            moment,
        )
        # The history has arrived and the scene shows the value at that moment.
        await desktop.page.wait_for_function(
            """([card, room]) => {
                const values = card.timeForTesting.values();
                return values !== undefined && values.rooms[room] !== null
                    && card.sceneForTesting?.values?.rooms[room]?.value !== '–';
            }""",
            arg=[await desktop.card.element_handle(), room],
            timeout=20_000,
        )
        await next_frames(desktop)
        label = await desktop.card.evaluate(
            "(card, room) => card.sceneForTesting.values.rooms[room].value", room
        )
        png = await desktop.canvas.screenshot()
        with Image.open(io.BytesIO(png)) as image:
            rgb = image.convert("RGB")
            right, bottom = rgb.width - 1, rgb.height - 1
            at = [(min(right, round(p["x"])), min(bottom, round(p["y"]))) for p in points]
            pixels = [rgb.getpixel(xy) for xy in at]
        return label, pixels

    first_label, first_pixels = await show(first)
    second_label, second_pixels = await show(second)
    assert first_label != second_label
    changed = [
        sum(abs(a - b) for a, b in zip(p, q, strict=True)) >= 6
        for p, q in zip(first_pixels, second_pixels, strict=True)
    ]
    assert sum(changed) / len(changed) > 0.8, (room, first_label, second_label)
    # Back to live for the tests after this one.
    await bar.locator("button.live").click()


#: Where the card's canvas, its frame and the history bar's parts are (page px), and which parts
#: overflow their own box or the bar its width.
HISTORY_LAYOUT_SCRIPT = """card => {
    const root = card.shadowRoot;
    const box = (r) => ({ left: r.left, top: r.top, right: r.right, bottom: r.bottom });
    const frame = root.querySelector('ha-card');
    const canvas = root.querySelector('canvas');
    const bar = root.querySelector('roomcanvas-time-bar:not([overlay])');
    const parts = [];
    let time = null;
    if (bar !== null) {
        const selector = 'button, select, input, label, .shown-time';
        for (const el of bar.shadowRoot.querySelectorAll(selector)) {
            const inline = getComputedStyle(el).display === 'inline';
            parts.push({
                name: el.tagName.toLowerCase() + '.' + el.className,
                box: box(el.getBoundingClientRect()),
                clipped: !inline && (el.scrollWidth > el.clientWidth
                    || el.scrollHeight > el.clientHeight),
            });
        }
        const shown = bar.shadowRoot.querySelector('.shown-time');
        if (shown !== null) {
            const range = document.createRange();
            range.selectNodeContents(shown);
            time = { box: box(range.getBoundingClientRect()), text: shown.textContent.trim() };
        }
    }
    const rows = bar === null ? [] : [...bar.shadowRoot.querySelectorAll('.row')];
    return {
        frame: box(frame.getBoundingClientRect()),
        canvas: canvas.getBoundingClientRect().height,
        parts,
        time,
        overflows: bar !== null && [bar, ...rows].some((e) => e.scrollWidth > e.clientWidth),
    };
}"""


async def test_opening_history_keeps_the_view_and_shows_the_whole_bar_on_desktop(
    desktop: DashboardPage,
) -> None:
    await check_history_layout(desktop)


async def test_opening_history_keeps_the_view_and_shows_the_whole_bar_on_a_phone(
    phone: DashboardPage,
) -> None:
    await check_history_layout(phone)


async def check_history_layout(dashboard: DashboardPage) -> None:
    """Opens History: the canvas keeps its height, the card grows, and every part of the bar
    lies inside the card, unclipped, the shown time whole."""
    size = dashboard.name
    await wait_for_drawing(dashboard)
    live = await dashboard.card.evaluate(HISTORY_LAYOUT_SCRIPT)
    bar = dashboard.card.locator("roomcanvas-time-bar")
    await bar.locator("button.history").click()
    await bar.locator("input.threshold-toggle").wait_for(state="visible")
    await next_frames(dashboard)
    opened = await dashboard.card.evaluate(HISTORY_LAYOUT_SCRIPT)
    ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
    await dashboard.page.screenshot(path=str(ARTIFACTS_DIR / f"dashboard-{size}-history.png"))
    # Back to live for the tests after this one (first: a failed check below must not skip it).
    await bar.locator("button.live").click()
    # Home Assistant's sections grid gave the card the rows it asked for: the view kept its height.
    assert abs(opened["canvas"] - live["canvas"]) <= 2, (live["canvas"], opened["canvas"])
    assert (
        opened["frame"]["bottom"] - opened["frame"]["top"]
        > live["frame"]["bottom"] - live["frame"]["top"]
    )
    assert len(opened["parts"]) > 10
    for part in opened["parts"]:
        assert box_inside(part["box"], opened["frame"]), part
        assert not part["clipped"], part
    assert not opened["overflows"]
    assert opened["time"] is not None
    assert box_inside(opened["time"]["box"], opened["frame"]), opened["time"]
    assert any(ch.isdigit() for ch in opened["time"]["text"]), opened["time"]


# --- One truth: the interpolated views, the labels and the entities agree ---------------------

#: Sensor values the bubble may differ by at the sensor's own position (half floats, filtering).
AT_SENSOR_TOLERANCE = 0.05
#: With a window of its room open, the field at a sensor may lie this share of the way from the
#: reading towards outdoor air (the baked volume's voxels around the sensor feel the window).
OPEN_WINDOW_PULL = 0.01
#: Behind closed glass, points this far from any window ...
FAR_FROM_WINDOWS_M = 1.0
#: ... read at most this much below the coldest indoor sensor.
BELOW_COLDEST_TOLERANCE = 0.5


def in_polygon(x: float, y: float, polygon: list[list[float]]) -> bool:
    """Even-odd rule, as the integration's room masks."""
    inside = False
    for (x1, y1), (x2, y2) in zip(polygon, polygon[1:] + polygon[:1], strict=True):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def window_distance(x: float, y: float, opening: dict[str, Any]) -> float:
    """Plan distance (m) from a point to an opening's span in its wall."""
    cx, cy = opening["center"][0], -opening["center"][2]
    # The span runs across the opening's normal (bundle axes: plan y = -Z).
    dx, dy = opening["normal"][2], opening["normal"][0]
    half = opening["width"] / 2
    t = max(-half, min(half, (x - cx) * dx + (y - cy) * dy))
    return float(((x - cx - t * dx) ** 2 + (y - cy - t * dy) ** 2) ** 0.5)


def points_far_from_windows(bundle: dict[str, Any], room: dict[str, Any]) -> list[list[float]]:
    """Points (bundle axes) 1.1 m above the room's floor, 0.25 m apart, more than
    FAR_FROM_WINDOWS_M from every opening to outside."""
    outdoor_rooms = {r["id"] for r in bundle["rooms"] if r["outdoor"]}
    exterior = [
        o
        for o in bundle["openings"]
        if any(side is None or side in outdoor_rooms for side in o["rooms"])
    ]
    level = next(lv for lv in bundle["levels"] if lv["id"] == room["level"])
    xs = [p[0] for p in room["polygon"]]
    ys = [p[1] for p in room["polygon"]]
    points = []
    x = min(xs) + 0.125
    while x < max(xs):
        y = min(ys) + 0.125
        while y < max(ys):
            if in_polygon(x, y, room["polygon"]) and all(
                window_distance(x, y, o) > FAR_FROM_WINDOWS_M for o in exterior
            ):
                points.append([x, level["elevation"] + 1.1, -y])
            y += 0.25
        x += 0.25
    return points


def label_number(text: str) -> Decimal:
    return Decimal(text.split(maxsplit=1)[0])


def one_decimal(state: str) -> Decimal:
    """A state as the card formats it: one decimal, halves away from zero (Intl's default)."""
    return Decimal(state).quantize(Decimal("0.1"), rounding=ROUND_HALF_UP)


AGREEMENT_SCRIPT = """async ({ sensors, points }) => {
    const card = document.getElementById('one-truth');
    const hook = card?.sceneForTesting;
    const live = hook?.live;
    if (hook === undefined || live === undefined) return null;
    const atSensors = {};
    for (const [id, position] of Object.entries(sensors)) atSensors[id] = hook.valueAt(position);
    const far = {};
    for (const [room, list] of Object.entries(points)) far[room] = list.map((p) => hook.valueAt(p));
    return { live, labels: hook.values?.rooms ?? {}, atSensors, far };
}"""


async def test_surfaces_labels_and_entities_tell_one_story(
    home: DemoHome, desktop: DashboardPage
) -> None:
    await wait_for_drawing(desktop)
    bundle = example_bundle()
    async with home.socket() as socket_api:
        answer = await socket_api.call("roomcanvas/home")
    # A card in surfaces mode beside the dashboard's, on the dashboard's own connection.
    await desktop.page.evaluate(
        """() => {
            const card = document.createElement('roomcanvas-card');
            card.id = 'one-truth';
            card.style.cssText =
                'position: fixed; left: 0; top: 0; width: 800px; height: 600px; z-index: 1000';
            card.setConfig({ type: 'custom:roomcanvas-card', mode: 'surfaces' });
            card.hass = document.querySelector('home-assistant').hass;
            document.body.append(card);
        }"""
    )
    indoor_sensors = {
        s["sensor"]: s["position"]
        for s in bundle["sensors"]
        if not s["outdoor"] and "temperature" in s["quantities"]
    }
    sensor_rooms = {s["sensor"]: s["room"] for s in bundle["sensors"]}
    points = {
        room["id"]: points_far_from_windows(bundle, room)
        for room in bundle["rooms"]
        if not room["outdoor"]
    }
    arguments = {"sensors": indoor_sensors, "points": points}
    await desktop.page.wait_for_function(
        """sensors => {
            const hook = document.getElementById('one-truth')?.sceneForTesting;
            return hook?.live !== undefined
                && Object.values(sensors).every((p) => hook.valueAt(p) !== null);
        }""",
        arg=indoor_sensors,
        timeout=DRAW_TIMEOUT_S * 1000,
    )
    # Kelvin tolerances in the home's unit.
    degree = 1.8 if home.temperature_unit == "°F" else 1.0
    problems: list[str] = ["not checked"]
    for _ in range(STATE_SNAPSHOTS):
        states = {state["entity_id"]: state for state in await home.api.get("/api/states")}
        seen = await desktop.page.evaluate(AGREEMENT_SCRIPT, arguments)
        assert seen is not None
        problems = []
        live = seen["live"]
        sensors = live["sensors"]
        for sensor_id in indoor_sensors:
            reading = sensors[sensor_id]["temperature"]
            if reading["value"] is None:
                problems.append(f"{sensor_id} has no value: {reading['problem']}")
                continue
            # The integration's value is the entity's reading (the example has no offsets) ...
            source = states[reading["entity_id"]]["state"]
            if abs(float(source) - reading["value"]) > 1e-6:
                problems.append(f"{sensor_id}: pushed {reading['value']}, its entity says {source}")
            # ... and the field at the sensor's own place is that value, but for the pull of
            # outdoor air through a window of its room that stands open.
            drawn = seen["atSensors"][sensor_id]
            room_value = live["rooms"][sensor_rooms[sensor_id]]["temperature"]
            pull = 0.0
            if room_value["open"] and drawn is not None:
                towards = room_value["boundary"] - reading["value"]
                pull = (drawn - reading["value"]) / towards if towards else 0.0
            off = None if drawn is None else abs(drawn - reading["value"])
            if off is None or (
                off > AT_SENSOR_TOLERANCE * degree and not 0.0 <= pull <= OPEN_WINDOW_PULL
            ):
                problems.append(f"{sensor_id}: drawn {drawn} at the sensor, reading {source}")
        for room in bundle["rooms"]:
            entity = answer["rooms"][room["id"]]["temperature"]
            state = states[entity]["state"]
            label = seen["labels"][room["id"]]["value"]
            if label_number(label) != one_decimal(state):
                problems.append(f"{room['id']}: label {label!r}, entity {state}")
            pushed = live["rooms"][room["id"]]["temperature"]["value"]
            if pushed != float(state):
                problems.append(f"{room['id']}: pushed {pushed}, entity {state}")
        coldest = min(sensors[s]["temperature"]["value"] for s in indoor_sensors)
        for room_id, values in seen["far"].items():
            if live["rooms"][room_id]["temperature"]["open"]:
                continue  # outdoor air comes in: nothing to promise
            floor = coldest - BELOW_COLDEST_TOLERANCE * degree
            low = [v for v in values if v is not None and v < floor]
            if low:
                problems.append(
                    f"{room_id}: {min(low):.2f} far from its windows, coldest {coldest}"
                )
        if not problems:
            break
        # The simulation moved on between the reads: look again.
        await asyncio.sleep(1.0)
    assert problems == []
    # A tap on the living room's floor: the bubble says what the field says there.
    card = desktop.page.locator("#one-truth")
    point = await card.evaluate(
        """card => {
            const hook = card.sceneForTesting;
            const points = hook.visibleFloorPoints('living');
            return points.length === 0 ? null : hook.project(points[Math.floor(points.length / 2)]);
        }"""
    )
    assert point is not None, "the living room's floor is not in view"
    box = await card.bounding_box()
    assert box is not None
    await desktop.page.mouse.click(box["x"] + point["x"], box["y"] + point["y"])
    bubble = await card.evaluate(
        """async card => {
            for (let i = 0; i < 100 && card.sceneForTesting?.bubble === undefined; i += 1)
                await new Promise((resolve) => setTimeout(resolve, 50));
            const state = card.sceneForTesting?.bubble;
            if (state === undefined) return null;
            return { text: state.value, room: state.roomName,
                     value: card.sceneForTesting.valueAt(state.samplePoint) };
        }"""
    )
    assert bubble is not None, "no value bubble opened"
    assert bubble["room"] == "Living room"
    assert label_number(bubble["text"]) == Decimal(f"{bubble['value']:.1f}")
    ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
    await card.screenshot(path=str(ARTIFACTS_DIR / f"one-truth-{home.unit_system}.png"))
    await desktop.page.evaluate("() => document.getElementById('one-truth')?.remove()")
