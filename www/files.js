// Files and sharing: the document that keeps the world and the settings
// ({v, scenario, settings}), kept in local storage, put in a share link or
// saved as JSON; loading a file (button or drop) or a link; the PNG and CSV
// exports. Whatever is loaded is checked (scenarios.js, the wasm module)
// before it replaces anything, and a refusal keeps the current world.

import { errorMessage } from './wasm.js';
import {
  MUNAV_FIELDS, munavDefaults, parseScenarioText, shareBytes, encodeShareCompressed, decodeShare, SHARE_MAX_INFLATED,
  saveLocal, download, trajectoryCsv, DOC_VERSION,
} from './scenarios.js';
import { ALGORITHMS, OVERLAYS, rebuildRuns, replaceWorld } from './state.js';
import { syncControls, syncParamInputs, buildPresetParams } from './controls.js';
import { showMessage } from './readouts.js';
import { pngBlob, svgText } from './export.js';
import { isMapDrop, loadMapFiles } from './maps.js';

const $ = (id) => document.getElementById(id);

/** The world and the settings as one document (the share-link and local-storage format). */
export function currentDoc(app) {
  const { state, runner } = app;
  return {
    v: DOC_VERSION,
    scenario: state.scenario,
    settings: {
      algorithm: state.algorithm,
      compare: state.compare,
      params: state.params,
      speed: runner.stepsPerSecond === Infinity ? 'max' : runner.stepsPerSecond,
      overlays: state.overlays,
      preset: state.preset,
    },
  };
}

/** Saves the document to local storage a moment after the last change. */
export function persistSoon(app) {
  clearTimeout(app.state.persistTimer);
  app.state.persistTimer = setTimeout(() => persistPending(app), 200);
}

/**
 * Saves now what `persistSoon` was about to save, if anything: when the page
 * goes (`pagehide`: a reload, a closed tab, a link followed within 200 ms
 * of the last edit would otherwise lose that edit).
 */
export function persistPending(app) {
  if (!app.state.persistTimer) return;
  clearTimeout(app.state.persistTimer);
  app.state.persistTimer = 0;
  saveLocal(currentDoc(app));
}

/**
 * µNav's extension flags in `value` (a document's or a file's
 * `munav.extensions`): the module's flags given as booleans, or null when
 * there are none. The panel has no control for them, but a scenario file
 * may set them, and Save, Share and the page's own storage keep them.
 */
function extensionFlags(app, value) {
  if (!value || typeof value !== 'object') return null;
  const flags = {};
  for (const k of Object.keys(app.mod.munavDefaults().extensions ?? {})) if (typeof value[k] === 'boolean') flags[k] = value[k];
  return Object.keys(flags).length ? flags : null;
}

/** Takes the settings of a document that passed checks, ignoring unknown values. */
function applySettings(app, s) {
  const { state, runner } = app;
  if (ALGORITHMS.includes(s.algorithm)) state.algorithm = s.algorithm;
  if (typeof s.compare === 'boolean') state.compare = s.compare;
  if (s.params && typeof s.params === 'object') {
    const p = munavDefaults(app.mod);
    for (const f of MUNAV_FIELDS) if (Number.isFinite(s.params[f.key])) p[f.key] = s.params[f.key];
    const flags = extensionFlags(app, s.params.extensions);
    if (flags) p.extensions = flags;
    state.params = p;
  }
  if (s.speed === 'max') runner.stepsPerSecond = Infinity;
  else if (Number.isFinite(s.speed) && s.speed > 0) runner.stepsPerSecond = s.speed;
  if (s.overlays && typeof s.overlays === 'object') {
    for (const k of OVERLAYS) if (typeof s.overlays[k] === 'boolean') state.overlays[k] = s.overlays[k];
  }
  if (s.preset && typeof s.preset === 'object' && app.presetList.some((p) => p.name === s.preset.name)) {
    state.preset = { name: s.preset.name, params: { ...(s.preset.params ?? {}) } };
  } else {
    state.preset = { name: null, params: {} };
  }
}

/** Applies a whole document (checked by `decodeShare` / `loadLocal`: `checkDoc`); on refusal everything is put back. */
export function applyDoc(app, doc, source, { keepMessage = false } = {}) {
  const { state, runner } = app;
  const saved = structuredClone({
    algorithm: state.algorithm, compare: state.compare, params: state.params, overlays: state.overlays,
    preset: state.preset, speed: runner.stepsPerSecond,
  });
  applySettings(app, doc.settings ?? {});
  if (!replaceWorld(app, doc.scenario, { fit: true, source, keepMessage, checked: true })) {
    Object.assign(state, { algorithm: saved.algorithm, compare: saved.compare, params: saved.params, overlays: saved.overlays, preset: saved.preset });
    runner.stepsPerSecond = saved.speed;
    syncControls(app);
    return false;
  }
  syncControls(app);
  return true;
}

