// End-to-end tests of the demo's panels, exports, view gestures and plots.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup, openPage, demoReady, shot, choosePreset, fullSpeed, runToEnd, toPage, canvasPoint } from './harness.mjs';
// The core's own defaults (the Node build of the same module the page loads).
import { munavDefaults } from '../../www/pkg/node.js';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const message = '[data-testid="message"]';

async function data(page, name) {
  return page.getAttribute(world, `data-${name}`);
}

async function downloadText(page, testid) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`[data-testid="${testid}"]`)]);
  return { name: dl.suggestedFilename(), bytes: await readFile(await dl.path()) };
}

test('changing a preset parameter regenerates the world', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  assert.equal(await data(page, 'obstacles'), '3');
  await page.locator('[data-testid="preset-n"]').fill('5');
  await page.waitForFunction(() => document.querySelector('[data-testid="world"]').dataset.obstacles === '5');
  // A parameter whose doc names its values is a choice.
  await choosePreset(page, 'spirals');
  const start = await data(page, 'start');
  const inside = page.locator('[data-testid="preset-inside"]');
  assert.match(await inside.textContent(), /start outside and goal at the centre/);
  await inside.selectOption('2');
  await page.waitForFunction((s) => document.querySelector('[data-testid="world"]').dataset.start !== s, start);
  assert.deepEqual(errors, []);
  await context.close();
});

test('µNav parameters: a bad value is refused, a good one applies, reset restores the defaults', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await page.locator('summary', { hasText: 'µNav parameters' }).click();
  const rho = page.locator('[data-testid="param-rho_max"]');
  assert.equal(await rho.inputValue(), '1');
  // Every field starts at the default it shows, which comes from the module.
  const shown = await page.$$eval('#munav-params label', (labels) =>
    labels.map((l) => [l.querySelector('input').value, l.querySelector('small').textContent]));
  assert.ok(shown.length >= 9, 'one field per parameter');
  for (const [value, text] of shown) assert.match(text, new RegExp(`default ${value.replace('.', '\\.')}$`), text);
  assert.equal(Number(await page.inputValue('[data-testid="param-lambda1"]')), munavDefaults().lambda1, 'the core default of λ1');
  await rho.fill('-2');
  await rho.press('Enter');
  await page.locator(message).waitFor({ state: 'visible' });
  assert.match(await page.textContent(message), /rho_max/);
  assert.equal(await rho.inputValue(), '1', 'the refused value is put back');
  await rho.fill('1.5');
  await rho.press('Enter');
  await page.locator(message).waitFor({ state: 'hidden', timeout: 2000 });
  assert.equal(await page.isVisible(message), false, 'a value that is taken clears the earlier refusal');
  const saved = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8'));
  assert.equal(saved.munav.rho_max, 1.5, 'a changed parameter is saved with the scenario');
  await rho.fill('0');
  await rho.press('Enter');
  await page.locator(message).waitFor({ state: 'visible' });
  await page.click('[data-testid="params-reset"]');
  assert.equal(await rho.inputValue(), '1');
  assert.equal(await page.isVisible(message), false, 'reset to the defaults clears the refusal');
  const plain = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8'));
  assert.equal(plain.munav, undefined, 'defaults are not written');
  // Errors shown deliberately by the page are not console errors.
  assert.deepEqual(errors, []);
  await context.close();
});

