// The upload queue: every file picked or dropped anywhere, sent a few at a time, each followed through
// its ingestion job. The state lives in this module (so it survives moving between pages) and in
// sessionStorage (so jobs are still followed after a reload); pages subscribe to redraw. No DOM here.
import { get_json, post_with_progress, model_url, ApiError } from './api.js';

export const MESH_EXTENSIONS = ['obj', 'off', 'ply', 'stl', 'gltf', 'glb'];
export const PARALLEL_UPLOADS = 3;
const STORAGE_KEY = 'viewpoint.uploads.v1';
const POLL_MS = 600;

export const extension_of = (name) => (String(name).includes('.') ? String(name).split('.').pop().toLowerCase() : '');
export const model_name_of = (name) => String(name).replace(/\.[^.]+$/, '') || String(name);

/// States an item goes through; the last four are final.
export const ACTIVE_STATES = ['queued', 'uploading', 'waiting', 'analysing'];
export const FINAL_STATES = ['stored', 'duplicate', 'rejected', 'interrupted'];

/// Why a file cannot be uploaded before sending it ({code, plain}), or null when it may be.
export function check_file(file) {
  if (!MESH_EXTENSIONS.includes(extension_of(file.name))) {
    return { code: 'client_unsupported_format',
      plain: `Not a mesh file: the server reads ${MESH_EXTENSIONS.map((e) => e.toUpperCase()).join(', ')}.` };
  }
  if (file.size === 0) return { code: 'client_empty', plain: 'The file is empty.' };
  return null;
}

/// A server refusal in plain words: {plain, code, detail}. `detail` keeps the server's own message.
export function plain_reason(err) {
  const code = (err && err.code) || 'error';
  const message = String((err && err.message) || '');
  const status = err && err.status;
  const said = (pattern) => pattern.test(message);
  let plain;
  if (code === 'not_found' || status === 404) plain = 'The server no longer has this upload (its job or model is gone).';
  else if (code === 'network') plain = 'The server could not be reached; check that it is running and try again.';
  else if (code === 'unauthorized' || status === 401) plain = 'The server needs an API key for uploads.';
  else if (code === 'unavailable' || status === 503) plain = 'The server is busy analysing other files; try again in a minute.';
  else if (code === 'too_large' || status === 413) {
    plain = said(/triangle/i) ? 'The mesh has more triangles than this server analyses.' : 'The file is larger than this server accepts.';
  } else if (code === 'unsupported_format' || status === 415) {
    plain = 'This is not a mesh format the server reads (OBJ, OFF, PLY, STL, glTF, GLB).';
  } else if (said(/mNumMeshes is 0|no mesh|no scene|no triangles|no faces|zero area|degenerate/i)) {
    plain = 'The file holds no triangles that could be analysed.';
  } else if (said(/out of range|index/i)) {
    plain = 'A face of the file refers to a vertex the file does not have.';
  } else if (said(/nan|inf|finite/i)) {
    plain = 'The file has coordinates that are not numbers.';
  } else if (said(/truncat|unexpected end|too short|premature/i)) {
    plain = 'The file is cut short: it ends before the data it announces.';
  } else if (code === 'job_failed') {
    plain = 'The server could not analyse this mesh.';
  } else {
    plain = 'The file could not be read as a mesh.';
  }
  return { plain, code, detail: message };
}

/// Counts of a batch's items by outcome, and a sentence for people.
export function summarize(items) {
  const count = (states) => items.filter((item) => states.includes(item.state)).length;
  const summary = {
    total: items.length,
    stored: count(['stored']),
    duplicate: count(['duplicate']),
    rejected: count(['rejected', 'interrupted']),
    active: count(ACTIVE_STATES),
  };
  const parts = [`${summary.stored} stored`];
  if (summary.duplicate) parts.push(`${summary.duplicate} already in the library`);
  if (summary.rejected) parts.push(`${summary.rejected} rejected`);
  if (summary.active) parts.push(`${summary.active} in progress`);
  summary.text = `${summary.total} file${summary.total === 1 ? '' : 's'}: ${parts.join(', ')}`;
  return summary;
}

/// Items read back after a reload: jobs keep being followed, bytes that never left are lost.
export function restore(saved) {
  if (!Array.isArray(saved)) return [];
  return saved.filter((item) => item && typeof item.key === 'string').map((item) => {
    if ((item.state === 'queued' || item.state === 'uploading') && item.job == null) {
      return { ...item, state: 'interrupted', plain: 'The page was reloaded before the file was sent: choose it again.', code: 'client_interrupted' };
    }
    return { ...item };
  });
}

const storage = () => {
  try {
    return globalThis.sessionStorage || null;
  } catch (_) {
    return null;
  }
};

class UploadQueue {
  constructor() {
    this.items = [];
    this.files = new Map(); // key -> File, only for items not yet sent
    this.listeners = new Set();
    this.stored_listeners = new Set();
    this.sending = 0;
    this.polling = false;
    this.next_key = 1;
    this.next_batch = 1;
    this.default_up = null; // the up axis chosen for uploads on the library page

    const saved = storage() && storage().getItem(STORAGE_KEY);
    if (saved) {
      try {
        const doc = JSON.parse(saved);
        this.items = restore(doc.items);
        this.next_key = doc.next_key || this.items.length + 1;
        this.next_batch = doc.next_batch || 1;
      } catch (_) {
        this.items = [];
      }
    }
    this.poll();
  }

