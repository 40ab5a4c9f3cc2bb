// Launches Debian's Chromium through playwright-core (never a downloaded browser), headless, with a
// fresh profile, WebGL through SwiftShader.
'use strict';
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

const CHROMIUM = process.env.VP_CHROMIUM || '/usr/bin/chromium';

function load_playwright(modules_dir) {
  return require(path.join(modules_dir, 'playwright-core'));
}

async function launch_chromium(modules_dir) {
  const { chromium } = load_playwright(modules_dir);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'vp-e2e-profile-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1280, height: 860 },
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run',
      '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ],
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

module.exports = { CHROMIUM, launch_chromium };
