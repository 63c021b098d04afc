// End-to-end test of the <munav-sim> custom element (www/embed.html).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, shot, workerDrained, waitUntil, elementStates } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

/** A page function for `waitUntil`: every element that the selector `sel` matches is ready (loaded, not yet run). */
function allReady(sel) {
  const els = [...document.querySelectorAll(sel)];
  return els.length > 0 && els.every((e) => e.dataset.phase === 'ready');
}

/** The steps of element `id` once its worker has taken the pause (or hold) and the page every update it made (harness `workerDrained`). */
async function settledSteps(page, id) {
  await workerDrained(page, id);
  return page.evaluate((elId) => document.getElementById(elId).outcome.steps, id);
}

test('the embed page runs two independent elements to an outcome', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const a = page.locator('#sim-a');
  const b = page.locator('#sim-b');
  // Each element announces its outcome once: listened to from the start. Both slowed from the page's
  // 400 steps/s to 40 (Bug2's run of the spiral, 1707 steps, took 4 s at 400: on a loaded machine an
  // element could finish before the test paused it, or than the other was checked to be running).
  await page.evaluate(() => ['sim-a', 'sim-b'].forEach((id) => {
    const el = document.getElementById(id);
    el.setAttribute('speed', '40');
    el.addEventListener('munav-finished', (e) => {
      el.dataset.events = `${el.dataset.events ?? ''}${e.detail.status};`;
    });
  }));
  // autoplay: both start by themselves.
  await page.waitForFunction(() => ['sim-a', 'sim-b'].every((id) => document.getElementById(id).dataset.phase === 'running'), null, { timeout: 30000 });
  // Pausing one leaves the other running.
  await a.locator('[data-testid="run"]').click();
  assert.equal(await a.getAttribute('data-phase'), 'paused');
  assert.equal(await b.getAttribute('data-phase'), 'running');
  // The pause takes effect in the element's worker: an update sent before it may still come in, then nothing moves.
  const paused = await settledSteps(page, 'sim-a');
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => document.getElementById('sim-a').outcome.steps), paused, 'a paused element does not step');
  await a.locator('[data-testid="run"]').click();
  // Full speed for both, through the element's speed attribute.
  await page.evaluate(() => ['sim-a', 'sim-b'].forEach((id) => document.getElementById(id).setAttribute('speed', 'max')));
  await page.waitForFunction(() => ['sim-a', 'sim-b'].every((id) => document.getElementById(id).dataset.phase === 'finished'), null, { timeout: 120000 });
  const outcomes = await page.evaluate(() => ['sim-a', 'sim-b'].map((id) => document.getElementById(id).outcome));
  assert.equal(outcomes[0].status, 'reached', 'µNav reaches the goal of the spiral');
  assert.equal(await a.getAttribute('data-events'), 'reached;');
  assert.equal(await b.getAttribute('data-events'), `${outcomes[1].status};`);
  for (const o of outcomes) assert.match(o.status, /reached|unreachable|timeout/);
  assert.match(await a.locator('[data-testid="status"]').textContent(), /µNav reached/);
  assert.match(await b.locator('[data-testid="status"]').textContent(), /Bug2 left/);
  // controls="minimal" hides the algorithm choice; controls="full" shows it.
  assert.equal(await a.locator('[data-testid="algorithm"]').isVisible(), false);
  assert.equal(await b.locator('[data-testid="algorithm"]').isVisible(), true);
  await shot(page, 'embed-two-elements');
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element added later, and a bad attribute, are handled on their own', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'late';
    el.setAttribute('preset', 'no-such-family');
    document.body.append(el);
  });
  const late = page.locator('#late');
  await page.waitForFunction(() => document.getElementById('late').dataset.status === 'error');
  assert.match(await late.locator('[data-testid="status"]').textContent(), /cannot start/);
  await page.evaluate(() => document.getElementById('late').setAttribute('preset', 'empty'));
  await page.waitForFunction(() => document.getElementById('late').dataset.phase === 'ready').catch(async (err) => {
    const text = await late.locator('[data-testid="status"]').textContent();
    throw new Error(`the element did not recover (status: ${text}): ${err.message}`);
  });
  await page.evaluate(() => document.getElementById('late').remove());
  // The other elements keep running after one was removed.
  await page.waitForFunction(() => document.getElementById('sim-b').dataset.phase !== 'ready');
  assert.deepEqual(errors, []);
  await context.close();
});

