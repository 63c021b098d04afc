// A grid obstacle as a bitmap for the canvas: one pixel per cell, drawn
// scaled without smoothing, so a 512 × 512 map costs one drawImage rather
// than thousands of rectangles (render.js).

import { gridBits, bitAt } from './grid.js';

/** Bitmaps of grid obstacles, by obstacle object (obstacles are replaced, never mutated). */
const images = new WeakMap();

/**
 * A canvas of `width × height` pixels, one per cell, occupied cells in
 * `colour` and free ones transparent, the grid's top row first: drawn with
 * drawImage (smoothing off) over the grid's box. Null for a malformed grid.
 */
export function gridImage(ob, colour) {
  const key = images.get(ob);
  if (key && key.colour === colour) return key.canvas;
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
  const px = img.data;
  for (let row = 0; row < ob.height; row++) {
    const y = ob.height - 1 - row;
    for (let c = 0; c < ob.width; c++) {
      if (!bitAt(bits, ob.width, c, row)) continue;
      const i = 4 * (y * ob.width + c);
      px[i] = r;
      px[i + 1] = g;
      px[i + 2] = b;
      px[i + 3] = 255;
    }
  }
  ctx.putImageData(img, 0, 0);
  images.set(ob, { colour, canvas });
  return canvas;
}
