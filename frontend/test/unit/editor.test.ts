import { describe, expect, it } from 'vitest';

import { scaleDefaults, validateConfig } from '../../src/config/card-config.js';
import {
  changedConfig,
  editorSchema,
  homeDefault,
  optionDefaults,
  selectorOf,
  shownData,
  type ConfigData,
  type DerivedDefaults,
  type FormField,
} from '../../src/config/editor-schema.js';
import type { HomeChoice } from '../../src/home.js';
import { OPTIONS, type OptionSpec } from '../../src/config/options.js';
import { localize } from '../../src/localize/localize.js';

const TYPE = 'custom:roomcanvas-card';
const ROWS = Object.entries(OPTIONS) as [string, OptionSpec][];
const label = (key: string): string => `<${key}>`;

/** The fields of a schema, grids opened. */
function fields(schema: readonly FormField[]): { name: string; selector: FormField }[] {
  return schema.flatMap((field) =>
    field.type === 'grid'
      ? fields(field.schema as FormField[])
      : [field as { name: string; selector: FormField }],
  );
}

const accepts = (key: string, value: unknown): boolean => {
  try {
    validateConfig({ type: TYPE, [key]: value });
    return true;
  } catch {
    return false;
  }
};

describe('the visual editor', () => {
  const schema = editorSchema(OPTIONS, label);

  it('has one field per option of the table, in its order, each with its selector', () => {
    expect(fields(schema)).toEqual(
      ROWS.map(([name, spec]) => ({ name, selector: selectorOf(name, spec, label) })),
    );
  });

  it('groups the options of one group in one grid', () => {
    const grids = schema.filter((field) => field.type === 'grid');
    const groups = [...new Set(ROWS.flatMap(([, spec]) => spec.group ?? []))];
    expect(grids).toHaveLength(groups.length);
    grids.forEach((grid, i) => {
      expect(fields(grid.schema as FormField[]).map((f) => f.name)).toEqual(
        ROWS.filter(([, spec]) => spec.group === groups[i]).map(([name]) => name),
      );
    });
  });

  it.each(ROWS)('offers for %s what the validation accepts', (name, spec) => {
    const selector = selectorOf(name, spec, label);
    switch (spec.kind) {
      case 'choice': {
        const options = (selector.select as { options: { value: string; label: string }[] })
          .options;
        expect(options.map((o) => o.value)).toEqual(spec.values);
        expect(options.map((o) => o.label)).toEqual(
          spec.values.map((v) => `<choice.${name}.${v}>`),
        );
        for (const value of spec.values) expect(accepts(name, value)).toBe(true);
        expect(accepts(name, `${spec.values[0] ?? ''}-not-a-choice`)).toBe(false);
        break;
      }
      case 'number': {
        const number = selector.number as Record<string, unknown>;
        expect(number.step).toBe(spec.step);
        expect(number.mode).toBe(spec.slider === true ? 'slider' : 'box');
        if (spec.range === undefined) {
          expect(number.min).toBeUndefined();
          expect(number.max).toBeUndefined();
          expect(accepts(name, -1e6)).toBe(true);
          expect(accepts(name, 1e6)).toBe(true);
        } else {
          const [min, max] = spec.range;
          expect([number.min, number.max]).toEqual([min, max]);
          // The field's ends are accepted, one step beyond them refused.
          expect(accepts(name, min)).toBe(true);
          expect(accepts(name, max)).toBe(true);
          expect(accepts(name, min - spec.step)).toBe(false);
          expect(accepts(name, max + spec.step)).toBe(false);
        }
        // A slider needs a range.
        if (spec.slider === true) expect(spec.range).toBeDefined();
        // The browser counts steps from the field's minimum (0 without one) and marks a value
        // between two steps invalid: the default and the range's ends lie on a step.
        const base = spec.range?.[0] ?? 0;
        const steps = (value: number): number => (value - base) / spec.step;
        for (const value of [
          ...(spec.range ?? []),
          ...(spec.default === undefined ? [] : [spec.default]),
        ]) {
          expect(steps(value), `${name}: ${value}`).toBeCloseTo(Math.round(steps(value)), 9);
        }
        if (spec.integer === true) expect(accepts(name, (spec.range?.[0] ?? 0) + 0.5)).toBe(false);
        expect(accepts(name, 'a number')).toBe(false);
        break;
      }
      case 'boolean':
        expect(selector).toEqual({ boolean: {} });
        expect([accepts(name, true), accepts(name, false), accepts(name, 'yes')]).toEqual([
          true,
          true,
          false,
        ]);
        break;
      case 'text':
      case 'entry':
        expect(Object.keys(selector)).toEqual([spec.kind === 'text' ? 'text' : 'config_entry']);
        expect([accepts(name, 'something'), accepts(name, '')]).toEqual([true, false]);
        break;
    }
  });

  it('has the defaults the validation applies', () => {
    const resolved = validateConfig({ type: TYPE }) as unknown as Record<string, unknown>;
    for (const [name, spec] of ROWS) {
      expect(resolved[name], name).toEqual('default' in spec ? spec.default : undefined);
      if ('default' in spec) {
        expect(accepts(name, spec.default), name).toBe(true);
      }
    }
  });

  it('shows every default as the current value when the option is unset', () => {
    const shown = shownData(OPTIONS, { type: TYPE, labels: false });
    expect(shown).toMatchObject({
      type: TYPE,
      labels: false,
      sensors: true,
      time_bar: true,
      mode: 'rooms',
      quantity: 'temperature',
      scale: 'diverging',
      wall_height: 1.4,
    });
    const resolved = validateConfig({ type: TYPE, labels: false });
    for (const [name, value] of Object.entries(shown)) {
      expect(resolved[name as keyof typeof resolved], name).toEqual(value);
    }
    expect(Object.keys(optionDefaults(OPTIONS))).toEqual(
      ROWS.filter(([, spec]) => 'default' in spec).map(([name]) => name),
    );
  });

  it('writes what the user changed, not the defaults it shows, and drops emptied fields', () => {
    const config = { type: TYPE, mode: 'surfaces', title: 'Flat' };
    const form = { ...shownData(OPTIONS, config), mode: 'plain', title: '', labels: false };
    expect(changedConfig(OPTIONS, config, form)).toEqual({
      type: TYPE,
      mode: 'plain',
      labels: false,
    });
    // A value the user set stays, even when it equals the default.
    expect(changedConfig(OPTIONS, { type: TYPE, mode: 'rooms' }, { mode: 'rooms' })).toEqual({
      type: TYPE,
      mode: 'rooms',
    });
    // Views, which the form does not show, are kept.
    const views = [{ name: 'Kitchen', position: [2, 14, 3], target: [2.5, 9.5, -1] }];
    expect(changedConfig(OPTIONS, { type: TYPE, views }, { threshold: 24 })).toEqual({
      type: TYPE,
      views,
      threshold: 24,
    });
  });

  it('labels every field and every choice', () => {
    const keys = JSON.stringify(editorSchema(OPTIONS, (key) => key)).match(
      /(?:option|choice)\.[\w.]+/g,
    );
    const names = ROWS.map(([name]) => `option.${name}`);
    for (const key of [...(keys ?? []), ...names] as Parameters<typeof localize>[1][]) {
      expect(localize('en', key)).not.toBe(key);
    }
  });
});