test('sensor noise goes into the scenario and the run still ends', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.locator('summary', { hasText: 'Sensor noise' }).click();
  const bearing = page.locator('[data-testid="param-bearing_noise"]');
  await bearing.fill('5');
  await bearing.press('Enter');
  const saved = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8'));
  assert.ok(Math.abs(saved.sensor.bearing_noise - (5 * Math.PI) / 180) < 1e-9, 'degrees in the panel, radians in the file');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.match(out.text, /reached|unreachable|timeout/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('CSV and PNG exports', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await fullSpeed(page);
  const out = await runToEnd(page);
  const csv = await downloadText(page, 'csv');
  assert.equal(csv.name, 'munav-trajectory.csv');
  const lines = csv.bytes.toString('utf8').trim().split('\n');
  const header = lines[0].split(',');
  for (const col of ['algorithm', 'step', 't_s', 'x_m', 'y_m', 'alpha_hat', 'alpha', 'alpha_ub', 'beta', 'UL', 'U', 'mode']) {
    assert.ok(header.includes(col), `CSV column ${col}`);
  }
  const last = lines[lines.length - 1].split(',');
  assert.equal(last[0], 'munav');
  assert.equal(Number(last[1]), out.steps, 'the last sample is the last step');
  const png = await downloadText(page, 'png');
  assert.equal(png.name, 'munav.png');
  assert.deepEqual([...png.bytes.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('hovering a plot marks the sample on the canvas', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await fullSpeed(page);
  await runToEnd(page);
  // The plots may sit below the fold on the test's viewport: scroll to them, as a user would.
  await page.locator('[data-testid="plots"] .u-over').first().scrollIntoViewIfNeeded();
  const over = await page.locator('[data-testid="plots"] .u-over').first().boundingBox();
  await page.mouse.move(over.x + over.width * 0.4, over.y + over.height / 2);
  await page.waitForFunction(() => document.querySelector('[data-testid="world"]').dataset.hover !== '');
  const sample = Number(await data(page, 'hover'));
  assert.ok(sample > 0, `hovered sample ${sample}`);
  await shot(page, 'panels-plot-hover');
  assert.deepEqual(errors, []);
  await context.close();
});

test('select, move and delete an obstacle', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  await page.keyboard.press('c');
  const s = await canvasPoint(page, 'start-px');
  const g = await canvasPoint(page, 'goal-px');
  const [cx, cy] = await toPage(page, [(s[0] + g[0]) / 2, (s[1] + g[1]) / 2 - 120]);
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 30, cy, { steps: 4 });
  await page.mouse.up();
  assert.equal(await data(page, 'obstacles'), '1');
  const drawn = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8')).obstacles[0];
  assert.equal(drawn.type, 'circle');
  const scale = Number(await data(page, 'scale'));
  assert.ok(Math.abs(drawn.radius - 30 / scale) < 0.02, `radius ${drawn.radius} from a 30 px drag`);
  await page.keyboard.press('v');
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx + 50, cy + 20, { steps: 5 });
  await page.mouse.up();
  const c = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8')).obstacles[0].center;
  assert.ok(Math.abs(c[0] - drawn.center[0] - 50 / scale) < 0.02, 'moved right');
  assert.ok(Math.abs(c[1] - drawn.center[1] + 20 / scale) < 0.02, 'moved down (−y)');
  await page.keyboard.press('Delete');
  assert.equal(await data(page, 'obstacles'), '0');
  await page.keyboard.press('Control+z');
  assert.equal(await data(page, 'obstacles'), '1');
  const back = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8'));
  assert.deepEqual(back.obstacles[0].center, c, 'undo restores the moved circle');
  assert.deepEqual(errors, []);
  await context.close();
});

test('wheel and pinch zoom the view', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const box = await page.locator(world).boundingBox();
  const mid = [box.x + box.width / 2, box.y + box.height / 2];
  const s0 = Number(await data(page, 'scale'));
  const count = await data(page, 'obstacles');
  await page.mouse.move(mid[0], mid[1]);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction((v) => Number(document.querySelector('[data-testid="world"]').dataset.scale) > v, s0);
  const s1 = Number(await data(page, 'scale'));

  // Two fingers moving apart (real touch input through the DevTools protocol).
  const cdp = await context.newCDPSession(page);
  const touch = (type, d) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: type === 'touchEnd' ? [] : [
        { x: mid[0] - d, y: mid[1], id: 1 },
        { x: mid[0] + d, y: mid[1], id: 2 },
      ],
    });
  await touch('touchStart', 40);
  for (const d of [50, 60, 70, 80]) await touch('touchMove', d);
  await touch('touchEnd', 0);
  await page.waitForFunction((v) => Number(document.querySelector('[data-testid="world"]').dataset.scale) > v * 1.5, s1);
  assert.equal(await data(page, 'obstacles'), count, 'a pinch draws nothing');
  await page.keyboard.press('f');
  await page.waitForFunction((v) => Math.abs(Number(document.querySelector('[data-testid="world"]').dataset.scale) - v) < 1e-6, s0);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the wheel zooms a 1 km world smoothly both ways, out to the whole world and beyond', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await page.evaluate(async () => {
    const st = await import('./state.js');
    const sc = { version: 1, start: [50, 50], goal: [950, 950], bounds: { min: [0, 0], max: [1000, 1000] }, obstacles: [{ type: 'rect', min: [400, 400], max: [600, 600] }] };
    st.replaceWorld(window.munavBench, sc, { fit: true });
  });
  const box = await page.locator(world).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const s0 = Number(await data(page, 'scale'));
  assert.ok(s0 < 1, `fitted at ${s0} px/m`);
  // One wheel step each way: the scale moves by the wheel's factor (e^±0.15), not to a floor of 2 px/m.
  for (const dy of [-100, 100, 100]) {
    const before = Number(await data(page, 'scale'));
    await page.mouse.wheel(0, dy);
    await page.waitForFunction((v) => Number(document.querySelector('[data-testid="world"]').dataset.scale) !== v, before);
    const ratio = Number(await data(page, 'scale')) / before;
    assert.ok(Math.abs(ratio - Math.exp(-dy * 0.0015)) < 0.01, `a step of ${dy} zoomed by ${ratio}`);
  }
  assert.ok(Number(await data(page, 'scale')) < s0, 'out beyond the fitted view');
  // The heat map is of the whole world; zoomed in on a corner of it, of the view (with a margin), sampled once the view settles.
  const fieldBox = () => page.evaluate(() => window.munavBench.renderer.field?.box);
  assert.deepEqual(await fieldBox(), { min: [0, 0], max: [1000, 1000] });
  for (let k = 0; k < 4; k++) await page.mouse.wheel(0, -400);
  // Once the view has settled (a loaded machine delivers the wheel's events late, or merged), the field covers it.
  const covers = () => {
    const r = window.munavBench.renderer;
    const f = r.field?.box;
    const [a, b] = [r.toWorld(0, r.height), r.toWorld(r.width, 0)];
    return Boolean(f && f.max[0] < 1000 && f.min[0] < a[0] && f.min[1] < a[1] && f.max[0] > b[0] && f.max[1] > b[1]);
  };
  await page.waitForFunction(covers, null, { timeout: 30000 });
  await page.keyboard.press('f');
  await page.waitForFunction(() => window.munavBench.renderer.field?.box.max[0] === 1000);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a wheel notch zooms alike in pixels, lines (Firefox) and pages (a screen a notch), at most e^1 an event; a trackpad pinch (Ctrl + wheel, Safari\'s gesture events) follows the fingers', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  const out = await page.evaluate(() => {
    const app = window.munavBench;
    const c = document.querySelector('[data-testid="world"]');
    const r = c.getBoundingClientRect();
    const wheel = (deltaY, deltaMode, ctrlKey) => c.dispatchEvent(new WheelEvent('wheel', {
      clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, deltaY, deltaMode, ctrlKey, bubbles: true, cancelable: true,
    }));
    // Zoomed in by one event, then back out by its opposite (the view is left as it was).
    const ratio = (deltaY, deltaMode = 0, ctrlKey = false) => {
      const s0 = app.renderer.view.scale;
      wheel(deltaY, deltaMode, ctrlKey);
      const s = app.renderer.view.scale / s0;
      wheel(-deltaY, deltaMode, ctrlKey);
      return s;
    };
    // Safari's pinch: gesture events with the scale since the gesture began.
    const gesture = (type, scale) => {
      const e = new UIEvent(type, { bubbles: true, cancelable: true });
      Object.assign(e, { scale, clientX: r.left + r.width / 2, clientY: r.top + r.height / 2 });
      c.dispatchEvent(e);
      return e.defaultPrevented;
    };
    const s0 = app.renderer.view.scale;
    const prevented = [gesture('gesturestart', 1), gesture('gesturechange', 1.2), gesture('gesturechange', 1.5)];
    const safari = app.renderer.view.scale / s0;
    gesture('gestureend', 1.5);
    app.renderer.zoomAt(r.width / 2, r.height / 2, 1 / safari);
    return {
      h: app.renderer.height, px: ratio(-100), lines: ratio(-3, 1), page: ratio(-1, 2), huge: ratio(-5000),
      // A trackpad's pinch to 1.1× (Chromium: deltaY = −100 ln 1.1), and a mouse's notch with Ctrl held.
      pinch: ratio(-100 * Math.log(1.1), 0, true), ctrlNotch: ratio(-100, 0, true), safari, prevented,
    };
  });
  const close = (v, want, what) => assert.ok(Math.abs(v / want - 1) < 1e-9, `${what}: zoomed ${v}, not ${want}`);
  close(out.px, Math.exp(0.15), 'a 100 px notch');
  close(out.lines, Math.exp(0.15), 'a 3-line notch');
  close(out.page, Math.exp(Math.min(1, 0.0015 * out.h)), `a page of ${out.h} px`);
  close(out.huge, Math.E, 'a delta of 5000 px');
  close(out.pinch, 1.1, 'a pinch to 1.1x (Ctrl, 9.5 px)');
  close(out.ctrlNotch, Math.exp(0.1), 'a notch with Ctrl held');
  close(out.safari, 1.5, "Safari's gesture to 1.5x in two events");
  assert.deepEqual(out.prevented, [true, true, true], "Safari's gesture does not zoom the page too");
  assert.deepEqual(errors, []);
  await context.close();
});

