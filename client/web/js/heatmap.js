// The dissimilarity map as an SVG heat map: one cell per pair of models, full labels on both axes,
// a title and a colour scale drawn inside the SVG (so the SVG and PNG exports carry them), the value
// of the cell under the pointer (or keyboard focus) shown beside the map, and a click on a cell
// calling `on_pair(i, j)`. Colours span the off-diagonal values: the zero diagonal is grey.
import { svg } from './charts.js';
import { viridis, css_color, gradient_stops, reversed } from './colormap.js';
import { off_diagonal_range } from './clustering.js';
import { el, format_number } from './ui.js';

const LABEL_FONT = '11px sans-serif';
const DIAGONAL_FILL = '#c9ccd3';

/// Similar pairs bright, dissimilar dark: the blocks of similar models stand out.
export const HEATMAP_MAP = reversed(viridis);

let measuring_context = null;
/// Width in pixels of `text` in the labels' font (an estimate where there is no canvas).
export function text_width(text) {
  if (!measuring_context && typeof document !== 'undefined') {
    measuring_context = document.createElement('canvas').getContext('2d');
    if (measuring_context) measuring_context.font = LABEL_FONT;
  }
  return measuring_context ? measuring_context.measureText(text).width : 6.5 * String(text).length;
}

/// labels: n names; matrix: n×n distances (already in display order); `title` names the measure.
/// Returns the element holding the map, legend and readout.
export function heat_map(labels, matrix, { title, measure_label, on_pair = null, sense = 'lower values are more similar' }) {
  const n = labels.length;
  const cell = Math.max(14, Math.min(72, Math.floor(560 / Math.max(n, 1))));
  const longest = Math.max(40, ...labels.map(text_width));
  const left = Math.ceil(longest + 14);
  // Column labels run up at 60°: their height is the label's length times sin(60°).
  const top = Math.ceil(34 + longest * Math.sin(Math.PI / 3) + 8);
  const scale_height = 62;
  const width = Math.max(left + n * cell + Math.ceil(longest * 0.5) + 12, 360);
  const height = top + n * cell + scale_height;
  const range = off_diagonal_range(matrix);
  const span = range.max - range.min || 1;
  const colour_of = (value) => css_color(HEATMAP_MAP((value - range.min) / span));
  const readout = el('p', { class: 'heatmap-readout', id: 'heatmap-readout', 'aria-live': 'polite' },
    on_pair ? 'Point at a cell to read its value; click it to see why the two models are (dis)similar.' : 'Point at a cell to read its value.');
  const map = svg('svg', { viewBox: `0 0 ${width} ${height}`, width, height, class: 'heatmap', id: 'heatmap', role: 'grid',
    'aria-label': `${measure_label} between ${n} models` });
  map.append(svg('text', { x: 8, y: 20, class: 'heatmap-title', 'font-weight': 'bold' }, title));

  for (let i = 0; i < n; ++i) {
    map.append(svg('text', { x: left - 6, y: top + i * cell + cell / 2 + 4, 'text-anchor': 'end', class: 'heatmap-label' },
      svg('title', {}, labels[i]), labels[i]));
    const x = left + i * cell + cell / 2;
    map.append(svg('text', { x, y: top - 6, transform: `rotate(-60 ${x} ${top - 6})`, class: 'heatmap-label' },
      svg('title', {}, labels[i]), labels[i]));
  }
  const describe = (i, j) => `${labels[i]} ↔ ${labels[j]}: ${measure_label} = ${format_number(matrix[i][j], 5)}`;
  for (let i = 0; i < n; ++i) {
    const row = svg('g', { role: 'row' });
    for (let j = 0; j < n; ++j) {
      const value = matrix[i][j];
      const rect = svg('rect', {
        x: left + j * cell, y: top + i * cell, width: cell, height: cell,
        fill: i === j ? DIAGONAL_FILL : Number.isFinite(value) ? colour_of(value) : '#888',
        class: 'heatmap-cell', role: 'gridcell', tabindex: i === 0 && j === 0 ? 0 : -1,
        'data-row': i, 'data-col': j, 'aria-label': describe(i, j),
      }, svg('title', {}, describe(i, j)));
      const show = () => { readout.textContent = describe(i, j); };
      rect.addEventListener('pointerenter', show);
      rect.addEventListener('focus', show);
      if (on_pair && i !== j) {
        rect.classList.add('heatmap-clickable');
        rect.addEventListener('click', () => on_pair(i, j));
        rect.addEventListener('keydown', (event) => { if (event.key === 'Enter') on_pair(i, j); });
      }
      row.append(rect);
      // Large cells carry their value; the text is drawn over the cell and lets the pointer through.
      if (cell >= 44 && Number.isFinite(value) && i !== j) {
        const t = (value - range.min) / span;
        row.append(svg('text', { x: left + j * cell + cell / 2, y: top + i * cell + cell / 2 + 4,
          'text-anchor': 'middle', class: 'heatmap-value', fill: t < 0.45 ? '#1d2330' : '#ffffff', 'pointer-events': 'none' },
        format_number(value, 3)));
      }
    }
    map.append(row);
  }
  // The colour scale: a gradient bar from the smallest to the largest off-diagonal value.
  const gradient_id = `heatmap-scale-${Math.random().toString(36).slice(2, 8)}`;
  const bar_width = Math.min(360, width - 16);
  const bar_y = top + n * cell + 12;
  map.append(svg('defs', {}, svg('linearGradient', { id: gradient_id },
    ...gradient_stops(HEATMAP_MAP).map(([offset, colour]) => svg('stop', { offset: `${offset}%`, 'stop-color': colour })))));
  map.append(svg('rect', { x: 8, y: bar_y, width: bar_width, height: 10, fill: `url(#${gradient_id})`, class: 'heatmap-scale' }));
  map.append(svg('text', { x: 8, y: bar_y + 23, class: 'heatmap-label heatmap-scale-low' }, `${format_number(range.min, 3)} more similar`));
  map.append(svg('text', { x: 8 + bar_width, y: bar_y + 23, 'text-anchor': 'end', class: 'heatmap-label heatmap-scale-high' }, `less similar ${format_number(range.max, 3)}`));
  map.append(svg('text', { x: 8, y: bar_y + 39, class: 'heatmap-label' },
    `${measure_label}, ${sense}; grey diagonal: each model with itself`));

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
  return el('figure', { class: 'heatmap-figure', dataset: { min: range.min, max: range.max } },
    el('div', { class: 'heatmap-scroll' }, map), readout);
}

