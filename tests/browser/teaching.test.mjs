// Browser tests of the teaching features of issue 12: the explain layer
// (notes with the paper's equation numbers), event markers on the plots at
// the recorded indices, the readout following the plot cursor, replay
// scrubbing to the recorded position, Run again after the end, Bug2's M-line
// and compare mode's legend, selector and focus row.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup, openPage, demoReady, choosePreset, fullSpeed, runToEnd, shot, workerDrained, frames } from './harness.mjs';
import { fixed } from '../../www/explain.js';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const status = '[data-testid="status"]';

/** The CSV export parsed: {header, rows} with numbers where numeric. */
async function csv(page) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="csv"]')]);
  const text = (await readFile(await dl.path())).toString('utf8').trim().split('\n');
  const header = text[0].split(',');
  const rows = text.slice(1).map((l) => l.split(',').map((v, i) => (i === 0 ? v : Number(v))));
  return { header, rows, col: (name) => header.indexOf(name) };
}

/** One finished µNav run on spirals, shared by the tests below (saves run time). */
let shared;
async function finishedRun() {
  if (shared) return shared;
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'spirals');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached', out.text);
  shared = { page, context, errors, out, table: await csv(page) };
  return shared;
}

test('every readout and plot series explains itself with the paper’s equation', async () => {
  const { page, errors } = await finishedRun();
  const notes = await page.$$eval('[data-testid="readout"] [data-explain]', (els) => Object.fromEntries(els.map((e) => [e.dataset.explain, e.title])));
  for (const [key, eq] of [['alpha_hat', '(10)'], ['alpha_ub', '(13)'], ['beta', '(16)'], ['U', '(1)'], ['Wg', '(6)'], ['Wt', '(7)'], ['Wf', '(8)'], ['s_phi', '(11)'], ['alpha', 'Algorithm 1'], ['UL', 'Rule 3'], ['gamma', 'Definition 6'], ['mode', 'Rule 1']]) {
    assert.ok(notes[key], `readout ${key} has a note`);
    assert.ok(notes[key].includes(eq), `${key}'s note cites ${eq}: ${notes[key]}`);
  }
  const series = await page.$$eval('[data-testid="plots"] .u-series[data-explain]', (els) => els.map((e) => [e.dataset.explain, e.title]));
  const keys = series.map(([k]) => k);
  for (const k of ['alpha_hat', 'alpha', 'alpha_ub', 'beta', 'U', 'UL']) assert.ok(keys.includes(k), `plot series ${k} explained`);
  assert.ok(series.every(([, t]) => t.length > 40), 'notes in words');
  // The markers' key explains each kind.
  const markers = await page.$$eval('[data-testid="markers-legend"] [data-marker]', (els) => els.map((e) => e.title));
  assert.equal(markers.length, 6);
  assert.match(await page.textContent('[data-testid="explain-now"]'), /reached the goal/);
  // The canvas legend explains hit and leave points and the modes.
  const legend = await page.$$eval('[data-testid="canvas-legend"] [data-explain]', (els) => Object.fromEntries(els.map((e) => [e.dataset.explain, e.title])));
  assert.match(legend.hit, /U becomes > 0/);
  assert.match(legend.leave, /drops back to 0/);
  assert.match(legend.mode, /Rule 1/);
  // A scale bar of a round length, drawn to the view's scale.
  const [metres, px] = (await page.getAttribute(world, 'data-scale-bar')).split(',').map(Number);
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  assert.ok([1, 2, 5].some((k) => Math.abs(metres / 10 ** Math.floor(Math.log10(metres)) - k) < 1e-9), `round length ${metres} m`);
  assert.ok(Math.abs(px - metres * scale) < 0.2, `${metres} m = ${px} px at ${scale} px/m`);
  assert.deepEqual(errors, []);
});

test('the plot markers sit at the recorded hit and leave samples', async () => {
  const { page, table, errors } = await finishedRun();
  const mu = table.rows.filter((r) => r[0] === 'munav');
  const hits = mu.map((r, i) => (r[table.col('hit')] > 0.5 ? i : -1)).filter((i) => i >= 0);
  const leaves = mu.map((r, i) => (r[table.col('leave')] > 0.5 ? i : -1)).filter((i) => i >= 0);
  assert.ok(hits.length >= 1 && leaves.length >= 1, `spirals has hit and leave points (${hits.length}, ${leaves.length})`);
  const events = Object.fromEntries((await page.getAttribute('[data-testid="plots"]', 'data-events')).split(';').map((p) => {
    const [k, v] = p.split(':');
    return [k, v ? v.split(' ').map(Number) : []];
  }));
  assert.deepEqual(events.hit, hits, 'hit markers = recorded hit samples');
  assert.deepEqual(events.leave, leaves, 'leave markers = recorded leave samples');
  // Rule 1 / Rule 2 markers are the recorded mode switches.
  const mode = mu.map((r) => r[table.col('mode')]);
  const rule1 = mode.map((m, i) => (i > 0 && mode[i - 1] < 0.5 && m > 0.5 ? i : -1)).filter((i) => i >= 0);
  assert.ok(rule1.length >= 1, 'Rule 1 switched at least once');
  assert.deepEqual(events.rule1, rule1);
  assert.deepEqual(errors, []);
});

