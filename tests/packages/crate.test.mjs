// What the crate would carry to crates.io (`cargo package --list`, offline,
// well under a second): every tracked source (with the TypeScript types the
// wasm binding embeds), Rust test with its fixtures, and example; the
// README, changelog, licences and docs; nothing of the demo, the npm
// package, the browser tests, the scripts or build output. The full `cargo package` (which builds the
// packed crate) and `cargo publish --dry-run` are release steps (README,
// "Packages").

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

test('cargo package carries the crate and nothing of the web side', () => {
  const out = execFileSync('cargo', ['package', '--list', '--allow-dirty', '--offline'], { cwd: repo, encoding: 'utf8' });
  const files = new Set(out.split('\n').filter(Boolean));
  for (const f of ['Cargo.toml', 'Cargo.lock', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE', 'docs/FORMAT.md', 'docs/JS_API.md']) {
    assert.ok(files.has(f), `the crate carries ${f}`);
  }
  // Every tracked source, Rust test (with its fixtures) and example.
  const tracked = execFileSync('git', ['ls-files', 'src', 'tests', 'examples'], { cwd: repo, encoding: 'utf8' })
    .split('\n')
    .filter((f) => f && !/^tests\/(browser|packages)\//.test(f));
  assert.ok(tracked.some((f) => f === 'src/wasm_types.d.ts') && tracked.length > 20, 'git lists the sources');
  const missing = tracked.filter((f) => !files.has(f));
  assert.deepEqual(missing, [], 'the crate carries every source, test and example');
  const foreign = [...files].filter((f) => /^(www|npm|node_modules|target|artifacts|bench|scripts|\.ci|tests\/browser|tests\/packages|docs\/figures)\/|^package(-lock)?\.json$|^docs\/[^/]*\.svg$/.test(f));
  assert.deepEqual(foreign, [], 'the crate carries nothing of the web side, the scripts or build output');
});
