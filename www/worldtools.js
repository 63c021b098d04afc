// The editor's panel controls beyond the tool buttons: paint mode's cell
// size, the maze generator (the core's `maze` preset, placed into the world
// as one undo step) and "Try to trap it" (every algorithm on the current
// world, run to completion without freezing the page, in a table with Ω and
// path ÷ shortest path). Takes the page's context `app` (see app.js).

import { errorMessage, sharedModule } from './wasm.js';
import { ALGORITHMS, snapshotWorld } from './state.js';
import { ALGORITHM_NAMES, RUN_COLORS } from './runner.js';
import { showMessage, clearError, fmtNum } from './readouts.js';
import { buildPresetParams, regeneratePreset, showTab } from './controls.js';
import { CELL_MIN_M, CELL_MAX_M } from './paint.js';
import { runAll, omegaOf, stretchOf, TRAP_TIME_LIMIT_MS } from './trap.js';

const $ = (id) => document.getElementById(id);

/** The maze generator's fields: preset parameter names shown, in order, with labels. */
const MAZE_FIELDS = [
  { name: 'cols', label: 'columns' },
  { name: 'rows', label: 'rows' },
  { name: 'cell', label: 'cell (m)' },
  { name: 'braid', label: 'loops' },
  { name: 'seed', label: 'seed' },
];

/** Every algorithm, for "Try to trap it". */
function trapAlgorithms() {
  return [...ALGORITHMS];
}

function algorithmName(a) {
  return ALGORITHM_NAMES[a] ?? a;
}

// ---- paint ------------------------------------------------------------------

/** Whether the module's scenario format has the `grid` obstacle (then paint mode writes one). */
function hasGridObstacle(mod) {
  const probe = {
    version: 1, start: [0, 0], goal: [5, 5],
    obstacles: [{ type: 'grid', origin: [2, 2], resolution: 1, width: 1, height: 1, cells: 'AQ==' }],
  };
  try {
    return mod.validateScenario(probe).length === 0;
  } catch {
    return false;
  }
}

function wirePaint(app) {
  app.editor.paintForm = hasGridObstacle(app.mod) ? 'grid' : 'rects';
  app.canvas.dataset.paintForm = app.editor.paintForm;
  const input = $('cell-size');
  input.min = String(CELL_MIN_M);
  input.max = String(CELL_MAX_M);
  input.value = String(app.editor.cellSize);
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (input.value === '' || !app.editor.setCellSize(v)) {
      showMessage(app, `cell size: must be a number from ${CELL_MIN_M} to ${CELL_MAX_M} m (got "${input.value}")`);
      input.value = String(app.editor.cellSize);
    } else {
      // The value was taken: an earlier refusal (of a cell size, or an edit's) no longer holds.
      clearError();
    }
  });
}

// ---- maze -------------------------------------------------------------------

function wireMaze(app) {
  const def = app.presetList.find((p) => p.name === 'maze');
  const box = $('maze-fields');
  if (!def) {
    $('maze-tools').hidden = true;
    return;
  }
  const inputs = {};
  for (const f of MAZE_FIELDS) {
    const p = def.params.find((q) => q.name === f.name);
    if (!p) continue;
    const label = document.createElement('label');
    label.className = 'row';
    label.title = p.doc;
    const input = document.createElement('input');
    input.type = 'number';
    input.min = String(p.min);
    input.max = String(p.max);
    input.step = p.integer ? '1' : p.name === 'braid' ? '0.05' : '0.25';
    input.value = String(p.default);
    input.dataset.testid = `maze-${p.name}`;
    label.append(`${f.label} `, input);
    box.append(label);
    inputs[p.name] = { input, p, label: f.label.replace(/ \(.*\)$/, '') };
    input.addEventListener('input', () => input.removeAttribute('aria-invalid'));
  }
  $('maze-generate').addEventListener('click', () => {
    const params = {};
    // A refusal names the field as it reads here ("columns", "loops"), not
    // the preset's parameter (`cols`, `braid`) the core's message would; the
    // field is marked (aria-invalid) and focused, for the keyboard and screen readers.
    const refuse = (input, text) => {
      input.setAttribute('aria-invalid', 'true');
      input.focus();
      showMessage(app, text);
    };
    for (const [name, { input, p, label }] of Object.entries(inputs)) {
      const v = Number(input.value);
      if (input.value === '' || !Number.isFinite(v)) {
        refuse(input, `maze ${label}: "${input.value}" is not a number`);
        return;
      }
      params[name] = p.integer ? Math.round(v) : v;
      if (!(params[name] >= p.min && params[name] <= p.max)) {
        refuse(input, `maze ${label}: ${fmtNum(params[name])} is out of range [${p.min}, ${p.max}]`);
        return;
      }
      // The field shows what the maze is made with (2.5 columns are 3).
      if (Number(input.value) !== params[name]) input.value = String(params[name]);
    }
    generateMaze(app, params);
  });
}

