// Runs web.test.js with node --test; exits 77 (skipped) when the server binary, Chromium or the npm
// packages (playwright-core, three) are missing. usage: node run.js SERVER_BINARY ARTIFACTS_DIR
'use strict';
const { spawnSync } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const { CHROMIUM } = require('./browser.js');

const source = path.resolve(__dirname, '..', '..');
const [server = path.join(source, 'build', 'bin', 'viewpoint-server'), artifacts = path.join(source, 'build', 'e2e-artifacts')] =
  process.argv.slice(2);
const modules = path.join(source, 'client', 'web', 'node_modules');
const missing = [
  [server, 'the server binary'],
  [CHROMIUM, 'Chromium'],
  [path.join(modules, 'playwright-core', 'package.json'), 'playwright-core (npm ci in client/web)'],
  [path.join(modules, 'three', 'package.json'), 'three (npm ci in client/web)'],
].filter(([file]) => !fs.existsSync(file));
if (missing.length) {
  console.log(`skipping the web end-to-end test: missing ${missing.map(([file, what]) => `${what} (${file})`).join(', ')}`);
  process.exit(77);
}
const run = spawnSync(process.execPath, ['--test', '--test-reporter=spec', path.join(__dirname, 'web.test.js')], {
  stdio: 'inherit',
  env: { ...process.env, VP_SERVER_BIN: server, VP_ARTIFACTS: artifacts, VP_SOURCE_DIR: source },
});
process.exit(run.status === null ? 1 : run.status);
