// The readouts: the status line, the live telemetry readout, the compare
// table with Ω, the enabled state of the buttons, and the message line. They
// only read the page's state (`app`, see state.js) and write the DOM; they
// never change the world or the runs.

import { Phase, ALGORITHM_NAMES } from './runner.js';

const $ = (id) => document.getElementById(id);

/** One line of a run's outcome (or progress). */
export function outcomeText(run) {
  const name = ALGORITHM_NAMES[run.algorithm] ?? run.algorithm;
  const o = run.sim.outcome();
  switch (o.status) {
    case 'reached':
      return `${name} reached the goal: ${o.steps} steps, path ${o.path_length.toFixed(2)} m, ${o.time.toFixed(1)} s`;
    case 'unreachable':
      return `${name} concluded the goal is unreachable after ${o.steps} steps (path ${o.path_length.toFixed(2)} m)`;
    case 'timeout':
      return `${name}: timeout after ${o.steps} steps without reaching the goal`;
    default:
      return `${name}: step ${o.steps}, path ${o.path_length.toFixed(2)} m`;
  }
}

/** The status line (text and data attributes), the telemetry readout and the compare table. */
export function updateReadouts(app) {
  const { state, runner } = app;
  const st = $('status');
  const run = runner.runs[0];
  if (!run) return;
  const o = run.sim.outcome();
  let text;
  if (runner.phase === Phase.FINISHED && state.compare) {
    const each = runner.runs.map((r) => {
      const ro = r.sim.outcome();
      return `${ALGORITHM_NAMES[r.algorithm]} ${ro.status} (${ro.steps} steps)`;
    });
    text = `Compare finished: ${each.join(' · ')}`;
  } else if (runner.phase === Phase.FINISHED) {
    text = runner.runs.map(outcomeText).join(' · ');
  } else if (runner.phase === Phase.READY) {
    text = `${state.compare ? 'Compare mode' : ALGORITHM_NAMES[run.algorithm]} ready — press Run (Space), or edit the world`;
  } else {
    const verb = runner.phase === Phase.RUNNING ? 'running' : 'paused';
    text = `${verb} — ${runner.runs.map(outcomeText).join(' · ')}`;
  }
  st.textContent = text;
  st.dataset.phase = runner.phase;
  st.dataset.status = o.status;
  st.dataset.steps = String(o.steps);
  st.dataset.pathLength = String(o.path_length);
  updateTelemetry(app);
  updateCompare(app);
}

/** Names shown in the live readout, in order, with their labels. */
const READOUT = [
  ['alpha_hat', 'α̂'], ['alpha', 'α'], ['alpha_ub', 'αub'], ['beta', 'β'], ['UL', 'UL'], ['U', 'U'],
  ['gamma', 'γ'], ['phi', 'φ'], ['Wg', 'Wg'], ['Wt', 'Wt'], ['Wf', 'Wf'],
  ['goal_distance', 'distance to goal (m)'], ['hit_distance', 'at hit (m)'], ['u', 'U'], ['grad_u', '|∇U|'],
];

function updateTelemetry(app) {
  const run = app.runner.runs[0];
  const box = $('readout');
  if (!run) return;
  const st = run.sim.state();
  const items = [];
  const mode = st.mode === null || st.mode === undefined ? null : st.mode > 0.5 ? 'boundary following' : 'heading to the goal';
  if (mode) items.push(['mode', mode]);
  items.push(['obstacle', st.obstacle ? `${Math.hypot(st.obstacle[0], st.obstacle[1]).toFixed(2)} m` : 'none in range']);
  for (const [key, label] of READOUT) {
    const v = st.telemetry?.[key];
    if (typeof v === 'number') items.push([label, Number.isFinite(v) ? v.toFixed(3) : '–']);
  }
  box.replaceChildren(...items.map(([k, v]) => {
    const span = document.createElement('span');
    const b = document.createElement('b');
    b.textContent = k;
    span.append(b, v);
    return span;
  }));
}

