// Search: a query mesh (a stored model, or a file) → models ranked by the combined distance D, each
// with a "why similar" view. The URL holds the stored query and k (#/search/ID?k=5), so the page
// reads the same after a reload or from a link.
import { get_json, post_with_progress, model_url } from '../api.js';
import { el, set_page, progress_bar, format_number, describe_error } from '../ui.js';
import { thumbnail_url } from './library.js';
import { model_choices, choice_filter } from '../model_choices.js';
import { check_file, extension_of, MESH_EXTENSIONS, upload_queue, plain_reason } from '../upload_queue.js';
import { info_button } from '../popover.js';
import { format_hash } from '../hash_route.js';

const DEFAULT_K = 10;
const results_of = (doc) => (Array.isArray(doc) ? doc : doc.results || []);

/// k from text: an integer in 1..100, else the default.
export function parse_k(text) {
  const k = Number.parseInt(text, 10);
  return Number.isInteger(k) && k >= 1 ? Math.min(100, k) : DEFAULT_K;
}

/// The bar drawn in a distance cell: the share of the largest distance shown.
function distance_cell(value, largest) {
  const share = largest > 0 && Number.isFinite(value) ? Math.max(0.02, value / largest) : 0;
  return el('td', { class: 'num distance' },
    el('span', { class: 'distance-bar', style: `width: ${(share * 100).toFixed(1)}%`, 'aria-hidden': 'true' }),
    el('span', { class: 'distance-value' }, format_number(value)));
}

function results_table(results, query_label, query_id) {
  if (results.length === 0) return el('p', { class: 'empty' }, 'No stored model to compare with.');
  const largest = Math.max(...results.map((r) => r.d).filter(Number.isFinite), 0);
  const header = (label, key) => el('th', { scope: 'col' }, label, key ? info_button(key) : '');
  return el('div', { class: 'table-scroll' }, el('table', { class: 'results', id: 'search-results', dataset: { k: results.length } },
    el('caption', {}, `${results.length} model${results.length === 1 ? '' : 's'} most similar to ${query_label}, most similar first (lower D is more similar)`),
    el('thead', {}, el('tr', {}, header('Rank'), header('Model'), header('D', 'd'), header('D_VMI', 'd_vmi'),
      header('D_saliency', 'd_saliency'), header('Why similar'))),
    el('tbody', {}, results.map((r, i) => el('tr', { dataset: { modelId: r.id } },
      el('td', {}, i + 1),
      el('td', {}, el('a', { href: `#/model/${encodeURIComponent(r.id)}`, class: 'result-link' },
        el('img', { src: thumbnail_url(r), alt: '', width: '64', height: '64', loading: 'lazy' }),
        el('span', { class: 'result-name' }, r.name))),
      distance_cell(r.d, largest),
      el('td', { class: 'num' }, format_number(r.d_vmi)),
      el('td', { class: 'num' }, format_number(r.d_saliency)),
      el('td', {}, query_id && r.id !== query_id
        ? el('a', { href: `#/compare/${encodeURIComponent(query_id)}/${encodeURIComponent(r.id)}`, class: 'why-link' }, 'Compare')
        : el('span', { class: 'hint' }, r.id === query_id ? 'the query itself' : '–')))))));
}

