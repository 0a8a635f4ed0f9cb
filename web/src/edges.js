// Geometry for the edge look: each triangle's own three vertices (no index), each carrying
// the model-space positions of its triangle's three corners (triangle0..2), so that the vertex
// shader can tell a back-facing triangle's edges and drop them. three.js draws a `wireframe`
// material on it as the lines of each triangle.
import { BufferAttribute } from 'three';

const cache = new WeakMap();

export function edgeGeometry(geometry) {
  if (cache.has(geometry)) return cache.get(geometry);
  const flat = geometry.index ? geometry.toNonIndexed() : geometry.clone();
  const position = flat.attributes.position;
  const count = position.count - (position.count % 3);
  const corners = [0, 1, 2].map(() => new Float32Array(position.count * 3));
  for (let first = 0; first < count; first += 3)
    for (let k = 0; k < 3; k++) {
      const x = position.getX(first + k);
      const y = position.getY(first + k);
      const z = position.getZ(first + k);
      for (let v = first; v < first + 3; v++) corners[k].set([x, y, z], v * 3);
    }
  corners.forEach((array, k) => flat.setAttribute(`triangle${k}`, new BufferAttribute(array, 3)));
  cache.set(geometry, flat);
  return flat;
}
