// Where the browser tests find things, and how they run Orrery's tools.
//
// Paths come from the environment ctest sets (tests/CMakeLists.txt) and otherwise default to
// the source tree's build/: ORRERY_BIN_DIR (orreryc, orrery, orrery_conformance),
// ORRERY_WEB_WORK (the scenes, pages and frames the tests make), ORRERY_SHARED_DIR (the course
// material, optional), CHROMIUM (the browser). The npm packages are web/'s: an ES module
// resolves bare names from its own folder upwards, and tests/web/ is not under web/, so they are
// required through web/package.json.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

// ctest's SKIP_RETURN_CODE for every web test.
export const SKIP = 77;

const here = path.dirname(fileURLToPath(import.meta.url));
export const sourceDir = path.resolve(here, '../..');
export const webDir = path.join(sourceDir, 'web');
export const binDir = process.env.ORRERY_BIN_DIR || path.join(sourceDir, 'build/bin');
export const workDir = process.env.ORRERY_WEB_WORK || path.join(sourceDir, 'build/tests/web');
export const sharedDir =
  process.env.ORRERY_SHARED_DIR || path.resolve(sourceDir, '../shared');
export const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

// Ends the test as skipped, saying why.
export function skip(why) {
  console.log(`skipping: ${why}`);
  process.exit(SKIP);
}

// Skips unless the browser and web/'s packages are installed (tools/setup installs both).
export function requireBrowserSetup() {
  if (!fs.existsSync(chromiumPath)) skip(`${chromiumPath}: absent (tools/setup installs chromium)`);
  if (!fs.existsSync(path.join(webDir, 'node_modules/.package-lock.json')))
    skip(`${webDir}/node_modules: absent (tools/setup runs npm ci there)`);
}

const webRequire = createRequire(path.join(webDir, 'package.json'));

// An npm package from web/node_modules: its default export (module.exports for CommonJS).
// Imported, not required: puppeteer-core is an ES module, which node 18 (Debian 12's) cannot
// require().
export async function webModule(name) {
  const loaded = await import(pathToFileURL(webRequire.resolve(name)).href);
  return loaded.default ?? loaded;
}

// Runs one of Orrery's binaries; throws with its output when it fails.
export function tool(name, args) {
  try {
    return execFileSync(path.join(binDir, name), args, { encoding: 'utf8', stdio: 'pipe' });
  } catch (e) {
    const output = `${e.stdout}${e.stderr}`;
    throw new Error(`${name} ${args.join(' ')} failed (status ${e.status}):\n${output}`);
  }
}

// The course's phase-4 test scenes, or none when the course material is absent.
export function coursePhase4Scenes() {
  const dir = path.join(sharedDir, 'uminho/2022-23/test_files_phase_4');
  if (!fs.existsSync(dir)) return [];
  return fs
    .readdirSync(dir)
    .filter((f) => f.endsWith('.xml'))
    .sort()
    .map((f) => path.join(dir, f));
}
