// Library: the stored models as a grid of thumbnails, a name filter, the upload queue (files picked
// here or dropped anywhere on the page), delete.
import { get_json_page, models_page_url, delete_resource, model_url } from '../api.js';
import { el, set_page, show_error, show_message, format_date, format_count, breakable } from '../ui.js';
import { upload_queue, summarize, MESH_EXTENSIONS, ACTIVE_STATES } from '../upload_queue.js';
import { UP_AXES } from '../up_axis.js';

/// Models a page of the library loads at a time (a library of a million models is never read whole).
export const LIBRARY_PAGE = 120;

/// The thumbnail URL of a model; the up axis in it makes a change of axis a new picture at once.
export const thumbnail_url = (model) => `${model_url(model.id, 'thumbnail.png')}${model.up ? `?up=${encodeURIComponent(model.up)}` : ''}`;

function model_card(model, on_deleted) {
  const link = el('a', { class: 'card-link', href: `#/model/${encodeURIComponent(model.id)}` },
    el('img', { class: 'thumbnail', src: thumbnail_url(model), alt: `Best view of ${model.name}`, loading: 'lazy', width: '256', height: '256' }),
    el('span', { class: 'card-title' }, breakable(model.name)));
  const remove = el('button', { class: 'button-small button-danger', type: 'button' }, 'Delete');
  let armed = false;
  remove.addEventListener('click', async () => {
    // Two-step delete: the first press asks, the second deletes.
    if (!armed) {
      armed = true;
      remove.textContent = 'Confirm delete';
      remove.setAttribute('aria-label', `Confirm deleting ${model.name}`);
      setTimeout(() => {
        armed = false;
        remove.textContent = 'Delete';
        remove.removeAttribute('aria-label');
      }, 4000);
      return;
    }
    remove.disabled = true;
    try {
      await delete_resource(model_url(model.id));
      show_message(`Deleted ${model.name}`, 'info');
      on_deleted();
    } catch (err) {
      remove.disabled = false;
      show_error(err, `Cannot delete ${model.name}`);
    }
  });
  return el('li', { class: 'card', dataset: { modelId: model.id, name: model.name, up: model.up || '' } },
    link,
    el('dl', { class: 'card-facts' },
      el('dt', {}, 'Triangles'), el('dd', { class: 'triangles' }, format_count(model.mesh ? model.mesh.triangles : undefined)),
      el('dt', {}, 'Up'), el('dd', { class: 'up' }, model.up || '–'),
      el('dt', {}, 'Added'), el('dd', {}, format_date(model.created_at))),
    remove);
}

const STATE_WORDS = {
  queued: 'Waiting to upload',
  uploading: 'Uploading',
  waiting: 'Waiting to be analysed',
  analysing: 'Analysing',
  stored: 'Stored',
  duplicate: 'Already in the library',
  rejected: 'Rejected',
  interrupted: 'Not sent',
};

/// One row of the queue: name, a bar while active, the outcome when done.
function upload_row(item) {
  const active = ACTIVE_STATES.includes(item.state);
  const status = el('span', { class: 'upload-status', role: 'status' }, STATE_WORDS[item.state] || item.state);
  if (item.state === 'stored' && item.id) {
    status.append(' · ', el('a', { href: `#/model/${encodeURIComponent(item.id)}` }, 'Open'));
  } else if (item.state === 'duplicate') {
    status.replaceChildren(`Already in the library${item.existing_name ? ` as “${item.existing_name}”` : ''} · `,
      el('a', { href: `#/model/${encodeURIComponent(item.id)}` }, 'Open'));
  } else if (item.state === 'rejected' || item.state === 'interrupted') {
    const checked_here = String(item.code || '').startsWith('client_');
    status.replaceChildren(`Rejected: ${item.plain || 'the server refused the file.'}`,
      item.code ? el('span', { class: 'upload-code' }, checked_here ? ' (checked before sending)' : ` (server code: ${item.code})`) : '');
  }
  const row = el('li', { class: `upload upload-${item.state}`, dataset: { file: item.name, state: item.state } },
    el('span', { class: 'upload-name', title: item.name }, item.name));
  if (item.state === 'uploading' || item.state === 'analysing') {
    const bar = el('progress', { max: '1', value: String(item.progress || 0), 'aria-label': `${STATE_WORDS[item.state]} ${item.name}` });
    row.append(el('div', { class: 'progress' }, bar), status);
  } else if (active) {
    // Waiting: no bar that would look like progress; a file not sent yet can still be taken back.
    row.append(el('span', { class: 'progress-waiting' }), status);
    if (item.state === 'queued') {
      status.append(' · ', el('button', { type: 'button', class: 'button-small upload-cancel', 'aria-label': `Do not upload ${item.name}`,
        onclick: () => upload_queue.cancel(item.key) }, 'Cancel'));
    }
  } else {
    row.append(status);
  }
  if (item.detail && (item.state === 'rejected')) {
    row.append(el('details', { class: 'upload-detail' }, el('summary', {}, 'What the server said'), el('code', {}, item.detail)));
  }
  return row;
}

