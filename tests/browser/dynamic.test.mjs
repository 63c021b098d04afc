// Browser tests of dynamic worlds on the page (issue 14, www/dynamic.js) in
// headless Chromium with real pointer events: moving obstacles animated
// (their drawn position, on the canvas's pixels, changes between frames),
// an obstacle dragged during the run and the robot Shift-dragged, the run
// going on to `reached` without a restart; the motion panel's validation;
// the events list; the dynamic presets.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, demoReady, shot, canvasPoint, choosePreset, fullSpeed, runToEnd, frames, clearWay } from './harness.mjs';
import { SCENE } from './dynamic-scene.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const status = '[data-testid="status"]';

async function load(page, scenario = SCENE) {
  await page.setInputFiles('[data-testid="load"]', {
    name: 'dynamic.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scenario)),
  });
  await page.waitForFunction(() => document.querySelector('[data-testid="world"]').dataset.obstacles === '3');
}

/** World (m) → page pixels, from the canvas's published start marker and scale. */
async function worldToPage(page) {
  const s = await canvasPoint(page, 'start');
  const spx = await canvasPoint(page, 'start-px');
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  const box = await page.locator(world).boundingBox();
  return (p) => [box.x + spx[0] + (p[0] - s[0]) * scale, box.y + spx[1] - (p[1] - s[1]) * scale];
}

/** The drawn dynamic obstacles: index → canvas px of its box centre (`data-dynamic`). */
function dynamicPositions(text) {
  const out = new Map();
  for (const part of String(text ?? '').split(';').filter(Boolean)) {
    const [i, xy] = part.split(':');
    out.set(Number(i), xy.split(',').map(Number));
  }
  return out;
}

/** In one go (one frame): obstacle `i`'s drawn centre and the canvas's colour at `probe` (canvas px, or its centre). */
function sample(page, i, probe = null) {
  return page.evaluate(([index, at]) => {
    const c = document.querySelector('[data-testid="world"]');
    const part = (c.dataset.dynamic ?? '').split(';').find((p) => p.startsWith(`${index}:`));
    const centre = part ? part.split(':')[1].split(',').map(Number) : null;
    const q = at ?? centre;
    const dpr = c.width / c.getBoundingClientRect().width;
    const px = q ? Array.from(c.getContext('2d').getImageData(Math.round(q[0] * dpr), Math.round(q[1] * dpr), 1, 1).data) : null;
    return { centre, px, time: Number(c.dataset.worldTime) };
  }, [i, probe]);
}

/** The moving obstacles' fill colour (dynamic.js COLORS.moving, #6b5b95). */
const MOVING = [107, 91, 149];
const isMoving = (px) => px && Math.abs(px[0] - MOVING[0]) <= 3 && Math.abs(px[1] - MOVING[1]) <= 3 && Math.abs(px[2] - MOVING[2]) <= 3;

test('a moving obstacle is drawn where it is now: its position and its pixels change between frames', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await load(page);
  // Its motion's path is drawn and it sits at its place at t = 0 before the run.
  const before = await sample(page, 0);
  assert.ok(before.centre, 'obstacle 0 is drawn as a dynamic obstacle');
  assert.ok(isMoving(before.px), `its centre is painted in the moving colour (got ${before.px})`);
  // 20 steps/s of 0.05 s: the disc walks 0.5 m per second of page time (its loop takes 14 s, so it
  // cannot be back at its old place by the next probe); wait until it moved more than its radius.
  await page.locator('[data-testid="speed"]').fill('13');
  await page.click('[data-testid="run"]');
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  await page.waitForFunction(([y0, r]) => {
    const part = (document.querySelector('[data-testid="world"]').dataset.dynamic ?? '').split(';').find((p) => p.startsWith('0:'));
    return part && Math.abs(Number(part.split(':')[1].split(',')[1]) - y0) > r;
  }, [before.centre[1], 1.5 * 0.45 * scale]);
  const later = await sample(page, 0);
  const old = await sample(page, 0, before.centre);
  assert.ok(later.time > before.time, 'the world clock advanced');
  assert.ok(later.centre[1] < before.centre[1], 'it walks up its loop (screen y decreases)');
  assert.ok(Math.abs(later.centre[0] - before.centre[0]) < 1, 'along its vertical path');
  assert.ok(isMoving(later.px), 'its new place is painted');
  assert.ok(!isMoving(old.px), `its old place is no longer painted (got ${old.px})`);
  await shot(page, 'dynamic-animated');
  assert.deepEqual(errors, []);
  await context.close();
});

