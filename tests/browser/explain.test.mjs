// Known-answer tests of the explain layer's event finder and narrative
// (www/explain.js, DOM-free), on hand-built channels.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runEvents, runEventsOf, narrate, EXPLAIN, EVENT_KINDS, fixed } from '../../www/explain.js';

const NAMES = ['U', 'UL', 'alpha_hat', 'alpha', 'alpha_ub', 'mode', 'hit', 'leave', 'Wg', 'Wt'];
function channels(rows) {
  const cols = NAMES.map((_, k) => Float64Array.from(rows.map((r) => r[k])));
  return (k) => cols[k];
}
/** A run: hit at 1, Rule 1 at 2, α̂ (and α) rising by 2π until Rule 2 at 71, UL up by 60 % at 40, leave at 72 (α jumping by `jump`). */
function run(jump) {
  const rows = [];
  for (let i = 0; i < 80; i++) {
    const on = i >= 1 && i < 72;
    const ah = Math.min(1, Math.max(0, (i - 1) / 69)) * 2 * Math.PI;
    const alpha = i >= 72 ? 2 * Math.PI + jump : ah;
    rows.push([on ? 0.5 : 0, i >= 40 ? 1.6 : 1, ah, alpha, ah + 0.5, i >= 2 && i < 71 ? 1 : 0, i === 1 ? 1 : 0, i === 72 ? 1 : 0, on ? 0.2 : 1, on ? 0.8 : 0]);
  }
  return rows;
}
const ROWS = run(0.8);

test('events come from the recorded channels', () => {
  const ev = runEvents(NAMES, channels(ROWS), ROWS.length, 1);
  assert.deepEqual(ev.hit, [1]);
  assert.deepEqual(ev.leave, [72]);
  assert.deepEqual(ev.rule1, [2]);
  assert.deepEqual(ev.rule2, [71]);
  assert.deepEqual(ev.alpha, [72], 'only the jump at the leave point, not α following α̂');
  assert.deepEqual(ev.ul, [40], 'UL marked when it rose by half');
  // A thinned recording finds hit and leave where U leaves / returns to 0.
  const thin = runEvents(NAMES, channels(ROWS.map((r) => [...r.slice(0, 6), 0, 0, ...r.slice(8)])), ROWS.length, 2);
  assert.deepEqual(thin.hit, [1]);
  assert.deepEqual(thin.leave, [72]);
});

test('Bug2: hit and leave are its switches into and out of boundary following', () => {
  const names = ['mode', 'goal_distance', 'hit_distance'];
  const mode = Float64Array.from([0, 0, 1, 1, 0, 1, 0]);
  const ev = runEvents(names, (k) => (k === 0 ? mode : new Float64Array(7)), 7, 1);
  assert.deepEqual(ev.hit, [2, 5]);
  assert.deepEqual(ev.leave, [4, 6]);
  assert.deepEqual(ev.rule1, []);
});

test('the narrative names the latest event with the paper’s rule, and the state otherwise', () => {
  const ch = channels(ROWS);
  const ev = runEvents(NAMES, ch, ROWS.length, 1);
  assert.match(narrate('munav', NAMES, ch, ev, 2, { recent: 0 }), /Rule 1, cond1: f·g < 0/);
  assert.match(narrate('munav', NAMES, ch, ev, 1, { recent: 0 }), /Hit point/);
  assert.match(narrate('munav', NAMES, ch, ev, 30, { recent: 0 }), /Forced boundary following, law \(9\)/);
  assert.match(narrate('munav', NAMES, ch, ev, 71, { recent: 0 }), /Rule 2/);
  assert.match(narrate('munav', NAMES, ch, ev, 72, { recent: 0 }), /α jumped by 0\.80 rad/);
  // A leave point without an α jump: α̂ rose by 2π since the hit (Theorem 3).
  const plain = run(0);
  const ch2 = channels(plain);
  const ev2 = runEvents(NAMES, ch2, plain.length, 1);
  assert.deepEqual(ev2.alpha, []);
  assert.match(narrate('munav', NAMES, ch2, ev2, 72, { recent: 0 }), /\+2π since the hit point/);
  assert.match(narrate('munav', NAMES, ch, ev, 79, { recent: 0 }), /Free segment/);
  assert.match(narrate('munav', NAMES, ch, ev, 79, { status: 'reached' }), /reached the goal/);
  assert.match(narrate('munav', NAMES, ch, ev, -1), /Press Run/);
});