test('display attributes: plots, readout, legend, explain and height; replay without controls; errors on the canvas; src', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'rich';
    for (const [k, v] of Object.entries({ preset: 'blocks', plots: '', readout: '', legend: '', explain: '', height: '260', controls: 'none', speed: 'max', autoplay: '' })) el.setAttribute(k, v);
    document.body.append(el);
  });
  const rich = page.locator('#rich');
  await rich.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('rich').dataset.phase === 'finished', null, { timeout: 60000 });
  assert.equal(await rich.getAttribute('data-status'), 'reached');
  const stage = await rich.locator('.stage').boundingBox();
  assert.ok(Math.abs(stage.height - 260) < 1, `height="260" gives a 260 px canvas (${stage.height})`);
  assert.ok(await rich.locator('[data-testid="legend"]').isVisible());
  const notes = await rich.locator('[data-testid="readout"] [data-explain]').evaluateAll((els) => els.map((e) => [e.dataset.explain, e.title]));
  assert.ok(notes.some(([k, t]) => k === 'alpha_hat' && t.includes('(10)')), 'readout explained');
  assert.match(await rich.locator('[data-testid="explain"]').textContent(), /reached the goal/);
  await page.waitForFunction(() => document.getElementById('rich').shadowRoot.querySelector('[data-testid="plots"]').dataset.hits?.length > 0);
  const strips = await rich.locator('[data-testid="plots"]').getAttribute('data-strips');
  assert.equal(strips, 'α̂ (10)|α, αub (13)|β (16)|U (1), UL');
  // A screen reader finds both canvases, as images with names (without a role a canvas's aria-label is not read).
  assert.equal(await rich.getByRole('img', { name: 'µNav simulation' }).count(), 1);
  assert.equal(await rich.getByRole('img', { name: 'plots against time: α̂ (10); α, αub (13); β (16); U (1), UL' }).count(), 1);
  // The plots' vertical lines are named in a key, each in its drawn colour, its note on hover.
  const key = await rich.locator('[data-testid="plot-key"] [data-kind]').evaluateAll((els) => els.map((e) => [e.dataset.kind, e.textContent, getComputedStyle(e.querySelector('i')).borderLeftColor, e.title]));
  assert.deepEqual(key.map(([k, t]) => [k, t]), [['hit', 'hit'], ['leave', 'leave'], ['rule1', 'Rule 1'], ['rule2', 'Rule 2']]);
  assert.deepEqual(key.map(([, , c]) => c), ['rgb(192, 57, 43)', 'rgb(26, 152, 80)', 'rgb(230, 126, 34)', 'rgb(31, 111, 209)'], 'the colours the plots draw them in (explain.js EVENT_KINDS)');
  assert.ok(key.every(([, , , title]) => title.length > 10), 'each with its note');
  // controls="none": no bar, and a replay button once the run ended.
  assert.equal(await rich.locator('.bar').isVisible(), false);
  const replay = rich.locator('[data-testid="replay"]');
  assert.ok(await replay.isVisible(), 'replay offered');
  await shot(page, 'embed-rich');
  await replay.click();
  await page.waitForFunction(() => document.getElementById('rich').dataset.phase !== 'finished' || document.getElementById('rich').outcome.steps > 0);
  // Read in one task: the run (in its worker) may end between two reads.
  const [shown, finished] = await rich.evaluate((el) => [!el.shadowRoot.querySelector('[data-testid="replay"]').hidden, el.dataset.phase === 'finished']);
  assert.equal(shown, finished, 'the replay button is offered exactly when the run has ended');
  // Switching a display attribute off hides its part at once.
  await page.evaluate(() => document.getElementById('rich').setAttribute('plots', 'off'));
  assert.equal(await rich.locator('[data-testid="plots"]').isVisible(), false);
  assert.equal(await rich.locator('[data-testid="plot-key"]').isVisible(), false, 'and its key');

  // A bad world without controls: the message is on the canvas, not a blank box.
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'broken';
    el.setAttribute('controls', 'none');
    el.setAttribute('preset-params', '{not json');
    document.body.append(el);
  });
  const broken = page.locator('#broken');
  await broken.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('broken').dataset.status === 'error');
  assert.ok(await broken.locator('[data-testid="error"]').isVisible());
  assert.match(await broken.locator('[data-testid="error"]').textContent(), /preset-params/);

  // src= a scenario file (here a data: URL of the empty arena).
  await page.evaluate(async () => {
    const { loadMunav } = await import('./wasm.js');
    const mod = await loadMunav();
    const el = document.createElement('munav-sim');
    el.id = 'fromsrc';
    el.setAttribute('src', `data:application/json,${encodeURIComponent(JSON.stringify(mod.preset('empty', { distance: 4 })))}`);
    el.setAttribute('autoplay', '');
    el.setAttribute('speed', 'max');
    document.body.append(el);
  });
  // In view: an element out of view holds still (in its worker, too quickly for this short run to end first).
  await page.locator('#fromsrc').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.getElementById('fromsrc').dataset.status === 'reached', null, { timeout: 30000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element steps in a worker, or on the page\'s thread with worker="off", to the same outcome; out of view it holds still', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    for (const [id, worker] of [['w-off', 'off'], ['w-on', null]]) {
      const el = document.createElement('munav-sim');
      el.id = id;
      for (const [k, v] of Object.entries({ preset: 'spirals', algorithm: 'munav', speed: 'max', autoplay: '', height: '160' })) el.setAttribute(k, v);
      if (worker) el.setAttribute('worker', worker);
      document.body.prepend(el);
    }
  });
  await page.waitForFunction(() => ['w-on', 'w-off'].every((id) => document.getElementById(id).dataset.phase === 'finished'), null, { timeout: 120000 });
  const [on, off] = await page.evaluate(() => ['w-on', 'w-off'].map((id) => {
    const el = document.getElementById(id);
    return { remote: el.runner.remote, outcome: el.outcome };
  }));
  assert.equal(on.remote, true, 'stepped in a worker by default');
  assert.equal(off.remote, false, 'worker="off": on the page\'s thread');
  assert.equal(on.outcome.status, 'reached');
  assert.deepEqual(on.outcome, off.outcome, 'the same run either way');

  // An element below the fold holds still (its worker too) until it is scrolled into view, and again when it leaves.
  await page.evaluate(() => {
    const spacer = document.createElement('div');
    spacer.style.height = '4000px';
    const el = document.createElement('munav-sim');
    el.id = 'below';
    for (const [k, v] of Object.entries({ preset: 'spirals', algorithm: 'munav', speed: '400', autoplay: '', height: '160' })) el.setAttribute(k, v);
    document.body.append(spacer, el);
    window.scrollTo(0, 0);
  });
  await page.waitForFunction(() => document.getElementById('below').dataset.phase === 'running', null, { timeout: 30000 });
  assert.equal(await page.evaluate(() => document.getElementById('below').runner.remote), true);
  // (It may take a few steps before its first visibility report, which holds its runs.)
  await page.waitForFunction(() => document.getElementById('below').runner.held, null, { timeout: 30000 });
  const early = await settledSteps(page, 'below');
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => document.getElementById('below').outcome.steps), early, 'out of view: it holds still');
  await page.locator('#below').scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => document.getElementById('below').outcome.steps > n, early, { timeout: 30000 });
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForFunction(() => document.getElementById('below').runner.held, null, { timeout: 30000 });
  const held = await settledSteps(page, 'below');
  await page.waitForTimeout(400);
  assert.equal(await page.evaluate(() => document.getElementById('below').outcome.steps), held, 'scrolled away: it holds still');
  assert.equal(await page.getAttribute('#below', 'data-phase'), 'running', 'holding is no pause');
  assert.deepEqual(errors, []);
  await context.close();
});

