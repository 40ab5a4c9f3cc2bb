// Reading a "why similar" answer (GET /api/models/{id}/compare/{other}): which spheres it holds,
// where the aligned spheres differ most, and the size of a difference. Pure functions.

/// The spheres of a comparison in a stable order: those the distance weighs, heaviest first, then
/// the thesis's two (VMI, saliency), then any others by name.
export function sphere_names(comparison) {
  const spheres = comparison.spheres || {};
  const known = ['vmi', 'saliency'];
  const rank = (n) => (known.includes(n) ? known.indexOf(n) : known.length);
  return Object.keys(spheres).sort((a, b) =>
    (spheres[b].weight || 0) - (spheres[a].weight || 0) || rank(a) - rank(b) || a.localeCompare(b));
}

/// The viewpoints where two aligned spheres differ most: [{index, difference}], largest first.
export function largest_differences(difference, count = 5) {
  return difference.map((d, index) => ({ index, difference: d }))
    .sort((a, b) => Math.abs(b.difference) - Math.abs(a.difference) || a.index - b.index)
    .slice(0, count);
}

/// L2 norm of a per-viewpoint difference: the registered distance of that sphere.
export const norm = (values) => Math.sqrt(values.reduce((sum, v) => sum + v * v, 0));
