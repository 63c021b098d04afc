// Occupancy maps on the page: files dropped on it (a MovingAI `.map`,
// its `.scen`, a ROS `.yaml` with its `.pgm`/`.png`, or a picture) are handed
// as bytes to the package's importMap (docs/JS_API.md), which decodes them in
// the core, so the page, the CLI and the npm package read maps the same way.
// importMap and parseScen are asynchronous: the first call loads the maps
// module (munav_maps_bg.wasm), which the page does not need to start.
// A dropped `.scen` offers its problems in a picker under the canvas. A
// refused file keeps the current world. (Grid obstacles are drawn as one
// bitmap each: gridimage.js.) The "open example map" menu loads the maps of
// examples/maps/, which `make build` copies to www/pkg/maps/.
//
// The decoding runs in a worker (maps-worker.js, its own copy of the maps
// module; on the page's thread where workers are missing or it fails), so a
// large map does not freeze the page: a progress line over the canvas says
// what is happening (`body[data-loading]` while it lasts), the page goes on
// drawing and taking input, and a map chosen meanwhile supersedes it. Only
// building the new world's Simulations stays on the page's thread (they are
// the page's runs), after a frame that shows that step.

import { errorMessage } from './wasm.js';
import { replaceWorld, buildSimulations } from './state.js';
import { showMessage } from './readouts.js';
import { buildPresetParams } from './controls.js';

const MAP_EXT = /\.(map|scen|ya?ml|pgm|png)$/i;

/** The maps worker and its pending calls, or `failed` once it could not run (then the page's thread decodes). */
const worker = { w: null, seq: 0, pending: new Map(), failed: typeof Worker !== 'function' };

/**
 * `importMap` or `parseScen` (`op`) with `args`: in the maps worker, else with
 * the page's module. Rejects with the module's refusal as an Error.
 */
function mapsCall(app, op, ...args) {
  if (!worker.failed && !worker.w) {
    try {
      worker.w = new Worker(new URL('./maps-worker.js', import.meta.url), { type: 'module' });
      worker.w.onmessage = (e) => {
        const call = worker.pending.get(e.data.id);
        if (!call) return;
        worker.pending.delete(e.data.id);
        if (e.data.ok) call.resolve(e.data.value);
        else call.reject(new Error(e.data.message));
      };
      // The worker's module did not load (a 404, no module workers): the calls in flight, and all later ones, run on the page's thread.
      worker.w.onerror = (e) => {
        e.preventDefault?.();
        worker.failed = true;
        worker.w.terminate();
        worker.w = null;
        const calls = [...worker.pending.values()];
        worker.pending.clear();
        for (const call of calls) call.fallback();
      };
    } catch {
      worker.failed = true;
      worker.w = null;
    }
  }
  const local = () => app.mod[op](...args);
  if (worker.failed) return local();
  return new Promise((resolve, reject) => {
    const id = ++worker.seq;
    worker.pending.set(id, { resolve, reject, fallback: () => local().then(resolve, reject) });
    worker.w.postMessage({ id, op, args });
  });
}

/** The map load going on (its number; a later one supersedes it). */
let loads = 0;

/** Shows a load's progress over the canvas (stays until the next message) and marks the page as loading. */
function progress(app, text) {
  showMessage(app, text, 'progress');
  document.body.dataset.loading = 'map';
}

function doneLoading() {
  delete document.body.dataset.loading;
}

/** Resolves after the next frame was drawn (so a progress line is on the screen before a long step), or after 100 ms in a background tab. */
function nextPaint() {
  return new Promise((resolve) => {
    const done = () => setTimeout(resolve, 0);
    const timer = setTimeout(resolve, 100);
    requestAnimationFrame(() => {
      clearTimeout(timer);
      done();
    });
  });
}

/** "16.0 MB", "980 kB": a file's size. */
function sizeText(n) {
  return n >= 1e6 ? `${(n / 1e6).toFixed(1)} MB` : `${Math.max(1, Math.round(n / 1e3))} kB`;
}

/** Whether a drop holds map files (rather than a scenario JSON). */
export function isMapDrop(files) {
  return [...files].some((f) => MAP_EXT.test(f.name));
}

const ext = (name) => name.toLowerCase().replace(/^.*\./, '');

/**
 * The last map imported and the `.scen` problems offered for it, so that a
 * `.scen` dropped later applies to it. Changed only when an import succeeds
 * (a refused map or `.scen` leaves the world, this and the picker as they were),
 * except for a `.scen` dropped before any map, which waits here for its map.
 */
const last = { data: null, kind: null, options: {}, name: '', problems: null, scenName: '', scenBytes: null, index: 0 };

/**
 * A file name without its directories and extension ("maps/dao/arena.map" → "arena"), composed
 * (NFC) and lower-case, as the CLI compares them (`src/cli/import.rs` `read_scen`): macOS writes
 * "räume.map" decomposed ("ra\u0308ume.map"), and "Arena.map" is the "arena.map" a `.scen` names on a
 * case-insensitive disk. A name of only an extension (".map") is its own stem, as Rust's `file_stem`.
 */
