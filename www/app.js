// The demo page: one explicit context object `app` — the page's state
// (state.js), the run controller (runner.js), the renderer, the editor and
// the plots — built once the wasm module has loaded and handed to the
// modules that wire it to the DOM: controls.js (run bar, panels, tools,
// keyboard), files.js (files, share links, local storage, exports) and
// readouts.js (status, telemetry, compare table, messages). This file builds
// the context, runs the frame loop and starts the page. Nothing is global.

import { loadMunav, errorMessage } from './wasm.js';
import { Runner, Phase, startLoop, achievedLabel } from './runner.js';
import { SimWorker } from './remotesim.js';
import { Renderer } from './render.js';
import { Editor } from './editor.js';
import { wireWorldTools, markTrapStale } from './worldtools.js';
import { Plots } from './plots.js';
import { loadLocal } from './scenarios.js';
import { createState, editWorld, setObstacles, primaryRun, publishMarkers, refreshField, snapshotWorld, restoreWorld, worldConfirmed, worldRefused } from './state.js';
import { updateReadouts, updateButtons, updateTelemetry, showMessage, followedIndex } from './readouts.js';
import { recordedState, sampleAtStep, stepsOf } from './replay.js';
import { syncTimeline } from './controls.js';
import { EXPLAIN } from './explain.js';
import {
  buildPresetSelect, buildPresetParams, buildTools, buildParamsPanel, buildNoisePanel, buildHelp,
  wireControls, setTool, syncControls, syncNoiseInputs, regeneratePreset,
} from './controls.js';
import { wireFiles, persistSoon, loadFromHash, readShareHash, applyDoc } from './files.js';
import { wireMapExamples } from './maps.js';
import { DynamicLayer } from './dynlayer.js';
import {
  liveWorld, robotAt, startCarry, carry, moveLive, liveEditEnded, wireMotionPanel, syncMotionPanel,
  syncEvents, syncEditMode,
} from './dynamic.js';

/** Seconds between plot refreshes while running (at least). */
const PLOT_PERIOD_S = 0.25;
/** Plots take at most 1 / PLOT_COST_RATIO of the real time while running (their period grows with their cost). */
const PLOT_COST_RATIO = 20;
/** Seconds between status/compare readout refreshes while running. */
const READOUT_PERIOD_S = 0.1;