test('hovering a plot moves the readout, the note and the marker to that time', async () => {
  const { page, table, errors } = await finishedRun();
  const chart = page.locator('[data-testid="plots"] .u-over').first();
  await chart.scrollIntoViewIfNeeded();
  const box = await chart.boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample !== '');
  const sample = Number(await page.getAttribute('[data-testid="readout"]', 'data-sample'));
  assert.ok(sample > 0, `sample ${sample}`);
  const text = await page.textContent('[data-testid="readout"]');
  const t = table.rows.filter((r) => r[0] === 'munav')[sample][table.col('t_s')];
  assert.ok(text.includes(`t = ${t.toFixed(2)} s`), `readout at t = ${t}: ${text}`);
  const ah = table.rows.filter((r) => r[0] === 'munav')[sample][table.col('alpha_hat')];
  assert.ok(text.includes(`${fixed(ah, 3)} rad`), `α̂ at the hovered sample (${fixed(ah, 3)})`);
  assert.doesNotMatch(await page.textContent('[data-testid="explain-now"]'), /reached the goal/, 'the note follows the cursor');
  await page.mouse.move(box.x + box.width / 2, box.y - 200);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample === '');
  assert.deepEqual(errors, []);
});

test("with no pointer over them and no replay, the plots' legends read the run's last sample (not '–')", async () => {
  const { page, table, errors } = await finishedRun();
  const rows = table.rows.filter((r) => r[0] === 'munav');
  const n = rows.length;
  // The charts plot every `every`-th sample (at most 2,500 points): the last plotted.
  const every = Math.ceil(n / 2500);
  const last = rows[Math.floor((n - 1) / every) * every];
  const chart = page.locator('[data-testid="plots"] .u-over').first();
  await chart.scrollIntoViewIfNeeded();
  const legends = () => page.$$eval('[data-testid="plots"] .u-legend', (ls) => ls.map((l) => [...l.querySelectorAll('.u-series .u-value')].map((v) => v.textContent)));
  const atEnd = async (what) => {
    await page.waitForFunction(() => [...document.querySelectorAll('[data-testid="plots"] .u-legend .u-value')].every((v) => v.textContent !== '–'));
    const all = await legends();
    assert.ok(all.length >= 4, `${all.length} charts`);
    for (const values of all) assert.equal(values[0], last[table.col('t_s')].toFixed(2), `${what}: a legend's time`);
    // The first chart is α̂'s.
    assert.equal(all[0][1], fixed(last[table.col('alpha_hat')], 3), `${what}: α̂'s legend`);
  };
  await atEnd('finished');
  const box = await chart.boundingBox();
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample !== '');
  assert.notEqual((await legends())[0][0], last[table.col('t_s')].toFixed(2), 'the hovered time');
  await page.mouse.move(box.x + box.width / 2, box.y - 200);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample === '');
  await atEnd('after the pointer left');
  assert.deepEqual(errors, []);
});

test("each chart's y axis labels two values at least (β of spirals, −19 to 15 rad, read \"0\" alone)", async () => {
  const { page, table, errors } = await finishedRun();
  const rows = table.rows.filter((r) => r[0] === 'munav');
  // (The charts are drawn once in view.)
  await page.locator('[data-testid="plots"] .u-over').first().scrollIntoViewIfNeeded();
  await page.waitForFunction(() => [...document.querySelectorAll('[data-testid="plots"] .uplot')].every((c) => c.dataset.yTicks));
  const charts = await page.$$eval('[data-testid="plots"] .uplot', (cs) => cs.map((c) => [c.querySelector('.u-title').textContent, c.dataset.yTicks]));
  assert.ok(charts.length >= 4, `${charts.length} charts`);
  for (const [title, ticks] of charts) assert.ok(ticks?.split(' ').length >= 2, `${title}: y ticks ${ticks}`);
  // The case that read "0" alone: β on spirals, from about −16 to 11 rad (uPlot's scale −19 to 15, its step 20).
  const beta = rows.map((r) => r[table.col('beta')]).filter(Number.isFinite);
  assert.ok(Math.max(...beta) - Math.min(...beta) > 20, `β from ${Math.min(...beta)} to ${Math.max(...beta)}`);
  const ticks = Object.fromEntries(charts.map(([title, t]) => [title.split(':')[0], t.split(' ').map(Number)]));
  assert.ok(ticks['β'].length >= 2, `β's ticks ${ticks['β']}`);
  assert.deepEqual(errors, []);
});

