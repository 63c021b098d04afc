// Assembles the npm package `munav` into target/npm/munav/ from the wasm
// package in www/pkg/ (built by scripts/build-wasm.sh, `make build`) and the
// <munav-sim> element, and with `--pack` packs it (`npm pack`) into
// target/npm/munav-VERSION.tgz.
//
//   node scripts/build-npm.mjs [--pack]
//   import { buildNpm } from './scripts/build-npm.mjs';  // → { dir, files, tarball? }
//
// The package keeps www/'s layout, so every relative URL in the modules
// (the element's `./pkg/munav.js`, the glue's `munav_bg.wasm`) resolves the
// same way in the demo and in an installed package:
//
//   package.json README.md CHANGELOG.md LICENSE-MIT LICENSE-APACHE
//   docs/    JS_API.md FORMAT.md EMBED.md
//   pkg/     munav.js munav.d.ts   browser and bundler entry (call init())
//            node.js node.d.ts     Node entry (instantiated on import)
//            maps-loader.js        the maps functions both entries share
//            munav_bindgen.js munav_bindgen.d.ts munav_bg.wasm   the core module
//            munav_maps_bindgen.js munav_maps_bindgen.d.ts munav_maps_bg.wasm
//                                  the maps module (loaded on first use)
//   munav-sim.js munav-sim.d.ts    the element, and the modules it imports
//
// The element's modules are found by following its imports (es-module-lexer)
// rather than listed, so a module the element starts importing is packaged
// without an edit here; a bare import (an npm package) must be one of the
// manifest's `dependencies` (a dependency, not a copy: an import of
// www/vendor/ is refused), and a computed import is refused. Today the
// element imports no npm package (uPlot is the demo page's, through
// plots.js), so the package has no dependencies. The manifest
// is npm/package.json with `files` written from what was copied; its version
// must be the crate's (Cargo.toml): one release, one number.

import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { init, parse } from 'es-module-lexer';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const www = join(root, 'www');

/** The generated files of www/pkg/ that the package carries. */
const PKG_FILES = [
  'munav.js', 'munav.d.ts', 'node.js', 'node.d.ts', 'maps-loader.js', 'munav_bindgen.js', 'munav_bindgen.d.ts', 'munav_bg.wasm',
  'munav_maps_bindgen.js', 'munav_maps_bindgen.d.ts', 'munav_maps_bg.wasm',
];
/** The element's entry module, relative to www/. */
const ELEMENT = 'munav-sim.js';
/** Files of the repository copied to the package's root. */
const ROOT_FILES = [
  ['npm/README.md', 'README.md'], ['CHANGELOG.md', 'CHANGELOG.md'], ['LICENSE-MIT', 'LICENSE-MIT'], ['LICENSE-APACHE', 'LICENSE-APACHE'],
  ['npm/munav-sim.d.ts', 'munav-sim.d.ts'], ['docs/JS_API.md', 'docs/JS_API.md'], ['docs/FORMAT.md', 'docs/FORMAT.md'], ['docs/EMBED.md', 'docs/EMBED.md'],
];

/** The `[package]` version of Cargo.toml. */
export function crateVersion() {
  const toml = readFileSync(join(root, 'Cargo.toml'), 'utf8');
  const section = toml.split(/^\[/m).find((s) => s.startsWith('package]'));
  const m = section?.match(/^version\s*=\s*"([^"]+)"/m);
  if (!m) throw new Error('build-npm: no version in the [package] section of Cargo.toml');
  return m[1];
}

/**
 * Every module under `base` (www/) that `entry` (relative to `base`)
 * imports, directly or not, itself included, as paths relative to `base`;
 * modules under pkg/ are left out (they are copied as PKG_FILES). Throws on
 * a computed import, an import leaving `base` or of vendor/, a missing file,
 * or a bare import not in `deps`.
 */