test("the world's obstacles are frozen (the heat map keys on the list's identity): a change in place throws, an edit replaces the list and resamples", async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'blocks');
  const out = await page.evaluate(async () => {
    // As in the page's modules (writing to a frozen object throws only in strict code).
    'use strict';
    const app = window.munavBench;
    const st = await import('./state.js');
    const list = app.state.scenario.obstacles;
    const throws = (f) => {
      try {
        f();
        return false;
      } catch (err) {
        return err instanceof TypeError;
      }
    };
    const field = app.renderer.field;
    const first = list[0];
    const moved = first.type === 'rect' ? { ...first, min: [first.min[0] + 0.5, first.min[1]], max: [first.max[0] + 0.5, first.max[1]] } : null;
    const edited = moved ? st.editWorld(app, { obstacles: [moved, ...list.slice(1)] }, (sim) => sim.setObstacles([moved, ...list.slice(1)])) : false;
    return {
      push: throws(() => list.push({ type: 'circle', center: [1, 1], radius: 0.5 })),
      index: throws(() => {
        list[0] = { type: 'circle', center: [1, 1], radius: 0.5 };
      }),
      deep: throws(() => {
        (first.min ?? first.center ?? first.points)[0] = 3;
      }),
      edited,
      replaced: app.state.scenario.obstacles !== list && Object.isFrozen(app.state.scenario.obstacles) && Object.isFrozen(app.state.scenario.obstacles[0]),
      resampled: app.renderer.field !== field,
    };
  });
  assert.deepEqual(out, { push: true, index: true, deep: true, edited: true, replaced: true, resampled: true });
  assert.deepEqual(errors, []);
  await context.close();
});

