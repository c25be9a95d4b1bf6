/**
 * The card's texts in the user's language: the status, the legend, the stage's buttons, the
 * value bubble and the error messages, through the real `LocalizeController` and `localize`.
 */
import { isCompiledTemplateResult, isTemplateResult } from 'lit/directive-helpers.js';
import type { ReactiveControllerHost, TemplateResult } from 'lit';
import { beforeAll, describe, expect, it } from 'vitest';

import { renderLegend, renderShareLegend } from '../../src/card/legend.js';
import { renderResetButton } from '../../src/card/stage-controls.js';
import { renderStatus, type SceneStatus } from '../../src/card/status.js';
import type { ScaleSpec } from '../../src/colour-scale.js';
import { validateTimeConfig } from '../../src/config/card-config.js';
import { describeWebSocketError } from '../../src/home.js';
import { LocalizeController } from '../../src/localize/localize-controller.js';
import { loadTranslations, type Translate } from '../../src/localize/localize.js';
import { renderPointBubble } from '../../src/point-value.js';
import { describeSeriesError } from '../../src/time/series-client.js';
import { TimeController } from '../../src/time/time-controller.js';

/** A template's text: its static parts and values in order (attributes included), spaces closed. */
function text(template: unknown): string {
  const parts: string[] = [];
  const walk = (value: unknown): void => {
    if (isTemplateResult(value) && !isCompiledTemplateResult(value)) {
      const template: TemplateResult = value;
      template.strings.forEach((part: string, index: number) => {
        parts.push(part);
        if (index < template.values.length) walk(template.values[index]);
      });
    } else if (Array.isArray(value)) {
      value.forEach(walk);
    } else if (typeof value === 'string' || typeof value === 'number') {
      parts.push(String(value));
    }
  };
  walk(template);
  return parts.join('').replace(/\s+/g, ' ');
}

/** The texts of a card whose `hass` speaks `language`, through the real controller. */
function textsIn(language: string): Translate {
  const host = { addController: () => undefined } as unknown as ReactiveControllerHost;
  const strings = new LocalizeController(host, () => ({ language }));
  strings.hostUpdate();
  return strings.t;
}

const LOADING: SceneStatus = { kind: 'loading', loaded: 1, total: 4 };

