// Unit tests of the editor's DOM-free modules (paint cells, shape editing,
// the run-everything loop of "Try to trap it"), run under Node.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  cellKey, cellsAlongSegment, emitCells, readCells, applyStroke, cellsNear, isPainted,
} from '../../www/paint.js';
import { handlesOf, dragHandle, rotateObstacle, crossingEdges, segmentsCross } from '../../www/shapes.js';
import { runAll, omegaOf, stretchOf } from '../../www/trap.js';
import { gridBits, encodeCells, gridRects, gridHits, clearCellsAt } from '../../www/grid.js';
import { hitsObstacle, obstacleBox, translateObstacle, cutWall, eventsAfterEdit } from '../../www/geometry.js';

test('a drag paints an unbroken 4-connected run of cells', () => {
  const run = cellsAlongSegment([0.1, 0.1], [2.3, 0.2], 0.5);
  assert.deepEqual(run, [[0, 0], [1, 0], [2, 0], [3, 0], [4, 0]]);
  const diag = cellsAlongSegment([0.1, 0.1], [1.3, 1.2], 0.5);
  assert.deepEqual(diag.at(0), [0, 0]);
  assert.deepEqual(diag.at(-1), [2, 2]);
  for (let k = 1; k < diag.length; k++) {
    const d = Math.abs(diag[k][0] - diag[k - 1][0]) + Math.abs(diag[k][1] - diag[k - 1][1]);
    assert.equal(d, 1, 'each step moves to a side neighbour');
  }
  // Negative coordinates: floor, not truncation.
  assert.deepEqual(cellsAlongSegment([-0.1, -0.1], [-0.2, -0.3], 0.5), [[-1, -1]]);
  assert.equal(cellsAlongSegment([0, 0], [0, 0], 0.5).length, 1);
});

test('cells are emitted as merged rectangles and read back exactly', () => {
  const cells = new Set();
  for (let i = 0; i < 20; i++) cells.add(cellKey(i, 3));
  for (let j = 0; j < 3; j++) cells.add(cellKey(0, j));
  const rects = emitCells(cells, 0.5);
  assert.deepEqual(rects, [
    { type: 'rect', min: [0, 0], max: [0.5, 1.5] },
    { type: 'rect', min: [0, 1.5], max: [10, 2] },
  ]);
  const back = readCells([{ type: 'circle', center: [9, 9], radius: 1 }, ...rects], 0.5);
  assert.deepEqual([...back.cells].sort(), [...cells].sort());
  assert.deepEqual(back.rest, [{ type: 'circle', center: [9, 9], radius: 1 }]);
  // A 0.1 m cell size sees the same rectangles as 5 × 5 blocks of its cells.
  assert.equal(readCells(rects, 0.1).cells.size, 25 * 23);
  assert.ok(!isPainted({ type: 'rect', min: [0.2, 0], max: [1, 1] }, 0.5), 'off the grid: a shape, not paint');
});

test('grid obstacle cells: the example of the format, and a round trip', () => {
  // The core's example: 4 × 2, bottom row 1 0 0 0, top row 1 1 1 1 → byte 0xF1 → "8Q==".
  const ex = { type: 'grid', origin: [1, 2], resolution: 0.5, width: 4, height: 2, cells: '8Q==' };
  assert.deepEqual([...gridBits(ex)], [0xf1]);
  assert.equal(encodeCells(4, 2, (c, r) => r === 1 || c === 0), '8Q==');
  assert.deepEqual(gridRects(ex), [
    { min: [1, 2], max: [1.5, 2.5] },
    { min: [1, 2.5], max: [3, 3] },
  ]);
  assert.ok(gridHits(ex, [1.2, 2.2]));
  assert.ok(!gridHits(ex, [2.2, 2.2]), 'a free cell');
  assert.ok(gridHits(ex, [1.6, 2.2], 0.15), 'within slack of an occupied cell');
  assert.ok(hitsObstacle(ex, [2.9, 2.9]));
  assert.deepEqual(obstacleBox(ex), { min: [1, 2], max: [3, 3] });
  assert.deepEqual(translateObstacle(ex, 1, -1).origin, [2, 1]);
  assert.equal(gridBits({ ...ex, cells: 'not base64!' }), null, 'malformed cells: null, no throw');
  // The eraser clears the cells under it; a free cell changes nothing; the last cell leaves no grid.
  const cleared = clearCellsAt(ex, [2.2, 2.7]);
  assert.equal(cleared.cells, encodeCells(4, 2, (c, r) => (r === 1 ? c !== 2 : c === 0)));
  assert.equal(clearCellsAt(ex, [2.2, 2.2]), ex);
  const one = { ...ex, cells: encodeCells(4, 2, (c, r) => c === 0 && r === 0) };
  assert.equal(clearCellsAt(one, [1.1, 2.1]), null);
  // Painted cells as one grid and back; an aligned grid of another size is a shape.
  const cells = new Set([cellKey(-2, 1), cellKey(3, 1), cellKey(3, 4)]);
  const [grid] = emitCells(cells, 0.5, 'grid');
  assert.deepEqual({ ...grid, cells: undefined }, { type: 'grid', origin: [-1, 0.5], resolution: 0.5, width: 6, height: 4, cells: undefined });
  assert.deepEqual([...readCells([grid], 0.5).cells].sort(), [...cells].sort());
  assert.equal(readCells([grid], 0.25).cells.size, 0);
  assert.deepEqual(emitCells(new Set(), 0.5, 'grid'), []);
  const erased = applyStroke([grid], 0.5, new Set([cellKey(-2, 1)]), true, [], 0, 'grid');
  assert.deepEqual(erased.obstacles[0].origin, [1.5, 0.5], 'the grid shrinks to the cells left');
});

