// Fetches what the model page shows and reads it from the server's JSON (schema/openapi.yaml) into the
// shapes the page uses, in one place.
import { get_json, get_array_buffer, model_url } from './api.js';

/// {center:[x,y,z], radius}: the original mesh's smallest enclosing sphere, which the server normalizes by.
export function enclosing_sphere(model) {
  const sphere = model.sphere || model.bounding_sphere || model.original_sphere || {};
  const center = sphere.center || model.center;
  const radius = sphere.radius !== undefined ? sphere.radius : model.radius;
  if (!Array.isArray(center) || center.length !== 3 || !(radius > 0)) return null;
  return { center, radius };
}

/// The channel totals {H_O, H_O_given_V, I_VO} of a model record.
export function channel_totals(model) {
  const channel = model.channel || model.totals || model;
  const pick = (...names) => names.map((n) => channel[n]).find((v) => typeof v === 'number');
  return {
    H_O: pick('H_O', 'h_o'),
    H_O_given_V: pick('H_O_given_V', 'h_o_given_v'),
    I_VO: pick('I_VO', 'i_vo'),
  };
}

/// Viewpoints [{id, position}] and their measures {vmi, saliency, unstability?} from /descriptor.
export function viewpoint_measures(descriptor) {
  const list = descriptor.viewpoints || [];
  const viewpoints = list.map((v, i) => ({ id: v.id !== undefined ? v.id : i, position: v.position }));
  const column = (name, sphere_name) => {
    if (list.length && typeof list[0][name] === 'number') return list.map((v) => v[name]);
    if (Array.isArray(descriptor[sphere_name])) return descriptor[sphere_name];
    if (Array.isArray(descriptor[name])) return descriptor[name];
    return null;
  };
  const measures = {};
  for (const [name, sphere_name] of [['vmi', 'vmi_sphere'], ['saliency', 'saliency_sphere'], ['unstability', 'unstability_sphere']]) {
    const values = column(name, sphere_name);
    if (values && values.length === viewpoints.length) measures[name] = values;
  }
  return { viewpoints, measures };
}

/// Best views [{id, position, vmi_merged, ratio}] in rank order, and tours {guided, exploratory} as
/// viewpoint id lists, from /views.
export function best_views_and_tours(views) {
  const list = Array.isArray(views) ? views : views.best_views || views.views || [];
  const best = list.map((v) => ({
    id: v.viewpoint !== undefined ? v.viewpoint : v.id,
    position: v.position,
    vmi_merged: v.vmi_merged,
    ratio: v.ratio,
  }));
  const tours = {};
  const tour_source = (!Array.isArray(views) && (views.tours || views)) || {};
  for (const name of ['guided', 'exploratory']) {
    const tour = tour_source[name] || tour_source[`${name}_tour`];
    if (Array.isArray(tour) && tour.length) tours[name] = tour.map((step) => (typeof step === 'object' ? step.id ?? step.viewpoint : step));
  }
  return { best, tours };
}

/// Per-vertex values of /saliency or /ao: {values} or a bare array.
export function vertex_values(doc, name) {
  if (Array.isArray(doc)) return doc;
  for (const key of ['vertex_values', 'per_vertex', 'values', name]) {
    if (Array.isArray(doc[key])) return doc[key];
  }
  return null;
}

export async function fetch_model_page_data(id) {
  const [model, descriptor, views, mesh] = await Promise.all([
    get_json(model_url(id)),
    get_json(model_url(id, 'descriptor')),
    get_json(model_url(id, 'views')),
    get_array_buffer(model_url(id, 'mesh')),
  ]);
  return { model, descriptor, views, mesh };
}

/// Per-vertex colouring arrays, fetched on demand: saliency and AO (and PMI when the server gives it).
export async function fetch_vertex_values(id, kind) {
  if (kind === 'saliency') return vertex_values(await get_json(model_url(id, 'saliency')), 'saliency');
  if (kind === 'ao') return vertex_values(await get_json(model_url(id, 'ao')), 'ao');
  if (kind === 'pmi') {
    const doc = await get_json(model_url(id, 'ao'));
    return Array.isArray(doc.pmi) ? doc.pmi : Array.isArray(doc.vertex_pmi) ? doc.vertex_pmi : null;
  }
  return null;
}
