// The page's side of the simulation worker (sim-worker.js): `SimWorker`
// talks to the worker, `RemoteSim` stands in for a wasm Simulation in the
// runner's runs, so the renderer, plots, readouts and replay read it as
// they read a Simulation.
//
// A RemoteSim keeps a *shadow*: a Simulation of the same world on the
// page's thread that is never stepped. Edits go to the shadow first (it
// validates: a refusal throws at once, as with a Simulation, and nothing is
// sent), then to the worker; the world's queries (channels, scenario,
// sampleField, motionPaths, obstacleAt, goalAt) are the
// shadow's. What stepping changes (the recorder's samples, state(),
// outcome(), status, time, the obstacles moved live) is mirrored from the
// worker's updates into growable arrays; until the first update after a
// reset or an edit the shadow answers (it is at step 0, as the worker's run
// is). `views()` / `stepsView()` are the mirror's `Float64Array`s (render.js
// `simViews` and replay.js `stepsOf` use them for a RemoteSim).
//
// The runner uses a worker only for worlds where nothing moves by itself
// (no motion, no events): the shadow at step 0 answers replay's
// obstacleAt / goalAt, which in such a world are the world itself
// (`isDynamicScenario` false, geometry.js).
//
// A *detached* run has no shadow: the world is too large to build on the
// page's thread (`heavyCells`: a 2048 × 2048 map costs about half a second
// per build, and every edit is a build). Its world is the page's copy of
// the scenario, edited as the calls go (`applyCall`); the worker builds the
// runs and validates each edit, and posts step 0 at once after a load, a
// reset or an edit (until it comes, step 0 is made from the scenario:
// `stepZero`). A refusal comes back asynchronously (`onRefused`: the page
// puts back the last world the worker confirmed, `onConfirmed`), and the
// heat map is sampled by the worker (`requestField`).

import { sharedModule } from './wasm.js';
import { translateObstacle } from './geometry.js';

/**
 * Cells of a world's grids above which its runs stepped in the worker are
 * detached (no Simulation of it on the page's thread): a 256 × 256 map
 * builds in 15–30 ms, a 512 × 512 in 30–120 ms, a 2048 × 2048 in 0.4–0.7 s
 * (headless Chromium, 2-core VM, unloaded).
 */
export const DETACH_CELLS = 1 << 17;
/** Obstacles (of any kind) from which a world is detached whatever its grids. */
export const DETACH_OBSTACLES = 4000;

/**
 * The size of `scenario`'s world for `DETACH_CELLS`: its grids' cells, with
 * `DETACH_OBSTACLES` or more obstacles counting as `DETACH_CELLS`.
 */
export function heavyCells(scenario) {
  const obstacles = Array.isArray(scenario?.obstacles) ? scenario.obstacles : [];
  if (obstacles.length >= DETACH_OBSTACLES) return DETACH_CELLS;
  let cells = 0;
  for (const ob of obstacles) {
    if (ob?.type === 'grid') {
      const w = Number(ob.width);
      const h = Number(ob.height);
      if (w > 0 && h > 0) cells += w * h;
    }
  }
  return cells;
}

/**
 * The scenario after the edit `method(...args)` of a Simulation (the page's
 * copy of a detached run's world; the worker's run validates the same call).
 */
export function applyCall(scenario, method, args) {
  const obstacles = scenario.obstacles ?? [];
  switch (method) {
    case 'setStart':
      return { ...scenario, start: [...args[0]] };
    case 'setGoal':
      return { ...scenario, goal: [...args[0]] };
    case 'setObstacles':
      return { ...scenario, obstacles: args[0] };
    case 'setObstacle':
      return { ...scenario, obstacles: obstacles.map((o, k) => (k === args[0] ? args[1] : o)) };
    case 'moveObstacle':
      return { ...scenario, obstacles: obstacles.map((o, k) => (k === args[0] && o ? translateObstacle(o, args[1], args[2]) : o)) };
    default:
      return scenario;
  }
}

/** A growable Float64Array with `n` values in use. */
class Column {
  constructor(width = 1) {
    this.width = width;
    this.data = new Float64Array(1024 * width);
    this.n = 0;
  }

