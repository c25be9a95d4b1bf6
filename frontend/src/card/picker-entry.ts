/** The card's entry in Home Assistant's card picker. */
import { CARD_NAME, CARD_TYPE, DOCUMENTATION_URL } from '../const.js';
import { loadTranslations, localize } from '../localize/localize.js';
import { registerCustomCard } from '../register.js';

/**
 * The card picker reads this entry without any `hass`: its description is in the page's language
 * (Home Assistant sets the document's `lang` to the user's), which is not known when the page has
 * none. It is English until that language's texts have loaded, and is brought up to date then.
 */
export function registerPicker(): void {
  const pickerEntry = {
    type: CARD_TYPE,
    name: CARD_NAME,
    description: localize(undefined, 'card.picker.description'),
    preview: true,
    documentationURL: DOCUMENTATION_URL,
  };
  registerCustomCard(pickerEntry);
  void loadTranslations(undefined).then(() => {
    pickerEntry.description = localize(undefined, 'card.picker.description');
  });
}
