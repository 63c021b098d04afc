// Dynamic worlds on the demo page: live edits while a run plays, the motion
// panel of the selected obstacle, the events list and the edit-mode hint
// (docs/JS_API.md, "Dynamic worlds"; docs/FORMAT.md, "Moving obstacles").
// The drawing is dynlayer.js.
//
// - Live edits while the run plays (no reset): dragging an obstacle calls
//   `moveObstacle` with each pointer delta on every run; Shift-dragging a
//   robot (also while paused) carries it with `pushRobot` (swept: it stops
//   at walls), its controller not told. The motion panel applies with
//   `setObstacle`.
// - While paused, ready or finished, editing keeps the editor's behaviour
//   (the run starts over, the obstacles back at t = 0).

import { Phase } from './runner.js';
import { obstacleBox, isDynamicScenario } from './geometry.js';
import { boxCentre, drawnRun } from './dynlayer.js';
import { editWorld, setScenario, worldEdited } from './state.js';
import { showMessage, fmtNum } from './readouts.js';
import { errorMessage } from './wasm.js';

// ---- live edits ------------------------------------------------------------

/** Whether edits are live world edits now (the run plays): drags move obstacles in the running world. */
export function liveWorld(app) {
  return app.runner.phase === Phase.RUNNING;
}

/** Whether a robot can be pushed now: the run has started and not ended. */
function pushable(app) {
  return app.runner.phase === Phase.RUNNING || app.runner.phase === Phase.PAUSED;
}

/**
 * The run whose robot is under the canvas point `px` (CSS px), within its
 * drawn radius or a grab distance (larger for a finger), or -1; only while
 * a run can be pushed.
 */
export function robotAt(app, px, touch = false) {
  if (!pushable(app)) return -1;
  const r = app.renderer;
  const radius = app.state.scenario.robot?.radius ?? 0.1;
  const reach = Math.max(radius * r.view.scale, touch ? 22 : 12);
  let best = -1;
  let bestD = Infinity;
  app.runner.runs.forEach((run, k) => {
    if (run.sim.status() !== 'running') return;
    const st = run.sim.state();
    const [x, y] = r.toScreen([st.x, st.y]);
    const d = Math.hypot(x - px[0], y - px[1]);
    if (d <= reach && d < bestD) {
      best = k;
      bestD = d;
    }
  });
  return best;
}

/** Starts carrying run `k`'s robot with the pointer at `at` (m): the offset is kept while the pointer moves. */
export function startCarry(app, k, at) {
  const st = app.runner.runs[k]?.sim.state();
  if (!st) return null;
  return { run: k, at, offset: [st.x - at[0], st.y - at[1]], from: [st.x, st.y] };
}

/**
 * Carries the robot to the pointer (with the grab offset): one `pushRobot`
 * by what separates them, swept, so it stops at a wall. Called at every
 * pointer move and every frame while held (the robot keeps driving in between).
 */
export function carry(app, c) {
  const run = app.runner.runs[c.run];
  if (!run || run.sim.status() !== 'running') return;
  const st = run.sim.state();
  const dx = c.at[0] + c.offset[0] - st.x;
  const dy = c.at[1] + c.offset[1] - st.y;
  if (Math.hypot(dx, dy) < 1e-9) return;
  try {
    run.sim.pushRobot(dx, dy);
  } catch (err) {
    showMessage(app, `Push refused: ${errorMessage(err)}`);
  }
  app.state.dirty = true;
}

/**
 * Moves the obstacles `indices` by (dx, dy) m where they are now, in every
 * run, while the runs go on. Returns whether every move was accepted (a
 * refusal is shown and that run keeps the obstacle where it was).
 */
export function moveLive(app, indices, dx, dy) {
  let ok = true;
  for (const run of app.runner.runs) {
    for (const i of indices) {
      try {
        run.sim.moveObstacle(i, dx, dy);
      } catch (err) {
        if (ok) showMessage(app, `Move refused: ${errorMessage(err)}`);
        ok = false;
      }
    }
  }
  app.dynamic.edited();
  syncObstacles(app);
  return ok;
}

