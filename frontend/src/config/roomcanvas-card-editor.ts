/**
 * The card's visual editor: Home Assistant's own `<ha-form>` with a field for every option of the
 * table; each change fires `config-changed`. The form shows each option's effective value (the
 * default where the configuration has none) and writes only what the user changed (see
 * `editor-schema.ts`); `entry` is a choice of the homes the integration lists.
 *
 * The editor is a chunk of its own (`load-editor.ts` imports it when Home Assistant asks for it)
 * and shares no module with the first chunk, which a shared chunk would add to every dashboard
 * load: the option table, the strings, the home list and the scale's defaults come from the first
 * chunk through `EditorSetup`.
 */
import type { HomeChoice } from '../home.js';
import type { WebSocketCaller } from '../home-loader.js';
import type { LanguageSource, Placeholders } from '../localize/localize.js';
import type { HomeAssistant } from '../types.js';
import {
  changedConfig,
  editorSchema,
  homeDefault,
  shownData,
  type ConfigData,
  type Label,
} from './editor-schema.js';
import type { EditorLabelKey, OptionTable } from './options.js';

/** The part of Home Assistant's `hass` the editor reads. */
export type EditorHass =
  | (Exclude<LanguageSource, string | undefined> &
      Partial<Pick<HomeAssistant, 'callWS' | 'config'>>)
  | undefined;

/** What the editor needs from the first chunk. */
export interface EditorSetup {
  options: OptionTable;
  localize: (source: LanguageSource, key: EditorLabelKey, values?: Placeholders) => string;
  /** Resolves once `localize` answers in the language of `source`. */
  loadTranslations: (source: LanguageSource) => Promise<void>;
  /** The loaded RoomCanvas homes (`roomcanvas/homes`). */
  homes: (hass: WebSocketCaller) => Promise<readonly HomeChoice[]>;
  /** The colour scale's ends and comfort value a configuration gets by default, in `unit`. */
  scaleDefaults: (config: ConfigData, temperatureUnit: string | undefined) => ConfigData;
}

/** The properties of Home Assistant's `ha-form` the editor sets. */
interface HaForm extends HTMLElement {
  hass: unknown;
  data: Record<string, unknown>;
  schema: readonly Record<string, unknown>[];
  computeLabel: (field: { name: string }) => string;
}

export class RoomCanvasCardEditor extends HTMLElement {
  private config: Record<string, unknown> = {};
  private hassObject: EditorHass;
  private form: HaForm | undefined;
  private language = '';
  private unit: string | undefined;
  /** The homes, once the integration answered (until then, or when it cannot, HA's picker). */
  private homes: readonly HomeChoice[] | undefined;
  private homesAsked = false;
  /** The schema last handed to the form, as JSON: it is handed over again only when it changes. */
  private schemaKey = '';

  constructor(private readonly setup: EditorSetup) {
    super();
  }

  set hass(hass: EditorHass) {
    this.hassObject = hass;
    if (this.form !== undefined) this.form.hass = hass;
    const language = hass?.locale?.language ?? hass?.language ?? '';
    if (language !== this.language) {
      this.language = language;
      void this.setup.loadTranslations(hass).then(() => {
        this.refresh(true);
      });
    }
    const unit = hass?.config?.unit_system.temperature;
    if (unit !== this.unit) {
      this.unit = unit;
      this.refresh();
    }
    const callWS = hass?.callWS;
    if (!this.homesAsked && callWS !== undefined) {
      this.homesAsked = true;
      this.setup.homes({ callWS: (message) => callWS.call(hass, message) }).then(
        (homes) => {
          this.homes = homes;
          this.refresh();
        },
        () => {
          // An integration that cannot list its homes: Home Assistant's entry picker stays.
        },
      );
    }
  }

  get hass(): EditorHass {
    return this.hassObject;
  }

  setConfig(config: Record<string, unknown>): void {
    this.config = { ...config };
    this.refresh();
  }

  connectedCallback(): void {
    if (this.form !== undefined) return;
    const form = document.createElement('ha-form') as HaForm;
    form.hass = this.hassObject;
    form.addEventListener('value-changed', this.onValueChanged);
    this.form = form;
    this.refresh(true);
    this.append(form);
  }

  /** The defaults that the table cannot hold: the scale's in the user's unit, the only home. */
  private readonly derived = (config: ConfigData): ConfigData => ({
    ...this.setup.scaleDefaults(config, this.unit),
    ...homeDefault(this.homes),
  });

  /**
   * Gives the form its schema (when it changed), its data and, with `labels` (the language
   * changed), its labels anew.
   */
  private refresh(labels = false): void {
    const form = this.form;
    if (form === undefined) return;
    const label: Label = (key, values) => this.setup.localize(this.hassObject, key, values);
    const schema = editorSchema(this.setup.options, label, {
      homes: this.homes,
      entry: this.config.entry,
    });
    const key = JSON.stringify(schema);
    if (key !== this.schemaKey) {
      this.schemaKey = key;
      form.schema = schema;
    }
    if (labels) {
      // Grids have no name and no label.
      form.computeLabel = (field) =>
        field.name in this.setup.options ? label(`option.${field.name}` as EditorLabelKey) : '';
    }
    form.data = shownData(this.setup.options, this.config, this.derived);
  }

  private readonly onValueChanged = (event: Event): void => {
    event.stopPropagation();
    const value = (event as CustomEvent<{ value?: Record<string, unknown> }>).detail.value ?? {};
    const config = changedConfig(this.setup.options, this.config, value, this.derived);
    this.config = config;
    this.refresh();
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

/** A new editor, of the class the page defined (the first of two card copies loaded defines it). */
export function createEditor(setup: EditorSetup): RoomCanvasCardEditor {
  const Editor = customElements.get('roomcanvas-card-editor') as
    typeof RoomCanvasCardEditor | undefined;
  return new (Editor ?? RoomCanvasCardEditor)(setup);
}
