/**
 * The shown home's live values: the card subscribes to what the integration pushes
 * (`roomcanvas/subscribe`, see live.ts) as soon as the home is known, subscribes anew on a new
 * connection, and tells when the entry reloaded. A Lit controller: each new set of values
 * updates the host as a change of `live`, and it unsubscribes when the host leaves the page.
 */
import type { ReactiveController, ReactiveElement } from 'lit';

import { LiveClient, type LiveConnection, type LiveValues } from '../live.js';

export class LiveController implements ReactiveController {
  /** What the integration pushed last: every value the card draws. */
  values: LiveValues | undefined;
  private connection: LiveConnection | undefined;
  /** The entry whose values are subscribed to. */
  private entry: string | undefined;
  private readonly client = new LiveClient(
    (values, afterReload) => {
      const previous = this.values;
      this.values = values;
      this.host.requestUpdate('live', previous);
      if (afterReload) this.reloaded();
    },
    (error) => {
      console.warn('RoomCanvas: the live values could not be subscribed to', error);
    },
  );

  /** `reloaded`: the entry reloaded (new options, a rebuilt bundle). */
  constructor(
    private readonly host: ReactiveElement,
    private readonly reloaded: () => void,
  ) {
    host.addController(this);
  }

  hostDisconnected(): void {
    this.stop();
  }

  /** Subscribes to an entry's values on a connection. */
  start(connection: LiveConnection | undefined, entry: string): void {
    this.entry = entry;
    this.follow(connection);
  }

  /** Subscribes anew when Home Assistant's connection is a new one (a new `hass` altogether). */
  follow(connection: LiveConnection | undefined): void {
    if (this.entry === undefined || connection === this.connection) return;
    this.connection = connection;
    if (connection !== undefined) this.client.start(connection, this.entry);
  }

  /** Ends the subscription and forgets the values. */
  stop(): void {
    this.client.stop();
    this.entry = undefined;
    this.connection = undefined;
    this.values = undefined;
  }
}
