// The scenario format's `grid` obstacle on the JavaScript side (the format
// itself is the core's `grid` module): decoding and encoding its `cells`
// bitset, and its occupied cells as merged rectangles for drawing and hit
// tests.
//
//   { "type": "grid", "origin": [x, y], "resolution": m, "width": w, "height": h, "cells": "base64" }
//
// Cell (column c, row r) is bit i = r·width + c of the bitset, bit i % 8
// (least significant first) of byte i / 8; rows run bottom to top, so the
// cell covers [x + c·m, x + (c+1)·m] × [y + r·m, y + (r+1)·m]. `cells` is
// standard base64 with padding of exactly ⌈width·height / 8⌉ bytes.

/** Decoded grids by obstacle object (obstacles are replaced, never mutated). */
const decoded = new WeakMap();
/** The last few decoded, by content (the bytes are read only: shared by copies of a grid). */
const recentBits = [];

/** The bitset of a grid obstacle as bytes (a Uint8Array of ⌈w·h/8⌉ bytes), or null when malformed. */
export function gridBits(ob) {
  if (decoded.has(ob)) return decoded.get(ob);
  // A copy of a grid decoded lately (an undo's cloned world): its bytes again.
  const same = recentBits.find((e) => e.width === ob.width && e.height === ob.height && e.cells === ob.cells);
  if (same) {
    decoded.set(ob, same.bits);
    return same.bits;
  }
  const bits = decodeCells(ob.cells, ob.width, ob.height);
  decoded.set(ob, bits);
  if (bits) {
    recentBits.unshift({ width: ob.width, height: ob.height, cells: ob.cells, bits });
    recentBits.length = Math.min(recentBits.length, 4);
  }
  return bits;
}

/** A `width`×`height` grid's `cells` as bytes (⌈w·h/8⌉), or null when it is not base64 of that length. */
export function decodeCells(cells, width, height) {
  try {
    const text = atob(cells);
    const n = Math.ceil((width * height) / 8);
    if (text.length !== n) return null;
    const bits = new Uint8Array(n);
    for (let k = 0; k < n; k++) bits[k] = text.charCodeAt(k);
    return bits;
  } catch {
    return null;
  }
}

/**
 * Writes `fill` (an RGBA pixel as a 32-bit word in memory order: `pixelWord`)
 * at the pixel of every occupied cell of `bits` (a decoded bitset, rows
 * bottom to top) in `img` (an ImageData of width × height, its top row
 * first): one 32-bit write per occupied cell, found a set bit at a time, and
 * a byte of free cells skipped at once (a 4000 × 4000 map in tens of ms, not
 * hundreds).
 */
export function fillGridPixels(img, bits, width, height, fill) {
  const w = width;
  const cells = w * height;
  const px = new Uint32Array(img.data.buffer, img.data.byteOffset, cells);
  const top = height - 1;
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
}

/** `[r, g, b]` (0–255) as an opaque RGBA pixel: a 32-bit word in memory order (little-endian on every platform browsers run on, checked). */
export function pixelWord([r, g, b]) {
  const little = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;
  return little ? ((255 << 24) | (b << 16) | (g << 8) | r) >>> 0 : ((r << 24) | (g << 16) | (b << 8) | 255) >>> 0;
}

/** Whether cell (c, r) of a decoded bitset of a `width`-column grid is occupied. */
export function bitAt(bits, width, c, r) {
  const i = r * width + c;
  return ((bits[i >> 3] >> (i & 7)) & 1) === 1;
}

/** The `cells` string of a `width`×`height` grid whose occupied cells are `occupied(c, r)`. */
export function encodeCells(width, height, occupied) {
  const bits = new Uint8Array(Math.ceil((width * height) / 8));
  for (let r = 0; r < height; r++) {
    for (let c = 0; c < width; c++) {
      if (!occupied(c, r)) continue;
      const i = r * width + c;
      bits[i >> 3] |= 1 << (i & 7);
    }
  }
  let text = '';
  for (let k = 0; k < bits.length; k += 0x8000) text += String.fromCharCode(...bits.subarray(k, k + 0x8000));
  return btoa(text);
}

