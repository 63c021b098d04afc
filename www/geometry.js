// Small 2-D helpers for the editor: hit tests, moving (translating) obstacles, bounding
// boxes. Points are [x, y] in the world frame (m); obstacles follow the
// scenario format (polygon, circle, rect, wall, grid).

import { gridHits } from './grid.js';

/** Distance (m) from point p to the segment a–b. */
export function segmentDistance(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0;
  t = Math.max(0, Math.min(1, t));
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

function insideRing(p, ring) {
  let inside = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const [xi, yi] = ring[i];
    const [xj, yj] = ring[j];
    if ((yi > p[1]) !== (yj > p[1]) && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) {
      inside = !inside;
    }
  }
  return inside;
}

/**
 * Whether point p (m) lies inside obstacle `ob` or within `slack` metres of it.
 */
export function hitsObstacle(ob, p, slack = 0) {
  switch (ob.type) {
    case 'rect':
      return (
        p[0] >= ob.min[0] - slack && p[0] <= ob.max[0] + slack &&
        p[1] >= ob.min[1] - slack && p[1] <= ob.max[1] + slack
      );
    case 'circle':
      return Math.hypot(p[0] - ob.center[0], p[1] - ob.center[1]) <= ob.radius + slack;
    case 'polygon': {
      if (insideRing(p, ob.points)) return true;
      const n = ob.points.length;
      for (let i = 0; i < n; i++) {
        if (segmentDistance(p, ob.points[i], ob.points[(i + 1) % n]) <= slack) return true;
      }
      return false;
    }
    case 'grid':
      return gridHits(ob, p, slack);
    case 'wall': {
      const pts = ob.points;
      const reach = ob.thickness / 2 + slack;
      if (pts.length === 1) return Math.hypot(p[0] - pts[0][0], p[1] - pts[0][1]) <= reach;
      for (let i = 0; i + 1 < pts.length; i++) {
        if (segmentDistance(p, pts[i], pts[i + 1]) <= reach) return true;
      }
      return false;
    }
    default:
      return false;
  }
}

/** Most points a wall is resampled at by `cutWall` (a longer wall is cut at a coarser step). */
const CUT_MAX_POINTS = 20000;

/**
 * Wall obstacle `ob` with what lies under `points` (an eraser stroke's path, `slack` m wide)
 * cut away: its centre line is followed every min(5 cm, thickness / 2) and the stretches within
 * thickness / 2 + slack of a point are dropped (so what is left of the wall's body clears each
 * point by about `slack`). Returns `ob` itself when nothing is cut, else the pieces left (each
 * a wall of the same thickness and other fields, of at least two points: its ends where it was
 * cut, the wall's own vertices between; none when the whole wall went).
 */
export function cutWall(ob, points, slack = 0) {
  const reach = ob.thickness / 2 + slack;
  // (The stroke's box first: most of a long wall is far from a stroke's few hundred points.)
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs) - reach, Math.max(...xs) + reach, Math.min(...ys) - reach, Math.max(...ys) + reach];
  const near = (q) => q[0] >= x0 && q[0] <= x1 && q[1] >= y0 && q[1] <= y1 && points.some((p) => Math.hypot(q[0] - p[0], q[1] - p[1]) <= reach);
  const pts = ob.points;
  if (pts.length === 1) return near(pts[0]) ? [] : ob;
  if (!pts.some((_, i) => i + 1 < pts.length && points.some((p) => segmentDistance(p, pts[i], pts[i + 1]) <= reach))) return ob;
  let length = 0;
  for (let i = 0; i + 1 < pts.length; i++) length += Math.hypot(pts[i + 1][0] - pts[i][0], pts[i + 1][1] - pts[i][1]);
  const step = Math.max(Math.min(0.05, ob.thickness / 2), length / CUT_MAX_POINTS);
  // The centre line as [point, whether it is one of the wall's own vertices], every `step` or less.
  const line = [[pts[0], true]];
  for (let i = 0; i + 1 < pts.length; i++) {
    const [a, b] = [pts[i], pts[i + 1]];
    const n = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / step));
    for (let k = 1; k < n; k++) line.push([[a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n], false]);
    line.push([b, true]);
  }
  const pieces = [];
  let run = [];
  let cut = false;
  const flush = () => {
    // A piece keeps its ends and the wall's vertices between them (straight stretches stay two points).
    if (run.length >= 2) pieces.push({ ...ob, points: run.filter(([, own], k) => own || k === 0 || k === run.length - 1).map(([q]) => q) });
    run = [];
  };
  for (const entry of line) {
    if (near(entry[0])) {
      cut = true;
      flush();
    } else run.push(entry);
  }
  flush();
  return cut ? pieces : ob;
}

