// Benchmarks the demo page in headless Chromium (Debian's, through
// playwright-core, as the browser tests do): at the "max" speed, steps per
// second (all runs together) and frames per second, for one run and for
// compare mode, with the heat map on and off, every other overlay on; and
// the raw wasm rate in the same browser, which the page's rate is compared
// with: Simulations of the same scenario and the same algorithms as the
// page's runs (one µNav, or compare mode's set), stepped round-robin with
// nothing drawn, measured just before each page measurement (the machine's
// load drifts) after a warm-up (V8 compiles wasm with a baseline compiler
// first and optimises hot functions later).
//
//   make build && node bench/page-bench.mjs [--seconds S] [--json] [--root DIR] [--thread page|worker|both]
//                                           [--world PRESET[:param=value,...]] [--viewport WxH]   (or: make bench-page)
//
// --thread: where the runs are stepped: on the page's thread (`page`: the
// page opened with `?worker=0`) or in the simulation worker (`worker`, the
// page's default, remotesim.js); both by default. For the worker the stepping
// share is the part of real time the worker spent in the wasm calls.
// Also printed: the frame rate of a requestAnimationFrame loop that does
// nothing, on a blank page and on the demo page with nothing running, and
// of one that only copies a canvas of the world canvas's size each frame
// (what this browser and machine give at most, and at least cost).
//
// Also, per row, from Chromium's trace (thread time, not wall time, so the
// waits for a core on a loaded machine do not count): the main thread's CPU
// time per frame while the runs play (*main CPU / frame*), the CPU time of
// the page's dedicated workers' threads (the simulation worker's and the
// contour worker's: the trace names both "DedicatedWorker thread") and of
// every other thread of the browser per second of real time (*worker CPU*,
// *other CPU*); and what one frame's
// drawing costs the CPU on the paused run (*draw CPU*: the page's draw()
// and the canvas's flush, 100 times), which leaves out what only a running
// page rasterises (new trail segments, a new U = UL line, the marks layer).
//
// --viewport: the page's size in CSS px, 1280x900 by default, where the
// plots lie below the fold (a playing run does not redraw charts off the
// screen; each row is measured scrolled to the top); a taller one (e.g.
// 1280x1700) puts them on the screen.
//
// --root serves another copy of the page (e.g. a base commit's www/, with
// this build's pkg/ and vendor/ beside it) to compare a change with its base.
//
// The world is spirals n = 6 by default (the page's heaviest default overlay
// case; now a 12.7 k-step run, a few ms of stepping at max, so its rows weigh
// the end and start of a run heavily); `--world maze:cols=40,rows=40` (a
// 500 k-step run, steadier) or any preset with its parameters.
// A run that finishes is reset and played again, so each measurement lasts
// S seconds (default 3): in the animation frame that showed it finished
// (the page's frame callback draws it first), through the runner's reset()
// and play(), the calls the page's Reset and Run buttons make, so what is
// measured is what a user who restarts a finished run at once would see.
// So a run shorter than a frame gets at most one run per frame (*frames /
// run* is 1 at best), and its steps/s are at most fps × its steps, whatever
// the raw rate (spirals n = 6: 12.7 k steps, ≤ 0.76 M steps/s at 60 fps).
// Wall-clock numbers: they depend on the machine and
// on what else it is doing; the table prints the load average.

import os from 'node:os';
import { setup, openPage, demoReady } from '../tests/browser/harness.mjs';

const args = process.argv.slice(2);
const json = args.includes('--json');
const si = args.indexOf('--seconds');
const seconds = si >= 0 ? Number(args[si + 1]) : 3;
if (!(seconds > 0)) {
  console.error('page-bench: --seconds must be a positive number');
  process.exit(2);
}

const wi = args.indexOf('--world');
const worldArg = wi >= 0 ? args[wi + 1] : 'spirals:n=6';
const [presetName, paramText = ''] = worldArg.split(':');
const presetParams = paramText ? paramText.split(',').map((kv) => kv.split('=')) : [];
if (!presetName || presetParams.some((kv) => kv.length !== 2 || !kv[0])) {
  console.error('page-bench: --world must be PRESET or PRESET:param=value,...');
  process.exit(2);
}
const ti = args.indexOf('--thread');
const thread = ti >= 0 ? args[ti + 1] : 'both';
if (!['page', 'worker', 'both'].includes(thread)) {
  console.error('page-bench: --thread must be page, worker or both');
  process.exit(2);
}
const threads = thread === 'both' ? ['page', 'worker'] : [thread];
const vi = args.indexOf('--viewport');
const [vw, vh] = (vi >= 0 ? args[vi + 1] : '1280x900').split('x').map(Number);
if (!(vw > 0 && vh > 0)) {
  console.error('page-bench: --viewport must be WIDTHxHEIGHT (CSS px)');
  process.exit(2);
}

