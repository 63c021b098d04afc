// The demo page: one explicit state object, the run controller (runner.js),
// the renderer, the editor and the plots, wired to the DOM. Nothing is global:
// everything hangs off `app`, created once the wasm module has loaded.

import { loadMunav, errorMessage } from './wasm.js';
import { Runner, Phase, ALGORITHM_NAMES, FRAME_BUDGET_MS, startLoop, sliderToSpeed, speedToSlider, speedLabel, SPEED_MAX } from './runner.js';
import { Renderer } from './render.js';
import { Editor, TOOLS } from './editor.js';
import { Plots } from './plots.js';
import { sceneBox } from './geometry.js';
import {
  MUNAV_FIELDS, NOISE_FIELDS, munavDefaults, scenarioProblems, parseScenarioText, encodeShare, decodeShare,
  saveLocal, loadLocal, download, trajectoryCsv, DOC_VERSION,
} from './scenarios.js';

const ALGORITHMS = ['munav', 'bug2-left', 'bug2-right', 'apf'];
const OVERLAYS = ['trail', 'vectors', 'range', 'hitleave', 'heat'];
/** Heat-map resolution: cells along the longer side of the scene. */
const FIELD_CELLS = 160;
/** Seconds between plot refreshes while running. */
const PLOT_PERIOD_S = 0.25;
/** Seconds between status/compare readout refreshes while running. */
const READOUT_PERIOD_S = 0.1;

const $ = (id) => document.getElementById(id);

