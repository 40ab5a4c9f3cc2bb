// Reading a "why similar" answer (GET /api/models/{id}/compare/{other}): which spheres it holds,
// where the aligned spheres differ most, and the size of a difference. Pure functions.

/// The spheres of a comparison in a stable order: the known ones first, then any others by name.
export function sphere_names(comparison) {
  const names = Object.keys(comparison.spheres || {});
  const known = ['vmi', 'saliency'];
  return [...known.filter((n) => names.includes(n)), ...names.filter((n) => !known.includes(n)).sort()];
}

/// The viewpoints where two aligned spheres differ most: [{index, difference}], largest first.
export function largest_differences(difference, count = 5) {
  return difference.map((d, index) => ({ index, difference: d }))
    .sort((a, b) => Math.abs(b.difference) - Math.abs(a.difference) || a.index - b.index)
    .slice(0, count);
}

/// L2 norm of a per-viewpoint difference: the registered distance of that sphere.
export const norm = (values) => Math.sqrt(values.reduce((sum, v) => sum + v * v, 0));
