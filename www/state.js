// The page's state: one explicit object (`createState`) and the transitions
// of the world and the runs that every control goes through — rebuild the
// runs, apply an edit through the module's setters (which validate), replace
// the whole world, fit the view, resample the heat map. Every function takes
// the page's context `app` ({mod, canvas, renderer, runner, plots, editor,
// state, hooks}, built by app.js); nothing is global.

import { errorMessage } from './wasm.js';
import { sceneBox, eventsAfterEdit } from './geometry.js';
import { munavDefaults, scenarioProblems } from './scenarios.js';
import { updateReadouts, updateButtons, showMessage, clearError, followedRun } from './readouts.js';

/** The algorithms, in shortcut order (1–9, then 0); `munav-paper` is µNav exactly as published. */
export const ALGORITHMS = [
  'munav', 'bug2-left', 'bug2-right', 'apf', 'munav-paper',
  'bug1', 'distbug', 'tangent-bug', 'wall-left', 'wall-right',
];
/** The algorithms compare mode runs unless the user picks others. */
export const COMPARE_DEFAULT = ['munav', 'bug2-left', 'bug2-right', 'apf'];
/** The canvas overlays that can be switched on and off. */
export const OVERLAYS = ['trail', 'vectors', 'range', 'hitleave', 'heat'];
/** Heat-map resolution: cells along the longer side of the scene. */
const FIELD_CELLS = 160;

/**
 * The page's whole state (the runs themselves live in `app.runner`, the view
 * in `app.renderer.view`, the edit history and tool in `app.editor`).
 */
export function createState(mod) {
  return {
    /** The world being edited, in the scenario format (world frame, m). */
    scenario: null,
    /** The preset family the world came from and its parameters ({} = defaults). */
    preset: { name: null, params: {} },
    /** The algorithm of a single run. */
    algorithm: 'munav',
    /** Compare mode: several algorithms on the same world. */
    compare: false,
    /** The algorithms compare mode runs, in ALGORITHMS order. */
    compareSet: [...COMPARE_DEFAULT],
    /** The compared algorithm whose outcome row was chosen (drawn on top, followed by the readouts and plots), or null. */
    focusRun: null,
    /** Sample of the primary run the timeline shows (replay), or null for the live state. */
    replay: null,
    /** Whether the replay is playing the recording. */
    replayPlaying: false,
    /** µNav's parameters, all fields (the panel's values). */
    params: munavDefaults(mod),
    /** Which overlays are drawn. */
    overlays: Object.fromEntries(OVERLAYS.map((k) => [k, true])),
    /** Sample index under the plots' cursor, or null. */
    hover: null,
    /** Something changed that the next frame must draw. */
    dirty: true,
    /** Seconds since the readouts / plots were last refreshed while running. */
    sinceReadout: 0,
    sincePlot: 0,
    /** What the heat map was sampled for (obstacles, ρmax…), to resample only on change. */
    fieldKey: '',
    messageTimer: 0,
    persistTimer: 0,
    /** Index of the obstacle a refusal named (drawn highlighted), or -1. */
    highlight: -1,
    /** The world before the preset slider being dragged first moved (one undo step per drag). */
    presetGesture: null,
    /** The element that had focus when the help opened, to give it back. */
    focusBeforeHelp: null,
    /** Counts the worlds put in place by `replaceWorld` (a map still loading gives way to one chosen after it). */
    worldEpoch: 0,
    /**
     * The last world the runs accepted ({scenario, preset, undo: the undo
     * stack's length}): put back when a detached world's worker refuses
     * (`worldRefused`). A world restored at start-up has none before it:
     * then `fallback()` makes one, and the refusal is of `source`, with
     * `instead` said after it.
     */
    accepted: null,
  };
}

/** Freezes `v` and everything in it (an obstacle: its points, motion, waypoints…); what is frozen already is passed over. */
function deepFreeze(v) {
  if (v === null || typeof v !== 'object' || Object.isFrozen(v)) return v;
  Object.freeze(v);
  for (const x of Object.values(v)) deepFreeze(x);
  return v;
}

/**
 * Puts `scenario` in place as the page's world, its obstacle list and every
 * obstacle in it frozen: they are replaced, never changed in place, which
 * the heat map's key (`refreshField`: the list by identity) and the grids'
 * bitmaps (gridimage.js, by obstacle) rely on; a change in place throws
 * (modules are strict) instead of leaving a stale heat map. Every
 * assignment of `state.scenario` goes through here.
 */