export const stem = (name) => {
  const file = String(name).split(/[\\/]/).pop();
  const dot = file.lastIndexOf('.');
  return (dot > 0 ? file.slice(0, dot) : file).normalize('NFC').toLowerCase();
};

/**
 * Imports `data` of `kind` with `options` and replaces the world; false (the
 * world kept) on refusal, or when a later load (or another world) superseded this one.
 * `note` follows the message that says it loaded.
 */
async function importAndShow(app, data, kind, options, source, note = '') {
  const token = ++loads;
  // Another world chosen meanwhile (a preset, a file, a link, undo: every replaceWorld counts) wins too.
  const epoch = app.state.worldEpoch;
  const current = () => token === loads && app.state.worldEpoch === epoch;
  // Dropped: the progress line goes, unless a later map load owns it.
  const drop = () => {
    if (token === loads) doneLoading();
    return false;
  };
  const bytes = data.length + (options.image?.length ?? 0);
  progress(app, `Reading ${source} (${sizeText(bytes)})…`);
  let scenario;
  try {
    scenario = await mapsCall(app, 'importMap', data, kind, options);
  } catch (err) {
    if (!current()) return drop();
    doneLoading();
    showMessage(app, `Refused ${source}: ${errorMessage(err)}. The current world is kept.`, 'error', { highlight: false });
    return false;
  }
  if (!current()) return drop();
  const grid = scenario.obstacles?.[0];
  const cells = grid?.width ? ` (${grid.width} × ${grid.height} cells)` : '';
  // The runs' Simulations, one per frame (each builds the whole world on the page's thread), with the step shown.
  let prebuilt;
  try {
    prebuilt = await buildSimulations(app, scenario, async (k, n) => {
      progress(app, `Building the world of ${source}${cells}${n > 1 ? `: run ${k + 1} of ${n}` : ''}…`);
      await nextPaint();
      return current();
    });
  } catch (err) {
    if (!current()) return drop();
    doneLoading();
    showMessage(app, `Refused ${source}: ${errorMessage(err)}. The current world is kept.`, 'error', { highlight: false });
    return false;
  }
  if (prebuilt && current()) {
    progress(app, `Drawing ${source}${cells}…`);
    await nextPaint();
  }
  if (!prebuilt || !current()) {
    for (const sim of prebuilt?.sims ?? []) sim.free();
    return drop();
  }
  // The importer's scenario is valid by construction, and the Simulations checked it: no second, separate validation.
  const ok = replaceWorld(app, scenario, { fit: true, source, checked: true, prebuilt });
  doneLoading();
  if (!ok) return false;
  // No longer a preset's world (as for a loaded scenario file).
  app.state.preset = { name: null, params: {} };
  buildPresetParams(app);
  const g = scenario.obstacles[0];
  showMessage(app, `Loaded ${source}: ${g.width} × ${g.height} cells of ${g.resolution} m.${note}`, 'info');
  return true;
}

