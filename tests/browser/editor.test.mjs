// End-to-end tests of the world editor (www/editor.js, www/worldtools.js) in
// headless Chromium with real pointer events: paint mode, the maze
// generator, shape editing, polygon drafts, live re-runs and "Try to trap it".

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import { setup, openPage, demoReady, shot, choosePreset, fullSpeed, runToEnd, canvasPoint } from './harness.mjs';
import { gridRuns } from '../../www/grid.js';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const world = '[data-testid="world"]';
const message = '[data-testid="message"]';
const status = '[data-testid="status"]';

async function obstacleCount(page) {
  return Number(await page.getAttribute(world, 'data-obstacles'));
}

/** The scenario as the Save JSON button exports it. */
async function exported(page) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="save"]')]);
  return JSON.parse(await readFile(await dl.path(), 'utf8'));
}

/** A function mapping world points (m) to page pixels, from the canvas's published start marker and scale. */
async function worldToPage(page) {
  const s = await canvasPoint(page, 'start');
  const spx = await canvasPoint(page, 'start-px');
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  const box = await page.locator(world).boundingBox();
  return (p) => [box.x + spx[0] + (p[0] - s[0]) * scale, box.y + spx[1] - (p[1] - s[1]) * scale];
}

async function drag(page, from, to, steps = 12) {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps });
  await page.mouse.up();
}

/**
 * Cells of a `cell`-sized grid that are painted: occupied cells of `grid`
 * obstacles of that size on that grid, and axis-aligned rectangles on it
 * (paint mode writes one or the other, depending on the module).
 */
function paintedCells(scenario, cell) {
  const cells = new Set();
  for (const ob of scenario.obstacles) {
    if (ob.type === 'grid' && ob.resolution === cell) {
      const [di, dj] = ob.origin.map((v) => Math.round(v / cell));
      for (const q of gridRuns(ob)) {
        for (let r = q.r0; r < q.r1; r++) for (let c = q.c0; c < q.c1; c++) cells.add(`${di + c},${dj + r}`);
      }
      continue;
    }
    if (ob.type !== 'rect') continue;
    const k = [...ob.min, ...ob.max].map((v) => v / cell);
    if (!k.every((v) => Math.abs(v - Math.round(v)) < 1e-9)) continue;
    for (let j = Math.round(k[1]); j < Math.round(k[3]); j++) {
      for (let i = Math.round(k[0]); i < Math.round(k[2]); i++) cells.add(`${i},${j}`);
    }
  }
  return cells;
}

