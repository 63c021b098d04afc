// The page's U = UL contour: its own marching squares (www/geometry.js
// `contour`) against d3-contour (npm, a dev dependency for this comparison
// only) on the page's real grids: each family's default world sampled by
// the wasm module's sampleField at the page's resolution (160 cells on the
// long side, as www/state.js), at the default UL and at 4 × UL.
//
//   make build && node bench/contour-bench.mjs [--json]
//
// Each cell of the table is the median over 7 rounds of 20 calls (ms per
// call); d3's time includes mapping its rings to world coordinates, as the
// page would. Wall-clock numbers: they depend on the machine and its load
// (printed). The page keeps its own version while it is the faster one
// (docs/PERFORMANCE.md); it recomputes the contour only when UL moves
// the line by more than half a pixel, so either costs a few ms now and then.

import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { performance } from 'node:perf_hooks';
import { contours } from 'd3-contour';
import { contour, sceneBox } from '../www/geometry.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const json = process.argv.includes('--json');
let api;
try {
  api = await import(pathToFileURL(path.join(here, '..', 'www', 'pkg', 'node.js')).href);
} catch (error) {
  console.error(`contour-bench: cannot load www/pkg/node.js (run \`make build\` first): ${error.message}`);
  process.exit(2);
}

/** The page's heat-map resolution (cells on the long side; www/state.js). */
const FIELD_CELLS = 160;
const ROUNDS = 7;
const CALLS = 20;

const perCall = (f) => {
  const t0 = performance.now();
  for (let k = 0; k < CALLS; k++) f();
  return (performance.now() - t0) / CALLS;
};
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const results = [];
for (const family of api.presets()) {
  const scenario = api.preset(family.name, {});
  const sim = new api.Simulation(scenario, 'munav');
  const box = sceneBox(scenario);
  const w = box.max[0] - box.min[0];
  const h = box.max[1] - box.min[1];
  const cols = Math.max(8, Math.round(w >= h ? FIELD_CELLS : (FIELD_CELLS * w) / h));
  const rows = Math.max(8, Math.round(h >= w ? FIELD_CELLS : (FIELD_CELLS * h) / w));
  const field = sim.sampleField({ min: box.min, max: box.max }, cols, rows);
  sim.free();
  const values = Float64Array.from(field.values);
  const dx = w / cols;
  const dy = h / rows;
  const at = (i, j) => [box.min[0] + (i + 0.5) * dx, box.min[1] + (j + 0.5) * dy];
  for (const ul of [field.ul, 4 * field.ul]) {
    let segments = 0;
    let points = 0;
    const ours = () => {
      segments = contour(values, cols, rows, ul, at).length / 4;
    };
    const generator = contours().size([cols, rows]).thresholds([ul]);
    const world = new Float64Array(2);
    const theirs = () => {
      const [multi] = generator(values);
      points = 0;
      for (const polygon of multi.coordinates) {
        for (const ring of polygon) {
          for (const [x, y] of ring) {
            world[0] = box.min[0] + x * dx;
            world[1] = box.min[1] + y * dy;
            points += 1;
          }
        }
      }
    };
    ours();
    theirs();
    const a = [];
    const b = [];
    for (let r = 0; r < ROUNDS; r++) {
      a.push(perCall(ours));
      b.push(perCall(theirs));
    }
    results.push({ family: family.name, cols, rows, ul, ours_ms: median(a), segments, d3_ms: median(b), ring_points: points });
  }
}

const machine = { cpu: os.cpus()[0]?.model ?? 'unknown', cores: os.cpus().length, node: process.version, load: os.loadavg()[0] };
if (json) {
  console.log(JSON.stringify({ machine, results }, null, 2));
} else {
  console.log(`${machine.cpu} (${machine.cores} cores), Node ${machine.node}, load average ${machine.load.toFixed(1)}`);
  console.log('| world | grid | UL | ours (ms, segments) | d3-contour (ms, ring points) | d3 ÷ ours |');
  console.log('|---|---|--:|--:|--:|--:|');
  for (const r of results) {
    console.log(
      `| ${r.family} | ${r.cols} × ${r.rows} | ${r.ul.toPrecision(3)} | ${r.ours_ms.toFixed(2)}, ${r.segments} | ${r.d3_ms.toFixed(2)}, ${r.ring_points} | ${(r.d3_ms / r.ours_ms).toFixed(2)} |`,
    );
  }
  const ratios = results.map((r) => r.d3_ms / r.ours_ms);
  console.log(`median d3 ÷ ours: ${median(ratios).toFixed(2)} (range ${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)})`);
}