/** Two homes, as `roomcanvas/homes` lists them. */
const HOMES: HomeChoice[] = [
  { entry_id: 'e-flat', title: 'Flat' },
  { entry_id: 'e-cabin', title: 'Cabin' },
];

/** The editor's derived defaults for a unit and the homes (as the editor element builds them). */
const derivedFor =
  (unit: string, homes?: readonly HomeChoice[]): DerivedDefaults =>
  (config: ConfigData) => ({ ...scaleDefaults(config, unit), ...homeDefault(homes) });

describe("the editor's data", () => {
  const derived = derivedFor('°C', HOMES.slice(0, 1));

  it('shows the effective value of every option of an empty config', () => {
    const shown = shownData(OPTIONS, { type: TYPE }, derived);
    const resolved = validateConfig({ type: TYPE }) as unknown as Record<string, unknown>;
    for (const [name, spec] of ROWS) {
      if ('default' in spec) expect(shown[name], name).toEqual(resolved[name]);
    }
    expect(shown).toMatchObject({
      labels: true,
      sensors: true,
      time_bar: true,
      discrete: false,
      mode: 'rooms',
      quantity: 'temperature',
      scale: 'diverging',
      wall_height: 1.4,
      // As the card resolves it (colour-range), and the only home.
      comfort: 21,
      entry: 'e-flat',
    });
    // The scale's ends have no fixed default (unset, they follow the indoor values: shown
    // empty, "automatic"), nor has the threshold (no threshold view).
    expect(
      Object.keys(OPTIONS)
        .filter((name) => shown[name] === undefined)
        .sort(),
    ).toEqual(['max', 'min', 'threshold', 'title']);
  });

  it("shows the scale's comfort for the quantity, the unit and the ends set", () => {
    const shown = (config: ConfigData, unit = '°C'): unknown => {
      const { min, max, comfort } = shownData(OPTIONS, { type: TYPE, ...config }, derivedFor(unit));
      return { min, max, comfort };
    };
    expect(shown({}, '°F')).toEqual({ min: undefined, max: undefined, comfort: 70 });
    expect(shown({ quantity: 'humidity' }, '°F')).toEqual({
      min: undefined,
      max: undefined,
      comfort: 50,
    });
    expect(shown({ min: 18 })).toEqual({ min: 18, max: undefined, comfort: 21 });
    // A comfort outside the ends set moves to their middle, as the card does.
    expect(shown({ min: 30 })).toEqual({ min: 30, max: undefined, comfort: 35 });
    // A value of the wrong type (YAML the card refuses) is shown as it is.
    expect(shown({ min: 'cold' })).toEqual({ min: 'cold', max: undefined, comfort: 21 });
  });

  it('shows no home as the default when there are several, or while they are unknown', () => {
    expect(shownData(OPTIONS, { type: TYPE }, derivedFor('°C', HOMES)).entry).toBeUndefined();
    expect(shownData(OPTIONS, { type: TYPE }, derivedFor('°C')).entry).toBeUndefined();
    expect(shownData(OPTIONS, { type: TYPE, entry: 'e-cabin' }, derived).entry).toBe('e-cabin');
  });

  /** One edit in the form: ha-form sends the whole form with one field changed. */
  const edit = (
    config: ConfigData,
    name: string,
    value: unknown,
    using: DerivedDefaults = derived,
  ): Record<string, unknown> =>
    changedConfig(OPTIONS, config, { ...shownData(OPTIONS, config, using), [name]: value }, using);

  it('writes only what the user changed away from the defaults', () => {
    let config: ConfigData = { type: TYPE };
    config = edit(config, 'labels', false);
    expect(config).toEqual({ type: TYPE, labels: false });
    // Back to the default: left out again.
    config = edit(config, 'labels', true);
    expect(config).toEqual({ type: TYPE });
    config = edit(config, 'quantity', 'humidity');
    expect(config).toEqual({ type: TYPE, quantity: 'humidity' });
    // The scale's shown comfort follows the quantity; its ends stay automatic, none written.
    expect(shownData(OPTIONS, config, derived)).toMatchObject({ comfort: 50 });
    expect(shownData(OPTIONS, config, derived).min).toBeUndefined();
    config = edit(config, 'comfort', 50);
    expect(config).toEqual({ type: TYPE, quantity: 'humidity' });
    config = edit(config, 'min', 25);
    expect(config).toEqual({ type: TYPE, quantity: 'humidity', min: 25 });
    // A number field emptied (ha-form sends undefined) is removed, and shows its default again.
    config = edit(config, 'min', undefined);
    expect(config).toEqual({ type: TYPE, quantity: 'humidity' });
    config = edit(config, 'wall_height', 2.5);
    config = edit(config, 'mode', 'slice');
    expect(config).toEqual({ type: TYPE, quantity: 'humidity', wall_height: 2.5, mode: 'slice' });
    config = edit(config, 'mode', 'rooms');
    config = edit(config, 'quantity', 'temperature');
    config = edit(config, 'wall_height', 1.4);
    expect(config).toEqual({ type: TYPE });
    // The form sending what it shows changes nothing.
    expect(changedConfig(OPTIONS, config, shownData(OPTIONS, config, derived), derived)).toEqual(
      config,
    );
  });

  it('keeps what the YAML holds, even a default, unless that field is changed', () => {
    const yaml = { type: TYPE, mode: 'rooms', labels: true, views: [], grid_options: { rows: 8 } };
    expect(edit(yaml, 'sensors', false)).toEqual({ ...yaml, sensors: false });
    expect(edit(yaml, 'mode', 'plain')).toEqual({ ...yaml, mode: 'plain' });
    expect(edit({ ...yaml, mode: 'plain' }, 'mode', 'rooms')).toEqual(
      Object.fromEntries(Object.entries(yaml).filter(([key]) => key !== 'mode')),
    );
  });

  it('writes the chosen home only when the choice is needed or differs', () => {
    // The only home is shown; choosing it changes nothing.
    expect(edit({ type: TYPE }, 'entry', 'e-flat')).toEqual({ type: TYPE });
    const several = derivedFor('°C', HOMES);
    expect(edit({ type: TYPE }, 'entry', 'e-cabin', several)).toEqual({
      type: TYPE,
      entry: 'e-cabin',
    });
    // The dropdown cleared.
    expect(edit({ type: TYPE, entry: 'e-cabin' }, 'entry', undefined, several)).toEqual({
      type: TYPE,
    });
  });
});