test('every <munav-sim> example in docs/EMBED.md loads without an error', async () => {
  const { readFileSync } = await import('node:fs');
  const doc = readFileSync(new URL('../../docs/EMBED.md', import.meta.url), 'utf8');
  const blocks = [...doc.matchAll(/```html\n([^]*?)```/g)].map((m) => m[1]);
  // Every element example, except files that only exist on the reader's site.
  const tags = blocks.flatMap((b) => b.match(/<munav-sim[^>]*>/g) ?? []).filter((t) => !/src="(?!data:)/.test(t));
  assert.ok(tags.length >= 15, `${tags.length} examples`);
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate((list) => {
    const box = document.createElement('div');
    box.id = 'examples';
    box.innerHTML = list.map((t) => `${t.replace(/\s+autoplay/, '')}</munav-sim>`).join('');
    document.body.prepend(box);
  }, tags);
  // Until all have settled (60 s at most: a loaded machine may take many seconds for them all).
  await waitUntil(page, 'every example to load or fail', (sel) => [...document.querySelectorAll(sel)].every((el) => el.dataset.phase || el.dataset.status === 'error'), '#examples munav-sim', { state: elementStates });
  const statuses = await page.evaluate(() => [...document.querySelectorAll('#examples munav-sim')].map((el) => `${el.outerHTML.slice(0, 90)} → ${el.dataset.status ?? 'none'}`));
  const bad = statuses.filter((s) => /→ (error|none)$/.test(s));
  assert.deepEqual(bad, [], 'examples that failed to load');
  assert.deepEqual(errors, []);
  await context.close();
});

test('a playing element refits its world when the page narrows (a phone turned, a window resized)', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html', { width: 1366, height: 900 });
  const a = page.locator('#sim-a');
  // Slowed from 400 steps/s to 40 (its 3484 steps then take 87 s): on a loaded machine it could end
  // within the test at 400, which needs it playing while the page narrows.
  await a.evaluate((el) => el.setAttribute('speed', '40'));
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.phase === 'running', null, { timeout: 30000 });
  // Where the world's box lies on the element's canvas, as a fraction of the canvas (0..1 when it is all shown).
  const extent = () => a.evaluate(async (el) => {
    const { sceneBox } = await import('./geometry.js');
    const box = sceneBox(el.scenario);
    const r = el.renderer;
    const [x0, y0] = r.toScreen(box.min);
    const [x1, y1] = r.toScreen(box.max);
    return { left: x0 / r.width, right: x1 / r.width, top: y1 / r.height, bottom: y0 / r.height, width: r.width };
  });
  let before = (await extent()).width;
  for (const size of [{ width: 390, height: 844 }, { width: 1000, height: 800 }]) {
    await page.setViewportSize(size);
    await page.waitForFunction((w) => document.getElementById('sim-a').renderer.width !== w, before);
    // A playing run's frame may measure the new size before the resize observer refits the world to it:
    // wait for the fit of the size measured (then a frame draws it).
    await waitUntil(page, `the world fitted to the canvas's new size at ${size.width} px`, () => {
      const el = document.getElementById('sim-a');
      return el.fittedSize === `${el.renderer.width}x${el.renderer.height}`;
    }, null, { timeout: 10000, state: () => { const el = document.getElementById('sim-a'); return `fitted to ${el.fittedSize}, canvas ${el.renderer.width}x${el.renderer.height}`; } });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    assert.equal(await a.getAttribute('data-phase'), 'running', 'still playing');
    const e = await extent();
    assert.ok(e.left >= -0.01 && e.right <= 1.01 && e.top >= -0.01 && e.bottom <= 1.01, `the whole world shows at ${size.width} px: ${JSON.stringify(e)}`);
    assert.ok(Math.max(e.right - e.left, e.bottom - e.top) > 0.85, `and fills the canvas: ${JSON.stringify(e)}`);
    await shot(page, `embed-resized-${size.width}`);
    before = e.width;
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element\'s live status speaks at phase changes only, not at every step (and with controls="none")', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.innerHTML = '<munav-sim id="quiet" preset="spirals" controls="none" speed="400" autoplay></munav-sim>';
    const el = box.firstChild;
    // The shadow root is there from the element's construction, before it loads and plays.
    const seen = [];
    const live = [...el.shadowRoot.querySelectorAll('[aria-live], [role="status"]')].filter((x) => !x.closest('[hidden], .bar'));
    for (const x of live) new MutationObserver(() => seen.push(x.textContent)).observe(x, { childList: true, characterData: true, subtree: true });
    window.liveSeen = { seen, regions: live.length };
    document.body.prepend(box);
  });
  // Until a hundred steps and more have played, however long the machine takes for them (30 s at most).
  await waitUntil(page, 'a hundred steps played', () => document.getElementById('quiet').outcome?.steps > 100, '#quiet', { timeout: 30000, state: elementStates });
  const changes = await page.evaluate(() => ({ ...window.liveSeen, steps: document.getElementById('quiet').outcome.steps }));
  assert.ok(changes.regions >= 1, 'a live region outside the hidden controls');
  assert.ok(changes.steps > 100, `the run plays (${changes.steps} steps)`);
  assert.deepEqual(changes.seen, ['µNav: running']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('a bad attribute on a playing element stops its old run under the message: data-status stays "error", Run and Reset greyed out and inert, a good value loads', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const a = page.locator('#sim-a');
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.phase === 'running', null, { timeout: 30000 });
  await a.evaluate((el) => el.setAttribute('preset', 'nope'));
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.status === 'error');
  const status = () => a.evaluate((el) => el.shadowRoot.querySelector('[data-testid="status"]').textContent);
  const held = await settledSteps(page, 'sim-a');
  await page.waitForTimeout(500);
  assert.equal(await a.getAttribute('data-status'), 'error', 'still in error');
  assert.match(await status(), /cannot start: preset: unknown preset "nope"/, 'the status line keeps the reason');
  assert.equal(await a.evaluate((el) => el.outcome.steps), held, 'the old run does not go on under the message');
  const run = a.locator('[data-testid="run"]');
  const reset = a.locator('[data-testid="reset"]');
  assert.ok((await run.isDisabled()) && (await reset.isDisabled()), 'Run and Reset greyed out: nothing to run');
  await run.click({ force: true });
  await page.waitForTimeout(400);
  assert.equal(await a.evaluate((el) => el.outcome.steps), held, 'Run does not start the hidden run');
  assert.equal(await a.getAttribute('data-status'), 'error');
  await a.evaluate((el) => el.setAttribute('preset', 'rooms'));
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.status === 'running');
  assert.equal(await a.evaluate((el) => el.shadowRoot.querySelector('[data-testid="error"]').hidden), true);
  assert.ok((await run.isEnabled()) && (await reset.isEnabled()), 'Run and Reset answer again');
  await page.waitForFunction(() => document.getElementById('sim-a').outcome.steps > 20, null, { timeout: 10000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('height is the canvas\'s height, and the element ends where its parts end (no empty band under a short canvas)', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.style.width = '330px';
    box.innerHTML = '<munav-sim id="bare" preset="blocks" controls="none" height="150"></munav-sim>'
      + '<munav-sim id="barred" preset="blocks" height="120"></munav-sim>';
    document.body.prepend(box);
  });
  await waitUntil(page, 'both elements ready', allReady, '#bare, #barred', { state: elementStates });
  const sizes = await page.evaluate(() => {
    const els = [document.getElementById('bare'), document.getElementById('barred')];
    return els.map((e) => {
      const h = (sel) => e.shadowRoot.querySelector(sel).getBoundingClientRect().height;
      return { id: e.id, host: e.getBoundingClientRect().height, canvas: h('canvas.world'), parts: h('.box') };
    });
  });
  const [bare, barred] = sizes;
  assert.equal(bare.canvas, 150, `height="150": a 150 px canvas (${JSON.stringify(bare)})`);
  assert.ok(Math.abs(bare.host - (bare.parts + 2)) <= 1, `no empty band below the canvas: ${JSON.stringify(bare)}`);
  assert.equal(barred.canvas, 120, JSON.stringify(barred));
  assert.ok(Math.abs(barred.host - (barred.parts + 2)) <= 1, `the element ends under its controls: ${JSON.stringify(barred)}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('height as a percentage is of the element\'s width (as the default\'s 75 %); a value that is no length is the default, with a warning', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const warnings = [];
  page.on('console', (msg) => {
    if (msg.type() === 'warning') warnings.push(msg.text());
  });
  const cases = [['half', '50%'], ['tenth', '10%'], ['px', '120'], ['vh', 'calc(10vh + 20px)'], ['auto', 'auto'], ['word', 'tall'], ['zero', '0%'], ['keyword', 'inherit'], ['none', null]];
  await page.evaluate((list) => {
    const box = document.createElement('div');
    box.id = 'heights';
    box.style.width = '400px';
    for (const [id, h] of list) {
      const el = document.createElement('munav-sim');
      el.id = id;
      el.setAttribute('preset', 'blocks');
      el.setAttribute('controls', 'none');
      if (h !== null) el.setAttribute('height', h);
      box.append(el);
    }
    document.body.prepend(box);
  }, cases);
  await waitUntil(page, `all ${cases.length} elements ready`, allReady, '#heights munav-sim', { state: elementStates });
  const sizes = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#heights munav-sim')].map((e) => {
    const r = e.shadowRoot.querySelector('canvas.world').getBoundingClientRect();
    return [e.id, [r.width, r.height]];
  })));
  const vh = 900 / 10 + 20;
  const w = sizes.none[0];
  assert.ok(w > 390 && w <= 400, `a ${w} px wide canvas`);
  const want = { half: w / 2, tenth: 60, px: 120, vh, auto: 0.75 * w, word: 0.75 * w, zero: 0.75 * w, keyword: 0.75 * w, none: 0.75 * w };
  for (const [id, h] of Object.entries(want)) {
    assert.equal(sizes[id][0], w, `${id}: ${sizes[id]}`);
    assert.ok(Math.abs(sizes[id][1] - h) < 0.5, `height="${cases.find((c) => c[0] === id)[1]}": a ${sizes[id][1]} px canvas, not ${h}`);
  }
  for (const bad of ['tall', '0%', 'inherit']) assert.ok(warnings.some((w) => w.includes(`height="${bad}"`)), `a warning names height="${bad}": ${warnings}`);
  assert.ok(!warnings.some((w) => /height="(50%|10%|120|auto|calc)/.test(w)), `no warning for a good value: ${warnings}`);
  assert.deepEqual(errors, []);
  await context.close();
});

test('on a right-to-left page with its own text styles the element reads left to right as it does elsewhere ("5 m", not "m 5")', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    document.documentElement.dir = 'rtl';
    const box = document.createElement('div');
    box.style.cssText = 'text-align: center; text-transform: uppercase; white-space: nowrap; letter-spacing: 3px; text-indent: 40px';
    box.innerHTML = '<munav-sim id="rtl" preset="blocks" plots readout></munav-sim>';
    document.body.prepend(box);
  });
  await waitUntil(page, 'the element ready', allReady, '#rtl', { state: elementStates });
  const styles = await page.evaluate(() => {
    const el = document.getElementById('rtl');
    const of = (sel) => {
      const cs = getComputedStyle(el.shadowRoot.querySelector(sel));
      return [cs.direction, cs.textAlign, cs.textTransform, cs.whiteSpace, cs.letterSpacing, cs.textIndent].join(' ');
    };
    const ctx = el.shadowRoot.querySelector('canvas.world').getContext('2d');
    return { status: of('.status'), readout: of('.readout'), canvas: of('canvas.world'), text: ctx.direction === 'inherit' ? getComputedStyle(ctx.canvas).direction : ctx.direction };
  });
  for (const [part, style] of Object.entries(styles).filter(([k]) => k !== 'text')) {
    assert.match(style, /^ltr (left|start) none normal normal 0px$/, `${part}: ${style}`);
  }
  assert.equal(styles.text, 'ltr', "the canvas's text (scale bar, tick labels)");
  assert.deepEqual(errors, []);
  await context.close();
});

test('a narrow element (160 px) keeps its scale bar and its algorithm menu inside its edges', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.innerHTML = '<munav-sim id="narrow" style="width: 160px" preset="spirals" controls="full"></munav-sim>'
      + '<munav-sim id="wide" style="width: 600px" preset="spirals" controls="full"></munav-sim>';
    document.body.prepend(box);
  });
  await waitUntil(page, 'both elements ready, their scale bars drawn', (sel) => [...document.querySelectorAll(sel)].every((e) => e.dataset.phase === 'ready' && e.renderer.scaleBar), '#narrow, #wide', {
    state: (sel) => [...document.querySelectorAll(sel)].map((e) => `#${e.id}: phase ${e.dataset.phase ?? 'none'}, scale bar ${JSON.stringify(e.renderer?.scaleBar ?? null)}`).join('; '),
  });
  const out = await page.evaluate(async () => {
    const els = [document.getElementById('narrow'), document.getElementById('wide')];
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return els.map((e) => {
      const host = e.getBoundingClientRect();
      const menu = e.shadowRoot.querySelector('.algo').getBoundingClientRect();
      return { id: e.id, width: e.renderer.width, bar: e.renderer.scaleBar, menuRight: menu.right - host.right };
    });
  });
  for (const el of out) {
    // The bar starts 12 px in, its label ("5 m", "10 m") 6 px after it.
    assert.ok(el.bar.px >= 16 && 12 + el.bar.px + 6 + 28 <= el.width, `${el.id}: a ${el.bar.px} px bar of ${el.bar.metres} m on a ${el.width} px canvas`);
    assert.ok(el.menuRight <= 0, `${el.id}: the menu ends ${el.menuRight} px past the element's edge`);
  }
  // A canvas of room enough keeps its bar of at least 80 px.
  assert.ok(out[1].bar.px >= 80, JSON.stringify(out[1]));
  assert.deepEqual(errors, []);
  await context.close();
});

