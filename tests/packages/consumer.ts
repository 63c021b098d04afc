// A TypeScript program using the munav package as a user would, type-checked
// (`tsc --noEmit`, strict) against the installed package by npm.test.mjs,
// with the bundler and the Node module resolutions. Each `@ts-expect-error`
// line must be an error: it fails the check if a type turned into `any` or
// stopped rejecting what the module rejects at run time.

import init, {
    Simulation,
    importMap,
    parseScen,
    shortestLength,
    memory,
    munavDefaults,
    preset,
    presets,
    validateScenario,
    version,
    type AlgorithmName,
    type FieldSample,
    type ImportOptions,
    type ScenProblem,
    type MunavParamsInput,
    type Obstacle,
    type Outcome,
    type PresetInfo,
    type ResolvedScenario,
    type Scenario,
    type SimState,
    type Status,
} from "munav";
import { MunavSim, type MunavFinishedEvent } from "munav/munav-sim.js";

export async function main(): Promise<Outcome> {
    await init();
    const families: PresetInfo[] = presets();
    const first: string = families[0].params[0].name;
    const scenario: ResolvedScenario = preset("spirals", { n: 2 });
    const mine: Scenario = {
        version: 1,
        start: [0, 0],
        goal: [8, 0],
        obstacles: [{ type: "rect", min: [3, -1], max: [5, 1] }],
        robot: { radius: 0.2 },
    };
    const problems: string[] = validateScenario(mine);
    const defaults = munavDefaults();
    const algorithm: AlgorithmName = "bug2-left";
    const params: MunavParamsInput = { ul_max: defaults.ul_max, k1: 8, extensions: { hold_dropouts: false } };
    const paperLike: boolean = defaults.extensions.switch_segments;
    const sim = new Simulation(scenario, "munav", params);
    const paper = new Simulation(scenario, "munav-paper");
    paper.free();
    const other = new Simulation(mine, algorithm);
    const done: number = sim.step(500) + sim.step();
    const status: Status = sim.status();
    const state: SimState = sim.state();
    const turning: number | null = state.mode;
    const sensed = state.obstacle === null ? 0 : state.obstacle[0];
    const field: FieldSample = sim.sampleField({ min: [0, 0], max: [18, 15] }, 90, 75);
    const u: number = field.values[0];
    const mem: WebAssembly.Memory = memory();
    const xy = new Float64Array(mem.buffer, sim.trajectoryPtr(), sim.trajectoryLen());
    const obstacles: Obstacle[] = sim.scenario().obstacles;
    sim.setObstacles([...obstacles, { type: "circle", center: [1, 1], radius: 0.3 }]);
    sim.setGoal([15, 7]);
    // Live edits while the run goes on (docs/JS_API.md, "Dynamic worlds").
    const walker: Obstacle = {
        type: "circle", center: [4, 4], radius: 0.3,
        motion: { type: "waypoints", points: [[4, 4], [8, 4]], speed: 0.4 },
    };
    sim.setObstacle(0, walker);
    sim.moveObstacle(0, 0.5, -0.25);
    sim.pushRobot(0.3, 0);
    const now: (Obstacle | null)[] = sim.obstaclesNow();
    const one: Obstacle | null = sim.obstacleNow(0);
    const then: (Obstacle | null)[] = sim.obstaclesAt(0);
    const oneThen: Obstacle | null = sim.obstacleAt(0, 0);
    const goalThen: [number, number] = sim.goalAt(0);
    const moving: Uint32Array = sim.dynamicObstacles();
    const paths: (number[] | null)[] = sim.motionPaths();
    const t: number = sim.time() + state.time + state.goal[0];
    const hits: number = sim.outcome().obstacle_contacts;
    const timed: Scenario = {
        ...mine,
        events: [
            { when: { time: 5 }, do: { type: "teleport", to: [1, 1] } },
            { when: { enter: { min: [2, 2], max: [3, 3] } }, do: { type: "add_obstacle", obstacle: walker } },
        ],
    };
    console.log(now.length, one?.type, moving.length, paths.length, t, hits, timed.events?.length);
    console.log(then.length, oneThen?.type, goalThen[0]);
    // @ts-expect-error: a motion needs its type's fields
    sim.setObstacle(0, { type: "circle", center: [1, 1], radius: 1, motion: { type: "rotate" } });
    const options: ImportOptions = { cell: 0.5, start: [0, 0], goal: [1, 1] };
    const imported: ResolvedScenario = await importMap("type octile\nheight 2\nwidth 2\nmap\n..\n..\n", "movingai", options);
    const problemsOfScen: ScenProblem[] = await parseScen(new Uint8Array(0));
    const shortest: number | undefined = await shortestLength(sim.scenario());
    console.log(imported.obstacles.length, problemsOfScen.length, shortest);
    const name: AlgorithmName = other.algorithm();
    const v: string = version();
    other.free();
    console.log(first, problems, done, status, turning, sensed, u, xy.length, name, v, paperLike);

    const el: MunavSim = document.createElement("munav-sim");
    el.setAttribute("preset", "blocks");
    el.addEventListener("munav-finished", (e: MunavFinishedEvent) => {
        const reached: boolean = e.detail.reached;
        console.log(reached, el.outcome?.steps);
    });
    const found: MunavSim | null = document.querySelector("munav-sim");
    console.log(found?.outcome);

    // What the types refuse (each one is refused at run time too).
    // @ts-expect-error: the algorithm is one of the known names
    new Simulation(scenario, "dijkstra");
    // @ts-expect-error: a scenario needs its version, start and goal
    new Simulation({ start: [0, 0], goal: [1, 1] }, "munav");
    // @ts-expect-error: the scenario format version is 1
    new Simulation({ version: 2, start: [0, 0], goal: [1, 1] }, "munav");
    // @ts-expect-error: an obstacle's type is one of the format's
    sim.setObstacles([{ type: "blob", center: [1, 1] }]);
    // @ts-expect-error: a circle has a radius
    sim.setObstacles([{ type: "circle", center: [1, 1] }]);
    // @ts-expect-error: µNav has no parameter `rho`
    new Simulation(scenario, "munav", { rho: 1 });
    // @ts-expect-error: an extension is a named flag, not a number
    new Simulation(scenario, "munav", { extensions: { hold_dropouts: 1 } });
    // @ts-expect-error: importMap has no option `cel`
    void importMap("", "movingai", { cel: 1 });
    // @ts-expect-error: importMap is asynchronous (it loads the maps module)
    const notYet: ResolvedScenario = importMap("", "movingai");
    // @ts-expect-error: preset parameters are numbers
    preset("spirals", { n: "2" });
    // @ts-expect-error: a status is a string, not a number
    const n: number = sim.status();
    // @ts-expect-error: an outcome has no `success` field
    console.log(sim.outcome().success, n);
    // @ts-expect-error: memory() is a WebAssembly.Memory, not a buffer
    memory().byteLength;
    // @ts-expect-error: the element's outcome may be null before it loads
    console.log(el.outcome.steps);

    const outcome = sim.outcome();
    sim.free();
    return outcome;
}