/** Frames per second of a requestAnimationFrame loop that does nothing, for `secs` seconds. */
const blankLoop = (page, secs) =>
  page.evaluate(async (s) => {
    let frames = 0;
    const t0 = performance.now();
    await new Promise((done) => {
      const tick = () => {
        frames += 1;
        if (performance.now() - t0 < s * 1000) requestAnimationFrame(tick);
        else done();
      };
      requestAnimationFrame(tick);
    });
    return (1000 * frames) / (performance.now() - t0);
  }, secs);

/**
 * Frames per second of a loop that only copies an opaque offscreen canvas
 * onto a visible one of `w` × `h` CSS px each frame (and moves a dot): the
 * least any page animating a canvas of that size pays here (the browser
 * hands the changed canvas to its compositor every frame).
 */
const canvasLoop = (page, secs, w, h) =>
  page.evaluate(
    async ([s, cw, ch]) => {
      const dpr = window.devicePixelRatio || 1;
      const c = document.createElement('canvas');
      c.style.width = `${cw}px`;
      c.style.height = `${ch}px`;
      c.width = Math.round(cw * dpr);
      c.height = Math.round(ch * dpr);
      document.body.append(c);
      const src = document.createElement('canvas');
      src.width = c.width;
      src.height = c.height;
      const sctx = src.getContext('2d', { alpha: false });
      sctx.fillStyle = '#f7f8fa';
      sctx.fillRect(0, 0, src.width, src.height);
      const ctx = c.getContext('2d', { alpha: false });
      let frames = 0;
      const t0 = performance.now();
      await new Promise((done) => {
        const tick = () => {
          frames += 1;
          // Opaque onto opaque: source-over copies (Skia's software `copy` is ~10× slower).
          ctx.drawImage(src, 0, 0);
          ctx.fillStyle = '#1f6fd1';
          ctx.fillRect((frames * 7) % c.width, (frames * 3) % c.height, 8, 8);
          if (performance.now() - t0 < s * 1000) requestAnimationFrame(tick);
          else done();
        };
        requestAnimationFrame(tick);
      });
      c.remove();
      return (1000 * frames) / (performance.now() - t0);
    },
    [secs, w, h],
  );

/**
 * The main thread's CPU time (ms) of one frame's drawing: the page's draw()
 * and a flush of the canvas (getImageData of one pixel, which makes the
 * browser rasterise what was drawn), `n` times in one task, from the trace's
 * thread time of that task (the main thread's longest); the median of three.
 */
