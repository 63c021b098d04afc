// The simulation worker (remotesim.js is the page's side): its own copy of
// the wasm module steps the runs, so drawing on the page's thread does not
// hold the simulation back (and compare mode's several runs do not hold
// the drawing back). It steps in slices of SLICE_MS, yielding between them
// to take the page's messages, and after a slice posts what the runs
// recorded since the last post (only the new samples, in transferred
// buffers; all of them after the recorder halved its samples) with each
// run's state() and outcome(), at most one update in flight: the next is
// posted once the page acknowledged the last (once per animation frame),
// so a slow page gets fewer, larger updates rather than a queue; only the
// update that ends the runs is posted at once, in flight or not.
//
// Messages in (each with `gen`, the page's count of world changes; updates
// carry the gen of the last one taken, so the page drops stale ones):
//   {kind: 'load', gen, runs: [{scenario, algorithm, params}], initial}   new runs (at step 0); `initial`: the page has
//                                                                   no shadow of them (remotesim.js, detached), so step 0
//                                                                   is posted at once, after each reset and edit too
//   {kind: 'reset', gen}                                            every run back to step 0
//   {kind: 'play', sps}  {kind: 'pace', sps}  {kind: 'pause'}       run at sps steps/s (Infinity: as fast as it can)
//   {kind: 'step'}                                                  one step of every run, then paused
//   {kind: 'call', run, method, args}                               an edit of one run (setStart, setGoal, setObstacles, setObstacle, moveObstacle)
//   {kind: 'push', run, to: [x, y]}                                 carry run's robot towards `to` (swept)
//   {kind: 'ack'}                                                   the page took the last update
//   {kind: 'field', id, box, cols, rows}                            the first run's sampleField (the heat map)
//   {kind: 'module', module}                                        first: the page's compiled core module to instantiate (wasm.js
//                                                                   `sharedModule`); without it the worker loads munav_bg.wasm itself
// Out: {kind: 'ready'}, {kind: 'update', gen, calls (edits taken since the load), runs: [...], steps: [...] (per run, since the last), ms (spent stepping since the last)},
// {kind: 'error', gen, message} (a message it could not take), {kind: 'field', id, field | message},
// {kind: 'refused', gen, what: 'load' | 'edit', message} (a load or an edit the module refused: the runs then take nothing but
// the next load, posting nothing, since the page's world is no longer theirs),
// {kind: 'fatal', message} (the module did not load: the worker takes nothing).

import init, * as munav from './pkg/munav.js';
import { updateOf, transfersOf } from './simupdate.js';

/** Real time (ms) stepped between two looks at the message queue. */
const SLICE_MS = 8;
/** Steps per wasm call. */
const CHUNK = 200;
/** Longest real-time gap (s) a paced run accounts for (as the page's runner). */
const MAX_GAP_S = 0.25;
/** An update left unacknowledged this long (ms): the page is not drawing (background tab); stop stepping until it is. */
const STALL_MS = 1000;

let mod = null;
let gen = 0;
/** @type {{sim: object, sentLen: number, sentStride: number, names: string[]}[]} */
let runs = [];
let playing = false;
let sps = Infinity;
let acc = 0;
let lastTick = 0;
let inFlight = false;
let postedAt = 0;
/** Steps of each run since the last update. */
let stepped = [];
let dirty = false;
/** Real time (ms) spent in the wasm steps since the last update. */
let busyMs = 0;
/** Whether step 0 is posted after a load, a reset or an edit (the page has no shadow: 'load' `initial`). */
let initial = false;
/** Edits taken since the last load (updates carry it: the page knows which of its edits they include). */
let calls = 0;
/** Whether a load or an edit was refused since the last load (everything but a load, an ack and a field is then dropped). */
let refused = false;
let scheduled = false;
let timer = 0;

const channel = new MessageChannel();
channel.port1.onmessage = () => {
  scheduled = false;
  loop();
};
/** Runs `loop` again after the queued messages (a zero-delay yield; setTimeout clamps to 4 ms). */
function schedule() {
  if (scheduled) return;
  scheduled = true;
  channel.port2.postMessage(0);
}

function freeRuns() {
  for (const r of runs) r.sim.free();
  runs = [];
}

function fresh() {
  stepped = runs.map(() => 0);
  for (const r of runs) {
    r.sentLen = 0;
    r.sentStride = 0;
  }
  acc = 0;
  dirty = true;
}

function allFinished() {
  return runs.length > 0 && runs.every((r) => r.sim.status() !== 'running');
}

function stepAll(n) {
  const t0 = performance.now();
  runs.forEach((r, k) => {
    stepped[k] += r.sim.step(n);
  });
  busyMs += performance.now() - t0;
  dirty = true;
}

function post() {
  const out = runs.map((r) => updateOf(r, mod));
  const transfer = out.flatMap(transfersOf);
  self.postMessage({ kind: 'update', gen, calls, runs: out, steps: stepped, ms: busyMs, playing }, transfer);
  stepped = runs.map(() => 0);
  busyMs = 0;
  inFlight = true;
  postedAt = performance.now();
  dirty = false;
}

