/**
 * A Lit element's texts in its user's language: `this.strings.t(key, values)` in `render`. Before
 * each update the controller checks the language of the element's `hass`; a language not loaded
 * yet is loaded, and the element renders again once it is (in English until then).
 */
import type { ReactiveController, ReactiveControllerHost } from 'lit';

import {
  isLoaded,
  languageOf,
  loadTranslations,
  localize,
  type LanguageSource,
  type Placeholders,
  type Translate,
  type TranslationKey,
} from './localize.js';

export class LocalizeController implements ReactiveController {
  private language: string | undefined;

  constructor(
    private readonly host: ReactiveControllerHost,
    /** The element's `hass` (or another language source), read before each update. */
    private readonly source: () => LanguageSource,
  ) {
    host.addController(this);
  }

  hostUpdate(): void {
    const language = languageOf(this.source());
    if (language === this.language) return;
    this.language = language;
    if (isLoaded(language)) return;
    void loadTranslations(language).then(() => {
      if (this.language === language && isLoaded(language)) this.host.requestUpdate();
    });
  }

  /** The text of `key` in the element's language (bound: render helpers take it as it is). */
  readonly t: Translate = (key: TranslationKey, values?: Placeholders): string =>
    localize(this.source(), key, values);
}
