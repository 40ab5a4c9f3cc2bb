// "Why similar": a query model and a match side by side, the match turned by the registration's
// rotation so both stand the same way, their viewpoint spheres (VMI, saliency and any other the
// server compares) with the match's turned onto the query's viewpoints, and the per-viewpoint
// difference whose size is the distance D. The two viewers turn together; a click on a sphere dot
// looks from that viewpoint in both.
import { Viewer } from '../viewer.js';
import { parse_analysed_mesh } from '../analysed_mesh.js';
import { get_json, get_array_buffer, model_url } from '../api.js';
import { el, set_page, show_error, format_number } from '../ui.js';
import { enclosing_sphere, best_views_and_tours } from '../model_data.js';
import { viridis, reversed, diverging, value_range } from '../colormap.js';
import { sphere_plot } from '../sphere_plot.js';
import { measure_legend } from '../legend.js';
import { info_button } from '../popover.js';
import { MEASURES, lower_is_better, measure_label } from '../measures.js';
import { rotation_angle_axis } from '../up_axis.js';
import { thumbnail_url } from './library.js';
import { sphere_names, largest_differences, norm } from '../comparison.js';

const sphere_title = (name) => (MEASURES[name] ? `${MEASURES[name].name} sphere` : `${name} sphere`);
const distance_key = (name) => `d_${name}`;

async function fetch_model(id) {
  const [model, geometry, views] = await Promise.all([
    get_json(model_url(id)), get_array_buffer(model_url(id, 'geometry')), get_json(model_url(id, 'views')),
  ]);
  return { model, geometry, views };
}

