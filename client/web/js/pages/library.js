// Library: the stored models as a grid of thumbnails, a name filter, uploads with progress, delete.
import { get_json, delete_resource, post_with_progress, wait_for_job, model_url } from '../api.js';
import { el, set_page, show_error, show_message, describe_error, progress_bar, format_date, format_count } from '../ui.js';

export const MESH_EXTENSIONS = ['obj', 'off', 'ply', 'stl', 'gltf', 'glb'];

/// The list of models from GET /api/models.
export async function fetch_models() {
  const doc = await get_json('/api/models');
  return Array.isArray(doc) ? doc : doc.models || [];
}

/// Why a file cannot be uploaded before sending it, or null when it may be.
export function rejection_reason(file) {
  const extension = extension_of(file);
  if (!file.name.includes('.') || !MESH_EXTENSIONS.includes(extension)) {
    return `not a mesh file: the server reads ${MESH_EXTENSIONS.map((e) => e.toUpperCase()).join(', ')}`;
  }
  if (file.size === 0) return 'the file is empty';
  return null;
}

export const extension_of = (file) => (file.name.split('.').pop() || '').toLowerCase();

export const model_name_of = (file) => file.name.replace(/\.[^.]+$/, '') || file.name;

function model_card(model, on_deleted) {
  const link = el('a', { class: 'card-link', href: `#/model/${encodeURIComponent(model.id)}` },
    el('img', { class: 'thumbnail', src: model_url(model.id, 'thumbnail.png'), alt: `Best view of ${model.name}`, loading: 'lazy', width: '256', height: '256' }),
    el('span', { class: 'card-title' }, model.name));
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
  return el('li', { class: 'card', dataset: { modelId: model.id, name: model.name } },
    link,
    el('dl', { class: 'card-facts' },
      el('dt', {}, 'Triangles'), el('dd', { class: 'triangles' }, format_count(model.mesh ? model.mesh.triangles : undefined)),
      el('dt', {}, 'Added'), el('dd', {}, format_date(model.created_at))),
    remove);
}

/// Uploads one file, then follows its ingestion job; the row shows both progress bars' states.
async function upload_one(file, list, on_stored) {
  const row = el('li', { class: 'upload', dataset: { file: file.name } }, el('span', { class: 'upload-name' }, file.name));
  list.append(row);
  const status = el('span', { class: 'upload-status', role: 'status' });
  const reason = rejection_reason(file);
  if (reason) {
    row.classList.add('upload-rejected');
    row.append(status);
    status.textContent = `Rejected: ${reason}`;
    return;
  }
  const bar = progress_bar('Uploading');
  row.append(bar.root, status);
  try {
    const url = `/api/models?name=${encodeURIComponent(model_name_of(file))}&format=${extension_of(file)}`;
    const accepted = await post_with_progress(url, file, (fraction) => bar.set(fraction));
    bar.label('Analysing');
    bar.set(0);
    // A file already stored answers at once with its model (and the job that made it, if any).
    if (accepted.job !== undefined && accepted.job !== null) {
      await wait_for_job(accepted.job, (fraction, job) => {
        bar.set(fraction);
        bar.label(job.state === 'pending' ? 'Waiting to analyse' : 'Analysing');
      });
    }
    bar.set(1);
    bar.label('Stored');
    row.classList.add('upload-done');
    status.replaceChildren(el('a', { href: `#/model/${encodeURIComponent(accepted.id)}` }, 'Open'));
    on_stored();
  } catch (err) {
    row.classList.add('upload-rejected');
    bar.root.remove();
    status.textContent = `Rejected: ${describe_error(err)}`;
  }
}

export function show_library() {
  const filter = el('input', { type: 'search', id: 'library-filter', placeholder: 'Filter by name', 'aria-label': 'Filter models by name' });
  const grid = el('ul', { class: 'card-grid', id: 'library-grid', 'aria-live': 'polite' });
  const empty = el('p', { class: 'empty', hidden: true }, 'No models yet: upload a mesh to start.');
  const picker = el('input', { type: 'file', id: 'upload-input', multiple: true, accept: MESH_EXTENSIONS.map((e) => '.' + e).join(','), class: 'visually-hidden' });
  const uploads = el('ul', { class: 'uploads', id: 'uploads' });
  const drop = el('div', { class: 'drop-zone', id: 'drop-zone' },
    el('p', {}, 'Drop mesh files here (OBJ, OFF, PLY, STL, glTF, GLB), or'),
    el('label', { for: 'upload-input', class: 'button' }, 'Choose files…'), picker);

  let models = [];
  const render = () => {
    const needle = filter.value.trim().toLowerCase();
    const shown = models.filter((m) => !needle || String(m.name).toLowerCase().includes(needle));
    grid.replaceChildren(...shown.map((m) => model_card(m, refresh)));
    empty.hidden = models.length > 0;
    empty.textContent = 'No models yet: upload a mesh to start.';
    if (models.length > 0 && shown.length === 0) {
      empty.hidden = false;
      empty.textContent = `No model name contains “${filter.value.trim()}”.`;
    }
  };
  async function refresh() {
    try {
      models = await fetch_models();
      render();
    } catch (err) {
      show_error(err, 'Cannot list the models');
    }
  }
  const upload_files = async (files) => {
    for (const file of files) await upload_one(file, uploads, refresh);
  };

  filter.addEventListener('input', render);
  picker.addEventListener('change', () => {
    const files = [...picker.files];
    picker.value = '';
    upload_files(files);
  });
  drop.addEventListener('dragover', (event) => {
    event.preventDefault();
    drop.classList.add('drop-active');
  });
  drop.addEventListener('dragleave', () => drop.classList.remove('drop-active'));
  drop.addEventListener('drop', (event) => {
    event.preventDefault();
    drop.classList.remove('drop-active');
    upload_files([...event.dataTransfer.files]);
  });

  set_page('Library',
    el('section', { class: 'upload-section', 'aria-label': 'Upload' }, drop, uploads),
    el('section', { 'aria-label': 'Models' },
      el('div', { class: 'toolbar' }, filter),
      empty, grid));
  refresh();
  return null;
}
