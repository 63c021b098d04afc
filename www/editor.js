// The world editor: drawing tools, paint mode, selection with handles, the
// eraser, start/goal dragging, pan and zoom, copy and paste, undo/redo.
// Pointer Events only, so mouse, pen and touch work alike; two touching
// fingers pinch-zoom and pan.
//
// The editor never changes the world itself: it proposes a new obstacle list
// or marker position to its host, which validates it through the wasm module
// and answers whether it was accepted. Every gesture (a drag, a stroke, a key
// press, a paste) is one undo step: a snapshot is taken when it starts and
// pushed once when it ends with the world changed.
//
// Live mode: when the host says a run is playing or has ended (`host.live()`),
// dragging start, goal or an obstacle applies the change at every pointer
// move and asks the host to keep playing (`host.resume()`), so the run starts
// over under the pointer; otherwise the drag is previewed and applied on
// release.
//
// Live world (`host.dynamic.liveWorld()`, while a run plays): dragging an
// obstacle's body moves it in the running world with each pointer delta
// (no restart; dynamic.js), and Shift-dragging a robot (also while paused)
// carries it. Hit tests use the obstacles where they are drawn now.
//
// Keyboard: the canvas is one stop of the page's Tab order. On it, Enter
// selects the first obstacle; while one is selected, Tab and Shift+Tab go
// to the next and previous (in the world's order, the view panned to show
// each), then to the start and the goal, so arrows, Delete and the
// clipboard keys act on one obstacle, and arrows move S and G, without a
// pointer. Past the goal (or the first obstacle), or with nothing selected
// (Esc clears the selection), Tab leaves the canvas as usual. What is
// selected, moved or deleted is said through `host.announce` (a polite
// live region).

import { obstacleAt, translateObstacle, obstacleBox, cutWall } from './geometry.js';
import { clearCellsNear } from './grid.js';
import {
  handlesOf, dragHandle, rotateObstacle, canRotate, groupBox, boxesOverlap, crossingEdges, MIN_SIZE_M,
} from './shapes.js';
import {
  DEFAULT_CELL_M, CELL_MIN_M, CELL_MAX_M, MAX_STROKE_CELLS, cellKey, parseKey, cellOf, cellsAlongSegment,
  readCells, applyStroke, cellsNear,
} from './paint.js';

/** The tools, their keyboard shortcuts and labels (also used by the help overlay). */
export const TOOLS = [
  { id: 'select', key: 'v', label: 'Select / edit', hint: 'click or drag a box to select (Shift adds), or on the focused canvas Enter, then Tab through the obstacles; drag to move, handles resize, reshape and rotate; Delete, Ctrl+C/V/D, arrows nudge' },
  { id: 'paint', key: 'b', label: 'Paint cells', hint: 'drag to paint wall cells; a drag that starts on a painted cell erases' },
  { id: 'rect', key: 'r', label: 'Rectangle', hint: 'drag from one corner to the other (or Enter on the focused canvas: a 1 m square at the centre of the view)' },
  { id: 'polygon', key: 'p', label: 'Polygon', hint: 'click the vertices; click the first one, double-click or Enter to close; drag a vertex to fix it, Backspace removes the last (or Enter on the focused canvas: a triangle at the centre of the view, its points typed in the selected obstacle panel)' },
  { id: 'circle', key: 'c', label: 'Circle', hint: 'drag from the centre outwards (or Enter on the focused canvas: a circle of radius 0.5 m at the centre of the view)' },
  { id: 'wall', key: 'w', label: 'Freehand wall', hint: 'drag to draw a thick stroke (or Enter on the focused canvas: a 2 m wall at the centre of the view, its points typed in the selected obstacle panel)' },
  { id: 'eraser', key: 'e', label: 'Eraser', hint: 'click or drag over obstacles to delete them; a freehand wall or painted cells lose only what the stroke passes over (one undo step per stroke)' },
  { id: 'pan', key: 'h', label: 'Pan', hint: 'drag to move the view; the wheel or a pinch zooms' },
];

/** Distance (CSS px) within which a click grabs start/goal, a handle, or closes a polygon. */
const GRAB_PX = 14;
/** The same for a finger or pen: start and goal are 44 px targets (a finger needs ≥ 32 px). */
const TOUCH_GRAB_PX = 22;
/** Radius (CSS px) of a handle's hit area. */
const HANDLE_PX = 8;
/** Distance (CSS px) of the rotate handle above the selection's box. */
const ROTATE_PX = 26;
/** Pointer travel (CSS px) below which a press is a click, not a drag. */
const CLICK_PX = 4;
/** Spacing (m) between the recorded points of a freehand wall. */
const WALL_SPACING_M = 0.08;
/** Undo depth. */
const HISTORY = 200;
/** The eraser's path between two pointer events is tested every this many pixels (its hit slack is 4 px). */
const ERASE_STEP_PX = 3;
/** At most this many points of one event's path (a jump across a 3000 px canvas still sweeps every 3 px). */
const MAX_ERASE_POINTS = 1000;
/** The wheel's zoom: e^(−this) per pixel scrolled (`wheelZoom`). */
const WHEEL_ZOOM_PER_PX = 0.0015;
/** Pixels one line of wheel scrolling (`deltaMode` 1) counts for. */
const WHEEL_LINE_PX = 0.05 / WHEEL_ZOOM_PER_PX;
/**
 * A trackpad's pinch comes as wheel events with `ctrlKey` whose deltaY is
 * −100 ln(the fingers' scale) (Chromium; Firefox alike): e^(−deltaY / 100)
 * follows the fingers. A mouse wheel turned with Ctrl held gives 100 px a
 * notch: at most this many pixels an event count (e^0.1 a notch).
 */
const PINCH_PX = 100;
const PINCH_MAX_PX = 10;
/** Offset (m) of each paste from what was copied. */
const PASTE_OFFSET_M = 0.5;
/** The tools whose shape Enter on the focused canvas adds at the centre of the view. */
const KEY_DRAWN = ['rect', 'circle', 'polygon', 'wall'];
/** Arrow-key nudge (m), and with Shift. */
const NUDGE_M = 0.1;
const NUDGE_BIG_M = 1;
/** Rotation snap with Shift (rad). */
const ROTATE_SNAP = Math.PI / 12;

/** Painted cells keep this multiple of the robot's radius clear around start and goal. */
const ROBOT_CLEARANCE = 1.05;

const ORANGE = '#f39c12';
/** The keyboard focus ring around the selected obstacles (the page's accent). */
const FOCUS_RING = '#1f6fd1';
const RED = '#d7301f';

export class Editor {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {import('./render.js').Renderer} renderer
   * @param {object} host {scenario(): object,
   *   setObstacles(list, {quiet, note, origin}): boolean, setMarker(which, xy, {quiet}): boolean,
   *   snapshot(): object (what undo restores), restore(snapshot): boolean, redraw(), changed(), settled() (a gesture ended), selectionChanged(),
   *   message(text, kind), live(): boolean, resume(), restyle(),
   *   dynamic (optional): {liveWorld(), hitObstacles(), robotAt(px, touch), startCarry(run, at), carry(c),
   *   moveLive(indices, dx, dy), liveEditEnded()} (dynamic.js)}
   */
  constructor(canvas, renderer, host) {
    this.canvas = canvas;
    this.renderer = renderer;
    this.host = host;
    this.tool = 'select';
    this.snap = false;
    /** Grid step (m) used by snapping and drawn on the canvas. */
    this.gridStep = 0.5;
    /** Paint mode's cell size (m). */
    this.cellSize = DEFAULT_CELL_M;
    /** How painted cells are written into the world: 'grid' (one grid obstacle) or 'rects' (see paint.js). */
    this.paintForm = 'rects';
    /** Thickness (m) of freehand walls. */
    this.wallThickness = 0.2;
    /** Indices of the selected obstacles, ascending. */
    this.selected = [];
    /** The polygon being drawn: {points, hover} or null (kept across pointer presses). */
    this.draft = null;
    /** What the held pointer is doing (see down()). */
    this.drag = null;
    this.pointers = new Map();
    this.undoStack = [];
    this.redoStack = [];
    this.clipboard = null;
    this.pasteCount = 0;
    this.spaceHeld = false;
    /** The paint cell under the pointer (for the hover outline), or null. */
    this.hoverCell = null;
    /** The start or goal chosen with the keyboard (Tab past the last obstacle): 'start', 'goal' or null. */
    this.keyMarker = null;
    /** After a keyboard delete: the index Tab goes on from (the next obstacle takes the deleted one's place), or null. */
    this.tabFrom = null;
    /** The painted cells of the last obstacle list asked about: {obstacles, cell, cells}. */
    this.paintCache = null;
    this.listen();
  }