export function show_compare(query_id, match_id) {
  const summary = el('div', { class: 'compare-summary', id: 'compare-summary' }, el('p', { class: 'working' }, 'Registering the two models…'));
  const query_box = el('div', { class: 'viewer compare-viewer', id: 'viewer-query' });
  const match_box = el('div', { class: 'viewer compare-viewer', id: 'viewer-match' });
  const query_caption = el('figcaption', {});
  const match_caption = el('figcaption', {});
  const turn_toggle = el('input', { type: 'checkbox', id: 'compare-turn', checked: true });
  const sphere_select = el('select', { id: 'compare-sphere' });
  const plots = el('div', { class: 'sphere-plots', id: 'sphere-plots' });
  const differences = el('div', { class: 'differences', id: 'compare-differences' });
  const readout = el('p', { class: 'viewpoint-info', id: 'compare-readout', 'aria-live': 'polite' });
  const page = set_page('Why similar',
    summary,
    el('div', { class: 'compare-viewers' },
      el('figure', { class: 'compare-figure' }, query_box, query_caption),
      el('figure', { class: 'compare-figure' }, match_box, match_caption)),
    el('div', { class: 'button-row' },
      el('label', { class: 'inline' }, turn_toggle, ' Turn the match onto the query (the registration’s rotation)'),
      el('label', { for: 'compare-sphere' }, 'Sphere'), sphere_select),
    readout, plots, differences);
  const title = page.querySelector('h1');
  const query_viewer = new Viewer(query_box);
  const match_viewer = new Viewer(match_box);
  for (const viewer of [query_viewer, match_viewer]) viewer.set_sphere_visible(false);
  // The two cameras turn together.
  query_viewer.on_camera_change = () => match_viewer.copy_camera(query_viewer);
  match_viewer.on_camera_change = () => query_viewer.copy_camera(match_viewer);
  let disposed = false;
  let comparison = null;
  let query = null;
  let match = null;

  let current = null;
  const look_from = (index) => {
    // One camera for both, far enough that each mesh fits its viewer.
    const direction = query_viewer.to_world(comparison.viewpoints[index]).normalize();
    const distance = Math.max(query_viewer.framing_distance(direction), match_viewer.framing_distance(direction));
    query_viewer.place_camera(direction.multiplyScalar(distance));
    match_viewer.copy_camera(query_viewer);
    query_box.dataset.viewpoint = String(index);
    current = index;
    describe(index);
  };
  const describe = (index) => {
    const name = sphere_select.value;
    const s = comparison.spheres[name];
    readout.textContent = `Viewpoint ${index}: ${sphere_title(name)} of the query ${format_number(s.query[index], 3)}, ` +
      `of the turned match ${format_number(s.match_aligned[index], 3)}, difference ${format_number(s.difference[index], 3)}`;
  };

  function set_turned(turned) {
    // Turned, the match stands in the query's frame; otherwise on its own up axis, as stored.
    match_viewer.set_up_axis(turned ? query.model.up : match.model.up);
    match_viewer.set_mesh_rotation(turned ? comparison.rotation : [1, 0, 0, 0, 1, 0, 0, 0, 1]);
    match_viewer.copy_camera(query_viewer);
    match_box.dataset.turned = String(turned);
    match_caption.replaceChildren(el('a', { href: `#/model/${encodeURIComponent(match_id)}` }, match.model.name),
      turned ? ` · the match, turned by ${format_number(rotation_angle_axis(comparison.rotation).degrees, 1)}° onto the query` : ' · the match as stored');
  }

  function draw_spheres() {
    const name = sphere_select.value;
    const s = comparison.spheres[name];
    const map = lower_is_better(name) ? reversed(viridis) : viridis;
    const range = value_range([...s.query, ...s.match_aligned]);
    const largest = Math.max(1e-12, ...s.difference.map(Math.abs));
    const panel = (key, caption, values, options, legend_key, legend_options) => {
      const legend = measure_legend(`legend-${key}`);
      const plot = sphere_plot(comparison.viewpoints, values, {
        up: query.model.up, label: caption, on_pick: look_from, describe: (i) => `viewpoint ${i}: ${format_number(values[i], 4)}`, ...options,
      });
      legend.show(legend_key, options.range, legend_options);
      return el('figure', { class: 'sphere-panel', dataset: { panel: key } }, el('figcaption', {}, caption), plot, legend.root);
    };
    const same_scale = { range, map };
    plots.replaceChildren(
      panel('query', `Query: ${query.model.name}`, s.query, same_scale, name, { map }),
      panel('match', `Match turned onto the query: ${match.model.name}`, s.match_aligned, same_scale, name, { map }),
      panel('difference', 'Difference, query − turned match', s.difference, { range: { min: -largest, max: largest }, map: diverging },
        distance_key(name), { map: diverging, title: `Query − turned match, ${MEASURES[name] ? MEASURES[name].symbol : name}`,
          sense: 'white: the same · red: the query’s is higher · blue: the match’s is higher' }));
    const total = norm(s.difference);
    // The sphere's own registered distance (older servers gave only d_vmi and d_saliency).
    const reported = Number.isFinite(s.d) ? s.d : comparison[distance_key(name)];
    const symbol = MEASURES[distance_key(name)] ? MEASURES[distance_key(name)].symbol
      : `D_${MEASURES[name] ? MEASURES[name].symbol : name}`;
    // The distance is this difference's size when the sphere was registered by the rotation shown.
    let relation = '';
    if (Number.isFinite(reported) && Math.abs(total - reported) <= 1e-3 * Math.max(reported, 1e-9)) {
      relation = `, is the ${symbol} of the registration (${format_number(reported, 4)})`;
    } else if (Number.isFinite(reported)) {
      relation = `; the registration measures ${symbol} its own way (this sphere turned on its own, or on the ` +
        `spheres’ smooth expansion rather than these samples): ${format_number(reported, 4)}`;
    }
    differences.replaceChildren(
      el('h2', {}, 'Where they differ most'),
      el('p', { id: 'difference-size' }, `The size of the difference, ‖query − turned match‖ = ${format_number(total, 4)}${relation}. ` +
        'Click a viewpoint to look from it.'),
      el('ol', { class: 'difference-list' }, largest_differences(s.difference).map(({ index, difference }) => el('li', {},
        el('button', { type: 'button', class: 'button-small', dataset: { viewpoint: index }, onclick: () => look_from(index) },
          `Viewpoint ${index}`), ` difference ${format_number(difference, 3)}`))));
    if (current !== null) describe(current);
  }

  (async () => {
    try {
      const [c, q, m] = await Promise.all([
        get_json(`${model_url(query_id, 'compare')}/${encodeURIComponent(match_id)}`),
        fetch_model(query_id), fetch_model(match_id),
      ]);
      if (disposed) return;
      comparison = c;
      query = q;
      match = m;
      title.textContent = `Why “${match.model.name}” is similar to “${query.model.name}”`;
      document.title = `${match.model.name} vs ${query.model.name} · Viewpoint`;
      const { degrees, axis } = rotation_angle_axis(comparison.rotation);
      const figure = (key) => el('span', { class: 'compare-figure-value', dataset: { measure: key } },
        `${MEASURES[key].symbol} = ${format_number(comparison[key], 4)}`, info_button(key));
      summary.replaceChildren(
        el('p', {}, figure('d'), ' · ', figure('d_vmi'), ' · ', figure('d_saliency'), ` (${MEASURES.d.better_words}).`),
        el('p', {}, `The registration turns the match by ${format_number(degrees, 1)}° about the axis (${axis.map((v) => format_number(v, 2)).join(', ')}) ` +
          'to lay its viewpoint spheres on the query’s; below, both are shown that way. Spheres are compared on the server’s scale ' +
          '(each sphere centred and divided by its spread), so the numbers have no unit.'),
        el('p', { class: 'compare-thumbs' },
          el('img', { src: thumbnail_url(query.model), alt: `Query ${query.model.name}`, width: '64', height: '64' }),
          el('img', { src: thumbnail_url(match.model), alt: `Match ${match.model.name}`, width: '64', height: '64' }),
          el('a', { href: `#/search/${encodeURIComponent(query_id)}` }, `All models similar to ${query.model.name}`)));
      query_caption.replaceChildren(el('a', { href: `#/model/${encodeURIComponent(query_id)}` }, query.model.name), ' · the query');

      for (const [viewer, data] of [[query_viewer, query], [match_viewer, match]]) {
        const sphere = enclosing_sphere(data.model);
        if (!sphere) throw new Error(`The server did not give the enclosing sphere of ${data.model.name}`);
        viewer.set_mesh(parse_analysed_mesh(data.geometry).geometry, sphere);
      }
      query_viewer.set_up_axis(query.model.up);
      sphere_select.replaceChildren(...sphere_names(comparison).map((name) => el('option', { value: name }, measure_label(name))));
      set_turned(true);
      draw_spheres();
      // Both open on the query's picture view.
      const { opening } = best_views_and_tours(query.views);
      look_from(Number.isInteger(opening) ? opening : 0);
      query_box.dataset.ready = 'true';
      match_box.dataset.ready = 'true';
    } catch (err) {
      if (disposed) return;
      summary.replaceChildren(el('p', { class: 'empty' }, 'The two models could not be compared. ',
        el('a', { href: '#/library' }, 'Back to the library')));
      show_error(err, 'Cannot compare the models');
    }
  })();

  turn_toggle.addEventListener('change', () => set_turned(turn_toggle.checked));
  sphere_select.addEventListener('change', draw_spheres);
  return () => {
    disposed = true;
    query_viewer.dispose();
    match_viewer.dispose();
  };
}
