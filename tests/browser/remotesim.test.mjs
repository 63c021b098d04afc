// Unit tests (under Node) of the page's side of the simulation worker:
// RemoteSim's mirror of the worker's recorder updates, and the run
// controller driving a worker (messages sent, steps counted, phases).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SimWorker, heavyCells, applyCall, DETACH_CELLS } from '../../www/remotesim.js';
import { updateOf } from '../../www/simupdate.js';
import { Runner, Phase } from '../../www/runner.js';

const mod = await import('../../www/pkg/node.js');

/**
 * The page's real SimWorker on a stand-in worker: what it posts is
 * recorded, and `feed` steps real Simulations and hands it the update
 * sim-worker.js would post (the same builder, simupdate.js). The acks are
 * counted in `worker.acks`, the rest in `posted`.
 */
class FakeHost extends SimWorker {
  constructor() {
    const posted = [];
    const worker = { acks: 0, terminated: false };
    worker.postMessage = (msg) => (msg.kind === 'ack' ? (worker.acks += 1) : posted.push(msg));
    worker.terminate = () => (worker.terminated = true);
    super(() => {}, {
      worker,
      // The acks go out at once (the page sends them at the next animation frame).
      frame: (f) => f(),
    });
    this.posted = posted;
  }

  /** Steps the Simulation of each run `workers[k]` ({sim, names, sentLen, sentStride}, as in sim-worker.js) n times and feeds the update. */
  feed(workers, n) {
    const steps = workers.map((w) => w.sim.step(n));
    this.take({ kind: 'update', gen: this.gen, calls: this.calls, runs: workers.map((w) => updateOf(w, mod)), steps, ms: 0 });
  }
}

/** A worker's run of `scenario` (sim-worker.js's bookkeeping). */
function workerRun(scenario, algorithm) {
  const sim = new mod.Simulation(scenario, algorithm);
  return { sim, names: Array.from(sim.channels()), sentLen: 0, sentStride: 0 };
}

test('the mirror holds what the Simulation recorded, across updates and the recorder halving its samples', () => {
  // A goal walled in: µNav runs its whole budget, past the recorder's
  // 20 000 samples, whatever its extensions make of the world.
  const scenario = {
    version: 1, start: [0, 0], goal: [10, 0], max_steps: 45000,
    obstacles: [{ type: 'wall', points: [[8, -2], [12, -2], [12, 2], [8, 2], [8, -2]], thickness: 0.2 }],
  };
  const host = new FakeHost();
  const shadow = new mod.Simulation(scenario, 'munav');
  const [remote] = host.load([{}], [shadow]);
  const worker = workerRun(scenario, 'munav');
  // Before any update the shadow (step 0) answers.
  assert.equal(remote.len(), 1);
  assert.equal(remote.state().x, scenario.start[0]);
  let halvings = 0;
  let stride = 1;
  while (worker.sim.status() === 'running') {
    host.feed([worker], 1777);
    if (worker.sim.stride() !== stride) {
      halvings += 1;
      stride = worker.sim.stride();
    }
    const len = worker.sim.len();
    assert.equal(remote.len(), len);
    assert.equal(remote.stride(), worker.sim.stride());
    const xy = new Float64Array(mod.memory().buffer, worker.sim.trajectoryPtr(), 2 * len);
    assert.deepEqual(remote.views(mod).xy, xy.slice());
    assert.deepEqual(remote.stepsView(mod), new Float64Array(mod.memory().buffer, worker.sim.stepsPtr(), len).slice());
    const u = Array.from(worker.sim.channels()).indexOf('UL');
    assert.deepEqual(remote.views(mod).channel(u), new Float64Array(mod.memory().buffer, worker.sim.channelPtr(u), len).slice());
  }
  assert.ok(halvings > 0, 'the run (45 k steps) halved its samples');
  assert.deepEqual(remote.outcome(), worker.sim.outcome());
  assert.equal(remote.status(), worker.sim.status());
  worker.sim.free();
  remote.free();
});

