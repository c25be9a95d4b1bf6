import { describe, expect, it } from 'vitest';

import {
  formatShownTime,
  fromWallTime,
  toWallTime,
  zoneOffsetMs,
} from '../../src/time/zoned-time.js';

describe('wall-clock times in Home Assistant’s time zone', () => {
  it('knows the offset on both sides of a DST change', () => {
    expect(zoneOffsetMs(Date.UTC(2026, 2, 29, 0, 59), 'Europe/Berlin')).toBe(3600_000);
    expect(zoneOffsetMs(Date.UTC(2026, 2, 29, 1, 0), 'Europe/Berlin')).toBe(7200_000);
    expect(zoneOffsetMs(Date.UTC(2026, 0, 1), 'America/New_York')).toBe(-5 * 3600_000);
  });

  it('round-trips input values', () => {
    const t = Date.UTC(2026, 6, 4, 10, 30) / 1000;
    expect(toWallTime(t, 'Europe/Berlin')).toBe('2026-07-04T12:30');
    expect(fromWallTime('2026-07-04T12:30', 'Europe/Berlin')).toBe(t);
    expect(toWallTime(t, 'UTC')).toBe('2026-07-04T10:30');
    expect(fromWallTime('2026-07-04T06:30', 'America/New_York')).toBe(t);
  });

  it('takes the first of a repeated hour and moves a skipped one on', () => {
    // 02:30 happens twice in Berlin on 25 October 2026: first at 00:30 UTC.
    expect(fromWallTime('2026-10-25T02:30', 'Europe/Berlin')).toBe(
      Date.UTC(2026, 9, 25, 0, 30) / 1000,
    );
    // 02:30 does not happen on 29 March 2026: it becomes 03:30 (01:30 UTC).
    expect(fromWallTime('2026-03-29T02:30', 'Europe/Berlin')).toBe(
      Date.UTC(2026, 2, 29, 1, 30) / 1000,
    );
    expect(fromWallTime('yesterday', 'Europe/Berlin')).toBeNull();
  });

  it('formats the shown time in the language, zone and clock of Home Assistant', () => {
    const t = Date.UTC(2026, 11, 12, 14, 5) / 1000;
    expect(formatShownTime(t, { language: 'en-GB', time_format: '24' }, 'Europe/Berlin')).toContain(
      '15:05',
    );
    expect(
      formatShownTime(t, { language: 'en-US', time_format: '12' }, 'America/New_York'),
    ).toMatch(/09:05\s?AM/);
    expect(formatShownTime(t, { language: 'de' }, 'Europe/Berlin')).toContain('Dez');
    const short = formatShownTime(t, { language: 'en-GB' }, 'Europe/Berlin', false, true);
    expect(short).toContain('15:05');
    expect(short).not.toContain('2026');
  });
});
