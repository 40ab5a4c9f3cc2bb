// The models a picker (search's query model, the report's models) offers: one page of the server's
// listing, oldest first, and a name filter that asks the server once the library is larger than
// that page, so a library of a million models is never listed whole.
import { get_json_page, models_page_url } from './api.js';
import { el } from './ui.js';

/// Models a picker offers at once.
export const PICKER_PAGE = 500;

/// The URL of the first PICKER_PAGE models whose names contain `needle` (all when empty).
export const choices_url = (needle = '', limit = PICKER_PAGE) => models_page_url(limit, needle);

/// { models, more }: the choices for `needle`, and whether the server holds others beyond them.
export async function model_choices(needle = '') {
  const page = await get_json_page(choices_url(needle));
  return { models: page.body, more: page.next !== null };
}

/// A name filter for a picker: hidden while every model fits in the picker (`show(more)` decides
/// after each answer), calling `on_needle(needle)` 250 ms after the last keystroke. Returns
/// { root, input, needle(), show(more) }.
export function choice_filter(id, on_needle) {
  const input = el('input', { type: 'search', id, placeholder: 'Find by name', autocomplete: 'off', 'aria-describedby': `${id}-hint` });
  const hint = el('span', { class: 'hint', id: `${id}-hint` }, ` Only the first ${PICKER_PAGE} matching models are listed: type part of a name.`);
  const root = el('p', { class: 'choice-filter', hidden: true }, el('label', { for: id }, 'Name '), input, hint);
  const needle = () => input.value.trim();
  let timer = null;
  input.addEventListener('input', () => {
    clearTimeout(timer);
    timer = setTimeout(() => on_needle(needle()), 250);
  });
  // Once shown it stays: a filter that narrowed the list below a page must still be there to widen it.
  const show = (more) => { if (more || needle()) root.hidden = false; };
  return { root, input, needle, show };
}
