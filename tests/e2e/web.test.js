// End to end through the web client in headless Chromium: upload meshes through the page, wait for
// ingestion, find them in the library, view one (the WebGL canvas must show the mesh), colour it by
// saliency, search by a stored model and by an uploaded mesh (a model is its own nearest neighbour),
// and open a dissimilarity report. Screenshots go to VP_ARTIFACTS.
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const { spawnSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { launch_chromium } = require('./browser.js');
const { start_server } = require('./server_process.js');

const SOURCE = process.env.VP_SOURCE_DIR || path.resolve(__dirname, '..', '..');
const SERVER_BIN = process.env.VP_SERVER_BIN || path.join(SOURCE, 'build', 'bin', 'viewpoint-server');
const ARTIFACTS = process.env.VP_ARTIFACTS || path.join(SOURCE, 'build', 'e2e-artifacts');
const WEB_ROOT = path.join(SOURCE, 'client', 'web');
const MODULES = path.join(WEB_ROOT, 'node_modules');
const INGEST_TIMEOUT_MS = 240000;

/// Meshes to upload: the npm bunny and teapot as OBJ, an OFF cube, and two files that must be refused.
function make_meshes() {
  const directory = fs.mkdtempSync(path.join(os.tmpdir(), 'vp-e2e-meshes-'));
  const convert = spawnSync(process.execPath, [path.join(SOURCE, 'tests', 'support', 'npm_mesh_to_obj.js'), MODULES, directory]);
  assert.equal(convert.status, 0, String(convert.stderr));
  const cube = ['OFF', '8 6 0', '-1 -1 -1', '1 -1 -1', '1 1 -1', '-1 1 -1', '-1 -1 1', '1 -1 1', '1 1 1', '-1 1 1',
    '4 0 3 2 1', '4 4 5 6 7', '4 0 1 5 4', '4 2 3 7 6', '4 1 2 6 5', '4 0 4 7 3'].join('\n');
  fs.writeFileSync(path.join(directory, 'cube.off'), cube + '\n');
  fs.writeFileSync(path.join(directory, 'notes.txt'), 'not a mesh\n');
  fs.writeFileSync(path.join(directory, 'broken.obj'), 'v 0 0 0\nv 1 0 0\nf 1 2 9\n');
  return directory;
}

/// Fraction of the viewer canvas's pixels that differ from its background, and how many distinct
/// (quantized) colours it shows, read back from the WebGL drawing buffer.
async function canvas_statistics(page) {
  return page.evaluate(() => {
    const canvas = document.querySelector('#viewer canvas');
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    const background = [data[0], data[1], data[2]];
    let differing = 0;
    const colours = new Set();
    let saturated = 0;
    let brightness = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - background[0]) + Math.abs(g - background[1]) + Math.abs(b - background[2]) > 24) {
        differing += 1;
        brightness += (r + g + b) / 3;
        colours.add(`${r >> 4},${g >> 4},${b >> 4}`);
        if (Math.max(r, g, b) - Math.min(r, g, b) > 25) saturated += 1;
      }
    }
    const pixels = data.length / 4;
    const covered_pixels = Math.max(differing, 1);
    return { covered: differing / pixels, colours: colours.size, saturated: saturated / covered_pixels,
      brightness: brightness / covered_pixels, background };
  });
}

