// The explain layer: what every readout and plot series means, in plain
// words with the paper's equation numbers (Mastrogiovanni, Sgorbissa,
// Zaccaria 2009; restated in docs and ALGORITHM.md), the events of a recorded
// run (hit and leave points, Rule 1 / Rule 2 switches, α jumps of
// Algorithm 1, UL raised by Rule 3) found from its channels, and the "how
// µNav works" narrative that follows the run. DOM-free: the readouts, plots
// and renderer use it, and the Node tests check it.

/**
 * Every quantity the page shows: its label, unit and a note in plain words
 * citing the paper. Keys are the recorder's channel names (docs/JS_API.md).
 */
export const EXPLAIN = {
  mode: { label: 'mode', unit: '', note: 'Which motion law drives the robot: heading to the goal, law (4), or forced boundary following, law (9). Rule 1 switches to (9) when the obstacle lies between robot and goal (cond1: f·g < 0); Rule 2 switches back when f·g > 0 (cond2) and α ≤ αub (cond3).' },
  bug_mode: { label: 'mode', unit: '', note: 'Which of its two behaviours the algorithm is in: heading to the goal, or following an obstacle’s boundary until its own leave rule lets it go (Bug2: back on the M-line closer to the goal than the hit point). µNav’s two motion laws and its switching rules do not apply.' },
  obstacle: { label: 'obstacle ρ', unit: 'm', note: 'ρ = |r|, the distance to the closest obstacle point, sensed only within ρmax (Definition 1).' },
  alpha_hat: { label: 'α̂', unit: 'rad', note: 'Loop detector α̂, eq. (10): the integral of −γ̇·s(φ). Over an obstacle segment from hit to leave point it changes by a multiple of 2π (Theorem 2): +2π for each loop that does not contain the goal (Theorem 3), 0 for one around the goal (Theorem 4).' },
  alpha: { label: 'α', unit: 'rad', note: 'Loop detector α, Algorithm 1: follows α̂ on an obstacle segment and is corrected at each leave point (2π/K1 added when α̂ came back unchanged; a jump to αmax + Δα + K2 after a full 2π of such increments). Rule 2 lets the robot leave only when α ≤ αub.' },
  alpha_ub: { label: 'αub', unit: 'rad', note: 'Upper bound αub, eq. (13): the integral of |γ̇| + ε since the latest switch to boundary following. It grows faster than α, so boundary following always ends (Theorem 7); cond3 of Rule 2 is α ≤ αub.' },
  beta: { label: 'β', unit: 'rad', note: 'Loop detector β, eq. (16): the integral of −sin(γ)·s(φ). It grows while the robot circles a line that contains the goal (where α̂ stays put) and raises UL through Rule 3 (Theorem 10).' },
  UL: { label: 'UL', unit: '', note: 'The equipotential level followed around obstacles (the safety distance). Rule 3: UL = UL0·max(F(α), F(β)), between UL0 and ULmax; raising it lets the robot pass closer to obstacles, through narrow passages.' },
  U: { label: 'U', unit: '', note: 'Potential U, eq. (1): (1/ρ − 1/ρmax)² within ρmax of an obstacle, 0 beyond. A hit point is where U becomes > 0, a leave point where it drops back to 0.' },
  gamma: { label: 'γ', unit: 'rad', note: 'γ = ∠g, the goal direction in the robot frame F_R (Definition 6): 0 when heading straight for the goal.' },
  phi: { label: 'φ', unit: 'rad', note: 'φ = ∠f, the direction of the repulsive vector f in F_R (Definition 6).' },
  s_phi: { label: 's(φ)', unit: '', note: 's(φ) = sin φ/|sin φ|, eq. (11): the side the obstacle is on (+1 with the left tangent, obstacle on the right). It signs α̂ (10) and β (16).' },
  Wg: { label: 'Wg', unit: '', note: 'Weight of the goal direction, eq. (6): 1 − U/UL (0 at or above UL). Far from obstacles Wg ≈ 1.' },
  Wt: { label: 'Wt', unit: '', note: 'Weight of the tangent (boundary following), eq. (7): U/UL, capped at 1. On the line U = UL the robot slides along the obstacle.' },
  Wf: { label: 'Wf', unit: '', note: 'Weight of the repulsive direction, eq. (8): a sigmoid of U (λ1, λ2) that matters only very close to obstacles, keeping the robot from climbing the field.' },
  hit: { label: 'hit', unit: '', note: 'Hit point hᵢ: the first point where U becomes > 0 (Section III). Only explains the behaviour: µNav never stores it as a position.' },
  leave: { label: 'leave', unit: '', note: 'Leave point lᵢ: the first point where U drops back to 0. Algorithm 1 updates α here.' },
  goal_distance: { label: 'distance to goal', unit: 'm', note: 'Bug2 knows its position: its distance to the goal now.' },
  hit_distance: { label: 'at last hit', unit: 'm', note: 'Bug2: the distance to the goal at the last hit point. It leaves the boundary on the M-line only closer to the goal than this.' },
  u: { label: 'U (APF)', unit: '', note: 'The plain potential field’s U (eq. (1) form): it descends U plus an attraction to the goal, and can stop in a local minimum.' },
  grad_u: { label: '|∇U|', unit: '1/m', note: 'APF: the magnitude of dU/dρ, eq. (2).' },
  moving: { label: 'moving obstacle', unit: '', note: 'An obstacle with a motion (set in the Selected obstacle panel), drawn where it is now; the dashed line is the path it follows. µNav keeps no map and no position, so a world that changes costs it nothing it remembers (the paper, Section VII-B: moving obstacles, a robot pushed off course). While the run plays, drag any obstacle, or Shift-drag the robot to push it.' },
  contacts: { label: 'contacts', unit: 'steps', note: 'Robot-caused contacts: steps at which the robot’s own move, from a pose clear of every obstacle, was stopped by an obstacle. Obstacle-caused: steps at which a moving obstacle reached the robot and pushed it (or an added one appeared on it) — not the controller’s fault.' },
};