/**
 * Fills the world with the core's maze for `params` (the `maze` preset, so
 * the preset panel shows it too), as one undo step; in live mode the run
 * starts over at once.
 */
export function generateMaze(app, params) {
  const { state, editor } = app;
  const live = editor.host.live?.();
  const snap = snapshotWorld(app);
  const before = state.preset;
  state.preset = { name: 'maze', params: { ...params } };
  if (!regeneratePreset(app, true)) {
    state.preset = before;
    return false;
  }
  editor.pushHistory(snap);
  buildPresetParams(app);
  if (live) editor.host.resume?.();
  showMessage(app, `Maze ${params.cols ?? ''}×${params.rows ?? ''} generated (seed ${params.seed ?? '–'}): edit it, then try to trap the robot. Undo (Ctrl+Z) brings the old world back.`, 'info');
  return true;
}

// ---- try to trap it ---------------------------------------------------------

/**
 * Runs `runAll` in a worker (trap-worker.js), so the page keeps its frame
 * rate; resolves to the rows, or, when stopped (`signal`) or past the time
 * limit, to the last progress rows with the runs still going marked
 * `stopped`. Rejects with {noWorker: true} when a module worker cannot start.
 */
/** The worker of the last comparison, kept (with its compiled module) for the next one. */
let trapWorker = null;

function runInWorker(scenario, algorithms, params, { onProgress, signal, timeLimitMs = TRAP_TIME_LIMIT_MS }) {
  return new Promise((resolve, reject) => {
    let worker;
    try {
      worker = trapWorker ?? new Worker(new URL('./trap-worker.js', import.meta.url), { type: 'module' });
      trapWorker = worker;
    } catch (err) {
      reject(Object.assign(new Error(errorMessage(err)), { noWorker: true }));
      return;
    }
    let last = null;
    let settled = false;
    const finish = (fn, keep = false) => {
      if (settled) return;
      settled = true;
      clearTimeout(backstop);
      signal?.removeEventListener('abort', stop);
      if (!keep) {
        worker.terminate();
        if (trapWorker === worker) trapWorker = null;
      }
      fn();
    };
    // Stopped while it runs: the worker is in the middle of a call, so it goes (a new one next time).
    const stop = () => finish(() => resolve((last ?? []).map((r) => ({ ...r, stopped: r.status === 'running' }))));
    // The worker keeps the time limit itself; this catches one that hangs in a single long call.
    const backstop = setTimeout(stop, timeLimitMs + 5000);
    signal?.addEventListener('abort', stop);
    worker.onmessage = (e) => {
      const m = e.data;
      if (m.kind === 'progress') {
        last = m.rows;
        onProgress?.(m.rows, m.ms);
      } else if (m.kind === 'done') {
        finish(() => resolve(m.rows), true);
      } else {
        finish(() => reject(new Error(m.message)), true);
      }
    };
    worker.onerror = (e) => {
      e.preventDefault();
      finish(() => reject(Object.assign(new Error(e.message || 'the worker failed to start'), { noWorker: last === null })));
    };
    // The page's compiled module: the worker instantiates it rather than fetching and compiling its own.
    try {
      worker.postMessage({ scenario, algorithms, params, timeLimitMs, module: sharedModule() });
    } catch {
      // A module that cannot be sent: the worker loads its own.
      worker.postMessage({ scenario, algorithms, params, timeLimitMs });
    }
  });
}

/** The world a comparison ran on, to say when the table no longer matches the world. */
let trapWorld = null;

function worldKey(scenario) {
  return JSON.stringify(scenario);
}

/** Marks the comparison's table as out of date once the world differs from the one it ran on. */
export function markTrapStale(app) {
  const status = $('trap-status');
  if (!trapWorld || !app.state.scenario || status.dataset.state !== 'done' || status.dataset.stale === 'true') return;
  if (worldKey(app.state.scenario) === trapWorld) return;
  status.dataset.stale = 'true';
  status.textContent += ' (The world has changed since: press “Try to trap it” again.)';
}

