// Loads the µNav WebAssembly package once per page and shares it between the
// main demo and every <munav-sim> element. The package (www/pkg/, built by
// `make build`) follows the contract in docs/JS_API.md.
//
// The core module (munav_bg.wasm) is fetched and compiled once per page:
// the compiled `WebAssembly.Module` (`sharedModule()`) is what the page's
// instance is made from, and what the workers (the simulation worker of the
// page and of every <munav-sim>, the trap worker) are sent to instantiate
// their own copies from, instead of each fetching and compiling the file.

let loading = null;
/** The compiled core module, once `loadMunav` has resolved (null where it could not be had). */
let compiled = null;

/**
 * Fetches and compiles the core module (streaming where the server gives
 * the `application/wasm` type), or null when this fails (the package's own
 * `init()` then fetches it, and says why it cannot).
 */
async function compileCore() {
  // A literal URL resolved against this module: a bundler sees the asset too.
  const url = new URL('./pkg/munav_bg.wasm', import.meta.url);
  try {
    if (typeof WebAssembly.compileStreaming === 'function') {
      try {
        return await WebAssembly.compileStreaming(fetch(url));
      } catch {
        // A server that sends another type: compiled from the bytes below.
      }
    }
    const res = await fetch(url);
    if (!res.ok) return null;
    return await WebAssembly.compile(await res.arrayBuffer());
  } catch {
    return null;
  }
}

/**
 * Resolves to the module's exports (`Simulation`, `presets`, `preset`,
 * `validateScenario`, `memory`, `version`) after `init()` has run.
 * @returns {Promise<object>}
 */
export function loadMunav() {
  if (!loading) {
    // A literal specifier, resolved against this module: a browser finds the
    // package next to it, and a bundler (Vite, esbuild) sees and bundles it.
    loading = Promise.all([import('./pkg/munav.js'), compileCore()]).then(async ([mod, module]) => {
      const raw = await (module ? mod.default({ module_or_path: module }) : mod.default());
      compiled = module;
      // `init()` resolves to the instance's exports, whose `memory` is the
      // module's WebAssembly.Memory: the same object the package's
      // `memory()` returns, taken from the source.
      const memory = typeof mod.memory === 'function' ? mod.memory : () => raw.memory;
      return Object.freeze({ ...mod, memory });
    });
  }
  return loading;
}

/**
 * The page's compiled core module (a `WebAssembly.Module`, which a worker
 * of the same origin takes by `postMessage` and instantiates without
 * fetching or compiling), or null before `loadMunav` resolved or where it
 * could not be compiled apart (a worker then loads the file itself).
 */
export function sharedModule() {
  return compiled;
}

/** The message of a thrown value, whether an `Error` or a plain string. */
export function errorMessage(err) {
  if (err instanceof Error) return err.message;
  return String(err);
}