/// The heat map as a self-contained SVG document (styles inlined, white background).
export function standalone_svg(map) {
  const copy = map.cloneNode(true);
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.removeAttribute('id');
  for (const text of copy.querySelectorAll('text')) {
    text.setAttribute('font-family', 'sans-serif');
    text.setAttribute('font-size', text.classList.contains('heatmap-title') ? '14' : '11');
    if (!text.hasAttribute('fill')) text.setAttribute('fill', '#1d2330');
  }
  for (const rect of copy.querySelectorAll('rect')) {
    rect.removeAttribute('tabindex');
    rect.removeAttribute('class');
  }
  const background = svg('rect', { x: 0, y: 0, width: '100%', height: '100%', fill: '#ffffff' });
  copy.insertBefore(background, copy.firstChild);
  return new XMLSerializer().serializeToString(copy);
}

export const svg_blob = (map) => new Blob([standalone_svg(map)], { type: 'image/svg+xml' });

/// The heat map rasterized at twice its size.
export function png_blob(map) {
  return new Promise((resolve, reject) => {
    const width = Number(map.getAttribute('width'));
    const height = Number(map.getAttribute('height'));
    const url = URL.createObjectURL(svg_blob(map));
    const image = new Image();
    image.onload = () => {
      const canvas = document.createElement('canvas');
      canvas.width = 2 * width;
      canvas.height = 2 * height;
      const context = canvas.getContext('2d');
      context.scale(2, 2);
      context.drawImage(image, 0, 0, width, height);
      URL.revokeObjectURL(url);
      canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser could not encode a PNG'))), 'image/png');
    };
    image.onerror = () => {
      URL.revokeObjectURL(url);
      reject(new Error('the browser could not draw the SVG'));
    };
    image.src = url;
  });
}

const escape_html = (text) => String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

/// A self-contained HTML page: the map and the table of values.
export function html_blob(map, labels, matrix, measure_label) {
  const header = labels.map((l) => `<th scope="col">${escape_html(l)}</th>`).join('');
  const rows = matrix.map((row, i) => `<tr><th scope="row">${escape_html(labels[i])}</th>${row.map((v) => `<td>${Number.isFinite(v) ? v.toPrecision(6) : ''}</td>`).join('')}</tr>`).join('\n');
  const html = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Dissimilarity map: ${escape_html(measure_label)}</title>
<style>body{font-family:sans-serif;margin:2rem}table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:.2rem .4rem}td{text-align:right;font-variant-numeric:tabular-nums}</style>
</head><body>
<h1>Dissimilarity map: ${escape_html(measure_label)}</h1>
${standalone_svg(map)}
<table><thead><tr><th></th>${header}</tr></thead><tbody>
${rows}
</tbody></table>
</body></html>
`;
  return new Blob([html], { type: 'text/html' });
}

/// Offers a blob to the user as a downloaded file.
export function save_blob(blob, file_name) {
  const url = URL.createObjectURL(blob);
  const link = el('a', { href: url, download: file_name, hidden: true });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}