function wireTrap(app) {
  const button = $('trap-run');
  let controller = null;
  button.addEventListener('click', async () => {
    if (controller) {
      controller.abort();
      return;
    }
    const scenario = structuredClone(app.state.scenario);
    trapWorld = worldKey(scenario);
    const algorithms = trapAlgorithms();
    controller = new AbortController();
    button.textContent = 'Stop';
    button.dataset.state = 'running';
    const status = $('trap-status');
    status.textContent = 'Running every algorithm to the end…';
    status.dataset.state = 'running';
    status.dataset.stale = 'false';
    $('trap').hidden = false;
    // Narrow screens: the results are under the Plots tab, not beside this
    // button (the Settings tab): go there, or the button seems to do nothing.
    if (!$('trap').getClientRects().length && getComputedStyle(document.querySelector('.tabs')).display !== 'none') {
      showTab(app, 'plots');
      $('trap').scrollIntoView({ block: 'start' });
    }
    const opts = {
      signal: controller.signal,
      onProgress: (partial, ms) => {
        renderTrap(partial, false);
        status.textContent = `Running every algorithm to the end… ${(ms / 1000).toFixed(1)} s`;
      },
    };
    try {
      let rows;
      try {
        rows = await runInWorker(scenario, algorithms, app.state.params, opts);
      } catch (err) {
        // No module workers here: the same loop on the page's thread, in short slices.
        if (!err.noWorker) throw err;
        rows = await runAll(app.mod, scenario, algorithms, app.state.params, opts);
      }
      renderTrap(rows, true);
      status.textContent = trapSummary(rows);
      status.dataset.state = 'done';
    } catch (err) {
      status.textContent = `Could not run: ${errorMessage(err)}`;
      status.dataset.state = 'error';
    } finally {
      controller = null;
      button.textContent = 'Try to trap it';
      button.dataset.state = '';
    }
  });
}

function trapSummary(rows) {
  const trapped = rows.filter((r) => !r.reached);
  const stopped = rows.some((r) => r.stopped);
  const names = (list) => list.map((r) => algorithmName(r.algorithm)).join(', ');
  let text;
  if (!trapped.length) text = 'Nobody was trapped: every algorithm reached the goal.';
  else if (trapped.length === rows.length) text = 'Every algorithm was trapped (or the goal cannot be reached).';
  else text = `Trapped: ${names(trapped)}. Reached: ${names(rows.filter((r) => r.reached))}.`;
  if (stopped) text += ' Runs marked “stopped” hit the time limit before their outcome.';
  return text;
}

function renderTrap(rows, final) {
  const omegas = omegaOf(rows);
  const anyShortest = rows.some((r) => r.shortest_length !== null);
  const body = $('trap-table').tBodies[0];
  body.replaceChildren(...rows.map((r, k) => {
    const tr = document.createElement('tr');
    tr.dataset.algorithm = r.algorithm;
    tr.dataset.status = r.stopped ? 'stopped' : r.status;
    tr.dataset.steps = String(r.steps);
    const stretch = stretchOf(r);
    const cells = [
      algorithmName(r.algorithm),
      r.stopped ? 'stopped (time limit)' : r.status === 'running' && !final ? 'running…' : r.status,
      String(r.steps),
      r.path_length.toFixed(2),
      omegas[k] === null ? '–' : omegas[k].toFixed(3),
      stretch === null ? '–' : stretch.toFixed(3),
    ];
    const sw = document.createElement('td');
    sw.innerHTML = `<i class="sw" style="background:${RUN_COLORS[r.algorithm] ?? RUN_COLORS.munav}"></i>`;
    tr.append(sw, ...cells.map((t) => {
      const td = document.createElement('td');
      td.textContent = t;
      return td;
    }));
    if (stretch !== null) tr.dataset.stretch = String(stretch);
    if (omegas[k] !== null) tr.dataset.omega = String(omegas[k]);
    return tr;
  }));
  const shortest = rows.find((r) => r.shortest_length !== null)?.shortest_length;
  $('trap-note').textContent = [
    'Ω = steps ÷ mean steps of Bug2 left and right (only where all three reached, as the paper counts).',
    anyShortest
      ? `Shortest path from start to goal: ${fmtNum(Math.round(shortest * 100) / 100)} m (for the robot's disc).`
      : 'path ÷ shortest: this build of the module does not compute the shortest path, so the column stays empty.',
  ].join(' ');
}

/** Connects the paint cell size, the maze generator and "Try to trap it" to the page. */
export function wireWorldTools(app) {
  wirePaint(app);
  wireMaze(app);
  wireTrap(app);
}
