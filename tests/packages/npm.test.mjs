// End-to-end test of the npm package `munav` (scripts/build-npm.mjs): packed
// with `npm pack`, installed offline from the tarball into a fresh temporary
// project, and used the ways a user would, with no path edited by hand:
//   - its TypeScript types, by `tsc --noEmit` over a consumer file
//     (consumer.ts, api-keys.mjs) with the bundler and the Node resolutions;
//   - under Node: `import { Simulation } from 'munav'` runs µNav to `reached`,
//     and every returned object has exactly the keys its type declares; the
//     package README's Node example runs as written, and so do the pages
//     without a bundler of the README and docs/EMBED.md;
//   - in Chromium, from a plain HTML page with an import map (no bundler):
//     the API and the <munav-sim> element reach the goal;
//   - in Chromium, from the same page built by Vite: the same.
// Needs `make build` first (www/pkg/). About 20 s on 2 cores.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { buildNpm, moduleGraph } from '../../scripts/build-npm.mjs';
import { setup, openPage, shot } from '../browser/harness.mjs';
import { KEYS } from './api-keys.mjs';

const run = promisify(execFile);
const here = dirname(fileURLToPath(import.meta.url));
const repo = join(here, '..', '..');

let project;
let packed;
let env;

/** The demo script both browser pages run: the API to the end, then the element. */
const PAGE_SCRIPT = `
import init, { Simulation, preset, importMap, shortestLength } from 'munav';
import 'munav/munav-sim.js';

await init();
const sim = new Simulation(preset('spirals', { n: 2 }), 'munav');
while (sim.status() === 'running') sim.step(10000);
// The maps module, loaded on this first call (its own .wasm).
const map = await importMap('type octile\\nheight 2\\nwidth 3\\nmap\\n...\\n...\\n', 'movingai');
const shortest = await shortestLength(sim.scenario());
document.body.dataset.api = JSON.stringify({ ...sim.outcome(), mapWidth: map.obstacles[0].width, shortest });
sim.free();
const el = document.createElement('munav-sim');
el.id = 'sim';
el.setAttribute('preset', 'blocks');
el.setAttribute('speed', 'max');
el.setAttribute('autoplay', '');
document.body.append(el);
`;

before(async () => {
  packed = await buildNpm({ pack: true });
  project = mkdtempSync(join(tmpdir(), 'munav-consumer-'));
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  // --offline: the tarball has no dependencies, so nothing is fetched.
  await run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', packed.tarball], { cwd: project });
  env = await setup({ serve: project });
});

after(async () => {
  await env?.close();
  if (project) rmSync(project, { recursive: true, force: true });
});

test('the tarball holds the module, the glue, the types and the element, and nothing of the demo', () => {
  const installed = join(project, 'node_modules', 'munav');
  const manifest = JSON.parse(readFileSync(join(installed, 'package.json'), 'utf8'));
  assert.equal(manifest.name, 'munav');
  assert.deepEqual(manifest.dependencies ?? {}, {}, 'the package has no dependencies');
  for (const f of ['pkg/munav.js', 'pkg/munav.d.ts', 'pkg/node.js', 'pkg/maps-loader.js', 'pkg/munav_bindgen.js', 'pkg/munav_bg.wasm', 'pkg/munav_maps_bindgen.js', 'pkg/munav_maps_bg.wasm', 'munav-sim.js', 'munav-sim.d.ts', 'wasm.js', 'README.md', 'LICENSE-MIT', 'LICENSE-APACHE']) {
    assert.ok(existsSync(join(installed, f)), `${f} is in the package`);
  }
  const top = readdirSync(installed);
  for (const f of ['app.js', 'editor.js', 'index.html', 'embed.html', 'style.css', 'vendor', 'node_modules']) {
    assert.ok(!top.includes(f), `${f} (demo only) is not in the package`);
  }
  assert.ok(readFileSync(join(installed, 'pkg', 'munav_bg.wasm')).subarray(0, 4).equals(Buffer.from('\0asm')));
});

test('the types check: a strict consumer compiles, and what they must refuse is refused', async () => {
  cpSync(join(here, 'consumer.ts'), join(project, 'consumer.ts'));
  cpSync(join(here, 'api-keys.mjs'), join(project, 'api-keys.mjs'));
  const tsc = join(repo, 'node_modules', 'typescript', 'bin', 'tsc');
  for (const [moduleKind, resolution] of [['esnext', 'bundler'], ['nodenext', 'nodenext']]) {
    const config = `tsconfig.${resolution}.json`;
    writeFileSync(join(project, config), JSON.stringify({
      compilerOptions: {
        strict: true, noEmit: true, target: 'es2022', module: moduleKind, moduleResolution: resolution,
        lib: ['es2022', 'dom', 'esnext.disposable'], types: [], allowJs: true, checkJs: true, skipLibCheck: false,
      },
      files: ['consumer.ts', 'api-keys.mjs'],
    }));
    try {
      await run(process.execPath, [tsc, '-p', config], { cwd: project });
    } catch (err) {
      assert.fail(`tsc (${resolution} resolution) found errors:\n${err.stdout}${err.stderr}`);
    }
  }
});

