// Paint mode's model: walls painted as square cells of a grid aligned with the
// world origin, cell (i, j) covering [i·c, (i+1)·c] × [j·c, (j+1)·c] (m) for a
// cell size c.
//
// The cells are not kept anywhere but in the world itself, so saving, loading,
// undo and sharing need nothing extra: `readCells` recovers them from the
// obstacles (every `grid` obstacle of that cell size on that grid, and every
// rectangle whose corners lie on the grid, is painted cells), and `emitCells`
// turns a cell set back into obstacles: one `grid` obstacle where the module
// has that type, merged rectangles otherwise. `emitCells` is the one place
// that decides the emitted form.

import { gridBits, gridRuns, encodeCells } from './grid.js';

/** Default cell size (m). */
export const DEFAULT_CELL_M = 0.5;
/** Smallest and largest cell size (m) the page accepts. */
export const CELL_MIN_M = 0.05;
export const CELL_MAX_M = 10;
/** Most cells one stroke may touch (a guard against a tiny cell and a huge drag). */
export const MAX_STROKE_CELLS = 20000;

/** Key of cell (i, j) in a cell set. */
export function cellKey(i, j) {
  return `${i},${j}`;
}

/** [i, j] of a key made by `cellKey`. */
export function parseKey(key) {
  const k = key.indexOf(',');
  return [Number(key.slice(0, k)), Number(key.slice(k + 1))];
}

/** The cell [i, j] containing world point p (m). */
export function cellOf(p, cell) {
  return [Math.floor(p[0] / cell), Math.floor(p[1] / cell)];
}

/** The world box {min, max} (m) of cell (i, j). */
export function cellBox(i, j, cell) {
  return { min: [i * cell, j * cell], max: [(i + 1) * cell, (j + 1) * cell] };
}

/**
 * Every cell the segment a→b (m) passes through, in order, each once, with
 * 4-connected steps (a fast drag still paints an unbroken wall).
 */
export function cellsAlongSegment(a, b, cell) {
  let [i, j] = cellOf(a, cell);
  const [i1, j1] = cellOf(b, cell);
  const out = [[i, j]];
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const si = Math.sign(dx);
  const sj = Math.sign(dy);
  // Parameter t along a→b at which the next vertical / horizontal grid line is crossed.
  const next = (v, s, d, k) => (s === 0 ? Infinity : (((k + (s > 0 ? 1 : 0)) * cell) - v) / d);
  let tx = next(a[0], si, dx, i);
  let ty = next(a[1], sj, dy, j);
  const stepX = si === 0 ? Infinity : cell / Math.abs(dx);
  const stepY = sj === 0 ? Infinity : cell / Math.abs(dy);
  let guard = Math.abs(i1 - i) + Math.abs(j1 - j) + 2;
  while ((i !== i1 || j !== j1) && guard-- > 0) {
    if (tx <= ty) {
      i += si;
      tx += stepX;
    } else {
      j += sj;
      ty += stepY;
    }
    out.push([i, j]);
  }
  return out;
}

/** Whether v (m) is a whole multiple of `cell`, to rounding. */
function onGrid(v, cell) {
  const k = Math.round(v / cell);
  return Math.abs(v - k * cell) <= 1e-9 * Math.max(1, Math.abs(v));
}

/** Whether obstacle `ob` is painted cells of a `cell`-sized grid (an aligned rectangle or `grid` obstacle). */
export function isPainted(ob, cell) {
  if (ob?.type === 'grid') {
    return Math.abs(ob.resolution - cell) <= 1e-9 * cell && ob.origin.every((v) => onGrid(v, cell)) && gridBits(ob) !== null;
  }
  return (
    ob?.type === 'rect' &&
    ob.min.every((v) => onGrid(v, cell)) &&
    ob.max.every((v) => onGrid(v, cell)) &&
    ob.max[0] > ob.min[0] &&
    ob.max[1] > ob.min[1]
  );
}

/**
 * Splits an obstacle list into the painted cells of a `cell`-sized grid and
 * everything else (in order): {cells: Set of keys, rest: obstacles}.
 */
export function readCells(obstacles, cell) {
  const cells = new Set();
  const rest = [];
  for (const ob of obstacles) {
    if (!isPainted(ob, cell)) {
      rest.push(ob);
      continue;
    }
    if (ob.type === 'grid') {
      const di = Math.round(ob.origin[0] / cell);
      const dj = Math.round(ob.origin[1] / cell);
      for (const q of gridRuns(ob)) {
        for (let r = q.r0; r < q.r1; r++) for (let c = q.c0; c < q.c1; c++) cells.add(cellKey(di + c, dj + r));
      }
      continue;
    }
    const i0 = Math.round(ob.min[0] / cell);
    const j0 = Math.round(ob.min[1] / cell);
    const i1 = Math.round(ob.max[0] / cell);
    const j1 = Math.round(ob.max[1] / cell);
    if ((i1 - i0) * (j1 - j0) > MAX_STROKE_CELLS * 10) {
      // A huge aligned rectangle is a shape, not paint: leave it whole.
      rest.push(ob);
      continue;
    }
    for (let j = j0; j < j1; j++) for (let i = i0; i < i1; i++) cells.add(cellKey(i, j));
  }
  return { cells, rest };
}

