// The page's controls change the picture as they should: the time slider (and the frame it
// shows scores against `orrery render` at that time), the fragment and a hashchange give the
// same picture as the slider, the play button pauses (two frames after it are identical) and
// resumes (the picture moves again), C then a drag moves the camera and R brings back the
// scene's own frame, and on a touch screen one finger and a pinch move the camera.
import { pathToFileURL } from 'node:url';

import { canvasShot, framesDrawn, launchBrowser, openPage, settle, waitReady } from
  './browser_page.mjs';
import { Checks } from './checks.mjs';
import { requireBrowserSetup } from './environment.mjs';
import { preparedScenes } from './scenes.mjs';
import { compareImages, describeScores, MIN_SCORE } from './scores.mjs';
import { samePicture, shotFile } from './shots.mjs';

requireBrowserSetup();
const checks = new Checks();
const browser = await launchBrowser();
const [demo] = preparedScenes('demo');
const [wire] = preparedScenes('wireframe');

// Opens `scene`'s page with `fragment`, waits for its first frame and returns the page.
async function open(scene, fragment, what, viewport = undefined) {
  const url = pathToFileURL(scene.html).href + fragment;
  const { page, problems } = await openPage(browser, url, viewport);
  await waitReady(page);
  return { page, problems, what };
}

// A shot once the page has drawn after whatever was just done to it.
async function shotAfterChange(page, name) {
  await settle(page, await framesDrawn(page));
  return canvasShot(page, shotFile(name));
}

// Shots until one differs from `before`, a bounded number of them: the picture moves when the
// scene plays, whatever the frame rate.
async function changesWhilePlaying(page, before, name) {
  for (let i = 0; i < 40; ++i) {
    const after = await shotAfterChange(page, name);
    if (!after.equals(before)) return true;
  }
  return false;
}

async function setSlider(page, seconds) {
  await page.$eval('#orrery-time', (slider, value) => {
    slider.value = value;
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    slider.dispatchEvent(new Event('change', { bubbles: true }));
  }, String(seconds));
}

// The slider from 0 to 8 on the paused demo: the picture changes to orrery render's at 8 s,
// and the page opened at #t=8 shows the same; a hashchange to 30 s shows orrery render's 30 s.
async function sliderAndFragment() {
  const size = `${demo.frames[0].width}x${demo.frames[0].height}`;
  const at = (t) => demo.frames.find((f) => f.t === t).reference;
  const slid = await open(demo, `#t=0&paused&size=${size}`, 'demo slider');
  const before = await shotAfterChange(slid.page, 'slider_t0');
  await setSlider(slid.page, 8);
  const after = await shotAfterChange(slid.page, 'slider_t8');
  checks.expect(!after.equals(before), 'the time slider from 0 to 8 s changes the picture');
  const scores = compareImages(shotFile('slider_t8'), at(8));
  checks.expect(scores.block_score >= MIN_SCORE, 'the slider at 8 s scores against orrery ' +
    `render --time 8: ${scores.block_score} >= ${MIN_SCORE}`, describeScores(scores));

  const linked = await open(demo, `#t=8&paused&size=${size}`, 'demo #t=8');
  await shotAfterChange(linked.page, 'fragment_t8');
  const same = samePicture('fragment_t8', 'slider_t8');
  checks.expect(same.same, '#t=8&paused draws the picture the slider at 8 s does', same.detail);

  await linked.page.evaluate((hash) => { location.hash = hash; }, `#t=30&paused&size=${size}`);
  await shotAfterChange(linked.page, 'hashchange_t30');
  const moved = compareImages(shotFile('hashchange_t30'), at(30));
  checks.expect(moved.block_score >= MIN_SCORE, 'a hashchange to #t=30 scores against orrery ' +
    `render --time 30: ${moved.block_score} >= ${MIN_SCORE}`, describeScores(moved));
  for (const p of [slid, linked]) {
    checks.expectNoProblems(p.problems, p.what);
    await p.page.close();
  }
}

