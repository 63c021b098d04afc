// Exports that stand alone on a slide: a PNG of the canvas with a footer
// (algorithm, preset, outcome of every run, the colour/dash key and the
// scale bar already on the canvas), and an SVG of the world and the
// trajectories (vector, world metres mapped to 40 px per metre) with the same
// legend and a scale bar.

import { ALGORITHM_NAMES } from './runner.js';
import { simViews, BEYOND_ALPHA } from './render.js';
import { runEvents } from './explain.js';
import { channelNames } from './render.js';
import { sceneBox, reachesPastBounds } from './geometry.js';

/** Most points of a trajectory written to the SVG. */
const SVG_POINTS = 4000;
/** SVG pixels per metre. */
const SVG_SCALE = 40;

/** The legend of the current runs: [{colour, dash, label}] (by mode for one run). */
export function legendEntries(app) {
  const runs = app.runner.runs;
  if (runs.length === 1 && channelNames(runs[0].sim).includes('mode')) {
    return [
      { colour: '#1f6fd1', dash: [], label: `${ALGORITHM_NAMES[runs[0].algorithm]}: heading to the goal` },
      { colour: '#e67e22', dash: [], label: 'boundary following' },
    ];
  }
  return runs.map((r) => ({ colour: r.color, dash: r.dash ?? [], label: ALGORITHM_NAMES[r.algorithm] ?? r.algorithm }));
}

/** One line per run: its name and outcome. */
export function outcomeLines(app) {
  return app.runner.runs.map((r) => {
    const o = r.sim.outcome();
    const name = ALGORITHM_NAMES[r.algorithm] ?? r.algorithm;
    const hits = o.contacts || o.obstacle_contacts ? `, contacts ${o.contacts} by the robot, ${o.obstacle_contacts} by moving obstacles` : '';
    return `${name}: ${o.status}, ${o.steps} steps, path ${o.path_length.toFixed(2)} m${hits}`;
  });
}

/** What the picture shows: the preset and its parameters, or "custom world". */
export function worldTitle(app) {
  const p = app.state.preset;
  if (!p.name) return 'custom world';
  const params = Object.entries(p.params).map(([k, v]) => `${k} = ${v}`).join(', ');
  return params ? `${p.name} (${params})` : `${p.name} (defaults)`;
}

/** The canvas with a footer holding the title, the key and the outcomes, as a PNG blob. */
export function pngBlob(app) {
  const src = app.canvas;
  const dpr = src.width / Math.max(1, src.clientWidth);
  const lines = outcomeLines(app);
  const legend = legendEntries(app);
  const lineH = 18;
  const footer = (2 + lines.length) * lineH + 14;
  const out = document.createElement('canvas');
  out.width = src.width;
  out.height = src.height + Math.round(footer * dpr);
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(src, 0, 0);
  ctx.setTransform(dpr, 0, 0, dpr, 0, src.height);
  ctx.fillStyle = '#111';
  ctx.font = 'bold 13px system-ui, sans-serif';
  ctx.textBaseline = 'top';
  ctx.fillText(`µNav demo — ${worldTitle(app)} — ${app.state.compare ? 'compare' : ALGORITHM_NAMES[app.state.algorithm]}`, 10, 6);
  let x = 10;
  const y = 6 + lineH;
  ctx.font = '12px system-ui, sans-serif';
  for (const e of legend) {
    ctx.strokeStyle = e.colour;
    ctx.lineWidth = 3;
    ctx.setLineDash(e.dash);
    ctx.beginPath();
    ctx.moveTo(x, y + 7);
    ctx.lineTo(x + 26, y + 7);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = '#111';
    ctx.fillText(e.label, x + 31, y);
    x += 40 + ctx.measureText(e.label).width;
  }
  ctx.fillStyle = '#c0392b';
  ctx.fillRect(x, y + 2, 9, 9);
  ctx.fillStyle = '#111';
  ctx.fillText('hit', x + 13, y);
  x += 40;
  ctx.fillStyle = '#1a9850';
  ctx.beginPath();
  ctx.moveTo(x + 5, y + 1);
  ctx.lineTo(x + 10, y + 11);
  ctx.lineTo(x, y + 11);
  ctx.fill();
  ctx.fillStyle = '#111';
  ctx.fillText('leave', x + 14, y);
  lines.forEach((l, i) => ctx.fillText(l, 10, y + (i + 1) * lineH + 2));
  return new Promise((resolve) => out.toBlob(resolve, 'image/png'));
}

const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

