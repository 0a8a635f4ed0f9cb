// The scenes the browser tests open, and their files: the blob, the page, the glTF exports the
// validator checks and `orrery render`'s reference frames. prepare_scenes.mjs makes them all
// once (ctest's web_scenes fixture) and writes manifest.json; the tests read the manifest.
import fs from 'node:fs';
import path from 'node:path';

import { coursePhase4Scenes, sourceDir, tool, workDir } from './environment.mjs';

export const scenesDir = path.join(workDir, 'scenes');
export const manifestPath = path.join(workDir, 'manifest.json');

// Sizes below the scenes' windows where the picture allows: SwiftShader draws every pixel on
// the CPU, and CI has two cores.
function catalogue() {
  const own = [
    {
      name: 'demo',
      xml: path.join(sourceDir, 'scenes/solar_system.xml'),
      group: 'demo',
      frames: [0, 8, 30].map((t) => ({ t, width: 640, height: 360 })),
      compressedGlb: true,
    },
    {
      name: 'spinning_wireframe',
      xml: path.join(sourceDir, 'tests/web/scenes/spinning_wireframe.xml'),
      group: 'wireframe',
      frames: [0, 3].map((t) => ({ t, width: 400, height: 400 })),
    },
    {
      name: 'soft_spot',
      xml: path.join(sourceDir, 'tests/web/scenes/soft_spot.xml'),
      group: 'soft_spot',
      frames: [{ t: 0, width: 256, height: 256 }],
    },
  ];
  const course = coursePhase4Scenes().map((xml) => ({
    name: path.basename(xml, '.xml'),
    xml,
    group: 'course',
    frames: [{ t: 0, width: 512, height: 512 }],
  }));
  return [...own, ...course];
}

// Lit when the scene has a light, as orrery draws it; otherwise the course's line look.
function sceneKind(xml) {
  return fs.readFileSync(xml, 'utf8').includes('<light') ? 'lit' : 'wireframe';
}

export function referencePath(scene, frame) {
  return path.join(scenesDir, `${scene.name}_t${frame.t}_${frame.width}x${frame.height}.png`);
}

// Compiles, exports and renders one scene; returns its manifest entry.
function prepareScene(scene) {
  const file = (suffix) => path.join(scenesDir, scene.name + suffix);
  const entry = {
    ...scene,
    kind: sceneKind(scene.xml),
    orb: file('.orb'),
    html: file('.html'),
    glb: file('.glb'),
    exports: [],
  };
  tool('orreryc', [scene.xml, '-o', entry.orb]);
  tool('orrery', ['export', entry.orb, '-o', entry.html]);
  tool('orrery', ['export', entry.orb, '-o', entry.glb]);
  entry.exports.push(entry.html, entry.glb);
  if (scene.compressedGlb) {
    entry.compressedGlb = file('_compressed.glb');
    tool('orrery', ['export', entry.orb, '-o', entry.compressedGlb, '--compress-mesh']);
    entry.exports.push(entry.compressedGlb);
  }
  entry.frames = scene.frames.map((frame) => {
    const reference = referencePath(scene, frame);
    const size = `${frame.width}x${frame.height}`;
    const time = String(frame.t);
    tool('orrery', ['render', entry.orb, '--time', time, '--size', size, '-o', reference]);
    return { ...frame, reference };
  });
  return entry;
}

// Makes every scene's files afresh and writes the manifest.
export function prepareScenes() {
  fs.rmSync(scenesDir, { recursive: true, force: true });
  fs.mkdirSync(scenesDir, { recursive: true });
  const scenes = catalogue().map(prepareScene);
  fs.writeFileSync(manifestPath, JSON.stringify({ scenes }, null, 2) + '\n');
  return scenes;
}

// The prepared scenes of `group` (all when none is named).
export function preparedScenes(group) {
  if (!fs.existsSync(manifestPath))
    throw new Error(`${manifestPath}: absent (the web_scenes test makes it: ctest -R web_)`);
  const { scenes } = JSON.parse(fs.readFileSync(manifestPath, 'utf8'));
  return group ? scenes.filter((s) => s.group === group) : scenes;
}

// The page's URL for one frame: that time, paused, at that size.
export function frameFragment(frame) {
  return `#t=${frame.t}&paused&size=${frame.width}x${frame.height}`;
}