  /** Keeps samples [0, from) and writes `values` (samples from `from` on) after them. */
  put(from, values) {
    const at = from * this.width;
    const need = at + values.length;
    if (need > this.data.length) {
      let cap = this.data.length;
      while (cap < need) cap *= 2;
      const grown = new Float64Array(cap);
      grown.set(this.data.subarray(0, at));
      this.data = grown;
    }
    this.data.set(values, at);
    this.n = need;
  }

  view() {
    return this.data.subarray(0, this.n);
  }
}

export class SimWorker {
  /**
   * @param {(host: SimWorker) => void} onData called after each update taken (and after an error)
   * @param {{worker?: object, frame?: (f: () => void) => void}} [opts] the worker (by default a new
   *   sim-worker.js), the frame scheduler of the acks (by default requestAnimationFrame) and the
   *   compiled core module sent to the worker (by default the page's, wasm.js `sharedModule`;
   *   null: the worker loads its own); the Node tests pass stand-ins
   */
  constructor(onData = () => {}, { worker, frame, module = sharedModule() } = {}) {
    this.onData = onData;
    this.worker = worker ?? new Worker(new URL('./sim-worker.js', import.meta.url), { type: 'module' });
    // The page's compiled module, so the worker neither fetches nor compiles its own (wasm.js);
    // where it cannot be sent (a DataCloneError), the worker's first message is another and it loads its own.
    if (module) {
      try {
        this.worker.postMessage({ kind: 'module', module });
      } catch {
        // The worker loads the file itself.
      }
    }
    this.frame = frame ?? ((f) => requestAnimationFrame(f));
    /** Counts world changes (load, reset, edit): updates of an older one are dropped. */
    this.gen = 0;
    /** @type {RemoteSim[]} */
    this.sims = [];
    /** Steps of each run taken from updates since `takeSteps` last read them. */
    this.pendingSteps = [];
    /** Real time (ms) the worker spent stepping, from the updates since `takeStepMs` last read it. */
    this.pendingMs = 0;
    /** Whether the worker failed: it died, or its module did not load (the runner then steps on the page's thread, the current runs too). */
    this.failed = false;
    /** Whether the worker has its module (its 'ready' came). */
    this.ready = false;
    this.error = '';
    this.ackQueued = false;
    /** Whether the current runs are detached (no shadow: the worker validates, see the file's note). */
    this.detached = false;
    /** The gen of the last load (a refusal from before it is stale). */
    this.loadGen = 0;
    /** Edits (`call`) posted since the last load: an update that counted as many confirms them. */
    this.calls = 0;
    /** Called when the worker refused a detached world or one of its edits (with its one line, and 'load' or 'edit'): the page puts back the last world confirmed. */
    this.onRefused = () => {};
    /** Called when an update confirmed every load and edit posted so far (detached runs). */
    this.onConfirmed = () => {};
    /** Heat-map requests in flight: id → {resolve, reject}. */
    this.fields = new Map();
    this.fieldId = 0;
    this.worker.onmessage = (e) => this.take(e.data);
    this.worker.onerror = (e) => {
      this.failed = true;
      this.error = e.message || 'the simulation worker failed';
      this.dropFields();
      this.onData(this);
    };
  }

  /** The heat-map requests in flight fail (the worker failed). */
  dropFields() {
    for (const f of this.fields.values()) f.reject(new Error(this.error || 'the simulation worker failed'));
    this.fields.clear();
  }

  /**
   * The first run's `sampleField(box, cols, rows)`, sampled in the worker:
   * a promise of the field (as a Simulation returns it), rejected with the
   * worker's refusal (or when it failed).
   */
  requestField(box, cols, rows) {
    if (this.failed) return Promise.reject(new Error(this.error || 'the simulation worker failed'));
    const id = ++this.fieldId;
    return new Promise((resolve, reject) => {
      this.fields.set(id, { resolve, reject });
      this.post({ kind: 'field', id, box, cols, rows });
    });
  }

  post(msg) {
    this.worker.postMessage(msg);
  }