/// The queue's panel (summary of the last batch and every row), redrawn on each change.
function queue_panel() {
  const summary = el('p', { class: 'upload-summary', id: 'upload-summary', 'aria-live': 'polite' });
  const list = el('ul', { class: 'uploads', id: 'uploads' });
  const clear = el('button', { type: 'button', class: 'button-small', id: 'uploads-clear' }, 'Clear finished');
  clear.addEventListener('click', () => upload_queue.clear_finished());
  const root = el('div', { class: 'upload-queue' }, el('div', { class: 'upload-queue-head' }, summary, clear), list);
  const draw = () => {
    const items = upload_queue.items;
    root.hidden = items.length === 0;
    const batch = upload_queue.last_batch();
    const all = summarize(items);
    const last = batch ? summarize(upload_queue.batch_items(batch)) : null;
    summary.textContent = last && last.total !== all.total ? `Last batch, ${last.text}. All uploads, ${all.text}.` : `${all.text}.`;
    summary.dataset.active = String(all.active);
    clear.hidden = all.active === all.total;
    // Many stored files fold into a line of chips after the rows that still need a look.
    const compact = all.stored > 4;
    list.classList.toggle('compact', compact);
    const shown = compact ? [...items.filter((i) => i.state !== 'stored'), ...items.filter((i) => i.state === 'stored')] : items;
    list.replaceChildren(...shown.map(upload_row));
  };
  draw();
  return { root, draw };
}

