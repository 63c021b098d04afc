// Canvas drawing of the world, the runs and the overlays.
//
// Layers: a static layer (grid, heat map of U, obstacles), redrawn only when
// the world or the view changes; a trail layer, to which each frame adds
// only the trajectory segments recorded since the previous frame; a base
// layer (opaque), the static layer with the trail drawn over it, rebuilt
// from the two only when either was redrawn whole, and otherwise given the
// same new trail segments (`Tee`: stroking the few new segments twice costs
// far less than blending a whole transparent layer every frame); a contour
// layer (the U = UL line), stroked only when UL moved it visibly, at most
// every CONTOUR_PERIOD_MS while the run plays (on the demo page, a playing
// run's new levels are stroked in a worker, `useContourWorker`, one at a time
// and resting between them, and come back as an ImageBitmap that stands in
// for the layer); a marks layer (transparent):
// the contour layer with what is drawn over it and changes only now and
// then — Bug2's M-line, the runs' hit and leave points — rebuilt when one of
// them changed (the markers of a growing run at most every
// EVENTS_PERIOD_MS). The visible canvas (opaque) copies the base layer,
// blends the marks layer, and draws what moves (robots, vectors, markers,
// moving obstacles, the editor's preview).
//
// Software rendering (headless Chromium, a machine without a GPU) decides
// the costs: a layer is copied with `source-over` (an opaque source onto an
// opaque canvas is a plain copy), never with `copy`, which Skia does ~10×
// slower; what changes a few times a second is drawn a few times a second,
// not every frame (the hit / leave markers' raster cost a frame more than
// all of its other drawing); the contour is stroked only when it moved (a
// maze's U = UL line has ~10 k dashed segments: tens of ms in software).
//
// The world frame has y up; the screen has y down. `view` holds the world
// point at the canvas centre (m) and the scale (CSS pixels per metre).

import { fieldContour, contourToCanvas, strokeContour, rotate, obstacleBox, obstacleAt, placeLineLabel, reachesPastBounds } from './geometry.js';
import { gridRects } from './grid.js';
import { gridImage, PENDING } from './gridimage.js';
import { runEventsOf } from './explain.js';
import { drawBugState, isBug } from './bugstate.js';

/** The opacity of what lies beyond the arena's walls (`beyondArena`). */
export const BEYOND_ALPHA = 0.2;

const COLORS = {
  background: '#f7f8fa',
  grid: '#e3e6eb',
  obstacle: '#3d4753',
  obstacleEdge: '#20262d',
  selected: '#f39c12',
  arena: '#20262d',
  start: '#1a9850',
  goal: '#d7301f',
  seek: '#1f6fd1',
  follow: '#e67e22',
  bearing: '#1a9850',
  obstacleVec: '#c0392b',
  range: 'rgba(31, 111, 209, 0.55)',
  ul: '#111111',
  hit: '#c0392b',
  leave: '#1a9850',
  hover: '#111',
  refused: '#e0115f',
};