test('paint mode: a 20-cell wall run painted and erased in one drag each, one undo step each', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  await page.click('[data-testid="tool-paint"]');
  const cell = 0.5;
  assert.equal(await page.inputValue('[data-testid="cell-size"]'), String(cell));
  const before = await exported(page);
  const at = await worldToPage(page);
  const s = before.start;
  // A row of cells 2 m above the start, from the start's column eastwards.
  const j = Math.floor((s[1] + 2) / cell);
  const i0 = Math.floor(s[0] / cell);
  const centre = (i) => at([(i + 0.5) * cell, (j + 0.5) * cell]);
  await drag(page, centre(i0), centre(i0 + 19), 40);
  const painted = await exported(page);
  const cells = paintedCells(painted, cell);
  const want = Array.from({ length: 20 }, (_, k) => `${i0 + k},${j}`);
  assert.deepEqual([...cells].sort(), want.sort(), 'exactly the 20 cells under the drag are walls');
  assert.equal(painted.obstacles.length, before.obstacles.length + 1, 'the run is one obstacle (a merged rectangle or a grid)');
  // A grid obstacle where the module has the type (data-paint-form says which), a rectangle otherwise.
  const form = await page.getAttribute(world, 'data-paint-form');
  assert.equal(painted.obstacles.at(-1).type, form === 'grid' ? 'grid' : 'rect', `paint form ${form}`);

  // One undo removes the whole stroke; redo brings it back.
  await page.click('[data-testid="undo"]');
  assert.deepEqual((await exported(page)).obstacles, before.obstacles, 'one undo step undoes the whole stroke');
  await page.click('[data-testid="redo"]');
  assert.equal(paintedCells(await exported(page), cell).size, 20);

  // A drag that starts on a painted cell erases (no mode switch), also one step.
  await drag(page, centre(i0 + 19), centre(i0), 40);
  assert.equal(paintedCells(await exported(page), cell).size, 0, 'the erasing drag cleared the run');
  await page.click('[data-testid="undo"]');
  assert.equal(paintedCells(await exported(page), cell).size, 20, 'one undo step restores every erased cell');
  // The eraser tool takes one cell out of a grid (all the painted walls are one obstacle), a rectangle whole.
  await page.keyboard.press('e');
  await page.mouse.click(...centre(i0 + 5));
  const left = paintedCells(await exported(page), cell);
  assert.equal(left.size, form === 'grid' ? 19 : 0, `${left.size} cells left`);
  if (form === 'grid') assert.ok(!left.has(`${i0 + 5},${j}`), 'the clicked cell is the one erased');
  await page.click('[data-testid="undo"]');
  assert.equal(paintedCells(await exported(page), cell).size, 20);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a quick eraser stroke erases what it passes over between two pointer events: a freehand wall (cut there), every painted cell along it', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const cell = 0.5;
  const at = await worldToPage(page);
  const s = (await exported(page)).start;
  // A row of 20 painted cells 2 m above the start; a freehand wall across the line 1.25 m below it.
  await page.click('[data-testid="tool-paint"]');
  const j = Math.floor((s[1] + 2) / cell);
  const i0 = Math.floor(s[0] / cell);
  const centre = (i) => at([(i + 0.5) * cell, (j + 0.5) * cell]);
  await drag(page, centre(i0), centre(i0 + 19), 40);
  await page.click('[data-testid="tool-wall"]');
  await drag(page, at([s[0] + 3, s[1] - 2]), at([s[0] + 3, s[1] - 0.5]), 12);
  const drawn = await exported(page);
  assert.equal(drawn.obstacles.filter((o) => o.type === 'wall').length, 1, 'one freehand wall');
  assert.equal(paintedCells(drawn, cell).size, 20);
  // Strokes of one pointer move each (a quick swipe on a busy machine): the wall lies between the two events' points.
  await page.keyboard.press('e');
  await drag(page, at([s[0] + 1, s[1] - 1.25]), at([s[0] + 5, s[1] - 1.25]), 1);
  // The wall the stroke crossed is cut there: a piece either side, each clear of the stroke's line.
  const cut = (await exported(page)).obstacles.filter((o) => o.type === 'wall');
  assert.equal(cut.length, 2, 'the wall the stroke crossed is cut in two');
  const ys = cut.map((w) => w.points.map((q) => q[1]));
  const line = s[1] - 1.25;
  assert.ok(ys.some((y) => Math.max(...y) < line - 0.1) && ys.some((y) => Math.min(...y) > line + 0.1), `pieces either side of y = ${line}: ${JSON.stringify(ys)}`);
  await drag(page, centre(i0), centre(i0 + 19), 1);
  assert.equal(paintedCells(await exported(page), cell).size, 0, 'every cell along the stroke is cleared, not only those under its two events');
  // Each stroke one undo step.
  await page.click('[data-testid="undo"]');
  assert.equal(paintedCells(await exported(page), cell).size, 20);
  await page.click('[data-testid="undo"]');
  assert.deepEqual((await exported(page)).obstacles, drawn.obstacles);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the eraser cuts a freehand wall, in a world whose events number the obstacles too (an event of the wall made one per piece, later ones renumbered); a wall that moves goes whole', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  const wall = { type: 'wall', points: [[5, 1], [5, 9]], thickness: 0.2 };
  const disc = { type: 'circle', center: [8, 8], radius: 0.5 };
  // The wall (obstacle 1) goes at t = 1; an event adds a disc (obstacle 2, after the own ones) that another removes.
  const events = [
    { when: { time: 1 }, do: { type: 'remove_obstacle', index: 1 } },
    { when: { time: 2 }, do: { type: 'add_obstacle', obstacle: { type: 'circle', center: [2, 8], radius: 0.5 } } },
    { when: { time: 3 }, do: { type: 'remove_obstacle', index: 2 } },
    { when: { time: 4 }, do: { type: 'remove_obstacle', index: 0 } },
  ];
  const worlds = {
    still: { obstacles: [wall] },
    events: { obstacles: [disc, wall], events },
    moving: { obstacles: [{ ...wall, motion: { type: 'oscillate', direction: [1, 0], amplitude: 0.5, period: 10 } }] },
  };
  const left = {};
  for (const [name, extra] of Object.entries(worlds)) {
    await page.evaluate(async (w) => {
      const st = await import('./state.js');
      st.replaceWorld(window.munavBench, { version: 1, start: [2, 5], goal: [8, 5], bounds: { min: [0, 0], max: [10, 10] }, ...w }, { fit: true });
    }, extra);
    assert.equal((await exported(page)).obstacles.length, extra.obstacles.length, `the ${name} world is loaded`);
    const at = await worldToPage(page);
    await page.keyboard.press('e');
    await drag(page, at([4, 5]), at([6, 5]), 4);
    left[name] = (await exported(page)).obstacles.filter((o) => o.type === 'wall').length;
    if (name !== 'events') continue;
    // The wall's event: one per piece (obstacles 1 and 2), at the same time; the added disc's moved up one.
    const doc = await exported(page);
    assert.deepEqual(doc.events.map((e) => [e.when.time, e.do.index ?? e.do.type]), [[1, 1], [1, 2], [2, 'add_obstacle'], [3, 3], [4, 0]]);
    assert.deepEqual(doc.obstacles.map((o) => o.type), ['circle', 'wall', 'wall']);
    assert.match(await page.textContent(message), /^1 event renumbered to follow its obstacle; 1 event made one per piece of its cut wall\.$/);
    // The module takes the world: the run goes to the goal.
    await fullSpeed(page);
    const out = await runToEnd(page);
    assert.equal(out.status, 'reached', out.text);
    // Undo: the wall whole and the events as they were.
    await page.click('[data-testid="undo"]');
    const back = await exported(page);
    assert.deepEqual(back.events, events);
    assert.equal(back.obstacles.length, 2);
  }
  assert.deepEqual(left, { still: 2, events: 2, moving: 0 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('deleting obstacles that events number renumbers the events to the same obstacles (Delete, the eraser); an event of a deleted obstacle is dropped; Undo puts them back', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  const disc = (x, y) => ({ type: 'circle', center: [x, y], radius: 0.4 });
  const events = [
    { when: { time: 1 }, do: { type: 'remove_obstacle', index: 1 } },
    { when: { time: 2 }, do: { type: 'remove_obstacle', index: 3 } },
    { when: { time: 3 }, do: { type: 'add_obstacle', obstacle: disc(5, 1) } },
    // The obstacle the event before adds: numbered after the scenario's own four.
    { when: { time: 4 }, do: { type: 'remove_obstacle', index: 4 } },
    { when: { time: 5 }, do: { type: 'teleport', to: [2, 2] } },
  ];
  const sc = { version: 1, start: [1, 5], goal: [9, 5], bounds: { min: [0, 0], max: [10, 10] }, obstacles: [disc(3, 8), disc(5, 8), disc(7, 8), disc(5, 3)], events };
  await page.evaluate(async (w) => {
    const st = await import('./state.js');
    st.replaceWorld(window.munavBench, w, { fit: true });
  }, sc);
  const at = await worldToPage(page);
  // What each remove_obstacle event names: the obstacle's centre (the scenario's own, then those events add).
  const named = (doc) => {
    const all = [...doc.obstacles, ...doc.events.filter((e) => e.do.type === 'add_obstacle').map((e) => e.do.obstacle)];
    return doc.events.map((e) => (e.do.type === 'remove_obstacle' ? all[e.do.index]?.center.join(',') ?? `none (${e.do.index})` : e.do.type));
  };
  assert.deepEqual(named(await exported(page)), ['5,8', '5,3', 'add_obstacle', '5,1', 'teleport']);

  // Obstacle 1 selected and deleted: its event dropped, the two after it renumbered.
  await page.click('[data-testid="tool-select"]');
  await page.mouse.click(...at([5, 8]));
  await page.keyboard.press('Delete');
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="world"]').dataset.obstacles) === 3);
  let doc = await exported(page);
  assert.deepEqual(named(doc), ['5,3', 'add_obstacle', '5,1', 'teleport']);
  assert.deepEqual(doc.events.filter((e) => e.do.type === 'remove_obstacle').map((e) => e.do.index), [2, 3]);
  assert.match(await page.textContent(message), /^2 events renumbered to follow their obstacles; event 1 dropped \(it removed a deleted obstacle\)\.$/);
  assert.match(await page.textContent('#events-list'), /remove obstacle 2[^]*remove obstacle 3/);

  // The eraser on obstacle 0: the events after it renumbered again, none dropped.
  await page.keyboard.press('e');
  await page.mouse.click(...at([3, 8]));
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="world"]').dataset.obstacles) === 2);
  doc = await exported(page);
  assert.deepEqual(named(doc), ['5,3', 'add_obstacle', '5,1', 'teleport']);
  assert.match(await page.textContent(message), /^2 events renumbered to follow their obstacles\.$/);
  // The run removes the obstacles the events name.
  await fullSpeed(page);
  await runToEnd(page);
  assert.deepEqual(errors, []);

  // Undo twice: the world and its events as they were.
  await page.click('[data-testid="undo"]');
  await page.click('[data-testid="undo"]');
  doc = await exported(page);
  assert.deepEqual(doc.events, events);
  assert.equal(doc.obstacles.length, 4);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a painted maze: walls stay clear of start and goal, and µNav runs through it', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  await page.click('[data-testid="tool-paint"]');
  const sc = await exported(page);
  const at = await worldToPage(page);
  const [sx, sy] = sc.start;
  const [gx] = sc.goal;
  // Three vertical walls across the straight line, alternating gaps top and bottom.
  const walls = [
    [[sx + 2.5, sy - 3], [sx + 2.5, sy + 1.5]],
    [[sx + 5.0, sy - 1.5], [sx + 5.0, sy + 3]],
    [[sx + 7.5, sy - 3], [sx + 7.5, sy + 1.5]],
  ];
  for (const [a, b] of walls) await drag(page, at(a), at(b), 20);
  // A stroke straight over the start leaves the start's cells free, and says so.
  await drag(page, at([sx - 1, sy]), at([sx + 1, sy]), 10);
  assert.match(await page.textContent(message), /left free/);
  const painted = paintedCells(await exported(page), 0.5);
  assert.ok(painted.size >= 3 * 8, `${painted.size} cells painted`);
  for (const q of [sc.start, sc.goal]) {
    assert.ok(!painted.has(`${Math.floor(q[0] / 0.5)},${Math.floor(q[1] / 0.5)}`), 'no wall on start or goal');
  }
  assert.ok(gx > sx + 8);
  await page.keyboard.press('v');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached', out.text);
  await shot(page, 'editor-painted-maze');
  assert.deepEqual(errors, []);
  await context.close();
});

