"""Speed as a user feels it: the card in the demo dashboard of a real Home Assistant server.

Run: ``.venv/bin/python benchmarks/felt_speed.py [--runs 5] [--drag-seconds 4]
[--modes rooms,surfaces] [--phone-scale 3] [--profile DIR] [--keep]``

Starts the demo home (``scripts/roomcanvas_demo``: Home Assistant on 127.0.0.1 in a temporary
configuration folder, the example home, the demo dashboard) and opens the dashboard in the
system's headless Chromium (software WebGL through SwiftShader, as in the tests). Then:

1. **first coloured frame**, ``--runs`` times: a new browser each time (empty HTTP cache, no
   compiled shaders kept), a 1280 x 800 window, logged in; the time from the start of the
   navigation to the card's User Timing mark ``roomcanvas-first-coloured-frame`` (its first frame
   with rooms in the scale's colours, ``frontend/src/scene/first-frame.ts``). It prints every run
   and the median, and the longest main-thread task of each load (Long Tasks API);
2. **dragging**, per mode of ``--modes``: the card's mode set in the dashboard, the dashboard
   opened on a phone (390 x 844 CSS pixels at device scale ``--phone-scale``, 2 as in the
   end-to-end tests; touch) and, once the card rests, one finger dragged across the view for
   ``--drag-seconds`` at 60 touch moves per second (DevTools protocol touch events, each waited
   for as the browser takes it). It counts the card's frames (its ``roomcanvas-rendered``
   events) during the drag: frames per second, the longest gap between two frames, the delay
   from the touch to the first frame that moved, and the longest main-thread task that started
   during the drag. A desktop drag with the mouse in the first mode follows, for comparison.

3. **bytes of one home, cold**, per mode of ``--modes``: one more cold load of the dashboard in
   that mode on the desktop, and once the card rests, the bytes that came over the network
   (Resource Timing ``transferSize``: headers and the body as sent, compressed or not) by part:
   Home Assistant's own frontend, the card's code, the model, the distance atlases, the rest
   of RoomCanvas, with each part's size once decoded. The bundle's description comes over the
   websocket and is not counted.

``--profile DIR`` records the main thread's JavaScript (DevTools protocol CPU profiler, 1 ms
samples) through the first cold load and through each drag, writes each as a ``.cpuprofile``
(open it in the browser's DevTools) and prints the functions that took the most time of it.

Targets (PASS/FAIL): first coloured frame median <= 2 s; dragging >= 20 frames/s in rooms and
surfaces mode on the phone; no main-thread task over 100 ms during a drag; RoomCanvas's bytes of
one home, cold, <= 1.2 MB in every mode. Exit status 1 when one
fails. Timing depends on the machine and on what else runs on it: measure on a quiet one. About
two minutes with the defaults.
"""

from __future__ import annotations

import argparse
import asyncio
import itertools
import json
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Final

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

from roomcanvas_demo import EXAMPLE_HOME_ANSWERS, DemoHome, demo_home
from roomcanvas_demo.common import DemoError
from roomcanvas_demo.dashboard import (
    CARD_TYPE,
    DASHBOARD_URL_PATH,
    dashboard_config,
    ensure_dashboard,
    room_mean_entities,
)

if TYPE_CHECKING:
    from playwright.async_api import Browser, BrowserContext, CDPSession, Page, Playwright

CHROMIUM: Final = "/usr/bin/chromium"
CHROMIUM_ARGS: Final = [
    "--headless",
    "--no-sandbox",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-unsafe-swiftshader",
]
MARK: Final = "roomcanvas-first-coloured-frame"
DESKTOP: Final = (1280, 800)
PHONE: Final = (390, 844)
TIMEOUT_MS: Final = 120_000
#: The card counts as resting once it has drawn nothing for this long.
REST_MS: Final = 1_500
MOVES_PER_S: Final = 60
#: Targets.
FIRST_FRAME_TARGET_S: Final = 2.0
DRAG_FPS_TARGET: Final = 20.0
LONG_TASK_TARGET_MS: Final = 100.0
#: The modes whose drag has the frame-rate target.
FPS_TARGET_MODES: Final = ("rooms", "surfaces")

