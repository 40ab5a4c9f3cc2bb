// Runs every *.test.mjs beside this file with node --test; exits 77 (skipped) when three.js is not
// installed in client/web/node_modules.
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const modules = join(here, '..', '..', 'client', 'web', 'node_modules');
if (!existsSync(join(modules, 'three', 'package.json'))) {
  console.log(`three.js is not installed in ${modules} (run npm ci in client/web): skipping`);
  process.exit(77);
}
const tests = readdirSync(here).filter((name) => name.endsWith('.test.mjs')).map((name) => join(here, name));
const run = spawnSync(process.execPath, ['--test', ...tests], { stdio: 'inherit' });
process.exit(run.status === null ? 1 : run.status);
