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

initSync({ module: readFileSync(new URL('./munav_bg.wasm', import.meta.url)) });

export * from './munav.js';
export { default } from './munav.js';

let maps = null;

/** The maps module's exports, read from disk and instantiated on the first call (a failure is retried on the next). */
function loadMaps() {
  maps ??= import('./munav_maps_bindgen.js')
    .then((mod) => {
      mod.initSync({ module: readFileSync(new URL('./munav_maps_bg.wasm', import.meta.url)) });
      return mod;
    })
    .catch((err) => {
      maps = null;
      throw err;
    });
  return maps;
}

// These shadow munav.js's (a module's own exports take precedence over
// `export *`), which would fetch the file by URL.
export async function importMap(data, kind, options) {
  return (await loadMaps()).importMap(data, kind, options);
}

export async function parseScen(data) {
  return (await loadMaps()).parseScen(data);
}

export async function shortestLength(scenario) {
  return (await loadMaps()).shortestLength(scenario);
}
