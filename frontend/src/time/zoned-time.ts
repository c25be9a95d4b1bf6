/**
 * Wall-clock times in Home Assistant's time zone (`hass.config.time_zone`), which may differ from
 * the browser's: for the custom range inputs and the shown time. Pure, Intl only.
 */

const partsFormatters = new Map<string, Intl.DateTimeFormat>();

function partsFormatter(timeZone: string): Intl.DateTimeFormat {
  let formatter = partsFormatters.get(timeZone);
  if (formatter === undefined) {
    formatter = new Intl.DateTimeFormat('en-US', {
      timeZone,
      hourCycle: 'h23',
      year: 'numeric',
      month: '2-digit',
      day: '2-digit',
      hour: '2-digit',
      minute: '2-digit',
      second: '2-digit',
    });
    partsFormatters.set(timeZone, formatter);
  }
  return formatter;
}

/** The wall-clock fields of an epoch time in a time zone. */
function wallFields(ms: number, timeZone: string): Record<string, number> {
  const fields: Record<string, number> = {};
  for (const part of partsFormatter(timeZone).formatToParts(new Date(ms))) {
    if (part.type !== 'literal') fields[part.type] = Number(part.value);
  }
  return fields;
}

/** The zone's offset from UTC at an epoch time (ms; positive east of Greenwich). */
export function zoneOffsetMs(ms: number, timeZone: string): number {
  const f = wallFields(ms, timeZone);
  const asUtc = Date.UTC(
    f.year ?? 1970,
    (f.month ?? 1) - 1,
    f.day ?? 1,
    f.hour ?? 0,
    f.minute ?? 0,
    f.second ?? 0,
  );
  return asUtc - Math.floor(ms / 1000) * 1000;
}

/** `YYYY-MM-DDTHH:MM` (a `datetime-local` input's value) of an epoch time (s) in a zone. */
export function toWallTime(seconds: number, timeZone: string): string {
  const f = wallFields(seconds * 1000, timeZone);
  const pad = (n: number | undefined, width = 2): string => String(n ?? 0).padStart(width, '0');
  return `${pad(f.year, 4)}-${pad(f.month)}-${pad(f.day)}T${pad(f.hour)}:${pad(f.minute)}`;
}

/**
 * The epoch time (s) of a wall-clock time `YYYY-MM-DDTHH:MM[:SS]` in a zone, or null when the
 * text is not one. A time the clocks skip (spring forward) moves on by the gap; a time that
 * happens twice (fall back) is its first occurrence.
 */
export function fromWallTime(text: string, timeZone: string): number | null {
  const match = /^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2})(?::(\d{2}))?$/.exec(text);
  if (match === null) return null;
  const [, y, mo, d, h, mi, s] = match;
  const wall = Date.UTC(
    Number(y),
    Number(mo) - 1,
    Number(d),
    Number(h),
    Number(mi),
    Number(s ?? 0),
  );
  if (!Number.isFinite(wall)) return null;
  // The offset before and after the moment: try the earlier one first (first occurrence).
  const offsets = [zoneOffsetMs(wall - 86_400_000, timeZone), zoneOffsetMs(wall, timeZone)];
  offsets.sort((a, b) => b - a);
  for (const offset of offsets) {
    const candidate = wall - offset;
    if (zoneOffsetMs(candidate, timeZone) === offset) return candidate / 1000;
  }
  return (wall - (offsets[1] ?? 0)) / 1000;
}

/** Home Assistant's locale, as far as formatting times needs it. */
export interface TimeLocale {
  language: string;
  /** `12`, `24`, `language` or `system` (Home Assistant's `hass.locale.time_format`). */
  time_format?: string;
}

/**
 * The shown time as people read it, in Home Assistant's language and time zone; `short`: the
 * weekday and the time only (the live clock).
 */
export function formatShownTime(
  seconds: number,
  locale: TimeLocale,
  timeZone: string,
  withSeconds = false,
  short = false,
): string {
  const hour12 =
    locale.time_format === '12' ? true : locale.time_format === '24' ? false : undefined;
  const format = new Intl.DateTimeFormat(locale.language, {
    timeZone,
    weekday: 'short',
    ...(short ? {} : { day: 'numeric', month: 'short', year: 'numeric' }),
    hour: '2-digit',
    minute: '2-digit',
    ...(withSeconds ? { second: '2-digit' } : {}),
    ...(hour12 === undefined ? {} : { hour12 }),
  });
  return format.format(new Date(seconds * 1000));
}