/**
 * The page's scenario takes the obstacles of the first run's (the live edits
 * changed them there; the motion's waypoints and centre move with a drag).
 */
function syncObstacles(app) {
  // Live edits went to every run: the first one's world has them.
  const run = app.runner.runs[0];
  if (!run) return;
  const { obstacles } = run.sim.scenario();
  setScenario(app.state, { ...app.state.scenario, obstacles });
  app.renderer.worldChanged();
  app.state.dirty = true;
}

/** A live gesture ended: the world was edited by hand (detached from its preset, persisted). */
export function liveEditEnded(app) {
  syncObstacles(app);
  if (app.state.preset.name) {
    app.state.preset = { name: null, params: {} };
    app.hooks.presetChanged();
  }
  app.state.fieldKey = '';
  worldEdited(app);
  syncMotionPanel(app, true);
}

// ---- the motion panel -----------------------------------------------------

/** The motion types and their fields, in the scenario format (docs/FORMAT.md). */
export const MOTION_TYPES = {
  none: { label: 'none (still)', fields: [] },
  linear: {
    label: 'linear, bouncing',
    doc: 'translated at a constant velocity, each axis reflecting at the walls of its box (default: the arena)',
    fields: [
      { key: 'velocity', label: 'velocity', kind: 'pair', unit: 'm/s' },
      { key: 'within', label: 'box', kind: 'box', unit: 'm', optional: true, hint: 'min x, min y, max x, max y; empty: the arena' },
    ],
  },
  waypoints: {
    label: 'waypoint loop',
    doc: 'follows the closed loop through the points at a speed; the shape is centred on the first point',
    fields: [
      { key: 'points', label: 'points', kind: 'points', unit: 'm', hint: 'x, y; x, y; …' },
      { key: 'speed', label: 'speed', kind: 'number', unit: 'm/s', step: 0.05 },
    ],
  },
  oscillate: {
    label: 'oscillation',
    doc: 'swings sinusoidally along a direction about the shape as written',
    fields: [
      { key: 'direction', label: 'direction', kind: 'pair', unit: '' },
      { key: 'amplitude', label: 'amplitude', kind: 'number', unit: 'm', step: 0.1 },
      { key: 'period', label: 'period', kind: 'number', unit: 's', step: 0.5 },
      { key: 'phase', label: 'phase', kind: 'number', unit: 'rad', step: 0.1, optional: true },
    ],
  },
  rotate: {
    label: 'rotation',
    doc: 'turns about a point at a constant rate (counter-clockwise positive)',
    fields: [
      { key: 'center', label: 'centre', kind: 'pair', unit: 'm' },
      { key: 'rate', label: 'rate', kind: 'number', unit: 'rad/s', step: 0.1 },
    ],
  },
};

/** The fields of each obstacle type's shape, in the scenario format (docs/FORMAT.md): what the panel lets one type. */
export const SHAPE_FIELDS = {
  rect: [
    { key: 'min', label: 'min corner', kind: 'pair', unit: 'm', hint: 'x, y' },
    { key: 'max', label: 'max corner', kind: 'pair', unit: 'm', hint: 'x, y' },
  ],
  circle: [
    { key: 'center', label: 'centre', kind: 'pair', unit: 'm', hint: 'x, y' },
    { key: 'radius', label: 'radius', kind: 'number', unit: 'm', step: 0.1 },
  ],
  polygon: [{ key: 'points', label: 'vertices', kind: 'points', unit: 'm', hint: 'x, y; x, y; x, y; …' }],
  wall: [
    { key: 'points', label: 'points', kind: 'points', unit: 'm', hint: 'x, y; x, y; …' },
    { key: 'thickness', label: 'thickness', kind: 'number', unit: 'm', step: 0.05 },
  ],
};

