// Turns the stored original mesh file (GET /api/models/{id}/mesh) into one indexed geometry numbered
// as the server numbers the mesh it analysed, so per-vertex values from the server line up.
import * as THREE from 'three';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { parse_off } from './off_parser.js';

export class MeshFormatError extends Error {}

function text_start(bytes, length = 512) {
  return new TextDecoder('utf-8', { fatal: false }).decode(bytes.subarray(0, Math.min(length, bytes.length)));
}

/// The format the bytes look like: "glb", "gltf", "ply", "off", "stl", "obj", or "" when unknown.
export function sniff_mesh_format(buffer) {
  const bytes = new Uint8Array(buffer);
  if (bytes.length >= 4 && text_start(bytes, 4) === 'glTF') return 'glb';
  const head = text_start(bytes).replace(/^\uFEFF/, '');
  const first = head.trimStart();
  if (first.startsWith('ply')) return 'ply';
  if (/^C?N?OFF\b/.test(first)) return 'off';
  if (first.startsWith('{')) return 'gltf';
  if (bytes.length >= 84) {
    const faces = new DataView(buffer).getUint32(80, true);
    if (84 + faces * 50 === bytes.length) return 'stl';
  }
  if (first.startsWith('solid')) return 'stl';
  if (/^(v|vn|vt|f|o|g|s|mtllib|usemtl|#)\s/m.test(head)) return 'obj';
  return '';
}

/// Every mesh of a loaded object tree as world-space parts {positions, index|null}, in traversal order.
function parts_from_object(root) {
  root.updateMatrixWorld(true);
  const parts = [];
  root.traverse((node) => {
    if (!node.isMesh || !node.geometry || !node.geometry.attributes.position) return;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', node.geometry.attributes.position.clone());
    geometry.applyMatrix4(node.matrixWorld);
    parts.push(part_from_geometry(geometry, node.geometry.index));
  });
  return parts;
}

function part_from_geometry(geometry, index = geometry.index) {
  const source = geometry.attributes.position;
  const positions = new Float32Array(source.count * 3);
  for (let i = 0; i < source.count; ++i) {
    positions[3 * i] = source.getX(i);
    positions[3 * i + 1] = source.getY(i);
    positions[3 * i + 2] = source.getZ(i);
  }
  return { positions, index: index ? Uint32Array.from(index.array) : null };
}

function triangle_area(p, a, b, c) {
  const ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
  const vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
  const x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx;
  return 0.5 * Math.sqrt(x * x + y * y + z * z);
}

/// One indexed mesh numbered as the server numbers it, so per-vertex values line up: vertices welded by
/// exact position in order of first appearance (each part's vertex list; a non-indexed part lists one
/// vertex per triangle corner), triangles in order minus degenerate ones (repeated index, or area below
/// 1e-14 of the squared bounding-box diagonal), then unreferenced vertices dropped keeping the order.
export function weld_like_server(parts) {
  const welded = new Map();
  const positions = [];
  const triangles = [];
  for (const part of parts) {
    const count = part.positions.length / 3;
    const index_of = new Uint32Array(count);
    for (let v = 0; v < count; ++v) {
      const x = part.positions[3 * v] + 0, y = part.positions[3 * v + 1] + 0, z = part.positions[3 * v + 2] + 0;
      const key = `${x},${y},${z}`;
      let id = welded.get(key);
      if (id === undefined) {
        id = positions.length / 3;
        welded.set(key, id);
        positions.push(x, y, z);
      }
      index_of[v] = id;
    }
    const corners = part.index ? part.index : null;
    const corner_count = corners ? corners.length : count;
    for (let c = 0; c + 2 < corner_count; c += 3) {
      const at = (k) => index_of[corners ? corners[c + k] : c + k];
      triangles.push(at(0), at(1), at(2));
    }
  }
  const vertex_count = positions.length / 3;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < vertex_count; ++v) {
    for (let k = 0; k < 3; ++k) {
      lo[k] = Math.min(lo[k], positions[3 * v + k]);
      hi[k] = Math.max(hi[k], positions[3 * v + k]);
    }
  }
  const min_area = 1e-14 * ((hi[0] - lo[0]) ** 2 + (hi[1] - lo[1]) ** 2 + (hi[2] - lo[2]) ** 2);
  const kept = [];
  for (let t = 0; t < triangles.length; t += 3) {
    const [a, b, c] = [triangles[t], triangles[t + 1], triangles[t + 2]];
    if (a === b || b === c || a === c || !(triangle_area(positions, a, b, c) > min_area)) continue;
    kept.push(a, b, c);
  }
  const remap = new Int32Array(vertex_count).fill(-1);
  for (const v of kept) remap[v] = 0;
  const used = [];
  for (let v = 0; v < vertex_count; ++v) {
    if (remap[v] < 0) continue;
    remap[v] = used.length / 3;
    used.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(used), 3));
  geometry.setIndex(new THREE.Uint32BufferAttribute(kept.map((v) => remap[v]), 1));
  return geometry;
}

function parse_gltf(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', (gltf) => resolve(parts_from_object(gltf.scene)),
      (err) => reject(new MeshFormatError(`Cannot read the glTF file: ${err.message || err}`)));
  });
}

/// Parses a mesh file into {geometry, format, vertices, triangles}: an indexed geometry numbered as the
/// server numbers the mesh it analysed, with smooth normals.
export async function parse_mesh(buffer) {
  const format = sniff_mesh_format(buffer);
  const text = () => new TextDecoder().decode(buffer);
  let parts;
  try {
    switch (format) {
      case 'glb':
      case 'gltf': parts = await parse_gltf(buffer); break;
      case 'ply': parts = [part_from_geometry(new PLYLoader().parse(buffer))]; break;
      case 'stl': parts = [part_from_geometry(new STLLoader().parse(buffer))]; break;
      // The server reads OFF one vertex per face corner: drop the index to list corners the same way.
      case 'off': parts = [part_from_geometry(parse_off(text()).toNonIndexed(), null)]; break;
      case 'obj': parts = parts_from_object(new OBJLoader().parse(text())); break;
      default: throw new MeshFormatError('The stored mesh is in a format the viewer cannot read');
    }
  } catch (err) {
    if (err instanceof MeshFormatError) throw err;
    throw new MeshFormatError(`Cannot read the ${format.toUpperCase()} mesh: ${err.message}`);
  }
  const geometry = weld_like_server(parts);
  const triangles = geometry.index.count / 3;
  if (triangles === 0) throw new MeshFormatError('The mesh has no triangles');
  geometry.computeVertexNormals();
  return { geometry, format, vertices: geometry.attributes.position.count, triangles };
}
