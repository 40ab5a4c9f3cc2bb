// A parser for the OFF mesh format (three.js has no loader for it): ASCII "OFF", "COFF", "NOFF",
// "CNOFF" headers, `#` comments, one vertex or face per line (extra values such as colours are ignored),
// polygons fan-triangulated in file order as the server's loader does.
import * as THREE from 'three';

export class OffParseError extends Error {}

function to_number(token, what) {
  const value = Number(token);
  if (token === undefined || !Number.isFinite(value)) throw new OffParseError(`OFF file has a bad ${what}`);
  return value;
}

/// Parses OFF text into an indexed BufferGeometry (positions only; normals are computed by the caller).
export function parse_off(text) {
  const lines = [];
  for (const raw_line of text.split(/\r?\n/)) {
    const line = raw_line.replace(/#.*/, '').trim();
    if (line) lines.push(line.split(/\s+/));
  }
  if (lines.length === 0) throw new OffParseError('OFF file is empty');
  const header = lines[0];
  if (!/^C?N?OFF$/.test(header[0])) throw new OffParseError(`Not an OFF file (header "${header[0].slice(0, 16)}")`);
  // The counts follow the keyword, on the same line or the next.
  let line_at = 1;
  let counts = header.slice(1);
  if (counts.length === 0) counts = lines[line_at++] || [];
  const vertex_count = to_number(counts[0], 'vertex count');
  const face_count = to_number(counts[1], 'face count');
  if (!Number.isInteger(vertex_count) || !Number.isInteger(face_count) || vertex_count < 0 || face_count < 0) {
    throw new OffParseError('OFF file has bad element counts');
  }
  if (line_at + vertex_count + face_count > lines.length) throw new OffParseError('OFF file is truncated');

  const positions = new Float32Array(vertex_count * 3);
  for (let v = 0; v < vertex_count; ++v) {
    const tokens = lines[line_at++];
    for (let k = 0; k < 3; ++k) positions[3 * v + k] = to_number(tokens[k], `coordinate of vertex ${v}`);
  }
  const indices = [];
  for (let f = 0; f < face_count; ++f) {
    const tokens = lines[line_at++];
    const corners = to_number(tokens[0], `size of face ${f}`);
    if (!Number.isInteger(corners) || corners < 3 || tokens.length < corners + 1) {
      throw new OffParseError(`OFF face ${f} is malformed`);
    }
    const face = [];
    for (let k = 1; k <= corners; ++k) {
      const index = to_number(tokens[k], `index in face ${f}`);
      if (!Number.isInteger(index) || index < 0 || index >= vertex_count) {
        throw new OffParseError(`OFF face ${f} refers to vertex ${index} of ${vertex_count}`);
      }
      face.push(index);
    }
    for (let k = 1; k + 1 < corners; ++k) indices.push(face[0], face[k], face[k + 1]);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setIndex(new THREE.Uint32BufferAttribute(indices, 1));
  return geometry;
}
