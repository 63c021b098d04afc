// Browser test of the bug family's own state drawn in the world view
// (www/bugstate.js, issue 17): TangentBug's subgoals and discontinuity
// points (crosses), drawn in the run's
// colour with the "hit & leave points" overlay and gone without it, and per
// run in compare mode. Driven with real pointer events.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, demoReady, choosePreset, fullSpeed, runToEnd, shot, workerDrained, frames } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const overlay = '[data-overlay="hitleave"]';

/** The world canvas's pixels (RGBA, device pixels). */
function pixels(page) {
  return page.$eval(world, (c) => Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data));
}

/** "#rrggbb" or "rgb(r, g, b)" → [r, g, b]. */
function rgb(colour) {
  const hex = /^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i.exec(colour);
  if (hex) return hex.slice(1).map((h) => parseInt(h, 16));
  return (colour.match(/\d+/g) ?? []).slice(0, 3).map(Number);
}

test('TangentBug: its subgoals are drawn in its colour with the hit & leave overlay, and only with it', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="algorithm"]');
  await page.selectOption('[data-testid="algorithm"]', 'tangent-bug');
  await page.keyboard.press('Escape');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached', out.text);
  await page.waitForFunction((w) => /tangent-bug:[^;]*subgoals/.test(document.querySelector(w).dataset.bugState ?? ''), world);
  await shot(page, 'bugstate-tangent-bug');
  const on = await pixels(page);

  // Untick the overlay with the pointer: the marks go, the rest stays.
  await page.click(overlay);
  await page.waitForFunction((w) => document.querySelector(w).dataset.bugState === '', world);
  const off = await pixels(page);
  assert.equal(on.length, off.length);
  const colour = rgb(await page.evaluate(async () => (await import('./runner.js')).RUN_COLORS['tangent-bug']));
  assert.equal(colour.length, 3, 'the run has a colour');
  let changed = 0;
  let inColour = 0;
  for (let i = 0; i < on.length; i += 4) {
    if (on[i] !== off[i] || on[i + 1] !== off[i + 1] || on[i + 2] !== off[i + 2]) {
      changed++;
      if (Math.abs(on[i] - colour[0]) + Math.abs(on[i + 1] - colour[1]) + Math.abs(on[i + 2] - colour[2]) < 60) inColour++;
    }
  }
  assert.ok(changed > 100, `the overlay changes ${changed} pixels`);
  assert.ok(inColour > 30, `${inColour} of them in the run's colour ${colour}`);
  await page.click(overlay);
  await page.waitForFunction((w) => /tangent-bug:/.test(document.querySelector(w).dataset.bugState ?? ''), world);

  // Compare mode: each bug run's state, in its own colour.
  await page.click('[data-testid="compare"]');
  await page.click('[data-testid="compare-tangent-bug"]');
  await page.click('[data-testid="compare-bug1"]');
  await fullSpeed(page);
  await runToEnd(page);
  await page.waitForFunction((w) => /tangent-bug:[^;]*subgoals/.test(document.querySelector(w).dataset.bugState ?? ''), world);
  await shot(page, 'bugstate-compare');
  assert.deepEqual(errors, []);
  await context.close();
});

test('Bug1 mid-run: its hit point H and closest point Q are drawn', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="algorithm"]');
  await page.selectOption('[data-testid="algorithm"]', 'bug1');
  await page.keyboard.press('Escape');
  await page.click('[data-testid="run"]');
  // While it goes round its first obstacle, H and Q are known.
  await page.waitForFunction((w) => /bug1:[^;]*hit\+best/.test(document.querySelector(w).dataset.bugState ?? ''), world, { timeout: 30000 });
  await shot(page, 'bugstate-bug1');
  assert.deepEqual(errors, []);
  await context.close();
});

test('TangentBug mid-run: the ends of the visible boundary it sees are drawn as crosses in its colour', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.click('[data-testid="algorithm"]');
  await page.selectOption('[data-testid="algorithm"]', 'tangent-bug');
  await page.keyboard.press('Escape');
  // Run until the scan shows a discontinuity, then pause (with the pointer). At 50 steps/s: each
  // command of this test may take seconds on a loaded machine, and the run must not end meanwhile.
  await page.locator('[data-testid="speed"]').fill('17');
  await page.click('[data-testid="run"]');
  const seen = (w) => /tangent-bug:[^;]*discontinuities/.test(document.querySelector(w).dataset.bugState ?? '');
  await page.waitForFunction(seen, world, { timeout: 30000 });
  await page.click('[data-testid="pause"]');
  await workerDrained(page);
  // Then a step at a time, so the frame drawn is the paused one (once the worker's updates are in and a
  // frame has drawn the step, what is read below is one frame's), until the scan shows a discontinuity
  // again: the steps run between the sight and the pause may have lost it.
  const steps = () => page.evaluate(() => Number(document.querySelector('[data-testid="status"]').dataset.steps));
  for (let k = 0; k === 0 || (k < 200 && !(await page.evaluate(seen, world))); k++) {
    const paused = await steps();
    await page.click('[data-testid="step"]');
    await page.waitForFunction((n) => Number(document.querySelector('[data-testid="status"]').dataset.steps) === n + 1, paused);
    await workerDrained(page);
    await frames(page);
  }
  assert.match(await page.$eval(world, (c) => c.dataset.bugState), /tangent-bug:[^;]*discontinuities/);
  await shot(page, 'bugstate-tangent-discontinuities');
  const at = JSON.parse(await page.$eval(world, (c) => c.dataset.discontinuities));
  assert.ok(at.length >= 1 && at.length <= 6, `${at.length} crosses`);
  const { width, dpr } = await page.$eval(world, (c) => ({ width: c.width, dpr: c.width / c.clientWidth }));
  const colour = rgb(await page.evaluate(async () => (await import('./runner.js')).RUN_COLORS['tangent-bug']));
  const near = (px, [x, y]) => {
    // Any pixel of the run's colour within the cross's 3×3 core.
    for (let dy = -1; dy <= 1; dy++)
      for (let dx = -1; dx <= 1; dx++) {
        const k = 4 * (Math.round((y + dy) * dpr) * width + Math.round((x + dx) * dpr));
        if (Math.abs(px[k] - colour[0]) + Math.abs(px[k + 1] - colour[1]) + Math.abs(px[k + 2] - colour[2]) < 60) return true;
      }
    return false;
  };
  const on = await pixels(page);
  const coloured = at.filter((p) => near(on, p)).length;
  assert.ok(coloured * 2 >= at.length, `${coloured} of ${at.length} crosses in the run's colour ${colour}`);
  // Without the overlay they go.
  await page.click(overlay);
  await page.waitForFunction((w) => document.querySelector(w).dataset.discontinuities === '[]', world);
  const off = await pixels(page);
  assert.ok(at.filter((p) => near(off, p)).length < coloured, 'the crosses go with the overlay');
  assert.deepEqual(errors, []);
  await context.close();
});
