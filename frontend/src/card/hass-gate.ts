/**
 * Home Assistant hands the card a new `hass` object on every state change in the house; the card
 * draws what the integration pushes, so only a few of its parts matter: the connection it
 * subscribes on, the language, locale and unit system the values are shown in, the time zone of
 * the time bar, the theme and the user. A new `hass` that changed none of them needs no update.
 */
import type { HomeAssistant } from '../types.js';

/** The parts of `hass` the card's look depends on. */
export type HassSeen = Pick<HomeAssistant, 'connection' | 'language' | 'locale' | 'themes'> & {
  config: Pick<HomeAssistant['config'], 'unit_system' | 'time_zone'>;
  user?: { id?: string } | null;
};

/** Whether the card must update for `next` after it showed `previous`. */
export function hassChangeMatters(
  previous: HassSeen | undefined,
  next: HassSeen | undefined,
): boolean {
  if (previous === next) return false;
  if (previous === undefined || next === undefined) return true;
  return (
    previous.connection !== next.connection ||
    previous.themes !== next.themes ||
    previous.language !== next.language ||
    previous.config.time_zone !== next.config.time_zone ||
    previous.user?.id !== next.user?.id ||
    JSON.stringify(previous.config.unit_system) !== JSON.stringify(next.config.unit_system) ||
    JSON.stringify(previous.locale) !== JSON.stringify(next.locale)
  );
}

/** The language and unit the values are shown in: a change of either formats them anew. */
export function valuesShownIn(hass: Pick<HassSeen, 'language' | 'config'> | undefined): string {
  return hass === undefined ? '' : `${hass.language} ${hass.config.unit_system.temperature}`;
}
