// The "why similar" view lists a comparison's spheres: the weighted ones first, heaviest first.
import test from 'node:test';
import assert from 'node:assert/strict';
import { sphere_names, norm } from '../../client/web/js/comparison.js';

const comparison = (weights) => ({
  spheres: Object.fromEntries(Object.entries(weights).map(([name, weight]) => [name, { weight }])),
});

test('weighted spheres come first, heaviest first; then VMI, saliency; then the rest by name', () => {
  const names = sphere_names(comparison({ ve: 0.2, vmi: 0, area: 0.2, saliency: 0, vkl: 0.4, hm: 0 }));
  assert.deepEqual(names, ['vkl', 'area', 've', 'vmi', 'saliency', 'hm']);
});

test('every sphere is listed once, whatever the order of the answer', () => {
  const weights = { unstability: 0.2, saliency: 0, vmi: 0.5, area: 0.3 };
  const names = sphere_names(comparison(weights));
  assert.deepEqual([...names].sort(), Object.keys(weights).sort());
  const reversed = sphere_names(comparison(Object.fromEntries(Object.entries(weights).reverse())));
  assert.deepEqual(reversed, names);
});

test('a comparison without spheres lists none; the norm of a difference is its L2 length', () => {
  assert.deepEqual(sphere_names({}), []);
  assert.equal(norm([3, 4]), 5);
});