test('drag an obstacle during the run and Shift-drag the robot: the run goes on (no restart) and reaches', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await load(page);
  await page.locator('[data-testid="speed"]').fill('17'); // 50 steps/s
  const toPage = await worldToPage(page);
  assert.equal(await page.getAttribute(world, 'data-edit-mode'), 'reset');
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 20);
  assert.equal(await page.getAttribute(world, 'data-edit-mode'), 'live');
  assert.match(await page.textContent('[data-testid="edit-mode"]'), /Live world/);
  // From here on 1 step/s: each command of this test may take seconds on a loaded machine, and at
  // 50 steps/s the run (628 steps) reached the goal before the Shift-drag below (load 47). (A live
  // drag steps as fast as it can while the button is down, app.js `frame`: the box's drag is short.)
  await page.locator('[data-testid="speed"]').fill('0');

  // Drag the still box (obstacle 1) 1 m to the right, with real pointer events, while the run plays.
  const from = toPage([3.85, 4.4]);
  await page.mouse.move(from[0], from[1]);
  const stepsBefore = Number(await page.getAttribute(status, 'data-steps'));
  await page.mouse.down();
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  await page.mouse.move(from[0] + scale, from[1], { steps: 10 });
  await page.mouse.up();
  const moved = dynamicPositions(await page.getAttribute(world, 'data-dynamic')).get(1);
  assert.ok(moved, 'the dragged box is drawn from the running world');
  const wantX = (await page.locator(world).boundingBox()).x;
  assert.ok(Math.abs(moved[0] + wantX - (from[0] + scale)) < 3, `the box followed the pointer (${moved[0] + wantX} vs ${from[0] + scale})`);
  const stepsAfter = Number(await page.getAttribute(status, 'data-steps'));
  assert.ok(stepsAfter >= stepsBefore, `no restart: steps ${stepsBefore} → ${stepsAfter}`);
  assert.equal(await page.getAttribute(status, 'data-phase'), 'running');
  assert.equal(await page.isDisabled('[data-testid="undo"]'), false, 'the live drag is one undo step');
  await shot(page, 'dynamic-dragged');

  // Shift-drag the robot 1 m (it is carried, swept, and carries on from there). The run is at 1 step/s,
  // so the robot is still under the pointer when the button goes down. Where the robot is by
  // now depends on the machine's load (it may be on top of the dragged box), so the push goes the first
  // way (down, up, right, left, then the diagonals) whose metre is clear of the walls, the dragged box
  // and the moving disc and bar where they are now, with room (at 1 step/s they move a few cm a
  // second; a push into one stops there, which is right but not what this test checks).
  // (Stepped on the page's thread: a frame after the drag's last, the robot is shown where it is.)
  await frames(page);
  const robot = await canvasPoint(page, 'robot');
  const startM = await canvasPoint(page, 'start');
  const startPx = await canvasPoint(page, 'start-px');
  const now = dynamicPositions(await page.getAttribute(world, 'data-dynamic'));
  const worldOf = ([px, py]) => [startM[0] + (px - startPx[0]) / scale, startM[1] - (py - startPx[1]) / scale];
  const around = (i, hw, hh) => {
    const [cx, cy] = worldOf(now.get(i));
    return [cx - hw, cy - hh, cx + hw, cy + hh];
  };
  const blocks = [
    [4.5, 3.6, 5.2, 5.2], // the still box, dragged 1 m to the right
    around(0, 0.6, 0.6), // the walking disc (radius 0.45)
    around(2, 0.65, 0.3), // the oscillating bar (1 × 0.3 m)
  ];
  const q = Math.SQRT1_2;
  // (margin: the robot's radius 0.1 m and room; a way away from a block the robot is beside now is clear of it.)
  const dir = clearWay(robot, [[0, -1], [0, 1], [1, 0], [-1, 0], [q, -q], [-q, -q], [q, q], [-q, q]], 1, { boxes: blocks, arena: [0, 0, 12, 6], margin: 0.25 });
  assert.ok(dir, `a clear metre around the robot at ${robot}`);
  const at = toPage(robot);
  await page.keyboard.down('Shift');
  await page.mouse.move(at[0], at[1]);
  await page.mouse.down();
  await page.mouse.move(at[0] + dir[0] * scale, at[1] - dir[1] * scale, { steps: 8 });
  // The robot's published position (data-robot) is that of the last frame drawn: on a loaded machine
  // (software rendering, frames of hundreds of ms) none may have been drawn since the pointer's last
  // move. Wait for the frame that shows the push (at most a few seconds), then read it.
  const along = ([x, y]) => (x - robot[0]) * dir[0] + (y - robot[1]) * dir[1];
  await page
    .waitForFunction(([r, d]) => {
      const [x, y] = document.querySelector('[data-testid="world"]').dataset.robot.split(',').map(Number);
      return (x - r[0]) * d[0] + (y - r[1]) * d[1] > 0.6;
    }, [robot, dir], { timeout: 10000 })
    .catch(() => {});
  const held = await canvasPoint(page, 'robot');
  await shot(page, 'dynamic-pushed');
  await page.mouse.up();
  await page.keyboard.up('Shift');
  assert.ok(along(held) > 0.6, `the robot was pushed by ${dir} m (${robot} → ${held})`);
  const stepsPushed = Number(await page.getAttribute(status, 'data-steps'));
  assert.ok(stepsPushed >= stepsAfter, 'the push did not restart the run');

  await fullSpeed(page);
  await page.waitForSelector(`${status}[data-phase="finished"]`, { timeout: 90000 });
  assert.equal(await page.getAttribute(status, 'data-status'), 'reached', await page.textContent(status));
  assert.ok(Number(await page.getAttribute(status, 'data-steps')) > stepsPushed);
  assert.match(await page.textContent(status), /contacts: \d+ by the robot, \d+ by moving obstacles/);
  // The page's world kept the drag (the box 1 m to the right).
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="save"]')]);
  const saved = JSON.parse(await (await import('node:fs/promises')).readFile(await dl.path(), 'utf8'));
  assert.ok(Math.abs(saved.obstacles[1].min[0] - 4.5) < 0.05, `saved box min x ${saved.obstacles[1].min[0]}`);
  // The SVG export draws the world as it is now (the walker where it is drawn) and the motions' paths.
  const walkerPx = dynamicPositions(await page.getAttribute(world, 'data-dynamic')).get(0);
  const s0 = await canvasPoint(page, 'start');
  const s0px = await canvasPoint(page, 'start-px');
  const walkerY = s0[1] - (walkerPx[1] - s0px[1]) / scale;
  const [svgDl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="svg"]')]);
  const svg = await (await import('node:fs/promises')).readFile(await svgDl.path(), 'utf8');
  assert.equal((svg.match(/<g class="motion-paths"[^]*?<\/g>/)?.[0].match(/<polyline /g) ?? []).length, 2, 'the walker\'s and the bar\'s paths');
  const cy = Number(/<circle cx="[^"]+" cy="([^"]+)"/.exec(svg)[1]);
  // SVG: 40 px per metre below a margin of 8 px from the top of the 6 m arena.
  assert.ok(Math.abs(cy - ((6 - walkerY) * 40 + 8)) < 1.5, `walker in the SVG at cy ${cy}, drawn at y ${walkerY} m`);
  await shot(page, 'dynamic-reached');
  assert.deepEqual(errors, []);
  await context.close();
});

