// A grid obstacle as a bitmap for the canvas: one pixel per cell, drawn
// scaled without smoothing, so a 512 × 512 map costs one drawImage rather
// than thousands of rectangles (render.js). A large grid's bitmap is made in
// a worker (gridimage-worker.js) when the caller can wait for it.

import { gridBits, fillGridPixels, pixelWord } from './grid.js';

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

/** What `gridImage` answers while the grid's bitmap is being made in the worker: draw nothing of it yet. */
export const PENDING = Object.freeze({ pending: true });

/**
 * Grids of at least this many cells get their bitmap from the worker when
 * the caller passes `ready` (a 1024 × 1024 map; below, the page's own
 * decoding and drawing take a few tens of ms at most). Settable for tests.
 */
export const gridImageWorker = { cells: 1 << 20, worker: null, broken: false, nextId: 1, made: 0 };
/** Bitmaps being made: {id, colour, width, height, cells, waiters: Set of `ready` callbacks}. */
const jobs = [];

const sameGrid = (e, ob, colour) => e.colour === colour && e.width === ob.width && e.height === ob.height && e.cells === ob.cells;

/** `colour` (any CSS colour) as [r, g, b], by the canvas's own parsing. */
function rgbOf(colour) {
  const probe = document.createElement('canvas').getContext('2d');
  probe.fillStyle = colour;
  probe.fillRect(0, 0, 1, 1);
  const [r, g, b] = probe.getImageData(0, 0, 1, 1).data;
  return [r, g, b];
}

function remember(ob, colour, canvas) {
  images.set(ob, { colour, canvas });
  recent.unshift({ colour, width: ob.width, height: ob.height, cells: ob.cells, canvas });
  recent.length = Math.min(recent.length, RECENT);
}

/** The worker that makes bitmaps, started at first use; null where it cannot run (then the page makes them). */
function imageWorker() {
  const w = gridImageWorker;
  if (w.broken) return null;
  if (w.worker) return w.worker;
  if (typeof Worker !== 'function' || typeof createImageBitmap !== 'function' || typeof ImageData !== 'function') return null;
  try {
    w.worker = new Worker(new URL('./gridimage-worker.js', import.meta.url), { type: 'module' });
  } catch {
    w.broken = true;
    return null;
  }
  w.worker.onmessage = (e) => {
    const k = jobs.findIndex((j) => j.id === e.data.id);
    if (k < 0) return;
    const [job] = jobs.splice(k, 1);
    // A malformed grid has no bitmap (null, as when drawn on the page); it is not asked for again.
    const bitmap = e.data.bitmap ?? null;
    if (bitmap) gridImageWorker.made += 1;
    recent.unshift({ colour: job.colour, width: job.width, height: job.height, cells: job.cells, canvas: bitmap });
    recent.length = Math.min(recent.length, RECENT);
    for (const ready of job.waiters) ready();
  };
  // The worker could not start (no module workers here) or died: the page makes the bitmaps, these too.
  w.worker.onerror = () => {
    w.broken = true;
    w.worker?.terminate();
    w.worker = null;
    for (const job of jobs.splice(0)) for (const ready of job.waiters) ready();
  };
  return w.worker;
}

/**
 * A bitmap of `width × height` pixels, one per cell, occupied cells in
 * `colour` and free ones transparent, the grid's top row first: drawn with
 * drawImage (smoothing off) over the grid's box. Null for a malformed grid.
 * With `ready`, a large grid's bitmap is made in the worker: `PENDING` is
 * answered until it is, then `ready()` is called (draw again).
 */
export function gridImage(ob, colour, ready = null) {
  const key = images.get(ob);
  if (key && key.colour === colour) return key.canvas;
  const same = recent.find((e) => sameGrid(e, ob, colour));
  if (same) {
    images.set(ob, { colour, canvas: same.canvas });
    return same.canvas;
  }
  if (typeof document === 'undefined') return null;
  if (ready && ob.width * ob.height >= gridImageWorker.cells) {
    const job = jobs.find((j) => sameGrid(j, ob, colour));
    if (job) {
      job.waiters.add(ready);
      return PENDING;
    }
    const worker = imageWorker();
    if (worker) {
      const id = gridImageWorker.nextId++;
      jobs.push({ id, colour, width: ob.width, height: ob.height, cells: ob.cells, waiters: new Set([ready]) });
      worker.postMessage({ id, width: ob.width, height: ob.height, cells: ob.cells, fill: pixelWord(rgbOf(colour)) });
      return PENDING;
    }
  }
  const bits = gridBits(ob);
  if (!bits) return null;
  const canvas = document.createElement('canvas');
  canvas.width = ob.width;
  canvas.height = ob.height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  const img = ctx.createImageData(ob.width, ob.height);
  fillGridPixels(img, bits, ob.width, ob.height, pixelWord(rgbOf(colour)));
  ctx.putImageData(img, 0, 0);
  remember(ob, colour, canvas);
  return canvas;
}
