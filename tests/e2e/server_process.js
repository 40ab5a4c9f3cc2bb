// Starts viewpoint-server on a free loopback port with a temporary database and small analysis settings,
// and stops it again.
'use strict';
const { spawn } = require('node:child_process');
const fs = require('node:fs');
const net = require('node:net');
const os = require('node:os');
const path = require('node:path');

function free_port() {
  return new Promise((resolve, reject) => {
    const probe = net.createServer();
    probe.unref();
    probe.on('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });
}

async function wait_until_healthy(base_url, child, log, timeout_ms) {
  const deadline = Date.now() + timeout_ms;
  while (Date.now() < deadline) {
    if (child.exitCode !== null) throw new Error(`viewpoint-server exited with ${child.exitCode}:\n${log()}`);
    try {
      const response = await fetch(`${base_url}/healthz`);
      if (response.ok) return;
    } catch (_) {
      // not listening yet
    }
    await new Promise((resolve) => setTimeout(resolve, 150));
  }
  throw new Error(`viewpoint-server did not become healthy in ${timeout_ms} ms:\n${log()}`);
}

/// Starts the server; resolves to {base_url, stop(), log()}.
async function start_server({ binary, web_root, extra_args = [] }) {
  const directory = fs.mkdtempSync(path.join(os.tmpdir(), 'vp-e2e-server-'));
  const port = await free_port();
  const args = [
    '--listen', `127.0.0.1:${port}`,
    '--db', path.join(directory, 'viewpoint.db'),
    '--web-root', web_root,
    '--viewpoints', '42',
    '--resolution', '160x120',
    '--thumbnail-size', '128',
    '--workers', '1',
    '--log-level', 'warn',
    ...extra_args,
  ];
  const child = spawn(binary, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.on('data', (chunk) => { output += chunk; });
  child.stderr.on('data', (chunk) => { output += chunk; });
  const log = () => output.slice(-4000);
  const base_url = `http://127.0.0.1:${port}`;
  try {
    await wait_until_healthy(base_url, child, log, 20000);
  } catch (err) {
    child.kill('SIGKILL');
    fs.rmSync(directory, { recursive: true, force: true });
    throw err;
  }
  return {
    base_url,
    log,
    async stop() {
      if (child.exitCode === null) {
        const exited = new Promise((resolve) => child.once('exit', resolve));
        child.kill('SIGTERM');
        const timer = setTimeout(() => child.kill('SIGKILL'), 5000);
        await exited;
        clearTimeout(timer);
      }
      fs.rmSync(directory, { recursive: true, force: true });
    },
  };
}

module.exports = { start_server };
