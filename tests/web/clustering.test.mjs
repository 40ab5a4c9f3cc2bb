// The heat map's order puts similar models next to each other, and its colours ignore the diagonal.
import test from 'node:test';
import assert from 'node:assert/strict';
import { clustered_order, average_linkage, reorder, off_diagonal_range } from '../../client/web/js/clustering.js';

/// Distances of points on a line: clusters are intervals.
const line_matrix = (xs) => xs.map((a) => xs.map((b) => Math.abs(a - b)));

test('two well separated groups, interleaved in the input, come out as two blocks', () => {
  const xs = [0, 10, 0.2, 10.3, 0.1, 10.1];
  const order = clustered_order(line_matrix(xs));
  assert.deepEqual([...order].sort(), [0, 1, 2, 3, 4, 5]);
  const groups = order.map((i) => (xs[i] < 5 ? 'a' : 'b')).join('');
  assert.ok(groups === 'aaabbb' || groups === 'bbbaaa', groups);
});

test('the order is a permutation whose neighbours are closer than in the input order', () => {
  const xs = [5, 1, 9, 3, 7, 2, 8, 4, 6, 0];
  const m = line_matrix(xs);
  const order = clustered_order(m);
  assert.equal(new Set(order).size, xs.length);
  const path = (o) => o.slice(1).reduce((sum, j, k) => sum + m[o[k]][j], 0);
  assert.ok(path(order) < path(xs.map((_, i) => i)), `${path(order)} vs ${path(xs.map((_, i) => i))}`);
});

test('merge heights never decrease towards the root (average linkage is monotone)', () => {
  const xs = [0, 1, 3, 7, 15, 31];
  const check = (node) => {
    if (!node.left) return;
    assert.ok(node.height >= node.left.height && node.height >= node.right.height);
    check(node.left);
    check(node.right);
  };
  check(average_linkage(line_matrix(xs)));
});

test('one model, none, and non-finite distances', () => {
  assert.deepEqual(clustered_order([[0]]), [0]);
  assert.deepEqual(clustered_order([]), []);
  const order = clustered_order([[0, Infinity, 1], [Infinity, 0, 2], [1, 2, 0]]);
  assert.equal(order.length, 3);
});

test('reordering permutes rows and columns alike, and the colour range leaves out the diagonal', () => {
  const m = [[0, 2, 3], [2, 0, 5], [3, 5, 0]];
  assert.deepEqual(reorder(m, [2, 0, 1]), [[0, 3, 5], [3, 0, 2], [5, 2, 0]]);
  assert.deepEqual(off_diagonal_range(m), { min: 2, max: 5 });
  assert.deepEqual(off_diagonal_range([[0]]), { min: 0, max: 0 });
});
