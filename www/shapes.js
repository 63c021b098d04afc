// Shape editing geometry for the editor: the handles of an obstacle and what
// dragging each one does (move a vertex, insert one at an edge's midpoint,
// resize a rectangle or a circle, rotate), and the crossing test that marks a
// polygon draft's bad edges. Points are [x, y] in the world frame (m);
// obstacles follow the scenario format. Every function returns new objects.

import { obstacleBox } from './geometry.js';

/** Corner and edge handles of a rectangle: which of min/max each coordinate follows. */
const RECT_HANDLES = [
  { sx: -1, sy: -1, cursor: 'nesw-resize' },
  { sx: 1, sy: -1, cursor: 'nwse-resize' },
  { sx: 1, sy: 1, cursor: 'nesw-resize' },
  { sx: -1, sy: 1, cursor: 'nwse-resize' },
  { sx: 0, sy: -1, cursor: 'ns-resize' },
  { sx: 1, sy: 0, cursor: 'ew-resize' },
  { sx: 0, sy: 1, cursor: 'ns-resize' },
  { sx: -1, sy: 0, cursor: 'ew-resize' },
];

/** Smallest rectangle side / circle radius (m) a handle drag leaves. */
export const MIN_SIZE_M = 0.05;

/**
 * The handles of one obstacle: [{kind, at, cursor, ...}], kind one of
 * 'vertex' (index), 'mid' (index: the edge from vertex index to the next),
 * 'rect' (sx, sy ∈ {-1, 0, 1}: the side each coordinate moves), 'radius'.
 */
export function handlesOf(ob) {
  switch (ob.type) {
    case 'rect': {
      const cx = (ob.min[0] + ob.max[0]) / 2;
      const cy = (ob.min[1] + ob.max[1]) / 2;
      const pick = (s, lo, mid, hi) => (s < 0 ? lo : s > 0 ? hi : mid);
      return RECT_HANDLES.map((h) => ({
        kind: 'rect',
        sx: h.sx,
        sy: h.sy,
        cursor: h.cursor,
        at: [pick(h.sx, ob.min[0], cx, ob.max[0]), pick(h.sy, ob.min[1], cy, ob.max[1])],
      }));
    }
    case 'circle':
      return [{ kind: 'radius', cursor: 'ew-resize', at: [ob.center[0] + ob.radius, ob.center[1]] }];
    case 'polygon':
    case 'wall': {
      const pts = ob.points;
      const out = pts.map((at, index) => ({ kind: 'vertex', index, at, cursor: 'crosshair' }));
      const edges = ob.type === 'polygon' ? pts.length : pts.length - 1;
      for (let index = 0; index < edges; index++) {
        const a = pts[index];
        const b = pts[(index + 1) % pts.length];
        out.push({ kind: 'mid', index, at: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], cursor: 'copy' });
      }
      return out;
    }
    default:
      return [];
  }
}

/** Obstacle `ob` with handle `h` dragged to p (m). */
export function dragHandle(ob, h, p) {
  switch (h.kind) {
    case 'vertex':
      return { ...ob, points: ob.points.map((q, i) => (i === h.index ? p : q)) };
    case 'mid': {
      const points = ob.points.slice();
      points.splice(h.index + 1, 0, p);
      return { ...ob, points };
    }
    case 'radius':
      return { ...ob, radius: Math.max(MIN_SIZE_M, Math.hypot(p[0] - ob.center[0], p[1] - ob.center[1])) };
    case 'rect': {
      const min = ob.min.slice();
      const max = ob.max.slice();
      const side = (s, axis) => {
        if (s < 0) min[axis] = p[axis];
        if (s > 0) max[axis] = p[axis];
      };
      side(h.sx, 0);
      side(h.sy, 1);
      // Dragging a side past the opposite one flips the rectangle instead of inverting it.
      for (const axis of [0, 1]) {
        if (min[axis] > max[axis]) [min[axis], max[axis]] = [max[axis], min[axis]];
        if (max[axis] - min[axis] < MIN_SIZE_M) {
          if ((axis === 0 ? h.sx : h.sy) < 0) min[axis] = max[axis] - MIN_SIZE_M;
          else max[axis] = min[axis] + MIN_SIZE_M;
        }
      }
      return { ...ob, min, max };
    }
    default:
      return ob;
  }
}

/** Point q rotated by `theta` (rad, counter-clockwise) about c. */
export function rotateAbout(q, c, theta) {
  const cs = Math.cos(theta);
  const sn = Math.sin(theta);
  const dx = q[0] - c[0];
  const dy = q[1] - c[1];
  // Rounded to a nanometre, so a quarter turn gives 0.5, not 0.49999999999999994.
  const tidy = (v) => Math.round(v * 1e9) / 1e9;
  return [tidy(c[0] + cs * dx - sn * dy), tidy(c[1] + sn * dx + cs * dy)];
}