test('display values that mean nothing are said once in the console, naming the attribute, and the default applies; a src that is not JSON says src', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const warnings = [];
  page.on('console', (msg) => {
    if (msg.type() === 'warning') warnings.push(msg.text());
  });
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.innerHTML = '<munav-sim id="odd" preset="blocks" speed="fast" controls="FULL" overlays="trail, foo"></munav-sim>'
      + '<munav-sim id="page" src="index.html"></munav-sim>';
    document.body.prepend(box);
  });
  await waitUntil(page, '#odd ready and #page (src="index.html") in error', () => document.getElementById('odd').dataset.phase === 'ready' && document.getElementById('page').dataset.status === 'error', '#odd, #page', { state: elementStates });
  const out = await page.evaluate(async () => {
    const [odd, html] = [document.getElementById('odd'), document.getElementById('page')];
    // A display attribute set again to the same odd value is not said again.
    odd.setAttribute('controls', 'FULL');
    odd.setAttribute('overlays', 'trail, foo');
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return {
      sps: odd.runner.stepsPerSecond, bar: !odd.shadowRoot.querySelector('.bar').hidden, algo: !odd.shadowRoot.querySelector('.algo').hidden,
      overlays: odd.overlays(), html: html.shadowRoot.querySelector('.status').textContent,
    };
  });
  assert.equal(out.sps, 200);
  assert.ok(out.bar && !out.algo, 'controls="FULL" is the minimal bar');
  assert.deepEqual(Object.entries(out.overlays).filter(([, v]) => v).map(([k]) => k), ['trail']);
  assert.match(out.html, /^cannot start: src: index\.html is not a JSON scenario \(/);
  const said = (re) => warnings.filter((w) => re.test(w)).length;
  assert.equal(said(/^<munav-sim id="odd"> speed="fast": .*200 is used$/), 1, warnings.join('\n'));
  assert.equal(said(/^<munav-sim id="odd"> controls="FULL": not minimal, full or none; minimal is used$/), 1, warnings.join('\n'));
  assert.equal(said(/^<munav-sim id="odd"> overlays="trail, foo": no overlay "foo" \(the overlays are trail, vectors, range, hitleave, heat\)$/), 1, warnings.join('\n'));
  assert.deepEqual(errors, []);
  await context.close();
});

