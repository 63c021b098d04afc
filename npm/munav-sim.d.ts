// Types of the <munav-sim> custom element (munav-sim.js; the attributes
// are documented in that file's opening comment and in docs/EMBED.md).
// Importing the module defines the element once per page.
import type { Outcome } from './pkg/munav.js';

/**
 * `<munav-sim preset="spirals" algorithm="munav" autoplay controls="minimal">`:
 * a live µNav simulation. Attributes (strings, all optional): `preset`,
 * `preset-params` (a JSON object), `src` (a scenario file's URL),
 * `algorithm`, `autoplay`, `controls` (`minimal` | `full` | `none`),
 * `speed` (steps per second or `max`), `overlays` (comma list of `trail`,
 * `vectors`, `range`, `hitleave`, `heat`), and the display switches
 * `plots`, `readout`, `legend`, `explain` (on when present, unless `off` or
 * `false`), `height` (a number of px, a CSS length or a percentage of the
 * width) and `worker` (`off`:
 * step on the page's thread instead of a Web Worker); docs/EMBED.md has
 * an example of each. The host reflects the run in its `data-phase` and
 * `data-status` attributes and fires `munav-finished` (detail: the run's
 * {@link Outcome}) when the run ends.
 */
export declare class MunavSim extends HTMLElement {
    /** The attributes whose change rebuilds or restyles the simulation. */
    static readonly observedAttributes: string[];
    /** The current outcome of the run; `null` before the world is loaded. */
    readonly outcome: Outcome | null;
}

/** The event fired by a `<munav-sim>` when its run ends. */
export type MunavFinishedEvent = CustomEvent<Outcome>;

declare global {
    interface HTMLElementTagNameMap {
        "munav-sim": MunavSim;
    }
    interface HTMLElementEventMap {
        "munav-finished": MunavFinishedEvent;
    }
}
