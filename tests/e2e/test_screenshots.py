"""Screenshots of the card as a user sees it, each checked by what it shows: on a desktop
(1280 x 800) and on a phone (390 x 844, touch, device pixel ratio 2), every mode, History open,
the threshold view and the card editor in Home Assistant's edit-card dialog.

Each test saves its picture as ``artifacts/e2e/screens/<device>-<what>.png`` (the card, or the
editor's dialog) and checks it: every room of the home has a chip inside the canvas, clear of the
other chips and of the buttons over the view; the legend says the quantity, the unit and the range
(the threshold view's the share of the time, 0-100 %); every visible part of the card lies inside
the card, unclipped, and can be scrolled into the window; the colouring modes drew colour (on
the desktop: the rooms' floors are not the plain model's, and in rooms mode in the colour the
legend gives their values). With ``ROOMCANVAS_SCREENS_DIR`` set,
the pictures are also written there, made small (256 colours, dithered) for the README
(``docs/images/screens/``; see docs/e2e.md for the command).

The dashboard's two pages (conftest.py) serve every test: a mode is shown by saving the card's
configuration in the dashboard and reloading the page.
"""

from __future__ import annotations

import io
import itertools
import os
import re
import statistics
from collections.abc import AsyncIterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
import pytest_asyncio
from PIL import Image
from roomcanvas_demo import CARD_TYPE, DemoHome

from .card_checks import (
    DRAW_TIMEOUT_S,
    MIN_DRAWN_SHARE,
    Box,
    assert_chips_in_place,
    backfilled_last_day,
    box_inside,
    boxes_overlap,
    chip_layout,
    example_rooms,
    image_drawn_share,
    next_frames,
    wait_for_drawing,
)
from .conftest import ARTIFACTS_DIR, DashboardPage

pytestmark = pytest.mark.asyncio(loop_scope="module")

#: Where the pictures of this module go (ignored by git).
SCREENS_DIR = ARTIFACTS_DIR / "screens"
#: A folder to copy the pictures to, made small (the README's come from there).
SCREENS_ENV = "ROOMCANVAS_SCREENS_DIR"
DEVICES = ("desktop", "phone")
#: The modes besides the default one (rooms), in the order they are shown.
OTHER_MODES = ("plain", "surfaces", "volume", "slice")


@dataclass
class Screens:
    """The dashboard's pages and the card configuration each shows."""

    home: DemoHome
    pages: dict[str, DashboardPage]
    #: The card's options as saved in the dashboard, and as each page loaded them.
    saved: dict[str, Any] = field(default_factory=dict)
    loaded: dict[str, dict[str, Any]] = field(default_factory=dict)

    async def show(self, device: str, options: dict[str, Any]) -> DashboardPage:
        """The page of ``device`` showing the card with ``options``, drawn.

        New options are saved in the dashboard; the page reloads when it shows others (one
        page at a time: two pages drawing at once on a machine's few cores take longer).
        """
        if options != self.saved:
            async with self.home.socket() as socket_api:
                url_path = self.home.dashboard_url_path
                config = await socket_api.call("lovelace/config", url_path=url_path)
                cards = config["views"][0]["sections"][0]["cards"]
                assert cards[0]["type"] == CARD_TYPE, cards
                cards[0] = {"type": CARD_TYPE, "entry": self.home.entry["entry_id"], **options}
                await socket_api.call("lovelace/config/save", url_path=url_path, config=config)
            self.saved = dict(options)
        if self.loaded.get(device, {}) != options:
            await self.reload(device, options)
        dashboard = self.pages[device]
        share = await wait_for_drawing(dashboard)
        assert share >= MIN_DRAWN_SHARE, f"the card's canvas is blank ({share:.1%} drawn)"
        return dashboard

    async def reload(self, device: str, options: dict[str, Any]) -> None:
        dashboard = self.pages[device]
        await dashboard.page.goto(self.home.dashboard_url)
        await dashboard.card.wait_for(state="attached")
        dashboard.drawn_share = None
        self.loaded[device] = dict(options)


@pytest_asyncio.fixture(loop_scope="module", scope="module")
async def screens(
    home: DemoHome, desktop: DashboardPage, phone: DashboardPage
) -> AsyncIterator[Screens]:
    # Both pages opened the dashboard as the harness saved it: the card with its defaults.
    yield Screens(home=home, pages={"desktop": desktop, "phone": phone})


