/**
 * The visual editor's `ha-form` schema, read from the option table, and what the form shows and
 * writes back. Pure functions; the table and the labels are passed in, so the editor's chunk holds
 * no module of the first chunk (it imports only types from there).
 *
 * The form shows every option's effective value: the configuration's, else its default (the
 * table's, or one that depends on the rest of the configuration, the user's unit or the homes set
 * up). What it writes back is the configuration with only what the user changed: a default the
 * form merely shows is never written, and a field changed back to its default is left out again.
 * (Home Assistant's own card editors merge their defaults into the form's data too, but pass the
 * whole form on, so every shown default lands in the YAML at the first change.)
 */
import type { HomeChoice } from '../home.js';
import type { EditorGroup, EditorLabelKey, OptionSpec, OptionTable } from './options.js';

/** One field (or grid of fields) of an `ha-form` schema. */
export type FormField = Readonly<Record<string, unknown>>;

/** The text of a label key in the user's language. */
export type Label = (key: EditorLabelKey, values?: Readonly<Record<string, string>>) => string;

/** A configuration as the editor holds it: the card's YAML as a plain object. */
export type ConfigData = Readonly<Record<string, unknown>>;

/**
 * The defaults the table cannot hold, for a configuration: those that depend on other options or
 * on Home Assistant (the colour scale's ends by quantity and unit, the only home).
 */
export type DerivedDefaults = (config: ConfigData) => ConfigData;

/** What the form is built for besides the table: the homes, once the integration listed them. */
export interface FormContext {
  /** The loaded RoomCanvas homes; undefined while unknown (Home Assistant's own entry picker). */
  homes?: readonly HomeChoice[] | undefined;
  /** The configuration's `entry`, offered even when no loaded home has it. */
  entry?: unknown;
}

/** The homes as choices: by title (and id where two share a title); an unknown `entry` too. */
function homeOptions(
  homes: readonly HomeChoice[],
  entry: unknown,
  label: Label,
): { value: string; label: string }[] {
  const titles = homes.map((home) => home.title);
  const options = homes.map((home) => ({
    value: home.entry_id,
    label:
      titles.indexOf(home.title) === titles.lastIndexOf(home.title)
        ? home.title
        : `${home.title} (${home.entry_id})`,
  }));
  if (typeof entry === 'string' && entry !== '' && !homes.some((h) => h.entry_id === entry)) {
    options.push({ value: entry, label: label('editor.unknown_home', { entry }) });
  }
  return options;
}

/** Home Assistant's selector for one option. */
export function selectorOf(
  name: string,
  spec: OptionSpec,
  label: Label,
  context: FormContext = {},
): FormField {
  switch (spec.kind) {
    case 'text':
      return { text: {} };
    case 'entry':
      return context.homes === undefined
        ? { config_entry: { integration: spec.integration } }
        : {
            select: { mode: 'dropdown', options: homeOptions(context.homes, context.entry, label) },
          };
    case 'boolean':
      return { boolean: {} };
    case 'choice':
      return {
        select: {
          mode: 'dropdown',
          options: spec.values.map((value) => ({
            value,
            // The table's rows and their labels are checked against each other by type.
            label: label(`choice.${name}.${value}` as EditorLabelKey),
          })),
        },
      };
    case 'number':
      return {
        number: {
          mode: spec.slider === true ? 'slider' : 'box',
          step: spec.step,
          ...(spec.range === undefined ? {} : { min: spec.range[0], max: spec.range[1] }),
          ...(spec.unit === undefined ? {} : { unit_of_measurement: spec.unit }),
        },
      };
  }
}

/** The form: one field per option, in the table's order; each group's options in one grid. */
export function editorSchema(
  options: OptionTable,
  label: Label,
  context: FormContext = {},
): FormField[] {
  const schema: FormField[] = [];
  let grid: { group: EditorGroup; fields: FormField[] } | undefined;
  for (const [name, spec] of Object.entries(options)) {
    const field = { name, selector: selectorOf(name, spec, label, context) };
    if (spec.group === undefined) {
      schema.push(field);
      grid = undefined;
    } else if (grid?.group === spec.group) {
      grid.fields.push(field);
    } else {
      grid = { group: spec.group, fields: [field] };
      schema.push({ type: 'grid', name: '', schema: grid.fields });
    }
  }
  return schema;
}

/** The defaults of the options that have one in the table. */
export function optionDefaults(options: OptionTable): Record<string, unknown> {
  return Object.fromEntries(
    Object.entries(options).flatMap(([name, spec]) =>
      'default' in spec ? [[name, spec.default]] : [],
    ),
  );
}

/** The only home's entry id as `entry`'s default; none while the homes are unknown or several. */
export function homeDefault(homes: readonly HomeChoice[] | undefined): ConfigData {
  return homes?.length === 1 && homes[0] !== undefined ? { entry: homes[0].entry_id } : {};
}

/** What the form shows: the configuration, and the default of every option it leaves unset. */
export function shownData(
  options: OptionTable,
  config: ConfigData,
  derived?: DerivedDefaults,
): Record<string, unknown> {
  const unset = (value: unknown): boolean => value === undefined || value === null;
  const set = Object.fromEntries(Object.entries(config).filter(([, value]) => !unset(value)));
  return { ...optionDefaults(options), ...derived?.(set), ...set };
}

const same = (a: unknown, b: unknown): boolean =>
  a === b || (typeof a === 'object' && JSON.stringify(a) === JSON.stringify(b));

const isEmpty = (value: unknown): boolean =>
  value === undefined || value === null || value === '' || Number.isNaN(value);

/**
 * The configuration after the form sent `value` (the whole form, as `ha-form` sends it): the
 * fields whose value differs from the shown one are the user's change. An emptied field is
 * removed rather than stored as an empty string or null, and a field changed to its default is
 * left out; everything else (what the YAML held, `views` included) is kept as it was.
 */
export function changedConfig(
  options: OptionTable,
  config: ConfigData,
  value: ConfigData,
  derived?: DerivedDefaults,
): Record<string, unknown> {
  const shown = shownData(options, config, derived);
  const next = new Map(Object.entries(config));
  const changed = Object.keys(value).filter((name) => !same(value[name], shown[name]));
  for (const name of changed) {
    if (isEmpty(value[name])) next.delete(name);
    else next.set(name, value[name]);
  }
  for (const name of changed) {
    if (!next.has(name)) continue;
    const rest = Object.fromEntries([...next].filter(([key]) => key !== name));
    if (same(next.get(name), shownData(options, rest, derived)[name])) next.delete(name);
  }
  return Object.fromEntries(next);
}