async function drawCpu(browser, page, n = 100) {
  const each = [];
  for (let rep = 0; rep < 3; rep++) {
    await browser.startTracing(page, { categories: ['toplevel'] });
    await page.evaluate((k) => {
      const app = window.munavBench;
      const ctx = app.canvas.getContext('2d');
      for (let i = 0; i < k; i++) {
        app.state.dirty = true;
        app.draw();
        ctx.getImageData(0, 0, 1, 1);
      }
    }, n);
    const trace = JSON.parse((await browser.stopTracing()).toString());
    const events = trace.traceEvents ?? trace;
    const main = new Set(events.filter((e) => e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
    let task = null;
    for (const e of events) {
      if (e.ph === 'X' && e.name === 'ThreadControllerImpl::RunTask' && main.has(`${e.pid}:${e.tid}`) && e.dur > (task?.dur ?? 0)) task = e;
    }
    each.push(task?.tdur > 0 ? task.tdur / 1000 / n : NaN);
  }
  return each.sort((x, y) => x - y)[1];
}

/**
 * From a trace (categories toplevel and blink.user_timing) of one measurement:
 * the CPU time (ms, the tasks' thread time) of the page's main thread, of
 * the simulation worker's thread and of every other thread of the browser
 * between the marks page-bench:start and page-bench:end, and that span (ms).
 */
function threadCpu(trace) {
  const events = trace.traceEvents ?? trace;
  const mark = (name) => events.find((e) => e.name === name && e.cat?.includes('blink.user_timing'))?.ts;
  const from = mark('page-bench:start');
  const to = mark('page-bench:end');
  const names = new Map(events.filter((e) => e.ph === 'M' && e.name === 'thread_name').map((e) => [`${e.pid}:${e.tid}`, e.args?.name]));
  const sum = { main: 0, worker: 0, other: 0, span: (to - from) / 1000 };
  for (const e of events) {
    if (e.ph !== 'X' || !(e.tdur > 0) || !(e.ts >= from && e.ts + e.dur <= to)) continue;
    if (e.name !== 'ThreadControllerImpl::RunTask' && e.name !== 'ThreadPool_RunTask') continue;
    const name = names.get(`${e.pid}:${e.tid}`) ?? '';
    const k = name === 'CrRendererMain' ? 'main' : name === 'DedicatedWorker thread' ? 'worker' : 'other';
    sum[k] += e.tdur / 1000;
  }
  if (!(sum.span > 0)) throw new Error('page-bench: the trace has no page-bench marks');
  return sum;
}

const ri = args.indexOf('--root');
const env = await setup(ri >= 0 ? { serve: args[ri + 1] } : {});
const results = [];
let raw = null; // the highest raw rate seen (JSON output)
const loops = {};
try {
  {
    const { page, context } = await openPage(env, 'index.html?blank');
    await page.setContent('<!doctype html><title>blank</title>');
    loops.blank_fps = await blankLoop(page, 2);
    await context.close();
  }
  for (const where of threads) {
    const { page, errors, context } = await openPage(env, `index.html?bench&worker=${where === 'worker' ? 1 : 0}`, { width: vw, height: vh });
    await demoReady(page);
    await page.selectOption('[data-testid="preset"]', presetName);
    for (const [name, value] of presetParams) {
      const input = page.locator(`[data-testid="preset-${name}"]`);
      if (!(await input.count())) throw new Error(`page-bench: ${presetName} has no parameter ${name}`);
      if ((await input.evaluate((el) => el.tagName)) === 'SELECT') await input.selectOption(value);
      else {
        await input.fill(value);
        await input.dispatchEvent('change');
      }
    }
    await page.waitForTimeout(500);
    const speed = page.locator('[data-testid="speed"]');
    await speed.fill(await speed.getAttribute('max'));

    // The raw rate of the page's current runs' algorithms: the same scenario,
    // stepped round-robin in chunks for `secs` seconds, nothing drawn.
    const rawRate = (secs) =>
      page.evaluate(async (s) => {
        const app = window.munavBench;
        const sims = app.runner.runs.map((r) => {
          const mu = r.algorithm === 'munav' || r.algorithm === 'munav-paper';
          return new app.mod.Simulation(app.state.scenario, r.algorithm, mu ? app.state.params : undefined);
        });
        let steps = 0;
        const t0 = performance.now();
        while (performance.now() - t0 < s * 1000) {
          for (const sim of sims) {
            steps += sim.step(2000);
            if (sim.status() !== 'running') sim.reset();
          }
        }
        const ms = performance.now() - t0;
        for (const sim of sims) sim.free();
        return (1000 * steps) / ms;
      }, secs);
    await rawRate(1); // warm-up
    if (where === threads[0]) {
      // Whether the plots are on the screen at the top of the page (the page skips a playing run's redraws of charts out of view).
      loops.plots_in_view = await page.evaluate(() => document.getElementById('plots').getBoundingClientRect().top < innerHeight);
      loops.idle_page_fps = await blankLoop(page, 2);
      const box = await page.locator('[data-testid="world"]').boundingBox();
      loops.canvas_size = [Math.round(box.width), Math.round(box.height)];
      loops.canvas_copy_fps = await canvasLoop(page, 2, ...loops.canvas_size);
    }

    for (const compare of [false, true]) {
      for (const heat of [true, false]) {
        for (const box of await page.locator('[data-overlay]').all()) {
          const want = (await box.getAttribute('data-overlay')) === 'heat' ? heat : true;
          if ((await box.isChecked()) !== want) await box.click();
        }
        const cmp = page.locator('[data-testid="compare"]');
        if ((await cmp.isChecked()) !== compare) await cmp.click();
        // The clicks scroll the panel's checkboxes into view: back to the top of the page, as it opens
        // (the plots lie below the fold at the bench's 1280 × 900 viewport unless --viewport makes it taller).
        await page.evaluate(() => window.scrollTo(0, 0));
        await page.waitForTimeout(300);
        const rawNow = await rawRate(Math.min(seconds, 2));
        raw = Math.max(raw ?? 0, rawNow);
        // The threads' CPU time over the measured seconds (from the trace's thread time: the waits for a core do not count).
        await env.browser.startTracing(page, { categories: ['toplevel', 'blink.user_timing'] });
        const r = await page.evaluate(async (secs) => {
          const app = window.munavBench;
          const { runner } = app;
          // Real time spent stepping (the wasm calls), for the stepping share (the worker counts its own).
          let stepMs = 0;
          const stepAll = runner.stepAll.bind(runner);
          runner.stepAll = (k) => {
            const a = performance.now();
            const done = stepAll(k);
            stepMs += performance.now() - a;
            return done;
          };
          const remote = runner.remote;
          runner.reset();
          runner.play();
          // Let the budget settle for half a second, then measure.
          await new Promise((done) => setTimeout(done, 500));
          let frames = 0;
          let restarts = 0;
          const steps0 = runner.totalSteps;
          const t0 = performance.now();
          performance.mark('page-bench:start');
          stepMs = 0;
          const worker0 = runner.workerStepMs;
          await new Promise((done) => {
            const tick = () => {
              frames += 1;
              // The finished runs were drawn in this frame (the page's frame callback runs before this one):
              // start them again as a user's Reset and Run would (the same runner calls the buttons make).
              if (runner.phase === 'finished') {
                restarts += 1;
                runner.reset();
                runner.play();
              }
              if (performance.now() - t0 < secs * 1000) requestAnimationFrame(tick);
              else done();
            };
            requestAnimationFrame(tick);
          });
          const ms = performance.now() - t0;
          performance.mark('page-bench:end');
          runner.pause();
          runner.stepAll = stepAll;
          if (remote) stepMs = runner.workerStepMs - worker0;
          return {
            remote,
            runs: runner.runs.length,
            steps_per_second: (1000 * (runner.totalSteps - steps0)) / ms,
            frames,
            restarts,
            fps: (1000 * frames) / ms,
            step_share: stepMs / ms,
          };
        }, seconds);
        const cpu = threadCpu(JSON.parse((await env.browser.stopTracing()).toString()));
        if (where === 'worker' && !r.remote) throw new Error('page-bench: the page did not step in its worker');
        const drawMs = await drawCpu(env.browser, page);
        results.push({
          thread: where, mode: compare ? 'compare' : 'single', heat, raw_wasm_steps_per_second: rawNow, ...r,
          main_cpu_ms_per_frame: cpu.main / r.frames, worker_cpu_share: cpu.worker / cpu.span,
          other_cpu_share: cpu.other / cpu.span, draw_cpu_ms: drawMs,
        });
      }
    }
    if (errors.length) console.error(`page-bench: page errors:\n${errors.join('\n')}`);
    await context.close();
  }
} finally {
  await env.close();
}

const machine = { cpu: os.cpus()[0]?.model ?? 'unknown', cores: os.cpus().length, load: os.loadavg()[0] };
if (json) {
  console.log(JSON.stringify({ machine, world: worldArg, viewport: [vw, vh], raw_wasm_steps_per_second: raw, ...loops, results }, null, 2));
} else {
  console.log(`${machine.cpu} (${machine.cores} cores), load average ${machine.load.toFixed(1)}; ${worldArg}, speed max, every overlay on`);
  console.log('raw wasm: the same runs in the same browser, nothing drawn, measured just before each row');
  console.log('stepping share: the part of real time the stepping thread (the page\'s, or the worker) spent in the wasm calls');
  console.log(`an empty requestAnimationFrame loop: ${loops.blank_fps.toFixed(0)} fps on a blank page, ${loops.idle_page_fps.toFixed(0)} fps on the demo page with nothing running`);
  console.log(`a loop that only copies a canvas of the world's size (${loops.canvas_size.join(' × ')} px) each frame: ${loops.canvas_copy_fps.toFixed(0)} fps`);
  console.log(`viewport ${vw} × ${vh} CSS px: the plots are ${loops.plots_in_view ? 'on the screen' : 'below the fold (not redrawn while the runs play)'}`);
  console.log('main CPU / frame: the page\'s main thread\'s CPU time per frame while running (thread time, from the trace)');
  console.log('worker CPU, other CPU: the CPU time of the dedicated workers\' threads (simulation and contour workers), and of every other thread of the browser (compositor, raster, GPU, browser process), per second of real time');
  console.log('draw CPU: the main thread\'s CPU time for one frame\'s drawing (draw() and the canvas flush) on the paused run');
  console.log('frames / run: frames per run played to its end and started again (1 at best: each finished run is shown in a frame before it starts again; – when no run ended)');
  console.log('| stepped in | mode | runs | heat map | steps/s (all runs) | raw wasm steps/s | of raw wasm | stepping share | fps | frames / run | main CPU / frame | worker CPU | other CPU | draw CPU |');
  console.log('|---|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|');
  for (const r of results) {
    const rw = r.raw_wasm_steps_per_second;
    console.log(
      `| ${r.thread} | ${r.mode} | ${r.runs} | ${r.heat ? 'on' : 'off'} | ${(r.steps_per_second / 1000).toFixed(0)} k | ${(rw / 1000).toFixed(0)} k | ${((100 * r.steps_per_second) / rw).toFixed(0)} % | ${(100 * r.step_share).toFixed(0)} % | ${r.fps.toFixed(0)} | ${r.restarts ? (r.frames / r.restarts).toFixed(2) : '–'} | ${r.main_cpu_ms_per_frame.toFixed(1)} ms | ${(100 * r.worker_cpu_share).toFixed(0)} % | ${(100 * r.other_cpu_share).toFixed(0)} % | ${r.draw_cpu_ms.toFixed(2)} ms |`,
    );
  }
}
