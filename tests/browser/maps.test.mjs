// Occupancy maps dropped on the demo's canvas (www/maps.js): a MovingAI
// .map runs to reached, a .scen offers its problems, a ROS .yaml with its
// image loads, the example menu opens a map, and a bad map is refused with the world kept.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { setup, openPage, demoReady, shot, fullSpeed, runToEnd } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const maps = new URL('../../examples/maps/', import.meta.url);
const file = (name) => ({ name, bytes: [...readFileSync(new URL(name, maps))] });

/** Drops `files` ({name, bytes}) on the canvas, as a user's drag and drop does. */
async function drop(page, files) {
  await page.evaluate((list) => {
    const dt = new DataTransfer();
    for (const f of list) dt.items.add(new File([new Uint8Array(f.bytes)], f.name));
    document.getElementById('canvas-wrap').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, files);
}

const message = (page) => page.locator('[data-testid="message"]').textContent();

test('a dropped .map is drawn and µNav runs it to reached', async () => {
  const { page, context, errors } = await openPage(env);
  // The map importers live in the second module, fetched on the first import only.
  const fetched = [];
  page.on('request', (r) => fetched.push(new URL(r.url()).pathname.split('/').pop()));
  await demoReady(page);
  assert.ok(fetched.includes('munav_bg.wasm'), 'the core module loads at start');
  assert.ok(!fetched.includes('munav_maps_bg.wasm'), 'the maps module is not loaded at start');
  await drop(page, [file('rooms.map')]);
  await page.waitForFunction(() => /Loaded rooms\.map/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await message(page), /44 × 32 cells of 1 m/);
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '1');
  assert.equal(fetched.filter((f) => f === 'munav_maps_bg.wasm').length, 1, 'the maps module is loaded on the first import, once');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached', out.text);
  await shot(page, 'maps-rooms-reached');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a dropped .map with its .scen offers the problems; ROS yaml + pgm loads', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await drop(page, [file('office.map'), file('office.scen')]);
  const pick = page.locator('[data-testid="scen-pick"]');
  await pick.waitFor({ state: 'visible' });
  assert.equal(await pick.locator('option').count(), 24);
  await page.waitForFunction(() => /problem 0 of office\.scen/.test(document.querySelector('[data-testid="message"]').textContent));
  const goal0 = await page.getAttribute(world, 'data-goal');
  await pick.selectOption('5');
  await page.waitForFunction(() => /problem 5 of office\.scen/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.notEqual(await page.getAttribute(world, 'data-goal'), goal0, 'problem 5 has its own goal');
  await shot(page, 'maps-office-scen');

  await drop(page, [file('maze.yaml'), file('maze.pgm')]);
  await page.waitForFunction(() => /Loaded maze\.yaml/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await message(page), /31 × 31 cells of 0\.5 m/);

  // The "open example map" menu.
  await page.selectOption('[data-testid="map-example"]', { label: 'rooms (.png picture)' });
  await page.waitForFunction(() => /Loaded rooms\.png/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a bad map is refused with a one-line message and the world is kept', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const goal = await page.getAttribute(world, 'data-goal');
  const count = await page.getAttribute(world, 'data-obstacles');
  const bad = [
    ['wide.map', 'type octile\nheight 1\nwidth 3\nmap\n....\n', /expected 3 \(width\)/],
    ['huge.map', 'type octile\nheight 100000\nwidth 100000\nmap\n', /too large/],
    ['lonely.yaml', 'image: gone.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n', /was not supplied/],
  ];
  for (const [name, text, expected] of bad) {
    await drop(page, [{ name, bytes: [...Buffer.from(text)] }]);
    await page.waitForFunction((n) => document.querySelector('[data-testid="message"]').textContent.includes(n), name);
    const m = await message(page);
    assert.match(m, expected);
    assert.match(m, /current world is kept/);
    assert.equal(await page.getAttribute(world, 'data-goal'), goal, `${name}: goal kept`);
    assert.equal(await page.getAttribute(world, 'data-obstacles'), count, `${name}: obstacles kept`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('when the maps module cannot be fetched, the map is refused, the world kept, and the next drop loads it', async () => {
  const { page, context } = await openPage(env);
  let refuse = true;
  await context.route('**/pkg/munav_maps_bg.wasm', (route) => (refuse ? route.fulfill({ status: 404, body: 'gone' }) : route.continue()));
  await demoReady(page);
  const goal = await page.getAttribute(world, 'data-goal');
  await drop(page, [file('rooms.map')]);
  await page.waitForFunction(() => /Refused rooms\.map/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await message(page), /current world is kept/);
  assert.equal(await page.getAttribute(world, 'data-goal'), goal, 'goal kept');
  refuse = false;
  await drop(page, [file('rooms.map')]);
  await page.waitForFunction(() => /Loaded rooms\.map/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '1');
  await context.close();
});
