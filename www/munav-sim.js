// <munav-sim>: a live µNav simulation to embed in a documentation page with
// one script import:
//
//   <script type="module" src="https://…/munav-sim.js"></script>
//   <munav-sim preset="spirals" algorithm="munav" autoplay controls="minimal"></munav-sim>
//
// Attributes (all optional; changing one rebuilds the simulation, except the
// display ones marked *, which apply at once). docs/EMBED.md has an example of each.
//   preset         scenario family from presets() (default "blocks")
//   preset-params  JSON object of that family's parameters, e.g. '{"n": 3}'
//   src            URL of a scenario JSON file (used instead of preset)
//   algorithm      munav | munav-paper | bug2-left | bug2-right | apf | bug1 | distbug |
//                  tangent-bug | wall-left | wall-right (default munav)
//   autoplay       start running as soon as the world is loaded
//   controls *     "minimal" (run/pause, reset, status; the default),
//                  "full" (plus algorithm and speed) or "none" (a replay
//                  button appears on the canvas when the run has ended)
//   speed *        steps per second, or "max" (default 200)
//   overlays *     comma list of trail, vectors, range, hitleave, heat
//                  (default "trail,vectors,range,hitleave")
//   plots *        small plots of α̂, α with αub, β, and U with UL, with
//                  hit / leave / Rule 1 / Rule 2 markers (off unless present)
//   readout *      the live values of the detectors, each with its note
//   legend *       the key of the colours and symbols
//   explain *      the "how µNav works" note that follows the run
//   height *       height of the canvas (CSS length, a number of px, or a
//                  percentage of the element's width; default: 75%)
//   worker         "off": the run is stepped on the page's thread (read when
//                  the element starts). By default a world where nothing
//                  moves by itself is stepped in a Web Worker, as on the demo
//                  page (sim-worker.js, remotesim.js); on the page's thread
//                  when the browser gives no module worker or it fails
// A boolean attribute is on when present, unless its value is "off" or "false".
//
// Each element owns its Simulation (and its worker), renderer and animation
// loop, so several on one page run independently; an element scrolled out of
// view holds still (its worker too). One moved in the document (taken out and
// put back within a task) goes on with its run; one taken out for longer
// frees its run and workers, and loads its world again when it comes back.
// The host element reflects the run in its `data-phase` and `data-status`
// attributes and fires a `munav-finished` event with the outcome. When the
// world cannot be loaded (bad attribute, unreachable src) the canvas shows the
// message instead of staying blank.
//
// The plots are drawn on a canvas here rather than with uPlot (as the demo
// page does) so that the element, and the npm package that ships it, have no
// dependencies.

import { loadMunav, errorMessage } from './wasm.js';
import { Runner, Phase, ALGORITHM_NAMES, startLoop, speedLabel, sliderToSpeed, showSpeedSlider, SPEED_MAX } from './runner.js';
import { Renderer, simViews, channelNames } from './render.js';
import { SimWorker, heavyCells, DETACH_CELLS } from './remotesim.js';
import { DynamicLayer } from './dynlayer.js';
import { sceneBox } from './geometry.js';
import { scenarioProblems } from './scenarios.js';
import { EXPLAIN, EVENT_KINDS, runEventsOf, narrate, fixed } from './explain.js';

