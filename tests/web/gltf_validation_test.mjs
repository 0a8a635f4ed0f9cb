// Every glTF export the browser tests made (scenes.mjs: the demo plain and with
// --compress-mesh, each page's embedded glb, the course's phase-4 scenes when present) passes
// the official validator with 0 errors and 0 warnings; and a damaged glb does not, which shows
// that the check can fail.
import fs from 'node:fs';
import path from 'node:path';

import { Checks } from './checks.mjs';
import { requireBrowserSetup, workDir } from './environment.mjs';
import { preparedScenes } from './scenes.mjs';
import { describeReport, validateFile } from './validate_gltf.mjs';

requireBrowserSetup();
const checks = new Checks();
const scenes = preparedScenes();
for (const scene of scenes) {
  for (const file of scene.exports) {
    const r = await validateFile(file);
    checks.expect(r.errors === 0 && r.warnings === 0, `${file}: 0 errors, 0 warnings`,
      describeReport(r));
  }
}

// The demo's glb with its JSON chunk's length one byte short.
const damaged = path.join(workDir, 'damaged.glb');
const bytes = Buffer.from(fs.readFileSync(scenes[0].glb));
bytes.writeUInt32LE(bytes.readUInt32LE(12) - 1, 12);
fs.writeFileSync(damaged, bytes);
const r = await validateFile(damaged);
checks.expect(r.errors > 0, 'a damaged glb fails validation', describeReport(r));
checks.exit();
