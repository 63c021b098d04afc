// End-to-end test of the <munav-sim> custom element (www/embed.html).

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { setup, openPage, shot } from './harness.mjs';

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

test('the embed page runs two independent elements to an outcome', async () => {
  const { page, context, errors } = await openPage(env, 'embed.html');
  const a = page.locator('#sim-a');
  const b = page.locator('#sim-b');
  // autoplay: both start by themselves.
  await page.waitForFunction(() => ['sim-a', 'sim-b'].every((id) => document.getElementById(id).dataset.phase === 'running'), null, { timeout: 30000 });
  // Pausing one leaves the other running.
  await a.locator('[data-testid="run"]').click();
  assert.equal(await a.getAttribute('data-phase'), 'paused');
  assert.equal(await b.getAttribute('data-phase'), 'running');
  const paused = await page.evaluate(() => document.getElementById('sim-a').outcome.steps);
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => document.getElementById('sim-a').outcome.steps), paused, 'a paused element does not step');
  await a.locator('[data-testid="run"]').click();
  // Each element announces its outcome once.
  await page.evaluate(() => ['sim-a', 'sim-b'].forEach((id) => {
    const el = document.getElementById(id);
    el.addEventListener('munav-finished', (e) => {
      el.dataset.events = `${el.dataset.events ?? ''}${e.detail.status};`;
    });
  }));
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
