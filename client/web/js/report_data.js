// The dissimilarity report of the server: its URL and its JSON read into labels and matrices.

export const MEASURES = [
  ['d', 'Combined D'],
  ['d_vmi', 'D_VMI (VMI sphere)'],
  ['d_saliency', 'D_saliency (saliency sphere)'],
];

export const report_url = (ids, format) =>
  `/api/reports/dissimilarity?ids=${ids.map(encodeURIComponent).join(',')}&format=${format}`;

/// {labels, matrices: {d, d_vmi, d_saliency}} from the JSON report ({models:[{id,name}], d, d_vmi, d_saliency}).
export function report_matrices(doc) {
  const labels = (doc.models || []).map((m) => m.name || m.id);
  const matrices = {};
  for (const [name] of MEASURES) {
    const matrix = doc[name];
    const square = Array.isArray(matrix) && matrix.length === labels.length &&
      matrix.every((row) => Array.isArray(row) && row.length === labels.length);
    if (square) matrices[name] = matrix;
  }
  return { labels, matrices };
}
