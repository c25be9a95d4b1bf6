/**
 * The card's visual editor: Home Assistant's own `<ha-form>` with a field for every option of the
 * table; each change fires `config-changed`.
 *
 * The editor is a chunk of its own (`load-editor.ts` imports it when Home Assistant asks for it)
 * and shares no module with the first chunk, which a shared chunk would add to every dashboard
 * load: the option table and the strings come from the first chunk through `EditorSetup`.
 */
import type { LanguageSource } from '../localize/localize.js';
import { changedConfig, editorSchema, shownData } from './editor-schema.js';
import type { EditorLabelKey, OptionTable } from './options.js';

/** What the editor needs from the first chunk. */
export interface EditorSetup {
  options: OptionTable;
  localize: (source: LanguageSource, key: EditorLabelKey) => string;
  /** Resolves once `localize` answers in the language of `source`. */
  loadTranslations: (source: LanguageSource) => Promise<void>;
}

/** The part of Home Assistant's `hass` the editor reads. */
type Hass = Exclude<LanguageSource, string>;

/** The properties of Home Assistant's `ha-form` the editor sets. */
interface HaForm extends HTMLElement {
  hass: unknown;
  data: Record<string, unknown>;
  schema: readonly Record<string, unknown>[];
  computeLabel: (field: { name: string }) => string;
}

export class RoomCanvasCardEditor extends HTMLElement {
  private config: Record<string, unknown> = {};
  private hassObject: Hass;
  private form: HaForm | undefined;
  private language = '';

  constructor(private readonly setup: EditorSetup) {
    super();
  }

  set hass(hass: Hass) {
    this.hassObject = hass;
    if (this.form !== undefined) this.form.hass = hass;
    const language = hass?.locale?.language ?? hass?.language ?? '';
    if (language !== this.language) {
      this.language = language;
      void this.setup.loadTranslations(hass).then(() => {
        this.applyLabels();
      });
    }
  }

  get hass(): Hass {
    return this.hassObject;
  }

  setConfig(config: Record<string, unknown>): void {
    this.config = { ...config };
    if (this.form !== undefined) this.form.data = shownData(this.setup.options, this.config);
  }

  connectedCallback(): void {
    if (this.form !== undefined) return;
    const form = document.createElement('ha-form') as HaForm;
    form.hass = this.hassObject;
    form.data = shownData(this.setup.options, this.config);
    form.addEventListener('value-changed', this.onValueChanged);
    this.form = form;
    this.applyLabels();
    this.append(form);
  }

  /** Gives the form its schema and labels in the user's language (again, once it is loaded). */
  private applyLabels(): void {
    if (this.form === undefined) return;
    const label = (key: EditorLabelKey): string => this.setup.localize(this.hassObject, key);
    this.form.schema = editorSchema(this.setup.options, label);
    // Grids have no name and no label.
    this.form.computeLabel = (field) =>
      field.name in this.setup.options ? label(`option.${field.name}` as EditorLabelKey) : '';
  }

  private readonly onValueChanged = (event: Event): void => {
    event.stopPropagation();
    const value = (event as CustomEvent<{ value?: Record<string, unknown> }>).detail.value ?? {};
    const config = changedConfig(this.setup.options, this.config, value);
    this.config = config;
    if (this.form !== undefined) this.form.data = shownData(this.setup.options, config);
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
