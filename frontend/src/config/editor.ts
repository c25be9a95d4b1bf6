/**
 * The card's visual editor (loaded lazily through `getConfigElement`): Home Assistant's own
 * `<ha-form>` with a schema for every option; each change fires `config-changed`.
 *
 * A plain custom element importing nothing from the card, so the bundler keeps it in a chunk of
 * its own and shares no code with the first chunk (a shared chunk would add a request to every
 * dashboard load). The option lists repeat `const.ts`; a unit test keeps them equal.
 */

/** The choices of each option, as in `const.ts`. */
export const EDITOR_CHOICES = {
  mode: ['rooms', 'surfaces', 'volume', 'slice', 'plain'],
  quantity: ['temperature', 'humidity'],
  scale: ['diverging', 'sequential', 'colorblind'],
  ceiling: ['hidden', 'faded', 'shown'],
  transfer: ['extremes', 'fog', 'threshold'],
  history_range: ['24h', '7d', '30d', '365d'],
  threshold_direction: ['above', 'below'],
} as const;

const LABELS: Readonly<Record<string, string>> = {
  entry: 'RoomCanvas home (empty for the only one)',
  title: 'Title',
  mode: 'Colouring',
  quantity: 'Quantity',
  scale: 'Colour scale',
  min: 'Scale minimum',
  max: 'Scale maximum',
  comfort: 'Comfort value (white)',
  steps: 'Steps',
  discrete: 'Discrete steps',
  wall_height: 'Wall height',
  ceiling: 'Ceilings',
  labels: 'Room labels',
  sensors: 'Sensor markers',
  transfer: 'Volume opacity',
  opacity: 'Volume density (opacity of 1 m of air)',
  slice_height: 'Slice height',
  time_bar: 'Time bar (history and playback)',
  history_range: 'History range',
  speed: 'Playback speed (steps per second)',
  threshold: 'Threshold (threshold view and volume threshold; empty for off)',
  threshold_direction: 'Threshold view: time above or below',
};

const OPTION_LABELS: Readonly<Record<string, string>> = {
  rooms: 'Room means',
  surfaces: 'Surfaces (interpolated)',
  volume: "Volume (the rooms' air)",
  slice: 'Slice (a horizontal plane)',
  plain: 'None (the model only)',
  temperature: 'Temperature',
  humidity: 'Humidity',
  diverging: 'Diverging (blue, white, red)',
  sequential: 'Sequential (viridis)',
  colorblind: 'Colour-blind safe (purple, white, orange)',
  hidden: 'Hidden',
  faded: 'Faded',
  shown: 'Shown',
  extremes: 'Highlight extremes',
  fog: 'Uniform fog',
  threshold: 'Only above the threshold',
  '24h': 'Last 24 hours',
  '7d': 'Last 7 days',
  '30d': 'Last 30 days',
  '365d': 'Last year',
  above: 'Above',
  below: 'Below',
};

function choice(name: keyof typeof EDITOR_CHOICES): Record<string, unknown> {
  return {
    name,
    selector: {
      select: {
        mode: 'dropdown',
        options: EDITOR_CHOICES[name].map((value) => ({
          value,
          label: OPTION_LABELS[value] ?? value,
        })),
      },
    },
  };
}

const number = (extra: Record<string, unknown> = {}): Record<string, unknown> => ({
  number: { mode: 'box', step: 0.5, ...extra },
});

/** The `ha-form` schema: one field per config key (except `type`). */
export const EDITOR_SCHEMA: readonly Record<string, unknown>[] = [
  { name: 'title', selector: { text: {} } },
  { name: 'entry', selector: { config_entry: { integration: 'roomcanvas' } } },
  choice('mode'),
  choice('quantity'),
  {
    type: 'grid',
    name: '',
    schema: [
      choice('scale'),
      { name: 'discrete', selector: { boolean: {} } },
      { name: 'min', selector: number() },
      { name: 'max', selector: number() },
      { name: 'comfort', selector: number() },
      { name: 'steps', selector: number({ min: 2, max: 20, step: 1 }) },
    ],
  },
  {
    type: 'grid',
    name: '',
    schema: [
      {
        name: 'wall_height',
        selector: {
          number: { mode: 'slider', min: 0.3, max: 3, step: 0.05, unit_of_measurement: 'm' },
        },
      },
      choice('ceiling'),
      { name: 'labels', selector: { boolean: {} } },
      { name: 'sensors', selector: { boolean: {} } },
    ],
  },
  {
    type: 'grid',
    name: '',
    schema: [
      choice('transfer'),
      {
        name: 'opacity',
        selector: { number: { mode: 'slider', min: 0.02, max: 0.95, step: 0.01 } },
      },
      {
        name: 'slice_height',
        selector: {
          number: { mode: 'slider', min: 0.05, max: 3, step: 0.05, unit_of_measurement: 'm' },
        },
      },
      { name: 'time_bar', selector: { boolean: {} } },
      choice('history_range'),
      { name: 'speed', selector: number({ min: 0.1, max: 60, step: 0.5 }) },
      { name: 'threshold', selector: number() },
      choice('threshold_direction'),
    ],
  },
];

/** The properties of Home Assistant's `ha-form` the editor sets. */
interface HaForm extends HTMLElement {
  hass: unknown;
  data: Record<string, unknown>;
  schema: readonly Record<string, unknown>[];
  computeLabel: (field: { name: string }) => string;
}

export class RoomCanvasCardEditor extends HTMLElement {
  private config: Record<string, unknown> = {};
  private hassObject: unknown;
  private form: HaForm | undefined;

  set hass(hass: unknown) {
    this.hassObject = hass;
    if (this.form !== undefined) this.form.hass = hass;
  }

  get hass(): unknown {
    return this.hassObject;
  }

  setConfig(config: Record<string, unknown>): void {
    this.config = { ...config };
    if (this.form !== undefined) this.form.data = this.config;
  }

  connectedCallback(): void {
    if (this.form !== undefined) return;
    const form = document.createElement('ha-form') as HaForm;
    form.hass = this.hassObject;
    form.data = this.config;
    form.schema = EDITOR_SCHEMA;
    form.computeLabel = (field) => LABELS[field.name] ?? field.name;
    form.addEventListener('value-changed', this.onValueChanged);
    this.form = form;
    this.append(form);
  }

  private readonly onValueChanged = (event: Event): void => {
    event.stopPropagation();
    const value = (event as CustomEvent<{ value?: Record<string, unknown> }>).detail.value ?? {};
    // Empty fields are removed rather than stored as empty strings or nulls.
    const config = Object.fromEntries(
      Object.entries({ ...this.config, ...value }).filter(
        ([, v]) => v !== undefined && v !== null && v !== '',
      ),
    );
    this.config = config;
    if (this.form !== undefined) this.form.data = config;
    this.dispatchEvent(
      new CustomEvent('config-changed', { detail: { config }, bubbles: true, composed: true }),
    );
  };
}

declare global {
  interface HTMLElementTagNameMap {
    'roomcanvas-card-editor': RoomCanvasCardEditor;
  }
}

if (customElements.get('roomcanvas-card-editor') === undefined) {
  customElements.define('roomcanvas-card-editor', RoomCanvasCardEditor);
}