test('replay shows the obstacles where they were at the scrubbed step, events included', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  // SCENE, and a disc that an event adds at 3 s and one that another removes (the still box) at 5 s.
  const scene = structuredClone(SCENE);
  scene.events.push(
    { when: { time: 3 }, do: { type: 'add_obstacle', obstacle: { type: 'circle', center: [2, 5.2], radius: 0.3 } } },
    { when: { time: 5 }, do: { type: 'remove_obstacle', index: 1 } },
  );
  await load(page, scene);
  await fullSpeed(page);
  const end = await runToEnd(page);
  assert.equal(end.status, 'reached');
  const toPage = await worldToPage(page);
  const box = await page.locator(world).boundingBox();
  const tl = page.locator('[data-testid="timeline"]');
  await tl.scrollIntoViewIfNeeded();
  const bar = await tl.boundingBox();
  const y = bar.y + bar.height / 2;
  const thumbAt = (f) => bar.x + 8 + f * (bar.width - 16);
  // The walker's loop: [6, 1.2] → [6, 4.8] and back at 0.5 m/s (7.2 m per lap).
  const walkerY = (t) => {
    const s = (0.5 * t) % 7.2;
    return 1.2 + (s <= 3.6 ? s : 7.2 - s);
  };
  const seen = [];
  let from = 1;
  for (const f of [0.06, 0.7]) {
    // Drag the thumb with real pointer events.
    await page.mouse.move(thumbAt(from), y);
    await page.mouse.down();
    await page.mouse.move(thumbAt(f), y, { steps: 8 });
    await page.mouse.up();
    from = f;
    await page.waitForFunction(() => /replay/.test(document.querySelector('[data-testid="timeline-label"]').textContent));
    // The label is written at once, the world drawn at the next frame (on a loaded machine, maybe hundreds
    // of ms later): wait for the frame that draws the world at the label's time (at most 10 s).
    const shown = () => page.evaluate(() => ({
      label: Number(/t = ([\d.]+) s/.exec(document.querySelector('[data-testid="timeline-label"]').textContent)?.[1]),
      drawn: Number(document.querySelector('[data-testid="world"]').dataset.worldTime),
    }));
    await page
      .waitForFunction(() => {
        const label = Number(/t = ([\d.]+) s/.exec(document.querySelector('[data-testid="timeline-label"]').textContent)?.[1]);
        return Number(document.querySelector('[data-testid="world"]').dataset.worldTime) === label;
      }, null, { timeout: 10000 })
      .catch(() => {});
    const { label: t, drawn: drawnAt } = await shown();
    assert.equal(drawnAt, t, 'the drawn world is at the shown time');
    const drawn = dynamicPositions(await page.getAttribute(world, 'data-dynamic'));
    const want = toPage([6, walkerY(t)]);
    const got = drawn.get(0);
    assert.ok(got, 'the walker is drawn');
    assert.ok(Math.abs(got[0] + box.x - want[0]) < 1.5 && Math.abs(got[1] + box.y - want[1]) < 1.5,
      `at t = ${t} s the walker is drawn at ${got} (canvas px), its motion puts it at ${[want[0] - box.x, want[1] - box.y]}`);
    // Painted in full, not faded: in the moving colour somewhere inside its disc (the robot's
    // trail, drawn over the world, may cross its centre).
    const scale = Number(await page.getAttribute(world, 'data-scale'));
    const r = 0.45 * scale * 0.6;
    const probes = [[0, 0], [r, 0], [-r, 0], [0, r], [0, -r], [r, r], [-r, -r], [r, -r], [-r, r]]
      .map(([dx, dy]) => [got[0] + dx / Math.SQRT2 ** (dx && dy ? 1 : 0), got[1] + dy / Math.SQRT2 ** (dx && dy ? 1 : 0)]);
    const pxs = [];
    for (const q of probes) pxs.push((await sample(page, 0, q)).px);
    assert.ok(pxs.some(isMoving), `the walker is painted at its place then (got ${pxs.map((c) => c.join(',')).join(' / ')})`);
    // The events: the disc is there from 3 s on, the box until 5 s.
    assert.equal(drawn.has(3), t >= 3, `added disc drawn at t = ${t}: ${drawn.has(3)}`);
    assert.equal(drawn.has(1), t < 5, `removed box drawn at t = ${t}: ${drawn.has(1)}`);
    seen.push({ t, y: got[1] });
  }
  assert.ok(seen[0].t < 3 && seen[1].t > 5, `scrubbed before and after the events (${seen.map((s) => s.t)})`);
  assert.ok(Math.abs(seen[0].y - seen[1].y) > 5, 'the walker was elsewhere at the two instants');
  await shot(page, 'dynamic-replay');
  assert.deepEqual(errors, []);
  await context.close();
});

