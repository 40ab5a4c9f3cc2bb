// Ordering a dissimilarity matrix so that similar models form blocks: average-linkage hierarchical
// clustering (UPGMA), whose dendrogram's leaves, read left to right, give the order of the rows and
// columns. Pure functions, no DOM.

/// The symmetric matrix (mean of m[i][j] and m[j][i]; non-finite values count as the largest).
function symmetric(matrix) {
  const n = matrix.length;
  let largest = 0;
  for (const row of matrix) for (const v of row) if (Number.isFinite(v) && v > largest) largest = v;
  const value = (v) => (Number.isFinite(v) ? v : largest * 2 + 1);
  return matrix.map((row, i) => row.map((_, j) => (i === j ? 0 : (value(matrix[i][j]) + value(matrix[j][i])) / 2)));
}

/// The merge tree of average-linkage clustering: {leaves:[indices], left, right, height}.
/// Ties merge the pair with the smallest indices first, so the result is reproducible.
export function average_linkage(matrix) {
  const n = matrix.length;
  if (n === 0) return null;
  const d = symmetric(matrix);
  let clusters = matrix.map((_, i) => ({ leaves: [i], left: null, right: null, height: 0 }));
  // distance[a][b] between current clusters, kept as a map over cluster objects.
  let distance = clusters.map((_, a) => clusters.map((__, b) => d[a][b]));
  while (clusters.length > 1) {
    let best = [0, 1];
    for (let a = 0; a < clusters.length; ++a) {
      for (let b = a + 1; b < clusters.length; ++b) {
        if (distance[a][b] < distance[best[0]][best[1]]) best = [a, b];
      }
    }
    const [a, b] = best;
    const merged = { leaves: [...clusters[a].leaves, ...clusters[b].leaves], left: clusters[a], right: clusters[b], height: distance[a][b] };
    const size_a = clusters[a].leaves.length;
    const size_b = clusters[b].leaves.length;
    const kept = clusters.map((_, k) => k).filter((k) => k !== a && k !== b);
    const to_merged = kept.map((k) => (size_a * distance[a][k] + size_b * distance[b][k]) / (size_a + size_b));
    distance = [...kept.map((k, row) => [...kept.map((l) => distance[k][l]), to_merged[row]]), [...to_merged, 0]];
    clusters = [...kept.map((k) => clusters[k]), merged];
  }
  return clusters[0];
}

/// Row and column order (a permutation of 0..n-1) that puts similar models next to each other.
export function clustered_order(matrix) {
  const tree = average_linkage(matrix);
  return tree ? tree.leaves : [];
}

/// The matrix with rows and columns taken in `order`.
export function reorder(matrix, order) {
  return order.map((i) => order.map((j) => matrix[i][j]));
}

/// {min, max} of the finite off-diagonal values (the diagonal is 0 by definition and would squeeze
/// every real pair into one half of the colours); {0, 0} when there are none.
export function off_diagonal_range(matrix) {
  let min = Infinity;
  let max = -Infinity;
  matrix.forEach((row, i) => row.forEach((v, j) => {
    if (i === j || !Number.isFinite(v)) return;
    if (v < min) min = v;
    if (v > max) max = v;
  }));
  return min <= max ? { min, max } : { min: 0, max: 0 };
}
