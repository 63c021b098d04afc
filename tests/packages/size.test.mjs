// The size budget of the wasm module the page and the package load at start
// (issue 16: at most 150 kB gzipped, kB = 1000 bytes): www/pkg/munav_bg.wasm,
// measured as `make build` prints it (gzip -9, GNU gzip). The maps module
// (munav_maps_bg.wasm) is loaded on first use and has no budget here.
// Needs `make build` first (www/pkg/). Skipped where binaryen's wasm-opt is
// not installed: the build then leaves the module unoptimised (larger), as
// scripts/build-wasm.sh warns.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const wasm = join(here, '..', '..', 'www', 'pkg', 'munav_bg.wasm');
const BUDGET = 150_000;

function installed(command) {
  try {
    execFileSync('sh', ['-c', `command -v ${command}`], { stdio: 'ignore' });
    return true;
  } catch {
    return false;
  }
}

test(
  `the core module is at most ${BUDGET} bytes gzipped`,
  { skip: !installed('wasm-opt') && 'wasm-opt is not installed: the module is not size-optimised' },
  () => {
    const size = execFileSync('gzip', ['-9', '-c'], {
      input: readFileSync(wasm),
      maxBuffer: 1 << 24,
    }).length;
    assert.ok(
      size <= BUDGET,
      `www/pkg/munav_bg.wasm is ${size} bytes gzipped (gzip -9), over the budget of ${BUDGET} (docs/PERFORMANCE.md, "The wasm module")`,
    );
  },
);
