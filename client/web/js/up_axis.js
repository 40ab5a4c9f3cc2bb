// Which way is up in a model's pictures (the server's "up": "+X" ... "-Z"), and the rotation that
// stands a model on it in three.js, whose up is +Y. The server's cameras use the same rule when they
// look straight along the up axis (core/visibility/camera.cpp, up_fallback), so the viewer and the
// thumbnails agree.

export const UP_AXES = ['+X', '-X', '+Y', '-Y', '+Z', '-Z'];

/// The unit vector [x, y, z] of an axis name; null for anything else.
export function up_vector(name) {
  const match = /^([+-]?)([XYZ])$/i.exec(String(name || '').trim());
  if (!match) return null;
  const sign = match[1] === '-' ? -1 : 1;
  const axis = 'XYZ'.indexOf(match[2].toUpperCase());
  return [0, 1, 2].map((i) => (i === axis ? sign : 0));
}

/// The image up of a camera looking straight along `up`: ±Z and ±X keep +Y, +Y takes -Z, -Y takes +Z.
export function up_fallback(up) {
  const [ax, ay, az] = up.map(Math.abs);
  if (ay >= ax && ay >= az) return [0, 0, up[1] > 0 ? -1 : 1];
  return [0, 1, 0];
}

const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/// Row-major 3x3 rotation taking model coordinates to the viewer's world: `up` to +Y and
/// up_fallback(up) to -Z (so a view from straight above shows the same side at the top as the
/// server's pictures).
export function world_rotation(name) {
  const up = up_vector(name) || [0, 1, 0];
  const back = up_fallback(up);
  const front = back.map((v) => -v);
  const right = cross(up, front);
  return [...right, ...up, ...front];
}

/// m (row-major 3x3) times v.
export function apply(m, v) {
  return [0, 1, 2].map((r) => m[3 * r] * v[0] + m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2]);
}

/// a times b, both row-major 3x3.
export function multiply(a, b) {
  const out = new Array(9).fill(0);
  for (let r = 0; r < 3; ++r) {
    for (let c = 0; c < 3; ++c) {
      for (let k = 0; k < 3; ++k) out[3 * r + c] += a[3 * r + k] * b[3 * k + c];
    }
  }
  return out;
}

/// The angle in degrees and unit axis of a rotation matrix (row-major), for telling a person how
/// far the match was turned.
export function rotation_angle_axis(m) {
  const trace = m[0] + m[4] + m[8];
  const angle = Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2)));
  let axis = [m[7] - m[5], m[2] - m[6], m[3] - m[1]];
  let length = Math.hypot(...axis);
  if (length < 1e-9) {
    // 0° (any axis) or 180°: the axis is the column of R + I with the largest norm.
    const columns = [0, 1, 2].map((c) => [m[c] + (c === 0), m[3 + c] + (c === 1), m[6 + c] + (c === 2)]);
    axis = columns.reduce((best, c) => (Math.hypot(...c) > Math.hypot(...best) ? c : best));
    length = Math.hypot(...axis) || 1;
    if (angle < 1e-6) return { degrees: 0, axis: [0, 0, 1] };
  }
  return { degrees: (angle * 180) / Math.PI, axis: axis.map((v) => v / length) };
}
