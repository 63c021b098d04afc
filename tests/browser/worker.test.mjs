// The simulation worker (www/sim-worker.js, www/remotesim.js; the page's
// default, `?worker=0` steps on the page's thread): the same runs as there
// (the same wasm module, so the same outcomes to the last digit), with
// pause, step, reset, edits,
// compare mode and the recorder's views (plots, trail, replay) working as
// they do without it; a world whose obstacles move stays on the page's thread.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, demoReady, shot, choosePreset, fullSpeed, runToEnd, canvasPoint, toPage, workerDrained, frames, clearWay } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const status = '[data-testid="status"]';
const world = '[data-testid="world"]';

/** Every run's outcome, the recorded sample count and the last recorded point, from the page. */
function outcomes(page) {
  return page.evaluate(() => {
    const app = window.munavBench;
    return {
      remote: app.runner.remote,
      runs: app.runner.runs.map((r) => {
        const xy = app.runner.runs.length && (r.sim.views ? r.sim.views(app.mod).xy : null);
        return {
          algorithm: r.algorithm,
          outcome: r.sim.outcome(),
          len: r.sim.len(),
          stride: r.sim.stride(),
          last: xy ? [xy[xy.length - 2], xy[xy.length - 1]] : null,
        };
      }),
    };
  });
}

async function runOn(worker, setupPage) {
  const { page, context, errors } = await openPage(env, `index.html?bench&worker=${worker ? 1 : 0}`);
  await demoReady(page);
  await setupPage(page);
  await fullSpeed(page);
  await runToEnd(page, 120000);
  const out = await outcomes(page);
  return { page, context, errors, out };
}

test('a run stepped in the worker ends exactly as on the page thread (single and compare mode)', async () => {
  for (const [name, compare] of [['spirals', false], ['blocks', true]]) {
    const prepare = async (page) => {
      await choosePreset(page, name);
      if (compare) await page.check('[data-testid="compare"]');
    };
    const local = await runOn(false, prepare);
    assert.equal(local.out.remote, false);
    await local.context.close();
    const remote = await runOn(true, prepare);
    assert.equal(remote.out.remote, true, 'the runs were stepped in the worker');
    for (const [k, r] of remote.out.runs.entries()) {
      const l = local.out.runs[k];
      assert.equal(r.algorithm, l.algorithm);
      assert.deepEqual(r.outcome, l.outcome, `${name} ${r.algorithm}: the same outcome`);
      assert.equal(r.len, l.len, `${name} ${r.algorithm}: the same samples`);
      assert.equal(r.stride, l.stride);
    }
    // The mirror's last recorded point is the robot's final position.
    const st = await remote.page.evaluate(() => window.munavBench.runner.runs.map((r) => [r.sim.state().x, r.sim.state().y]));
    remote.out.runs.forEach((r, k) => assert.deepEqual(r.last, st[k]));
    // Plots and readouts were fed from the mirror.
    assert.ok((await remote.page.locator('[data-testid="plots"] canvas').count()) >= 2, 'uPlot charts');
    assert.equal(Number(await remote.page.getAttribute(status, 'data-steps')), remote.out.runs[0].outcome.steps);
    await shot(remote.page, `worker-${name}${compare ? '-compare' : ''}-finished`);
    assert.deepEqual(remote.errors, []);
    assert.deepEqual(local.errors, []);
    await remote.context.close();
  }
});

