// <munav-sim>: a live µNav simulation to embed in a documentation page with
// one script import:
//
//   <script type="module" src="https://…/munav-sim.js"></script>
//   <munav-sim preset="spirals" algorithm="munav" autoplay controls="minimal"></munav-sim>
//
// Attributes (all optional; changing one rebuilds the simulation):
//   preset         scenario family from presets() (default "blocks")
//   preset-params  JSON object of that family's parameters, e.g. '{"n": 3}'
//   src            URL of a scenario JSON file (used instead of preset)
//   algorithm      munav | bug2-left | bug2-right | apf (default munav)
//   autoplay       start running as soon as the world is loaded
//   controls       "minimal" (run/pause, reset, status; the default),
//                  "full" (plus algorithm and speed) or "none"
//   speed          steps per second, or "max" (default 200)
//   overlays       comma list of trail, vectors, range, hitleave, heat
//                  (default "trail,vectors,range,hitleave")
//
// Each element owns its Simulation, renderer and animation loop, so several on
// one page run independently; an element scrolled out of view holds still.
// The host element reflects the run in its `data-phase` and `data-status`
// attributes and fires a `munav-finished` event with the outcome.

import { loadMunav, errorMessage } from './wasm.js';
import { Runner, Phase, ALGORITHM_NAMES, startLoop, speedLabel, sliderToSpeed, speedToSlider, SPEED_MAX } from './runner.js';
import { Renderer } from './render.js';
import { sceneBox } from './geometry.js';
import { scenarioProblems } from './scenarios.js';

const STYLE = `
:host { display: block; position: relative; width: 100%; aspect-ratio: 4 / 3; min-height: 200px;
  font: 14px system-ui, sans-serif; color: #1c2530; border: 1px solid #d5dae0; border-radius: 6px;
  overflow: hidden; background: #f7f8fa; contain: content; }
.box { position: absolute; inset: 0; display: flex; flex-direction: column; }
canvas { flex: 1; min-height: 0; width: 100%; display: block; }
.bar { display: flex; flex-wrap: wrap; gap: 0.4rem; align-items: center; padding: 0.3rem 0.4rem;
  background: #fff; border-top: 1px solid #d5dae0; }
button, select { font: inherit; padding: 0.2rem 0.55rem; border: 1px solid #9aa4af; border-radius: 5px;
  background: #fff; color: inherit; cursor: pointer; }
button:disabled { opacity: 0.45; cursor: default; }
button:focus-visible, select:focus-visible, input:focus-visible { outline: 2px solid #1f6fd1; }
.status { flex: 1; min-width: 8rem; color: #3b4550; font-variant-numeric: tabular-nums; }
.status.error { color: #8a1c12; }
input[type=range] { width: 6rem; }
[hidden] { display: none !important; }
`;

const OVERLAY_NAMES = ['trail', 'vectors', 'range', 'hitleave', 'heat'];

