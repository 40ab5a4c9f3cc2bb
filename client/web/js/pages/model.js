// Model: the three.js viewer, opening on the model's best view with the mesh framed to fill it;
// mesh colouring, the viewpoint sphere (hidden until asked), tours with their progress, the up axis,
// the best-views gallery and the channel figures. The URL holds the model and the viewpoint.
import { Viewer, SPHERE_VIEW_DISTANCE } from '../viewer.js';
import { parse_analysed_mesh } from '../analysed_mesh.js';
import { value_range, quantile_range, viridis, grey, reversed } from '../colormap.js';
import {
  fetch_model_page_data, vertex_value_source, enclosing_sphere, channel_totals, viewpoint_measures, best_views_and_tours,
} from '../model_data.js';
import { patch_json, wait_for_job, model_url } from '../api.js';
import { el, set_page, show_error, show_message, format_number, format_count, format_date } from '../ui.js';
import { ratio_chart } from '../charts.js';
import { measure_legend } from '../legend.js';
import { info_button } from '../popover.js';
import { MEASURES, lower_is_better } from '../measures.js';
import { replace_params } from '../hash_route.js';
import { UP_AXES } from '../up_axis.js';

/// [value, label, key of MEASURES]
const MESH_COLOURINGS = [
  ['plain', 'Plain shading', null],
  ['saliency', 'Mesh saliency S(o)', 'mesh_saliency'],
  ['ao', 'Ambient occlusion (information-theoretic)', 'ao'],
  ['pmi', 'Polygonal mutual information I(o,V)', 'pmi'],
];
const SPHERE_MEASURES = [
  ['vmi', 'VMI I(v,O)'],
  ['saliency', 'Viewpoint saliency S(v)'],
  ['unstability', 'Unstability U(v)'],
];

/// Colour maps of the mesh colourings: AO reads as shade, the others on viridis.
const COLOUR_MAPS = { ao: grey };

/// The colour map of a viewpoint measure: its better end bright.
const sphere_map = (name) => (lower_is_better(name) ? reversed(viridis) : viridis);

function figures_table(model, totals, viewpoint_count) {
  const rows = [
    ['I_VO', 'I(V,O)', format_number(totals.I_VO)],
    ['H_O', 'H(O)', format_number(totals.H_O)],
    ['H_O_given_V', 'H(O|V)', format_number(totals.H_O_given_V)],
    [null, 'Viewpoints', format_count(viewpoint_count)],
  ];
  const settings = model.settings || {};
  if (settings.width && settings.height) rows.push([null, 'Images', `${settings.width}×${settings.height}`]);
  return el('table', { class: 'figures', id: 'channel-figures' },
    el('caption', {}, 'Channel figures (bits)'),
    el('tbody', {}, rows.map(([key, name, value]) =>
      el('tr', {}, el('th', { scope: 'row', title: key ? MEASURES[key].name : '' }, name, key ? info_button(key) : ''),
        el('td', {}, value)))));
}