test('motion panel: a refused motion names its field and keeps what was typed; a valid one applies; events are listed', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await load(page);
  const events = await page.locator('[data-testid="events"] li').allTextContents();
  assert.equal(events.length, 2);
  assert.match(events[0], /t = 6 s → push the robot by \(0, 0\.4\) m/);
  assert.match(events[1], /robot enters \(9\.8, 2\)–\(10\.5, 4\) → move the goal to \(11, 4\.5\)/);
  const toPage = await worldToPage(page);
  await page.mouse.click(...toPage([6, 1.2]));
  assert.equal(await page.isHidden('[data-testid="obstacle-panel"]'), false);
  assert.equal(await page.inputValue('[data-testid="motion-type"]'), 'waypoints');
  assert.equal(await page.inputValue('[data-testid="motion-points"]'), '6, 1.2; 6, 4.8');
  // The core's refusal, one line naming the field; the typed value stays, the world does not change.
  await page.fill('[data-testid="motion-speed"]', '-2');
  await page.press('[data-testid="motion-speed"]', 'Enter');
  assert.match(await page.textContent('[data-testid="motion-error"]'), /^obstacles\[0\]\.motion\.speed: /);
  assert.equal(await page.inputValue('[data-testid="motion-speed"]'), '-2');
  // The page's own parse error, named the same way.
  await page.fill('[data-testid="motion-points"]', '6, 1.2; 6');
  await page.press('[data-testid="motion-points"]', 'Tab');
  assert.match(await page.textContent('[data-testid="motion-error"]'), /^obstacles\[0\]\.motion\.points: /);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="save"]')]);
  const saved = JSON.parse(await (await import('node:fs/promises')).readFile(await dl.path(), 'utf8'));
  assert.deepEqual(saved.obstacles[0].motion, SCENE.obstacles[0].motion, 'nothing changed on refusal');
  // Fixed: applied (validated), the error gone.
  await page.fill('[data-testid="motion-points"]', '6, 1.2; 6, 4.8; 7.5, 3');
  await page.fill('[data-testid="motion-speed"]', '0.8');
  await page.press('[data-testid="motion-speed"]', 'Tab');
  assert.equal(await page.isHidden('[data-testid="motion-error"]'), true);
  // Another type while the run plays: applied live, the run goes on. (At 50 steps/s: at the default
  // 200 the run, 628 steps, ends in about 3 s, which a loaded machine's next commands may take.)
  await page.locator('[data-testid="speed"]').fill('17');
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="status"]').dataset.steps) > 10);
  await page.selectOption('[data-testid="motion-type"]', 'rotate');
  assert.equal(await page.getAttribute(status, 'data-phase'), 'running');
  assert.ok(Number(await page.getAttribute(status, 'data-steps')) > 10, 'no restart');
  assert.equal(await page.inputValue('[data-testid="motion-center"]'), '6, 1.2');
  await page.fill('[data-testid="motion-rate"]', '0');
  await page.press('[data-testid="motion-rate"]', 'Enter');
  assert.match(await page.textContent('[data-testid="motion-error"]'), /^obstacles\[0\]\.motion\.rate: /);
  await page.waitForFunction(() => document.querySelector('[data-testid="events"] li')?.textContent.includes('✓'));
  await shot(page, 'dynamic-panel');
  assert.deepEqual(errors, []);
  await context.close();
});

