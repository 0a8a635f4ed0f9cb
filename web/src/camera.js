// The scene's own camera (glTF's camera 0) as a free PerspectiveCamera in world space, and the
// canvas size: the fragment's, or the scene's <window> fitted into the browser's window.
import { PerspectiveCamera, Vector3, Quaternion } from 'three';

export function sceneCamera(gltf, aspect) {
  const source = gltf.cameras[0];
  const camera = new PerspectiveCamera(
    source ? source.fov : 60,
    aspect,
    source ? source.near : 0.1,
    source ? source.far : 1000,
  );
  if (source) {
    source.updateWorldMatrix(true, false);
    const position = new Vector3();
    const rotation = new Quaternion();
    source.matrixWorld.decompose(position, rotation, new Vector3());
    camera.position.copy(position);
    camera.quaternion.copy(rotation);
  }
  camera.updateMatrixWorld();
  return camera;
}

// The canvas' size in CSS pixels and the device pixels per CSS pixel.
export function canvasSize(fragment, windowSize, view) {
  if (fragment.size) return { width: fragment.size.width, height: fragment.size.height, ratio: 1 };
  const width = windowSize.width;
  const height = windowSize.height;
  const fit = Math.min(1, view.innerWidth / width, (view.innerHeight - 48) / height);
  const scale = fit > 0 ? fit : 1;
  return {
    width: Math.max(1, Math.floor(width * scale)),
    height: Math.max(1, Math.floor(height * scale)),
    ratio: view.devicePixelRatio || 1,
  };
}
