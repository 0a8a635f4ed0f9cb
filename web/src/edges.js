// Geometry for the edge look: each triangle's own three vertices with barycentric
// coordinates (1,0,0), (0,1,0), (0,0,1), so the fragment shader finds its edges.
import { BufferAttribute } from 'three';

const cache = new WeakMap();

export function edgeGeometry(geometry) {
  if (geometry.attributes.barycentric) return geometry;
  if (cache.has(geometry)) return cache.get(geometry);
  const flat = geometry.index ? geometry.toNonIndexed() : geometry.clone();
  const count = flat.attributes.position.count;
  const barycentric = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) barycentric[i * 3 + (i % 3)] = 1;
  flat.setAttribute('barycentric', new BufferAttribute(barycentric, 3));
  cache.set(geometry, flat);
  return flat;
}