/** Index of the topmost obstacle under p (m), or -1. */
export function obstacleAt(obstacles, p, slack = 0) {
  for (let i = obstacles.length - 1; i >= 0; i--) {
    if (hitsObstacle(obstacles[i], p, slack)) return i;
  }
  return -1;
}

/**
 * A copy of obstacle `ob` moved by (dx, dy) metres. Its `motion` moves with
 * it: a waypoint loop's points and a rotation's centre (a bounce's box and an
 * oscillation's direction stay).
 */
export function translateObstacle(ob, dx, dy) {
  const mv = (q) => [q[0] + dx, q[1] + dy];
  let out;
  switch (ob.type) {
    case 'rect':
      out = { ...ob, min: mv(ob.min), max: mv(ob.max) };
      break;
    case 'circle':
      out = { ...ob, center: mv(ob.center) };
      break;
    case 'grid':
      out = { ...ob, origin: mv(ob.origin) };
      break;
    default:
      out = { ...ob, points: ob.points.map(mv) };
  }
  const m = ob.motion;
  if (m?.type === 'waypoints' && Array.isArray(m.points)) out.motion = { ...m, points: m.points.map(mv) };
  else if (m?.type === 'rotate' && Array.isArray(m.center)) out.motion = { ...m, center: mv(m.center) };
  return out;
}

/** Whether a scenario has anything that changes during a run: an obstacle's `motion` or `events`. */
export function isDynamicScenario(scenario) {
  if (!scenario) return false;
  return (Array.isArray(scenario.events) && scenario.events.length > 0) || (scenario.obstacles ?? []).some((ob) => ob?.motion);
}

/**
 * The scenario's `events` once its `count` own obstacles became the list `origin` describes: its
 * k-th obstacle is (all or a piece of) the old obstacle `origin[k]`, in the old order (an obstacle
 * deleted appears nowhere; a wall the eraser cut appears once per piece, `cutWall`). A
 * `remove_obstacle` follows its obstacle: renumbered when that moved (later obstacles move down past
 * deleted ones and up past the extra pieces of a cut one; those events add are numbered after the
 * scenario's own, so they move by the change of count); dropped when it was deleted (what it would
 * remove is gone); made one event per piece when it was cut, each with the same trigger (events that
 * fire at the same step act in list order). `{events, dropped, renumbered, split}`: `dropped` the
 * dropped events' positions in the old list, `renumbered` how many took another index, `split` how
 * many became one per piece.
 */
export function eventsAfterEdit(events, origin, count) {
  const now = new Map();
  origin.forEach((i, k) => {
    if (!now.has(i)) now.set(i, []);
    now.get(i).push(k);
  });
  const dropped = [];
  let renumbered = 0;
  let split = 0;
  const kept = [];
  (events ?? []).forEach((ev, k) => {
    const i = ev?.do?.type === 'remove_obstacle' ? ev.do.index : null;
    const at = !Number.isInteger(i) || i < 0 ? [i] : i >= count ? [i - count + origin.length] : (now.get(i) ?? []);
    if (at.length === 0) {
      dropped.push(k);
    } else if (at.length > 1) {
      split += 1;
      for (const index of at) kept.push({ ...ev, do: { ...ev.do, index } });
    } else if (at[0] !== i) {
      renumbered += 1;
      kept.push({ ...ev, do: { ...ev.do, index: at[0] } });
    } else {
      kept.push(ev);
    }
  });
  return { events: kept, dropped, renumbered, split };
}