/** A motion of `type` for obstacle `ob` to start from (the panel's defaults when the type is chosen). */
export function defaultMotion(type, ob, scenario) {
  const c = boxCentre(ob).map((v) => Math.round(v * 100) / 100);
  const b = obstacleBox(ob);
  const span = Math.max(1, Math.min(3, (scenario.bounds ? scenario.bounds.max[0] - scenario.bounds.min[0] : 10) / 5));
  switch (type) {
    case 'linear':
      return { type, velocity: [0.3, 0.2] };
    case 'waypoints':
      return { type, points: [c, [Math.round((c[0] + span) * 100) / 100, c[1]]], speed: 0.3 };
    case 'oscillate':
      return { type, direction: [0, 1], amplitude: Math.round(Math.max(0.5, (b.max[1] - b.min[1])) * 100) / 100, period: 8 };
    case 'rotate':
      return { type, center: c, rate: 0.4 };
    default:
      return null;
  }
}

/** A field's value as text ("x, y"; points "x, y; x, y"; a box "min x, min y, max x, max y"). */
function fieldText(f, v) {
  if (v === undefined || v === null) return '';
  switch (f.kind) {
    case 'pair':
      return v.map(fmtNum).join(', ');
    case 'points':
      return v.map((p) => p.map(fmtNum).join(', ')).join('; ');
    case 'box':
      return [...v.min, ...v.max].map(fmtNum).join(', ');
    default:
      return fmtNum(v);
  }
}

/**
 * Parses a field's text; returns {value} or {error} (one line naming the
 * field, e.g. `obstacles[2].motion.velocity: …`), {value: undefined} for an
 * empty optional field.
 */
export function parseField(f, text, at) {
  const t = String(text).trim();
  const name = `${at}.${f.key}`;
  if (t === '') return f.optional ? { value: undefined } : { error: `${name}: required` };
  const nums = (s) => s.split(/[\s,]+/).filter(Boolean).map(Number);
  const bad = (want) => ({ error: `${name}: expected ${want} (got "${t}")` });
  switch (f.kind) {
    case 'pair': {
      const v = nums(t);
      return v.length === 2 && v.every(Number.isFinite) ? { value: v } : bad('two numbers "x, y"');
    }
    case 'box': {
      const v = nums(t);
      return v.length === 4 && v.every(Number.isFinite) ? { value: { min: [v[0], v[1]], max: [v[2], v[3]] } } : bad('four numbers "min x, min y, max x, max y"');
    }
    case 'points': {
      const pts = t.split(/[;\n]+/).map((s) => s.trim()).filter(Boolean).map(nums);
      return pts.length && pts.every((p) => p.length === 2 && p.every(Number.isFinite)) ? { value: pts } : bad('points "x, y; x, y; …"');
    }
    default: {
      const v = Number(t);
      return Number.isFinite(v) ? { value: v } : bad('a number');
    }
  }
}

const $ = (id) => document.getElementById(id);
/** Whether the main pointer is a finger. */
const COARSE = typeof matchMedia === 'function' ? matchMedia('(pointer: coarse)') : null;

/** Builds the motion panel's type selector and wires it (once, at start-up). */
export function wireMotionPanel(app) {
  const sel = $('motion-type');
  sel.replaceChildren(...Object.entries(MOTION_TYPES).map(([k, t]) => new Option(t.label, k)));
  sel.addEventListener('change', () => {
    const i = app.editor.selection;
    const ob = app.state.scenario.obstacles[i];
    if (!ob) return;
    const motion = defaultMotion(sel.value, ob, app.state.scenario);
    renderFields(app, sel.value, motion);
    applyMotion(app, i, motion);
  });
}