test('the timeline scrubs the recorded run: the robot goes to the recorded position', async () => {
  const { page, table, errors } = await finishedRun();
  const tl = page.locator('[data-testid="timeline"]');
  await tl.scrollIntoViewIfNeeded();
  const box = await tl.boundingBox();
  const y = box.y + box.height / 2;
  // Grab the thumb (at the end) and drag it to about 40 %.
  await page.mouse.move(box.x + box.width - 8, y);
  await page.mouse.down();
  await page.mouse.move(box.x + 8 + 0.4 * (box.width - 16), y, { steps: 10 });
  await page.mouse.up();
  const i = Number(await tl.inputValue());
  const n = table.rows.filter((r) => r[0] === 'munav').length;
  assert.ok(i > n * 0.3 && i < n * 0.5, `scrubbed to sample ${i} of ${n}`);
  await page.waitForFunction((k) => document.querySelector('[data-testid="readout"]').dataset.sample === String(k), i);
  const row = table.rows.filter((r) => r[0] === 'munav')[i];
  const robot = (await page.getAttribute(world, 'data-robot')).split(',').map(Number);
  assert.ok(Math.abs(robot[0] - row[table.col('x_m')]) < 1e-3 && Math.abs(robot[1] - row[table.col('y_m')]) < 1e-3,
    `robot at the recorded (${row[table.col('x_m')]}, ${row[table.col('y_m')]}), drawn at ${robot}`);
  assert.match(await page.textContent('[data-testid="timeline-label"]'), /replay/);
  // The plots' cursor and legend stand at the replayed time (within the charts' thinning, at most 2,500 points).
  const rows = table.rows.filter((r) => r[0] === 'munav');
  const tOf = (k) => rows[k][table.col('t_s')];
  const slack = Math.ceil(n / 2500) * (tOf(n - 1) / (n - 1)) + 0.006;
  const legendTimes = () => page.$$eval('[data-testid="plots"] .u-legend', (ls) => ls.map((l) => l.querySelector('.u-series .u-value')?.textContent));
  await page.waitForFunction((k) => document.querySelector('[data-testid="plots"]').dataset.sample === String(k), i);
  // (Charts off the screen are brought up to date when they come into view.)
  const chart = page.locator('[data-testid="plots"] .u-over').first();
  await chart.scrollIntoViewIfNeeded();
  // Every legend reads the replayed time (at the live end they read the last sample's, which they
  // may still show for a frame after the charts' data-sample has moved).
  await page.waitForFunction(([t, d]) => [...document.querySelectorAll('[data-testid="plots"] .u-legend')].every((l) => {
    const v = Number(l.querySelector('.u-series .u-value')?.textContent);
    return Number.isFinite(v) && Math.abs(v - t) <= d;
  }), [tOf(i), slack]);
  const atReplay = async (what) => {
    const times = await legendTimes();
    assert.ok(times.length >= 4, `${times.length} charts`);
    for (const v of times) assert.ok(Math.abs(Number(v) - tOf(i)) <= slack, `${what}: a chart's legend at t = ${v}, the replay at ${tOf(i)}`);
  };
  await atReplay('scrubbed');
  // A pointer over a chart takes the cursor; once it leaves, the cursor is back at the replayed time.
  const cbox = await chart.boundingBox();
  await page.mouse.move(cbox.x + cbox.width * 0.9, cbox.y + cbox.height / 2);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample !== '');
  const hovered = Number((await legendTimes())[0]);
  assert.ok(Math.abs(hovered - tOf(i)) > 1, `hovered at t = ${hovered}, away from the replay's ${tOf(i)}`);
  await page.mouse.move(cbox.x + cbox.width / 2, cbox.y - 200);
  await page.waitForFunction((k) => document.querySelector('[data-testid="readout"]').dataset.sample === String(k), i);
  await page.waitForFunction((t) => Number(document.querySelector('[data-testid="plots"] .u-legend .u-series .u-value')?.textContent) !== t, hovered);
  await atReplay('after the pointer left');
  await tl.scrollIntoViewIfNeeded();
  await shot(page, 'teaching-replay');
  // Play the recording: the robot moves on.
  await page.click('[data-testid="replay-play"]');
  await page.waitForFunction((k) => Number(document.querySelector('[data-testid="timeline"]').value) > k + 20, i);
  await page.click('[data-testid="replay-play"]');
  // Run is available again after the end: it starts over.
  assert.equal(await page.isDisabled('[data-testid="run"]'), false, 'Run enabled after the end');
  await page.click('[data-testid="run"]');
  await page.waitForSelector(`${status}[data-phase="running"], ${status}[data-phase="finished"]`);
  const robotNow = await page.getAttribute(world, 'data-robot');
  assert.notEqual(robotNow, robot.map((v) => v.toFixed(3)).join(','));
  assert.deepEqual(errors, []);
  await shared.context.close();
  shared = null;
});