function createApp(mod) {
  const canvas = document.getElementById('world');
  /** The page's context: everything the modules share, in one object. */
  const app = {
    mod,
    canvas,
    renderer: new Renderer(canvas, mod),
    /** Moving obstacles, events and live edits (dynamic.js). */
    dynamic: new DynamicLayer(),
    state: createState(mod),
    /** The preset families and their parameters, from the module. */
    presetList: mod.presets(),
    /** The panels' inputs by field key. */
    inputs: { params: {}, noise: {} },
    /** What the state module calls back into (set below, so dependencies stay one way). */
    hooks: {
      persist: () => {
        persistSoon(app);
        markTrapStale(app);
      },
      worldReplaced: () => {
        syncNoiseInputs(app);
        // Indices into the old obstacle list mean nothing in the new one.
        app.editor.select([]);
        syncEvents(app);
        syncEditMode(app);
      },
      presetChanged: () => buildPresetParams(app),
    },
    runner: null,
    plots: null,
    editor: null,
    draw: () => draw(app),
  };

  app.runner = new Runner(mod, (runner) => {
    // Running or starting over leaves the replay: the robot is live again.
    if (runner.phase === Phase.READY || runner.phase === Phase.RUNNING) {
      app.state.replay = null;
      app.state.replayPlaying = false;
    }
    // A run that starts over has no measured rate yet: the label drops the last run's.
    if (runner.phase === Phase.READY) showSpeed(runner);
    updateButtons(app);
    updateReadouts(app);
    syncEditMode(app);
    syncEvents(app);
    // Back at t = 0 (reset, edit): the heat map of a world whose obstacles move is sampled again.
    if (runner.phase === Phase.READY && app.dynamic.moving()) {
      app.state.fieldKey = '';
      refreshField(app);
    }
    // Entering `running` changes no sample (the plots follow a playing run on their own period).
    if (runner.phase !== Phase.RUNNING) updatePlots(app);
    syncTimeline(app);
    app.state.dirty = true;
  });

  // The runs of static worlds are stepped in a worker (remotesim.js), the page only draws; `?worker=0`: on the page's thread.
  if (new URLSearchParams(location.search).get('worker') !== '0' && typeof Worker === 'function') app.runner.useWorker(new SimWorker());
  // A detached world (too large for the page's thread) is validated by the worker: what it refuses is undone.
  app.runner.onConfirmed = () => worldConfirmed(app);
  app.runner.onRefused = (message, what) => worldRefused(app, message, what);
  // The samples an update brings are stroked onto the trail when it comes, between frames (the next frame only copies them).
  // A large map's bitmap made in a worker (gridimage.js) is drawn when it comes.
  app.renderer.onInvalidate = () => {
    app.state.dirty = true;
  };
  app.runner.onRemote = (runner) => {
    if (app.state.replay == null && app.state.scenario) {
      app.renderer.prepareTrails(runner.runs, runner.epoch, app.state.overlays.trail, trailJumpOf(app.state.scenario));
    }
  };
  // The U = UL line of a playing run is stroked in a worker of its own (contour-worker.js; render.js `useContourWorker`).
  if (typeof Worker === 'function' && typeof OffscreenCanvas === 'function') {
    try {
      const worker = new Worker(new URL('./contour-worker.js', import.meta.url), { type: 'module' });
      app.renderer.useContourWorker(worker, () => {
        app.state.dirty = true;
      });
    } catch {
      // No module workers here: the line is stroked on the page's thread.
    }
  }

  app.plots = new Plots(document.getElementById('plots'), mod, (sample) => {
    if (sample !== app.state.hover) {
      app.state.hover = sample;
      app.state.dirty = true;
      // The readout follows the cursor (and returns to the live state when it leaves).
      updateTelemetry(app);
    }
  });

  // Charts that come into view while a run plays catch up at once (a phase change updates them anyway).
  app.plots.onShow = () => updatePlots(app);

  // The telemetry readout and its note (below the fold on a laptop's screen): a playing run's ten
  // updates a second skip them while neither is on the screen (readouts.js `updateReadouts`); they
  // catch up when one comes into view.
  app.telemetryHidden = false;
  app.telemetryBehind = false;
  if (typeof IntersectionObserver === 'function') {
    const shown = new Map();
    const watch = new IntersectionObserver((entries) => {
      for (const e of entries) shown.set(e.target, e.isIntersecting);
      app.telemetryHidden = ![...shown.values()].some(Boolean);
      if (!app.telemetryHidden && app.telemetryBehind) {
        app.telemetryBehind = false;
        updateTelemetry(app);
      }
    });
    for (const id of ['readout', 'explain-now']) {
      const el = document.getElementById(id);
      if (el) watch.observe(el);
    }
  }

  app.editor = new Editor(canvas, app.renderer, {
    scenario: () => app.state.scenario,
    setObstacles: (obstacles, opts) => setObstacles(app, obstacles, opts),
    setMarker: (which, xy, opts) =>
      editWorld(app, { [which]: xy }, (sim) => (which === 'start' ? sim.setStart(xy) : sim.setGoal(xy)), opts),
    snapshot: () => snapshotWorld(app),
    restore: (snap) => restoreWorld(app, snap),
    notify: (text) => showMessage(app, text),
    redraw: () => {
      app.state.dirty = true;
    },
    changed: () => {
      updateButtons(app);
      syncMotionPanel(app);
    },
    settled: () => refreshField(app),
    selectionChanged: () => {
      app.state.dirty = true;
      syncMotionPanel(app);
    },
    message: (text, kind) => showMessage(app, text, kind),
    // What the keyboard selected, moved or deleted, for screen readers (a polite live region).
    announce: (text) => {
      const el = document.getElementById('world-live');
      // The same words again (the same obstacle reached twice) are still read: a no-break space toggles at the end.
      if (el) el.textContent = el.textContent === text ? `${text}\u00a0` : text;
    },
    // F2 on an obstacle chosen with the keyboard: its coordinates in the selected obstacle panel (Esc there comes back, controls.js).
    editFields: (i) => {
      syncMotionPanel(app);
      if (app.state.scenario.obstacles[i]?.type === 'grid') {
        // Painted cells have no coordinates to type (and cannot move): the focus stays on the world.
        app.editor.host.announce(`Obstacle ${i} is painted cells: edit them with the paint tool (B) or the eraser (E).`);
        return true;
      }
      const field = document.querySelector('#shape-fields input, #shape-fields textarea') ?? document.getElementById('motion-type');
      if (!field || document.getElementById('obstacle-panel').hidden) return false;
      document.getElementById('obstacle-panel').open = true;
      field.focus();
      field.select?.();
      app.editor.host.announce(`Obstacle ${i}'s shape: change a field and leave it (Tab) to apply; Esc goes back to the world.`);
      return true;
    },
    // Live mode: edits made while a run plays or after it ended start it over and keep it playing.
    live: () => app.runner.phase === Phase.RUNNING || app.runner.phase === Phase.FINISHED,
    resume: () => app.runner.play(),
    restyle: () => {
      app.renderer.worldChanged();
      app.state.dirty = true;
    },
    // Live world edits while the run plays, and pushing the robot (dynamic.js).
    dynamic: {
      liveWorld: () => liveWorld(app),
      hitObstacles: () => app.dynamic.hitList(app.state.scenario),
      robotAt: (px, touch) => robotAt(app, px, touch),
      startCarry: (k, at) => startCarry(app, k, at),
      carry: (c) => carry(app, c),
      moveLive: (indices, dx, dy) => moveLive(app, indices, dx, dy),
      liveEditEnded: () => liveEditEnded(app),
    },
  });

  return app;
}