test('pause, step, reset and an edit with the worker', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1');
  await demoReady(page);
  await choosePreset(page, 'spirals');
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 20);
  await page.click('[data-testid="pause"]');
  await page.waitForSelector(`${status}[data-phase="paused"]`);
  // The worker's last update arrives after the pause: once it is in (and shown), the count holds still.
  await workerDrained(page);
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) === window.munavBench.runner.runs[0].sim.outcome().steps);
  const paused = Number(await page.getAttribute(status, 'data-steps'));
  await page.waitForTimeout(300);
  assert.equal(Number(await page.getAttribute(status, 'data-steps')), paused, 'paused: no more steps');
  await page.click('[data-testid="step"]');
  await page.waitForFunction((n) => Number(document.querySelector('[data-testid="status"]').dataset.steps) === n + 1, paused);
  const robot = await page.getAttribute(world, 'data-robot');
  await page.click('[data-testid="reset"]');
  await page.waitForSelector(`${status}[data-phase="ready"]`);
  assert.equal(Number(await page.getAttribute(status, 'data-steps')), 0);
  assert.notEqual(await page.getAttribute(world, 'data-robot'), robot, 'the robot is back at the start');

  // An edit (drag the goal, pointer events) while ready: the worker's runs take it.
  const g = await canvasPoint(page, 'goal-px');
  const [gx, gy] = await toPage(page, g);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx - 30, gy + 20, { steps: 6 });
  await page.mouse.up();
  const goal = (await page.getAttribute(world, 'data-goal')).split(',').map(Number);
  await fullSpeed(page);
  await runToEnd(page, 120000);
  const out = await page.evaluate(() => ({ remote: window.munavBench.runner.remote, goal: window.munavBench.runner.runs[0].sim.scenario().goal }));
  assert.equal(out.remote, true);
  assert.deepEqual(out.goal.map((v) => v.toFixed(2)), goal.map((v) => v.toFixed(2)), 'the moved goal');
  // The local Simulation of the edited world gives the same outcome.
  const same = await page.evaluate(() => {
    const app = window.munavBench;
    const sim = new app.mod.Simulation(app.state.scenario, 'munav', app.state.params);
    while (sim.status() === 'running') sim.step(5000);
    const o = sim.outcome();
    sim.free();
    return JSON.stringify(o) === JSON.stringify(app.runner.runs[0].sim.outcome());
  });
  assert.ok(same, 'the edited world runs as on the page thread');
  // Replay reads the mirror: scrubbing the timeline moves the robot.
  const end = await page.getAttribute(world, 'data-robot');
  const timeline = page.locator('[data-testid="timeline"]');
  await timeline.fill('10');
  await timeline.dispatchEvent('input');
  await page.waitForFunction((r) => document.querySelector('[data-testid="world"]').dataset.robot !== r, end);
  // Sample 10 of the mirror is where the page thread's Simulation is at that sample's step.
  const at10 = await page.evaluate(() => {
    const app = window.munavBench;
    const sim = new app.mod.Simulation(app.state.scenario, 'munav', app.state.params);
    sim.step(app.runner.runs[0].sim.stepsView(app.mod)[10]);
    const st = sim.state();
    sim.free();
    return `${st.x.toFixed(3)},${st.y.toFixed(3)}`;
  });
  assert.equal(await page.getAttribute(world, 'data-robot'), at10, 'the replayed robot at sample 10');
  await shot(page, 'worker-replay');
  assert.deepEqual(errors, []);
  await context.close();
});

