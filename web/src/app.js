// The app object the controls get (installControls(app), web/src/controls/index.js): the
// renderer, the scene and its cameras, the clock the render loop advances, the look's switches.
import * as THREE from './three_subset.js';
import { installLook } from './look.js';
import { lightUniforms, sceneLights } from './lights.js';
import { sceneCamera } from './camera.js';

function duration(gltf) {
  return gltf.animations.reduce((longest, clip) => Math.max(longest, clip.duration), 0);
}

export function makeApp({ renderer, canvas, gltf, background, fragment, size, ui }) {
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  scene.background = background || new THREE.Color(0, 0, 0);
  const lights = sceneLights(gltf.scene);
  const lit = lights.length > 0;
  const shared = lightUniforms();
  const look = installLook(gltf.scene, shared, lit);
  gltf.scene.updateMatrixWorld(true);
  const bounds = new THREE.Box3().setFromObject(gltf.scene, true);
  const camera = sceneCamera(gltf, size.width / size.height);
  const frameCallbacks = [];
  const app = {
    THREE,
    renderer,
    canvas,
    scene,
    gltf,
    sceneCamera: camera,
    camera,
    bounds,
    clock: {
      time: fragment.t !== undefined ? fragment.t : 0,
      paused: fragment.paused,
      speed: fragment.speed !== undefined ? fragment.speed : 1,
      reverse: false,
      duration: duration(gltf),
    },
    view: {
      // As orrery view's Z: flips the scene's own look (edges without lights, filled with).
      wireframe: false,
      axes: fragment.axes,
      paths: fragment.paths,
      lighting: true,
      perVertex: true,
      lights: lights.map(() => true),
    },
    fragment,
    ui,
    size: { width: size.width, height: size.height },
    lit,
    lights,
    lightUniforms: shared,
    setWireframe(on) {
      app.view.wireframe = Boolean(on);
      look.setEdges(app.view.wireframe === lit);
    },
    setLighting(on) {
      app.view.lighting = Boolean(on);
      look.setLighting(on);
    },
    setPerVertex(on) {
      app.view.perVertex = Boolean(on);
      look.setPerVertex(on);
    },
    setLight(i, on) {
      if (i >= 0 && i < app.view.lights.length) app.view.lights[i] = Boolean(on);
    },
    onFrame(fn) {
      frameCallbacks.push(fn);
    },
    frameCallbacks,
  };
  if (fragment.wireframe) app.setWireframe(true);
  return app;
}
