// The viewer reads the server's /geometry PLY as it is: vertex for vertex and face for face, with
// no welding of its own (two vertices at one position stay two), and refuses what is not a mesh.
import test from 'node:test';
import assert from 'node:assert/strict';
import { parse_analysed_mesh, MeshFormatError } from '../../client/web/js/analysed_mesh.js';

// A binary little-endian PLY as the server writes it (core/mesh/write_mesh.cpp).
function server_ply(positions, triangles) {
  const header = 'ply\nformat binary_little_endian 1.0\ncomment written by viewpoint\n' +
    `element vertex ${positions.length / 3}\nproperty float x\nproperty float y\nproperty float z\n` +
    `element face ${triangles.length / 3}\nproperty list uchar int vertex_indices\nend_header\n`;
  const head = new TextEncoder().encode(header);
  const bytes = new Uint8Array(head.length + positions.length * 4 + (triangles.length / 3) * 13);
  bytes.set(head, 0);
  const view = new DataView(bytes.buffer);
  let at = head.length;
  for (const p of positions) { view.setFloat32(at, p, true); at += 4; }
  for (let t = 0; t < triangles.length; t += 3) {
    view.setUint8(at, 3); at += 1;
    for (let k = 0; k < 3; ++k) { view.setInt32(at, triangles[t + k], true); at += 4; }
  }
  return bytes.buffer;
}

test('keeps the server numbering: positions in order, faces as given, duplicates not merged', () => {
  // Vertices 0 and 4 share a position: a seam the server kept (e.g. different OBJ corners).
  const positions = [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0];
  const triangles = [0, 1, 2, 4, 3, 1, 2, 3, 4];
  const mesh = parse_analysed_mesh(server_ply(positions, triangles));
  assert.equal(mesh.vertices, 5);
  assert.equal(mesh.triangles, 3);
  assert.deepEqual(Array.from(mesh.geometry.getAttribute('position').array), positions);
  assert.deepEqual(Array.from(mesh.geometry.index.array), triangles);
  assert.equal(mesh.geometry.getAttribute('normal').count, 5);
});

test('refuses bytes that are not a mesh, and a mesh without triangles', () => {
  assert.throws(() => parse_analysed_mesh(new TextEncoder().encode('not a ply').buffer), MeshFormatError);
  assert.throws(() => parse_analysed_mesh(server_ply([0, 0, 0, 1, 0, 0, 0, 1, 0], [])), MeshFormatError);
});