test('a CSS height on the element is filled: the canvas gives the controls and the plots their room instead of running under them', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.id = 'styled-box';
    box.innerHTML = '<munav-sim id="styled" preset="blocks" style="width: 600px; height: 300px"></munav-sim>'
      + '<munav-sim id="styled-plots" preset="blocks" plots style="width: 600px; height: 500px"></munav-sim>'
      + '<munav-sim id="styled-tall" preset="blocks" style="width: 400px; height: 700px"></munav-sim>';
    document.body.prepend(box);
  });
  await waitUntil(page, 'the three elements ready', allReady, '#styled-box munav-sim', { state: elementStates });
  const sizes = await page.evaluate(async () => {
    const els = [...document.querySelectorAll('#styled-box munav-sim')];
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    return els.map((e) => {
      const rect = (sel) => e.shadowRoot.querySelector(sel).getBoundingClientRect();
      const host = e.getBoundingClientRect();
      return { id: e.id, host: host.height, canvas: rect('canvas.world').height, drawn: e.renderer.height, lowest: Math.max(rect('.bar').bottom, rect('canvas.plots').bottom) - host.top };
    });
  });
  for (const el of sizes) {
    assert.ok(el.lowest <= el.host + 0.5, `the controls end inside the element: ${JSON.stringify(el)}`);
    assert.ok(el.lowest >= el.host - 3, `no empty band under them (the canvas takes the room): ${JSON.stringify(el)}`);
    assert.ok(el.canvas >= 160 && el.canvas < el.host, JSON.stringify(el));
    assert.equal(el.drawn, Math.round(el.canvas), `the world is drawn (and fitted) at the canvas's size: ${JSON.stringify(el)}`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('the element\'s plots keep their titles and values out of the plotted area (a Bug2 title is wider than µNav\'s)', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html', { width: 390, height: 844 });
  await page.evaluate(() => {
    const box = document.createElement('div');
    box.innerHTML = '<munav-sim id="bugplots" preset="spirals" algorithm="bug2-left" autoplay speed="max" controls="none" plots height="200"></munav-sim>';
    document.body.prepend(box);
  });
  // Finished, and its plots drawn (60 s at most), then a frame more.
  await waitUntil(page, 'the run finished and its plots drawn', () => {
    const el = document.getElementById('bugplots');
    return el.dataset.phase === 'finished' && el.shadowRoot.querySelector('[data-testid="plots"]').dataset.strips;
  }, null, {
    state: () => {
      const el = document.getElementById('bugplots');
      return `phase ${el.dataset.phase ?? 'none'}, ${el.outcome?.steps ?? 'no'} steps, plots' strips ${el.shadowRoot.querySelector('[data-testid="plots"]').dataset.strips ?? 'none'}`;
    },
  });
  const text = await page.evaluate(async () => {
    const el = document.getElementById('bugplots');
    const cv = el.shadowRoot.querySelector('[data-testid="plots"]');
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const dpr = devicePixelRatio || 1;
    // The plotted area begins at the label column's right edge (78 px before the column was measured).
    const left = Number(cv.dataset.plotLeft ?? 78);
    const x0 = Math.round((left + 1) * dpr);
    const img = cv.getContext('2d').getImageData(x0, 0, Math.round(60 * dpr), cv.height).data;
    // Text is drawn in dark greys; the plot's lines are coloured (blue, red, green) and its frame light grey.
    let grey = 0;
    for (let i = 0; i < img.length; i += 4) {
      const [r, g, b, a] = [img[i], img[i + 1], img[i + 2], img[i + 3]];
      if (a > 128 && Math.max(r, g, b) < 140 && Math.max(r, g, b) - Math.min(r, g, b) < 25) grey += 1;
    }
    return { strips: cv.dataset.strips, grey, phase: el.dataset.phase };
  });
  assert.equal(text.phase, 'finished');
  assert.match(text.strips, /Bug2: distance/);
  // Bug2's key names only the lines its plot has (no Rule 1 / Rule 2: those are µNav's).
  const kinds = await page.evaluate(() => document.getElementById('bugplots').shadowRoot.querySelector('[data-testid="plot-key"]').dataset.kinds);
  assert.equal(kinds, 'hit,leave');
  assert.equal(text.grey, 0, `no text pixels inside the plotted area (${text.grey})`);
  // Another bug algorithm's strip is named after it (its goal distance, and Bug1's closest so far), not Bug2.
  for (const [algorithm, title, series] of [['bug1', 'Bug1: distance (m)', 3], ['wall-right', 'wall follower: distance (m)', 1]]) {
    await page.evaluate((a) => document.getElementById('bugplots').setAttribute('algorithm', a), algorithm);
    await page.waitForFunction((t) => document.getElementById('bugplots').shadowRoot.querySelector('[data-testid="plots"]').dataset.strips === t, title, { timeout: 30000 });
    assert.equal(await page.evaluate(() => document.getElementById('bugplots').shadowRoot.querySelector('[data-testid="plots"]').dataset.series), String(series));
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element resized while scrolled out of view is drawn at its new size, so it never comes back into view blank', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html', { width: 1366, height: 900 });
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.phase === 'running', null, { timeout: 30000 });
  // Out of view: a tall spacer above the pair, scrolled to the top.
  await page.evaluate(() => {
    const spacer = document.createElement('div');
    spacer.style.height = '3000px';
    document.querySelector('.pair').before(spacer);
    window.scrollTo(0, 0);
  });
  await page.waitForFunction(() => document.getElementById('sim-a').visible === false);
  // The page narrows (a phone turned): the canvas is resized, which clears it.
  const before = await page.evaluate(() => document.getElementById('sim-a').renderer.width);
  await page.setViewportSize({ width: 500, height: 900 });
  await page.waitForFunction((w) => document.getElementById('sim-a').renderer.width !== w, before);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const drawn = await page.evaluate(() => {
    const cv = document.getElementById('sim-a').shadowRoot.querySelector('canvas.world');
    const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data;
    let opaque = 0;
    for (let i = 3; i < d.length; i += 16) if (d[i] > 0) opaque += 1;
    return { opaque: opaque / (d.length / 16), width: cv.width };
  });
  assert.ok(drawn.opaque > 0.9, `the canvas (${drawn.width} px) holds the world while out of view: ${(drawn.opaque * 100).toFixed(0)} % drawn`);
  assert.equal(await page.evaluate(() => document.getElementById('sim-a').visible), false, 'still out of view');
  assert.deepEqual(errors, []);
  await context.close();
});

