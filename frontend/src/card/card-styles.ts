/** The card's styles: its frame, the title and the stage the canvas fills, and all its parts'. */
import { css } from 'lit';

import { viewBarStyles } from '../camera-view-bar.js';
import { pointBubbleStyles } from '../point-value.js';
import { legendStyles } from './legend.js';
import { stageControlStyles } from './stage-controls.js';
import { statusStyles } from './status.js';

export const cardStyles = css`
  /* The live chip holds the top left corner; the view chips line up under it. */
  roomcanvas-time-bar[overlay] ~ .views {
    top: 48px;
  }
  :host {
    display: block;
    height: 100%;
  }
  ha-card {
    display: flex;
    flex-direction: column;
    box-sizing: border-box;
    height: 100%;
    overflow: hidden;
    color: var(--primary-text-color, #212121);
    background: var(--ha-card-background, var(--card-background-color, #fff));
    border-radius: var(--ha-card-border-radius, 12px);
    border: var(--ha-card-border-width, 1px) solid var(--ha-card-border-color, #e0e0e0);
  }
  .title {
    margin: 0;
    padding: 12px 16px 0;
    font-size: var(--ha-card-header-font-size, 1.25rem);
    font-weight: 400;
    line-height: 1.4;
  }
  .stage {
    position: relative;
    flex: 1 1 auto;
    min-height: 200px;
    /* The scene reads these two colours back (resolved by the browser) for its backdrop. */
    background-color: var(--ha-card-background, var(--card-background-color, #fff));
    color: var(--primary-text-color, #212121);
  }
  /* History: the view keeps its live height (set on it); the card grows by the bar's. Only a
     container that cannot grow (its height fixed from outside) takes room from the view. */
  .stage.kept {
    flex: 0 1 auto;
  }
  roomcanvas-time-bar:not([overlay]) {
    flex: none;
  }
  .stage canvas {
    position: absolute;
    inset: 0;
    width: 100%;
    height: 100%;
    display: block;
    touch-action: none;
  }
`;

/** Everything the card element shows, in the order the parts' rules build on each other. */
export const cardElementStyles = [
  pointBubbleStyles,
  viewBarStyles,
  cardStyles,
  stageControlStyles,
  legendStyles,
  statusStyles,
];
