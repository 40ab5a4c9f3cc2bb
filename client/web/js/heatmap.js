// The dissimilarity map as an SVG heat map: one cell per pair of models, labels on both axes, the value
// of the cell under the pointer (or keyboard focus) shown beside the map.
import { svg } from './charts.js';
import { viridis, css_color, value_range, gradient_css } from './colormap.js';
import { el, format_number } from './ui.js';

/// labels: n names; matrix: n×n distances. Returns the element holding the map, legend and readout.
export function heat_map(labels, matrix, measure_label) {
  const n = labels.length;
  const cell = Math.max(14, Math.min(88, Math.floor(560 / Math.max(n, 1))));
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
      // Large cells carry their value; the text is drawn over the cell and lets the pointer through.
      if (cell >= 44 && Number.isFinite(value)) {
        const t = (value - range.min) / span;
        row.append(svg('text', { x: label_space + j * cell + cell / 2, y: label_space + i * cell + cell / 2 + 4,
          'text-anchor': 'middle', class: 'heatmap-value', fill: t > 0.6 ? '#1d2330' : '#ffffff', 'pointer-events': 'none' },
        format_number(value, 3)));
      }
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

/// The heat map as a self-contained SVG document (styles inlined, white background).
export function standalone_svg(map) {
  const copy = map.cloneNode(true);
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.removeAttribute('id');
  for (const text of copy.querySelectorAll('text')) {
    text.setAttribute('font-family', 'sans-serif');
    text.setAttribute('font-size', '11');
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