/**
 * Shows the selected obstacle's shape and motion in the panel (hidden unless
 * exactly one of the scenario's obstacles is selected). The shape's fields
 * are rebuilt when the selection or the obstacle changed, the motion's when
 * the selection or its motion changed (or `force`), so what the user typed
 * stays after a refusal.
 */
export function syncMotionPanel(app, force = false) {
  const panel = $('obstacle-panel');
  if (!panel) return;
  const i = app.editor.selection;
  const ob = app.state.scenario?.obstacles?.[i];
  panel.hidden = !ob;
  if (!ob) {
    panel.dataset.index = '';
    shown.ob = null;
    return;
  }
  if (force || shown.ob !== ob || shown.index !== i) {
    shown.ob = ob;
    shown.index = i;
    renderShape(app, ob);
  }
  const motion = ob.motion ?? null;
  const key = `${i}:${JSON.stringify(motion)}`;
  if (!force && panel.dataset.key === key) return;
  panel.dataset.key = key;
  panel.dataset.index = String(i);
  $('obstacle-title').textContent = `obstacle ${i}: ${ob.type}${motion ? ', moving' : ''}`;
  const type = ob.type === 'grid' ? 'none' : motion?.type ?? 'none';
  $('motion-type').value = type;
  $('motion-type').disabled = ob.type === 'grid';
  renderFields(app, type, motion);
  setError('');
  if (ob.type === 'grid') $('motion-doc').textContent = 'A painted grid cannot move.';
}

/** The obstacle whose shape the panel's fields show (an edit makes a new object: they are rebuilt). */
const shown = { ob: null, index: -1 };

/** One labelled input of a field (`prefix`-`key` its test id), calling `onChange` when changed. */
function fieldInput(f, value, prefix, onChange) {
  const label = document.createElement('label');
  label.className = 'row';
  label.title = f.hint ?? `${f.label} (${f.unit})`;
  const input = document.createElement(f.kind === 'points' ? 'textarea' : 'input');
  if (f.kind === 'number') {
    input.type = 'number';
    input.step = String(f.step ?? 0.1);
  } else if (f.kind !== 'points') {
    input.type = 'text';
  } else {
    input.rows = 2;
  }
  if (f.hint) input.placeholder = f.hint;
  input.dataset.testid = `${prefix}-${f.key}`;
  input.dataset.field = f.key;
  input.value = fieldText(f, value);
  input.dataset.shown = input.value;
  input.addEventListener('change', onChange);
  const unit = document.createElement('small');
  unit.textContent = f.unit;
  label.append(`${f.label} `, input, unit);
  return label;
}

/**
 * The shape's fields of obstacle `ob` (its coordinates as text: the
 * keyboard's way to place any vertex, point or corner exactly). A changed
 * field applies the whole shape as typed (`applyObstacle`: validated, one
 * undo step); a refusal shows its one line naming the field.
 */
function renderShape(app, ob) {
  const box = $('shape-fields');
  if (!box) return;
  const fields = SHAPE_FIELDS[ob.type] ?? [];
  setShapeError('');
  box.replaceChildren(...fields.map((f) => fieldInput(f, ob[f.key], 'shape', () => {
    const i = app.editor.selection;
    const base = app.state.scenario.obstacles[i];
    if (!base) return;
    const next = { ...base };
    for (const g of SHAPE_FIELDS[base.type] ?? []) {
      const input = box.querySelector(`[data-field="${g.key}"]`);
      // A field left as shown keeps the value itself (the text rounds it to 10⁻⁶ m).
      if (input && input.value === input.dataset.shown && base[g.key] !== undefined) continue;
      const r = parseField(g, input?.value ?? '', `obstacles[${i}]`);
      if (r.error) {
        setShapeError(r.error);
        return;
      }
      next[g.key] = r.value;
    }
    if (applyObstacle(app, i, next, setShapeError)) {
      setShapeError('');
      app.editor.host.announce?.(`Changed: ${app.editor.describe(i)}.`);
    }
  })));
  if (ob.type === 'grid') {
    const p = document.createElement('p');
    p.className = 'doc';
    p.textContent = 'Painted cells: edit them with the paint tool (B) or the eraser (E).';
    box.append(p);
  }
}

