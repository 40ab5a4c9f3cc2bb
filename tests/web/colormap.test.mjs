// Properties of the colour maps used for meshes, viewpoint spheres and heat maps.
import test from 'node:test';
import assert from 'node:assert/strict';
import { viridis, value_range, normalize_values, quantile_range } from '../../client/web/js/colormap.js';

const luminance = ([r, g, b]) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

test('viridis grows monotonically in luminance from dark to light', () => {
  let previous = -1;
  for (let i = 0; i <= 100; ++i) {
    const l = luminance(viridis(i / 100));
    assert.ok(l > previous, `luminance at ${i / 100}`);
    previous = l;
  }
});

test('viridis clamps outside 0..1 and treats non-finite values as the low end', () => {
  assert.deepEqual(viridis(-3), viridis(0));
  assert.deepEqual(viridis(7), viridis(1));
  assert.deepEqual(viridis(Number.NaN), viridis(0));
});

test('normalizing maps the range onto 0..1 and keeps the order', () => {
  const values = [3, -1, 7, 2.5];
  const normalized = normalize_values(values);
  assert.equal(Math.min(...normalized), 0);
  assert.equal(Math.max(...normalized), 1);
  for (let i = 0; i < values.length; ++i) {
    for (let j = 0; j < values.length; ++j) assert.equal(values[i] < values[j], normalized[i] < normalized[j]);
  }
});

test('a constant or empty array has an empty range and maps to the middle', () => {
  assert.deepEqual(normalize_values([4, 4, 4]), [0.5, 0.5, 0.5]);
  assert.deepEqual(value_range([]), { min: 0, max: 0 });
  assert.deepEqual(value_range([Number.NaN, 2, Infinity, -1]), { min: -1, max: 2 });
});

test('the quantile range ignores a few extremes and lies inside the full range', () => {
  const values = Array.from({ length: 100 }, (_, i) => i);
  values.push(1e6, -1e6);
  const { min, max } = quantile_range(values);
  assert.ok(min >= 0 && min < 5, `min ${min}`);
  assert.ok(max <= 99 && max > 94, `max ${max}`);
  const full = value_range(values);
  assert.ok(full.min <= min && max <= full.max);
  assert.deepEqual(quantile_range([Number.NaN]), { min: 0, max: 0 });
});
