// Search: a query mesh (uploaded, or a stored model) → models ranked by the combined distance D.
import { get_json, post_with_progress, model_url } from '../api.js';
import { el, set_page, show_error, progress_bar, format_number } from '../ui.js';
import { fetch_models, rejection_reason, extension_of, MESH_EXTENSIONS } from './library.js';

const results_of = (doc) => (Array.isArray(doc) ? doc : doc.results || []);

function results_table(results, query_label) {
  if (results.length === 0) return el('p', { class: 'empty' }, 'No stored model to compare with.');
  return el('div', { class: 'table-scroll' }, el('table', { class: 'results', id: 'search-results' },
    el('caption', {}, `Models most similar to ${query_label}, most similar first`),
    el('thead', {}, el('tr', {},
      ['Rank', 'Model', 'D', 'D_VMI', 'D_saliency'].map((h) => el('th', { scope: 'col' }, h)))),
    el('tbody', {}, results.map((r, i) => el('tr', { dataset: { modelId: r.id } },
      el('td', {}, i + 1),
      el('td', {}, el('a', { href: `#/model/${encodeURIComponent(r.id)}`, class: 'result-link' },
        el('img', { src: model_url(r.id, 'thumbnail.png'), alt: '', width: '64', height: '64', loading: 'lazy' }),
        el('span', { class: 'result-name' }, r.name))),
      el('td', { class: 'num' }, format_number(r.d)),
      el('td', { class: 'num' }, format_number(r.d_vmi)),
      el('td', { class: 'num' }, format_number(r.d_saliency)))))));
}

export function show_search(stored_id) {
  const k_input = el('input', { type: 'number', id: 'search-k', min: '1', max: '100', value: '10', class: 'narrow' });
  const stored_select = el('select', { id: 'search-stored' }, el('option', { value: '' }, 'Choose a stored model…'));
  const stored_button = el('button', { type: 'button', id: 'search-stored-go' }, 'Find similar');
  const file_input = el('input', { type: 'file', id: 'search-file', accept: MESH_EXTENSIONS.map((e) => '.' + e).join(',') });
  const progress_box = el('div', { class: 'search-progress' });
  const output = el('div', { id: 'search-output', 'aria-live': 'polite' });
  const k = () => Math.max(1, Math.min(100, Number.parseInt(k_input.value, 10) || 10));

  async function run_stored(id) {
    const label = stored_select.selectedOptions[0] ? stored_select.selectedOptions[0].textContent : id;
    output.replaceChildren(el('p', { class: 'working' }, 'Searching…'));
    try {
      const doc = await get_json(`${model_url(id, 'similar')}?k=${k()}`);
      output.replaceChildren(results_table(results_of(doc), label));
    } catch (err) {
      output.replaceChildren();
      show_error(err, 'Search failed');
    }
  }

  async function run_upload(file) {
    const reason = rejection_reason(file);
    if (reason) {
      output.replaceChildren(el('p', { class: 'upload-rejected' }, `Rejected ${file.name}: ${reason}`));
      return;
    }
    const bar = progress_bar(`Uploading ${file.name}`);
    progress_box.replaceChildren(bar.root);
    output.replaceChildren();
    try {
      const doc = await post_with_progress(`/api/query?k=${k()}&format=${extension_of(file)}`, file, (fraction) => {
        bar.set(fraction);
        if (fraction >= 1) {
          bar.label(`Analysing ${file.name} and comparing`);
          bar.indeterminate();
        }
      });
      progress_box.replaceChildren();
      output.replaceChildren(results_table(results_of(doc), file.name));
    } catch (err) {
      progress_box.replaceChildren();
      output.replaceChildren(el('p', { class: 'upload-rejected' }, `Query failed: ${err.message}`));
      show_error(err, 'Query failed');
    }
  }

  stored_button.addEventListener('click', () => {
    if (stored_select.value) location.hash = `#/search/${encodeURIComponent(stored_select.value)}`;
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
        el('label', { for: 'search-stored' }, 'Query model'), stored_select, stored_button),
      el('section', { class: 'panel', 'aria-labelledby': 'search-upload-title' },
        el('h2', { id: 'search-upload-title' }, 'By a mesh file'),
        el('label', { for: 'search-file' }, 'Query mesh (not stored)'), file_input, progress_box)),
    output);

  (async () => {
    try {
      const models = await fetch_models();
      stored_select.append(...models.map((m) => el('option', { value: m.id }, m.name)));
      if (stored_id) {
        stored_select.value = stored_id;
        run_stored(stored_id);
      }
    } catch (err) {
      show_error(err, 'Cannot list the models');
    }
  })();
  return null;
}