#: Run before the page's scripts: keeps every long task (the Long Tasks API reports tasks over
#: 50 ms) and the card's frames, once the card is there (it lives in the frontend's shadow DOM).
PAGE_PROBE: Final = """(() => {
  window.__felt = { longTasks: [], frames: [] };
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) {
      window.__felt.longTasks.push({ start: entry.startTime, duration: entry.duration });
    }
  }).observe({ type: 'longtask', buffered: true });
})();"""

COUNT_FRAMES: Final = """(card) => {
  if (card.__feltCounting) return;
  card.__feltCounting = true;
  card.addEventListener('roomcanvas-rendered', () => window.__felt.frames.push(performance.now()));
}"""


@dataclass(frozen=True)
class Drag:
    """What one drag measured."""

    label: str
    seconds: float
    frames: int
    longest_gap_ms: float
    first_frame_ms: float | None
    longest_task_ms: float

    @property
    def fps(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0


class Profiler:
    """The DevTools protocol CPU profiler of one page, writing ``<dir>/<name>.cpuprofile``."""

    def __init__(self, page: Page, folder: Path | None) -> None:
        self.page = page
        self.folder = folder
        self.session: CDPSession | None = None

    async def start(self) -> None:
        if self.folder is None:
            return
        self.session = await self.page.context.new_cdp_session(self.page)
        await self.session.send("Profiler.enable")
        await self.session.send("Profiler.setSamplingInterval", {"interval": 1000})
        await self.session.send("Profiler.start")

    async def stop(self, name: str) -> None:
        if self.session is None or self.folder is None:
            return
        profile = (await self.session.send("Profiler.stop"))["profile"]
        self.session = None
        self.folder.mkdir(parents=True, exist_ok=True)
        path = self.folder / f"{name}.cpuprofile"
        path.write_text(json.dumps(profile))
        print(f"    profile {path}; most time spent in:")
        for line in top_functions(profile):
            print(f"      {line}")


def top_functions(profile: dict[str, Any], count: int = 10) -> list[str]:
    """The functions with the most samples of their own (self time), as text lines."""
    nodes = {node["id"]: node for node in profile["nodes"]}
    deltas = profile.get("timeDeltas", [])
    self_ms: dict[str, float] = {}
    for sample, delta in zip(profile.get("samples", []), [*deltas[1:], 0], strict=True):
        frame = nodes[sample]["callFrame"]
        url = str(frame.get("url", "")).rsplit("/", 1)[-1].split("?")[0]
        where = f"{url}:{int(frame.get('lineNumber', 0)) + 1}" if url else ""
        key = f"{frame.get('functionName') or '(anonymous)'} {where}".strip()
        self_ms[key] = self_ms.get(key, 0.0) + delta / 1000
    ranked = sorted(self_ms.items(), key=lambda item: -item[1])[:count]
    return [f"{ms:8.0f} ms  {name}" for name, ms in ranked]


async def new_page(
    playwright: Playwright, home: DemoHome, viewport: tuple[int, int], scale: float, touch: bool
) -> tuple[Browser, BrowserContext, Page]:
    """A new browser (nothing cached) with the dashboard's page, logged in, not yet navigated."""
    browser = await playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
    width, height = viewport
    context = await browser.new_context(
        viewport={"width": width, "height": height},
        device_scale_factor=scale,
        is_mobile=touch,
        has_touch=touch,
        locale="en-GB",
        timezone_id="Europe/Berlin",
    )
    context.set_default_timeout(TIMEOUT_MS)
    tokens = json.dumps(json.dumps(home.tokens.browser_storage(home.base_url)))
    await context.add_init_script(f"window.localStorage.setItem('hassTokens', {tokens});")
    await context.add_init_script(PAGE_PROBE)
    page = await context.new_page()
    return browser, context, page


async def first_coloured_frame(
    page: Page, home: DemoHome
) -> tuple[float, float, dict[str, list[float] | None]]:
    """Navigates to the dashboard; returns the mark's time (s) and the longest task until then."""
    await page.goto(home.dashboard_url)
    await page.wait_for_function(
        f"performance.getEntriesByName({MARK!r}, 'mark').length > 0", timeout=TIMEOUT_MS
    )
    mark_ms, longest, milestones = await page.evaluate(
        f"""() => {{
          const mark = performance.getEntriesByName({MARK!r}, 'mark')[0].startTime;
          const tasks = window.__felt.longTasks.filter((t) => t.start < mark);
          const resources = performance.getEntriesByType('resource');
          const first = (test) => resources.find((r) => test(new URL(r.name).pathname));
          const when = (test) => {{
            const r = first(test);
            return r === undefined ? null : [r.startTime, r.responseEnd];
          }};
          const at = (name) => {{
            const entry = performance.getEntriesByName(name, 'mark')[0];
            return entry === undefined ? null : [entry.startTime, entry.startTime];
          }};
          return [mark, Math.max(0, ...tasks.map((t) => t.duration)), {{
            'frontend': when((p) => p.includes('/frontend_latest/app.')),
            'card module': when((p) => p.endsWith('/roomcanvas-card.js')),
            'scene chunk': when((p) => p.includes('/chunks/scene-chunk-')),
            'bundle.json': when((p) => p.endsWith('/bundle.json')),
            'model (glTF)': when((p) => p.endsWith('.glb') || p.endsWith('.gltf')),
            'distance atlases': when((p) => p.endsWith('.png') && p.includes('/api/roomcanvas/')),
            'home answered': at('roomcanvas-home-answered'),
            'files fetched': at('roomcanvas-files-fetched'),
            'scene built': at('roomcanvas-scene-built'),
            'first coloured': at({MARK!r}),
          }}];
        }}"""
    )
    return float(mark_ms) / 1000, float(longest), milestones


async def wait_for_rest(page: Page) -> None:
    """Waits until the card has drawn its first frame and then nothing for REST_MS."""
    card = page.locator("hui-view roomcanvas-card").first
    await card.wait_for(state="attached")
    await card.evaluate(COUNT_FRAMES)
    await page.wait_for_function(
        f"performance.getEntriesByName({MARK!r}, 'mark').length > 0", timeout=TIMEOUT_MS
    )
    await page.wait_for_function(
        f"""() => {{
          const frames = window.__felt.frames;
          const last = frames.length > 0 ? frames[frames.length - 1] : 0;
          return performance.now() - last > {REST_MS};
        }}""",
        timeout=TIMEOUT_MS,
        polling=250,
    )


async def drag(page: Page, label: str, seconds: float, touch: bool) -> Drag:
    """Drags across the middle of the canvas, to the right and back; returns what it measured."""
    box = await page.locator("hui-view roomcanvas-card canvas").first.bounding_box()
    if box is None:
        raise DemoError("the card's canvas is not on the page")
    y = box["y"] + box["height"] / 2
    left, right = box["x"] + box["width"] * 0.3, box["x"] + box["width"] * 0.7
    moves = max(2, round(seconds * MOVES_PER_S))
    cdp = await page.context.new_cdp_session(page) if touch else None

    async def press(kind: str, x: float) -> None:
        if cdp is not None:
            points = [] if kind == "touchEnd" else [{"x": x, "y": y, "id": 1}]
            await cdp.send("Input.dispatchTouchEvent", {"type": kind, "touchPoints": points})
        elif kind == "touchStart":
            await page.mouse.move(x, y)
            await page.mouse.down()
        elif kind == "touchMove":
            await page.mouse.move(x, y)
        else:
            await page.mouse.up()

    start_ms = float(await page.evaluate("performance.now()"))
    await press("touchStart", left)
    began = time.perf_counter()
    for move in range(1, moves + 1):
        # Right and back, a triangle wave: the view turns one way, then the other.
        phase = move / moves * 2
        x = left + (right - left) * (phase if phase <= 1 else 2 - phase)
        await press("touchMove", x)
        delay = began + move / MOVES_PER_S - time.perf_counter()
        if delay > 0:
            await asyncio.sleep(delay)
    end_ms = float(await page.evaluate("performance.now()"))
    await press("touchEnd", left)
    frames, tasks = await page.evaluate(
        """([start, end]) => [
          window.__felt.frames.filter((t) => t >= start && t <= end),
          window.__felt.longTasks.filter((t) => t.start >= start && t.start <= end),
        ]""",
        [start_ms, end_ms],
    )
    times = [start_ms, *(float(t) for t in frames), end_ms]
    gaps = [b - a for a, b in itertools.pairwise(times)]
    return Drag(
        label=label,
        seconds=(end_ms - start_ms) / 1000,
        frames=len(frames),
        longest_gap_ms=max(gaps),
        first_frame_ms=float(frames[0]) - start_ms if frames else None,
        longest_task_ms=max((float(t["duration"]) for t in tasks), default=0.0),
    )


async def set_mode(home: DemoHome, mode: str) -> None:
    """Saves the demo dashboard with the card in ``mode``."""
    entry_id = str(home.entry["entry_id"])
    async with home.socket() as socket_api:
        history = await room_mean_entities(socket_api, entry_id)
        config = dashboard_config(entry_id, history)
        for section in config["views"][0]["sections"]:
            for card in section["cards"]:
                if card["type"] == CARD_TYPE:
                    card["mode"] = mode
        await ensure_dashboard(socket_api, DASHBOARD_URL_PATH, config)


def verdict(passed: bool) -> str:
    return "PASS" if passed else "FAIL"


async def first_frames(playwright: Playwright, home: DemoHome, args: argparse.Namespace) -> bool:
    """Times the first coloured frame on cold loads; prints them; returns whether it passed."""
    print(f"\nfirst coloured frame, desktop {DESKTOP[0]}x{DESKTOP[1]}, cold cache:")
    firsts: list[float] = []
    for run_index in range(args.runs):
        browser, _, page = await new_page(playwright, home, DESKTOP, 1, touch=False)
        try:
            profiler = Profiler(page, args.profile if run_index == 0 else None)
            await profiler.start()
            seconds, longest, milestones = await first_coloured_frame(page, home)
            await profiler.stop("first-frame")
        finally:
            await browser.close()
        firsts.append(seconds)
        if run_index == 0:
            print(
                "  run 1, when each part was asked for and came, and the card's steps"
                " (s after the navigation):"
            )
            known = [(part, span) for part, span in milestones.items() if span is not None]
            for part, (start, end) in sorted(known, key=lambda item: item[1][0]):
                came = "" if end == start else f" - {end / 1000:5.2f}"
                print(f"    {part:<18} {start / 1000:5.2f}{came}")
        print(f"  run {run_index + 1}: {seconds:.2f} s  (longest task before it {longest:.0f} ms)")
    median = statistics.median(firsts)
    passed = median <= FIRST_FRAME_TARGET_S
    print(f"  median {median:.2f} s  target <= {FIRST_FRAME_TARGET_S:.1f} s  {verdict(passed)}")
    return passed


#: What a cold load may fetch for RoomCanvas (its code and the home's files), in bytes.
BYTES_TARGET = 1_200_000

#: Page function: bytes over the network and decoded, by part, of every resource so far.
BYTES_BY_PART = """() => {
  const parts = {};
  for (const r of performance.getEntriesByType('resource')) {
    const path = new URL(r.name).pathname;
    const part = path.includes('/roomcanvas_static/') ? 'card code'
      : path.startsWith('/api/roomcanvas/') && (path.endsWith('.glb') || path.endsWith('.gltf'))
        ? 'model and structure'
      : path.startsWith('/api/roomcanvas/') && path.endsWith('.png') ? 'distance atlases'
      : path.includes('roomcanvas') ? 'other RoomCanvas'
      : 'Home Assistant';
    const sum = parts[part] ?? (parts[part] = { sent: 0, decoded: 0, files: 0 });
    sum.sent += r.transferSize;
    sum.decoded += r.decodedBodySize;
    sum.files += 1;
  }
  return parts;
}"""


async def cold_bytes(playwright: Playwright, home: DemoHome, args: argparse.Namespace) -> bool:
    """Bytes of one cold load per mode, by part; prints them; returns whether they passed."""
    modes = [mode.strip() for mode in args.modes.split(",") if mode.strip()]
    print(f"\nbytes of one home, cold, desktop {DESKTOP[0]}x{DESKTOP[1]}:")
    passed = True
    for mode in modes:
        await set_mode(home, mode)
        browser, _, page = await new_page(playwright, home, DESKTOP, 1, touch=False)
        try:
            await page.goto(home.dashboard_url)
            await wait_for_rest(page)
            parts: dict[str, dict[str, float]] = await page.evaluate(BYTES_BY_PART)
        finally:
            await browser.close()
        ours = sum(part["sent"] for name, part in parts.items() if name != "Home Assistant")
        print(f"  {mode}:")
        for name, part in sorted(parts.items(), key=lambda item: -item[1]["sent"]):
            print(
                f"    {name:<20} {part['sent'] / 1e6:6.3f} MB sent"
                f"  ({part['decoded'] / 1e6:6.3f} MB decoded, {part['files']:.0f} files)"
            )
        ok = ours <= BYTES_TARGET
        passed &= ok
        print(f"    RoomCanvas in all    {ours / 1e6:6.3f} MB  target <= 1.2 MB  {verdict(ok)}")
    await set_mode(home, "rooms")
    return passed


async def drags(playwright: Playwright, home: DemoHome, args: argparse.Namespace) -> bool:
    """Drags in every mode asked for; prints the figures; returns whether they passed."""
    modes = [mode.strip() for mode in args.modes.split(",") if mode.strip()]
    print(
        f"\ndragging, {args.drag_seconds:.0f} s at {MOVES_PER_S} moves/s"
        f" (phone {PHONE[0]}x{PHONE[1]} at scale {args.phone_scale:g}, touch):"
    )
    results: list[Drag] = []
    for index, mode in enumerate(modes):
        await set_mode(home, mode)
        profiles = [("phone", PHONE, args.phone_scale, True)]
        if index == 0:
            profiles.append(("desktop", DESKTOP, 1.0, False))
        for name, viewport, scale, touch in profiles:
            browser, _, page = await new_page(playwright, home, viewport, scale, touch)
            try:
                await page.goto(home.dashboard_url)
                await wait_for_rest(page)
                profiler = Profiler(page, args.profile)
                await profiler.start()
                results.append(await drag(page, f"{mode}, {name}", args.drag_seconds, touch))
                await profiler.stop(f"drag-{mode}-{name}")
            finally:
                await browser.close()
    await set_mode(home, "rooms")
    print(
        f"  {'mode, device':<20} {'frames/s':>9} {'longest gap':>12} {'first frame':>12}"
        f" {'longest task':>13}"
    )
    for result in results:
        first = "-" if result.first_frame_ms is None else f"{result.first_frame_ms:.0f} ms"
        print(
            f"  {result.label:<20} {result.fps:>9.1f} {result.longest_gap_ms:>9.0f} ms"
            f" {first:>12} {result.longest_task_ms:>10.0f} ms"
        )
    passed = True
    for result in results:
        mode, device = result.label.split(", ")
        if device == "phone" and mode in FPS_TARGET_MODES:
            ok = result.fps >= DRAG_FPS_TARGET
            passed &= ok
            print(f"  {result.label}: >= {DRAG_FPS_TARGET:.0f} frames/s  {verdict(ok)}")
        ok = result.longest_task_ms <= LONG_TASK_TARGET_MS
        passed &= ok
        print(f"  {result.label}: no task over {LONG_TASK_TARGET_MS:.0f} ms  {verdict(ok)}")
    return passed


async def run(args: argparse.Namespace, folder: Path) -> bool:
    from playwright.async_api import async_playwright  # noqa: PLC0415 (a benchmark's own need)

    quiet: list[str] = []
    async with (
        demo_home(
            config_dir=folder, port=0, answers=EXAMPLE_HOME_ANSWERS, report=quiet.append
        ) as home,
        async_playwright() as playwright,
    ):
        print(f"Home Assistant {home.base_url}, booted in {home.boot_seconds:.1f} s")
        passed = await first_frames(playwright, home, args) if args.runs > 0 else True
        passed = await drags(playwright, home, args) and passed
        return await cold_bytes(playwright, home, args) and passed


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="cold loads timed (default 5)")
    parser.add_argument("--drag-seconds", type=float, default=4.0, help="length of each drag")
    parser.add_argument("--modes", default="rooms,surfaces", help="modes dragged, comma-separated")
    parser.add_argument("--phone-scale", type=float, default=2.0, help="the phone's device scale")
    parser.add_argument(
        "--profile", type=Path, default=None, help="write CPU profiles (.cpuprofile) to this folder"
    )
    parser.add_argument("--keep", action="store_true", help="keep the configuration folder")
    args = parser.parse_args()
    if shutil.which(CHROMIUM) is None:
        print(f"felt_speed: {CHROMIUM} is missing (scripts/setup installs it)", file=sys.stderr)
        return 2
    folder = Path(tempfile.mkdtemp(prefix="roomcanvas-felt-"))
    try:
        passed = asyncio.run(run(args, folder))
    except DemoError as err:
        print(f"felt_speed: {err}", file=sys.stderr)
        return 2
    finally:
        if args.keep:
            print(f"configuration folder kept: {folder}")
        else:
            shutil.rmtree(folder, ignore_errors=True)
    return 0 if passed else 1


if __name__ == "__main__":
    sys.exit(main())