const STYLE = `
/* The element's text is English, numbers and units in it: laid out left to right whatever the
   page's direction and text styles (on a dir="rtl" page "5 m" was drawn "m 5", "-16.04" "16.04-"). */
:host { display: block; position: relative; width: 100%;
  font: 14px system-ui, sans-serif; color: #1c2530; border: 1px solid #d5dae0; border-radius: 6px;
  overflow: hidden; background: #f7f8fa; contain: content;
  direction: ltr; unicode-bidi: isolate; text-align: left; text-transform: none; text-indent: 0;
  letter-spacing: normal; word-spacing: normal; white-space: normal; }
/* A height given to the element itself (CSS: munav-sim { height: 300px }) is
   filled: the canvas takes what the bar and the other parts leave (down to
   its min-height), instead of running under them, cut off, or leaving a
   band. An element of auto height is as tall as its parts. */
.box { display: flex; flex-direction: column; height: 100%; }
.box > * { flex: none; }
.stage { position: relative; width: 100%; aspect-ratio: 4 / 3; min-height: 160px; flex: 1 1 auto; }
canvas.world { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.bar { display: flex; flex-wrap: wrap; gap: 0.4rem; align-items: center; padding: 0.3rem 0.4rem;
  background: #fff; border-top: 1px solid #d5dae0; }
button, select { font: inherit; padding: 0.2rem 0.55rem; border: 1px solid #9aa4af; border-radius: 5px;
  background: #fff; color: inherit; cursor: pointer; }
button:disabled { opacity: 0.45; cursor: default; }
button:focus-visible, select:focus-visible, input:focus-visible { outline: 2px solid #1f6fd1; }
.status { flex: 1; min-width: 8rem; color: #3b4550; font-variant-numeric: tabular-nums; }
.status.error { color: #8a1c12; }
.live { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
input[type=range] { width: 6rem; }
select { max-width: 100%; }
.error-box { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; padding: 1rem;
  text-align: center; background: #fdecea; color: #8a1c12; font-weight: 600; }
.replay { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); font-size: 1.1rem;
  padding: 0.5rem 1rem; box-shadow: 0 2px 8px rgba(0,0,0,0.2); }
.readout { display: flex; flex-wrap: wrap; gap: 0.1rem 0.8rem; padding: 0.3rem 0.5rem; font-size: 0.8rem;
  font-variant-numeric: tabular-nums; background: #fff; border-top: 1px solid #d5dae0; }
.readout b { color: #56606b; font-weight: 600; }
.readout [title] { cursor: help; text-decoration: underline dotted #9aa4af; }
.legend { display: flex; flex-wrap: wrap; gap: 0.1rem 0.8rem; padding: 0.3rem 0.5rem; font-size: 0.8rem; color: #56606b;
  background: #fff; border-top: 1px solid #d5dae0; }
.legend i { display: inline-block; width: 0.8em; height: 0.8em; margin-right: 0.25em; vertical-align: -0.05em; border-radius: 50%; }
.explain { margin: 0; padding: 0.35rem 0.5rem; font-size: 0.85rem; background: #f3f0fa; border-top: 1px solid #d5dae0; }
.plot-key { display: flex; flex-wrap: wrap; gap: 0.1rem 0.8rem; padding: 0.25rem 0.5rem 0; font-size: 0.75rem; color: #56606b;
  background: #fff; border-top: 1px solid #d5dae0; }
.plot-key i { display: inline-block; width: 0; height: 0.9em; margin-right: 0.3em; vertical-align: -0.1em; border-left: 2px solid; }
.plot-key [title] { cursor: help; }
canvas.plots { display: block; width: 100%; height: 220px; background: #fff; border-top: 1px solid #d5dae0; }
[hidden] { display: none !important; }
`;

/**
 * The strips of the element's plots: [title, [channel, colour]…]; `{algo}`
 * in a title is the run's algorithm without its side (every bug algorithm
 * and the wall follower record the distance to the goal).
 */
const STRIPS = [
  ['α̂ (10)', [['alpha_hat', '#1f6fd1']]],
  ['α, αub (13)', [['alpha', '#d7301f'], ['alpha_ub', '#7b3294']]],
  ['β (16)', [['beta', '#1a9850']]],
  ['U (1), UL', [['UL', '#111111'], ['U', '#8a5fc0']]],
  // (What each leave rule compares the distance with: Bug2's at the last hit, Bug1's closest on the circuit, DistBug's d_min.)
  ['{algo}: distance (m)', [['goal_distance', '#1f6fd1'], ['hit_distance', '#d7301f'], ['best_distance', '#1a9850'], ['min_distance', '#1a9850']]],
  ['APF: U', [['u', '#8a5fc0']]],
];
/** Channels of the element's readout. */
const READOUT = ['alpha_hat', 'alpha', 'alpha_ub', 'beta', 'UL', 'U', 'goal_distance', 'hit_distance', 'u'];

const OVERLAY_NAMES = ['trail', 'vectors', 'range', 'hitleave', 'heat'];

/**
 * The canvas's `aspect-ratio` and `height` for a `height` attribute: a number of pixels or
 * a CSS length as given; a percentage of the element's width as the ratio ("50%": half as
 * tall as wide; the default is 75 %), as a percentage of the element's own height would be
 * of nothing in an element of auto height (the canvas fell to 60 px). Empty or "auto": the
 * default (both ''). Anything else: null.
 */
function heightStyle(attr) {
  const h = (attr ?? '').trim();
  if (h === '' || h === 'auto') return ['', ''];
  const share = /^(\d*\.?\d+)%$/.exec(h);
  if (share && Number(share[1]) > 0) return [`100 / ${share[1]}`, ''];
  const css = /^\d*\.?\d+$/.test(h) ? `${h}px` : h;
  // A length (px, em, vh, calc() of lengths…); a keyword or a bare number fails inside calc().
  if (!css.includes('%') && CSS.supports('height', `calc(${css} + 0px)`)) return ['auto', css];
  return null;
}

