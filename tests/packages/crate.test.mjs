// What the crate would carry to crates.io (`cargo package --list`, offline,
// well under a second): the sources with the TypeScript types the wasm
// binding embeds, the Rust tests and examples, the README, changelog,
// licences and format reference; nothing of the demo, the npm package, the
// browser tests or build output. The full `cargo package` (which builds the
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
  const files = out.split('\n').filter(Boolean);
  for (const f of ['Cargo.toml', 'Cargo.lock', 'README.md', 'CHANGELOG.md', 'LICENSE-MIT', 'LICENSE-APACHE', 'docs/FORMAT.md', 'src/lib.rs', 'src/main.rs', 'src/wasm.rs', 'src/wasm_types.d.ts', 'tests/docs.rs', 'examples/readme_figure.rs']) {
    assert.ok(files.includes(f), `the crate carries ${f}`);
  }
  const foreign = files.filter((f) => /^(www|npm|node_modules|target|artifacts|bench|scripts|tests\/browser|tests\/npm)\/|^package(-lock)?\.json$|\.png$/.test(f));
  assert.deepEqual(foreign, [], 'the crate carries nothing of the web side or build output');
  const rust = files.filter((f) => f.startsWith('src/') && f.endsWith('.rs'));
  assert.ok(rust.length >= 10, `every source file (${rust.length})`);
});