/** The world, the trajectories, hit/leave points, legend and scale bar as an SVG document. */
export function svgText(app) {
  const { scenario } = app.state;
  const box = sceneBox(scenario);
  const k = SVG_SCALE;
  // A margin, so the arena's border is drawn whole.
  const M = 8;
  const W = Math.ceil((box.max[0] - box.min[0]) * k) + 2 * M;
  const H = Math.ceil((box.max[1] - box.min[1]) * k) + 2 * M;
  const X = (x) => ((x - box.min[0]) * k + M).toFixed(1);
  const Y = (y) => ((box.max[1] - y) * k + M).toFixed(1);
  const P = (p) => `${X(p[0])},${Y(p[1])}`;
  const legend = legendEntries(app);
  const lines = outcomeLines(app);
  // Under the drawing: the scale bar's row, then the legend and the outcomes.
  const BAR_ROW = 22;
  const footer = BAR_ROW + 26 + (1 + lines.length) * 18;
  const out = [];
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H + footer}" viewBox="0 0 ${W} ${H + footer}" font-family="system-ui, sans-serif" font-size="13">`);
  out.push(`<title>${esc(`µNav demo — ${worldTitle(app)}`)}</title>`);
  out.push(`<rect width="${W}" height="${H + footer}" fill="#fff"/>`);
  if (scenario.bounds) {
    const b = scenario.bounds;
    out.push(`<rect class="arena" x="${X(b.min[0])}" y="${Y(b.max[1])}" width="${((b.max[0] - b.min[0]) * k).toFixed(1)}" height="${((b.max[1] - b.min[1]) * k).toFixed(1)}" fill="none" stroke="#20262d" stroke-width="3"/>`);
  }
  // A dynamic world: its motions' paths, and its obstacles as they are now (dynlayer.js).
  const paths = app.dynamic?.drawnPaths() ?? [];
  if (paths.length) {
    out.push('<g class="motion-paths" fill="none" stroke="#342858" stroke-opacity="0.8" stroke-width="1.5" stroke-dasharray="5 5">');
    for (const p of paths) {
      const pts = [];
      for (let i = 0; i + 1 < p.length; i += 2) pts.push(P([p[i], p[i + 1]]));
      out.push(`<polyline points="${pts.join(' ')}"/>`);
    }
    out.push('</g>');
  }
  const obstacles = app.dynamic?.drawnObstacles(scenario) ?? scenario.obstacles;
  const shape = (ob) => {
    if (ob.type === 'rect') {
      return `<rect x="${X(ob.min[0])}" y="${Y(ob.max[1])}" width="${((ob.max[0] - ob.min[0]) * k).toFixed(1)}" height="${((ob.max[1] - ob.min[1]) * k).toFixed(1)}"/>`;
    } else if (ob.type === 'circle') {
      return `<circle cx="${X(ob.center[0])}" cy="${Y(ob.center[1])}" r="${(ob.radius * k).toFixed(1)}"/>`;
    } else if (ob.type === 'polygon') {
      return `<polygon points="${ob.points.map(P).join(' ')}"/>`;
    } else if (ob.type === 'grid') {
      // One rectangle per run of occupied cells in a row.
      const rects = [];
      const bits = Uint8Array.from(atob(ob.cells), (c) => c.charCodeAt(0));
      const on = (c, r) => (bits[(r * ob.width + c) >> 3] >> ((r * ob.width + c) & 7)) & 1;
      const cw = ob.resolution * k;
      for (let r = 0; r < ob.height; r++) {
        for (let c = 0; c < ob.width; c++) {
          if (!on(c, r)) continue;
          let e = c;
          while (e + 1 < ob.width && on(e + 1, r)) e++;
          const y = ob.origin[1] + (r + 1) * ob.resolution;
          rects.push(`<rect x="${X(ob.origin[0] + c * ob.resolution)}" y="${Y(y)}" width="${((e - c + 1) * cw).toFixed(1)}" height="${cw.toFixed(1)}" stroke="none"/>`);
          c = e;
        }
      }
      return rects.join('\n');
    } else if (ob.type === 'wall') {
      return `<polyline points="${ob.points.map(P).join(' ')}" fill="none" stroke="#3d4753" stroke-width="${(ob.thickness * k).toFixed(1)}" stroke-linecap="round" stroke-linejoin="round"/>`;
    }
    return '';
  };
  // As on the canvas (render.js `beyondArena`): inside the arena in full, what pokes past its walls faint.
  const b = scenario.bounds;
  const beyond = b ? obstacles.filter((ob) => reachesPastBounds(ob, b)) : [];
  if (beyond.length) {
    const arena = `M${X(b.min[0])},${Y(b.max[1])}H${X(b.max[0])}V${Y(b.min[1])}H${X(b.min[0])}Z`;
    out.push(`<defs><clipPath id="arena"><path d="${arena}"/></clipPath><clipPath id="beyond"><path clip-rule="evenodd" d="M0,0H${W}V${H}H0Z${arena}"/></clipPath></defs>`);
  }
  out.push(`<g class="obstacles" fill="#3d4753" stroke="#20262d"${beyond.length ? ' clip-path="url(#arena)"' : ''}>`);
  for (const ob of obstacles) out.push(shape(ob));
  out.push('</g>');
  if (beyond.length) {
    out.push(`<g class="beyond-arena" fill="#3d4753" stroke="#20262d" opacity="${BEYOND_ALPHA}" clip-path="url(#beyond)">`);
    for (const ob of beyond) out.push(shape(ob));
    out.push('</g>');
  }
  if (app.runner.runs.some((r) => r.algorithm.startsWith('bug2'))) {
    out.push(`<line class="m-line" x1="${X(scenario.start[0])}" y1="${Y(scenario.start[1])}" x2="${X(scenario.goal[0])}" y2="${Y(scenario.goal[1])}" stroke="#444" stroke-width="1.5" stroke-dasharray="10 4 2 4"/>`);
  }
  for (const run of app.runner.runs) {
    const views = simViews(app.mod, run.sim);
    const xy = views.xy;
    const n = xy.length / 2;
    const every = Math.max(1, Math.ceil(n / SVG_POINTS));
    const pts = [];
    for (let i = 0; i < n; i += every) pts.push(P([xy[2 * i], xy[2 * i + 1]]));
    if ((n - 1) % every !== 0 && n > 0) pts.push(P([xy[2 * n - 2], xy[2 * n - 1]]));
    const dash = run.dash?.length ? ` stroke-dasharray="${run.dash.join(' ')}"` : '';
    out.push(`<polyline class="trajectory" data-algorithm="${esc(run.algorithm)}" points="${pts.join(' ')}" fill="none" stroke="${run.color}" stroke-width="2.5"${dash} stroke-linejoin="round"/>`);
    const ev = runEvents(channelNames(run.sim), (i) => views.channel(i), n, run.sim.stride());
    for (const i of ev.hit) out.push(`<rect class="hit" x="${(Number(X(xy[2 * i])) - 4).toFixed(1)}" y="${(Number(Y(xy[2 * i + 1])) - 4).toFixed(1)}" width="8" height="8" fill="#c0392b" stroke="#fff"/>`);
    for (const i of ev.leave) {
      const cx = Number(X(xy[2 * i]));
      const cy = Number(Y(xy[2 * i + 1]));
      out.push(`<polygon class="leave" points="${cx},${cy - 6} ${cx + 6},${cy + 5} ${cx - 6},${cy + 5}" fill="#1a9850" stroke="#fff"/>`);
    }
  }
  for (const [p, c, label] of [[scenario.start, '#1a9850', 'S'], [scenario.goal, '#d7301f', 'G']]) {
    out.push(`<circle cx="${X(p[0])}" cy="${Y(p[1])}" r="7" fill="${c}" stroke="#fff" stroke-width="2"/><text x="${(Number(X(p[0])) + 9).toFixed(1)}" y="${(Number(Y(p[1])) - 8).toFixed(1)}" font-weight="bold" fill="${c}">${label}</text>`);
  }
  // Scale bar: a round length near 2.5 cm of the drawing.
  const raw = 100 / k;
  const p10 = 10 ** Math.floor(Math.log10(raw));
  const len = [1, 2, 5, 10].map((m) => m * p10).find((v) => v >= raw);
  // Below the drawing, not over it: its box of 80 % white veiled the arena's bottom-left corner and
  // edge, and whatever of the world lay there (the canvas's bar moved out of the world before).
  const sx = 12;
  const sy = H + 14;
  out.push(`<g class="scale-bar"><path d="M${sx},${sy - 5}V${sy}H${(sx + len * k).toFixed(1)}V${sy - 5}" fill="none" stroke="#111" stroke-width="2"/><text x="${(sx + len * k + 6).toFixed(1)}" y="${sy + 2}">${len} m</text></g>`);
  // Legend and outcomes below the scale bar.
  out.push(`<g class="legend" transform="translate(10 ${H + BAR_ROW + 8})">`);
  let x = 0;
  for (const e of legend) {
    const dash = e.dash.length ? ` stroke-dasharray="${e.dash.join(' ')}"` : '';
    out.push(`<line x1="${x}" y1="7" x2="${x + 26}" y2="7" stroke="${e.colour}" stroke-width="3"${dash}/><text x="${x + 31}" y="12">${esc(e.label)}</text>`);
    x += 40 + e.label.length * 7.5;
  }
  out.push(`<rect x="${x}" y="2" width="9" height="9" fill="#c0392b"/><text x="${x + 13}" y="12">hit</text>`);
  out.push(`<polygon points="${x + 55},1 ${x + 60},11 ${x + 50},11" fill="#1a9850"/><text x="${x + 64}" y="12">leave</text>`);
  lines.forEach((l, i) => out.push(`<text class="outcome" x="0" y="${30 + i * 18}">${esc(l)}</text>`));
  out.push('</g></svg>');
  return `${out.join('\n')}\n`;
}
