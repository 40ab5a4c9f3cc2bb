// Model: the three.js viewer with mesh colouring, the viewpoint sphere, tours, best-views gallery and
// the channel figures.
import { Viewer, HOME_POSITION } from '../viewer.js';
import { parse_analysed_mesh } from '../analysed_mesh.js';
import { gradient_css, value_range, quantile_range, viridis, grey } from '../colormap.js';
import {
  fetch_model_page_data, vertex_value_source, enclosing_sphere, channel_totals, viewpoint_measures, best_views_and_tours,
} from '../model_data.js';
import { el, set_page, show_error, show_message, format_number, format_count, format_date } from '../ui.js';
import { ratio_chart } from '../charts.js';

const MESH_COLOURINGS = [
  ['plain', 'Plain shading'],
  ['saliency', 'Mesh saliency S(o)'],
  ['ao', 'Information-theoretic AO'],
  ['pmi', 'Polygonal mutual information I(o,V)'],
];
const SPHERE_MEASURES = [
  ['vmi', 'VMI I(v,O)'],
  ['saliency', 'Viewpoint saliency S(v)'],
  ['unstability', 'Unstability U(v)'],
];

/// Colour maps of the mesh colourings: AO reads as shade, the others on viridis.
const COLOUR_MAPS = { ao: grey };

function legend(id) {
  const low = el('span', { class: 'legend-low' });
  const high = el('span', { class: 'legend-high' });
  const bar = el('span', { class: 'legend-bar', style: `background: ${gradient_css()}` });
  const root = el('div', { class: 'legend', id, hidden: true }, bar, low, high);
  return {
    root,
    /// Shows the range the colours span; `clipped` marks the ends as quantiles of the values.
    show(range, clipped = false, map = viridis) {
      bar.style.background = gradient_css(map);
      low.textContent = `${clipped ? '≤ ' : ''}${format_number(range.min, 3)}`;
      high.textContent = `${clipped ? '≥ ' : ''}${format_number(range.max, 3)}`;
      root.title = clipped ? 'Colours span the 2% to 98% quantiles of the values' : 'Colours span all values';
      root.hidden = false;
    },
    hide() { root.hidden = true; },
  };
}

function figures_table(model, totals, viewpoint_count) {
  const rows = [
    ['I(V,O)', 'mutual information of the viewpoint channel, eq. (3.3)', format_number(totals.I_VO)],
    ['H(O)', 'entropy of the polygons seen from the sphere', format_number(totals.H_O)],
    ['H(O|V)', 'conditional entropy, H(O) − I(V,O)', format_number(totals.H_O_given_V)],
    ['Viewpoints', 'on the sphere of radius 3', format_count(viewpoint_count)],
  ];
  const settings = model.settings || {};
  if (settings.width && settings.height) rows.push(['Images', 'projected-area resolution', `${settings.width}×${settings.height}`]);
  return el('table', { class: 'figures', id: 'channel-figures' },
    el('caption', {}, 'Channel figures (bits)'),
    el('tbody', {}, rows.map(([name, what, value]) =>
      el('tr', {}, el('th', { scope: 'row', title: what }, name), el('td', {}, value)))));
}

