// Unit test (under Node) of the simulation worker itself (www/sim-worker.js)
// in a stand-in worker scope: an update the page does not acknowledge (a
// background tab draws no frames) stops the worker's loop until the ack,
// rather than leaving it to re-run itself without stepping.

import { test } from 'node:test';
import assert from 'node:assert/strict';

const mod = await import('../../www/pkg/node.js');

// The worker's global scope: what it posts is recorded; `send` is the page's postMessage.
const out = [];
globalThis.self = { postMessage: (msg) => out.push(msg) };
// Its MessageChannel (the zero-delay yield) would keep Node's process alive: unref'd once it is listened to.
const channels = [];
globalThis.MessageChannel = class extends MessageChannel {
  constructor() {
    super();
    channels.push(this);
  }
};
// The module's init() finds the instance node.js made.
await import('../../www/sim-worker.js');
for (const c of channels) c.port1.unref();
const send = (msg) => globalThis.self.onmessage({ data: msg });
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Counts the worker's passes through its loop: each starts by reading the clock.
let reads = 0;
const now = performance.now.bind(performance);
performance.now = () => {
  reads += 1;
  return now();
};

/** Clock reads during `ms` of real time (the worker's loop runs, if at all, between the test's awaits). */
async function readsOver(ms) {
  const from = reads;
  await sleep(ms);
  return reads - from;
}

const updates = () => out.filter((m) => m.kind === 'update');

test('a stalled update stops the loop until the ack (as fast as it can, and paced)', async () => {
  // The page's first message: its compiled module (none here: the worker loads its own, which node.js made).
  send({ kind: 'module', module: null });
  // (Polled for at most 30 s: instantiating the module takes seconds on a loaded machine.)
  for (const t0 = now(); !out.some((m) => m.kind === 'ready');) {
    assert.ok(now() - t0 < 30000, 'the worker is ready');
    await sleep(10);
  }
  // APF trapped in front of a block: it runs to max_steps, far longer than this test.
  const scenario = { ...mod.preset('blocks', {}), max_steps: 10_000_000 };
  for (const [k, sps] of [Infinity, 5000].entries()) {
    const gen = k + 1;
    send({ kind: 'load', gen, runs: [{ scenario, algorithm: 'apf' }] });
    send({ kind: 'play', sps });
    // An update is in flight (the load's, or the last one of the previous run), and the page does not
    // acknowledge it: the worker steps on until STALL_MS (1000 ms) after it was posted, then stops.
    const posted = updates().length;
    await sleep(1300);
    // On a loaded machine the last pass before the stall may come late: wait until the loop is still.
    for (let t = 0; (await readsOver(200)) > 0; t += 1) assert.ok(t < 25, `${sps}: the worker stalls`);
    assert.equal(updates().length, posted, `${sps}: no update while one is in flight`);
    const stalled = await readsOver(400);
    assert.equal(stalled, 0, `${sps}: the stalled worker's loop does not run`);
    // The ack resumes it: stepping, and the next update (polled: timers run late on a loaded machine).
    send({ kind: 'ack' });
    const resumed = reads;
    for (let t = 0; reads - resumed <= 5 || updates().length <= posted; t += 1) {
      assert.ok(t < 500, `${sps}: the loop runs again after the ack`);
      await sleep(10);
    }
    // The next update; the run (10 M steps, ~2 s as fast as Node steps it) may also have ended by now,
    // and the update that ends it is posted at once, in flight or not: a second one then.
    const after = updates().slice(posted);
    assert.ok(after.length === 1 || (after.length === 2 && after[1].runs[0].status !== 'running'), `${sps}: the next update`);
    const u = after[0];
    assert.equal(u.gen, gen);
    assert.ok(u.steps[0] > 100, `${sps}: it stepped before it stalled (${u.steps[0]} steps)`);
    assert.equal(u.runs[0].status, 'running');
    send({ kind: 'pause' });
  }
  send({ kind: 'load', gen: 3, runs: [] });
  // Nothing left to run (after the paced run's last wake-up): the loop stays still, and the test's process exits.
  await sleep(20);
  assert.equal(await readsOver(100), 0);
});

test('the update that ends the runs is posted at once, with one in flight', async () => {
  // A short run (µNav on an empty field), played as fast as it can and never acknowledged.
  send({ kind: 'load', gen: 4, runs: [{ scenario: mod.preset('empty', {}), algorithm: 'munav' }] });
  // The page takes what was in flight: the load's update goes, and is not acknowledged.
  send({ kind: 'ack' });
  const posted = updates().length;
  assert.ok(posted > 0 && updates().at(-1).gen === 4, "the load's update is in flight");
  send({ kind: 'play', sps: Infinity });
  for (let t = 0; !updates().slice(posted).some((u) => u.runs[0].status !== 'running'); t += 1) {
    assert.ok(t < 500, 'the ending update comes without an ack');
    await sleep(10);
  }
  const after = updates().slice(posted);
  assert.equal(after.length, 1, 'only the ending update went past the one in flight');
  assert.equal(after[0].gen, 4);
  assert.equal(after[0].runs[0].status, 'reached');
  assert.ok(after[0].steps[0] > 0);
  send({ kind: 'load', gen: 5, runs: [] });
});