test("under Node, `import { Simulation } from 'munav'` runs µNav to the goal, and the objects match their types", async () => {
  writeFileSync(join(project, 'node-run.mjs'), `
import { Simulation, preset, presets, munavDefaults, memory, version, validateScenario, importMap, parseScen, shortestLength } from 'munav';
const sim = new Simulation(preset('spirals', { n: 2 }), 'munav');
while (sim.status() === 'running') sim.step(10000);
// Read at once: a later call that grows the module's memory detaches the view (docs/JS_API.md).
const xy = new Float64Array(memory().buffer, sim.trajectoryPtr(), sim.trajectoryLen());
const last = [xy.at(-2), xy.at(-1)];
const keys = (o) => Object.keys(o).sort();
const scenarios = presets().map((p) => preset(p.name));
const [unknownType = ''] = validateScenario({ version: 1, start: [0, 0], goal: [1, 1], obstacles: [{ type: 'no-such-type' }] });
let unknown = '';
try { new Simulation(preset('empty'), 'no-such-algorithm'); } catch (e) { unknown = e.message; }
// The maps module (read from next to node.js on the first call).
async function maps() {
  const map = await importMap('type octile\\nheight 1\\nwidth 4\\nmap\\n....\\n', 'movingai', { start: [0, 0], goal: [3, 0] });
  const problems = await parseScen('version 1\\n0\\tm.map\\t4\\t1\\t0\\t0\\t3\\t0\\t3\\n');
  let refused = '';
  try { await importMap('', 'no-such-kind'); } catch (e) { refused = e.message; }
  return { width: map.obstacles[0].width, problems: problems.length, shortest: await shortestLength(map), refused };
}
const algorithms = {};
for (const a of process.argv.slice(2)) {
  try { algorithms[a] = new Simulation(preset('empty'), a).algorithm(); } catch (e) { algorithms[a] = e.message; }
}
console.log(JSON.stringify({
  outcome: sim.outcome(), version: version(), last, len: sim.len(),
  keys: {
    outcome: keys(sim.outcome()), state: keys(sim.state()), munavParams: keys(munavDefaults()), munavExtensions: keys(munavDefaults().extensions),
    presetInfo: [...new Set(presets().flatMap(keys))].sort(),
    presetParam: [...new Set(presets().flatMap((p) => p.params.flatMap(keys)))].sort(),
    fieldSample: keys(sim.sampleField({ min: [0, 0], max: [4, 4] }, 4, 4)),
  },
  scenarios: scenarios.map((s) => ({
    keys: keys(s), robot: keys(s.robot), sensor: keys(s.sensor), bounds: s.bounds ? keys(s.bounds) : null,
    obstacles: s.obstacles.map((o) => [o.type, keys(o), o.motion ? [o.motion.type, keys(o.motion)] : null]),
  })),
  unknown, unknownType, algorithms, maps: await maps(),
}));
sim.free();
`);
  const { stdout } = await run(process.execPath, ['node-run.mjs', ...KEYS.algorithms], { cwd: project });
  const r = JSON.parse(stdout);
  assert.equal(r.outcome.status, 'reached');
  assert.ok(r.outcome.steps > 100, `a real run (${r.outcome.steps} steps)`);
  assert.equal(r.len, r.outcome.steps + 1, 'every step recorded, from sample 0');
  const manifest = JSON.parse(readFileSync(join(project, 'node_modules', 'munav', 'package.json'), 'utf8'));
  assert.equal(r.version, manifest.version, "version() is the package's version");
  assert.equal(r.maps.width, 4, 'importMap (the maps module) imports a map under Node');
  assert.equal(r.maps.problems, 1, 'parseScen reads a .scen');
  assert.ok(r.maps.shortest > 2 && r.maps.shortest < 4, `shortestLength on the imported map (${r.maps.shortest})`);
  assert.match(r.maps.refused, /^kind: unknown map kind/, 'a refusal rejects with the field named');
  for (const [name, keys] of Object.entries(r.keys)) {
    assert.deepEqual(keys, KEYS[name], `the keys of ${name} are those its type declares (src/wasm_types.d.ts, tests/packages/api-keys.mjs)`);
  }
  const allowed = new Set(KEYS.scenario);
  for (const s of r.scenarios) {
    for (const k of s.keys) assert.ok(allowed.has(k), `scenario field ${k} is declared in ResolvedScenario`);
    for (const k of ['version', 'start', 'goal', 'obstacles', 'robot', 'sensor', 'dt', 'seed', 'max_steps', 'goal_tolerance']) {
      assert.ok(s.keys.includes(k), `a resolved scenario has ${k}`);
    }
    for (const k of s.robot) assert.ok(KEYS.robot.includes(k), `robot.${k} is declared`);
    assert.deepEqual(s.sensor, KEYS.sensor);
    if (s.bounds) assert.deepEqual(s.bounds, KEYS.bounds);
    for (const [type, keys, motion] of s.obstacles) {
      assert.ok(type in KEYS.obstacles, `obstacle type ${type} is declared in Obstacle`);
      // `motion` is the one optional key of an obstacle.
      assert.deepEqual([...new Set([...keys, 'motion'])].sort(), KEYS.obstacles[type], `the keys of a ${type} obstacle`);
      if (motion) {
        const [kind, motionKeys] = motion;
        assert.ok(kind in KEYS.motions, `motion type ${kind} is declared in Motion`);
        for (const k of motionKeys) assert.ok(KEYS.motions[kind].includes(k), `${kind} motion key ${k} is declared`);
      }
    }
  }
  // Obstacle: every type the module knows (the one its error lists) is declared.
  const types = [...r.unknownType.slice(r.unknownType.indexOf('expected')).matchAll(/`([a-z0-9_-]+)`/g)].map((m) => m[1]);
  assert.ok(types.length >= 4, `the error lists the obstacle types: ${r.unknownType}`);
  assert.deepEqual(types.sort(), Object.keys(KEYS.obstacles).sort(), 'Obstacle lists every obstacle type the module knows (src/wasm_types.d.ts)');
  // AlgorithmName: every declared name runs, and every name the module knows is declared.
  for (const a of KEYS.algorithms) assert.equal(r.algorithms[a], a, `algorithm ${a} runs`);
  const listed = r.unknown.slice(r.unknown.indexOf('expected')).match(/[a-z][a-z0-9-]*/g).filter((w) => !['expected', 'or'].includes(w));
  assert.ok(listed.length >= 2, `the error lists the algorithms: ${r.unknown}`);
  assert.deepEqual([...listed].sort(), KEYS.algorithms, 'AlgorithmName lists every algorithm the module knows');
});

