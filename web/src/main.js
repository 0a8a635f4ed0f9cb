// The page's entry (bundled by esbuild into the page `orrery export scene.html` writes): reads
// the scene the page carries, draws it with three.js as `orrery render` does, hands the app to
// the controls and runs the render loop. Nothing is fetched.
import { WebGLRenderer, LinearSRGBColorSpace, NoToneMapping } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/examples/jsm/libs/meshopt_decoder.module.js';
import { makeApp } from './app.js';
import { canvasSize } from './camera.js';
import { readGlb, readJson, readSkyFaces } from './embedded.js';
import { parseFragment } from './fragment.js';
import { startLoop } from './loop.js';
import { skyTexture } from './sky.js';
import { installControls } from './controls/index.js';

function parseGltf(buffer) {
  const loader = new GLTFLoader();
  loader.setMeshoptDecoder(MeshoptDecoder);
  return new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
}

function makeRenderer(canvas) {
  // No antialiasing and no colour management: the runtime draws without MSAA and writes its
  // colours as computed.
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false });
  renderer.outputColorSpace = LinearSRGBColorSpace;
  renderer.toneMapping = NoToneMapping;
  return renderer;
}

function resize(app, size) {
  app.size.width = size.width;
  app.size.height = size.height;
  app.renderer.setPixelRatio(size.ratio);
  app.renderer.setSize(size.width, size.height);
  for (const camera of new Set([app.camera, app.sceneCamera])) {
    if (!camera.isPerspectiveCamera) continue;
    camera.aspect = size.width / size.height;
    camera.updateProjectionMatrix();
  }
}

// The fragment's state, on load's values or after a hashchange.
function applyFragment(app, fragment, windowSize) {
  app.fragment = fragment;
  if (fragment.t !== undefined) app.clock.time = fragment.t;
  app.clock.paused = fragment.paused;
  if (fragment.speed !== undefined) app.clock.speed = fragment.speed;
  app.view.axes = fragment.axes;
  app.view.paths = fragment.paths;
  app.setWireframe(fragment.wireframe);
  resize(app, canvasSize(fragment, windowSize, window));
}

async function start() {
  const fragment = parseFragment(window.location.hash);
  const windowSize = readJson(document, 'orrery-scene') || { width: 800, height: 800 };
  const canvas = document.getElementById('orrery-canvas');
  const renderer = makeRenderer(canvas);
  const size = canvasSize(fragment, windowSize, window);
  const [gltf, faces] = await Promise.all([
    readGlb(document).then(parseGltf),
    readSkyFaces(readJson(document, 'orrery-sky')),
  ]);
  const ui = document.getElementById('orrery-ui');
  const app = makeApp({ renderer, canvas, gltf, background: skyTexture(faces), fragment, size, ui });
  resize(app, size);
  installControls(app);
  window.orrery = app; // for the console and tests: the same object the controls get
  window.addEventListener('hashchange', () =>
    applyFragment(app, parseFragment(window.location.hash), windowSize),
  );
  // Without a size in the fragment the canvas follows the browser's window.
  window.addEventListener('resize', () => {
    if (!app.fragment.size) resize(app, canvasSize(app.fragment, windowSize, window));
  });
  startLoop(app, document);
}

start().catch((error) => {
  console.error(error);
  document.documentElement.dataset.orreryError = String(error && error.message);
});
