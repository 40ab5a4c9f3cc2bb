// Colour legends that say what they show: the measure's name (with its explanation a click away),
// the range the colours span, and which end is the better one.
import { el, format_number } from './ui.js';
import { gradient_css, viridis } from './colormap.js';
import { MEASURES } from './measures.js';
import { info_button } from './popover.js';

/// A legend for `key` of MEASURES: show(range, {clipped, map}) fills it, hide() hides it.
/// `map` colours values from low (left) to high (right), as the numbers run.
export function measure_legend(id) {
  const title = el('span', { class: 'legend-title' });
  const info = el('span', { class: 'legend-info' });
  const low = el('span', { class: 'legend-low' });
  const high = el('span', { class: 'legend-high' });
  const sense = el('span', { class: 'legend-sense' });
  const bar = el('span', { class: 'legend-bar' });
  const root = el('div', { class: 'legend', id, hidden: true },
    el('span', { class: 'legend-head' }, title, info), bar, low, high, sense);
  return {
    root,
    show(key, range, { clipped = false, map = viridis, better_is_bright = true, title: own_title = null, sense: own_sense = null } = {}) {
      const measure = MEASURES[key] || { name: key, symbol: '' };
      title.textContent = `${measure.name}${measure.symbol ? ` ${measure.symbol}` : ''}`;
      info.replaceChildren(MEASURES[key] ? info_button(key) : '');
      bar.style.background = gradient_css(map);
      low.textContent = `${clipped ? '≤ ' : ''}${format_number(range.min, 3)}`;
      high.textContent = `${clipped ? '≥ ' : ''}${format_number(range.max, 3)}`;
      root.dataset.measure = key;
      if (measure.better) {
        const better_low = measure.better === 'lower';
        const bright = better_is_bright ? ' (bright)' : '';
        sense.textContent = better_low ? `◀ ${measure.better_words}${bright}` : `${measure.better_words}${bright} ▶`;
        sense.classList.toggle('legend-sense-low', better_low);
      } else {
        sense.textContent = '';
      }
      if (own_title) title.textContent = own_title;
      if (own_sense) {
        sense.textContent = own_sense;
        sense.classList.remove('legend-sense-low');
      }
      root.title = clipped ? 'Colours span the 2% to 98% quantiles of the values' : 'Colours span all values';
      root.hidden = false;
    },
    hide() { root.hidden = true; },
  };
}
