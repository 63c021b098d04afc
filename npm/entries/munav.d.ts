// Types of the munav package's entry for browsers and bundlers (munav.js):
// the wasm-bindgen declarations of the core module plus `memory`, and the
// maps functions, asynchronous because they load a second module on first use.
import type { ImportOptions, ResolvedScenario, Scenario, ScenProblem } from './munav_bindgen.js';

export * from './munav_bindgen.js';
export { default } from './munav_bindgen.js';
export { wasmMemory as memory } from './munav_bindgen.js';

/**
 * Imports an occupancy map (`kind`: `movingai`/`map`, `ros`/`yaml`,
 * `image`/`pgm`/`png`) as a scenario object with one `grid` obstacle.
 * Rejects with an `Error` naming the field or the file's line.
 */
export declare function importMap(
  data: string | Uint8Array | ArrayBuffer,
  kind: string,
  options?: ImportOptions,
): Promise<ResolvedScenario>;

/** The problems of a MovingAI `.scen` file (cells from the top-left). */
export declare function parseScen(data: string | Uint8Array | ArrayBuffer): Promise<ScenProblem[]>;

/**
 * The length (m) of the shortest collision-free path found for the robot's
 * disc from the scenario's start to its goal, or `undefined` where none is
 * found; e.g. `await shortestLength(sim.scenario())`.
 */
export declare function shortestLength(scenario: Scenario): Promise<number | undefined>;