test('live world edits with the worker: an obstacle dragged and the robot Shift-dragged while the run plays', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1');
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.locator('[data-testid="speed"]').fill('17'); // 50 steps/s
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 20);
  assert.equal(await page.evaluate(() => window.munavBench.runner.remote), true);
  // From here on 1 step/s: each command of this test may take seconds on a loaded machine, and at
  // 50 steps/s the run could reach the goal before the Shift-drag below (dynamic.test's did at load 47).
  await page.locator('[data-testid="speed"]').fill('0');
  // World (m) → page px, and the obstacle farthest from the robot (a rectangle).
  const geo = await page.evaluate(() => {
    const app = window.munavBench;
    const st = app.runner.runs[0].sim.state();
    const obs = app.state.scenario.obstacles.map((ob, i) => [i, ob]).filter(([, ob]) => ob.type === 'rect');
    const far = obs.map(([i, ob]) => [i, ob, Math.hypot((ob.min[0] + ob.max[0]) / 2 - st.x, (ob.min[1] + ob.max[1]) / 2 - st.y)]).sort((p, q) => q[2] - p[2])[0];
    const [i, ob] = far;
    const c = [(ob.min[0] + ob.max[0]) / 2, (ob.min[1] + ob.max[1]) / 2];
    return { i, minX: ob.min[0], c: app.renderer.toScreen(c), scale: app.renderer.view.scale };
  });
  const [cx, cy] = await toPage(page, geo.c);
  const stepsBefore = Number(await page.getAttribute(status, 'data-steps'));
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + geo.scale, cy, { steps: 10 });
  await page.mouse.up();
  // The worker's run has the box 1 m to the right (its update mirrors the obstacle where it is now), the run went on.
  await page.waitForFunction(
    ([i, x]) => {
      const ob = window.munavBench.runner.runs[0].sim.obstacleNow(i);
      return ob && Math.abs(ob.min[0] - (x + 1)) < 0.05 && window.munavBench.runner.runs[0].sim.mirror?.dynamic?.idx.includes(i);
    },
    [geo.i, geo.minX],
  );
  assert.ok(Number(await page.getAttribute(status, 'data-steps')) >= stepsBefore, 'no restart');
  assert.equal(await page.getAttribute(status, 'data-phase'), 'running');

  // Shift-drag the robot 0.5 m: carried there by the worker's run. Towards the start, or where the
  // robot is by now (it depends on the machine's load) puts a block in that way, the first of eight
  // ways whose half metre is clear of every block (the dragged one where it was and where it is) and
  // of the arena, with room: a push into a block stops there, which is right but not this test.
  // The worker has taken the pace (and the page the updates made before it), then a frame shows the robot.
  await workerDrained(page);
  await frames(page);
  const robot = await canvasPoint(page, 'robot');
  const start = await canvasPoint(page, 'start');
  const d = Math.hypot(start[0] - robot[0], start[1] - robot[1]);
  const { rects, bounds } = await page.evaluate((i) => {
    const app = window.munavBench;
    const rs = app.state.scenario.obstacles.filter((ob) => ob.type === 'rect').map((ob) => [...ob.min, ...ob.max]);
    const now = app.runner.runs[0].sim.obstacleNow(i);
    if (now?.type === 'rect') rs.push([...now.min, ...now.max]);
    return { rects: rs, bounds: app.state.scenario.bounds };
  }, geo.i);
  // (margin: the robot's radius, 0.1 m, and a little; a way away from a block the robot is following is clear of it.)
  const q = Math.SQRT1_2;
  const ways = [[(start[0] - robot[0]) / d, (start[1] - robot[1]) / d], [-1, 0], [1, 0], [0, -1], [0, 1], [q, -q], [-q, -q], [q, q], [-q, q]];
  const arena = bounds ? [...bounds.min, ...bounds.max] : null;
  const way = clearWay(robot, ways, 0.5, { boxes: rects, arena, margin: 0.14 });
  assert.ok(way, `a clear half metre around the robot at ${robot}`);
  const to = [robot[0] + 0.5 * way[0], robot[1] + 0.5 * way[1]];
  const [rx, ry] = await toPage(page, await page.evaluate((p) => window.munavBench.renderer.toScreen(p), robot));
  const [tx, ty] = await toPage(page, await page.evaluate((p) => window.munavBench.renderer.toScreen(p), to));
  await page.keyboard.down('Shift');
  await page.mouse.move(rx, ry);
  await page.mouse.down();
  await page.mouse.move(tx, ty, { steps: 8 });
  // Held there: the push goes to the worker, whose update comes back, and data-robot is written by the
  // next frame drawn; on a loaded machine that takes more than a fixed wait (0.32 m short at load 16).
  // Wait (at most 10 s, the button still down, so the robot stays under the pointer) for the frame
  // that shows it there, then read it.
  await page
    .waitForFunction((p) => {
      const [x, y] = document.querySelector('[data-testid="world"]').dataset.robot.split(',').map(Number);
      return Math.hypot(x - p[0], y - p[1]) < 0.15;
    }, to, { timeout: 10000 })
    .catch(() => {});
  const held = await canvasPoint(page, 'robot');
  await page.mouse.up();
  await page.keyboard.up('Shift');
  assert.ok(Math.hypot(held[0] - to[0], held[1] - to[1]) < 0.15, `the robot was carried to ${to} (${robot} → ${held})`);
  await shot(page, 'worker-live-edits');
  await fullSpeed(page);
  await page.waitForSelector(`${status}[data-phase="finished"]`, { timeout: 90000 });
  assert.equal(await page.getAttribute(status, 'data-status'), 'reached', await page.textContent(status));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a world with moving obstacles stays on the page thread', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1');
  await demoReady(page);
  await choosePreset(page, 'corridor-walkers');
  assert.equal(await page.evaluate(() => window.munavBench.runner.remote), false);
  await choosePreset(page, 'blocks');
  assert.equal(await page.evaluate(() => window.munavBench.runner.remote), true);
  assert.deepEqual(errors, []);
  await context.close();
});

