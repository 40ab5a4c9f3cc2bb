// Reports: the dissimilarity map of chosen models (or all) as a heat map, with the server's downloads.
import { get_json } from '../api.js';
import { el, set_page, show_error, show_message } from '../ui.js';
import { heat_map, svg_blob, png_blob, html_blob, save_blob } from '../heatmap.js';
import { fetch_models } from './library.js';
import { MEASURES, report_url, report_matrices } from '../report_data.js';

export function show_reports() {
  const list = el('fieldset', { class: 'model-picker', id: 'report-models' }, el('legend', {}, 'Models'));
  const all_button = el('button', { type: 'button', id: 'report-all' }, 'Select all');
  const none_button = el('button', { type: 'button', id: 'report-none' }, 'Select none');
  const measure_select = el('select', { id: 'report-measure' }, MEASURES.map(([value, label]) => el('option', { value }, label)));
  const make_button = el('button', { type: 'button', id: 'report-make', class: 'button-primary' }, 'Show dissimilarity map');
  const downloads = el('p', { class: 'downloads', id: 'report-downloads' });
  const output = el('div', { id: 'report-output' });
  let report = null;
  let report_ids = [];

  const checked_ids = () => [...list.querySelectorAll('input[type=checkbox]:checked')].map((box) => box.value);
  const set_all = (checked) => list.querySelectorAll('input[type=checkbox]').forEach((box) => { box.checked = checked; });

  function draw() {
    const measure = measure_select.value;
    const label = MEASURES.find(([value]) => value === measure)[1];
    const matrix = report.matrices[measure];
    if (!matrix) {
      output.replaceChildren(el('p', { class: 'empty' }, `The report has no ${label} matrix.`));
      return;
    }
    const figure = heat_map(report.labels, matrix, label);
    output.replaceChildren(figure);
    const map = figure.querySelector('svg');
    const name = `dissimilarity-${measure}`;
    const save_button = (format, make) => el('button', { type: 'button', class: 'button-small', dataset: { format },
      onclick: async () => {
        try {
          save_blob(await make(), `${name}.${format}`);
        } catch (err) {
          show_error(err, `Cannot make the ${format.toUpperCase()} file`);
        }
      } }, format.toUpperCase());
    downloads.replaceChildren('Download: ',
      save_button('png', () => png_blob(map)),
      save_button('svg', () => svg_blob(map)),
      el('a', { href: report_url(report_ids, 'csv'), download: 'dissimilarity.csv', class: 'button-small', dataset: { format: 'csv' } }, 'CSV'),
      save_button('html', () => html_blob(map, report.labels, matrix, label)));
  }

  async function make() {
    const ids = checked_ids();
    if (ids.length < 2) {
      show_message('Choose at least two models for a dissimilarity map', 'error');
      return;
    }
    make_button.disabled = true;
    output.replaceChildren(el('p', { class: 'working' }, 'Comparing the models…'));
    try {
      report = report_matrices(await get_json(report_url(ids, 'json')));
      report_ids = ids;
      draw();
    } catch (err) {
      output.replaceChildren();
      show_error(err, 'Cannot make the report');
    } finally {
      make_button.disabled = false;
    }
  }

  all_button.addEventListener('click', () => set_all(true));
  none_button.addEventListener('click', () => set_all(false));
  make_button.addEventListener('click', make);
  measure_select.addEventListener('change', () => { if (report) draw(); });

  set_page('Reports',
    el('div', { class: 'report-controls' },
      list,
      el('div', { class: 'button-row' }, all_button, none_button),
      el('div', { class: 'button-row' }, el('label', { for: 'report-measure' }, 'Measure'), measure_select, make_button)),
    downloads, output);

  (async () => {
    try {
      const models = await fetch_models();
      if (models.length === 0) list.append(el('p', { class: 'empty' }, 'No models stored yet.'));
      list.append(...models.map((m) => el('label', { class: 'inline' },
        el('input', { type: 'checkbox', value: m.id, checked: true }), ` ${m.name}`)));
    } catch (err) {
      show_error(err, 'Cannot list the models');
    }
  })();
  return null;
}
