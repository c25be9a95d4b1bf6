/**
 * What the scene draws, from what the card knows: the live values the integration pushes (or the
 * history at the shown time), the config and the time bar's state in; each room's label and
 * colour, the threshold view's shares, the sensors' colours and the surfaces' sources out. Pure:
 * no DOM, no three.js.
 */
import {
  RAMPS,
  colourFor,
  isDiverging,
  sampleRamp,
  type Rgb,
  type ScaleSpec,
} from '../colour-scale.js';
import type { Mode, Quantity, ScaleName } from '../const.js';
import { formatValue, type HomeAnswer } from '../home.js';
import {
  OPEN_SHARE,
  liveBoundaries,
  liveRoomValues,
  liveSensorValues,
  roomBoundary,
  type LiveValues,
  type RoomBoundary,
} from '../live.js';
import type { RoomDisplay, SceneValues, ThresholdSteps } from '../scene/home-scene.js';
import {
  SHARE_ABOVE,
  SHARE_BELOW,
  SHARE_NONE,
  formatShare,
  shareColour,
  sourceSteps,
} from '../time/threshold.js';
import type { TimeController } from '../time/time-controller.js';

/** Colour of a room without a value in `rooms` mode (sRGB). */
export const NO_VALUE_GREY: Rgb = [0.74, 0.74, 0.74];
/** Sensor markers in `plain` mode. */
export const PLAIN_MARKER: Rgb = [0.96, 0.96, 0.96];
/** Entries of the ramp the surfaces' shader looks colours up in. */
const RAMP_SIZE = 256;

/** The time bar's state the values depend on (the card's `TimeController`). */
export type SceneTime = Pick<
  TimeController,
  'mode' | 'threshold' | 'shares' | 'roles' | 'series' | 'steps' | 'range' | 'values'
>;

/** The parts of the home the values are computed over. */
export type SceneHome = Pick<HomeAnswer, 'bundle' | 'boundaries' | 'idw_power'>;

export interface SceneValuesInput {
  home: SceneHome;
  mode: Mode;
  quantity: Quantity;
  /** The colour scale in the user's unit, and that unit. */
  scale: { spec: ScaleSpec; unit: string };
  language: string;
  /** Whether the scene colours the surfaces by interpolation (surfaces mode with atlases). */
  surfaces: boolean;
  live: LiveValues | undefined;
  time: SceneTime;
}

const ramps = new Map<ScaleName, readonly Rgb[]>();

/** A scale's colours from its low end to its high end, evenly spaced; sampled once per scale. */
export function rampOf(scale: ScaleName): readonly Rgb[] {
  let ramp = ramps.get(scale);
  if (ramp === undefined) {
    ramp = Array.from({ length: RAMP_SIZE }, (_, i) =>
      sampleRamp(RAMPS[scale], i / (RAMP_SIZE - 1)),
    );
    ramps.set(scale, ramp);
  }
  return ramp;
}

/** Each room's value at the shown time: live as the integration pushes it, or the history. */
export function shownRoomValues(
  home: SceneHome,
  quantity: Quantity,
  live: LiveValues | undefined,
  time: SceneTime,
): Record<string, number | null> {
  const history = time.values();
  if (history !== undefined) return history.rooms;
  if (time.mode === 'history') return {};
  return liveRoomValues(live, home.bundle.rooms, quantity);
}