/** A page of `n` elements (served at /four.html by the test's route), each autoplaying its own world. */
function embedsPage(n) {
  const presets = ['spirals', 'blocks', 'rooms', 's-shaped', 'office', 'cluttered'];
  const els = Array.from({ length: n }, (_, k) => `<munav-sim id="e${k}" preset="${presets[k % presets.length]}" autoplay controls="minimal"></munav-sim>`).join('\n');
  return `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>embeds</title><link rel="icon" href="data:,">
<script type="module" src="munav-sim.js"></script></head><body style="width:900px">${els}</body></html>`;
}

test('a page of four elements fetches and compiles the core module once: every worker gets the page\'s compiled module', async () => {
  const wasm = [];
  const { page, context, errors } = await openPage(env, 'embed-four.html', { width: 1000, height: 3200 }, {
    prepare: async (ctx) => {
      await ctx.route('**/embed-four.html', (route) => route.fulfill({ contentType: 'text/html', body: embedsPage(4) }));
      // The context's requests: the page's and its workers' alike (a route sees only the page's).
      ctx.on('request', (r) => {
        if (r.url().endsWith('/munav_bg.wasm')) wasm.push(r.url());
      });
    },
  });
  await page.waitForFunction(() => [0, 1, 2, 3].every((k) => Number(document.getElementById(`e${k}`).outcome?.steps) > 0), null, { timeout: 60000 });
  // Every element's run is in its worker (not fallen back to the page's thread).
  assert.deepEqual(await page.evaluate(() => [0, 1, 2, 3].map((k) => document.getElementById(`e${k}`).runner.remote)), [true, true, true, true]);
  // Once every worker has its module (each posted its 'ready'), still the one request.
  await page.waitForFunction(() => [0, 1, 2, 3].every((k) => document.getElementById(`e${k}`).runner.host.ready), null, { timeout: 60000 });
  assert.equal(wasm.length, 1, `munav_bg.wasm fetched ${wasm.length} times`);
  assert.deepEqual(errors, []);
  await context.close();

  // The demo page too: its simulation worker and its trap worker take the page's module.
  const demo = await openPage(env, 'index.html?bench&worker=1', undefined, {
    prepare: async (ctx) => ctx.on('request', (r) => {
      if (r.url().endsWith('/munav_bg.wasm')) wasm.push(r.url());
    }),
  });
  await demo.page.waitForFunction(() => window.munavBench?.runner.host?.ready, null, { timeout: 60000 });
  await demo.page.click('[data-testid="trap-run"]');
  await demo.page.waitForSelector('[data-testid="trap-status"][data-state="done"]', { timeout: 120000 });
  assert.equal(wasm.length, 2, `the demo page fetched munav_bg.wasm ${wasm.length - 1} times`);
  assert.deepEqual(demo.errors, []);
  await demo.context.close();
});

/** Whether the label box ("x,y,w,h,angle": centre, size, turn) reaches within `r` px of point p. */
function labelNear([x, y, w, h, a], p, r) {
  const dx = p[0] - x;
  const dy = p[1] - y;
  const u = dx * Math.cos(a) + dy * Math.sin(a);
  const v = -dx * Math.sin(a) + dy * Math.cos(a);
  const du = Math.max(0, Math.abs(u) - w / 2);
  const dv = Math.max(0, Math.abs(v) - h / 2);
  return Math.hypot(du, dv) < r;
}

test('the M-line\'s label keeps off the start and goal markers, whatever the start and goal (embed page, short and reversed lines)', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const worlds = [
    null, // the embed page's own spiral
    { version: 1, start: [1, 1], goal: [3.2, 1.6], obstacles: [], bounds: { min: [0, 0], max: [10, 8] } },
    { version: 1, start: [9, 7], goal: [1, 1], obstacles: [{ type: 'circle', center: [5, 4], radius: 1 }], bounds: { min: [0, 0], max: [10, 8] } },
    { version: 1, start: [0.5, 4], goal: [9.5, 4.2], obstacles: [{ type: 'rect', min: [4, 3], max: [6, 5] }], bounds: { min: [0, 0], max: [10, 8] } },
    // Start and goal 0.7 m apart: wherever the label went it would cover one of them.
    { version: 1, start: [5, 4], goal: [5.6, 4.3], obstacles: [], bounds: { min: [0, 0], max: [10, 8] }, tooShort: true },
  ];
  for (const w of worlds) {
    if (w) {
      await page.evaluate((json) => {
        const el = document.getElementById('sim-b');
        el.setAttribute('src', `data:application/json,${encodeURIComponent(json)}`);
      }, JSON.stringify({ ...w, tooShort: undefined }));
    }
    await page.waitForFunction((want) => {
      const el = document.getElementById('sim-b');
      const sc = el.scenario;
      return el.renderer && sc && (!want || (sc.start[0] === want[0] && sc.start[1] === want[1]));
    }, w?.start ?? null, { timeout: 30000 });
    // Two frames later the new world's marks are drawn.
    const got = await page.evaluate(async () => {
      for (let k = 0; k < 2; k++) await new Promise((r) => requestAnimationFrame(r));
      const el = document.getElementById('sim-b');
      const label = el.shadowRoot.querySelector('canvas.world').dataset.mlineLabel;
      const sc = el.scenario;
      return { label: (label ?? '').split(',').map(Number), s: el.renderer.toScreen(sc.start), g: el.renderer.toScreen(sc.goal), w: el.renderer.width, h: el.renderer.height };
    });
    if (w?.tooShort) {
      assert.deepEqual(got.label, [0], 'no place clear of the markers: no label (the key names the line)');
      continue;
    }
    assert.equal(got.label.length, 5, 'the label\'s place is published');
    for (const [name, p] of [['start', got.s], ['goal', got.g]]) {
      // The marker's disc (radius 9) and its letter (up and to the right of it).
      assert.ok(!labelNear(got.label, p, 11), `the label ${got.label} covers the ${name} marker at ${p}`);
      assert.ok(!labelNear(got.label, [p[0] + 13, p[1] - 13], 7), `the label ${got.label} covers the ${name}'s letter`);
    }
    const [x, y] = got.label;
    assert.ok(x > 0 && y > 0 && x < got.w && y < got.h, 'the label is on the canvas');
  }
  await shot(page, 'embed-mline-label');
  assert.deepEqual(errors, []);
  await context.close();
});