function updateCompare(app) {
  const { state, runner } = app;
  const table = $('compare-table');
  table.hidden = !state.compare;
  for (const el of document.querySelectorAll('.mode-legend')) el.hidden = state.compare;
  if (!state.compare) return;
  const body = table.tBodies[0];
  const outcomes = {};
  const rows = runner.runs.map((run) => {
    const o = run.sim.outcome();
    outcomes[run.algorithm] = o;
    const tr = document.createElement('tr');
    const sw = document.createElement('td');
    sw.innerHTML = `<i class="sw" style="background:${run.color}"></i>`;
    tr.append(sw, ...[ALGORITHM_NAMES[run.algorithm], o.status, String(o.steps), o.path_length.toFixed(2)].map((t) => {
      const td = document.createElement('td');
      td.textContent = t;
      return td;
    }));
    return tr;
  });
  body.replaceChildren(...rows);
  const mu = outcomes.munav;
  const bugs = [outcomes['bug2-left'], outcomes['bug2-right']].filter(Boolean);
  const omega = $('omega');
  if (!mu || bugs.length < 2) {
    omega.textContent = '';
    return;
  }
  const mean = (bugs[0].steps + bugs[1].steps) / 2;
  const value = mean > 0 ? mu.steps / mean : NaN;
  const final = runner.phase === Phase.FINISHED;
  const allReached = mu.reached && bugs.every((b) => b.reached);
  let note = final ? '' : ' (live)';
  if (final && !allReached) note = ' (not every run reached the goal; the paper counts reached runs only)';
  omega.textContent = `Ω = steps(µNav) / mean steps(Bug2 left, Bug2 right) = ${mu.steps} / ${fmtNum(mean)} = ${Number.isFinite(value) ? value.toFixed(3) : '–'}${note}`;
  omega.dataset.omega = Number.isFinite(value) ? String(value) : '';
}

/** Enables the run and history buttons that can act in the current phase. */
export function updateButtons(app) {
  const { runner, editor } = app;
  const p = runner.phase;
  $('run').disabled = p === Phase.RUNNING || p === Phase.FINISHED;
  $('pause').disabled = p !== Phase.RUNNING;
  $('step').disabled = p === Phase.FINISHED;
  $('undo').disabled = editor.undoStack.length === 0;
  $('redo').disabled = editor.redoStack.length === 0;
}

/**
 * Shows a message (`error` or `info`) in its fixed place over the top of the
 * canvas (it never moves the layout). Information fades after a few seconds;
 * an error stays until the next successful edit (`clearError`) or a click on
 * it. A refusal that names an obstacle ("obstacles[6]", "obstacle 6")
 * highlights that obstacle on the canvas.
 */
export function showMessage(app, text, kind = 'error') {
  const el = $('message');
  el.textContent = text;
  el.dataset.kind = kind;
  el.hidden = false;
  clearTimeout(app.state.messageTimer);
  if (kind !== 'error') {
    app.state.messageTimer = setTimeout(() => {
      el.hidden = true;
    }, 5000);
    return;
  }
  const named = /obstacles?\s*\[?\s*(\d+)\]?/.exec(text);
  const idx = named ? Number(named[1]) : -1;
  const count = app.state.scenario?.obstacles?.length ?? 0;
  app.state.highlight = idx >= 0 && idx < count ? idx : -1;
  el.dataset.obstacle = app.state.highlight >= 0 ? String(app.state.highlight) : '';
  app.state.dirty = true;
  app.renderer.worldChanged();
}

/** Hides an error message (a later edit succeeded); information stays until it fades. */
export function clearError() {
  const el = $('message');
  if (el.dataset.kind === 'error') {
    el.hidden = true;
    el.dataset.obstacle = '';
  }
}

/** A number as a short decimal (at most 6 decimals; non-finite values as is). */
export function fmtNum(v) {
  if (!Number.isFinite(v)) return String(v);
  return String(Math.round(v * 1e6) / 1e6);
}
