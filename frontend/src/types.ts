import type { LiveConnection } from './live.js';

/**
 * The part of Home Assistant's frontend `hass` object the card reads. Home Assistant passes a much
 * larger object; listing only what we use keeps the tests' fake honest about our dependencies.
 */
export interface HassEntityState {
  entity_id: string;
  state: string;
  attributes: Record<string, unknown>;
  last_changed: string;
  last_updated: string;
}

export interface HomeAssistant {
  states: Record<string, HassEntityState | undefined>;
  themes: { darkMode: boolean };
  language: string;
  /**
   * Home Assistant's locale settings (language, 12/24 h clock, and `time_zone`: `server` or
   * `local`, the browser's), when the frontend has them.
   */
  locale?: { language: string; time_format?: string; time_zone?: string };
  /** `time_zone`: Home Assistant's time zone (IANA name), which the times are shown in. */
  config: { unit_system: { temperature: string }; time_zone?: string };
  callWS<T>(message: { type: string } & Record<string, unknown>): Promise<T>;
  /** The websocket connection, for subscriptions (`roomcanvas/subscribe`). */
  connection?: LiveConnection;
  /** `fetch` with the user's access token (Home Assistant's authenticated HTTP API). */
  fetchWithAuth(path: string, init?: RequestInit): Promise<Response>;
}

/** What `getGridOptions()` returns: the card's size in a sections dashboard's grid. */
export interface GridOptions {
  columns: number;
  rows: number;
  min_columns: number;
  min_rows: number;
}
