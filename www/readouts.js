// The readouts: the status line, the live telemetry readout, the compare
// table with Ω, the enabled state of the buttons, and the message line. They
// only read the page's state (`app`, see state.js) and write the DOM; they
// never change the world or the runs.

import { Phase, ALGORITHM_NAMES } from './runner.js';
import { simViews, stepsView, channelNames } from './render.js';
import { EXPLAIN, runEventsOf, narrate, fixed } from './explain.js';
import { isDynamicScenario } from './geometry.js';

const $ = (id) => document.getElementById(id);

/**
 * Index of the run the readouts, the note, the plots and the timeline
 * follow: in compare mode the run chosen in the outcome table
 * (`state.focusRun`), else the first.
 */
export function followedIndex(app) {
  const { state, runner } = app;
  if (state.compare && state.focusRun != null) {
    const k = runner.runs.findIndex((r) => r.algorithm === state.focusRun);
    if (k >= 0) return k;
  }
  return 0;
}

/** The run the readouts follow (see `followedIndex`), or undefined. */
export function followedRun(app) {
  return app.runner.runs[followedIndex(app)];
}

/**
 * The contacts of an outcome, robot-caused and obstacle-caused apart
 * (`contacts`: the robot drove into something; `obstacle_contacts`: a moving
 * obstacle reached it), when there are any or the world changes during the
 * run (`always`); else ''.
 */
export function contactsText(o, always = false) {
  const robot = o.contacts ?? 0;
  const moving = o.obstacle_contacts ?? 0;
  if (!always && !robot && !moving) return '';
  return ` · contacts: ${robot} by the robot, ${moving} by moving obstacles`;
}

/** One line of a run's outcome (or progress); `dynamic`: the world changes during the run (contacts always shown). */
export function outcomeText(run, dynamic = false) {
  const name = ALGORITHM_NAMES[run.algorithm] ?? run.algorithm;
  const o = run.sim.outcome();
  const contacts = contactsText(o, dynamic);
  switch (o.status) {
    case 'reached':
      return `${name} reached the goal: ${o.steps} steps, path ${o.path_length.toFixed(2)} m, ${o.time.toFixed(1)} s${contacts}`;
    case 'unreachable':
      return `${name} concluded the goal is unreachable after ${o.steps} steps (path ${o.path_length.toFixed(2)} m)${contacts}`;
    case 'timeout':
      return `${name}: timeout after ${o.steps} steps without reaching the goal${contacts}`;
    default:
      return `${name}: step ${o.steps}, path ${o.path_length.toFixed(2)} m${contacts}`;
  }
}

/**
 * The status line (text and data attributes), the telemetry readout and the
 * compare table. `live`: the periodic update of a playing run, which leaves
 * out the telemetry readout and its note while they are off the screen
 * (`app.telemetryHidden`, app.js: they catch up when they come into view;
 * every phase change updates them).
 */
export function updateReadouts(app, live = false) {
  const { state, runner } = app;
  const st = $('status');
  const run = runner.runs[0];
  if (!run) return;
  const o = run.sim.outcome();
  // Compare mode's table has a contacts column: the status line names them only when there are any.
  const dynamic = !state.compare && isDynamicScenario(state.scenario);
  const line = (r) => outcomeText(r, dynamic);
  let text;
  if (runner.phase === Phase.FINISHED && state.compare) {
    const each = runner.runs.map((r) => {
      const ro = r.sim.outcome();
      return `${ALGORITHM_NAMES[r.algorithm]} ${ro.status} (${ro.steps} steps)`;
    });
    text = `Compare finished: ${each.join(' · ')}`;
  } else if (runner.phase === Phase.FINISHED) {
    text = runner.runs.map(line).join(' · ');
  } else if (runner.phase === Phase.READY && runner.pending()) {
    // A world too large for the page's thread, being built in the simulation worker (remotesim.js, detached).
    text = `${state.compare ? 'Compare mode' : ALGORITHM_NAMES[run.algorithm]}: building the world in the simulation worker… (Run starts it when built)`;
  } else if (runner.phase === Phase.READY) {
    text = `${state.compare ? 'Compare mode' : ALGORITHM_NAMES[run.algorithm]} ready — press Run (Space), or edit the world`;
  } else {
    const verb = runner.phase === Phase.RUNNING ? 'running' : 'paused';
    text = `${verb} — ${runner.runs.map(line).join(' · ')}`;
  }
  // Only what changed is written (the readouts follow a playing run ten times a second: each write lays out and repaints).
  setText(st, text);
  // The status line is not a live region: a playing run rewrites it ten times
  // a second, which a screen reader would read out without end. Its live twin
  // (visually hidden) says what changed for the user: ready, running (which
  // algorithms), paused or a single step (with the step), finished (the outcomes).
  const spoken = runner.phase === Phase.RUNNING
    ? `running — ${runner.runs.map((r) => ALGORITHM_NAMES[r.algorithm]).join(', ')}`
    : text;
  setText($('status-live'), spoken);
  setData(st, 'phase', runner.phase);
  setData(st, 'status', o.status);
  setData(st, 'steps', String(o.steps));
  setData(st, 'pathLength', String(o.path_length));
  setData(st, 'contacts', String(o.contacts ?? 0));
  setData(st, 'obstacleContacts', String(o.obstacle_contacts ?? 0));
  if (live && app.telemetryHidden) app.telemetryBehind = true;
  else updateTelemetry(app);
  updateCompare(app);
}

