// The dissimilarity map as an SVG heat map: one cell per pair of models, labels on both axes, the value
// of the cell under the pointer (or keyboard focus) shown beside the map.
import { svg } from './charts.js';
import { viridis, css_color, value_range, gradient_css } from './colormap.js';
import { el, format_number } from './ui.js';

/// labels: n names; matrix: n×n distances. Returns the element holding the map, legend and readout.
export function heat_map(labels, matrix, measure_label) {
  const n = labels.length;
  const cell = Math.max(14, Math.min(48, Math.floor(560 / Math.max(n, 1))));
  const label_space = Math.min(180, 12 + 7 * Math.max(...labels.map((l) => l.length), 4));
  const size = label_space + n * cell;
  const values = matrix.flat();
  const range = value_range(values);
  const span = range.max - range.min || 1;
  const readout = el('p', { class: 'heatmap-readout', id: 'heatmap-readout', 'aria-live': 'polite' }, 'Point at a cell to read its value.');
  const map = svg('svg', { viewBox: `0 0 ${size} ${size}`, width: size, height: size, class: 'heatmap', id: 'heatmap', role: 'grid',
    'aria-label': `${measure_label} between ${n} models` });

  for (let i = 0; i < n; ++i) {
    const short = labels[i].length > 24 ? labels[i].slice(0, 23) + '…' : labels[i];
    map.append(svg('text', { x: label_space - 6, y: label_space + i * cell + cell / 2 + 4, 'text-anchor': 'end', class: 'heatmap-label' }, short));
    const x = label_space + i * cell + cell / 2;
    map.append(svg('text', { x, y: label_space - 6, transform: `rotate(-60 ${x} ${label_space - 6})`, class: 'heatmap-label' }, short));
  }
  const describe = (i, j) => `${labels[i]} ↔ ${labels[j]}: ${measure_label} = ${format_number(matrix[i][j], 5)}`;
  for (let i = 0; i < n; ++i) {
    const row = svg('g', { role: 'row' });
    for (let j = 0; j < n; ++j) {
      const value = matrix[i][j];
      const rect = svg('rect', {
        x: label_space + j * cell, y: label_space + i * cell, width: cell, height: cell,
        fill: Number.isFinite(value) ? css_color(viridis((value - range.min) / span)) : '#888',
        class: 'heatmap-cell', role: 'gridcell', tabindex: i === 0 && j === 0 ? 0 : -1,
        'data-row': i, 'data-col': j, 'aria-label': describe(i, j),
      }, svg('title', {}, describe(i, j)));
      const show = () => { readout.textContent = describe(i, j); };
      rect.addEventListener('pointerenter', show);
      rect.addEventListener('focus', show);
      row.append(rect);
    }
    map.append(row);
  }
  // Arrow keys move between cells (one tab stop for the whole grid).
  map.addEventListener('keydown', (event) => {
    const target = event.target;
    if (!target.dataset || target.dataset.row === undefined) return;
    let i = Number(target.dataset.row);
    let j = Number(target.dataset.col);
    if (event.key === 'ArrowRight') j = Math.min(n - 1, j + 1);
    else if (event.key === 'ArrowLeft') j = Math.max(0, j - 1);
    else if (event.key === 'ArrowDown') i = Math.min(n - 1, i + 1);
    else if (event.key === 'ArrowUp') i = Math.max(0, i - 1);
    else return;
    event.preventDefault();
    target.setAttribute('tabindex', '-1');
    const next = map.querySelector(`rect[data-row="${i}"][data-col="${j}"]`);
    next.setAttribute('tabindex', '0');
    next.focus();
  });
  const legend = el('div', { class: 'legend' },
    el('span', { class: 'legend-bar', style: `background: ${gradient_css()}` }),
    el('span', { class: 'legend-low' }, format_number(range.min, 3)),
    el('span', { class: 'legend-high' }, format_number(range.max, 3)));
  return el('figure', { class: 'heatmap-figure' }, el('div', { class: 'heatmap-scroll' }, map), legend, readout);
}
