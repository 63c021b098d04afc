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
import { mapsFunctions } from './maps-loader.js';

export * from './munav_bindgen.js';
export { default } from './munav_bindgen.js';
export { wasmMemory as memory } from './munav_bindgen.js';

export const { importMap, parseScen, shortestLength } = mapsFunctions((glue) => glue.default());
