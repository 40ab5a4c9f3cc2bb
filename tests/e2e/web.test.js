// End to end through the web client in headless Chromium, as a person uses it: upload a batch of
// meshes through the page (several at once, duplicates and refusals labelled, progress kept across
// pages and a reload), check that thumbnails stand upright, view a model (best view, framed, sphere
// on request, shareable URL, tours with their step, explained colours, up axis), search (k kept, one
// error), compare a match ("why similar"), and read the clustered dissimilarity map with its
// downloads. Screenshots go to VP_ARTIFACTS, at 1280×800 and 800 px wide.
'use strict';
const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const { launch_chromium } = require('./browser.js');
const { start_server } = require('./server_process.js');
const { make_meshes } = require('./meshes.js');
const {
  canvas_statistics, canvas_mask, overlap, row_widths, chair_posture, next_frames, in_viewport,
} = require('./page_probes.js');

const SOURCE = process.env.VP_SOURCE_DIR || path.resolve(__dirname, '..', '..');
const SERVER_BIN = process.env.VP_SERVER_BIN || path.join(SOURCE, 'build', 'bin', 'viewpoint-server');
const ARTIFACTS = process.env.VP_ARTIFACTS || path.join(SOURCE, 'build', 'e2e-artifacts');
const WEB_ROOT = path.join(SOURCE, 'client', 'web');
const MODULES = path.join(WEB_ROOT, 'node_modules');
const INGEST_TIMEOUT_MS = 240000;
const WIDE = { width: 1280, height: 800 };
const NARROW = { width: 800, height: 800 };

async function shoot(page, name, full_page = false) {
  await page.screenshot({ path: path.join(ARTIFACTS, `${name}.png`), fullPage: full_page });
}

/// Rewrites the page's listings of `limit` models into listings of `small` (a library of a few
/// models then spans several); returns what undoes it.
async function shrink_listings(page, limit, small) {
  const pattern = '**/api/models?limit=*';
  await page.route(pattern, async (route) => {
    const url = new URL(route.request().url());
    if (route.request().method() === 'GET' && url.searchParams.get('limit') === String(limit)) {
      url.searchParams.set('limit', String(small));
      await route.continue({ url: url.toString() });
    } else {
      await route.continue();
    }
  });
  return () => page.unroute(pattern);
}

