// What the end-to-end test reads off the page: pixels of the viewer's canvas and of thumbnails, and
// properties of them (a chair stands upright when its legs are at the bottom of the picture).
'use strict';

/// The pixels of a canvas drawn into a `width` × `height` 2D canvas: {width, height, data} (RGBA).
async function canvas_pixels(page, selector, width = null, height = null) {
  return page.evaluate(([sel, w, h]) => {
    const canvas = document.querySelector(sel);
    const copy = document.createElement('canvas');
    copy.width = w || canvas.width;
    copy.height = h || canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(canvas, 0, 0, copy.width, copy.height);
    return { width: copy.width, height: copy.height, data: Array.from(context.getImageData(0, 0, copy.width, copy.height).data) };
  }, [selector, width, height]);
}

/// Whether pixel i (of RGBA data) differs from the background (the first pixel) by more than `by`.
const unlike_background = (data, i, by) =>
  Math.abs(data[i] - data[0]) + Math.abs(data[i + 1] - data[1]) + Math.abs(data[i + 2] - data[2]) > by;

/// Fraction of a viewer canvas's pixels that differ from its background, distinct (quantized)
/// colours, the share of saturated pixels and the mean brightness of the covered ones.
async function canvas_statistics(page, selector = '#viewer canvas') {
  const { data } = await canvas_pixels(page, selector);
  let differing = 0;
  const colours = new Set();
  let saturated = 0;
  let brightness = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (!unlike_background(data, i, 24)) continue;
    const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
    differing += 1;
    brightness += (r + g + b) / 3;
    colours.add(`${r >> 4},${g >> 4},${b >> 4}`);
    if (Math.max(r, g, b) - Math.min(r, g, b) > 25) saturated += 1;
  }
  const covered_pixels = Math.max(differing, 1);
  return { covered: differing / (data.length / 4), colours: colours.size, saturated: saturated / covered_pixels,
    brightness: brightness / covered_pixels };
}

/// A coarse mask (cells × cells) of where a viewer canvas shows something other than its background.
async function canvas_mask(page, selector, cells = 48) {
  const { data } = await canvas_pixels(page, selector, cells, cells);
  const mask = [];
  for (let i = 0; i < data.length; i += 4) mask.push(unlike_background(data, i, 30) ? 1 : 0);
  return mask;
}

/// Intersection over union of two masks.
function overlap(a, b) {
  let both = 0;
  let either = 0;
  for (let i = 0; i < a.length; ++i) {
    both += a[i] & b[i];
    either += a[i] | b[i];
  }
  return either ? both / either : 1;
}

/// For each pixel row of a PNG at `url`, how many pixels are not the white background.
async function row_widths(page, url) {
  return page.evaluate(async (address) => {
    const response = await fetch(address, { cache: 'no-store' });
    const bitmap = await createImageBitmap(await response.blob());
    const canvas = document.createElement('canvas');
    canvas.width = bitmap.width;
    canvas.height = bitmap.height;
    const context = canvas.getContext('2d');
    context.drawImage(bitmap, 0, 0);
    const { data } = context.getImageData(0, 0, bitmap.width, bitmap.height);
    const widths = [];
    for (let y = 0; y < bitmap.height; ++y) {
      let count = 0;
      for (let x = 0; x < bitmap.width; ++x) {
        const i = 4 * (y * bitmap.width + x);
        if (Math.min(data[i], data[i + 1], data[i + 2]) < 235) count += 1;
      }
      widths.push(count);
    }
    return widths;
  }, url);
}

/// A chair stands upright in a picture when the bottom quarter of its silhouette is thin (only legs)
/// and its widest row (the seat or the back) is in the upper part. {upright, bottom, widest_at}.
function chair_posture(widths) {
  const rows = widths.map((w, y) => [w, y]).filter(([w]) => w > 0).map(([, y]) => y);
  if (rows.length < 8) return { upright: false, bottom: 1, widest_at: 1 };
  const top = rows[0];
  const bottom_row = rows[rows.length - 1];
  const height = bottom_row - top + 1;
  const widest = Math.max(...widths);
  const widest_at = (widths.indexOf(widest) - top) / height;
  const quarter = Math.max(1, Math.floor(height / 4));
  const bottom = widths.slice(bottom_row - quarter + 1, bottom_row + 1).reduce((a, b) => a + b, 0) / quarter / widest;
  return { upright: bottom < 0.2 && widest_at < 0.7, bottom, widest_at };
}

/// Waits until the viewer has drawn the frames requested so far (it renders on animation frames).
async function next_frames(page) {
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

/// Whether an element lies wholly inside the viewport as the page is scrolled now.
async function in_viewport(page, selector) {
  return page.evaluate((sel) => {
    const element = document.querySelector(sel);
    if (!element) return false;
    const r = element.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= window.innerHeight && r.right <= window.innerWidth;
  }, selector);
}

module.exports = { canvas_statistics, canvas_mask, overlap, row_widths, chair_posture, next_frames, in_viewport };
