import type { ReactiveController, ReactiveControllerHost } from 'lit';
import { describe, expect, it } from 'vitest';

import { LocalizeController } from '../../src/localize/localize-controller.js';
import { loadTranslations } from '../../src/localize/localize.js';

/** A Lit host that counts the updates asked of it. */
function fakeHost(): ReactiveControllerHost & { requested: number } {
  const controllers: ReactiveController[] = [];
  return {
    requested: 0,
    addController: (controller) => controllers.push(controller),
    removeController: () => undefined,
    requestUpdate() {
      this.requested += 1;
    },
    updateComplete: Promise.resolve(true),
  };
}

describe('LocalizeController', () => {
  it('answers in English, and in German once loaded, rendering again then', async () => {
    const host = fakeHost();
    let hass = { language: 'en' };
    const strings = new LocalizeController(host, () => hass);
    strings.hostUpdate();
    expect(strings.t('option.title')).toBe('Title');
    expect(host.requested).toBe(0);

    hass = { language: 'de' };
    strings.hostUpdate();
    // The load the controller started; its own callback runs first.
    await loadTranslations('de');
    expect(host.requested).toBe(1);
    expect(strings.t('option.title')).toBe('Titel');

    // The same language again asks nothing more.
    strings.hostUpdate();
    await loadTranslations('de');
    expect(host.requested).toBe(1);
    expect(strings.t('config.between', { key: 'k', min: 1, max: 2, value: 3 })).toBe(
      "'k' muss zwischen 1 und 2 liegen (erhalten: 3).",
    );
  });
});
