/**
 * A stand-in for Home Assistant's `<ha-form>` in the browser tests (the test page has no Home
 * Assistant frontend). It keeps the parts of ha-form's contract the card's editor relies on:
 * the `data`, `schema` and `computeLabel` properties; a `grid` without a name gets the whole
 * `data`; a field shows `data[name]`; a change fires `value-changed` with `{...data, [name]:
 * value}` (an emptied field's value `undefined`), as HA's inputs do on each input. Fields are native controls, so a test reads
 * what a user sees: a checkbox per boolean selector (HA's switch), a `<select>` per select (its
 * value is the shown choice, empty when `data` holds none of its options), a number `<input>`
 * with the selector's `min`, `max` and `step` (the browser's own step check, as HA's input has),
 * a text `<input>` otherwise. Each control's `name` is the option's.
 */

/** Page script: defines `ha-form`. */
export function installFakeHaForm(): void {
  interface Field {
    name: string;
    type?: string;
    schema?: Field[];
    selector?: Record<string, Record<string, unknown> | undefined>;
  }

  class FakeHaForm extends HTMLElement {
    hass: unknown;
    private formData: Record<string, unknown> = {};
    private formSchema: readonly Field[] = [];
    private labelOf: ((field: Field) => string) | undefined;

    get data(): Record<string, unknown> {
      return this.formData;
    }
    set data(data: Record<string, unknown> | undefined) {
      this.formData = data ?? {};
      this.draw();
    }
    get schema(): readonly Field[] {
      return this.formSchema;
    }
    set schema(schema: readonly Field[] | undefined) {
      this.formSchema = schema ?? [];
      this.draw();
    }
    get computeLabel(): ((field: Field) => string) | undefined {
      return this.labelOf;
    }
    set computeLabel(computeLabel: ((field: Field) => string) | undefined) {
      this.labelOf = computeLabel;
      this.draw();
    }

    private draw(): void {
      this.replaceChildren(...this.formSchema.map((field) => this.fieldFor(field, this.formData)));
    }

    private fieldFor(field: Field, data: Record<string, unknown>): HTMLElement {
      if (field.type === 'grid') {
        const grid = document.createElement('div');
        grid.className = 'grid';
        const inner = field.name ? (data[field.name] as Record<string, unknown>) : data;
        grid.append(...(field.schema ?? []).map((f) => this.fieldFor(f, inner)));
        return grid;
      }
      const value = data[field.name];
      const selector = field.selector ?? {};
      const row = document.createElement('label');
      row.className = 'field';
      const caption = document.createElement('span');
      caption.textContent = this.labelOf?.(field) ?? field.name;
      let control: HTMLInputElement | HTMLSelectElement;
      if (selector.boolean !== undefined) {
        const input = document.createElement('input');
        input.type = 'checkbox';
        input.checked = value === true;
        input.addEventListener('change', () => {
          this.emit(field.name, input.checked);
        });
        control = input;
      } else if (selector.select !== undefined) {
        const select = document.createElement('select');
        const options = (selector.select.options ?? []) as { value: string; label: string }[];
        select.append(
          new Option('', ''),
          ...options.map((option) => new Option(option.label, option.value)),
        );
        select.value = typeof value === 'string' ? value : '';
        select.addEventListener('change', () => {
          this.emit(field.name, select.value === '' ? undefined : select.value);
        });
        control = select;
      } else if (selector.number !== undefined) {
        const input = document.createElement('input');
        input.type = 'number';
        for (const key of ['min', 'max', 'step'] as const) {
          const bound = selector.number[key];
          if (typeof bound === 'number') input[key] = String(bound);
        }
        input.value = typeof value === 'number' ? String(value) : '';
        input.addEventListener('input', () => {
          this.emit(field.name, input.value === '' ? undefined : Number(input.value));
        });
        control = input;
      } else {
        const input = document.createElement('input');
        input.value = typeof value === 'string' ? value : '';
        input.addEventListener('input', () => {
          this.emit(field.name, input.value);
        });
        control = input;
      }
      control.name = field.name;
      row.append(caption, control);
      return row;
    }

    private emit(name: string, value: unknown): void {
      this.formData = { ...this.formData, [name]: value };
      this.dispatchEvent(
        new CustomEvent('value-changed', {
          detail: { value: this.formData },
          bubbles: true,
          composed: true,
        }),
      );
    }
  }

  customElements.define('ha-form', FakeHaForm);
}