export function show_model(id) {
  const viewer_box = el('div', { class: 'viewer', id: 'viewer' });
  const status = el('p', { class: 'viewer-status', role: 'status' }, 'Loading the model…');
  const mesh_select = el('select', { id: 'mesh-colouring', disabled: true },
    MESH_COLOURINGS.map(([value, label]) => el('option', { value }, label)));
  const sphere_select = el('select', { id: 'sphere-measure', disabled: true });
  const sphere_toggle = el('input', { type: 'checkbox', id: 'sphere-visible', checked: true });
  const viewpoint_input = el('input', { type: 'number', id: 'viewpoint-id', min: '0', step: '1', inputmode: 'numeric', class: 'narrow' });
  const go_button = el('button', { type: 'button', id: 'go-viewpoint' }, 'Look from viewpoint');
  const guided_button = el('button', { type: 'button', id: 'tour-guided', disabled: true }, 'Guided tour');
  const exploratory_button = el('button', { type: 'button', id: 'tour-exploratory', disabled: true }, 'Exploratory tour');
  const best_tour_button = el('button', { type: 'button', id: 'tour-best', disabled: true, title: 'The camera flies through the best views in the order they were selected' }, 'Fly through best views');
  const stop_button = el('button', { type: 'button', id: 'tour-stop', disabled: true }, 'Stop');
  const reset_button = el('button', { type: 'button', id: 'reset-view' }, 'Reset view');
  const viewpoint_info = el('p', { class: 'viewpoint-info', id: 'viewpoint-info', 'aria-live': 'polite' });
  const mesh_legend = legend('mesh-legend');
  const sphere_legend = legend('sphere-legend');
  const facts = el('dl', { class: 'facts', id: 'model-facts' });
  const figures = el('div', { class: 'figures-box' });
  const gallery = el('ol', { class: 'gallery', id: 'best-views' });
  const page = set_page('Model',
    el('div', { class: 'model-layout' },
      el('section', { class: 'viewer-column', 'aria-label': 'Viewer' },
        viewer_box, status,
        el('div', { class: 'controls' },
          el('label', { for: 'mesh-colouring' }, 'Colour mesh by'), mesh_select, mesh_legend.root,
          el('label', { for: 'sphere-measure' }, 'Colour sphere by'), sphere_select, sphere_legend.root,
          el('label', { class: 'inline' }, sphere_toggle, ' Show viewpoint sphere'),
          el('div', { class: 'button-row' }, el('label', { for: 'viewpoint-id' }, 'Viewpoint'), viewpoint_input, go_button, reset_button),
          el('div', { class: 'button-row' }, best_tour_button, guided_button, exploratory_button, stop_button),
          viewpoint_info)),
      el('section', { class: 'side-column', 'aria-label': 'Analysis' },
        facts, figures,
        el('h2', {}, 'Best views'), gallery)));
  const title = page.querySelector('h1');
  const viewer = new Viewer(viewer_box);
  let disposed = false;
  let data = null;
  let viewpoints = [];
  let measures = {};
  let best = [];
  let tours = {};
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
  };
  const look_from = async (viewpoint) => {
    describe_viewpoint(viewpoint);
    viewpoint_input.value = viewpoint.id;
    await viewer.fly_through([viewpoint.position], { seconds_per_leg: 0.8 });
  };
  viewer.on_viewpoint_click = look_from;

  async function colour_mesh(kind) {
    if (kind === 'plain') {
      viewer.set_vertex_values(null);
      mesh_legend.hide();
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
      mesh_legend.show(range, true, map);
      viewer_box.dataset.colouring = kind;
    } catch (err) {
      show_error(err, `Cannot colour by ${kind}`);
    }
  }

  function colour_sphere(name) {
    if (!measures[name]) return;
    viewer.set_viewpoint_values(measures[name]);
    sphere_legend.show(value_range(measures[name]));
  }

  /// Plays a tour: `name` is 'best' (the best views in selection order) or a tour of the server.
  async function play_tour(name) {
    const by_id = new Map(viewpoints.map((v) => [v.id, v]));
    const ids = name === 'best' ? best.map((b) => b.id) : tours[name];
    const stops = ids.map((vid) => by_id.get(vid)).filter(Boolean);
    stop_button.disabled = false;
    viewer_box.dataset.tour = name;
    const completed = await viewer.fly_through(stops.map((s) => s.position), {
      seconds_per_leg: name === 'exploratory' ? 0.5 : 1.2,
      on_step: (i) => describe_viewpoint(stops[i]),
    });
    stop_button.disabled = true;
    viewer_box.dataset.tour = completed ? `${name}-done` : `${name}-stopped`;
  }

  mesh_select.addEventListener('change', () => colour_mesh(mesh_select.value));
  sphere_select.addEventListener('change', () => colour_sphere(sphere_select.value));
  sphere_toggle.addEventListener('change', () => viewer.set_sphere_visible(sphere_toggle.checked));
  best_tour_button.addEventListener('click', () => play_tour('best'));
  guided_button.addEventListener('click', () => play_tour('guided'));
  exploratory_button.addEventListener('click', () => play_tour('exploratory'));
  stop_button.addEventListener('click', () => viewer.stop_animation());
  reset_button.addEventListener('click', () => viewer.fly_through([HOME_POSITION], { seconds_per_leg: 0.6 }));
  const go = () => {
    const viewpoint = viewpoints.find((v) => String(v.id) === viewpoint_input.value.trim());
    if (viewpoint) look_from(viewpoint);
    else show_message(`There is no viewpoint ${viewpoint_input.value} (0 to ${viewpoints.length - 1})`, 'error');
  };
  go_button.addEventListener('click', go);
  viewpoint_input.addEventListener('keydown', (event) => { if (event.key === 'Enter') go(); });

  (async () => {
    try {
      data = await fetch_model_page_data(id);
      if (disposed) return;
      const { model } = data;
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

      ({ viewpoints, measures } = viewpoint_measures(data.descriptor));
      ({ best, tours } = best_views_and_tours(data.views));
      for (const b of best) {
        if (!b.position) b.position = (viewpoints.find((v) => v.id === b.id) || {}).position;
      }
      viewpoint_input.max = String(Math.max(0, viewpoints.length - 1));
      sphere_select.replaceChildren(...SPHERE_MEASURES.filter(([name]) => measures[name])
        .map(([value, label]) => el('option', { value }, label)));
      sphere_select.disabled = sphere_select.options.length === 0;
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
          el('span', {}, `#${rank + 1} · viewpoint ${view.id} · I(v̂,O)/I(V,O) = ${format_number(view.ratio, 3)}`)))));

      // Start on the ray of the best view, far enough out to see the whole viewpoint sphere.
      if (best.length) viewer.place_camera_at(best[0].position, Math.hypot(...HOME_POSITION) / 3);
      status.textContent = `${format_count(parsed.triangles)} triangles · drag to orbit, wheel to zoom, click a viewpoint to look from it`;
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
