import { describe, expect, it } from 'vitest';

import { MAX_VIEWS } from '../../src/camera-views.js';
import { validateConfig } from '../../src/config/card-config.js';
import { validateInitialView, validateViews } from '../../src/config/views-config.js';
import { loadTranslations } from '../../src/localize/localize.js';

const TYPE = 'custom:roomcanvas-card';
const KITCHEN = { name: 'Kitchen', position: [2, 14, 3], target: [2.5, 9.5, -1] };

describe('views in the card config', () => {
  it('accepts views and an initial view naming one of them', () => {
    const config = validateConfig({ type: TYPE, views: [KITCHEN], view: 'Kitchen' });
    expect(config.views).toEqual([KITCHEN]);
    expect(config.view).toBe('Kitchen');
    expect(validateConfig({ type: TYPE }).views).toEqual([]);
  });

  it.each([
    [{ name: 'A', position: [1, 2, 3] }, "'views[0].target' must be a list of three numbers"],
    [{ name: 'A', position: [1, 2], target: [0, 0, 0] }, "'views[0].position' must be a list"],
    [{ name: 'A', position: [1, 2, 'x'], target: [0, 0, 0] }, "'views[0].position' must be"],
    [{ name: '', position: [1, 2, 3], target: [0, 0, 0] }, "'views[0].name' must be a non-empty"],
    [{ name: 'A', position: [1, 2, 3], target: [1, 2, 3] }, 'must not be the same point'],
    [{ name: 'A', position: [1, 2, 3], target: [0, 0, 0], zoom: 2 }, "unknown key 'zoom'"],
    ['Kitchen', "'views[0]' must be a mapping with 'name', 'position' and 'target'"],
  ])('rejects a bad view %j', (view, message) => {
    expect(() => validateConfig({ type: TYPE, views: [view] })).toThrow(message);
  });

  it('rejects views that are not a list, repeated names and too many views', () => {
    expect(() => validateConfig({ type: TYPE, views: KITCHEN })).toThrow(
      "RoomCanvas card: 'views' must be a list of views",
    );
    expect(() => validateViews([KITCHEN, { ...KITCHEN }])).toThrow(
      "'views[1].name' repeats the view name 'Kitchen'",
    );
    const many = Array.from({ length: MAX_VIEWS + 1 }, (_, i) => ({ ...KITCHEN, name: `V${i}` }));
    expect(() => validateViews(many)).toThrow(`at most ${MAX_VIEWS} views`);
  });

  it('rejects an initial view that names no view', () => {
    expect(() => validateConfig({ type: TYPE, views: [KITCHEN], view: 'Hall' })).toThrow(
      "RoomCanvas card: 'view' must be the name of one of 'views' ('Kitchen') (got \"Hall\").",
    );
    expect(() => validateInitialView('Hall', [])).toThrow('but there are no views');
    expect(() => validateInitialView(3, [])).toThrow("'view' must be the name");
  });

  it('words its messages in the language asked for', async () => {
    await loadTranslations('de');
    expect(() => validateConfig({ type: TYPE, views: [KITCHEN], view: 'Hall' }, 'de')).toThrow(
      "RoomCanvas-Karte: 'view' muss der Name einer der 'views' sein ('Kitchen') (erhalten: \"Hall\").",
    );
    expect(() => validateViews([KITCHEN, KITCHEN], 'de')).toThrow(
      "'views[1].name' wiederholt den Ansichtsnamen 'Kitchen'.",
    );
  });
});