export function show_library() {
  const filter = el('input', { type: 'search', id: 'library-filter', placeholder: 'Filter by name', 'aria-label': 'Filter models by name' });
  const grid = el('ul', { class: 'card-grid', id: 'library-grid', 'aria-live': 'polite' });
  const empty = el('p', { class: 'empty', hidden: true }, 'No models yet: upload a mesh to start.');
  const count = el('span', { class: 'library-count', id: 'library-count' });
  const picker = el('input', { type: 'file', id: 'upload-input', multiple: true, accept: MESH_EXTENSIONS.map((e) => '.' + e).join(','), class: 'visually-hidden' });
  const up_select = el('select', { id: 'upload-up', 'aria-label': 'Up axis of the files to upload' },
    el('option', { value: '' }, 'format’s convention'), UP_AXES.map((axis) => el('option', { value: axis }, axis)));
  const drop = el('div', { class: 'drop-zone', id: 'drop-zone' },
    el('p', {}, 'Drop mesh files anywhere on the page (OBJ, OFF, PLY, STL, glTF, GLB), or'),
    el('label', { for: 'upload-input', class: 'button button-primary' }, 'Choose files…'), picker,
    el('p', { class: 'drop-options' }, el('label', { for: 'upload-up' }, 'Up axis: '), up_select,
      el('span', { class: 'hint' }, ' (STL is +Z up, the other formats +Y, unless you choose)')));
  const queue = queue_panel();

  // The library in pages, oldest first: `loaded` are the pages read so far, `next` the link to the
  // one after them (null once every model is here). While some are not, a filter asks the server
  // for the names (`found`); once all are, it filters what is here at once.
  const more = el('button', { type: 'button', class: 'button library-more', id: 'library-more', hidden: true }, 'Show more');
  let loaded = [];
  let next = null;
  let found = null;  // { needle, models, next }
  const asked = { list: 0, found: 0 };  // the latest request of each kind; older answers are dropped
  let timer = null;
  let disposed = false;
  const needle_of = () => filter.value.trim().toLowerCase();
  const named = (needle) => loaded.filter((m) => String(m.name).toLowerCase().includes(needle));

  async function load(kind, url, apply) {
    const mine = ++asked[kind];
    try {
      const page = await get_json_page(url);
      if (disposed || mine !== asked[kind]) return;
      apply(page);
      render();
    } catch (err) {
      if (!disposed) show_error(err, 'Cannot list the models');
    }
  }
  const search = (needle) => {
    clearTimeout(timer);
    timer = setTimeout(() => load('found', models_page_url(LIBRARY_PAGE, needle), (page) => { found = { needle, models: page.body, next: page.next }; }), 250);
  };

  const render = () => {
    const needle = needle_of();
    let shown = loaded;
    let more_url = next;
    if (needle && next === null) {
      shown = named(needle);
      more_url = null;
    } else if (needle && found && found.needle === needle) {
      shown = found.models;
      more_url = found.next;
    } else if (needle) {
      shown = named(needle);  // until the server's answer
      more_url = null;
    }
    grid.replaceChildren(...shown.map((m) => model_card(m, refresh)));
    more.hidden = !more_url;
    more.dataset.url = more_url || '';
    const total = `${loaded.length}${next ? '+' : ''}`;
    count.textContent = needle ? `${shown.length}${more_url ? '+' : ''} of ${total} models` : `${total} model${total === '1' ? '' : 's'}`;
    empty.hidden = loaded.length > 0;
    empty.textContent = 'No models yet: upload a mesh to start.';
    const answered = next === null || (found && found.needle === needle);
    if (needle && loaded.length > 0 && shown.length === 0 && answered) {
      empty.hidden = false;
      empty.textContent = `No model name contains “${filter.value.trim()}”.`;
    }
  };
  // After an upload or a delete: the models shown so far read again (at least a page).
  function refresh() {
    found = null;
    const limit = Math.min(10000, Math.max(LIBRARY_PAGE, loaded.length));
    return load('list', models_page_url(limit), (page) => { loaded = page.body; next = page.next; });
  }

  more.addEventListener('click', () => {
    const needle = needle_of();
    const url = more.dataset.url;
    if (!url) return;
    more.disabled = true;
    const of_found = Boolean(needle && found && found.needle === needle);
    load(of_found ? 'found' : 'list', url, (page) => {
      if (of_found) {
        found = { needle, models: [...found.models, ...page.body], next: page.next };
      } else {
        loaded = [...loaded, ...page.body];
        next = page.next;
      }
    }).finally(() => { more.disabled = false; });
  });
  filter.addEventListener('input', () => {
    const needle = needle_of();
    if (needle && next !== null && !(found && found.needle === needle)) search(needle);
    render();
  });
  picker.addEventListener('change', () => {
    const files = [...picker.files];
    picker.value = '';
    upload_queue.add(files);
  });
  // Drops anywhere are taken by main.js; the zone only shows that it is a target.
  drop.addEventListener('dragover', () => drop.classList.add('drop-active'));
  drop.addEventListener('dragleave', () => drop.classList.remove('drop-active'));
  drop.addEventListener('drop', () => drop.classList.remove('drop-active'));

  set_page('Library',
    el('section', { class: 'upload-section', 'aria-label': 'Upload' }, drop, queue.root),
    el('section', { 'aria-label': 'Models' },
      el('div', { class: 'toolbar' }, filter, count),
      empty, grid, more));
  const unsubscribe = upload_queue.subscribe(queue.draw);
  const unsubscribe_stored = upload_queue.on_stored(() => refresh());
  up_select.value = upload_queue.default_up || '';
  up_select.addEventListener('change', () => { upload_queue.default_up = up_select.value || null; });
  refresh();
  return () => {
    disposed = true;
    clearTimeout(timer);
    unsubscribe();
    unsubscribe_stored();
  };
}
