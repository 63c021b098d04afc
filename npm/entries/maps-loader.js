// The maps functions of the munav package's two entries (munav.js for
// browsers and bundlers, node.js under Node; copied into www/pkg/ by
// scripts/build-wasm.sh): they differ only in how the maps module's glue
// (munav_maps_bindgen.js, next to this file) instantiates
// munav_maps_bg.wasm, which `instantiate(glue)` does.

/**
 * `{importMap, parseScen, shortestLength}`, asynchronous: the first call
 * imports the maps module's glue and awaits `instantiate(glue)`; later calls
 * reuse it. A failed load (the file missing, the network down) is not
 * remembered: the next call tries again.
 */
export function mapsFunctions(instantiate) {
  let maps = null;
  const load = () => {
    maps ??= import('./munav_maps_bindgen.js')
      .then(async (glue) => {
        await instantiate(glue);
        return glue;
      })
      .catch((err) => {
        maps = null;
        throw err;
      });
    return maps;
  };
  return {
    /** `importMap(data, kind, options?)`: a scenario object on an occupancy map (docs/JS_API.md). */
    importMap: async (data, kind, options) => (await load()).importMap(data, kind, options),
    /** `parseScen(data)`: the problems of a MovingAI `.scen` file. */
    parseScen: async (data) => (await load()).parseScen(data),
    /** `shortestLength(scenario)`: the shortest collision-free path's length (m), or undefined. */
    shortestLength: async (scenario) => (await load()).shortestLength(scenario),
  };
}