  listen() {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => this.down(e));
    c.addEventListener('pointermove', (e) => this.move(e));
    c.addEventListener('pointerup', (e) => this.up(e));
    c.addEventListener('pointercancel', (e) => this.cancelPointer(e));
    c.addEventListener('pointerleave', () => {
      if (this.hoverCell) {
        this.hoverCell = null;
        this.host.redraw();
      }
    });
    c.addEventListener('dblclick', (e) => {
      if (this.tool === 'polygon') {
        e.preventDefault();
        this.closePolygon();
      }
    });
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [x, y] = this.local(e);
      this.renderer.zoomAt(x, y, wheelZoom(e, this.renderer.height));
      this.host.redraw();
    }, { passive: false });
    // Safari's trackpad pinch: gesture events (no wheel), each with the scale since the gesture began.
    let gesture = 1;
    c.addEventListener('gesturestart', (e) => {
      e.preventDefault();
      gesture = 1;
    });
    c.addEventListener('gesturechange', (e) => {
      e.preventDefault();
      if (!(e.scale > 0) || !Number.isFinite(e.scale)) return;
      const [x, y] = Number.isFinite(e.clientX) && Number.isFinite(e.clientY) ? this.local(e) : [this.renderer.width / 2, this.renderer.height / 2];
      this.renderer.zoomAt(x, y, e.scale / gesture);
      gesture = e.scale;
      this.host.redraw();
    });
    c.addEventListener('gestureend', (e) => e.preventDefault());
    c.addEventListener('contextmenu', (e) => e.preventDefault());
    c.addEventListener('focus', () => {
      const n = this.host.scenario()?.obstacles?.length ?? 0;
      const sel = this.selection >= 0 ? ` ${this.describe(this.selection)} is selected.` : '';
      const how = n
        ? ' Enter selects the first, then Tab and Shift+Tab go through them and on to the start and the goal; arrows move the selection, F2 types its coordinates, Delete removes it, Esc clears it.'
        : ' Enter selects the start, then Tab the goal; arrows move them, Esc clears the selection.';
      this.host.announce?.(`World editor, ${n} obstacle${n === 1 ? '' : 's'}.${sel}${how}`);
      this.host.redraw();
    });
    c.addEventListener('blur', () => this.host.redraw());
  }

  // ---- tools and settings -------------------------------------------------

  setTool(tool) {
    if (this.draft && tool !== 'polygon') {
      if (this.draft.points.length) this.host.message?.('The polygon draft was dropped (a different tool was chosen).', 'info');
      this.draft = null;
    }
    this.tool = tool;
    this.canvas.dataset.tool = tool;
    this.canvas.style.cursor = '';
    this.hoverCell = null;
    this.host.restyle?.();
    this.host.redraw();
  }

  /** Sets paint mode's cell size (m); returns false (unchanged) when out of range. */
  setCellSize(m) {
    if (!(m >= CELL_MIN_M && m <= CELL_MAX_M)) return false;
    this.cellSize = m;
    this.host.restyle?.();
    this.host.redraw();
    return true;
  }

  /** The grid step (m) the renderer should draw: paint cells in paint mode, the snap grid otherwise. */
  displayGrid() {
    return this.tool === 'paint' ? this.cellSize : this.gridStep;
  }

  // ---- coordinates and hit tests ------------------------------------------

  local(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /** World point (m) under the event, snapped to the grid when snapping is on. */
  worldAt(e, snap = this.snap) {
    const [x, y] = this.local(e);
    const p = this.renderer.toWorld(x, y);
    return snap ? this.snapPoint(p) : p;
  }

  snapPoint(p) {
    const g = this.gridStep;
    return [Math.round(p[0] / g) * g, Math.round(p[1] / g) * g];
  }

  markerAt(e) {
    const [x, y] = this.local(e);
    const sc = this.host.scenario();
    for (const which of ['goal', 'start']) {
      const [mx, my] = this.renderer.toScreen(sc[which]);
      if (Math.hypot(mx - x, my - y) <= (e.pointerType === 'mouse' ? GRAB_PX : TOUCH_GRAB_PX)) return which;
    }
    return null;
  }

  nearScreen(p, e, px = GRAB_PX) {
    const [x, y] = this.local(e);
    const [sx, sy] = this.renderer.toScreen(p);
    return Math.hypot(sx - x, sy - y) <= px;
  }

  obstacleUnder(e) {
    const obstacles = this.host.dynamic?.hitObstacles() ?? this.host.scenario().obstacles;
    return obstacleAt(obstacles, this.worldAt(e, false), 4 / this.renderer.view.scale);
  }

  /**
   * The run whose robot a press at the event would push, or -1: a Shift-press
   * with a mouse, any press with a finger or pen (which have no Shift).
   */
  robotUnder(e) {
    if ((e.pointerType === 'mouse' && !e.shiftKey) || this.tool === 'pan' || !this.host.dynamic) return -1;
    return this.host.dynamic.robotAt(this.local(e), e.pointerType !== 'mouse');
  }

  /** The selected obstacles that still exist. */
  selectedObstacles() {
    const obs = this.host.scenario().obstacles;
    return this.selected.filter((i) => i < obs.length).map((i) => obs[i]);
  }

  /** The rotate handle of the selection: {at (m), center (m)} or null. */
  rotateHandle() {
    const obs = this.selectedObstacles();
    if (!obs.length || !obs.every(canRotate)) return null;
    if (obs.length === 1 && obs[0].type === 'circle') return null;
    const box = groupBox(obs);
    const center = [(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2];
    const top = this.renderer.toScreen([center[0], box.max[1]]);
    return { at: this.renderer.toWorld(top[0], top[1] - ROTATE_PX), center };
  }

  /** The handles drawn for the selection (one obstacle: its shape handles; always the rotate handle). */
  handles() {
    const out = [];
    const obs = this.selectedObstacles();
    if (obs.length === 1) {
      const s = this.renderer.view.scale;
      for (const h of handlesOf(obs[0])) {
        // Midpoints of edges too short on screen would sit on the vertex handles.
        if (h.kind === 'mid') {
          const pts = obs[0].points;
          const a = pts[h.index];
          const b = pts[(h.index + 1) % pts.length];
          if (Math.hypot(b[0] - a[0], b[1] - a[1]) * s < 4 * HANDLE_PX) continue;
        }
        out.push(h);
      }
    }
    const rot = this.rotateHandle();
    if (rot) out.push({ kind: 'rotate', at: rot.at, center: rot.center, cursor: 'grab' });
    return out;
  }

  /** The handle under the event (topmost: rotate, vertices, then midpoints), or null. */
  handleAt(e) {
    const hs = this.handles();
    const order = ['rotate', 'vertex', 'radius', 'rect', 'mid'];
    for (const kind of order) {
      for (const h of hs) if (h.kind === kind && this.nearScreen(h.at, e, HANDLE_PX)) return h;
    }
    return null;
  }

  // ---- pointer events -----------------------------------------------------

  down(e) {
    if (e.pointerType === 'mouse' && e.button !== 0 && e.button !== 1) return;
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // A synthetic or already-released pointer cannot be captured; the drag still works inside the canvas.
    }
    this.pointers.set(e.pointerId, this.local(e));
    if (this.pointers.size === 2) {
      // A second finger: whatever the first began becomes a pinch (an unfinished stroke is dropped, a live edit kept).
      this.finishLive();
      this.drag = { kind: 'pinch', ...pinchOf(this.pointers) };
      return;
    }
    if (this.pointers.size > 2) return;
    const p = this.worldAt(e);
    const live = Boolean(this.host.live?.());
    const robot = this.robotUnder(e);
    if (robot >= 0) {
      // Shift-drag on a robot: carry it (pushRobot), the run going on.
      this.drag = { kind: 'push', carry: this.host.dynamic.startCarry(robot, this.worldAt(e, false)) };
      this.setCursor('grabbing');
      this.host.redraw();
      return;
    }
    const marker = this.markerAt(e);
    if (marker && this.tool !== 'pan') {
      const from = this.host.scenario()[marker];
      this.drag = { kind: 'marker', which: marker, from, at: from, live, snapshot: this.snapshot() };
      this.setCursor('grabbing');
      this.host.redraw();
      return;
    }
    if (this.tool === 'pan' || e.button === 1 || this.spaceHeld) {
      this.drag = { kind: 'pan', last: this.local(e) };
      return;
    }
    switch (this.tool) {
      case 'rect':
      case 'circle':
        this.drag = { kind: this.tool, from: p, to: p };
        break;
      case 'wall':
        this.drag = { kind: 'wall', points: [p], last: p };
        break;
      case 'polygon':
        this.polygonDown(e, p);
        break;
      case 'paint':
        this.paintDown(e);
        break;
      case 'select':
        this.selectDown(e, p, live);
        break;
      case 'eraser':
        this.drag = { kind: 'erase', snapshot: this.snapshot(), live, erased: 0 };
        this.eraseAt(e);
        break;
      default:
        break;
    }
    this.publish();
    this.host.redraw();
  }

  selectDown(e, p, live) {
    const obstacles = this.host.scenario().obstacles;
    const h = this.handleAt(e);
    if (h) {
      const index = this.selected[0];
      this.drag = {
        kind: 'edit', op: h.kind === 'rotate' ? 'rotate' : 'handle', handle: h, indices: this.selected.slice(),
        base: obstacles, from: p, start: this.worldAt(e, false), next: null, live, snapshot: this.snapshot(), index,
      };
      this.setCursor(h.kind === 'rotate' ? 'grabbing' : h.cursor);
      return;
    }
    const idx = this.obstacleUnder(e);
    if (idx < 0) {
      this.drag = { kind: 'band', from: this.worldAt(e, false), to: this.worldAt(e, false), additive: e.shiftKey, startPx: this.local(e) };
      return;
    }
    if (e.shiftKey) {
      // Shift-click toggles one obstacle in or out of the selection.
      const has = this.selected.includes(idx);
      this.select(has ? this.selected.filter((i) => i !== idx) : [...this.selected, idx]);
      return;
    }
    if (!this.selected.includes(idx)) this.select([idx]);
    if (this.host.dynamic?.liveWorld()) {
      // The run plays: the obstacles move in the running world with each pointer delta.
      this.drag = { kind: 'live-move', indices: this.selected.slice(), last: this.worldAt(e, false), snapshot: this.snapshot() };
      this.setCursor('grabbing');
      return;
    }
    this.drag = {
      kind: 'edit', op: 'move', indices: this.selected.slice(), base: obstacles, from: p, next: null, live,
      snapshot: this.snapshot(),
    };
    this.setCursor('move');
  }

  polygonDown(e, p) {
    const d = this.draft ?? (this.draft = { points: [], hover: p });
    // A press on a draft vertex drags it; released without moving, on the first vertex it closes the polygon.
    for (let k = 0; k < d.points.length; k++) {
      const px = k === 0 && d.points.length >= 3 ? GRAB_PX : HANDLE_PX;
      if (this.nearScreen(d.points[k], e, px)) {
        this.drag = { kind: 'draft-vertex', index: k, startPx: this.local(e), moved: false, was: d.points[k] };
        return;
      }
    }
    d.points.push(p);
    d.hover = p;
  }

  /** The painted cells of the world at the current cell size (cached per obstacle list). */
  paintedCells() {
    const obstacles = this.host.scenario().obstacles;
    const c = this.paintCache;
    if (c?.obstacles === obstacles && c.cell === this.cellSize) return c.cells;
    const { cells } = readCells(obstacles, this.cellSize);
    this.paintCache = { obstacles, cell: this.cellSize, cells };
    return cells;
  }

  paintDown(e) {
    const sc = this.host.scenario();
    const cell = this.cellSize;
    const cells = this.paintedCells();
    const p = this.worldAt(e, false);
    const [i, j] = cellOf(p, cell);
    const key = cellKey(i, j);
    // PathFinding.js's convention: a stroke that starts on a painted cell erases, any other paints.
    const radius = (sc.robot?.radius ?? 0.1) * ROBOT_CLEARANCE;
    const blocked = new Set([sc.start, sc.goal].flatMap((q) => cellsNear(q, radius, cell)));
    this.drag = { kind: 'paint', erase: cells.has(key), painted: cells, blocked, stroke: new Set([key]), last: p };
  }

  move(e) {
    if (this.pointers.has(e.pointerId)) this.pointers.set(e.pointerId, this.local(e));
    const g = this.drag;
    if (g?.kind === 'pinch') {
      if (this.pointers.size < 2) return;
      const now = pinchOf(this.pointers);
      this.renderer.pan(now.cx - g.cx, now.cy - g.cy);
      if (g.dist > 0) this.renderer.zoomAt(now.cx, now.cy, now.dist / g.dist);
      Object.assign(g, now);
      this.host.redraw();
      return;
    }
    if (!g) {
      this.hover(e);
      return;
    }
    const p = this.worldAt(e);
    switch (g.kind) {
      case 'pan': {
        const here = this.local(e);
        this.renderer.pan(here[0] - g.last[0], here[1] - g.last[1]);
        g.last = here;
        break;
      }
      case 'marker':
        g.at = p;
        if (g.live) this.applyLive(() => this.host.setMarker(g.which, p, { quiet: true }));
        break;
      case 'rect':
      case 'circle':
        g.to = p;
        break;
      case 'wall': {
        const q = this.worldAt(e, false);
        if (Math.hypot(q[0] - g.last[0], q[1] - g.last[1]) >= WALL_SPACING_M) {
          g.points.push(q);
          g.last = q;
        }
        break;
      }
      case 'paint': {
        const q = this.worldAt(e, false);
        for (const [i, j] of cellsAlongSegment(g.last, q, this.cellSize)) {
          if (g.stroke.size >= MAX_STROKE_CELLS) break;
          g.stroke.add(cellKey(i, j));
        }
        g.last = q;
        this.hoverCell = cellOf(q, this.cellSize);
        break;
      }
      case 'erase':
        if (this.pointers.has(e.pointerId)) this.eraseAt(e);
        break;
      case 'band':
        g.to = this.worldAt(e, false);
        break;
      case 'draft-vertex': {
        const [x, y] = this.local(e);
        if (!g.moved && Math.hypot(x - g.startPx[0], y - g.startPx[1]) < CLICK_PX) break;
        g.moved = true;
        if (this.draft) this.draft.points[g.index] = p;
        break;
      }
      case 'push':
        if (g.carry) {
          g.carry.at = this.worldAt(e, false);
          this.host.dynamic.carry(g.carry);
        }
        break;
      case 'live-move': {
        const q = this.worldAt(e, false);
        if (q[0] !== g.last[0] || q[1] !== g.last[1]) this.host.dynamic.moveLive(g.indices, q[0] - g.last[0], q[1] - g.last[1]);
        g.last = q;
        break;
      }
      case 'edit':
        g.next = this.editResult(g, p, e);
        if (g.live && g.next) this.applyLive(() => this.host.setObstacles(g.next, { quiet: true }));
        break;
      default:
        break;
    }
    this.host.redraw();
  }

  /** The obstacle list an edit drag gives with the pointer at p (m), or null for no change. */
  editResult(g, p, e) {
    const base = g.base;
    const dx = p[0] - g.from[0];
    const dy = p[1] - g.from[1];
    if (g.op === 'move') {
      if (dx === 0 && dy === 0) return null;
      const set = new Set(g.indices);
      return base.map((ob, i) => (set.has(i) ? translateObstacle(ob, dx, dy) : ob));
    }
    if (g.op === 'rotate') {
      const c = g.handle.center;
      const q = this.worldAt(e, false);
      let theta = Math.atan2(q[1] - c[1], q[0] - c[0]) - Math.atan2(g.start[1] - c[1], g.start[0] - c[0]);
      if (e.shiftKey) theta = Math.round(theta / ROTATE_SNAP) * ROTATE_SNAP;
      if (theta === 0) return null;
      const set = new Set(g.indices);
      return base.map((ob, i) => (set.has(i) ? rotateObstacle(ob, c, theta) : ob));
    }
    const i = g.index;
    if (!(i >= 0 && i < base.length)) return null;
    const changed = dragHandle(base[i], g.handle, p);
    return base.map((ob, k) => (k === i ? changed : ob));
  }

  /** Applies a change during a live drag and keeps the run playing. */
  applyLive(apply) {
    if (apply()) this.host.resume?.();
  }

  /** Cursor feedback while no button is held. */
  hover(e) {
    let cursor = '';
    if (this.tool === 'paint') {
      const c = cellOf(this.worldAt(e, false), this.cellSize);
      if (!this.hoverCell || c[0] !== this.hoverCell[0] || c[1] !== this.hoverCell[1]) {
        this.hoverCell = c;
        this.host.redraw();
      }
    }
    if (this.robotUnder(e) >= 0) cursor = 'grab';
    else if (this.tool !== 'pan' && this.markerAt(e)) cursor = 'grab';
    else if (this.tool === 'select' && this.host.dynamic?.liveWorld() && this.obstacleUnder(e) >= 0) cursor = 'grab';
    else if (this.tool === 'select') {
      const h = this.handleAt(e);
      if (h) cursor = h.cursor;
      else if (this.obstacleUnder(e) >= 0) cursor = 'move';
    } else if (this.tool === 'eraser' && this.obstacleUnder(e) >= 0) cursor = 'pointer';
    else if (this.tool === 'polygon' && this.draft?.points.some((q) => this.nearScreen(q, e, HANDLE_PX))) cursor = 'move';
    if (this.tool === 'polygon' && this.draft) {
      this.draft.hover = this.worldAt(e);
      this.host.redraw();
    }
    this.setCursor(cursor);
  }

  setCursor(cursor) {
    if (this.canvas.style.cursor !== cursor) this.canvas.style.cursor = cursor;
  }

  up(e) {
    const wasPinch = this.drag?.kind === 'pinch';
    this.pointers.delete(e.pointerId);
    if (wasPinch) {
      if (this.pointers.size < 2) this.drag = null;
      return;
    }
    const g = this.drag;
    this.drag = null;
    this.setCursor('');
    if (!g) return;
    const sc = this.host.scenario();
    const obstacles = sc.obstacles;
    switch (g.kind) {
      case 'marker': {
        const moved = g.at[0] !== g.from[0] || g.at[1] !== g.from[1];
        if (g.live) {
          // What the moves applied is the world already (re-applying would start the run over):
          // only a last refused position is tried once more, to say why.
          const now = sc[g.which];
          if ((now[0] !== g.at[0] || now[1] !== g.at[1]) && this.host.setMarker(g.which, g.at)) this.host.resume?.();
          this.commit(g.snapshot);
        } else if (moved && this.host.setMarker(g.which, g.at)) {
          this.pushHistory(g.snapshot);
        }
        break;
      }
      case 'rect': {
        const min = [Math.min(g.from[0], g.to[0]), Math.min(g.from[1], g.to[1])];
        const max = [Math.max(g.from[0], g.to[0]), Math.max(g.from[1], g.to[1])];
        if (max[0] - min[0] >= MIN_SIZE_M && max[1] - min[1] >= MIN_SIZE_M) {
          this.propose([...obstacles, { type: 'rect', min, max }]);
        } else {
          this.host.message?.('A rectangle is drawn by dragging from one corner to the other.', 'info');
        }
        break;
      }
      case 'circle': {
        const radius = Math.hypot(g.to[0] - g.from[0], g.to[1] - g.from[1]);
        if (radius >= MIN_SIZE_M) this.propose([...obstacles, { type: 'circle', center: g.from, radius }]);
        else this.host.message?.('A circle is drawn by dragging from its centre outwards.', 'info');
        break;
      }
      case 'wall':
        if (g.points.length < 2) {
          this.host.message?.('A freehand wall is drawn by dragging; a click alone adds nothing.', 'info');
        } else {
          this.propose([...obstacles, { type: 'wall', points: g.points, thickness: this.wallThickness }]);
        }
        break;
      case 'paint':
        this.finishStroke(g);
        break;
      case 'erase':
        this.commit(g.snapshot);
        if (g.live && g.erased) this.host.resume?.();
        break;
      case 'band':
        this.finishBand(g, e);
        break;
      case 'draft-vertex':
        if (!g.moved && g.index === 0 && this.draft?.points.length >= 3) this.closePolygon();
        break;
      case 'live-move':
        this.host.dynamic.liveEditEnded();
        this.commit(g.snapshot);
        break;
      case 'edit':
        if (g.live) {
          if (g.next && obstacles !== g.next && this.host.setObstacles(g.next)) this.host.resume?.();
          this.commit(g.snapshot);
        } else if (g.next) {
          this.propose(g.next, { snapshot: g.snapshot });
        }
        break;
      default:
        break;
    }
    this.hover(e);
    this.publish();
    this.host.settled?.();
    this.host.redraw();
  }

  cancelPointer(e) {
    this.pointers.delete(e.pointerId);
    this.finishLive();
    this.drag = null;
    this.host.settled?.();
    this.host.redraw();
  }

  /** A live drag interrupted (pinch, cancel): what it already applied becomes one undo step. */
  finishLive() {
    const g = this.drag;
    if (g?.kind === 'live-move') this.host.dynamic.liveEditEnded();
    if (g?.snapshot && (g.live || g.kind === 'erase' || g.kind === 'live-move')) this.commit(g.snapshot);
  }

  finishStroke(g) {
    const sc = this.host.scenario();
    const radius = (sc.robot?.radius ?? 0.1) * ROBOT_CLEARANCE;
    const result = applyStroke(sc.obstacles, this.cellSize, g.stroke, g.erase, [sc.start, sc.goal], radius, this.paintForm);
    if (result.skipped) {
      this.host.message?.(`${result.skipped} cell${result.skipped === 1 ? ' was' : 's were'} left free: a wall there would cover the start or the goal.`, 'info');
    }
    if (!result.changed) return;
    this.select([]);
    this.propose(result.obstacles);
  }

  finishBand(g, e) {
    const [x, y] = this.local(e);
    if (Math.hypot(x - g.startPx[0], y - g.startPx[1]) < CLICK_PX) {
      if (!g.additive) this.select([]);
      return;
    }
    const band = {
      min: [Math.min(g.from[0], g.to[0]), Math.min(g.from[1], g.to[1])],
      max: [Math.max(g.from[0], g.to[0]), Math.max(g.from[1], g.to[1])],
    };
    const hit = [];
    this.host.scenario().obstacles.forEach((ob, i) => {
      if (boxesOverlap(obstacleBox(ob), band)) hit.push(i);
    });
    this.select(g.additive ? [...new Set([...this.selected, ...hit])] : hit);
  }

  // ---- polygons -----------------------------------------------------------

  /** Closes the polygon draft; a draft that cannot be a polygon is kept with a message. */
  closePolygon() {
    const d = this.draft;
    if (!d) return;
    const keep = 'The draft is kept: drag a vertex to fix it, Backspace removes the last one, Esc drops it.';
    if (d.points.length < 3) {
      this.host.message?.(`A polygon needs at least 3 vertices (this one has ${d.points.length}): keep clicking. Esc drops the draft.`, 'info');
      return;
    }
    if (crossingEdges(d.points, true).size) {
      this.host.message?.(`The polygon's edges cross (shown in red). ${keep}`);
      this.host.redraw();
      return;
    }
    if (this.propose([...this.host.scenario().obstacles, { type: 'polygon', points: d.points }], { note: keep })) {
      this.draft = null;
    }
    this.host.redraw();
  }

  /** Backspace while drawing a polygon: drops its last vertex. Returns whether there was a draft. */
  popDraftVertex() {
    if (!this.draft) return false;
    this.draft.points.pop();
    if (!this.draft.points.length) this.draft = null;
    this.host.redraw();
    return true;
  }

  /** Escape: drop the shape being drawn, or the selection. */
  cancel() {
    if (document.activeElement === this.canvas) {
      // Pressed on the focused canvas: nothing selected, so the next Tab goes on to the page.
      this.tabFrom = null;
      if (this.selected.length && !this.drag && !this.draft) this.host.announce?.('Selection cleared. Tab leaves the world.');
    }
    if (this.drag && this.drag.kind !== 'pinch' && this.drag.kind !== 'pan') {
      const g = this.drag;
      this.drag = null;
      if (g.kind === 'live-move') this.host.dynamic.liveEditEnded();
      if (g.snapshot && (g.live || g.kind === 'erase' || g.kind === 'live-move')) this.commit(g.snapshot);
    } else if (this.draft) this.draft = null;
    else this.select([]);
    this.host.redraw();
  }

  // ---- selection, clipboard, keys -------------------------------------------

  /** Selects the obstacles at `indices` (or one index; -1 or [] for none). */
  select(indices) {
    const list = Array.isArray(indices) ? indices : indices >= 0 ? [indices] : [];
    this.selected = [...new Set(list)].sort((a, b) => a - b);
    if (this.selected.length) this.tabFrom = null;
    this.keyMarker = null;
    this.publish();
    this.host.selectionChanged?.(this.selected);
    this.host.redraw();
  }

  /** The single selected index, or -1 (none or several). */
  get selection() {
    return this.selected.length === 1 ? this.selected[0] : -1;
  }

  selectAll() {
    this.select(this.host.scenario().obstacles.map((_, i) => i));
    const n = this.selected.length;
    this.host.announce?.(`All ${n} obstacle${n === 1 ? '' : 's'} selected.`);
  }

  /**
   * Tab (`back`: Shift+Tab) on the focused canvas while obstacles are
   * selected (or one was just deleted by key): selects the next (previous)
   * one, and pans the view to it when it is off the screen. Returns false
   * when nothing is selected, or, having cleared the selection, when there
   * is none further: the Tab then leaves the canvas (one stop of the page's
   * Tab order, however many obstacles). `start`: Enter, which selects the
   * first obstacle with nothing selected.
   */
  cycle(back, start = false) {
    const n = this.host.scenario().obstacles.length;
    const sel = this.selected.filter((i) => i < n);
    // The items in Tab order: the obstacles 0 … n − 1, then the start (n) and the goal (n + 1).
    const at = this.keyMarker ? n + (this.keyMarker === 'goal' ? 1 : 0) : null;
    if (at === null && !start && !sel.length && this.tabFrom == null) return false;
    let next;
    if (at !== null) next = back ? at - 1 : at + 1;
    else if (!sel.length && this.tabFrom != null) next = back ? this.tabFrom - 1 : this.tabFrom;
    else if (!sel.length) next = 0;
    else next = back ? Math.min(...sel) - 1 : Math.max(...sel) + 1;
    this.tabFrom = null;
    if (next < 0 || next > n + 1) {
      this.select([]);
      return false;
    }
    if (next >= n) {
      this.select([]);
      const which = next === n ? 'start' : 'goal';
      this.keyMarker = which;
      const [x, y] = this.host.scenario()[which];
      this.revealPoint([x, y]);
      const m = (v) => String(Math.round(v * 100) / 100);
      this.host.announce?.(`${which === 'start' ? 'Start S' : 'Goal G'} at (${m(x)}, ${m(y)}). Arrows move it.`);
      this.publish();
      this.host.redraw();
      return true;
    }
    this.select([next]);
    this.reveal(next);
    this.host.announce?.(`${this.describe(next)}. Arrows move it, F2 types its coordinates, Delete removes it.`);
    return true;
  }

  /**
   * The keyboard's way to draw (Enter on the focused canvas with a drawing
   * tool): a shape at the view's centre, selected, so the arrows move it and
   * the selected obstacle's panel edits its coordinates — a 1 × 1 m
   * rectangle, a circle of radius 0.5 m, a triangle 1 m wide (polygon) or a
   * 2 m wall; true (the key was used).
   */
  insertAtCentre() {
    const r = this.renderer;
    let c = r.toWorld(r.width / 2, r.height / 2);
    if (this.snap) c = this.snapPoint(c);
    const at = (dx, dy) => [c[0] + dx, c[1] + dy];
    let ob;
    switch (this.tool) {
      case 'rect': ob = { type: 'rect', min: at(-0.5, -0.5), max: at(0.5, 0.5) }; break;
      case 'circle': ob = { type: 'circle', center: c, radius: 0.5 }; break;
      case 'polygon': ob = { type: 'polygon', points: [at(-0.5, -0.5), at(0.5, -0.5), at(0, 0.5)] }; break;
      default: ob = { type: 'wall', points: [at(-1, 0), at(1, 0)], thickness: this.wallThickness }; break;
    }
    const obstacles = this.host.scenario().obstacles;
    if (this.propose([...obstacles, ob])) {
      this.select([obstacles.length]);
      this.host.announce?.(`Added: ${this.describe(obstacles.length)}. Arrows move it, F2 types its ${ob.type === 'polygon' || ob.type === 'wall' ? 'points' : 'coordinates'}, Delete removes it.`);
    }
    return true;
  }

  /** Pans the view so that world point `p` is on the screen (centred) when it is not. */
  revealPoint(p) {
    const r = this.renderer;
    const [sx, sy] = r.toScreen(p);
    if (sx >= 0 && sy >= 0 && sx <= r.width && sy <= r.height) return;
    r.pan(r.width / 2 - sx, r.height / 2 - sy);
    this.host.redraw();
  }

  /** Arrow keys on the start or goal chosen with the keyboard: moves it (one undo step per press; a held key's repeats join it). */
  nudgeMarker(dx, dy, repeat) {
    const which = this.keyMarker;
    const [x, y] = this.host.scenario()[which];
    const snapshot = this.snapshot();
    const live = this.host.live?.();
    if (!this.host.setMarker(which, [x + dx, y + dy])) return true;
    if (!(repeat && this.lastNudge === this.undoStack.length)) {
      this.pushHistory(snapshot);
      this.lastNudge = this.undoStack.length;
    } else this.host.changed?.();
    if (live) this.host.resume?.();
    const [nx, ny] = this.host.scenario()[which];
    const m = (v) => String(Math.round(v * 100) / 100);
    this.host.announce?.(`${which === 'start' ? 'Start' : 'Goal'} moved to (${m(nx)}, ${m(ny)}).`);
    return true;
  }

  /** Pans the view so that obstacle `i` is on the screen (centred) when it is not all on it. */
  reveal(i) {
    const ob = this.host.scenario().obstacles[i];
    if (!ob) return;
    const r = this.renderer;
    const box = obstacleBox(ob);
    const [x0, y0] = r.toScreen([box.min[0], box.max[1]]);
    const [x1, y1] = r.toScreen([box.max[0], box.min[1]]);
    if (x0 >= 0 && y0 >= 0 && x1 <= r.width && y1 <= r.height) return;
    const [sx, sy] = r.toScreen([(box.min[0] + box.max[0]) / 2, (box.min[1] + box.max[1]) / 2]);
    r.pan(r.width / 2 - sx, r.height / 2 - sy);
    this.host.redraw();
  }

  /** Obstacle `i` in words, for the live region, numbered as the panel and the refusals number it: "Obstacle 2 (3 of 12): rectangle 2 × 1 m, centre (4, 5)". */
  describe(i) {
    const obstacles = this.host.scenario().obstacles;
    const ob = obstacles[i];
    if (!ob) return '';
    const m = (v) => String(Math.round(v * 100) / 100);
    const box = obstacleBox(ob);
    const w = box.max[0] - box.min[0];
    const h = box.max[1] - box.min[1];
    const centre = `centre (${m((box.min[0] + box.max[0]) / 2)}, ${m((box.min[1] + box.max[1]) / 2)})`;
    let what;
    switch (ob.type) {
      case 'rect': what = `rectangle ${m(w)} × ${m(h)} m, ${centre}`; break;
      case 'circle': what = `circle of radius ${m(ob.radius)} m, centre (${m(ob.center[0])}, ${m(ob.center[1])})`; break;
      case 'polygon': what = `polygon of ${ob.points.length} vertices, ${m(w)} × ${m(h)} m, ${centre}`; break;
      case 'wall': what = `wall of ${ob.points.length} points, ${m(ob.thickness)} m thick, ${m(w)} × ${m(h)} m, ${centre}`; break;
      case 'grid': what = `grid of ${ob.width} × ${ob.height} cells of ${m(ob.resolution)} m, ${centre}`; break;
      default: what = `${ob.type}, ${centre}`;
    }
    const moving = ob.motion ? `, moving (${ob.motion.type ?? 'motion'})` : '';
    return `Obstacle ${i} (${i + 1} of ${obstacles.length}): ${what}${moving}`;
  }

  deleteSelection() {
    const obstacles = this.host.scenario().obstacles;
    const set = new Set(this.selected.filter((i) => i < obstacles.length));
    if (!set.size) return;
    const one = set.size === 1 ? [...set][0] : -1;
    this.select([]);
    const origin = obstacles.map((_, i) => i).filter((i) => !set.has(i));
    if (this.propose(obstacles.filter((_, i) => !set.has(i)), { origin })) {
      const left = obstacles.length - set.size;
      const what = one >= 0 ? `Obstacle ${one}` : `${set.size} obstacles`;
      // The next Tab selects the obstacle that took its place.
      this.tabFrom = one >= 0 ? one : null;
      this.host.announce?.(`${what} deleted; ${left} left.`);
    }
  }

  copy() {
    const obs = this.selectedObstacles();
    if (!obs.length) return false;
    this.clipboard = structuredClone(obs);
    this.pasteCount = 0;
    this.host.message?.(`Copied ${obs.length} obstacle${obs.length === 1 ? '' : 's'}.`, 'info');
    return true;
  }

  cut() {
    if (!this.copy()) return;
    this.deleteSelection();
  }

  /** Pastes the clipboard, offset from where it was copied, and selects the copies. */
  paste() {
    if (!this.clipboard?.length) {
      this.host.message?.('Nothing to paste: select obstacles and press Ctrl+C first.', 'info');
      return;
    }
    this.pasteCount += 1;
    const off = PASTE_OFFSET_M * this.pasteCount;
    this.insertCopies(this.clipboard.map((ob) => translateObstacle(ob, off, -off)));
  }

  /** Ctrl+D: copies of the selection beside it, selected. */
  duplicate() {
    const obs = this.selectedObstacles();
    if (!obs.length) return;
    this.insertCopies(obs.map((ob) => translateObstacle(ob, PASTE_OFFSET_M, -PASTE_OFFSET_M)));
  }

  insertCopies(copies) {
    const obstacles = this.host.scenario().obstacles;
    if (this.propose([...obstacles, ...copies])) {
      this.select(copies.map((_, k) => obstacles.length + k));
    }
  }

  /** Arrow keys: moves the selection (one undo step per press; a held key's repeats join it). */
  nudge(dx, dy, repeat) {
    const obstacles = this.host.scenario().obstacles;
    const set = new Set(this.selected.filter((i) => i < obstacles.length));
    if (!set.size) return false;
    const next = obstacles.map((ob, i) => (set.has(i) ? translateObstacle(ob, dx, dy) : ob));
    let moved = false;
    if (repeat && this.lastNudge === this.undoStack.length) {
      moved = this.host.setObstacles(next);
    } else if (this.propose(next)) {
      this.lastNudge = this.undoStack.length;
      moved = true;
    }
    if (this.host.live?.()) this.host.resume?.();
    if (moved) {
      const box = groupBox(this.selectedObstacles());
      const m = (v) => String(Math.round(v * 100) / 100);
      this.host.announce?.(`Moved; centre (${m((box.min[0] + box.max[0]) / 2)}, ${m((box.min[1] + box.max[1]) / 2)}).`);
    }
    return true;
  }

  /**
   * The editor's own keys (call before the page's shortcuts): clipboard,
   * Delete/Backspace, arrows with a selection, Ctrl+A. Returns true when the
   * key was used.
   */
  key(e) {
    const used = this.handleKey(e);
    this.publish();
    return used;
  }

  handleKey(e) {
    const mod1 = e.ctrlKey || e.metaKey;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (mod1 && !e.altKey) {
      switch (key) {
        case 'c': return this.copy();
        case 'x': this.cut(); return true;
        case 'v': this.paste(); return true;
        case 'd': this.duplicate(); return true;
        case 'a': this.selectAll(); return true;
        default: return false;
      }
    }
    if (mod1 || e.altKey) return false;
    // Tab on the focused canvas goes through the selected obstacles (false: it leaves the canvas); Enter starts at the first.
    if (key === 'Tab' && document.activeElement === this.canvas) return this.cycle(e.shiftKey);
    // F2 (or Enter with the select tool) on the focused canvas with one obstacle selected: to its coordinates in the panel.
    if ((key === 'F2' || (key === 'Enter' && this.tool === 'select')) && document.activeElement === this.canvas && this.selection >= 0 && !this.draft) {
      return this.host.editFields?.(this.selection) ?? false;
    }
    // Enter with a drawing tool on the focused canvas: a shape at the view's centre, selected (then the arrows move it, the panel types its coordinates).
    if (key === 'Enter' && document.activeElement === this.canvas && !this.draft && KEY_DRAWN.includes(this.tool)) return this.insertAtCentre();
    if (key === 'Enter' && !e.shiftKey && document.activeElement === this.canvas && !this.draft && !this.selected.length && !this.keyMarker) return this.cycle(false, true);
    if (this.keyMarker && (key === 'Delete' || key === 'Backspace')) {
      this.host.announce?.(`The ${this.keyMarker} cannot be deleted; arrows move it.`);
      return true;
    }
    if (key === 'Delete' || key === 'Backspace') {
      if (this.tool === 'polygon' && this.popDraftVertex()) return true;
      this.deleteSelection();
      return true;
    }
    if (key === 'Enter' && this.draft) {
      this.closePolygon();
      return true;
    }
    const arrows = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    if (arrows[key] && this.keyMarker) {
      const step = e.shiftKey ? NUDGE_BIG_M : this.snap ? this.gridStep : NUDGE_M;
      return this.nudgeMarker(arrows[key][0] * step, arrows[key][1] * step, e.repeat);
    }
    if (arrows[key] && this.selected.length) {
      const step = e.shiftKey ? NUDGE_BIG_M : this.snap ? this.gridStep : NUDGE_M;
      return this.nudge(arrows[key][0] * step, arrows[key][1] * step, e.repeat);
    }
    return false;
  }

  // ---- changing the world -------------------------------------------------

  /**
   * Erases what the pointer passed over since the stroke's last event: the
   * segment from there to this event's point, every ERASE_STEP_PX (a quick
   * stroke's events are tens of pixels apart, more on a loaded machine, and
   * each one alone let a thin wall between two of them stand). Obstacles are
   * removed whole; a grid loses only the cells under the path (all the
   * painted walls are one grid), encoded once per event, and a freehand wall
   * only the stretch under it (a stroke across one opens a gap: the pieces
   * either side stay, `cutWall`).
   */
  eraseAt(e) {
    const g = this.drag?.kind === 'erase' ? this.drag : null;
    const q = this.worldAt(e, false);
    const from = g?.last ?? q;
    if (g) g.last = q;
    const scale = this.renderer.view.scale;
    const slack = 4 / scale;
    const n = Math.min(MAX_ERASE_POINTS, Math.ceil((Math.hypot(q[0] - from[0], q[1] - from[1]) * scale) / ERASE_STEP_PX));
    const scenario = this.host.scenario();
    let obstacles = scenario.obstacles;
    // The old index of each obstacle left (for the host to renumber the events that name obstacles).
    let origin = obstacles.map((_, i) => i);
    // What the path passes over of a grid (its cells) or of a wall (a cut, `cutWall`), per obstacle.
    const cells = new Map();
    let removed = false;
    for (let k = n === 0 ? 0 : 1; k <= n; k++) {
      const t = n === 0 ? 1 : k / n;
      const p = [from[0] + t * (q[0] - from[0]), from[1] + t * (q[1] - from[1])];
      const idx = obstacleAt(obstacles, p, slack);
      if (idx < 0) continue;
      const ob = obstacles[idx];
      if (ob.type === 'grid' || ob.type === 'wall') {
        if (!cells.has(ob)) cells.set(ob, []);
        cells.get(ob).push(p);
      } else {
        obstacles = obstacles.filter((_, i) => i !== idx);
        origin = origin.filter((_, i) => i !== idx);
        removed = true;
      }
    }
    let cleared = false;
    for (const [ob, points] of cells) {
      if (ob.type === 'wall') {
        // A wall that moves goes whole (its pieces would each move, or bounce, on their own).
        const pieces = ob.motion ? [] : cutWall(ob, points, slack);
        if (pieces === ob) continue;
        cleared = true;
        origin = obstacles.flatMap((o, i) => (o === ob ? pieces.map(() => origin[i]) : [origin[i]]));
        obstacles = obstacles.flatMap((o) => (o === ob ? pieces : [o]));
        continue;
      }
      const kept = clearCellsNear(ob, points, slack);
      if (kept === ob) continue;
      cleared = true;
      if (!kept) origin = origin.filter((_, i) => obstacles[i] !== ob);
      obstacles = kept ? obstacles.map((o) => (o === ob ? kept : o)) : obstacles.filter((o) => o !== ob);
    }
    if (!removed && !cleared) return;
    this.select([]);
    // Applied at once (it disappears under the pointer); the stroke is one undo step when it ends.
    if (this.host.setObstacles(obstacles, { origin })) {
      if (g) g.erased += 1;
      else this.host.changed?.();
    }
  }

  /**
   * Offers a new obstacle list to the host; records one undo step when
   * accepted (taken before the change, or `opts.snapshot`). `opts.note` is
   * added to the host's message on refusal; `opts.origin` (the old list's
   * index of each obstacle of the new one) says the edit deleted or cut
   * obstacles and kept the rest in order (the host renumbers the events that
   * name obstacles). Returns whether it was accepted.
   */
  propose(obstacles, opts = {}) {
    const snapshot = opts.snapshot ?? this.snapshot();
    const live = this.host.live?.();
    const ok = this.host.setObstacles(obstacles, { note: opts.note, origin: opts.origin });
    if (ok) {
      this.pushHistory(snapshot);
      if (live) this.host.resume?.();
    }
    return ok;
  }

  /** One undo step for a gesture whose changes were already applied: pushed when the world differs from `snapshot`. */
  commit(snapshot) {
    const now = this.snapshot();
    if (JSON.stringify(now) !== JSON.stringify(snapshot)) this.pushHistory(snapshot);
    else this.host.changed?.();
  }

  /** What undo puts back: the host's own snapshot when it has one, else start, goal and obstacles. */
  snapshot() {
    if (this.host.snapshot) return this.host.snapshot();
    const sc = this.host.scenario();
    return structuredClone({ start: sc.start, goal: sc.goal, obstacles: sc.obstacles });
  }

  pushHistory(snapshot) {
    this.undoStack.push(snapshot);
    if (this.undoStack.length > HISTORY) this.undoStack.shift();
    this.redoStack = [];
    this.host.changed?.();
  }

  /** Forgets the history (a different world was loaded). */
  clearHistory() {
    this.undoStack = [];
    this.redoStack = [];
    this.draft = null;
    this.drag = null;
    this.select([]);
  }

  undo() {
    const prev = this.undoStack.pop();
    if (!prev) return;
    const now = this.snapshot();
    const live = this.host.live?.();
    if (this.host.restore(prev)) {
      this.redoStack.push(now);
      if (live) this.host.resume?.();
    } else this.undoStack.push(prev);
    this.select([]);
    this.host.changed?.();
  }

  redo() {
    const next = this.redoStack.pop();
    if (!next) return;
    const now = this.snapshot();
    const live = this.host.live?.();
    if (this.host.restore(next)) {
      this.undoStack.push(now);
      if (live) this.host.resume?.();
    } else this.redoStack.push(next);
    this.select([]);
    this.host.changed?.();
  }

  // ---- drawing ------------------------------------------------------------

  /** The draft's vertex count and the selection's size on the canvas's data attributes, for tests and assistive tools. */
  publish() {
    const draft = String(this.draft?.points.length ?? 0);
    if (this.canvas.dataset.draft !== draft) this.canvas.dataset.draft = draft;
    const selected = String(this.selected.length);
    if (this.canvas.dataset.selected !== selected) this.canvas.dataset.selected = selected;
    const marker = this.keyMarker ?? '';
    if (this.canvas.dataset.keyMarker !== marker) this.canvas.dataset.keyMarker = marker;
  }

  /** Whether a live drag (start, goal or obstacles, while a run plays or after it ended) is held. */
  liveDragging() {
    return Boolean(this.drag?.live);
  }

  /** The robot being carried (Shift-drag): {run, at, offset, from} or null; the frame loop carries it every frame. */
  carrying() {
    return this.drag?.kind === 'push' ? this.drag.carry : null;
  }

  /** The marker being dragged, for the renderer: {which, at} or null. */
  dragMarker() {
    return this.drag?.kind === 'marker' ? this.drag : null;
  }

  /** Draws the selection, its handles and the shape in progress on top of the frame. */
  preview(ctx, r) {
    this.publish();
    ctx.save();
    if (this.tool === 'paint') this.drawPaint(ctx, r);
    this.drawSelection(ctx, r);
    const g = this.drag;
    ctx.strokeStyle = ORANGE;
    ctx.fillStyle = 'rgba(243, 156, 18, 0.25)';
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    ctx.beginPath();
    switch (g?.kind) {
      case 'rect': {
        const [x0, y0] = r.toScreen(g.from);
        const [x1, y1] = r.toScreen(g.to);
        ctx.rect(x0, y0, x1 - x0, y1 - y0);
        ctx.fill();
        ctx.stroke();
        break;
      }
      case 'circle': {
        const [x, y] = r.toScreen(g.from);
        const rad = Math.hypot(g.to[0] - g.from[0], g.to[1] - g.from[1]) * r.view.scale;
        ctx.arc(x, y, rad, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        break;
      }
      case 'wall':
        ctx.setLineDash([]);
        ctx.strokeStyle = 'rgba(243, 156, 18, 0.7)';
        ctx.lineWidth = Math.max(2, this.wallThickness * r.view.scale);
        ctx.lineCap = 'round';
        ctx.lineJoin = 'round';
        tracePolyline(ctx, r, g.points, false);
        if (g.points.length === 1) {
          const [x, y] = r.toScreen(g.points[0]);
          ctx.lineTo(x + 0.01, y);
        }
        ctx.stroke();
        break;
      case 'band': {
        const [x0, y0] = r.toScreen(g.from);
        const [x1, y1] = r.toScreen(g.to);
        ctx.fillStyle = 'rgba(31, 111, 209, 0.1)';
        ctx.strokeStyle = '#1f6fd1';
        ctx.lineWidth = 1;
        ctx.setLineDash([4, 3]);
        ctx.rect(x0, y0, x1 - x0, y1 - y0);
        ctx.fill();
        ctx.stroke();
        break;
      }
      case 'edit':
        if (!g.live && g.next) {
          for (const i of g.op === 'handle' ? [g.index] : g.indices) {
            const ob = g.next[i];
            if (ob) this.fillPreview(ctx, r, ob);
          }
        }
        break;
      default:
        break;
    }
    if (this.draft) this.drawDraft(ctx, r);
    ctx.restore();
  }

  fillPreview(ctx, r, ob) {
    r.obstaclePath(ctx, ob);
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 2;
    if (ob.type === 'wall') {
      ctx.lineWidth = Math.max(2, ob.thickness * r.view.scale);
      ctx.strokeStyle = 'rgba(243, 156, 18, 0.6)';
      ctx.setLineDash([]);
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
    } else {
      ctx.fillStyle = 'rgba(243, 156, 18, 0.25)';
      ctx.strokeStyle = ORANGE;
      ctx.fill();
    }
    ctx.stroke();
  }

  drawSelection(ctx, r) {
    // The start or goal chosen with the keyboard: a focus ring around it.
    if (this.keyMarker && document.activeElement === this.canvas) {
      const [x, y] = r.toScreen(this.host.scenario()[this.keyMarker]);
      ctx.save();
      ctx.strokeStyle = FOCUS_RING;
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.arc(x, y, 16, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.restore();
    }
    const obs = this.selectedObstacles();
    if (!obs.length) return;
    ctx.save();
    // Reached with the keyboard: a focus ring around each selected obstacle, so the selection is found at a glance.
    if (document.activeElement === this.canvas && this.canvas.matches(':focus-visible')) {
      ctx.strokeStyle = FOCUS_RING;
      ctx.lineWidth = 3;
      for (const ob of obs) {
        const b = obstacleBox(ob);
        const [x0, y0] = r.toScreen([b.min[0], b.max[1]]);
        const [x1, y1] = r.toScreen([b.max[0], b.min[1]]);
        ctx.strokeRect(x0 - 6, y0 - 6, x1 - x0 + 12, y1 - y0 + 12);
      }
    }
    ctx.strokeStyle = ORANGE;
    ctx.lineWidth = 2;
    ctx.setLineDash([5, 4]);
    for (const ob of obs) {
      r.obstaclePath(ctx, ob);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    if (obs.length > 1) {
      const b = groupBox(obs);
      const [x0, y0] = r.toScreen([b.min[0], b.max[1]]);
      const [x1, y1] = r.toScreen([b.max[0], b.min[1]]);
      ctx.lineWidth = 1;
      ctx.setLineDash([3, 3]);
      ctx.strokeRect(x0 - 3, y0 - 3, x1 - x0 + 6, y1 - y0 + 6);
      ctx.setLineDash([]);
    }
    for (const h of this.handles()) {
      const [x, y] = r.toScreen(h.at);
      ctx.beginPath();
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = '#b86e00';
      ctx.fillStyle = '#fff';
      if (h.kind === 'rotate') {
        const box = groupBox(obs);
        const [tx, ty] = r.toScreen([(box.min[0] + box.max[0]) / 2, box.max[1]]);
        ctx.moveTo(tx, ty);
        ctx.lineTo(x, y + 6);
        ctx.stroke();
        ctx.beginPath();
        ctx.arc(x, y, 6, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        ctx.beginPath();
        ctx.arc(x, y, 3, -0.2, Math.PI * 1.4);
        ctx.stroke();
      } else if (h.kind === 'mid') {
        ctx.arc(x, y, 3.5, 0, 2 * Math.PI);
        ctx.fillStyle = 'rgba(255,255,255,0.8)';
        ctx.fill();
        ctx.stroke();
      } else {
        ctx.rect(x - 4, y - 4, 8, 8);
        ctx.fill();
        ctx.stroke();
      }
    }
    ctx.restore();
  }

  drawPaint(ctx, r) {
    const c = this.cellSize;
    const s = c * r.view.scale;
    const g = this.drag?.kind === 'paint' ? this.drag : null;
    if (g) {
      ctx.fillStyle = g.erase ? 'rgba(247, 248, 250, 0.85)' : 'rgba(243, 156, 18, 0.75)';
      ctx.strokeStyle = g.erase ? RED : '#b86e00';
      ctx.lineWidth = 1;
      ctx.setLineDash([]);
      for (const key of g.stroke) {
        if (g.erase ? !g.painted.has(key) : g.blocked.has(key)) continue;
        const [i, j] = parseKey(key);
        const [x, y] = r.toScreen([i * c, (j + 1) * c]);
        ctx.fillRect(x, y, s, s);
        if (g.erase) ctx.strokeRect(x + 0.5, y + 0.5, s - 1, s - 1);
      }
    }
    if (this.hoverCell) {
      const [i, j] = this.hoverCell;
      const [x, y] = r.toScreen([i * c, (j + 1) * c]);
      // Red where a press would erase (a painted cell), orange where it would paint.
      const erase = g ? g.erase : this.paintedCells().has(cellKey(i, j));
      ctx.strokeStyle = erase ? RED : ORANGE;
      ctx.lineWidth = 2;
      ctx.setLineDash([]);
      ctx.strokeRect(x, y, s, s);
    }
  }

  drawDraft(ctx, r) {
    const d = this.draft;
    const pts = d.points;
    let closing = false;
    if (pts.length >= 3 && d.hover) {
      const a = r.toScreen(d.hover);
      const b = r.toScreen(pts[0]);
      closing = Math.hypot(a[0] - b[0], a[1] - b[1]) <= GRAB_PX;
    }
    const line = closing || !d.hover ? pts : [...pts, d.hover];
    const bad = crossingEdges(line, closing);
    const ring = crossingEdges(line, true);
    const closeBad = line.length >= 3 && ring.has(line.length - 1);
    ctx.setLineDash([6, 4]);
    ctx.lineWidth = 2;
    for (let k = 0; k + 1 < line.length || (closing && k < line.length); k++) {
      const a = r.toScreen(line[k]);
      const b = r.toScreen(line[(k + 1) % line.length]);
      ctx.beginPath();
      ctx.strokeStyle = bad.has(k) ? RED : ORANGE;
      ctx.lineWidth = bad.has(k) ? 3 : 2;
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
      ctx.stroke();
    }
    if (!closing && line.length >= 3) {
      // Where the polygon would close: faint, red when that edge would cross another.
      const a = r.toScreen(line[line.length - 1]);
      const b = r.toScreen(line[0]);
      ctx.beginPath();
      ctx.setLineDash([2, 5]);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = closeBad ? RED : 'rgba(243, 156, 18, 0.6)';
      ctx.moveTo(a[0], a[1]);
      ctx.lineTo(b[0], b[1]);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    pts.forEach((p, i) => {
      const [x, y] = r.toScreen(p);
      ctx.beginPath();
      ctx.fillStyle = ORANGE;
      ctx.arc(x, y, i === 0 ? 6 : 4, 0, 2 * Math.PI);
      ctx.fill();
    });
  }
}

function tracePolyline(ctx, r, pts, closed) {
  pts.forEach((p, i) => {
    const [x, y] = r.toScreen(p);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
  if (closed) ctx.closePath();
}

/**
 * The zoom factor of one wheel event: e^(−0.0015 per pixel scrolled up or down). A line
 * (`deltaMode` 1, Firefox's notch is 3) counts as 33 px, so a notch zooms by e^0.15 as
 * Chrome's 100 px do; a page (`deltaMode` 2, a system set to scroll a screen a notch)
 * as the canvas's height, which is what Chrome reports in pixels then. At most e^±1 an
 * event (a page, or a driver's delta of thousands of pixels, zooms 2.7×, not past the
 * scale's limits at once). With Ctrl, in pixels, a trackpad's pinch: e^(−deltaY / 100), the
 * fingers' own scale (`PINCH_PX`), at most e^±0.1 an event (a mouse's notch with Ctrl held).
 */
export function wheelZoom(e, pagePx) {
  if (e.ctrlKey && e.deltaMode === 0) return Math.exp(-Math.max(-PINCH_MAX_PX, Math.min(PINCH_MAX_PX, e.deltaY)) / PINCH_PX);
  const px = e.deltaY * (e.deltaMode === 1 ? WHEEL_LINE_PX : e.deltaMode === 2 ? pagePx : 1);
  return Math.exp(-Math.max(-1, Math.min(1, px * WHEEL_ZOOM_PER_PX)));
}

function pinchOf(pointers) {
  const [a, b] = [...pointers.values()];
  return { cx: (a[0] + b[0]) / 2, cy: (a[1] + b[1]) / 2, dist: Math.hypot(a[0] - b[0], a[1] - b[1]) };
}