/** Channels shown in the live readout, in order (labels and notes from explain.js). */
const READOUT = [
  'alpha_hat', 'alpha', 'alpha_ub', 'beta', 'UL', 'U', 'gamma', 'phi', 's_phi', 'Wg', 'Wt', 'Wf',
  'goal_distance', 'hit_distance', 'u', 'grad_u',
];

/**
 * The sample the readouts show: the one under the plots' cursor, else the
 * replay position, else null (the live state).
 */
export function shownSample(app) {
  const { state } = app;
  if (state.hover != null) return state.hover;
  if (state.replay != null) return state.replay;
  return null;
}

/** Sets an element's text when it differs. */
function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets a data attribute when it differs. */
function setData(el, name, value) {
  if (el.dataset[name] !== value) el.dataset[name] = value;
}

/**
 * Shows `items` ([key, label, value]) as the readout's spans: rebuilt when
 * the keys or labels changed, else only the values that changed are
 * written (a playing run updates them ten times a second).
 */
function showItems(box, items) {
  const sig = items.map(([key, label]) => `${key}\u0000${label}`).join('\u0001');
  if (box.readoutSig !== sig || box.children.length !== items.length) {
    box.readoutSig = sig;
    box.replaceChildren(...items.map(([key, label, value]) => readoutItem(key, label, value)));
    return;
  }
  items.forEach(([, , value], k) => {
    const text = box.children[k].lastChild;
    if (text.data !== value) text.data = value;
  });
}

function readoutItem(key, label, value) {
  const span = document.createElement('span');
  const b = document.createElement('b');
  b.textContent = label;
  // A space, not a margin, between the name and the value: a screen reader read "ρnone in range", "modeheading to the goal".
  span.append(b, ' ', value);
  const ex = EXPLAIN[key];
  if (ex) {
    span.title = ex.note;
    span.dataset.explain = key;
  }
  return span;
}

/** The live readout: what the robot senses and computes now, or at the shown sample. */
export function updateTelemetry(app) {
  const run = followedRun(app);
  const box = $('readout');
  if (!run) return;
  const i = shownSample(app);
  const items = [];
  const names = channelNames(run.sim);
  let value;
  let mode;
  let rho;
  if (i == null) {
    const st = run.sim.state();
    value = (key) => st.telemetry?.[key];
    mode = st.mode;
    rho = st.obstacle ? Math.hypot(st.obstacle[0], st.obstacle[1]) : null;
    setData(box, 'sample', '');
  } else {
    const views = simViews(app.mod, run.sim);
    const steps = stepsView(app.mod, run.sim);
    const j = Math.min(i, steps.length - 1);
    value = (key) => {
      const k = names.indexOf(key);
      return k >= 0 ? views.channel(k)[j] : undefined;
    };
    mode = value('mode');
    const u = value('U');
    // ρ from U, eq. (1): U = (1/ρ − 1/ρmax)² within ρmax.
    rho = u > 0 ? 1 / (Math.sqrt(u) + 1 / app.state.params.rho_max) : null;
    items.push(['', 'at', `t = ${(steps[j] * (app.state.scenario.dt ?? 0.05)).toFixed(2)} s (step ${steps[j]})`]);
    setData(box, 'sample', String(j));
  }
  if (mode !== null && mode !== undefined && Number.isFinite(mode)) {
    // Laws (4) and (9) are µNav's; the bug family's two behaviours are their own.
    if (run.algorithm === 'munav' || run.algorithm === 'munav-paper') {
      items.push(['mode', 'mode', mode > 0.5 ? 'boundary following (9)' : 'heading to the goal (4)']);
    } else {
      items.push(['bug_mode', 'mode', mode > 0.5 ? 'following the boundary' : 'heading to the goal']);
    }
  }
  if (names.includes('U') || i == null) {
    items.push(['obstacle', 'obstacle ρ', rho != null ? `${rho.toFixed(2)} m` : 'none in range']);
  }
  for (const key of READOUT) {
    const v = value(key);
    if (typeof v !== 'number') continue;
    const ex = EXPLAIN[key];
    const unit = ex?.unit ? ` ${ex.unit}` : '';
    items.push([key, ex?.label ?? key, Number.isFinite(v) ? `${fixed(v, 3)}${unit}` : '–']);
  }
  showItems(box, items);
  updateNarrative(app);
}

