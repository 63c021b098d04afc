// Types of the munav package's entry for browsers and bundlers (munav.js):
// the wasm-bindgen declarations plus `memory`.
export * from './munav_bindgen.js';
export { default } from './munav_bindgen.js';
export { wasmMemory as memory } from './munav_bindgen.js';
