// Fetches what the model page shows and reads the server's JSON (schema/openapi.yaml) into the shapes
// the page uses, in one place.
import { get_json, get_array_buffer, model_url } from './api.js';

/// {center:[x,y,z], radius}: the original mesh's smallest enclosing sphere, which the server normalizes by.
export function enclosing_sphere(model) {
  const sphere = model.bounding_sphere || {};
  if (!Array.isArray(sphere.center) || sphere.center.length !== 3 || !(sphere.radius > 0)) return null;
  return { center: sphere.center, radius: sphere.radius };
}

/// The channel totals {H_O, H_O_given_V, I_VO} of a model record.
export const channel_totals = (model) => model.channel || {};

/// Viewpoints [{id, position}] and their measures {vmi, saliency, unstability?} from /descriptor
/// ({positions, vmi, saliency[, unstability]}: one entry per viewpoint).
export function viewpoint_measures(descriptor) {
  const positions = descriptor.positions || [];
  const viewpoints = positions.map((position, id) => ({ id, position }));
  const measures = {};
  for (const name of ['vmi', 'saliency', 'unstability']) {
    const values = descriptor[name];
    if (Array.isArray(values) && values.length === viewpoints.length) measures[name] = values;
  }
  return { viewpoints, measures };
}

/// Best views [{id, position, vmi_merged, ratio}] in rank order, the tours {guided, exploratory}
/// as viewpoint id lists when the server gives them, and the viewpoint its pictures are taken from
/// (`picture_view`, else the first best view; null when there is none), from /views.
export function best_views_and_tours(doc) {
  const best = (doc.views || []).map((v) => ({ id: v.viewpoint, position: v.position, vmi_merged: v.vmi_merged, ratio: v.ratio }));
  const tours = {};
  for (const name of ['guided', 'exploratory']) {
    const tour = doc.tours && doc.tours[name];
    if (Array.isArray(tour) && tour.length) tours[name] = tour;
  }
  const opening = Number.isInteger(doc.picture_view) ? doc.picture_view : best.length ? best[0].id : null;
  return { best, tours, opening };
}

export async function fetch_model_page_data(id) {
  const [model, descriptor, views, geometry] = await Promise.all([
    get_json(model_url(id)),
    get_json(model_url(id, 'descriptor')),
    get_json(model_url(id, 'views')),
    get_array_buffer(model_url(id, 'geometry')),
  ]);
  return { model, descriptor, views, geometry };
}

/// Per-vertex values for colouring the mesh, fetched once per endpoint: saliency ({values} of
/// /saliency), AO ({values} of /ao) and PMI (a `pmi` array of /ao, when the server gives one).
/// `values(kind)` resolves to the array, or null when the server has none of that kind.
export function vertex_value_source(id) {
  const documents = new Map();
  const document_of = (endpoint) => {
    if (!documents.has(endpoint)) documents.set(endpoint, get_json(model_url(id, endpoint)));
    return documents.get(endpoint);
  };
  return {
    async values(kind) {
      const doc = await document_of(kind === 'pmi' ? 'ao' : kind);
      const values = kind === 'pmi' ? doc.pmi : doc.values;
      return Array.isArray(values) ? values : null;
    },
  };
}