function createApp(mod) {
  const canvas = $('world');
  const renderer = new Renderer(canvas, mod);

  /**
   * The page's whole state (the runs themselves live in `runner`, the view in
   * `renderer.view`, the edit history and tool in `editor`).
   */
  const state = {
    /** The world being edited, in the scenario format (world frame, m). */
    scenario: null,
    /** The preset family the world came from and its parameters ({} = defaults). */
    preset: { name: null, params: {} },
    /** The algorithm of a single run. */
    algorithm: 'munav',
    /** Compare mode: every algorithm on the same world. */
    compare: false,
    /** µNav's parameters, all fields (the panel's values). */
    params: munavDefaults(mod),
    /** Which overlays are drawn. */
    overlays: Object.fromEntries(OVERLAYS.map((k) => [k, true])),
    /** Sample index under the plots' cursor, or null. */
    hover: null,
    /** Something changed that the next frame must draw. */
    dirty: true,
    /** Seconds since the readouts / plots were last refreshed while running. */
    sinceReadout: 0,
    sincePlot: 0,
    /** What the heat map was sampled for (obstacles, ρmax…), to resample only on change. */
    fieldKey: '',
    messageTimer: 0,
    persistTimer: 0,
  };

  const runner = new Runner(mod, () => {
    updateButtons();
    updateReadouts();
    plots.update(primaryRun()?.sim, state.scenario?.dt ?? 0.05);
    state.dirty = true;
  });

  const plots = new Plots($('plots'), mod, (sample) => {
    if (sample !== state.hover) {
      state.hover = sample;
      state.dirty = true;
    }
  });

  const editor = new Editor(canvas, renderer, {
    scenario: () => state.scenario,
    setObstacles: (obstacles) => editWorld({ obstacles }, (sim) => sim.setObstacles(obstacles)),
    setMarker: (which, xy) =>
      editWorld({ [which]: xy }, (sim) => (which === 'start' ? sim.setStart(xy) : sim.setGoal(xy))),
    restore: (snap) => replaceWorld({ ...state.scenario, ...snap }, { keepHistory: true }),
    redraw: () => {
      state.dirty = true;
    },
    changed: () => updateButtons(),
    selectionChanged: () => renderer.worldChanged(),
  });

  // ---- world and runs -------------------------------------------------------

  function algorithms() {
    return state.compare ? ALGORITHMS : [state.algorithm];
  }

  function primaryRun() {
    return runner.runs[0] ?? null;
  }

  /** Rebuilds every run from the state; throws (runs untouched) on refusal. */
  function rebuildRuns(scenario = state.scenario) {
    runner.load(scenario, algorithms(), state.params);
    afterRebuild();
  }

  function afterRebuild() {
    renderer.worldChanged();
    renderer.resetTrails();
    refreshField();
    state.hover = null;
    plots.update(primaryRun()?.sim, state.scenario.dt ?? 0.05);
    updateReadouts();
    updateButtons();
    publishMarkers();
    state.dirty = true;
  }

  /**
   * Applies a world edit through the module's setters (which validate).
   * Returns whether it was accepted; on refusal shows why, and nothing changes.
   */
  function editWorld(patch, apply) {
    const old = state.scenario;
    try {
      runner.editWorld(apply, (sim) => {
        sim.setStart(old.start);
        sim.setGoal(old.goal);
        sim.setObstacles(old.obstacles);
      });
    } catch (err) {
      showMessage(`Edit refused: ${errorMessage(err)}`);
      return false;
    }
    state.scenario = { ...old, ...patch };
    worldEdited();
    if ('obstacles' in patch) state.fieldKey = '';
    afterRebuild();
    return true;
  }

  /** A different world (preset, file, link, undo): validated, then runs rebuilt. */
  function replaceWorld(scenario, { fit = false, keepHistory = false, source = 'scenario' } = {}) {
    const problems = scenarioProblems(mod, scenario);
    if (problems.length) {
      showMessage(`Refused ${source}: ${problems.join('; ')}. The current world is kept.`);
      return false;
    }
    const old = state.scenario;
    state.scenario = structuredClone(scenario);
    try {
      rebuildRuns();
    } catch (err) {
      state.scenario = old;
      showMessage(`Refused ${source}: ${errorMessage(err)}. The current world is kept.`);
      return false;
    }
    state.fieldKey = '';
    refreshField();
    if (!keepHistory) editor.clearHistory();
    if (fit) fitView();
    syncNoiseInputs();
    worldEdited();
    return true;
  }

  /** The world changed by the user's hand: persist it and drop a stale share link. */
  function worldEdited() {
    if (location.hash) history.replaceState(null, '', location.pathname + location.search);
    $('share-url').hidden = true;
    persistSoon();
  }

  function fitView() {
    const box = sceneBox(state.scenario);
    // The canvas takes the scene's shape, within the limits of the stylesheet.
    const wrap = $('canvas-wrap');
    const aspect = (box.max[1] - box.min[1]) / Math.max(1e-6, box.max[0] - box.min[0]);
    const want = Math.round(wrap.clientWidth * aspect * 1.08 + 24);
    wrap.style.height = `${Math.max(window.innerWidth < 600 ? 200 : 260, Math.min(want, Math.round(window.innerHeight * 0.72), 720))}px`;
    renderer.fit(box);
    publishMarkers();
    state.dirty = true;
  }

  /** Samples U for the heat map when the obstacles or ρmax changed. */
  function refreshField() {
    const run = primaryRun();
    if (!run || !state.overlays.heat) return;
    const key = JSON.stringify([state.scenario.obstacles, state.scenario.bounds, state.params.rho_max, state.scenario.sensor]);
    if (key === state.fieldKey) return;
    state.fieldKey = key;
    const box = sceneBox(state.scenario);
    const w = box.max[0] - box.min[0];
    const h = box.max[1] - box.min[1];
    const cols = Math.max(8, Math.round(w >= h ? FIELD_CELLS : (FIELD_CELLS * w) / h));
    const rows = Math.max(8, Math.round(h >= w ? FIELD_CELLS : (FIELD_CELLS * h) / w));
    try {
      const field = run.sim.sampleField({ min: box.min, max: box.max }, cols, rows);
      renderer.setField(field, box);
    } catch (err) {
      renderer.setField(null);
      showMessage(`Heat map unavailable: ${errorMessage(err)}`);
    }
  }

  /** Start, goal and the view on the canvas's data attributes, for tests and assistive tools. */
  function publishMarkers() {
    if (!state.scenario) return;
    const fmt = (p) => p.map((v) => v.toFixed(2)).join(',');
    const data = {
      start: fmt(state.scenario.start),
      goal: fmt(state.scenario.goal),
      startPx: fmt(renderer.toScreen(state.scenario.start)),
      goalPx: fmt(renderer.toScreen(state.scenario.goal)),
      obstacles: String(state.scenario.obstacles.length),
      scale: renderer.view.scale.toFixed(3),
      hover: String(state.hover ?? ''),
    };
    for (const [k, v] of Object.entries(data)) if (canvas.dataset[k] !== v) canvas.dataset[k] = v;
  }

  // ---- presets --------------------------------------------------------------

  const presetList = mod.presets();

  function buildPresetSelect() {
    const sel = $('preset');
    sel.replaceChildren(
      new Option('— custom —', ''),
      ...presetList.map((p) => new Option(p.name, p.name)),
    );
  }

  function buildPresetParams() {
    const box = $('preset-params');
    box.replaceChildren();
    const def = presetList.find((p) => p.name === state.preset.name);
    $('preset').value = def ? def.name : '';
    $('preset-doc').textContent = def?.doc ?? 'A world of your own (drawn, loaded or edited).';
    if (!def) return;
    for (const p of def.params) {
      const value = state.preset.params[p.name] ?? p.default;
      const choices = p.integer ? enumChoices(p) : null;
      if (choices) {
        const label = document.createElement('label');
        label.className = 'row';
        label.title = p.doc;
        const sel = document.createElement('select');
        sel.dataset.testid = `preset-${p.name}`;
        for (const [v, text] of choices) sel.append(new Option(`${v}: ${text}`, String(v)));
        sel.value = String(value);
        sel.addEventListener('change', () => {
          state.preset.params = { ...state.preset.params, [p.name]: Number(sel.value) };
          regeneratePreset(false);
        });
        label.append(`${p.name} `, sel, document.createElement('span'));
        box.append(label);
        continue;
      }
      const wide = !Number.isFinite(p.max - p.min) || p.max - p.min > 1000;
      const step = p.integer ? 1 : (p.max - p.min) / 100;
      const label = document.createElement('label');
      label.className = 'row';
      label.title = p.doc;
      const input = document.createElement('input');
      input.type = wide ? 'number' : 'range';
      input.min = p.min;
      input.max = p.max;
      input.step = step;
      input.value = value;
      input.dataset.testid = `preset-${p.name}`;
      input.dataset.param = p.name;
      const out = document.createElement('output');
      out.textContent = fmtNum(value);
      input.addEventListener('input', () => {
        const v = Number(input.value);
        if (!Number.isFinite(v)) return;
        out.textContent = fmtNum(v);
        state.preset.params = { ...state.preset.params, [p.name]: p.integer ? Math.round(v) : v };
        regeneratePreset(false);
      });
      label.append(`${p.name} `, input, out);
      box.append(label);
    }
  }

  /** Regenerates the world from the selected preset and its parameters. */
  function regeneratePreset(fit) {
    let scenario;
    try {
      scenario = mod.preset(state.preset.name, state.preset.params);
    } catch (err) {
      showMessage(`Preset refused: ${errorMessage(err)}`);
      return false;
    }
    return replaceWorld(scenario, { fit, source: `preset ${state.preset.name}` });
  }

  function choosePreset(name) {
    if (!name) {
      state.preset = { name: null, params: {} };
      buildPresetParams();
      persistSoon();
      return;
    }
    state.preset = { name, params: {} };
    buildPresetParams();
    regeneratePreset(true);
  }

  // ---- settings panels ------------------------------------------------------

  function buildNumberField(container, f, value, onChange) {
    const label = document.createElement('label');
    label.className = 'row';
    label.title = f.doc;
    const input = document.createElement('input');
    input.type = 'number';
    input.step = f.step;
    if (f.min !== undefined) input.min = f.min;
    if (f.max !== undefined) input.max = f.max;
    input.value = fmtNum(value);
    input.dataset.testid = `param-${f.key}`;
    input.addEventListener('change', () => {
      const v = Number(input.value);
      if (input.value === '' || !Number.isFinite(v)) {
        showMessage(`${f.label}: "${input.value}" is not a number`);
        return;
      }
      onChange(v, input);
    });
    const def = document.createElement('small');
    def.textContent = `${f.unit ? `${f.unit}, ` : ''}default ${f.def}`;
    label.append(`${f.label} `, input, def);
    container.append(label);
    return input;
  }

  const paramInputs = {};
  function buildParamsPanel() {
    const box = $('munav-params');
    box.replaceChildren();
    const defaults = munavDefaults(mod);
    for (const field of MUNAV_FIELDS) {
      const f = { ...field, def: defaults[field.key] };
      paramInputs[f.key] = buildNumberField(box, f, state.params[f.key], (v, input) => {
        const old = state.params;
        state.params = { ...old, [f.key]: v };
        try {
          rebuildRuns();
          persistSoon();
        } catch (err) {
          state.params = old;
          input.value = fmtNum(old[f.key]);
          showMessage(`Parameter refused: ${errorMessage(err)}`);
        }
      });
    }
  }

  function syncParamInputs() {
    for (const f of MUNAV_FIELDS) if (paramInputs[f.key]) paramInputs[f.key].value = fmtNum(state.params[f.key]);
  }

  const noiseInputs = {};
  const SEED_FIELD = { key: 'seed', label: 'seed', unit: '', def: 0, step: 1, min: 0, doc: 'seed of the run (noise and µNav’s K2)' };
  function buildNoisePanel() {
    const box = $('noise-params');
    box.replaceChildren();
    for (const f of NOISE_FIELDS) {
      noiseInputs[f.key] = buildNumberField(box, f, 0, (v) => {
        const sensor = { ...(state.scenario.sensor ?? {}), [f.key]: f.toModel(v) };
        replaceWorld({ ...state.scenario, sensor }, { keepHistory: true, source: `${f.label}` });
        syncNoiseInputs();
      });
    }
    noiseInputs.seed = buildNumberField(box, SEED_FIELD, 0, (v) => {
      replaceWorld({ ...state.scenario, seed: Math.max(0, Math.round(v)) }, { keepHistory: true, source: 'seed' });
      syncNoiseInputs();
    });
  }

  function syncNoiseInputs() {
    const s = state.scenario;
    if (!s) return;
    for (const f of NOISE_FIELDS) noiseInputs[f.key].value = fmtNum(f.fromModel(s.sensor?.[f.key] ?? 0));
    noiseInputs.seed.value = String(s.seed ?? 0);
  }

  function buildTools() {
    const box = $('tools');
    for (const t of TOOLS) {
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.tool = t.id;
      b.dataset.testid = `tool-${t.id}`;
      b.title = `${t.label} (${t.key.toUpperCase()}): ${t.hint}`;
      b.textContent = t.label;
      b.addEventListener('click', () => setTool(t.id));
      box.append(b);
    }
  }

  function setTool(id) {
    editor.setTool(id);
    for (const b of $('tools').querySelectorAll('button')) b.setAttribute('aria-pressed', String(b.dataset.tool === id));
    const t = TOOLS.find((x) => x.id === id);
    $('tool-hint').textContent = t ? `${t.label}: ${t.hint}. Drag S and G to move start and goal.` : '';
  }

  // ---- readouts -------------------------------------------------------------

  function outcomeText(run) {
    const name = ALGORITHM_NAMES[run.algorithm] ?? run.algorithm;
    const o = run.sim.outcome();
    switch (o.status) {
      case 'reached':
        return `${name} reached the goal: ${o.steps} steps, path ${o.path_length.toFixed(2)} m, ${o.time.toFixed(1)} s`;
      case 'unreachable':
        return `${name} concluded the goal is unreachable after ${o.steps} steps (path ${o.path_length.toFixed(2)} m)`;
      case 'timeout':
        return `${name}: timeout after ${o.steps} steps without reaching the goal`;
      default:
        return `${name}: step ${o.steps}, path ${o.path_length.toFixed(2)} m`;
    }
  }

  function updateReadouts() {
    const st = $('status');
    const run = primaryRun();
    if (!run) return;
    const o = run.sim.outcome();
    let text;
    if (runner.phase === Phase.FINISHED && state.compare) {
      const each = runner.runs.map((r) => {
        const ro = r.sim.outcome();
        return `${ALGORITHM_NAMES[r.algorithm]} ${ro.status} (${ro.steps} steps)`;
      });
      text = `Compare finished: ${each.join(' · ')}`;
    } else if (runner.phase === Phase.FINISHED) {
      text = runner.runs.map(outcomeText).join(' · ');
    } else if (runner.phase === Phase.READY) {
      text = `${state.compare ? 'Compare mode' : ALGORITHM_NAMES[run.algorithm]} ready — press Run (Space), or edit the world`;
    } else {
      const verb = runner.phase === Phase.RUNNING ? 'running' : 'paused';
      text = `${verb} — ${runner.runs.map(outcomeText).join(' · ')}`;
    }
    st.textContent = text;
    st.dataset.phase = runner.phase;
    st.dataset.status = o.status;
    st.dataset.steps = String(o.steps);
    st.dataset.pathLength = String(o.path_length);
    updateTelemetry();
    updateCompare();
  }

  /** Names shown in the live readout, in order, with their labels. */
  const READOUT = [
    ['alpha_hat', 'α̂'], ['alpha', 'α'], ['alpha_ub', 'αub'], ['beta', 'β'], ['UL', 'UL'], ['U', 'U'],
    ['gamma', 'γ'], ['phi', 'φ'], ['Wg', 'Wg'], ['Wt', 'Wt'], ['Wf', 'Wf'],
    ['goal_distance', 'distance to goal (m)'], ['hit_distance', 'at hit (m)'], ['u', 'U'], ['grad_u', '|∇U|'],
  ];

  function updateTelemetry() {
    const run = primaryRun();
    const box = $('readout');
    if (!run) return;
    const st = run.sim.state();
    const items = [];
    const mode = st.mode === null || st.mode === undefined ? null : st.mode > 0.5 ? 'boundary following' : 'heading to the goal';
    if (mode) items.push(['mode', mode]);
    items.push(['obstacle', st.obstacle ? `${Math.hypot(st.obstacle[0], st.obstacle[1]).toFixed(2)} m` : 'none in range']);
    for (const [key, label] of READOUT) {
      const v = st.telemetry?.[key];
      if (typeof v === 'number') items.push([label, Number.isFinite(v) ? v.toFixed(3) : '–']);
    }
    box.replaceChildren(...items.map(([k, v]) => {
      const span = document.createElement('span');
      const b = document.createElement('b');
      b.textContent = k;
      span.append(b, v);
      return span;
    }));
  }

  function updateCompare() {
    const table = $('compare-table');
    table.hidden = !state.compare;
    for (const el of document.querySelectorAll('.mode-legend')) el.hidden = state.compare;
    if (!state.compare) return;
    const body = table.tBodies[0];
    const outcomes = {};
    const rows = runner.runs.map((run) => {
      const o = run.sim.outcome();
      outcomes[run.algorithm] = o;
      const tr = document.createElement('tr');
      const sw = document.createElement('td');
      sw.innerHTML = `<i class="sw" style="background:${run.color}"></i>`;
      tr.append(sw, ...[ALGORITHM_NAMES[run.algorithm], o.status, String(o.steps), o.path_length.toFixed(2)].map((t) => {
        const td = document.createElement('td');
        td.textContent = t;
        return td;
      }));
      return tr;
    });
    body.replaceChildren(...rows);
    const mu = outcomes.munav;
    const bugs = [outcomes['bug2-left'], outcomes['bug2-right']].filter(Boolean);
    const omega = $('omega');
    if (!mu || bugs.length < 2) {
      omega.textContent = '';
      return;
    }
    const mean = (bugs[0].steps + bugs[1].steps) / 2;
    const value = mean > 0 ? mu.steps / mean : NaN;
    const final = runner.phase === Phase.FINISHED;
    const allReached = mu.reached && bugs.every((b) => b.reached);
    let note = final ? '' : ' (live)';
    if (final && !allReached) note = ' (not every run reached the goal; the paper counts reached runs only)';
    omega.textContent = `Ω = steps(µNav) / mean steps(Bug2 left, Bug2 right) = ${mu.steps} / ${fmtNum(mean)} = ${Number.isFinite(value) ? value.toFixed(3) : '–'}${note}`;
    omega.dataset.omega = Number.isFinite(value) ? String(value) : '';
  }

  function updateButtons() {
    const p = runner.phase;
    $('run').disabled = p === Phase.RUNNING || p === Phase.FINISHED;
    $('pause').disabled = p !== Phase.RUNNING;
    $('step').disabled = p === Phase.FINISHED;
    $('undo').disabled = editor.undoStack.length === 0;
    $('redo').disabled = editor.redoStack.length === 0;
  }

  function showMessage(text, kind = 'error') {
    const el = $('message');
    el.textContent = text;
    el.dataset.kind = kind;
    el.hidden = false;
    clearTimeout(state.messageTimer);
    state.messageTimer = setTimeout(() => {
      el.hidden = true;
    }, kind === 'error' ? 12000 : 4000);
  }

  // ---- keeping and sharing --------------------------------------------------

  function currentDoc() {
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

  function persistSoon() {
    clearTimeout(state.persistTimer);
    state.persistTimer = setTimeout(() => saveLocal(currentDoc()), 200);
  }

  /** Takes the settings of a document that passed checks, ignoring unknown values. */
  function applySettings(s) {
    if (ALGORITHMS.includes(s.algorithm)) state.algorithm = s.algorithm;
    if (typeof s.compare === 'boolean') state.compare = s.compare;
    if (s.params && typeof s.params === 'object') {
      const p = munavDefaults(mod);
      for (const f of MUNAV_FIELDS) if (Number.isFinite(s.params[f.key])) p[f.key] = s.params[f.key];
      state.params = p;
    }
    if (s.speed === 'max') runner.stepsPerSecond = Infinity;
    else if (Number.isFinite(s.speed) && s.speed > 0) runner.stepsPerSecond = s.speed;
    if (s.overlays && typeof s.overlays === 'object') {
      for (const k of OVERLAYS) if (typeof s.overlays[k] === 'boolean') state.overlays[k] = s.overlays[k];
    }
    if (s.preset && typeof s.preset === 'object' && presetList.some((p) => p.name === s.preset.name)) {
      state.preset = { name: s.preset.name, params: { ...(s.preset.params ?? {}) } };
    } else {
      state.preset = { name: null, params: {} };
    }
  }

  /** Applies a whole document; on refusal everything is put back. */
  function applyDoc(doc, source) {
    const saved = structuredClone({
      algorithm: state.algorithm, compare: state.compare, params: state.params, overlays: state.overlays,
      preset: state.preset, speed: runner.stepsPerSecond,
    });
    applySettings(doc.settings ?? {});
    if (!replaceWorld(doc.scenario, { fit: true, source })) {
      Object.assign(state, { algorithm: saved.algorithm, compare: saved.compare, params: saved.params, overlays: saved.overlays, preset: saved.preset });
      runner.stepsPerSecond = saved.speed;
      syncControls();
      return false;
    }
    syncControls();
    return true;
  }

  function syncControls() {
    $('algorithm').value = state.algorithm;
    $('compare').checked = state.compare;
    $('speed').value = String(speedToSlider(runner.stepsPerSecond));
    $('speed-label').textContent = speedLabel(runner.stepsPerSecond);
    for (const el of document.querySelectorAll('[data-overlay]')) el.checked = state.overlays[el.dataset.overlay];
    syncParamInputs();
    syncNoiseInputs();
    buildPresetParams();
  }

  function loadFromHash() {
    let doc;
    try {
      doc = decodeShare(mod, location.hash);
    } catch (err) {
      showMessage(`Refused the share link: ${errorMessage(err)}. The current world is kept.`);
      return false;
    }
    if (!doc) return false;
    const hash = location.hash;
    const ok = applyDoc(doc, 'the share link');
    if (ok) {
      history.replaceState(null, '', `${location.pathname}${location.search}${hash}`);
      showMessage('Loaded the world from the share link.', 'info');
    }
    return ok;
  }

  async function loadFile(file) {
    let text;
    try {
      text = await file.text();
    } catch (err) {
      showMessage(`Could not read ${file.name}: ${errorMessage(err)}`);
      return;
    }
    let scenario;
    try {
      scenario = parseScenarioText(mod, text);
    } catch (err) {
      showMessage(`Refused ${file.name}: ${errorMessage(err)}. The current world is kept.`);
      return;
    }
    if (replaceWorld(scenario, { fit: true, source: file.name })) {
      if (scenario.munav) {
        state.params = { ...munavDefaults(mod), ...scenario.munav };
        syncParamInputs();
        try {
          rebuildRuns();
        } catch (err) {
          showMessage(`µNav parameters in ${file.name} refused: ${errorMessage(err)}`);
        }
      }
      state.preset = { name: null, params: {} };
      buildPresetParams();
      showMessage(`Loaded ${file.name}.`, 'info');
    }
  }

  function scenarioForSave() {
    const s = structuredClone(state.scenario);
    const defaults = munavDefaults(mod);
    const changed = MUNAV_FIELDS.some((f) => state.params[f.key] !== defaults[f.key]);
    if (changed) s.munav = { ...state.params };
    else delete s.munav;
    return s;
  }

  // ---- DOM wiring -----------------------------------------------------------

  function wire() {
    $('run').addEventListener('click', () => runner.play());
    $('pause').addEventListener('click', () => runner.pause());
    $('step').addEventListener('click', () => runner.stepOnce());
    $('reset').addEventListener('click', () => runner.reset());
    const speed = $('speed');
    speed.max = String(SPEED_MAX);
    speed.addEventListener('input', () => {
      runner.stepsPerSecond = sliderToSpeed(speed.value);
      $('speed-label').textContent = speedLabel(runner.stepsPerSecond);
      persistSoon();
    });
    $('algorithm').addEventListener('change', (e) => {
      state.algorithm = e.target.value;
      rebuildSafely();
    });
    $('compare').addEventListener('change', (e) => {
      state.compare = e.target.checked;
      rebuildSafely();
    });
    $('preset').addEventListener('change', (e) => choosePreset(e.target.value));
    $('save').addEventListener('click', () => {
      download('munav-scenario.json', new Blob([`${JSON.stringify(scenarioForSave(), null, 2)}\n`], { type: 'application/json' }));
    });
    $('load').addEventListener('change', (e) => {
      const file = e.target.files?.[0];
      if (file) loadFile(file);
      e.target.value = '';
    });
    $('share').addEventListener('click', async () => {
      const hash = encodeShare(currentDoc());
      history.replaceState(null, '', `${location.pathname}${location.search}#${hash}`);
      const field = $('share-url');
      field.value = location.href;
      field.hidden = false;
      field.select();
      try {
        await navigator.clipboard.writeText(location.href);
        showMessage('Share link copied to the clipboard (and in the address bar).', 'info');
      } catch {
        showMessage('Share link is in the address bar and the field below.', 'info');
      }
    });
    $('png').addEventListener('click', () => {
      state.dirty = true;
      draw();
      canvas.toBlob((blob) => blob && download('munav.png', blob), 'image/png');
    });
    $('csv').addEventListener('click', () => {
      download('munav-trajectory.csv', new Blob([trajectoryCsv(mod, runner.runs, state.scenario.dt ?? 0.05)], { type: 'text/csv' }));
    });
    $('undo').addEventListener('click', () => editor.undo());
    $('redo').addEventListener('click', () => editor.redo());
    $('fit').addEventListener('click', fitView);
    $('clear').addEventListener('click', () => editor.propose([]));
    $('snap').addEventListener('change', (e) => {
      editor.snap = e.target.checked;
    });
    $('grid-step').textContent = String(editor.gridStep);
    for (const el of document.querySelectorAll('[data-overlay]')) {
      el.addEventListener('change', () => {
        state.overlays[el.dataset.overlay] = el.checked;
        if (el.dataset.overlay === 'heat') refreshField();
        renderer.worldChanged();
        renderer.resetTrails();
        state.dirty = true;
        persistSoon();
      });
    }
    $('params-reset').addEventListener('click', () => {
      state.params = munavDefaults(mod);
      syncParamInputs();
      rebuildSafely();
    });
    $('noise-reset').addEventListener('click', () => {
      const sensor = { ...(state.scenario.sensor ?? {}), bearing_noise: 0, range_noise: 0, dropout: 0 };
      replaceWorld({ ...state.scenario, sensor }, { keepHistory: true, source: 'noise' });
    });
    $('help-open').addEventListener('click', () => toggleHelp(true));
    $('help-close').addEventListener('click', () => toggleHelp(false));
    $('help-dialog').addEventListener('click', (e) => {
      if (e.target === $('help-dialog')) toggleHelp(false);
    });

    const wrap = $('canvas-wrap');
    wrap.addEventListener('dragover', (e) => {
      e.preventDefault();
      $('drop-hint').hidden = false;
    });
    wrap.addEventListener('dragleave', () => {
      $('drop-hint').hidden = true;
    });
    wrap.addEventListener('drop', (e) => {
      e.preventDefault();
      $('drop-hint').hidden = true;
      const file = e.dataTransfer?.files?.[0];
      if (file) loadFile(file);
    });

    window.addEventListener('hashchange', loadFromHash);
    window.addEventListener('keydown', onKey);
    new ResizeObserver(() => {
      if (renderer.resize()) {
        publishMarkers();
        state.dirty = true;
      }
    }).observe(canvas);
  }

  function rebuildSafely() {
    try {
      rebuildRuns();
    } catch (err) {
      showMessage(errorMessage(err));
    }
    persistSoon();
  }

  /** The element that had focus when the help opened, to give it back. */
  let focusBeforeHelp = null;

  function toggleHelp(show) {
    const dialog = $('help-dialog');
    if (show) {
      focusBeforeHelp = document.activeElement;
      dialog.hidden = false;
      $('help-close').focus({ preventScroll: true });
      return;
    }
    const hadFocus = dialog.contains(document.activeElement);
    dialog.hidden = true;
    // Hand focus back now: left on the hidden close button until the
    // browser's own focus fix-up, it would swallow the next Space or Enter
    // (the key handler leaves those to a focused button).
    if (hadFocus) {
      if (focusBeforeHelp?.isConnected && focusBeforeHelp !== document.body) focusBeforeHelp.focus({ preventScroll: true });
      else document.activeElement?.blur();
    }
    focusBeforeHelp = null;
  }

  const RUN_KEYS = [
    ['Space', 'run / pause'],
    ['. or →', 'single step'],
    ['0 or Home', 'reset the run'],
    ['+ / −', 'faster / slower'],
    ['1 2 3 4', 'µNav, Bug2 left, Bug2 right, APF'],
    ['M', 'compare mode on / off'],
  ];
  const EDIT_KEYS = [
    ['Ctrl+Z', 'undo'],
    ['Ctrl+Shift+Z or Ctrl+Y', 'redo'],
    ['Delete / Backspace', 'delete the selected obstacle'],
    ['Enter', 'close the polygon being drawn'],
    ['Esc', 'cancel the shape / selection, close this help'],
    ['G', 'grid snapping on / off'],
    ['F', 'fit the view'],
    ['wheel / pinch', 'zoom; middle button or the pan tool drags the view'],
    ['?', 'this help'],
  ];

  function buildHelp() {
    const table = (title, rows) => {
      const t = document.createElement('table');
      t.innerHTML = `<caption>${title}</caption>`;
      for (const [k, v] of rows) {
        const tr = t.insertRow();
        const kd = tr.insertCell();
        kd.innerHTML = `<kbd>${k}</kbd>`;
        tr.insertCell().textContent = v;
      }
      return t;
    };
    $('help-body').replaceChildren(
      table('Running', RUN_KEYS),
      table('Tools', TOOLS.map((t) => [t.key.toUpperCase(), `${t.label} — ${t.hint}`])),
      table('Editing and view', EDIT_KEYS),
    );
  }

  function onKey(e) {
    const tag = e.target?.tagName;
    const typing = tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA';
    if (e.key === 'Escape') {
      if (!$('help-dialog').hidden) toggleHelp(false);
      else editor.cancel();
      return;
    }
    if (typing && e.target.type !== 'checkbox' && e.target.type !== 'range') return;
    // A focused checkbox or slider keeps its own Space, Enter and arrow keys.
    if (typing && [' ', 'Enter', 'ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown'].includes(e.key)) return;
    if (e.target?.tagName === 'BUTTON' && (e.key === ' ' || e.key === 'Enter')) return;
    const mod1 = e.ctrlKey || e.metaKey;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (mod1 && key === 'z') {
      e.preventDefault();
      if (e.shiftKey) editor.redo();
      else editor.undo();
      return;
    }
    if (mod1 && key === 'y') {
      e.preventDefault();
      editor.redo();
      return;
    }
    if (mod1 || e.altKey) return;
    const tool = TOOLS.find((t) => t.key === key);
    if (tool) {
      setTool(tool.id);
      return;
    }
    switch (key) {
      case ' ':
        e.preventDefault();
        runner.toggle();
        break;
      case '.':
      case 'ArrowRight':
        e.preventDefault();
        runner.stepOnce();
        break;
      case '0':
      case 'Home':
        runner.reset();
        break;
      case '+':
      case '=':
      case '-':
      case '_': {
        const s = $('speed');
        s.value = String(Number(s.value) + (key === '+' || key === '=' ? 2 : -2));
        s.dispatchEvent(new Event('input'));
        break;
      }
      case '1':
      case '2':
      case '3':
      case '4':
        state.algorithm = ALGORITHMS[Number(key) - 1];
        $('algorithm').value = state.algorithm;
        rebuildSafely();
        break;
      case 'm':
        state.compare = !state.compare;
        $('compare').checked = state.compare;
        rebuildSafely();
        break;
      case 'g':
        editor.snap = !editor.snap;
        $('snap').checked = editor.snap;
        break;
      case 'f':
        fitView();
        break;
      case 'Delete':
      case 'Backspace':
        e.preventDefault();
        editor.deleteSelection();
        break;
      case 'Enter':
        editor.closePolygon();
        break;
      case '?':
        toggleHelp($('help-dialog').hidden);
        break;
      default:
        break;
    }
  }

  // ---- the frame loop -------------------------------------------------------

  function draw() {
    const runs = runner.runs;
    const states = runs.map((r) => r.sim.state());
    const ulNow = Number(states[0]?.telemetry?.UL);
    const ul = ulNow > 0 ? ulNow : Number(renderer.field?.ul);
    renderer.draw({
      scenario: state.scenario,
      runs,
      primary: 0,
      epoch: runner.epoch,
      states,
      overlays: state.overlays,
      selection: editor.selection,
      hoverSample: state.hover,
      preview: (ctx, r) => editor.preview(ctx, r),
      dragMarker: editor.dragMarker(),
      gridStep: editor.gridStep,
      ul,
    });
    publishMarkers();
    state.dirty = false;
  }

  function frame(dt) {
    const stepped = runner.advance(dt);
    const t0 = performance.now();
    const running = runner.phase === Phase.RUNNING;
    if (running || stepped || state.dirty) draw();
    if (running) {
      state.sinceReadout += dt;
      state.sincePlot += dt;
      if (state.sinceReadout >= READOUT_PERIOD_S) {
        state.sinceReadout = 0;
        updateReadouts();
      }
      if (state.sincePlot >= PLOT_PERIOD_S) {
        state.sincePlot = 0;
        plots.update(primaryRun()?.sim, state.scenario.dt ?? 0.05);
      }
    }
    // Keep up with the display: when frames come late (slow drawing, a busy
    // machine), spend less of the next ones stepping; recover slowly.
    const drawMs = performance.now() - t0;
    const late = dt > 0.021 || drawMs > 6;
    runner.budgetMs = Math.max(2, Math.min(FRAME_BUDGET_MS, late ? runner.budgetMs * 0.8 : runner.budgetMs + 0.2));
  }

  // ---- start ----------------------------------------------------------------

  function start() {
    $('version').textContent = `munav ${mod.version()}`;
    buildPresetSelect();
    buildTools();
    buildParamsPanel();
    buildNoisePanel();
    buildHelp();
    wire();
    setTool('select');
    renderer.resize();

    let loaded = false;
    if (location.hash) loaded = loadFromHash();
    if (!loaded) {
      const local = loadLocal(mod);
      if (local) loaded = applyDoc(local, 'the saved world');
    }
    if (!loaded) {
      const name = presetList.some((p) => p.name === 'blocks') ? 'blocks' : presetList[0]?.name;
      state.preset = { name, params: {} };
      buildPresetParams();
      loaded = regeneratePreset(true);
    }
    syncControls();
    updateButtons();
    startLoop(frame);
    document.body.dataset.ready = 'true';
  }

  return { start, state, runner };
}

/**
 * The named values of a small integer preset parameter, read from its doc
 * ("0 = outside, 1 = inside" or "0 blocks, 1 rooms"), or null when the doc
 * does not name them.
 */
function enumChoices(p) {
  if (!(p.max - p.min <= 8)) return null;
  const named = new Map();
  for (const m of p.doc.matchAll(/(\d+)\s*=\s*([^,;]+)/g)) named.set(Number(m[1]), m[2].trim());
  if (named.size < 2) for (const m of p.doc.matchAll(/(?:^|[:,]\s*)(\d+) ([\w-]+)/g)) named.set(Number(m[1]), m[2]);
  const out = [];
  for (let v = p.min; v <= p.max; v++) if (named.has(v)) out.push([v, named.get(v)]);
  return out.length >= 2 ? out : null;
}

function fmtNum(v) {
  if (!Number.isFinite(v)) return String(v);
  return String(Math.round(v * 1e6) / 1e6);
}

loadMunav()
  .then((mod) => createApp(mod).start())
  .catch((err) => {
    const st = document.getElementById('status');
    st.textContent = `The simulator could not start: ${errorMessage(err)}. Build the wasm package with \`make build\`.`;
    st.dataset.status = 'error';
    console.error(err);
  });
