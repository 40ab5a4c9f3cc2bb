// Meshes the end-to-end test uploads: the npm bunny and teapot as OBJ, an OFF cube, a procedural
// chair (seat, four legs, a back) standing on +Y as furniture exporters write it, the same chair
// turned about its up axis, the chair as an STL standing on +Z, and files the server must refuse.
'use strict';
const { spawnSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

/// The 12 triangles of an axis-aligned box [x0,x1]×[y0,y1]×[z0,z1], outward.
function box(vertices, triangles, [x0, x1], [y0, y1], [z0, z1]) {
  const base = vertices.length;
  for (const x of [x0, x1]) for (const y of [y0, y1]) for (const z of [z0, z1]) vertices.push([x, y, z]);
  // corner index: 4*ix + 2*iy + iz
  const quads = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
  for (const [a, b, c, d] of quads) triangles.push([base + a, base + b, base + c], [base + a, base + c, base + d]);
}

/// A chair with +Y up: legs from the floor (y = 0) to the seat (y = 0.45..0.52), a back behind it
/// (z < 0) up to y = 1.2. Returns {vertices, triangles}.
function chair() {
  const vertices = [];
  const triangles = [];
  for (const x of [-0.45, 0.39]) for (const z of [-0.45, 0.39]) box(vertices, triangles, [x, x + 0.06], [0, 0.45], [z, z + 0.06]);
  box(vertices, triangles, [-0.5, 0.5], [0.45, 0.52], [-0.5, 0.5]);
  box(vertices, triangles, [-0.5, 0.5], [0.52, 1.2], [-0.5, -0.42]);
  return { vertices, triangles };
}

const obj_text = ({ vertices, triangles }, comment = '') =>
  `# ${comment}\n${vertices.map((v) => `v ${v.join(' ')}`).join('\n')}\n${triangles.map((t) => `f ${t.map((i) => i + 1).join(' ')}`).join('\n')}\n`;

function stl_text({ vertices, triangles }, name) {
  const lines = [`solid ${name}`];
  for (const t of triangles) {
    const [a, b, c] = t.map((i) => vertices[i]);
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const length = Math.hypot(...n) || 1;
    lines.push(`facet normal ${n.map((x) => x / length).join(' ')}`, 'outer loop',
      ...[a, b, c].map((p) => `vertex ${p.join(' ')}`), 'endloop', 'endfacet');
  }
  lines.push(`endsolid ${name}`);
  return lines.join('\n') + '\n';
}

const transformed = (mesh, f) => ({ vertices: mesh.vertices.map(f), triangles: mesh.triangles });

function make_meshes(source, modules) {
  const directory = fs.mkdtempSync(path.join(os.tmpdir(), 'vp-e2e-meshes-'));
  const convert = spawnSync(process.execPath, [path.join(source, 'tests', 'support', 'npm_mesh_to_obj.js'), modules, directory]);
  if (convert.status !== 0) throw new Error(String(convert.stderr));
  const cube = ['OFF', '8 6 0', '-1 -1 -1', '1 -1 -1', '1 1 -1', '-1 1 -1', '-1 -1 1', '1 -1 1', '1 1 1', '-1 1 1',
    '4 0 3 2 1', '4 4 5 6 7', '4 0 1 5 4', '4 2 3 7 6', '4 1 2 6 5', '4 0 4 7 3'].join('\n');
  fs.writeFileSync(path.join(directory, 'cube.off'), cube + '\n');
  const upright = chair();
  fs.writeFileSync(path.join(directory, 'chair.obj'), obj_text(upright, 'chair, +Y up'));
  // The same bytes but for a comment: another model, uploaded with the wrong axis on purpose.
  fs.writeFileSync(path.join(directory, 'chair_wrong_up.obj'), obj_text(upright, 'chair, uploaded with up=+Z'));
  // A quarter turn about the up axis: (x, y, z) -> (z, y, -x).
  fs.writeFileSync(path.join(directory, 'chair_turned.obj'), obj_text(transformed(upright, ([x, y, z]) => [z, y, -x]), 'chair turned'));
  // +Z up as 3D-printing tools write STL: (x, y, z) -> (x, -z, y).
  fs.writeFileSync(path.join(directory, 'chair_z.stl'), stl_text(transformed(upright, ([x, y, z]) => [x, -z, y]), 'chair'));
  // The bunny a quarter turn about Z, (x, y, z) -> (-y, x, z): a rotation of the thesis grid, so the
  // registration finds it exactly.
  const bunny = fs.readFileSync(path.join(directory, 'bunny.obj'), 'utf8');
  fs.writeFileSync(path.join(directory, 'bunny_turned.obj'), bunny.replace(/^v (\S+) (\S+) (\S+)$/gm,
    (_, x, y, z) => `v ${-Number(y)} ${x} ${z}`));
  fs.writeFileSync(path.join(directory, 'a_model_with_a_rather_long_name_that_used_to_be_cut.off'), cube.replace('-1 -1 -1', '-1.2 -1 -1') + '\n');
  fs.writeFileSync(path.join(directory, 'notes.txt'), 'not a mesh\n');
  fs.writeFileSync(path.join(directory, 'broken.obj'), 'v 0 0 0\nv 1 0 0\nf 1 2 9\n');
  return directory;
}

module.exports = { make_meshes, chair };