  /**
   * New runs: `specs` [{scenario, algorithm, params}], each with its shadow
   * Simulation `shadows[k]`, or, where there is none, sharing the first
   * (`names[k]`: that run's channel names; see RemoteSim).
   */
  load(specs, shadows, names = [], { detached = null } = {}) {
    this.gen += 1;
    this.loadGen = this.gen;
    this.calls = 0;
    this.detached = Boolean(detached) && specs.length > 0;
    // Detached (`{resolved}`: the scenario's defaults, from a probe): no shadow, the page's copy of the world.
    // Fewer shadows than runs: every run shares the first.
    const world = this.detached
      ? { sim: null, scenario: specs[0].scenario, resolved: detached.resolved ?? {}, applied: 0, refs: 0 }
      : shadows.length < specs.length
        ? { sim: shadows[0], applied: 0, refs: 0 }
        : null;
    this.sims = specs.map((spec, k) => new RemoteSim(this, k, world ?? shadows[k], { algorithm: spec.algorithm, params: spec.params, names: names[k] }));
    this.pendingSteps = specs.map(() => 0);
    // A detached load asks for step 0 at once (and after each reset): the page has no shadow to answer it.
    this.post({ kind: 'load', gen: this.gen, runs: specs, initial: this.detached });
    return this.sims;
  }

  /** Every run back to step 0 (after `edit`s, or a reset); the mirrors are dropped until the worker's first update. */
  reset() {
    this.gen += 1;
    for (const s of this.sims) s.dropMirror();
    this.pendingSteps = this.sims.map(() => 0);
    this.post({ kind: 'reset', gen: this.gen });
  }

  /** Steps of each run since the last call (the runner counts them per frame). */
  takeSteps() {
    const s = this.pendingSteps;
    this.pendingSteps = this.sims.map(() => 0);
    return s;
  }

  /** Real time (ms) the worker spent stepping since the last call. */
  takeStepMs() {
    const ms = this.pendingMs;
    this.pendingMs = 0;
    return ms;
  }

  take(msg) {
    if (msg.kind === 'ready') {
      this.ready = true;
      return;
    }
    if (msg.kind === 'fatal') {
      // The worker's module did not load: it will take nothing, so it goes.
      console.error(`simulation worker: ${msg.message}`);
      this.failed = true;
      this.error = msg.message;
      this.worker.terminate();
      this.dropFields();
      this.onData(this);
      return;
    }
    if (msg.kind === 'error') {
      console.error(`simulation worker: ${msg.message}`);
      this.error = msg.message;
      this.onData(this);
      return;
    }
    if (msg.kind === 'field') {
      const f = this.fields.get(msg.id);
      this.fields.delete(msg.id);
      if (f && msg.field) f.resolve(msg.field);
      else f?.reject(new Error(msg.message ?? 'the heat map could not be sampled'));
      return;
    }
    if (msg.kind === 'refused') {
      // A load or an edit of a detached world the worker refused (the page validated nothing);
      // of a world with a shadow (which accepted it) it cannot happen, but is shown the same way.
      // One of an older world (loaded again since) is stale.
      if (msg.gen < this.loadGen) return;
      this.onRefused(msg.message, msg.what);
      return;
    }
    if (msg.kind !== 'update') return;
    // The next update is posted once this one was taken, at most one per animation frame.
    if (!this.ackQueued) {
      this.ackQueued = true;
      this.frame(() => {
        this.ackQueued = false;
        this.post({ kind: 'ack' });
      });
    }
    if (msg.gen !== this.gen || msg.runs.length !== this.sims.length) return;
    msg.runs.forEach((u, k) => {
      this.sims[k].apply(u);
      this.pendingSteps[k] = (this.pendingSteps[k] ?? 0) + msg.steps[k];
    });
    this.pendingMs += msg.ms ?? 0;
    // Every load and edit posted so far was taken: the page's world is the worker's.
    if (this.detached && msg.calls === this.calls) this.onConfirmed();
    this.onData(this);
  }

  terminate() {
    this.worker.terminate();
  }
}

