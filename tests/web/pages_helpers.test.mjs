// Small pure helpers of the pages: the URL hash, k of a search, the measures' explanations, the
// sphere plot's projection and the reading of a "why similar" answer.
import test from 'node:test';
import assert from 'node:assert/strict';
import { parse_hash, format_hash } from '../../client/web/js/hash_route.js';
import { MEASURES, lower_is_better, measure_label } from '../../client/web/js/measures.js';
import { project_viewpoints } from '../../client/web/js/sphere_plot.js';
import { sphere_names, largest_differences, norm } from '../../client/web/js/comparison.js';
import { next_link } from '../../client/web/js/api.js';
import { choices_url, PICKER_PAGE } from '../../client/web/js/model_choices.js';

test('the hash holds a path and parameters, and round-trips', () => {
  assert.deepEqual(parse_hash('#/model/abc?view=12'), { path: '/model/abc', params: { view: '12' } });
  assert.deepEqual(parse_hash(''), { path: '/library', params: {} });
  assert.deepEqual(parse_hash('#/search/x?k=3&exhaustive=true').params, { k: '3', exhaustive: 'true' });
  const hash = format_hash('/search/a b', { k: 3, empty: '', gone: null });
  assert.equal(hash, '#/search/a b?k=3');
  assert.deepEqual(parse_hash(hash), { path: '/search/a b', params: { k: '3' } });
});

test('every measure the page names has a plain explanation; distances and VMI are better low', () => {
  for (const key of ['vmi', 'saliency', 'pmi', 'ao', 'I_VO', 'H_O_given_V', 'ratio', 'mesh_saliency', 'unstability', 'd', 'd_vmi', 'd_saliency']) {
    assert.ok(MEASURES[key], key);
    assert.ok(MEASURES[key].explain.length > 60, `${key} is explained`);
    assert.ok(MEASURES[key].name && MEASURES[key].symbol, key);
  }
  assert.ok(lower_is_better('vmi') && lower_is_better('d') && lower_is_better('unstability'));
  assert.ok(!lower_is_better('saliency') && !lower_is_better('pmi'));
  assert.equal(measure_label('shape_index'), 'shape_index');
});

test('the sphere plot puts the up axis at the top of both discs, front and back apart', () => {
  const positions = [[0, 0, 3], [0, 0, -3], [0, -3, 0], [0, 3, 0], [3, 0, 0]];
  const z_up = project_viewpoints(positions, '+Z');
  assert.ok(Math.abs(z_up[0].y - 1) < 1e-12 && Math.abs(z_up[1].y + 1) < 1e-12);
  assert.equal(z_up[2].disc, 0);
  assert.equal(z_up[3].disc, 1);
  assert.ok(Math.abs(z_up[4].x - 1) < 1e-12, '+X is to the right of the front view');
  const y_up = project_viewpoints(positions, '+Y');
  assert.ok(Math.abs(y_up[3].y - 1) < 1e-12, '+Y at the top');
  assert.equal(y_up[0].disc, 0, '+Z is the front for a Y-up model');
  for (const p of [...z_up, ...y_up]) assert.ok(Math.hypot(p.x, p.y) <= 1 + 1e-12);
});

test('a comparison lists its spheres, known ones first, and finds where they differ most', () => {
  assert.deepEqual(sphere_names({ spheres: { shape_index: {}, saliency: {}, vmi: {} } }), ['vmi', 'saliency', 'shape_index']);
  assert.deepEqual(largest_differences([0.1, -0.9, 0.5, 0.9], 2).map((d) => d.index), [1, 3]);
  assert.equal(norm([3, -4]), 5);
});

test('the next page is the Link header\'s rel="next" target, among other links or none', () => {
  assert.equal(next_link('</api/models?limit=3&after=2026-01-01T00%3A00%3A00Z.00ab>; rel="next"'),
    '/api/models?limit=3&after=2026-01-01T00%3A00%3A00Z.00ab');
  assert.equal(next_link('</first>; rel="first", </n?x=1>; rel=next; title="more"'), '/n?x=1');
  assert.equal(next_link('</p>; rel="prev"'), null);
  assert.equal(next_link('</p>; rel="nextish"'), null);
  assert.equal(next_link(''), null);
  assert.equal(next_link(null), null);
});

test('a picker asks for one page of models, by name when there is a filter (percent-encoded)', () => {
  assert.equal(choices_url(), `/api/models?limit=${PICKER_PAGE}`);
  assert.equal(choices_url(''), `/api/models?limit=${PICKER_PAGE}`);
  assert.equal(choices_url('ü & co', 3), '/api/models?limit=3&name=%C3%BC%20%26%20co');
  assert.ok(PICKER_PAGE >= 1 && PICKER_PAGE <= 10000, 'within the server\'s limits of a page');
});
