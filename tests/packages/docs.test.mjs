// The documentation's JavaScript, run as written:
//   - the README's summary of the JavaScript API runs in a page of www/
//     (headless Chromium), as written;
//   - the README's Node example (`try.mjs`, beside the repository's www/)
//     prints what the README says it prints, and docs/JS_API.md's
//     zero-copy views read a simulation's trajectory and channel;
//   - docs/EMBED.md's list of the files to publish for <munav-sim> names
//     every module the element imports (scripts/build-npm.mjs `moduleGraph`,
//     the list the npm package is made from) and the package files they
//     load at start.
// Needs `make build` first (www/pkg/).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { moduleGraph } from '../../scripts/build-npm.mjs';
import { setup, openPage } from '../browser/harness.mjs';

const run = promisify(execFile);
const here = dirname(fileURLToPath(import.meta.url));
const repo = join(here, '..', '..');
const read = (f) => readFileSync(join(repo, f), 'utf8');

/** The code blocks of `text` that open with the fence `opener`, with the text before each. */
export function codeBlocks(text, opener) {
  const out = [];
  const re = new RegExp('^' + opener.replace(/[.*+?^${}()|[\]\\]/g, '\\$&') + '\\n([\\s\\S]*?)^```', 'gm');
  for (const m of text.matchAll(re)) out.push({ code: m[1], before: text.slice(0, m.index), after: text.slice(m.index + m[0].length) });
  return out;
}

/** `text` with every run of whitespace one space (quoted output wraps in the Markdown). */
const words = (text) => text.split(/\s+/).join(' ');

/**
 * Whether `printed` is what `quoted` quotes: the same words, where a `…` in
 * the quote stands for the rest of a number (digits cut).
 */
export function quotes(quoted, printed) {
  const pattern = quoted
    .split('…')
    .map((part) => part.replace(/[.*+?^${}()|[\]\\]/g, '\\$&'))
    .join('\\d*');
  return new RegExp(pattern).test(printed);
}

test("the README's Node example prints what the README says", async () => {
  const readme = read('README.md');
  const block = codeBlocks(readme, '```js').find((b) => b.before.slice(-400).includes('`try.mjs`'));
  assert.ok(block, 'the README has a `try.mjs` example');
  // What the README says it prints: the `…` quotes after "It prints".
  const said = words(block.after.slice(0, 1200)).split('It prints ')[1];
  assert.ok(said, 'the README says what the example prints');
  const expected = [...said.split('(`tests/docs.rs`')[0].matchAll(/`([^`]+)`/g)].map((m) => m[1]);
  assert.equal(expected.length, 2, `two quoted outputs: ${said.slice(0, 300)}`);
  const dir = mkdtempSync(join(tmpdir(), 'munav-try-'));
  try {
    // "save this as try.mjs in the repository's root": beside www/.
    symlinkSync(join(repo, 'www'), join(dir, 'www'));
    writeFileSync(join(dir, 'try.mjs'), block.code);
    const { stdout } = await run(process.execPath, ['try.mjs'], { cwd: dir });
    const printed = words(stdout);
    for (const e of expected) assert.ok(quotes(e, printed), `the README says it prints \`${e}\`; it printed:\n${stdout}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("docs/JS_API.md's zero-copy views run as written on a simulation", async () => {
  const api = read('docs/JS_API.md');
  const block = codeBlocks(api.split('### Buffer layout')[1] ?? '', '```js')[0]?.code;
  assert.ok(block?.includes('memory().buffer'), 'JS_API.md shows how to view the buffers');
  const dir = mkdtempSync(join(tmpdir(), 'munav-views-'));
  try {
    writeFileSync(join(dir, 'views.mjs'), `import { Simulation, preset, memory } from ${JSON.stringify(join(repo, 'www', 'pkg', 'node.js'))};
const sim = new Simulation(preset('spirals'), 'munav');
sim.step(200);
${block}
console.log(JSON.stringify({ xy: xy.length, U: U.length, len: sim.len(), last: [xy.at(-2), xy.at(-1)], x: sim.state().x, y: sim.state().y, u: U.at(-1), state: sim.state().telemetry.U }));
`);
    const { stdout } = await run(process.execPath, ['views.mjs'], { cwd: dir });
    const r = JSON.parse(stdout);
    assert.equal(r.xy, 2 * r.len);
    assert.equal(r.U, r.len);
    assert.deepEqual(r.last, [r.x, r.y], 'the trajectory view ends at the robot');
    assert.equal(r.u, r.state, "the U view's last sample is U now");
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("docs/EMBED.md's files to publish are the element's imports", async () => {
  const embed = read('docs/EMBED.md');
  const section = embed.split('## Publishing `www/`')[1]?.split('\n## ')[0];
  assert.ok(section, 'docs/EMBED.md has "Publishing `www/`"');
  const named = new Set([...section.matchAll(/`([\w./-]+\.(?:js|wasm))`/g)].map((m) => m[1]));
  const modules = (await moduleGraph('munav-sim.js', {})).filter((f) => f.endsWith('.js'));
  for (const m of modules) assert.ok(named.has(m), `docs/EMBED.md does not name ${m}, which munav-sim.js imports`);
  // The package entry the element loads (wasm.js imports pkg/munav.js) and
  // what that entry imports at start; the maps module is loaded only by the
  // map functions, which the element does not call.
  const pkg = new Set(['munav.js', 'munav_bg.wasm']);
  for (const m of read('npm/entries/munav.js').matchAll(/^(?:import|export)[^'\n]*from '\.\/([\w.-]+)'/gm)) pkg.add(m[1]);
  for (const f of pkg) assert.ok(named.has(f), `docs/EMBED.md does not name pkg/${f}, which the element loads at start`);
  for (const f of named) {
    assert.ok(modules.includes(f) || f.startsWith('pkg/') || pkg.has(f) || /^munav_maps/.test(f), `docs/EMBED.md names ${f}, which the element does not load`);
  }
});

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

test("the README's summary of the JavaScript API runs in a page as written", async () => {
  const readme = read('README.md');
  const api = readme.split('## The JavaScript API')[1];
  const code = codeBlocks(api, '```js')[0]?.code;
  assert.ok(code?.includes("from './pkg/munav.js'"), 'the README summarises the API for a page beside pkg/');
  const html = `<!doctype html><meta charset="utf-8"><body><script type="module">
${code}
document.body.dataset.done = 'yes';
</script>`;
  const { page, context, errors } = await openPage(env, 'readme-api.html', undefined, {
    prepare: (ctx) => ctx.route('**/readme-api.html', (route) => route.fulfill({ contentType: 'text/html', body: html })),
  });
  try {
    await page.waitForFunction(() => document.body?.dataset.done === 'yes', null, { timeout: 30000 }).catch((err) => {
      throw new Error(`the README's example did not run to its end: ${errors.join('; ') || err.message}`);
    });
    assert.deepEqual(errors, []);
  } finally {
    await context.close();
  }
});
