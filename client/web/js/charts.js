// Small SVG figures.
import { format_number } from './ui.js';

const SVG = 'http://www.w3.org/2000/svg';

export function svg(tag, attributes = {}, ...children) {
  const node = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  for (const child of children) node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  return node;
}

/// The best-view selection curve: I(v̂,O)/I(V,O) after merging the first k best views (sec. 4.1).
export function ratio_chart(best) {
  const width = 320;
  const height = 170;
  const margin = { left: 44, right: 12, top: 14, bottom: 34 };
  const plot_w = width - margin.left - margin.right;
  const plot_h = height - margin.top - margin.bottom;
  const max_ratio = Math.max(1e-9, ...best.map((b) => b.ratio || 0));
  const x = (k) => margin.left + (best.length > 1 ? (k / (best.length - 1)) * plot_w : plot_w / 2);
  const y = (r) => margin.top + plot_h - (r / max_ratio) * plot_h;
  const points = best.map((b, k) => `${x(k).toFixed(1)},${y(b.ratio || 0).toFixed(1)}`).join(' ');
  const root = svg('svg', { viewBox: `0 0 ${width} ${height}`, class: 'chart', id: 'ratio-chart', role: 'img',
    'aria-label': 'VMI ratio of the merged best views against the number of views' },
  svg('title', {}, 'I(v̂,O)/I(V,O) against the number of best views merged'),
  svg('line', { x1: margin.left, y1: margin.top + plot_h, x2: margin.left + plot_w, y2: margin.top + plot_h, class: 'axis' }),
  svg('line', { x1: margin.left, y1: margin.top, x2: margin.left, y2: margin.top + plot_h, class: 'axis' }),
  svg('polyline', { points, class: 'series' }),
  svg('text', { x: margin.left - 6, y: margin.top + 4, class: 'tick', 'text-anchor': 'end' }, format_number(max_ratio, 2)),
  svg('text', { x: margin.left - 6, y: margin.top + plot_h, class: 'tick', 'text-anchor': 'end' }, '0'),
  svg('text', { x: margin.left + plot_w / 2, y: height - 4, class: 'label', 'text-anchor': 'middle' }, 'best views merged'),
  svg('text', { x: 12, y: margin.top + plot_h / 2, class: 'label', 'text-anchor': 'middle', transform: `rotate(-90 12 ${margin.top + plot_h / 2})` }, 'I(v̂,O)/I(V,O)'));
  best.forEach((b, k) => {
    root.append(svg('circle', { cx: x(k), cy: y(b.ratio || 0), r: 3.5, class: 'point' },
      svg('title', {}, `${k + 1} view${k ? 's' : ''}: ${format_number(b.ratio || 0, 4)}`)));
    root.append(svg('text', { x: x(k), y: margin.top + plot_h + 14, class: 'tick', 'text-anchor': 'middle' }, k + 1));
  });
  return root;
}