/** A point inside or on an obstacle where its label goes (m): the centre of its box. */
function obstacleAnchor(ob) {
  const b = obstacleBox(ob);
  return [(b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2];
}

const channelCache = new WeakMap();
/** Trail samples closer than this (CSS px) to the last point drawn are passed over. */
const TRAIL_MIN_PX = 1.5;
/** Side (CSS px) of the squares a trail remembers it crossed (see `strokeTrail`). */
const TRAIL_CELL_PX = 2;
/** Least time (ms) between two contours of U = UL while a run plays (the line then lags UL by at most this, or by the contour worker's rest). */
const CONTOUR_PERIOD_MS = 100;
/**
 * How long the contour worker rests after each line, as a multiple of the
 * time the line took it (post to reply): it is then busy at most a third of
 * the time. At `max` a run's UL moves the line every CONTOUR_PERIOD_MS, and a
 * maze's line costs the worker 35–80 ms of software raster, so without a rest
 * it was busy nearly all the time, on a core the simulation worker needs
 * (2-core machine: maze 40 × 40, 15 lines a second).
 */
const CONTOUR_WORKER_REST = 2;
/** The band (CSS px) of the bottom edge's tick labels and scale bar (`drawScale`), kept clear by `fit`. */
const SCALE_BAND_PX = 20;
/** How many still lines (see `Renderer.contourStill`) are kept. */
const CONTOUR_STILL = 4;
/** Longest time (ms) the hit / leave markers of a growing run are not rescanned. */
const EVENTS_PERIOD_MS = 100;
/** Obstacles up to which the M-line's label looks for a place off them (16 places × 15 points × each obstacle). */
const LABEL_OBSTACLES_MAX = 500;
/** Whether the main pointer is a finger (start and goal handles then show their touch area). */
const COARSE_POINTER = typeof matchMedia === 'function' ? matchMedia('(pointer: coarse)') : null;
/** Whether the pointer is coarse (a touch screen), kept from the media query's change events (reading `matches` every frame can cost a style update). */
let coarse = Boolean(COARSE_POINTER?.matches);
COARSE_POINTER?.addEventListener?.('change', (e) => {
  coarse = e.matches;
});
const coarsePointer = () => coarse;

/** The round length (1, 2 or 5 × 10ⁿ m) that `px` pixels at least span at `scale` px per metre. */
function niceLength(px, scale) {
  const raw = px / scale;
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((k) => k * p).find((v) => v >= raw) ?? 10 * p;
}

/** A Simulation's channel names (fixed for its lifetime, so asked once). */
export function channelNames(sim) {
  let names = channelCache.get(sim);
  if (!names) {
    names = sim.channels();
    channelCache.set(sim, names);
  }
  return names;
}

/** The recorded step of each sample of `sim` (a fresh view; a worker's run: its mirror). */
export function stepsView(mod, sim) {
  if (sim.stepsView) return sim.stepsView(mod);
  return new Float64Array(mod.memory().buffer, sim.stepsPtr(), sim.stepsLen());
}

/** Zero-copy views over a Simulation's recorded buffers, rebuilt on demand. */
export function simViews(mod, sim) {
  // A Simulation stepped in the worker (remotesim.js) has its own mirrored arrays.
  if (sim.views) return sim.views(mod);
  const buf = mod.memory().buffer;
  return {
    xy: new Float64Array(buf, sim.trajectoryPtr(), sim.trajectoryLen()),
    channel(i) {
      return new Float64Array(buf, sim.channelPtr(i), sim.channelLen(i));
    },
  };
}

export class Renderer {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas, mod) {
    this.canvas = canvas;
    this.mod = mod;
    /** Called when something drawn later than asked (a large map's bitmap, gridimage.js) is ready: the owner draws a frame. */
    this.onInvalidate = () => {};
    this.gridReady = () => {
      this.staticDirty = true;
      this.onInvalidate();
    };
    // Opaque: the static layer paints every pixel, so nothing under the canvas is blended.
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.staticLayer = document.createElement('canvas');
    this.trailLayer = document.createElement('canvas');
    /** The static layer with the trail over it (opaque: the visible canvas copies it without blending). */
    this.baseLayer = document.createElement('canvas');
    this.baseDirty = true;
    /**
     * The U = UL contour, stroked once per (UL, view) and blitted each frame:
     * an OffscreenCanvas whose strokes become ImageBitmaps (the still lines,
     * `contourStill`), or a canvas where there is no OffscreenCanvas.
     */
    this.contourLayer = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1) : document.createElement('canvas');
    /**
     * The contour (a `contourCache`) the marks layer shows, and what it is
     * drawn from: an ImageBitmap (`contourImage`: a still line stroked here or
     * a worker's; `contourFrom` says which: 'page', 'still' (stroked here
     * before, for the same view, field and level), 'worker'), or the contour
     * layer itself when there is no OffscreenCanvas.
     */
    this.contourDrawn = null;
    this.contourImage = null;
    this.contourImageOwned = false;
    this.contourFrom = null;
    /**
     * The last CONTOUR_STILL lines stroked here (a paused, ended or reset
     * run's, a new view's): {key (contourKey), cache (contourCache), image}.
     * A run that starts again on the same world comes back to the same
     * levels (UL0 at the reset, about ULmax at the end of a maze), which
     * then cost no tracing and no stroke.
     */
    this.contourStill = [];
    /** The (view, field) the shown contour was stroked for. */
    this.contourFor = null;
    /** The contour worker (`useContourWorker`), or null: every contour is stroked here. */
    this.contourWorker = null;
    /** The contour layer with the M-line and the hit / leave markers over it (see `updateMarks`). */
    this.marksLayer = document.createElement('canvas');
    /** What the marks layer shows (`marksParts`), and whether it has anything to blend. */
    this.marksKey = null;
    this.marksEmpty = true;
    this.view = { cx: 0, cy: 0, scale: 40 };
    /** Bumped whenever the view (or the canvas size) changed. */
    this.viewEpoch = 0;
    this.width = 0;
    this.height = 0;
    this.dpr = 1;
    this.staticDirty = true;
    /** per-run trail progress: {samples, stride, epoch} */
    this.trails = new Map();
    this.trailEpoch = 0;
    this.field = null;
    this.fieldImage = null;
    this.contourCache = { ul: NaN, segments: [], seq: -1 };
    this.showGrid = true;
    /** Per Simulation: its last `runEvents` (see `events`). */
    this.eventCache = new WeakMap();
    /** Whether the canvas may have changed size since it was measured (see `resize`). */
    this.sizeDirty = true;
    this.sizeWatched = typeof ResizeObserver === 'function';
    if (this.sizeWatched) {
      new ResizeObserver(() => {
        this.sizeDirty = true;
      }).observe(canvas);
      window.addEventListener('resize', () => {
        this.sizeDirty = true;
      });
    }
  }

  /**
   * Matches the backing stores to the canvas's CSS size; true when it
   * changed. With `lazy` (each frame) it measures the canvas (which forces
   * a layout) only after a ResizeObserver or a window resize (a zoom
   * changes the pixel ratio) said it may have changed, so a frame that
   * changed the page's text does not lay it out again.
   */
  resize(lazy = false) {
    if (lazy && !this.sizeDirty && !this.pixelRatioChanged()) return false;
    this.sizeDirty = !this.sizeWatched;
    const rect = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(rect.width));
    const h = Math.max(1, Math.round(rect.height));
    if (w === this.width && h === this.height && dpr === this.dpr) return false;
    this.width = w;
    this.height = h;
    this.dpr = dpr;
    for (const c of [this.canvas, this.staticLayer, this.trailLayer, this.baseLayer, this.contourLayer, this.marksLayer]) {
      c.width = Math.round(w * dpr);
      c.height = Math.round(h * dpr);
    }
    this.viewChanged();
    return true;
  }

  /**
   * Whether the device pixel ratio differs from the backing stores' (a zoom of the page, a window
   * moved to a screen of another density): a canvas of a fixed CSS size (a `<munav-sim>` 500 px
   * wide) keeps its size then, so no ResizeObserver sees it, and it would stay blurred (or 4 times
   * the pixels it needs) until its size changed. Cheap (no layout): asked every frame.
   */
  pixelRatioChanged() {
    return (window.devicePixelRatio || 1) !== this.dpr;
  }

  viewChanged() {
    this.viewEpoch += 1;
    this.staticDirty = true;
    this.trailEpoch += 1;
    this.contourDrawn = null;
  }

  /**
   * Strokes the U = UL lines of a playing run in `worker` (contour-worker.js)
   * instead of on this thread; `redraw()` asks the page for a frame when one
   * comes back. Only while a run plays and only a new level on the same view
   * and field goes there (the line shown meanwhile is the last one, as when
   * CONTOUR_PERIOD_MS holds it back); a new view or field, a paused or ended
   * run, are stroked here at once, as without a worker — but for a large
   * map's line (the frame's `largeWorld`: a world stepped detached,
   * runner.js), which goes there still or playing, for a new view or field
   * too (nothing of it shows until it is back). The worker takes one
   * line at a time and rests CONTOUR_WORKER_REST times as long as each took
   * (`contourWorkerReady`); the level is not even traced here until it can
   * take it, so the newest UL is what it gets. If the worker fails,
   * everything is stroked here again.
   */
  useContourWorker(worker, redraw = () => {}) {
    const cw = { worker, redraw, busy: null, seq: 0, restUntil: -Infinity };
    this.contourWorker = cw;
    worker.onmessage = (e) => {
      const { id, bitmap, error, count } = e.data;
      const job = cw.busy;
      cw.busy = null;
      if (job) {
        const now = performance.now();
        cw.restUntil = now + CONTOUR_WORKER_REST * (now - job.at);
      }
      if (error || !job || job.id !== id) {
        bitmap?.close();
        if (error) this.dropContourWorker(error);
        return;
      }
      // (A line traced there: how many segments it has.)
      if (count !== undefined) job.cache.count = count;
      // Newer than the line shown, for the same view and field: show it.
      if (this.contourFor === job.key && (this.contourDrawn?.seq ?? -1) < job.cache.seq && job.key === this.contourKey()) {
        this.showContour(bitmap, 'worker');
        this.contourDrawn = job.cache;
        redraw();
      } else bitmap.close();
      // A large map's line that waited for this one goes at the next frame.
      if (cw.waiting) {
        cw.waiting = false;
        redraw();
      }
      // A level traced meanwhile goes when the worker has rested (`updateContour`, at the next frames).
    };
    worker.onerror = (e) => this.dropContourWorker(e.message || 'the contour worker failed');
  }

  /**
   * Shows `image` as the U = UL line, from `from` ('page', 'still',
   * 'worker'). A worker's bitmap is this renderer's to close when another
   * replaces it; a still line's belongs to `contourStill`.
   */
  showContour(image, from) {
    if (this.contourImageOwned) this.contourImage?.close?.();
    this.contourImage = image;
    this.contourImageOwned = from === 'worker';
    this.contourFrom = from;
  }

  /** Forgets the still lines (the field changed), closing their bitmaps (the one shown too: nothing shows it any more). */
  dropStillContours() {
    for (const e of this.contourStill) e.image?.close?.();
    this.contourStill = [];
    if (!this.contourImageOwned) {
      this.contourImage = null;
      this.contourFrom = null;
    }
  }

  dropContourWorker(message) {
    // Not an error for the page: the lines are stroked here, as without a worker.
    console.warn(`contour worker: ${message}; the U = UL line is stroked on the page's thread`);
    const cw = this.contourWorker;
    cw?.worker.terminate();
    this.contourWorker = null;
    this.contourDrawn = null;
    // A line it was to trace as well is traced here.
    if (!this.contourCache.segments) this.contourCache = { ul: NaN, segments: [], seq: -1 };
    // (A line it was to stroke is stroked here at the next frame.)
    cw?.redraw();
  }

  /** What a stroked contour depends on besides UL: the view (and canvas size) and the field. */
  contourKey() {
    const k = this.contourKeyCache;
    if (k && k.view === this.viewEpoch && k.field === this.field) return k;
    this.contourKeyCache = { view: this.viewEpoch, field: this.field };
    return this.contourKeyCache;
  }

  /**
   * The current contour's segments in canvas CSS px (as `strokeContour`
   * takes them); a large map's line traced in the worker (`segments` null)
   * is traced here for the asking.
   */
  contourPoints() {
    const c = this.contourCache;
    const s = c.segments ?? (this.field ? fieldContour(this.field, c.ul) : []);
    return contourToCanvas(s, this.view, this.width, this.height);
  }

  /** Whether the contour worker would take a line now: not busy, and rested after its last one. */
  contourWorkerReady(now = performance.now()) {
    const cw = this.contourWorker;
    return Boolean(cw && !cw.busy && now >= cw.restUntil);
  }

  /** Sends the current contour to the worker, unless it is busy (`updateContour` sends the newest once it is ready). */
  postContour() {
    const cw = this.contourWorker;
    if (!cw || cw.busy) return;
    cw.seq += 1;
    const cache = this.contourCache;
    cw.busy = { id: cw.seq, cache, key: this.contourKey(), at: performance.now() };
    const job = { id: cw.seq, width: this.contourLayer.width, height: this.contourLayer.height, dpr: this.dpr };
    if (cache.segments) {
      const xy = this.contourPoints();
      cw.worker.postMessage({ ...job, xy }, [xy.buffer]);
      return;
    }
    // A large map's line: traced there too, from the field (sent once per field, a copy).
    const f = this.field;
    const field = cw.field === f ? null : { values: Float64Array.from(f.values), cols: f.cols, rows: f.rows, box: f.box, rho_max: f.rho_max };
    cw.field = f;
    cw.fieldId = (cw.fieldId ?? 0) + (field ? 1 : 0);
    const trace = { ul: cache.ul, fieldId: cw.fieldId, view: { ...this.view }, cssWidth: this.width, cssHeight: this.height };
    cw.worker.postMessage({ ...job, trace, field }, field ? [field.values.buffer] : []);
  }

  /**
   * Centres and scales the view on a world box {min, max} (m): 4 % of the
   * canvas free on each side, and at the top and bottom at least the band
   * of the bottom edge's ticks, labels and scale bar (`drawScale`), so that
   * in a short canvas (a `<munav-sim height="200">`) the world's bottom
   * edge does not run through them.
   */
  fit(box) {
    this.resize();
    const w = box.max[0] - box.min[0];
    const h = box.max[1] - box.min[1];
    const padX = 0.04 * this.width;
    const padY = Math.min(Math.max(0.04 * this.height, SCALE_BAND_PX), 0.25 * this.height);
    this.view.cx = (box.min[0] + box.max[0]) / 2;
    this.view.cy = (box.min[1] + box.max[1]) / 2;
    this.view.scale = Math.max(1e-3, Math.min((this.width - 2 * padX) / Math.max(w, 1e-6), (this.height - 2 * padY) / Math.max(h, 1e-6)));
    /** The scale the last fit chose (`zoomAt` zooms out to a quarter of it). */
    this.fitScale = this.view.scale;
    this.viewChanged();
  }

  /** World (m) → canvas CSS pixels. */
  toScreen(p) {
    const { cx, cy, scale } = this.view;
    return [(p[0] - cx) * scale + this.width / 2, this.height / 2 - (p[1] - cy) * scale];
  }

  /** Canvas CSS pixels → world (m). */
  toWorld(px, py) {
    const { cx, cy, scale } = this.view;
    return [(px - this.width / 2) / scale + cx, (this.height / 2 - py) / scale + cy];
  }

  /** Moves the view by a screen displacement (px). */
  pan(dx, dy) {
    this.view.cx -= dx / this.view.scale;
    this.view.cy += dy / this.view.scale;
    this.viewChanged();
  }

  /** Zooms by `factor` keeping the world point under (px, py) fixed. */
  zoomAt(px, py, factor) {
    const before = this.toWorld(px, py);
    // Out to a quarter of the fitted scale (a 1 km map is fitted at about 1 px/m: a floor of
    // 2 px/m made its first wheel step a jump, and the whole map out of the wheel's reach).
    const least = Math.min(2, (this.fitScale ?? 2) / 4);
    this.view.scale = Math.min(5000, Math.max(least, this.view.scale * factor));
    const after = this.toWorld(px, py);
    this.view.cx += before[0] - after[0];
    this.view.cy += before[1] - after[1];
    this.viewChanged();
  }

  /** The world changed (obstacles, bounds): redraw the static layer. */
  worldChanged() {
    this.staticDirty = true;
    this.beyondCache = null;
  }

  /**
   * Sets the sampled potential field {values, cols, rows, ul, rho_max} over
   * `box` (m), or null to hide the heat map.
   */
  setField(field, box) {
    this.field = field ? { ...field, box } : null;
    this.fieldImage = field ? fieldImage(field) : null;
    this.contourCache = { ul: NaN, segments: [], seq: -1 };
    this.contourDrawn = null;
    this.dropStillContours();
    this.staticDirty = true;
  }

  /** Forgets the drawn trails (the runs were rebuilt or reset). */
  resetTrails() {
    this.trailEpoch += 1;
  }

  drawStatic(scenario, frame) {
    // A changed grid whose bitmap the worker is still making (a stroke painted on a large map): the
    // layer drawn before stays until it comes (`gridReady`), rather than a frame without the map;
    // unless the view or the canvas changed since (then it is drawn without it meanwhile).
    const drawn = `${this.viewEpoch} ${this.staticLayer.width} ${this.staticLayer.height}`;
    const pending = scenario.obstacles.some((ob, i) => ob.type === 'grid' && !frame.hidden?.has(i) && gridImage(ob, COLORS.obstacle, this.gridReady) === PENDING);
    if (pending && this.staticDrawn === drawn) {
      this.staticDirty = false;
      return;
    }
    this.staticDrawn = drawn;
    const ctx = this.staticLayer.getContext('2d', { alpha: false });
    this.baseDirty = true;
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.fillStyle = COLORS.background;
    ctx.fillRect(0, 0, this.width, this.height);
    if (this.showGrid) this.drawGrid(ctx, frame.gridStep ?? 1);
    if (frame.overlays.heat && this.field && this.fieldImage) {
      const { box } = this.field;
      const [x0, y0] = this.toScreen([box.min[0], box.max[1]]);
      const [x1, y1] = this.toScreen([box.max[0], box.min[1]]);
      ctx.imageSmoothingEnabled = true;
      ctx.drawImage(this.fieldImage, x0, y0, x1 - x0, y1 - y0);
    }
    if (scenario.bounds) {
      const [x0, y0] = this.toScreen([scenario.bounds.min[0], scenario.bounds.max[1]]);
      const [x1, y1] = this.toScreen([scenario.bounds.max[0], scenario.bounds.min[1]]);
      ctx.strokeStyle = COLORS.arena;
      ctx.lineWidth = 3;
      ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
    }
    // Obstacles that move or were edited live are drawn every frame (`frame.dynamic`, dynamic.js).
    const draw = (ob, i) => {
      if (!frame.hidden?.has(i)) this.drawObstacle(ctx, ob);
    };
    // The arena's walls are obstacles: nothing inside senses what lies beyond them. What pokes out
    // (the maze preset's inner walls end on the edge, their round caps past it; a wall drawn to the
    // edge) is drawn in full inside the arena and faint outside, where it can still be seen and edited.
    const beyond = this.beyondArena(scenario);
    if (beyond.length) {
      // (The others first, unclipped: obstacles are all one colour, so the order matters little.)
      const clipped = new Set(beyond);
      scenario.obstacles.forEach((ob, i) => clipped.has(i) || draw(ob, i));
      ctx.save();
      this.arenaClip(ctx, scenario.bounds, false);
      for (const i of beyond) draw(scenario.obstacles[i], i);
      ctx.restore();
      ctx.save();
      this.arenaClip(ctx, scenario.bounds, true);
      ctx.globalAlpha = BEYOND_ALPHA;
      for (const i of beyond) draw(scenario.obstacles[i], i);
      ctx.restore();
    } else {
      scenario.obstacles.forEach(draw);
    }
    scenario.obstacles.forEach((ob, i) => {
      if (frame.hidden?.has(i)) return;
      if (i === frame.highlight) {
        // The obstacle a refusal names ("inside obstacle 6"): outlined, with its index.
        this.obstaclePath(ctx, ob);
        ctx.strokeStyle = COLORS.refused;
        ctx.lineWidth = 4;
        ctx.stroke();
        const [lx, ly] = this.toScreen(obstacleAnchor(ob));
        ctx.font = 'bold 13px system-ui, sans-serif';
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        ctx.fillStyle = COLORS.refused;
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = 3;
        ctx.strokeText(`obstacle ${i}`, lx, ly);
        ctx.fillText(`obstacle ${i}`, lx, ly);
      }
      if (i === frame.selection) {
        this.obstaclePath(ctx, ob);
        ctx.setLineDash([5, 4]);
        ctx.strokeStyle = COLORS.selected;
        ctx.lineWidth = 2;
        ctx.stroke();
        ctx.setLineDash([]);
      }
    });
    this.staticDirty = false;
  }

  /** One obstacle of the static layer, in its colours (a grid as its bitmap once the worker made it). */
  drawObstacle(ctx, ob) {
    // A large map's bitmap comes from a worker (gridimage.js): drawn when it is ready (`gridReady`).
    const bitmap = ob.type === 'grid' ? gridImage(ob, COLORS.obstacle, this.gridReady) : null;
    if (bitmap === PENDING) {
      // (Nothing of it yet.)
    } else if (bitmap) {
      // One pixel per cell, scaled without smoothing (gridimage.js).
      const [x0, y0] = this.toScreen([ob.origin[0], ob.origin[1] + ob.height * ob.resolution]);
      const [x1, y1] = this.toScreen([ob.origin[0] + ob.width * ob.resolution, ob.origin[1]]);
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(bitmap, x0, y0, x1 - x0, y1 - y0);
    } else if (ob.type === 'wall') {
      this.obstaclePath(ctx, ob);
      ctx.strokeStyle = COLORS.obstacle;
      ctx.lineWidth = Math.max(1, ob.thickness * this.view.scale);
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
      ctx.stroke();
    } else {
      this.obstaclePath(ctx, ob);
      ctx.fillStyle = COLORS.obstacle;
      ctx.fill();
      ctx.strokeStyle = COLORS.obstacleEdge;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
  }

  /**
   * The indices of the obstacles that reach past the arena's walls (their boxes, `reachesPastBounds`),
   * none without `bounds`; kept for the same obstacle list and bounds (a redraw of the view).
   */
  beyondArena(scenario) {
    const b = scenario.bounds;
    const c = this.beyondCache;
    if (c && c.obstacles === scenario.obstacles && c.bounds === b) return c.list;
    const list = [];
    if (b) {
      scenario.obstacles.forEach((ob, i) => {
        if (reachesPastBounds(ob, b)) list.push(i);
      });
    }
    this.beyondCache = { obstacles: scenario.obstacles, bounds: b, list };
    return list;
  }

  /** Clips `ctx` to the arena `bounds` on screen, or (`outside`) to the canvas less the arena. */
  arenaClip(ctx, bounds, outside) {
    const [x0, y0] = this.toScreen([bounds.min[0], bounds.max[1]]);
    const [x1, y1] = this.toScreen([bounds.max[0], bounds.min[1]]);
    ctx.beginPath();
    if (outside) ctx.rect(0, 0, this.width, this.height);
    ctx.rect(x0, y0, x1 - x0, y1 - y0);
    ctx.clip('evenodd');
  }

  drawGrid(ctx, step) {
    let s = step;
    while (s * this.view.scale < 12) s *= 2;
    const a = this.toWorld(0, this.height);
    const b = this.toWorld(this.width, 0);
    ctx.strokeStyle = COLORS.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = Math.ceil(a[0] / s) * s; x <= b[0]; x += s) {
      const px = Math.round(this.toScreen([x, 0])[0]) + 0.5;
      ctx.moveTo(px, 0);
      ctx.lineTo(px, this.height);
    }
    for (let y = Math.ceil(a[1] / s) * s; y <= b[1]; y += s) {
      const py = Math.round(this.toScreen([0, y])[1]) + 0.5;
      ctx.moveTo(0, py);
      ctx.lineTo(this.width, py);
    }
    ctx.stroke();
  }

  /** Traces obstacle `ob` as the current path of `ctx`. */
  obstaclePath(ctx, ob) {
    ctx.beginPath();
    switch (ob.type) {
      case 'rect': {
        const [x0, y0] = this.toScreen([ob.min[0], ob.max[1]]);
        const [x1, y1] = this.toScreen([ob.max[0], ob.min[1]]);
        ctx.rect(x0, y0, x1 - x0, y1 - y0);
        break;
      }
      case 'circle': {
        const [x, y] = this.toScreen(ob.center);
        ctx.arc(x, y, ob.radius * this.view.scale, 0, 2 * Math.PI);
        break;
      }
      case 'grid':
        // The occupied cells, as merged rectangles (decoded once per obstacle).
        for (const b of gridRects(ob)) {
          const [x0, y0] = this.toScreen([b.min[0], b.max[1]]);
          const [x1, y1] = this.toScreen([b.max[0], b.min[1]]);
          ctx.rect(x0, y0, x1 - x0, y1 - y0);
        }
        break;
      case 'polygon':
      case 'wall': {
        ob.points.forEach((p, i) => {
          const [x, y] = this.toScreen(p);
          if (i === 0) ctx.moveTo(x, y);
          else ctx.lineTo(x, y);
        });
        if (ob.type === 'polygon') ctx.closePath();
        else if (ob.points.length === 1) {
          const [x, y] = this.toScreen(ob.points[0]);
          ctx.lineTo(x + 0.01, y);
        }
        break;
      }
      default:
        break;
    }
  }

  /**
   * Adds to the trail layer the segments each run recorded since the last
   * frame; redraws the trails whole only when the runs were reset or the
   * view moved. When a recorder halved its samples (stride doubled), what
   * is drawn stays (the same path, drawn from more samples): drawing goes
   * on from the sample at the step drawn last.
   */
  updateTrails(runs, colorByMode, jumpPerStep = Infinity) {
    const layer = this.trailLayer.getContext('2d');
    layer.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    let clear = false;
    for (const run of runs) {
      const t = this.trails.get(run.sim);
      if (!t || t.epoch !== this.trailEpoch) clear = true;
      else if (t.stride !== run.sim.stride()) {
        const steps = stepsView(this.mod, run.sim);
        t.samples = samplesUpTo(steps, t.lastStep);
        t.stride = run.sim.stride();
      } else if (run.sim.len() < t.samples) clear = true;
    }
    if (clear) {
      layer.clearRect(0, 0, this.width, this.height);
      // Nothing on the trail layer: the base layer is the static layer until a segment is drawn.
      this.trailEmpty = true;
      this.baseDirty = true;
      this.trails = new Map();
      for (const run of runs) this.trails.set(run.sim, { samples: 0, lastStep: -1, stride: run.sim.stride(), epoch: this.trailEpoch, cells: null });
    }
    // The trail starts over (a reset, a new view) on an up-to-date static layer: the base layer is that
    // layer now, and the new segments go onto it as below, rather than onto the trail layer and then
    // the whole trail layer blended over the base.
    if (clear && this.baseDirty && !this.staticDirty) this.updateBase();
    // New segments go onto the base layer too, unless it is rebuilt from the layers this frame anyway.
    const base = this.baseDirty ? null : this.baseLayer.getContext('2d', { alpha: false });
    base?.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    const ctx = base ? new Tee(layer, base) : layer;
    for (const run of runs) {
      const t = this.trails.get(run.sim);
      const n = run.sim.len();
      if (n < 2 || t.samples >= n) continue;
      t.cells ??= new Uint8Array(Math.ceil(this.width / TRAIL_CELL_PX) * Math.ceil(this.height / TRAIL_CELL_PX));
      this.strokeTrail(ctx, run, runs.length, t.samples, n, colorByMode, jumpPerStep, t.cells);
      this.trailEmpty = false;
      t.samples = n;
      t.lastStep = stepsView(this.mod, run.sim)[n - 1];
    }
  }

  /**
   * Strokes samples `done − 1 … n − 1` of `run`'s trail onto `ctx`. A
   * sample closer than TRAIL_MIN_PX to the last point drawn is passed over
   * (at the fastest speed a frame adds thousands of sub-pixel steps, and
   * every segment costs the rasteriser a join); the last sample, those
   * where the colour changes and those around a jump are always drawn, so
   * the line is continuous and ends at the newest sample. `cells` (one
   * byte per TRAIL_CELL_PX square of the canvas: the colour last drawn
   * through it, 0 for none) lets a segment that ends in a square this
   * run's line already crossed in the same colour be passed over: a robot
   * that circles the same loop for thousands of steps costs one lap.
   */
  strokeTrail(ctx, run, count, done, n, colorByMode, jumpPerStep, cells = null) {
    const views = simViews(this.mod, run.sim);
    const modeIdx = colorByMode ? channelNames(run.sim).indexOf('mode') : -1;
    const mode = modeIdx >= 0 ? views.channel(modeIdx) : null;
    const xy = views.xy;
    const from = Math.max(0, done - 1);
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.lineWidth = count > 1 ? (run.focused ? 4.5 : 2.5) : 3;
    ctx.setLineDash(run.dash ?? []);
    ctx.globalAlpha = run.faded ? 0.3 : 1;
    // World → canvas CSS px (toScreen, inlined: no arrays per sample).
    const { cx, cy, scale } = this.view;
    const ox = this.width / 2 - cx * scale;
    const oy = this.height / 2 + cy * scale;
    const min2 = TRAIL_MIN_PX * TRAIL_MIN_PX;
    // Only a segment no longer than two squares can be passed over (a longer one may leave the line between its ends).
    const skip2 = 4 * TRAIL_CELL_PX * TRAIL_CELL_PX;
    const cols = Math.ceil(this.width / TRAIL_CELL_PX);
    const rows = Math.ceil(this.height / TRAIL_CELL_PX);
    /** The cell of canvas px (px, py), or -1 off the canvas. */
    const cellOf = (px, py) => {
      const i = Math.floor(px / TRAIL_CELL_PX);
      const j = Math.floor(py / TRAIL_CELL_PX);
      return i >= 0 && j >= 0 && i < cols && j < rows ? j * cols + i : -1;
    };
    let colour = null;
    let code = 0;
    let started = false;
    // The last point added to the path, and whether it is sample i.
    let lx = 0;
    let ly = 0;
    let atI = false;
    // Samples are stride() steps apart.
    const jump = jumpPerStep * run.sim.stride();
    for (let i = from; i + 1 < n; i++) {
      const x0 = xy[2 * i];
      const y0 = xy[2 * i + 1];
      const x1 = xy[2 * i + 2];
      const y1 = xy[2 * i + 3];
      const c = mode ? (mode[i + 1] > 0.5 ? COLORS.follow : COLORS.seek) : run.color;
      if (Math.hypot(x1 - x0, y1 - y0) > jump) {
        // A jump no drive makes (a teleport or a push, dynamic worlds): thin and dashed, not a path.
        if (started) {
          if (!atI) ctx.lineTo(ox + x0 * scale, oy - y0 * scale);
          ctx.stroke();
        }
        this.jumpSegment(ctx, [x0, y0], [x1, y1]);
        colour = null;
        started = false;
        continue;
      }
      if (c !== colour) {
        if (started) {
          if (!atI) ctx.lineTo(ox + x0 * scale, oy - y0 * scale);
          ctx.stroke();
        }
        ctx.strokeStyle = c;
        colour = c;
        code = c === COLORS.follow ? 2 : 1;
        ctx.beginPath();
        lx = ox + x0 * scale;
        ly = oy - y0 * scale;
        ctx.moveTo(lx, ly);
        started = true;
      }
      const px = ox + x1 * scale;
      const py = oy - y1 * scale;
      const d2 = (px - lx) * (px - lx) + (py - ly) * (py - ly);
      if (i + 2 === n || d2 >= min2) {
        const cell = cells ? cellOf(px, py) : -1;
        if (cell >= 0 && d2 <= skip2 && cells[cell] === code && cells[cellOf(lx, ly)] === code && i + 2 !== n) {
          // A short segment whose both ends lie on this run's line, drawn in this colour: move on without drawing.
          ctx.moveTo(px, py);
        } else {
          ctx.lineTo(px, py);
          if (cell >= 0) cells[cell] = code;
        }
        lx = px;
        ly = py;
        atI = true;
      } else atI = false;
    }
    if (started) ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  /** A jump of the robot (teleport, push) on the trail layer: a thin dashed line. */
  jumpSegment(ctx, a, b) {
    const [x0, y0] = this.toScreen(a);
    const [x1, y1] = this.toScreen(b);
    ctx.save();
    ctx.strokeStyle = 'rgba(200, 60, 120, 0.8)';
    ctx.lineWidth = 1.5;
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    ctx.restore();
  }

  /**
   * Draws one frame.
   * @param {object} frame {scenario, runs, primary, states, overlays, selection,
   *   hoverSample, preview(ctx, renderer), dragMarker, gridStep, ul, epoch,
   *   hidden (Set of obstacle indices the static layer leaves out), dynamic(ctx, renderer) (draws them),
   *   goalNow (the goal now, m, when an event moved it), trailJump (m per step: a longer move
   *   between two samples is a teleport or a push, drawn dashed), running (a run plays: the
   *   U = UL line may lag UL by CONTOUR_PERIOD_MS)}
   *   (`epoch` is the runner's: a new value drops the drawn trails)
   */
  draw(frame) {
    this.resize(true);
    const { scenario } = frame;
    this.trailsFor(frame.epoch);
    if (this.staticDirty) this.drawStatic(scenario, frame);
    const trail = Boolean(frame.overlays.trail);
    if (trail !== this.baseTrail) {
      this.baseTrail = trail;
      this.baseDirty = true;
    }
    if (trail) this.updateTrails(frame.runs, frame.runs.length === 1, frame.trailJump ?? Infinity);
    this.updateBase();
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.baseLayer, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    if (frame.dynamic) frame.dynamic(ctx, this);

    const primary = frame.runs[frame.primary ?? 0];
    // The U = UL line, Bug2's M-line (Bug2 as taught: hit and leave points on it), hit and leave points.
    this.updateMarks(frame, primary);
    if (!this.marksEmpty) {
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(this.marksLayer, 0, 0);
      ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    }
    if (frame.overlays.hitleave) {
      // The bugs' own state (bugstate.js): hit, closest, look points, TangentBug's subgoals, Bug2's belief.
      const crosses = [];
      const drawn = frame.runs.map((run) => [run.algorithm, drawBugState(ctx, this, run, channelNames(run.sim), simViews(this.mod, run.sim), crosses)]);
      this.publish('bugState', drawn.filter(([, d]) => d.length).map(([a, d]) => `${a}:${d.join('+')}`).join(';'));
      this.publish('discontinuities', JSON.stringify(crosses));
    } else {
      this.publish('bugState', '');
      this.publish('discontinuities', '[]');
    }

    frame.runs.forEach((run, i) => {
      const st = frame.states[i];
      if (!st) return;
      const isPrimary = run === primary;
      if (isPrimary && frame.overlays.range) {
        const [x, y] = this.toScreen([st.x, st.y]);
        ctx.strokeStyle = COLORS.range;
        ctx.setLineDash([6, 5]);
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.arc(x, y, scenario.sensor?.range * this.view.scale || 0, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      if (isPrimary && frame.overlays.vectors) this.drawPercept(ctx, st);
    });

    // The scale bar and the edge ticks under the start, the goal and the robots: an imported map's
    // start sits in its bottom-left corner, where the bar's box hid it.
    this.drawScale(ctx);
    this.drawMarker(ctx, frame.dragMarker?.which === 'start' ? frame.dragMarker.at : scenario.start, COLORS.start, 'S');
    // The goal where it is now (an event may move it: `frame.goalNow`).
    this.drawMarker(ctx, frame.dragMarker?.which === 'goal' ? frame.dragMarker.at : frame.goalNow ?? scenario.goal, COLORS.goal, 'G');
    // Robots last but one (the primary on top), so a robot at the goal stays visible.
    for (let i = frame.runs.length - 1; i >= 0; i--) {
      const st = frame.states[i];
      if (st) this.drawRobot(ctx, st, frame.runs[i].color, scenario.robot?.radius ?? 0.1);
    }

    if (primary && frame.hoverSample != null) {
      const xy = simViews(this.mod, primary.sim).xy;
      const i = frame.hoverSample;
      if (2 * i + 1 < xy.length) {
        const [x, y] = this.toScreen([xy[2 * i], xy[2 * i + 1]]);
        ctx.strokeStyle = COLORS.hover;
        ctx.fillStyle = 'rgba(255,255,255,0.8)';
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(x, y, 7, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(x - 11, y);
        ctx.lineTo(x + 11, y);
        ctx.moveTo(x, y - 11);
        ctx.lineTo(x, y + 11);
        ctx.stroke();
      }
    }
    if (frame.preview) frame.preview(ctx, this);
  }

  /** The runner's `epoch`: a new one drops the drawn trails. */
  trailsFor(epoch) {
    if (epoch !== undefined && epoch !== this.runEpoch) {
      this.runEpoch = epoch;
      this.trailEpoch += 1;
    }
  }

  /** Rebuilds the base layer (the static layer, the trail layer over it) when it is out of date. */
  updateBase() {
    if (!this.baseDirty) return;
    const base = this.baseLayer.getContext('2d', { alpha: false });
    base.setTransform(1, 0, 0, 1, 0, 0);
    // Both opaque: `source-over` copies (and is far faster than `copy` in software rendering).
    base.drawImage(this.staticLayer, 0, 0);
    if (this.baseTrail && !this.trailEmpty) base.drawImage(this.trailLayer, 0, 0);
    this.baseDirty = false;
  }

  /**
   * Strokes the trails' new samples onto the base layer now and has the
   * browser rasterise them (a copy of one of its pixels), between frames:
   * called when the worker's update brings samples (app.js), so the next
   * frame's `draw` has no trail to stroke and only copies the base layer
   * (a run at max that ends within a frame brings its whole trail in one
   * update). What `draw` would do with the same runs, `epoch` and trail
   * setting; nothing when the frame has more to redo first (the canvas
   * may have changed size, the static layer is out of date, the trail was
   * switched on or off): `draw` does it all then.
   */
  prepareTrails(runs, epoch, trail, trailJump = Infinity) {
    if (this.sizeDirty || this.staticDirty || Boolean(trail) !== this.baseTrail || !trail) return;
    this.trailsFor(epoch);
    this.updateTrails(runs, runs.length === 1, trailJump);
    this.updateBase();
    this.flush(this.baseLayer);
  }

  /**
   * Has the browser rasterise what was drawn on `canvas` so far, now (a
   * copy of one of its pixels onto a scratch canvas): the pending drawing
   * is paid here rather than at the next read of the canvas.
   */
  flush(canvas) {
    this.flushScratch ??= Object.assign(document.createElement('canvas'), { width: 1, height: 1 });
    const scratch = this.flushScratch.getContext('2d');
    // Cleared first: the scratch canvas's own recording holds no more than this one copy.
    scratch.clearRect(0, 0, 1, 1);
    scratch.drawImage(canvas, 0, 0, 1, 1, 0, 0, 1, 1);
  }

  /** Sets a data attribute of the canvas (for tests and assistive tools) when it changed. */
  publish(name, value) {
    if (this.canvas.dataset[name] !== value) this.canvas.dataset[name] = value;
  }

  /**
   * Bug2's M-line: the straight line from start to goal it leaves and
   * rejoins, with its label beside it where the label covers none of the
   * markers (start and goal with their letters and the robot at the start,
   * the hit and leave points `points` [[x, y]…] in canvas px), the scale bar
   * or the edges' ticks (geometry.js `placeLineLabel`). Its place is
   * published as `data-mline-label` ("x,y,width,height,angle": centre, px, rad).
   */
  drawMLine(ctx, scenario, points = []) {
    const [x0, y0] = this.toScreen(scenario.start);
    const [x1, y1] = this.toScreen(scenario.goal);
    ctx.save();
    ctx.strokeStyle = 'rgba(60, 60, 60, 0.75)';
    ctx.lineWidth = 1.5;
    ctx.setLineDash([10, 4, 2, 4]);
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.font = '12px system-ui, sans-serif';
    const text = 'M-line';
    const w = ctx.measureText(text).width + 4;
    const h = 14;
    // Where it can, off the obstacles too (a wall under the text makes it hard to read); not
    // looked for in a world of thousands of obstacles (a maze), where the markers alone count.
    const obstacles = scenario.obstacles ?? [];
    const covers = obstacles.length <= LABEL_OBSTACLES_MAX
      ? (pts) => pts.reduce((n, p) => n + (obstacleAt(obstacles, this.toWorld(p[0], p[1])) >= 0 ? 1 : 0), 0)
      : null;
    const place = placeLineLabel([x0, y0], [x1, y1], w, h, this.labelAvoid(scenario, points), { width: this.width, height: this.height }, { covers });
    this.publish('mlineLabel', place ? [place.x, place.y, w, h, place.angle].map((v) => v.toFixed(2)).join(',') : '');
    if (place) {
      ctx.translate(place.x, place.y);
      ctx.rotate(place.angle);
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      // A light halo: legible over a trail or an obstacle.
      ctx.strokeStyle = 'rgba(255, 255, 255, 0.85)';
      ctx.lineWidth = 3;
      ctx.lineJoin = 'round';
      ctx.strokeText(text, 0, 0);
      ctx.fillStyle = '#333';
      ctx.fillText(text, 0, 0);
    }
    ctx.restore();
  }

  /**
   * What a label on the world keeps clear of (canvas px; geometry.js
   * `labelOverlap`): the start and goal discs (their touch area on a touch
   * screen) with their letters, the robot at the start, `points` (markers,
   * [[x, y]…]), the scale bar and the ticks' labels along the left and
   * bottom edges.
   */
  labelAvoid(scenario, points = []) {
    const avoid = [];
    const grab = coarsePointer() ? 22 : 11;
    const robot = 1.9 * (scenario.robot?.radius ?? 0.1) * this.view.scale;
    for (const [p, extra] of [[scenario.start, robot], [scenario.goal, 0]]) {
      const [x, y] = this.toScreen(p);
      avoid.push({ x, y, r: Math.max(grab, extra + 2) });
      // The letter: bold 13 px, its left bottom corner at (x + 8, y − 7).
      avoid.push({ x0: x + 6, y0: y - 22, x1: x + 21, y1: y - 5 });
    }
    for (const [x, y] of points) avoid.push({ x, y, r: 8 });
    // The scale bar and its label (drawScale), a bar of a round length of at least 80 px.
    if (this.view.scale > 0) avoid.push({ x0: 0, y0: this.height - 24, x1: 18 + niceLength(this.scaleBarMin(), this.view.scale) * this.view.scale + 56, y1: this.height });
    avoid.push({ x0: 0, y0: 0, x1: 34, y1: this.height }, { x0: 0, y0: this.height - 20, x1: this.width, y1: this.height });
    return avoid;
  }

  /**
   * The scale bar's least length (px): 80, less on a canvas too narrow for a bar of up to
   * 2.5 times that and its label (a 160 px <munav-sim>'s bar ran past its right edge).
   */
  scaleBarMin() {
    return Math.max(16, Math.min(80, (this.width - 80) / 2.5));
  }

  /**
   * A scale bar (bottom left) and metre ticks along the bottom and left
   * edges, at a round spacing of 1, 2 or 5 × 10ⁿ m.
   */
  drawScale(ctx) {
    const s = this.view.scale;
    if (!(s > 0)) return;
    const nice = (px) => niceLength(px, s);
    ctx.save();
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#444';
    ctx.strokeStyle = '#444';
    ctx.lineWidth = 1;
    const fmtM = (v) => String(Math.round(v * 1000) / 1000);
    // Ticks: every `step` metres, labelled.
    const step = nice(70);
    const [wx0, wy0] = this.toWorld(0, this.height);
    const [wx1, wy1] = this.toWorld(this.width, 0);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    // The scale bar (below) sits in the ticks' band at the bottom left, where no tick is drawn.
    const len = nice(this.scaleBarMin());
    const px = len * s;
    const x0 = 12;
    const y0 = this.height - 8;
    const label = `${fmtM(len)} m`;
    const barEnd = x0 + px + 10 + ctx.measureText(label).width;
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const [px] = this.toScreen([x, 0]);
      if (px < barEnd + 12) continue;
      ctx.beginPath();
      ctx.moveTo(px, this.height);
      ctx.lineTo(px, this.height - 6);
      ctx.stroke();
      ctx.fillText(fmtM(x), px, this.height - 7);
    }
    // The left edge's labels stand just above their ticks, not beside them: a tick before a
    // number on its line reads as a minus sign ("–10" for y = 10).
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    const yTicks = [];
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const [, py] = this.toScreen([0, y]);
      ctx.beginPath();
      ctx.moveTo(0, py);
      ctx.lineTo(6, py);
      ctx.stroke();
      if (py < this.height - 40 && py > 14) {
        ctx.fillText(fmtM(y), 2, py - 1);
        yTicks.push(`${py.toFixed(1)}:${fmtM(y)}`);
      }
    }
    this.publish('yTicks', yTicks.join(';'));
    // Scale bar: in the band of the ticks, below the fitted world, with a white halo under the bar
    // and its label where the world reaches it (zoomed in). It stood higher, in a box of 80 % white,
    // which veiled the arena's corner and a map's start there.
    const bar = () => {
      ctx.beginPath();
      ctx.moveTo(x0, y0 - 5);
      ctx.lineTo(x0, y0);
      ctx.lineTo(x0 + px, y0);
      ctx.lineTo(x0 + px, y0 - 5);
    };
    ctx.lineJoin = 'round';
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.lineWidth = 5;
    bar();
    ctx.stroke();
    ctx.strokeStyle = '#111';
    ctx.lineWidth = 2;
    bar();
    ctx.stroke();
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.lineWidth = 3;
    ctx.strokeText(label, x0 + px + 6, y0 - 2);
    ctx.fillStyle = '#111';
    ctx.fillText(label, x0 + px + 6, y0 - 2);
    ctx.restore();
    this.scaleBar = { metres: len, px };
  }

  /**
   * Brings the marks layer up to date and says whether it has anything to
   * blend: the U = UL line (with the heat map), Bug2's M-line (when a run is
   * Bug2) and the hit / leave points of the primary run and of every bug
   * (with that overlay), in that order. It is redrawn only when one of them
   * changed: the contour (`updateContour`), the runs' events (`events`,
   * rescanned at most every EVENTS_PERIOD_MS while a run grows), the world
   * or the view.
   */
  updateMarks(frame, primary) {
    const heat = Boolean(frame.overlays.heat && this.field && Number.isFinite(frame.ul));
    if (heat) this.updateContour(frame.ul, frame.running, Boolean(frame.largeWorld));
    const mline = frame.runs.some((r) => r.algorithm.startsWith('bug2'));
    const parts = [this.viewEpoch, heat ? this.contourDrawn : null, mline ? frame.scenario : null];
    const marked = [];
    if (frame.overlays.hitleave) {
      for (const run of frame.runs) {
        if (run !== primary && !isBug(run.algorithm)) continue;
        const views = simViews(this.mod, run.sim);
        const ev = this.events(run.sim, channelNames(run.sim), views, views.xy.length / 2);
        marked.push([run, views, ev]);
        parts.push(run.sim, ev, run.color, run.algorithm);
      }
    }
    const key = this.marksKey;
    if (key && key.length === parts.length && parts.every((p, k) => p === key[k])) return;
    this.marksKey = parts;
    const layer = this.marksLayer.getContext('2d');
    layer.setTransform(1, 0, 0, 1, 0, 0);
    layer.clearRect(0, 0, this.marksLayer.width, this.marksLayer.height);
    let empty = true;
    if (heat && (this.contourDrawn?.segments?.length ?? this.contourDrawn?.count) > 0) {
      layer.drawImage(this.contourImage ?? this.contourLayer, 0, 0);
      empty = false;
    }
    layer.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    if (mline) {
      // The label keeps clear of the hit and leave points drawn over the line.
      const points = [];
      for (const [, views, ev] of marked) for (const i of [...ev.hit, ...ev.leave]) points.push(this.toScreen([views.xy[2 * i], views.xy[2 * i + 1]]));
      this.drawMLine(layer, frame.scenario, points);
      empty = false;
    } else {
      this.publish('mlineLabel', '');
    }
    for (const [run, views, ev] of marked) {
      if (ev.hit.length || ev.leave.length) empty = false;
      this.drawHitLeave(layer, run, views.xy, ev);
    }
    this.marksEmpty = empty;
  }

  /**
   * The U = UL line, from the cached field, into the contour layer. The
   * marching squares run again only when UL moved the line by a visible
   * amount (over half a pixel at the current zoom: the line lies where the
   * distance to the obstacles is ρ_L = 1 / (√UL + 1/ρmax), eq. (1)
   * inverted), at most every CONTOUR_PERIOD_MS while the run plays, and the
   * dashed segments are stroked only then (or when the view moved). A
   * playing run's levels go to the contour worker, when it is ready for one
   * (`useContourWorker`); the others are stroked here, unless one of the
   * still lines stroked here before is within half a pixel of it
   * (`contourStill`).
   */
  updateContour(ul, running = false, large = false) {
    const f = this.field;
    const rhoMax = f.rho_max > 0 ? f.rho_max : 1;
    const lineAt = (u) => 1 / (Math.sqrt(Math.max(0, u)) + 1 / rhoMax);
    const visible = (a, b) => Math.abs(lineAt(a) - lineAt(b)) * this.view.scale > 0.5;
    const cached = this.contourCache.ul;
    const now = performance.now();
    const moved = !Number.isFinite(cached) || visible(ul, cached);
    const key = this.contourKey();
    const viaWorker = Boolean(this.contourWorker && running && this.contourDrawn && this.contourFor === key);
    // While the run plays, at most every CONTOUR_PERIOD_MS and when the worker can take it; at once when it paused or ended.
    if (
      moved &&
      (!running || !Number.isFinite(cached) || now - (this.contourAt ?? -Infinity) >= CONTOUR_PERIOD_MS) &&
      (!viaWorker || this.contourWorkerReady(now))
    ) {
      this.contourAt = now;
      this.contourSeq = (this.contourSeq ?? 0) + 1;
      const still = viaWorker ? null : this.contourStill.find((e) => e.key === key && !visible(ul, e.cache.ul));
      if (still) {
        // Its line again, with a new sequence number: an older line of the worker's that comes back now is not shown over it.
        still.cache.seq = this.contourSeq;
        this.contourCache = still.cache;
      } else if (large && this.contourWorker) {
        // A large map's line is traced in the worker too (marching squares over the field: 16–50 ms
        // of this thread for a 2048 × 2048 map's 13.6 k segments at load 14); `count` comes with it.
        this.contourCache = { ul, segments: null, count: 0, seq: this.contourSeq };
      } else {
        this.contourCache = { ul, segments: fieldContour(f, ul), seq: this.contourSeq };
      }
    }
    if (this.contourDrawn === this.contourCache) return;
    if (viaWorker) {
      // Only the level moved while the run plays: the worker strokes it, the last line stays meanwhile.
      this.postContour();
      return;
    }
    const still = this.contourStill.find((e) => e.key === key && e.cache === this.contourCache);
    if (!still && large && this.contourWorker) {
      // A large map's line (at the fitted view of a 2048 × 2048 map 13.6 k dashed segments: 150–170 ms
      // of this thread to stroke and rasterise at load 14) goes to the worker as well, still or not:
      // the last line of this view and field stays until it comes back, none of another.
      if (this.contourFor !== key) {
        this.contourFor = key;
        this.contourDrawn = null;
      }
      const cw = this.contourWorker;
      if (cw.busy?.cache === this.contourCache && cw.busy.key === key) return;
      // (Busy with an older line, or this one for another view: this one goes when that one is back, `useContourWorker`.)
      if (cw.busy) cw.waiting = true;
      else this.postContour();
      return;
    }
    // (A line meant for the worker, stroked here after all: traced here.)
    this.contourCache.segments ??= fieldContour(f, this.contourCache.ul);
    this.contourDrawn = this.contourCache;
    this.contourFor = key;
    if (still) {
      this.showContour(still.image, 'still');
      return;
    }
    strokeContour(this.contourLayer.getContext('2d'), this.contourPoints(), this.dpr);
    if (typeof this.contourLayer.transferToImageBitmap !== 'function') {
      this.showContour(null, 'page');
      return;
    }
    const image = this.contourLayer.transferToImageBitmap();
    this.showContour(image, 'page');
    // Kept for this view and field, newest first; the others' bitmaps are closed (none of them is the one shown).
    const keep = [{ key, cache: this.contourCache, image }, ...this.contourStill.filter((e) => e.key === key)];
    for (const e of [...this.contourStill.filter((e) => e.key !== key), ...keep.slice(CONTOUR_STILL)]) e.image.close();
    this.contourStill = keep.slice(0, CONTOUR_STILL);
  }

  /**
   * Hit points (squares) and leave points (triangles) of a run, from its
   * recorded channels (`ev`: explain.js `runEvents`, see `events`: µNav's
   * `hit` / `leave`, or where U leaves / returns to 0 once the recorder
   * thinned its samples; Bug2's switches into and out of boundary
   * following) at its recorded positions `xy`. In compare mode each run's
   * points have its colour as the outline.
   */
  drawHitLeave(ctx, run, xy, ev) {
    ctx.strokeStyle = isBug(run.algorithm) ? run.color : '#fff';
    ctx.lineWidth = 1.5;
    for (const [list, isHit] of [[ev.hit, true], [ev.leave, false]]) {
      for (const i of list) {
        const [x, y] = this.toScreen([xy[2 * i], xy[2 * i + 1]]);
        ctx.beginPath();
        if (isHit) {
          ctx.fillStyle = COLORS.hit;
          ctx.rect(x - 4.5, y - 4.5, 9, 9);
        } else {
          ctx.fillStyle = COLORS.leave;
          ctx.moveTo(x, y - 6);
          ctx.lineTo(x + 6, y + 5);
          ctx.lineTo(x - 6, y + 5);
          ctx.closePath();
        }
        ctx.fill();
        ctx.stroke();
      }
    }
  }

  /**
   * The hit and leave points ({hit, leave}: sample indices) of a run's first
   * `n` samples (explain.js `runEvents`), cached: a scan of the whole
   * recording, so while the run grows it is redone at most every
   * EVENTS_PERIOD_MS (the markers of the newest samples lag by that much);
   * at once when the run has ended, was thinned or started over. The same
   * object comes back while the points stay the same (the marks layer is
   * redrawn only when it changes).
   */
  events(sim, names, views, n) {
    const stride = sim.stride();
    const now = performance.now();
    const c = this.eventCache.get(sim);
    const same = c && c.epoch === this.runEpoch && c.stride === stride && n >= c.n;
    if (same && (c.n === n || (now - c.at < EVENTS_PERIOD_MS && sim.status() === 'running'))) return c.ev;
    const all = runEventsOf(sim, this.runEpoch, names, (i) => views.channel(i), n, stride);
    let ev = { hit: all.hit, leave: all.leave };
    // The same points as before (the run grew without one), none at the sample that was the last one then
    // (a provisional one, which the recorder may have rewritten since): the same object.
    if (same && samePoints(ev.hit, c.ev.hit, c.n - 1) && samePoints(ev.leave, c.ev.leave, c.n - 1)) ev = c.ev;
    this.eventCache.set(sim, { n, stride, epoch: this.runEpoch, at: now, ev });
    return ev;
  }

  /** Goal-bearing arrow and closest-obstacle vector, rotated F_R → world by the heading. */
  drawPercept(ctx, st) {
    const from = [st.x, st.y];
    if (Array.isArray(st.goal_bearing)) {
      const g = rotate(st.goal_bearing, st.heading);
      const len = 44 / this.view.scale;
      this.arrow(ctx, from, [st.x + g[0] * len, st.y + g[1] * len], COLORS.bearing);
    }
    if (Array.isArray(st.obstacle)) {
      const r = rotate(st.obstacle, st.heading);
      this.arrow(ctx, from, [st.x + r[0], st.y + r[1]], COLORS.obstacleVec);
    }
  }

  arrow(ctx, a, b, colour) {
    const [x0, y0] = this.toScreen(a);
    const [x1, y1] = this.toScreen(b);
    const ang = Math.atan2(y1 - y0, x1 - x0);
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(x1, y1);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - 9 * Math.cos(ang - 0.4), y1 - 9 * Math.sin(ang - 0.4));
    ctx.lineTo(x1 - 9 * Math.cos(ang + 0.4), y1 - 9 * Math.sin(ang + 0.4));
    ctx.closePath();
    ctx.fill();
  }

  /** The robot: a disc with a pointed nose along its heading (the direction of motion). */
  drawRobot(ctx, st, colour, radius) {
    const [x, y] = this.toScreen([st.x, st.y]);
    const r = Math.max(6, radius * this.view.scale);
    const c = Math.cos(st.heading);
    const s = -Math.sin(st.heading);
    ctx.fillStyle = colour;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    // Body and nose as one outline: the nose's tip 1.9 r ahead.
    const tip = [x + 1.9 * r * c, y + 1.9 * r * s];
    const side = 0.75;
    ctx.moveTo(tip[0], tip[1]);
    ctx.lineTo(x + r * Math.cos(Math.atan2(s, c) + side), y + r * Math.sin(Math.atan2(s, c) + side));
    ctx.arc(x, y, r, Math.atan2(s, c) + side, Math.atan2(s, c) - side + 2 * Math.PI);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    // A wheel axle across the body, so it reads as a robot, not a letter.
    ctx.beginPath();
    ctx.moveTo(x - 0.8 * r * s, y + 0.8 * r * c);
    ctx.lineTo(x + 0.8 * r * s, y - 0.8 * r * c);
    ctx.stroke();
  }

  /** Start / goal: a disc with a white rim, its letter beside it (a robot on it leaves the letter readable). */
  drawMarker(ctx, p, colour, label) {
    const [x, y] = this.toScreen(p);
    if (coarsePointer()) {
      // On a touch screen, show the 44 px grab area of the handle.
      ctx.fillStyle = 'rgba(255, 255, 255, 0.55)';
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(x, y, 22, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    ctx.fillStyle = colour;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(x, y, 9, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
    ctx.font = 'bold 13px system-ui, sans-serif';
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    ctx.lineWidth = 3;
    ctx.strokeText(label, x + 8, y - 7);
    ctx.fillText(label, x + 8, y - 7);
  }
}

/**
 * Two 2D contexts as one, for the calls `strokeTrail` and `jumpSegment`
 * make: the trail's new segments go onto the trail layer and the base layer
 * alike (each path is built on both).
 */
class Tee {
  constructor(a, b) {
    this.a = a;
    this.b = b;
  }

  set strokeStyle(v) {
    this.a.strokeStyle = v;
    this.b.strokeStyle = v;
  }

  set lineWidth(v) {
    this.a.lineWidth = v;
    this.b.lineWidth = v;
  }

  set lineCap(v) {
    this.a.lineCap = v;
    this.b.lineCap = v;
  }

  set lineJoin(v) {
    this.a.lineJoin = v;
    this.b.lineJoin = v;
  }

  set globalAlpha(v) {
    this.a.globalAlpha = v;
    this.b.globalAlpha = v;
  }

  setLineDash(d) {
    this.a.setLineDash(d);
    this.b.setLineDash(d);
  }

  save() {
    this.a.save();
    this.b.save();
  }

  restore() {
    this.a.restore();
    this.b.restore();
  }

  beginPath() {
    this.a.beginPath();
    this.b.beginPath();
  }

  moveTo(x, y) {
    this.a.moveTo(x, y);
    this.b.moveTo(x, y);
  }

  lineTo(x, y) {
    this.a.lineTo(x, y);
    this.b.lineTo(x, y);
  }

  stroke() {
    this.a.stroke();
    this.b.stroke();
  }
}

/** Whether two lists of sample indices are the same, every index below `below`. */
function samePoints(a, b, below) {
  return a.length === b.length && a.every((v, i) => v === b[i] && v < below);
}

/** How many of the (increasing) recorded `steps` are at most `step`. */
function samplesUpTo(steps, step) {
  let lo = 0;
  let hi = steps.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (steps[mid] <= step) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** Renders the sampled U as a small image (row 0 at min y, so flipped). */
function fieldImage(field) {
  const { values, cols, rows } = field;
  const c = document.createElement('canvas');
  c.width = cols;
  c.height = rows;
  const ctx = c.getContext('2d');
  const img = ctx.createImageData(cols, rows);
  const top = Math.log1p(Math.max(4 * (field.ul || 1), 1e-9));
  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < cols; i++) {
      const u = values[j * cols + i];
      const o = ((rows - 1 - j) * cols + i) * 4;
      if (!(u > 0)) {
        img.data[o + 3] = 0;
        continue;
      }
      const t = Number.isFinite(u) ? Math.min(1, Math.log1p(u) / top) : 1;
      img.data[o] = Math.round(200 - 110 * t);
      img.data[o + 1] = Math.round(185 - 150 * t);
      img.data[o + 2] = Math.round(235 - 75 * t);
      img.data[o + 3] = Math.round(40 + 120 * t);
    }
  }
  ctx.putImageData(img, 0, 0);
  return c;
}