export function show_search(stored_id, params = {}) {
  const k_input = el('input', { type: 'number', id: 'search-k', min: '1', max: '100', value: String(parse_k(params.k)), class: 'narrow' });
  const stored_select = el('select', { id: 'search-stored' }, el('option', { value: '' }, 'Choose a stored model…'));
  const stored_button = el('button', { type: 'button', id: 'search-stored-go', class: 'button-primary' }, 'Find similar');
  const file_input = el('input', { type: 'file', id: 'search-file', accept: MESH_EXTENSIONS.map((e) => '.' + e).join(',') });
  const progress_box = el('div', { class: 'search-progress' });
  const output = el('div', { id: 'search-output', 'aria-live': 'polite' });
  const filter = choice_filter('search-stored-filter', () => refill());
  const k = () => parse_k(k_input.value);
  let last_file = null;
  let search_number = 0;
  let chosen_model = null;  // the stored query shown, kept as a choice whatever the filter lists

  /// Shows one error in the results area (and nowhere else).
  const show_failure = (prefix, err) => {
    const reason = err.code && err.code.startsWith('client_') ? err : plain_reason(err);
    output.replaceChildren(el('p', { class: 'search-error', role: 'alert', id: 'search-error' },
      `${prefix}: ${reason.plain || describe_error(err)}`, reason.code ? ` (server code: ${reason.code})` : ''));
  };

  async function run_stored(id) {
    const this_search = ++search_number;
    const label = stored_select.selectedOptions[0] && stored_select.value === id ? stored_select.selectedOptions[0].textContent : id;
    progress_box.replaceChildren();
    output.replaceChildren(el('p', { class: 'working' }, 'Searching…'));
    try {
      const doc = await get_json(`${model_url(id, 'similar')}?k=${k()}`);
      if (this_search !== search_number) return;
      output.replaceChildren(results_table(results_of(doc), label, id));
    } catch (err) {
      if (this_search === search_number) show_failure('Search failed', err);
    }
  }

  async function run_upload(file) {
    const this_search = ++search_number;
    last_file = file;
    // The results are the file's: the stored-model choice and the URL no longer describe them.
    stored_select.value = '';
    if (location.hash !== '#/search') history.replaceState(history.state, '', '#/search');
    const refusal = check_file(file);
    if (refusal) {
      progress_box.replaceChildren();
      output.replaceChildren(el('p', { class: 'search-error', role: 'alert', id: 'search-error' }, `Rejected ${file.name}: ${refusal.plain}`));
      return;
    }
    const bar = progress_bar(`Uploading ${file.name}`);
    progress_box.replaceChildren(bar.root);
    output.replaceChildren();
    try {
      const doc = await post_with_progress(`/api/query?k=${k()}&format=${extension_of(file.name)}`, file, (fraction) => {
        bar.set(fraction);
        if (fraction >= 1) {
          bar.label(`Analysing ${file.name} and comparing`);
          bar.indeterminate();
        }
      });
      if (this_search !== search_number) return;
      progress_box.replaceChildren();
      const add = el('button', { type: 'button', id: 'search-add-file', class: 'button-small' }, 'Add it to the library');
      add.addEventListener('click', () => {
        upload_queue.add([file]);
        add.replaceWith(el('span', { class: 'hint' }, 'Added to the upload queue: once stored, search by it to compare its matches.'));
      });
      output.replaceChildren(results_table(results_of(doc), file.name, null),
        el('p', { class: 'hint' }, `${file.name} is not stored, so its matches cannot be compared side by side. `, add));
    } catch (err) {
      if (this_search !== search_number) return;
      progress_box.replaceChildren();
      show_failure('Query failed', err);
    }
  }

  const go_stored = () => {
    if (!stored_select.value) return;
    // The choice stays listed whatever the filter shows next.
    chosen_model = { id: stored_select.value, name: stored_select.selectedOptions[0].textContent };
    const target = format_hash(`/search/${encodeURIComponent(stored_select.value)}`, { k: k() });
    if (location.hash === target) run_stored(stored_select.value);
    else location.hash = target;
  };
  stored_button.addEventListener('click', go_stored);
  // The choice and the results never disagree: choosing a model searches by it.
  stored_select.addEventListener('change', go_stored);
  k_input.addEventListener('change', () => {
    k_input.value = String(k());
    // The shown results follow the number asked for.
    if (stored_id && stored_select.value === stored_id) history.replaceState(history.state, '', format_hash(`/search/${encodeURIComponent(stored_id)}`, { k: k() }));
    if (stored_select.value && stored_select.value === stored_id) run_stored(stored_id);
    else if (last_file && !stored_select.value) run_upload(last_file);
  });
  file_input.addEventListener('change', () => {
    if (file_input.files[0]) run_upload(file_input.files[0]);
    file_input.value = '';
  });

  set_page('Search',
    el('div', { class: 'toolbar' }, el('label', { for: 'search-k' }, 'Number of results'), k_input),
    el('div', { class: 'search-forms' },
      el('section', { class: 'panel', 'aria-labelledby': 'search-stored-title' },
        el('h2', { id: 'search-stored-title' }, 'By a stored model'),
        el('label', { for: 'search-stored' }, 'Query model'), stored_select, stored_button, filter.root),
      el('section', { class: 'panel', 'aria-labelledby': 'search-upload-title' },
        el('h2', { id: 'search-upload-title' }, 'By a mesh file'),
        el('label', { for: 'search-file' }, 'Query mesh (not stored)'), file_input, progress_box)),
    output);

  let disposed = false;
  let asked = 0;  // the latest listing asked for; older answers are dropped
  /// The choice: the first page of the models whose names contain the filter's text, and the
  /// chosen model whether or not it is among them.
  const fill_models = async () => {
    const mine = ++asked;
    const { models, more } = await model_choices(filter.needle());
    if (disposed || mine !== asked) return;
    const chosen = stored_select.value || stored_id || '';
    const listed = chosen_model && chosen_model.id === chosen && !models.some((m) => m.id === chosen)
      ? [chosen_model, ...models] : models;
    stored_select.replaceChildren(el('option', { value: '' }, 'Choose a stored model…'),
      ...listed.map((m) => el('option', { value: m.id }, m.name)));
    stored_select.value = listed.some((m) => m.id === chosen) ? chosen : '';
    filter.show(more);
  };
  const refill = () => { fill_models().catch((err) => show_failure('Cannot list the models', err)); };
  // New models (uploads finishing anywhere) join the choice without a reload.
  const unsubscribe = upload_queue.on_stored(() => { fill_models().catch(() => {}); });
  (async () => {
    try {
      if (stored_id) {
        try {
          chosen_model = await get_json(model_url(stored_id));
        } catch (err) {
          if (err.status !== 404) throw err;
          output.replaceChildren(el('p', { class: 'search-error', role: 'alert', id: 'search-error' }, `There is no stored model ${stored_id}.`));
          await fill_models();
          return;
        }
      }
      await fill_models();
      if (stored_id) run_stored(stored_id);
    } catch (err) {
      show_failure('Cannot list the models', err);
    }
  })();
  return () => {
    disposed = true;
    unsubscribe();
  };
}