function setShapeError(text) {
  const el = $('shape-error');
  if (!el) return;
  el.textContent = text;
  el.hidden = !text;
}

/** The fields of motion `type`, filled from `motion`. */
function renderFields(app, type, motion) {
  const box = $('motion-fields');
  const def = MOTION_TYPES[type] ?? MOTION_TYPES.none;
  $('motion-doc').textContent = def.doc ?? 'The obstacle stays where it is drawn.';
  box.replaceChildren(...def.fields.map((f) => fieldInput(f, motion?.[f.key], 'motion', () => {
    const i = app.editor.selection;
    const parsed = readFields(app, type, i);
    if (parsed.error) setError(parsed.error);
    else applyMotion(app, i, parsed.motion);
  })));
}

/** The panel's fields as a motion object, or {error}. */
function readFields(app, type, i) {
  const def = MOTION_TYPES[type];
  if (!def || type === 'none') return { motion: null };
  const motion = { type };
  for (const f of def.fields) {
    const input = $('motion-fields').querySelector(`[data-field="${f.key}"]`);
    const r = parseField(f, input?.value ?? '', `obstacles[${i}].motion`);
    if (r.error) return { error: r.error };
    if (r.value !== undefined) motion[f.key] = r.value;
  }
  return { motion };
}

function setError(text) {
  const el = $('motion-error');
  el.textContent = text;
  el.hidden = !text;
}

/**
 * Gives obstacle `i` the motion `motion` (null: none), validated by the
 * module (`applyObstacle`). A refusal shows its one line (naming the field)
 * under the fields, which keep what was typed; nothing changes.
 */
export function applyMotion(app, i, motion) {
  const base = app.state.scenario.obstacles[i];
  if (!base) return false;
  const ob = { ...base };
  delete ob.motion;
  if (motion) ob.motion = motion;
  if (!applyObstacle(app, i, ob, setError)) return false;
  setError('');
  return true;
}

/**
 * Replaces obstacle `i` by `ob`, validated by the module. While the run
 * plays: `setObstacle` on every run (the run goes on); otherwise an edit of
 * the world as any other (the run starts over). One undo step. A refusal
 * goes to `fail` (its one line, naming the field) and changes nothing.
 */
export function applyObstacle(app, i, ob, fail) {
  const { state } = app;
  const base = state.scenario.obstacles[i];
  if (!base) return false;
  const snapshot = app.editor.snapshot();
  if (liveWorld(app)) {
    const done = [];
    try {
      for (const run of app.runner.runs) {
        run.sim.setObstacle(i, ob);
        done.push(run.sim);
      }
    } catch (err) {
      for (const sim of done) sim.setObstacle(i, base);
      fail(errorMessage(err));
      return false;
    }
    setScenario(state, { ...state.scenario, obstacles: state.scenario.obstacles.map((o, k) => (k === i ? ob : o)) });
    app.dynamic.edited();
    app.renderer.worldChanged();
    app.editor.pushHistory(snapshot);
    liveEditEnded(app);
  } else {
    const obstacles = state.scenario.obstacles.map((o, k) => (k === i ? ob : o));
    // The runs' setters validate (their refusal names the field): no list of problems asked for
    // first, which on a large map is a second build of the world.
    let why = '';
    if (!editWorld(app, { obstacles }, (sim) => sim.setObstacles(obstacles), { quiet: true, refused: (m) => (why = m) })) {
      fail(why || `obstacles[${i}]: refused by the simulation`);
      return false;
    }
    app.editor.pushHistory(snapshot);
    syncMotionPanel(app, true);
  }
  state.dirty = true;
  return true;
}

// ---- the events list and the mode hint -----------------------------------

