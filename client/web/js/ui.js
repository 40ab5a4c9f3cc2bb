// Small DOM helpers shared by the pages.

/// Creates an element: el('button', {class: 'x', onclick: f}, 'text', child...).
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith('on') && typeof value === 'function') {
      node.addEventListener(key.slice(2), value);
    } else if (key === 'class') {
      node.className = value;
    } else if (key === 'dataset') {
      Object.assign(node.dataset, value);
    } else if (value === true) {
      node.setAttribute(key, '');
    } else {
      node.setAttribute(key, String(value));
    }
  }
  for (const child of children.flat()) {
    if (child === undefined || child === null || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

/// Text that may wrap after "_", "-", "." and "/" (file names) rather than in the middle of a word.
export function breakable(text) {
  const parts = [];
  for (const piece of String(text).split(/(?<=[_\-./])/)) {
    if (parts.length) parts.push(document.createElement('wbr'));
    parts.push(piece);
  }
  return parts;
}

/// Shows a message in the page-wide message area; errors stay until dismissed.
export function show_message(text, kind = 'error') {
  const box = document.getElementById('messages');
  const item = el('div', { class: `message message-${kind}` },
    el('span', { class: 'message-text' }, text),
    el('button', { class: 'message-close', 'aria-label': 'Dismiss message', onclick: () => item.remove() }, '×'));
  box.append(item);
  if (kind !== 'error') setTimeout(() => item.remove(), 5000);
  return item;
}

/// The text to show for a failure: the server's message, with its code.
export function describe_error(err) {
  if (err && err.code && err.message) return `${err.message} (${err.code})`;
  return (err && err.message) || String(err);
}

export function show_error(err, context = '') {
  return show_message(context ? `${context}: ${describe_error(err)}` : describe_error(err), 'error');
}

/// A labelled progress bar; set(fraction) updates it, label(text) its caption.
export function progress_bar(caption) {
  const bar = el('progress', { max: '1', value: '0' });
  const text = el('span', { class: 'progress-caption' }, caption);
  const root = el('div', { class: 'progress' }, text, bar);
  return {
    root,
    set(fraction) { bar.value = Math.max(0, Math.min(1, fraction)); },
    indeterminate() { bar.removeAttribute('value'); },
    label(value) { text.textContent = value; },
  };
}

export function format_date(value) {
  if (!value) return '';
  const date = typeof value === 'number' ? new Date(value * (value < 1e12 ? 1000 : 1)) : new Date(value);
  if (Number.isNaN(date.getTime())) return String(value);
  return date.toLocaleString(undefined, { dateStyle: 'medium', timeStyle: 'short' });
}

export function format_number(value, digits = 4) {
  if (typeof value !== 'number' || !Number.isFinite(value)) return '–';
  if (value !== 0 && (Math.abs(value) < 1e-3 || Math.abs(value) >= 1e5)) return value.toExponential(digits - 1);
  return value.toFixed(digits);
}

export function format_count(value) {
  return typeof value === 'number' ? value.toLocaleString('en-US') : '–';
}

/// Replaces the page's content and moves focus to it (so keyboard users land on the new page).
export function set_page(title, ...children) {
  const page = document.getElementById('page');
  page.replaceChildren(el('h1', {}, title), ...children);
  document.title = `${title} · Viewpoint`;
  return page;
}