/**
 * The share link in `hash` (the URL's by default) read: `{hash, doc}` (doc
 * null when the hash carries none) or `{hash, error}`. Asynchronous (a
 * compressed link inflates in a stream), so the page reads it before it
 * starts and `loadFromHash` applies it in one task.
 */
export async function readShareHash(mod, hash = location.hash) {
  try {
    return { hash, doc: await decodeShare(mod, hash) };
  } catch (err) {
    return { hash, error: err };
  }
}

/** Loads the world and settings of a share link read by `readShareHash`, if it carries one; false if none or refused. */
export function loadFromHash(app, { hash, doc, error }) {
  if (error) {
    showMessage(app, `Refused the share link: ${errorMessage(error)}. The current world is kept.`, 'error', { highlight: false });
    return false;
  }
  if (!doc) return false;
  const ok = applyDoc(app, doc, 'the share link');
  if (ok) {
    history.replaceState(null, '', `${location.pathname}${location.search}${hash}`);
    showMessage(app, 'Loaded the world from the share link.', 'info');
  }
  return ok;
}

/** Loads a scenario JSON file (with its µNav parameters, if any). */
export async function loadFile(app, file) {
  const { state } = app;
  let text;
  try {
    text = await file.text();
  } catch (err) {
    showMessage(app, `Could not read ${file.name}: ${errorMessage(err)}`);
    return;
  }
  let scenario;
  try {
    scenario = parseScenarioText(app.mod, text);
  } catch (err) {
    showMessage(app, `Refused ${file.name}: ${errorMessage(err)}. The current world is kept.`, 'error', { highlight: false });
    return;
  }
  // parseScenarioText checked it.
  if (replaceWorld(app, scenario, { fit: true, source: file.name, checked: true })) {
    if (scenario.munav) {
      state.params = { ...munavDefaults(app.mod), ...scenario.munav };
      syncParamInputs(app);
      try {
        rebuildRuns(app);
      } catch (err) {
        showMessage(app, `µNav parameters in ${file.name} refused: ${errorMessage(err)}`);
      }
    }
    state.preset = { name: null, params: {} };
    buildPresetParams(app);
    showMessage(app, `Loaded ${file.name}.`, 'info');
  }
}

/** The scenario as saved: with `munav` parameters only when they differ from the defaults. */
function scenarioForSave(app) {
  const s = structuredClone(app.state.scenario);
  const defaults = munavDefaults(app.mod);
  const flags = extensionFlags(app, app.state.params.extensions) ?? {};
  const on = app.mod.munavDefaults().extensions ?? {};
  const changed = MUNAV_FIELDS.some((f) => app.state.params[f.key] !== defaults[f.key]) || Object.keys(flags).some((k) => flags[k] !== on[k]);
  if (changed) s.munav = { ...app.state.params };
  else delete s.munav;
  return s;
}

/** The longest link Share puts in the address bar (characters): Chromium's limit of 2 MiB for a URL it navigates to. */
const SHARE_MAX_CHARS = 2 * 2 ** 20;
/**
 * The longest link also shown (selected) in the field under the buttons: a
 * text field given a megabyte-long value and selected took over a second of
 * the page's thread (a 2800 × 2800 map's 1.7 MB link), and nobody copies
 * that by hand; a longer link is in the address bar and the clipboard only.
 */
const SHARE_FIELD_MAX_CHARS = 64 * 1024;

/**
 * Starts writing the link that `link` (a promise) makes to the clipboard,
 * in the click's own task: Safari lets a page write the clipboard only
 * there, not after the link's compression (a ClipboardItem takes the text
 * still to come). Resolves whether it was written: false without
 * ClipboardItem, on a refusal, a link not made, or no answer within 2 s
 * (Share then tries `writeText`, which Chromium allows seconds after the
 * click).
 */
function copyWhenMade(link) {
  // A link not made (too long) is no error of the page's, whoever else waits for it.
  link.catch(() => {});
  if (typeof ClipboardItem !== 'function' || typeof navigator.clipboard?.write !== 'function') return Promise.resolve(false);
  const blob = link.then((text) => new Blob([text], { type: 'text/plain' }));
  blob.catch(() => {});
  let written;
  try {
    written = navigator.clipboard.write([new ClipboardItem({ 'text/plain': blob })]);
  } catch {
    return Promise.resolve(false);
  }
  return Promise.race([written.then(() => true, () => false), new Promise((done) => setTimeout(() => done(false), 2000))]);
}