/** "(3, 12)" */
const pt = (p) => `(${p.map(fmtNum).join(', ')})`;

/** One event as a line: "t = 20 s → teleport the robot to (3, 12)". */
export function eventText(ev, k, scenario) {
  const w = ev?.when ?? {};
  const d = ev?.do ?? {};
  const when = w.time !== undefined ? `t = ${fmtNum(w.time)} s` : w.enter ? `robot enters ${pt(w.enter.min)}–${pt(w.enter.max)}` : '?';
  const added = (scenario.events ?? []).slice(0, k).filter((e) => e?.do?.type === 'add_obstacle').length;
  let what;
  switch (d.type) {
    case 'teleport':
      what = `teleport the robot to ${pt(d.to)}`;
      break;
    case 'push':
      what = `push the robot by ${pt(d.by)} m`;
      break;
    case 'add_obstacle':
      what = `add obstacle ${scenario.obstacles.length + added} (${d.obstacle?.type ?? '?'}${d.obstacle?.motion ? ', moving' : ''})`;
      break;
    case 'remove_obstacle':
      what = `remove obstacle ${d.index}`;
      break;
    case 'move_goal':
      what = `move the goal to ${pt(d.to)}`;
      break;
    default:
      what = String(d.type);
  }
  return `${k + 1}. ${when} → ${what}`;
}

/**
 * The events list (shown when the scenario has events); a time-triggered
 * event is marked done once the drawn run's clock passed the step it fires
 * at (max(1, ⌈t / dt⌉), FORMAT.md).
 */
export function syncEvents(app) {
  const panel = $('events-panel');
  if (!panel) return;
  const sc = app.state.scenario;
  const events = Array.isArray(sc?.events) ? sc.events : [];
  panel.hidden = events.length === 0;
  const list = $('events-list');
  if (!events.length) {
    if (list.dataset.key) {
      list.dataset.key = '';
      list.replaceChildren();
    }
    return;
  }
  const run = drawnRun(app.runner.runs);
  const time = run ? run.sim.time() : 0;
  const dt = sc.dt ?? 0.05;
  const items = events.map((ev, k) => {
    const t = ev?.when?.time;
    const fired = t !== undefined && time >= Math.max(1, Math.ceil(t / dt - 1e-9)) * dt - 1e-9;
    return { text: `${eventText(ev, k, sc)}${fired ? ' ✓' : ''}`, fired };
  });
  const key = items.map((x) => x.text).join('\n');
  if (list.dataset.key === key) return;
  list.dataset.key = key;
  list.replaceChildren(...items.map(({ text, fired }) => {
    const li = document.createElement('li');
    li.textContent = text;
    if (fired) li.className = 'fired';
    return li;
  }));
}

/** The line under the canvas saying what a drag does now, and the canvas's `data-edit-mode`. */
export function syncEditMode(app) {
  const live = liveWorld(app);
  const mode = live ? 'live' : 'reset';
  if (app.canvas.dataset.editMode !== mode) app.canvas.dataset.editMode = mode;
  const el = $('edit-mode');
  if (!el) return;
  const dynamic = isDynamicScenario(app.state.scenario);
  // A finger or pen has no Shift: there, any drag that starts on the robot pushes it.
  const push = COARSE?.matches ? 'drag the robot' : 'Shift-drag the robot';
  const text = live
    ? `Live world: drag an obstacle and it moves in the running world (the robot reacts, no restart); ${push} to push it.`
    : app.runner.phase === Phase.PAUSED
      ? `Paused: editing starts the run over${dynamic ? ' (moving obstacles back at t = 0)' : ''}; ${push} to push it; run to drag obstacles live.`
      : `Editing starts the run over${dynamic ? ' (moving obstacles back at t = 0)' : ''}; while it runs, drag obstacles live and ${push} to push it.`;
  if (el.textContent !== text) el.textContent = text;
  el.dataset.mode = mode;
}
