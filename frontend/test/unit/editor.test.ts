import { describe, expect, it } from 'vitest';

import { validateConfig } from '../../src/config/card-config.js';
import {
  changedConfig,
  editorSchema,
  optionDefaults,
  selectorOf,
  shownData,
  type FormField,
} from '../../src/config/editor-schema.js';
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
        if (spec.slider === true) {
          // A slider needs a range, and its steps from the minimum reach the maximum and the default.
          expect(spec.range).toBeDefined();
          const [min, max] = spec.range ?? [0, 0];
          const steps = (value: number): number => (value - min) / spec.step;
          expect(steps(max)).toBeCloseTo(Math.round(steps(max)), 9);
          expect(steps(spec.default ?? min)).toBeCloseTo(Math.round(steps(spec.default ?? min)), 9);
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