/**
 * Obstacle `ob` rotated by `theta` (rad) about c (m). A rectangle stays a
 * rectangle at multiples of a quarter turn and becomes a 4-vertex polygon
 * otherwise (the format's rectangles are axis-aligned).
 */
export function rotateObstacle(ob, c, theta) {
  const rot = (q) => rotateAbout(q, c, theta);
  switch (ob.type) {
    case 'circle':
      return { ...ob, center: rot(ob.center) };
    case 'rect': {
      const corners = [ob.min, [ob.max[0], ob.min[1]], ob.max, [ob.min[0], ob.max[1]]].map(rot);
      const quarter = theta / (Math.PI / 2);
      if (Math.abs(quarter - Math.round(quarter)) < 1e-9) {
        const xs = corners.map((q) => q[0]);
        const ys = corners.map((q) => q[1]);
        return { ...ob, min: [Math.min(...xs), Math.min(...ys)], max: [Math.max(...xs), Math.max(...ys)] };
      }
      return { type: 'polygon', points: corners };
    }
    case 'polygon':
    case 'wall':
      return { ...ob, points: ob.points.map(rot) };
    default:
      return ob;
  }
}

/** Whether an obstacle can be rotated (every type of the format can). */
export function canRotate(ob) {
  return ['rect', 'circle', 'polygon', 'wall'].includes(ob?.type);
}

/** The box {min, max} (m) around several obstacles. */
export function groupBox(obstacles) {
  const min = [Infinity, Infinity];
  const max = [-Infinity, -Infinity];
  for (const ob of obstacles) {
    const b = obstacleBox(ob);
    min[0] = Math.min(min[0], b.min[0]);
    min[1] = Math.min(min[1], b.min[1]);
    max[0] = Math.max(max[0], b.max[0]);
    max[1] = Math.max(max[1], b.max[1]);
  }
  return { min, max };
}

/** Whether boxes a and b (each {min, max}) overlap. */
export function boxesOverlap(a, b) {
  return a.min[0] <= b.max[0] && b.min[0] <= a.max[0] && a.min[1] <= b.max[1] && b.min[1] <= a.max[1];
}

function orient(a, b, c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

function onSegment(a, b, p) {
  return (
    Math.min(a[0], b[0]) <= p[0] && p[0] <= Math.max(a[0], b[0]) &&
    Math.min(a[1], b[1]) <= p[1] && p[1] <= Math.max(a[1], b[1])
  );
}

/** Whether the closed segments a–b and c–d share a point. */
export function segmentsCross(a, b, c, d) {
  const o1 = orient(a, b, c);
  const o2 = orient(a, b, d);
  const o3 = orient(c, d, a);
  const o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (
    (o1 === 0 && onSegment(a, b, c)) || (o2 === 0 && onSegment(a, b, d)) ||
    (o3 === 0 && onSegment(c, d, a)) || (o4 === 0 && onSegment(c, d, b))
  );
}

/**
 * The edges of a polyline / ring that cross another edge of it (neighbours
 * share their common vertex and do not count). `points` are the vertices;
 * edge k runs from points[k] to points[k + 1] (and, when `closed`, the last
 * edge back to points[0]). Returns a Set of edge indices.
 */
export function crossingEdges(points, closed) {
  const n = points.length;
  const m = closed ? n : n - 1;
  const bad = new Set();
  if (n < 3) return bad;
  for (let a = 0; a < m; a++) {
    for (let b = a + 1; b < m; b++) {
      const adjacent = b === a + 1 || (closed && a === 0 && b === m - 1);
      const p = points[a];
      const q = points[(a + 1) % n];
      const r = points[b];
      const s = points[(b + 1) % n];
      if (adjacent) {
        // Neighbours touch at their shared vertex; they cross only when they fold back onto each other.
        const shared = b === a + 1 ? q : p;
        const other1 = b === a + 1 ? p : q;
        const other2 = b === a + 1 ? s : r;
        if (orient(shared, other1, other2) === 0 && dot(shared, other1, other2) > 0) {
          bad.add(a);
          bad.add(b);
        }
        continue;
      }
      if (segmentsCross(p, q, r, s)) {
        bad.add(a);
        bad.add(b);
      }
    }
  }
  return bad;
}

function dot(o, a, b) {
  return (a[0] - o[0]) * (b[0] - o[0]) + (a[1] - o[1]) * (b[1] - o[1]);
}