test('compare mode: µNav as published beside µNav, distinct keys, "compare" in the selector, a focus row; Bug2’s M-line', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="compare"]');
  assert.equal(await page.inputValue('[data-testid="algorithm"]'), 'compare');
  assert.ok(await page.isDisabled('[data-testid="algorithm"]'));
  await page.click('[data-testid="compare-munav-paper"]');
  await fullSpeed(page);
  await runToEnd(page);
  const rows = await page.$$eval('[data-testid="compare-table"] tbody tr', (trs) => trs.map((tr) => {
    const sw = tr.querySelector('.line-swatch');
    return { algorithm: tr.dataset.algorithm, key: `${sw.dataset.colour}|${sw.dataset.dash}`, text: tr.textContent };
  }));
  assert.deepEqual(rows.map((r) => r.algorithm), ['munav', 'bug2-left', 'bug2-right', 'apf', 'munav-paper']);
  assert.equal(new Set(rows.map((r) => r.key)).size, rows.length, 'every run has its own colour/dash');
  assert.equal(new Set(rows.map((r) => r.key.split('|')[0])).size, rows.length, 'and its own colour');
  assert.notEqual(rows[1].key.split('|')[1], rows[2].key.split('|')[1], 'Bug2 left and right are dashed differently');
  await page.click('[data-testid="outcome-bug2-right"]');
  assert.equal(await page.getAttribute('[data-testid="outcome-bug2-right"]', 'class'), 'active');
  // The M-line is drawn: dark pixels along the start–goal line between the blocks' gaps.
  await shot(page, 'teaching-compare');
  await page.click('[data-testid="outcome-bug2-right"]');
  assert.notEqual(await page.getAttribute('[data-testid="outcome-bug2-right"]', 'class'), 'active');

  // Exports that stand alone: the PNG has a footer below the canvas, the SVG
  // the world, one trajectory per run, the M-line, the key, the outcomes and a scale bar.
  const download = async (testid) => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testid}"]`)]);
    return { name: dl.suggestedFilename(), bytes: await readFile(await dl.path()) };
  };
  const png = await download('png');
  const canvasHeight = await page.$eval(world, (c) => c.height);
  assert.deepEqual([...png.bytes.subarray(1, 4)], [0x50, 0x4e, 0x47]);
  assert.ok(png.bytes.readUInt32BE(20) > canvasHeight + 60, `PNG ${png.bytes.readUInt32BE(20)} px high, canvas ${canvasHeight}`);
  const svg = (await download('svg')).bytes.toString('utf8');
  assert.match(svg, /^<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  assert.equal((svg.match(/class="trajectory"/g) ?? []).length, 5);
  assert.equal((svg.match(/<g class="obstacles"[^]*?<\/g>/)[0].match(/<(rect|polygon|circle|polyline) /g) ?? []).length, 3);
  assert.match(svg, /class="m-line"/);
  assert.match(svg, /class="scale-bar"[^]*? m<\/text>/);
  // The scale bar is under the drawing (its box of 80 % white veiled the arena's corner and edge).
  const arena = /<rect class="arena" x="[^"]+" y="([^"]+)" width="[^"]+" height="([^"]+)"/.exec(svg);
  const bar = /<g class="scale-bar">[^]*?<path d="M[\d.]+,([\d.]+)/.exec(svg);
  assert.ok(arena && bar, 'the arena and the scale bar are drawn');
  assert.ok(Number(bar[1]) > Number(arena[1]) + Number(arena[2]) + 1.5, `the scale bar (top ${bar[1]}) under the arena (bottom ${Number(arena[1]) + Number(arena[2])})`);
  assert.doesNotMatch(svg.match(/<g class="scale-bar">[^]*?<\/g>/)[0], /<rect/, 'no box over the world');
  for (const name of ['µNav', 'Bug2 left', 'Bug2 right', 'APF', 'µNav as published']) assert.ok(svg.includes(`>${name}<`), `legend ${name}`);
  assert.equal((svg.match(/class="outcome"/g) ?? []).length, 5);
  await page.click('[data-testid="compare"]');
  assert.equal(await page.isDisabled('[data-testid="algorithm"]'), false);
  assert.equal(await page.inputValue('[data-testid="algorithm"]'), 'munav');
  assert.deepEqual(errors, []);
  await context.close();
});

test('compare mode: the readouts, the note, the plots and the timeline follow the run chosen in the table (click, or Space / Enter on its name), and say which', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="compare"]');
  await fullSpeed(page);
  await runToEnd(page);
  const shown = () => page.evaluate(() => {
    const q = (id) => document.querySelector(`[data-testid="${id}"]`);
    return {
      follows: q('follows').dataset.algorithm,
      followsText: q('follows').textContent,
      visible: !q('follows').hidden,
      readout: [...q('readout').querySelectorAll('[data-explain]')].map((e) => e.dataset.explain),
      note: q('explain-now').textContent,
      plots: [...document.querySelectorAll('.plots .u-title')].map((e) => e.textContent).join(' | '),
      max: Number(q('timeline').max),
      time: q('timeline-label').textContent,
      pressed: [...document.querySelectorAll('[data-testid="compare-table"] button.follow')].map((b) => `${b.dataset.testid}:${b.getAttribute('aria-pressed')}`),
    };
  });
  const steps = Object.fromEntries(await page.$$eval('[data-testid="compare-table"] tbody tr', (trs) => trs.map((tr) => [tr.dataset.algorithm, Number(tr.cells[3].textContent)])));
  const first = await shown();
  assert.ok(first.visible);
  assert.equal(first.follows, 'munav');
  assert.match(first.followsText, /follow.*µNav \(the first run\)/);
  assert.ok(first.readout.includes('alpha_hat'), 'µNav\'s readout');
  assert.match(first.plots, /α̂/);
  assert.match(first.note, /µNav/);

  await page.click('[data-testid="outcome-bug2-right"]');
  const bug = await shown();
  assert.equal(bug.follows, 'bug2-right');
  assert.match(bug.followsText, /Bug2 right \(chosen/);
  assert.ok(!bug.readout.includes('alpha_hat') && bug.readout.includes('goal_distance'), `Bug2's own readout: ${bug.readout}`);
  assert.match(bug.note, /Bug2/);
  assert.doesNotMatch(bug.plots, /α̂/);
  assert.notEqual(bug.max, first.max, 'the timeline is the followed run\'s recording');
  assert.ok(bug.pressed.includes('follow-bug2-right:true') && bug.pressed.filter((p) => p.endsWith(':true')).length === 1, bug.pressed.join());
  assert.ok(steps['bug2-right'] !== steps.munav, 'the two runs differ, so the test tells them apart');

  // The keyboard: the run's name is a toggle button; Space chooses, Enter again goes back to the first run; the focus stays on it.
  await page.focus('[data-testid="follow-apf"]');
  await page.keyboard.press('Space');
  const apf = await shown();
  assert.equal(apf.follows, 'apf');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.testid), 'follow-apf');
  assert.equal(await page.getAttribute('[data-testid="outcome-apf"]', 'class'), 'active');
  assert.equal(await page.getAttribute('[data-testid="status"]', 'data-phase'), 'finished', 'Space on the button did not start the runs again');
  await page.keyboard.press('Enter');
  assert.equal((await shown()).follows, 'munav');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.testid), 'follow-apf');

  // A replay stays at the same step when another run is chosen.
  await page.$eval('[data-testid="timeline"]', (tl) => {
    tl.value = String(Math.floor(Number(tl.max) / 2));
    tl.dispatchEvent(new Event('input', { bubbles: true }));
  });
  const before = (await shown()).time;
  await page.click('[data-testid="outcome-bug2-left"]');
  const after = await shown();
  const t = (text) => Number(/t = ([\d.]+)/.exec(text)[1]);
  assert.ok(Math.abs(t(after.time) - t(before)) < 0.5, `replay at ${before}, then ${after.time}`);
  assert.match(after.time, /replay/);
  await shot(page, 'teaching-compare-follow');
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: tabs between world, plots and settings; start and goal grabbed by a finger 18 px off', async () => {
  const { page, context, errors } = await openPage(env, 'index.html', { width: 390, height: 844 }, { touch: true });
  await demoReady(page);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 392, `no horizontal scrolling (${width})`);
  assert.ok(await page.isVisible('[data-testid="tab-plots"]'));
  assert.ok(await page.isVisible(world));
  assert.equal(await page.isVisible('[data-testid="plots"]'), false, 'plots behind their tab');
  // A finger drags the goal from 18 px beside its centre (a 36 px target).
  const gpx = (await page.getAttribute(world, 'data-goal-px')).split(',').map(Number);
  const goal = await page.getAttribute(world, 'data-goal');
  const box = await page.locator(world).boundingBox();
  const cdp = await context.newCDPSession(page);
  const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  const [x0, y0] = [box.x + gpx[0] + 18, box.y + gpx[1]];
  await touch('touchStart', x0, y0);
  for (let k = 1; k <= 5; k++) await touch('touchMove', x0 - 8 * k, y0 + 8 * k);
  // The finger rests before it lifts: a stroke lifted at speed is a fling, and Chromium spends the
  // next tap on stopping it (no click: 6-9 taps in 10 after a quick synthetic swipe, none after a rest).
  await page.waitForTimeout(150);
  await touch('touchEnd', 0, 0);
  await page.waitForFunction((g) => document.querySelector('[data-testid="world"]').dataset.goal !== g, goal);
  await shot(page, 'teaching-phone-world');
  await page.tap('[data-testid="tab-plots"]');
  await page.waitForSelector('body[data-tab="plots"]', { timeout: 5000 });
  await page.locator('[data-testid="plots"]').waitFor({ state: 'visible', timeout: 5000 });
  assert.equal(await page.isVisible(world), false, 'the canvas gives the plots the screen');
  assert.ok(await page.isVisible('[data-testid="run"]'), 'run controls stay');
  await page.tap('[data-testid="run"]');
  // (For the screenshot: a run under way, not a time waited.)
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 100, null, { timeout: 60000 });
  await shot(page, 'teaching-phone-plots');
  await page.tap('[data-testid="tab-settings"]');
  await page.locator('[data-testid="preset"]').waitFor({ state: 'visible', timeout: 5000 });
  await page.tap('[data-testid="tab-world"]');
  await page.locator(world).waitFor({ state: 'visible', timeout: 5000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: a world chosen on the settings tab (a preset, a maze, Fit view) is fitted to the canvas when the world tab shows it', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench', { width: 390, height: 844 }, { touch: true });
  await demoReady(page);
  // How much of the canvas the world's arena spans, across and down (1: edge to edge).
  const span = () => page.evaluate(() => {
    const { bounds } = window.munavBench.state.scenario;
    const cv = document.querySelector('[data-testid="world"]');
    const scale = Number(cv.dataset.scale);
    return [(bounds.max[0] - bounds.min[0]) * scale / cv.clientWidth, (bounds.max[1] - bounds.min[1]) * scale / cv.clientHeight];
  });
  const fitted = async (what) => {
    await page.tap('[data-testid="tab-world"]');
    await page.locator(world).waitFor({ state: 'visible', timeout: 5000 });
    // The fit asked for on the settings tab is made once the canvas has its size again (its ResizeObserver).
    await page.waitForFunction(() => !window.munavBench.state.fitWhenShown);
    await frames(page);
    const [x, y] = await span();
    assert.ok(Math.max(x, y) > 0.8 && x <= 1 && y <= 1, `${what}: the arena spans ${x.toFixed(3)} × ${y.toFixed(3)} of the canvas`);
  };
  await page.tap('[data-testid="tab-settings"]');
  await choosePreset(page, 'empty');
  await fitted('the empty preset');
  await page.tap('[data-testid="tab-settings"]');
  await page.click('[data-testid="maze-generate"]');
  await fitted('a generated maze');
  // Zoomed in on the world tab, then Fit view on the settings tab.
  const box = await page.locator(world).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -600);
  for (let t = Date.now(); (await span())[0] <= 1.2; ) assert.ok(Date.now() - t < 10000, 'the wheel zooms in');
  await page.tap('[data-testid="tab-settings"]');
  await page.click('[data-testid="fit"]');
  await fitted('Fit view');
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: the world tab has its own tool menu, undo and redo: a wall drawn by a finger is undone and redone without going to the settings tab', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench', { width: 390, height: 844 }, { touch: true });
  await demoReady(page);
  const count = () => page.evaluate(() => window.munavBench.state.scenario.obstacles.length);
  const before = await count();
  assert.ok(await page.isDisabled('[data-testid="phone-undo"]'), 'nothing to undo yet');
  await page.selectOption('[data-testid="phone-tool"]', 'wall');
  const cdp = await context.newCDPSession(page);
  const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }] });
  const box = await page.locator(world).boundingBox();
  const [x0, y0] = [box.x + box.width * 0.6, box.y + box.height * 0.2];
  await touch('touchStart', x0, y0);
  for (let k = 1; k <= 10; k++) await touch('touchMove', x0 + 3 * k, y0 + 10 * k);
  // The finger rests before it lifts: a stroke lifted at speed is a fling, and Chromium spends the
  // next tap on stopping it (no click: 6-9 taps in 10 after a quick synthetic swipe, none after a rest).
  await page.waitForTimeout(150);
  await touch('touchEnd', 0, 0);
  await page.waitForFunction((n) => window.munavBench.state.scenario.obstacles.length === n + 1, before);
  assert.equal(await page.evaluate(() => window.munavBench.state.scenario.obstacles.at(-1).type), 'wall');
  await page.tap('[data-testid="phone-undo"]');
  assert.equal(await count(), before, 'undone on the world tab');
  await page.tap('[data-testid="phone-redo"]');
  assert.equal(await count(), before + 1, 'redone');
  // The settings tab's Edit panel shows the same tool chosen; the bar is the world tab's only.
  await page.tap('[data-testid="tab-settings"]');
  assert.equal(await page.getAttribute('[data-testid="tool-wall"]', 'aria-pressed'), 'true');
  assert.equal(await page.isVisible('[data-testid="phone-tool"]'), false);
  await page.click('[data-testid="tool-eraser"]');
  await page.tap('[data-testid="tab-world"]');
  assert.equal(await page.inputValue('[data-testid="phone-tool"]'), 'eraser');
  assert.deepEqual(errors, []);
  await context.close();
});

