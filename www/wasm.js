// Loads the µNav WebAssembly package once per page and shares it between the
// main demo and every <munav-sim> element. The package (www/pkg/, built by
// `make build`) follows the contract in docs/JS_API.md.

let loading = null;

/**
 * Resolves to the module's exports (`Simulation`, `presets`, `preset`,
 * `validateScenario`, `memory`, `version`) after `init()` has run.
 * @returns {Promise<object>}
 */
export function loadMunav() {
  if (!loading) {
    // A literal specifier, resolved against this module: a browser finds the
    // package next to it, and a bundler (Vite, esbuild) sees and bundles it.
    loading = import('./pkg/munav.js').then(async (mod) => {
      const raw = await mod.default();
      // `init()` resolves to the instance's exports, whose `memory` is the
      // module's WebAssembly.Memory: the same object the package's
      // `memory()` returns, taken from the source.
      const memory = typeof mod.memory === 'function' ? mod.memory : () => raw.memory;
      return Object.freeze({ ...mod, memory });
    });
  }
  return loading;
}

/** The message of a thrown value, whether an `Error` or a plain string. */
export function errorMessage(err) {
  if (err instanceof Error) return err.message;
  return String(err);
}
