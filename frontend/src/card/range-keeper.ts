/**
 * The colour range the card shows: which values it spans (the indoor ones) and the range kept
 * from one update to the next, so that it moves only as colour-range.ts allows. Pure but for the
 * kept range.
 */
import { autoRange, type ColourRange, type RangeOptions } from '../colour-range.js';
import type { Quantity } from '../const.js';
import type { BundleRoom, BundleSensor } from '../home.js';
import { liveRoomValues, liveSensorValues, type LiveValues } from '../live.js';
import type { SceneHome, SceneTime } from './scene-values.js';

/** The rooms and sensors whose values span the range: neither outdoor nor in an outdoor room. */
function indoorParts(home: SceneHome): { rooms: BundleRoom[]; sensors: BundleSensor[] } {
  const outdoorRooms = new Set(home.bundle.rooms.filter((r) => r.outdoor).map((r) => r.id));
  return {
    rooms: home.bundle.rooms.filter((r) => !r.outdoor),
    sensors: home.bundle.sensors.filter(
      (s) => !s.outdoor && (s.room === undefined || !outdoorRooms.has(s.room)),
    ),
  };
}

let memo: { series: SceneTime['series']; key: unknown[]; extent: number[] } | undefined;

/**
 * The lowest and highest value in the history fetched of the indoor rooms and sensors. A pass
 * over every bucket (0.35 ms on a busy 2-core machine for a month of hours of 50 entities), remembered for the last
 * history it was asked for: the card asks on every frame of playback.
 */
function historyExtent(home: SceneHome, quantity: Quantity, time: SceneTime): number[] {
  const roles = time.roles;
  if (roles === undefined) return [];
  const key = [roles, quantity, home];
  if (memo?.series === time.series && key.every((part, i) => memo?.key[i] === part)) {
    return memo.extent;
  }
  const { rooms, sensors } = indoorParts(home);
  let low = Infinity;
  let high = -Infinity;
  for (const entity of [
    ...rooms.map((r) => roles.rooms[r.id]?.[quantity]),
    ...sensors.map((s) => roles.sensors[s.sensor]?.[quantity]),
  ]) {
    for (const value of (entity === undefined ? undefined : time.series[entity]?.value) ?? []) {
      if (value < low) low = value;
      if (value > high) high = value;
    }
  }
  const extent = low <= high ? [low, high] : [];
  memo = { series: time.series, key, extent };
  return extent;
}

/**
 * The values the automatic range spans: the indoor rooms' and indoor sensors' values (not the
 * outdoor value, outdoor rooms or sensors in them). Live: the values pushed last. History: every
 * value of the history fetched for the shown range (so the colours hold still while it plays),
 * else those at the shown time.
 */
export function indoorValues(
  home: SceneHome,
  quantity: Quantity,
  live: LiveValues | undefined,
  time: SceneTime,
): (number | null)[] {
  const { rooms, sensors } = indoorParts(home);
  if (time.mode === 'history') {
    const extent = historyExtent(home, quantity, time);
    if (extent.length > 0) return extent;
    const shown = time.values();
    if (shown === undefined) return [];
    return [
      ...rooms.map((r) => shown.rooms[r.id] ?? null),
      ...sensors.map((s) => shown.sensors[s.sensor] ?? null),
    ];
  }
  return [
    ...Object.values(liveRoomValues(live, rooms, quantity)),
    ...Object.values(liveSensorValues(live, sensors, quantity)),
  ];
}

/** The range shown, kept between updates; it starts afresh when the quantity, unit or options change. */
export class RangeKeeper {
  private key = '';
  private range: ColourRange | undefined;

  /** The range for `values` after the one shown before (the same again for the same values). */
  update(
    options: RangeOptions,
    quantity: Quantity,
    unit: string,
    values: readonly (number | null)[],
  ): ColourRange {
    const key = JSON.stringify([quantity, unit, options.min, options.max, options.comfort]);
    if (key !== this.key) {
      this.key = key;
      this.range = undefined;
    }
    const range = autoRange(values, quantity, unit, options, this.range);
    // Only a range the values made is kept: without values the next ones start from it.
    if (values.some((v) => v !== null && Number.isFinite(v))) this.range = range;
    return range;
  }
}