function loop() {
  const now = performance.now();
  const stalled = inFlight && now - postedAt > STALL_MS;
  let ended = false;
  if (playing && runs.length && !stalled) {
    if (sps === Infinity) {
      while (performance.now() - now < SLICE_MS && !allFinished()) stepAll(CHUNK);
    } else {
      acc += Math.min((now - lastTick) / 1000, MAX_GAP_S) * sps;
      let n = Math.floor(acc);
      acc -= n;
      while (n > 0 && performance.now() - now < SLICE_MS && !allFinished()) {
        const k = Math.min(n, CHUNK);
        stepAll(k);
        n -= k;
      }
    }
    lastTick = now;
    if (allFinished()) {
      playing = false;
      ended = true;
    }
  }
  // The update that ends the runs goes at once, even with one in flight: the page shows the
  // outcome (and a run started again starts) a frame sooner, and the worker has nothing to step meanwhile.
  if (dirty && (!inFlight || ended)) post();
  // Stalled: no wake-up (it would spin doing nothing); the page's ack (take → loop) resumes the run.
  if (playing && !stalled) {
    // A paced run has nothing to do until time passes: wake at the next slice instead of spinning.
    if (sps === Infinity) schedule();
    else if (!timer) {
      timer = setTimeout(() => {
        timer = 0;
        loop();
      }, 4);
    }
  }
}

/** The page's world is not the runs' any more: say why, and take nothing but the next load. */
function refuse(err, what) {
  refused = true;
  playing = false;
  dirty = false;
  self.postMessage({ kind: 'refused', gen, what, message: String(err?.message ?? err) });
}

/** The first run's heat map (`sampleField`), its values sent as a transferred copy. */
function field(msg) {
  try {
    if (!runs.length || refused) throw new Error('no world to sample');
    const f = runs[0].sim.sampleField(msg.box, msg.cols, msg.rows);
    const values = new Float64Array(f.values);
    self.postMessage({ kind: 'field', id: msg.id, field: { ...f, values } }, [values.buffer]);
  } catch (err) {
    self.postMessage({ kind: 'field', id: msg.id, message: String(err?.message ?? err) });
  }
}

function handle(msg) {
  if (refused && msg.kind !== 'load' && msg.kind !== 'ack' && msg.kind !== 'field') return;
  switch (msg.kind) {
    case 'load': {
      freeRuns();
      gen = msg.gen;
      initial = Boolean(msg.initial);
      calls = 0;
      refused = false;
      playing = false;
      try {
        for (const r of msg.runs) {
          const sim = new munav.Simulation(r.scenario, r.algorithm, r.params);
          runs.push({ sim, names: Array.from(sim.channels()), sentLen: 0, sentStride: 0 });
        }
      } catch (err) {
        freeRuns();
        refuse(err, 'load');
        break;
      }
      fresh();
      break;
    }
    case 'reset':
      gen = msg.gen;
      for (const r of runs) r.sim.reset();
      playing = false;
      fresh();
      // Nothing to post: the page shows its shadows at step 0 until the first update of the new run
      // (posting one would only delay the first steps, and take the one slot an update has in flight).
      // Without shadows (`initial`) step 0 goes at once: it is the page's only answer.
      dirty = initial;
      break;
    case 'field':
      field(msg);
      break;
    case 'play':
    case 'pace':
      if (msg.kind === 'play') {
        playing = !allFinished();
        acc = 0;
      }
      sps = msg.sps;
      lastTick = performance.now();
      break;
    case 'pause':
      playing = false;
      dirty = true;
      break;
    case 'step':
      playing = false;
      if (!allFinished()) stepAll(1);
      dirty = true;
      break;
    case 'call':
      // An edit the page's shadow accepted (remotesim.js): the same call on the same run.
      // Without shadows this is where it is validated: a refusal leaves the runs as they were.
      calls += 1;
      try {
        runs[msg.run]?.sim[msg.method](...msg.args);
      } catch (err) {
        refuse(err, 'edit');
        break;
      }
      dirty = true;
      break;
    case 'push': {
      const r = runs[msg.run];
      if (r && r.sim.status() === 'running') {
        const st = r.sim.state();
        r.sim.pushRobot(msg.to[0] - st.x, msg.to[1] - st.y);
        dirty = true;
      }
      break;
    }
    case 'ack':
      inFlight = false;
      break;
    default:
      break;
  }
}

const pending = [];
/** Whether the module's instantiation has begun (at the first message). */
let started = false;

/**
 * Instantiates the module: from `module`, the page's compiled copy
 * (wasm.js `sharedModule`: nothing fetched or compiled here), else from
 * the file next to the glue; a copy that fails is fetched again.
 */
function start(module) {
  started = true;
  const ready = module ? init({ module_or_path: module }).catch(() => init()) : init();
  ready.then(
    () => {
      mod = munav;
      self.postMessage({ kind: 'ready' });
      for (const msg of pending.splice(0)) take(msg);
    },
    // Fatal: the page's side (remotesim.js) steps the runs on the page's thread instead.
    (err) => self.postMessage({ kind: 'fatal', message: `the worker could not load the module: ${String(err?.message ?? err)}` }),
  );
}

self.onmessage = (e) => {
  if (!started) {
    // The page's first message: its compiled module ({kind: 'module', module}), or, from a
    // page that has none, already one to take (the module is then loaded from its file).
    if (e.data?.kind === 'module') {
      start(e.data.module);
      return;
    }
    start(null);
  }
  if (e.data?.kind === 'module') return;
  if (!mod) {
    pending.push(e.data);
    return;
  }
  take(e.data);
};

function take(msg) {
  try {
    handle(msg);
  } catch (err) {
    self.postMessage({ kind: 'error', gen, message: String(err?.message ?? err) });
  }
  loop();
}
