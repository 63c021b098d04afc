// The world editor: drawing tools, selection, eraser, start/goal dragging,
// pan and zoom, undo/redo. Pointer Events only, so mouse, pen and touch work
// alike; two touching fingers pinch-zoom and pan.
//
// The editor never changes the world itself: it proposes a new obstacle list
// or marker position to its host, which validates it through the wasm module
// and answers whether it was accepted.

import { obstacleAt, translateObstacle } from './geometry.js';

/** The tools, their keyboard shortcuts and labels (also used by the help overlay). */
export const TOOLS = [
  { id: 'select', key: 'v', label: 'Select / move', hint: 'click an obstacle to select, drag to move, Delete removes it' },
  { id: 'rect', key: 'r', label: 'Rectangle', hint: 'drag from one corner to the other' },
  { id: 'polygon', key: 'p', label: 'Polygon', hint: 'click the vertices; click the first one, double-click or Enter to close' },
  { id: 'circle', key: 'c', label: 'Circle', hint: 'drag from the centre outwards' },
  { id: 'wall', key: 'w', label: 'Freehand wall', hint: 'draw a thick stroke' },
  { id: 'eraser', key: 'e', label: 'Eraser', hint: 'click or drag over obstacles to delete them' },
  { id: 'pan', key: 'h', label: 'Pan', hint: 'drag to move the view; the wheel or a pinch zooms' },
];

/** Distance (CSS px) within which a click grabs start/goal or closes a polygon. */
const GRAB_PX = 14;
/** Spacing (m) between the recorded points of a freehand wall. */
const WALL_SPACING_M = 0.08;
/** Smallest rectangle side / circle radius (m) a drag creates. */
const MIN_SIZE_M = 0.05;
/** Undo depth. */
const HISTORY = 200;

export class Editor {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {import('./render.js').Renderer} renderer
   * @param {object} host {scenario(): object, setObstacles(list): boolean,
   *   setMarker(which, xy): boolean, restore(snapshot): boolean, redraw(), changed()}
   */
  constructor(canvas, renderer, host) {
    this.canvas = canvas;
    this.renderer = renderer;
    this.host = host;
    this.tool = 'select';
    this.snap = false;
    /** Grid step (m) used by snapping and drawn on the canvas. */
    this.gridStep = 0.5;
    /** Thickness (m) of freehand walls. */
    this.wallThickness = 0.2;
    this.selection = -1;
    this.draft = null;
    this.pointers = new Map();
    this.gesture = null;
    this.undoStack = [];
    this.redoStack = [];
    this.spaceHeld = false;
    this.listen();
  }

