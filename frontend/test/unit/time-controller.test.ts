import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

import { TimeController, type TimeHost } from '../../src/time/time-controller.js';
import { validateTimeConfig } from '../../src/config/card-config.js';
import type { SeriesAnswer } from '../../src/time/timeline.js';

const H = 3600;
const NOW_S = 1_765_000_000 + 1800; // half past an hour
const HOUR_END = Math.ceil(NOW_S / H) * H;

/** Hourly buckets of one room and one sensor over [start, end): value = hours since start. */
function answer(start: number, end: number): SeriesAnswer {
  const starts: number[] = [];
  for (let t = Math.ceil(start / H) * H; t < end; t += H) starts.push(t);
  const points = { start: starts, end: starts.map((s) => s + H), value: starts.map((s) => s / H) };
  return {
    series: { 'sensor.room': points, 'sensor.a': points },
    entities: {
      sensors: { a: { temperature: 'sensor.a' } },
      rooms: { living: { temperature: 'sensor.room' } },
      outdoor: {},
    },
  };
}

interface Frames {
  run(ms: number): void;
  pending(): number;
}

function fakeFrames(): Frames {
  let queue: FrameRequestCallback[] = [];
  let clock = 0;
  vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => {
    queue.push(cb);
    return queue.length;
  });
  vi.stubGlobal('cancelAnimationFrame', () => {
    queue = [];
  });
  return {
    run(ms: number) {
      clock += ms;
      const current = queue;
      queue = [];
      for (const cb of current) cb(clock);
    },
    pending: () => queue.length,
  };
}

function setUp(canAnimate = () => true) {
  const calls: Record<string, unknown>[] = [];
  const callWS = vi.fn((message: Record<string, unknown>) => {
    calls.push(message);
    const start = Date.parse(String(message.start)) / 1000;
    const end = Date.parse(String(message.end)) / 1000;
    const result: SeriesAnswer = answer(start, Math.min(end, NOW_S));
    if (message.threshold !== undefined)
      return Promise.resolve({ ...result, shares: { living: 0.25 } });
    return Promise.resolve(result);
  });
  const host: TimeHost & { changes: number } = {
    changes: 0,
    timeChanged() {
      this.changes += 1;
    },
    stateChanged: () => undefined,
    canAnimate,
  };
  const controller = new TimeController(host, () => NOW_S * 1000);
  controller.configure(validateTimeConfig({}));
  controller.setContext({ callWS } as never, 'entry', 'temperature');
  return { controller, calls, host };
}

const flush = () => new Promise((resolve) => setTimeout(resolve, 0));

let frames: Frames;
beforeEach(() => {
  frames = fakeFrames();
});
afterEach(() => {
  vi.unstubAllGlobals();
});

