/**
 * The visual editor's `ha-form` schema, read from the option table, and what the form shows and
 * writes back. Pure functions; the table and the labels are passed in, so the editor's chunk holds
 * no module of the first chunk (it imports only types from there).
 */
import type { EditorGroup, EditorLabelKey, OptionSpec, OptionTable } from './options.js';

/** One field (or grid of fields) of an `ha-form` schema. */
export type FormField = Readonly<Record<string, unknown>>;

/** The text of a label key in the user's language. */
export type Label = (key: EditorLabelKey) => string;

/** Home Assistant's selector for one option. */
export function selectorOf(name: string, spec: OptionSpec, label: Label): FormField {
  switch (spec.kind) {
    case 'text':
      return { text: {} };
    case 'entry':
      return { config_entry: { integration: spec.integration } };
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
export function editorSchema(options: OptionTable, label: Label): FormField[] {
  const schema: FormField[] = [];
  let grid: { group: EditorGroup; fields: FormField[] } | undefined;
  for (const [name, spec] of Object.entries(options)) {
    const field = { name, selector: selectorOf(name, spec, label) };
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

/** The defaults of the options that have one. */
export function optionDefaults(options: OptionTable): Record<string, unknown> {
  return Object.fromEntries(
    Object.entries(options).flatMap(([name, spec]) =>
      'default' in spec ? [[name, spec.default]] : [],
    ),
  );
}

/** What the form shows: the configuration, and the default of every option it leaves unset. */
export function shownData(
  options: OptionTable,
  config: Readonly<Record<string, unknown>>,
): Record<string, unknown> {
  return { ...optionDefaults(options), ...config };
}

/**
 * The configuration after the form changed `value`: empty fields are removed rather than stored
 * as empty strings or nulls, and a default the form merely shows is not written into it.
 */
export function changedConfig(
  options: OptionTable,
  config: Readonly<Record<string, unknown>>,
  value: Readonly<Record<string, unknown>>,
): Record<string, unknown> {
  const isShownDefault = (name: string, v: unknown): boolean => {
    const spec = options[name];
    return !(name in config) && spec !== undefined && 'default' in spec && spec.default === v;
  };
  return Object.fromEntries(
    Object.entries({ ...config, ...value }).filter(
      ([name, v]) => v !== undefined && v !== null && v !== '' && !isShownDefault(name, v),
    ),
  );
}
