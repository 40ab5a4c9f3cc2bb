// The server's HTTP API (schema/openapi.yaml). Every failure becomes an ApiError carrying the server's
// {"error":{"code","message"}} so pages can show the reason to the user.

export class ApiError extends Error {
  constructor(status, code, message) {
    super(message);
    this.status = status;
    this.code = code;
  }
}

/// The ApiError for a failed response body (JSON error document, or the raw text when it is not one).
function error_from_body(status, status_text, body_text) {
  try {
    const doc = JSON.parse(body_text);
    if (doc && doc.error && typeof doc.error.message === 'string') {
      return new ApiError(status, doc.error.code || 'error', doc.error.message);
    }
  } catch (_) {
    // not JSON: fall through to the plain text
  }
  // A plain-text reason is worth showing; an HTML error page is not.
  const text = (body_text || '').trim();
  const reason = text && !text.startsWith('<') ? text.slice(0, 200) : `${status} ${status_text}`.trim();
  return new ApiError(status, 'http_' + status, reason);
}

async function request(method, url, body, content_type) {
  const options = { method, headers: { Accept: 'application/json' } };
  if (body !== undefined) {
    options.body = body;
    if (content_type) options.headers['Content-Type'] = content_type;
  }
  let response;
  try {
    response = await fetch(url, options);
  } catch (err) {
    throw new ApiError(0, 'network', `Cannot reach the server (${err.message})`);
  }
  if (!response.ok) {
    throw error_from_body(response.status, response.statusText, await response.text());
  }
  return response;
}

export async function get_json(url) {
  return (await request('GET', url)).json();
}

/// The target of a Link header's rel="next" (RFC 8288: `<target>; rel="next"`, among others
/// separated by commas), or null when there is none.
export function next_link(header) {
  for (const part of String(header || '').split(',')) {
    const match = /^\s*<([^>]*)>\s*;(.*)$/.exec(part);
    if (match && /(^|;)\s*rel\s*=\s*"?next"?\s*(;|$)/.test(match[2])) return match[1];
  }
  return null;
}

/// The URL of the first `limit` models (oldest first) whose names contain `needle` (all when empty).
export const models_page_url = (limit, needle = '') =>
  `/api/models?limit=${limit}${needle ? `&name=${encodeURIComponent(needle)}` : ''}`;

/// GET of one page of a paged listing: its JSON and the URL of the page after it (null: the last).
export async function get_json_page(url) {
  const response = await request('GET', url);
  return { body: await response.json(), next: next_link(response.headers.get('Link')) };
}

export async function get_array_buffer(url) {
  return (await request('GET', url)).arrayBuffer();
}

export async function delete_resource(url) {
  await request('DELETE', url);
}

export async function post_json(url, body, content_type = 'application/octet-stream') {
  return (await request('POST', url, body, content_type)).json();
}

export async function patch_json(url, body) {
  return (await request('PATCH', url, JSON.stringify(body), 'application/json')).json();
}

/// POST a body with XMLHttpRequest so the upload progress can be shown; resolves to the parsed JSON.
/// `on_progress(fraction)` gets 0..1 as bytes leave the browser.
export function post_with_progress(url, body, on_progress) {
  return new Promise((resolve, reject) => {
    const xhr = new XMLHttpRequest();
    xhr.open('POST', url);
    xhr.setRequestHeader('Content-Type', 'application/octet-stream');
    xhr.setRequestHeader('Accept', 'application/json');
    xhr.upload.addEventListener('progress', (event) => {
      if (event.lengthComputable && event.total > 0) on_progress(event.loaded / event.total);
    });
    xhr.addEventListener('load', () => {
      if (xhr.status >= 200 && xhr.status < 300) {
        on_progress(1);
        try {
          resolve(JSON.parse(xhr.responseText));
        } catch (_) {
          reject(new ApiError(xhr.status, 'bad_response', 'The server answered with something that is not JSON'));
        }
      } else {
        reject(error_from_body(xhr.status, xhr.statusText, xhr.responseText));
      }
    });
    xhr.addEventListener('error', () => reject(new ApiError(0, 'network', 'The upload failed: cannot reach the server')));
    xhr.addEventListener('abort', () => reject(new ApiError(0, 'aborted', 'The upload was cancelled')));
    xhr.send(body);
  });
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

/// Polls GET /api/jobs/{id} until the job is done; `on_progress(fraction, job)` gets each state.
/// Resolves to the final job; rejects with an ApiError when the job failed.
export async function wait_for_job(job_id, on_progress, interval_ms = 400) {
  for (;;) {
    const job = await get_json(`/api/jobs/${encodeURIComponent(job_id)}`);
    const progress = typeof job.progress === 'number' ? job.progress : 0;
    on_progress(progress, job);
    if (job.state === 'done') return job;
    if (job.state === 'failed') throw new ApiError(422, 'job_failed', job.error || 'ingestion failed');
    await sleep(interval_ms);
  }
}

export const model_url = (id, part = '') =>
  `/api/models/${encodeURIComponent(id)}${part ? '/' + part : ''}`;
