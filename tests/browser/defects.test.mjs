// Browser tests of the page's defects fixed in issue 12: edits detach the
// world from its preset and regeneration is undoable, preset changes refit
// the view, Space works after a click, messages do not move the layout and
// clear on success, degenerate shapes are refused aloud, a refused obstacle
// is highlighted, noise survives a preset switch, sliders hold defaults.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, demoReady, canvasPoint, toPage, choosePreset, shot, frames } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const status = '[data-testid="status"]';
const message = '[data-testid="message"]';
const obstacles = async (page) => Number(await page.getAttribute(world, 'data-obstacles'));

/** Drags a range slider's thumb with the mouse from its value to the fraction `to` of its track. */
async function dragSlider(page, testid, to) {
  const el = page.locator(`[data-testid="${testid}"]`);
  const box = await el.boundingBox();
  const { min, max, value } = await el.evaluate((i) => ({ min: Number(i.min), max: Number(i.max), value: Number(i.value) }));
  const from = (value - min) / (max - min);
  const y = box.y + box.height / 2;
  // The thumb's centre travels over the track minus its own width (~16 px).
  const xAt = (f) => box.x + 8 + f * (box.width - 16);
  await page.mouse.move(xAt(from), y);
  await page.mouse.down();
  await page.mouse.move(xAt(to), y, { steps: 8 });
  await page.mouse.up();
}

/** Draws a rectangle by dragging over canvas pixels [x0, y0] → [x1, y1]. */
async function drawRect(page, a, b) {
  await page.click('[data-testid="tool-rect"]');
  const [ax, ay] = await toPage(page, a);
  const [bx, by] = await toPage(page, b);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, { steps: 6 });
  await page.mouse.up();
}

test('an edit detaches the world from its preset; a regeneration is one undo step', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  assert.equal(await obstacles(page), 3);
  // A slider drag regenerates the world and is one undo step.
  await dragSlider(page, 'preset-n', 1);
  const many = await obstacles(page);
  assert.ok(many > 3, `n dragged up: ${many} blocks`);
  await page.click('[data-testid="undo"]');
  assert.equal(await obstacles(page), 3, 'one undo takes the whole drag back');
  assert.equal(await page.inputValue('[data-testid="preset-n"]'), '3');

  // Drawing detaches the world from the preset: the selector shows custom, the sliders are gone.
  const s = await canvasPoint(page, 'start-px');
  await drawRect(page, [s[0] + 10, s[1] + 60], [s[0] + 60, s[1] + 100]);
  assert.equal(await obstacles(page), 4, 'rectangle added');
  assert.equal(await page.inputValue('[data-testid="preset"]'), '', 'selector shows custom');
  assert.equal(await page.locator('[data-testid="preset-n"]').count(), 0, 'no preset slider left to throw the drawing away');

  // Choosing another preset is undoable too, and brings the drawing back.
  await choosePreset(page, 'empty');
  assert.equal(await obstacles(page), 0);
  assert.equal(await page.isDisabled('[data-testid="undo"]'), false, 'undo enabled');
  await page.click('[data-testid="undo"]');
  assert.equal(await obstacles(page), 4, 'undo restored the edited world');
  assert.equal(await page.inputValue('[data-testid="preset"]'), '');
  await page.click('[data-testid="redo"]');
  assert.equal(await obstacles(page), 0, 'redo goes to the preset again');
  assert.equal(await page.inputValue('[data-testid="preset"]'), 'empty');
  assert.deepEqual(errors, []);
  await context.close();
});

test('changing preset parameters refits the view to the new world', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const inCanvas = async () => {
    const box = await page.locator(world).boundingBox();
    const pts = [await canvasPoint(page, 'start-px'), await canvasPoint(page, 'goal-px')];
    return pts.every(([x, y]) => x >= 0 && y >= 0 && x <= box.width && y <= box.height);
  };
  await choosePreset(page, 'spirals');
  await dragSlider(page, 'preset-n', 1);
  assert.equal(await page.inputValue('[data-testid="preset-n"]'), '6');
  assert.ok(await inCanvas(), 'spirals n = 6: start and goal on the canvas');
  await choosePreset(page, 'blocks');
  await dragSlider(page, 'preset-angle', 130 / 180);
  const angle = Number(await page.inputValue('[data-testid="preset-angle"]'));
  assert.ok(angle > 30, `angle ${angle}`);
  assert.ok(await inCanvas(), `blocks angle ${angle}: start and goal on the canvas`);
  await shot(page, 'defect-refit');
  assert.deepEqual(errors, []);
  await context.close();
});