test("the package README's Node example runs as written in the installed package", async () => {
  const readme = readFileSync(join(project, 'node_modules', 'munav', 'README.md'), 'utf8');
  const section = readme.split('## Under Node')[1]?.split('\n## ')[0] ?? '';
  const code = section.match(/^```js\n([\s\S]*?)^```/m)?.[1];
  assert.ok(code, "the package README's \"Under Node\" section has a JavaScript example");
  writeFileSync(join(project, 'readme-node.mjs'), code);
  const { stdout } = await run(process.execPath, ['readme-node.mjs'], { cwd: project });
  // It prints the outcome as its comment says: `{ status: 'reached', reached: true, steps: …, path_length: …, … }`.
  assert.match(stdout.split(/\s+/).join(' '), /^\{ status: 'reached', reached: true, steps: \d+, path_length: [\d.]+, /, `it printed:\n${stdout}`);
});

test("the pages without a bundler of the package's README and docs/EMBED.md work as written, served from the project's root", async () => {
  const doc = (f) => readFileSync(join(project, 'node_modules', 'munav', f), 'utf8');
  const pages = [
    ['README.md', doc('README.md').split('## In a browser, without a bundler')[1]?.split('\n## ')[0]],
    ['docs/EMBED.md', doc('docs/EMBED.md').split('From the npm package instead')[1]?.split('\n## ')[0]],
  ];
  for (const [file, section] of pages) {
    const html = section?.match(/^```html\n([\s\S]*?)^```/m)?.[1];
    assert.ok(html?.includes('<munav-sim'), `${file}'s page without a bundler has the element`);
    // The icon link only keeps the browser's request for /favicon.ico out of the errors.
    writeFileSync(join(project, 'doc-page.html'), `<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,">\n${html}`);
    const { page, context, errors } = await openPage(env, 'doc-page.html');
    try {
      // autoplay: the element loads its world and steps it.
      await page.waitForFunction(() => (document.querySelector('munav-sim')?.outcome?.steps ?? 0) > 0, null, { timeout: 60000 });
      assert.notEqual(await page.getAttribute('munav-sim', 'data-status'), 'error', file);
      assert.deepEqual(errors, [], `${file}: no console error, no missing file`);
    } finally {
      await context.close();
    }
  }
});

async function runPage(path, name) {
  const { page, context, errors } = await openPage(env, path);
  await page.waitForFunction(() => document.body.dataset.api, null, { timeout: 30000 });
  const api = JSON.parse(await page.evaluate(() => document.body.dataset.api));
  assert.equal(api.status, 'reached', 'the API runs µNav to the goal');
  assert.equal(api.mapWidth, 3, 'importMap loads the maps module and imports a map');
  assert.ok(api.shortest > 0 && api.shortest <= api.path_length, `shortestLength answers (${api.shortest} m)`);
  await page.waitForSelector('munav-sim[data-phase="finished"]', { timeout: 60000 });
  assert.equal(await page.getAttribute('munav-sim', 'data-status'), 'reached', 'the element runs µNav to the goal');
  assert.equal(await page.evaluate(() => document.getElementById('sim').outcome.status), 'reached');
  // The packed element finds its worker (sim-worker.js and its copy of the module) there too.
  assert.equal(await page.evaluate(() => document.getElementById('sim').runner.remote), true, 'the element stepped its run in its worker');
  await shot(page, name);
  assert.deepEqual(errors, [], 'no console error, no missing file');
  await context.close();
}

test('in Chromium, a plain page with an import map and no bundler runs the API and the element', async () => {
  writeFileSync(join(project, 'index.html'), `<!doctype html>
<meta charset="utf-8"><title>munav from node_modules</title><link rel="icon" href="data:,">
<script type="importmap">
{ "imports": { "munav": "./node_modules/munav/pkg/munav.js", "munav/": "./node_modules/munav/" } }
</script>
<script type="module">${PAGE_SCRIPT}</script>
<body></body>`);
  await runPage('index.html', 'npm-import-map');
});

test('in Chromium, the same page built by Vite runs the API and the element', async () => {
  const app = join(project, 'vite-app');
  mkdirSync(app, { recursive: true });
  writeFileSync(join(app, 'main.js'), PAGE_SCRIPT);
  writeFileSync(join(app, 'index.html'), `<!doctype html>
<meta charset="utf-8"><title>munav with Vite</title><link rel="icon" href="data:,">
<script type="module" src="./main.js"></script>
<body></body>`);
  const { build } = await import('vite');
  // The defaults, except a relative base (the page is served from a sub-folder) and a target with top-level await.
  await build({ root: app, configFile: false, logLevel: 'error', base: './', build: { outDir: 'dist', emptyOutDir: true, target: 'es2022' } });
  const assets = readdirSync(join(app, 'dist', 'assets'));
  assert.equal(assets.filter((f) => f.endsWith('.wasm')).length, 2, `Vite emitted both wasm files (${assets.join(', ')})`);
  await runPage('vite-app/dist/index.html', 'npm-vite');
});

test('the package follows the element\'s imports, and refuses what it cannot carry', async () => {
  const base = mkdtempSync(join(tmpdir(), 'munav-graph-'));
  try {
    const write = (f, text) => {
      mkdirSync(dirname(join(base, f)), { recursive: true });
      writeFileSync(join(base, f), text);
    };
    write('el.js', "import { b } from './lib/b.js';\nexport const el = () => import('./pkg/munav.js');\n");
    write('lib/b.js', "import './c.js';\nexport const b = new URL('./d.json', import.meta.url);\n");
    write('lib/c.js', 'export {};\n');
    write('lib/d.json', '{}');
    assert.deepEqual(await moduleGraph('el.js', {}, base), ['el.js', 'lib/b.js', 'lib/c.js', 'lib/d.json']);
    write('bare.js', "import { x } from 'left-pad';\n");
    await assert.rejects(moduleGraph('bare.js', {}, base), /imports 'left-pad': add "left-pad" to the dependencies/);
    assert.deepEqual(await moduleGraph('bare.js', { 'left-pad': '^1' }, base), ['bare.js']);
    write('computed.js', "const name = 'x';\nimport(`./${name}.js`);\n");
    await assert.rejects(moduleGraph('computed.js', {}, base), /computed import/);
    write('vendored.js', "import u from './vendor/uPlot.esm.js';\n");
    await assert.rejects(moduleGraph('vendored.js', {}, base), /a copy of an npm package/);
    write('missing.js', "import './nowhere.js';\n");
    await assert.rejects(moduleGraph('missing.js', {}, base), /nowhere.js does not exist/);
    write('outside.js', "import '../../etc/x.js';\n");
    await assert.rejects(moduleGraph('outside.js', {}, base), /outside www/);
  } finally {
    rmSync(base, { recursive: true, force: true });
  }
});
