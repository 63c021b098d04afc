// Occupancy maps dropped on the demo's canvas (www/maps.js): a MovingAI
// .map runs to reached, a .scen offers its problems, a ROS .yaml with its
// image loads, the example menu opens a map, and a bad map is refused with the world kept.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { setup, openPage, demoReady, shot, fullSpeed, runToEnd, frames } from './harness.mjs';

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
  // The map importers live in the second module, fetched on the first import only. Listened to
  // from before the page loads: the core module's request starts with the page's first scripts.
  const fetched = [];
  const { page, context, errors } = await openPage(env, 'index.html?bench', undefined, {
    prepare: (ctx) => ctx.on('request', (r) => fetched.push(new URL(r.url()).pathname.split('/').pop())),
  });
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
  // A copy of the map's grid (what undo puts back: a cloned world) takes the bitmap and the bytes already made.
  const reused = await page.evaluate(async () => {
    const { gridImage } = await import('./gridimage.js');
    const { gridBits } = await import('./grid.js');
    const ob = window.munavBench?.state.scenario.obstacles[0] ?? null;
    if (!ob) return null;
    const copy = structuredClone(ob);
    const other = { ...copy, cells: `${copy.cells.slice(0, -4)}AAA=` };
    return {
      image: gridImage(copy, '#123456') === gridImage(ob, '#123456'),
      bits: gridBits(copy) === gridBits(ob),
      changed: gridImage(other, '#123456') !== gridImage(ob, '#123456'),
    };
  });
  assert.deepEqual(reused, { image: true, bits: true, changed: true });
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
  await page.waitForFunction(() => /Loaded office\.map, problem 0 of office\.scen/.test(document.querySelector('[data-testid="message"]').textContent));
  const goal0 = await page.getAttribute(world, 'data-goal');
  await pick.selectOption('5');
  await page.waitForFunction(() => /Loaded office\.map, problem 5 of office\.scen/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.notEqual(await page.getAttribute(world, 'data-goal'), goal0, 'problem 5 has its own goal');
  await shot(page, 'maps-office-scen');

  await drop(page, [file('maze.yaml'), file('maze.pgm')]);
  await page.waitForFunction(() => /Loaded maze\.yaml/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await message(page), /31 × 31 cells of 0\.5 m\.$/);
  // The picture it names under another case is its own; another picture is read, and the message says so.
  await drop(page, [file('rooms.yaml'), { ...file('rooms.pgm'), name: 'ROOMS.PGM' }]);
  await page.waitForFunction(() => /Loaded rooms\.yaml/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.doesNotMatch(await message(page), /names the picture/);
  await drop(page, [file('office.yaml'), file('rooms.pgm')]);
  await page.waitForFunction(() => /Loaded office\.yaml/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.match(await message(page), / The \.yaml names the picture office\.pgm: rooms\.pgm, dropped with it, was read instead\.$/);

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
    // An empty file: it said "not a PGM (P5 or P2) or PNG picture".
    ['empty.pgm', '', /Refused empty\.pgm: image: the file is empty\./],
  ];
  for (const [name, text, expected] of bad) {
    await drop(page, [{ name, bytes: [...Buffer.from(text)] }]);
    // The load's own message, not its progress line ("Reading wide.map…").
    await page.waitForFunction((n) => {
      const box = document.querySelector('[data-testid="message"]');
      return box.textContent.includes(n) && box.dataset.kind !== 'progress';
    }, name);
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

// Small maps of our own: an 8 × 6 MovingAI map with a .scen of three problems, another 5 × 5 map.
const TINY_MAP = 'type octile\nheight 6\nwidth 8\nmap\n@@@@@@@@\n@......@\n@..@@..@\n@..@...@\n@......@\n@@@@@@@@\n';
const TINY_SCEN = 'version 1\n0\ttiny.map\t8\t6\t1\t1\t6\t4\t5.82842712\n0\ttiny.map\t8\t6\t1\t4\t6\t1\t5.82842712\n0\ttiny.map\t8\t6\t3\t1\t6\t1\t3\n';
const OTHER_MAP = 'type octile\nheight 5\nwidth 5\nmap\n@@@@@\n@...@\n@.@.@\n@...@\n@@@@@\n';
const own = (name, text) => ({ name, bytes: [...Buffer.from(text)] });
// (At most 2 minutes, not Playwright's 30 s: a 4000 × 4000 map read, decoded and drawn on a loaded machine may take longer.)
const untilMessage = (page, re) => page.waitForFunction((src) => new RegExp(src).test(document.querySelector('[data-testid="message"]').textContent), re.source, { timeout: 120000 });

test('the .scen picker belongs to the map it was dropped with: another map hides it, a refused map changes nothing', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const pick = page.locator('[data-testid="scen-pick"]');
  await drop(page, [own('tiny.map', TINY_MAP), own('tiny.scen', TINY_SCEN)]);
  await untilMessage(page, /Loaded tiny\.map, problem 0 of tiny\.scen/);
  assert.equal(await pick.locator('option').count(), 3);
  // Its width is set, not measured from its options (a .scen of 20 000 problems: 1.7-2.7 s of layout a pick).
  const widths = await pick.evaluate((el) => {
    const before = el.getBoundingClientRect().width;
    const long = new Option('#999999 bucket 99999: (1000,1000) → (1000,1000), optimal 99999.99 and then some more words');
    el.append(long);
    const after = el.getBoundingClientRect().width;
    long.remove();
    return [before, after];
  });
  assert.equal(widths[0], widths[1], `the picker's width does not follow its options: ${widths}`);
  await pick.selectOption('1');
  await untilMessage(page, /Loaded tiny\.map, problem 1 of tiny\.scen/);
  const goal1 = await page.getAttribute(world, 'data-goal');

  // A refused map: world, picker and the map the picker's problems go to stay.
  await drop(page, [own('broken.map', 'type octile\nheight 2\nwidth 3\nmap\n@@\n')]);
  await untilMessage(page, /Refused broken\.map/);
  assert.ok(await pick.isVisible(), 'the picker stays');
  assert.equal(await pick.inputValue(), '1', 'on the problem shown');
  assert.equal(await page.getAttribute(world, 'data-goal'), goal1);
  await pick.selectOption('2');
  await untilMessage(page, /Loaded tiny\.map, problem 2 of tiny\.scen/);

  // A refused .scen: the same.
  await drop(page, [own('bad.scen', 'version 1\n0\ttiny.map\t8\t6\t1\t1\t99\t4\t98.5\n')]);
  await untilMessage(page, /Refused tiny\.map, problem 0 of bad\.scen/);
  assert.equal(await pick.locator('option').count(), 3, 'the picker keeps tiny.scen');
  assert.equal(await pick.inputValue(), '2');

  // Another map without a .scen: tiny.scen's problems are not its own.
  await drop(page, [own('other.map', OTHER_MAP)]);
  await untilMessage(page, /Loaded other\.map: 5 × 5/);
  assert.equal(await pick.isVisible(), false, 'no picker of another map\'s problems');

  // Its own map under another spelling of its name (the case, an ä decomposed as macOS writes file
  // names): still its problems, as the CLI compares names (composed, without case).
  await drop(page, [own('räume.map', TINY_MAP), own('räume.scen', TINY_SCEN.replaceAll('tiny.map', 'räume.map'))]);
  await untilMessage(page, /Loaded räume\.map, problem 0 of räume\.scen/);
  await drop(page, [own('RA\u0308UME.MAP', TINY_MAP)]);
  await untilMessage(page, /Loaded RA\u0308UME\.MAP, problem 0 of räume\.scen/);
  assert.equal(await pick.locator('option').count(), 3, 'the picker offers räume.scen\'s problems');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a file dropped anywhere on the page loads (the side panel, a text field), not only on the canvas: the browser does not open it in place of the page; a drag of text is left to the browser', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  // Drag events as a browser sends them, on `selector`: `files` ({name, text}) or a drag of text; whether the page took it.
  const send = (type, selector, files) =>
    page.evaluate(([t, sel, list]) => {
      const dt = new DataTransfer();
      if (list) for (const f of list) dt.items.add(new File([f.text], f.name));
      else dt.setData('text/plain', '42');
      const ev = new DragEvent(t, { dataTransfer: dt, bubbles: true, cancelable: true });
      document.querySelector(sel).dispatchEvent(ev);
      return ev.defaultPrevented;
    }, [type, selector, files]);
  const hint = page.locator('#drop-hint');
  const map = [{ name: 'tiny.map', text: TINY_MAP }];
  // A .scen before any map waits for it; a map of another name then loads without its problems, saying why.
  assert.equal(await send('drop', '[data-testid="preset"]', [{ name: 'tiny.scen', text: TINY_SCEN.replaceAll('tiny.map', 'maps/elsewhere.map') }]), true);
  await untilMessage(page, /Loaded tiny\.scen: load \(or drop\) its \.map file too/);
  assert.equal(await send('dragover', '[data-testid="preset"]', map), true, 'a file may be dropped on the side panel');
  assert.ok(await hint.isVisible(), 'the hint shows while a file is dragged over the page');
  await send('dragleave', 'body', map);
  assert.equal(await hint.isVisible(), false, 'the hint goes when the drag leaves the window');
  assert.equal(await send('drop', '[data-testid="preset"]', map), true, 'the browser does not open the file');
  await untilMessage(page, /Loaded tiny\.map: 8 × 6 cells of 1 m\. tiny\.scen's problems are for elsewhere\.map, not this map: drop the two together to run them on it\.$/);
  assert.equal(await page.locator('[data-testid="scen-pick"]').isVisible(), false, 'no picker of another map\'s problems');
  // A refused file's message names its own obstacles[0]: the world kept (the map, obstacle 0) is not
  // highlighted for it; a long file name breaks inside the message's box, which stays short.
  const bad = JSON.stringify({ version: 1, start: [1, 1], goal: [6, 1], obstacles: [{ type: 'circle' }] });
  await send('drop', '#canvas-wrap', [{ name: `${'a'.repeat(3000)}.json`, text: bad }]);
  await untilMessage(page, /^Refused a+\.json: [^]*obstacles\[0\]/);
  assert.equal(await page.getAttribute(world, 'data-highlight'), '', 'no obstacle of the world kept highlighted');
  const box = await page.locator('[data-testid="message"]').evaluate((el) => ({
    inside: el.scrollWidth <= el.clientWidth,
    short: el.getBoundingClientRect().height <= 0.5 * el.parentElement.getBoundingClientRect().height,
  }));
  assert.deepEqual(box, { inside: true, short: true }, 'the message fits its box, in half the canvas at most');
  // On a text field: a scenario file loads too.
  const json = JSON.stringify({ version: 1, start: [1, 1], goal: [6, 1], obstacles: [] });
  const field = (await page.locator('input[type="text"], input[type="number"]').first().getAttribute('data-testid')) ?? null;
  const onField = field ? `[data-testid="${field}"]` : 'input';
  assert.equal(await send('drop', onField, [{ name: 'plain.json', text: json }]), true);
  await untilMessage(page, /Loaded plain\.json/);
  // A drag of text: the browser's (into a field), not the page's.
  assert.equal(await send('dragover', onField, null), false, 'a text drag is the browser\'s');
  assert.equal(await send('drop', onField, null), false);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the Load button, reached with the keyboard, loads a map with its .scen chosen together', async () => {
  const { page, context, errors } = await openPage(env);
  // Listening from the start turns the file chooser's interception on before any press (waitForEvent alone can race it).
  const choosers = [];
  page.on('filechooser', (c) => choosers.push(c));
  const nextChooser = async (n) => {
    for (let k = 0; k < 200 && choosers.length < n; k++) await page.waitForTimeout(50);
    assert.equal(choosers.length, n, 'the file chooser opened');
    return choosers[n - 1];
  };
  await demoReady(page);
  let reached = false;
  for (let k = 0; k < 40 && !reached; k++) {
    await page.keyboard.press('Tab');
    reached = await page.evaluate(() => document.activeElement?.dataset.testid === 'load-open');
  }
  assert.ok(reached, 'Tab reaches the Load button');
  await page.keyboard.press('Enter');
  const chooser = await nextChooser(1);
  assert.ok(chooser.isMultiple(), 'a map and its .scen are chosen together');
  await chooser.setFiles([
    { name: 'tiny.map', mimeType: 'text/plain', buffer: Buffer.from(TINY_MAP) },
    { name: 'tiny.scen', mimeType: 'text/plain', buffer: Buffer.from(TINY_SCEN) },
  ]);
  await untilMessage(page, /Loaded tiny\.map, problem 0 of tiny\.scen: 8 × 6 cells of 1 m/);
  assert.equal(await page.getAttribute(world, 'data-start'), '1.50,4.50', 'problem 0\'s start (row 1 from the top)');
  assert.equal(await page.locator('[data-testid="scen-pick"] option').count(), 3);
  // A scenario JSON still loads through it.
  await page.click('[data-testid="load-open"]');
  const again = await nextChooser(2);
  const json = JSON.stringify({ version: 1, start: [1, 1], goal: [6, 1], obstacles: [] });
  await again.setFiles({ name: 'plain.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  await untilMessage(page, /Loaded plain\.json/);
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '0');
  assert.deepEqual(errors, []);
  await context.close();
});

/** A `size × size` P5 picture of rooms (`room` px, 3 px walls with doors): a large map of our own, for the load's timing. */
function roomsPgm(size, room = 40) {
  const head = Buffer.from(`P5\n${size} ${size}\n255\n`);
  const px = Buffer.alloc(size * size, 254);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) if (x % room < 3 || y % room < 3) px[y * size + x] = 0;
  }
  for (let y0 = 0; y0 < size; y0 += room) {
    for (let x0 = 0; x0 < size; x0 += room) {
      for (let k = 12; k < 20 && y0 + k < size && x0 + k < size; k++) {
        for (let t = 0; t < 3; t++) {
          px[(y0 + k) * size + x0 + t] = 254;
          px[(y0 + t) * size + x0 + k] = 254;
        }
      }
    }
  }
  return Buffer.concat([head, px]);
}

test('a 4000 × 4000 map loads without freezing the page: decoded in a worker, its progress shown, frames drawn meanwhile; a map chosen meanwhile wins', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  // Every message shown, and every animation frame, with its time.
  await page.evaluate(() => {
    window.seen = [];
    window.frames = [];
    const box = document.querySelector('[data-testid="message"]');
    new MutationObserver(() => window.seen.push([performance.now(), box.textContent, document.body.dataset.loading ?? ''])).observe(box, { childList: true, characterData: true, subtree: true });
    const tick = (t) => {
      window.frames.push(t);
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  const big = roomsPgm(4000);
  await page.setInputFiles('[data-testid="load"]', { name: 'big.pgm', mimeType: 'image/x-portable-graymap', buffer: big });
  await untilMessage(page, /Loaded big\.pgm: 4000 × 4000 cells/);
  const { seen, frames } = await page.evaluate(() => ({ seen: window.seen, frames: window.frames }));
  const at = (re) => seen.find(([, text]) => re.test(text));
  const reading = at(/^Reading big\.pgm \(16\.0 MB\)…$/);
  // Decoded, the map is drawn; its world is built in the simulation worker, not on the page's thread
  // (remotesim.js, detached: no "Building the world" step on the page).
  const building = at(/^Drawing big\.pgm \(4000 × 4000 cells\)…$/);
  assert.ok(reading && building, `the load says what it is doing: ${seen.map((s) => s[1]).join(' | ')}`);
  assert.ok(!at(/^Building the world/), 'nothing built on the page');
  assert.equal(reading[2], 'map', 'body[data-loading] while it loads');
  assert.equal(await page.evaluate(() => document.body.dataset.loading ?? null), null, 'and not after');
  // While the worker decodes the map, the page goes on drawing frames
  // (decoded on the page's thread, none would come between the two
  // messages). How long a frame takes is the browser benchmark's question,
  // not this test's: no time bound here.
  const during = frames.filter((t) => t > reading[0] && t < building[0]);
  assert.ok(during.length >= 2, `${during.length} frames drawn in the ${Math.round(building[0] - reading[0])} ms of decoding`);
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '1');

  // A map chosen while another is still being read wins: the first one's result is dropped when it comes.
  await page.setInputFiles('[data-testid="load"]', { name: 'big2.pgm', mimeType: 'image/x-portable-graymap', buffer: big });
  await untilMessage(page, /^Reading big2\.pgm/);
  await drop(page, [own('other.map', OTHER_MAP)]);
  await untilMessage(page, /Loaded other\.map/);
  await page.waitForTimeout(300);
  assert.match(await message(page), /Loaded other\.map/);
  assert.ok(!(await page.evaluate(() => window.seen.some(([, text]) => /Loaded big2/.test(text)))), 'the superseded map is not loaded');
  assert.equal(await page.evaluate(() => document.body.dataset.loading ?? null), null);
  assert.deepEqual(errors, []);
  await context.close();
});

test("a large map's bitmap is made in a worker, not on the page's thread: the same pixels as the page's own, drawn when it comes", async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await page.setInputFiles('[data-testid="load"]', { name: 'wide.pgm', mimeType: 'image/x-portable-graymap', buffer: roomsPgm(1100) });
  await untilMessage(page, /Loaded wide\.pgm: 1100 × 1100 cells/);
  await page.waitForFunction(async () => (await import('./gridimage.js')).gridImageWorker.made >= 1);
  const out = await page.evaluate(async () => {
    const { gridImage, gridImageWorker, PENDING } = await import('./gridimage.js');
    const ob = window.munavBench.state.scenario.obstacles[0];
    const mask = (bitmap) => {
      const c = document.createElement('canvas');
      c.width = ob.width;
      c.height = ob.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(bitmap, 0, 0);
      return ctx.getImageData(0, 0, ob.width, ob.height).data;
    };
    // A copy of the grid in a colour not drawn yet: from the worker (pending, then ready)...
    const copy = structuredClone(ob);
    const ready = new Promise((resolve) => {
      if (gridImage(copy, '#123456', resolve) !== PENDING) resolve('not pending');
    });
    const answer = await ready;
    const theirs = gridImage(copy, '#123456', () => {});
    // ...and the page's own, made here (another copy, another colour: not the one just made).
    gridImageWorker.cells = Infinity;
    const own = gridImage(structuredClone(ob), '#654321', () => {});
    gridImageWorker.cells = 1 << 20;
    const a = mask(theirs);
    const b = mask(own);
    let occupied = 0;
    let same = true;
    for (let i = 0; i < a.length; i += 4) {
      if (a[i + 3] !== b[i + 3]) same = false;
      if (a[i + 3]) {
        occupied += 1;
        if (a[i] !== 0x12 || a[i + 1] !== 0x34 || a[i + 2] !== 0x56 || a[i + 3] !== 255) same = false;
      }
    }
    return { answer: answer ?? 'ready', bitmap: theirs instanceof ImageBitmap, same, occupied, cells: ob.width * ob.height };
  });
  assert.equal(out.answer, 'ready');
  assert.equal(out.bitmap, true, "the worker's bitmap");
  assert.equal(out.same, true, 'the same occupied pixels, in the colour asked for');
  assert.ok(out.occupied > 0.05 * out.cells && out.occupied < 0.5 * out.cells, `${out.occupied} occupied pixels`);
  await shot(page, 'maps-worker-bitmap');
  // A stroke painted on the map (cells of its size) changes its grid: while the new bitmap is made,
  // the last one stands in; no frame shows the map gone (the dark pixels of the static layer, at each draw).
  await page.evaluate(() => {
    window.ink = [];
    const r = window.munavBench.renderer;
    const draw = r.drawStatic.bind(r);
    r.drawStatic = (scenario, frame) => {
      draw(scenario, frame);
      const d = r.staticLayer.getContext('2d').getImageData(0, 0, r.staticLayer.width, r.staticLayer.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] < 90 && d[i + 1] < 90 && d[i + 2] < 110) n += 1;
      window.ink.push(n);
    };
  });
  const made = await page.evaluate(async () => (await import('./gridimage.js')).gridImageWorker.made);
  await page.fill('[data-testid="cell-size"]', '1');
  await page.press('[data-testid="cell-size"]', 'Enter');
  await page.click('[data-testid="tool-paint"]');
  const box = await page.locator(world).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + box.width / 2 + 6 * k, box.y + box.height / 2);
  await page.mouse.up();
  await page.waitForFunction((n) => import('./gridimage.js').then((m) => m.gridImageWorker.made > n), made, { timeout: 30000 });
  // The new bitmap is drawn at the next frame (its `ready` asks for one).
  await frames(page);
  const ink = await page.evaluate(() => window.ink);
  assert.ok(ink.length >= 2, `static draws: ${ink}`);
  assert.ok(Math.min(...ink) > 0.8 * Math.max(...ink), `the map stays drawn: dark pixels ${ink}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('without the maps worker (blocked), a map is decoded on the page\'s thread and loads as before', async () => {
  const { page, context, errors } = await openPage(env, 'index.html', undefined, {
    prepare: (ctx) => ctx.route('**/maps-worker.js', (route) => route.fulfill({ status: 404, body: 'gone' })),
  });
  await demoReady(page);
  await drop(page, [own('tiny.map', TINY_MAP), own('tiny.scen', TINY_SCEN)]);
  await untilMessage(page, /Loaded tiny\.map, problem 0 of tiny\.scen/);
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '1');
  assert.equal(await page.locator('[data-testid="scen-pick"] option').count(), 3);
  assert.deepEqual(errors.filter((e) => !/maps-worker|404/.test(e)), []);
  await context.close();
});

test('a world chosen while a large map is still being read wins: the map is dropped when it comes', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await page.setInputFiles('[data-testid="load"]', { name: 'late.pgm', mimeType: 'image/x-portable-graymap', buffer: roomsPgm(4000) });
  await untilMessage(page, /^Reading late\.pgm/);
  await page.selectOption('[data-testid="preset"]', 'blocks');
  await page.waitForFunction(() => !document.body.dataset.loading, null, { timeout: 90000 });
  await page.waitForTimeout(300);
  assert.equal(await page.inputValue('[data-testid="preset"]'), 'blocks');
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '3', 'the preset\'s three blocks, not the map');
  assert.doesNotMatch(await message(page), /Loaded late\.pgm/);
  assert.deepEqual(errors, []);
  await context.close();
});