test('what pokes past the arena\'s walls (the maze preset\'s inner walls end on its edge, their round caps past it) is drawn faint, on the canvas and in the SVG', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'maze');
  const maze = await exported(page);
  const b = maze.bounds;
  // A wall's end below the arena's floor (y < min): the centre of its cap; a point of the same wall inside.
  const wall = maze.obstacles.find((o) => o.type === 'wall' && o.points.some((q) => q[1] < b.min[1]));
  assert.ok(wall, 'a maze wall ends on the arena\'s floor');
  const end = wall.points.find((q) => q[1] < b.min[1]);
  const at = await worldToPage(page);
  const box = await page.locator(world).boundingBox();
  const px = (p) => at(p).map((v, k) => v - (k ? box.y : box.x));
  // Read once the static layer shows the maze (the inside point dark: the wall drawn there).
  const read = await page.evaluate(async ([inside, outside]) => {
    const c = document.querySelector('[data-testid="world"]');
    const dpr = c.width / c.clientWidth;
    const rgb = (q) => Array.from(c.getContext('2d').getImageData(Math.round(q[0] * dpr), Math.round(q[1] * dpr), 1, 1).data).slice(0, 3);
    for (let k = 0; k < 600 && rgb(inside)[0] > 100; k++) await new Promise((r) => requestAnimationFrame(r));
    return { inside: rgb(inside), outside: rgb(outside) };
  }, [px([end[0], b.min[1] + 0.3]), px(end)]);
  assert.ok(read.inside[0] < 100, `the wall inside the arena in full: ${read.inside}`);
  assert.ok(read.outside[0] > 150, `its cap past the floor faint: ${read.outside}`);
  // The SVG: the obstacles clipped to the arena, what pokes out again in a faint group clipped to the rest.
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('[data-testid="svg"]')]);
  const svg = await readFile(await dl.path(), 'utf8');
  assert.match(svg, /<g class="obstacles"[^>]* clip-path="url\(#arena\)">/);
  const faint = svg.match(/<g class="beyond-arena"[^>]* opacity="0\.2" clip-path="url\(#beyond\)">[^]*?<\/g>/)?.[0] ?? '';
  assert.ok((faint.match(/<polyline /g) ?? []).length >= 1, 'the walls that poke out, faint');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the maze generator fills the world with a connected maze that a run solves; undo brings the old world back', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  const old = await exported(page);
  await page.fill('[data-testid="maze-cols"]', '6');
  await page.fill('[data-testid="maze-rows"]', '5');
  await page.fill('[data-testid="maze-seed"]', '7');
  await page.click('[data-testid="maze-generate"]');
  const maze = await exported(page);
  assert.ok(maze.bounds, 'the maze has an arena');
  assert.ok(maze.obstacles.length >= 6, `${maze.obstacles.length} walls`);
  assert.notDeepEqual(maze.start, old.start);
  // The same parameters give the same maze (seeded).
  await page.click('[data-testid="maze-generate"]');
  assert.deepEqual((await exported(page)).obstacles, maze.obstacles, 'seeded: the same maze again');
  await page.click('[data-testid="undo"]');
  await page.click('[data-testid="undo"]');
  assert.deepEqual((await exported(page)).obstacles, old.obstacles, 'one undo step per generation');
  await page.click('[data-testid="redo"]');

  // Connected: Bug2 (complete wherever a path exists) reaches the goal.
  await page.selectOption('[data-testid="algorithm"]', 'bug2-left');
  await fullSpeed(page);
  const out = await runToEnd(page);
  assert.equal(out.status, 'reached', out.text);
  await shot(page, 'editor-generated-maze');

  // "Try to trap it" runs every algorithm to its end and reports each.
  await page.click('[data-testid="trap-run"]');
  await page.waitForSelector('[data-testid="trap-status"][data-state="done"]', { timeout: 60000 });
  const rows = await page.$$eval('[data-testid="trap-table"] tbody tr', (trs) =>
    trs.map((tr) => ({ algorithm: tr.dataset.algorithm, status: tr.dataset.status, steps: Number(tr.dataset.steps), stretch: tr.dataset.stretch })));
  assert.ok(rows.length >= 4, JSON.stringify(rows));
  for (const r of rows) assert.ok(['reached', 'unreachable', 'timeout', 'stopped'].includes(r.status), JSON.stringify(r));
  const bug = rows.find((r) => r.algorithm === 'bug2-left');
  assert.equal(bug.status, 'reached');
  assert.equal(bug.steps, out.steps, 'the same run as the page’s own');
  // The module computes the shortest path, so a run that reached has path ÷ shortest.
  assert.ok(bug.stretch !== undefined && Number(bug.stretch) >= 0.999, `Bug2's path ÷ shortest: ${bug.stretch}`);
  for (const r of rows) {
    if (r.stretch !== undefined) assert.ok(Number(r.stretch) >= 0.999, `path ÷ shortest ${r.stretch} ≥ 1`);
  }
  assert.match(await page.textContent('[data-testid="trap-status"]'), /Trapped|Nobody|Every/);
  await shot(page, 'editor-trap');
  // An edit afterwards marks the table as out of date.
  await page.click('[data-testid="undo"]');
  await page.waitForSelector('[data-testid="trap-status"][data-stale="true"]');
  assert.match(await page.textContent('[data-testid="trap-status"]'), /changed since/);
  assert.deepEqual(errors, []);
  await context.close();
});

