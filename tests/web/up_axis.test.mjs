// The viewer stands a model on its up axis the way the server's cameras do: the up axis goes to
// three.js +Y, the server's fallback image-up (camera.cpp up_fallback) to -Z, by a proper rotation.
import test from 'node:test';
import assert from 'node:assert/strict';
import { UP_AXES, up_vector, up_fallback, world_rotation, apply, multiply, rotation_angle_axis } from '../../client/web/js/up_axis.js';

const close = (a, b, tolerance = 1e-9) => a.every((v, i) => Math.abs(v - b[i]) <= tolerance);
const det = (m) => m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
const transpose = (m) => [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];

test('axis names read as unit vectors; anything else is refused', () => {
  assert.deepEqual(up_vector('+Y'), [0, 1, 0]);
  assert.deepEqual(up_vector('-z'), [0, 0, -1]);
  assert.deepEqual(up_vector('X'), [1, 0, 0]);
  for (const bad of ['', 'Y+', '+W', '++X', null, undefined]) assert.equal(up_vector(bad), null, String(bad));
});

test('every up axis maps to +Y by a rotation, with the fallback image-up on -Z', () => {
  for (const name of UP_AXES) {
    const r = world_rotation(name);
    const up = up_vector(name);
    assert.ok(close(apply(r, up), [0, 1, 0]), `${name} goes up`);
    assert.ok(close(apply(r, up_fallback(up)), [0, 0, -1]), `${name}: a view from above shows the same side at the top`);
    assert.ok(Math.abs(det(r) - 1) < 1e-12, `${name} is proper`);
    assert.ok(close(multiply(r, transpose(r)), [1, 0, 0, 0, 1, 0, 0, 0, 1]), `${name} is orthogonal`);
  }
});

test('the fallback is perpendicular to its axis, and +Y up is the identity', () => {
  for (const name of UP_AXES) {
    const up = up_vector(name);
    const f = up_fallback(up);
    assert.equal(up[0] * f[0] + up[1] * f[1] + up[2] * f[2], 0, name);
  }
  assert.ok(close(world_rotation('+Y'), [1, 0, 0, 0, 1, 0, 0, 0, 1]));
  // +Z up: the thesis's frame; x stays x, z becomes the viewer's y.
  assert.ok(close(apply(world_rotation('+Z'), [1, 2, 3]), [1, 3, -2]));
});

test('the angle and axis of a rotation are read back', () => {
  const c = Math.cos(0.7);
  const s = Math.sin(0.7);
  const about_z = [c, -s, 0, s, c, 0, 0, 0, 1];
  const { degrees, axis } = rotation_angle_axis(about_z);
  assert.ok(Math.abs(degrees - (0.7 * 180) / Math.PI) < 1e-9);
  assert.ok(close(axis, [0, 0, 1]));
  assert.equal(rotation_angle_axis([1, 0, 0, 0, 1, 0, 0, 0, 1]).degrees, 0);
  const half_turn = rotation_angle_axis([-1, 0, 0, 0, 1, 0, 0, 0, -1]);
  assert.ok(Math.abs(half_turn.degrees - 180) < 1e-9 && close(half_turn.axis.map(Math.abs), [0, 1, 0]));
});