/**
 * A Simulation stepped in the worker, read from its mirror (see the file's
 * note). Its shadow is its own Simulation, or one it shares with the other
 * runs of the world (`SimWorker.load` without one for it: a large map is
 * built once on the page's thread, not once per compared algorithm). A run
 * sharing a shadow of another algorithm answers, until the worker's first
 * update, what a Simulation of its own answers at step 0 — the robot at the
 * start facing the goal with the same reading and outcome (neither depends
 * on the algorithm before its first step), its own channels, all NaN (a
 * Simulation's telemetry before its first step) — and sends an edit to the
 * shared shadow only once for all the runs (each run's edits are counted;
 * the shadow takes the first run's call of each, and a refusal, which can
 * only come from that call, leaves every count as it was).
 *
 * A detached run (`world.sim` null) has no shadow: its world is the page's
 * copy of the scenario (edited by `applyCall` once for all the runs, as a
 * shared shadow is), its step 0 until the worker's first update is made
 * from it (`stepZero`), and its heat map is the worker's (`requestField`).
 */
export class RemoteSim {
  /**
   * @param {SimWorker} host
   * @param {number} k the run's index in the worker
   * @param {object} shadow its own Simulation, or the shared `{sim, applied, refs}` (`sim` null:
   *   detached, with `{scenario, resolved}`: the page's copy of the world and its defaults)
   * @param {{algorithm?: string, params?: object, names?: string[]}} [spec] the run's algorithm,
   *   µNav parameters and channel names (needed with a shared shadow or none)
   */
  constructor(host, k, shadow, spec = {}) {
    this.host = host;
    this.k = k;
    const shared = shadow && typeof shadow === 'object' && 'applied' in shadow && 'refs' in shadow;
    /** The world shared with other runs (`{sim, applied, refs}`), or a world of its own. */
    this.world = shared ? shadow : { sim: shadow, applied: 0, refs: 0 };
    this.world.refs += 1;
    this.shadow = this.world.sim;
    /** Whether the run has no shadow (the worker validates its edits; see the file's note). */
    this.detached = !this.shadow;
    this.spec = spec;
    /** Edits this run sent (`call`). */
    this.calls = this.world.applied;
    /** What the worker last posted: null until the first update after a reset. */
    this.mirror = null;
    /** The mirror dropped at the last reset: its arrays are filled again by the next run (no regrowing them). */
    this.spare = null;
    this.names = spec.names ? Array.from(spec.names) : Array.from(this.shadow.channels());
    this.algorithmName = spec.algorithm ?? this.shadow.algorithm();
    /** Whether the shadow is of another algorithm (its step-0 answers are then made for this run's channels). */
    this.borrowed = !this.detached && this.algorithmName !== this.shadow.algorithm();
    if (this.detached) this.mirror = this.stepZero();
  }

  /**
   * A detached run's step 0, made from its world (what `Simulation.restart`
   * sets): the robot at the start facing the goal, reached when the start
   * is within the goal tolerance (`max_steps` is at least 1), every
   * channel NaN, nothing sensed yet (no obstacle, the least clearance
   * Infinity: the worker's first update says what is in range). `synthetic` until that update replaces it.
   */
  stepZero() {
    const sc = this.world.scenario;
    const r = this.world.resolved ?? {};
    const [sx, sy] = sc.start;
    const [gx, gy] = sc.goal;
    const d = Math.hypot(gx - sx, gy - sy);
    const tolerance = Number(sc.goal_tolerance ?? r.goal_tolerance ?? 0);
    const status = d <= tolerance ? 'reached' : 'running';
    const m = this.spare ?? { steps: new Column(), xy: new Column(2), channels: this.names.map(() => new Column()) };
    this.spare = null;
    m.steps.put(0, [0]);
    m.xy.put(0, [sx, sy]);
    for (const c of m.channels) c.put(0, [NaN]);
    const telemetry = Object.fromEntries(this.names.map((n) => [n, NaN]));
    m.synthetic = true;
    m.len = 1;
    m.stride = 1;
    m.status = status;
    m.time = 0;
    m.dynamic = null;
    m.outcome = { status, reached: status === 'reached', steps: 0, path_length: 0, time: 0, contacts: 0, obstacle_contacts: 0, min_clearance: Infinity };
    m.state = {
      step: 0, x: sx, y: sy, heading: d > 0 ? Math.atan2(gy - sy, gx - sx) : 0, status,
      mode: this.names.includes('mode') ? NaN : null, goal_bearing: [1, 0], obstacle: null, telemetry, time: 0, goal: [gx, gy],
    };
    return m;
  }