test('a stroke paints or erases cells, and keeps start and goal free', () => {
  const stroke = new Set([cellKey(0, 0), cellKey(1, 0), cellKey(2, 0)]);
  const painted = applyStroke([], 1, stroke, false, [[1.5, 0.5]], 0.1);
  assert.equal(painted.skipped, 1, 'the cell under the start stays free');
  assert.deepEqual(painted.obstacles, [
    { type: 'rect', min: [0, 0], max: [1, 1] },
    { type: 'rect', min: [2, 0], max: [3, 1] },
  ]);
  const erased = applyStroke(painted.obstacles, 1, new Set([cellKey(0, 0)]), true);
  assert.ok(erased.changed);
  assert.deepEqual(erased.obstacles, [{ type: 'rect', min: [2, 0], max: [3, 1] }]);
  const nothing = applyStroke(erased.obstacles, 1, new Set([cellKey(7, 7)]), true);
  assert.equal(nothing.changed, false);
  assert.equal(nothing.obstacles, erased.obstacles, 'no change: the same list');
  // A robot on a cell corner touches all four cells around it.
  assert.deepEqual(cellsNear([1, 1], 0.1, 0.5).sort(), ['1,1', '1,2', '2,1', '2,2']);
});

test('shape handles: vertices, midpoints, rectangle sides, circle radius', () => {
  const tri = { type: 'polygon', points: [[0, 0], [2, 0], [1, 2]] };
  const hs = handlesOf(tri);
  assert.equal(hs.filter((h) => h.kind === 'vertex').length, 3);
  assert.equal(hs.filter((h) => h.kind === 'mid').length, 3, 'a ring has as many edges as vertices');
  assert.equal(handlesOf({ type: 'wall', points: [[0, 0], [1, 0], [1, 1]], thickness: 0.2 }).filter((h) => h.kind === 'mid').length, 2);
  const moved = dragHandle(tri, hs[1], [3, 1]);
  assert.deepEqual(moved.points, [[0, 0], [3, 1], [1, 2]]);
  assert.deepEqual(tri.points[1], [2, 0], 'the original is not changed');
  const mid = hs.find((h) => h.kind === 'mid' && h.index === 2);
  assert.deepEqual(mid.at, [0.5, 1]);
  assert.deepEqual(dragHandle(tri, mid, [0, 2]).points, [[0, 0], [2, 0], [1, 2], [0, 2]]);
  const rect = { type: 'rect', min: [0, 0], max: [2, 1] };
  const east = handlesOf(rect).find((h) => h.sx === 1 && h.sy === 0);
  assert.deepEqual(dragHandle(rect, east, [5, 9]), { type: 'rect', min: [0, 0], max: [5, 1] }, 'a side handle moves one side');
  assert.deepEqual(dragHandle(rect, east, [-1, 0]), { type: 'rect', min: [-1, 0], max: [0, 1] }, 'past the other side: flipped');
  const circle = { type: 'circle', center: [1, 1], radius: 1 };
  assert.equal(dragHandle(circle, handlesOf(circle)[0], [1, 4]).radius, 3);
});

test('rotation: a quarter turn keeps a rectangle, other angles make a polygon', () => {
  const rect = { type: 'rect', min: [0, 0], max: [2, 1] };
  assert.deepEqual(rotateObstacle(rect, [1, 0.5], Math.PI / 2), { type: 'rect', min: [0.5, -0.5], max: [1.5, 1.5] });
  const poly = rotateObstacle(rect, [1, 0.5], Math.PI / 6);
  assert.equal(poly.type, 'polygon');
  assert.equal(poly.points.length, 4);
  const d = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  assert.ok(Math.abs(d(poly.points[0], poly.points[1]) - 2) < 1e-8 && Math.abs(d(poly.points[1], poly.points[2]) - 1) < 1e-8);
  assert.deepEqual(rotateObstacle({ type: 'circle', center: [2, 0], radius: 1 }, [0, 0], Math.PI).center, [-2, 0]);
});

