/**
 * Registration with the browser and with Home Assistant's card picker. The globals are passed in
 * (defaulting to the page's), so the unit tests run these helpers against fakes.
 */

/** An entry of `window.customCards`, the list Home Assistant's card picker reads. */
export interface CustomCardEntry {
  type: string;
  name: string;
  description: string;
  preview: boolean;
  documentationURL: string;
}

declare global {
  interface Window {
    customCards?: CustomCardEntry[];
  }
}

/** The part of `CustomElementRegistry` the helpers use. */
export type ElementRegistry = Pick<CustomElementRegistry, 'get' | 'define' | 'whenDefined'>;

/** Adds the card to `window.customCards` unless an entry of the same type is there already. */
export function registerCustomCard(
  entry: CustomCardEntry,
  target: { customCards?: CustomCardEntry[] } = window,
): void {
  const cards = (target.customCards ??= []);
  if (!cards.some((card) => card.type === entry.type)) cards.push(entry);
}

/**
 * Defines a custom element unless the name is taken (the card's module may be loaded twice: as a
 * dashboard resource and as an extra module URL). Home Assistant 2026.8 and later can swap in a
 * scoped registry while it boots, so the definition is checked again once `home-assistant` itself
 * is defined. Resolves when that second check has run.
 */
export async function defineElementOnce(
  name: string,
  constructor: CustomElementConstructor,
  currentRegistry: () => ElementRegistry = () => customElements,
): Promise<void> {
  const defineIfMissing = (): void => {
    const registry = currentRegistry();
    if (!registry.get(name)) registry.define(name, constructor);
  };
  defineIfMissing();
  await currentRegistry().whenDefined('home-assistant');
  // Read the registry again: the one defined first may have been replaced in the meantime.
  defineIfMissing();
}