/** Connects Save, Load, Share, PNG, CSV, the file drop and the hash to the state. */
export function wireFiles(app) {
  const { runner, state } = app;
  window.addEventListener('pagehide', () => persistPending(app));
  $('save').addEventListener('click', () => {
    download('munav-scenario.json', new Blob([`${JSON.stringify(scenarioForSave(app), null, 2)}\n`], { type: 'application/json' }));
  });
  // The Load button opens the file chooser: a scenario JSON, or a map's
  // files chosen together (as a drop on the canvas takes them), so the
  // keyboard and a touch screen, which cannot drop files, load maps too.
  $('load-open').addEventListener('click', () => $('load').click());
  $('load').addEventListener('change', (e) => {
    const files = [...(e.target.files ?? [])];
    e.target.value = '';
    if (isMapDrop(files)) loadMapFiles(app, files);
    else if (files[0]) loadFile(app, files[0]);
  });
  let shares = 0;
  $('share').addEventListener('click', async () => {
    const noLink = (why) => {
      showMessage(app, `No share link: ${why}. Save JSON keeps it (Load file… opens it).`);
      $('share-url').hidden = true;
    };
    const bytes = shareBytes(currentDoc(app));
    // More than a link may inflate to (scenarios.js): refused before compressing it.
    if (bytes.length > SHARE_MAX_INFLATED) {
      noLink(`this world is ${(bytes.length / 2 ** 20).toFixed(0)} MB of JSON, and a link carries at most ${SHARE_MAX_INFLATED / 2 ** 20} MB`);
      return;
    }
    const token = ++shares;
    const pending = encodeShareCompressed(bytes);
    const linkLength = (hash) => location.href.length - location.hash.length + hash.length + 1;
    const early = copyWhenMade(pending.then((hash) => {
      if (linkLength(hash) > SHARE_MAX_CHARS) throw new Error('no link');
      return `${location.origin}${location.pathname}${location.search}#${hash}`;
    }));
    const hash = await pending;
    // A later click (of a world edited since) wins.
    if (token !== shares) return;
    const length = linkLength(hash);
    if (length > SHARE_MAX_CHARS) {
      // Chromium does not open a link this long (Firefox and Safari fail sooner), so a link would not round-trip.
      noLink(`this world makes a ${(length / 2 ** 20).toFixed(1)} MB link, and browsers open links of at most 2 MB`);
      return;
    }
    history.replaceState(null, '', `${location.pathname}${location.search}#${hash}`);
    const field = $('share-url');
    const shown = location.href.length <= SHARE_FIELD_MAX_CHARS;
    field.hidden = !shown;
    field.value = shown ? location.href : '';
    if (shown) field.select();
    const size = shown ? '' : ` (${(location.href.length / 2 ** 20).toFixed(1)} MB)`;
    let copied = await early;
    if (!copied) {
      try {
        await navigator.clipboard.writeText(location.href);
        copied = true;
      } catch {
        // (No clipboard, no permission: the link is where the message says.)
      }
    }
    if (copied) showMessage(app, `Share link${size} copied to the clipboard (and in the address bar).`, 'info');
    else showMessage(app, shown ? 'Share link is in the address bar and the field below.' : `Share link${size} is in the address bar (too long to show in a field).`, 'info');
  });
  $('png').addEventListener('click', async () => {
    state.dirty = true;
    app.draw();
    const blob = await pngBlob(app);
    if (blob) download('munav.png', blob);
  });
  $('svg').addEventListener('click', () => {
    download('munav.svg', new Blob([svgText(app)], { type: 'image/svg+xml' }));
  });
  $('csv').addEventListener('click', () => {
    download('munav-trajectory.csv', new Blob([trajectoryCsv(app.mod, runner.runs, state.scenario.dt ?? 0.05)], { type: 'text/csv' }));
  });

  // A file dropped anywhere on the page loads, not only on the canvas: elsewhere (the side panel,
  // the plots, a field) the browser would open the file in place of the page. A drag of text (into
  // a field) keeps the browser's own behaviour. The hint over the canvas shows while a file is dragged.
  const isFileDrag = (e) => Array.from(e.dataTransfer?.types ?? []).includes('Files');
  window.addEventListener('dragover', (e) => {
    if (!isFileDrag(e)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
    $('drop-hint').hidden = false;
  });
  window.addEventListener('dragleave', (e) => {
    // Out of the window (no element of the page entered); between elements another dragover follows.
    if (!e.relatedTarget) $('drop-hint').hidden = true;
  });
  window.addEventListener('drop', (e) => {
    if (!isFileDrag(e)) return;
    e.preventDefault();
    $('drop-hint').hidden = true;
    const files = e.dataTransfer.files;
    // Occupancy maps (.map, .scen, .yaml + image, .pgm, .png): maps.js.
    if (files && isMapDrop(files)) loadMapFiles(app, files);
    else if (files?.[0]) loadFile(app, files[0]);
  });
  window.addEventListener('hashchange', async () => {
    const read = await readShareHash(app.mod);
    // A hash changed again while this one inflated is read by its own event.
    if (read.hash === location.hash) loadFromHash(app, read);
  });
}