test('<munav-sim> plays a world with moving obstacles: drawn where they are now, contacts on its data attributes', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate((scene) => {
    const el = document.createElement('munav-sim');
    el.id = 'dyn';
    el.setAttribute('src', `data:application/json,${encodeURIComponent(JSON.stringify(scene))}`);
    el.setAttribute('autoplay', '');
    // 20 steps/s: the walker's loop takes 14 s of page time, so it is not back at its old place by the next probe.
    el.setAttribute('speed', '20');
    document.body.prepend(el);
  }, SCENE);
  await page.waitForFunction(() => document.getElementById('dyn').dataset.phase === 'running', null, { timeout: 30000 });
  // The walker's drawn place and the element's canvas pixel there, in one go.
  const probe = (at) => page.evaluate((q) => {
    const el = document.getElementById('dyn');
    const ob = new Map(el.dynamic.last.now).get(0);
    const centre = el.renderer.toScreen(ob.center);
    const c = el.shadowRoot.querySelector('canvas.world');
    const dpr = c.width / c.getBoundingClientRect().width;
    const p = q ?? centre;
    return { centre, px: Array.from(c.getContext('2d').getImageData(Math.round(p[0] * dpr), Math.round(p[1] * dpr), 1, 1).data) };
  }, at);
  const first = await probe(null);
  await page.waitForFunction((y0) => {
    const el = document.getElementById('dyn');
    // Farther than 1.5 radii (0.45 m) on screen: its old centre is clear of it.
    return Math.abs(el.renderer.toScreen(new Map(el.dynamic.last.now).get(0).center)[1] - y0) > 1.5 * 0.45 * el.renderer.view.scale;
  }, first.centre[1]);
  const later = await probe(null);
  const old = await probe(first.centre);
  assert.ok(isMoving(later.px), `the walker is painted where it is now (got ${later.px})`);
  assert.ok(!isMoving(old.px), `and no longer where it was (got ${old.px})`);
  await page.evaluate(() => document.getElementById('dyn').setAttribute('speed', 'max'));
  await page.waitForFunction(() => document.getElementById('dyn').dataset.phase === 'finished', null, { timeout: 90000 });
  const el = page.locator('#dyn');
  assert.equal(await el.getAttribute('data-status'), 'reached');
  assert.match(await el.getAttribute('data-contacts'), /^\d+$/);
  assert.match(await el.getAttribute('data-obstacle-contacts'), /^\d+$/);
  await el.screenshot({ path: `${(await import('./harness.mjs')).ARTIFACTS}/dynamic-embed.png` });
  assert.deepEqual(errors, []);
  await context.close();
});

test('the dynamic presets are in the list and play: µNav reaches with no robot-caused contact', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const names = await page.$$eval('[data-testid="preset"] option', (os) => os.map((o) => o.value));
  for (const name of ['corridor-walkers', 'revolving-door', 'kidnap']) {
    assert.ok(names.includes(name), `preset ${name} is listed (${names.join(', ')})`);
    await choosePreset(page, name);
    await fullSpeed(page);
    const out = await runToEnd(page);
    assert.equal(out.status, 'reached', `${name}: ${out.text}`);
    assert.equal(await page.getAttribute(status, 'data-contacts'), '0', `${name}: no robot-caused contact (${out.text})`);
    assert.match(out.text, /contacts: 0 by the robot, \d+ by moving obstacles/, 'a dynamic world always names its contacts');
    // Something in it changes during the run: obstacles drawn per frame, or events listed.
    const dynamic = await page.getAttribute(world, 'data-dynamic');
    const events = await page.locator('[data-testid="events"] li').count();
    assert.ok(dynamic || events > 0, `${name} is dynamic (data-dynamic "${dynamic}", ${events} events)`);
    await shot(page, `dynamic-preset-${name}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});