  /** Whether the worker has not yet posted this run's step 0 (a detached run's world is still being built there). */
  pending() {
    return Boolean(this.mirror?.synthetic);
  }

  /** Back to step 0: the shadow answers until the worker's first update (a detached run: its made-up step 0). */
  dropMirror() {
    if (this.mirror && !this.mirror.synthetic) this.spare = this.mirror;
    this.mirror = null;
    if (this.detached) this.mirror = this.stepZero();
  }

  apply(u) {
    let m = this.mirror;
    if (!m || m.synthetic) {
      m = m?.synthetic ? m : this.spare ?? { steps: new Column(), xy: new Column(2), channels: this.names.map(() => new Column()) };
      m.synthetic = false;
      this.spare = null;
      this.mirror = m;
    }
    m.steps.put(u.from, u.steps);
    m.xy.put(u.from, u.xy);
    u.channels.forEach((c, i) => m.channels[i].put(u.from, c));
    m.len = u.len;
    m.stride = u.stride;
    m.state = u.state;
    m.outcome = u.outcome;
    m.status = u.status;
    m.time = u.time;
    m.dynamic = u.dynamic;
  }

  // ---- mirrored: what stepping changes ----
  len() {
    return this.mirror ? this.mirror.len : this.shadow.len();
  }

  stride() {
    return this.mirror ? this.mirror.stride : this.shadow.stride();
  }

  status() {
    return this.mirror ? this.mirror.status : this.shadow.status();
  }

  outcome() {
    return this.mirror ? this.mirror.outcome : this.shadow.outcome();
  }

  state() {
    if (this.mirror) return this.mirror.state;
    const st = this.shadow.state();
    if (!this.borrowed) return st;
    // Step 0 of this run's algorithm: the same pose, reading and time; its own channels, not yet computed.
    const telemetry = Object.fromEntries(this.names.map((n) => [n, NaN]));
    return { ...st, mode: this.names.includes('mode') ? NaN : null, telemetry };
  }

  time() {
    return this.mirror ? this.mirror.time : this.shadow.time();
  }

  isEmpty() {
    return this.len() === 0;
  }

  /** The recorded trajectory and channels ({xy, channel(i)}), as render.js `simViews` gives them for a Simulation. */
  views(mod) {
    const m = this.mirror;
    if (!m) {
      const buf = mod.memory().buffer;
      const s = this.shadow;
      const xy = new Float64Array(buf, s.trajectoryPtr(), s.trajectoryLen());
      // Another algorithm's shadow: this run's channels at step 0 are NaN, one per sample.
      if (this.borrowed) return { xy, channel: () => new Float64Array(s.len()).fill(NaN) };
      return { xy, channel: (i) => new Float64Array(buf, s.channelPtr(i), s.channelLen(i)) };
    }
    return { xy: m.xy.view(), channel: (i) => m.channels[i].view() };
  }

  /** The recorded step of each sample. */
  stepsView(mod) {
    if (!this.mirror) return new Float64Array(mod.memory().buffer, this.shadow.stepsPtr(), this.shadow.stepsLen());
    return this.mirror.steps.view();
  }

  dynamicObstacles() {
    if (!this.mirror) return this.shadow.dynamicObstacles();
    return Uint32Array.from(this.mirror.dynamic?.idx ?? []);
  }

  /** Obstacle `i` of the world as the scenario has it (a detached run's), or null past the end. */
  worldObstacle(i) {
    return this.world.scenario.obstacles?.[i] ?? null;
  }

  obstacleNow(i) {
    const d = this.mirror?.dynamic;
    const k = d ? d.idx.indexOf(i) : -1;
    if (k >= 0) return d.now[k];
    return this.detached ? this.worldObstacle(i) : this.shadow.obstacleNow(i);
  }

  obstaclesNow() {
    const all = this.detached ? (this.world.scenario.obstacles ?? []).slice() : this.shadow.obstaclesNow();
    const d = this.mirror?.dynamic;
    if (d) d.idx.forEach((i, k) => (all[i] = d.now[k]));
    return all;
  }

  // ---- the world: the shadow's (a detached run's: the page's copy) ----
  channels() {
    return this.names.slice();
  }