// The playing wireframe scene: it moves, the play button pauses it (two frames alike) and
// resumes it (it moves again).
async function playAndPause() {
  const size = `${wire.frames[0].width}x${wire.frames[0].height}`;
  const playing = await open(wire, `#size=${size}`, 'wireframe playing');
  const { page } = playing;
  const first = await shotAfterChange(page, 'playing');
  checks.expect(await changesWhilePlaying(page, first, 'playing'), 'the scene plays on load');
  await page.click('#orrery-play');
  await shotAfterChange(page, 'paused_1');
  await shotAfterChange(page, 'paused_2');
  const same = samePicture('paused_1', 'paused_2');
  checks.expect(same.same, '#orrery-play pauses: two frames after it are identical', same.detail);
  await page.click('#orrery-play');
  const paused = await canvasShot(page);
  checks.expect(await changesWhilePlaying(page, paused, 'resumed'),
    '#orrery-play again resumes: the picture moves');
  checks.expectNoProblems(playing.problems, playing.what);
  await page.close();
}

// A drag across the canvas from its centre, in steps as a hand moves.
async function drag(page, dx, dy) {
  const box = await (await page.$('#orrery-canvas')).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
}

// The paused wireframe scene: C switches from the scene's camera, a drag then moves it, and R
// brings back the scene's own frame, pixel for pixel.
async function cameraSwitch() {
  const size = `${wire.frames[1].width}x${wire.frames[1].height}`;
  const paused = await open(wire, `#t=${wire.frames[1].t}&paused&size=${size}`, 'camera');
  const { page } = paused;
  await shotAfterChange(page, 'camera_scene');
  await page.keyboard.press('KeyC');
  const switched = await shotAfterChange(page, 'camera_switched');
  await drag(page, 120, 40);
  const dragged = await shotAfterChange(page, 'camera_dragged');
  checks.expect(!dragged.equals(switched), 'C then a drag across the canvas moves the camera');
  await page.keyboard.press('KeyR');
  await shotAfterChange(page, 'camera_reset');
  const same = samePicture('camera_reset', 'camera_scene');
  checks.expect(same.same, "R brings back the scene's camera: the first frame again", same.detail);
  checks.expectNoProblems(paused.problems, paused.what);
  await page.close();
}

// Touch points moved from `from` to `to` (one [x, y] per finger) in steps, as a hand moves.
async function touchMove(cdp, from, to) {
  const at = (k) => from.map(([x, y], i) => ({
    x: x + ((to[i][0] - x) * k) / 8, y: y + ((to[i][1] - y) * k) / 8, id: i }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let k = 1; k <= 8; ++k)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(k) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

// On a phone-sized touch screen: one finger across the canvas turns the camera, and a pinch
// then zooms it: each changes the picture.
async function touch() {
  const viewport = { width: 400, height: 700, hasTouch: true, isMobile: true };
  const opened = await open(wire, `#t=${wire.frames[1].t}&paused&size=360x300`, 'touch', viewport);
  const { page } = opened;
  const box = await (await page.$('#orrery-canvas')).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  const cdp = await page.createCDPSession();
  const before = await shotAfterChange(page, 'touch_before');
  await touchMove(cdp, [[x, y]], [[x + 80, y + 20]]);
  const turned = await shotAfterChange(page, 'touch_turned');
  checks.expect(!turned.equals(before), 'one finger across the canvas turns the camera');
  await touchMove(cdp, [[x - 30, y], [x + 30, y]], [[x - 90, y], [x + 90, y]]);
  const pinched = await shotAfterChange(page, 'touch_pinched');
  checks.expect(!pinched.equals(turned), 'a pinch zooms the camera');
  checks.expectNoProblems(opened.problems, opened.what);
  await page.close();
}

await checks.attempt('slider and fragment', sliderAndFragment);
await checks.attempt('play and pause', playAndPause);
await checks.attempt('camera switch', cameraSwitch);
await checks.attempt('touch', touch);
await browser.close();
checks.exit();