export class MunavSim extends HTMLElement {
  static observedAttributes = ['preset', 'preset-params', 'src', 'algorithm', 'controls', 'speed', 'overlays'];

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    root.innerHTML = `<style>${STYLE}</style>
      <div class="box">
        <canvas part="canvas" data-testid="world" aria-label="µNav simulation"></canvas>
        <div class="bar" part="controls">
          <button type="button" data-testid="run" class="play">▶ Run</button>
          <button type="button" data-testid="reset" class="reset">↺ Reset</button>
          <select data-testid="algorithm" class="algo" aria-label="algorithm">
            ${Object.entries(ALGORITHM_NAMES).map(([k, v]) => `<option value="${k}">${v}</option>`).join('')}
          </select>
          <input type="range" data-testid="speed" class="speed" min="0" max="${SPEED_MAX}" aria-label="speed">
          <span class="status" data-testid="status" role="status">loading…</span>
        </div>
      </div>`;
    this.$ = (sel) => root.querySelector(sel);
    this.mod = null;
    this.runner = null;
    this.renderer = null;
    this.stopLoop = null;
    this.scenario = null;
    this.loadToken = 0;
    this.readoutAge = 0;
    this.dirty = true;
    this.$('.play').addEventListener('click', () => {
      this.runner?.toggle();
    });
    this.$('.reset').addEventListener('click', () => this.runner?.reset());
    this.$('.algo').addEventListener('change', (e) => this.setAttribute('algorithm', e.target.value));
    this.$('.speed').addEventListener('input', (e) => {
      if (this.runner) this.runner.stepsPerSecond = sliderToSpeed(e.target.value);
    });
  }

  connectedCallback() {
    this.applyControls();
    this.load();
  }

  disconnectedCallback() {
    this.stopLoop?.();
    this.stopLoop = null;
    this.runner?.freeRuns();
    this.runner = null;
    this.resizeObserver?.disconnect();
    this.visibility?.disconnect();
  }

  attributeChangedCallback(name) {
    if (!this.isConnected) return;
    if (name === 'controls') this.applyControls();
    else if (name === 'speed' && this.runner) {
      this.runner.stepsPerSecond = this.speedAttr();
      this.$('.speed').value = String(speedToSlider(this.runner.stepsPerSecond));
    }
    else if (name === 'overlays') this.dirty = true;
    else this.load();
  }

  applyControls() {
    const mode = this.getAttribute('controls') ?? 'minimal';
    this.$('.bar').hidden = mode === 'none';
    const full = mode === 'full';
    this.$('.algo').hidden = !full;
    this.$('.speed').hidden = !full;
  }

  speedAttr() {
    const s = this.getAttribute('speed');
    if (s === 'max') return Infinity;
    const v = Number(s);
    return s !== null && Number.isFinite(v) && v > 0 ? v : 200;
  }

  overlays() {
    const attr = this.getAttribute('overlays');
    const on = attr === null ? ['trail', 'vectors', 'range', 'hitleave'] : attr.split(',').map((x) => x.trim());
    return Object.fromEntries(OVERLAY_NAMES.map((k) => [k, on.includes(k)]));
  }

  async scenarioFromAttributes(mod) {
    const src = this.getAttribute('src');
    if (src) {
      const res = await fetch(new URL(src, document.baseURI));
      if (!res.ok) throw new Error(`src: ${src} answered ${res.status}`);
      const scenario = await res.json();
      const problems = scenarioProblems(mod, scenario);
      if (problems.length) throw new Error(`src: ${problems.join('; ')}`);
      return scenario;
    }
    let params = {};
    const raw = this.getAttribute('preset-params');
    if (raw) {
      try {
        params = JSON.parse(raw);
      } catch {
        throw new Error('preset-params: not a JSON object');
      }
    }
    return mod.preset(this.getAttribute('preset') ?? 'blocks', params);
  }

  async load() {
    const token = ++this.loadToken;
    try {
      const mod = this.mod ?? (await loadMunav());
      this.mod = mod;
      const scenario = await this.scenarioFromAttributes(mod);
      if (token !== this.loadToken || !this.isConnected) return;
      if (!this.runner) {
        this.runner = new Runner(mod, () => this.phaseChanged());
        this.renderer = new Renderer(this.$('canvas'), mod);
        this.resizeObserver = new ResizeObserver(() => {
          if (this.renderer.resize() && this.scenario) this.renderer.fit(sceneBox(this.scenario));
          this.dirty = true;
        });
        this.resizeObserver.observe(this.$('canvas'));
        this.visibility = new IntersectionObserver((entries) => {
          this.visible = entries[entries.length - 1].isIntersecting;
        });
        this.visibility.observe(this);
      }
      const algorithm = this.getAttribute('algorithm') ?? 'munav';
      this.$('.algo').value = algorithm;
      this.runner.stepsPerSecond = this.speedAttr();
      this.$('.speed').value = String(speedToSlider(this.runner.stepsPerSecond));
      this.runner.load(scenario, [algorithm]);
      this.scenario = scenario;
      this.renderer.fit(sceneBox(scenario));
      this.renderer.worldChanged();
      if (this.overlays().heat) {
        const box = sceneBox(scenario);
        this.renderer.setField(this.runner.runs[0].sim.sampleField(box, 120, 90), box);
      } else {
        this.renderer.setField(null);
      }
      this.stopLoop ??= startLoop((dt) => this.frame(dt));
      if (this.hasAttribute('autoplay')) this.runner.play();
      this.dirty = true;
      this.phaseChanged();
    } catch (err) {
      if (token !== this.loadToken) return;
      const st = this.$('.status');
      st.textContent = `cannot start: ${errorMessage(err)}`;
      st.classList.add('error');
      this.dataset.status = 'error';
    }
  }

  phaseChanged() {
    const r = this.runner;
    if (!r) return;
    this.dataset.phase = r.phase;
    this.$('.play').textContent = r.phase === Phase.RUNNING ? '❚❚ Pause' : '▶ Run';
    this.$('.play').disabled = r.phase === Phase.FINISHED;
    this.readout();
    if (r.phase === Phase.FINISHED) {
      this.dispatchEvent(new CustomEvent('munav-finished', { detail: r.runs[0].sim.outcome() }));
    }
  }

  readout() {
    const run = this.runner?.runs[0];
    if (!run) return;
    const o = run.sim.outcome();
    const name = ALGORITHM_NAMES[run.algorithm];
    const st = this.$('.status');
    st.classList.remove('error');
    this.dataset.status = o.status;
    if (o.status === 'reached') st.textContent = `${name} reached the goal: ${o.steps} steps, ${o.path_length.toFixed(2)} m`;
    else if (o.status === 'unreachable') st.textContent = `${name}: unreachable (after ${o.steps} steps)`;
    else if (o.status === 'timeout') st.textContent = `${name}: timeout after ${o.steps} steps`;
    else st.textContent = `${name}: step ${o.steps} · ${speedLabel(this.runner.stepsPerSecond)}`;
  }

  frame(dt) {
    const r = this.runner;
    // Scrolled out of sight: the run holds still (and costs nothing) until it is back.
    if (!r || !this.scenario || this.visible === false) return;
    const stepped = r.advance(dt);
    if (!stepped && !this.dirty && r.phase !== Phase.RUNNING) return;
    const states = r.runs.map((run) => run.sim.state());
    this.renderer.draw({
      scenario: this.scenario,
      runs: r.runs,
      primary: 0,
      epoch: r.epoch,
      states,
      overlays: this.overlays(),
      selection: -1,
      hoverSample: null,
      ul: Number(states[0]?.telemetry?.UL) > 0 ? Number(states[0].telemetry.UL) : Number(this.renderer.field?.ul),
    });
    this.dirty = false;
    this.readoutAge += dt;
    if (this.readoutAge > 0.1) {
      this.readoutAge = 0;
      this.readout();
    }
  }

  /** The current outcome of the run ({status, reached, steps, path_length, …}). */
  get outcome() {
    return this.runner?.runs[0]?.sim.outcome() ?? null;
  }
}

if (!customElements.get('munav-sim')) customElements.define('munav-sim', MunavSim);