/** The markers drawn on the plots and their meaning. */
export const EVENT_KINDS = {
  hit: { label: 'hit', colour: '#c0392b', dash: [], note: 'hit point: U became > 0' },
  leave: { label: 'leave', colour: '#1a9850', dash: [], note: 'leave point: U back to 0' },
  rule1: { label: 'Rule 1', colour: '#e67e22', dash: [4, 3], note: 'Rule 1: switch to forced boundary following, law (9) (cond1: f·g < 0)' },
  rule2: { label: 'Rule 2', colour: '#1f6fd1', dash: [4, 3], note: 'Rule 2: back to law (4) (cond2: f·g > 0 and cond3: α ≤ αub)' },
  alpha: { label: 'α jump', colour: '#7b3294', dash: [1, 2], note: 'α jumped at a leave point (Algorithm 1: +2π/K1, or to αmax + Δα + K2)' },
  ul: { label: 'UL raised', colour: '#111111', dash: [6, 2], note: 'UL raised by Rule 3 (by half since the last mark)' },
};

/** Smallest change of α in one sample that counts as a jump (rad). */
const ALPHA_JUMP_RAD = 0.2;
/** Relative rise of UL since the last mark that earns a new "UL raised" mark. */
const UL_RISE = 0.5;

/**
 * The events of a recorded run, as sample indices per kind. `names` are the
 * run's channel names, `channel(i)` a view of channel i, `n` the number of
 * samples and `stride` the recorder's (sim.stride()). When the recorder has
 * thinned its samples an event's own sample may be gone, so hit and leave
 * points are then found where U leaves or returns to 0 (their definition).
 */
export function runEvents(names, channel, n, stride = 1) {
  const scan = newScan(names, stride);
  scanTo(scan, channel, n);
  return scan.out;
}

/** The event kinds `runEvents` lists. */
const KINDS = ['hit', 'leave', 'rule1', 'rule2', 'alpha', 'ul'];