export function setScenario(state, scenario) {
  if (Array.isArray(scenario?.obstacles)) deepFreeze(scenario.obstacles);
  state.scenario = scenario;
  return scenario;
}

/** The algorithms run now: one, or all of them in compare mode. */
export function algorithms(app) {
  const { state } = app;
  if (!state.compare) return [state.algorithm];
  const set = ALGORITHMS.filter((a) => state.compareSet.includes(a));
  return set.length ? set : [...COMPARE_DEFAULT];
}

/** Marks the focused run (outcome row clicked) and fades the others. */
export function applyFocus(app) {
  const focus = app.state.compare ? app.state.focusRun : null;
  for (const run of app.runner.runs) {
    run.focused = focus === run.algorithm;
    run.faded = focus != null && !run.focused;
  }
  app.renderer.resetTrails();
  app.state.dirty = true;
}

/** The run the readouts, plots and timeline follow (compare mode: the one chosen in the table, else the first), or null. */
export function primaryRun(app) {
  return followedRun(app) ?? null;
}

/** Rebuilds every run from the state; throws (runs untouched) on refusal. `prebuilt`: see `buildSimulations`. */
export function rebuildRuns(app, scenario = app.state.scenario, prebuilt = null) {
  app.runner.load(scenario, algorithms(app), app.state.params, prebuilt);
  afterRebuild(app);
}

/**
 * The Simulations the runs of `scenario` will need (one per run, or the
 * first run's alone when they are stepped in the worker), made one at a time:
 * `before(k, n)` is awaited before the k-th of n (e.g. to show progress and
 * let a frame be drawn: on a 4000 × 4000 map each takes most of a second of
 * the page's thread) and may answer false to give up (they are freed; null
 * is returned). Throws, having freed them, when the module refuses. The
 * result goes to `replaceWorld`'s `prebuilt`.
 */
export async function buildSimulations(app, scenario, before) {
  const list = algorithms(app);
  const params = app.state.params;
  const sims = [];
  // Runs stepped in the worker share one Simulation on the page's thread (runner.js `load`): only the first is made;
  // a detached world none.
  const n = app.runner.pageSimulations(scenario, list.length);
  try {
    for (const [k, algorithm] of list.slice(0, n).entries()) {
      if ((await before(k, n)) === false) {
        for (const sim of sims) sim.free();
        return null;
      }
      const mu = algorithm === 'munav' || algorithm === 'munav-paper';
      sims.push(new app.mod.Simulation(scenario, algorithm, mu ? params : undefined));
    }
  } catch (err) {
    for (const sim of sims) sim.free();
    throw err;
  }
  return { algorithms: list, params, sims };
}

/** Rebuilds the runs, showing a refusal instead of throwing; persists the settings. */
export function rebuildSafely(app) {
  try {
    rebuildRuns(app);
  } catch (err) {
    showMessage(app, errorMessage(err));
  }
  app.hooks.persist();
}

/** Everything that follows new or restarted runs: caches, plots, readouts. */
export function afterRebuild(app) {
  const { state, renderer } = app;
  renderer.worldChanged();
  renderer.resetTrails();
  refreshField(app);
  state.hover = null;
  state.replay = null;
  state.replayPlaying = false;
  applyFocus(app);
  app.plots.update(primaryRun(app)?.sim, state.scenario.dt ?? 0.05, app.runner.epoch);
  updateReadouts(app);
  updateButtons(app);
  publishMarkers(app);
  // Runs with a Simulation on the page validated the world already; a detached one's worker confirms it later.
  if (!app.runner.detached) worldConfirmed(app);
  state.dirty = true;
}

/**
 * Applies a world edit through the module's setters (which validate).
 * Returns whether it was accepted; on refusal shows why (unless `quiet`, with
 * `note` after the reason), hands the reason to `refused`, and nothing changes.
 */
export function editWorld(app, patch, apply, { quiet = false, note = '', refused = null } = {}) {
  const { state } = app;
  const old = state.scenario;
  try {
    app.runner.editWorld(apply, (sim) => {
      sim.setStart(old.start);
      sim.setGoal(old.goal);
      sim.setObstacles(old.obstacles);
    });
  } catch (err) {
    refused?.(errorMessage(err));
    if (!quiet) showMessage(app, `Edit refused: ${errorMessage(err)}${note ? `. ${note}` : ''}`);
    return false;
  }
  setScenario(state, { ...old, ...patch });
  state.highlight = -1;
  clearError();
  // An edited world is no longer the preset's: moving a preset slider now
  // would regenerate it and lose the drawing, so the selector shows "custom".
  if (state.preset.name) {
    state.preset = { name: null, params: {} };
    app.hooks.presetChanged();
  }
  worldEdited(app);
  if ('obstacles' in patch) state.fieldKey = '';
  afterRebuild(app);
  return true;
}

