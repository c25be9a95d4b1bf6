/**
 * The card's `getConfigElement`: loads the visual editor's lazy chunk and returns a new editor,
 * handing it what lives in the first chunk: the option table, the strings, the list of homes and
 * the colour scale's defaults.
 */
import { requestHomes } from '../home-loader.js';
import { loadTranslations, localize } from '../localize/localize.js';
import { scaleDefaults } from './card-config.js';
import { OPTIONS } from './options.js';

export async function configElement(): Promise<HTMLElement> {
  const { createEditor } = await import('./roomcanvas-card-editor.js');
  return createEditor({
    options: OPTIONS,
    localize,
    loadTranslations,
    homes: requestHomes,
    scaleDefaults,
  });
}