// ---- the frame loop ---------------------------------------------------------

/** The plots from the primary run's recording. */
function updatePlots(app) {
  app.plots.update(primaryRun(app)?.sim, app.state.scenario?.dt ?? 0.05, app.runner.epoch);
}

/** Farther in a step than the robot drives (3 × speed × dt): a teleport or a push (the trail draws it dashed). */
function trailJumpOf(scenario) {
  return 3 * (scenario.robot?.speed ?? 0.5) * (scenario.dt ?? 0.05);
}

function draw(app) {
  const { state, runner, renderer, editor } = app;
  const runs = runner.runs;
  let states;
  let replayStep = null;
  // The run the readouts and the timeline follow (compare mode: the one chosen in the table).
  const primary = Math.min(followedIndex(app), Math.max(0, runs.length - 1));
  if (state.replay != null && runs.length) {
    // Replay: every run as recorded at the followed run's step on the timeline.
    const step = stepsOf(app.mod, runs[primary].sim)[state.replay] ?? 0;
    replayStep = step;
    states = runs.map((r, k) =>
      recordedState(app.mod, r.sim, k === primary ? state.replay : sampleAtStep(app.mod, r.sim, step), state.params.rho_max));
  } else {
    states = runs.map((r) => r.sim.state());
  }
  // The U = UL line of the followed run when it has a UL (µNav), else the first run's.
  const ulNow = Number(states[primary]?.telemetry?.UL ?? states[0]?.telemetry?.UL);
  const ul = ulNow > 0 ? ulNow : Number(renderer.field?.ul);
  const held = editor.carrying();
  const heldState = held ? states[held.run] : null;
  const dyn = app.dynamic.prepare(renderer, state.scenario, runs, {
    epoch: runner.epoch, replay: replayStep, selected: editor.selected,
    carry: heldState ? { from: held.from, robot: [heldState.x, heldState.y] } : null,
    states,
  });
  renderer.draw({
    scenario: state.scenario,
    runs,
    primary,
    epoch: runner.epoch,
    states,
    overlays: state.overlays,
    // The editor draws the selection and its handles itself (in `preview`).
    selection: -1,
    highlight: state.highlight,
    hoverSample: state.hover,
    preview: (ctx, r) => editor.preview(ctx, r),
    dragMarker: editor.dragMarker(),
    gridStep: editor.displayGrid(),
    ul,
    hidden: dyn.hidden,
    dynamic: dyn.draw,
    goalNow: dyn.goalNow,
    running: runner.phase === Phase.RUNNING,
    // A large map's (a detached world's) U = UL line is stroked in the contour worker, still or not.
    largeWorld: runner.detached,
    trailJump: trailJumpOf(state.scenario),
  });
  app.dynamic.publish(app.canvas, renderer);
  publishMarkers(app);
  // The charts' cursor stands at the replayed sample (the plots show the followed run).
  app.plots.showSample(replayStep == null ? null : state.replay);
  const st = states[0];
  if (st) {
    const robot = `${st.x.toFixed(3)},${st.y.toFixed(3)}`;
    if (app.canvas.dataset.robot !== robot) app.canvas.dataset.robot = robot;
  }
  const bar = renderer.scaleBar;
  if (bar) {
    const text = `${bar.metres},${bar.px.toFixed(1)}`;
    if (app.canvas.dataset.scaleBar !== text) app.canvas.dataset.scaleBar = text;
  }
  state.dirty = false;
}