test('the left edge\'s metre labels stand above their ticks, so "10" does not read as "–10"', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.waitForFunction(() => document.getElementById('sim-a').shadowRoot.querySelector('canvas.world').dataset.yTicks?.length > 0, null, { timeout: 30000 });
  const rows = await page.evaluate(() => {
    const cv = document.getElementById('sim-a').shadowRoot.querySelector('canvas.world');
    const dpr = cv.width / cv.clientWidth;
    const ctx = cv.getContext('2d');
    return cv.dataset.yTicks.split(';').map((t) => {
      const [py, label] = t.split(':');
      // Dark (text) pixels on the tick's own line, right of the 6 px tick: a label beside the tick puts them there.
      const y = Math.round(Number(py) * dpr);
      const img = ctx.getImageData(Math.round(8 * dpr), y - 1, Math.round(16 * dpr), 3).data;
      let dark = 0;
      for (let i = 0; i < img.length; i += 4) if (Math.max(img[i], img[i + 1], img[i + 2]) < 120) dark += 1;
      // And the label itself is drawn just above the tick.
      const above = ctx.getImageData(Math.round(2 * dpr), y - Math.round(12 * dpr), Math.round(14 * dpr), Math.round(10 * dpr)).data;
      let text = 0;
      for (let i = 0; i < above.length; i += 4) if (Math.max(above[i], above[i + 1], above[i + 2]) < 120) text += 1;
      return { label, dark, text };
    });
  });
  assert.ok(rows.length >= 2, `ticks: ${JSON.stringify(rows)}`);
  for (const r of rows) {
    assert.equal(r.dark, 0, `no text on the line of the tick of ${r.label}`);
    assert.ok(r.text > 0, `the label ${r.label} above its tick`);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test('the element\'s legend names what is drawn: the overlays shown, and the M-line for Bug2', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const shown = (id) => page.evaluate((elId) => [...document.getElementById(elId).shadowRoot.querySelectorAll('.legend span')]
    .filter((s) => getComputedStyle(s).display !== 'none').map((s) => s.textContent.trim()), id);
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'keyed';
    el.setAttribute('preset', 'blocks');
    el.setAttribute('legend', '');
    document.body.prepend(el);
  });
  await page.waitForFunction(() => document.getElementById('keyed').dataset.phase === 'ready');
  assert.deepEqual(await shown('keyed'), ['heading to the goal', 'boundary following', 'hit', 'leave', 'goal bearing', 'closest obstacle'], 'the default overlays, µNav');
  await page.evaluate(() => {
    const el = document.getElementById('keyed');
    el.setAttribute('overlays', 'trail,hitleave,heat');
    el.setAttribute('algorithm', 'bug2-left');
  });
  await page.waitForFunction(() => document.getElementById('keyed').runner?.runs[0]?.algorithm === 'bug2-left');
  assert.deepEqual(await shown('keyed'), ['heading to the goal', 'boundary following', 'hit', 'leave', 'U = UL line', 'M-line']);
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element moved in the document goes on with its run; one changed while out reloads; one removed stops', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'moved';
    el.setAttribute('preset', 'spirals');
    el.setAttribute('speed', '100');
    el.setAttribute('autoplay', '');
    document.body.prepend(el);
  });
  await page.waitForFunction(() => Number(document.getElementById('moved').outcome?.steps) > 20, null, { timeout: 60000 });
  const moved = await page.evaluate(() => {
    const el = document.getElementById('moved');
    const runner = el.runner;
    const box = document.createElement('div');
    document.body.append(box);
    box.append(el);
    return new Promise((done) => queueMicrotask(() => done({ same: el.runner === runner, phase: el.dataset.phase })));
  });
  assert.deepEqual(moved, { same: true, phase: 'running' }, 'the run was kept');
  // Changed while out, put back in the same task: the new attribute loads.
  await page.evaluate(() => {
    const el = document.getElementById('moved');
    el.remove();
    el.setAttribute('preset', 'blocks');
    document.body.prepend(el);
  });
  await page.waitForFunction(() => document.getElementById('moved').scenario?.obstacles?.length === 3, null, { timeout: 30000 });
  // Removed: ended once the task is over.
  const removed = await page.evaluate(() => {
    const el = document.getElementById('moved');
    el.remove();
    return new Promise((done) => setTimeout(() => done(el.runner), 0));
  });
  assert.equal(removed, null);
  assert.deepEqual(errors, []);
  await context.close();
});

test('overlays="heat" set on a loaded element samples its heat map; a playing run\'s U = UL line comes from the element\'s contour worker', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'heated';
    el.setAttribute('preset', 'maze');
    document.body.prepend(el);
  });
  await page.waitForFunction(() => document.getElementById('heated').dataset.phase === 'ready');
  assert.equal(await page.evaluate(() => document.getElementById('heated').renderer.field), null, 'no heat map asked for');
  // The heat overlay alone switched on (no other attribute reloads the world): sampled, its line drawn.
  await page.evaluate(() => document.getElementById('heated').setAttribute('overlays', 'trail,heat'));
  await page.waitForFunction(() => {
    const r = document.getElementById('heated').renderer;
    return r.field != null && r.contourDrawn != null && r.contourDrawn === r.contourCache;
  }, null, { timeout: 30000 });
  // Played: the moving level's line is stroked in the worker (the element's thread traces, the worker strokes).
  await page.evaluate(() => {
    const el = document.getElementById('heated');
    el.setAttribute('speed', '40');
    el.shadowRoot.querySelector('.play').click();
  });
  await page.waitForFunction(() => document.getElementById('heated').renderer.contourFrom === 'worker', null, { timeout: 60000 });
  assert.deepEqual(errors, []);
  await context.close();
});

/** A scenario of a `size` × `size` grid of 0.1 m cells: its border and a wall with a door across the middle. */
function gridWorld(size) {
  const bytes = new Uint8Array(Math.ceil((size * size) / 8));
  const set = (c, r) => {
    const i = r * size + c;
    bytes[i >> 3] |= 1 << (i & 7);
  };
  for (let k = 0; k < size; k++) {
    set(k, 0);
    set(k, size - 1);
    set(0, k);
    set(size - 1, k);
    if (k < size * 0.4 || k > size * 0.6) set(size >> 1, k);
  }
  const grid = { type: 'grid', origin: [0, 0], resolution: 0.1, width: size, height: size, cells: Buffer.from(bytes).toString('base64') };
  const m = size * 0.1;
  return { version: 1, start: [m * 0.25, m * 0.5], goal: [m * 0.75, m * 0.5], obstacles: [grid] };
}

