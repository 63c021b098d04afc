// Copies the browser builds of the page's npm dependencies into www/vendor/
// (git-ignored), so the demo runs as plain ES modules without a bundler.
// Run by `make build` and `npm run vendor`; needs `npm install` first.
import { copyFileSync, mkdirSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const out = join(root, 'www', 'vendor');

/** [file in node_modules, name in www/vendor/] */
const files = [
  ['uplot/dist/uPlot.esm.js', 'uPlot.esm.js'],
  ['uplot/dist/uPlot.min.css', 'uPlot.min.css'],
];

mkdirSync(out, { recursive: true });
for (const [from, to] of files) {
  const src = join(root, 'node_modules', from);
  if (!existsSync(src)) {
    console.error(`vendor: ${from} is missing; run \`npm install\` first`);
    process.exit(1);
  }
  copyFileSync(src, join(out, to));
}
console.log(`vendor: copied ${files.length} files into www/vendor/`);
