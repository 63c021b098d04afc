// "Try to trap it": every algorithm on the current world, run to completion
// in slices of a few milliseconds (between which the thread handles its
// messages, or the page draws and takes input), with a bound on the
// wall-clock time. The page runs it in a worker (trap-worker.js), so its own
// frames are not touched; `runAll` here is the loop itself, also usable on
// the main thread. The result is one row per algorithm: outcome, steps, path
// length, Ω and path ÷ shortest path.

/** Real time (ms) one slice may step before handing the page back. */
const SLICE_MS = 12;
/**
 * Largest number of steps per wasm call. The size adapts to the world's cost
 * per step, but that cost changes along a run (open space vs. many walls in
 * range), so one call is kept short: at ~20 µs a step, 1000 steps are 20 ms.
 */
const MAX_CHUNK = 1000;
/** Default bound (ms) on the whole comparison. */
export const TRAP_TIME_LIMIT_MS = 20000;

/** Yields to the browser (a macrotask, so rendering and input run in between). */
function yieldToPage() {
  return new Promise((resolve) => {
    setTimeout(resolve, 0);
  });
}

/**
 * Runs `algorithms` on `scenario` until each has an outcome or `timeLimitMs`
 * has passed; µNav-type algorithms get `params`. `onProgress(rows)` is called
 * after each slice; `signal.aborted` (an AbortSignal) stops early. Resolves to
 * the rows: {algorithm, status, steps, path_length, shortest_length,
 * stopped} where `stopped` says the time limit (or the user) ended the run
 * before its outcome. Throws when the module refuses the scenario.
 */
export async function runAll(mod, scenario, algorithms, params, opts = {}) {
  const timeLimitMs = opts.timeLimitMs ?? TRAP_TIME_LIMIT_MS;
  const sims = [];
  try {
    for (const algorithm of algorithms) {
      const p = algorithm.startsWith('munav') ? params : undefined;
      sims.push({ algorithm, sim: new mod.Simulation(scenario, algorithm, p), chunk: 100 });
    }
    const t0 = performance.now();
    let stopped = false;
    for (;;) {
      const going = sims.filter((s) => s.sim.status() === 'running');
      // The slice is shared between the runs still going; each steps in
      // chunks sized so that one chunk takes a fraction of its share.
      const share = SLICE_MS / Math.max(1, going.length);
      for (const s of going) {
        const start = performance.now();
        while (s.sim.status() === 'running' && performance.now() - start < share) {
          const c0 = performance.now();
          s.sim.step(s.chunk);
          const took = performance.now() - c0;
          if (took < share / 4) s.chunk = Math.min(MAX_CHUNK, s.chunk * 2);
          else if (took > share) s.chunk = Math.max(1, Math.floor(s.chunk / 2));
        }
      }
      const rows = sims.map((s) => rowOf(s, false));
      opts.onProgress?.(rows, performance.now() - t0);
      if (sims.every((s) => s.sim.status() !== 'running')) break;
      if (opts.signal?.aborted || performance.now() - t0 > timeLimitMs) {
        stopped = true;
        break;
      }
      await yieldToPage();
    }
    // One world for every run: its shortest path is asked of the module once
    // (the maps module, loaded on this first call; a module without it, or a
    // refusal, leaves the column empty).
    let l;
    if (typeof mod.shortestLength === 'function' && sims.length) {
      try {
        l = await mod.shortestLength(sims[0].sim.scenario());
      } catch {
        l = undefined;
      }
    }
    const shortest = Number.isFinite(l) ? l : null;
    return sims.map((s) => rowOf(s, stopped, shortest));
  } finally {
    for (const s of sims) s.sim.free();
  }
}

function rowOf(s, stopped, shortest = null) {
  const o = s.sim.outcome();
  const status = s.sim.status();
  return {
    algorithm: s.algorithm,
    status,
    reached: status === 'reached',
    steps: o.steps,
    path_length: o.path_length,
    // The core's shortest collision-free path length (m), where it computes one.
    shortest_length: shortest,
    stopped: stopped && status === 'running',
  };
}

/**
 * Ω of each row, as the paper defines it for µNav: steps / mean steps of Bug2
 * left and Bug2 right, only when both Bug2 runs and the row itself reached
 * the goal (the paper counts reached runs only); otherwise null.
 */
export function omegaOf(rows) {
  const bugs = ['bug2-left', 'bug2-right'].map((a) => rows.find((r) => r.algorithm === a));
  const usable = bugs.every((b) => b?.reached);
  const mean = usable ? (bugs[0].steps + bugs[1].steps) / 2 : NaN;
  return rows.map((r) => (usable && r.reached && mean > 0 ? r.steps / mean : null));
}

/** path ÷ shortest path of a row that reached, or null when unknown. */
export function stretchOf(row) {
  if (!row.reached || !(row.shortest_length > 0)) return null;
  return row.path_length / row.shortest_length;
}