/** Axis-aligned bounding box {min, max} (m) of one obstacle. */
export function obstacleBox(ob) {
  switch (ob.type) {
    case 'rect':
      return { min: ob.min, max: ob.max };
    case 'circle':
      return {
        min: [ob.center[0] - ob.radius, ob.center[1] - ob.radius],
        max: [ob.center[0] + ob.radius, ob.center[1] + ob.radius],
      };
    case 'grid':
      return {
        min: ob.origin,
        max: [ob.origin[0] + ob.width * ob.resolution, ob.origin[1] + ob.height * ob.resolution],
      };
    default: {
      const pad = ob.type === 'wall' ? ob.thickness / 2 : 0;
      const xs = ob.points.map((q) => q[0]);
      const ys = ob.points.map((q) => q[1]);
      return {
        min: [Math.min(...xs) - pad, Math.min(...ys) - pad],
        max: [Math.max(...xs) + pad, Math.max(...ys) + pad],
      };
    }
  }
}

/** Whether obstacle `ob`'s box (`obstacleBox`) reaches past the arena `bounds` ({min, max}, m). */
export function reachesPastBounds(ob, bounds) {
  const box = obstacleBox(ob);
  return box.min[0] < bounds.min[0] || box.min[1] < bounds.min[1] || box.max[0] > bounds.max[0] || box.max[1] > bounds.max[1];
}

/**
 * The region worth showing for a scenario (m): its bounds when it has some,
 * otherwise the box around start, goal and obstacles, with a margin.
 */
export function sceneBox(scenario) {
  if (scenario.bounds) return scenario.bounds;
  const min = [Math.min(scenario.start[0], scenario.goal[0]), Math.min(scenario.start[1], scenario.goal[1])];
  const max = [Math.max(scenario.start[0], scenario.goal[0]), Math.max(scenario.start[1], scenario.goal[1])];
  for (const ob of scenario.obstacles ?? []) {
    const b = obstacleBox(ob);
    min[0] = Math.min(min[0], b.min[0]);
    min[1] = Math.min(min[1], b.min[1]);
    max[0] = Math.max(max[0], b.max[0]);
    max[1] = Math.max(max[1], b.max[1]);
  }
  const margin = Math.max(1, 0.1 * Math.max(max[0] - min[0], max[1] - min[1]));
  return { min: [min[0] - margin, min[1] - margin], max: [max[0] + margin, max[1] + margin] };
}

/** Rotates vector v by angle `theta` (rad): F_R → world frame with the heading. */
export function rotate(v, theta) {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  return [c * v[0] - s * v[1], s * v[0] + c * v[1]];
}

/**
 * Marching squares: the line segments where a row-major grid of `cols`×`rows`
 * samples crosses `level`. Sample (i, j) sits at world point `at(i, j)`.
 * Returns a flat array [x0, y0, x1, y1, ...] of segment endpoints (m).
 *
 * With `rhoMax` (µNav's ρmax, m) the values are U(ρ) = (1/ρ − 1/ρmax)² of
 * eq. (1) (`sampleField`): the crossing is found by interpolating the
 * distances ρ (linear across a wall's face, where U is not: U's own
 * interpolation put the line up to a third of a cell too far out), and an
 * edge from a sample inside an obstacle (U = Infinity) is crossed ρ − ρ_L
 * from its outer sample (without `rhoMax`: half-way). Interpolating U there
 * gave NaN (∞ / ∞), which the canvas skips — so the next segment was drawn
 * from the last point: straight dashed lines across a map whose walls are
 * thinner than the field's cells.
 */
