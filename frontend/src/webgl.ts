let webgl2Supported: boolean | undefined;

function createWebGL2Context(): WebGL2RenderingContext | null {
  try {
    return document.createElement('canvas').getContext('webgl2');
  } catch {
    return null;
  }
}

/**
 * Whether this browser can create a WebGL2 context. Checked once, on a throw-away canvas whose
 * context is released straight away (browsers allow only a few live contexts per page).
 */
export function supportsWebGL2(): boolean {
  if (webgl2Supported === undefined) {
    const context = createWebGL2Context();
    webgl2Supported = context !== null;
    context?.getExtension('WEBGL_lose_context')?.loseContext();
  }
  return webgl2Supported;
}