/** The "how µNav works" note: what the followed run is doing at the shown sample. */
export function updateNarrative(app) {
  const el = $('explain-now');
  const run = followedRun(app);
  if (!el || !run) return;
  const names = channelNames(run.sim);
  const views = simViews(app.mod, run.sim);
  const n = run.sim.len();
  const channel = (k) => views.channel(k);
  const events = runEventsOf(run.sim, app.runner.epoch, names, channel, n, run.sim.stride());
  const shown = shownSample(app);
  const i = shown ?? (app.runner.phase === Phase.READY ? -1 : n - 1);
  const finished = shown == null && app.runner.phase === Phase.FINISHED;
  const status = finished ? run.sim.status() : 'running';
  const text = narrate(run.algorithm, names, channel, events, Math.min(i, n - 1), { status });
  if (el.textContent !== text) el.textContent = text;
}

/** The canvas key's two trail colours: µNav's laws (4) and (9), or a bug algorithm's own two behaviours. */
function modeLegend(algorithm) {
  const mu = algorithm === 'munav' || algorithm === 'munav-paper';
  const key = mu ? 'mode' : 'bug_mode';
  const texts = mu ? ['heading to goal (4)', 'boundary following (9)'] : ['heading to goal', 'following the boundary'];
  document.querySelectorAll('.mode-legend').forEach((el, k) => {
    const text = el.lastChild;
    if (text?.nodeType === 3 && text.data !== texts[k]) text.data = texts[k];
    if (el.dataset.explain !== key) {
      el.dataset.explain = key;
      el.title = EXPLAIN[key]?.note ?? '';
    }
  });
}

function updateCompare(app) {
  const { state, runner } = app;
  const table = $('compare-table');
  table.hidden = !state.compare;
  updateFollows(app);
  for (const el of document.querySelectorAll('.mode-legend')) el.hidden = state.compare;
  modeLegend(runner.runs[0]?.algorithm);
  if (!state.compare) return;
  const body = table.tBodies[0];
  const outcomes = {};
  // The rows are rebuilt when the runs changed; else only the cells that
  // changed are written (and the chosen row marked in place, so a button
  // chosen with the keyboard keeps the focus).
  const sig = runner.runs.map((r) => `${r.algorithm}:${r.color}:${r.dash}`).join(',');
  const rebuild = body.dataset.sig !== sig || body.rows.length !== runner.runs.length;
  const rows = runner.runs.map((run, k) => {
    const o = run.sim.outcome();
    outcomes[run.algorithm] = o;
    const contacts = `${o.contacts ?? 0} · ${o.obstacle_contacts ?? 0}`;
    const cells = [ALGORITHM_NAMES[run.algorithm], o.status, String(o.steps), o.path_length.toFixed(2), contacts];
    if (!rebuild) {
      const tds = body.rows[k].cells;
      // The name cell holds the row's button (written when the rows are built).
      cells.forEach((t, c) => {
        if (c > 0) setText(tds[c + 1], t);
      });
      return null;
    }
    const tr = document.createElement('tr');
    tr.dataset.algorithm = run.algorithm;
    tr.dataset.testid = `outcome-${run.algorithm}`;
    const sw = document.createElement('td');
    sw.append(lineSwatch(run.color, run.dash));
    // The name is a toggle button, so the keyboard reaches the choice (Tab, then Space or Enter) and a screen reader hears its state.
    const name = document.createElement('td');
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'follow';
    button.dataset.testid = `follow-${run.algorithm}`;
    button.textContent = cells[0];
    name.append(button);
    tr.append(sw, name, ...cells.slice(1).map((t) => {
      const td = document.createElement('td');
      td.textContent = t;
      return td;
    }));
    return tr;
  });
  if (rebuild) {
    body.dataset.sig = sig;
    body.replaceChildren(...rows);
  }
  for (const tr of body.rows) {
    const chosen = state.focusRun === tr.dataset.algorithm;
    const cls = chosen ? 'active' : '';
    if (tr.className !== cls) tr.className = cls;
    const title = chosen
      ? 'The readouts, the note and the plots follow this run, drawn on top (choose it again: every run alike, the readouts follow the first)'
      : 'Follow this run: the readouts, the note and the plots show it, and it is drawn on top';
    if (tr.title !== title) tr.title = title;
    const button = tr.querySelector('button.follow');
    if (button && button.getAttribute('aria-pressed') !== String(chosen)) button.setAttribute('aria-pressed', String(chosen));
  }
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
  setText(omega, `Ω = steps(µNav) / mean steps(Bug2 left, Bug2 right) = ${mu.steps} / ${fmtNum(mean)} = ${Number.isFinite(value) ? value.toFixed(3) : '–'}${note}`);
  setData(omega, 'omega', Number.isFinite(value) ? String(value) : '');
}

