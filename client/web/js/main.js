// Hash router of the single-page client: #/library, #/model/ID, #/search, #/reports.
import { show_error } from './ui.js';
import { show_library } from './pages/library.js';
import { show_model } from './pages/model.js';
import { show_search } from './pages/search.js';
import { show_reports } from './pages/reports.js';

const routes = [
  { pattern: /^\/library$/, name: 'library', show: () => show_library() },
  { pattern: /^\/model\/([^/]+)$/, name: 'library', show: (id) => show_model(decodeURIComponent(id)) },
  { pattern: /^\/search(?:\/([^/]+))?$/, name: 'search', show: (id) => show_search(id ? decodeURIComponent(id) : null) },
  { pattern: /^\/reports$/, name: 'reports', show: () => show_reports() },
];

// Each page may return a cleanup function (the model viewer frees its WebGL context).
let cleanup = null;
let current_route = 0;

async function route() {
  const this_route = ++current_route;
  const path = location.hash.replace(/^#/, '') || '/library';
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
  try {
    const page_cleanup = (await match.r.show(...match.m.slice(1))) || null;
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

window.addEventListener('hashchange', route);
route();
