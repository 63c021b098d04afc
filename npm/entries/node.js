// The munav package's entry under Node (the "node" export condition; copied
// into www/pkg/ by scripts/build-wasm.sh): reads munav_bg.wasm from next to
// this file and instantiates it synchronously, so that
// `import { Simulation } from 'munav'` is ready to use without `init()`.
// Everything else is the browser entry, munav.js; calling its `init()`
// again is harmless (it returns the instance already made).
import { readFileSync } from 'node:fs';
import { initSync } from './munav_bindgen.js';

initSync({ module: readFileSync(new URL('./munav_bg.wasm', import.meta.url)) });

export * from './munav.js';
export { default } from './munav.js';
