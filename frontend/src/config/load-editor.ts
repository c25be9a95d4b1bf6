/**
 * The card's `getConfigElement`: loads the visual editor's lazy chunk and returns a new editor,
 * handing it the option table and the strings, which live in the first chunk.
 */
import { loadTranslations, localize } from '../localize/localize.js';
import { OPTIONS } from './options.js';

export async function configElement(): Promise<HTMLElement> {
  const { createEditor } = await import('./roomcanvas-card-editor.js');
  return createEditor({ options: OPTIONS, localize, loadTranslations });
}