/**
 * Compare mode's line over the readouts: which run they, the note and the
 * plots follow (in its colour and dash), and how to choose another. A
 * polite live region: it changes only when the user chooses.
 */
function updateFollows(app) {
  const el = $('follows');
  if (!el) return;
  const { state, runner } = app;
  const run = followedRun(app);
  el.hidden = !state.compare || !run;
  if (el.hidden) return;
  const chosen = state.focusRun === run.algorithm;
  const sig = `${run.algorithm}:${run.color}:${run.dash}:${chosen}:${runner.runs.length}`;
  if (el.dataset.sig === sig) return;
  el.dataset.sig = sig;
  el.dataset.algorithm = run.algorithm;
  const name = document.createElement('b');
  name.textContent = ALGORITHM_NAMES[run.algorithm] ?? run.algorithm;
  el.replaceChildren(
    'Readouts, note and plots follow ', lineSwatch(run.color, run.dash), ' ', name,
    chosen ? ' (chosen in the table; choose it again to show every run alike).' : ' (the first run): choose another run in the table below.',
  );
}

/** A short line in a run's colour and dash pattern: the compare legend's key. */
function lineSwatch(colour, dash = []) {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('width', '34');
  svg.setAttribute('height', '10');
  svg.setAttribute('class', 'line-swatch');
  svg.dataset.colour = colour;
  svg.dataset.dash = dash.join(',');
  const line = document.createElementNS(ns, 'line');
  line.setAttribute('x1', '1');
  line.setAttribute('y1', '5');
  line.setAttribute('x2', '33');
  line.setAttribute('y2', '5');
  line.setAttribute('stroke', colour);
  line.setAttribute('stroke-width', '3');
  if (dash.length) line.setAttribute('stroke-dasharray', dash.join(' '));
  svg.append(line);
  return svg;
}

/** Enables the run and history buttons that can act in the current phase. */
export function updateButtons(app) {
  const { runner, editor } = app;
  const p = runner.phase;
  // After every run ended, Run starts them again from the start (no Reset needed).
  $('run').disabled = p === Phase.RUNNING;
  $('run').title = p === Phase.FINISHED ? 'Run again from the start (Space)' : 'Run (Space)';
  $('pause').disabled = p !== Phase.RUNNING;
  $('step').disabled = p === Phase.FINISHED;
  $('undo').disabled = editor.undoStack.length === 0;
  $('redo').disabled = editor.redoStack.length === 0;
  $('phone-undo').disabled = $('undo').disabled;
  $('phone-redo').disabled = $('redo').disabled;
}

/**
 * Shows a message (`error` or `info`) in its fixed place over the top of the
 * canvas (it never moves the layout). Information fades after a few seconds;
 * an error stays until the next successful edit or Run (`clearError`) or a click on
 * it. A refusal that names an obstacle ("obstacles[6]", "obstacle 6")
 * highlights that obstacle on the canvas (unless `highlight` is false: the
 * world shown now is another one, as for every "Refused …: The current world
 * is kept.", whose obstacles are the refused file's, link's or map's).
 */
export function showMessage(app, text, kind = 'error', { highlight = true } = {}) {
  const el = $('message');
  el.textContent = text;
  el.dataset.kind = kind;
  el.hidden = false;
  clearTimeout(app.state.messageTimer);
  // A long load's progress stays until the load's own next message.
  if (kind === 'progress') return;
  if (kind !== 'error') {
    app.state.messageTimer = setTimeout(() => {
      el.hidden = true;
    }, 5000);
    return;
  }
  const named = highlight ? /obstacles?\s*\[?\s*(\d+)\]?/.exec(text) : null;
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