test('the runner with a worker: play, pause and step are sent; steps are counted from the updates; the phase follows', () => {
  const scenario = mod.preset('blocks', {});
  const phases = [];
  const runner = new Runner(mod, (r) => phases.push(r.phase));
  const host = new FakeHost();
  runner.useWorker(host);
  runner.load(scenario, ['munav', 'bug2-left'], undefined);
  assert.equal(runner.remote, true);
  const workers = ['munav', 'bug2-left'].map((a) => workerRun(scenario, a));
  runner.stepsPerSecond = Infinity;
  runner.play();
  assert.equal(runner.phase, Phase.RUNNING);
  assert.deepEqual(host.posted.at(-1), { kind: 'play', sps: Infinity });
  host.feed(workers, 100);
  assert.equal(runner.advance(1 / 60), 100, 'the first run stepped 100 times since the last frame');
  assert.equal(runner.totalSteps, 200);
  assert.equal(runner.advance(1 / 60), 0, 'nothing new');
  runner.stepsPerSecond = 500;
  runner.advance(1 / 60);
  assert.deepEqual(host.posted.at(-1), { kind: 'pace', sps: 500 });
  runner.pause();
  assert.deepEqual(host.posted.at(-1), { kind: 'pause' });
  runner.stepOnce();
  assert.deepEqual(host.posted.at(-1), { kind: 'step' });
  assert.equal(runner.phase, Phase.PAUSED);
  // The worker's update after the step: shown while paused; the last one finishes the runs.
  const before = phases.length;
  host.feed(workers, 1);
  assert.ok(phases.length > before, 'a paused page shows the update');
  while (workers.some((w) => w.sim.status() === 'running')) host.feed(workers, 5000);
  assert.equal(runner.phase, Phase.FINISHED);
  // An edit goes to the shadow (which validates) and then to the worker's run.
  assert.throws(() => runner.editWorld((sim) => sim.setGoal([Number.NaN, 0]), () => {}));
  assert.notEqual(host.posted.at(-1).kind, 'call', 'a refused edit is not sent');
  runner.editWorld((sim) => sim.setGoal([scenario.goal[0] - 0.5, scenario.goal[1]]), () => {});
  const calls = host.posted.filter((m) => m.kind === 'call');
  assert.equal(calls.length, 2, 'one call per run');
  assert.deepEqual(calls[0], { kind: 'call', run: 0, method: 'setGoal', args: [[scenario.goal[0] - 0.5, scenario.goal[1]]] });
  assert.equal(host.posted.at(-1).kind, 'reset');
  assert.equal(runner.phase, Phase.READY);
  assert.equal(runner.runs[0].sim.len(), 1, 'back at step 0 (the shadow answers)');
  for (const w of workers) w.sim.free();
  runner.freeRuns();
});

test('an update of an older world is dropped but acknowledged', () => {
  const scenario = mod.preset('blocks', {});
  const host = new FakeHost();
  const [remote] = host.load([{}], [new mod.Simulation(scenario, 'munav')]);
  const worker = workerRun(scenario, 'munav');
  host.feed([worker], 10);
  assert.equal(remote.len(), worker.sim.len());
  assert.equal(host.worker.acks, 1);
  host.reset();
  assert.equal(remote.mirror, null, 'a reset drops the mirror');
  const stale = { kind: 'update', gen: host.gen - 1, runs: [updateOf(worker, mod)], steps: [0], ms: 0 };
  host.take(stale);
  assert.equal(remote.mirror, null, 'the stale update is not taken');
  assert.equal(host.worker.acks, 2, 'but acknowledged (the worker posts the next one)');
  worker.sim.free();
  remote.free();
});

test("the worker's module did not load: the runner steps the current runs on the page's thread at once", () => {
  const scenario = mod.preset('blocks', {});
  const runner = new Runner(mod);
  const host = new FakeHost();
  runner.useWorker(host);
  runner.load(scenario, ['munav', 'bug2-left'], undefined);
  assert.equal(runner.remote, true);
  runner.stepsPerSecond = 1000;
  runner.play();
  assert.equal(runner.phase, Phase.RUNNING);
  const shadows = runner.runs.map((r) => r.sim.shadow);
  const errors = [];
  const log = console.error;
  console.error = (m) => errors.push(m);
  try {
    host.take({ kind: 'fatal', message: 'the worker could not load the module: 404' });
  } finally {
    console.error = log;
  }
  assert.deepEqual(errors, ['simulation worker: the worker could not load the module: 404']);
  assert.equal(host.failed, true);
  assert.equal(host.worker.terminated, true);
  assert.equal(runner.remote, false);
  // The first run's shadow (shared by both) is its Simulation; the other run gets one of its own, of its algorithm.
  assert.equal(shadows[0], shadows[1], 'the runs shared one shadow');
  assert.equal(runner.runs[0].sim, shadows[0], "the shadow is the first run's Simulation");
  assert.notEqual(runner.runs[1].sim, shadows[0]);
  assert.equal(runner.runs[1].sim.algorithm(), 'bug2-left');
  assert.equal(runner.phase, Phase.RUNNING, 'it plays on');
  const sent = host.posted.length;
  assert.equal(runner.advance(0.1), 100, "stepped on the page's thread");
  assert.equal(runner.runs[1].sim.len() > 1, true);
  assert.equal(host.posted.length, sent, 'nothing more to the worker');
  // The next world stays on the page's thread too.
  runner.load(scenario, ['munav'], undefined);
  assert.equal(runner.remote, false);
  runner.freeRuns();
});