test("the worker's module does not load: the page steps the current runs on its own thread and runs to the end", async () => {
  // The page's compiled copy for its workers (wasm.js `compileCore`: a streaming request, then
  // one for the bytes) is refused, so the worker has none and loads its own; the page's own
  // instance (the third request) loads; the worker's request (the fourth) is held, then refused.
  let release;
  const released = new Promise((resolve) => (release = resolve));
  let requests = 0;
  const prepare = (context) =>
    context.route('**/pkg/munav_bg.wasm', async (route) => {
      requests += 1;
      if (requests <= 2) return route.fulfill({ status: 404, contentType: 'text/plain', body: 'not here' });
      if (requests === 3) return route.continue();
      await released;
      return route.fulfill({ status: 404, contentType: 'text/plain', body: 'not here' });
    });
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1', undefined, { prepare });
  await demoReady(page);
  // The default world is in the worker's hands, which cannot step it yet: the run is started and waits.
  assert.equal(await page.evaluate(() => window.munavBench.runner.remote), true);
  await fullSpeed(page);
  await page.click('[data-testid="run"]');
  await page.waitForSelector(`${status}[data-phase="running"]`);
  assert.equal(Number(await page.getAttribute(status, 'data-steps')), 0);
  assert.equal(requests, 4, "the worker's request is held");
  release();
  // Fatal: the current runs go back to the page's thread at once and play on to the end.
  await page.waitForSelector(`${status}[data-phase="finished"]`, { timeout: 90000 });
  const out = await page.evaluate(() => {
    const app = window.munavBench;
    const sim = new app.mod.Simulation(app.state.scenario, 'munav', app.state.params);
    while (sim.status() === 'running') sim.step(5000);
    const o = sim.outcome();
    sim.free();
    return {
      failed: app.runner.host.failed,
      remote: app.runner.remote,
      local: app.runner.runs[0].sim instanceof app.mod.Simulation,
      same: JSON.stringify(o) === JSON.stringify(app.runner.runs[0].sim.outcome()),
    };
  });
  assert.deepEqual(out, { failed: true, remote: false, local: true, same: true });
  assert.equal(await page.getAttribute(status, 'data-status'), 'reached', await page.textContent(status));
  await shot(page, 'worker-failed-page-thread');
  // The next world stays on the page's thread.
  await choosePreset(page, 'blocks');
  assert.equal(await page.evaluate(() => window.munavBench.runner.remote), false);
  assert.ok(errors.some((e) => e.includes('simulation worker: the worker could not load the module')), errors.join('\n'));
  for (const e of errors) assert.match(e, /simulation worker: the worker could not load the module|404/);
  await context.close();
});

/** A 600 × 600 .pgm of rooms 40 cells wide with 8-cell doors (1 m cells: a world too large to build on the page's thread). */
function roomsPgm(size = 600, room = 40) {
  const head = Buffer.from(`P5\n${size} ${size}\n255\n`);
  const px = Buffer.alloc(size * size, 254);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) if (x % room < 3 || y % room < 3 || x >= size - 3 || y >= size - 3) px[y * size + x] = 0;
  }
  for (let y0 = 0; y0 < size; y0 += room) {
    for (let x0 = 0; x0 < size; x0 += room) {
      for (let k = 14; k < 22 && y0 + k < size && x0 + k < size; k++) {
        for (let t = 0; t < 3; t++) {
          px[(y0 + k) * size + x0 + t] = 254;
          px[(y0 + t) * size + x0 + k] = 254;
        }
      }
    }
  }
  return Buffer.concat([head, px]);
}

/** Loads the rooms map through the Load button's file input, with the page's Simulations counted (`window.built`: of a world with obstacles). */
async function loadRooms(page) {
  await page.evaluate(() => {
    const app = window.munavBench;
    const S = app.mod.Simulation;
    window.built = 0;
    const Simulation = new Proxy(S, {
      construct(target, args) {
        if (args[0]?.obstacles?.length) window.built += 1;
        return new target(...args);
      },
    });
    app.mod = { ...app.mod, Simulation };
    app.runner.mod = app.mod;
  });
  await page.setInputFiles('[data-testid="load"]', { name: 'rooms600.pgm', mimeType: 'image/x-portable-graymap', buffer: roomsPgm() });
  await page.waitForFunction(() => /Loaded rooms600\.pgm: 600 × 600 cells/.test(document.querySelector('[data-testid="message"]').textContent), null, { timeout: 60000 });
}

