// The page from a static web server (node's http on 127.0.0.1) works as from file://: it
// loads, draws the frame `orrery render` draws (MIN_SCORE), and asks the server for nothing
// but itself.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

import { canvasShot, launchBrowser, openPage, waitReady } from './browser_page.mjs';
import { Checks } from './checks.mjs';
import { requireBrowserSetup } from './environment.mjs';
import { frameFragment, preparedScenes, scenesDir } from './scenes.mjs';
import { compareImages, describeScores, frameScore, MIN_SCORE } from './scores.mjs';
import { shotFile } from './shots.mjs';

requireBrowserSetup();

// Serves the prepared scenes' files as a static server does; `requests` lists every path asked.
function startServer(requests) {
  const types = { '.html': 'text/html; charset=utf-8', '.glb': 'model/gltf-binary' };
  const server = http.createServer((request, response) => {
    const name = decodeURIComponent(new URL(request.url, 'http://x').pathname).slice(1);
    requests.push(name);
    const file = path.join(scenesDir, path.basename(name));
    if (!name || !fs.existsSync(file)) {
      response.writeHead(404).end();
      return;
    }
    const type = types[path.extname(file)] || 'application/octet-stream';
    response.writeHead(200, { 'Content-Type': type }).end(fs.readFileSync(file));
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

const checks = new Checks();
const requests = [];
const server = await startServer(requests);
const origin = `http://127.0.0.1:${server.address().port}`;
const browser = await launchBrowser();

async function checkServed(scene, frame) {
  const what = `${scene.name} served, t=${frame.t}`;
  const page_name = path.basename(scene.html);
  requests.length = 0;
  const url = `${origin}/${page_name}${frameFragment(frame)}`;
  const { page, problems } = await openPage(browser, url);
  await waitReady(page);
  const shot = shotFile(`served_${scene.name}_t${frame.t}`);
  await canvasShot(page, shot);
  const scores = compareImages(shot, frame.reference);
  const score = frameScore(scores, scene.kind);
  checks.expect(score >= MIN_SCORE, `${what}: ${scene.kind} score ${score} >= ${MIN_SCORE}`,
    describeScores(scores));
  checks.expectNoProblems(problems, what);
  checks.expect(requests.length === 1 && requests[0] === page_name,
    `${what}: the server was asked for the page alone`, requests.join(', '));
  await page.close();
}

for (const scene of [...preparedScenes('demo'), ...preparedScenes('wireframe')]) {
  const frame = scene.frames[scene.frames.length - 1];
  await checks.attempt(`${scene.name} served`, () => checkServed(scene, frame));
}
await browser.close();
server.close();
checks.exit();