/** The module with its Simulation constructor counting the Simulations made of a world with obstacles. */
function countingModule() {
  const made = { full: 0 };
  const Simulation = function Simulation(scenario, algorithm, params) {
    if (scenario.obstacles?.length) made.full += 1;
    return new mod.Simulation(scenario, algorithm, params);
  };
  return { mod: { ...mod, Simulation }, made };
}

/** What a run answers at step 0 (before any update from the worker). */
function stepZero(sim) {
  const views = sim.views ? sim.views(mod) : {
    xy: new Float64Array(mod.memory().buffer, sim.trajectoryPtr(), sim.trajectoryLen()),
    channel: (i) => new Float64Array(mod.memory().buffer, sim.channelPtr(i), sim.channelLen(i)),
  };
  const names = Array.from(sim.channels());
  return {
    algorithm: sim.algorithm(), len: sim.len(), status: sim.status(), outcome: sim.outcome(), state: sim.state(), names,
    xy: Array.from(views.xy), channels: names.map((_, i) => Array.from(views.channel(i))),
  };
}

test('runs stepped in the worker share one shadow: one Simulation of the world on the page, whatever the number of compared runs, each run answering its own step 0; an edit reaches the shadow once', () => {
  const all = ['munav', 'bug2-left', 'bug2-right', 'apf', 'munav-paper', 'bug1', 'distbug', 'tangent-bug', 'wall-left', 'wall-right'];
  const worlds = [
    mod.preset('blocks', {}),
    { ...mod.preset('rooms', {}), seed: 7, sensor: { ...mod.preset('rooms', {}).sensor, range_noise: 0.05, bearing_noise: 0.05, dropout: 0.1 } },
    // Ended at step 0: the start within the goal's tolerance.
    { version: 1, start: [1, 1], goal: [1.05, 1], obstacles: [{ type: 'circle', center: [3, 3], radius: 0.5 }] },
    // An obstacle in range at the start (the reading at step 0 has one).
    { version: 1, start: [1, 1], goal: [5, 1], obstacles: [{ type: 'circle', center: [1.6, 1.2], radius: 0.3 }] },
  ];
  const params = { ...mod.munavDefaults(), rho_max: 1.5 };
  for (const scenario of worlds) {
    const { mod: counted, made } = countingModule();
    const runner = new Runner(counted);
    const host = new FakeHost();
    runner.useWorker(host);
    runner.load(scenario, all, params);
    assert.equal(runner.remote, true);
    assert.equal(made.full, 1, `${all.length} runs, one Simulation of the world on the page`);
    const own = (a) => new mod.Simulation(scenario, a, a.startsWith('munav') ? params : undefined);
    for (const run of runner.runs) {
      const real = own(run.algorithm);
      assert.deepStrictEqual(stepZero(run.sim), stepZero(real), `${run.algorithm}: its step 0`);
      real.free();
    }
    // An edit: the shadow validates it once; every run's worker gets it.
    const shadow = runner.runs[0].sim.shadow;
    let validated = 0;
    const setGoal = shadow.setGoal.bind(shadow);
    shadow.setGoal = (xy) => {
      validated += 1;
      return setGoal(xy);
    };
    const sent = host.posted.length;
    assert.throws(() => runner.editWorld((sim) => sim.setGoal([Number.NaN, 0]), () => {}));
    assert.equal(host.posted.length, sent, 'a refused edit sends nothing');
    const goal = [scenario.goal[0] + 0.5, scenario.goal[1] + 0.25];
    runner.editWorld((sim) => sim.setGoal(goal), () => {});
    assert.equal(validated, 2, 'the refused edit and the accepted one, each validated once');
    assert.equal(host.posted.filter((m) => m.kind === 'call').length, all.length, 'one call per run');
    const edited = { ...scenario, goal };
    for (const run of runner.runs) {
      const real = new mod.Simulation(edited, run.algorithm, run.algorithm.startsWith('munav') ? params : undefined);
      assert.deepStrictEqual(stepZero(run.sim), stepZero(real), `${run.algorithm}: its step 0 after the edit`);
      real.free();
    }
    // Freed once, by the last run that goes.
    runner.freeRuns();
    assert.equal(shadow.__wbg_ptr, 0, 'the shadow is freed');
  }
  // Invalid µNav parameters are still refused at load, by any run that takes them (here not the first).
  const runner = new Runner(mod);
  runner.useWorker(new FakeHost());
  assert.throws(() => runner.load(mod.preset('blocks', {}), ['bug2-left', 'munav'], { ...mod.munavDefaults(), rho_max: -1 }), /rho_max/);
});