describe('TimeController', () => {
  it('fetches nothing live, and the range up to now in history mode', async () => {
    const { controller, calls } = setUp();
    expect(controller.values()).toBeUndefined();
    expect(controller.shownTimeMs()).toBe(NOW_S * 1000);
    controller.setMode('history');
    await flush();
    expect(calls).toHaveLength(1);
    expect(Date.parse(String(calls[0]?.end)) / 1000).toBe(HOUR_END);
    expect(controller.resolution).toBe('hour');
    // The shown time starts a minute before now, with the value there.
    expect(controller.time).toBe(NOW_S - 60);
    expect(controller.values()?.rooms.living).toBeCloseTo((NOW_S - 60) / H - 0.5, 6);
  });

  it('plays two steps per second on animation frames, loops, and pauses', async () => {
    const { controller } = setUp();
    controller.setMode('history');
    await flush();
    controller.setTime(controller.range.start);
    controller.play();
    frames.run(16);
    for (let i = 0; i < 4; i += 1) frames.run(125);
    expect(controller.time - controller.range.start).toBeCloseTo(H, 3);
    // A long stall (a busy page) moves on by a quarter of a second at most.
    frames.run(5000);
    expect(controller.time - controller.range.start).toBeCloseTo(1.5 * H, 3);
    for (let i = 0; i < 200; i += 1) frames.run(100);
    // Looped back to the start rather than running past now.
    expect(controller.time).toBeLessThan(NOW_S);
    expect(controller.playing).toBe(true);
    controller.pause();
    expect(frames.pending()).toBe(0);
  });

  it('stops at the end without looping', async () => {
    const { controller } = setUp();
    controller.setMode('history');
    await flush();
    controller.setLoop(false);
    controller.setTime(NOW_S - 2 * H);
    controller.play();
    frames.run(16);
    for (let i = 0; i < 20; i += 1) frames.run(250);
    expect(controller.playing).toBe(false);
    expect(controller.time).toBe(NOW_S - 60);
  });

  it('stops its frames off screen and resumes on wake', async () => {
    let visible = true;
    const { controller } = setUp(() => visible);
    controller.setMode('history');
    await flush();
    controller.setTime(controller.range.start);
    controller.play();
    visible = false;
    frames.run(16);
    expect(frames.pending()).toBe(0);
    const stopped = controller.time;
    visible = true;
    controller.wake();
    expect(frames.pending()).toBe(1);
    frames.run(16);
    frames.run(100);
    expect(controller.time).toBeGreaterThan(stopped);
  });

  it('pauses playback when its element leaves the page', async () => {
    const { controller } = setUp();
    controller.setMode('history');
    await flush();
    controller.setTime(controller.range.start);
    controller.play();
    expect(frames.pending()).toBe(1);
    controller.hostDisconnected();
    expect(controller.playing).toBe(false);
    expect(frames.pending()).toBe(0);
  });

  it('fetches a month of hours chunk by chunk, the next one ahead while playing', async () => {
    const { controller, calls } = setUp();
    controller.setMode('history');
    controller.setPreset('30d');
    await flush();
    const first = calls.length;
    const startOf = (m: Record<string, unknown> | undefined) => Date.parse(String(m?.start)) / 1000;
    controller.setTime(controller.range.start + 3600);
    await flush();
    expect(calls.length).toBe(first + 1);
    expect(startOf(calls.at(-1))).toBe(controller.range.start);
    const week = 7 * 86_400;
    const boundary = Math.ceil(controller.range.start / week) * week;
    controller.setTime(boundary - 10 * H);
    controller.setSpeed(1);
    controller.play();
    frames.run(16);
    await flush();
    expect(calls.some((m) => startOf(m) === boundary)).toBe(true);
    controller.pause();
  });

  it('asks the whole range with the threshold and keeps the shares', async () => {
    const { controller, calls } = setUp();
    controller.setMode('history');
    controller.setThreshold({ enabled: true, value: 25, below: true });
    await flush();
    const last = calls.at(-1);
    expect(last?.threshold).toEqual({ value: 25, quantity: 'temperature', direction: 'below' });
    expect(controller.shares).toEqual({ living: 0.25 });
  });

  it('takes the threshold from the config when the config changes it', async () => {
    const { controller, calls } = setUp();
    controller.setMode('history');
    await flush();
    controller.configure(validateTimeConfig({ threshold: 23, threshold_direction: 'below' }));
    await flush();
    expect(controller.threshold).toEqual({ enabled: true, value: 23, below: true });
    expect(calls.at(-1)?.threshold).toEqual({
      value: 23,
      quantity: 'temperature',
      direction: 'below',
    });
    // The bar's own change stays until the config changes again.
    controller.setThreshold({ value: 25 });
    controller.configure(validateTimeConfig({ threshold: 23, threshold_direction: 'below' }));
    expect(controller.threshold.value).toBe(25);
    controller.configure(validateTimeConfig({}));
    expect(controller.threshold.enabled).toBe(false);
  });

  it('starts the threshold at a value of the quantity in the unit shown, unless set', () => {
    const { controller } = setUp();
    const hass = { callWS: () => Promise.resolve({}) } as never;
    controller.setContext(hass, 'entry', 'temperature', '°C');
    expect(controller.threshold.value).toBe(24);
    controller.setContext(hass, 'entry', 'temperature', '°F');
    expect(controller.threshold.value).toBe(75);
    controller.setContext(hass, 'entry', 'humidity', '%');
    expect(controller.threshold.value).toBe(65);
    // Moved by the user: it stays.
    controller.setThreshold({ value: 80 });
    controller.setContext(hass, 'entry', 'temperature', '°F');
    expect(controller.threshold.value).toBe(80);
    // Set by the config: it stays too.
    const configured = setUp().controller;
    configured.configure(validateTimeConfig({ threshold: 22 }));
    configured.setContext(hass, 'entry', 'temperature', '°F');
    expect(configured.threshold.value).toBe(22);
  });

  it('refuses a custom range that ends before it starts', () => {
    const { controller } = setUp();
    controller.setMode('history');
    controller.setRange({ start: 10, end: 5 });
    expect(controller.error).toBe('The range must end after it starts.');
  });
});