/** Where `runEvents` of a run stood after its last scan: the lists so far and what the next sample is compared with. */
function newScan(names, stride) {
  const at = (name) => names.indexOf(name);
  return {
    names,
    stride,
    /** Samples scanned (the lists hold the events of samples [1, n)). */
    n: 0,
    out: Object.fromEntries(KINDS.map((k) => [k, []])),
    /** The UL of the last "UL raised" mark, and what it was before sample n − 1 was scanned. */
    ulMark: NaN,
    ulMarkBefore: NaN,
    idx: { U: at('U'), hit: at('hit'), leave: at('leave'), mode: at('mode'), alpha: at('alpha'), UL: at('UL') },
    bug1: names.includes('best_x'),
  };
}

/** Scans samples [max(1, scan.n), n) into `scan.out`. */
function scanTo(scan, channel, n) {
  const { idx, stride, out } = scan;
  const ch = (i) => (i >= 0 ? channel(i) : null);
  const U = ch(idx.U);
  const hit = ch(idx.hit);
  const leave = ch(idx.leave);
  const mode = ch(idx.mode);
  const alpha = ch(idx.alpha);
  const UL = ch(idx.UL);
  const munav = U !== null && alpha !== null;
  const bug1 = scan.bug1;
  const following = (m) => (bug1 ? m === 1 || m === 2 : m === 1);
  let ulMark = scan.ulMark;
  for (let i = Math.max(1, scan.n); i < n; i++) {
    if (i === n - 1) scan.ulMarkBefore = ulMark;
    if (munav) {
      if (hit && stride === 1 ? hit[i] > 0.5 : !(U[i - 1] > 0) && U[i] > 0) out.hit.push(i);
      if (leave && stride === 1 ? leave[i] > 0.5 : U[i - 1] > 0 && !(U[i] > 0)) out.leave.push(i);
      if (mode) {
        if (!(mode[i - 1] > 0.5) && mode[i] > 0.5) out.rule1.push(i);
        if (mode[i - 1] > 0.5 && !(mode[i] > 0.5)) out.rule2.push(i);
      }
      if (Math.abs(alpha[i] - alpha[i - 1]) > ALPHA_JUMP_RAD) out.alpha.push(i);
    } else if (mode) {
      // The bugs: a hit point starts boundary following, a leave point
      // ends it. Following is mode 1, and Bug1's return to Q (2); not
      // TangentBug's transition (2) nor the wall follower's look and way
      // back (2, 3; rejoining the wall from 3 is no new hit).
      if (!following(mode[i - 1]) && following(mode[i]) && mode[i - 1] !== 3) out.hit.push(i);
      if (following(mode[i - 1]) && !following(mode[i])) out.leave.push(i);
    }
    if (UL) {
      const v = UL[i];
      if (!Number.isFinite(v)) continue;
      if (!Number.isFinite(ulMark)) ulMark = v;
      else if (v >= ulMark * (1 + UL_RISE)) {
        out.ul.push(i);
        ulMark = v;
      }
    }
  }
  scan.ulMark = ulMark;
  scan.n = Math.max(scan.n, n);
}

const scans = new WeakMap();

/**
 * `runEvents` of a run that grows, for the readouts, plots and renderer that
 * follow it: the scan goes on from where the last call for the same `owner`
 * (the run's Simulation) stopped, so a frame reads only the samples
 * recorded since (the last sample seen is scanned again: it may have been
 * the recorder's provisional final one). It starts over when `epoch` (the
 * runner's: a reset or an edit), the channel names, the recorder's stride
 * (it halved its samples) changed or there are fewer samples. Returns fresh
 * lists (the caller may keep them; the scan's own go on growing).
 */
export function runEventsOf(owner, epoch, names, channel, n, stride = 1) {
  let scan = scans.get(owner);
  if (!scan || scan.epoch !== epoch || scan.names !== names || scan.stride !== stride || n < scan.n) {
    scan = newScan(names, stride);
    scan.epoch = epoch;
    scans.set(owner, scan);
  } else if (scan.n > 1 && n > 0) {
    // Sample n − 1 of the last scan again: drop its events and the UL mark it set.
    const last = scan.n - 1;
    for (const k of KINDS) {
      const list = scan.out[k];
      while (list.length && list[list.length - 1] >= last) list.pop();
    }
    scan.ulMark = scan.ulMarkBefore;
    scan.n = last;
  }
  scanTo(scan, channel, n);
  return Object.fromEntries(KINDS.map((k) => [k, scan.out[k].slice()]));
}

