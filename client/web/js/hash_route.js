// The hash of a page's URL as {path, params}, and back: "#/model/abc?view=12" holds the model and
// the viewpoint, so a link shows the same view. Pure functions.

export function parse_hash(hash) {
  const text = String(hash || '').replace(/^#/, '') || '/library';
  const q = text.indexOf('?');
  const path = q < 0 ? text : text.slice(0, q);
  const params = Object.fromEntries(new URLSearchParams(q < 0 ? '' : text.slice(q + 1)));
  return { path: path || '/library', params };
}

export function format_hash(path, params = {}) {
  const entries = Object.entries(params).filter(([, v]) => v !== undefined && v !== null && v !== '');
  return `#${path}${entries.length ? '?' + new URLSearchParams(entries).toString() : ''}`;
}

/// Puts `params` into the current URL without a navigation (no hashchange, no history entry).
export function replace_params(params) {
  const { path, params: current } = parse_hash(location.hash);
  const next = format_hash(path, { ...current, ...params });
  if (next !== location.hash) history.replaceState(history.state, '', next);
}
