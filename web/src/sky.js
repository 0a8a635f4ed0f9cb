// The skybox as the scene's background: a CubeTexture of the six faces the page carries,
// already laid out for three.js (runtime/export/sky_faces.h says how), sampled unconverted.
import { CubeTexture, LinearFilter, LinearMipmapLinearFilter, NoColorSpace } from 'three';

export function skyTexture(faces) {
  if (!faces) return null;
  const texture = new CubeTexture(faces);
  texture.colorSpace = NoColorSpace;
  texture.minFilter = LinearMipmapLinearFilter;
  texture.magFilter = LinearFilter;
  texture.generateMipmaps = true;
  texture.needsUpdate = true;
  return texture;
}