/** The value of channel `name` at sample i, or NaN. */
function at(names, channel, name, i) {
  const k = names.indexOf(name);
  if (k < 0) return NaN;
  const v = channel(k)[i];
  return v === undefined ? NaN : v;
}

/**
 * A recorded value as the readouts, legends and notes show it: `d` decimals, '–' when not
 * finite, and never "-0.000" (a value a little below zero that rounds to zero reads 0.000).
 */
export function fixed(v, d = 2) {
  if (!Number.isFinite(v)) return '–';
  const s = v.toFixed(d);
  return /^-[0.]+$/.test(s) ? s.slice(1) : s;
}
const fmt = fixed;

/**
 * What the bug algorithms other than Bug2 are doing, indexed by their
 * telemetry channel `mode` (the controllers' docs: 0 heading for the goal,
 * 1 following a boundary, then each algorithm's own phases).
 */
const OTHER_BUGS = {
  bug1: {
    name: 'Bug1',
    modes: [
      'Bug1 heads straight for the goal until it hits an obstacle.',
      'Bug1 goes once round the whole obstacle from its hit point, remembering the point closest to the goal (it needs its position for this).',
      'Round once: Bug1 follows the boundary back to the closest point it found, and leaves from there.',
    ],
  },
  distbug: {
    name: 'DistBug',
    modes: [
      'DistBug heads straight for the goal until it hits an obstacle.',
      'DistBug follows the boundary and leaves as soon as its distance to the goal minus the free range towards it is at most d_min, the closest it has come on this boundary.',
    ],
  },
  'tangent-bug': {
    name: 'TangentBug',
    modes: [
      'Motion to goal: TangentBug heads for the goal, or for the end of the visible boundary (a range discontinuity) that makes the shortest detour to it.',
      'Boundary following: TangentBug follows the wall until some visible point is closer to the goal (d_reach) than the closest it has been while following (d_followed).',
      'Leaving: TangentBug heads for the point that gave d_reach until it is closer to the goal than d_followed.',
    ],
  },
  'wall-left': {
    name: 'The wall follower',
    modes: [
      'Heading for the goal, or for the first wall, which it will then follow with its left hand.',
      'Following the wall with its left hand, with no goal memory.',
      'The goal distance had a local minimum along the wall: it looks, heading for the goal from there.',
      'The look met an obstacle: back to where it left the wall, to follow it on.',
    ],
  },
};
OTHER_BUGS['wall-right'] = {
  name: 'The wall follower',
  modes: OTHER_BUGS['wall-left'].modes.map((t) => t.replace('left hand', 'right hand')),
};

/**
 * What a run is doing at sample i, in a sentence citing the paper: the most
 * recent event if it happened within `recent` samples, else the state.
 * `events` is runEvents' result, `algorithm` the run's name.
 */
