// Hash router of the single-page client: #/library, #/model/ID[?view=N], #/search[/ID][?k=N],
// #/reports, #/compare/QUERY/MATCH. Files dropped anywhere on the page join the upload queue, whose
// progress the top bar shows on every page.
import { el, show_error } from './ui.js';
import { show_library } from './pages/library.js';
import { show_model } from './pages/model.js';
import { show_search } from './pages/search.js';
import { show_reports } from './pages/reports.js';
import { show_compare } from './pages/compare.js';
import { upload_queue, summarize } from './upload_queue.js';
import { parse_hash } from './hash_route.js';

const routes = [
  { pattern: /^\/library$/, name: 'library', show: (params) => show_library(params) },
  { pattern: /^\/model\/([^/]+)$/, name: 'library', show: (params, id) => show_model(decodeURIComponent(id), params) },
  { pattern: /^\/search(?:\/([^/]+))?$/, name: 'search', show: (params, id) => show_search(id ? decodeURIComponent(id) : null, params) },
  { pattern: /^\/reports$/, name: 'reports', show: (params) => show_reports(params) },
  { pattern: /^\/compare\/([^/]+)\/([^/]+)$/, name: 'search', show: (params, a, b) => show_compare(decodeURIComponent(a), decodeURIComponent(b), params) },
];

// Each page may return a cleanup function (the model viewer frees its WebGL context).
let cleanup = null;
let current_route = 0;

async function route() {
  const this_route = ++current_route;
  const { path, params } = parse_hash(location.hash);
  const match = routes.map((r) => ({ r, m: r.pattern.exec(path) })).find((x) => x.m);
  if (!match) {
    location.replace('#/library');
    return;
  }
  document.getElementById('messages').replaceChildren();
  if (cleanup) {
    cleanup();
    cleanup = null;
  }
  for (const link of document.querySelectorAll('nav a[data-route]')) {
    if (link.dataset.route === match.r.name) link.setAttribute('aria-current', 'page');
    else link.removeAttribute('aria-current');
  }
  const page = document.getElementById('page');
  page.dataset.page = match.r.name;
  // A new page starts at its top, not at the previous page's scroll offset.
  window.scrollTo(0, 0);
  try {
    const page_cleanup = (await match.r.show(params, ...match.m.slice(1))) || null;
    // A newer navigation happened while this page loaded: free it at once.
    if (this_route !== current_route) {
      if (page_cleanup) page_cleanup();
      return;
    }
    cleanup = page_cleanup;
  } catch (err) {
    if (this_route === current_route) show_error(err);
  }
  page.focus({ preventScroll: true });
}

/// The top bar's summary of the upload queue, on every page.
function upload_badge() {
  const badge = el('a', { class: 'upload-badge', id: 'upload-badge', href: '#/library', hidden: true, 'aria-live': 'polite' });
  document.querySelector('.top-bar').append(badge);
  const draw = () => {
    const all = summarize(upload_queue.items);
    badge.hidden = all.total === 0;
    badge.dataset.active = String(all.active);
    const done = [`${all.stored} stored`];
    if (all.duplicate) done.push(`${all.duplicate} already stored`);
    if (all.rejected) done.push(`${all.rejected} rejected`);
    badge.textContent = all.active ? `Uploads: ${all.active} in progress` : `Uploads: ${done.join(', ')}`;
  };
  upload_queue.subscribe(draw);
  draw();
}

/// Files dragged over any part of the page can be dropped there.
function drop_anywhere() {
  const overlay = el('div', { class: 'drop-overlay', id: 'drop-overlay', hidden: true }, el('p', {}, 'Drop the files to upload them'));
  document.body.append(overlay);
  let depth = 0;
  const carries_files = (event) => event.dataTransfer && [...event.dataTransfer.types].includes('Files');
  document.addEventListener('dragenter', (event) => {
    if (!carries_files(event)) return;
    depth += 1;
    overlay.hidden = false;
  });
  document.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) overlay.hidden = true;
  });
  document.addEventListener('dragover', (event) => {
    if (carries_files(event)) event.preventDefault();
  });
  document.addEventListener('drop', (event) => {
    depth = 0;
    overlay.hidden = true;
    const files = event.dataTransfer ? [...event.dataTransfer.files] : [];
    if (files.length === 0) return;
    event.preventDefault();
    upload_queue.add(files);
    if (!location.hash.startsWith('#/library')) upload_badge_flash();
  });
}

function upload_badge_flash() {
  const badge = document.getElementById('upload-badge');
  if (!badge) return;
  badge.classList.remove('flash');
  void badge.offsetWidth;
  badge.classList.add('flash');
}

upload_badge();
drop_anywhere();
window.addEventListener('hashchange', route);
route();
