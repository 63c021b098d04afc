// The U = UL line of a playing run is stroked in its own worker
// (www/contour-worker.js, render.js `useContourWorker`): the page blends what
// comes back with the same pixels as its own stroke; a paused run, a new view
// are stroked on the page's thread at once, as without the worker, and a
// level stroked there before for the same view is shown again without a stroke.
// A large map's line is traced (marching squares) and stroked in the worker.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, demoReady, choosePreset, shot, workerDrained } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

/**
 * The shown contour against a stroke of the same segments on the page's
 * thread: {from: 'worker' | 'page' | 'still', same (pixels equal), ink (pixels drawn), current (the newest level is shown)}.
 */
function shownContour(page) {
  return page.evaluate(async () => {
    const { strokeContour } = await import('./geometry.js');
    const r = window.munavBench.renderer;
    const src = r.contourImage ?? r.contourLayer;
    const w = r.contourLayer.width;
    const h = r.contourLayer.height;
    const pixels = (draw) => {
      const c = document.createElement('canvas');
      c.width = w;
      c.height = h;
      draw(c.getContext('2d'));
      return c.getContext('2d').getImageData(0, 0, w, h).data;
    };
    const shown = pixels((ctx) => ctx.drawImage(src, 0, 0));
    const own = pixels((ctx) => strokeContour(ctx, r.contourPoints(), r.dpr));
    let ink = 0;
    let same = shown.length === own.length;
    for (let i = 0; same && i < own.length; i++) {
      if (shown[i] !== own[i]) same = false;
      if (i % 4 === 3 && own[i]) ink += 1;
    }
    return { from: r.contourFrom, same, ink, current: r.contourDrawn === r.contourCache };
  });
}

test('a playing run\'s U = UL line comes from the contour worker, with the page\'s own pixels', async () => {
  const { page, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'maze');
  // A speed at which the level keeps moving for a while (the heat map is on by default).
  await page.locator('[data-testid="speed"]').fill('30');
  await page.click('[data-testid="run"]');
  await page.waitForFunction(() => window.munavBench.renderer.contourImage != null, null, { timeout: 60000 });
  const phase = await page.getAttribute('[data-testid="status"]', 'data-phase');
  if (phase === 'running') await page.click('[data-testid="run"]');
  await page.waitForSelector('[data-testid="status"]:is([data-phase="paused"], [data-phase="finished"])');
  // (The worker's last update, which may move the level, in first.)
  await workerDrained(page);
  // Paused (or ended): the newest level is shown (from the worker if it had come back, else stroked here at once).
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const paused = await shownContour(page);
  assert.ok(paused.current, 'paused: the line of the current level');
  assert.ok(paused.same, `paused: the line shown (${paused.from}) has the page's pixels`);
  assert.ok(paused.ink > 100, `the line is drawn (${paused.ink} px)`);
  // The worker's own result, compared while it is the one shown.
  const fromWorker = await page.evaluate(() => {
    const r = window.munavBench.renderer;
    return new Promise((done) => {
      // A level the page has not drawn yet, as a playing run would ask for it.
      r.contourCache = { ...r.contourCache, seq: r.contourCache.seq + 1 };
      r.postContour();
      const wait = () => (r.contourDrawn === r.contourCache ? done(true) : setTimeout(wait, 20));
      wait();
    });
  });
  assert.ok(fromWorker);
  const worker = await shownContour(page);
  assert.equal(worker.from, 'worker');
  assert.ok(worker.same, "the worker's line has the page's pixels");
  // A new view (the wheel zooms): stroked on the page's thread in the same frame.
  const box = await page.locator('[data-testid="world"]').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const zoomed = await shownContour(page);
  assert.equal(zoomed.from, 'page');
  assert.ok(zoomed.current && zoomed.same);
  await shot(page, 'contour-worker-paused-zoomed');
  assert.deepEqual(errors, []);
});

test('the contour worker rests after each line: a playing run\'s next level waits for it, then it gets the newest', async () => {
  const { page, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'maze');
  // The line of the paused run, stroked on the page's thread (the heat map is on by default).
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const r = await page.evaluate(async () => {
    const r = window.munavBench.renderer;
    const cw = r.contourWorker;
    const out = { drawn: r.contourDrawn === r.contourCache };
    // One line through the worker, as a playing run sends it: afterwards it rests twice as long as the line took.
    const posted = performance.now();
    r.contourCache = { ...r.contourCache, seq: r.contourCache.seq + 1 };
    r.postContour();
    out.busy = !r.contourWorkerReady();
    await new Promise((done) => {
      const wait = () => (cw.busy ? setTimeout(wait, 5) : done());
      wait();
    });
    const replied = performance.now();
    // restUntil = reply + 2 (reply − post): after the post, and within 3 × what the wait took.
    out.rest = cw.restUntil - posted;
    out.took = replied - posted;
    // While it rests, a level that moved the line is not even traced; the last line stays.
    cw.restUntil = performance.now() + 60000;
    r.contourAt = -Infinity;
    const before = r.contourCache;
    const ul = before.ul * 2 + 1;
    r.updateContour(ul, true);
    out.waited = r.contourCache === before && !cw.busy;
    // Rested: the newest level is traced and goes to the worker.
    cw.restUntil = -Infinity;
    r.updateContour(ul, true);
    out.sent = r.contourCache !== before && r.contourCache.ul === ul && cw.busy?.cache === r.contourCache;
    return out;
  });
  assert.ok(r.drawn, 'the paused run\'s line is drawn');
  assert.ok(r.busy, 'the worker takes one line at a time');
  assert.ok(r.rest > 0 && r.rest <= 3 * r.took + 1, `it rests twice what the line took (until ${r.rest.toFixed(1)} ms after the post; the line took ≤ ${r.took.toFixed(1)} ms)`);
  assert.ok(r.waited, 'a level waits while the worker rests');
  assert.ok(r.sent, 'then the newest level goes');
  assert.deepEqual(errors, []);
});

