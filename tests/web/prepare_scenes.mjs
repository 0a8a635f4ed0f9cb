// ctest's web_scenes fixture: compiles, exports and renders every scene the browser tests
// open (scenes.mjs) into ORRERY_WEB_WORK/scenes and writes the manifest they read.
import { requireBrowserSetup } from './environment.mjs';
import { prepareScenes } from './scenes.mjs';

requireBrowserSetup();
const scenes = prepareScenes();
for (const s of scenes)
  console.log(`${s.name}: ${s.kind}, ${s.frames.length} frame(s), ${s.exports.length} export(s)`);