/// Waits until the viewer has drawn the frames requested so far (it renders on animation frames).
async function next_frames(page) {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

async function shoot(page, name) {
  await page.screenshot({ path: path.join(ARTIFACTS, `${name}.png`), fullPage: true });
}

test('the web client drives the server end to end', { timeout: 600000 }, async (t) => {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const meshes = make_meshes();
  const server = await start_server({ binary: SERVER_BIN, web_root: WEB_ROOT });
  const browser = await launch_chromium(MODULES);
  t.after(async () => {
    await browser.close();
    await server.stop();
    fs.rmSync(meshes, { recursive: true, force: true });
  });
  const page = browser.context.pages()[0] || (await browser.context.newPage());
  const page_errors = [];
  page.on('pageerror', (err) => page_errors.push(err.message));
  const base = server.base_url;
  const api = async (url) => {
    const response = await fetch(base + url);
    assert.ok(response.ok, `${url}: ${response.status}`);
    return response;
  };

  await t.test('library: uploads with progress, rejections explained', async () => {
    await page.goto(`${base}/#/library`);
    await page.locator('#drop-zone').waitFor();
    await page.setInputFiles('#upload-input', ['bunny.obj', 'teapot.obj', 'cube.off', 'notes.txt', 'broken.obj']
      .map((name) => path.join(meshes, name)));
    const row = (name) => page.locator(`#uploads li[data-file="${name}"]`);
    // The client refuses a file that is no mesh before sending it.
    await assert.doesNotReject(row('notes.txt').locator('.upload-status', { hasText: 'not a mesh file' }).waitFor());
    for (const name of ['bunny.obj', 'teapot.obj', 'cube.off']) {
      await row(name).and(page.locator('.upload-done')).waitFor({ timeout: INGEST_TIMEOUT_MS });
    }
    // The server refuses the broken OBJ (a face with an index out of range) and the page says why.
    const broken = row('broken.obj').and(page.locator('.upload-rejected'));
    await broken.waitFor({ timeout: INGEST_TIMEOUT_MS });
    const reason = await broken.locator('.upload-status').innerText();
    assert.match(reason, /^Rejected: .{10,}/);
    await shoot(page, '01-library-uploaded');

    await page.locator('#library-grid li[data-name="bunny"]').waitFor();
    assert.equal(await page.locator('#library-grid li').count(), 3);
    const triangles = await page.locator('#library-grid li[data-name="bunny"] .triangles').innerText();
    assert.equal(triangles.replace(/,/g, ''), '3674');
    const thumbnail = page.locator('#library-grid li[data-name="bunny"] img.thumbnail');
    await page.waitForFunction((img) => img.complete && img.naturalWidth > 0, await thumbnail.elementHandle());

    await page.fill('#library-filter', 'bun');
    assert.equal(await page.locator('#library-grid li').count(), 1);
    await page.fill('#library-filter', 'no such model');
    assert.equal(await page.locator('#library-grid li').count(), 0);
    assert.match(await page.locator('.empty').innerText(), /No model name contains/);
    await page.fill('#library-filter', '');
  });

  const models = await (await api('/api/models')).json();
  const list = Array.isArray(models) ? models : models.models;
  const bunny = list.find((m) => m.name === 'bunny');
  const cube = list.find((m) => m.name === 'cube');
  assert.ok(bunny && cube, 'bunny and cube are stored');

  await t.test('the viewer draws the mesh the server analysed, in every format, so per-vertex values line up', async () => {
    // In the page: the bunny as the server analysed it (/geometry) is written as binary PLY, binary
    // STL (a triangle soup), GLB and OFF, each is uploaded, and the viewer's reading of each one's
    // /geometry must give the same vertices in the same order, as many as the server reports, while
    // the server's saliency of each is the OBJ's, vertex for vertex.
    const report = await page.evaluate(async (obj_id) => {
      const { parse_analysed_mesh } = await import('/js/analysed_mesh.js');
      const { wait_for_job } = await import('/js/api.js');
      const { PLYExporter } = await import('/vendor/three/examples/jsm/exporters/PLYExporter.js');
      const { STLExporter } = await import('/vendor/three/examples/jsm/exporters/STLExporter.js');
      const { GLTFExporter } = await import('/vendor/three/examples/jsm/exporters/GLTFExporter.js');
      const THREE = await import('three');
      const get = async (url, as = 'json') => {
        const response = await fetch(url);
        if (!response.ok) throw new Error(`${url}: ${response.status} ${await response.text()}`);
        return as === 'json' ? response.json() : response.arrayBuffer();
      };
      const reference = parse_analysed_mesh(await get(`/api/models/${obj_id}/geometry`, 'buffer'));
      const reference_saliency = (await get(`/api/models/${obj_id}/saliency`)).values;
      const mesh = new THREE.Mesh(reference.geometry, new THREE.MeshBasicMaterial());
      const p = reference.geometry.attributes.position.array;
      const index = reference.geometry.index.array;
      const off = ['OFF', `${p.length / 3} ${index.length / 3} 0`];
      for (let v = 0; v < p.length; v += 3) off.push(`${p[v]} ${p[v + 1]} ${p[v + 2]}`);
      for (let t = 0; t < index.length; t += 3) off.push(`3 ${index[t]} ${index[t + 1]} ${index[t + 2]}`);
      const files = {
        ply: await new Promise((resolve) => new PLYExporter().parse(mesh, resolve, { binary: true })),
        stl: new STLExporter().parse(mesh, { binary: true }).buffer,
        glb: await new GLTFExporter().parseAsync(mesh, { binary: true }),
        off: new TextEncoder().encode(off.join('\n') + '\n'),
      };
      const results = {};
      for (const [format, body] of Object.entries(files)) {
        const upload = await fetch(`/api/models?name=bunny-${format}&format=${format}`, { method: 'POST', body });
        const accepted = await upload.json();
        if (!upload.ok) throw new Error(`${format}: ${JSON.stringify(accepted)}`);
        await wait_for_job(accepted.job, () => {});
        const stored = await get(`/api/models/${accepted.id}`);
        const parsed = parse_analysed_mesh(await get(`/api/models/${accepted.id}/geometry`, 'buffer'));
        const saliency = (await get(`/api/models/${accepted.id}/saliency`)).values;
        const q = parsed.geometry.attributes.position.array;
        let same_positions = q.length === p.length;
        for (let i = 0; same_positions && i < p.length; ++i) same_positions = Math.abs(p[i] - q[i]) <= 1e-6 * Math.abs(p[i]) + 1e-9;
        let saliency_gap = saliency.length === reference_saliency.length ? 0 : Infinity;
        for (let i = 0; i < saliency.length && saliency_gap < Infinity; ++i) {
          saliency_gap = Math.max(saliency_gap, Math.abs(saliency[i] - reference_saliency[i]));
        }
        results[format] = { id: accepted.id, server_vertices: stored.mesh.vertices, viewer_vertices: parsed.vertices,
          server_triangles: stored.mesh.triangles, viewer_triangles: parsed.triangles, same_positions, saliency_gap };
      }
      return results;
    }, bunny.id);
    for (const [format, r] of Object.entries(report)) {
      assert.equal(r.viewer_vertices, r.server_vertices, `${format}: vertices`);
      assert.equal(r.viewer_triangles, r.server_triangles, `${format}: triangles`);
      assert.ok(r.same_positions, `${format}: the viewer reads the same vertices in the same order`);
      assert.ok(r.saliency_gap < 1e-6, `${format}: the server's saliency is the OBJ's vertex for vertex (gap ${r.saliency_gap})`);
      await fetch(`${base}/api/models/${r.id}`, { method: 'DELETE' });
    }
  });

  await t.test('model: the viewer shows the mesh and colours it by saliency', async () => {
    await page.click('#library-grid li[data-name="bunny"] a.card-link');
    await page.locator('#viewer[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.equal(await page.locator('h1').innerText(), 'bunny');
    const plain = await canvas_statistics(page);
    assert.ok(plain.covered > 0.02, `the canvas shows the mesh and sphere (covered ${plain.covered})`);
    assert.ok(plain.colours > 8, `the canvas is shaded, not flat (${plain.colours} colours)`);
    await shoot(page, '02-model-plain');

    // Hide the viewpoint sphere so only the mesh's colours count.
    await page.uncheck('#sphere-visible');
    await next_frames(page);
    const mesh_only = await canvas_statistics(page);
    assert.ok(mesh_only.saturated < 0.05, `plain shading is grey (saturated ${mesh_only.saturated})`);
    await page.selectOption('#mesh-colouring', 'saliency');
    await page.locator('#viewer[data-colouring="saliency"]').waitFor();
    await next_frames(page);
    const salient = await canvas_statistics(page);
    assert.equal(await page.locator('#messages .message-error').count(), 0, await page.locator('#messages').innerText());
    assert.ok(salient.saturated > 0.8,
      `saliency colours the mesh (saturated ${mesh_only.saturated} -> ${salient.saturated})`);
    assert.ok(!(await page.locator('#mesh-legend').isHidden()));
    await shoot(page, '03-model-saliency');
    await page.selectOption('#mesh-colouring', 'ao');
    await page.locator('#viewer[data-colouring="ao"]').waitFor();
    await next_frames(page);
    const shaded = await canvas_statistics(page);
    assert.ok(shaded.saturated < 0.05 && shaded.colours > 8, `AO shades the mesh in grey (${shaded.colours} tones)`);
    assert.ok(Math.abs(shaded.brightness - mesh_only.brightness) > 8,
      `AO shading differs from plain shading (brightness ${mesh_only.brightness} -> ${shaded.brightness})`);
    assert.equal(await page.locator('#messages .message-error').count(), 0, await page.locator('#messages').innerText());
    await shoot(page, '03-model-ao');
    await page.check('#sphere-visible');

    // The channel figures and the best-view gallery are there.
    assert.match(await page.locator('#channel-figures').innerText(), /I\(V,O\)\s+\d/);
    const gallery = page.locator('#best-views .gallery-item');
    assert.ok((await gallery.count()) >= 1);

    // Keyboard: look from a viewpoint by number.
    await page.fill('#viewpoint-id', '5');
    await page.press('#viewpoint-id', 'Enter');
    await page.locator('#viewpoint-info', { hasText: 'Viewpoint 5' }).waitFor();
    await page.waitForTimeout(1200);
    await shoot(page, '04-model-viewpoint-5');

    // Clicking a viewpoint marker looks from it: from the home position, the marker nearest the line
    // of sight sits in front of the mesh; project it with the viewer's camera settings and click it.
    await page.click('#reset-view');
    await page.waitForTimeout(1200);
    const target = await page.evaluate(async () => {
      const THREE = await import('three');
      const { HOME_POSITION, FOV_DEGREES } = await import('/js/viewer.js');
      const canvas = document.querySelector('#viewer canvas');
      const rect = canvas.getBoundingClientRect();
      const camera = new THREE.PerspectiveCamera(FOV_DEGREES, rect.width / rect.height, 0.05, 100);
      camera.position.fromArray(HOME_POSITION);
      camera.lookAt(0, 0, 0);
      camera.updateMatrixWorld();
      const id = location.hash.split('/').pop();
      const { positions } = await (await fetch(`/api/models/${id}/descriptor`)).json();
      const direction = camera.position.clone().normalize();
      let front = 0;
      positions.forEach((p, i) => { if (new THREE.Vector3(...p).dot(direction) > new THREE.Vector3(...positions[front]).dot(direction)) front = i; });
      const screen = new THREE.Vector3(...positions[front]).project(camera);
      return { id: front, x: rect.left + ((screen.x + 1) / 2) * rect.width, y: rect.top + ((1 - screen.y) / 2) * rect.height };
    });
    await page.mouse.click(target.x, target.y);
    await page.locator('#viewpoint-info', { hasText: `Viewpoint ${target.id} ` }).waitFor();

    // A best view from the gallery puts the camera there.
    await gallery.first().click();
    await page.locator('#viewpoint-info', { hasText: 'best view #1' }).waitFor();

    // The flight through the best views ends on the last one; Stop interrupts a flight.
    const best_count = await gallery.count();
    await page.click('#tour-best');
    await page.locator('#viewer[data-tour="best-done"]').waitFor({ timeout: 60000 });
    await page.locator('#viewpoint-info', { hasText: `best view #${best_count}` }).waitFor();
    if (best_count > 1) {
      await page.click('#tour-best');
      await page.click('#tour-stop');
      await page.locator('#viewer[data-tour="best-stopped"]').waitFor();
    }
    // The thesis's guided and exploratory tours: the server computes both at ingestion.
    for (const name of ['guided', 'exploratory']) {
      assert.ok(await page.locator(`#tour-${name}`).isEnabled(), `the ${name} tour is offered`);
      await page.click(`#tour-${name}`);
      await page.locator(`#viewer[data-tour="${name}-done"]`).waitFor({ timeout: 120000 });
    }
  });

  await t.test('model: a narrow window stacks the viewer above the analysis', async () => {
    await page.setViewportSize({ width: 420, height: 860 });
    await page.waitForTimeout(300);
    const viewer_box = await page.locator('#viewer').boundingBox();
    const facts_box = await page.locator('#model-facts').boundingBox();
    assert.ok(viewer_box.width <= 420 && facts_box.y > viewer_box.y + viewer_box.height - 1);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.equal(overflow, 0, 'nothing sticks out of a narrow window');
    await shoot(page, '05-model-narrow');
    await page.setViewportSize({ width: 1280, height: 860 });
  });

  await t.test('search: a stored model is first for its own query', async () => {
    await page.goto(`${base}/#/search/${encodeURIComponent(bunny.id)}`);
    const first = page.locator('#search-results tbody tr').first();
    await first.waitFor({ timeout: 60000 });
    assert.equal(await first.getAttribute('data-model-id'), bunny.id);
    await shoot(page, '06-search-stored');

    // An uploaded query mesh (the bunny's own file) also finds the bunny first.
    await page.setInputFiles('#search-file', path.join(meshes, 'bunny.obj'));
    await page.locator('#search-results caption', { hasText: 'bunny.obj' }).waitFor({ timeout: INGEST_TIMEOUT_MS });
    const top = page.locator('#search-results tbody tr').first();
    assert.equal(await top.getAttribute('data-model-id'), bunny.id);
    await shoot(page, '07-search-upload');
    await top.locator('a.result-link').click();
    await page.locator('#viewer[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.equal(await page.locator('h1').innerText(), 'bunny');
  });

  await t.test('reports: the dissimilarity map of all models, with downloads', async () => {
    await page.goto(`${base}/#/reports`);
    await page.locator('#report-models input[type=checkbox]').first().waitFor();
    await page.click('#report-all');
    await page.click('#report-make');
    await page.locator('#heatmap').waitFor({ timeout: 120000 });
    assert.equal(await page.locator('#heatmap rect.heatmap-cell').count(), 9);
    await page.hover('#heatmap rect[data-row="0"][data-col="1"]');
    assert.match(await page.locator('#heatmap-readout').innerText(), /↔ .*= \d/);
    // The keyboard walks the cells too.
    await page.focus('#heatmap rect[data-row="0"][data-col="0"]');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.evaluate(() => document.activeElement.dataset.row + document.activeElement.dataset.col), '11');
    // A model is at distance 0 from itself and the map is symmetric (registration is symmetric).
    const values = await page.locator('#heatmap rect.heatmap-cell').evaluateAll((cells) =>
      cells.map((c) => [Number(c.dataset.row), Number(c.dataset.col), Number(c.getAttribute('aria-label').split('= ').pop())]));
    const at = (i, j) => values.find(([r, c]) => r === i && c === j)[2];
    for (let i = 0; i < 3; ++i) {
      assert.ok(Math.abs(at(i, i)) < 1e-9, `D(${i},${i}) = ${at(i, i)}`);
      for (let j = 0; j < 3; ++j) assert.ok(Math.abs(at(i, j) - at(j, i)) <= 1e-3 * Math.max(at(i, j), 1e-9) + 1e-9);
    }
    await page.selectOption('#report-measure', 'd_vmi');
    await page.locator('#heatmap').waitFor();
    await shoot(page, '08-report');
    const signatures = { png: (b) => b.subarray(1, 4).toString() === 'PNG', svg: (b) => b.toString().includes('<svg'),
      csv: (b) => b.toString().startsWith('model,') && b.toString().trim().split('\n').length === 4, html: (b) => b.toString().includes('<table') };
    for (const [format, looks_right] of Object.entries(signatures)) {
      const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#report-downloads [data-format="${format}"]`)]);
      const file = await download.path();
      const bytes = fs.readFileSync(file);
      assert.ok(looks_right(bytes), `${format} download: ${bytes.subarray(0, 40).toString()}`);
      fs.copyFileSync(file, path.join(ARTIFACTS, `report-d_vmi.${format}`));
    }
  });

  await t.test('server errors reach the user', async () => {
    await page.goto(`${base}/#/model/0123456789abcdef`);
    await page.locator('#messages .message-error', { hasText: 'no model 0123456789abcdef' }).waitFor();
    await shoot(page, '10-error-message');
  });

  await t.test('library: files dropped on the page are uploaded', async () => {
    await page.goto(`${base}/#/library`);
    await page.locator('#drop-zone').waitFor();
    const tetrahedron = 'OFF\n4 4 0\n1 1 1\n-1 -1 1\n-1 1 -1\n1 -1 -1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n';
    const transfer = await page.evaluateHandle((text) => {
      const data = new DataTransfer();
      data.items.add(new File([text], 'tetrahedron.off'));
      return data;
    }, tetrahedron);
    await page.dispatchEvent('#drop-zone', 'drop', { dataTransfer: transfer });
    await page.locator('#uploads li[data-file="tetrahedron.off"].upload-done').waitFor({ timeout: INGEST_TIMEOUT_MS });
    await page.locator('#library-grid li[data-name="tetrahedron"]').waitFor();
  });

  await t.test('library: delete asks once more, then removes the model', async () => {
    await page.goto(`${base}/#/library`);
    const card = page.locator('#library-grid li[data-name="cube"]');
    await card.waitFor();
    await card.locator('button').click();
    await card.locator('button', { hasText: 'Confirm delete' }).click();
    await card.waitFor({ state: 'detached' });
    const gone = await fetch(`${base}/api/models/${encodeURIComponent(cube.id)}`);
    assert.equal(gone.status, 404);
    await shoot(page, '09-library-after-delete');
  });

  assert.deepEqual(page_errors, []);
});