test('a detached world: no Simulation of it on the page; step 0 made from the scenario until the worker posts its own; edits to the page copy and every run; refusals, confirmations and the fallback', () => {
  const all = ['munav', 'bug2-left', 'apf', 'tangent-bug', 'wall-right'];
  const worlds = [
    mod.preset('blocks', {}),
    // Ended at step 0: the start within the goal's tolerance (the scenario's own, and the default).
    { version: 1, start: [1, 1], goal: [1.4, 1], goal_tolerance: 0.5, obstacles: [{ type: 'circle', center: [3, 3], radius: 0.5 }] },
    { version: 1, start: [1, 1], goal: [1.05, 1], obstacles: [{ type: 'circle', center: [3, 3], radius: 0.5 }] },
    // An obstacle in range at the start: the worker's step 0 has it, the made-up one not yet.
    { version: 1, start: [1, 1], goal: [5, 1], obstacles: [{ type: 'circle', center: [1.6, 1.2], radius: 0.3 }] },
  ];
  const params = { ...mod.munavDefaults(), rho_max: 1.5 };
  const own = (scenario, a) => new mod.Simulation(scenario, a, a.startsWith('munav') ? params : undefined);
  // The made-up step 0: nothing sensed yet; the heading and the goal bearing (robot frame) from JavaScript's
  // trigonometry, the core's own to within a few ulps.
  const round = (v) => Math.round(v * 1e12) / 1e12 + 0;
  const unsensed = (z) => ({
    ...z,
    state: { ...z.state, obstacle: null, heading: round(z.state.heading), goal_bearing: z.state.goal_bearing.map(round) },
    outcome: { ...z.outcome, min_clearance: Infinity },
  });
  const madeUp = (z) => ({ ...z, state: { ...z.state, heading: round(z.state.heading), goal_bearing: z.state.goal_bearing.map(round) } });
  for (const scenario of worlds) {
    const { mod: counted, made } = countingModule();
    const runner = new Runner(counted);
    const host = new FakeHost();
    runner.useWorker(host);
    runner.detachCells = 0;
    let confirmed = 0;
    let refused = null;
    runner.onConfirmed = () => (confirmed += 1);
    runner.onRefused = (message, what) => (refused = { message, what });
    runner.load(scenario, all, params);
    assert.equal(runner.detached, true);
    assert.equal(made.full, 0, 'no Simulation of the world on the page');
    assert.equal(host.posted.find((m) => m.kind === 'load').initial, true, 'the worker is asked for step 0 at once');
    for (const run of runner.runs) {
      const real = own(scenario, run.algorithm);
      assert.equal(run.sim.pending(), true);
      assert.deepStrictEqual(madeUp(stepZero(run.sim)), unsensed(stepZero(real)), `${run.algorithm}: its step 0 made from the scenario`);
      real.free();
    }
    // The worker's step 0 (its runs built): every answer is a Simulation's, and the world is confirmed.
    const workers = all.map((a) => {
      const sim = own(scenario, a);
      return { sim, names: Array.from(sim.channels()), sentLen: 0, sentStride: 0 };
    });
    host.feed(workers, 0);
    assert.equal(confirmed, 1);
    for (const [k, run] of runner.runs.entries()) {
      assert.equal(run.sim.pending(), false);
      assert.deepStrictEqual(stepZero(run.sim), stepZero(workers[k].sim), `${run.algorithm}: the worker's step 0`);
    }
    // An edit: the page's copy takes it once, every run's worker gets it; nothing is validated on the page.
    const goal = [scenario.goal[0] + 0.5, scenario.goal[1] + 0.25];
    runner.editWorld((sim) => sim.setGoal(goal), () => {});
    assert.equal(host.posted.filter((m) => m.kind === 'call').length, all.length, 'one call per run');
    const edited = { ...scenario, goal };
    for (const run of runner.runs) {
      assert.deepStrictEqual(run.sim.scenario().goal, goal);
      const real = own(edited, run.algorithm);
      assert.deepStrictEqual(madeUp(stepZero(run.sim)), unsensed(stepZero(real)), `${run.algorithm}: step 0 after the edit`);
      real.free();
    }
    // An update from before the worker took the calls confirms nothing; one after them does.
    host.take({ kind: 'update', gen: host.gen, calls: 0, runs: workers.map((w) => updateOf(w, mod)), steps: all.map(() => 0), ms: 0 });
    assert.equal(confirmed, 1);
    for (const w of workers) w.sim.setGoal(goal);
    host.feed(workers, 0);
    assert.equal(confirmed, 2);
    // A refusal reaches the owner; one of a world loaded again since is stale.
    host.take({ kind: 'refused', gen: host.gen, what: 'edit', message: 'goal: inside obstacle 0' });
    assert.deepStrictEqual(refused, { message: 'goal: inside obstacle 0', what: 'edit' });
    refused = null;
    host.take({ kind: 'refused', gen: host.loadGen - 1, what: 'load', message: 'old' });
    assert.equal(refused, null, 'a stale refusal is dropped');
    // The worker fails: every run gets a Simulation of the edited world on the page.
    host.take({ kind: 'fatal', message: 'gone' });
    assert.equal(runner.remote, false);
    assert.equal(runner.detached, false);
    assert.equal(made.full, all.length);
    for (const run of runner.runs) assert.deepStrictEqual(run.sim.scenario().goal, goal);
    runner.freeRuns();
    for (const w of workers) w.sim.free();
  }
});