test('Space runs and pauses whatever button or checkbox was clicked last', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="step"]');
  assert.equal(await page.getAttribute(status, 'data-phase'), 'paused');
  await page.keyboard.press('Space');
  await page.waitForSelector(`${status}[data-phase="running"]`, { timeout: 2000 });
  await page.keyboard.press('Space');
  await page.waitForSelector(`${status}[data-phase="paused"]`, { timeout: 2000 });
  await page.click('[data-testid="fit"]');
  await page.keyboard.press('Space');
  await page.waitForSelector(`${status}[data-phase="running"]`, { timeout: 2000 });
  await page.click('[data-testid="reset"]');
  await page.click('[data-testid="compare"]');
  assert.ok(await page.isChecked('[data-testid="compare"]'));
  await page.keyboard.press('Space');
  await page.waitForSelector(`${status}[data-phase="running"]`, { timeout: 2000 });
  assert.ok(await page.isChecked('[data-testid="compare"]'), 'Space did not untick the clicked checkbox');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a refusal does not move the layout, highlights the obstacle it names, and clears on the next edit', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  const canvasTop = (await page.locator(world).boundingBox()).y;
  // Drag the goal into the middle of a block: refused, naming the block.
  const centre = await page.evaluate(async () => {
    const { loadMunav } = await import('./wasm.js');
    const mod = await loadMunav();
    const ob = mod.preset('blocks', {}).obstacles[1];
    const pts = ob.points ?? [ob.min, ob.max];
    return [pts.reduce((a, p) => a + p[0], 0) / pts.length, pts.reduce((a, p) => a + p[1], 0) / pts.length];
  });
  const goal = await canvasPoint(page, 'goal');
  const gpx = await canvasPoint(page, 'goal-px');
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  const target = [gpx[0] + (centre[0] - goal[0]) * scale, gpx[1] - (centre[1] - goal[1]) * scale];
  const pinkBefore = await countColour(page, [0xe0, 0x11, 0x5f]);
  const [gx, gy] = await toPage(page, gpx);
  const [tx, ty] = await toPage(page, target);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(tx, ty, { steps: 8 });
  await page.mouse.up();
  await page.waitForSelector(`${message}:not([hidden])`);
  assert.match(await page.textContent(message), /obstacle/);
  assert.deepEqual(await canvasPoint(page, 'goal'), goal, 'goal kept');
  assert.equal((await page.locator(world).boundingBox()).y, canvasTop, 'the message did not push the canvas down');
  assert.equal(await page.getAttribute(world, 'data-highlight'), '1', 'the named obstacle is highlighted');
  // Drawn by the next frame (at the frame after it, whatever the machine's load).
  await frames(page);
  const pinkAfter = await countColour(page, [0xe0, 0x11, 0x5f]);
  assert.ok(pinkAfter > pinkBefore + 50, `highlight drawn (${pinkBefore} → ${pinkAfter} pixels)`);
  await shot(page, 'defect-refused-highlight');
  // A successful edit clears the stale error and the highlight.
  const s = await canvasPoint(page, 'start-px');
  await drawRect(page, [s[0] + 10, s[1] + 60], [s[0] + 50, s[1] + 90]);
  assert.equal(await page.isHidden(message), true, 'stale error cleared');
  assert.equal(await page.getAttribute(world, 'data-highlight'), '');
  assert.equal((await page.locator(world).boundingBox()).y, canvasTop);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a one-click wall and a two-point polygon add nothing and say why', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const box = await page.locator(world).boundingBox();
  await page.keyboard.press('w');
  await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.7);
  assert.equal(await obstacles(page), 0, 'no dot wall');
  assert.match(await page.textContent(message), /dragging/);
  await page.keyboard.press('p');
  await page.mouse.click(box.x + box.width * 0.6, box.y + box.height * 0.2);
  await page.mouse.click(box.x + box.width * 0.7, box.y + box.height * 0.25);
  await page.keyboard.press('Enter');
  assert.equal(await obstacles(page), 0);
  assert.match(await page.textContent(message), /at least 3 vertices/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('noise survives a preset switch; sliders hold their defaults; docs show code, not backticks', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  assert.equal(await page.inputValue('[data-testid="preset-d"]'), '3', 'd holds its default of 3');
  assert.equal(await page.locator('[data-testid="preset-d"] + output').textContent(), '3 m', 'with its unit');
  assert.equal(await page.locator('[data-testid="preset-angle"] + output').textContent(), '0°');
  await page.locator('summary', { hasText: 'Sensor noise' }).click();
  const bearing = page.locator('[data-testid="param-bearing_noise"]');
  await bearing.fill('5');
  await bearing.press('Enter');
  await choosePreset(page, 'spirals');
  assert.equal(await bearing.inputValue(), '5', 'bearing noise kept');
  const doc = page.locator('#preset-doc');
  assert.ok(!(await doc.textContent()).includes('`'), 'no literal backticks');
  assert.ok((await doc.locator('code').count()) >= 1, 'code spans');
  assert.deepEqual(errors, []);
  await context.close();
});

/** Number of canvas pixels close to `rgb`. */
function countColour(page, rgb) {
  return page.evaluate((c) => {
    const cv = document.querySelector('[data-testid="world"]');
    const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - c[0]) < 24 && Math.abs(d[i + 1] - c[1]) < 24 && Math.abs(d[i + 2] - c[2]) < 24) n++;
    }
    return n;
  }, rgb);
}

test('a preset slider shows its own unit: m/s is not metres, degrees per second not degrees, a unit before a semicolon counts', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const shown = (name) => page.locator(`[data-testid="preset-${name}"] + output`).textContent();
  await choosePreset(page, 'corridor-walkers');
  assert.match(await shown('speed'), / m\/s$/);
  assert.match(await shown('length'), /\d m$/);
  await choosePreset(page, 'revolving-door');
  assert.match(await shown('rate'), /°\/s$/);
  await choosePreset(page, 'maze');
  assert.match(await shown('thickness'), /\d m$/, 'wall thickness (m); at most …');
  await choosePreset(page, 'kidnap');
  assert.match(await shown('time'), /\d s$/);
  assert.deepEqual(errors, []);
  await context.close();
});
