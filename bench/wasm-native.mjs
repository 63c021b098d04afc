// wasm against native, the way: rounds of `munav bench --json`
// (native, release build) and bench/wasm-bench.mjs (the wasm module under
// Node) run in turns in one sitting, each round's wasm rate divided by the
// mean of the native rates just before and just after it.
//
//   make bench-ratio        (builds both first)
//   node bench/wasm-native.mjs [--rounds N] [--seconds S] [--munav PATH]
//
// --rounds: wasm rounds (default 3); --seconds: wasm-bench.mjs's time per
// family and algorithm (default 0.25; `munav bench` times at least 0.1 s of
// each); --munav: the native binary (default target/release/munav).
//
// Prints, for every algorithm both builds run and recorder off / on, the
// median over the family defaults of the per-family median ratio, with
// the families' range, once per second of wall clock and once per second
// of CPU time (the native thread's, Node's process's; see the two
// benchmarks). On a loaded machine the wall-clock ratios move with the
// load between rounds; the CPU ratios do not count the time other
// processes hold the core.

import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.join(here, '..');

const args = process.argv.slice(2);
function option(name, fallback) {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
}
const rounds = Number(option('--rounds', '3'));
const seconds = option('--seconds', '0.25');
const munav = option('--munav', path.join(root, 'target', 'release', 'munav'));
if (!Number.isInteger(rounds) || rounds < 1) {
  console.error('wasm-native: --rounds must be a whole number ≥ 1');
  process.exit(2);
}
if (!existsSync(munav)) {
  console.error(`wasm-native: no native binary at ${munav} (run \`cargo build --release\` first)`);
  process.exit(2);
}

const run = (file, argv) =>
  JSON.parse(execFileSync(file, argv, { cwd: root, maxBuffer: 1 << 26, encoding: 'utf8' }));
const native = () => run(munav, ['bench', '--json']).steps;
const wasm = () =>
  run(process.execPath, [path.join(here, 'wasm-bench.mjs'), '--json', '--seconds', seconds]).results;

const key = (r) => `${r.algorithm}\t${r.family}\t${r.recording}`;
const index = (rows) => new Map(rows.map((r) => [key(r), r]));

// native, wasm, native, wasm, …, native.
const natives = [index(native())];
const wasms = [];
for (let round = 0; round < rounds; round++) {
  wasms.push(index(wasm()));
  natives.push(index(native()));
  console.error(`wasm-native: round ${round + 1} of ${rounds} done (load ${os.loadavg()[0].toFixed(1)})`);
}

const median = (values) => {
  const v = values.filter((x) => Number.isFinite(x)).sort((a, b) => a - b);
  if (v.length === 0) return NaN;
  const mid = v.length >> 1;
  return v.length % 2 ? v[mid] : (v[mid - 1] + v[mid]) / 2;
};

// ratios.get(algorithm \t recording) = [{ family, wall, cpu }]
const ratios = new Map();
for (const k of wasms[0].keys()) {
  const [algorithm, family, recording] = k.split('\t');
  const per = (field) =>
    median(
      wasms.map((w, r) => {
        const before = natives[r].get(k)?.[field];
        const after = natives[r + 1].get(k)?.[field];
        const value = w.get(k)?.[field];
        return value / ((before + after) / 2);
      }),
    );
  if (!natives[0].has(k)) continue;
  const group = `${algorithm}\t${recording}`;
  if (!ratios.has(group)) ratios.set(group, []);
  ratios.get(group).push({ family, wall: per('steps_per_second'), cpu: per('steps_per_cpu_second') });
}

const cell = (rows, field) => {
  const values = rows.map((r) => r[field]).filter((x) => Number.isFinite(x));
  if (values.length === 0) return 'n/a';
  return `${median(values).toFixed(2)}× (${Math.min(...values).toFixed(2)}–${Math.max(...values).toFixed(2)})`;
};

console.log(
  `wasm ÷ native, ${rounds} interleaved rounds, ${os.cpus()[0]?.model ?? 'unknown CPU'} ` +
    `(${os.cpus().length} cores), load ${os.loadavg()[0].toFixed(1)} at the end; ` +
    'median over the family defaults (range):',
);
console.log('| algorithm | recorder | wall clock | CPU time |');
console.log('|---|---|--:|--:|');
for (const [group, rows] of ratios) {
  const [algorithm, recording] = group.split('\t');
  console.log(`| ${algorithm} | ${recording === 'true' ? 'on' : 'off'} | ${cell(rows, 'wall')} | ${cell(rows, 'cpu')} |`);
}