test('which worlds are detached: their grids\' cells (or a very long obstacle list); the page copy follows every edit as a Simulation does', () => {
  const grid = (w, h) => ({ type: 'grid', origin: [0, 0], resolution: 0.1, width: w, height: h, cells: '' });
  assert.equal(heavyCells({ obstacles: [grid(512, 512), { type: 'rect', min: [0, 0], max: [1, 1] }] }), 512 * 512);
  assert.ok(heavyCells({ obstacles: [grid(512, 512)] }) >= DETACH_CELLS, 'a 512 × 512 map is detached');
  assert.ok(heavyCells({ obstacles: [grid(256, 256)] }) < DETACH_CELLS, 'a 256 × 256 map is not');
  assert.equal(heavyCells({ obstacles: [grid(-3, 5), null] }), 0);
  assert.ok(heavyCells({ obstacles: Array.from({ length: 5000 }, () => ({ type: 'circle', center: [0, 0], radius: 1 })) }) >= DETACH_CELLS);
  // applyCall against the module's setters, on a world with a moving obstacle (its waypoints move with it).
  const scenario = {
    version: 1, start: [0, 0], goal: [9, 0],
    obstacles: [
      { type: 'rect', min: [3, -1], max: [4, 1] },
      { type: 'circle', center: [6, 3], radius: 0.5, motion: { type: 'waypoints', points: [[6, 3], [6, 5]], speed: 0.2 } },
      { type: 'polygon', points: [[1, 3], [2, 3], [1.5, 4]] },
    ],
  };
  const sim = new mod.Simulation(scenario, 'munav');
  let copy = scenario;
  const calls = [
    ['setStart', [[0.5, 0.25]]], ['setGoal', [[8, 1]]], ['moveObstacle', [1, 0.5, -0.25]], ['moveObstacle', [2, -0.5, 0.5]],
    ['setObstacle', [0, { type: 'rect', min: [3, -2], max: [4.5, 1] }]], ['moveObstacle', [0, 0.25, 0]],
  ];
  for (const [method, args] of calls) {
    sim[method](...args);
    copy = applyCall(copy, method, args);
    const got = sim.scenario();
    assert.deepStrictEqual([copy.start, copy.goal], [got.start, got.goal], method);
    assert.deepStrictEqual(JSON.parse(JSON.stringify(copy.obstacles)), JSON.parse(JSON.stringify(got.obstacles)), method);
  }
  sim.setObstacles([]);
  assert.deepStrictEqual(applyCall(copy, 'setObstacles', [[]]).obstacles, sim.scenario().obstacles);
  sim.free();
});

test('a compiled module the worker cannot be sent (DataCloneError) leaves the worker to load its own: the SimWorker still starts', () => {
  const posted = [];
  const worker = {
    postMessage(msg) {
      if (msg.kind === 'module') throw new DOMException('could not be cloned', 'DataCloneError');
      posted.push(msg);
    },
    terminate() {},
  };
  const host = new SimWorker(() => {}, { worker, frame: (f) => f(), module: {} });
  assert.equal(host.failed, false);
  const [remote] = host.load([{}], [new mod.Simulation(mod.preset('blocks', {}), 'munav')]);
  assert.equal(posted[0].kind, 'load', "the worker's first message is the load: it then loads the module itself");
  remote.free();
});