export function show_model(id, params = {}) {
  const viewer_box = el('div', { class: 'viewer', id: 'viewer' });
  const status = el('p', { class: 'viewer-status', role: 'status' }, 'Loading the model…');
  const mesh_select = el('select', { id: 'mesh-colouring', disabled: true },
    MESH_COLOURINGS.map(([value, label]) => el('option', { value }, label)));
  const sphere_select = el('select', { id: 'sphere-measure', disabled: true });
  const sphere_toggle = el('input', { type: 'checkbox', id: 'sphere-visible' });
  const viewpoint_input = el('input', { type: 'number', id: 'viewpoint-id', min: '0', step: '1', inputmode: 'numeric', class: 'narrow' });
  const go_button = el('button', { type: 'button', id: 'go-viewpoint' }, 'Look');
  const guided_button = el('button', { type: 'button', id: 'tour-guided', disabled: true }, 'Guided tour');
  const exploratory_button = el('button', { type: 'button', id: 'tour-exploratory', disabled: true }, 'Exploratory tour');
  const best_tour_button = el('button', { type: 'button', id: 'tour-best', disabled: true, title: 'The camera flies through the best views in the order they were selected' }, 'Best views');
  const stop_button = el('button', { type: 'button', id: 'tour-stop', disabled: true }, 'Stop');
  const reset_button = el('button', { type: 'button', id: 'reset-view', title: 'Back to the view the model opened on' }, 'Reset view');
  const share_button = el('button', { type: 'button', id: 'share-view', title: 'Copy a link to this model and viewpoint' }, 'Copy link');
  const tour_status = el('p', { class: 'tour-status', id: 'tour-status', 'aria-live': 'polite' });
  const viewpoint_info = el('p', { class: 'viewpoint-info', id: 'viewpoint-info', 'aria-live': 'polite' });
  const up_select = el('select', { id: 'up-axis', disabled: true, 'aria-describedby': 'up-axis-hint' },
    UP_AXES.map((axis) => el('option', { value: axis }, axis)));
  const sphere_hint = el('p', { class: 'hint sphere-hint', id: 'sphere-hint', hidden: true },
    'Each dot is a viewpoint; white rings mark the best views. Click a dot to look from it.');
  const mesh_legend = measure_legend('mesh-legend');
  const sphere_legend = measure_legend('sphere-legend');
  const facts = el('dl', { class: 'facts', id: 'model-facts' });
  const figures = el('div', { class: 'figures-box' });
  const gallery = el('ol', { class: 'gallery', id: 'best-views' });
  const page = set_page('Model',
    el('div', { class: 'model-layout' },
      el('section', { class: 'viewer-column', 'aria-label': 'Viewer' }, viewer_box, status),
      el('section', { class: 'side-column', 'aria-label': 'Controls and analysis' },
        el('div', { class: 'controls', id: 'model-controls' },
          el('label', { for: 'mesh-colouring' }, 'Colour mesh by'), mesh_select, mesh_legend.root,
          el('label', { class: 'inline' }, sphere_toggle, ' Show the viewpoint sphere'),
          el('label', { for: 'sphere-measure' }, 'Colour sphere by'), sphere_select, sphere_legend.root, sphere_hint,
          el('div', { class: 'button-row' }, el('label', { for: 'viewpoint-id' }, 'Viewpoint'), viewpoint_input, go_button),
          el('div', { class: 'button-row' }, reset_button, share_button),
          el('div', { class: 'button-row', role: 'group', 'aria-label': 'Tours' }, el('span', { class: 'row-label' }, 'Tours'), best_tour_button, guided_button, exploratory_button, stop_button),
          tour_status, viewpoint_info,
          el('div', { class: 'button-row' }, el('label', { for: 'up-axis' }, 'Up axis'), up_select,
            el('span', { class: 'hint', id: 'up-axis-hint' }, 'pictures only; distances do not change'))),
        facts, figures,
        el('h2', {}, 'Best views ', info_button('ratio')), gallery)));
  const title = page.querySelector('h1');
  const viewer = new Viewer(viewer_box);
  viewer.set_sphere_visible(false);
  let disposed = false;
  let model = null;
  let viewpoints = [];
  let measures = {};
  let best = [];
  let tours = {};
  let opening = null;
  const vertex_values = vertex_value_source(id);

  const describe_viewpoint = (viewpoint) => {
    const index = viewpoints.findIndex((v) => v.id === viewpoint.id);
    const parts = [`Viewpoint ${viewpoint.id}`];
    for (const [name, label] of SPHERE_MEASURES) {
      if (measures[name]) parts.push(`${label} = ${format_number(measures[name][index])}`);
    }
    const rank = best.findIndex((b) => b.id === viewpoint.id);
    if (rank >= 0) parts.push(`best view #${rank + 1}`);
    viewpoint_info.textContent = parts.join(' · ');
    viewpoint_input.value = viewpoint.id;
    viewer_box.dataset.viewpoint = viewpoint.id;
    replace_params({ view: viewpoint.id });
  };
  const look_from = async (viewpoint) => {
    describe_viewpoint(viewpoint);
    tour_status.textContent = '';
    await viewer.fly_through([viewpoint.position], { seconds_per_leg: 0.8 });
  };
  viewer.on_viewpoint_click = look_from;

  async function colour_mesh(kind) {
    if (kind === 'plain') {
      viewer.set_vertex_values(null);
      mesh_legend.hide();
      viewer_box.dataset.colouring = 'plain';
      return;
    }
    try {
      const values = await vertex_values.values(kind);
      if (disposed) return;
      if (!values) {
        show_message(`The server gives no per-vertex ${kind.toUpperCase()} values for this model`, 'error');
        mesh_select.value = 'plain';
        return colour_mesh('plain');
      }
      if (values.length !== viewer.vertex_count) {
        show_message(`Cannot colour by ${kind}: the server has ${values.length} vertex values, the viewer's mesh has ${viewer.vertex_count} vertices`, 'error');
        mesh_select.value = 'plain';
        return colour_mesh('plain');
      }
      const range = quantile_range(values);
      const map = COLOUR_MAPS[kind] || viridis;
      viewer.set_vertex_values(values, range, map);
      const key = MESH_COLOURINGS.find(([value]) => value === kind)[2];
      mesh_legend.show(key, range, { clipped: true, map, better_is_bright: true });
      viewer_box.dataset.colouring = kind;
    } catch (err) {
      show_error(err, `Cannot colour by ${kind}`);
    }
  }

  function colour_sphere(name) {
    if (!measures[name]) return;
    const range = value_range(measures[name]);
    viewer.set_viewpoint_values(measures[name], range, sphere_map(name));
    sphere_legend.show(name, range, { map: sphere_map(name) });
    viewer_box.dataset.sphereMeasure = name;
  }

  function show_sphere(visible) {
    viewer.set_sphere_visible(visible);
    sphere_select.disabled = !visible || sphere_select.options.length === 0;
    sphere_hint.hidden = !visible;
    if (visible) {
      colour_sphere(sphere_select.value);
      // Step back far enough to see the whole sphere of viewpoints around the model.
      const out = viewer.camera.position.clone().normalize().multiplyScalar(SPHERE_VIEW_DISTANCE);
      viewer.fly_through_world([out], { seconds_per_leg: 0.6 });
    } else {
      sphere_legend.hide();
      // Back to the model, framed from where the camera looks now.
      viewer.settle();
    }
  }

  /// Plays a tour: `name` is 'best' (the best views in selection order) or a tour of the server.
  async function play_tour(name) {
    const by_id = new Map(viewpoints.map((v) => [v.id, v]));
    const ids = name === 'best' ? best.map((b) => b.id) : tours[name];
    const stops = ids.map((vid) => by_id.get(vid)).filter(Boolean);
    const label = name === 'best' ? 'Best views' : name === 'guided' ? 'Guided tour' : 'Exploratory tour';
    stop_button.disabled = false;
    viewer_box.dataset.tour = name;
    tour_status.textContent = `${label}: flying to step 1 of ${stops.length}`;
    tour_status.dataset.step = '0';
    tour_status.dataset.steps = String(stops.length);
    const completed = await viewer.fly_through(stops.map((s) => s.position), {
      seconds_per_leg: name === 'exploratory' ? 0.5 : 1.2,
      on_step: (i) => {
        describe_viewpoint(stops[i]);
        tour_status.textContent = `${label}: step ${i + 1} of ${stops.length}`;
        tour_status.dataset.step = String(i + 1);
      },
    });
    stop_button.disabled = true;
    if (!completed) tour_status.textContent += ' (stopped)';
    viewer_box.dataset.tour = completed ? `${name}-done` : `${name}-stopped`;
  }

  async function change_up_axis(axis) {
    up_select.disabled = true;
    try {
      const answer = await patch_json(model_url(id), { up: axis });
      model = answer;
      viewer.set_up_axis(answer.up);
      const current = viewpoints.find((v) => String(v.id) === viewpoint_input.value) || viewpoints.find((v) => v.id === opening);
      if (current) viewer.look_from(current.position);
      viewer_box.dataset.up = answer.up;
      show_message(`${model.name} now stands on ${answer.up}; its thumbnail is being redrawn`, 'info');
      if (answer.thumbnail_job != null) follow_thumbnail_job(answer.thumbnail_job);
    } catch (err) {
      up_select.value = viewer.up_axis;
      show_error(err, 'Cannot change the up axis');
    } finally {
      up_select.disabled = false;
    }
  }

  async function follow_thumbnail_job(job) {
    viewer_box.dataset.thumbnail = 'drawing';
    try {
      await wait_for_job(job, () => {});
      viewer_box.dataset.thumbnail = 'done';
    } catch (err) {
      viewer_box.dataset.thumbnail = 'failed';
      if (!disposed) show_error(err, 'The thumbnail could not be drawn again');
    }
  }

  mesh_select.addEventListener('change', () => colour_mesh(mesh_select.value));
  sphere_select.addEventListener('change', () => colour_sphere(sphere_select.value));
  sphere_toggle.addEventListener('change', () => show_sphere(sphere_toggle.checked));
  best_tour_button.addEventListener('click', () => play_tour('best'));
  guided_button.addEventListener('click', () => play_tour('guided'));
  exploratory_button.addEventListener('click', () => play_tour('exploratory'));
  stop_button.addEventListener('click', () => viewer.settle());
  up_select.addEventListener('change', () => change_up_axis(up_select.value));
  reset_button.addEventListener('click', () => {
    const start = viewpoints.find((v) => v.id === opening);
    if (start) look_from(start);
  });
  share_button.addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      show_message('Link to this view copied', 'info');
    } catch (_) {
      show_message(`Link to this view: ${location.href}`, 'info');
    }
  });
  const go = () => {
    const viewpoint = viewpoints.find((v) => String(v.id) === viewpoint_input.value.trim());
    if (viewpoint) look_from(viewpoint);
    else show_message(`There is no viewpoint ${viewpoint_input.value} (0 to ${viewpoints.length - 1})`, 'error');
  };
  go_button.addEventListener('click', go);
  viewpoint_input.addEventListener('keydown', (event) => { if (event.key === 'Enter') go(); });

  (async () => {
    try {
      const data = await fetch_model_page_data(id);
      if (disposed) return;
      ({ model } = data);
      title.textContent = model.name;
      document.title = `${model.name} · Viewpoint`;
      facts.replaceChildren(
        el('dt', {}, 'Triangles'), el('dd', {}, format_count(model.mesh.triangles)),
        el('dt', {}, 'Vertices'), el('dd', {}, format_count(model.mesh.vertices)),
        el('dt', {}, 'Format'), el('dd', {}, String(model.format || '').toUpperCase()),
        el('dt', {}, 'Added'), el('dd', {}, format_date(model.created_at)),
        el('dt', {}, 'Similar'), el('dd', {}, el('a', { href: `#/search/${encodeURIComponent(id)}` }, 'Find similar models')));

      status.textContent = 'Reading the mesh…';
      const sphere = enclosing_sphere(model);
      if (!sphere) throw new Error('The server did not give the model\'s enclosing sphere');
      const parsed = parse_analysed_mesh(data.geometry);
      if (disposed) return;
      viewer.set_mesh(parsed.geometry, sphere);
      viewer.set_up_axis(model.up || '+Z');
      up_select.value = model.up || '+Z';
      up_select.disabled = false;
      viewer_box.dataset.up = model.up || '+Z';

      ({ viewpoints, measures } = viewpoint_measures(data.descriptor));
      ({ best, tours, opening } = best_views_and_tours(data.views));
      for (const b of best) {
        if (!b.position) b.position = (viewpoints.find((v) => v.id === b.id) || {}).position;
      }
      viewpoint_input.max = String(Math.max(0, viewpoints.length - 1));
      sphere_select.replaceChildren(...SPHERE_MEASURES.filter(([name]) => measures[name])
        .map(([value, label]) => el('option', { value }, label)));
      mesh_select.disabled = false;
      // PMI comes with the AO document only when the server gives it: say so in the menu.
      vertex_values.values('pmi').then((pmi) => {
        const option = mesh_select.querySelector('option[value="pmi"]');
        if (!pmi && option) {
          option.disabled = true;
          option.textContent += ' (not given by the server)';
        }
      }, () => {});
      if (viewpoints.length) {
        viewer.set_viewpoints(viewpoints, measures.vmi || viewpoints.map(() => 0), best.map((b) => b.id));
        if (sphere_select.value) colour_sphere(sphere_select.value);
        sphere_legend.hide();
      }
      best_tour_button.disabled = best.length === 0;
      for (const [button, name] of [[guided_button, 'guided'], [exploratory_button, 'exploratory']]) {
        button.disabled = !tours[name];
        button.title = tours[name] ? `${tours[name].length} viewpoints` : 'The server gives no such tour for this model';
      }

      figures.replaceChildren(figures_table(model, channel_totals(model), viewpoints.length));
      if (best.length) figures.append(ratio_chart(best));
      gallery.replaceChildren(...best.map((view, rank) => el('li', {},
        el('button', { type: 'button', class: 'gallery-item', 'aria-label': `Look from best view ${rank + 1} (viewpoint ${view.id})`, onclick: () => look_from(view) },
          el('img', { src: viewer.snapshot(view.position), alt: `Best view ${rank + 1}`, width: '240', height: '180' }),
          el('span', {}, `#${rank + 1} · viewpoint ${view.id} · ratio ${format_number(view.ratio, 3)}`)))));

      // Open on the viewpoint of the URL, else the view the model's pictures are taken from.
      const asked = viewpoints.find((v) => String(v.id) === String(params.view));
      if (params.view !== undefined && !asked) show_message(`There is no viewpoint ${params.view}: showing the best view`, 'error');
      const start = asked || viewpoints.find((v) => v.id === opening);
      if (start) {
        viewer.look_from(start.position);
        describe_viewpoint(start);
      }
      status.textContent = `${format_count(parsed.triangles)} triangles · drag to orbit, wheel to zoom${viewpoints.length ? ', show the sphere to click a viewpoint' : ''}`;
      viewer_box.dataset.ready = 'true';
    } catch (err) {
      if (disposed) return;
      page.querySelector('.model-layout').replaceChildren(el('p', { class: 'empty' },
        'The model could not be shown. ', el('a', { href: '#/library' }, 'Back to the library')));
      show_error(err, 'Cannot show the model');
    }
  })();

  return () => {
    disposed = true;
    viewer.dispose();
  };
}
