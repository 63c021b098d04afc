// Live plots of a run's telemetry with uPlot (a small, well-kept charting
// library, vendored from npm into www/vendor/): the loop detectors α̂, α,
// αub, β (rad) in one chart and the potential U with the followed level UL
// in another, against simulated time (s). Samples where the controller is in
// boundary-following mode are shaded. Hovering either chart reports the
// sample index, so the page can mark the robot's position at that time.

import uPlot from './vendor/uPlot.esm.js';
import { simViews, channelNames } from './render.js';

const GROUPS = [
  {
    title: 'loop detectors (rad)',
    series: [
      ['alpha_hat', 'α̂', '#1f6fd1'],
      ['alpha', 'α', '#d7301f'],
      ['alpha_ub', 'αub', '#7b3294'],
      ['beta', 'β', '#1a9850'],
    ],
  },
  {
    title: 'potential U and the followed level UL',
    series: [
      ['UL', 'UL', '#111111'],
      ['U', 'U', '#8a5fc0'],
      ['u', 'U (APF)', '#8a5fc0'],
      ['grad_u', '|∇U| (APF)', '#1a9850'],
    ],
  },
  {
    title: 'Bug2: distances to the goal (m)',
    series: [
      ['goal_distance', 'now', '#1f6fd1'],
      ['hit_distance', 'at the last hit point', '#d7301f'],
    ],
  },
];

const BAND = 'rgba(230, 126, 34, 0.13)';
/** Most points per series handed to uPlot (the recorder keeps up to 20 000). */
const MAX_POINTS = 2500;

export class Plots {
  /**
   * @param {HTMLElement} container
   * @param {(sample: number|null) => void} onHover
   */
  constructor(container, mod, onHover) {
    this.container = container;
    this.mod = mod;
    this.onHover = onHover;
    this.charts = [];
    this.key = '';
    this.mode = null;
    this.every = 1;
    this.sync = uPlot.sync(`munav-${Math.random().toString(36).slice(2)}`);
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
  }

  width() {
    return Math.max(200, Math.floor(this.container.clientWidth) - 8);
  }

  resize() {
    for (const c of this.charts) c.setSize({ width: this.width(), height: c.height });
  }

  /** Builds the charts for the channels a run records (once per channel set). */
  build(names) {
    const key = names.join(',');
    if (key === this.key) return;
    this.key = key;
    for (const c of this.charts) c.destroy();
    this.charts = [];
    this.container.replaceChildren();
    this.groups = [];
    for (const g of GROUPS) {
      const present = g.series.filter(([name]) => names.includes(name));
      if (!present.length) continue;
      const indices = present.map(([name]) => names.indexOf(name));
      const opts = {
        title: g.title,
        width: this.width(),
        height: 150,
        scales: { x: { time: false } },
        axes: [{ label: 'time (s)', size: 36 }, { size: 48 }],
        cursor: {
          sync: { key: this.sync.key },
          drag: { x: false, y: false },
        },
        legend: { live: true },
        series: [
          { label: 't (s)', value: (u, v) => (v == null ? '–' : v.toFixed(2)) },
          ...present.map(([, label, stroke]) => ({
            label,
            stroke,
            width: 1.5,
            value: (u, v) => (v == null ? '–' : v.toFixed(3)),
          })),
        ],
        hooks: {
          drawClear: [(u) => this.drawBand(u)],
          setCursor: [(u) => this.onHover(u.cursor.idx == null ? null : u.cursor.idx * this.every)],
        },
      };
      const el = document.createElement('div');
      this.container.append(el);
      const chart = new uPlot(opts, [[], ...present.map(() => [])], el);
      el.addEventListener('pointerleave', () => this.onHover(null));
      this.charts.push(chart);
      this.groups.push(indices);
    }
  }

  drawBand(u) {
    const mode = this.mode;
    const xs = u.data[0];
    if (!mode || !xs || xs.length < 2) return;
    const ctx = u.ctx;
    const { top, height } = u.bbox;
    ctx.save();
    ctx.fillStyle = BAND;
    let start = -1;
    for (let i = 0; i <= xs.length; i++) {
      const on = i < xs.length && mode[i] > 0.5;
      if (on && start < 0) start = i;
      if (!on && start >= 0) {
        const x0 = u.valToPos(xs[start], 'x', true);
        const x1 = u.valToPos(xs[Math.min(i, xs.length - 1)], 'x', true);
        ctx.fillRect(x0, top, Math.max(1, x1 - x0), height);
        start = -1;
      }
    }
    ctx.restore();
  }

  /** Copies the run's recorded samples (plots keep their own arrays) and redraws. */
  update(sim, dt) {
    if (!sim) return;
    const names = channelNames(sim);
    this.build(names);
    const buf = this.mod.memory().buffer;
    const steps = new Float64Array(buf, sim.stepsPtr(), sim.stepsLen());
    // At most MAX_POINTS points per series: every `every`-th recorded sample.
    const every = Math.max(1, Math.ceil(steps.length / MAX_POINTS));
    this.every = every;
    const pick = (view, f) => {
      const out = new Array(Math.ceil(view.length / every));
      for (let i = 0, j = 0; i < view.length; i += every, j++) out[j] = f(view[i]);
      return out;
    };
    const t = pick(steps, (s) => s * dt);
    const views = simViews(this.mod, sim);
    const modeIdx = names.indexOf('mode');
    this.mode = modeIdx >= 0 ? pick(views.channel(modeIdx), Number) : null;
    this.charts.forEach((chart, k) => {
      const cols = this.groups[k].map((i) => pick(views.channel(i), clean));
      chart.setData([t, ...cols]);
    });
  }

  destroy() {
    this.resizeObserver.disconnect();
    for (const c of this.charts) c.destroy();
    this.charts = [];
  }
}

function clean(v) {
  return Number.isFinite(v) ? v : null;
}
