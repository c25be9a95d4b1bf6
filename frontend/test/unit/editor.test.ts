import { describe, expect, it } from 'vitest';

import { CEILINGS, MODES, QUANTITIES, SCALES } from '../../src/const.js';
import { TRANSFERS } from '../../src/transfer-function.js';
import { THRESHOLD_DIRECTIONS } from '../../src/time/time-config.js';
import { RANGE_PRESETS } from '../../src/time/timeline.js';

describe('the visual editor', () => {
  it('offers exactly the choices the config accepts', async () => {
    // The editor module defines a custom element; give it the two globals it touches.
    Object.assign(globalThis, {
      HTMLElement: Object,
      customElements: { get: () => undefined, define: () => undefined },
    });
    const { EDITOR_CHOICES, EDITOR_SCHEMA } = await import('../../src/config/editor.js');
    expect(EDITOR_CHOICES).toEqual({
      mode: MODES,
      quantity: QUANTITIES,
      scale: SCALES,
      ceiling: CEILINGS,
      transfer: TRANSFERS,
      history_range: RANGE_PRESETS,
      threshold_direction: THRESHOLD_DIRECTIONS,
    });
    const names = JSON.stringify(EDITOR_SCHEMA)
      .match(/"name":"(\w+)"/g)
      ?.map((m) => m.slice(8, -1));
    expect(new Set(names)).toEqual(
      new Set([
        'title',
        'entry',
        'mode',
        'quantity',
        'scale',
        'discrete',
        'min',
        'max',
        'comfort',
        'steps',
        'wall_height',
        'ceiling',
        'labels',
        'sensors',
        'transfer',
        'opacity',
        'slice_height',
        'time_bar',
        'history_range',
        'speed',
        'threshold',
        'threshold_direction',
      ]),
    );
  });
});