/** Places start and goal (world frame, m) as the editor does at the end of a drag. */
function placeMarkers(page, start, goal) {
  return page.evaluate(([s, g]) => {
    const host = window.munavBench.editor.host;
    return host.setMarker('start', s) && host.setMarker('goal', g);
  }, [start, goal]);
}

test('a 600 × 600 map is built and validated in the worker alone: step 0 and the heat map from there, a drag of the start, a refused drag of the goal undone, the run as on the page thread', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1');
  await demoReady(page);
  await loadRooms(page);
  // The world is built in the worker: the page says so until the worker's step 0 and heat map come.
  await page.waitForFunction(() => {
    const app = window.munavBench;
    return app.runner.detached && !app.runner.pending() && app.renderer.field !== null;
  }, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.built), 0, 'no Simulation of the map on the page');
  assert.match(await page.textContent(status), /ready — press Run/);
  await placeMarkers(page, [20, 30], [60, 30]);
  // The start dragged by the mouse within its room: taken, and confirmed by the worker.
  const from = await toPage(page, await canvasPoint(page, 'start-px'));
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(from[0] + (k * 4 * scale) / 5, from[1] + (k * 2 * scale) / 5);
  await page.mouse.up();
  const moved = await canvasPoint(page, 'start');
  assert.ok(Math.abs(moved[0] - 24) < 0.5 && Math.abs(moved[1] - 28) < 0.5, `start dragged to ${moved}`);
  await page.waitForFunction(() => window.munavBench.state.accepted?.scenario === window.munavBench.state.scenario);
  // The goal dragged onto a wall (x = 80…83 m): the worker refuses, the page puts the goal back and says why.
  const goalPx = await toPage(page, await canvasPoint(page, 'goal-px'));
  await page.mouse.move(goalPx[0], goalPx[1]);
  await page.mouse.down();
  for (let k = 1; k <= 5; k++) await page.mouse.move(goalPx[0] + (k * 21.5 * scale) / 5, goalPx[1]);
  await page.mouse.up();
  await page.waitForFunction(() => /^Edit refused: goal/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await page.textContent('[data-testid="message"]'), /The world is back as it was/);
  assert.deepEqual(await canvasPoint(page, 'goal'), [60, 30]);
  await shot(page, 'worker-detached-refused');
  // Undo takes back the drag of the start (the refused edit left no undo step).
  await page.click('[data-testid="undo"]');
  assert.deepEqual(await canvasPoint(page, 'start'), [20, 30]);
  await page.click('[data-testid="redo"]');
  const start = await page.evaluate(() => window.munavBench.state.scenario.start);
  await fullSpeed(page);
  const end = await runToEnd(page, 120000);
  assert.equal(end.status, 'reached');
  assert.equal(await page.evaluate(() => window.built), 0, 'still none');
  const out = await outcomes(page);
  await shot(page, 'worker-detached-reached');
  // The same world on the page's thread: the same run to the last digit.
  const other = await openPage(env, 'index.html?bench&worker=0');
  await demoReady(other.page);
  await loadRooms(other.page);
  assert.equal(await placeMarkers(other.page, start, [60, 30]), true);
  await fullSpeed(other.page);
  await runToEnd(other.page, 120000);
  const there = await outcomes(other.page);
  assert.equal(out.remote, true);
  assert.equal(there.remote, false);
  // (The last point is read from the worker's mirror only.)
  const bare = (runs) => runs.map(({ last, ...r }) => r);
  assert.deepEqual(bare(out.runs), bare(there.runs));
  assert.deepEqual(errors, []);
  assert.deepEqual(other.errors, []);
  await other.context.close();
  await context.close();
});