/**
 * The editor's `setObstacles`: the world's obstacles become `obstacles` (`editWorld`). `origin`: the
 * edit deleted or cut obstacles and kept the rest in order, `obstacles[k]` being (all or a piece of)
 * the old list's obstacle `origin[k]`, so the events that remove obstacles by index are renumbered to
 * name the same obstacles, one of a cut wall made one per piece, one of a deleted obstacle dropped
 * (`eventsAfterEdit`), and the message says so. A Simulation takes no new events as an edit: such a
 * world is rebuilt, as undo does (`replaceWorld`).
 */
export function setObstacles(app, obstacles, { origin = null, ...opts } = {}) {
  const old = app.state.scenario;
  const after = origin && old.events?.length ? eventsAfterEdit(old.events, origin, old.obstacles.length) : null;
  if (!after || (after.dropped.length === 0 && after.renumbered === 0 && after.split === 0)) {
    return editWorld(app, { obstacles }, (sim) => sim.setObstacles(obstacles), opts);
  }
  if (!replaceWorld(app, { ...old, obstacles, events: after.events }, { keepHistory: true, source: 'the edit' })) return false;
  if (app.state.preset.name) {
    app.state.preset = { name: null, params: {} };
    app.hooks.presetChanged();
  }
  const plural = (n) => (n === 1 ? '' : 's');
  const parts = [];
  if (after.renumbered) parts.push(`${after.renumbered} event${plural(after.renumbered)} renumbered to follow ${after.renumbered === 1 ? 'its obstacle' : 'their obstacles'}`);
  if (after.split) parts.push(`${after.split} event${plural(after.split)} made one per piece of ${after.split === 1 ? 'its' : 'their'} cut wall`);
  const n = after.dropped.length;
  if (n) parts.push(`event${plural(n)} ${after.dropped.map((k) => k + 1).join(', ')} dropped (${n === 1 ? 'it' : 'they'} removed a deleted obstacle)`);
  const text = parts.join('; ');
  showMessage(app, `${text[0].toUpperCase()}${text.slice(1)}.`, 'info');
  return true;
}

/**
 * A different world (preset, file, link, undo): validated, then runs rebuilt.
 * `keepMessage` leaves a message on screen that a success would clear.
 * `checked`: the scenario was validated already (a file, a link, local
 * storage) or made by the module's importer, so the list of its problems is
 * not asked for again (on a 4000 × 4000 map that is most of a second; the
 * Simulations still check it, and a refusal keeps the world as before).
 * `prebuilt`: the runs' Simulations made already (`buildSimulations`).
 */
export function replaceWorld(app, scenario, { fit = false, keepHistory = false, source = 'scenario', keepMessage = false, checked = false, prebuilt = null } = {}) {
  const { state } = app;
  // A detached world (runner.js `detaches`: too large to build on the page's thread) is validated by
  // the worker that builds it; a refusal puts the last world back (`worldRefused`).
  const problems = checked || app.runner.detaches(scenario) ? [] : scenarioProblems(app.mod, scenario);
  if (problems.length) {
    for (const sim of prebuilt?.sims ?? []) sim.free();
    showMessage(app, `Refused ${source}: ${problems.join('; ')}. The current world is kept.`, 'error', { highlight: false });
    return false;
  }
  const old = state.scenario;
  setScenario(state, structuredClone(scenario));
  try {
    rebuildRuns(app, state.scenario, prebuilt);
  } catch (err) {
    setScenario(state, old);
    showMessage(app, `Refused ${source}: ${errorMessage(err)}. The current world is kept.`, 'error', { highlight: false });
    return false;
  }
  state.worldEpoch += 1;
  state.fieldKey = '';
  state.highlight = -1;
  // A later success makes an error stale (but not the fallback world loaded
  // at start-up after a refused link, whose refusal the user must still see).
  if (!keepMessage) clearError();
  if (!keepHistory) app.editor.clearHistory();
  // The view first: the heat map's box follows it (`fieldBox`), and the old world's view would give
  // a field of the old view's box, on show until the new view settles.
  if (fit) fitView(app);
  refreshField(app);
  app.hooks.worldReplaced();
  worldEdited(app);
  return true;
}

