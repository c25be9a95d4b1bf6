/**
 * The scene's lazy chunk: the scene (three.js and all it draws with), and what only it needs at
 * the card's side: the sun's place at the shown time (sun-tracker.ts, sun.ts).
 */
export { HomeScene } from '../scene/home-scene.js';
export { SunTracker } from '../sun-tracker.js';