test('grid snapping puts drawn corners on the grid', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  await page.keyboard.press('g');
  assert.equal(await page.isChecked('[data-testid="snap"]'), true);
  await page.keyboard.press('r');
  const s = await canvasPoint(page, 'start-px');
  const [x, y] = await toPage(page, [s[0] + 37, s[1] - 93]);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 61, y - 47, { steps: 4 });
  await page.mouse.up();
  const saved = JSON.parse((await downloadText(page, 'save')).bytes.toString('utf8'));
  const rect = saved.obstacles[0];
  assert.equal(rect.type, 'rect');
  for (const v of [...rect.min, ...rect.max]) {
    assert.ok(Math.abs(v / 0.5 - Math.round(v / 0.5)) < 1e-9, `${v} is on the 0.5 m grid`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('a screen reader hears what the sliders mean: the speed in steps per second (not its log-scale position), a preset parameter with its unit, the timeline\'s time', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const text = (testid) => page.getAttribute(`[data-testid="${testid}"]`, 'aria-valuetext');
  assert.equal(await text('speed'), '200 steps per second', 'the page\'s default speed (slider position 23)');
  await page.focus('[data-testid="speed"]');
  await page.keyboard.press('ArrowRight');
  assert.equal(await text('speed'), `${await page.evaluate(() => document.querySelector('#speed-label').textContent.split(' ')[0])} steps per second`);
  await page.keyboard.press('End');
  assert.equal(await text('speed'), 'as fast as possible');
  // spirals' angle (degrees) and turns.
  await choosePreset(page, 'spirals');
  assert.equal(await text('preset-angle'), '0°');
  await page.focus('[data-testid="preset-angle"]');
  await page.keyboard.press('ArrowRight');
  assert.equal(await text('preset-angle'), `${await page.inputValue('[data-testid="preset-angle"]')}°`);
  assert.equal(await text('preset-n'), await page.inputValue('[data-testid="preset-n"]'));
  // A finished run's timeline says its last time.
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached');
  await page.waitForFunction(() => /^t = \d+\.\d\d s$/.test(document.querySelector('[data-testid="timeline"]').getAttribute('aria-valuetext') ?? ''));
  assert.equal(await text('timeline'), await page.textContent('#timeline-label'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('forced colours (a high contrast theme): the pressed tool is marked in the system\'s highlight colours, unlike the others, and follows the tool chosen', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  // Playwright's emulation of a high contrast theme (Windows' forced colours).
  await page.emulateMedia({ forcedColors: 'active' });
  const looks = () =>
    page.evaluate(() =>
      [...document.querySelectorAll('.tools button[data-testid^="tool-"]')].map((b) => ({ id: b.dataset.testid, pressed: b.getAttribute('aria-pressed') === 'true', bg: getComputedStyle(b).backgroundColor })));
  const check = async (id) => {
    const all = await looks();
    const on = all.find((b) => b.id === id);
    assert.ok(on?.pressed, `${id} pressed: ${JSON.stringify(all)}`);
    const others = all.filter((b) => b.id !== id);
    assert.ok(others.length > 0 && others.every((b) => b.bg !== on.bg), `the pressed tool looks unlike the others: ${JSON.stringify(all)}`);
  };
  await check('tool-select');
  await page.click('[data-testid="tool-eraser"]');
  await check('tool-eraser');
  assert.deepEqual(errors, []);
  await context.close();
});