/** Everything the scene shows at the shown time. */
export function sceneValues(input: SceneValuesInput): SceneValues {
  const { home, quantity, scale, language, time } = input;
  const values = shownRoomValues(home, quantity, input.live, time);
  const history = time.values();
  const historyMode = time.mode === 'history';
  const threshold = historyMode && time.threshold.enabled ? time.threshold : undefined;
  const shares = threshold === undefined ? undefined : (time.shares ?? {});
  const coloured = input.mode !== 'plain';
  // In surfaces mode the shader colours the rooms; the room colours stay off.
  const roomColours = coloured && !input.surfaces;
  const rooms: Record<string, RoomDisplay> = {};
  for (const room of home.bundle.rooms) {
    if (shares !== undefined && threshold !== undefined) {
      // The threshold view: each room's share of the range above (or below) the value.
      const share = shares[room.id];
      rooms[room.id] = {
        name: room.name,
        value: formatShare(
          share,
          formatValue(threshold.value, scale.unit, language),
          threshold.below,
          language,
        ),
        colour:
          share === null || share === undefined
            ? NO_VALUE_GREY
            : shareColour(share, threshold.below),
        reading: share ?? null,
      };
      continue;
    }
    const value = values[room.id] ?? null;
    const colour = value === null ? NO_VALUE_GREY : coloured ? colourFor(scale.spec, value) : null;
    rooms[room.id] = {
      name: room.name,
      value: formatValue(value, scale.unit, language),
      colour: roomColours || (input.surfaces && value !== null) ? colour : null,
      reading: value,
    };
  }
  const readings: Record<string, number | null> = historyMode
    ? Object.fromEntries(
        home.bundle.sensors.map((s) => [s.sensor, history?.sensors[s.sensor] ?? null]),
      )
    : liveSensorValues(input.live, home.bundle.sensors, quantity);
  const sensors: Record<string, Rgb | null> = {};
  for (const [id, value] of Object.entries(readings)) {
    sensors[id] = value === null ? null : coloured ? colourFor(scale.spec, value) : PLAIN_MARKER;
  }
  const next: SceneValues = { rooms, sensors };
  if (!input.surfaces) return next;
  // The threshold view over the surfaces: the shader counts the steps above the value.
  next.threshold = threshold === undefined ? null : thresholdSteps(input, threshold);
  if (shares === undefined) {
    // What each room's openings to outside add: pushed live; in history by the same rule from
    // the room's, its window sensor's and the outdoor value.
    const outdoor = historyMode
      ? (history?.outdoor ?? null)
      : (input.live?.outdoor[quantity]?.value ?? null);
    const boundaries = historyMode
      ? historyBoundaries(home, quantity, history?.rooms ?? {}, outdoor, history?.windows ?? {})
      : liveBoundaries(input.live, home.bundle.rooms, quantity);
    next.surfaces = {
      sources: { ...readings },
      boundaries,
      outdoor,
      scale: scale.spec,
      diverging: isDiverging(scale.spec.scale),
      ramp: rampOf(scale.spec.scale),
      power: home.idw_power,
    };
  }
  return next;
}

/** Each room's boundary in history, from the room's, the outdoor and the window sensor's values. */
function historyBoundaries(
  home: SceneHome,
  quantity: Quantity,
  rooms: Readonly<Record<string, number | null>>,
  outdoor: number | null,
  windows: Readonly<Record<string, number | null>>,
): Record<string, RoomBoundary | null> {
  const boundaries: Record<string, RoomBoundary | null> = {};
  for (const room of home.bundle.rooms) {
    boundaries[room.id] = roomBoundary(
      home.boundaries,
      room,
      quantity,
      rooms[room.id] ?? null,
      outdoor,
      (windows[room.id] ?? 0) >= OPEN_SHARE,
    );
  }
  return boundaries;
}

/** The surfaces' threshold view: every step of the range with its sources and boundaries. */
function thresholdSteps(
  input: SceneValuesInput,
  threshold: { value: number; below: boolean },
): ThresholdSteps | null {
  const { home, quantity, time } = input;
  const roles = time.roles;
  if (roles === undefined) return null;
  return {
    value: threshold.value,
    below: threshold.below,
    steps: sourceSteps(time.series, roles, quantity, time.steps, time.range.end).map((step) => {
      // The openings by the same rule as live.
      const outdoor = step.sources.outside ?? null;
      const boundaries = historyBoundaries(home, quantity, step.rooms, outdoor, step.windows);
      return { ...step, boundaries, outdoor };
    }),
    none: SHARE_NONE,
    full: threshold.below ? SHARE_BELOW : SHARE_ABOVE,
  };
}

/** What to hand the scene after `previous`: `next` with only the rooms whose display changed. */
export function sceneUpdate(previous: SceneValues | undefined, next: SceneValues): SceneValues {
  const rooms: Record<string, RoomDisplay> = {};
  for (const [id, display] of Object.entries(next.rooms)) {
    const before = previous?.rooms[id];
    if (
      before?.value !== display.value ||
      before.reading !== display.reading ||
      before.name !== display.name ||
      before.colour?.join() !== display.colour?.join()
    ) {
      rooms[id] = display;
    }
  }
  const update: SceneValues = { rooms, sensors: next.sensors };
  if (next.surfaces !== undefined) update.surfaces = next.surfaces;
  if (next.threshold !== undefined) update.threshold = next.threshold;
  return update;
}