describe("the card's texts", () => {
  beforeAll(() => loadTranslations('de'));

  it('say the status in English as before, and in German', () => {
    const en = textsIn('en');
    const de = textsIn('de');
    expect(text(renderStatus(LOADING, undefined, en))).toContain('Loading the home… 25 %');
    expect(text(renderStatus(LOADING, undefined, de))).toContain('Zuhause wird geladen… 25 %');
    expect(text(renderStatus({ kind: 'ready' }, 'volume', en))).toContain(
      "The volume view needs the home's distance volumes, which its bundle does not have yet; showing the room means.",
    );
    expect(text(renderStatus({ kind: 'ready' }, 'surfaces', en))).toContain(
      "Colouring the surfaces needs the home's distance volumes",
    );
    expect(text(renderStatus({ kind: 'ready' }, 'slice', de))).toContain(
      'Die Schnittansicht braucht',
    );
    expect(text(renderStatus({ kind: 'no-webgl2' }, undefined, de))).toContain(
      'WebGL2 ist nicht verfügbar',
    );
  });

  it("name the legend's quantity and the stage's buttons in the user's language", () => {
    const scale = {
      spec: { scale: 'diverging', min: 30, max: 70, comfort: 50, steps: 8, discrete: false },
      unit: '%',
      kind: 'auto',
    } as const;
    const de = textsIn('de');
    const legend = text(renderLegend('humidity', scale, [20, 50], 'de', de));
    expect(legend).toContain('Farbskala Luftfeuchtigkeit');
    expect(legend).toContain('Luftfeuchtigkeit (%)');
    expect(legend).toContain('Unter der Skala');
    expect(text(renderLegend('humidity', scale, [50], 'en', textsIn('en')))).toContain(
      'Humidity colour scale',
    );
    expect(text(renderResetButton(() => undefined, de))).toContain('Ansicht zurücksetzen');
  });

  it('say which range the legend shows: automatic, set, or one end set', () => {
    const spec: ScaleSpec = {
      scale: 'diverging',
      min: 19,
      max: 23,
      comfort: 21,
      steps: 9,
      discrete: false,
    };
    const legend = (
      kind: 'auto' | 'fixed' | 'fixed_min' | 'fixed_max',
      language = 'en',
      over: Partial<ScaleSpec> = {},
    ): string =>
      text(
        renderLegend(
          'temperature',
          { spec: { ...spec, ...over }, unit: '°C', kind },
          [20, 21],
          language,
          textsIn(language),
        ),
      );
    expect(legend('auto')).toContain('Temperature (°C)');
    expect(legend('auto')).toContain('auto 19–23 °C');
    expect(legend('auto')).toContain('The range follows the indoor values');
    expect(legend('fixed', 'en', { min: 16, max: 26 })).toContain('fixed 16–26 °C');
    expect(legend('fixed_min', 'en', { min: 16 })).toContain('fixed 16 – auto 23 °C');
    expect(legend('fixed_max', 'en', { max: 25.5 })).toContain('auto 19.0 – fixed 25.5 °C');
    expect(legend('auto', 'de')).toContain('automatisch 19–23 °C');
    expect(legend('fixed', 'de', { min: 15.5, max: 26 })).toContain('fest 15,5–26,0 °C');
    // Every whole kelvin is a tick.
    expect(legend('auto')).toMatch(/>19<.*>20<.*>21<.*>22<.*>23</);
  });

  it('write no negative zero in the legend', () => {
    const scale = {
      spec: { scale: 'diverging', min: -2, max: 2, comfort: 0, steps: 4, discrete: true },
      unit: '°C',
      kind: 'fixed',
    } as const;
    const legend = text(renderLegend('temperature', scale, [-0.04, -3], 'en', textsIn('en')));
    expect(legend).toContain('fixed -2–2 °C');
    expect(legend).toContain('>0<');
    expect(legend).not.toMatch(/-0(?![.\d])|-0\.0(?!\d)/);
    expect(legend).toContain('◀ -3.0 °C');
  });

  it("swap the legend for the threshold view's: the share of the time above or below", () => {
    const en = text(renderShareLegend({ value: 24, below: false }, '°C', 'en', textsIn('en')));
    expect(en).toContain('Share of the time above 24.0 °C');
    expect(en).toContain('0–100 %');
    expect(en).toMatch(/>0<.*>50<.*>100</);
    expect(en).not.toContain('Temperature');
    const de = text(renderShareLegend({ value: 18.5, below: true }, '°C', 'de', textsIn('de')));
    expect(de).toContain('Anteil der Zeit unter 18,5 °C');
  });

  it("label the value bubble's buttons in the user's language", () => {
    const bubble = {
      x: 100,
      y: 200,
      point: [0, 0, 0],
      samplePoint: [0, 0, 0],
      room: 'living',
      roomName: 'Wohnzimmer',
      value: '21,4 °C',
      entityId: 'sensor.living',
    } as const;
    const none = (): void => undefined;
    const de = text(renderPointBubble(bubble, 400, none, none, textsIn('de')));
    expect(de).toContain('Wert an dieser Stelle');
    expect(de).toContain('Details');
    expect(de).toContain('Schließen');
    const en = text(renderPointBubble(bubble, 400, none, none, textsIn('en')));
    expect(en).toContain('Value at this point');
  });

  it('give the errors of the home and of the history in the language asked for', () => {
    expect(describeWebSocketError({ code: 'no_entry' }, 'abc', { language: 'de' })).toBe(
      "es gibt kein RoomCanvas-Zuhause mit der Eintrags-ID 'abc'.",
    );
    expect(describeWebSocketError({ code: 'no_entry' }, 'abc')).toBe(
      "there is no RoomCanvas home with entry id 'abc'.",
    );
    expect(describeSeriesError({ code: 'invalid_request' }, 'de')).toBe(
      'Die Verlaufsabfrage wurde abgelehnt (ungültig).',
    );
    expect(describeSeriesError(new Error('Boom'))).toBe('The history could not be loaded (Boom).');
  });

  it("give the time bar's range error in hass's language", () => {
    const controller = new TimeController({
      timeChanged: () => undefined,
      stateChanged: () => undefined,
      canAnimate: () => false,
    });
    controller.configure(validateTimeConfig({}));
    controller.setContext({ callWS: () => Promise.resolve({}), language: 'de' } as never, 'e', 't');
    controller.setRange({ start: 10, end: 5 });
    expect(controller.error).toBe('Der Zeitraum muss nach seinem Beginn enden.');
  });
});
