/**
 * The card's options in one table: for each key of the YAML its kind, accepted values or range,
 * default and place in the visual editor. The config types, the validation (`card-config.ts`), the
 * defaults and the editor's `ha-form` schema (`editor-schema.ts`) are all read from it.
 *
 * To add an option: add a row here (in the order the editor shows it), its name under `option` in
 * every `localize/translations/*.json` (and, for a choice, the name of each value under
 * `choice.<key>`), and a row to the configuration table in `docs/frontend.md`.
 */
import { CEILINGS, MODES, QUANTITIES, SCALES } from '../const.js';
import {
  DEFAULT_OPACITY,
  DEFAULT_SLICE_HEIGHT_M,
  DEFAULT_TRANSFER,
  OPACITY_RANGE,
  SLICE_HEIGHT_RANGE_M,
  TRANSFERS,
} from '../transfer-function.js';
import { SPEED_RANGE, THRESHOLD_DIRECTIONS } from '../time/time-config.js';
import { DEFAULT_RANGE, RANGE_PRESETS } from '../time/timeline.js';
import type { CameraView } from './views-config.js';
import type { TranslationKey } from '../localize/localize.js';

/** Options of one group share a grid in the editor; options without a group stand alone. */
export type EditorGroup = 'scale' | 'model' | 'volume_and_time';

interface OptionBase {
  group?: EditorGroup;
}

/** A non-empty text. */
export interface TextOption extends OptionBase {
  kind: 'text';
}

/** The id of a config entry of `integration` (the editor offers a picker). */
export interface EntryOption extends OptionBase {
  kind: 'entry';
  integration: string;
}

/** One of `values` (the editor offers a dropdown). */
export interface ChoiceOption extends OptionBase {
  kind: 'choice';
  values: readonly string[];
  default: string;
}

export interface BooleanOption extends OptionBase {
  kind: 'boolean';
  default: boolean;
}

export interface NumberOption extends OptionBase {
  kind: 'number';
  /** Unset when the default depends on something else (the unit, another option). */
  default?: number;
  /** The accepted values, both ends included; the editor's field stops there too. */
  range?: readonly [number, number];
  integer?: boolean;
  /**
   * The editor's step, and whether it shows a slider (which needs a `range`) or a box. The
   * browser counts steps from the range's lower end (from 0 without a range) and marks a value
   * between them invalid, so the default and both ends lie on a step.
   */
  step: number;
  slider?: boolean;
  unit?: string;
  /** The one message for a wrong type or a value out of range, instead of the generic ones. */
  error?: TranslationKey;
}

export type OptionSpec = TextOption | EntryOption | ChoiceOption | BooleanOption | NumberOption;

