// Reports: the dissimilarity map of chosen models (or all) as a heat map, rows and columns ordered by
// clustering so that similar models form blocks, a click on a cell opening "why similar" for the
// pair; downloads of the map (PNG, SVG with title and scale), the values (CSV) and the server's
// self-contained HTML report (thumbnails and nearest models).
import { get_json } from '../api.js';
import { el, set_page, show_error, show_message } from '../ui.js';
import { heat_map, svg_blob, png_blob, html_blob, save_blob } from '../heatmap.js';
import { model_choices, choice_filter } from '../model_choices.js';
import { upload_queue } from '../upload_queue.js';
import { MEASURES, report_url, report_matrices } from '../report_data.js';
import { clustered_order, reorder } from '../clustering.js';
import { info_button } from '../popover.js';
import { MEASURES as EXPLAINED } from '../measures.js';

export function show_reports() {
  const list = el('fieldset', { class: 'model-picker', id: 'report-models' }, el('legend', {}, 'Models'));
  const all_button = el('button', { type: 'button', id: 'report-all' }, 'Select all');
  const none_button = el('button', { type: 'button', id: 'report-none' }, 'Select none');
  const measure_select = el('select', { id: 'report-measure' }, MEASURES.map(([value, label]) => el('option', { value }, label)));
  const order_select = el('select', { id: 'report-order' },
    el('option', { value: 'clustered' }, 'Clustered: similar models together'),
    el('option', { value: 'listed' }, 'As listed'));
  const make_button = el('button', { type: 'button', id: 'report-make', class: 'button-primary' }, 'Show dissimilarity map');
  const downloads = el('p', { class: 'downloads', id: 'report-downloads' });
  const output = el('div', { id: 'report-output' });
  const measure_info = el('span', { class: 'measure-info' });
  const filter = choice_filter('report-filter', () => refill());
  let report = null;
  let report_ids = [];

  const checked_ids = () => [...list.querySelectorAll('input[type=checkbox]:checked')].map((box) => box.value);
  const set_all = (checked) => list.querySelectorAll('input[type=checkbox]').forEach((box) => { box.checked = checked; });
  const show_measure_info = () => measure_info.replaceChildren(info_button(measure_select.value));

  function draw() {
    const measure = measure_select.value;
    const label = MEASURES.find(([value]) => value === measure)[1];
    const matrix = report.matrices[measure];
    if (!matrix) {
      output.replaceChildren(el('p', { class: 'empty' }, `The report has no ${label} matrix.`));
      return;
    }
    // Ordered by the clustering of the matrix shown, so its blocks are its own.
    const order = order_select.value === 'clustered' ? clustered_order(matrix) : matrix.map((_, i) => i);
    const labels = order.map((i) => report.labels[i]);
    const ids = order.map((i) => report_ids[i]);
    const shown = reorder(matrix, order);
    const figure = heat_map(labels, shown, {
      title: `Dissimilarity map: ${label}, ${labels.length} models${order_select.value === 'clustered' ? ', clustered' : ''}`,
      measure_label: EXPLAINED[measure] ? EXPLAINED[measure].symbol : label,
      on_pair: (i, j) => { location.hash = `#/compare/${encodeURIComponent(ids[i])}/${encodeURIComponent(ids[j])}`; },
    });
    figure.dataset.order = ids.join(',');
    output.replaceChildren(figure);
    const map = figure.querySelector('svg');
    const name = `dissimilarity-${measure}`;
    const save_button = (format, make, title) => el('button', { type: 'button', class: 'button-small', dataset: { format }, title,
      onclick: async () => {
        try {
          save_blob(await make(), `${name}.${format}`);
        } catch (err) {
          show_error(err, `Cannot make the ${format.toUpperCase()} file`);
        }
      } }, format.toUpperCase());
    downloads.replaceChildren('Download the map: ',
      save_button('png', () => png_blob(map), 'The map as a picture, with its title, labels and colour scale'),
      save_button('svg', () => svg_blob(map), 'The map as a vector drawing, with its title, labels and colour scale'),
      el('a', { href: report_url(report_ids, 'csv'), download: 'dissimilarity.csv', class: 'button-small', dataset: { format: 'csv' },
        title: 'All three distance matrices as a table' }, 'CSV'),
      save_button('html', () => html_blob(map, labels, shown, label), 'This map and its values as one web page'),
      ' · ',
      el('a', { href: report_url(report_ids, 'html'), download: 'viewpoint-report.html', class: 'button-small', id: 'report-server-html',
        dataset: { format: 'server-html' }, title: 'The server’s self-contained report: every map, thumbnails and each model’s nearest models' },
      'Full report (HTML)'));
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
      const doc = await get_json(report_url(ids, 'json'));
      report = report_matrices(doc);
      report_ids = (doc.models || []).map((m) => m.id);
      if (report_ids.length !== report.labels.length) report_ids = ids;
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
  measure_select.addEventListener('change', () => {
    show_measure_info();
    if (report) draw();
  });
  order_select.addEventListener('change', () => { if (report) draw(); });
  show_measure_info();

  set_page('Reports',
    el('div', { class: 'report-controls' },
      list, filter.root,
      el('div', { class: 'button-row' }, all_button, none_button),
      el('div', { class: 'button-row' }, el('label', { for: 'report-measure' }, 'Measure'), measure_select, measure_info,
        el('label', { for: 'report-order' }, 'Order'), order_select, make_button)),
    downloads, output);

  let disposed = false;
  let asked = 0;  // the latest listing asked for; older answers are dropped
  /// The choice of models: the first page of those whose names contain the filter's text, after
  /// the ticked ones it no longer lists. While the library fits in the page, every model starts
  /// ticked, and new ones (stored while the page is open) join it ticked; beyond, none does.
  const fill_models = async () => {
    const mine = ++asked;
    const { models, more } = await model_choices(filter.needle());
    if (disposed || mine !== asked) return;
    const boxes = [...list.querySelectorAll('input[type=checkbox]')];
    const known = new Map(boxes.map((box) => [box.value, box.checked]));
    const listed = new Set(models.map((m) => m.id));
    const kept = boxes.filter((box) => box.checked && !listed.has(box.value)).map((box) => box.parentElement);
    const whole = !more && !filter.needle();
    list.replaceChildren(el('legend', {}, 'Models'),
      models.length === 0 && kept.length === 0
        ? el('p', { class: 'empty' }, filter.needle() ? `No model name contains “${filter.needle()}”.` : 'No models stored yet.') : '',
      ...kept,
      ...models.map((m) => el('label', { class: 'inline' },
        el('input', { type: 'checkbox', value: m.id, checked: known.has(m.id) ? known.get(m.id) : whole }), ` ${m.name}`)));
    filter.show(more);
  };
  const refill = () => { fill_models().catch((err) => show_error(err, 'Cannot list the models')); };
  refill();
  const unsubscribe = upload_queue.on_stored(() => { fill_models().catch(() => {}); });
  return () => {
    disposed = true;
    unsubscribe();
  };
}