test('the web client drives the server end to end', { timeout: 900000 }, async (t) => {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const meshes = make_meshes(SOURCE, MODULES);
  const server = await start_server({ binary: SERVER_BIN, web_root: WEB_ROOT });
  const browser = await launch_chromium(MODULES);
  t.after(async () => {
    await browser.close();
    await server.stop();
    fs.rmSync(meshes, { recursive: true, force: true });
  });
  const page = browser.context.pages()[0] || (await browser.context.newPage());
  await page.setViewportSize(WIDE);
  const page_errors = [];
  const failed_requests = [];
  page.on('pageerror', (err) => page_errors.push(err.message));
  // The browser logs every 4xx the test provokes on purpose as "Failed to load resource": those are
  // checked where they happen; any other console error counts.
  page.on('console', (message) => {
    if (message.type() === 'error' && !/Failed to load resource/.test(message.text())) page_errors.push(message.text());
  });
  page.on('response', (response) => {
    // 4xx answers the test provokes on purpose are API errors; anything else (a missing file, the
    // favicon) counts.
    if (response.status() >= 400 && !response.url().includes('/api/')) failed_requests.push(`${response.status()} ${response.url()}`);
  });
  const base = server.base_url;
  const api = async (url, options) => {
    const response = await fetch(base + url, options);
    assert.ok(response.ok, `${url}: ${response.status}`);
    return response;
  };
  const file = (name) => path.join(meshes, name);
  const row = (name) => page.locator(`#uploads li[data-file="${name}"]`);
  const stored_models = async () => (await (await api('/api/models')).json());
  const model_named = async (name) => (await stored_models()).find((m) => m.name === name);

  await t.test('the server gives a favicon', async () => {
    const response = await api('/favicon.ico');
    assert.match(response.headers.get('content-type'), /image\/x-icon/);
    const bytes = Buffer.from(await response.arrayBuffer());
    assert.deepEqual([...bytes.subarray(0, 4)], [0, 0, 1, 0], 'an ICO header');
  });

  await t.test('library: a batch of files is queued at once, sent several at a time, and every outcome is labelled', async () => {
    await page.goto(`${base}/#/library`);
    await page.locator('#drop-zone').waitFor();
    // Slow every upload down a little so that the ones sent together are seen together.
    await page.route('**/api/models?*', async (route) => {
      if (route.request().method() === 'POST') await new Promise((resolve) => setTimeout(resolve, 400));
      await route.continue();
    });
    await page.evaluate(async () => {
      const { upload_queue } = await import('/js/upload_queue.js');
      window.most_sending = 0;
      upload_queue.subscribe((queue) => { window.most_sending = Math.max(window.most_sending, queue.sending); });
    });
    const batch = ['bunny.obj', 'teapot.obj', 'cube.off', 'chair.obj', 'chair_z.stl', 'notes.txt', 'broken.obj'];
    await page.setInputFiles('#upload-input', batch.map(file));
    // Every file is listed at once, before any is stored.
    assert.equal(await page.locator('#uploads li').count(), batch.length);
    // The client refuses a file that is no mesh before sending it.
    await row('notes.txt').locator('.upload-status', { hasText: 'Not a mesh file' }).waitFor();
    // Leave the page while the batch is on its way, and come back: the queue is still there.
    await page.locator('#uploads li[data-state="uploading"]').first().waitFor();
    await page.goto(`${base}/#/search`);
    await page.locator('#upload-badge:not([hidden])').waitFor();
    assert.match(await page.locator('#upload-badge').innerText(), /Uploads:/);
    await page.goto(`${base}/#/library`);
    assert.equal(await page.locator('#uploads li').count(), batch.length);
    for (const name of ['bunny.obj', 'teapot.obj', 'cube.off', 'chair.obj', 'chair_z.stl']) {
      await row(name).and(page.locator('[data-state="stored"]')).waitFor({ timeout: INGEST_TIMEOUT_MS });
    }
    await page.unroute('**/api/models?*');
    assert.ok(await page.evaluate(() => window.most_sending) >= 2, 'several uploads were on their way at once');
    // The server refuses the broken OBJ (a face with an index out of range) in plain words, with its code.
    const broken = row('broken.obj').and(page.locator('[data-state="rejected"]'));
    await broken.waitFor({ timeout: INGEST_TIMEOUT_MS });
    const reason = await broken.locator('.upload-status').innerText();
    assert.match(reason, /^Rejected: A face of the file refers to a vertex the file does not have\. \(server code: bad_input\)/);
    assert.equal(await broken.locator('details').count(), 1, 'the server’s own words are one click away');
    // The library lists the new models without a reload.
    await page.locator('#library-grid li[data-name="chair_z"]').waitFor();
    assert.equal(await page.locator('#library-grid li').count(), 5);
    assert.match(await page.locator('#upload-summary').innerText(), /^7 files: 5 stored, 2 rejected\.$/);
    await shoot(page, '01-library-uploaded');

    // The same file again is labelled a duplicate of the stored model.
    await page.setInputFiles('#upload-input', [file('bunny.obj')]);
    await page.locator('#uploads li[data-state="duplicate"]').waitFor({ timeout: INGEST_TIMEOUT_MS });
    assert.match(await page.locator('#uploads li[data-state="duplicate"] .upload-status').innerText(), /Already in the library as “bunny”/);
    assert.match(await page.locator('#upload-summary').innerText(), /Last batch, 1 file: 0 stored, 1 already in the library/);
    assert.equal(await page.locator('#library-grid li').count(), 5, 'a duplicate adds no model');

    // A file still waiting its turn can be taken out of the queue; Clear finished empties it.
    await page.route('**/api/models?*', async (route) => {
      if (route.request().method() === 'POST') await new Promise((resolve) => setTimeout(resolve, 600));
      await route.continue();
    });
    await page.setInputFiles('#upload-input', ['teapot.obj', 'cube.off', 'chair.obj', 'chair_z.stl'].map(file));
    await page.click('#uploads li[data-file="chair_z.stl"][data-state="queued"] .upload-cancel');
    await page.waitForFunction(() => document.querySelector('#upload-summary').dataset.active === '0', null, { timeout: INGEST_TIMEOUT_MS });
    await page.unroute('**/api/models?*');
    assert.match(await page.locator('#upload-summary').innerText(), /Last batch, 3 files: 0 stored, 3 already in the library/);
    await page.click('#uploads-clear');
    assert.equal(await page.locator('#uploads li').count(), 0);

    const triangles = await page.locator('#library-grid li[data-name="bunny"] .triangles').innerText();
    assert.equal(triangles.replace(/,/g, ''), '3674');
    await page.fill('#library-filter', 'bun');
    assert.equal(await page.locator('#library-grid li').count(), 1);
    await page.fill('#library-filter', 'no such model');
    assert.equal(await page.locator('#library-grid li').count(), 0);
    assert.match(await page.locator('.empty').innerText(), /No model name contains/);
    await page.fill('#library-filter', '');
  });

  await t.test('library: files dropped anywhere on the page are uploaded, and a reload keeps following their jobs', async () => {
    await page.goto(`${base}/#/reports`);
    await page.locator('#report-make').waitFor();
    const drop = async (names) => {
      const contents = names.map((name) => [name, fs.readFileSync(file(name), 'utf8')]);
      const transfer = await page.evaluateHandle((files) => {
        const data = new DataTransfer();
        for (const [name, text] of files) data.items.add(new File([text], name));
        return data;
      }, contents);
      // On the page's heading, far from the library's drop zone.
      await page.dispatchEvent('h1', 'dragenter', { dataTransfer: transfer });
      assert.ok(await page.locator('#drop-overlay').isVisible(), 'the page shows where a drop goes');
      await page.dispatchEvent('h1', 'drop', { dataTransfer: transfer });
    };
    await drop(['chair_turned.obj', 'bunny_turned.obj', 'a_model_with_a_rather_long_name_that_used_to_be_cut.off']);
    await page.locator('#upload-badge[data-active]:not([data-active="0"])').waitFor();
    // Reload as soon as the files are sent: their jobs are followed from sessionStorage.
    await page.goto(`${base}/#/library`);
    await page.waitForFunction(() => [...document.querySelectorAll('#uploads li')].filter((li) =>
      ['chair_turned.obj', 'bunny_turned.obj', 'a_model_with_a_rather_long_name_that_used_to_be_cut.off'].includes(li.dataset.file))
      .every((li) => li.dataset.state !== 'queued' && li.dataset.state !== 'uploading'));
    await page.reload();
    await page.locator('#uploads li[data-file="bunny_turned.obj"]').waitFor();
    for (const name of ['chair_turned.obj', 'bunny_turned.obj', 'a_model_with_a_rather_long_name_that_used_to_be_cut.off']) {
      await row(name).and(page.locator('[data-state="stored"]')).waitFor({ timeout: INGEST_TIMEOUT_MS });
    }
    await page.locator('#library-grid li[data-name="bunny_turned"]').waitFor();
    assert.equal(await page.locator('#library-grid li').count(), 8);
  });

  await t.test('library: a library larger than a page comes in pages, and a filter then asks the server', async () => {
    // Pages of 3 instead of the page's 120 (its requests rewritten): the 8 models take three pages.
    const restore = await shrink_listings(page, 120, 3);
    const cards = () => page.evaluate(() => [...document.querySelectorAll('#library-grid li')].map((li) => li.dataset.modelId));
    try {
      await page.goto(`${base}/#/library`);
      await page.reload();
      await page.locator('#library-more:not([hidden])').waitFor();
      assert.equal((await cards()).length, 3);
      assert.equal(await page.locator('#library-count').innerText(), '3+ models');
      for (const shown of [6, 8]) {
        await page.click('#library-more');
        await page.waitForFunction((n) => document.querySelectorAll('#library-grid li').length === n, shown);
      }
      assert.ok(await page.locator('#library-more').isHidden(), 'no more button after the last page');
      assert.equal(await page.locator('#library-count').innerText(), '8 models');
      const every = (await (await api('/api/models')).json()).map((m) => m.id);
      assert.deepEqual(await cards(), every, 'the pages, one after another, are the library oldest first');

      // With only the first page here, a filter finds the names on the server: both turned models
      // were stored last.
      await page.reload();
      await page.locator('#library-more:not([hidden])').waitFor();
      await page.fill('#library-filter', 'TURNED');
      await page.waitForFunction(() => document.querySelectorAll('#library-grid li').length === 2);
      const names = await page.evaluate(() => [...document.querySelectorAll('#library-grid li')].map((li) => li.dataset.name));
      assert.deepEqual(names.sort(), ['bunny_turned', 'chair_turned']);
      assert.equal(await page.locator('#library-count').innerText(), '2 of 3+ models');
      await page.fill('#library-filter', 'no such model');
      await page.locator('.empty:not([hidden])').waitFor();
      assert.match(await page.locator('.empty').innerText(), /No model name contains/);
      await page.fill('#library-filter', '');
    } finally {
      await restore();  // the later tests see pages of 120 again
    }
  });

  await t.test('pickers: beyond a page of models, search and reports list one page and find the rest by name', async () => {
    // Pickers of 3 instead of 500 (their requests rewritten): the 8 models do not fit.
    const restore = await shrink_listings(page, 500, 3);
    const options = () => page.evaluate(() => [...document.querySelectorAll('#search-stored option')].map((o) => o.textContent).filter((t) => !t.startsWith('Choose')));
    const boxes = () => page.evaluate(() => [...document.querySelectorAll('#report-models input[type=checkbox]')].map((b) => [b.parentElement.textContent.trim(), b.checked]));
    try {
      const every = (await (await api('/api/models')).json());
      const turned = every.filter((m) => m.name.endsWith('_turned'));
      assert.equal(turned.length, 2);
      assert.ok(!every.slice(0, 3).some((m) => m.name.endsWith('_turned')), 'the turned models are not on the first page');

      // Search: the first page, a filter that asks the server, a choice from it that searches.
      await page.goto(`${base}/#/search`);
      await page.reload();
      await page.locator('#search-stored-filter').waitFor();
      assert.deepEqual(await options(), every.slice(0, 3).map((m) => m.name));
      await page.fill('#search-stored-filter', 'TURNED');
      await page.waitForFunction(() => [...document.querySelectorAll('#search-stored option')].filter((o) => o.value).length === 2);
      assert.deepEqual((await options()).sort(), ['bunny_turned', 'chair_turned']);
      await shoot(page, '07-search-picker-filter');
      const bunny_turned = turned.find((m) => m.name === 'bunny_turned');
      await page.selectOption('#search-stored', bunny_turned.id);
      await page.locator(`#search-results tbody tr[data-model-id="${bunny_turned.id}"]`).first().waitFor({ timeout: 60000 });
      // A link to a model beyond the first page: it is the choice, and its search runs.
      await page.goto(`${base}/#/search/${encodeURIComponent(bunny_turned.id)}?k=3`);
      await page.reload();
      await page.locator('#search-results[data-k="3"]').waitFor({ timeout: 60000 });
      assert.equal(await page.inputValue('#search-stored'), bunny_turned.id);
      assert.equal(await page.locator('#search-error').count(), 0);

      // Reports: nothing ticked beyond a page; what is ticked stays while the filter looks elsewhere.
      await page.goto(`${base}/#/reports`);
      await page.locator('#report-filter').waitFor();
      await page.locator('#report-models input[type=checkbox]').first().waitFor();
      assert.deepEqual(await boxes(), every.slice(0, 3).map((m) => [m.name, false]));
      await page.locator('#report-models input[type=checkbox]').first().check();
      await page.fill('#report-filter', 'turned');
      await page.locator('#report-models label', { hasText: 'chair_turned' }).waitFor();
      assert.deepEqual(await boxes(), [[every[0].name, true], ...turned.map((m) => [m.name, false])]);
      await shoot(page, '10-report-picker-filter');
      await page.click('#report-all');
      await page.click('#report-make');
      await page.locator('#heatmap').waitFor({ timeout: 120000 });
      assert.equal(await page.locator('#heatmap rect.heatmap-cell').count(), 9);
      // A filter that lists nothing keeps the ticked models; with none ticked it says so.
      await page.fill('#report-filter', 'no such model');
      await page.waitForFunction(() => document.querySelectorAll('#report-models input[type=checkbox]').length === 3 &&
        document.querySelectorAll('#report-models input[type=checkbox]:not(:checked)').length === 0);
      assert.deepEqual(await boxes(), [every[0], ...turned].map((m) => [m.name, true]));
      await page.click('#report-none');
      await page.fill('#report-filter', 'no such model!');
      await page.locator('#report-models .empty', { hasText: 'no such model!' }).waitFor();
      assert.match(await page.locator('#report-models .empty').innerText(), /No model name contains “no such model!”/);
      assert.equal(await page.locator('#report-models input[type=checkbox]').count(), 0);
    } finally {
      await restore();  // the later tests see pickers of 500 again
    }
  });

  await t.test('thumbnails stand on the format’s up axis, or on ?up=, and a change of axis draws them again', async () => {
    // A chair stands when its legs are at the bottom of the picture: the OBJ is +Y up, the STL +Z.
    for (const name of ['chair', 'chair_z', 'chair_turned']) {
      const model = await model_named(name);
      assert.equal(model.up, name === 'chair_z' ? '+Z' : '+Y');
      const posture = chair_posture(await row_widths(page, `/api/models/${model.id}/thumbnail.png`));
      assert.ok(posture.upright, `${name} stands upright in its thumbnail (${JSON.stringify(posture)})`);
    }
    // Uploaded with the wrong axis chosen on the library page, the chair lies on its back; the
    // model page sets it right.
    await page.goto(`${base}/#/library`);
    await page.selectOption('#upload-up', '+Z');
    await page.setInputFiles('#upload-input', [file('chair_wrong_up.obj')]);
    await row('chair_wrong_up.obj').and(page.locator('[data-state="stored"]')).waitFor({ timeout: INGEST_TIMEOUT_MS });
    await page.selectOption('#upload-up', '');
    const wrong = await model_named('chair_wrong_up');
    const accepted = { id: wrong.id };
    assert.equal(wrong.up, '+Z');
    const before = await (await api(`/api/models/${accepted.id}/descriptor`)).json();
    assert.ok(!chair_posture(await row_widths(page, `/api/models/${accepted.id}/thumbnail.png`)).upright, 'with +Z up the chair lies down');
    await page.goto(`${base}/#/model/${accepted.id}`);
    await page.locator('#viewer[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.equal(await page.locator('#up-axis').inputValue(), '+Z');
    await page.selectOption('#up-axis', '+Y');
    await page.locator('#viewer[data-up="+Y"][data-thumbnail="done"]').waitFor({ timeout: 60000 });
    const after = await (await api(`/api/models/${accepted.id}`)).json();
    assert.equal(after.up, '+Y');
    assert.ok(chair_posture(await row_widths(page, `/api/models/${accepted.id}/thumbnail.png`)).upright, 'the thumbnail is drawn again upright');
    const descriptor = await (await api(`/api/models/${accepted.id}/descriptor`)).json();
    assert.deepEqual(descriptor.vmi, before.vmi, 'the axis changes pictures, never descriptors');
    await page.goto(`${base}/#/library`);
    await page.locator(`#library-grid li[data-model-id="${accepted.id}"] img.thumbnail`).waitFor();
    await shoot(page, '02-library-upright', true);
    await page.setViewportSize(NARROW);
    await page.waitForTimeout(300);
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth), 0);
    await shoot(page, '02-library-800px');
    await page.setViewportSize(WIDE);
  });

  const bunny = await model_named('bunny');
  const chair = await model_named('chair');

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

  await t.test('model: opens at the top on the best view, framed, sphere hidden, controls and tours in sight', async () => {
    // From the bottom of a long library page.
    await page.goto(`${base}/#/library`);
    await page.locator('#library-grid li').first().waitFor();
    await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
    await page.click(`#library-grid li[data-model-id="${chair.id}"] a.card-link`);
    await page.locator('#viewer[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.equal(await page.evaluate(() => window.scrollY), 0, 'the model page opens at its top');
    assert.equal(await page.locator('h1').innerText(), 'chair');
    const views = await (await api(`/api/models/${chair.id}/views`)).json();
    assert.ok(Number.isInteger(views.picture_view));
    assert.equal(await page.locator('#viewer').getAttribute('data-viewpoint'), String(views.picture_view));
    assert.match(await page.locator('#viewpoint-info').innerText(), /best view #\d/);
    assert.match(page.url(), new RegExp(`#/model/${chair.id}\\?view=${views.picture_view}$`));
    assert.equal(await page.isChecked('#sphere-visible'), false, 'the viewpoint sphere waits to be asked for');
    await next_frames(page);
    const framed = await canvas_statistics(page);
    assert.ok(framed.saturated < 0.05, `only the grey mesh is drawn (saturated ${framed.saturated})`);
    assert.ok(framed.covered > 0.2, `the model fills the viewer (covered ${framed.covered})`);
    for (const control of ['#mesh-colouring', '#sphere-visible', '#viewpoint-id', '#tour-best', '#tour-guided', '#tour-exploratory', '#tour-stop', '#up-axis']) {
      assert.ok(await in_viewport(page, control), `${control} is visible without scrolling at 1280×800`);
    }
    assert.ok(await in_viewport(page, '#viewer canvas'));
    await shoot(page, '03-model-opened');

    // The colours say what they show and which end is better.
    await page.check('#sphere-visible');
    await page.locator('#sphere-legend:not([hidden])').waitFor();
    assert.match(await page.locator('#sphere-legend').innerText(), /Viewpoint mutual information VMI I\(v,O\)[\s\S]*lower is a better view/);
    await page.waitForTimeout(900);
    const with_sphere = await canvas_statistics(page);
    assert.ok(with_sphere.saturated > framed.saturated + 0.02, 'the coloured viewpoints appear');
    await shoot(page, '04-model-sphere');
    await page.selectOption('#sphere-measure', 'saliency');
    assert.match(await page.locator('#sphere-legend').innerText(), /Viewpoint saliency S\(v\)[\s\S]*higher shows more salient parts/);
    await page.uncheck('#sphere-visible');
    await page.selectOption('#mesh-colouring', 'saliency');
    await page.locator('#viewer[data-colouring="saliency"]').waitFor();
    await next_frames(page);
    const salient = await canvas_statistics(page);
    assert.ok(salient.saturated > 0.8, `saliency colours the mesh (saturated ${salient.saturated})`);
    assert.match(await page.locator('#mesh-legend').innerText(), /Mesh saliency S\(o\)[\s\S]*higher is more salient/);
    await page.selectOption('#mesh-colouring', 'ao');
    await page.locator('#viewer[data-colouring="ao"]').waitFor();
    await next_frames(page);
    const shaded = await canvas_statistics(page);
    assert.ok(shaded.saturated < 0.05 && shaded.colours > 8, `AO shades the mesh in grey (${shaded.colours} tones)`);
    assert.match(await page.locator('#mesh-legend').innerText(), /ambient occlusion[\s\S]*lighter is more open/);
    await page.selectOption('#mesh-colouring', 'pmi');
    await page.locator('#viewer[data-colouring="pmi"]').waitFor();
    assert.match(await page.locator('#mesh-legend').innerText(), /Polygonal mutual information PMI I\(o,V\)/);
    assert.equal(await page.locator('#messages .message-error').count(), 0, await page.locator('#messages').innerText());

    // Every measure has its plain explanation a click away; Escape closes it.
    for (const key of ['pmi', 'I_VO', 'H_O_given_V', 'ratio']) {
      await page.click(`[data-explains="${key}"].info-button >> nth=0`);
      const popover = page.locator(`.popover[data-explains="${key}"]`);
      await popover.waitFor();
      assert.ok((await popover.innerText()).length > 80, `${key} is explained`);
      const box = await popover.boundingBox();
      assert.ok(box.x >= 0 && box.x + box.width <= WIDE.width, `${key}: the explanation fits the window`);
      if (key === 'I_VO') await shoot(page, '05-model-explained');
      await page.keyboard.press('Escape');
      await popover.waitFor({ state: 'detached' });
    }
    await page.selectOption('#mesh-colouring', 'plain');
  });

  await t.test('model: the URL holds the viewpoint, and tours show their step with the viewpoint box kept current', async () => {
    await page.fill('#viewpoint-id', '5');
    await page.press('#viewpoint-id', 'Enter');
    await page.locator('#viewpoint-info', { hasText: 'Viewpoint 5 ' }).waitFor();
    await page.waitForFunction(() => location.hash.endsWith('?view=5'));
    const shared = page.url();
    await page.goto(`${base}/#/library`);
    await page.goto(shared);
    await page.locator('#viewer[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.equal(await page.locator('#viewer').getAttribute('data-viewpoint'), '5', 'the link opens on its viewpoint');
    assert.equal(await page.inputValue('#viewpoint-id'), '5');

    const views = await (await api(`/api/models/${chair.id}/views`)).json();
    const tour = views.tours.guided;
    await page.click('#tour-guided');
    const seen = new Set();
    const deadline = Date.now() + 120000;
    while (Date.now() < deadline) {
      const state = await page.evaluate(() => ({
        status: document.querySelector('#tour-status').textContent,
        step: Number(document.querySelector('#tour-status').dataset.step),
        box: document.querySelector('#viewpoint-id').value,
        info: document.querySelector('#viewpoint-info').textContent,
        tour: document.querySelector('#viewer').dataset.tour,
      }));
      if (state.step > 0) {
        assert.match(state.status, new RegExp(`^Guided tour: step ${state.step} of ${tour.length}`));
        assert.equal(state.box, String(tour[state.step - 1]), `step ${state.step}: the viewpoint box shows the tour's viewpoint`);
        assert.ok(state.info.startsWith(`Viewpoint ${tour[state.step - 1]} `), state.info);
        seen.add(state.step);
        if (seen.size === 2) await shoot(page, '06-model-tour');
      }
      if (state.tour === 'guided-done') break;
      await page.waitForTimeout(150);
    }
    assert.equal(await page.locator('#viewer').getAttribute('data-tour'), 'guided-done');
    assert.ok(seen.size >= Math.min(3, tour.length), `the step was shown as the tour went (${[...seen]})`);
    assert.match(await page.locator('#tour-status').innerText(), new RegExp(`step ${tour.length} of ${tour.length}`));
    assert.ok(page.url().endsWith(`?view=${tour[tour.length - 1]}`), 'the URL follows the tour');
    // The exploratory tour and a stopped flight through the best views.
    await page.click('#tour-exploratory');
    await page.locator('#viewer[data-tour="exploratory-done"]').waitFor({ timeout: 120000 });
    if (views.views.length > 1) {
      await page.click('#tour-best');
      await page.click('#tour-stop');
      await page.locator('#viewer[data-tour="best-stopped"]').waitFor();
      assert.match(await page.locator('#tour-status').innerText(), /\(stopped\)/);
    }
  });

  await t.test('model: at 800 px the controls stay beside the viewer, narrower windows stack them', async () => {
    await page.setViewportSize(NARROW);
    await page.waitForTimeout(400);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.equal(overflow, 0, 'nothing sticks out at 800 px');
    for (const control of ['#mesh-colouring', '#tour-guided', '#tour-best']) {
      assert.ok(await in_viewport(page, control), `${control} is visible without scrolling at 800 px`);
    }
    await shoot(page, '07-model-800px');
    await page.setViewportSize({ width: 420, height: 860 });
    await page.waitForTimeout(300);
    const viewer_box = await page.locator('#viewer').boundingBox();
    const controls_box = await page.locator('#model-controls').boundingBox();
    assert.ok(viewer_box.width <= 420 && controls_box.y > viewer_box.y + viewer_box.height - 1);
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth), 0);
    await shoot(page, '07-model-420px');
    await page.setViewportSize(WIDE);
  });

  await t.test('search: k is honoured and kept, results carry their rotation, an error is shown once', async () => {
    await page.goto(`${base}/#/search/${encodeURIComponent(bunny.id)}?k=3`);
    await page.locator('#search-results tbody tr').first().waitFor({ timeout: 60000 });
    assert.equal(await page.locator('#search-results tbody tr').count(), 3);
    assert.equal(await page.inputValue('#search-k'), '3');
    assert.equal(await page.locator('#search-results tbody tr').first().getAttribute('data-model-id'), bunny.id);
    // A new k re-runs the search and goes into the URL, which a reload keeps.
    await page.fill('#search-k', '2');
    await page.press('#search-k', 'Enter');
    await page.locator('#search-results[data-k="2"]').waitFor();
    assert.ok(page.url().endsWith('?k=2'));
    await page.reload();
    await page.locator('#search-results[data-k="2"]').waitFor({ timeout: 60000 });
    assert.equal(await page.inputValue('#search-k'), '2');
    await page.fill('#search-k', '4');
    await page.press('#search-k', 'Enter');
    await page.locator('#search-results[data-k="4"]').waitFor();
    await shoot(page, '08-search-stored');
    // Choosing another model searches by it at once, with the same k.
    await page.selectOption('#search-stored', chair.id);
    await page.waitForFunction((id) => location.hash === `#/search/${id}?k=4`, chair.id);
    await page.locator(`#search-results tbody tr[data-model-id="${chair.id}"]`).first().waitFor({ timeout: 60000 });
    assert.match(await page.locator('#search-results caption').innerText(), /most similar to chair,/);
    assert.equal(await page.locator('#search-results tbody tr').count(), 4);
    const results = await (await api(`/api/models/${bunny.id}/similar?k=4`)).json();
    for (const r of results) {
      assert.equal(r.rotation.length, 9);
      const m = r.rotation;
      const rows = [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
      for (let i = 0; i < 3; ++i) {
        for (let j = 0; j < 3; ++j) {
          const d = rows[i].reduce((s, v, k) => s + v * rows[j][k], 0);
          assert.ok(Math.abs(d - (i === j ? 1 : 0)) < 1e-6, `${r.name}: the rotation is orthonormal`);
        }
      }
    }

    // An uploaded query mesh (the bunny's own file) finds the bunny first; the stored choice clears.
    await page.setInputFiles('#search-file', file('bunny.obj'));
    await page.locator('#search-results caption', { hasText: 'bunny.obj' }).waitFor({ timeout: INGEST_TIMEOUT_MS });
    assert.equal(await page.locator('#search-results tbody tr').count(), 4);
    assert.equal(await page.locator('#search-results tbody tr').first().getAttribute('data-model-id'), bunny.id);
    assert.equal(await page.inputValue('#search-stored'), '', 'the stored-model choice no longer describes the results');
    assert.ok(page.url().endsWith('#/search'));
    await shoot(page, '09-search-upload');
    // A refused query is explained once, in the results.
    await page.setInputFiles('#search-file', file('broken.obj'));
    await page.locator('#search-error').waitFor({ timeout: 60000 });
    assert.equal(await page.locator('#search-error').count(), 1);
    assert.match(await page.locator('#search-error').innerText(), /^Query failed: A face of the file refers to a vertex the file does not have\. \(server code: bad_input\)$/);
    assert.equal(await page.locator('#messages .message').count(), 0, 'and not a second time in the message area');
    // A model stored while the page is open joins the choice.
    assert.equal(await page.locator('#search-stored option', { hasText: 'cube_again' }).count(), 0);
    await page.evaluate(async (text) => {
      const { upload_queue } = await import('/js/upload_queue.js');
      upload_queue.add([new File([text], 'cube_again.off')]);
    }, fs.readFileSync(file('cube.off'), 'utf8').replace('-1 -1 -1', '-1 -1 -1.5'));
    await page.locator('#search-stored option', { hasText: 'cube_again' }).waitFor({ timeout: INGEST_TIMEOUT_MS, state: 'attached' });
    await page.setViewportSize(NARROW);
    await page.goto(`${base}/#/search/${encodeURIComponent(bunny.id)}?k=4`);
    await page.locator('#search-results tbody tr').first().waitFor({ timeout: 60000 });
    await shoot(page, '09-search-800px');
    await page.setViewportSize(WIDE);
  });

  await t.test('why similar: the match is turned onto the query by the rotation the search found', async () => {
    const turned = await model_named('bunny_turned');
    await page.goto(`${base}/#/search/${encodeURIComponent(bunny.id)}?k=4`);
    const link = page.locator(`#search-results tr[data-model-id="${turned.id}"] a.why-link`);
    await link.click();
    await page.locator('#viewer-match[data-ready="true"]').waitFor({ timeout: 60000 });
    assert.match(await page.locator('h1').innerText(), /Why “bunny_turned” is similar to “bunny”/);
    const comparison = await (await api(`/api/models/${bunny.id}/compare/${turned.id}`)).json();
    const similar = (await (await api(`/api/models/${bunny.id}/similar?k=8`)).json()).find((r) => r.id === turned.id);
    assert.deepEqual(comparison.rotation, similar.rotation, 'the comparison and the search found one rotation');
    assert.ok(Math.abs(comparison.d - similar.d) < 1e-9);
    // The bunny was turned a quarter about Z: the rotation turns it back, (x, y, z) -> (y, -x, z), to
    // within the spacing of the test's coarse sphere (42 viewpoints, about 30° apart).
    const expected = [0, 1, 0, -1, 0, 0, 0, 0, 1];
    const r = comparison.rotation;
    const trace = [0, 1, 2].reduce((sum, i) => sum + [0, 1, 2].reduce((s, k) => s + expected[3 * k + i] * r[3 * k + i], 0), 0);
    const degrees = (Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2))) * 180) / Math.PI;
    assert.ok(degrees < 16, `the rotation is ${degrees.toFixed(1)}° from the quarter turn: ${JSON.stringify(r)}`);
    // Seen from the same viewpoint, the turned match covers the query's silhouette; as stored it does not.
    await next_frames(page);
    const query_mask = await canvas_mask(page, '#viewer-query canvas');
    const turned_overlap = overlap(query_mask, await canvas_mask(page, '#viewer-match canvas'));
    await shoot(page, '10-why-similar', true);
    await page.uncheck('#compare-turn');
    await page.locator('#viewer-match[data-turned="false"]').waitFor();
    await next_frames(page);
    const stored_overlap = overlap(query_mask, await canvas_mask(page, '#viewer-match canvas'));
    assert.ok(turned_overlap > 0.8 && turned_overlap > stored_overlap + 0.1,
      `turned ${turned_overlap.toFixed(3)} against as stored ${stored_overlap.toFixed(3)}`);
    await page.check('#compare-turn');
    // One panel set per sphere the server compares; the difference's size is that sphere's distance.
    assert.deepEqual(await page.locator('#compare-sphere option').evaluateAll((o) => o.map((x) => x.value)), Object.keys(comparison.spheres).sort((a, b) => {
      const w = (n) => comparison.spheres[n].weight;
      const known = (n) => ['vmi', 'saliency'].indexOf(n) >>> 0;  // others after both
      return w(b) - w(a) || known(a) - known(b) || a.localeCompare(b);
    }));
    for (const panel of ['query', 'match', 'difference']) {
      assert.equal(await page.locator(`#sphere-plots [data-panel="${panel}"] .sphere-dot`).count(), comparison.viewpoints.length);
    }
    // The page gives the difference's size and the registration's D_VMI (the same number when
    // the registration compares these samples by this rotation, as the thesis grid does).
    await page.selectOption('#compare-sphere', 'vmi');
    const difference = comparison.spheres.vmi.difference;
    const size = Math.sqrt(difference.reduce((s, v) => s + v * v, 0));
    const sentence = await page.locator('#difference-size').innerText();
    assert.ok(sentence.includes(`‖query − turned match‖ = ${size.toFixed(4)}`), sentence);
    assert.ok(sentence.includes(comparison.d_vmi.toFixed(4)), sentence);
    if (Math.abs(size - comparison.d_vmi) <= 1e-4 * comparison.d_vmi) assert.match(sentence, /is the D_VMI of the registration/);
    // A click on a sphere dot looks from that viewpoint in both viewers.
    await page.click('#sphere-plots [data-panel="difference"] .sphere-dot[data-viewpoint="7"]', { force: true });
    assert.equal(await page.locator('#viewer-query').getAttribute('data-viewpoint'), '7');
    assert.match(await page.locator('#compare-readout').innerText(), /^Viewpoint 7:/);
    await page.selectOption('#compare-sphere', 'saliency');
    assert.match(await page.locator('#sphere-plots [data-panel="query"] .legend').innerText(), /Viewpoint saliency/);
    await page.setViewportSize(NARROW);
    await page.waitForTimeout(400);
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth), 0);
    await shoot(page, '10-why-similar-800px', true);
    await page.setViewportSize(WIDE);
  });

  await t.test('reports: a clustered map, scaled to the pairs, with full labels, downloads and a way into each pair', async () => {
    await page.goto(`${base}/#/reports`);
    await page.locator('#report-models input[type=checkbox]').first().waitFor();
    await page.click('#report-all');
    await page.click('#report-make');
    await page.locator('#heatmap').waitFor({ timeout: 120000 });
    const models = await stored_models();
    const n = models.length;
    assert.equal(await page.locator('#heatmap rect.heatmap-cell').count(), n * n);
    // Full names on both axes, never cut.
    const long_name = 'a_model_with_a_rather_long_name_that_used_to_be_cut';
    assert.equal(await page.locator('#heatmap text.heatmap-label', { hasText: long_name }).count(), 2);
    for (const label of await page.locator('#heatmap text.heatmap-label').evaluateAll((texts) => texts.map((t) => {
      const box = t.getBBox();
      const svg = t.ownerSVGElement.getBoundingClientRect();
      const r = t.getBoundingClientRect();
      return { text: t.textContent, inside: r.left >= svg.left - 1 && r.top >= svg.top - 1 && r.right <= svg.right + 1 && box.width > 0 };
    }))) assert.ok(label.inside, `“${label.text}” lies wholly inside the map`);
    // The colour scale spans the pairs, not the zero diagonal.
    const doc = await (await api(`/api/reports/dissimilarity?ids=${models.map((m) => m.id).join(',')}&format=json`)).json();
    const off_diagonal = doc.d.flatMap((r, i) => r.filter((_, j) => j !== i));
    const figure = page.locator('.heatmap-figure');
    assert.ok(Math.abs(Number(await figure.getAttribute('data-min')) - Math.min(...off_diagonal)) < 1e-9);
    assert.ok(Math.abs(Number(await figure.getAttribute('data-max')) - Math.max(...off_diagonal)) < 1e-9);
    // Clustered: the closest pair sits side by side, and neighbours are closer than in upload order.
    const order = (await figure.getAttribute('data-order')).split(',');
    const at = (a, b) => doc.d[doc.models.findIndex((m) => m.id === a)][doc.models.findIndex((m) => m.id === b)];
    const path_length = (ids) => ids.slice(1).reduce((sum, id, k) => sum + at(ids[k], id), 0);
    const listed = doc.models.map((m) => m.id);
    assert.ok(path_length(order) < path_length(listed), `clustered ${path_length(order)} against listed ${path_length(listed)}`);
    let closest = [0, 1];
    for (let i = 0; i < n; ++i) for (let j = i + 1; j < n; ++j) if (doc.d[i][j] < doc.d[closest[0]][closest[1]]) closest = [i, j];
    const [p, q] = closest.map((i) => order.indexOf(listed[i]));
    assert.equal(Math.abs(p - q), 1, 'the most similar pair is side by side');
    const index_of = new Map(doc.models.map((m, i) => [m.id, i]));
    const cells = await page.locator('#heatmap rect.heatmap-cell').evaluateAll((rects) =>
      rects.map((c) => [Number(c.dataset.row), Number(c.dataset.col), Number(c.getAttribute('aria-label').split('= ').pop())]));
    for (const [i, j, value] of cells) {
      const expected = doc.d[index_of.get(order[i])][index_of.get(order[j])];
      assert.ok(Math.abs(value - expected) <= 1e-4 * Math.max(expected, 1e-9) + 1e-9, `cell ${i},${j}`);
    }
    await page.hover('#heatmap rect[data-row="0"][data-col="1"]');
    assert.match(await page.locator('#heatmap-readout').innerText(), /↔ .*= \d/);
    await page.focus('#heatmap rect[data-row="0"][data-col="0"]');
    await page.keyboard.press('ArrowDown');
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.evaluate(() => document.activeElement.dataset.row + document.activeElement.dataset.col), '11');
    await shoot(page, '11-report', true);
    await page.setViewportSize(NARROW);
    await page.waitForTimeout(300);
    assert.equal(await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth), 0,
      'a wide map scrolls in its own box at 800 px');
    await shoot(page, '11-report-800px');
    await page.setViewportSize(WIDE);

    // Downloads: the map with its title and scale (SVG, PNG), the values (CSV, HTML), the server's report.
    const downloaded = {};
    for (const format of ['png', 'svg', 'csv', 'html', 'server-html']) {
      const [download] = await Promise.all([page.waitForEvent('download'), page.click(`#report-downloads [data-format="${format}"]`)]);
      downloaded[format] = fs.readFileSync(await download.path());
      fs.copyFileSync(await download.path(), path.join(ARTIFACTS, `report-d.${format === 'server-html' ? 'server.html' : format}`));
    }
    assert.equal(downloaded.png.subarray(1, 4).toString(), 'PNG');
    const svg_text = downloaded.svg.toString();
    assert.ok(svg_text.includes('Dissimilarity map: Combined D') && svg_text.includes(long_name) && svg_text.includes('more similar'));
    assert.equal(downloaded.csv.toString().trim().split('\n').length, n + 1);
    assert.ok(downloaded.html.toString().includes('<table') && downloaded.html.toString().includes(long_name));
    assert.ok(downloaded['server-html'].toString().includes('data:image/png;base64'), 'the server report carries thumbnails');

    // A click on a cell opens "why similar" for that pair.
    await page.click('#heatmap rect[data-row="0"][data-col="1"]');
    await page.waitForFunction((expected) => location.hash === expected, `#/compare/${order[0]}/${order[1]}`);
    await page.locator('#viewer-match[data-ready="true"]').waitFor({ timeout: 60000 });
  });

  await t.test('server errors reach the user', async () => {
    await page.goto(`${base}/#/model/0123456789abcdef`);
    await page.locator('#messages .message-error', { hasText: 'no model 0123456789abcdef' }).waitFor();
    await shoot(page, '12-error-message');
  });

  await t.test('library: delete asks once more, then removes the model', async () => {
    const cube = await model_named('cube');
    await page.goto(`${base}/#/library`);
    const card = page.locator('#library-grid li[data-name="cube"]');
    await card.waitFor();
    await card.locator('button').click();
    await card.locator('button', { hasText: 'Confirm delete' }).click();
    await card.waitFor({ state: 'detached' });
    const gone = await fetch(`${base}/api/models/${encodeURIComponent(cube.id)}`);
    assert.equal(gone.status, 404);
  });

  assert.deepEqual(page_errors, []);
  assert.deepEqual(failed_requests, []);
});