  listen() {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => this.down(e));
    c.addEventListener('pointermove', (e) => this.move(e));
    c.addEventListener('pointerup', (e) => this.up(e));
    c.addEventListener('pointercancel', (e) => this.cancelPointer(e));
    c.addEventListener('dblclick', (e) => {
      if (this.tool === 'polygon') {
        e.preventDefault();
        this.closePolygon();
      }
    });
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [x, y] = this.local(e);
      this.renderer.zoomAt(x, y, Math.exp(-e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015)));
      this.host.redraw();
    }, { passive: false });
    c.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  setTool(tool) {
    if (this.draft?.kind === 'polygon') this.draft = null;
    this.tool = tool;
    this.canvas.dataset.tool = tool;
    this.host.redraw();
  }

  local(e) {
    const r = this.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  /** World point (m) under the event, snapped to the grid when snapping is on. */
  worldAt(e, snap = this.snap) {
    const [x, y] = this.local(e);
    const p = this.renderer.toWorld(x, y);
    if (!snap) return p;
    const g = this.gridStep;
    return [Math.round(p[0] / g) * g, Math.round(p[1] / g) * g];
  }

  markerAt(e) {
    const [x, y] = this.local(e);
    const sc = this.host.scenario();
    for (const which of ['goal', 'start']) {
      const [mx, my] = this.renderer.toScreen(sc[which]);
      if (Math.hypot(mx - x, my - y) <= GRAB_PX) return which;
    }
    return null;
  }

  down(e) {
    if (e.pointerType === 'mouse' && e.button !== 0 && e.button !== 1) return;
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // A synthetic or already-released pointer cannot be captured; the drag still works inside the canvas.
    }
    this.pointers.set(e.pointerId, this.local(e));
    if (this.pointers.size === 2) {
      if (this.draft?.kind !== 'polygon') this.draft = null;
      this.gesture = { kind: 'pinch', ...pinchOf(this.pointers) };
      return;
    }
    if (this.pointers.size > 2) return;
    const p = this.worldAt(e);
    const marker = this.markerAt(e);
    if (marker && this.tool !== 'pan') {
      this.gesture = { kind: 'marker', which: marker, at: this.worldAt(e) };
      this.host.redraw();
      return;
    }
    if (this.tool === 'pan' || e.button === 1 || this.spaceHeld) {
      this.gesture = { kind: 'pan', last: this.local(e) };
      return;
    }
    const sc = this.host.scenario();
    switch (this.tool) {
      case 'rect':
      case 'circle':
        this.draft = { kind: this.tool, from: p, to: p };
        break;
      case 'wall':
        this.draft = { kind: 'wall', points: [p], last: p };
        break;
      case 'polygon': {
        const d = this.draft?.kind === 'polygon' ? this.draft : (this.draft = { kind: 'polygon', points: [], hover: p });
        if (d.points.length >= 3 && this.nearScreen(d.points[0], e)) {
          this.closePolygon();
        } else if (!d.points.length || !this.nearScreen(d.points[d.points.length - 1], e, 4)) {
          d.points.push(p);
        }
        break;
      }
      case 'select': {
        const idx = obstacleAt(sc.obstacles, this.worldAt(e, false), 4 / this.renderer.view.scale);
        this.select(idx);
        if (idx >= 0) this.draft = { kind: 'move', index: idx, from: p, to: p };
        break;
      }
      case 'eraser':
        this.draft = { kind: 'erase' };
        this.eraseAt(e);
        break;
      default:
        break;
    }
    this.host.redraw();
  }

  move(e) {
    if (this.pointers.has(e.pointerId)) this.pointers.set(e.pointerId, this.local(e));
    const g = this.gesture;
    if (g?.kind === 'pinch' && this.pointers.size >= 2) {
      const now = pinchOf(this.pointers);
      this.renderer.pan(now.cx - g.cx, now.cy - g.cy);
      if (g.dist > 0) this.renderer.zoomAt(now.cx, now.cy, now.dist / g.dist);
      Object.assign(g, now);
      this.host.redraw();
      return;
    }
    if (g?.kind === 'pan') {
      const here = this.local(e);
      this.renderer.pan(here[0] - g.last[0], here[1] - g.last[1]);
      g.last = here;
      this.host.redraw();
      return;
    }
    if (g?.kind === 'marker') {
      g.at = this.worldAt(e);
      this.host.redraw();
      return;
    }
    const d = this.draft;
    if (!d) {
      this.canvas.style.cursor = this.markerAt(e) ? 'grab' : '';
      return;
    }
    const p = this.worldAt(e);
    switch (d.kind) {
      case 'rect':
      case 'circle':
      case 'move':
        d.to = p;
        break;
      case 'wall': {
        const q = this.worldAt(e, false);
        if (Math.hypot(q[0] - d.last[0], q[1] - d.last[1]) >= WALL_SPACING_M) {
          d.points.push(q);
          d.last = q;
        }
        break;
      }
      case 'polygon':
        d.hover = p;
        break;
      case 'erase':
        if (this.pointers.has(e.pointerId)) this.eraseAt(e);
        break;
      default:
        break;
    }
    this.host.redraw();
  }

  up(e) {
    const wasPinch = this.gesture?.kind === 'pinch';
    this.pointers.delete(e.pointerId);
    if (wasPinch) {
      if (this.pointers.size < 2) this.gesture = null;
      return;
    }
    const g = this.gesture;
    this.gesture = null;
    if (g?.kind === 'marker') {
      const sc = this.host.scenario();
      const old = sc[g.which];
      if (old[0] !== g.at[0] || old[1] !== g.at[1]) {
        const snapshot = this.snapshot();
        if (this.host.setMarker(g.which, g.at)) this.pushHistory(snapshot);
      }
      this.host.redraw();
      return;
    }
    if (g) return;
    const d = this.draft;
    if (!d || d.kind === 'polygon') return;
    this.draft = null;
    const obstacles = this.host.scenario().obstacles;
    switch (d.kind) {
      case 'rect': {
        const min = [Math.min(d.from[0], d.to[0]), Math.min(d.from[1], d.to[1])];
        const max = [Math.max(d.from[0], d.to[0]), Math.max(d.from[1], d.to[1])];
        if (max[0] - min[0] >= MIN_SIZE_M && max[1] - min[1] >= MIN_SIZE_M) {
          this.propose([...obstacles, { type: 'rect', min, max }]);
        }
        break;
      }
      case 'circle': {
        const radius = Math.hypot(d.to[0] - d.from[0], d.to[1] - d.from[1]);
        if (radius >= MIN_SIZE_M) this.propose([...obstacles, { type: 'circle', center: d.from, radius }]);
        break;
      }
      case 'wall':
        // A click (or a stroke shorter than one spacing) is not a wall.
        if (d.points.length >= 2) {
          this.propose([...obstacles, { type: 'wall', points: d.points, thickness: this.wallThickness }]);
        } else {
          this.host.notify?.('A freehand wall is drawn by dragging: a single click adds nothing.');
        }
        break;
      case 'move': {
        const dx = d.to[0] - d.from[0];
        const dy = d.to[1] - d.from[1];
        if (dx !== 0 || dy !== 0) {
          const next = obstacles.map((ob, i) => (i === d.index ? translateObstacle(ob, dx, dy) : ob));
          this.propose(next);
        }
        break;
      }
      default:
        break;
    }
    this.host.redraw();
  }

  cancelPointer(e) {
    this.pointers.delete(e.pointerId);
    this.gesture = null;
    if (this.draft?.kind !== 'polygon') this.draft = null;
    this.host.redraw();
  }

  nearScreen(p, e, px = GRAB_PX) {
    const [x, y] = this.local(e);
    const [sx, sy] = this.renderer.toScreen(p);
    return Math.hypot(sx - x, sy - y) <= px;
  }

  closePolygon() {
    const d = this.draft;
    if (d?.kind !== 'polygon') return;
    this.draft = null;
    if (d.points.length >= 3) {
      this.propose([...this.host.scenario().obstacles, { type: 'polygon', points: d.points }]);
    } else {
      this.host.notify?.(`A polygon needs at least 3 vertices (got ${d.points.length}); nothing was added.`);
    }
    this.host.redraw();
  }

  /** Escape: drop the shape being drawn, or the selection. */
  cancel() {
    if (this.draft) this.draft = null;
    else this.select(-1);
    this.host.redraw();
  }

  select(idx) {
    this.selection = idx;
    this.host.selectionChanged?.(idx);
  }

  deleteSelection() {
    const obstacles = this.host.scenario().obstacles;
    if (this.selection < 0 || this.selection >= obstacles.length) return;
    const idx = this.selection;
    this.select(-1);
    this.propose(obstacles.filter((_, i) => i !== idx));
  }

  eraseAt(e) {
    const obstacles = this.host.scenario().obstacles;
    const idx = obstacleAt(obstacles, this.worldAt(e, false), 4 / this.renderer.view.scale);
    if (idx >= 0) {
      this.select(-1);
      this.propose(obstacles.filter((_, i) => i !== idx));
    }
  }

  /** Offers a new obstacle list to the host; records history when accepted. */
  propose(obstacles) {
    const snapshot = this.snapshot();
    if (this.host.setObstacles(obstacles)) this.pushHistory(snapshot);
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
    this.select(-1);
  }

  undo() {
    const prev = this.undoStack.pop();
    if (!prev) return;
    const now = this.snapshot();
    if (this.host.restore(prev)) this.redoStack.push(now);
    else this.undoStack.push(prev);
    this.select(-1);
    this.host.changed?.();
  }

  redo() {
    const next = this.redoStack.pop();
    if (!next) return;
    const now = this.snapshot();
    if (this.host.restore(next)) this.undoStack.push(now);
    else this.redoStack.push(next);
    this.select(-1);
    this.host.changed?.();
  }

  /** The marker being dragged, for the renderer: {which, at} or null. */
  dragMarker() {
    return this.gesture?.kind === 'marker' ? this.gesture : null;
  }

  /** Draws the shape in progress on top of the frame. */
  preview(ctx, r) {
    const d = this.draft;
    if (!d) return;
    ctx.save();
    ctx.strokeStyle = '#f39c12';
    ctx.fillStyle = 'rgba(243, 156, 18, 0.25)';
    ctx.lineWidth = 2;
    ctx.setLineDash([6, 4]);
    ctx.beginPath();
    switch (d.kind) {
      case 'rect': {
        const [x0, y0] = r.toScreen(d.from);
        const [x1, y1] = r.toScreen(d.to);
        ctx.rect(x0, y0, x1 - x0, y1 - y0);
        ctx.fill();
        ctx.stroke();
        break;
      }
      case 'circle': {
        const [x, y] = r.toScreen(d.from);
        const rad = Math.hypot(d.to[0] - d.from[0], d.to[1] - d.from[1]) * r.view.scale;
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
        d.points.forEach((p, i) => {
          const [x, y] = r.toScreen(p);
          if (i === 0) ctx.moveTo(x, y);
          else ctx.lineTo(x, y);
        });
        if (d.points.length === 1) {
          const [x, y] = r.toScreen(d.points[0]);
          ctx.lineTo(x + 0.01, y);
        }
        ctx.stroke();
        break;
      case 'polygon': {
        const pts = d.hover ? [...d.points, d.hover] : d.points;
        pts.forEach((p, i) => {
          const [x, y] = r.toScreen(p);
          if (i === 0) ctx.moveTo(x, y);
          else ctx.lineTo(x, y);
        });
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = '#f39c12';
        d.points.forEach((p, i) => {
          const [x, y] = r.toScreen(p);
          ctx.beginPath();
          ctx.arc(x, y, i === 0 ? 6 : 4, 0, 2 * Math.PI);
          ctx.fill();
        });
        break;
      }
      case 'move': {
        const ob = this.host.scenario().obstacles[d.index];
        if (ob) {
          const moved = translateObstacle(ob, d.to[0] - d.from[0], d.to[1] - d.from[1]);
          r.obstaclePath(ctx, moved);
          if (moved.type === 'wall') {
            ctx.lineWidth = Math.max(2, moved.thickness * r.view.scale);
            ctx.strokeStyle = 'rgba(243, 156, 18, 0.6)';
            ctx.setLineDash([]);
          } else ctx.fill();
          ctx.stroke();
        }
        break;
      }
      default:
        break;
    }
    ctx.restore();
  }
}

function pinchOf(pointers) {
  const [a, b] = [...pointers.values()];
  return { cx: (a[0] + b[0]) / 2, cy: (a[1] + b[1]) / 2, dist: Math.hypot(a[0] - b[0], a[1] - b[1]) };
}
