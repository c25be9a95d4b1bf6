import { describe, expect, it } from 'vitest';

import {
  FOG_FACTOR,
  TRANSFER_CODES,
  composite,
  defaultThreshold,
  densityOf,
  stepOpacity,
  transferFactor,
  transferUniform,
  type TransferSpec,
} from '../../src/transfer-function.js';

const base: TransferSpec = {
  transfer: 'extremes',
  min: 16,
  comfort: 21,
  max: 26,
  threshold: 23.5,
  opacity: 0.35,
};

describe('transfer functions', () => {
  it('extremes: clear at comfort, growing with the distance from it, full at the ends', () => {
    expect(transferFactor(base, 21)).toBe(0);
    const values = [21, 22, 23, 24, 25, 26].map((v) => transferFactor(base, v));
    for (let i = 1; i < values.length; i += 1) {
      expect(values[i]).toBeGreaterThan(values[i - 1] ?? 0);
    }
    expect(transferFactor(base, 26)).toBe(1);
    expect(transferFactor(base, 30)).toBe(1);
    // Each side is stretched to its own end of the scale.
    const lopsided = { ...base, min: 11 };
    expect(transferFactor(lopsided, 16)).toBeCloseTo(transferFactor(lopsided, 23.5), 10);
    expect(transferFactor(base, 16)).toBe(1);
  });

  it('fog: the same everywhere', () => {
    const fog = { ...base, transfer: 'fog' as const };
    expect(new Set([10, 21, 30].map((v) => transferFactor(fog, v)))).toEqual(new Set([FOG_FACTOR]));
  });

  it('threshold: nothing below, full above, a soft edge around it', () => {
    const threshold = { ...base, transfer: 'threshold' as const };
    expect(transferFactor(threshold, 23)).toBe(0);
    expect(transferFactor(threshold, 23.5)).toBeCloseTo(0.5, 10);
    expect(transferFactor(threshold, 24)).toBe(1);
    expect(transferFactor(threshold, 16)).toBe(0);
  });

  it('one metre at full strength has the configured opacity, whatever the step', () => {
    expect(stepOpacity(base, 26, 1)).toBeCloseTo(0.35, 10);
    // Ten steps of 0.1 m composite to the same opacity as one step of 1 m.
    const steps = composite(
      Array.from({ length: 10 }, () => ({
        colour: [1, 0, 0] as const,
        alpha: stepOpacity(base, 26, 0.1),
      })),
    );
    expect(steps.alpha).toBeCloseTo(0.35, 10);
    expect(steps.colour[0]).toBeCloseTo(0.35, 10);
    expect(densityOf(0)).toBe(0);
  });

  it('composites front to back and stops early once opaque', () => {
    const result = composite([
      { colour: [1, 0, 0], alpha: 0.5 },
      { colour: [0, 0, 1], alpha: 0.5 },
    ]);
    expect(result.colour).toEqual([0.5, 0, 0.25]);
    expect(result.alpha).toBe(0.75);
    const opaque = composite(
      Array.from({ length: 50 }, () => ({ colour: [0, 1, 0] as const, alpha: 0.9 })),
    );
    expect(opaque.used).toBe(2);
    expect(opaque.alpha).toBeGreaterThanOrEqual(0.98);
  });

  it('packs the shader uniform, folding the fog factor into the density', () => {
    expect(transferUniform(base)).toEqual([TRANSFER_CODES.extremes, 23.5, densityOf(0.35), 0.2]);
    const fog = transferUniform({ ...base, transfer: 'fog' });
    expect(fog[0]).toBe(TRANSFER_CODES.fog);
    expect(fog[2]).toBeCloseTo(densityOf(0.35) * FOG_FACTOR, 12);
    expect(defaultThreshold(21, 26)).toBe(23.5);
  });
});