  subscribe(listener) {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /// `listener(item)` when a file's model is stored (or found stored): pages refresh their lists.
  on_stored(listener) {
    this.stored_listeners.add(listener);
    return () => this.stored_listeners.delete(listener);
  }

  changed() {
    const store = storage();
    if (store) {
      try {
        store.setItem(STORAGE_KEY, JSON.stringify({ items: this.items, next_key: this.next_key, next_batch: this.next_batch }));
      } catch (_) {
        // storage full or refused: the queue still works for this page
      }
    }
    for (const listener of this.listeners) listener(this);
  }

  update(item, fields) {
    Object.assign(item, fields);
    this.changed();
  }

  /// Adds files as one batch; returns the batch number. `up` ("+Y" ...), else the queue's
  /// default_up, else null: the server's default.
  add(files, up = this.default_up) {
    const batch = this.next_batch++;
    for (const file of files) {
      const key = `u${this.next_key++}`;
      const item = { key, batch, name: file.name, size: file.size, up, state: 'queued', progress: 0,
        id: null, job: null, code: null, plain: null, detail: null, existing_name: null };
      const refusal = check_file(file);
      if (refusal) Object.assign(item, { state: 'rejected', ...refusal, detail: null });
      else this.files.set(key, file);
      this.items.push(item);
    }
    this.changed();
    this.pump();
    return batch;
  }

  batch_items(batch) {
    return this.items.filter((item) => item.batch === batch);
  }

  last_batch() {
    return this.items.length ? this.items[this.items.length - 1].batch : null;
  }

  /// Takes a file that is still waiting to be sent out of the queue; false when it is on its way.
  cancel(key) {
    const item = this.items.find((i) => i.key === key);
    if (!item || item.state !== 'queued') return false;
    this.files.delete(key);
    this.items = this.items.filter((i) => i !== item);
    this.changed();
    return true;
  }

  /// Forgets the finished items.
  clear_finished() {
    this.items = this.items.filter((item) => ACTIVE_STATES.includes(item.state));
    this.changed();
  }

  pump() {
    while (this.sending < PARALLEL_UPLOADS) {
      const item = this.items.find((i) => i.state === 'queued' && this.files.has(i.key));
      if (!item) return;
      this.send(item);
    }
  }

  async send(item) {
    const file = this.files.get(item.key);
    this.files.delete(item.key);
    this.sending += 1;
    this.update(item, { state: 'uploading', progress: 0 });
    try {
      const up = item.up ? `&up=${encodeURIComponent(item.up)}` : '';
      const url = `/api/models?name=${encodeURIComponent(model_name_of(item.name))}&format=${extension_of(item.name)}${up}`;
      const accepted = await post_with_progress(url, file, (fraction) => {
        item.progress = fraction;
        this.changed();
      });
      const fields = { id: accepted.id, job: accepted.job ?? null, progress: 0 };
      if (accepted.existing) {
        // The same bytes are stored already (200), or being analysed for an earlier upload (202).
        fields.existing = true;
        fields.existing_name = await this.name_of(accepted.id);
      }
      if (accepted.existing && !(await this.is_running(fields.job))) {
        this.update(item, { ...fields, state: 'duplicate', progress: 1 });
        this.stored(item);
      } else {
        this.update(item, { ...fields, state: fields.job == null ? 'stored' : 'waiting' });
        if (fields.job == null) this.stored(item);
      }
    } catch (err) {
      this.update(item, { state: 'rejected', ...plain_reason(err) });
    } finally {
      this.sending -= 1;
      this.pump();
      this.poll();
    }
  }

  async name_of(id) {
    try {
      return (await get_json(model_url(id))).name;
    } catch (_) {
      return null;
    }
  }

  async is_running(job) {
    if (job == null) return false;
    try {
      const state = (await get_json(`/api/jobs/${encodeURIComponent(job)}`)).state;
      return state === 'pending' || state === 'running';
    } catch (_) {
      return false;
    }
  }

  stored(item) {
    for (const listener of this.stored_listeners) listener(item);
  }

  /// Follows every job still pending or running until none is left.
  async poll() {
    if (this.polling) return;
    this.polling = true;
    try {
      for (;;) {
        const following = this.items.filter((i) => (i.state === 'waiting' || i.state === 'analysing') && i.job != null);
        if (following.length === 0) return;
        await Promise.all(following.map((item) => this.poll_one(item)));
        await new Promise((resolve) => setTimeout(resolve, POLL_MS));
      }
    } finally {
      this.polling = false;
    }
  }

  async poll_one(item) {
    let job;
    try {
      job = await get_json(`/api/jobs/${encodeURIComponent(item.job)}`);
    } catch (err) {
      if (err instanceof ApiError && err.status === 404) this.update(item, { state: 'rejected', ...plain_reason(err) });
      return; // a network hiccup: try again on the next round
    }
    if (job.state === 'done') {
      this.update(item, { state: item.existing ? 'duplicate' : 'stored', progress: 1 });
      this.stored(item);
    } else if (job.state === 'failed') {
      this.update(item, { state: 'rejected', ...plain_reason(new ApiError(422, 'job_failed', job.error || 'ingestion failed')) });
    } else {
      this.update(item, { state: job.state === 'pending' ? 'waiting' : 'analysing', progress: Number(job.progress) || 0 });
    }
  }
}

/// The one queue of the page.
export const upload_queue = new UploadQueue();
