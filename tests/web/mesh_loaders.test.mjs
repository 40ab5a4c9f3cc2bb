// Properties of the web client's mesh reading: OFF parsing, format sniffing, and numbering the mesh as
// the server does (welded vertices, degenerate triangles dropped) so per-vertex values line up.
import test from 'node:test';
import assert from 'node:assert/strict';
import { parse_off, OffParseError } from '../../client/web/js/off_parser.js';
import { sniff_mesh_format, weld_like_server, parse_mesh } from '../../client/web/js/mesh_loaders.js';

const encode = (text) => new TextEncoder().encode(text).buffer;

// A unit cube as 8 vertices and 6 quads.
const CUBE_OFF = `OFF
# cube
8 6 12
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 2 3 7 6
4 1 2 6 5
4 0 4 7 3
`;

// The same cube as an OBJ file.
const CUBE_OBJ = ['v 0 0 0', 'v 1 0 0', 'v 1 1 0', 'v 0 1 0', 'v 0 0 1', 'v 1 0 1', 'v 1 1 1', 'v 0 1 1',
  'f 1 4 3 2', 'f 5 6 7 8', 'f 1 2 6 5', 'f 3 4 8 7', 'f 2 3 7 6', 'f 1 5 8 4'].join('\n');

function signed_volume(geometry) {
  const p = geometry.attributes.position.array;
  const index = geometry.index.array;
  let volume = 0;
  for (let t = 0; t < index.length; t += 3) {
    const [a, b, c] = [index[t], index[t + 1], index[t + 2]].map((i) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]]);
    volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
  }
  return volume;
}

test('OFF quads are fan-triangulated: F quads give 2F triangles over the same vertices', () => {
  const geometry = parse_off(CUBE_OFF);
  assert.equal(geometry.attributes.position.count, 8);
  assert.equal(geometry.index.count / 3, 12);
  // A closed, consistently oriented cube encloses volume 1 whatever the triangulation.
  assert.ok(Math.abs(Math.abs(signed_volume(geometry)) - 1) < 1e-12);
});

test('OFF counts on the header line and trailing face colours are accepted', () => {
  const text = 'OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n';
  const geometry = parse_off(text);
  assert.deepEqual([...geometry.index.array], [0, 1, 2]);
});

test('bad OFF input gives a clear error', () => {
  assert.throws(() => parse_off(''), OffParseError);
  assert.throws(() => parse_off('PLY\n'), /Not an OFF file/);
  assert.throws(() => parse_off('OFF\n3 1 0\n0 0 0\n1 0 0\n'), /truncated/);
  assert.throws(() => parse_off('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n'), /refers to vertex 7 of 3/);
  assert.throws(() => parse_off('OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n'), /bad coordinate/);
});

test('sniffing tells the formats apart by content', () => {
  assert.equal(sniff_mesh_format(encode(CUBE_OFF)), 'off');
  assert.equal(sniff_mesh_format(encode(CUBE_OBJ)), 'obj');
  assert.equal(sniff_mesh_format(encode('ply\nformat ascii 1.0\n')), 'ply');
  assert.equal(sniff_mesh_format(encode('solid cube\nendsolid\n')), 'stl');
  assert.equal(sniff_mesh_format(encode('{"asset":{"version":"2.0"}}')), 'gltf');
  assert.equal(sniff_mesh_format(encode('glTF\u0002\u0000\u0000\u0000')), 'glb');
  // Binary STL: 80-byte header, count, 50 bytes per facet.
  const stl = new ArrayBuffer(84 + 2 * 50);
  new DataView(stl).setUint32(80, 2, true);
  assert.equal(sniff_mesh_format(stl), 'stl');
  assert.equal(sniff_mesh_format(encode('hello world')), '');
});

test('welding a triangle soup recovers the shared vertices, in order of first appearance', () => {
  const soup = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, /* */ 1, 0, 0, 1, 1, 0, 0, 1, 0]);
  const geometry = weld_like_server([{ positions: soup, index: null }]);
  assert.equal(geometry.attributes.position.count, 4);
  assert.deepEqual([...geometry.index.array], [0, 1, 2, 1, 3, 2]);
});

test('welding drops degenerate triangles and the vertices only they used', () => {
  // Vertices 3 and 4 lie on the x axis with vertex 1, so triangle (1,3,4) has zero area.
  const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 3, 0, 0, 2, 0, 0]);
  // Triangle (0,0,1) repeats an index; (1,3,4) is collinear and alone uses vertices 3 and 4.
  const index = new Uint32Array([0, 1, 2, 0, 0, 1, 1, 3, 4]);
  const geometry = weld_like_server([{ positions, index }]);
  assert.deepEqual([...geometry.index.array], [0, 1, 2]);
  assert.deepEqual([...geometry.attributes.position.array], [0, 0, 0, 1, 0, 0, 0, 1, 0]);
});

test('an OBJ and an OFF of one cube give the same welded mesh', async () => {
  const from_obj = await parse_mesh(encode(CUBE_OBJ));
  const from_off = await parse_mesh(encode(CUBE_OFF));
  assert.equal(from_obj.format, 'obj');
  assert.equal(from_off.format, 'off');
  assert.equal(from_obj.vertices, 8);
  assert.equal(from_off.vertices, 8);
  assert.equal(from_obj.triangles, 12);
  assert.deepEqual([...from_obj.geometry.attributes.position.array], [...from_off.geometry.attributes.position.array]);
});

test('a file no loader reads is refused with a message', async () => {
  await assert.rejects(parse_mesh(encode('hello world')), /format the viewer cannot read/);
});