export function narrate(algorithm, names, channel, events, i, { recent = 60, status = 'running' } = {}) {
  if (i < 0) return 'Press Run: the robot knows only the goal’s bearing and the closest obstacle point within ρmax.';
  const last = [];
  for (const [kind, list] of Object.entries(events)) {
    // The latest index ≤ i of each kind.
    let lo = 0;
    let hi = list.length - 1;
    let best = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid] <= i) {
        best = mid;
        lo = mid + 1;
      } else hi = mid - 1;
    }
    if (best >= 0 && i - list[best] <= recent) last.push({ kind, at: list[best], k: best });
  }
  // Prefer the rarer, more telling events when several are recent.
  const order = ['alpha', 'ul', 'rule1', 'rule2', 'leave', 'hit'];
  last.sort((a, b) => order.indexOf(a.kind) - order.indexOf(b.kind));
  const v = (name, j = i) => at(names, channel, name, j);
  if (algorithm.startsWith('bug2')) {
    const side = algorithm.endsWith('left') ? 'left' : 'right';
    if (status === 'reached') return 'Bug2 reached the goal.';
    const ev = last[0];
    if (ev?.kind === 'hit') return `Hit point: Bug2 turns ${side} and follows the boundary, remembering the distance to the goal here (${fmt(v('hit_distance'))} m). It needs its position for this.`;
    if (ev?.kind === 'leave') return 'Leave point: back on the M-line (start–goal line) closer to the goal than the hit point, Bug2 heads straight for the goal again.';
    return v('mode') > 0.5
      ? `Following the boundary (${side} hand) until it meets the M-line closer to the goal than ${fmt(v('hit_distance'))} m.`
      : `On the M-line, heading straight for the goal, ${fmt(v('goal_distance'))} m away.`;
  }
  const bug = OTHER_BUGS[algorithm];
  if (bug) {
    if (status === 'reached') return `${bug.name} reached the goal.`;
    return bug.modes[Math.round(v('mode'))] ?? bug.modes[0];
  }
  if (algorithm === 'apf') {
    return 'A plain potential field: it descends U plus an attraction to the goal, and stops for good in a local minimum (no loop detectors).';
  }
  if (status === 'reached') return 'µNav reached the goal — using only the goal’s bearing and the closest obstacle, no position.';
  const ev = last[0];
  if (ev) {
    switch (ev.kind) {
      case 'alpha': {
        const jump = v('alpha', ev.at) - v('alpha', ev.at - 1);
        return `α jumped by ${fmt(jump)} rad at the leave point (Algorithm 1): the robot may be trapped, so the next time it follows a boundary it must go further before α ≤ αub lets it leave (Rule 2).`;
      }
      case 'ul':
        return `UL raised to ${fmt(v('UL', ev.at))} (Rule 3: UL = UL0·max(F(α), F(β))): the robot may now pass closer to obstacles, through passages that were closed.`;
      case 'rule1':
        return 'Boundary following forced: the obstacle is between you and the goal (Rule 1, cond1: f·g < 0). Law (9) now drives the robot along the equipotential U = UL.';
      case 'rule2':
        return `Heading for the goal again (Rule 2): the goal is on the free side (cond2: f·g > 0) and α = ${fmt(v('alpha'))} ≤ αub = ${fmt(v('alpha_ub'))} (cond3).`;
      case 'leave': {
        const hits = events.hit.filter((h) => h <= ev.at);
        const h = hits.length ? hits[hits.length - 1] : -1;
        if (h >= 0) {
          const d = v('alpha_hat', ev.at) - v('alpha_hat', h);
          const k = Math.round(d / (2 * Math.PI));
          if (k === 0) return 'Leave point: α̂ is back where it was at the hit point (Theorem 2 with k = 0): no loop that excludes the goal was closed. Algorithm 1 still adds 2π/K1 to α, so repeating this detour keeps raising α.';
          return `Leave point: α̂ changed by ${k > 0 ? '+' : '−'}2π${Math.abs(k) > 1 ? `·${Math.abs(k)}` : ''} since the hit point (Theorem 2): the robot went ${Math.abs(k)} time${Math.abs(k) > 1 ? 's' : ''} round a loop that does not contain the goal (Theorem 3), and α follows.`;
        }
        return 'Leave point: U dropped back to 0, the robot heads straight for the goal (free segment).';
      }
      case 'hit':
        return `Hit point: an obstacle came within ρmax (U > 0). Law (4) blends the goal direction (Wg = ${fmt(v('Wg'))}) with sliding along the equipotential (Wt = ${fmt(v('Wt'))}); α̂ now counts the turning.`;
      default:
        break;
    }
  }
  if (v('mode') > 0.5) return `Forced boundary following, law (9): waiting until f·g > 0 (cond2) and α = ${fmt(v('alpha'))} ≤ αub = ${fmt(v('alpha_ub'))} (cond3).`;
  if (v('U') > 0) return `Near an obstacle, law (4): U = ${fmt(v('U'), 3)}; the robot blends heading to the goal (Wg = ${fmt(v('Wg'))}) and following U = UL = ${fmt(v('UL'))} (Wt = ${fmt(v('Wt'))}).`;
  return 'Free segment: no obstacle within ρmax (U = 0, Wg = 1): heading straight for the goal, law (4).';
}
