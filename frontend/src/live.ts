/**
 * The values the card draws, as the integration computed them: the `roomcanvas/subscribe`
 * events (see the integration's `live.py`), and the one rule by which openings to outside enter
 * the field (the integration's `boundary.py`), for history playback. The card reads no sensor
 * state of its own: conversion, calibration, plausibility and staleness are the integration's.
 */
import type { BundleRoom, BundleSensor } from './home.js';

/** One bundle sensor's reading of one quantity. */
export interface LiveReading {
  entity_id: string;
  /** In the home's unit (contacts: true when open); null when left out. */
  value: number | boolean | null;
  /** Why it is left out (`unavailable`, `stale`, `implausible`, ...), else null. */
  problem: string | null;
  /** The calibration offset that was added (compute units). */
  offset?: number;
}

/** A room's value of one quantity: what its entity says, and what its openings add. */
export interface LiveRoomValue {
  value: number | null;
  sensor_mean: number | null;
  interpolated: boolean;
  /** What the room's openings to outside add to its field (null: nothing), at `boundary_gain`. */
  boundary: number | null;
  boundary_gain: number;
  /** Outdoor air comes in (an open window, or the paper's rule). */
  open: boolean;
}

export interface LiveRoom {
  window: boolean | null;
  temperature?: LiveRoomValue;
  humidity?: LiveRoomValue;
}

export interface LiveOpening {
  room: string;
  open: boolean | null;
  u_value: number;
  temperature?: number | null;
  humidity?: number | null;
}

/** One `roomcanvas/subscribe` event's values. */
export interface LiveValues {
  units: Readonly<Record<string, string>>;
  sensors: Readonly<Record<string, Readonly<Record<string, LiveReading | undefined>> | undefined>>;
  rooms: Readonly<Record<string, LiveRoom | undefined>>;
  openings: Readonly<Record<string, LiveOpening | undefined>>;
  outdoor: Readonly<Record<string, { value: number | null; entity_id: string | null } | undefined>>;
}

/** How openings to outside enter the field (the `boundaries` of the `roomcanvas/home` answer). */
export interface BoundaryRule {
  rule: 'boundary' | 'outdoor';
  /** A closed opening's weight against a sensor at the same distance. */
  closed_gain: number;
  /** A sensor's weight in another room than its own, against one of the room itself. */
  other_room_gain: number;
  r_si: number;
  /** Indoor rooms with openings to outside: `k` = area-weighted U · R_si. */
  rooms: Readonly<
    Record<string, { k: number; openings: readonly string[]; always_open: boolean } | undefined>
  >;
}

/** What a room's openings add to its field: a value at a weight gain. */
export interface RoomBoundary {
  value: number;
  gain: number;
}

/** A live event: new values, or the end of the subscription (the integration reloaded). */
export type LiveEvent = { values: LiveValues } | { ended: string };

/** The part of Home Assistant's websocket connection the card subscribes with. */
export interface LiveConnection {
  subscribeMessage(
    callback: (event: LiveEvent) => void,
    message: { type: string } & Record<string, unknown>,
    options?: { resubscribe?: boolean },
  ): Promise<() => Promise<void>>;
}

/** Delay before subscribing again after the integration ended a subscription (ms). */
const RESUBSCRIBE_MS = [500, 1000, 2000, 5000, 10000];

/**
 * One card's subscription. Home Assistant's connection subscribes again by itself after a
 * reconnect; when the integration ends the subscription (the entry reloaded), this subscribes
 * again, with growing delays while the home is not back.
 */
export class LiveClient {
  private unsubscribe: (() => Promise<void>) | undefined;
  private generation = 0;
  private retryTimer: ReturnType<typeof setTimeout> | undefined;
  private attempts = 0;

  /** Whether the integration ended the subscription since the last values (an entry reload). */
  private reloaded = false;

  /**
   * `onValues` gets every event's values and whether they are the first after the integration
   * ended a subscription (the entry reloaded: its bundle or options may have changed).
   */
  constructor(
    private readonly onValues: (values: LiveValues, afterReload: boolean) => void,
    private readonly onError: (error: unknown) => void,
  ) {}