export function contour(values, cols, rows, level, at, rhoMax = null) {
  const out = [];
  const distance = (u) => (u > 0 ? 1 / (Math.sqrt(u) + 1 / rhoMax) : rhoMax);
  const inner = rhoMax > 0 ? distance(level) : NaN;
  /** Appends the point where the edge from sample (i0, j0) to (i1, j1) crosses the level. */
  const cross = (i0, j0, i1, j1) => {
    const a = values[j0 * cols + i0];
    const b = values[j1 * cols + i1];
    const p = at(i0, j0);
    const q = at(i1, j1);
    let t;
    if (a === b) t = 0.5;
    else if (Number.isFinite(a) && Number.isFinite(b)) {
      // With ρmax, the distances are interpolated (linear across a wall's face, where U is steep).
      if (inner > 0) {
        const da = distance(a);
        const db = distance(b);
        t = da === db ? 0.5 : (inner - da) / (db - da);
      } else t = (level - a) / (b - a);
    } else {
      // One end inside an obstacle; the other (below the level) is ρ from it.
      const outer = Number.isFinite(a) ? a : b;
      const length = Math.hypot(q[0] - p[0], q[1] - p[1]);
      const u = inner > 0 && length > 0 ? Math.min(1, Math.max(0, (distance(outer) - inner) / length)) : 0.5;
      t = Number.isFinite(a) ? u : 1 - u;
    }
    out.push(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]));
  };
  /** Appends the crossing on edge `e` of cell (i, j): 0 bottom, 1 right, 2 top, 3 left. */
  const edge = (e, i, j) => {
    if (e === 0) cross(i, j, i + 1, j);
    else if (e === 1) cross(i + 1, j, i + 1, j + 1);
    else if (e === 2) cross(i, j + 1, i + 1, j + 1);
    else cross(i, j, i, j + 1);
  };
  for (let j = 0; j + 1 < rows; j++) {
    const row = j * cols;
    // Corner bits of the cell's left side, carried to the next cell (its right side is the next one's left).
    let b0 = values[row] >= level ? 1 : 0;
    let b3 = values[row + cols] >= level ? 8 : 0;
    for (let i = 0; i + 1 < cols; i++) {
      const b1 = values[row + i + 1] >= level ? 2 : 0;
      const b2 = values[row + cols + i + 1] >= level ? 4 : 0;
      const code = b0 | b1 | b2 | b3;
      b0 = b1 >> 1;
      b3 = b2 << 1;
      if (code === 0 || code === 15) continue;
      const k = 4 * code;
      edge(CONTOUR_EDGES[k], i, j);
      edge(CONTOUR_EDGES[k + 1], i, j);
      if (CONTOUR_EDGES[k + 2] >= 0) {
        edge(CONTOUR_EDGES[k + 2], i, j);
        edge(CONTOUR_EDGES[k + 3], i, j);
      }
    }
  }
  return out;
}

/**
 * The U = UL line of a sampled field ({values, cols, rows, box, rho_max}:
 * render.js `setField`) at level `ul`: `contour`'s segments (m), each
 * sample at the centre of its cell of `box`. render.js traces it on the
 * page's thread, contour-worker.js for a large map's world: the same
 * segments.
 */
export function fieldContour(field, ul) {
  const { box, cols, rows } = field;
  const rhoMax = field.rho_max > 0 ? field.rho_max : 1;
  const dx = (box.max[0] - box.min[0]) / cols;
  const dy = (box.max[1] - box.min[1]) / rows;
  const at = (i, j) => [box.min[0] + (i + 0.5) * dx, box.min[1] + (j + 0.5) * dy];
  return contour(field.values, cols, rows, ul, at, rhoMax);
}

/**
 * `fieldContour`'s segments (m) in canvas CSS px through the view
 * {cx, cy, scale} of a `width` × `height` CSS px canvas, as `strokeContour`
 * takes them. Segments wholly off the canvas are left out: the canvas
 * dashes a path before it clips it, so zoomed in on a large map the
 * off-screen part of the line cost most of a stroke (150 ms a view change
 * on a 1024 × 1024 map). Each segment is a path of its own (its dashes
 * start at its first point): leaving others out changes no pixel.
 */