test('crossing edges of a polygon draft', () => {
  assert.ok(segmentsCross([0, 0], [2, 2], [0, 2], [2, 0]));
  assert.ok(!segmentsCross([0, 0], [1, 0], [0, 1], [1, 1]));
  assert.deepEqual([...crossingEdges([[0, 0], [2, 0], [0, 2], [2, 2]], true)].sort(), [1, 3], 'a bow tie');
  assert.equal(crossingEdges([[0, 0], [2, 0], [2, 2], [0, 2]], true).size, 0, 'a square');
  assert.equal(crossingEdges([[0, 0], [2, 0], [0, 2], [2, 2]], false).size, 0, 'open: the closing edge is not there yet');
  assert.deepEqual([...crossingEdges([[0, 0], [2, 0], [1, 0]], false)].sort(), [0, 1], 'folding back onto itself');
});

/** A stand-in for the module's Simulation: reaches after `need` steps (or never). */
function fakeModule(needs) {
  return {
    Simulation: class {
      constructor(scenario, algorithm) {
        this.algorithm = algorithm;
        this.need = needs[algorithm];
        this.done = 0;
        this.freed = false;
        fakeModule.made.push(this);
      }
      step(n) {
        const k = this.need === Infinity ? n : Math.min(n, this.need - this.done);
        this.done += k;
        return k;
      }
      status() {
        return this.done >= this.need ? 'reached' : 'running';
      }
      outcome() {
        return { steps: this.done, path_length: this.done * 0.05 };
      }
      scenario() {
        return {};
      }
      free() {
        this.freed = true;
      }
    },
    // As the package's: asynchronous (it loads the maps module).
    async shortestLength() {
      fakeModule.shortestCalls += 1;
      return 10;
    },
  };
}
fakeModule.made = [];
fakeModule.shortestCalls = 0;

test('try to trap it: every run to its end, a bounded time, Ω and path ÷ shortest', async () => {
  fakeModule.made = [];
  fakeModule.shortestCalls = 0;
  const mod = fakeModule({ munav: 300, 'bug2-left': 400, 'bug2-right': 600, apf: Infinity });
  let progress = 0;
  const rows = await runAll(mod, {}, ['munav', 'bug2-left', 'bug2-right', 'apf'], {}, {
    timeLimitMs: 150,
    onProgress: () => {
      progress += 1;
    },
  });
  assert.ok(progress >= 2, 'progress reported between slices');
  assert.deepEqual(rows.map((r) => [r.algorithm, r.status, r.stopped]), [
    ['munav', 'reached', false], ['bug2-left', 'reached', false], ['bug2-right', 'reached', false], ['apf', 'running', true],
  ]);
  assert.deepEqual(rows.slice(0, 3).map((r) => r.steps), [300, 400, 600]);
  assert.ok(fakeModule.made.every((s) => s.freed), 'every Simulation freed');
  const omega = omegaOf(rows);
  assert.equal(omega[0], 300 / 500);
  assert.equal(omega[3], null, 'no Ω for a run that did not reach');
  assert.equal(stretchOf(rows[0]), 1.5);
  assert.equal(fakeModule.shortestCalls, 1, 'the shortest path is asked for once per world');
  assert.equal(stretchOf(rows[3]), null);
  assert.deepEqual(omegaOf(rows.map((r) => (r.algorithm === 'bug2-right' ? { ...r, reached: false } : r))), [null, null, null, null]);
  // An abort stops at the next slice.
  const controller = new AbortController();
  controller.abort();
  const stopped = await runAll(mod, {}, ['apf'], {}, { signal: controller.signal });
  assert.equal(stopped[0].stopped, true);
});

