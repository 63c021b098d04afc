// Benchmarks the wasm build under Node: simulation steps per second for each
// algorithm on each scenario family's default scenario, through the JS API.
//
//   make build && node bench/wasm-bench.mjs [--json] [--seconds S]
//
// Each (family, algorithm) pair runs its scenario from the start, repeatedly,
// until at least S seconds (default 0.5) of stepping have been measured; a run
// that finishes (reached / unreachable / timeout) is restarted with reset().
// Steps per second = steps done / time spent inside sim.step(), with the
// recorder on (as in the demo) and off (sim.setRecording(false), the bare
// step, as `munav bench` measures natively), per second of wall clock and per
// second of the process's CPU time (process.cpuUsage(), user + system) spent
// in those calls. The wall clock also counts the time other processes hold
// the core, so on a loaded machine the CPU rate is the one to compare;
// bench/wasm-native.mjs sets both against `munav bench`.

import { readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { performance } from 'node:perf_hooks';

const here = path.dirname(fileURLToPath(import.meta.url));
const pkg = path.join(here, '..', 'www', 'pkg');

const args = process.argv.slice(2);
const json = args.includes('--json');
const secondsIndex = args.indexOf('--seconds');
const seconds = secondsIndex >= 0 ? Number(args[secondsIndex + 1]) : 0.5;
if (!(seconds > 0)) {
  console.error('wasm-bench: --seconds must be a positive number');
  process.exit(2);
}

let api;
try {
  api = await import(pathToFileURL(path.join(pkg, 'munav.js')).href);
} catch (error) {
  console.error(`wasm-bench: cannot load www/pkg/munav.js (run \`make build\` first): ${error.message}`);
  process.exit(2);
}
await api.default({ module_or_path: readFileSync(path.join(pkg, 'munav_bg.wasm')) });

const ALGORITHMS = ['munav', 'bug2-left', 'bug2-right', 'apf'];
const CHUNK = 1000;

function measure(scenario, algorithm, budget = seconds, recording = true) {
  const sim = new api.Simulation(scenario, algorithm);
  try {
    if (!recording) sim.setRecording(false);
    let steps = 0;
    let elapsed = 0;
    let cpu = 0;
    let runs = 0;
    while (elapsed < budget * 1000) {
      const c0 = process.cpuUsage();
      const t0 = performance.now();
      const done = sim.step(CHUNK);
      elapsed += performance.now() - t0;
      const c = process.cpuUsage(c0);
      cpu += (c.user + c.system) / 1e6;
      steps += done;
      if (sim.status() !== 'running') {
        runs += 1;
        sim.reset();
      }
    }
    return {
      steps,
      seconds: elapsed / 1000,
      steps_per_second: steps / (elapsed / 1000),
      cpu_seconds: cpu,
      steps_per_cpu_second: cpu > 0 ? steps / cpu : null,
      runs,
    };
  } finally {
    sim.free();
  }
}

// Warm-up: V8 first runs wasm with its baseline compiler and tiers up to
// optimised code while it runs; measure only after every path has run.
for (const family of api.presets()) {
  for (const algorithm of ALGORITHMS) measure(api.preset(family.name, {}), algorithm, 0.05);
}

const results = [];
for (const family of api.presets()) {
  const scenario = api.preset(family.name, {});
  for (const algorithm of ALGORITHMS) {
    for (const recording of [true, false]) {
      results.push({ family: family.name, algorithm, recording, ...measure(scenario, algorithm, seconds, recording) });
    }
  }
}

const machine = {
  cpu: os.cpus()[0]?.model ?? 'unknown',
  cores: os.cpus().length,
  node: process.version,
  munav: api.version(),
};

if (json) {
  console.log(JSON.stringify({ machine, results }, null, 2));
} else {
  console.log(`munav ${machine.munav} wasm, Node ${machine.node}, ${machine.cpu} (${machine.cores} cores)`);
  console.log('steps per second (thousands), family default scenarios, recorder on / off:');
  console.log(`| family | ${ALGORITHMS.join(' | ')} |`);
  console.log(`|---|${ALGORITHMS.map(() => '--:').join('|')}|`);
  const families = [...new Set(results.map((r) => r.family))];
  for (const family of families) {
    const row = ALGORITHMS.map((algorithm) => {
      const rate = (recording) =>
        (results.find((x) => x.family === family && x.algorithm === algorithm && x.recording === recording).steps_per_second / 1000).toFixed(0);
      return `${rate(true)} / ${rate(false)}`;
    });
    console.log(`| ${family} | ${row.join(' | ')} |`);
  }
}
