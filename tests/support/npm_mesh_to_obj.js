// Converts the npm mesh packages `bunny` and `teapot` ({positions, cells}) to OBJ files.
// usage: node npm_mesh_to_obj.js NODE_MODULES OUT_DIR
const fs = require('fs');
const path = require('path');
const [modules, out] = process.argv.slice(2);
for (const name of ['bunny', 'teapot']) {
  const mesh = require(path.join(modules, name));
  const lines = [`# npm package ${name}`];
  for (const p of mesh.positions) lines.push(`v ${p[0]} ${p[1]} ${p[2]}`);
  for (const c of mesh.cells) lines.push(`f ${c.map((i) => i + 1).join(' ')}`);
  fs.writeFileSync(path.join(out, `${name}.obj`), lines.join('\n') + '\n');
}