/**
 * The occupied cells of a grid obstacle as merged rectangles [{c0, c1, r0, r1}]
 * (cell index ranges, end exclusive): runs along each row, stacked with
 * identical runs of the rows above.
 */
export function gridRuns(ob) {
  const bits = gridBits(ob);
  if (!bits) return [];
  const out = [];
  let open = new Map();
  for (let r = 0; r < ob.height; r++) {
    const next = new Map();
    let c = 0;
    while (c < ob.width) {
      if (!bitAt(bits, ob.width, c, r)) {
        c += 1;
        continue;
      }
      const c0 = c;
      while (c < ob.width && bitAt(bits, ob.width, c, r)) c += 1;
      const key = `${c0},${c}`;
      const run = open.get(key);
      if (run) {
        run.r1 = r + 1;
        open.delete(key);
        next.set(key, run);
      } else {
        next.set(key, { c0, c1: c, r0: r, r1: r + 1 });
      }
    }
    for (const run of open.values()) out.push(run);
    open = next;
  }
  for (const run of open.values()) out.push(run);
  return out;
}

/** The occupied cells of a grid obstacle as world rectangles [{min, max}] (m). */
export function gridRects(ob) {
  const [x, y] = ob.origin;
  const m = ob.resolution;
  return gridRuns(ob).map((q) => ({ min: [x + q.c0 * m, y + q.r0 * m], max: [x + q.c1 * m, y + q.r1 * m] }));
}

/**
 * A copy of grid obstacle `ob` with every occupied cell within `slack` (m)
 * of point p cleared, or `ob` itself when none is; null when no cell is left.
 */
export function clearCellsAt(ob, p, slack = 0) {
  return clearCellsNear(ob, [p], slack);
}

/**
 * `clearCellsAt` for several points at once (an eraser stroke's path between
 * two pointer events): the cells are encoded once, not once per point.
 */
export function clearCellsNear(ob, points, slack = 0) {
  const bits = gridBits(ob);
  if (!bits) return ob;
  const m = ob.resolution;
  let next = null;
  for (const p of points) {
    const c0 = Math.max(0, Math.floor((p[0] - slack - ob.origin[0]) / m));
    const c1 = Math.min(ob.width - 1, Math.floor((p[0] + slack - ob.origin[0]) / m));
    const r0 = Math.max(0, Math.floor((p[1] - slack - ob.origin[1]) / m));
    const r1 = Math.min(ob.height - 1, Math.floor((p[1] + slack - ob.origin[1]) / m));
    for (let r = r0; r <= r1; r++) {
      for (let c = c0; c <= c1; c++) {
        if (!bitAt(next ?? bits, ob.width, c, r)) continue;
        next ??= bits.slice();
        const i = r * ob.width + c;
        next[i >> 3] &= ~(1 << (i & 7));
      }
    }
  }
  if (!next) return ob;
  if (next.every((b) => b === 0)) return null;
  return { ...ob, cells: encodeCells(ob.width, ob.height, (c, r) => bitAt(next, ob.width, c, r)) };
}

/** Whether world point p (m) lies in an occupied cell of a grid obstacle, or within `slack` of one. */
export function gridHits(ob, p, slack = 0) {
  const bits = gridBits(ob);
  if (!bits) return false;
  const m = ob.resolution;
  const c0 = Math.floor((p[0] - slack - ob.origin[0]) / m);
  const c1 = Math.floor((p[0] + slack - ob.origin[0]) / m);
  const r0 = Math.floor((p[1] - slack - ob.origin[1]) / m);
  const r1 = Math.floor((p[1] + slack - ob.origin[1]) / m);
  for (let r = Math.max(0, r0); r <= Math.min(ob.height - 1, r1); r++) {
    for (let c = Math.max(0, c0); c <= Math.min(ob.width - 1, c1); c++) {
      if (bitAt(bits, ob.width, c, r)) return true;
    }
  }
  return false;
}