test('a large saved world: its cells kept apart (an edit writes the small document alone), restored at start-up by the worker alone, and a refused one gives way to the showcase with the reason', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench&worker=1');
  await demoReady(page);
  // What is written to local storage, by key.
  await page.evaluate(() => {
    window.written = [];
    const set = Storage.prototype.setItem;
    Storage.prototype.setItem = function setItem(key, value) {
      window.written.push([key, value.length]);
      return set.call(this, key, value);
    };
  });
  await loadRooms(page);
  // Saved once the map is accepted (the showcase's own save, 200 ms after start-up, may come first).
  await page.waitForFunction(() => typeof JSON.parse(localStorage.getItem('munav-demo/v1') ?? 'null')?.scenario.obstacles[0]?.cellsKey === 'string', null, { timeout: 60000 });
  // The map's cells (60 k characters) are kept apart from the document, which names them.
  const stored = () => page.evaluate(() => {
    const doc = JSON.parse(localStorage.getItem('munav-demo/v1'));
    const keys = Object.keys(localStorage).filter((k) => k.startsWith('munav-demo/v1/cells/'));
    return { ref: doc.scenario.obstacles[0].cellsKey, inline: 'cells' in doc.scenario.obstacles[0], keys, length: localStorage.getItem(keys[0])?.length };
  });
  const first = await stored();
  assert.equal(first.inline, false);
  assert.deepEqual(first.keys, [first.ref]);
  assert.equal(first.length, Math.ceil((600 * 600) / 8 / 3) * 4);
  await page.evaluate(() => (window.written = []));
  await placeMarkers(page, [20, 30], [60, 30]);
  await page.waitForFunction(() => window.munavBench.state.accepted?.scenario === window.munavBench.state.scenario, null, { timeout: 60000 });
  // Saved 200 ms after the last edit: the document alone, a few hundred characters.
  await page.waitForFunction(() => JSON.parse(localStorage.getItem('munav-demo/v1') ?? 'null')?.scenario.goal[0] === 60);
  const writes = await page.evaluate(() => window.written);
  assert.ok(writes.length >= 1 && writes.every(([key, n]) => key === 'munav-demo/v1' && n < 5000), `written: ${JSON.stringify(writes)}`);
  assert.deepEqual(await stored(), first);
  await page.reload();
  await demoReady(page);
  await page.waitForFunction(() => window.munavBench.state.accepted?.scenario === window.munavBench.state.scenario, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => window.munavBench.runner.detached), true, 'restored detached');
  assert.deepEqual([await canvasPoint(page, 'start'), await canvasPoint(page, 'goal')], [[20, 30], [60, 30]]);
  assert.equal(await page.isVisible('[data-testid="message"]'), false);
  // The saved world's goal moved into a wall (x = 80…83 m), a setting changed: the page does not check it
  // (it would drop it silently), the worker refuses it, and the showcase comes with the reason.
  // First the page's own save after start-up (200 ms on, or when the page goes: files.js
  // `persistPending`), which would otherwise write over the document edited here.
  await page.waitForFunction(() => !window.munavBench.state.persistTimer);
  await page.evaluate(() => {
    const doc = JSON.parse(localStorage.getItem('munav-demo/v1'));
    doc.scenario.goal = [81.5, 30];
    doc.settings.algorithm = 'bug2-left';
    localStorage.setItem('munav-demo/v1', JSON.stringify(doc));
  });
  await page.reload();
  await demoReady(page);
  await page.waitForFunction(() => /^Refused the saved world: goal/.test(document.querySelector('[data-testid="message"]').textContent), null, { timeout: 60000 });
  assert.match(await page.textContent('[data-testid="message"]'), /The showcase is shown instead\.$/);
  assert.equal(await page.inputValue('[data-testid="preset"]'), 'spirals');
  assert.equal(await page.evaluate(() => window.munavBench.runner.detached), false);
  // The showcase's own arena in view, and no obstacle of it highlighted for the other world's refusal.
  assert.equal(await page.getAttribute(world, 'data-highlight'), '');
  assert.ok(Number(await page.getAttribute(world, 'data-scale')) > 20, 'fitted to the showcase');
  assert.match(await page.textContent(status), /Bug2 left ready/);
  await shot(page, 'worker-restore-refused');
  // The showcase saved in its place: the map's cells are gone from local storage.
  await page.waitForFunction(() => !JSON.parse(localStorage.getItem('munav-demo/v1')).scenario.obstacles.some((ob) => ob.cellsKey));
  assert.deepEqual(await page.evaluate(() => Object.keys(localStorage)), ['munav-demo/v1']);
  assert.deepEqual(errors, []);
  await context.close();
});
