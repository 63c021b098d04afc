import { chromium } from 'playwright-core';
const b = await chromium.launch({ executablePath: '/usr/bin/chromium' });
const p = await b.newPage({ viewport: { width: 1400, height: 1000 } });
const errors = [];
p.on('pageerror', (e) => errors.push(String(e)));
await p.goto('http://127.0.0.1:8123/');
await p.waitForTimeout(1000);
// speed slider to max
const s = await p.$('input[type=range]');
const box = await s.boundingBox();
await p.mouse.click(box.x + box.width - 2, box.y + box.height / 2);
await p.keyboard.press('End');
await p.click('text=▶ Run');
await p.waitForTimeout(6000);
await p.screenshot({ path: '/tmp/ux2.png', fullPage: true });
console.log(await p.$eval('#status, .status, [role=status]', (e) => e.textContent).catch(() => 'no status el'));
console.log('errors', JSON.stringify(errors));
await b.close();
