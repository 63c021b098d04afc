// Drawing of dynamic worlds (the scenario format's `motion` and `events`;
// docs/JS_API.md, "Dynamic worlds"): every frame, the obstacles that may
// differ from the scenario (`sim.dynamicObstacles()`, each as
// `sim.obstacleNow(i)`: only those, so a 512 × 512 map costs nothing more;
// in replay `sim.obstacleAt(i, step)`, where they were at the recorded step),
// the path of each motion, faint (`sim.motionPaths()`, read again only after
// an edit), and the events' regions and targets. The renderer's static layer
// leaves those obstacles out (`hidden`). Used by the demo page (app.js,
// dynamic.js) and by `<munav-sim>`.
//
// Compare mode: every run has its own world clock (a finished run's clock
// stops) and its own events (an `enter` trigger fires for the robot that
// entered). The world drawn is that of the first run still running (the
// world the moving robots are in; the first run once all have finished); a
// moving obstacle of another running run that is elsewhere in its world is
// drawn as a dashed outline in that run's colour.

import { obstacleBox } from './geometry.js';
import { gridImage, PENDING } from './gridimage.js';

const COLORS = {
  moving: '#6b5b95',
  movingEdge: '#3f345c',
  still: '#3d4753',
  stillEdge: '#20262d',
  path: 'rgba(52, 40, 88, 0.8)',
  selected: '#f39c12',
  event: 'rgba(200, 60, 120, 0.8)',
};

/** The run whose world is drawn: the first still running, else the first. */
export function drawnRun(runs) {
  return runs.find((r) => r.sim.status() === 'running') ?? runs[0] ?? null;
}

