/**
 * The scene's lazy chunk: the scene (three.js and all it draws with), and what only it needs at
 * the card's side: the values, colour scale, legend and sun's place it shows (scene-feed.ts).
 */
export { HomeScene } from '../scene/home-scene.js';
export { SceneFeed } from './scene-feed.js';
