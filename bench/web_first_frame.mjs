// The page's load-to-first-frame time in headless Chromium beside `orrery render`'s wall time
// for the same scene, size and time, measured side by side in one run.
//
//   node bench/web_first_frame.mjs --orrery BIN --scene X.orb --page X.html
//        [--size WxH] [--time T] [--runs N] [--json]
//
// The page: navigation start (performance.timeOrigin) to the moment it sets orreryReady,
// recorded inside the page by a MutationObserver installed before its own scripts run, for
// X.html#t=T&paused&size=WxH from file:// at device scale 1, each run a new tab of one browser
// (tests/web/browser_page.mjs' flags: software WebGL). orrery render: the process's wall time,
// start to exit, writing its PNG. Both start with one unmeasured run (binaries, fonts and the
// file into the page cache; Chromium's code cache and shader cache warm, as in a browser that
// is already open); then N runs of each, alternating which goes first. Medians of the N; the
// first, cold, page load is reported apart.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launchBrowser } from '../tests/web/browser_page.mjs';

function parseArgs(argv) {
  const args = { size: '1280x720', time: '8', runs: '5', json: false };
  for (let i = 0; i < argv.length; ++i) {
    const name = argv[i].replace(/^--/, '');
    if (name === 'json') args.json = true;
    else args[name] = argv[++i];
  }
  for (const needed of ['orrery', 'scene', 'page'])
    if (!args[needed]) {
      console.error(`web_first_frame: error: --${needed} is required`);
      process.exit(2);
    }
  return args;
}

const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

// Milliseconds from navigation start to orreryReady, in a new tab.
async function pageFirstFrameMs(browser, url, width, height) {
  const page = await browser.newPage();
  await page.setViewport({ width: width + 64, height: height + 160, deviceScaleFactor: 1 });
  // Before the page's scripts, <html> does not exist yet: the document itself is watched.
  await page.evaluateOnNewDocument(() => {
    new MutationObserver((_, observer) => {
      if (document.documentElement.dataset.orreryReady !== '1') return;
      window.__orreryReadyAt = performance.now();
      observer.disconnect();
    }).observe(document, {
      subtree: true,
      attributes: true,
      attributeFilter: ['data-orrery-ready'],
    });
  });
  await page.goto(url, { waitUntil: 'load', timeout: 300000 });
  await page.waitForFunction(() => window.__orreryReadyAt !== undefined, {
    timeout: 300000,
    polling: 20,
  });
  const ms = await page.evaluate(() => window.__orreryReadyAt);
  await page.close();
  return ms;
}

// Milliseconds of one `orrery render` process, start to exit.
function renderMs(args, png) {
  const start = process.hrtime.bigint();
  const ran = spawnSync(args.orrery, ['render', args.scene, '--time', args.time, '--size',
    args.size, '-o', png], { encoding: 'utf8' });
  const ms = Number(process.hrtime.bigint() - start) / 1e6;
  if (ran.status !== 0) throw new Error(`orrery render failed (${ran.status}): ${ran.stderr}`);
  return ms;
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const [width, height] = args.size.split('x').map(Number);
  const runs = Number(args.runs);
  const fragment = `#t=${args.time}&paused&size=${args.size}`;
  const url = pathToFileURL(path.resolve(args.page)).href + fragment;
  const png = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'web_first_frame_')), 'f.png');
  const browser = await launchBrowser();
  const pageMs = [], renders = [];
  try {
    const cold = await pageFirstFrameMs(browser, url, width, height);
    renderMs(args, png);
    for (let i = 0; i < runs; ++i) {
      if (i % 2 === 0) renders.push(renderMs(args, png));
      pageMs.push(await pageFirstFrameMs(browser, url, width, height));
      if (i % 2 === 1) renders.push(renderMs(args, png));
    }
    const result = {
      browser: await browser.version(),
      page: path.basename(args.page),
      page_bytes: fs.statSync(args.page).size,
      size: args.size,
      time: Number(args.time),
      runs,
      page_first_frame_ms: { cold, median: median(pageMs), all: pageMs },
      orrery_render_ms: { median: median(renders), all: renders },
    };
    const page = result.page_first_frame_ms.median.toFixed(0);
    const render = result.orrery_render_ms.median.toFixed(0);
    if (args.json) console.log(JSON.stringify(result));
    else
      console.log(
        `${result.page} ${args.size} t=${args.time}, ${result.browser}, medians of ${runs}:\n` +
          `  page, navigation start to first frame: ${page} ms (the first, cold: ` +
          `${cold.toFixed(0)} ms)\n  orrery render, process wall:           ${render} ms`,
      );
  } finally {
    await browser.close();
    fs.rmSync(path.dirname(png), { recursive: true, force: true });
  }
}

await main();
