// Reading the server's JSON into the page's shapes: viewpoints keep their ids, measures only when they
// have one value per viewpoint, reports only with square matrices.
import test from 'node:test';
import assert from 'node:assert/strict';
import { enclosing_sphere, viewpoint_measures, best_views_and_tours } from '../../client/web/js/model_data.js';
import { report_matrices } from '../../client/web/js/report_data.js';

test('the enclosing sphere needs a 3-vector centre and a positive radius', () => {
  assert.deepEqual(enclosing_sphere({ bounding_sphere: { center: [1, 2, 3], radius: 2 } }), { center: [1, 2, 3], radius: 2 });
  assert.equal(enclosing_sphere({ bounding_sphere: { center: [1, 2], radius: 2 } }), null);
  assert.equal(enclosing_sphere({ bounding_sphere: { center: [1, 2, 3], radius: 0 } }), null);
  assert.equal(enclosing_sphere({}), null);
});

test('viewpoint ids are positions in the descriptor; short measure arrays are left out', () => {
  const { viewpoints, measures } = viewpoint_measures({ positions: [[3, 0, 0], [0, 3, 0]], vmi: [0.1, 0.2], saliency: [1] });
  assert.deepEqual(viewpoints.map((v) => v.id), [0, 1]);
  assert.deepEqual(measures.vmi, [0.1, 0.2]);
  assert.equal(measures.saliency, undefined);
});

test('best views keep their rank order and viewpoint ids', () => {
  const { best, tours } = best_views_and_tours({ views: [{ viewpoint: 7, position: [0, 0, 3], vmi_merged: 0.5, ratio: 0.9 },
    { viewpoint: 2, position: [3, 0, 0], vmi_merged: 0.2, ratio: 0.3 }] });
  assert.deepEqual(best.map((b) => b.id), [7, 2]);
  assert.deepEqual(tours, {});
});

test('a report gives one label per model and keeps only square matrices', () => {
  const doc = { models: [{ id: 'a', name: 'A' }, { id: 'b', name: 'B' }], d: [[0, 1], [1, 0]], d_vmi: [[0, 2], [2, 0]], d_saliency: [[0, 1], [1]] };
  const { labels, matrices } = report_matrices(doc);
  assert.deepEqual(labels, ['A', 'B']);
  assert.deepEqual(Object.keys(matrices).sort(), ['d', 'd_vmi']);
});