describe("the editor's home choice", () => {
  const entrySelect = (homes: readonly HomeChoice[] | undefined, entry?: string): unknown =>
    selectorOf('entry', OPTIONS.entry, label, { homes, entry });

  it('offers the loaded homes by title', () => {
    expect(entrySelect(HOMES)).toEqual({
      select: {
        mode: 'dropdown',
        options: [
          { value: 'e-flat', label: 'Flat' },
          { value: 'e-cabin', label: 'Cabin' },
        ],
      },
    });
  });

  it('names an entry no loaded home has, and tells homes of one title apart', () => {
    const twins = [...HOMES, { entry_id: 'e-flat-2', title: 'Flat' }];
    expect(entrySelect(twins, 'gone')).toEqual({
      select: {
        mode: 'dropdown',
        options: [
          { value: 'e-flat', label: 'Flat (e-flat)' },
          { value: 'e-cabin', label: 'Cabin' },
          { value: 'e-flat-2', label: 'Flat (e-flat-2)' },
          { value: 'gone', label: '<editor.unknown_home>' },
        ],
      },
    });
    expect(localize('en', 'editor.unknown_home', { entry: 'gone' })).toContain('gone');
  });

  it("is Home Assistant's entry picker while the homes are unknown", () => {
    expect(entrySelect(undefined, 'x')).toEqual({ config_entry: { integration: 'roomcanvas' } });
  });
});