/** How long (ms) the view stays still before the heat map is sampled for it. */
const FIELD_SETTLE_MS = 150;

function frame(app, dt) {
  const { state, runner } = app;
  // While a live drag is held the runs go as fast as the frame budget allows,
  // so the whole path follows the pointer; the chosen speed resumes on release.
  const chosen = runner.stepsPerSecond;
  // Size this frame's stepping from how the last one went (runner.js).
  runner.planBudget(dt * 1000);
  if (app.editor.liveDragging()) runner.stepsPerSecond = Infinity;
  const stepped = runner.advance(dt);
  runner.stepsPerSecond = chosen;
  // A robot held by a Shift-drag stays under the pointer while the run goes on.
  const held = app.editor.carrying();
  if (held) carry(app, held);
  const running = runner.phase === Phase.RUNNING;
  if (state.replayPlaying && state.replay != null) {
    // Replay plays the recording at the speed slider's steps per second.
    const run = primaryRun(app);
    const n = run ? run.sim.len() : 0;
    state.replayAcc = (state.replayAcc ?? 0) + dt * Math.min(runner.stepsPerSecond, 2000) / (run?.sim.stride() ?? 1);
    const k = Math.floor(state.replayAcc);
    state.replayAcc -= k;
    state.replay = Math.min(n - 1, state.replay + k);
    if (state.replay >= n - 1) state.replayPlaying = false;
    if (k > 0 || !state.replayPlaying) {
      state.dirty = true;
      updateTelemetry(app);
      syncTimeline(app);
    }
  }
  // (A zoom of the page changes the pixel ratio: the canvas is drawn again at the new one.)
  if (running || stepped || state.dirty || app.renderer.pixelRatioChanged()) draw(app);
  // The view moved (wheel, pinch, pan, fit): the heat map follows once it has settled (zoomed in,
  // it is sampled over the view: state.js `fieldBox`; a resample costs tens of ms).
  if (app.renderer.viewEpoch !== app.fieldView) {
    app.fieldView = app.renderer.viewEpoch;
    clearTimeout(app.fieldTimer);
    app.fieldTimer = setTimeout(() => {
      refreshField(app);
      state.dirty = true;
    }, FIELD_SETTLE_MS);
  }
  // While running, the timeline follows at the readouts' rate (each update lays out and repaints the page).
  if (stepped && !running) syncTimeline(app);
  if (running) {
    state.sinceReadout += dt;
    state.sincePlot += dt;
    if (state.sinceReadout >= READOUT_PERIOD_S) {
      state.sinceReadout = 0;
      updateReadouts(app, true);
      syncEvents(app);
      syncTimeline(app);
      showSpeed(runner);
    }
    if (state.sincePlot >= Math.max(PLOT_PERIOD_S, (PLOT_COST_RATIO * (state.plotMs ?? 0)) / 1000)) {
      state.sincePlot = 0;
      const p0 = performance.now();
      // Obstacles that move: the heat map of U and the U = UL line follow them (a resample is ~10 ms).
      if (app.dynamic.moving()) {
        state.fieldKey = '';
        refreshField(app);
      }
      // Charts off the screen (scrolled away, behind a tab) are not redrawn: they catch up when shown (`plots.onShow`).
      if (app.plots.visible) {
        updatePlots(app);
        // The charts redraw in a microtask queued by setData: this one runs after it.
        queueMicrotask(() => {
          state.plotMs = performance.now() - p0;
        });
      } else app.plots.behind = true;
    }
  }
  // The frame that finished the runs: their measured rate.
  if (stepped && !running) {
    showSpeed(runner);
  }
}