/** The world changed by the user's hand: persist it and drop a stale share link. */
export function worldEdited(app) {
  if (location.hash) history.replaceState(null, '', location.pathname + location.search);
  document.getElementById('share-url').hidden = true;
  app.hooks.persist();
}

/** Fits the view (and the canvas's height) to the scene. */
export function fitView(app) {
  const box = sceneBox(app.state.scenario);
  // The canvas takes the scene's shape, within the limits of the stylesheet.
  const wrap = document.getElementById('canvas-wrap');
  // Not laid out (display: none: the phone layout's plots and settings tabs,
  // where a preset, a maze or a file is chosen): no size to fit to (fitted to
  // 1 × 1 px, the world came back as a dot in a view kilometres wide). Fitted
  // when the canvas has a size again (controls.js, its ResizeObserver).
  app.state.fitWhenShown = !wrap.clientWidth || !app.renderer.canvas.clientHeight;
  if (app.state.fitWhenShown) return;
  const aspect = (box.max[1] - box.min[1]) / Math.max(1e-6, box.max[0] - box.min[0]);
  const want = Math.round(wrap.clientWidth * aspect * 1.08 + 24);
  wrap.style.height = `${Math.max(window.innerWidth < 600 ? 200 : 260, Math.min(want, Math.round(window.innerHeight * 0.72), 720))}px`;
  app.renderer.fit(box);
  publishMarkers(app);
  app.state.dirty = true;
}

/** Zoomed in to less than this share of the scene's area, the heat map is sampled over the view only. */
const FIELD_VIEW_SHARE = 0.25;

/**
 * The box (m) the heat map is sampled over: the scene, or, zoomed in on a
 * part of it, the view with a margin of half its size on each side (within
 * the scene): FIELD_CELLS across a 1 km map are 6 m each, which zoomed in
 * is a blur beside the obstacles and a U = UL line metres off.
 */
export function fieldBox(scene, renderer) {
  if (!renderer?.toWorld || !(renderer.width > 0) || !(renderer.height > 0)) return scene;
  const [ax, ay] = renderer.toWorld(0, renderer.height);
  const [bx, by] = renderer.toWorld(renderer.width, 0);
  const sw = scene.max[0] - scene.min[0];
  const sh = scene.max[1] - scene.min[1];
  const vw = bx - ax;
  const vh = by - ay;
  if (!(vw > 0 && vh > 0) || vw * vh >= FIELD_VIEW_SHARE * sw * sh) return scene;
  const min = [Math.max(scene.min[0], ax - vw / 2), Math.max(scene.min[1], ay - vh / 2)];
  const max = [Math.min(scene.max[0], bx + vw / 2), Math.min(scene.max[1], by + vh / 2)];
  if (!(min[0] < max[0] && min[1] < max[1])) return scene;
  return { min, max };
}

/** A number for each obstacle list (by identity) the heat map was sampled for. */
const listIds = new WeakMap();
let lastListId = 0;
function listId(list) {
  if (!list || typeof list !== 'object') return 0;
  let id = listIds.get(list);
  if (!id) {
    id = ++lastListId;
    listIds.set(list, id);
  }
  return id;
}

/** Samples U for the heat map when the obstacles or ρmax changed. */
export function refreshField(app) {
  const { state } = app;
  // The first run's: the heat map is of the world (with µNav's ρmax), whichever run the readouts follow.
  const run = app.runner.runs[0];
  if (!run || !state.overlays.heat) return;
  // Not at every pointer move of a live drag (a resample costs tens of ms): once, when it ends.
  if (app.editor?.liveDragging()) return;
  // The obstacle list by identity (lists are replaced, never changed in place: `setScenario` freezes
  // them): a string of a large map's list costs tens of ms at every edit, moving the start included.
  const box = fieldBox(sceneBox(state.scenario), app.renderer);
  const key = `${listId(state.scenario.obstacles)} ${JSON.stringify([state.scenario.bounds, state.params.rho_max, state.scenario.sensor, box])}`;
  if (key === state.fieldKey) return;
  state.fieldKey = key;
  const w = box.max[0] - box.min[0];
  const h = box.max[1] - box.min[1];
  const cols = Math.max(8, Math.round(w >= h ? FIELD_CELLS : (FIELD_CELLS * w) / h));
  const rows = Math.max(8, Math.round(h >= w ? FIELD_CELLS : (FIELD_CELLS * h) / w));
  if (run.sim.detached) {
    // Sampled by the worker (the page has no Simulation of this world): drawn when it comes, if still
    // the one wanted; meanwhile the last one stays, unless it covers none of this one's box.
    const shown = app.renderer.field?.box;
    const overlap = shown && shown.min[0] < box.max[0] && box.min[0] < shown.max[0] && shown.min[1] < box.max[1] && box.min[1] < shown.max[1];
    if (!overlap) app.renderer.setField(null);
    run.sim.requestField({ min: box.min, max: box.max }, cols, rows).then(
      (field) => {
        if (state.fieldKey !== key || app.runner.runs[0] !== run) return;
        app.renderer.setField(field, box);
        state.dirty = true;
      },
      (err) => {
        if (state.fieldKey !== key || app.runner.runs[0] !== run) return;
        app.renderer.setField(null);
        state.dirty = true;
        showMessage(app, `Heat map unavailable: ${errorMessage(err)}`);
      },
    );
    return;
  }
  try {
    const field = run.sim.sampleField({ min: box.min, max: box.max }, cols, rows);
    app.renderer.setField(field, box);
  } catch (err) {
    app.renderer.setField(null);
    showMessage(app, `Heat map unavailable: ${errorMessage(err)}`);
  }
}

