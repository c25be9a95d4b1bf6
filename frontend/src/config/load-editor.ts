/**
 * The card's `getConfigElement`: loads the visual editor's lazy chunk and returns a new editor.
 */
export async function configElement(): Promise<HTMLElement> {
  await import('./editor.js');
  return document.createElement('roomcanvas-card-editor');
}