test('the other bug algorithms are narrated by their own mode, never as µNav', () => {
  const names = ['mode', 'goal_distance'];
  const at = (m) => (k) => (k === 0 ? Float64Array.from([m]) : new Float64Array(1));
  const say = (algorithm, m, opts = {}) => narrate(algorithm, names, at(m), { hit: [], leave: [] }, 0, opts);
  assert.match(say('bug1', 1), /round the whole obstacle/);
  assert.match(say('bug1', 2), /back to the closest point/);
  assert.match(say('distbug', 1), /d_min/);
  assert.match(say('tangent-bug', 0), /discontinuity/);
  assert.match(say('tangent-bug', 1), /d_reach.*d_followed/);
  assert.match(say('wall-left', 1), /left hand/);
  assert.match(say('wall-right', 1), /right hand/);
  for (const algorithm of ['bug1', 'distbug', 'tangent-bug', 'wall-left', 'wall-right']) {
    assert.doesNotMatch(say(algorithm, 1), /µNav|α/, algorithm);
    assert.match(say(algorithm, 0, { status: 'reached' }), /reached the goal/);
    assert.doesNotMatch(say(algorithm, 0, { status: 'reached' }), /µNav/);
  }
});

test('every kind and quantity has a note', () => {
  for (const key of ['alpha_hat', 'alpha', 'alpha_ub', 'beta', 'UL', 'U', 'gamma', 'phi', 's_phi', 'Wg', 'Wt', 'Wf', 'hit', 'leave', 'mode']) {
    assert.ok(EXPLAIN[key]?.note.length > 40, key);
  }
  for (const kind of ['hit', 'leave', 'rule1', 'rule2', 'alpha', 'ul']) assert.ok(EVENT_KINDS[kind], kind);
});

test('a growing run scanned piece by piece has the events of one whole scan', () => {
  // Random µNav-like and bug-like channels; the run grows by a few samples at a time, its last sample
  // rewritten before the next piece (as a provisional final sample may be), and it starts over.
  let seed = 11;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  const sets = [NAMES, ['mode', 'goal_distance', 'best_x']];
  for (let trial = 0; trial < 40; trial++) {
    const names = sets[trial % 2];
    const len = 50 + Math.floor(rnd() * 400);
    const cols = names.map((name) => {
      const c = new Float64Array(len);
      let v = 0;
      for (let i = 0; i < len; i++) {
        if (rnd() < 0.1) v = name === 'mode' ? Math.floor(rnd() * 4) : name === 'UL' ? 1 + 3 * rnd() : rnd() < 0.5 ? 0 : rnd() * 7;
        c[i] = rnd() < 0.02 ? NaN : v;
      }
      return c;
    });
    const owner = {};
    let n = 0;
    const epoch = trial % 3;
    while (n < len) {
      const before = n;
      n = Math.min(len, n + 1 + Math.floor(rnd() * 30));
      if (before > 0 && rnd() < 0.5) for (const c of cols) c[before - 1] = rnd() < 0.5 ? 0 : 5 * rnd();
      const ch = (k) => cols[k].subarray(0, n);
      const stride = trial % 4 === 3 ? 2 : 1;
      assert.deepEqual(runEventsOf(owner, epoch, names, ch, n, stride), runEvents(names, ch, n, stride), `trial ${trial}, ${n} samples`);
    }
    // Started over (a new epoch), shorter: a fresh scan.
    const ch = (k) => cols[k];
    assert.deepEqual(runEventsOf(owner, epoch + 1, names, ch, 20, 1), runEvents(names, ch, 20, 1));
  }
});

test('fixed: a value to d decimals, never "-0.000" (a value just below zero that rounds to zero), "–" when not finite', () => {
  assert.equal(fixed(1.23456, 3), '1.235');
  assert.equal(fixed(-1.23456, 3), '-1.235');
  assert.equal(fixed(-0.0004, 3), '0.000');
  assert.equal(fixed(-0.0006, 3), '-0.001');
  assert.equal(fixed(-1e-20, 2), '0.00');
  assert.equal(fixed(-0, 2), '0.00');
  assert.equal(fixed(-0.4, 0), '0');
  assert.equal(fixed(-10.0004, 3), '-10.000');
  assert.equal(fixed(NaN, 3), '–');
  assert.equal(fixed(-Infinity), '–');
});
