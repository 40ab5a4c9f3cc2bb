// Reads the mesh the server analysed (GET /api/models/{id}/geometry: binary PLY in the server's own
// vertex numbering, welded and without degenerate triangles) into an indexed geometry, so that the
// server's per-vertex values (/saliency, /ao) colour it as they come.
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';

export class MeshFormatError extends Error {}

/// {geometry, vertices, triangles}: the server's mesh as it numbers it, with smooth normals.
export function parse_analysed_mesh(buffer) {
  let geometry;
  try {
    geometry = new PLYLoader().parse(buffer);
  } catch (err) {
    throw new MeshFormatError(`Cannot read the server's mesh: ${err.message || err}`);
  }
  const position = geometry.getAttribute('position');
  const vertices = position ? position.count : 0;
  const triangles = geometry.index ? geometry.index.count / 3 : 0;
  if (vertices === 0 || triangles === 0) throw new MeshFormatError('The server\'s mesh has no triangles');
  geometry.computeVertexNormals();
  return { geometry, vertices, triangles };
}