def made_small(source: Path, target: Path) -> None:
    """A copy of a screenshot in 256 colours, dithered (a third of the size; the README's)."""
    with Image.open(source) as image:
        rgb = image.convert("RGB")
        palette = rgb.quantize(colors=256, method=Image.Quantize.MEDIANCUT)
        small = rgb.quantize(palette=palette, dither=Image.Dither.FLOYDSTEINBERG)
    target.parent.mkdir(parents=True, exist_ok=True)
    small.save(target, optimize=True)


async def save_screen(dashboard: DashboardPage, what: str, clip: Box | None = None) -> Path:
    """Save the card (or the page's region ``clip``) as <device>-<what>.png; return its path."""
    SCREENS_DIR.mkdir(parents=True, exist_ok=True)
    path = SCREENS_DIR / f"{dashboard.name}-{what}.png"
    if clip is None:
        await dashboard.card.screenshot(path=str(path))
    else:
        region = {
            "x": clip["left"],
            "y": clip["top"],
            "width": clip["right"] - clip["left"],
            "height": clip["bottom"] - clip["top"],
        }
        await dashboard.page.screenshot(path=str(path), clip=region)  # type: ignore[arg-type]
    copies = os.environ.get(SCREENS_ENV, "").strip()
    if copies:
        made_small(path, Path(copies) / path.name)
    return path


# --- What the card shows ------------------------------------------------------------------------

#: Every visible element of the card's shadow root and of the shadow roots inside it (the time
#: bar's): its box, whether its content is cut, and the card's frame and the window.
PARTS_SCRIPT = """card => {
    const box = (r) => ({ left: r.left, top: r.top, right: r.right, bottom: r.bottom });
    const parts = [];
    const visit = (root, where) => {
        for (const el of root.querySelectorAll('*')) {
            if (['STYLE', 'OPTION', 'CANVAS'].includes(el.tagName)) continue;
            if (el.closest('svg') !== null && el.tagName !== 'svg') continue;
            const r = el.getBoundingClientRect();
            const style = getComputedStyle(el);
            if (el.shadowRoot) visit(el.shadowRoot, where + el.tagName.toLowerCase() + ' ');
            if (r.width === 0 || r.height === 0 || style.visibility === 'hidden') continue;
            const text = el.childElementCount === 0 && el.textContent.trim() !== '';
            const control = ['BUTTON', 'SELECT', 'INPUT', 'LABEL'].includes(el.tagName);
            const inline = style.display === 'inline';
            parts.push({
                name: where + el.tagName.toLowerCase() + (el.className.baseVal === undefined
                    && el.className ? '.' + el.className.split(' ').join('.') : ''),
                box: box(r),
                clipped: (text || control) && !inline && el.tagName !== 'INPUT'
                    && (el.scrollWidth > el.clientWidth + 1
                        || el.scrollHeight > el.clientHeight + 1),
            });
        }
    };
    visit(card.shadowRoot, '');
    return {
        frame: box(card.shadowRoot.querySelector('ha-card').getBoundingClientRect()),
        parts,
        window: { left: 0, top: 0, right: window.innerWidth, bottom: window.innerHeight },
    };
}"""

#: Scrolls each row of the history bar (and the legend) into view: whether it is then inside the
#: window and not covered (the element at its centre is inside it).
REACH_SCRIPT = """card => {
    const inside = (el, hit) => {
        for (let n = hit; n !== null; n = n.parentNode ?? n.host ?? null) if (n === el) return true;
        return false;
    };
    const deepHit = (x, y) => {
        let hit = document.elementFromPoint(x, y);
        while (hit?.shadowRoot) {
            const inner = hit.shadowRoot.elementFromPoint(x, y);
            if (inner === null || inner === hit) break;
            hit = inner;
        }
        return hit;
    };
    const root = card.shadowRoot;
    const bar = root.querySelector('roomcanvas-time-bar:not([overlay])');
    const rows = [
        ...root.querySelectorAll('.legend'),
        ...(bar?.shadowRoot.querySelectorAll('.row') ?? []),
    ];
    return rows.map((row) => {
        row.scrollIntoView({ block: 'nearest' });
        const r = row.getBoundingClientRect();
        const hit = deepHit((r.left + r.right) / 2, (r.top + r.bottom) / 2);
        return {
            row: row.className,
            box: { left: r.left, top: r.top, right: r.right, bottom: r.bottom },
            reached: r.top >= 0 && r.bottom <= window.innerHeight
                && r.left >= 0 && r.right <= window.innerWidth,
            covered: !inside(row, hit),
            by: hit === null ? null : hit.tagName.toLowerCase(),
        };
    });
}"""