test('<munav-sim src> of a 600 × 600 grid world: built in its worker, not on the page (heat map from there), it runs; a world the worker refuses shows its message', async () => {
  const page0 = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>big</title><link rel="icon" href="data:,">
<script type="module" src="munav-sim.js"></script></head><body style="width:900px">
<munav-sim id="big" src="big.json" overlays="trail,heat" speed="max" autoplay controls="minimal"></munav-sim>
<munav-sim id="bad" src="bad.json" controls="minimal"></munav-sim></body></html>`;
  const good = gridWorld(600);
  // The goal in the wall: refused, by the worker (the page asks nothing of such a world).
  const bad = { ...good, goal: [30, 5] };
  const { page, context, errors } = await openPage(env, 'embed-big.html', { width: 1000, height: 1600 }, {
    prepare: async (ctx) => {
      await ctx.route('**/embed-big.html', (route) => route.fulfill({ contentType: 'text/html', body: page0 }));
      await ctx.route('**/big.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(good) }));
      await ctx.route('**/bad.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(bad) }));
    },
  });
  await page.waitForFunction(() => document.getElementById('big').dataset.status === 'reached', null, { timeout: 120000 });
  const big = await page.evaluate(() => {
    const el = document.getElementById('big');
    return { detached: el.runner.detached, remote: el.runner.remote, field: el.renderer.field?.cols ?? null };
  });
  assert.deepEqual(big, { detached: true, remote: true, field: 120 });
  // Its U = UL line traced and stroked in the element's contour worker: no segments on the page.
  await page.waitForFunction(() => {
    const r = document.getElementById('big').renderer;
    return r.contourDrawn != null && r.contourDrawn === r.contourCache && r.contourFrom === 'worker';
  }, null, { timeout: 60000 });
  assert.equal(await page.evaluate(() => document.getElementById('big').renderer.contourCache.segments), null);
  await page.waitForFunction(() => document.getElementById('bad').dataset.status === 'error', null, { timeout: 60000 });
  assert.match(await page.locator('#bad [data-testid="error"]').textContent(), /cannot start: goal: goal is in occupied cell/);
  await shot(page, 'embed-big-src');
  assert.deepEqual(errors, []);
  await context.close();
});

test('an element loads its world once for the attributes of one task: an upgrade\'s src, speed and algorithm fetch the src once; a script\'s three changes load once', async () => {
  const page0 = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>once</title><link rel="icon" href="data:,"></head><body style="width:700px">
<munav-sim id="once" src="once.json" speed="50" algorithm="bug2-left" controls="full"></munav-sim>
<script type="module" src="munav-sim.js"></script></body></html>`;
  let fetched = 0;
  const { page, context, errors } = await openPage(env, 'embed-once.html', { width: 800, height: 800 }, {
    prepare: async (ctx) => {
      await ctx.route('**/embed-once.html', (route) => route.fulfill({ contentType: 'text/html', body: page0 }));
      await ctx.route('**/once.json', (route) => {
        fetched += 1;
        route.fulfill({ contentType: 'application/json', body: JSON.stringify(gridWorld(60)) });
      });
    },
  });
  // (The element is upgraded when the module defines it: each of its observed attributes is announced, then its connection.)
  await page.waitForFunction(() => document.getElementById('once').dataset.phase === 'ready', null, { timeout: 60000 });
  const first = await page.evaluate(() => {
    const el = document.getElementById('once');
    return { loads: el.loadToken, speed: el.runner.stepsPerSecond, algorithm: el.runner.runs[0].algorithm };
  });
  assert.deepEqual(first, { loads: 1, speed: 50, algorithm: 'bug2-left' });
  assert.equal(fetched, 1, 'src fetched once');
  // A script sets three attributes in a row: one load, of the last state.
  await page.evaluate(() => {
    const el = document.getElementById('once');
    el.removeAttribute('src');
    el.setAttribute('preset', 'spirals');
    el.setAttribute('algorithm', 'munav');
  });
  await page.waitForFunction(() => document.getElementById('once').runner.runs[0]?.algorithm === 'munav' && document.getElementById('once').dataset.phase === 'ready');
  assert.equal(await page.evaluate(() => document.getElementById('once').loadToken), 2);
  assert.equal(fetched, 1);
  // A speed set on the loaded element applies at once, without a load.
  await page.evaluate(() => document.getElementById('once').setAttribute('speed', '120'));
  assert.deepEqual(await page.evaluate(() => [document.getElementById('once').loadToken, document.getElementById('once').runner.stepsPerSecond]), [2, 120]);
  assert.deepEqual(errors, []);
  await context.close();
});

test('elements added together build their worlds in separate tasks, not all in one long task', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  // The module is loaded (the page's own elements have started).
  await page.waitForFunction(() => document.getElementById('sim-a').dataset.phase !== undefined, null, { timeout: 60000 });
  const firstSeen = await page.evaluate(() => new Promise((resolve) => {
    const box = document.createElement('div');
    box.id = 'together';
    // A mutation observer's callback runs at the end of the task (its microtasks) that set the first
    // element's data-phase: the elements loaded by then are those whose loads ran in that same task.
    new MutationObserver((records, observer) => {
      if (!records.some((r) => r.attributeName === 'data-phase')) return;
      observer.disconnect();
      resolve([...box.children].filter((el) => el.dataset.phase).length);
    }).observe(box, { subtree: true, attributes: true, attributeFilter: ['data-phase'] });
    box.innerHTML = ['blocks', 'rooms', 'spirals', 'maze', 'office', 'cluttered'].map((p) => `<munav-sim preset="${p}"></munav-sim>`).join('');
    document.body.prepend(box);
  }));
  assert.equal(firstSeen, 1, `${firstSeen} of 6 elements loaded in the task of the first`);
  await page.waitForFunction(() => [...document.querySelectorAll('#together > munav-sim')].every((el) => el.dataset.phase === 'ready'), null, { timeout: 60000 });
  assert.deepEqual(errors, []);
  await context.close();
});

test('a zoom of the page (the pixel ratio changes, a fixed-width element keeps its CSS size) redraws the canvases sharp: an element paused, its plots, and the demo page', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  await page.evaluate(() => {
    const el = document.createElement('munav-sim');
    el.id = 'fixed';
    el.setAttribute('preset', 'blocks');
    el.setAttribute('plots', '');
    el.style.width = '420px';
    document.body.prepend(el);
  });
  await waitUntil(page, '#fixed to be ready', () => document.getElementById('fixed')?.dataset.phase === 'ready', null, { state: elementStates, timeout: 30000 });
  // Each canvas's backing store against its CSS width times the pixel ratio.
  const sharp = (sel) => {
    const root = sel ? document.querySelector(sel).shadowRoot : document;
    const list = [...root.querySelectorAll(sel ? 'canvas.world, canvas.plots' : '[data-testid="world"]')];
    return list.length > 0 && list.every((c) => c.clientWidth > 0 && c.width === Math.round(c.clientWidth * devicePixelRatio));
  };
  const sizes = (sel) => {
    const root = sel ? document.querySelector(sel).shadowRoot : document;
    return `pixel ratio ${devicePixelRatio}: ${[...root.querySelectorAll('canvas')].map((c) => `${c.className || c.dataset.testid} ${c.width} for ${c.clientWidth} px`).join(', ')}`;
  };
  await waitUntil(page, 'the element drawn at ratio 1', sharp, '#fixed', { state: sizes, timeout: 30000 });
  // As Ctrl + plus does to the pixel ratio (the DevTools protocol's emulation: no resize of the window).
  const zoom = async (p) => (await context.newCDPSession(p)).send('Emulation.setDeviceMetricsOverride', { width: 1280, height: 900, deviceScaleFactor: 2, mobile: false });
  await zoom(page);
  await waitUntil(page, 'the paused element and its plots drawn at ratio 2', sharp, '#fixed', { state: sizes, timeout: 30000 });
  const demo = await context.newPage();
  await demo.goto(new URL('index.html', page.url()).href);
  await demo.waitForSelector('body[data-ready="true"]', { timeout: 60000 });
  await waitUntil(demo, 'the demo\'s canvas drawn at ratio 1', sharp, null, { state: sizes, timeout: 30000 });
  await zoom(demo);
  await waitUntil(demo, 'the demo\'s canvas drawn at ratio 2', sharp, null, { state: sizes, timeout: 30000 });
  assert.deepEqual(errors, []);
  await context.close();
});
