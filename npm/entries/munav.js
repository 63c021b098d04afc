// The munav package's entry for browsers and bundlers (copied into www/pkg/
// by scripts/build-wasm.sh): the wasm-bindgen glue of the core module plus
// `memory`, and the maps functions, which live in a second module.
// Call `await init()` once before anything else; it fetches munav_bg.wasm
// from next to the glue (`new URL('munav_bg.wasm', import.meta.url)`).
//
// `importMap`, `parseScen` and `shortestLength` are asynchronous: the first
// call imports the maps module's glue (munav_maps_bindgen.js), which fetches
// and instantiates munav_maps_bg.wasm from next to itself; later calls reuse
// it. The two modules share nothing but plain JavaScript values (a scenario
// object, bytes), so a page that never imports a map never downloads it.
export * from './munav_bindgen.js';
export { default } from './munav_bindgen.js';
export { wasmMemory as memory } from './munav_bindgen.js';

let maps = null;

/**
 * The maps module's exports, loaded and instantiated on the first call. A
 * failed load (the file missing, the network down) is not remembered: the
 * next call tries again.
 */
function loadMaps() {
  maps ??= import('./munav_maps_bindgen.js')
    .then(async (mod) => {
      await mod.default();
      return mod;
    })
    .catch((err) => {
      maps = null;
      throw err;
    });
  return maps;
}

/** `importMap(data, kind, options?)`: a scenario object on an occupancy map (docs/JS_API.md). */
export async function importMap(data, kind, options) {
  return (await loadMaps()).importMap(data, kind, options);
}

/** `parseScen(data)`: the problems of a MovingAI `.scen` file. */
export async function parseScen(data) {
  return (await loadMaps()).parseScen(data);
}

/** `shortestLength(scenario)`: the shortest collision-free path's length (m), or undefined. */
export async function shortestLength(scenario) {
  return (await loadMaps()).shortestLength(scenario);
}