test('a run that starts again shows the line it had at the start without stroking it again, with the same pixels', async () => {
  const { page, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'maze');
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const first = await shownContour(page);
  assert.equal(first.from, 'page', 'the ready run\'s line is stroked here');
  // The start's line, remembered to find it again after the reset.
  const ul0 = await page.evaluate(() => {
    const r = window.munavBench.renderer;
    window.startLine = r.contourCache;
    return r.contourCache.ul;
  });
  await page.locator('[data-testid="speed"]').fill('1000');
  await page.click('[data-testid="run"]');
  await page.waitForSelector('[data-testid="status"][data-phase="finished"]', { timeout: 90000 });
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const ended = await shownContour(page);
  assert.ok(ended.current && ended.same, 'the ended run shows its last level');
  const ulEnd = await page.evaluate(() => window.munavBench.renderer.contourCache.ul);
  assert.ok(ulEnd > ul0, `UL grew (${ul0} → ${ulEnd})`);
  // Reset: UL is UL0 again, the line stroked at the start comes back.
  // The end's line is kept too when it was stroked here; when the worker's last line was already the end's
  // level, that one is shown and nothing is stroked, so only the start's line is certain to be kept.
  const kept = await page.evaluate(() => window.munavBench.renderer.contourStill.some((e) => e.cache === window.startLine));
  assert.ok(kept, "the start's line is kept");
  await page.click('[data-testid="reset"]');
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const again = await shownContour(page);
  assert.equal(again.from, 'still');
  assert.ok(again.current && again.same && again.ink > 100, 'the start\'s line, current, with the pixels of a fresh stroke');
  assert.equal(await page.evaluate(() => window.munavBench.renderer.contourCache.ul), ul0);
  assert.ok(await page.evaluate(() => window.munavBench.renderer.contourCache === window.startLine), "it is the start's line itself");
  assert.deepEqual(errors, []);
});

/** A `size` × `size` binary PGM of rooms (walls 3 cells thick every 40 cells, with doorways). */
function roomsPgm(size) {
  const head = Buffer.from(`P5\n${size} ${size}\n255\n`);
  const px = Buffer.alloc(size * size, 254);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const wall = (x % 40 < 3 || y % 40 < 3) && !(x % 40 >= 15 && x % 40 < 25) && !(y % 40 >= 15 && y % 40 < 25);
      if (wall) px[y * size + x] = 0;
    }
  }
  return Buffer.concat([head, px]);
}

test("a large map's line is stroked in the contour worker while nothing plays, and for a new view, with the page's own pixels", async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  // The showcase's heat map stays until the map's comes (state.js `refreshField`): its line is not the one to check.
  await page.evaluate(() => {
    window.showcaseField = window.munavBench.renderer.field;
  });
  await page.setInputFiles('[data-testid="load"]', { name: 'big.pgm', mimeType: 'image/x-portable-graymap', buffer: roomsPgm(800) });
  await page.waitForFunction(() => /Loaded big\.pgm/.test(document.querySelector('[data-testid="message"]').textContent), null, { timeout: 60000 });
  const settled = () => page.waitForFunction(() => {
    const r = window.munavBench.renderer;
    return window.munavBench.runner.detached && r.field && r.field !== window.showcaseField && r.contourDrawn != null && r.contourDrawn === r.contourCache;
  }, null, { timeout: 60000 });
  await settled();
  // Traced in the worker too: the page holds no segments, only their count, that of its own tracing.
  const traced = () => page.evaluate(async () => {
    const { fieldContour } = await import('./geometry.js');
    const r = window.munavBench.renderer;
    return { segments: r.contourCache.segments, count: r.contourCache.count, own: fieldContour(r.field, r.contourCache.ul).length / 4 };
  });
  const first = await traced();
  assert.equal(first.segments, null, 'no marching squares on the page');
  assert.ok(first.count > 100 && first.count === first.own, `the worker's ${first.count} segments, the page's ${first.own}`);
  const still = await shownContour(page);
  assert.equal(await page.getAttribute('[data-testid="status"]', 'data-phase'), 'ready');
  assert.equal(still.from, 'worker', 'the ready run\'s line came from the worker');
  assert.ok(still.same && still.ink > 100, `with the page's pixels (${still.ink} px)`);
  // A new view (the wheel zooms): again from the worker, once it is back.
  const box = await page.locator('[data-testid="world"]').boundingBox();
  const scale = Number(await page.getAttribute('[data-testid="world"]', 'data-scale'));
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  await page.waitForFunction((s) => Number(document.querySelector('[data-testid="world"]').dataset.scale) > s, scale);
  await settled();
  assert.equal((await traced()).segments, null);
  const zoomed = await shownContour(page);
  assert.equal(zoomed.from, 'worker');
  assert.ok(zoomed.current && zoomed.same && zoomed.ink > 100);
  await shot(page, 'contour-large-map');
  assert.deepEqual(errors, []);
  await context.close();
});
