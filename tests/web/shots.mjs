// Where the browser tests keep their screenshots (ORRERY_WEB_WORK/shots, for a person to look
// at after a failure), and whether two of them show the same picture.
import fs from 'node:fs';
import path from 'node:path';

import { workDir } from './environment.mjs';
import { compareImages, describeScores } from './scores.mjs';

export const shotsDir = path.join(workDir, 'shots');

export function shotFile(name) {
  fs.mkdirSync(shotsDir, { recursive: true });
  return path.join(shotsDir, `${name}.png`);
}

// The same picture: no 8×8 block differs (the scores are rounded to 4 decimals, so a stray
// pixel off by one still counts as the same) and the silhouettes match.
export function samePicture(a, b) {
  const scores = compareImages(shotFile(a), shotFile(b));
  const same = scores.block_error === 0 && scores.silhouette.f1 === 1;
  return { same, detail: `${describeScores(scores)}; ${shotFile(a)} against ${shotFile(b)}` };
}
