// The munav package's entry under Node (the "node" export condition; copied
// into www/pkg/ by scripts/build-wasm.sh): reads munav_bg.wasm from next to
// this file and instantiates it synchronously, so that
// `import { Simulation } from 'munav'` is ready to use without `init()`.
// Everything else is the browser entry, munav.js; calling its `init()`
// again is harmless (it returns the instance already made). The maps
// functions (`importMap`, `parseScen`, `shortestLength`) stay asynchronous,
// as in munav.js: the first call reads and instantiates munav_maps_bg.wasm.
import { readFileSync } from 'node:fs';
import { initSync } from './munav_bindgen.js';
import { mapsFunctions } from './maps-loader.js';

initSync({ module: readFileSync(new URL('./munav_bg.wasm', import.meta.url)) });

export * from './munav.js';
export { default } from './munav.js';

// These shadow munav.js's (a module's own exports take precedence over
// `export *`), which would fetch the file by URL.
export const { importMap, parseScen, shortestLength } = mapsFunctions((glue) =>
  glue.initSync({ module: readFileSync(new URL('./munav_maps_bg.wasm', import.meta.url)) }),
);