#: The legend as shown: its title lines, its tick labels and where they sit along the bar.
LEGEND_SCRIPT = """card => {
    const legend = card.shadowRoot.querySelector('.legend');
    if (legend === null) return null;
    const title = legend.querySelector('.legend-title');
    const range = legend.querySelector('.legend-range');
    const bar = legend.querySelector('.legend-bar').getBoundingClientRect();
    return {
        share: legend.classList.contains('share'),
        title: [...title.childNodes].filter((n) => n.nodeType === Node.TEXT_NODE)
            .map((n) => n.textContent).join('').trim(),
        range: range.textContent.trim(),
        ticks: [...legend.querySelectorAll('.legend-ticks span')].map((tick) => {
            const r = tick.getBoundingClientRect();
            const at = ((r.left + r.right) / 2 - bar.left) / bar.width;
            return { text: tick.textContent.trim(), at };
        }),
        below: legend.querySelector('.out.below')?.textContent.trim() ?? null,
        above: legend.querySelector('.out.above')?.textContent.trim() ?? null,
    };
}"""


def number(text: str) -> float:
    """A number as the card writes it (en-GB: a point, maybe a minus sign)."""
    match = re.search(r"[-\u2212]?\d+(?:\.\d+)?", text)
    assert match is not None, text
    return float(match.group().replace("\u2212", "-"))


async def check_parts(dashboard: DashboardPage) -> None:
    """Every visible part of the card lies inside the card and the window's width, none cut;
    the legend and every row of the history bar can be scrolled into the window, uncovered."""
    seen = await dashboard.card.evaluate(PARTS_SCRIPT)
    frame = seen["frame"]
    assert len(seen["parts"]) > 5, seen
    problems = [
        part
        for part in seen["parts"]
        if part["clipped"]
        or not box_inside(part["box"], frame)
        or part["box"]["left"] < -0.5
        or part["box"]["right"] > seen["window"]["right"] + 0.5
    ]
    assert problems == [], (frame, problems)
    reach = await dashboard.card.evaluate(REACH_SCRIPT)
    assert [row for row in reach if not row["reached"] or row["covered"]] == [], reach


#: The boxes of the buttons over the view (the time bar's chip, reset, views, the slice's
#: height), in CSS px from the canvas's top left.
CONTROLS_SCRIPT = """card => {
    const root = card.shadowRoot;
    const canvas = root.querySelector('canvas').getBoundingClientRect();
    const stage = root.querySelector('.stage');
    const parts = [...stage.children].flatMap((child) => {
        if (child.tagName === 'CANVAS') return [];
        return child.matches('.views') ? [...child.children] : [child];
    });
    return parts.map((p) => p.getBoundingClientRect()).filter((r) => r.width > 0)
        .map((r) => ({ left: r.left - canvas.left, top: r.top - canvas.top,
                       right: r.right - canvas.left, bottom: r.bottom - canvas.top }));
}"""


async def check_chips(dashboard: DashboardPage) -> dict[str, Any]:
    """Every room has a chip inside the canvas, clear of the other chips and of the buttons over
    the view; returns the layout."""
    layout = await chip_layout(dashboard)
    assert_chips_in_place(layout)
    controls: list[Box] = await dashboard.card.evaluate(CONTROLS_SCRIPT)
    assert controls, "no buttons over the view"
    for chip in layout["chips"]:
        for control in controls:
            assert not boxes_overlap(chip["box"], control), (chip, control)
    return layout