  /** Subscribes for an entry (stops any earlier subscription first). */
  start(connection: LiveConnection, entryId: string): void {
    this.stop();
    const generation = ++this.generation;
    const subscribe = (): void => {
      this.retryTimer = undefined;
      connection
        .subscribeMessage(
          (event) => {
            if (generation !== this.generation) return;
            if ('values' in event) {
              this.attempts = 0;
              const afterReload = this.reloaded;
              this.reloaded = false;
              this.onValues(event.values, afterReload);
            } else {
              // The entry reloaded: its new runtime answers a new subscription.
              this.unsubscribe = undefined;
              this.reloaded = true;
              this.retry(subscribe);
            }
          },
          { type: 'roomcanvas/subscribe', entry_id: entryId },
          { resubscribe: true },
        )
        .then((unsubscribe) => {
          if (generation !== this.generation) {
            void unsubscribe().catch(() => undefined);
            return;
          }
          this.unsubscribe = unsubscribe;
        })
        .catch((error: unknown) => {
          if (generation !== this.generation) return;
          this.onError(error);
          this.retry(subscribe);
        });
    };
    subscribe();
  }

  private retry(subscribe: () => void): void {
    const delay = RESUBSCRIBE_MS[Math.min(this.attempts, RESUBSCRIBE_MS.length - 1)] ?? 10000;
    this.attempts += 1;
    this.retryTimer = setTimeout(subscribe, delay);
  }

  /** Stops the subscription (the card left the page). */
  stop(): void {
    this.generation += 1;
    if (this.retryTimer !== undefined) clearTimeout(this.retryTimer);
    this.retryTimer = undefined;
    this.attempts = 0;
    this.reloaded = false;
    const unsubscribe = this.unsubscribe;
    this.unsubscribe = undefined;
    if (unsubscribe !== undefined) void unsubscribe().catch(() => undefined);
  }
}

/** Each room's value of a quantity from the live values (null: none). */
export function liveRoomValues(
  live: LiveValues | undefined,
  rooms: readonly BundleRoom[],
  quantity: string,
): Record<string, number | null> {
  const values: Record<string, number | null> = {};
  for (const room of rooms) {
    const value = (live?.rooms[room.id] as Record<string, unknown> | undefined)?.[quantity] as
      LiveRoomValue | undefined;
    values[room.id] = value?.value ?? null;
  }
  return values;
}

/** Each bundle sensor's value of a quantity from the live values (null: none or left out). */
export function liveSensorValues(
  live: LiveValues | undefined,
  sensors: readonly BundleSensor[],
  quantity: string,
): Record<string, number | null> {
  const values: Record<string, number | null> = {};
  for (const sensor of sensors) {
    const value = live?.sensors[sensor.sensor]?.[quantity]?.value;
    values[sensor.sensor] = typeof value === 'number' ? value : null;
  }
  return values;
}

/** Each room's boundary from the live values (null: its openings add nothing). */
export function liveBoundaries(
  live: LiveValues | undefined,
  rooms: readonly BundleRoom[],
  quantity: string,
): Record<string, RoomBoundary | null> {
  const result: Record<string, RoomBoundary | null> = {};
  for (const room of rooms) {
    const value = (live?.rooms[room.id] as Record<string, unknown> | undefined)?.[quantity] as
      LiveRoomValue | undefined;
    result[room.id] =
      value === undefined || value.boundary === null
        ? null
        : { value: value.boundary, gain: value.boundary_gain };
  }
  return result;
}

/** A window open for at least this share of a history step counts as open in it. */
export const OPEN_SHARE = 0.5;

/**
 * A room's boundary from its value and the outdoor value, by the integration's rule (for
 * history): an outdoor room, the paper's rule, an opening that cannot close or an open window
 * (`open`): outdoor air at a sensor's weight; closed glass, for temperature only, at
 * `air − k · (air − outdoor)` and the closed gain; else nothing.
 */
export function roomBoundary(
  rule: BoundaryRule,
  room: Pick<BundleRoom, 'id' | 'outdoor'>,
  quantity: string,
  air: number | null,
  outdoor: number | null,
  open = false,
): RoomBoundary | null {
  if (outdoor === null || !Number.isFinite(outdoor)) return null;
  if (room.outdoor || rule.rule === 'outdoor') return { value: outdoor, gain: 1 };
  const openings = rule.rooms[room.id];
  if (openings === undefined) return null;
  if (openings.always_open || open) return { value: outdoor, gain: 1 };
  if (quantity !== 'temperature' || air === null || !Number.isFinite(air)) return null;
  return { value: air - openings.k * (air - outdoor), gain: rule.closed_gain };
}
