// The official glTF validator (npm gltf-validator) on .glb files and on the glb a page export
// embeds (<script id="orrery-glb" data-encoding="base64|gzip+base64">). Passing means 0 errors
// and 0 warnings; infos and hints are allowed.
//
// As a command: node tests/web/validate_gltf.mjs FILE_OR_FOLDER... validates each .glb and
// .html (folders: those inside them), prints one line per file and every error and warning
// verbatim, and exits 1 when any file fails (or none was given).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { gunzipSync } from 'node:zlib';

import { webModule } from './environment.mjs';

// The glb bytes inside a page, decoded as its data-encoding says.
export function embeddedGlb(html, file) {
  const match = html.match(/<script\b[^>]*\bid="orrery-glb"[^>]*>([\s\S]*?)<\/script>/);
  if (!match) throw new Error(`${file}: no <script id="orrery-glb">`);
  const encoding = (match[0].match(/\bdata-encoding="([^"]*)"/) || [])[1];
  const bytes = Buffer.from(match[1].trim(), 'base64');
  if (encoding === 'base64') return bytes;
  if (encoding === 'gzip+base64') return gunzipSync(bytes);
  throw new Error(`${file}: <script id="orrery-glb"> has data-encoding "${encoding}"`);
}

// The glb a file holds: the file itself, or the page's embedded one.
export function glbOf(file) {
  if (file.endsWith('.html')) return embeddedGlb(fs.readFileSync(file, 'utf8'), file);
  return fs.readFileSync(file);
}

// The validator's report on one file: { file, errors, warnings, issues } where issues are its
// error and warning messages, each as the validator words it.
export async function validateFile(file) {
  const validator = await webModule('gltf-validator');
  const report = await validator.validateBytes(new Uint8Array(glbOf(file)), {
    maxIssues: 100,
    uri: path.basename(file),
  });
  const issues = report.issues.messages
    .filter((m) => m.severity <= 1)
    .map((m) => {
      const severity = m.severity === 0 ? 'error' : 'warning';
      return `${severity} ${m.code} at ${m.pointer || m.offset}: ${m.message}`;
    });
  return { file, errors: report.issues.numErrors, warnings: report.issues.numWarnings, issues };
}

export function describeReport(r) {
  return `${r.file}: ${r.errors} error(s), ${r.warnings} warning(s)` +
    r.issues.map((i) => `\n    ${i}`).join('');
}

// The .glb and .html files among `paths`, folders searched one level deep.
export function exportFiles(paths) {
  const files = [];
  for (const p of paths) {
    if (!fs.statSync(p).isDirectory()) {
      files.push(p);
      continue;
    }
    for (const name of fs.readdirSync(p).sort())
      if (name.endsWith('.glb') || name.endsWith('.html')) files.push(path.join(p, name));
  }
  return files;
}

async function main(paths) {
  const files = exportFiles(paths);
  if (files.length === 0) {
    console.error('validate_gltf: error: no .glb or .html file given');
    return 1;
  }
  let failed = 0;
  for (const file of files) {
    const r = await validateFile(file).catch((e) => ({ file, errors: 1, warnings: 0,
      issues: [`error: ${e.message}`] }));
    console.log(describeReport(r));
    if (r.errors || r.warnings) ++failed;
  }
  console.log(`${files.length} file(s), ${failed} failed`);
  return failed ? 1 : 0;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === path.resolve(process.argv[1]))
  process.exitCode = await main(process.argv.slice(2));