test('shape editing: vertex drag, midpoint insert and rectangle resize change the exported geometry', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const sc = await exported(page);
  const at = await worldToPage(page);
  const [sx, sy] = sc.start;
  const scale = Number(await page.getAttribute(world, 'data-scale'));
  const tri = [[sx + 3, sy + 2], [sx + 5, sy + 2], [sx + 4, sy + 3.5]];
  await page.keyboard.press('p');
  for (const q of tri) await page.mouse.click(...at(q));
  await page.keyboard.press('Enter');
  const n0 = (await exported(page)).obstacles.length;
  assert.equal(n0, sc.obstacles.length + 1, 'the triangle was added');

  await page.keyboard.press('v');
  // Select it (click inside), then drag its second vertex by (+30 px, +40 px) on screen.
  await page.mouse.click(...at([sx + 4, sy + 2.4]));
  assert.equal(await page.getAttribute(world, 'data-selected'), '1');
  const v1 = at(tri[1]);
  await drag(page, v1, [v1[0] + 30, v1[1] + 40]);
  const poly = (await exported(page)).obstacles.at(-1);
  assert.equal(poly.type, 'polygon');
  assert.equal(poly.points.length, 3);
  assert.ok(Math.abs(poly.points[1][0] - (tri[1][0] + 30 / scale)) < 0.05, `x ${poly.points[1][0]}`);
  assert.ok(Math.abs(poly.points[1][1] - (tri[1][1] - 40 / scale)) < 0.05, `y ${poly.points[1][1]}`);
  assert.deepEqual(poly.points[0].map((v) => Math.round(v * 100) / 100), tri[0], 'the other vertices stay');

  // Dragging the midpoint of edge 0 (vertex 0 → vertex 1) inserts a vertex there.
  const mid = at([(poly.points[0][0] + poly.points[1][0]) / 2, (poly.points[0][1] + poly.points[1][1]) / 2]);
  await drag(page, mid, [mid[0], mid[1] + 30]);
  const poly4 = (await exported(page)).obstacles.at(-1);
  assert.equal(poly4.points.length, 4, 'a vertex was inserted');
  await page.click('[data-testid="undo"]');
  assert.equal((await exported(page)).obstacles.at(-1).points.length, 3, 'the insertion is one undo step');

  // A rectangle's corner handle resizes it.
  await page.keyboard.press('r');
  await drag(page, at([sx + 2, sy - 3]), at([sx + 4, sy - 2]));
  await page.keyboard.press('v');
  await page.mouse.click(...at([sx + 3, sy - 2.5]));
  const corner = at([sx + 4, sy - 2]);
  await drag(page, corner, [corner[0] + 2 * scale, corner[1]]);
  const rect = (await exported(page)).obstacles.at(-1);
  assert.equal(rect.type, 'rect');
  assert.ok(Math.abs(rect.max[0] - (sx + 6)) < 0.05 && Math.abs(rect.min[0] - (sx + 2)) < 0.05, JSON.stringify(rect));
  // The rotate handle sits 26 px above the top edge's middle; a quarter turn with Shift (15° steps) keeps a rectangle.
  const c = [(rect.min[0] + rect.max[0]) / 2, (rect.min[1] + rect.max[1]) / 2];
  const top = at([c[0], rect.max[1]]);
  await page.keyboard.down('Shift');
  await drag(page, [top[0], top[1] - 26], at([c[0] + 2, c[1] + 0.02]));
  await page.keyboard.up('Shift');
  const turned = (await exported(page)).obstacles.at(-1);
  assert.equal(turned.type, 'rect', JSON.stringify(turned));
  const w = turned.max[0] - turned.min[0];
  const h = turned.max[1] - turned.min[1];
  assert.ok(Math.abs(w - (rect.max[1] - rect.min[1])) < 1e-6 && Math.abs(h - (rect.max[0] - rect.min[0])) < 1e-6, `turned ${w} × ${h}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('rubber-band multi-select, Delete, and one undo step restores them all', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  const before = await exported(page);
  assert.equal(before.obstacles.length, 3);
  await page.keyboard.press('v');
  const at = await worldToPage(page);
  const [sx, sy] = before.start;
  const [gx] = before.goal;
  // From empty space above-left of the blocks to below-right of them, clear of start and goal.
  const box = await page.locator(world).boundingBox();
  const a = [at([sx + 0.6, 0])[0], box.y + 12];
  const b = [at([gx - 0.6, 0])[0], box.y + box.height - 12];
  assert.ok(Math.abs(at([sx, sy])[1] - a[1]) > 20, 'the band starts away from the start marker');
  await drag(page, a, b, 10);
  assert.equal(await page.getAttribute(world, 'data-selected'), '3', 'the band selected every block');
  // Shift-click toggles one out and back in.
  const first = before.obstacles[0];
  const c = first.type === 'polygon'
    ? first.points.reduce((m, q) => [m[0] + q[0] / first.points.length, m[1] + q[1] / first.points.length], [0, 0])
    : [(first.min[0] + first.max[0]) / 2, (first.min[1] + first.max[1]) / 2];
  await page.keyboard.down('Shift');
  await page.mouse.click(...at(c));
  assert.equal(await page.getAttribute(world, 'data-selected'), '2');
  await page.mouse.click(...at(c));
  await page.keyboard.up('Shift');
  assert.equal(await page.getAttribute(world, 'data-selected'), '3');
  await page.keyboard.press('Delete');
  assert.equal(await obstacleCount(page), 0);
  await page.click('[data-testid="undo"]');
  assert.deepEqual((await exported(page)).obstacles, before.obstacles, 'one undo step restores all three');

  // One eraser stroke across the three blocks: gone as the pointer passes, and back with one undo.
  await page.keyboard.press('e');
  const mids = before.obstacles.map((ob) => {
    const pts = ob.points ?? [ob.min, ob.max];
    return at(pts.reduce((m, q) => [m[0] + q[0] / pts.length, m[1] + q[1] / pts.length], [0, 0]));
  });
  await page.mouse.move(...mids[0]);
  await page.mouse.down();
  for (const m of mids.slice(1)) await page.mouse.move(m[0], m[1], { steps: 8 });
  await page.mouse.up();
  assert.equal(await obstacleCount(page), 0, 'the stroke erased every block');
  await page.click('[data-testid="undo"]');
  assert.deepEqual((await exported(page)).obstacles, before.obstacles, 'one undo step for the whole eraser stroke');
  await page.keyboard.press('v');

  // Copy and paste: the copies are offset and selected; Ctrl+D duplicates.
  await page.mouse.click(...at(c));
  await page.keyboard.press('Control+c');
  await page.keyboard.press('Control+v');
  assert.equal(await obstacleCount(page), 4);
  await page.keyboard.press('Control+d');
  assert.equal(await obstacleCount(page), 5);
  // Arrow keys nudge the selection (one undo step per press).
  const pre = (await exported(page)).obstacles.at(-1);
  await page.keyboard.press('ArrowUp');
  const post = (await exported(page)).obstacles.at(-1);
  const y = (ob) => (ob.type === 'polygon' ? ob.points[0][1] : ob.min[1]);
  assert.ok(Math.abs(y(post) - y(pre) - 0.1) < 1e-9, `nudged by 0.1 m (${y(pre)} → ${y(post)})`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('polygon drafts: a crossing polygon is refused and kept, fixed by a vertex drag; too few points get a message', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const sc = await exported(page);
  let at = await worldToPage(page);
  const [sx, sy] = sc.start;
  const n0 = sc.obstacles.length;
  await page.keyboard.press('p');
  // Two points and Enter: a message, nothing added, the draft kept.
  await page.mouse.click(...at([sx + 3, sy - 1]));
  await page.mouse.click(...at([sx + 5, sy - 1]));
  await page.keyboard.press('Enter');
  assert.match(await page.textContent(message), /at least 3 vertices/);
  assert.equal(await obstacleCount(page), n0);
  assert.equal(await page.getAttribute(world, 'data-draft'), '2');
  // (Messages sit over the top of the canvas, so the polygon is drawn below the start.)
  at = await worldToPage(page);
  // Two more points make a bow tie: edges 1 and 3 cross.
  await page.mouse.click(...at([sx + 3, sy - 3]));
  await page.mouse.click(...at([sx + 5, sy - 3]));
  await page.keyboard.press('Enter');
  assert.match(await page.textContent(message), /cross/);
  assert.equal(await obstacleCount(page), n0, 'the crossing polygon was not added');
  assert.equal(await page.getAttribute(world, 'data-draft'), '4', 'the draft survived the refusal');
  at = await worldToPage(page);
  // Drag the last vertex to the far left: the ring (3,−1) → (5,−1) → (3,−3) → (2,−3) no longer crosses itself.
  await drag(page, at([sx + 5, sy - 3]), at([sx + 2, sy - 3]));
  assert.equal(await page.getAttribute(world, 'data-draft'), '4', 'dragging a vertex adds none');
  await page.keyboard.press('Enter');
  assert.equal(await obstacleCount(page), n0 + 1, 'the fixed draft closed');
  assert.equal(await page.getAttribute(world, 'data-draft'), '0');
  const poly = (await exported(page)).obstacles.at(-1);
  assert.equal(poly.points.length, 4);

  // A click with the freehand wall tool adds no invisible dot: it explains instead.
  await page.keyboard.press('w');
  at = await worldToPage(page);
  await page.mouse.click(...at([sx + 7, sy + 1]));
  assert.match(await page.textContent(message), /drawn by dragging/);
  assert.equal(await obstacleCount(page), n0 + 1);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a refused edit\'s message goes when Run starts the world as it is (it stayed over the canvas for the whole run)', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const n = await obstacleCount(page);
  // A rectangle drawn over the start is refused, saying so.
  const s = await canvasPoint(page, 'start-px');
  const box = await page.locator(world).boundingBox();
  await page.click('[data-testid="tool-rect"]');
  await drag(page, [box.x + s[0] - 30, box.y + s[1] - 30], [box.x + s[0] + 30, box.y + s[1] + 30]);
  await page.waitForSelector(`${message}:not([hidden])`);
  assert.match(await page.textContent(message), /refused: start/);
  assert.equal(await obstacleCount(page), n);
  await page.click('[data-testid="run"]');
  await page.waitForSelector(`${status}[data-phase="running"], ${status}[data-phase="finished"]`);
  assert.equal(await page.isVisible(message), false, 'the refusal is gone once the run starts');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a paint cell size out of range is refused saying so, and the message goes when a good one is taken', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  const cell = '[data-testid="cell-size"]';
  await page.fill(cell, '0.01');
  await page.press(cell, 'Enter');
  await page.waitForSelector(`${message}:not([hidden])`);
  assert.match(await page.textContent(message), /cell size: must be a number from 0\.05 to 10 m \(got "0\.01"\)/);
  assert.equal(await page.inputValue(cell), '0.5', 'the old size is kept');
  await page.fill(cell, '0.25');
  await page.press(cell, 'Enter');
  await page.waitForSelector(`${message}[hidden]`, { state: 'attached' });
  assert.equal(await page.inputValue(cell), '0.25');
  assert.deepEqual(errors, []);
  await context.close();
});

test('live mode: dragging the goal after a run ended re-runs at once, without pressing Run', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await fullSpeed(page);
  const first = await runToEnd(page);
  assert.equal(first.status, 'reached', first.text);
  // Record every phase the status goes through from now on.
  await page.evaluate(() => {
    const el = document.querySelector('[data-testid="status"]');
    window.phases = [];
    new MutationObserver(() => window.phases.push(el.dataset.phase)).observe(el, { attributes: true, attributeFilter: ['data-phase'] });
  });
  const goal = await canvasPoint(page, 'goal');
  const g = await page.locator(world).boundingBox().then(async (box) => {
    const px = await canvasPoint(page, 'goal-px');
    return [box.x + px[0], box.y + px[1]];
  });
  await page.mouse.move(g[0], g[1]);
  await page.mouse.down();
  await page.mouse.move(g[0] - 20, g[1] + 25, { steps: 5 });
  // Mid-drag, the run has already started over.
  const during = await page.evaluate(() => window.phases.slice());
  assert.ok(during.includes('running'), `phases during the drag: ${during}`);
  await page.mouse.move(g[0] - 40, g[1] + 50, { steps: 5 });
  await page.mouse.up();
  const moved = await canvasPoint(page, 'goal');
  assert.ok(Math.hypot(moved[0] - goal[0], moved[1] - goal[1]) > 0.3, `goal moved ${goal} → ${moved}`);
  await page.waitForSelector(`${status}[data-phase="finished"]`, { timeout: 60000 });
  const second = await page.$eval(status, (el) => ({ status: el.dataset.status, steps: Number(el.dataset.steps) }));
  assert.equal(second.status, 'reached');
  assert.notEqual(second.steps, first.steps, 'a new run, to the new goal');
  // Nobody pressed Run (the test never clicks it); after the end Run stays
  // available to start over (issue 12), so it is enabled, titled "Run again".
  assert.match(await page.getAttribute('[data-testid="run"]', 'title'), /again/);
  // The drag is one undo step, and undoing it in live mode re-runs too.
  await page.click('[data-testid="undo"]');
  assert.equal((await canvasPoint(page, 'goal')).join(), goal.join());
  await page.waitForSelector(`${status}[data-phase="finished"]`, { timeout: 60000 });
  assert.equal(Number(await page.getAttribute(status, 'data-steps')), first.steps, 'the original run again');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the maze fields show what the maze is made with: 2.5 columns are generated, and shown, as 3; a refused field is marked invalid and focused', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await page.fill('[data-testid="maze-cols"]', '2.5');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /Maze 3×5 generated/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.equal(await page.inputValue('[data-testid="maze-cols"]'), '3', 'the field says 3, as the maze and its message do');
  assert.equal(await page.inputValue('[data-testid="preset-cols"]'), '3', 'and the preset panel');
  // Out of range (the message is the next test's): the field is marked for screen readers and focused, and the world kept.
  const obstacles = await page.getAttribute(world, 'data-obstacles');
  await page.fill('[data-testid="maze-cols"]', '50');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /maze columns: 50 is out of range/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.equal(await page.getAttribute('[data-testid="maze-cols"]', 'aria-invalid'), 'true');
  assert.equal(await page.evaluate(() => document.activeElement.dataset.testid), 'maze-cols');
  assert.equal(await page.getAttribute(world, 'data-obstacles'), obstacles);
  await page.fill('[data-testid="maze-cols"]', '4');
  assert.equal(await page.getAttribute('[data-testid="maze-cols"]', 'aria-invalid'), null, 'typing clears the mark');
  await page.fill('[data-testid="maze-braid"]', '');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /maze loops: "" is not a number/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.equal(await page.getAttribute('[data-testid="maze-braid"]', 'aria-invalid'), 'true');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the keyboard alone selects one obstacle: Tab onto the canvas (one stop), Enter, then Tab / Shift+Tab through the obstacles with a focus ring, arrows move it, Delete removes it; said in a live region', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  // Save JSON clicked from script (a pointer's click would take the focus off the canvas).
  const saved = async () => {
    const [dl] = await Promise.all([page.waitForEvent('download'), page.$eval('[data-testid="save"]', (b) => b.click())]);
    return JSON.parse(await readFile(await dl.path(), 'utf8'));
  };
  const before = (await saved()).obstacles;
  assert.equal(before.length, 3);
  const live = () => page.textContent('[data-testid="world-live"]');
  const selected = () => page.getAttribute(world, 'data-selected');
  const focused = () => page.evaluate(() => document.activeElement?.dataset.testid ?? document.activeElement?.id);
  // From the control before it, Tab reaches the canvas (nothing selected yet: the live region says how to go on).
  await page.focus('[data-testid="compare"]');
  await page.keyboard.press('Tab');
  assert.equal(await focused(), 'world');
  assert.equal(await selected(), '0');
  assert.match(await live(), /3 obstacles.*Enter selects the first/);
  // The canvas shows its focus (an outline).
  assert.notEqual(await page.$eval(world, (c) => getComputedStyle(c).outlineStyle), 'none');
  // One stop of the Tab order: with nothing selected, Tab goes on past it, and Shift+Tab comes back.
  await page.keyboard.press('Tab');
  assert.notEqual(await focused(), 'world');
  await page.keyboard.press('Shift+Tab');
  assert.equal(await focused(), 'world');
  assert.equal(await selected(), '0');
  const blank = await page.locator(world).screenshot();
  await page.keyboard.press('Enter');
  assert.equal(await focused(), 'world');
  assert.equal(await selected(), '1');
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 0: rect');
  assert.match(await live(), /^Obstacle 0 \(1 of 3\): rectangle 1\.5 × 3 m/);
  // The focus ring (the accent blue, #1f6fd1) around the selected obstacle: pixels that were not there before.
  const ringed = await page.locator(world).screenshot();
  const blue = async (png) => page.evaluate(async (b64) => {
    const bmp = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const c = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d');
    c.drawImage(bmp, 0, 0);
    const d = c.getImageData(6, 6, bmp.width - 12, bmp.height - 12).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 31) < 25 && Math.abs(d[i + 1] - 111) < 25 && Math.abs(d[i + 2] - 209) < 25) n += 1;
    return n;
  }, png.toString('base64'));
  const ring = (await blue(ringed)) - (await blue(blank));
  assert.ok(ring > 200, `a focus ring is drawn around the obstacle (${ring} accent pixels more)`);
  await page.keyboard.press('Tab');
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 1: rect');
  await page.keyboard.press('Shift+Tab');
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 0: rect');
  await page.keyboard.press('Tab');
  // Arrows move the one obstacle chosen (0.1 m up), Delete removes it, and the next Tab takes the one after it.
  await page.keyboard.press('ArrowUp');
  assert.match(await live(), /Moved/);
  let now = (await saved()).obstacles;
  assert.ok(Math.abs(now[1].min[1] - before[1].min[1] - 0.1) < 1e-9, 'obstacle 1 moved up 0.1 m');
  assert.deepEqual(now[0], before[0]);
  assert.deepEqual(now[2], before[2]);
  await page.keyboard.press('Delete');
  assert.match(await live(), /Obstacle 1 deleted; 2 left/);
  now = (await saved()).obstacles;
  assert.deepEqual(now, [before[0], before[2]]);
  await page.keyboard.press('Tab');
  assert.deepEqual((await saved()).obstacles[1], before[2]);
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 1: rect', 'the obstacle after the deleted one');
  // After the last obstacle come the start and the goal, then Tab leaves the canvas (no keyboard trap); back on it, Enter, Tab, then Esc: Tab leaves it too.
  await page.keyboard.press('Tab');
  assert.equal(await page.getAttribute(world, 'data-key-marker'), 'start');
  await page.keyboard.press('Tab');
  assert.equal(await page.getAttribute(world, 'data-key-marker'), 'goal');
  await page.keyboard.press('Tab');
  assert.notEqual(await focused(), 'world', 'no keyboard trap: Tab goes on to the page');
  assert.equal(await selected(), '0');
  await page.keyboard.press('Shift+Tab');
  assert.equal(await focused(), 'world');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 1: rect');
  await page.keyboard.press('Escape');
  assert.equal(await selected(), '0');
  assert.match(await live(), /Selection cleared/);
  await page.keyboard.press('Tab');
  assert.notEqual(await focused(), 'world');
  // Undo (the toolbar's button, by keyboard) puts both edits back.
  await page.focus('[data-testid="undo"]');
  await page.keyboard.press('Enter');
  await page.keyboard.press('Enter');
  assert.deepEqual((await saved()).obstacles, before);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a maze field out of its range is refused by the name the field shows, and the smallest cell makes a maze', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await page.fill('[data-testid="maze-cols"]', '50');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /maze columns: 50 is out of range \[2, 40\]/.test(document.querySelector('[data-testid="message"]').textContent));
  await page.fill('[data-testid="maze-cols"]', '4');
  await page.fill('[data-testid="maze-braid"]', '-1');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /maze loops: -1 is out of range \[0, 1\]/.test(document.querySelector('[data-testid="message"]').textContent));
  // The cell field at its minimum with the default wall thickness: walls are thinned, not refused.
  await page.fill('[data-testid="maze-braid"]', '0');
  await page.fill('[data-testid="maze-cell"]', '1.25');
  await page.click('[data-testid="maze-generate"]');
  await page.waitForFunction(() => /Maze 4×5 generated/.test(document.querySelector('[data-testid="message"]').textContent));
  assert.deepEqual(errors, []);
  await context.close();
});

test('the keyboard alone moves the start and the goal: after the last obstacle Tab selects S, then G; arrows move them, one undo step each', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  const live = () => page.textContent('[data-testid="world-live"]');
  const marker = () => page.getAttribute(world, 'data-key-marker');
  const start = await canvasPoint(page, 'start');
  const goal = await canvasPoint(page, 'goal');
  await page.focus(world);
  await page.keyboard.press('Enter');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.equal(await marker(), 'start');
  assert.equal(await page.getAttribute(world, 'data-selected'), '0');
  assert.match(await live(), /^Start S at \(/);
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowDown');
  const moved = await canvasPoint(page, 'start');
  assert.ok(Math.abs(moved[0] - start[0]) < 1e-9 && Math.abs(moved[1] - (start[1] - 0.2)) < 1e-6, `the start went down 0.2 m: ${moved}`);
  assert.match(await live(), /^Start moved to/);
  await page.keyboard.press('Delete');
  assert.match(await live(), /cannot be deleted/);
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '3');
  await page.keyboard.press('Tab');
  assert.equal(await marker(), 'goal');
  await page.keyboard.press('Shift+ArrowLeft');
  const g2 = await canvasPoint(page, 'goal');
  assert.ok(Math.abs(g2[0] - (goal[0] - 1)) < 1e-6, `Shift+arrow moves the goal 1 m: ${g2}`);
  // Shift+Tab goes back to the start, Tab twice leaves the canvas (past the goal).
  await page.keyboard.press('Shift+Tab');
  assert.equal(await marker(), 'start');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Tab');
  assert.notEqual(await page.evaluate(() => document.activeElement?.dataset.testid), 'world');
  assert.equal(await marker(), '');
  // Three presses, three undo steps: the goal comes back first, then the start's two moves.
  await page.focus('[data-testid="undo"]');
  await page.keyboard.press('Enter');
  assert.deepEqual(await canvasPoint(page, 'goal'), goal);
  await page.keyboard.press('Enter');
  await page.keyboard.press('Enter');
  assert.deepEqual(await canvasPoint(page, 'start'), start);
  assert.deepEqual(errors, []);
  await context.close();
});

test('the keyboard alone draws: with the rectangle or circle tool, Enter on the canvas adds one at the centre of the view, selected, and the arrows place it', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.focus(world);
  await page.keyboard.press('r');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '4');
  assert.equal(await page.getAttribute(world, 'data-selected'), '1');
  assert.match(await page.textContent('[data-testid="world-live"]'), /^Added: Obstacle 3 \(4 of 4\): rectangle 1 × 1 m/);
  await page.keyboard.press('Shift+ArrowUp');
  assert.match(await page.textContent('[data-testid="world-live"]'), /^Moved/);
  await page.keyboard.press('c');
  await page.keyboard.press('Enter');
  assert.equal(await page.getAttribute(world, 'data-obstacles'), '5');
  assert.match(await page.textContent('[data-testid="world-live"]'), /circle of radius 0\.5 m/);
  assert.equal(await page.textContent('[data-testid="obstacle-title"]'), 'obstacle 4: circle');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the keyboard alone draws a polygon and a wall and types their points: Enter with P or W adds one, F2 goes to its coordinates, a changed field reshapes it (validated, one undo step), Esc goes back', async () => {
  const { page, context, errors } = await openPage(env);
  await demoReady(page);
  await choosePreset(page, 'empty');
  const n0 = await obstacleCount(page);
  const [sx, sy] = (await exported(page)).start;
  const live = () => page.textContent('[data-testid="world-live"]');
  await page.focus(world);
  await page.keyboard.press('p');
  await page.keyboard.press('Enter');
  assert.equal(await obstacleCount(page), n0 + 1);
  assert.match(await live(), /^Added: Obstacle \d+ \(\d+ of \d+\): polygon of 3 vertices.*F2 types its points/);
  // F2: the focus goes to the selected obstacle's vertices.
  await page.keyboard.press('F2');
  const points = page.locator('[data-testid="shape-points"]');
  assert.equal(await points.evaluate((el) => el === document.activeElement), true, 'F2 focuses the vertices field');
  const quad = [[sx + 2, sy + 1], [sx + 4, sy + 1], [sx + 4, sy + 3], [sx + 2, sy + 3]];
  await page.keyboard.press('Control+a');
  await page.keyboard.type(quad.map((p) => p.join(', ')).join('; '));
  await page.keyboard.press('Tab');
  let poly = (await exported(page)).obstacles.at(-1);
  assert.equal(poly.type, 'polygon');
  assert.deepEqual(poly.points, quad, 'the typed vertices are the polygon');
  assert.match(await live(), /^Changed: Obstacle \d+ .*polygon of 4 vertices/);
  // A refused shape (crossing edges) names the field and changes nothing.
  await points.fill(`${sx + 2}, ${sy + 1}; ${sx + 4}, ${sy + 3}; ${sx + 4}, ${sy + 1}; ${sx + 2}, ${sy + 3}`);
  await points.dispatchEvent('change');
  await page.locator('[data-testid="shape-error"]').waitFor({ state: 'visible' });
  assert.match(await page.textContent('[data-testid="shape-error"]'), /obstacles\[\d+\]/);
  assert.deepEqual((await exported(page)).obstacles.at(-1).points, quad);
  // Esc in the field: back to the world, the polygon still selected.
  await points.focus();
  await page.keyboard.press('Escape');
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.testid), 'world');
  assert.equal(await page.getAttribute(world, 'data-selected'), '1');
  // Undo takes the typed reshape back (one step): the triangle again.
  await page.keyboard.press('Control+z');
  poly = (await exported(page)).obstacles.at(-1);
  assert.equal(poly.points.length, 3);

  // The wall tool: Enter adds a 2 m wall; its thickness and points are typed the same way.
  await page.focus(world);
  await page.keyboard.press('Escape');
  await page.keyboard.press('w');
  await page.keyboard.press('Enter');
  assert.equal(await obstacleCount(page), n0 + 2);
  assert.match(await live(), /wall of 2 points, 0\.2 m thick/);
  await page.keyboard.press('F2');
  await page.keyboard.press('Control+a');
  await page.keyboard.type(`${sx + 1}, ${sy - 1}; ${sx + 1}, ${sy + 4}; ${sx + 6}, ${sy + 4}`);
  await page.keyboard.press('Tab');
  await page.locator('[data-testid="shape-thickness"]').fill('0.3');
  await page.keyboard.press('Tab');
  const wall = (await exported(page)).obstacles.at(-1);
  assert.equal(wall.type, 'wall');
  assert.deepEqual(wall.points, [[sx + 1, sy - 1], [sx + 1, sy + 4], [sx + 6, sy + 4]]);
  assert.equal(wall.thickness, 0.3);
  // Painted cells have no coordinates: F2 says how to edit them and leaves the focus on the world.
  await page.focus(world);
  await page.keyboard.press('Escape');
  await page.keyboard.press('b');
  const box = await page.locator(world).boundingBox();
  await page.mouse.move(box.x + 40, box.y + box.height - 60);
  await page.mouse.down();
  await page.mouse.move(box.x + 90, box.y + box.height - 60, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.press('v');
  await page.focus(world);
  for (let k = 0; k < 10 && !/grid of/.test(await live()); k++) await page.keyboard.press(k === 0 ? 'Enter' : 'Tab');
  assert.match(await live(), /grid of/, 'the painted cells selected');
  await page.keyboard.press('F2');
  assert.match(await live(), /painted cells: edit them with the paint tool/);
  assert.equal(await page.evaluate(() => document.activeElement?.dataset.testid), 'world');
  await shot(page, 'editor-keyboard-polygon-wall');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a typed shape is validated by the runs\' own setters, not by a list of the whole world\'s problems first (a second build of a large map)', async () => {
  const { page, context, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await choosePreset(page, 'blocks');
  await page.evaluate(() => {
    const app = window.munavBench;
    const mod = app.mod;
    window.validations = 0;
    app.mod = { ...mod, validateScenario: (sc) => { window.validations += 1; return mod.validateScenario(sc); } };
  });
  await page.focus(world);
  await page.keyboard.press('Enter');
  await page.keyboard.press('F2');
  await page.keyboard.press('Control+a');
  await page.keyboard.type('6, 3');
  await page.keyboard.press('Tab');
  await page.waitForFunction(() => /^Changed: /.test(document.querySelector('[data-testid="world-live"]').textContent));
  // And a refusal still names the field.
  const max = page.locator('[data-testid="shape-max"]');
  await max.fill('1, 1');
  await max.dispatchEvent('change');
  await page.locator('[data-testid="shape-error"]').waitFor({ state: 'visible' });
  assert.match(await page.textContent('[data-testid="shape-error"]'), /^obstacles\[0\]/);
  assert.equal(await page.evaluate(() => window.validations), 0);
  assert.deepEqual(errors, []);
  await context.close();
});