async def check_legend(dashboard: DashboardPage, unit: str) -> dict[str, Any]:
    """The legend of a colouring mode: quantity and unit, the automatic range, ticks inside it
    in order along the bar; returns it."""
    legend: dict[str, Any] | None = await dashboard.card.evaluate(LEGEND_SCRIPT)
    assert legend is not None, "no legend"
    assert not legend["share"]
    assert legend["title"] == f"Temperature ({unit})", legend
    match = re.fullmatch(rf"auto (\S+)–(\S+) {re.escape(unit)}", legend["range"])
    assert match is not None, legend
    low, high = number(match[1]), number(match[2])
    assert low < high, legend
    ticks = [number(tick["text"]) for tick in legend["ticks"]]
    assert len(ticks) >= 3, legend
    assert ticks == sorted(ticks) and low <= ticks[0] and ticks[-1] <= high, legend
    places = [tick["at"] for tick in legend["ticks"]]
    assert places == sorted(places) and places[0] >= -0.01 and places[-1] <= 1.01, legend
    # Values beyond the range are named at its ends.
    if legend["below"] is not None:
        assert number(legend["below"]) < low and legend["below"].endswith(unit), legend
    if legend["above"] is not None:
        assert number(legend["above"]) > high and legend["above"].endswith(unit), legend
    return legend


async def floor_colours(
    dashboard: DashboardPage, layout: dict[str, Any]
) -> dict[str, tuple[int, int, int]]:
    """Each room's median colour over the points of its floor in view, clear of the chips and
    of the buttons over the view."""
    png = await dashboard.canvas.screenshot()
    with Image.open(io.BytesIO(png)) as image:
        frame = image.convert("RGB")
    scale = frame.width / layout["width"]
    points: dict[str, list[dict[str, float]]] = await dashboard.card.evaluate(
        """(card, rooms) => {
            const hook = card.sceneForTesting;
            return Object.fromEntries(rooms.map((room) => [
                room, hook.visibleFloorPoints(room).map((p) => hook.project(p)),
            ]));
        }""",
        example_rooms(),
    )
    margin = 4
    covers = [chip["box"] for chip in layout["chips"]] + await dashboard.card.evaluate(
        CONTROLS_SCRIPT
    )
    colours: dict[str, tuple[int, int, int]] = {}
    for room, projected in points.items():
        pixels: list[tuple[int, int, int]] = [
            frame.getpixel((round(p["x"] * scale), round(p["y"] * scale)))
            for p in projected
            if 0 <= p["x"] * scale < frame.width - 0.5
            and 0 <= p["y"] * scale < frame.height - 0.5
            and not any(
                box["left"] - margin <= p["x"] <= box["right"] + margin
                and box["top"] - margin <= p["y"] <= box["bottom"] + margin
                for box in covers
            )
        ]
        if len(pixels) >= 3:
            red, green, blue = (round(statistics.median(p[i] for p in pixels)) for i in range(3))
            colours[room] = (red, green, blue)
    return colours