/** Resolves in a task of its own (a message: not throttled in a background tab as setTimeout is). */
function nextTask() {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

export class MunavSim extends HTMLElement {
  static observedAttributes = [
    'preset', 'preset-params', 'src', 'algorithm', 'controls', 'speed', 'overlays', 'plots', 'readout', 'legend', 'explain', 'height',
  ];

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    root.innerHTML = `<style>${STYLE}</style>
      <div class="box">
        <div class="stage" part="stage">
          <canvas class="world" part="canvas" data-testid="world" role="img" aria-label="µNav simulation"></canvas>
          <div class="error-box" part="error" data-testid="error" role="alert" hidden></div>
          <button type="button" class="replay" data-testid="replay" hidden>↻ Replay</button>
        </div>
        <div class="legend" part="legend" data-testid="legend" hidden>
          <span data-key="trail"><i style="background:#1f6fd1"></i>heading to the goal</span>
          <span data-key="trail"><i style="background:#e67e22"></i>boundary following</span>
          <span data-key="hitleave"><i style="background:#c0392b;border-radius:0"></i>hit</span>
          <span data-key="hitleave"><i style="background:#1a9850;border-radius:0;clip-path:polygon(50% 0,100% 100%,0 100%)"></i>leave</span>
          <span data-key="heat"><i style="background:#111;height:2px;vertical-align:0.2em;border-radius:0"></i>U = UL line</span>
          <span data-key="mline"><i style="background:#444;height:2px;vertical-align:0.2em;border-radius:0"></i>M-line</span>
          <span data-key="vectors"><i style="background:#1a9850;height:2px;vertical-align:0.2em;border-radius:0"></i>goal bearing</span>
          <span data-key="vectors"><i style="background:#c0392b;height:2px;vertical-align:0.2em;border-radius:0"></i>closest obstacle</span>
        </div>
        <div class="readout" part="readout" data-testid="readout" hidden></div>
        <p class="explain" part="explain" data-testid="explain" aria-live="polite" hidden></p>
        <div class="plot-key" part="plot-key" data-testid="plot-key" hidden></div>
        <canvas class="plots" part="plots" data-testid="plots" role="img" aria-label="plots of the run" hidden></canvas>
        <div class="bar" part="controls">
          <button type="button" data-testid="run" class="play">▶ Run</button>
          <button type="button" data-testid="reset" class="reset">↺ Reset</button>
          <select data-testid="algorithm" class="algo" aria-label="algorithm">
            ${Object.entries(ALGORITHM_NAMES).map(([k, v]) => `<option value="${k}">${v}</option>`).join('')}
          </select>
          <input type="range" data-testid="speed" class="speed" min="0" max="${SPEED_MAX}" aria-label="speed">
          <span class="status" data-testid="status">loading…</span>
        </div>
        <span class="live" data-testid="status-live" role="status" aria-live="polite"></span>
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
      if (this.failed) return;
      // After the end, Run starts over.
      if (this.runner?.phase === Phase.FINISHED) this.runner.reset();
      this.runner?.toggle();
    });
    this.$('.reset').addEventListener('click', () => {
      if (!this.failed) this.runner?.reset();
    });
    this.$('.replay').addEventListener('click', () => {
      if (this.failed) return;
      this.runner?.reset();
      this.runner?.play();
    });
    this.$('.algo').addEventListener('change', (e) => this.setAttribute('algorithm', e.target.value));
    this.$('.speed').addEventListener('input', (e) => {
      if (!this.runner) return;
      this.runner.stepsPerSecond = sliderToSpeed(e.target.value);
      showSpeedSlider(e.target, this.runner.stepsPerSecond, false);
    });
  }

  connectedCallback() {
    this.applyControls();
    this.applyDisplay();
    // Moved in the document (taken out and put back in the same task: a carousel, a reordered list):
    // its run goes on where it was, unless an attribute changed meanwhile.
    if (this.runner && this.scenario && !this.failed && !this.changedOut) {
      this.dirty = true;
      return;
    }
    this.changedOut = false;
    this.requestLoad();
  }

  /**
   * Loads the world the attributes name, once for all the changes of this
   * task: an upgraded element's attributes each call attributeChangedCallback
   * before connectedCallback, and a script may set preset, then
   * preset-params, then algorithm; each loading at once fetched and parsed a
   * `src` world again (the loads before the last are dropped only after
   * their fetch).
   */
  requestLoad() {
    if (this.loadQueued) return;
    this.loadQueued = true;
    queueMicrotask(() => {
      this.loadQueued = false;
      if (this.isConnected) this.load();
    });
  }

  /** Whether boolean attribute `name` is on (present, and not "off" / "false"). */
  flag(name) {
    const v = this.getAttribute(name);
    return v !== null && v !== 'off' && v !== 'false';
  }

  /** Shows the parts the display attributes ask for and sizes the canvas. */
  applyDisplay() {
    this.$('.legend').hidden = !this.flag('legend');
    this.$('.readout').hidden = !this.flag('readout');
    this.$('.explain').hidden = !this.flag('explain');
    this.$('.plots').hidden = !this.flag('plots');
    this.$('.plot-key').hidden = !this.flag('plots');
    let style = heightStyle(this.getAttribute('height'));
    if (!style) {
      this.warn(`height="${this.getAttribute('height')}": not a number of pixels, a CSS length or a percentage of the element's width; the default height is used`);
      style = ['', ''];
    }
    const [ratio, height] = style;
    const stage = this.$('.stage');
    stage.style.aspectRatio = ratio;
    stage.style.height = height;
    // The height asked for, not the default's floor of 160 px (down to 60 px).
    stage.style.minHeight = ratio || height ? '60px' : '';
    this.dirty = true;
    this.extrasAge = Infinity;
  }

  disconnectedCallback() {
    // Ended once the element is still out of the document after this task's microtasks (not if it was only moved).
    queueMicrotask(() => {
      if (!this.isConnected) this.teardown();
    });
  }

  /** Stops the element's run, its loop and its workers (it left the document). */
  teardown() {
    this.changedOut = false;
    this.stopLoop?.();
    this.stopLoop = null;
    this.runner?.freeRuns();
    this.runner?.host?.terminate();
    this.runner = null;
    // (A connected element makes a renderer of its own again.)
    this.renderer?.contourWorker?.worker.terminate();
    this.resizeObserver?.disconnect();
    this.visibility?.disconnect();
  }

  attributeChangedCallback(name) {
    if (!this.isConnected) {
      // (Out of the document: applied when it comes back.)
      this.changedOut = true;
      return;
    }
    if (name === 'controls') this.applyControls();
    else if (name === 'speed') {
      // (Before the first load ends there is no runner: the load reads the attribute.)
      if (this.runner) {
        this.runner.stepsPerSecond = this.speedAttr();
        showSpeedSlider(this.$('.speed'), this.runner.stepsPerSecond);
      }
    }
    else if (name === 'overlays') {
      this.dirty = true;
      this.applyLegend();
      // The heat map switched on after the world loaded: sampled now (a load without it sampled none).
      if (this.overlays().heat && this.runner?.runs.length && !this.failed && !this.heatToken) this.sampleHeat(this.loadToken);
    }
    else if (['plots', 'readout', 'legend', 'explain', 'height'].includes(name)) this.applyDisplay();
    else this.requestLoad();
  }

  /**
   * Shows the legend's entries for what is drawn: the trail's colours, hit
   * and leave, the U = UL line (with the heat overlay), Bug2's M-line, the
   * percept's vectors.
   */
  applyLegend() {
    const on = this.overlays();
    const algorithm = this.runner?.runs[0]?.algorithm ?? this.getAttribute('algorithm') ?? 'munav';
    const shown = { ...on, mline: algorithm.startsWith('bug2') };
    for (const span of this.shadowRoot.querySelectorAll('.legend [data-key]')) span.hidden = !shown[span.dataset.key];
  }

  /**
   * A display attribute's value that means nothing (speed="fast"): said once per value in the
   * console, naming the attribute, while the default applies.
   */
  warn(text) {
    this.warned ??= new Set();
    if (this.warned.has(text)) return;
    this.warned.add(text);
    console.warn(`<munav-sim${this.id ? ` id="${this.id}"` : ''}> ${text}`);
  }

  applyControls() {
    let mode = this.getAttribute('controls') ?? 'minimal';
    if (!['minimal', 'full', 'none'].includes(mode)) {
      this.warn(`controls="${mode}": not minimal, full or none; minimal is used`);
      mode = 'minimal';
    }
    this.$('.bar').hidden = mode === 'none';
    const full = mode === 'full';
    this.$('.algo').hidden = !full;
    this.$('.speed').hidden = !full;
  }

  speedAttr() {
    const s = this.getAttribute('speed');
    if (s === 'max') return Infinity;
    const v = Number(s);
    if (s !== null && Number.isFinite(v) && v > 0) return v;
    if (s !== null) this.warn(`speed="${s}": not a number of steps per second above 0 or "max"; 200 is used`);
    return 200;
  }

  overlays() {
    const attr = this.getAttribute('overlays');
    const on = attr === null ? ['trail', 'vectors', 'range', 'hitleave'] : attr.split(',').map((x) => x.trim()).filter(Boolean);
    const unknown = on.filter((k) => !OVERLAY_NAMES.includes(k));
    if (unknown.length) this.warn(`overlays="${attr}": no overlay ${unknown.map((k) => `"${k}"`).join(', ')} (the overlays are ${OVERLAY_NAMES.join(', ')})`);
    return Object.fromEntries(OVERLAY_NAMES.map((k) => [k, on.includes(k)]));
  }

  async scenarioFromAttributes(mod) {
    const src = this.getAttribute('src');
    if (src) {
      const res = await fetch(new URL(src, document.baseURI));
      if (!res.ok) throw new Error(`src: ${src} answered ${res.status}`);
      let scenario;
      try {
        scenario = await res.json();
      } catch (err) {
        throw new Error(`src: ${src} is not a JSON scenario (${errorMessage(err)})`);
      }
      // A world too large to check on the page's thread is checked by the Simulation that builds it (here or in the worker).
      const problems = heavyCells(scenario) >= DETACH_CELLS ? [] : scenarioProblems(mod, scenario);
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
      // The world is built in a task of this element's own: every element of a
      // page waits for the one module, and its promise ran all their loads in
      // one microtask checkpoint (8 elements: 1.2 s without a frame or input).
      await nextTask();
      if (token !== this.loadToken || !this.isConnected) return;
      const scenario = await this.scenarioFromAttributes(mod);
      if (token !== this.loadToken || !this.isConnected) return;
      this.failed = false;
      if (!this.runner) {
        this.runner = new Runner(mod, () => this.phaseChanged());
        // A world too large for the page's thread is built (and validated) by the worker: its refusal shows here.
        this.runner.onRefused = (message) => this.showFailure(new Error(message));
        // The runs of static worlds are stepped in a worker (remotesim.js), as on the demo page; `worker="off"`: on the page's thread.
        const off = ['off', 'false'].includes(this.getAttribute('worker'));
        if (!off && typeof Worker === 'function') {
          try {
            this.runner.useWorker(new SimWorker());
          } catch {
            // No worker (a page that forbids them): the runs stay on the page's thread.
          }
        }
        this.renderer = new Renderer(this.$('canvas.world'), mod);
        // A large map's bitmap made in a worker (gridimage.js) is drawn when it comes.
        this.renderer.onInvalidate = () => {
          this.dirty = true;
        };
        // Obstacles that move are drawn where they are now, with their paths (dynlayer.js).
        this.dynamic = new DynamicLayer();
        // A new size refits the world (the element has no pan or zoom). The
        // size is compared with the last fit's, not taken from resize()'s
        // answer: a playing run's frame may have measured the new size first.
        this.resizeObserver = new ResizeObserver(() => {
          this.renderer.resize();
          const size = `${this.renderer.width}x${this.renderer.height}`;
          if (this.scenario && size !== this.fittedSize) this.fitWorld();
          this.dirty = true;
          // A resize clears the canvas: out of view no frame redraws it, so it
          // would come back into view blank for a frame. Drawn now (the
          // observer runs before the page is painted), it never shows so.
          if (this.visible === false && this.scenario && !this.failed && this.runner?.runs.length) this.paint();
        });
        this.resizeObserver.observe(this.$('canvas.world'));
        this.visibility = new IntersectionObserver((entries) => {
          this.visible = entries[entries.length - 1].isIntersecting;
        });
        this.visibility.observe(this);
      }
      const algorithm = this.getAttribute('algorithm') ?? 'munav';
      this.$('.algo').value = algorithm;
      this.runner.stepsPerSecond = this.speedAttr();
      showSpeedSlider(this.$('.speed'), this.runner.stepsPerSecond);
      this.runner.load(scenario, [algorithm]);
      this.scenario = scenario;
      this.applyLegend();
      this.fitWorld();
      this.renderer.worldChanged();
      this.heatToken = null;
      if (this.overlays().heat) this.sampleHeat(token);
      else this.renderer.setField(null);
      this.stopLoop ??= startLoop((dt) => this.frame(dt));
      if (this.hasAttribute('autoplay')) this.runner.play();
      this.$('.error-box').hidden = true;
      this.enableRun(true);
      this.dirty = true;
      this.phaseChanged();
    } catch (err) {
      if (token !== this.loadToken) return;
      this.showFailure(err);
    }
  }

  /**
   * The heat map of the world loaded as `token`: sampled here, or, for a
   * world too large to build on the page's thread (remotesim.js, detached),
   * by the worker, drawn when it comes.
   */
  sampleHeat(token) {
    // (Sampled once per world: `heatToken` names the load it was sampled for.)
    this.heatToken = token;
    this.startContourWorker();
    const box = sceneBox(this.scenario);
    const sim = this.runner.runs[0].sim;
    if (!sim.detached) {
      this.renderer.setField(sim.sampleField(box, 120, 90), box);
      return;
    }
    this.renderer.setField(null);
    sim.requestField(box, 120, 90).then(
      (field) => {
        if (token !== this.loadToken || this.runner.runs[0]?.sim !== sim) return;
        this.renderer.setField(field, box);
        this.dirty = true;
      },
      () => {
        // No heat map (the world was refused, or the worker failed: that shows itself).
      },
    );
  }

  /**
   * The U = UL line is stroked in a worker of its own, as on the demo page
   * (render.js `useContourWorker`): a playing maze's line is ~10 k dashed
   * segments, a large map's is traced there too. Started with the first
   * heat map; none where there are no module workers or OffscreenCanvas
   * (the line is then stroked here).
   */
  startContourWorker() {
    if (this.renderer.contourWorker || this.renderer.contourWorkerTried) return;
    this.renderer.contourWorkerTried = true;
    if (typeof Worker !== 'function' || typeof OffscreenCanvas !== 'function') return;
    try {
      const worker = new Worker(new URL('./contour-worker.js', import.meta.url), { type: 'module' });
      this.renderer.useContourWorker(worker, () => {
        this.dirty = true;
      });
    } catch {
      // No module workers here: the line is stroked on this thread.
    }
  }

  /** The element cannot show its world (`err`): the message on the canvas and in the status line. */
  showFailure(err) {
    // The world before the bad attribute stops under the message: its run
    // no longer plays, rewrites the status or answers Run (the element is in
    // error until an attribute loads a world).
    this.failed = true;
    this.runner?.pause();
    const text = `cannot start: ${errorMessage(err)}`;
    const st = this.$('.status');
    st.textContent = text;
    st.classList.add('error');
    // On the canvas too, so an element without controls is not a blank box.
    const box = this.$('.error-box');
    box.textContent = `µNav ${text}`;
    box.hidden = false;
    this.$('.live').textContent = box.textContent;
    this.dataset.status = 'error';
    // Run and Reset have nothing to run: greyed out (they looked ready and did nothing) until a world loads.
    this.enableRun(false);
  }

  /** Run, Reset and the canvas's replay button answer (`on`), or are greyed out while the element is in error. */
  enableRun(on) {
    for (const b of this.shadowRoot.querySelectorAll('.play, .reset, .replay')) b.disabled = !on;
  }

  /** Fits the view to the world at the canvas's size (kept in `fittedSize`). */
  fitWorld() {
    this.renderer.fit(sceneBox(this.scenario));
    this.fittedSize = `${this.renderer.width}x${this.renderer.height}`;
  }

  phaseChanged() {
    const r = this.runner;
    if (!r) return;
    this.dataset.phase = r.phase;
    this.$('.play').textContent = r.phase === Phase.RUNNING ? '❚❚ Pause' : '▶ Run';
    this.$('.play').title = r.phase === Phase.FINISHED ? 'Run again from the start' : '';
    // Without controls, an ended run offers a replay on the canvas.
    this.$('.replay').hidden = !(r.phase === Phase.FINISHED && this.getAttribute('controls') === 'none');
    this.readout();
    this.extrasAge = Infinity;
    if (r.phase === Phase.FINISHED) {
      this.dispatchEvent(new CustomEvent('munav-finished', { detail: r.runs[0].sim.outcome() }));
    }
  }

  readout() {
    const run = this.runner?.runs[0];
    if (!run || this.failed) return;
    const o = run.sim.outcome();
    const name = ALGORITHM_NAMES[run.algorithm];
    const st = this.$('.status');
    st.classList.remove('error');
    this.dataset.status = o.status;
    // Contacts, robot-caused and obstacle-caused apart, when there are any.
    const hits = o.contacts || o.obstacle_contacts ? ` · contacts: ${o.contacts} by the robot, ${o.obstacle_contacts} by moving obstacles` : '';
    this.dataset.contacts = String(o.contacts ?? 0);
    this.dataset.obstacleContacts = String(o.obstacle_contacts ?? 0);
    if (o.status === 'reached') st.textContent = `${name} reached the goal: ${o.steps} steps, ${o.path_length.toFixed(2)} m${hits}`;
    else if (o.status === 'unreachable') st.textContent = `${name}: unreachable (after ${o.steps} steps)${hits}`;
    else if (o.status === 'timeout') st.textContent = `${name}: timeout after ${o.steps} steps${hits}`;
    else st.textContent = `${name}: step ${o.steps} · ${speedLabel(this.runner.stepsPerSecond)}`;
    // The status line changes ten times a second while a run plays: not a
    // live region. Its hidden twin tells a screen reader what changed.
    const spoken = this.runner.phase === Phase.RUNNING ? `${name}: running` : this.runner.phase === Phase.READY ? `${name}: ready` : st.textContent;
    const live = this.$('.live');
    if (live.textContent !== spoken) live.textContent = spoken;
  }

  frame(dt) {
    const r = this.runner;
    // Scrolled out of sight: the run holds still (and costs nothing, its worker too) until it is back.
    if (!r || !this.scenario || this.failed) return;
    r.hold(this.visible === false);
    if (this.visible === false) return;
    const stepped = r.advance(dt);
    // A zoom of the page (the pixel ratio changed, the element's CSS size may not have): canvas and plots again, sharp.
    if (this.renderer.pixelRatioChanged()) {
      this.dirty = true;
      this.extrasAge = Infinity;
    }
    if (!stepped && !this.dirty && r.phase !== Phase.RUNNING) return;
    this.paint();
    this.readoutAge += dt;
    if (this.readoutAge > 0.1) {
      this.readoutAge = 0;
      this.readout();
    }
    this.extrasAge = (this.extrasAge ?? Infinity) + dt;
    if (this.extrasAge > 0.25) {
      this.extrasAge = 0;
      this.drawExtras();
      // Moving obstacles: the heat map of U follows them.
      if (this.dynamic.moving() && this.overlays().heat && r.phase === Phase.RUNNING) {
        const box = sceneBox(this.scenario);
        this.renderer.setField(r.runs[0].sim.sampleField(box, 120, 90), box);
      }
    }
  }

  /** Draws the world and the runs as they are now (a frame's drawing; also a resize's while out of view). */
  paint() {
    const r = this.runner;
    const states = r.runs.map((run) => run.sim.state());
    const dyn = this.dynamic.prepare(this.renderer, this.scenario, r.runs, { epoch: r.epoch, states });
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
      hidden: dyn.hidden,
      dynamic: dyn.draw,
      goalNow: dyn.goalNow,
      trailJump: 3 * (this.scenario.robot?.speed ?? 0.5) * (this.scenario.dt ?? 0.05),
      // A playing run's U = UL line at most every CONTOUR_PERIOD_MS, through the contour worker; a large map's always there.
      running: r.phase === Phase.RUNNING,
      largeWorld: r.detached,
    });
    this.dirty = false;
  }

  /** The readout, the explain note and the plots, for the attributes that ask for them. */
  drawExtras() {
    const run = this.runner?.runs[0];
    if (!run) return;
    const names = channelNames(run.sim);
    // The recorder's views (a worker's run: its mirror, remotesim.js).
    const views = simViews(this.mod, run.sim);
    const n = run.sim.len();
    const channel = (k) => views.channel(k);
    const wantPlots = this.flag('plots');
    const wantExplain = this.flag('explain');
    const events = wantPlots || wantExplain ? runEventsOf(run.sim, this.runner.epoch, names, channel, n, run.sim.stride()) : null;
    if (this.flag('readout')) {
      const st = run.sim.state();
      const items = [];
      if (st.mode != null) items.push(['mode', 'mode', st.mode > 0.5 ? 'boundary following' : 'heading to the goal']);
      for (const key of READOUT) {
        const v = st.telemetry?.[key];
        if (typeof v !== 'number') continue;
        const ex = EXPLAIN[key];
        items.push([key, ex?.label ?? key, Number.isFinite(v) ? `${fixed(v, 3)}${ex?.unit ? ` ${ex.unit}` : ''}` : '–']);
      }
      this.$('.readout').replaceChildren(...items.map(([key, label, value]) => {
        const span = document.createElement('span');
        const b = document.createElement('b');
        b.textContent = label;
        // (A space, not a margin: read aloud, "ρnone" was one word.)
        span.append(b, ' ', value);
        span.dataset.explain = key;
        if (EXPLAIN[key]) span.title = EXPLAIN[key].note;
        return span;
      }));
    }
    if (wantExplain) {
      const i = this.runner.phase === Phase.READY ? -1 : n - 1;
      const status = this.runner.phase === Phase.FINISHED ? run.sim.status() : 'running';
      this.$('.explain').textContent = narrate(run.algorithm, names, channel, events, i, { status });
    }
    if (wantPlots) this.drawPlots(names, channel, n, events, run.algorithm);
  }

  /** Small strips of the detectors against the sample index, with the run's events as vertical lines. */
  drawPlots(names, channel, n, events, algorithm) {
    const algo = (ALGORITHM_NAMES[algorithm] ?? algorithm).replace(/ (left|right)$/, '');
    const cv = this.$('.plots');
    const strips = STRIPS.filter(([, series]) => series.some(([c]) => names.includes(c)));
    const w = cv.clientWidth;
    const h = cv.clientHeight;
    if (!w || !h) return;
    const dpr = devicePixelRatio || 1;
    if (cv.width !== Math.round(w * dpr)) cv.width = Math.round(w * dpr);
    if (cv.height !== Math.round(h * dpr)) cv.height = Math.round(h * dpr);
    const ctx = cv.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const sh = h / Math.max(1, strips.length);
    ctx.font = '11px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    // Each strip's range, then a label column as wide as its widest text:
    // the title in the middle, the top and bottom values at the strip's edges.
    const ranged = strips.map(([template, series]) => {
      const title = template.replace('{algo}', algo);
      let lo = Infinity;
      let hi = -Infinity;
      const views = series.filter(([c]) => names.includes(c)).map(([c, colour]) => [channel(names.indexOf(c)), colour]);
      for (const [v] of views) for (let i = 0; i < n; i++) if (Number.isFinite(v[i])) { lo = Math.min(lo, v[i]); hi = Math.max(hi, v[i]); }
      if (!(hi >= lo)) { lo = 0; hi = 1; }
      if (hi - lo < 1e-9) { hi += 0.5; lo -= 0.5; }
      return { title, views, lo, hi, labels: [fixed(hi, 2), fixed(lo, 2)] };
    });
    const widest = Math.max(0, ...ranged.flatMap((r) => [r.title, ...r.labels].map((t) => ctx.measureText(t).width)));
    const left = Math.min(Math.max(60, Math.ceil(widest) + 10), Math.round(w / 2));
    const plotW = Math.max(10, w - left - 6);
    const X = (i) => left + (n > 1 ? (i / (n - 1)) * plotW : 0);
    cv.dataset.plotLeft = String(left);
    const drawn = [];
    ranged.forEach(({ title, views, lo, hi, labels }, k) => {
      const top = k * sh + 4;
      const bottom = (k + 1) * sh - 4;
      const Y = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
      ctx.fillStyle = '#3b4550';
      ctx.fillText(title, 4, (top + bottom) / 2);
      ctx.fillStyle = '#6b7580';
      ctx.textAlign = 'right';
      ctx.fillText(labels[0], left - 4, top + 5);
      ctx.fillText(labels[1], left - 4, bottom - 5);
      ctx.textAlign = 'left';
      ctx.strokeStyle = '#e3e6eb';
      ctx.strokeRect(left, top, plotW, bottom - top);
      for (const [kind, list] of Object.entries(events)) {
        const style = EVENT_KINDS[kind];
        if (!style || kind === 'ul' || kind === 'alpha') continue;
        ctx.strokeStyle = style.colour;
        ctx.setLineDash(style.dash);
        ctx.beginPath();
        for (const i of list) {
          ctx.moveTo(Math.round(X(i)) + 0.5, top);
          ctx.lineTo(Math.round(X(i)) + 0.5, bottom);
        }
        ctx.stroke();
        ctx.setLineDash([]);
      }
      const every = Math.max(1, Math.floor(n / (plotW * 2)));
      for (const [v, colour] of views) {
        ctx.strokeStyle = colour;
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        let pen = false;
        for (let i = 0; i < n; i += every) {
          if (!Number.isFinite(v[i])) { pen = false; continue; }
          if (pen) ctx.lineTo(X(i), Y(v[i]));
          else ctx.moveTo(X(i), Y(v[i]));
          pen = true;
        }
        ctx.stroke();
      }
      drawn.push(title);
    });
    const titles = drawn.join('|');
    if (cv.dataset.strips !== titles) {
      cv.dataset.strips = titles;
      // (A canvas is no image to a screen reader without its role; its name says what it plots.)
      cv.setAttribute('aria-label', `plots against time: ${drawn.join('; ')}`);
    }
    cv.dataset.series = String(ranged.reduce((k, r) => k + r.views.length, 0));
    this.plotKey(names);
    cv.dataset.hits = events.hit.join(' ');
  }

  /**
   * The key of the plots' vertical lines: hit and leave, and for µNav (its
   * U and α channels) the Rule 1 and Rule 2 switches, each in the colour and
   * dash it is drawn with, its note as the title.
   */
  plotKey(names) {
    const munav = names.includes('U') && names.includes('alpha');
    const kinds = munav ? ['hit', 'leave', 'rule1', 'rule2'] : ['hit', 'leave'];
    const box = this.$('.plot-key');
    const key = kinds.join(',');
    if (box.dataset.kinds === key) return;
    box.dataset.kinds = key;
    box.replaceChildren(...kinds.map((kind) => {
      const style = EVENT_KINDS[kind];
      const span = document.createElement('span');
      const mark = document.createElement('i');
      mark.style.borderLeftColor = style.colour;
      mark.style.borderLeftStyle = style.dash.length ? 'dashed' : 'solid';
      span.append(mark, style.label);
      span.title = style.note;
      span.dataset.kind = kind;
      return span;
    }));
  }

  /** The current outcome of the run ({status, reached, steps, path_length, …}). */
  get outcome() {
    return this.runner?.runs[0]?.sim.outcome() ?? null;
  }
}

if (!customElements.get('munav-sim')) customElements.define('munav-sim', MunavSim);
