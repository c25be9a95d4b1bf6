/**
 * Chromium as the browser tests and the scripts that drive the card run it: the system's
 * Chromium (nothing is downloaded; `CHROMIUM_PATH` overrides where it is), headless, with WebGL2
 * from SwiftShader.
 */
import { chromium } from 'playwright-core';

export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  // Without these Chromium keeps trying to reach Google's services.
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  // WebGL2 comes from SwiftShader (ANGLE on SwiftShader's Vulkan) when there is no GPU. Headless
  // Chromium 156 picks it without flags; this flag is the explicit opt-in that keeps it working
  // where Chromium no longer falls back to software WebGL on its own. `--use-angle=swiftshader`
  // is not needed (ANGLE already chooses SwiftShader) and only makes start-up slower.
  '--enable-unsafe-swiftshader',
];

/** Launches that Chromium. */
export function launchChromium() {
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: CHROMIUM_ARGS });
}
