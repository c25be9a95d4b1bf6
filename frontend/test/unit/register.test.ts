import { describe, expect, it } from 'vitest';

import {
  defineElementOnce,
  registerCustomCard,
  type CustomCardEntry,
  type ElementRegistry,
} from '../../src/register.js';

const ENTRY: CustomCardEntry = {
  type: 'roomcanvas-card',
  name: 'RoomCanvas',
  description: 'A card',
  preview: true,
  documentationURL: 'https://example.org/docs',
};

/** A registry that records definitions and lets the test decide when `home-assistant` exists. */
class FakeRegistry implements ElementRegistry {
  readonly defined = new Map<string, CustomElementConstructor>();
  defineCalls = 0;
  private resolveHomeAssistant: (() => void) | undefined;
  private readonly homeAssistant = new Promise<CustomElementConstructor>((resolve) => {
    this.resolveHomeAssistant = () => {
      resolve({ name: 'HomeAssistant' } as unknown as CustomElementConstructor);
    };
  });

  get(name: string): CustomElementConstructor | undefined {
    return this.defined.get(name);
  }

  define(name: string, constructor: CustomElementConstructor): void {
    if (this.defined.has(name)) throw new Error(`'${name}' has already been defined`);
    this.defineCalls += 1;
    this.defined.set(name, constructor);
  }

  whenDefined(name: string): Promise<CustomElementConstructor> {
    if (name !== 'home-assistant') throw new Error(`unexpected whenDefined(${name})`);
    return this.homeAssistant;
  }

  defineHomeAssistant(): void {
    this.resolveHomeAssistant?.();
  }
}

// Only their identity matters: the fake registry never constructs them.
const Card = { name: 'Card' } as unknown as CustomElementConstructor;
const OtherCard = { name: 'OtherCard' } as unknown as CustomElementConstructor;

describe('registerCustomCard', () => {
  it('creates window.customCards when it is missing', () => {
    const target: { customCards?: CustomCardEntry[] } = {};
    registerCustomCard(ENTRY, target);
    expect(target.customCards).toEqual([ENTRY]);
  });

  it('adds the entry once, however often the module is evaluated', () => {
    const other = { ...ENTRY, type: 'other-card' };
    const target = { customCards: [other] };
    registerCustomCard(ENTRY, target);
    registerCustomCard(ENTRY, target);
    expect(target.customCards).toEqual([other, ENTRY]);
  });
});

describe('defineElementOnce', () => {
  it('defines the element straight away', () => {
    const registry = new FakeRegistry();
    void defineElementOnce('roomcanvas-card', Card, () => registry);
    expect(registry.get('roomcanvas-card')).toBe(Card);
  });

  it('leaves an existing definition alone instead of throwing', async () => {
    const registry = new FakeRegistry();
    registry.define('roomcanvas-card', OtherCard);
    const done = defineElementOnce('roomcanvas-card', Card, () => registry);
    registry.defineHomeAssistant();
    await done;
    expect(registry.get('roomcanvas-card')).toBe(OtherCard);
    expect(registry.defineCalls).toBe(1);
  });

  it('defines the element again in a registry that replaced the first one before home-assistant', async () => {
    const first = new FakeRegistry();
    const scoped = new FakeRegistry();
    let current: FakeRegistry = first;
    const done = defineElementOnce('roomcanvas-card', Card, () => current);
    expect(first.get('roomcanvas-card')).toBe(Card);
    current = scoped;
    first.defineHomeAssistant();
    await done;
    expect(scoped.get('roomcanvas-card')).toBe(Card);
  });
});
