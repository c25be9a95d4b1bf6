import { describe, expect, it } from 'vitest';

import type { RoomCanvasCard } from '../../src/card/roomcanvas-card.js';
import { installOn, sceneHook } from '../../src/testing/probes.js';

/** A stand-in for the card: the private fields the hook reads. */
class FakeCard {
  scene: unknown;
  feed = { values: { rooms: {}, sensors: {} } };
  live = { values: { units: {} } };
  renderScheduler = { request: () => undefined };
  history = { mode: 'history' };
}

const asCard = (card: FakeCard): RoomCanvasCard => card as unknown as RoomCanvasCard;

describe('the test probes', () => {
  it('give the card class sceneForTesting and timeForTesting, once', () => {
    installOn(FakeCard as unknown as CustomElementConstructor);
    const card = new FakeCard();
    expect(asCard(card).timeForTesting).toBe(card.history);
    // No scene yet: no hook.
    expect(asCard(card).sceneForTesting).toBeUndefined();
    // A second install (the card defined in a second registry) leaves the first one.
    Object.defineProperty(FakeCard.prototype, 'timeForTesting', { value: 'first' });
    installOn(FakeCard as unknown as CustomElementConstructor);
    expect(asCard(card).timeForTesting).toBe('first');
  });
  it('read the scene, its values and the live values', () => {
    const card = new FakeCard();
    card.scene = { surfaceValue: (point: readonly number[]) => point[0] ?? null };
    const hook = sceneHook(asCard(card));
    expect(hook?.values).toBe(card.feed.values);
    expect(hook?.live).toBe(card.live.values);
    expect(hook?.valueAt([21.5, 0, 0])).toBe(21.5);
  });
});