test('cutWall: a stroke across a wall leaves the pieces either side, clear of the stroke; elsewhere the wall itself', () => {
  const wall = { type: 'wall', points: [[0, 0], [4, 0], [4, 3]], thickness: 0.2, name: 'w' };
  // Far from it: the very object.
  assert.equal(cutWall(wall, [[2, 2]], 0.05), wall);
  // Across the first segment at x = 1: two pieces, the second keeping the corner vertex.
  const pieces = cutWall(wall, [[1, 0.3], [1, 0], [1, -0.3]], 0.05);
  assert.equal(pieces.length, 2);
  for (const p of pieces) {
    assert.equal(p.thickness, 0.2);
    assert.equal(p.name, 'w');
    assert.ok(p.points.length >= 2);
  }
  const [a, b] = pieces;
  assert.deepEqual(a.points[0], [0, 0]);
  assert.deepEqual(b.points.slice(-2), [[4, 0], [4, 3]]);
  // The gap: each piece's end is more than thickness / 2 + slack from the stroke, and within a step (5 cm) of that.
  const gapA = 1 - a.points.at(-1)[0];
  const gapB = b.points[0][0] - 1;
  for (const gap of [gapA, gapB]) assert.ok(gap > 0.15 && gap <= 0.15 + 0.05 + 1e-9, `gap ${gap}`);
  // No point of what is left is under the stroke (its body clears the stroke's points by about the slack).
  for (const p of pieces) for (const s of [[1, 0.3], [1, 0], [1, -0.3]]) assert.ok(!hitsObstacle(p, s, 0.04), JSON.stringify(p.points));
  // A stroke over the whole wall leaves nothing; over its end, one piece.
  const all = [];
  for (let x = 0; x <= 4; x += 0.05) all.push([x, 0]);
  for (let y = 0; y <= 3; y += 0.05) all.push([4, y]);
  assert.deepEqual(cutWall(wall, all, 0.05), []);
  const end = cutWall(wall, [[4, 3]], 0.05);
  assert.equal(end.length, 1);
  assert.ok(end[0].points.at(-1)[1] < 3 - 0.15);
  // A one-point wall under the stroke goes; a long wall is followed at a coarser step, in at most 20 000 points.
  assert.deepEqual(cutWall({ type: 'wall', points: [[0, 0]], thickness: 0.2 }, [[0.1, 0]], 0.05), []);
  const long = cutWall({ type: 'wall', points: [[0, 0], [5000, 0]], thickness: 0.2 }, [[2500, 0]], 1);
  assert.equal(long.length, 2);
  assert.ok(long[0].points.at(-1)[0] < 2500 - 1.1 && long[0].points.at(-1)[0] > 2500 - 1.1 - 0.25);
});

test('eventsAfterEdit: remove_obstacle events follow their obstacles past deleted ones and cut ones\' pieces (the scenario\'s own and those events add); one of a deleted obstacle is dropped, one of a cut wall made one per piece', () => {
  const rm = (index, time = 1) => ({ when: { time }, do: { type: 'remove_obstacle', index } });
  const add = { when: { time: 2 }, do: { type: 'add_obstacle', obstacle: { type: 'circle', center: [1, 1], radius: 1 } } };
  const teleport = { when: { time: 3 }, do: { type: 'teleport', to: [1, 2] } };
  // Five own obstacles (0-4), the event adds obstacle 5; 1 and 3 deleted.
  const events = [rm(0), rm(1), rm(2), teleport, rm(3), add, rm(4), rm(5)];
  const out = eventsAfterEdit(events, [0, 2, 4], 5);
  assert.deepEqual(out.events.map((e) => e.do.index ?? e.do.type), [0, 1, 'teleport', 'add_obstacle', 2, 3]);
  assert.deepEqual(out.dropped, [1, 4]);
  assert.equal(out.renumbered, 3);
  assert.equal(out.split, 0);
  // The events given are not changed; those kept as they were are the same objects.
  assert.equal(events[2].do.index, 2);
  assert.equal(out.events[0], events[0]);
  // Obstacle 2 cut in three, 4 deleted: 2's event one per piece (same trigger), 3 and the added one moved up.
  const cut = eventsAfterEdit([rm(3, 7), rm(2, { enter: 1 }), rm(5), rm(1)], [0, 1, 2, 2, 2, 3], 5);
  assert.deepEqual(cut.events.map((e) => [e.when.time, e.do.index]), [[7, 5], [{ enter: 1 }, 2], [{ enter: 1 }, 3], [{ enter: 1 }, 4], [1, 6], [1, 1]]);
  assert.deepEqual([cut.dropped, cut.renumbered, cut.split], [[], 2, 1]);
  // Nothing after the deleted obstacle: nothing to do; an index the module refuses is left to it.
  assert.deepEqual(eventsAfterEdit(events, [0, 1, 2, 3, 4, 5, 6, 7, 8], 10), { events, dropped: [], renumbered: 0, split: 0 });
  assert.deepEqual(eventsAfterEdit([rm(-1), rm(1.5)], [1], 2), { events: [rm(-1), rm(1.5)], dropped: [], renumbered: 0, split: 0 });
  assert.deepEqual(eventsAfterEdit(undefined, [], 1), { events: [], dropped: [], renumbered: 0, split: 0 });
});