/** The speed label: the requested speed, the achieved rate and the frame rate (written only when it changed). */
function showSpeed(runner) {
  const el = document.getElementById('speed-label');
  const text = achievedLabel(runner.stepsPerSecond, runner.achieved, runner.fps);
  if (el.textContent !== text) el.textContent = text;
}

// ---- start ------------------------------------------------------------------

/** Starts the page with `shared`, the share link of the URL's hash as files.js `readShareHash` read it (null: none). */
function start(app, shared) {
  const { mod, state } = app;
  document.getElementById('version').textContent = `munav ${mod.version()}`;
  buildPresetSelect(app);
  buildTools(app);
  buildParamsPanel(app);
  buildNoisePanel(app);
  buildHelp();
  // The canvas legend explains itself too.
  for (const el of document.querySelectorAll('#canvas-legend [data-explain]')) el.title = EXPLAIN[el.dataset.explain]?.note ?? '';
  wireControls(app);
  wireFiles(app);
  wireMapExamples(app);
  wireWorldTools(app);
  wireMotionPanel(app);
  setTool(app, 'select');
  app.renderer.resize();

  // The paper's showcase (and the README's figure): the robot starts inside a spiral.
  const showcase = () => {
    const name = app.presetList.some((p) => p.name === 'spirals') ? 'spirals' : app.presetList[0]?.name;
    state.preset = { name, params: {} };
    buildPresetParams(app);
    return regeneratePreset(app, true, { keepMessage: true });
  };
  let loaded = false;
  if (shared) loaded = loadFromHash(app, shared);
  if (!loaded) {
    // A large saved world (runner.js `detaches`) is built and validated by the simulation worker alone,
    // not checked here first (most of a second of this thread on a 2048 × 2048 map): should the worker
    // refuse it, the showcase takes its place (state.js `worldRefused`).
    const heavy = (scenario) => app.runner.detaches(scenario);
    const local = loadLocal(mod, { unchecked: heavy });
    if (local && heavy(local.scenario)) {
      state.accepted = { scenario: null, preset: null, undo: 0, source: 'the saved world', instead: 'The showcase is shown instead.', fallback: showcase };
    }
    if (local) loaded = applyDoc(app, local, 'the saved world', { keepMessage: true });
  }
  if (!loaded) loaded = showcase();
  syncControls(app);
  updateButtons(app);
  startLoop((dt) => frame(app, dt));
  // `?bench`: bench/page-bench.mjs reads the runner's step count.
  if (new URLSearchParams(location.search).has('bench')) window.munavBench = app;
  document.body.dataset.ready = 'true';
}

loadMunav()
  // A share link in the hash is read (a compressed one inflated) before the page starts: then it starts in one task.
  .then(async (mod) => start(createApp(mod), location.hash ? await readShareHash(mod) : null))
  .catch((err) => {
    const st = document.getElementById('status');
    st.textContent = `The simulator could not start: ${errorMessage(err)}. Build the wasm package with \`make build\`.`;
    st.dataset.status = 'error';
    document.getElementById('status-live').textContent = st.textContent;
    console.error(err);
  });
