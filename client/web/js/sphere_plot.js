// A sphere of per-viewpoint values as a flat SVG picture: the sphere seen from the front and from the
// back (the model's up at the top of both, as the server's sphere maps draw it), one dot per
// viewpoint in its value's colour. Hovering a dot names it; clicking calls on_pick(index).
import { svg } from './charts.js';
import { css_color, normalize_values } from './colormap.js';
import { up_vector, up_fallback } from './up_axis.js';

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/// Where each viewpoint lands: {disc: 0 (front) | 1 (back), x, y} in -1..1 (y up), for a model
/// standing on `up_name`.
export function project_viewpoints(positions, up_name) {
  const up = up_vector(up_name) || [0, 0, 1];
  const back = up_fallback(up);
  const right = cross(back, up);
  return positions.map((p) => {
    const length = Math.hypot(...p) || 1;
    const u = p.map((v) => v / length);
    const front = -dot(u, back) >= 0;
    return { disc: front ? 0 : 1, x: (front ? 1 : -1) * dot(u, right), y: dot(u, up), depth: Math.abs(dot(u, back)) };
  });
}

/// values: one per viewpoint; `range` {min, max} for the colours through `map`; returns an <svg>.
export function sphere_plot(positions, values, { up = '+Z', range, map, label, on_pick = null, describe = null, size = 150 }) {
  const projected = project_viewpoints(positions, up);
  const normalized = normalize_values(values, range);
  const spacing = Math.sqrt((4 * Math.PI) / Math.max(1, positions.length));
  const dot_radius = Math.max(2.2, Math.min(9, 0.33 * spacing * 0.46 * size));
  const radius = size / 2 - dot_radius - 2;
  const root = svg('svg', { viewBox: `0 0 ${2 * size} ${size + 18}`, width: 2 * size, height: size + 18, class: 'sphere-plot', role: 'img', 'aria-label': label });
  for (const [disc, caption] of [[0, 'front'], [1, 'back']]) {
    const cx = disc * size + size / 2;
    root.append(svg('circle', { cx, cy: size / 2, r: radius + dot_radius, class: 'sphere-disc' }));
    root.append(svg('text', { x: cx, y: size + 14, 'text-anchor': 'middle', class: 'sphere-caption' }, caption));
  }
  // Far dots first, so the ones facing the reader are drawn on top.
  const order = projected.map((_, i) => i).sort((a, b) => projected[a].depth - projected[b].depth);
  for (const i of order) {
    const p = projected[i];
    const circle = svg('circle', {
      cx: p.disc * size + size / 2 + p.x * radius, cy: size / 2 - p.y * radius, r: dot_radius,
      fill: css_color(map(normalized[i])), class: 'sphere-dot', 'data-viewpoint': i,
    }, svg('title', {}, describe ? describe(i) : `viewpoint ${i}: ${values[i]}`));
    if (on_pick) circle.addEventListener('click', () => on_pick(i));
    root.append(circle);
  }
  return root;
}