/** Runs the page's scenario past 150 steps and pauses it, once the worker's last update (made before
 * the pause, which may still come in) has arrived: what the page shows is then the paused run's last step. */
async function pausedAfter150Steps(page) {
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 150);
  await page.click('[data-testid="pause"]');
  await page.waitForSelector(`${status}[data-phase="paused"]`);
  await workerDrained(page);
}

test("a run paused with the plots out of view: scrolled to, each legend reads its chart's last sample", async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await pausedAfter150Steps(page);
  await page.locator('[data-testid="plots"] .u-over').first().scrollIntoViewIfNeeded();
  // Each value in the legend is its series' last plotted one (time to 2 decimals, the rest to 3).
  const atEnd = () => window.munavBench.plots.charts.every((u) => {
    const shown = [...u.root.querySelectorAll('.u-legend .u-series .u-value')].map((v) => Number(v.textContent));
    return u.data[0].length > 150 && u.data.every((col, k) => Math.abs(shown[k] - col.at(-1)) <= 0.5 * 10 ** (k ? -3 : -2) + 1e-9);
  });
  await page.waitForFunction(atEnd);
  const legends = await page.$$eval('[data-testid="plots"] .u-legend', (ls) => ls.map((l) => [...l.querySelectorAll('.u-series .u-value')].map((v) => v.textContent)));
  assert.ok(legends.length >= 4 && legends.every((l) => l.every((v) => v !== '–')), `no '–' in ${JSON.stringify(legends)}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('Step while the timeline shows an earlier sample goes back to the live robot, one step on', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await pausedAfter150Steps(page);
  const tl = page.locator('[data-testid="timeline"]');
  const box = await tl.boundingBox();
  await page.mouse.click(box.x + 8 + 0.3 * (box.width - 16), box.y + box.height / 2);
  await page.waitForFunction(() => /replay/.test(document.querySelector('[data-testid="timeline-label"]').textContent));
  // (The label is written at once; the robot at the sample is drawn, and published, by the next frame.)
  await frames(page);
  const replayed = await page.getAttribute(world, 'data-robot');
  const steps = Number(await page.getAttribute(status, 'data-steps'));
  await page.click('[data-testid="step"]');
  await page.waitForSelector(`${status}[data-steps="${steps + 1}"]`);
  await page.waitForFunction(() => document.querySelector('[data-testid="readout"]').dataset.sample === '', null, { timeout: 5000 });
  assert.doesNotMatch(await page.textContent('[data-testid="timeline-label"]'), /replay/, 'the timeline is live again');
  assert.equal(await tl.inputValue(), await tl.getAttribute('max'), 'at its end');
  assert.notEqual(await page.getAttribute(world, 'data-robot'), replayed, 'the robot is drawn where the run is');
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: a tap on a chart shows that time (readout and legend); a tap elsewhere goes back to the replayed one', async () => {
  const { page, context, errors } = await openPage(env, 'index.html', { width: 390, height: 844 }, { touch: true });
  await demoReady(page);
  await page.tap('[data-testid="tab-settings"]');
  await choosePreset(page, 'blocks');
  await page.tap('[data-testid="tab-world"]');
  await page.evaluate(() => {
    const s = document.querySelector('[data-testid="speed"]');
    s.value = s.max;
    s.dispatchEvent(new Event('input'));
  });
  await page.tap('[data-testid="run"]');
  await page.waitForSelector('[data-testid="status"][data-phase="finished"]', { timeout: 90000 });
  await page.tap('[data-testid="tab-plots"]');
  const readout = () => page.getAttribute('[data-testid="readout"]', 'data-sample');
  const legend = () => page.evaluate(() => document.querySelector('[data-testid="plots"] .u-legend .u-series .u-value')?.textContent);
  // The charts caught up with the finished run: the first legend (t) reads its last sample.
  const legendReads = () => Number.isFinite(Number(document.querySelector('[data-testid="plots"] .u-legend .u-series .u-value')?.textContent));
  await page.waitForFunction(legendReads);
  const atEnd = await legend();
  const tl = page.locator('[data-testid="timeline"]');
  const replayed = await tl.evaluate((el) => {
    el.value = String(Math.round(Number(el.max) * 0.3));
    el.dispatchEvent(new Event('input', { bubbles: true }));
    return el.value;
  });
  await page.waitForFunction((k) => document.querySelector('[data-testid="readout"]').dataset.sample === k, replayed);
  // The legend reads the replayed time, not the end's (which it reads at the live end, and may
  // still read for a frame after the readout has moved).
  await page.waitForFunction((end) => {
    const v = document.querySelector('[data-testid="plots"] .u-legend .u-series .u-value')?.textContent;
    return Number.isFinite(Number(v)) && v !== end;
  }, atEnd);
  const atReplay = await legend();
  const chart = page.locator('[data-testid="plots"] .u-over').first();
  await chart.scrollIntoViewIfNeeded();
  const box = await chart.boundingBox();
  await page.touchscreen.tap(box.x + box.width * 0.85, box.y + box.height / 2);
  await page.waitForFunction((k) => document.querySelector('[data-testid="readout"]').dataset.sample !== k, replayed);
  assert.ok(Number(await readout()) > Number(replayed), 'the tapped (later) time');
  assert.notEqual(await legend(), atReplay);
  // A tap off the plotted area (on the chart's title): the replayed time again, in the readout and under the charts' cursor.
  const title = await page.locator('[data-testid="plots"] .u-title').first().boundingBox();
  await page.touchscreen.tap(title.x + title.width / 2, title.y + title.height / 2);
  await page.waitForFunction((k) => document.querySelector('[data-testid="readout"]').dataset.sample === k, replayed);
  await page.waitForFunction((t) => document.querySelector('[data-testid="plots"] .u-legend .u-series .u-value')?.textContent === t, atReplay);
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: the settings and plots tabs show their own panels near the top, without the canvas\'s key, hints and map menu', async () => {
  const { page, context, errors } = await openPage(env, 'index.html', { width: 390, height: 844 });
  await demoReady(page);
  const shown = (sel) => page.isVisible(sel);
  await page.click('[data-testid="tab-settings"]');
  const panelTop = await page.evaluate(() => document.querySelector('.panel summary').getBoundingClientRect().top);
  assert.ok(panelTop < 450, `the settings start in the first half of the screen (at ${panelTop} px of 844)`);
  for (const sel of ['#canvas-legend', '[data-testid="map-example"]', '[data-testid="timeline"]', '[data-testid="readout"]', '[data-testid="edit-mode"]']) {
    assert.equal(await shown(sel), false, `${sel} is the world's, not shown with the settings`);
  }
  assert.ok(await shown('[data-testid="run"]') && await shown('[data-testid="status"]'), 'the run bar and status stay');
  await page.click('[data-testid="tab-plots"]');
  for (const sel of ['#canvas-legend', '[data-testid="map-example"]', '[data-testid="edit-mode"]']) {
    assert.equal(await shown(sel), false, `${sel} is not shown with the plots`);
  }
  assert.ok(await shown('[data-testid="timeline"]') && await shown('[data-testid="readout"]'), 'the timeline and readout follow the plots');
  const plotsTop = await page.evaluate(() => document.getElementById('plots').getBoundingClientRect().top);
  assert.ok(plotsTop < 600, `the plots start on the first screen (at ${plotsTop} px)`);
  await page.click('[data-testid="tab-world"]');
  for (const sel of ['#canvas-legend', '[data-testid="map-example"]', '[data-testid="timeline"]', '[data-testid="readout"]']) {
    assert.ok(await shown(sel), `${sel} is back with the world`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('the readout names µNav\'s laws (4) and (9) for µNav only; a bug algorithm\'s mode is its own', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const mode = () => page.$eval('[data-testid="readout"] span:first-child', (s) => ({ text: s.textContent, title: s.title }));
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 60);
  await page.click('[data-testid="pause"]');
  const mu = await mode();
  assert.match(mu.text, /^mode.*\((4|9)\)$/, mu.text);
  assert.match(mu.title, /Rule 1/);
  for (const algorithm of ['bug2-left', 'tangent-bug']) {
    await page.selectOption('[data-testid="algorithm"]', algorithm);
    await page.click('[data-testid="run"]');
    await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 60);
    await page.click('[data-testid="pause"]');
    const m = await mode();
    assert.match(m.text, /^mode (heading to the goal|following the boundary)$/, `${algorithm}: ${m.text}`);
    assert.doesNotMatch(m.title, /Rule 1|law \(4\)|\(9\)/, `${algorithm}: its note is not µNav's`);
    // The canvas key of the trail's two colours says the same.
    const key = await page.$$eval('#canvas-legend .mode-legend', (els) => els.map((e) => `${e.textContent}|${e.title}`));
    assert.deepEqual(key.map((k) => k.split('|')[0]), ['heading to goal', 'following the boundary'], `${algorithm}: ${key}`);
    assert.ok(key.every((k) => !/Rule 1/.test(k)), `${algorithm}: the key's notes are not µNav's`);
  }
  await page.selectOption('[data-testid="algorithm"]', 'munav');
  assert.deepEqual(await page.$$eval('#canvas-legend .mode-legend', (els) => els.map((e) => e.textContent)), ['heading to goal (4)', 'boundary following (9)']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('phone width: "Try to trap it" on the settings tab shows its results (the plots tab), in a table that fits (narrower: a shade marks its cut edge)', async () => {
  const { page, context, errors } = await openPage(env, 'index.html', { width: 390, height: 844 });
  await demoReady(page);
  await page.click('[data-testid="tab-settings"]');
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="trap-run"]');
  await page.waitForSelector('[data-testid="trap-status"]', { state: 'visible', timeout: 5000 });
  assert.equal(await page.evaluate(() => document.body.dataset.tab), 'plots', 'the tab with the results is shown');
  assert.equal(await page.getAttribute('[data-testid="tab-plots"]', 'aria-selected'), 'true');
  await page.waitForSelector('[data-testid="trap-status"][data-state="done"]', { timeout: 90000 });
  assert.ok(await page.isVisible('[data-testid="trap-table"]'));
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 392, `the page does not scroll sideways (scrollWidth ${width})`);
  // All seven columns fit in the phone's width: the last one is not off the side.
  const fit = () => page.$eval('[data-testid="trap-table"]', (t) => {
    const box = t.parentElement;
    const last = Math.max(...[...t.querySelectorAll('th:last-child, td:last-child')].map((c) => c.getBoundingClientRect().right));
    return { last, right: box.getBoundingClientRect().right, overflow: box.scrollWidth - box.clientWidth };
  });
  const at390 = await fit();
  assert.ok(at390.last <= at390.right + 0.5 && at390.overflow <= 0, `at 390 px the last column ends inside the box: ${JSON.stringify(at390)}`);
  await shot(page, 'teaching-phone-trap');
  // Narrower still (320 px) the table scrolls in its box, and a shade at the
  // cut edge says so; scrolled to its end, the shade there is gone.
  await page.setViewportSize({ width: 320, height: 700 });
  await page.locator('[data-testid="trap-table"] tbody').scrollIntoViewIfNeeded();
  assert.ok((await fit()).overflow > 0, 'at 320 px the table is wider than its box');
  const edgeShade = async () => {
    const r = await page.$eval('[data-testid="trap"]', (b) => {
      const body = b.querySelector('tbody').getBoundingClientRect();
      return { x: b.getBoundingClientRect().right - 3, y: body.top, height: Math.min(body.height, innerHeight - body.top) };
    });
    const png = await page.screenshot({ clip: { x: r.x, y: r.y, width: 2, height: r.height } });
    // The mean brightness (0–255) of that 2 px column just inside the box's right edge.
    return page.evaluate(async (b64) => {
      const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
      const c = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d');
      c.drawImage(bmp, 0, 0);
      const d = c.getImageData(0, 0, bmp.width, bmp.height).data;
      let sum = 0;
      for (let i = 0; i < d.length; i += 4) sum += (d[i] + d[i + 1] + d[i + 2]) / 3;
      return sum / (d.length / 4);
    }, png.toString('base64'));
  };
  const cut = await edgeShade();
  await page.$eval('[data-testid="trap"]', (b) => { b.scrollLeft = b.scrollWidth; });
  const end = await edgeShade();
  assert.ok(end - cut > 12, `a shade marks the cut edge (brightness ${cut.toFixed(0)} there, ${end.toFixed(0)} once scrolled to the end)`);
  assert.deepEqual(errors, []);
  await context.close();
});