export async function moduleGraph(entry, deps, base = www) {
  await init;
  const seen = new Set();
  const todo = [entry];
  while (todo.length) {
    const rel = todo.pop();
    if (seen.has(rel)) continue;
    seen.add(rel);
    const file = join(base, rel);
    if (!existsSync(file)) throw new Error(`build-npm: ${rel} is imported but www/${rel} does not exist`);
    const source = readFileSync(file, 'utf8');
    const [imports] = parse(source, rel);
    const specifiers = [];
    for (const imp of imports) {
      if (imp.type === 'import-meta') continue;
      if (typeof imp.specifier !== 'string' || imp.glob) {
        throw new Error(`build-npm: www/${rel} has a computed import (${source.slice(imp.importStart, imp.importEnd)}); a bundler cannot follow it`);
      }
      specifiers.push(imp.specifier);
    }
    // Assets referenced the way bundlers understand: new URL('./x', import.meta.url).
    for (const m of source.matchAll(/new URL\(\s*(['"])([^'"]+)\1\s*,\s*import\.meta\.url\s*\)/g)) specifiers.push(m[2]);
    for (const spec of specifiers) {
      if (spec.startsWith('./') || spec.startsWith('../')) {
        const target = relative(base, resolve(dirname(file), spec));
        if (target.startsWith('..') || target.startsWith(sep)) throw new Error(`build-npm: www/${rel} imports ${spec}, outside www/`);
        if (target.split(sep)[0] === 'pkg') continue;
        if (target.split(sep)[0] === 'vendor') {
          throw new Error(`build-npm: www/${rel} imports ${spec}, a copy of an npm package (scripts/vendor.mjs): the package would carry a second copy of it; import it by its name instead, add it to the dependencies of npm/package.json, and map the name in the demo pages' import map`);
        }
        todo.push(target.split(sep).join('/'));
      } else if (!spec.startsWith('node:')) {
        const name = spec.startsWith('@') ? spec.split('/').slice(0, 2).join('/') : spec.split('/')[0];
        if (!(name in deps)) throw new Error(`build-npm: www/${rel} imports '${spec}': add "${name}" to the dependencies of npm/package.json`);
      }
    }
  }
  return [...seen].sort();
}

/** Builds target/npm/munav/ (and, with `pack`, the tarball); returns what it made. */
export async function buildNpm({ pack = false } = {}) {
  const manifest = JSON.parse(readFileSync(join(root, 'npm', 'package.json'), 'utf8'));
  const version = crateVersion();
  if (manifest.version !== version) {
    throw new Error(`build-npm: npm/package.json has version ${manifest.version} but Cargo.toml has ${version}; release both with one number`);
  }
  for (const f of PKG_FILES) {
    if (!existsSync(join(www, 'pkg', f))) throw new Error(`build-npm: www/pkg/${f} is missing: run \`make build\` first`);
  }
  const modules = await moduleGraph(ELEMENT, manifest.dependencies ?? {});

  const outRoot = join(root, 'target', 'npm');
  const dir = join(outRoot, 'munav');
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(join(dir, 'pkg'), { recursive: true });
  const files = [];
  const copy = (from, to) => {
    mkdirSync(dirname(join(dir, to)), { recursive: true });
    copyFileSync(from, join(dir, to));
    files.push(to);
  };
  for (const f of PKG_FILES) copy(join(www, 'pkg', f), `pkg/${f}`);
  for (const m of modules) copy(join(www, m), m);
  for (const [from, to] of ROOT_FILES) copy(join(root, from), to);

  // Every target the manifest names must be in the package.
  const targets = [manifest.main, manifest.module, manifest.types, ...manifest.sideEffects];
  const walk = (v) => (typeof v === 'string' ? targets.push(v) : Object.values(v).forEach(walk));
  walk(manifest.exports);
  for (const t of targets) {
    if (!files.includes(t.replace(/^\.\//, '')) && t !== './package.json') throw new Error(`build-npm: npm/package.json names ${t}, which the package does not hold`);
  }
  manifest.files = [...files].sort();
  writeFileSync(join(dir, 'package.json'), `${JSON.stringify(manifest, null, 2)}\n`);

  let tarball;
  if (pack) {
    const out = execFileSync('npm', ['pack', '--json', '--pack-destination', outRoot], { cwd: dir, encoding: 'utf8' });
    tarball = join(outRoot, JSON.parse(out)[0].filename);
  }
  return { dir, files: manifest.files, tarball };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  try {
    const { dir, files, tarball } = await buildNpm({ pack: process.argv.includes('--pack') });
    console.log(`build-npm: ${files.length} files in ${relative(root, dir)}/${tarball ? `, packed into ${relative(root, tarball)}` : ''}`);
  } catch (err) {
    console.error(err.message);
    process.exit(1);
  }
}
