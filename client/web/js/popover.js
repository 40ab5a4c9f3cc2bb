// A small "what does this mean?" button next to a measure: a click opens a plain-language
// explanation beside it; Escape, a second click or a click elsewhere closes it. One popover is open
// at a time.
import { el } from './ui.js';
import { MEASURES } from './measures.js';

let open_popover = null;

function close_open() {
  if (!open_popover) return;
  open_popover.box.remove();
  open_popover.button.setAttribute('aria-expanded', 'false');
  open_popover = null;
}

document.addEventListener('click', (event) => {
  if (open_popover && !open_popover.box.contains(event.target) && event.target !== open_popover.button) close_open();
});
document.addEventListener('keydown', (event) => {
  if (event.key === 'Escape' && open_popover) {
    const { button } = open_popover;
    close_open();
    button.focus();
  }
});
window.addEventListener('hashchange', close_open);

let next_id = 0;

/// The "?" button explaining MEASURES[key].
export function info_button(key) {
  const measure = MEASURES[key];
  const id = `explain-${key}-${++next_id}`;
  const button = el('button', { type: 'button', class: 'info-button', 'aria-expanded': 'false', 'aria-controls': id,
    'aria-label': `What is ${measure.name}?`, dataset: { explains: key } }, '?');
  button.addEventListener('click', (event) => {
    event.stopPropagation();
    const was_open = open_popover && open_popover.button === button;
    close_open();
    if (was_open) return;
    const box = el('div', { class: 'popover', id, role: 'dialog', 'aria-label': measure.name, dataset: { explains: key } },
      el('strong', {}, `${measure.name} · ${measure.symbol}`),
      el('p', {}, measure.explain),
      measure.better_words ? el('p', { class: 'popover-sense' }, `Which end is better: ${measure.better_words}.`) : null);
    document.body.append(box);
    const rect = button.getBoundingClientRect();
    const width = Math.min(320, window.innerWidth - 16);
    box.style.width = `${width}px`;
    box.style.left = `${Math.max(8, Math.min(window.innerWidth - width - 8, rect.left + window.scrollX - width / 2))}px`;
    box.style.top = `${rect.bottom + window.scrollY + 6}px`;
    button.setAttribute('aria-expanded', 'true');
    open_popover = { box, button };
  });
  return button;
}
