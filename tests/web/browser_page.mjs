// Headless Chromium for the browser tests: one browser per test file, a page per scene, every
// request and console message watched.
//
// A page passes the watch when it asks for nothing but its own document and the data: and
// blob: URLs it makes itself, logs no console error and throws no uncaught error.
import { chromiumPath, webModule } from './environment.mjs';

// Software WebGL (SwiftShader) with no GPU and no display; nothing of Chromium's own phones home.
// puppeteer-core is loaded here, not on import, so that a test can skip before without it.
export async function launchBrowser() {
  const puppeteer = await webModule('puppeteer-core');
  return puppeteer.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [
      '--no-sandbox',
      '--use-angle=swiftshader',
      '--enable-unsafe-swiftshader',
      '--disable-background-networking',
      '--disable-component-update',
      '--no-first-run',
      '--disable-sync',
    ],
  });
}

const withoutFragment = (url) => url.split('#')[0];

// Loads on a slow machine (two cores, software WebGL) take seconds; this only bounds a hang,
// short enough that the course's six scenes stay inside ctest's 600 s when every one hangs.
export const READY_TIMEOUT_MS = 60000;

// Opens `url` in a new page of `browser` with a viewport of `viewport` CSS px at device scale 1.
// Returns the page and `problems`, which collects every request the page should not make and
// every console error or uncaught exception, each as one line.
export async function openPage(browser, url, viewport = { width: 1024, height: 768 }) {
  const page = await browser.newPage();
  await page.setViewport({ ...viewport, deviceScaleFactor: 1 });
  const problems = [];
  const own = withoutFragment(url);
  page.on('request', (request) => {
    const requested = request.url();
    if (requested.startsWith('data:') || requested.startsWith('blob:')) return;
    if (withoutFragment(requested) === own) return;
    problems.push(`request: ${request.method()} ${requested}`);
  });
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  await page.goto(url, { waitUntil: 'load', timeout: READY_TIMEOUT_MS });
  return { page, problems };
}

// Waits for the page's first frame (its orreryReady flag).
export async function waitReady(page) {
  await page.waitForFunction(() => document.documentElement.dataset.orreryReady === '1', {
    timeout: READY_TIMEOUT_MS,
    polling: 50,
  });
}

export async function framesDrawn(page) {
  return page.evaluate(() => Number(document.documentElement.dataset.orreryFrames || 0));
}

// Waits until the page has drawn `count` more frames than `since`.
export async function waitFrames(page, since, count = 1) {
  await page.waitForFunction(
    (target) => Number(document.documentElement.dataset.orreryFrames || 0) >= target,
    { timeout: READY_TIMEOUT_MS, polling: 20 },
    since + count,
  );
}

// The canvas as drawn: a PNG of the #orrery-canvas element, written to `path` when given.
export async function canvasShot(page, path) {
  const canvas = await page.$('#orrery-canvas');
  if (!canvas) throw new Error(`${page.url()}: no #orrery-canvas`);
  return canvas.screenshot(path ? { path, type: 'png' } : { type: 'png' });
}

// Waits for `count` more frames than `since` where the page goes on drawing, and for at most
// `settleMs` where it may not (a paused page may stop its loop): never fails.
export async function settle(page, since, count = 2, settleMs = 3000) {
  await page
    .waitForFunction(
      (target) => Number(document.documentElement.dataset.orreryFrames || 0) >= target,
      { timeout: settleMs, polling: 20 },
      since + count,
    )
    .catch(() => {});
}
