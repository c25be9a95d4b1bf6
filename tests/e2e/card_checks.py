"""What the end-to-end tests read off the card in a dashboard: whether its canvas drew, its room
chips as laid out, the boxes of its parts, and the example home's backfilled history.

Shared by the modules that open the dashboard (``test_demo_home.py``, ``test_screenshots.py``).
"""

from __future__ import annotations

import asyncio
import io
import json
import time
from functools import cache
from typing import Any
from urllib.parse import urlsplit

from PIL import Image
from playwright.async_api import Locator
from roomcanvas_demo import DemoHome

from .conftest import REPO_ROOT, DashboardPage

#: How long the card may take to draw its first frame (SwiftShader renders on the CPU).
DRAW_TIMEOUT_S = 60.0
#: A drawn canvas: at least this share of its pixels differs from its most common colour.
MIN_DRAWN_SHARE = 0.05
#: How long the example home's week of history may take to be backfilled after its first start.
BACKFILL_TIMEOUT_S = 300.0

type Box = dict[str, float]
type Series = dict[str, dict[str, list[float]]]


@cache
def example_bundle() -> dict[str, Any]:
    """The example home's bundle, as the integration serves it."""
    path = REPO_ROOT / "custom_components" / "roomcanvas" / "example" / "bundle.json"
    bundle: dict[str, Any] = json.loads(path.read_text())
    return bundle


def image_drawn_share(png: bytes) -> float:
    """The share of an image's pixels that differ from its most common colour (0: blank)."""
    with Image.open(io.BytesIO(png)) as image:
        rgb = image.convert("RGB")
        colours = rgb.getcolors(maxcolors=rgb.width * rgb.height)
    assert colours is not None
    most_common: int = max(count for count, _ in colours)
    return float(1.0 - most_common / (rgb.width * rgb.height))


async def drawn_share(canvas: Locator) -> float:
    """The share of the canvas's pixels that differ from its most common colour (0: blank)."""
    return image_drawn_share(await canvas.screenshot())


async def wait_for_drawing(dashboard: DashboardPage) -> float:
    """Wait until the card's canvas shows a picture (or the time is up); return its drawn share.

    The first wait's result is kept, so a card that never draws costs the wait once.
    """
    if dashboard.drawn_share is not None:
        return dashboard.drawn_share
    assert await dashboard.card.count() == 1, "the dashboard shows no RoomCanvas card"
    deadline = time.monotonic() + DRAW_TIMEOUT_S
    share = 0.0
    await dashboard.canvas.wait_for(state="visible", timeout=DRAW_TIMEOUT_S * 1000)
    while time.monotonic() < deadline:
        share = await drawn_share(dashboard.canvas)
        if share >= MIN_DRAWN_SHARE:
            break
        await asyncio.sleep(0.25)
    dashboard.drawn_share = share
    return share


async def next_frames(dashboard: DashboardPage) -> None:
    """Wait two animation frames: what the last change asked for is rendered."""
    await dashboard.page.evaluate(
        "() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))"
    )


#: The card's room chips as laid out, the canvas's size and the rooms the scene shows.
CHIPS_SCRIPT = """card => {
    const hook = card.sceneForTesting;
    const canvas = card.shadowRoot?.querySelector('canvas');
    if (hook === undefined || !canvas) return null;
    return {
        chips: hook.labelLayout().map((c) => ({ room: c.room, box: c.box, leader: c.leader })),
        width: canvas.clientWidth,
        height: canvas.clientHeight,
    };
}"""


def boxes_overlap(a: Box, b: Box) -> bool:
    return (
        a["left"] < b["right"]
        and b["left"] < a["right"]
        and a["top"] < b["bottom"]
        and b["top"] < a["bottom"]
    )


def box_inside(inner: Box, outer: Box) -> bool:
    return (
        inner["left"] >= outer["left"] - 0.5
        and inner["top"] >= outer["top"] - 0.5
        and inner["right"] <= outer["right"] + 0.5
        and inner["bottom"] <= outer["bottom"] + 0.5
    )


def example_rooms() -> list[str]:
    """The ids of the example home's rooms, sorted."""
    return sorted(room["id"] for room in example_bundle()["rooms"])


async def chip_layout(dashboard: DashboardPage) -> dict[str, Any]:
    """The chips once every room of the example home has one (or the time is up)."""
    await wait_for_drawing(dashboard)
    rooms = example_rooms()
    # The chips are laid out once the values are in and the view has come to rest.
    deadline = time.monotonic() + DRAW_TIMEOUT_S
    layout: dict[str, Any] | None = None
    while time.monotonic() < deadline:
        layout = await dashboard.card.evaluate(CHIPS_SCRIPT)
        if layout is not None and sorted(c["room"] for c in layout["chips"]) == rooms:
            break
        await asyncio.sleep(0.25)
    assert layout is not None, "the card has no scene"
    return layout


def assert_chips_in_place(layout: dict[str, Any]) -> None:
    """Every room of the example home has a chip inside the canvas, and no two chips overlap."""
    chips = layout["chips"]
    shown = sorted(c["room"] for c in chips)
    missing = sorted(set(example_rooms()) - set(shown))
    assert not missing, (
        f"no chip for {missing} on a {layout['width']}×{layout['height']} canvas: {chips}"
    )
    assert shown == example_rooms(), shown
    for chip in chips:
        box = chip["box"]
        assert box["left"] >= 0 and box["top"] >= 0, chip
        assert box["right"] <= layout["width"] and box["bottom"] <= layout["height"], chip
    for i, a in enumerate(chips):
        for b in chips[i + 1 :]:
            assert not boxes_overlap(a["box"], b["box"]), (a["room"], b["room"])


async def backfilled_last_day(home: DemoHome) -> tuple[float, Series]:
    """Wait until the example home's backfilled history covers the last 24 hours (by the
    server's clock); return that end and every room's hourly mean temperature series."""
    deadline = time.monotonic() + BACKFILL_TIMEOUT_S
    while True:
        end = home.now()
        async with home.socket() as socket_api:
            answer = await socket_api.call(
                "roomcanvas/series",
                entry_id=home.entry["entry_id"],
                start=end - 86400,
                end=end,
                resolution="hour",
                quantities=["temperature"],
            )
        rooms: Series = {
            room: answer["series"][per["temperature"]]
            for room, per in answer["entities"]["rooms"].items()
            if "temperature" in per
        }
        if rooms and min(len(s["value"]) for s in rooms.values()) >= 20:
            return end, rooms
        assert time.monotonic() < deadline, "the example home's history was not backfilled"
        await asyncio.sleep(1.0)


def is_frontend_error_report_source(url: str) -> bool:
    """Whether the URL is a source file of Home Assistant's own frontend, on GitHub.

    When a script of the frontend throws, the frontend logs the error with its stack mapped
    through its source maps, and fetches the original source files they name (its own code at
    its own release, on GitHub) to do so. The page asks for them; the card does not, and they
    hold nothing of the home. Errors of the card are the concern of the console test.
    """
    parts = urlsplit(url)
    return (
        parts.scheme == "https"
        and parts.netloc == "raw.githubusercontent.com"
        and parts.path.startswith("/home-assistant/frontend/")
        and "/src/" in parts.path
    )