/** The table. `type`, `views` and `view` are not in it: see `RoomCanvasCardConfig`. */
export const OPTIONS = {
  title: { kind: 'text' },
  /** Config entry id of the RoomCanvas integration entry whose home this card shows. */
  entry: { kind: 'entry', integration: 'roomcanvas' },
  mode: { kind: 'choice', values: MODES, default: 'rooms' },
  quantity: { kind: 'choice', values: QUANTITIES, default: 'temperature' },
  /** Colour scale. */
  scale: { kind: 'choice', values: SCALES, default: 'diverging', group: 'scale' },
  /** Classes instead of a gradient, `steps` of them. */
  discrete: { kind: 'boolean', default: false, group: 'scale' },
  /** Lower and upper end of the colour scale, in the user's unit (°C/°F or %); either alone
   * fixes that end. Unset: automatic, around comfort over the indoor values (colour-range.ts). */
  min: { kind: 'number', step: 0.5, group: 'scale' },
  max: { kind: 'number', step: 0.5, group: 'scale' },
  /** The value drawn white by the diverging scales, in the user's unit. */
  comfort: { kind: 'number', step: 0.5, group: 'scale' },
  /** Number of classes when `discrete` (the legend's ticks are then the class edges). */
  steps: { kind: 'number', default: 9, range: [2, 20], integer: true, step: 1, group: 'scale' },
  /** Height above each floor at which walls are cut open, in metres. */
  wall_height: {
    kind: 'number',
    default: 1.4,
    range: [0.3, 6],
    step: 0.05,
    slider: true,
    unit: 'm',
    group: 'model',
  },
  ceiling: { kind: 'choice', values: CEILINGS, default: 'hidden', group: 'model' },
  /** Room names and values in the scene. */
  labels: { kind: 'boolean', default: true, group: 'model' },
  /** Small spheres where the sensors are. */
  sensors: { kind: 'boolean', default: true, group: 'model' },
  /** Volume view: which values make the air opaque. */
  transfer: {
    kind: 'choice',
    values: TRANSFERS,
    default: DEFAULT_TRANSFER,
    group: 'volume_and_time',
  },
  /** Volume view: opacity of one metre of air at the transfer function's full strength. */
  opacity: {
    kind: 'number',
    default: DEFAULT_OPACITY,
    range: OPACITY_RANGE,
    step: 0.01,
    slider: true,
    group: 'volume_and_time',
  },
  /** Slice view: height of the slice above each floor, in metres. */
  slice_height: {
    kind: 'number',
    default: DEFAULT_SLICE_HEIGHT_M,
    range: SLICE_HEIGHT_RANGE_M,
    step: 0.05,
    slider: true,
    unit: 'm',
    group: 'volume_and_time',
  },
  /** The time bar (live/history, slider, playback). */
  time_bar: { kind: 'boolean', default: true, group: 'volume_and_time' },
  /** The range history mode starts with. */
  history_range: {
    kind: 'choice',
    values: RANGE_PRESETS,
    default: DEFAULT_RANGE,
    group: 'volume_and_time',
  },
  /** Playback speed in steps (aggregation intervals) per second. */
  speed: {
    kind: 'number',
    default: 2,
    range: SPEED_RANGE,
    // From the range's lower end (0.1) steps of 0.5 would miss the default.
    step: 0.1,
    error: 'config.speed',
    group: 'volume_and_time',
  },
  /**
   * The value of interest (user unit): the threshold view starts on at it in history mode (where
   * it was above or below it over the range), and the volume view's `threshold` transfer shows
   * the air above it.
   */
  threshold: { kind: 'number', step: 0.5, group: 'volume_and_time' },
  threshold_direction: {
    kind: 'choice',
    values: THRESHOLD_DIRECTIONS,
    default: 'above',
    group: 'volume_and_time',
  },
} as const satisfies Record<string, OptionSpec>;

export type OptionTable = Readonly<Record<string, OptionSpec>>;
type Options = typeof OPTIONS;
export type OptionName = keyof Options;

/** The value type of an option of the table. */
type ValueOf<S> = S extends { kind: 'choice'; values: readonly (infer V)[] }
  ? V
  : S extends { kind: 'number' }
    ? number
    : S extends { kind: 'boolean' }
      ? boolean
      : string;

/** The options as the user writes them (each may be left out). */
export type OptionValues = { -readonly [K in OptionName]?: ValueOf<Options[K]> };

/** The options with the defaults applied (unset where an option has no default). */
export type ResolvedOptionValues = {
  -readonly [K in OptionName]: Options[K] extends { default: unknown }
    ? ValueOf<Options[K]>
    : ValueOf<Options[K]> | undefined;
};

/** The configuration as the user writes it in the dashboard YAML. */
export interface RoomCanvasCardConfig extends OptionValues {
  type: string;
  /** Camera views offered as buttons, in bundle coordinates; `view` names the initial one. */
  views?: CameraView[];
  view?: string;
}

/** The configuration with defaults applied: what the card works with. */
export interface ResolvedCardConfig extends ResolvedOptionValues {
  type: string;
  views: CameraView[];
  view: string | undefined;
}

type ChoiceName = { [K in OptionName]: Options[K] extends ChoiceOption ? K : never }[OptionName];
type ChoiceLabelKey = {
  [K in ChoiceName]: `choice.${K}.${ValueOf<Options[K]>}`;
}[ChoiceName];
type Checked<K extends TranslationKey> = K;
/**
 * The strings the editor shows: a name per option and per choice (the card may show them too),
 * and its own. A compile error here means a label is missing from `localize/translations/en.json`.
 */
export type EditorLabelKey = Checked<
  `option.${OptionName}` | ChoiceLabelKey | 'editor.unknown_home'
>;
