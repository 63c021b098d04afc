// Benchmarks the demo page in headless Chromium (Debian's, through
// playwright-core, as the browser tests do): at the "max" speed, steps per
// second (all runs together) and frames per second, for one run and for
// compare mode, with the heat map on and off, every other overlay on; and
// the raw wasm rate in the same browser (a Simulation of the same scenario
// stepped with nothing drawn), which the page's rate is compared with.
//
//   make build && node bench/page-bench.mjs [--seconds S] [--json]   (or: make bench-page)
//
// The world is spirals n = 6 (the page's heaviest default overlay case).
// A run that finishes is reset and played again, so each measurement lasts
// S seconds (default 3). Wall-clock numbers: they depend on the machine and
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

const env = await setup();
const results = [];
let raw = null;
try {
  const { page, errors } = await openPage(env, 'index.html?bench');
  await demoReady(page);
  await page.selectOption('[data-testid="preset"]', 'spirals');
  const n = page.locator('[data-testid="preset-n"]');
  if (await n.count()) {
    await n.fill('6');
    await n.dispatchEvent('change');
  }
  await page.waitForTimeout(500);
  const speed = page.locator('[data-testid="speed"]');
  await speed.fill(await speed.getAttribute('max'));

  // The raw rate: the same scenario, stepped in chunks for `seconds`.
  raw = await page.evaluate(async (secs) => {
    const app = window.munavBench;
    const sim = new app.mod.Simulation(app.state.scenario, 'munav');
    let steps = 0;
    const t0 = performance.now();
    while (performance.now() - t0 < secs * 1000) {
      const k = sim.step(2000);
      steps += k;
      if (sim.status() !== 'running') sim.reset();
    }
    const ms = performance.now() - t0;
    sim.free();
    return (1000 * steps) / ms;
  }, Math.min(seconds, 2));

  for (const compare of [false, true]) {
    for (const heat of [true, false]) {
      for (const box of await page.locator('[data-overlay]').all()) {
        const want = (await box.getAttribute('data-overlay')) === 'heat' ? heat : true;
        if ((await box.isChecked()) !== want) await box.click();
      }
      const cmp = page.locator('[data-testid="compare"]');
      if ((await cmp.isChecked()) !== compare) await cmp.click();
      await page.waitForTimeout(300);
      const r = await page.evaluate(async (secs) => {
        const app = window.munavBench;
        const { runner } = app;
        runner.reset();
        runner.play();
        // Let the budget settle for half a second, then measure.
        await new Promise((done) => setTimeout(done, 500));
        let frames = 0;
        const steps0 = runner.totalSteps;
        const t0 = performance.now();
        await new Promise((done) => {
          const tick = () => {
            frames += 1;
            if (runner.phase === 'finished') {
              runner.reset();
              runner.play();
            }
            if (performance.now() - t0 < secs * 1000) requestAnimationFrame(tick);
            else done();
          };
          requestAnimationFrame(tick);
        });
        const ms = performance.now() - t0;
        runner.pause();
        return { runs: runner.runs.length, steps_per_second: (1000 * (runner.totalSteps - steps0)) / ms, fps: (1000 * frames) / ms };
      }, seconds);
      results.push({ mode: compare ? 'compare' : 'single', heat, ...r });
    }
  }
  if (errors.length) console.error(`page-bench: page errors:\n${errors.join('\n')}`);
} finally {
  await env.close();
}

const machine = { cpu: os.cpus()[0]?.model ?? 'unknown', cores: os.cpus().length, load: os.loadavg()[0] };
if (json) {
  console.log(JSON.stringify({ machine, raw_wasm_steps_per_second: raw, results }, null, 2));
} else {
  console.log(`${machine.cpu} (${machine.cores} cores), load average ${machine.load.toFixed(1)}; spirals n = 6, speed max, every overlay on`);
  console.log(`raw wasm in Chromium (µNav, nothing drawn): ${(raw / 1000).toFixed(0)} k steps/s`);
  console.log('| mode | runs | heat map | steps/s (all runs) | of raw wasm | fps |');
  console.log('|---|--:|---|--:|--:|--:|');
  for (const r of results) {
    console.log(
      `| ${r.mode} | ${r.runs} | ${r.heat ? 'on' : 'off'} | ${(r.steps_per_second / 1000).toFixed(0)} k | ${((100 * r.steps_per_second) / raw).toFixed(0)} % | ${r.fps.toFixed(0)} |`,
    );
  }
}
