// The worker behind "Try to trap it": its own copy of the wasm module
// (instantiated from the page's compiled module when the message brings it,
// wasm.js `sharedModule`; else loaded from its file) runs every algorithm on
// the world it is sent (trap.js `runAll`), reporting progress at most every
// PROGRESS_MS. Messages in: {scenario, algorithms, params, timeLimitMs,
// module}; out: {kind: 'progress', rows, ms},
// {kind: 'done', rows} or {kind: 'error', message}. The page stops it early
// with `terminate()`.

import init, * as munav from './pkg/munav.js';
import { runAll } from './trap.js';

/** Least time (ms) between two progress messages. */
const PROGRESS_MS = 100;

let ready = null;

self.onmessage = async (e) => {
  const { scenario, algorithms, params, timeLimitMs, module } = e.data;
  try {
    ready ??= module ? init({ module_or_path: module }).catch(() => init()) : init();
    await ready;
    let last = -Infinity;
    const rows = await runAll(munav, scenario, algorithms, params, {
      timeLimitMs,
      onProgress: (partial, ms) => {
        if (ms - last < PROGRESS_MS) return;
        last = ms;
        self.postMessage({ kind: 'progress', rows: partial, ms });
      },
    });
    self.postMessage({ kind: 'done', rows });
  } catch (err) {
    self.postMessage({ kind: 'error', message: String(err?.message ?? err) });
  }
};