/**
 * The worker confirmed the detached world as the page has it now (every
 * load and edit sent so far): the world a later refusal puts back.
 */
export function worldConfirmed(app) {
  const { state } = app;
  state.accepted = { scenario: state.scenario, preset: state.preset, undo: app.editor?.undoStack.length ?? 0 };
}

/**
 * The worker refused the detached world or an edit of it (runner.js
 * `onRefused`): the last world it confirmed is put back (the edits made
 * since, built on the refused one, go too, with their undo steps), and the
 * refusal is shown.
 */
export function worldRefused(app, message, what = 'edit') {
  const { state } = app;
  const back = state.accepted;
  const refused = what === 'load' ? `Refused ${back?.source ?? 'the world'}: ${message}.` : `Edit refused: ${message}.`;
  if (!back || back.scenario === state.scenario) {
    showMessage(app, refused);
    return;
  }
  state.accepted = null;
  const editor = app.editor;
  if (editor && editor.undoStack.length > back.undo) {
    editor.undoStack.length = back.undo;
    editor.redoStack.length = 0;
  }
  if (back.fallback) {
    // No world before it (one restored at start-up): another one is made.
    back.fallback();
    showMessage(app, `${refused} ${back.instead}`, 'error', { highlight: false });
    return;
  }
  replaceWorld(app, back.scenario, { keepHistory: true, checked: true, source: 'the world' });
  state.preset = back.preset;
  app.hooks.presetChanged();
  showMessage(app, `${refused} The world is back as it was.`);
}

/** Start, goal and the view on the canvas's data attributes, for tests and assistive tools. */
export function publishMarkers(app) {
  const { state, renderer, canvas } = app;
  if (!state.scenario) return;
  const fmt = (p) => p.map((v) => v.toFixed(2)).join(',');
  const data = {
    start: fmt(state.scenario.start),
    goal: fmt(state.scenario.goal),
    startPx: fmt(renderer.toScreen(state.scenario.start)),
    goalPx: fmt(renderer.toScreen(state.scenario.goal)),
    obstacles: String(state.scenario.obstacles.length),
    scale: renderer.view.scale.toFixed(3),
    hover: String(state.hover ?? ''),
    highlight: state.highlight >= 0 ? String(state.highlight) : '',
  };
  for (const [k, v] of Object.entries(data)) if (canvas.dataset[k] !== v) canvas.dataset[k] = v;
}

/** The whole world and where it came from, for the undo history. */
export function snapshotWorld(app) {
  return structuredClone({ scenario: app.state.scenario, preset: app.state.preset });
}

/** Puts back a snapshot taken by `snapshotWorld` (undo / redo); refits when the arena changed. */
export function restoreWorld(app, snap) {
  const before = JSON.stringify(sceneBox(app.state.scenario));
  // A snapshot is a world the page had accepted: not checked again (the Simulations still check it;
  // on a 4000 × 4000 map the list of its problems costs most of a second).
  if (!replaceWorld(app, snap.scenario, { keepHistory: true, source: 'undo', checked: true })) return false;
  app.state.preset = structuredClone(snap.preset);
  app.hooks.presetChanged();
  if (JSON.stringify(sceneBox(app.state.scenario)) !== before) fitView(app);
  return true;
}
