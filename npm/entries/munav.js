// The munav package's entry for browsers and bundlers (copied into www/pkg/
// by scripts/build-wasm.sh): the wasm-bindgen glue plus `memory`.
// Call `await init()` once before anything else; it fetches munav_bg.wasm
// from next to the glue (`new URL('munav_bg.wasm', import.meta.url)`).
export * from './munav_bindgen.js';
export { default } from './munav_bindgen.js';
export { wasmMemory as memory } from './munav_bindgen.js';
