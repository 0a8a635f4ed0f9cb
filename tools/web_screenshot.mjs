// The README's picture of the page: a page `orrery export` wrote, opened in headless Chromium
// (tests/web/browser_page.mjs' flags) and shot, canvas and controls, at device scale 1.
//
//   node tools/web_screenshot.mjs PAGE.html OUT.png [--fragment F] [--viewport WxH]
//
// F defaults to t=8&paused&size=800x450 (the demo's 16:9 at 800 px wide), WxH to 800x600.
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchBrowser, openPage, waitReady } from '../tests/web/browser_page.mjs';

const [page_path, out, ...rest] = process.argv.slice(2);
if (!page_path || !out) {
  console.error('web_screenshot: error: usage: web_screenshot.mjs PAGE.html OUT.png ' +
    '[--fragment F] [--viewport WxH]');
  process.exit(2);
}
const option = (name, fallback) => {
  const at = rest.indexOf(name);
  return at >= 0 ? rest[at + 1] : fallback;
};
const [width, height] = option('--viewport', '800x600').split('x').map(Number);
const url = `${pathToFileURL(path.resolve(page_path)).href}#${option('--fragment',
  't=8&paused&size=800x450')}`;

const browser = await launchBrowser();
try {
  const { page, problems } = await openPage(browser, url, { width, height });
  await waitReady(page);
  // Down to the bottom of the canvas or the controls, whichever is lower: no empty page below.
  const bottom = await page.evaluate(() => Math.max(...['#orrery-canvas', '#orrery-ui']
    .map((id) => document.querySelector(id)?.getBoundingClientRect().bottom ?? 0)));
  const clip = { x: 0, y: 0, width, height: Math.min(height, Math.ceil(bottom)) };
  await page.screenshot({ path: out, type: 'png', clip });
  if (problems.length) console.error(`web_screenshot: warning: ${problems.join('; ')}`);
} finally {
  await browser.close();
}
