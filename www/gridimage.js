// A grid obstacle as a bitmap for the canvas: one pixel per cell, drawn
// scaled without smoothing, so a 512 × 512 map costs one drawImage rather
// than thousands of rectangles (render.js).

import { gridBits } from './grid.js';

/** Bitmaps of grid obstacles, by obstacle object (obstacles are replaced, never mutated). */
const images = new WeakMap();
/**
 * The last few bitmaps made, by content: a copy of the same grid (undo and
 * redo put back a cloned world; a saved or shared one is parsed anew) takes
 * the bitmap already made rather than drawing its cells again (a 2048 ×
 * 2048 map: about half a second on the page's thread).
 */
const recent = [];
const RECENT = 4;

/**
 * A canvas of `width × height` pixels, one per cell, occupied cells in
 * `colour` and free ones transparent, the grid's top row first: drawn with
 * drawImage (smoothing off) over the grid's box. Null for a malformed grid.
 */
export function gridImage(ob, colour) {
  const key = images.get(ob);
  if (key && key.colour === colour) return key.canvas;
  const same = recent.find((e) => e.colour === colour && e.width === ob.width && e.height === ob.height && e.cells === ob.cells);
  if (same) {
    images.set(ob, { colour, canvas: same.canvas });
    return same.canvas;
  }
  const bits = gridBits(ob);
  if (!bits || typeof document === 'undefined') return null;
  const canvas = document.createElement('canvas');
  canvas.width = ob.width;
  canvas.height = ob.height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  const img = ctx.createImageData(ob.width, ob.height);
  const probe = document.createElement('canvas').getContext('2d');
  probe.fillStyle = colour;
  probe.fillRect(0, 0, 1, 1);
  const [r, g, b] = probe.getImageData(0, 0, 1, 1).data;
  // One 32-bit write per occupied cell (RGBA in memory order: little-endian
  // on every platform browsers run on, checked below), found a set bit at a
  // time, and a byte of free cells skipped at once: a 4000 × 4000 map in
  // tens of ms, not hundreds.
  const little = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
  const fill = little ? ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0 : ((r << 24) | (g << 16) | (b << 8) | 255) >>> 0;
  const w = ob.width;
  const cells = w * ob.height;
  const px = new Uint32Array(img.data.buffer, img.data.byteOffset, cells);
  const top = ob.height - 1;
  for (let k = 0; k < bits.length; k++) {
    let byte = bits[k];
    while (byte !== 0) {
      const low = byte & -byte;
      const i = (k << 3) + 31 - Math.clz32(low);
      byte ^= low;
      if (i >= cells) break;
      // Cell i is column i % w of row i / w, counted from the bottom; the image's rows run from the top.
      const row = (i / w) | 0;
      px[(top - row) * w + (i - row * w)] = fill;
    }
  }
  ctx.putImageData(img, 0, 0);
  images.set(ob, { colour, canvas });
  recent.unshift({ colour, width: ob.width, height: ob.height, cells: ob.cells, canvas });
  recent.length = Math.min(recent.length, RECENT);
  return canvas;
}