export function contourToCanvas(s, view, width, height) {
  const xy = new Float64Array(s.length);
  // World → canvas CSS px (render.js toScreen, inlined: no arrays per point).
  const { cx, cy, scale } = view;
  const ox = width / 2 - cx * scale;
  const oy = height / 2 + cy * scale;
  const x1 = width + 2;
  const y1 = height + 2;
  let n = 0;
  for (let k = 0; k + 3 < s.length; k += 4) {
    const ax = ox + s[k] * scale;
    const ay = oy - s[k + 1] * scale;
    const bx = ox + s[k + 2] * scale;
    const by = oy - s[k + 3] * scale;
    if ((ax < -2 && bx < -2) || (ax > x1 && bx > x1) || (ay < -2 && by < -2) || (ay > y1 && by > y1)) continue;
    xy[n] = ax;
    xy[n + 1] = ay;
    xy[n + 2] = bx;
    xy[n + 3] = by;
    n += 4;
  }
  return n === xy.length ? xy : xy.slice(0, n);
}

/**
 * Strokes the U = UL line as the page shows it: `xy` the segments' endpoints
 * in canvas CSS px ([x0, y0, x1, y1, ...]: `contour`'s, through the view),
 * onto a transparent canvas of `dpr` device px per CSS px, which it clears
 * first. render.js strokes it on the page's thread, contour-worker.js on an
 * OffscreenCanvas: the same calls, the same pixels.
 */
export function strokeContour(ctx, xy, dpr) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.strokeStyle = '#111111';
  ctx.lineWidth = 1.25;
  ctx.setLineDash([4, 3]);
  ctx.beginPath();
  for (let k = 0; k + 3 < xy.length; k += 4) {
    ctx.moveTo(xy[k], xy[k + 1]);
    ctx.lineTo(xy[k + 2], xy[k + 3]);
  }
  ctx.stroke();
  ctx.setLineDash([]);
}

/**
 * The edges (0 bottom, 1 right, 2 top, 3 left) each marching-squares case
 * joins, four per case (corner bits: 1 at (i, j), 2 at (i + 1, j), 4 at
 * (i + 1, j + 1), 8 at (i, j + 1)); −1: the case has one segment.
 */
const CONTOUR_EDGES = Int8Array.from([
  -1, -1, -1, -1, 3, 0, -1, -1, 0, 1, -1, -1, 3, 1, -1, -1,
  1, 2, -1, -1, 3, 2, 0, 1, 0, 2, -1, -1, 3, 2, -1, -1,
  2, 3, -1, -1, 2, 0, -1, -1, 0, 3, 2, 1, 2, 1, -1, -1,
  1, 3, -1, -1, 1, 0, -1, -1, 0, 3, -1, -1, -1, -1, -1, -1,
]);

/**
 * How far (px) the rectangle `w` × `h` centred at `c` and turned by `angle`
 * (rad) reaches into the things to avoid: discs `{x, y, r}` and axis-aligned
 * boxes `{x0, y0, x1, y1}` (canvas px). 0: it touches none of them.
 */
export function labelOverlap(c, w, h, angle, avoid) {
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  const hw = w / 2;
  const hh = h / 2;
  let total = 0;
  for (const a of avoid) {
    if (a.r !== undefined) {
      // The disc's centre in the label's frame, and the label's point nearest it.
      const dx = a.x - c[0];
      const dy = a.y - c[1];
      const u = dx * cos + dy * sin;
      const v = -dx * sin + dy * cos;
      const nu = Math.max(-hw, Math.min(hw, u));
      const nv = Math.max(-hh, Math.min(hh, v));
      const d = Math.hypot(u - nu, v - nv);
      if (d < a.r) total += a.r - d;
    } else {
      // Separating axes: the box's two and the label's two; the overlap is the smallest.
      const corners = [[-hw, -hh], [hw, -hh], [hw, hh], [-hw, hh]].map(([u, v]) => [c[0] + u * cos - v * sin, c[1] + u * sin + v * cos]);
      const box = [[a.x0, a.y0], [a.x1, a.y0], [a.x1, a.y1], [a.x0, a.y1]];
      let least = Infinity;
      for (const [ax, ay] of [[1, 0], [0, 1], [cos, sin], [-sin, cos]]) {
        const span = (pts) => {
          let lo = Infinity;
          let hi = -Infinity;
          for (const [x, y] of pts) {
            const p = x * ax + y * ay;
            lo = Math.min(lo, p);
            hi = Math.max(hi, p);
          }
          return [lo, hi];
        };
        const [l1, h1] = span(corners);
        const [l2, h2] = span(box);
        least = Math.min(least, Math.min(h1, h2) - Math.max(l1, l2));
        if (least <= 0) break;
      }
      if (least > 0) total += least;
    }
  }
  return total;
}