  algorithm() {
    return this.algorithmName;
  }

  scenario() {
    if (this.detached) return { ...this.world.resolved, ...this.world.scenario };
    return this.shadow.scenario();
  }

  sampleField(box, cols, rows) {
    if (this.detached) throw new Error('the heat map of a detached world is sampled in the worker (requestField)');
    return this.withUl(this.shadow.sampleField(box, cols, rows));
  }

  /** The field with the level followed now (the run's UL; the shadow stays at step 0). */
  withUl(f) {
    const ul = Number(this.state()?.telemetry?.UL);
    return ul > 0 ? { ...f, ul } : f;
  }

  /** `sampleField` of the first run's world in the worker (a promise; see `SimWorker.requestField`). */
  requestField(box, cols, rows) {
    return this.host.requestField(box, cols, rows).then((f) => this.withUl(f));
  }

  motionPaths() {
    // A static world (the worker steps no other): nothing moves; an obstacle given a motion while the run plays draws no path.
    if (this.detached) return (this.world.scenario.obstacles ?? []).map(() => null);
    return this.shadow.motionPaths();
  }

  obstacleAt(i, step) {
    // The world is static: as the mirror has it (live edits included).
    if (this.detached) return this.obstacleNow(i);
    return this.shadow.obstacleAt(i, step);
  }

  obstaclesAt(step) {
    if (this.detached) return this.obstaclesNow();
    return this.shadow.obstaclesAt(step);
  }

  goalAt(step) {
    if (this.detached) return [...this.world.scenario.goal];
    return this.shadow.goalAt(step);
  }

  // ---- edits: the shadow validates, then the worker ----
  /**
   * Calls `method` on the shadow (which throws on a refusal) and then on the
   * worker's run; a shared shadow that took this edit from another run's
   * call already is not called again. A detached run's world takes the edit
   * (`applyCall`, once for all the runs) and the worker validates it: a
   * refusal comes later (`SimWorker.onRefused`).
   */
  call(method, ...args) {
    const n = this.calls + 1;
    let r;
    if (n > this.world.applied) {
      if (this.detached) this.world.scenario = applyCall(this.world.scenario, method, args);
      else r = this.shadow[method](...args);
      this.world.applied = n;
    }
    this.calls = n;
    this.host.calls += 1;
    this.host.post({ kind: 'call', run: this.k, method, args });
    return r;
  }

  setStart(xy) {
    return this.call('setStart', xy);
  }

  setGoal(xy) {
    return this.call('setGoal', xy);
  }

  setObstacles(obstacles) {
    return this.call('setObstacles', obstacles);
  }

  setObstacle(i, ob) {
    return this.call('setObstacle', i, ob);
  }

  moveObstacle(i, dx, dy) {
    return this.call('moveObstacle', i, dx, dy);
  }

  /** Carries the robot by (dx, dy) from where the page last saw it: the worker pushes it to that point from where it is by then. */
  pushRobot(dx, dy) {
    const st = this.state();
    this.host.post({ kind: 'push', run: this.k, to: [st.x + dx, st.y + dy] });
  }

  reset() {
    this.shadow?.reset();
  }

  /** Frees the shadow (a shared one when its last run goes). */
  free() {
    this.world.refs -= 1;
    if (this.world.refs <= 0 && this.shadow) {
      this.shadow.free();
      this.world.sim = null;
    }
  }

  /**
   * A Simulation of this run's world on the page's thread (the worker
   * failed): its own shadow (the shared one is its first run's, of that
   * run's algorithm and parameters), or, for a run that shared another's or
   * is detached, a new Simulation of the world (edits included) for its
   * algorithm (which throws if the world is one the worker had not yet
   * confirmed and the module refuses). Call on the first run first.
   */
  takeShadow(mod) {
    this.world.refs -= 1;
    if (!this.detached && !this.borrowed && !this.world.taken) {
      this.world.taken = true;
      return this.shadow;
    }
    const mu = this.algorithmName === 'munav' || this.algorithmName === 'munav-paper';
    const scenario = this.detached ? this.world.scenario : this.shadow.scenario();
    return new mod.Simulation(scenario, this.algorithmName, mu ? this.spec.params : undefined);
  }
}