/** Centre (m) of an obstacle's bounding box. */
export function boxCentre(ob) {
  const b = obstacleBox(ob);
  return [(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2];
}

export class DynamicLayer {
  constructor() {
    /** Indices drawn per frame last time (the static layer was drawn without them). */
    this.hiddenKey = '';
    /** `motionPaths()` of the drawn run, and what it was read for. */
    this.paths = [];
    this.pathsKey = '';
    /** Bumped by every live edit that can change a motion's path. */
    this.version = 0;
    /** The last frame's world: {run, now: [index, obstacle|null][], hidden, ghosts, time}. */
    this.last = null;
    /** Grid bitmaps of live-edited grids, by index (decoded once per cell content). */
    this.grids = new Map();
  }

  /** Whether the drawn world has an obstacle that moves on its own (a motion path). */
  moving() {
    return Boolean(this.last?.now.some(([i, ob]) => ob && this.paths?.[i]));
  }

  /** A live edit moved or changed a motion: its path is read again. */
  edited() {
    this.version += 1;
  }

  /**
   * Reads this frame's world from the runs. Returns what the renderer's
   * frame takes: `hidden` (the scenario's obstacle indices the static layer
   * leaves out) and `draw(ctx, renderer)`; tells the renderer to redraw its
   * static layer when that set changed. `opts`: {epoch (the runner's),
   * replay (the recorded step drawn, or null for the run now: obstacles and
   * goal are then where they were at that step, `obstacleAt` / `goalAt`),
   * selected (indices), events (draw their regions), carry (the robot being
   * pushed: {from, robot}, drawn as an arrow), states (the runs'
   * `state()`s, for the goal now)}. Also returns `goalNow` (the goal, when an
   * event moved it) and `run` (the run drawn).
   */
  prepare(renderer, scenario, runs, opts = {}) {
    const run = drawnRun(runs);
    if (!run) {
      this.last = null;
      return { hidden: null, draw: null, goalNow: null, run: null };
    }
    const sim = run.sim;
    const step = Number.isFinite(opts.replay) ? opts.replay : null;
    const at = (s, i) => (step == null ? s.obstacleNow(i) : s.obstacleAt(i, step));
    const idx = Array.from(sim.dynamicObstacles());
    const now = idx.map((i) => [i, at(sim, i)]);
    const count = scenario.obstacles.length;
    const hidden = new Set(idx.filter((i) => i < count));
    const key = idx.join(',');
    if (key !== this.hiddenKey) {
      this.hiddenKey = key;
      renderer.worldChanged();
    }
    const pathsKey = `${opts.epoch ?? 0}:${this.version}:${runs.indexOf(run)}:${key}`;
    if (pathsKey !== this.pathsKey) {
      this.pathsKey = pathsKey;
      this.paths = idx.length ? sim.motionPaths() : [];
    }
    const ghosts = [];
    if (runs.length > 1 && idx.length) {
      const mine = new Map(now.map(([i, ob]) => [i, JSON.stringify(ob)]));
      for (const other of runs) {
        if (other === run || other.sim.status() !== 'running') continue;
        for (const i of other.sim.dynamicObstacles()) {
          const ob = at(other.sim, i);
          if (ob && mine.get(i) !== JSON.stringify(ob)) ghosts.push({ colour: other.color, ob });
        }
      }
    }
    // The goal now: an event may have moved it (the page's scenario keeps the goal as written).
    const st = opts.states?.[runs.indexOf(run)] ?? null;
    const goal = step != null ? sim.goalAt(step) : Array.isArray(st?.goal) ? st.goal : null;
    const goalMoved = goal && (goal[0] !== scenario.goal[0] || goal[1] !== scenario.goal[1]);
    // A run's clock stops when it finishes: a later step is its last.
    const time = step == null ? sim.time() : Math.min(sim.time(), step * (scenario.dt ?? 0.05));
    this.last = { run, now, hidden, ghosts, time, goalFrom: goalMoved ? scenario.goal : null };
    const selected = opts.selected ?? [];
    const push = opts.carry ? { from: opts.carry.from, to: opts.carry.robot } : null;
    return {
      hidden,
      goalNow: goalMoved ? goal : null,
      run,
      draw: (ctx, r) => this.draw(ctx, r, scenario, { selected, events: opts.events !== false, push }),
    };
  }

  /** Draws the paths, the obstacles as they are now, other runs' ghosts, the selection and the events. */
  draw(ctx, r, scenario, { selected, events, push }) {
    const last = this.last;
    if (!last) return;
    ctx.save();
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    // The motions' paths, faint, under the obstacles.
    ctx.strokeStyle = COLORS.path;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([5, 5]);
    for (const [i, ob] of last.now) {
      const p = this.paths?.[i];
      if (!ob || !p || p.length < 4) continue;
      ctx.beginPath();
      for (let k = 0; k + 1 < p.length; k += 2) {
        const [x, y] = r.toScreen([p[k], p[k + 1]]);
        if (k === 0) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    if (events && Array.isArray(scenario.events) && scenario.events.length) drawEvents(ctx, r, scenario);
    // The obstacles where they are now (in replay: where they were then).
    for (const [i, ob] of last.now) {
      if (!ob) continue;
      const moving = Boolean(this.paths?.[i]);
      this.fill(ctx, r, ob, i, moving ? COLORS.moving : COLORS.still, moving ? COLORS.movingEdge : COLORS.stillEdge);
    }
    for (const g of last.ghosts) {
      r.obstaclePath(ctx, g.ob);
      ctx.setLineDash([4, 3]);
      ctx.strokeStyle = g.colour;
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    ctx.setLineDash([]);
    // A selected obstacle that moves: outlined where it is now (the editor's
    // handles stay on its shape as written, at t = 0, which is what they edit).
    const sel = new Set(selected);
    for (const [i, ob] of last.now) {
      if (!ob || !sel.has(i)) continue;
      r.obstaclePath(ctx, ob);
      ctx.strokeStyle = COLORS.selected;
      ctx.lineWidth = 2.5;
      ctx.stroke();
    }
    if (push?.to) drawPush(ctx, r, push.from, push.to);
    if (last.goalFrom) {
      // Where the goal was before an event moved it.
      const [x, y] = r.toScreen(last.goalFrom);
      ctx.strokeStyle = 'rgba(215, 48, 31, 0.6)';
      ctx.lineWidth = 2;
      ctx.setLineDash([3, 3]);
      ctx.beginPath();
      ctx.arc(x, y, 9, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    ctx.restore();
  }

  /** One obstacle as it is now, in `colour` (a wall stroked at its thickness, a grid as its bitmap). */
  fill(ctx, r, ob, i, colour, edge) {
    if (ob.type === 'grid') {
      let g = this.grids.get(i);
      if (!g || g.cells !== ob.cells || g.width !== ob.width || g.colour !== colour || g.bitmap === PENDING) {
        // Drawn every frame: a large map's bitmap is asked for again until the worker has made it.
        g = { cells: ob.cells, width: ob.width, colour, bitmap: gridImage(ob, colour, r.gridReady) };
        this.grids.set(i, g);
      }
      if (!g.bitmap || g.bitmap === PENDING) return;
      const [x0, y0] = r.toScreen([ob.origin[0], ob.origin[1] + ob.height * ob.resolution]);
      const [x1, y1] = r.toScreen([ob.origin[0] + ob.width * ob.resolution, ob.origin[1]]);
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(g.bitmap, x0, y0, x1 - x0, y1 - y0);
      return;
    }
    r.obstaclePath(ctx, ob);
    if (ob.type === 'wall') {
      ctx.strokeStyle = colour;
      ctx.lineWidth = Math.max(1, ob.thickness * r.view.scale);
      ctx.stroke();
      return;
    }
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.strokeStyle = edge;
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  /**
   * The drawn world on the canvas's data attributes, for tests and assistive
   * tools: `data-dynamic` "i:x,y;…" (canvas px of each drawn dynamic
   * obstacle's box centre), `data-world-time` (s).
   */
  publish(canvas, r) {
    const last = this.last;
    const text = last
      ? last.now.filter(([, ob]) => ob).map(([i, ob]) => `${i}:${r.toScreen(boxCentre(ob)).map((v) => v.toFixed(1)).join(',')}`).join(';')
      : '';
    if (canvas.dataset.dynamic !== text) canvas.dataset.dynamic = text;
    const time = last ? last.time.toFixed(2) : '';
    if (canvas.dataset.worldTime !== time) canvas.dataset.worldTime = time;
  }

  /**
   * The scenario's obstacles for hit tests: each dynamic one where it is drawn
   * now (an absent one never hits), the others as in the scenario.
   */
  hitList(scenario) {
    const last = this.last;
    if (!last || !last.now.length) return scenario.obstacles;
    const now = new Map(last.now);
    return scenario.obstacles.map((ob, i) => (now.has(i) ? now.get(i) ?? { type: 'absent' } : ob));
  }

  /**
   * Every obstacle of the drawn world as it is now (the scenario's, then
   * those events added; absent ones left out), for exports.
   */
  drawnObstacles(scenario) {
    const last = this.last;
    if (!last || !last.now.length) return scenario.obstacles;
    const now = new Map(last.now);
    const out = scenario.obstacles.map((ob, i) => (now.has(i) ? now.get(i) : ob));
    for (const [i, ob] of last.now) if (i >= scenario.obstacles.length) out.push(ob);
    return out.filter(Boolean);
  }

  /** The motion paths of the obstacles present now: flat `[x0, y0, x1, y1, …]` arrays (m). */
  drawnPaths() {
    const last = this.last;
    if (!last) return [];
    return last.now.filter(([i, ob]) => ob && this.paths?.[i]?.length >= 4).map(([i]) => this.paths[i]);
  }
}

/** A push in progress: a dashed arrow (the renderer's) from where the robot was grabbed to where it is. */
function drawPush(ctx, r, from, to) {
  const [x0, y0] = r.toScreen(from);
  const [x1, y1] = r.toScreen(to);
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 20) return;
  // The head stops short of the robot's disc (drawn on top), 12 px before its centre.
  const k = 1 - 12 / len;
  ctx.setLineDash([6, 4]);
  r.arrow(ctx, from, [from[0] + k * (to[0] - from[0]), from[1] + k * (to[1] - from[1])], COLORS.event);
  ctx.setLineDash([]);
  ctx.font = 'bold 12px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  ctx.fillText('push', (x0 + x1) / 2 + 6, (y0 + y1) / 2 - 4);
}

/** The events' `enter` regions (dashed boxes) and teleport / goal targets (crosses), numbered as in the list. */
function drawEvents(ctx, r, scenario) {
  ctx.save();
  ctx.strokeStyle = COLORS.event;
  ctx.fillStyle = COLORS.event;
  ctx.font = '11px system-ui, sans-serif';
  ctx.textBaseline = 'bottom';
  ctx.lineWidth = 1.5;
  scenario.events.forEach((ev, k) => {
    const box = ev?.when?.enter;
    if (box?.min && box?.max) {
      const [x0, y0] = r.toScreen([box.min[0], box.max[1]]);
      const [x1, y1] = r.toScreen([box.max[0], box.min[1]]);
      ctx.setLineDash([3, 3]);
      ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
      ctx.setLineDash([]);
      ctx.fillText(`event ${k + 1}`, x0 + 2, y0 - 1);
    }
    const to = ev?.do?.to;
    if (Array.isArray(to) && (ev.do.type === 'teleport' || ev.do.type === 'move_goal')) {
      const [x, y] = r.toScreen(to);
      ctx.beginPath();
      ctx.moveTo(x - 5, y - 5);
      ctx.lineTo(x + 5, y + 5);
      ctx.moveTo(x + 5, y - 5);
      ctx.lineTo(x - 5, y + 5);
      ctx.stroke();
      ctx.fillText(`${k + 1}`, x + 6, y - 3);
    }
  });
  ctx.restore();
}