/** Loads the map files of one drop (or one choice of the Load button): a map, optionally its image (ROS) and a `.scen`. */
export async function loadMapFiles(app, fileList) {
  const files = [...fileList];
  let bytes;
  try {
    bytes = await Promise.all(files.map(async (f) => new Uint8Array(await f.arrayBuffer())));
  } catch (err) {
    doneLoading();
    showMessage(app, `Could not read the dropped files: ${errorMessage(err)}`);
    return false;
  }
  const byExt = (...names) => files.findIndex((f) => names.includes(ext(f.name)));
  const yaml = byExt('yaml', 'yml');
  const mapFile = byExt('map');
  const scen = byExt('scen');
  let scenState = { problems: last.problems, scenName: last.scenName, scenBytes: last.scenBytes };
  if (scen >= 0) {
    try {
      scenState = { problems: await mapsCall(app, 'parseScen', bytes[scen]), scenName: files[scen].name, scenBytes: bytes[scen] };
    } catch (err) {
      showMessage(app, `Refused ${files[scen].name}: ${errorMessage(err)}. The current world is kept.`, 'error', { highlight: false });
      return false;
    }
  }
  let map = null;
  // Said after the message that the map loaded: a picture other than the one the .yaml names, or a .scen not run.
  let note = '';
  const cut = (name) => (name.length > 80 ? `${name.slice(0, 80)}…` : name);
  if (yaml >= 0) {
    const text = new TextDecoder().decode(bytes[yaml]);
    const named = /^\s*image\s*:\s*["']?([^"'\n#]+?)["']?\s*(#.*)?$/m.exec(text)?.[1]?.split(/[\\/]/).pop();
    // The picture the .yaml names (its name as a case-insensitive disk gives it back), else the one dropped with it.
    const same = (a) => a.normalize('NFC').toLowerCase() === String(named).normalize('NFC').toLowerCase();
    let image = named ? files.findIndex((f) => same(f.name)) : -1;
    if (image < 0) {
      image = byExt('pgm', 'png');
      if (image >= 0 && named) note = ` The .yaml names the picture ${cut(named)}: ${cut(files[image].name)}, dropped with it, was read instead.`;
    }
    const options = image >= 0 ? { image: bytes[image] } : {};
    map = { data: bytes[yaml], kind: 'ros', options, name: files[yaml].name };
  } else if (mapFile >= 0) {
    map = { data: bytes[mapFile], kind: 'movingai', options: {}, name: files[mapFile].name };
  } else {
    const image = byExt('pgm', 'png');
    if (image >= 0) map = { data: bytes[image], kind: 'image', options: {}, name: files[image].name };
    else if (scen < 0) return false;
  }
  // A new map without a `.scen` keeps the problems held only when they are
  // its own (the `.scen` names its map: "arena.map" for arena.map,
  // arena.yaml or arena.png); another map's problems are dropped. One dropped
  // before any map waited for this one: the message says why they are not run.
  if (map && scen < 0 && scenState.problems) {
    const other = scenState.problems.find((p) => stem(p.map) !== stem(map.name));
    if (other) {
      if (!last.data) note += ` ${scenState.scenName}'s problems are for ${cut(other.map.split(/[\\/]/).pop())}, not this map: drop the two together to run them on it.`;
      scenState = { problems: null, scenName: '', scenBytes: null };
    }
  }
  const target = map ?? (last.data ? { data: last.data, kind: last.kind, options: last.options, name: last.name } : null);
  if (!target) {
    Object.assign(last, scenState);
    showMessage(app, `Loaded ${last.scenName}: load (or drop) its .map file too to run its problems.`, 'info');
    return false;
  }
  const withProblems = Boolean(scenState.problems?.length);
  if (!map && !withProblems) {
    showMessage(app, `${files[scen].name} holds no problems. The current world is kept.`);
    return false;
  }
  const options = withProblems ? { ...target.options, scen: scenState.scenBytes, index: 0 } : target.options;
  const source = withProblems ? `${target.name}, problem 0 of ${scenState.scenName}` : target.name;
  if (!(await importAndShow(app, target.data, target.kind, options, source, note))) return false;
  Object.assign(last, target, scenState, { index: 0 });
  showPicker(app);
  return true;
}

/** Loads problem `k` of the last `.scen` on the last map (the picker shows the problem on the canvas). */
async function pickProblem(app, k) {
  const options = { ...last.options, scen: last.scenBytes, index: k };
  const ok = await importAndShow(app, last.data, last.kind, options, `${last.name}, problem ${k} of ${last.scenName}`);
  if (ok) last.index = k;
  const pick = document.getElementById('scen-pick');
  if (pick) pick.value = String(last.index);
  return ok;
}

/** The `.scen` problem picker under the canvas (shown once a `.scen` was dropped). */
function showPicker(app) {
  let pick = document.getElementById('scen-pick');
  if (!last.problems?.length) {
    if (pick) pick.hidden = true;
    return;
  }
  if (!pick) {
    pick = document.createElement('select');
    pick.id = 'scen-pick';
    pick.dataset.testid = 'scen-pick';
    pick.setAttribute('aria-label', 'Problem of the dropped .scen file');
    pick.addEventListener('change', () => pickProblem(app, Number(pick.value)));
    document.getElementById('canvas-wrap')?.after(pick);
  }
  pick.hidden = false;
  pick.replaceChildren(
    ...last.problems.map((p, k) => {
      const o = document.createElement('option');
      o.value = String(k);
      o.textContent = `#${k} bucket ${p.bucket}: (${p.start}) → (${p.goal}), optimal ${p.optimal.toFixed(2)}`;
      return o;
    }),
  );
  pick.value = String(last.index);
}

/** The example maps (examples/maps/) and the files of each entry of the menu. */
const EXAMPLES = ['maze', 'rooms', 'office'].flatMap((name) => [
  { label: `${name} (.map + .scen)`, files: [`${name}.map`, `${name}.scen`] },
  { label: `${name} (ROS .yaml + .pgm)`, files: [`${name}.yaml`, `${name}.pgm`] },
  { label: `${name} (.png picture)`, files: [`${name}.png`] },
]);

/** The "open example map" menu under the canvas. */
export function wireMapExamples(app) {
  const menu = document.createElement('select');
  menu.id = 'map-example';
  menu.dataset.testid = 'map-example';
  menu.setAttribute('aria-label', 'Open an example map');
  menu.append(new Option('open example map…', ''), ...EXAMPLES.map((e, k) => new Option(e.label, String(k))));
  menu.addEventListener('change', async () => {
    const entry = EXAMPLES[Number(menu.value)];
    menu.value = '';
    if (!entry) return;
    try {
      const files = await Promise.all(entry.files.map(async (name) => {
        const res = await fetch(new URL(`./pkg/maps/${name}`, import.meta.url));
        if (!res.ok) throw new Error(`${name}: HTTP ${res.status}`);
        return new File([await res.arrayBuffer()], name);
      }));
      await loadMapFiles(app, files);
    } catch (err) {
      showMessage(app, `Could not open the example map: ${errorMessage(err)}. The current world is kept.`);
    }
  });
  document.getElementById('canvas-wrap')?.after(menu);
}
