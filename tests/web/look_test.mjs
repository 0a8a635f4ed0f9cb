// The page against `orrery render`: each prepared frame of the scenes in one group (the
// argument: demo, wireframe, soft_spot or course) opened from file:// at its time, paused, at
// its size, and its canvas scored against the reference frame (block score for lit scenes,
// line F1 for wireframe ones, MIN_SCORE each). Also: no request leaves the page, no console
// error, and orreryReady set. Skips a group with no scenes (the course's without ../shared).
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { canvasShot, launchBrowser, openPage, waitReady } from './browser_page.mjs';
import { Checks } from './checks.mjs';
import { requireBrowserSetup, skip, workDir } from './environment.mjs';
import { frameFragment, preparedScenes } from './scenes.mjs';
import { compareImages, describeScores, frameScore, MIN_SCORE } from './scores.mjs';

requireBrowserSetup();
const group = process.argv[2];
const scenes = preparedScenes(group);
if (scenes.length === 0) skip(`no scenes in group ${group} (the course's need ../shared)`);

const shotsDir = path.join(workDir, 'shots');
fs.mkdirSync(shotsDir, { recursive: true });
const checks = new Checks();
const browser = await launchBrowser();

// One frame: the page opened at it, shot and scored.
async function checkFrame(scene, frame) {
  const what = `${scene.name} t=${frame.t} ${frame.width}x${frame.height}`;
  const url = pathToFileURL(scene.html).href + frameFragment(frame);
  const viewport = { width: frame.width + 64, height: frame.height + 160 };
  const { page, problems } = await openPage(browser, url, viewport);
  try {
    await waitReady(page);
    const shot = path.join(shotsDir, `${path.basename(frame.reference, '.png')}_page.png`);
    await canvasShot(page, shot);
    const scores = compareImages(shot, frame.reference);
    const score = frameScore(scores, scene.kind);
    checks.expect(score >= MIN_SCORE, `${what}: ${scene.kind} score ${score} >= ${MIN_SCORE}`,
      `${describeScores(scores)}; ${shot} against ${frame.reference}`);
    checks.expectNoProblems(problems, what);
  } finally {
    await page.close();
  }
}

for (const scene of scenes)
  for (const frame of scene.frames)
    await checks.attempt(`${scene.name} t=${frame.t}`, () => checkFrame(scene, frame));
await browser.close();
checks.exit();