def legend_colour(bar: Image.Image, legend: dict[str, Any], value: float) -> tuple[int, ...]:
    """The colour the legend's bar gives ``value`` (its ends beyond the range)."""
    ticks = [(number(tick["text"]), tick["at"]) for tick in legend["ticks"]]
    if value <= ticks[0][0]:
        at = ticks[0][1] if value == ticks[0][0] else 0.0
    elif value >= ticks[-1][0]:
        at = ticks[-1][1] if value == ticks[-1][0] else 1.0
    else:
        (v1, a1), (v2, a2) = next(
            (a, b) for a, b in itertools.pairwise(ticks) if a[0] <= value <= b[0]
        )
        at = a1 + (a2 - a1) * (value - v1) / (v2 - v1)
    x = min(bar.width - 1, max(0, round(at * (bar.width - 1))))
    pixel: tuple[int, ...] = bar.convert("RGB").getpixel((x, bar.height // 2))  # type: ignore[assignment]
    return pixel


# --- The tests ----------------------------------------------------------------------------------

type Floors = dict[str, tuple[int, int, int]]

#: The device whose pictures are checked for colour (the phone's show the same scene).
COLOUR_CHECKED_ON = "desktop"
#: The rooms' floor colours per mode, as the mode's test saw them on that device.
FLOORS: dict[str, Floors] = {}
#: A floor "shows something else" when its colour differs by this much (sum over R, G, B).
FLOOR_CHANGE = 30
#: The legend's colours at least this far from grey (|R - B|) are clearly blue or red.
CLEAR_TINT = 80


def assert_floors_differ(coloured: Floors, plain: Floors, mode: str) -> None:
    """A colouring mode draws over the plain model: most rooms' floors look different."""
    common = [room for room in coloured if room in plain]
    changed = [
        room
        for room in common
        if sum(abs(a - b) for a, b in zip(coloured[room], plain[room], strict=True)) >= FLOOR_CHANGE
    ]
    assert len(common) >= len(example_rooms()) / 2, (mode, coloured, plain)
    assert len(changed) >= len(common) / 2, (mode, coloured, plain)


async def check_mode(screens: Screens, device: str, mode: str) -> None:
    """A mode's picture: the chips, the legend (none in plain), every part in place, no status
    or error over the view, and the colour drawn."""
    dashboard = await screens.show(device, {} if mode == "rooms" else {"mode": mode})
    layout = await check_chips(dashboard)
    await next_frames(dashboard)
    await save_screen(dashboard, mode)
    await check_parts(dashboard)
    assert await dashboard.card.locator("[role=alert], p.status").count() == 0
    if mode == "plain":
        assert await dashboard.card.locator(".legend").count() == 0
    else:
        legend = await check_legend(dashboard, screens.home.temperature_unit)
    if device == COLOUR_CHECKED_ON:
        floors = await floor_colours(dashboard, layout)
        FLOORS[mode] = floors
        if mode == "plain":
            for other, coloured in FLOORS.items():
                if other != "plain":
                    assert_floors_differ(coloured, floors, other)
        elif "plain" in FLOORS:
            assert_floors_differ(floors, FLOORS["plain"], mode)
        if mode == "rooms":
            await check_room_colours(dashboard, legend, floors)
    if mode == "slice":
        height = dashboard.card.locator(".stage label.slice span")
        assert re.fullmatch(r"\d\.\d\d m", (await height.inner_text()).strip())


async def check_room_colours(
    dashboard: DashboardPage, legend: dict[str, Any], floors: Floors
) -> None:
    """Rooms mode: a room whose value the legend shows clearly blue (red) has a blue (red)
    floor."""
    png = await dashboard.card.locator(".legend-bar").screenshot()
    values: dict[str, str] = await dashboard.card.evaluate(
        """card => Object.fromEntries(Object.entries(card.sceneForTesting.values.rooms)
            .map(([room, label]) => [room, label.value]))"""
    )
    with Image.open(io.BytesIO(png)) as bar:
        bar.load()
        for room, text in values.items():
            if room not in floors or not any(ch.isdigit() for ch in text):
                continue
            red, _, blue = legend_colour(bar, legend, number(text))
            if abs(red - blue) < CLEAR_TINT:
                continue  # near the middle of the scale: too pale to tell under the light
            floor_red, _, floor_blue = floors[room]
            assert (floor_red - floor_blue) * (red - blue) > 0, (room, text, floors[room])
            assert abs(floor_red - floor_blue) >= 10, (room, text, floors[room])


@pytest.mark.parametrize("device", DEVICES)
async def test_rooms_mode(screens: Screens, device: str) -> None:
    await check_mode(screens, device, "rooms")


@pytest.mark.parametrize("device", DEVICES)
async def test_history_open(screens: Screens, device: str) -> None:
    dashboard = await screens.show(device, {})
    await backfilled_last_day(screens.home)
    bar = dashboard.card.locator("roomcanvas-time-bar")
    await bar.locator("button.history").click()
    await bar.locator("input.threshold-toggle").wait_for(state="visible")
    await wait_for_history(dashboard)
    await next_frames(dashboard)
    await save_screen(dashboard, "history")
    await check_parts(dashboard)
    await check_chips(dashboard)
    await check_legend(dashboard, screens.home.temperature_unit)
    shown = (await bar.locator(".shown-time").inner_text()).strip()
    assert any(ch.isdigit() for ch in shown), shown


async def wait_for_history(dashboard: DashboardPage) -> None:
    """Until the history of the range has come in and the bar says nothing is loading."""
    await dashboard.page.wait_for_function(
        """card => {
            const history = card.timeForTesting;
            const bar = card.shadowRoot.querySelector('roomcanvas-time-bar:not([overlay])');
            return history !== undefined && !history.loading && history.error === null
                && history.values() !== undefined
                && bar?.shadowRoot.querySelector('.note') === null;
        }""",
        arg=await dashboard.card.element_handle(),
        timeout=DRAW_TIMEOUT_S * 1000,
    )


@pytest.mark.parametrize("device", DEVICES)
async def test_threshold_view(screens: Screens, device: str) -> None:
    dashboard = await screens.show(device, {})
    await backfilled_last_day(screens.home)
    bar = dashboard.card.locator("roomcanvas-time-bar")
    if await bar.locator("input.threshold-toggle").count() == 0:
        await bar.locator("button.history").click()
    toggle = bar.locator("input.threshold-toggle")
    await toggle.check()
    await wait_for_history(dashboard)
    await next_frames(dashboard)
    await save_screen(dashboard, "threshold")
    await check_parts(dashboard)
    await check_chips(dashboard)
    unit = screens.home.temperature_unit
    threshold = await bar.locator("input.threshold-value").input_value()
    legend = await dashboard.card.evaluate(LEGEND_SCRIPT)
    assert legend is not None and legend["share"], legend
    assert re.fullmatch(rf"Share of the time above (\S+) {re.escape(unit)}", legend["title"]), (
        legend
    )
    assert number(legend["title"]) == float(threshold), (legend, threshold)
    assert legend["range"] == "0–100 %", legend
    assert [tick["text"] for tick in legend["ticks"]] == ["0", "25", "50", "75", "100"], legend
    # Every room's chip gives its share.
    labels: dict[str, str] = await dashboard.card.evaluate(
        """card => Object.fromEntries(Object.entries(card.sceneForTesting.values.rooms)
            .map(([room, label]) => [room, label.value]))"""
    )
    assert sorted(labels) == example_rooms(), labels
    for room, text in labels.items():
        match = re.fullmatch(rf"(\d+) % above (\S+) {re.escape(unit)}", text)
        assert match is not None and 0 <= int(match[1]) <= 100, (room, text)
        assert float(match[2]) == float(threshold), (room, text)
    # Back to live for the tests after this one.
    await toggle.uncheck()
    await bar.locator("button.live").click()
    share = image_drawn_share(await dashboard.canvas.screenshot())
    assert share >= MIN_DRAWN_SHARE


@pytest.mark.parametrize(
    ("device", "mode"),
    [(device, mode) for mode in OTHER_MODES for device in DEVICES],
    ids=[f"{device}-{mode}" for mode in OTHER_MODES for device in DEVICES],
)
async def test_mode(screens: Screens, device: str, mode: str) -> None:
    await check_mode(screens, device, mode)


#: The editor's fields as shown: each selector's label, value, switch state and the texts it
#: shows (text in view: a closed list's choices are not).
EDITOR_SCRIPT = """editor => {
    const shown = (root) => {
        const texts = [];
        const walk = (node) => {
            for (const child of node.childNodes) {
                if (child.nodeType === Node.TEXT_NODE && child.textContent.trim() !== '') {
                    const range = document.createRange();
                    range.selectNodeContents(child);
                    const r = range.getBoundingClientRect();
                    // A text right in a shadow root is styled as its host.
                    const owner = child.parentElement ?? child.parentNode.host;
                    const style = getComputedStyle(owner);
                    if (r.width > 0 && r.height > 0 && style.visibility !== 'hidden'
                        && style.opacity !== '0') texts.push(child.textContent.trim());
                }
                if (child.shadowRoot) walk(child.shadowRoot);
                walk(child);
            }
        };
        walk(root.shadowRoot ?? root);
        return texts;
    };
    const find = (root, selector) => {
        for (const el of root.querySelectorAll('*')) {
            if (el.matches(selector)) return el;
            const inner = el.shadowRoot && find(el.shadowRoot, selector);
            if (inner) return inner;
        }
        return null;
    };
    const fields = {};
    const visit = (root) => {
        for (const el of root.querySelectorAll('*')) {
            if (el.tagName === 'HA-SELECTOR' && el.label) {
                const toggle = find(el.shadowRoot ?? el, 'ha-switch');
                fields[el.label] = {
                    value: el.value ?? null,
                    checked: toggle === null ? null : toggle.checked,
                    shown: shown(el),
                };
            }
            if (el.shadowRoot) visit(el.shadowRoot);
        }
    };
    visit(editor);
    return fields;
}"""


@pytest.mark.parametrize("device", DEVICES)
async def test_editor(screens: Screens, device: str) -> None:
    dashboard = await screens.show(device, {})
    page = dashboard.page
    # The dashboard's edit mode, then the card's own edit dialog.
    await page.goto(f"{screens.home.dashboard_url}?edit=1")
    screens.loaded.pop(device, None)
    await page.locator("hui-card-edit-mode:has(roomcanvas-card)").click()
    editor = page.locator("roomcanvas-card-editor")
    await editor.locator(":scope > ha-form").wait_for(state="visible")
    # The homes are listed: the entry field names the home.
    await page.wait_for_function(
        """editor => {
            const text = (n) => [...n.querySelectorAll('*')].map((c) =>
                c.shadowRoot ? text(c.shadowRoot) : '').join('') + n.textContent;
            return text(editor).includes('Example home');
        }""",
        arg=await editor.element_handle(),
        polling=250,
    )
    # The dialog's panel: the largest box round the editor smaller than the window (a phone's
    # dialog fills the window). Home Assistant's releases build the dialog differently.
    dialog = await editor.evaluate(
        """editor => {
            const area = (r) => r.width * r.height;
            const whole = { left: 0, top: 0, right: innerWidth, bottom: innerHeight };
            let best = null;
            // Up the flattened tree: a slotted element's box is inside its slot's.
            for (let n = editor; n; n = n.assignedSlot ?? n.parentNode ?? n.host ?? null) {
                if (!(n instanceof Element)) continue;
                const r = n.getBoundingClientRect();
                if (area(r) === 0 || area(r) > 0.95 * innerWidth * innerHeight) continue;
                if (best === null || area(r) > area(best)) best = r;
            }
            if (best === null || best.width < innerWidth / 2) return whole;
            return {
                left: Math.max(0, best.left), top: Math.max(0, best.top),
                right: Math.min(innerWidth, best.right), bottom: Math.min(innerHeight, best.bottom),
            };
        }"""
    )
    # The dialog's preview is the card itself: where the picture shows it (a phone shows the
    # form alone, the preview below it), drawn with its chips laid out.
    preview = page.locator("hui-dialog-edit-card roomcanvas-card")
    box = await preview.bounding_box()
    if box is not None and box["y"] < dialog["bottom"] and box["y"] + box["height"] > dialog["top"]:
        await page.wait_for_function(
            """([card, rooms]) => card.sceneForTesting?.labelLayout().length === rooms""",
            arg=[await preview.element_handle(), len(example_rooms())],
            timeout=DRAW_TIMEOUT_S * 1000,
            polling=250,
        )
    # Home Assistant's form loads each selector's element on demand: wait until every toggle
    # of the form is drawn as a switch before reading and picturing it.
    toggles = ("Room labels", "Sensor markers", "Time bar (history and playback)", "Discrete steps")
    await page.wait_for_function(
        f"""([editor, toggles]) => {{
            const fields = ({EDITOR_SCRIPT})(editor);
            return toggles.every((t) => fields[t] !== undefined && fields[t].checked !== null);
        }}""",
        arg=[await editor.element_handle(), list(toggles)],
        timeout=DRAW_TIMEOUT_S * 1000,
        polling=250,
    )
    await next_frames(dashboard)
    await save_screen(dashboard, "editor", clip=dialog)
    fields = await editor.evaluate(EDITOR_SCRIPT)
    # The effective values: the defaults where the card's configuration has none.
    assert fields["Colouring"]["value"] == "rooms", fields
    for label, text, others in (
        ("Colouring", "Room means", ("Surfaces (interpolated)", "None (the model only)")),
        ("RoomCanvas home", "Example home", ()),
        ("Quantity", "Temperature", ("Humidity",)),
    ):
        assert text in fields[label]["shown"], (label, fields[label])
        assert not set(others) & set(fields[label]["shown"]), (label, fields[label])
    for toggle in ("Room labels", "Sensor markers", "Time bar (history and playback)"):
        assert fields[toggle]["checked"] is True, (toggle, fields)
    assert fields["Discrete steps"]["checked"] is False, fields
    assert fields["Wall height"]["value"] == 1.4, fields
    assert isinstance(fields["Comfort value (white)"]["value"], int | float), fields
    await page.keyboard.press("Escape")