/**
 * The obstacles that draw a cell set, in the given form: `'grid'`, one
 * `grid` obstacle over the cells' bounding box (none for no cells), or
 * `'rects'`, rectangles merged greedily (runs along x in each row, then
 * identical runs of consecutive rows stacked). The same cells always give
 * the same list.
 */
export function emitCells(cells, cell, form = 'rects') {
  if (form === 'grid') return emitGrid(cells, cell);
  const rows = new Map();
  for (const key of cells) {
    const [i, j] = parseKey(key);
    if (!rows.has(j)) rows.set(j, []);
    rows.get(j).push(i);
  }
  const js = [...rows.keys()].sort((a, b) => a - b);
  /** Open rectangles by run "i0,i1": {i0, i1, j0, j1}. */
  let open = new Map();
  const done = [];
  let prevJ = null;
  for (const j of js) {
    const is = rows.get(j).sort((a, b) => a - b);
    const runs = [];
    for (const i of is) {
      const last = runs[runs.length - 1];
      if (last && last[1] === i) last[1] = i + 1;
      else runs.push([i, i + 1]);
    }
    const next = new Map();
    for (const [i0, i1] of runs) {
      const key = `${i0},${i1}`;
      const r = prevJ === j - 1 ? open.get(key) : undefined;
      if (r) {
        r.j1 = j + 1;
        open.delete(key);
        next.set(key, r);
      } else {
        next.set(key, { i0, i1, j0: j, j1: j + 1 });
      }
    }
    for (const r of open.values()) done.push(r);
    open = next;
    prevJ = j;
  }
  for (const r of open.values()) done.push(r);
  done.sort((a, b) => a.j0 - b.j0 || a.i0 - b.i0);
  return done.map((r) => ({ type: 'rect', min: [snapM(r.i0 * cell), snapM(r.j0 * cell)], max: [snapM(r.i1 * cell), snapM(r.j1 * cell)] }));
}

/** v (m) rounded to a nanometre, so 3 × 0.1 is written 0.3. */
function snapM(v) {
  return Math.round(v * 1e9) / 1e9;
}

function emitGrid(cells, cell) {
  if (!cells.size) return [];
  let i0 = Infinity;
  let j0 = Infinity;
  let i1 = -Infinity;
  let j1 = -Infinity;
  for (const key of cells) {
    const [i, j] = parseKey(key);
    i0 = Math.min(i0, i);
    j0 = Math.min(j0, j);
    i1 = Math.max(i1, i);
    j1 = Math.max(j1, j);
  }
  const width = i1 - i0 + 1;
  const height = j1 - j0 + 1;
  return [{
    type: 'grid',
    origin: [snapM(i0 * cell), snapM(j0 * cell)],
    resolution: cell,
    width,
    height,
    cells: encodeCells(width, height, (c, r) => cells.has(cellKey(i0 + c, j0 + r))),
  }];
}

/**
 * Cells whose square comes within `radius` (m) of point p: painting them would
 * put a wall on the start or the goal.
 */
export function cellsNear(p, radius, cell) {
  const out = [];
  const [i0, j0] = cellOf([p[0] - radius, p[1] - radius], cell);
  const [i1, j1] = cellOf([p[0] + radius, p[1] + radius], cell);
  for (let j = j0; j <= j1; j++) {
    for (let i = i0; i <= i1; i++) {
      const b = cellBox(i, j, cell);
      const dx = Math.max(b.min[0] - p[0], 0, p[0] - b.max[0]);
      const dy = Math.max(b.min[1] - p[1], 0, p[1] - b.max[1]);
      if (Math.hypot(dx, dy) <= radius) out.push(cellKey(i, j));
    }
  }
  return out;
}

/**
 * The obstacle list after one stroke: `stroke` (Set of keys) painted (`erase`
 * false) or erased (`erase` true) on `obstacles`. Cells within `keepClear` of
 * any point in `clearOf` (start, goal) stay free. Returns {obstacles, changed,
 * skipped} (skipped: how many cells were left free for that reason). `form`
 * is the emitted form (see `emitCells`).
 */
export function applyStroke(obstacles, cell, stroke, erase, clearOf = [], keepClear = 0, form = 'rects') {
  const { cells, rest } = readCells(obstacles, cell);
  const blocked = new Set(clearOf.flatMap((p) => cellsNear(p, keepClear, cell)));
  let changed = false;
  let skipped = 0;
  for (const key of stroke) {
    if (erase) {
      if (cells.delete(key)) changed = true;
    } else if (blocked.has(key)) {
      if (!cells.has(key)) skipped += 1;
    } else if (!cells.has(key)) {
      cells.add(key);
      changed = true;
    }
  }
  return { obstacles: changed ? [...rest, ...emitCells(cells, cell, form)] : obstacles, changed, skipped };
}
