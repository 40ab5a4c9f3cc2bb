// Colour maps for per-triangle values, viewpoint measures and heat maps.

// Viridis sampled at 9 stops (perceptually uniform, readable by colour-blind users).
const VIRIDIS = [
  [0.267, 0.005, 0.329], [0.283, 0.141, 0.458], [0.254, 0.265, 0.530],
  [0.207, 0.372, 0.553], [0.164, 0.471, 0.558], [0.128, 0.567, 0.551],
  [0.135, 0.659, 0.518], [0.267, 0.749, 0.441], [0.478, 0.821, 0.318],
  [0.741, 0.873, 0.150], [0.993, 0.906, 0.144],
];

/// RGB in 0..1 for t in 0..1 (clamped), linearly interpolated between the stops.
export function viridis(t) {
  const x = Math.max(0, Math.min(1, Number.isFinite(t) ? t : 0)) * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(x), VIRIDIS.length - 2);
  const f = x - i;
  const a = VIRIDIS[i];
  const b = VIRIDIS[i + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}

/// Grey from black (0) to white (1): ambient occlusion is read as light and shade.
export function grey(t) {
  const x = Math.max(0, Math.min(1, Number.isFinite(t) ? t : 0));
  return [x, x, x];
}

export function css_color(rgb) {
  const c = rgb.map((v) => Math.round(Math.max(0, Math.min(1, v)) * 255));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

/// The finite minimum and maximum of an array of numbers ({min, max}; both 0 when none is finite).
export function value_range(values) {
  let min = Infinity;
  let max = -Infinity;
  for (const v of values) {
    if (!Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return min <= max ? { min, max } : { min: 0, max: 0 };
}

/// The range between two quantiles of the finite values (e.g. 2% and 98%), so that a few extreme
/// values (saliency is heavy-tailed) do not squeeze all others into one colour.
export function quantile_range(values, low = 0.02, high = 0.98) {
  const sorted = Array.from(values).filter(Number.isFinite).sort((a, b) => a - b);
  if (sorted.length === 0) return { min: 0, max: 0 };
  const at = (q) => sorted[Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))))];
  return { min: at(low), max: at(high) };
}

/// Maps values to 0..1 over their range (all 0.5 when the range is empty).
export function normalize_values(values, range = value_range(values)) {
  const span = range.max - range.min;
  return Array.from(values, (v) => (span > 0 && Number.isFinite(v) ? (v - range.min) / span : 0.5));
}

/// A CSS linear-gradient of a colour map, for legends.
export function gradient_css(map = viridis) {
  return `linear-gradient(to right, ${gradient_stops(map).map(([offset, colour]) => `${colour} ${offset}%`).join(', ')})`;
}

/// [[offset percent, css colour]] at 11 stops: for CSS and SVG gradients alike.
export function gradient_stops(map = viridis) {
  const stops = [];
  for (let i = 0; i <= 10; ++i) stops.push([i * 10, css_color(map(i / 10))]);
  return stops;
}

/// The same colour map run backwards (so the better end of a lower-is-better measure is bright).
export const reversed = (map) => (t) => map(1 - t);

/// Blue (negative) through near-white (0) to red (positive), for signed differences; t in 0..1
/// with 0.5 at zero.
export function diverging(t) {
  const x = Math.max(0, Math.min(1, Number.isFinite(t) ? t : 0.5));
  const blue = [0.19, 0.40, 0.74];
  const white = [0.96, 0.96, 0.96];
  const red = [0.75, 0.18, 0.16];
  const [a, b, f] = x < 0.5 ? [blue, white, x / 0.5] : [white, red, (x - 0.5) / 0.5];
  return [0, 1, 2].map((i) => a[i] + f * (b[i] - a[i]));
}