/**
 * Where a label `w` × `h` px goes along the segment a → b (canvas px): on
 * one side of it, parallel to it and upright, at `gap` px from it, at the
 * first of a few places along it (from near `a` outwards, then either side)
 * that touches none of `avoid` (discs and boxes, `labelOverlap`), stays
 * inside `bounds` ({width, height}) and, by `covers(points)` (how many of
 * the label's sample points, canvas px, lie on something it had better not
 * hide, e.g. obstacles), covers nothing; else, of the places that touch
 * no marker, the one that covers least. Returns {x, y, angle} (the label's
 * centre and turn), or null when the segment is too short to hold it or
 * every place touches a marker (no label then: the key names the line).
 */
export function placeLineLabel(a, b, w, h, avoid, bounds, { gap = 3, covers = null } = {}) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len = Math.hypot(dx, dy);
  if (!(len > w)) return null;
  const ang = Math.atan2(dy, dx);
  // Upright: the text never reads upside down.
  const angle = Math.abs(ang) > Math.PI / 2 ? ang + Math.PI : ang;
  const cos = Math.cos(angle);
  const sin = Math.sin(angle);
  // The label's "up" (its −v direction) in canvas px.
  const up = [sin, -cos];
  const edge = (w / 2) / len;
  const ts = [0.18, 0.3, 0.42, 0.55, 0.68, 0.8, 0.1, 0.9].filter((t) => t >= edge && t <= 1 - edge);
  if (!ts.length) ts.push(0.5);
  const margin = 2;
  const ex = (Math.abs(cos) * w + Math.abs(sin) * h) / 2;
  const ey = (Math.abs(sin) * w + Math.abs(cos) * h) / 2;
  const outside = (c) => {
    if (!bounds) return 0;
    return Math.max(0, margin + ex - c[0]) + Math.max(0, c[0] + ex + margin - bounds.width) + Math.max(0, margin + ey - c[1]) + Math.max(0, c[1] + ey + margin - bounds.height);
  };
  // Sample points of the label (a 5 × 3 lattice over its box), for `covers`.
  const samples = (c) => {
    const pts = [];
    for (let i = 0; i < 5; i++) {
      for (let j = 0; j < 3; j++) {
        const u = (i / 4 - 0.5) * w;
        const v = (j / 2 - 0.5) * h;
        pts.push([c[0] + u * cos - v * sin, c[1] + u * sin + v * cos]);
      }
    }
    return pts;
  };
  let best = null;
  for (const t of ts) {
    for (const side of [1, -1]) {
      const off = side * (gap + h / 2);
      const c = [a[0] + dx * t + up[0] * off, a[1] + dy * t + up[1] * off];
      // Less than half a pixel into a marker counts as clear.
      const touch = labelOverlap(c, w, h, angle, avoid) + outside(c);
      const clash = touch < 0.5 ? 0 : touch;
      const hidden = covers ? covers(samples(c)) : 0;
      if (!best || clash < best.clash || (clash === best.clash && hidden < best.hidden)) best = { x: c[0], y: c[1], angle, clash, hidden };
      if (clash === 0 && hidden === 0) return best;
    }
  }
  return best.clash === 0 ? best : null;
}
