//! µNav (Mastrogiovanni, Sgorbissa, Zaccaria, "Robust Navigation in an
//! Unknown Environment With Minimal Sensing and Representation", IEEE Trans.
//! SMC-B 39(1), 2009), sections III–VI.
//!
//! The controller sees only a [`Percept`]: the goal bearing `g` and the
//! closest-obstacle vector `r`, both in the robot frame F_R (origin on the
//! robot, x axis along the current direction of motion). It has no
//! position, no map and no odometry; the type of [`Controller::Input`]
//! makes them unreachable.
//!
//! # What is implemented, by section
//!
//! - Section III: the potential [`potential`] (1) and its derivative
//!   [`potential_derivative`] (2), the repulsive direction
//!   [`repulsive_direction`], the tangents [`tangents`] (3), the weights
//!   [`w_g`] (6), [`w_t`] (7), [`w_f`] (8), the normal law [`normal_law`] (4),
//!   the forced boundary-following law [`boundary_law`] (9) and the tangent
//!   choice [`choose_tangent`] (5).
//! - Section IV: γ, φ, s(φ) ([`side_sign`], (11)), the loop detector α̂ (10)
//!   and the upper bound αub (13); Rules 1 and 2 switch between (4) and (9).
//! - Section V: α built by Algorithm 1 ([`AlphaBuilder`]), β (16) and Rule 3,
//!   `UL = UL0 · max(F(α), F(β))` with F = [`ul_gain`]; Rule 2's cond3 uses
//!   α (not α̂), as section V rewrites it.
//! - Section VI: the random K2 of Algorithm 1 line 16, drawn uniformly in
//!   `[0, Kgain·(Δαub_i − Δα_i)]` from the simulation's seeded generator.
//!
//! # Choices where the paper leaves room
//!
//! - **Discrete time.** The controller is called every `dt` seconds
//!   ([`MuNav::with_time_step`], default [`DEFAULT_TIME_STEP`]); the
//!   integrals (10), (13), (16) are sums over steps. γ̇·dt is the
//!   *wrapped* difference (in (−π, π]) of successive γ samples
//!   ([`wrap_angle`]), never the raw difference, so a goal bearing crossing
//!   ±π does not create a spurious 2π jump.
//! - **Noise filtering of γ̇.** α̂ (10) and β (16) use the raw wrapped
//!   differences: with s(φ) constant the sum of the increments of α̂
//!   telescopes to the change of γ, so noise does not accumulate in it and
//!   Theorems 1–4 hold exactly in discrete time. αub (13) sums |γ̇|, which
//!   noise does accumulate in: with the hexapod's ±5° bearing noise the raw
//!   differences would add ≈ 2 rad/s of pure noise to αub, so cond3
//!   (α ≤ αub) would be true again after a fraction of a loop whatever α is,
//!   and the robot could never be forced to follow a boundary long enough to
//!   escape a concavity (section IV notes that noise makes αub grow faster;
//!   the filter keeps that effect small instead of dominant). αub therefore
//!   integrates the increments of a first-order low-pass filter of γ on the
//!   circle, time constant [`GAMMA_FILTER_TIME`] (0.25 s); without noise it
//!   sums the same total turning, only slightly later.
//! - **Hit and leave points** (section III): a hit is the first step at
//!   which U > 0 after a step with U = 0 (the run starts as if the previous
//!   step had U = 0); a leave is the first step at which U = 0 after a step
//!   with U > 0. They trigger Algorithm 1 and the tangent choice only; no
//!   position is ever stored. An obstacle beyond `rho_max` (or not sensed)
//!   gives U = 0, so in the paper's algorithm a dropped reading is a leave
//!   followed by a hit (extension `hold_dropouts` bridges it).
//! - **Tangent choice (5).** Made "when approaching the obstacle": at the
//!   hit point, and again at every switch to boundary following (Rule 1,
//!   which the paper describes with the same words, "when the robot is
//!   approaching an obstacle"). It takes the tangent with the larger x
//!   component in F_R, i.e. the one closer to the current direction of
//!   motion (ties, a head-on approach, pick the left tangent t1). Between
//!   those instants the choice (left or right) is kept; t itself is
//!   recomputed from the current f at every step. Choosing only at hit
//!   points would be wrong where U never returns to 0: in the nested rooms
//!   of the `rooms` family (corridors narrower than 2ρmax) the whole run is
//!   one obstacle segment, and a tangent fixed at the first hit sends the
//!   robot the long way round at every later approach (3506 steps on the
//!   default `rooms` scenario instead of 846; Bug2 needs 839–873).
//! - **s(φ)** (11) is `sign(sin φ)`, 1 when `sin φ = 0` ([`side_sign`]).
//!   With no obstacle sensed f = 0, φ is reported as 0 and s = 1. On an
//!   obstacle segment (U > 0) s is the side of the tangent currently
//!   chosen: +1 for t1, −1 for t2 ([`Tangent::side_sign`]). This is
//!   what `sign(sin φ)` equals along the paper's trajectories, and what the
//!   paper relies on: "s(φ) depends exclusively on the tangent vector t
//!   chosen to avoid obstacles" (section IV) and "s(φ) is constant along
//!   O_i" (proof of Theorem 6). Evaluating sin φ literally flips s whenever
//!   the robot turns its back to the obstacle (φ ≈ 0), which the normal
//!   law does in discrete time when it peels off a wall inside a
//!   concavity while U stays > 0; the flipped sign cancels the 2π that α̂
//!   should gain per loop (Theorem 3): in the U-shaped trap of
//!   `tests/munav_traps.rs` with the start 0.3 m off its axis, the robot
//!   then needs 9082 steps instead of 1126 to escape. The telemetry channel `s_phi` shows the s that α̂ and β use.
//! - **Rounding of α̂ − α̂h** (Algorithm 1, Theorem 2): the difference is
//!   snapped to the nearest multiple of 2π when it lies within
//!   [`DEFAULT_ROUND_TOLERANCE`] (π/4) of it; otherwise (a segment that did
//!   not start or end heading to the goal, e.g. when the run starts next to
//!   an obstacle) it is used as measured. The branch of lines 6, 9, 12 is
//!   then chosen by the sign of the (snapped) difference. The test
//!   `αacc ≥ 2π` of line 15 allows 1e-9 rad of float rounding, so that K1
//!   increments of 2π/K1 do add up to a jump.
//! - **αub** is reset to 0 at each switch to boundary following (Rule 1)
//!   and integrates `|γ̇| + ε` from there on.
//! - **K2** is drawn at every leave point (so the draws are visible even
//!   when line 16 is not executed); `Δα_i` is the Δα of that leave and
//!   `Δαub_i` the integral of `|γ̇| + ε` from the hit to the leave (αub
//!   itself may be reset inside the segment); the upper bound is clamped at
//!   ≥ 0.
//! - **F** (Rule 3) is [`ul_gain`]:
//!   `F(ξ) = 1 + (ULmax/UL0 − 1)·(1 − exp(−ξ/ξs))` for ξ > 0, 1 otherwise,
//!   with ξs = [`UL_GAIN_SCALE`]; the same F is applied to α (rad) and β
//!   (s), as the paper writes it.
//! - **ρ and the robot's body.** The paper's robot is a point; ours is a
//!   disc of radius r. U is computed from ρ as sensed (centre to closest
//!   obstacle point); the defaults of [`Params`] place the followed
//!   equipotentials well outside r (see [`equipotential_distance`]).
//! - **Lost boundary.** Law (9) is zero when no obstacle is sensed (f = t =
//!   0). In boundary following with U = 0 the robot keeps going straight at
//!   Vref and, if nothing is sensed for [`LOST_TIME`], returns to the normal
//!   law: there is no boundary to follow.
//! - **The step stays in the disc the reading proves free (both
//!   variants).** In continuous time the laws never reach an obstacle; in
//!   discrete time one step of Vref·dt can, when it is longer than the
//!   clearance (dt = 1 s or Vref = 10 m/s give 0.5 m steps against 0.1 m of
//!   clearance at ULmax). Every command therefore goes through
//!   [`crate::control::within_sensed_disc`], as every controller's does: a
//!   step longer than |r| − radius (or the sensor's range less the radius,
//!   nothing sensed) is shortened to fit. With the defaults (0.025 m steps,
//!   ≥ 0.1 m clearance) it never acts noise-free, so both variants' runs
//!   are unchanged there (the success benchmark's 303 noise-free worlds give
//!   the same runs to the bit); it is what continuous time gives, not a
//!   change of the laws.
//!
//! # What the algorithm cannot do (limits, not defects)
//!
//! - **A body larger than the followed equipotential.** The paper's robot
//!   is a point: the innermost equipotential it follows, at UL = ULmax, lies
//!   at ρ_L = 1/(1/ρmax + √ULmax) from the robot's centre (0.2 m with the
//!   defaults). With a body radius at or above ρ_L (radius ≥ 0.2 m with the
//!   defaults; ρmax = 0.15 m; UL0 = ULmax = 100) the laws drive the body
//!   into the wall: the free disc stops it short, so there is no contact,
//!   but boundary following presses it there and the run ends as a timeout.
//!   Choose ρmax and ULmax so that ρ_L exceeds the radius by a few steps
//!   (the defaults give 0.1 m for radius 0.1 m).
//! - **A blind sensor.** A dropped reading and open space look the same (no
//!   obstacle within range). With dropout probability 1 the robot drives
//!   blind and touches the first obstacle in its way. Near 1 the paper's
//!   variant, which reads a dropout as U = 0, drives blind at every dropout
//!   and touches (all 8 family defaults with obstacles at 0.9);
//!   `hold_dropouts` keeps the body in the last proven-free disc for
//!   [`HOLD_TIME`] + [`BLIND_TIME`] of missing readings, which makes runs
//!   slow but clear at 0.9 and leaves contacts at 0.99 (the disc's hold
//!   runs out). The issue's bounds (dropout ≤ 0.1) touch nothing.
//! - **Range noise beyond the clearance.** The free disc is as exact as the
//!   reading: with range noise of the order of the clearance at ULmax
//!   (σ = 0.1–0.3 m against 0.1 m) a reading too long lets the step reach
//!   the wall; `smooth_range` keeps `munav` clear at σ = 0.3 m on the
//!   family defaults, `munav-paper` touches.
//! - **A goal bearing that carries no information** (bearing noise σ ≈ π)
//!   leaves nothing to navigate by: the runs time out without contact.
//! - **An obstacle faster than the robot.** A disc of 0.3 m coming from
//!   behind along the robot's line at 1 m/s (the robot's limit is 0.5 m/s)
//!   reaches it whatever it does (`obstacle_contacts`, the obstacle's
//!   doing). µNav, which senses it coming as the closest obstacle, turns
//!   aside along the equipotential: 6 such steps on that scene, against 147
//!   for Bug2, APF and the bugs, which keep their line.
//!
//! # Where the paper's algorithm stalls (issue 9), and the extensions
//!
//! Measured with the telemetry (α̂, α, αub, β, UL, hit, leave, mode) on
//! the cases the issue names. Each extension is a flag of [`Extensions`]
//! (scenario field `munav.extensions`); algorithm `munav-paper` runs with
//! [`Extensions::NONE`], the paper exactly; `munav` with
//! [`Extensions::default`] (all on, chosen by the measurements below).
//!
//! - **A loop that is one obstacle segment.** In the bottom `office`
//!   configuration with n ≥ 5 (corridor 1.4 m wide, walls on both sides
//!   closer than ρmax) and in mazes with corridors below 2ρmax, U never
//!   returns to 0, so there is a single hit point and no leave point.
//!   Step by step (office n = 5): Rule 1 switches to (9), the robot follows
//!   the corridor wall until αub ≈ 22 rad exceeds α, Rule 2 sends it to the
//!   goal, the goal is behind the opposite wall, Rule 1 switches again with
//!   the tangent re-chosen by (5), and it shuttles between the corridor's
//!   ends (period ≈ 3700 steps). α = αh + (α̂ − α̂h) only follows α̂,
//!   whose change per shuttle is 0: the loop is Theorem 9's case 2a, whose
//!   proof needs the K1 increment of a *leave point*, which never comes.
//!   UL saturates through F(α) or F(β) and does not help (the corridor is
//!   open at ULmax too). The same periodic pattern (α̂ constant, α
//!   constant, Rule 1/Rule 2 switches at the same places) appears in 4×4
//!   perfect mazes with 1.5 m cells and in the 4×4, 3 m-cell maze once UL is
//!   high enough that the robot hugs the walls (U > 0 everywhere).
//!   Extensions: `switch_segments` (a Rule 2 switch with U > 0 followed by
//!   a Rule 1 switch before any leave makes that Rule 1 switch a leave/hit
//!   pair for Algorithm 1, α̂ read at it, the difference snapped to the nearest multiple of 2π so that the
//!   small residue of a non-closed episode counts as the paper's d = 0 and
//!   adds 2π/K1 rather than lowering α) and `heading_segments` (the robot
//!   heading to the goal again, γ crossing 0 under (4), after boundary
//!   following on the segment, is a leave/hit pair: the endpoints of
//!   Theorem 2 without U = 0). With them α grows on every such loop and
//!   Theorem 9's argument applies again.
//! - **A dropped reading is a leave and a hit.** With dropout p the sensor
//!   reports nothing for a step; the paper's µNav reads U = 0, so every
//!   dropout on an obstacle segment runs Algorithm 1 (a leave with d ≈ 0,
//!   Δα = 2π/K1, then a hit), α grows by ≈ π/4 per dropout (α ≈ 9400 rad
//!   after 200 000 steps on `cluttered` with p = 0.1), cond3 is never true
//!   again, the robot follows boundaries for ever, and the step with f = 0
//!   drives it straight at the obstacle (contacts). Measured on the 8
//!   family defaults × 6 seeds × 4 noise levels within the issue's bounds
//!   (bearing ≤ 10°, range ≤ 0.03 m, dropout ≤ 0.1): the paper's µNav
//!   reaches 123 of 192, 14 runs touch; with `hold_dropouts` 192 of 192,
//!   none touches. Theorems 9–11 assume the percept is the true one; this is
//!   an implementation of missing information, not a change of the
//!   algorithm.
//! - **s-shaped and spirals outliers.** The s-shaped cases that timed out
//!   (3 of 64) and the spirals case (1 of 48) are corridor loops of the
//!   first kind (the robot shuttles inside an arm of the S or between
//!   spires with U > 0); with the segment extensions all 112 cases reach.
//!   The remaining large Ω (up to ≈ 25) come from long boundary following
//!   after α has grown, which is the paper's behaviour (Theorem 9 makes the
//!   robot follow *longer* each loop).
//! - **Suspected, not the cause.** β grows on convex detours (β ≈ +26 after
//!   the first corridor in office n = 5) so UL is at ULmax early; but at
//!   ULmax the passages are open and the failures above persist with UL
//!   fixed, so F's scale and β are not what stalls. K2 (Kgain = 0.01) is
//!   drawn at leave points only, so where there are none it cannot help
//!   whatever its scale. Choosing the tangent only at hit points (and not at
//!   every Rule 1 switch) or once for the whole run makes mazes worse (31
//!   of 64 scratch mazes reached instead of 42), so the re-choice stays.
//! - **Mazes: the dead band of Wf (an implementation deviation, fixed in
//!   both variants).** Telemetry on a perfect 11×7 maze with 1.7 m cells
//!   (`maze cols=11 rows=7 cell=1.7 thickness=0.35 placement=2 method=1
//!   seed=14`, the goal in a dead-end cell). With the earlier λ1 = 0.6 the
//!   robot passed 0.45–0.5 m from the goal about 30 times in 247 000 steps
//!   and never reached it. It spent 97 % of the run in boundary following,
//!   at U ≈ 21 with UL ≈ 16, i.e. inside the followed equipotential. There
//!   Wg = 0 by (6), and Wf is ≈ 3·10⁻⁶ until λ1·U exceeds UL (U > 1.67·UL).
//!   Nothing returned the robot to U = UL, so law (9) let it slide along
//!   the wall at any U in [UL, UL/λ1]. When Rule 2 did switch to the normal
//!   law (4) beside the goal (f·g ≈ +1, α ≤ αub), (4) reduced to Wt·t: the
//!   robot went on along the wall of the goal's cell and Rule 1 caught it
//!   again at the cell's corner. So a Rule 2 "leave" from inside the band
//!   was no leave at all. The section III text says Wf "helps the robot
//!   leave the equipotential line"; with λ1 = 0.6 it could not. The
//!   default is now λ1 = 0.9, which leaves a band of 11 % of UL (at ULmax:
//!   ρ from 0.200 to 0.191 m). It is a parameter the paper leaves open, so
//!   `munav-paper` gets it too. Measured over the success benchmark's 303
//!   worlds (noise-free, budget 50 × shortest):
//!   - default `munav`: 79.2 % → 95.0 %;
//!   - perfect mazes: 44 % → 89 %; mazes with loops: 77 % → 95 %;
//!   - on 150 fresh mazes drawn with another seed: 62.7 % → 90.0 %;
//!   - `munav-paper`: 81.8 % → 89.4 %.
//!
//!   Under the issue's noise bounds (10°, 0.03 m, 0.1 together; the
//!   benchmark's 101 noisy worlds) this fix alone lowers the default from
//!   73 % to 64 %. The noise extensions below repair that.
//!   The cost: rooms' median path ÷ shortest goes from 1.5 to 2.8. The leave
//!   inside the inner room now really heads to the goal, and the robot
//!   loops that room once before taking its door (Theorem 9's loop).
//!   λ1 = 1.0 and 1.1 measure the same within ±2 %. λ1 ≥ 1.25 closes gaps
//!   (rooms 62 %), because Wf then pushes the robot off the equipotential.
//! - **Mazes in general, after that fix.** Each leave still needs αub ≥ α,
//!   so the episodes grow longer as α grows (Theorem 9's price). Choosing
//!   the tangent (5) only at hit points, or once for the whole run (a fixed
//!   hand, as a wall follower keeps), measured worse: 41 % and 37 % of the
//!   perfect mazes against 44 % with the re-choice (λ1 = 0.6). So the hand
//!   is not what fails.
//!   Hypothesis (a) of issue 9 does not apply to the benchmark's corridors
//!   (≥ 1.2 m). In boundary following at UL ≈ ULmax the far wall is
//!   ≥ 0.8 m away, and every jump of φ by more than 2 rad in the traces is
//!   a concave corner (a 90° turn), not a switch to the opposite wall.
//!   Under noise, too, most jumps of φ are turns of the frame, not of the
//!   closest point (next item but one).
//! - **Noise: a velocity reversal is a spurious loop, and range noise makes
//!   the robot chatter (extensions `smooth_winding`, `smooth_range`).**
//!   On the success benchmark under the issue's noise bounds (bearing 10°,
//!   range 0.03 m, dropout 0.1 together), the default with λ1 = 0.9 but
//!   neither extension reached 64 % of the 101 noisy worlds. Telemetry on a
//!   noisy 6×4 perfect maze (`maze cols=6 rows=4 cell=2.55 thickness=0.3
//!   placement=0 seed=108`, noise seed 109): α reached 424 rad in 37 000
//!   steps. Noise-free, the same maze is solved in 7134 steps with α = 19.8
//!   at the goal. The robot
//!   followed walls 99 % of the time, because each leave needed αub ≥ α.
//!   α̂ itself had drifted to 368 rad.
//!   - The cause is the motion laws under range noise. At ULmax a reading
//!     0.03 m off moves U from ≈ 11 to ≈ 24 around UL = 16. So Wg, Wt and
//!     Wf switch between (1 − U/UL, U/UL, 0) and (0, 1, 1) from one step to
//!     the next, and the velocity swings by up to 180°.
//!   - F_R follows the velocity: 665 steps of that run turned the heading
//!     by more than 2.5 rad; the noise-free run has none. On such a step γ
//!     jumps by ≈ π, and its wrapped difference takes either branch.
//!   - α̂ (10) sums those differences, so it random-walks in steps of 2π.
//!     Algorithm 1 reads each step as a loop (Δα = 2kπ). Theorems 1–4 assume
//!     a continuous γ(t), which a reversal within one sample breaks.
//!
//!   `smooth_winding` integrates α̂ from the filtered γ that αub already
//!   uses, whose steps are a sixth of the raw jump. `smooth_range`
//!   low-pass filters ρ (0.1 s, never farther than the current reading),
//!   so the weights do not flip. Both leave every quantity's meaning
//!   unchanged: α̂ is still ∫ −γ̇·s dt, and U is still (1) of the range.
//!   Measured on all 303 worlds at the issue's noise bounds (one seed
//!   each):
//!   - neither extension: 64 % (on the 101 noisy worlds);
//!   - `smooth_winding`: 85.8 %;
//!   - both: 89.1 %, 0 contacts;
//!   - on 150 fresh mazes (another seed) at the same noise: 51.3 % → 88.7 %.
//!
//!   Noise-free they change the benchmark by one world (95.0 % → 95.7 %).
//!   The paper's variant has neither, so it keeps the raw differences.
//! - **Noise: the frame F_R turns with the command (extensions
//!   `hold_dropouts`, `smooth_range`, `smooth_bearing`).** With the three
//!   extensions above, the default reached 88.1 % of the benchmark's 101
//!   noisy worlds (bearing 10°, range 0.03 m, dropout 0.1), median path ÷
//!   shortest 4.13. Telemetry on `rooms n=4 s=1 d=8` (noise seed 184;
//!   5 663 steps noise-free, a timeout at 152 724 steps noisy): 142 hit
//!   points instead of 6, α ≈ 150 rad instead of ≈ 14, 97 % of the run in
//!   boundary following, 378 steps whose heading turned by more than
//!   2.5 rad (none noise-free) and 3 027 jumps of φ by more than 2 rad.
//!   Step by step:
//!   - **A held reading spun the robot.** `hold_dropouts` held the
//!     previous reading as a vector of F_R. But F_R's x axis is the
//!     direction of motion, so it turns with every command. A held r gives
//!     the same command in the new frame as in the old one, so the robot
//!     repeated its last turn at every held step. After a step that turned
//!     by 2 rad (a noisy one), the robot spun for up to five steps (trace:
//!     heading 2.36 → −3.00 → −2.08 → 1.32 with U frozen at 14.19). When
//!     the reading came back the frame was scrambled: φ jumped, and a
//!     hit point re-chose the tangent (5) at random, which reversed the
//!     robot. The held reading is now carried into the new frame by the
//!     robot's own last command v: turned by v's angle and moved by v·dt.
//!     The controller still reads no odometry; it uses the command it
//!     issued itself. Steps turning by more than 2.5 rad: 378 → 19.
//!   - **The range filter let every short reading through.** The filter
//!     of `smooth_range` was never farther than the current reading, so
//!     every reading below the filtered value (half of them) went straight
//!     into U. On a maze wall (`maze cols=7 rows=12 cell=1.73
//!     thickness=0.2 seed=120`, noise seed 121) U still jumped between 10
//!     and 38 around UL = 16 in boundary following. The robot zig-zagged,
//!     with 9 % of its steps turning by more than 1 rad (0.4 % noise-free).
//!     The filter now predicts the range from its previous estimate
//!     carried by the command (the robot's motion, not noise, changes it)
//!     and may exceed the reading by at most [`RANGE_FILTER_MARGIN`].
//!     Against a wall read alternately 0.03 m short and long, the mean
//!     turn per step is 1.24 rad without the filter and 0.25 with it
//!     (`tests/munav_variants.rs`).
//!   - **Bearing noise flipped Rules 1–2.** With σ = 10° on γ, the sign of
//!     f·g changes from step to step wherever the goal lies along the wall
//!     (f ⟂ g). Rule 1 then fires right after Rule 2, and γ crosses 0 by
//!     noise. Each of these makes a segment for `switch_segments` or
//!     `heading_segments` (the rooms run had 69 and 59 of them; 3 and 1
//!     noise-free). Each adds 2π/K1 to αacc, so α jumps to αmax every
//!     eight of them. `smooth_bearing` filters γ with the time constant of
//!     αub's filter in a frame carried by the command: the robot's own
//!     turns pass through unfiltered, only the noise is removed.
//!
//!   φ continuity (hypothesis (a)): after these changes, the noisy
//!   `rooms n=6 s=1 d=4` run (131 063 steps) has 52 jumps of φ by more than
//!   2 rad in the world frame, i.e. switches of the closest point (concave
//!   corners included), against 71 turns of the frame. So the closest
//!   point rarely flips between two walls, and nothing further is done
//!   about it.
//!   Measured with `munav experiments --family success --algorithm munav
//!   --noise-level 3 [--seed N]` (101 noisy worlds; seeds 0 / 1 / 2):
//!   - before (the three extensions above): 88.1 / 90.1 % (seed 2 not
//!     measured), median 4.13 / 2.95;
//!   - with the carried hold only: 87.1 / 92.1 %, median 4.13 → 2.11;
//!   - all three: 93.1 / 94.1 / 94.1 %, median 1.89 / 1.84 / 1.84, p95
//!     27.8 / 23.0 / 28.8, 0 contacts;
//!   - without `smooth_bearing`: 87.1 / 92.1 / 90.1 %; without
//!     `smooth_range`: 90.1 / 91.1 / 91.1 %.
//!
//!   Noise-free the 303 worlds stay at 94.7 % with seed 0 (median 2.01 →
//!   1.94; perfect mazes 90.7 → 82.7 %, office 81.2 → 100 %, mazes with
//!   loops 93.3 → 96.0 %) and rise with seeds 1 and 2 (94.7 → 97.7 %,
//!   93.4 → 95.0 %, no class lower). The noisy failures left are mazes (7
//!   of 101 with seed 0, all timeouts); noise-free the same 101 worlds
//!   reach 96 %, so noise still costs about three worlds in a hundred.
//! - **α inflated by zero segments (office with `configuration=1`,
//!   spirals; the parameter K1; measured before `smooth_bearing` and the
//!   carried frame above, and not kept after them).** Telemetry on `office
//!   n=6 configuration=1` (the benchmark's run, scenario seed 250, budget
//!   56 960 steps), with the earlier K1 = 8. The robot enters the corridor
//!   and the rooms next to the goal's; each door and wall end is a short
//!   obstacle segment with α̂ − α̂h ≈ 0, which Algorithm 1 line 10 counts
//!   as 2π/K1 = 0.79 rad, and one loop inside room 2 adds 2π: α ≈ 9.2 by
//!   step 2300. Every later episode of boundary following then needs
//!   αub ≥ 9.2 before Rule 2 releases it, and the followed boundary is the
//!   whole top wing (all its walls touch). Step by step (period ≈ 4130
//!   steps, from step 4308 on): released at (25.0, 11.4), the robot heads
//!   for the goal, Rule 1 switches ~0.8 m later with (5) choosing the
//!   other hand, it follows the wing's outside boundary round to (3.6, 11.4)
//!   (αub ≈ 21.7 there, α ≈ 10–15), is released, Rule 1 switches again
//!   with the hand reversed, and it follows the same way back. The two
//!   halves wind in opposite senses, so α̂ returns to ≈ 6 each period and
//!   each half counts as a zero segment: α grows by ≈ 0.6 per 2000 steps,
//!   and only passes the αub of the corridor-side release point (≈ 22) at
//!   step ≈ 48 000; it reaches at 53 822 steps (47 × the shortest path,
//!   a timeout in the benchmark). Theorem 9's argument holds (α does grow
//!   each period), but at K1 = 8 the zero segments made before the loop
//!   set α so high that the loop's period is a whole wing's boundary.
//!   (With `smooth_bearing` and the frame-carried filters of the section
//!   above, which change noise-free runs too, this run and the spirals one
//!   reach at K1 = 8; office is 16/16 and spirals 24/24.)
//!   With K1 = 32 the same doors raise α by 0.2 each, α ≈ 2.7 in room 2,
//!   Rule 2 releases the robot towards the goal from inside room 2, and it
//!   reaches in 2314 steps. The spirals failure (`spirals n=6 inside=1
//!   angle=135`, seed 212) is the same: timeout at 460 000 steps with K1 =
//!   8, reached in 172 731 with K1 = 32. K1 is a parameter the paper
//!   leaves open (K1 > 1), so it would apply to both variants.
//!   Measured before the noise section's changes (success benchmark, noise-free, 303 worlds, `munav`; K1 = 8
//!   → 32; world seeds 0 (the reported benchmark), 1 and 2 of
//!   `munav experiments --family success --seed N`, scenario seed 1 + the
//!   world's index):
//!   - all worlds: 94.7 → 96.4 %, 93.7 → 96.7 %, 91.7 → 95.4 %;
//!   - office 13/16 → 16/16, spirals 23/24 → 24/24, rooms median path ÷
//!     shortest 2.71 → 1.99; perfect mazes 90.7 → 88.0 %, 82.7 → 90.7 %,
//!     76.0 → 82.7 % (median path ÷ shortest 7.9 → 13.0, 7.2 → 9.8,
//!     8.8 → 9.4: slower where it did reach); mazes with loops 93.3 →
//!     97.3 %, 97.3 → 96.0 %, 96.0 → 98.7 %;
//!   - K1 = 12, 16, 64 on three draws of fresh mazes: 96.4/94.1/94.7 %,
//!     95.4/97.4/95.4 %, 95.4/93.7/92.7 % (K1 = 32 there: 96.4/96.7/96.4 %);
//!   - at the issue's noise bounds (101 worlds): 88.1 → 92.1 %, 0 contacts;
//!   - `munav-paper` (seed 0): 92.1 → 93.1 %, office 14/16 → 16/16;
//!   - the paper's table: s-shaped Ω 1.71 ± 3.06 → 0.94 ± 0.28 (paper
//!     0.8), rooms-n 2.08 ± 1.29 → 1.45 ± 0.42 (paper 1.2), office-bottom
//!     7.22 ± 9.29 → 0.35 ± 0.08 (paper 1.4), spirals 0.93 ± 0.72 →
//!     0.92 ± 0.72; rooms-d 1.63 → 2.53 (paper 1.5) and office-top 0.70 →
//!     0.86 (paper 0.5) move away from the paper.
//!
//!   After the noise section's changes, K1 = 8 → 32 (same commands): the
//!   303 worlds 94.7 → 94.7 % (seed 0) and 96.4 → 96.4 % (seed 1), office
//!   p95 path ÷ shortest 46.5 → 5.9, perfect mazes' median 7.9 → 13.0; at
//!   the noise bounds 93.1 → 90.1 %; the paper's table: s-shaped Ω
//!   1.22 ± 1.52 → 0.94 ± 0.28, rooms-n 2.85 ± 1.63 → 1.42 ± 0.38 (paper
//!   0.8 and 1.2), rooms-d 1.70 → 2.35 (paper 1.5). The default stays
//!   K1 = 8: the same noise-free success does not pay for 3 points under
//!   noise, though K1 = 32 is what brings those two rows near the paper.
//! - **Ruled out for the remaining maze failures** (same benchmark, seed
//!   0, K1 = 8 unless said; before the noise section's changes).
//!   - Keeping the hand at a Rule 1 switch that follows a Rule 2 release
//!     with U > 0 (no re-choice by (5) until U returns to 0): office
//!     16/16 and spirals 24/24, but perfect mazes 90.7 → 72.0 % and
//!     mazes with loops 93.3 → 88.0 % (90.1 % overall). In a corridor the
//!     release crosses to the opposite wall, where the kept hand reverses
//!     the direction of travel. Keeping it only while the closest point's
//!     direction relative to the goal, φ − γ, turns continuously (no jump
//!     of more than 2 rad, i.e. the same wall): perfect mazes 78.7 %, 90.8 % overall.
//!     Keeping it only while U ≥ UL0: 91.7 % overall.
//!   - Kgain (K2's scale) 0.1, 0.3, 1.0: 95.7, 93.1, 88.4 % overall;
//!     perfect mazes fall to 62.7 % at 1.0 (α grows, episodes lengthen).
//!   - ε = 0.05: 94.7 %; ULmax = 9: 93.4 %.
//!   - **Efficiency on perfect mazes** has a floor no memoryless follower
//!     beats by much: on the 75 perfect mazes the wall follower
//!     (`wall-left`) has path ÷ shortest median 3.84, p95 14.6; Bug2-left
//!     4.50 / 15.0; TangentBug 7.52 / 19.2. The issue's 2× / 6× is below
//!     the wall follower's.
//! - **The table's outliers after the noise section (s-shaped d = 6,
//!   office-bottom n = 5: zero segments counted twice; measured, not
//!   kept).** The s-shaped row's sd of 1.52 is two cases, `s-shaped d=6
//!   start_inside=0 goal_inside=0 angle=±90` (mirror images, Ω 9.48 each,
//!   10 518 steps against Bug2's 1110 with either hand). Step by step: µNav
//!   loops once inside the first arm (α̂ − α̂h ≈ 2π at the leave, α ≈ 7.9),
//!   then shuttles between two release points, the top of the first
//!   wall (7.1, 9.6) and the mouth of the second arm (10.3, 2.9), where
//!   αub ≈ 12 ≥ α. From each it heads to the goal, is caught by Rule 1
//!   ≈ 2 m on with the tangent re-chosen, and follows the S back
//!   (period ≈ 2160 steps, about four periods), until α ≈ 16 passes the αub of
//!   both and the release comes at the top of the last wall (13.2, 9.6),
//!   αub 19.5. Each release with U > 0 counts twice: `heading_segments`
//!   ends the segment one step after Rule 2 (γ crosses 0 as law (4) turns
//!   the robot to the goal, a zero segment, +2π/K1), and the short run to
//!   U = 0 that follows, with no boundary following, is a second zero
//!   segment, +2π/K1 again. Office-bottom n = 5 (Ω 35.8, 160 092 steps,
//!   68 Rule 1 switches) is the shuttle of the "α inflated by zero
//!   segments" item: released at a corridor end (αub ≈ 22), caught in the
//!   next door, (5) picks the hand that follows the whole top wing
//!   outside to the other end (≈ 1870 steps a leg), and α gains ≈ 0.8 a
//!   leg. A flag counting such a tail once (no Algorithm 1 at its U = 0
//!   leave, α back to its value at the pair) gave, on the table:
//!   s-shaped Ω 1.22 ± 1.52 → 0.96 ± 0.30 (both cases 1442 steps),
//!   rooms-s 1.60 → 1.47, blocks-n 0.91 → 0.89, the other rows but
//!   office unchanged; office-bottom 5.93 ± 12.49 → 7.24 ± 9.36 (n = 5
//!   35.8 → 11.6, but n = 7 0.37 → 27.2 and n = 8 0.33 → 8.1: slower α
//!   growth lengthens the shuttle). On the success benchmark (`munav
//!   experiments --family success --algorithm munav [--seed 1]`,
//!   noise-free / `--noise-level 3`): seed 0 94.7 / 93.1 % → 93.7 / 96.0 %,
//!   seed 1 97.7 / 94.1 % → 93.7 / 93.1 % (office 16/16 → 14/16 and
//!   13/16, mazes with loops 96.0 → 93.3 %). It lowers noise-free success,
//!   so it is not an extension: the double count grows α faster, which the
//!   office shuttle needs and the S pays for, the same trade as K1 above.
//!   Re-measured on top of `near_goal`, before its final form and the
//!   held-reading guard of the `hold_dropouts` item below (the flag
//!   re-implemented, the same commands, seeds 0–3, noise-free /
//!   `--noise-level 3`): default
//!   98.7 / 94.1, 99.0 / 97.0, 98.7 / 94.1, 97.4 / 93.1 % (means 98.45 /
//!   94.58 %); with the flag 98.7 / 95.0, 95.7 / 96.0, 98.0 / 98.0,
//!   96.7 / 89.1 % (means 97.28 / 94.53 %, and one run with a contact at
//!   the noise bounds, seed 2; office noise-free 16, 16, 15, 14 of 16 →
//!   14, 13, 14, 12). Table: s-shaped 1.22 ± 1.52 → 0.96 ± 0.30,
//!   office-top 0.76 → 0.78, office-bottom 4.01 ± 7.38 → 7.23 ± 9.36
//!   (n = 5 20.4 → 11.6, n = 7 0.37 → 27.2, n = 8 0.33 → 8.1), rooms-s
//!   1.60 → 1.47, rooms-n, rooms-d and spirals unchanged. Counting the
//!   tail once only when the robot's commanded travel in it is at most
//!   ρmax leaves the table unchanged (the tails that reach U = 0
//!   unfollowed are 1.17–2.61 m long in the s-shaped row, 1.08–3.21 m in
//!   the office rows: no length tells the two apart) and gives 98.7 /
//!   94.1, 99.0 / 96.0, 98.7 / 96.0, 96.7 / 94.1 % (means 98.28 /
//!   95.05 %). Neither is kept.
//!
//!   Which extension makes the outliers (measured after `near_goal`, each
//!   flag turned off alone, and each alone on, in the scenario's
//!   `munav.extensions`; steps to the goal): `s-shaped d=6
//!   start_inside=0 goal_inside=0 angle=90` default 10 518, without
//!   `heading_segments` 1 442, `munav-paper` 1 429, without any other flag
//!   10 511–14 216; the spirals outliers (K2 seed 1) `n=2 inside=1
//!   angle=0` 11 188 → 1 541 without `heading_segments` (`munav-paper`
//!   3 693), `n=3 inside=1 angle=-90` 16 628 → 9 612 (paper 6 976),
//!   `n=4 inside=1 angle=-90` 34 238 → 15 205 (paper: timeout at 205 725),
//!   `n=4 inside=1 angle=180` 14 042 → 8 407 (paper 13 962). With
//!   `switch_segments` as the only flag they take 1 429, 1 533, 8 838,
//!   6 616 and 6 550. So it is `heading_segments`' pair at the γ crossing
//!   that a Rule 2 release makes two steps later (step 345 after the
//!   release at 343 in the S), followed by the paper's own leave at U = 0:
//!   α gains 2·2π/K1 per release instead of 2π/K1, and the release inside
//!   the first arm that the paper's variant takes (step 828, α = 5.75 =
//!   αub) does not come. The default without `heading_segments` (the
//!   table and the success benchmark, `munav experiments` and `--family
//!   success --algorithm munav --noise-level 0|3 --seed 0..3`): s-shaped
//!   1.22 ± 1.52 → 0.96 ± 0.30, spirals 0.97 ± 0.77 → 1.06 ± 0.91,
//!   office-bottom 4.01 ± 7.38 → 7.19 ± 9.24, rooms-n 2.85 → 2.98,
//!   random 1.58 → 1.08; success noise-free 98.7 / 98.7 / 98.7 / 97.4 %
//!   → 98.7 / 97.0 / 97.7 / 96.7 % (office 16/16 → 14/16 with seed 0),
//!   at the noise bounds 97.0 / 98.0 / 95.0 / 99.0 % → 99.0 / 96.0 /
//!   98.0 / 96.0 %, 0 contacts. It costs noise-free success, so the flag
//!   stays on; the s-shaped row's sd of 1.52 is the price of the office
//!   shuttle's faster α, as with the tail flag above. Skipping only that
//!   crossing (the first one after a Rule 2 release, before any leave or
//!   Rule 1 switch), measured with `keep_hand` on (`munav experiments
//!   --family s-shaped|spirals|office`): s-shaped 1.20 ± 1.53 → 0.94 ±
//!   0.30, but spirals 0.97 ± 0.78 → 1.12 ± 1.10 and office-bottom
//!   2.48 ± 3.98 → 4.30 ± 4.31 (median 0.35 → 3.78), so it is not kept
//!   either.
//!   Counting the release once, measured after the fix of "The release's
//!   winding" (world seed 0; the same commands): the γ crossing is the
//!   segment's leave only if a Rule 1 switch comes before U returns to 0,
//!   and otherwise the paper's leave at U = 0 is the segment's only one,
//!   so that such a segment is exactly the paper's. s-shaped 1.20 ± 1.53
//!   → 0.94 ± 0.30 (both d = 6 cases 10 518 → 1 442 steps), spirals 0.90
//!   ± 0.64 unchanged, rooms-s 1.80 → 1.53, office-top 0.78 → 0.79, but
//!   office-bottom 2.48 ± 3.98 → 4.30 ± 4.31: n = 7 and 8 (2 265 and
//!   2 335 steps) join n = 5 and 6 in the shuttle between the corridor's
//!   two release points, at its ends (3.6, 11.4) and (29.0, 11.4), where
//!   Rule 1 catches each release on the door's other jamb within 0.8 m
//!   and (5) sends the robot round the top wing's outside to the other end
//!   (≈ 2 200 steps a leg, α + 2π/K1 a leg, the paper's zero segment),
//!   until `keep_hand` keeps the side at α = 8π and the robot reaches the
//!   goal's door (47 286 and 50 687 steps). Over 15 perturbations of each
//!   (start x − 0.2 … + 0.2 m, K2 seeds 0–2; before the winding fix) the
//!   shuttle came in 15 of 15 for n = 7 and 8 with the release counted
//!   once, and in 6 of 15 with the double count: the double count skips
//!   it by chance. Success benchmark, seeds 0–3: noise-free 1 203 → 1 207
//!   of 1 212 runs, at the noise bounds 399 → 397 of 404, 0 contacts; the
//!   office class's median path ÷ shortest 1.83 → 4.71. Not kept, because
//!   office-bottom gets systematically slower; the fix of the shuttle
//!   itself (the side chosen at a catch on a door's jamb) is open. With
//!   the side also kept (no (5)) at every Rule 1 switch that catches a
//!   release made with U > 0: office-bottom 2.10 ± 3.35 (n = 7: 1 563
//!   steps), rooms-n 1.42 ± 0.55, but s-shaped 1.75 ± 3.23 and spirals
//!   0.99 ± 0.69; success 1 203 and 398 (not kept either).
//! - **The release's winding (`switch_segments` read α̂ at the release;
//!   an implementation deviation, fixed).** `switch_segments` used to take
//!   the leave's α̂ at the Rule 2 switch. Step by step on the default
//!   `rooms` scene (`n=2 d=4 s=1`, start in the inner room, its door on the
//!   far side from the goal; 1 609 steps, Bug2 839 / 873): the robot
//!   follows the inner room's wall from the hit at step 38 (α̂ = 0), Rule 2
//!   releases it at (8.47, 5.31), beside the corner, at step 144 (α̂ =
//!   1.78, γ = 1.80: the goal is behind the wall, f·g > 0 only because the
//!   closest point is the corner). With U > 0 the normal law (4) rounds the
//!   corner, turns the robot about and sends it along the wall towards the
//!   goal, and Rule 1 catches it at step 220 with the robot heading to the
//!   goal (γ = −0.04, α̂ = 6.22: the loop of the room). The pair taken at
//!   the release gave d = 1.78, snapped to 0: α = 0.79 instead of ≈ 2π,
//!   and the robot was released again at the next corner (α = 5.37 ≤ αub
//!   at step 533) and looped the inner room once more. On an obstacle
//!   segment the paper's α is αh + (α̂ − α̂h) at every point, so the
//!   winding the normal law makes while U > 0 belongs to the segment, and
//!   Theorem 2's endpoints are where the robot heads to the goal (γ = 0),
//!   which the Rule 1 catch is (it catches a robot heading to the goal)
//!   and the release is not. The pair is now taken at the Rule 1 switch: α
//!   ≈ 2π after it (6.45 at the next release), and the robot leaves through the inner door at once
//!   (1 123 steps; `munav-paper` 1 087). Under noise this was the
//!   mechanism of the next item's shuttle in the inner room (at 10° the
//!   release and the catch come more often, and each lost the corner's
//!   winding). Measured (`munav experiments`, world seed 0; before →
//!   after): rooms-n Ω 3.40 ± 3.34 → 1.19 ± 0.07 (paper 1.2), rooms-d
//!   1.70 ± 0.25 → 1.19 ± 0.02 (1.5), rooms-s 1.60 ± 0.33 → 1.80 ± 0.57
//!   (2.5), spirals 0.97 ± 0.78 → 0.90 ± 0.64 (0.4), random 1.58 ± 0.92 →
//!   1.09 ± 0.15 (1.4); blocks, s-shaped, office and cluttered unchanged
//!   within 0.02. Success benchmark (`--family success --algorithm munav
//!   --noise-level 0 --seed S`, 303 worlds): seeds 0–3 100.0, 99.0, 99.7,
//!   99.0 % → 99.7, 99.0, 99.3, 99.0 %, seeds 4–7 99.7, 99.3, 99.3, 99.0 %
//!   → 99.7, 99.3, 100.0, 99.7 % (2 409 → 2 411 of 2 424 runs); at the
//!   noise bounds (`--noise-level 3`, 101 worlds) seeds 0–3 99, 99, 98, 99
//!   % → 100, 99, 98, 98 % (399 → 399 of 404), seeds 4–7 395 → 400 of
//!   404; 0 contacts. The noise
//!   study's Ω at 0°, 2°, 5°, 10°: 1.45, 1.06, 1.00, 1.29 → 1.06, 0.99,
//!   0.91, 1.28 (the spirals default's noise-free outlier, Ω 2.83, is
//!   1.05 now). The maze of the item "Mazes: a random walk of episodes"
//!   (maze seed 128) is now reached without `keep_hand` too (6 of 6 of K2's
//!   seeds 1–6 within 40 000 steps); `keep_hand`'s test uses maze seed 114,
//!   where the releases still restart the wall following at random (0 of 6
//!   without it, 6 of 6 with it).
//! - **The release counted once, and the corridor shuttle
//!   (`heading_segments`, `keep_hand`; landed).** The fix of the item "The
//!   table's outliers" above, counting a Rule 2 release with U > 0 once,
//!   was blocked by office-bottom. Telemetry on `office n=7
//!   configuration=1` with the release counted once (47 297 steps, Bug2
//!   3 082 / 9 136): at step 5 408 Rule 2 releases the robot at (29.0,
//!   11.4), under the jamb of the top wing's last door. The robot is
//!   already heading to the goal along the wall's line (γ = 0.08, α =
//!   10.9 ≤ αub = 19.5), so the normal law goes straight on through the
//!   doorway, and 37 steps (0.8 m) later Rule 1 catches it with the door's
//!   other jamb straight ahead (U = 0.2, f 0.3 rad off head-on). (5) is
//!   then nearly a tie and picks the side that enters the end room. The
//!   robot loops the room (α̂ + 4.9), follows the whole top wing's outside
//!   to the other end (α̂ − 4.9) and is released and caught there in the
//!   same way, with (5) reversing the side again. Every leg (≈ 2 200 steps)
//!   is a zero segment (α + 2π/K1), and the shuttle lasts until `keep_hand`
//!   keeps the side at α = 8π. With the double count the same shuttle
//!   happens or not by chance: at n = 5 and 6 it happens today too (41 463
//!   and 47 405 steps). Over start x ± 0.1, ± 0.2 m at n = 5–8 it came in
//!   12 of 16 runs (the others 2 256–2 341 steps).
//!   - **No rule on the side at the catch itself separates the cases.**
//!     Measured (`munav experiments --family office|s-shaped|spirals|rooms`,
//!     with the release counted once):
//!     - the side kept at every catch of a release made with U > 0:
//!       office-bottom 0.41, s-shaped 1.61 ± 3.04 (`d=6,9,12 start_inside=1
//!       goal_inside=0 angle=90`: the robot loops under the normal law
//!       between release and catch, and (5)'s reversal is what gets it out),
//!       rooms-n 2.10;
//!     - kept only where the normal law did not wind between the release
//!       and the catch (|Δα̂| ≤ π/4): rooms-n 2.17. In the rings the robot
//!       crosses a corridor straight to the facing wall, where keeping the
//!       side reverses the travel;
//!     - kept only where, in addition, the catch is head-on within π/8:
//!       rooms-n 1.66. The rooms catch is 0.41 rad off head-on, the office
//!       one 0.30: no local angle tells them apart;
//!     - `KEEP_HAND_ALPHA` 8π → 4π: office-bottom 1.44, but the success
//!       benchmark's office class median path ÷ shortest 4.71, and at the
//!       noise bounds 787 of 808 runs against 799 (seeds 0–7).
//!   - **What landed: the shuttle is recognised after one period.** The
//!     loop is Theorem 9's case 2a: each leg ends at a Rule 1 switch that
//!     catches a release made with U > 0, the segment it ends is a zero
//!     segment (Algorithm 1 line 10), and (5) reverses the side there. Two
//!     such switches in a row on one obstacle segment (no leave at U = 0
//!     between them) are one period, out and back along one boundary.
//!     After it, `keep_hand` keeps the side, as it does from α = 8π. The
//!     third catch then goes on along the corridor to the goal's door.
//!     Rules 1–3, Algorithm 1 and K2 are unchanged. A catch that ends a
//!     segment that is not a zero segment, or where (5) keeps the side,
//!     restarts the count, as does a leave at U = 0. In the rings of
//!     `rooms` each catch leads to a new ring: counting every reversing
//!     catch, zero segment or not, rooms-n was 1.57.
//!   - **And the release counted once** (`heading_segments`): the γ
//!     crossing after a release is the segment's leave only if Rule 1 comes
//!     before U returns to 0. The crossing's α̂ and the segment's αub
//!     integral are kept, and the pair is made at the Rule 1 switch with
//!     them. Otherwise the paper's leave at U = 0 is the segment's only
//!     one. In the S the robot then leaves the first arm where
//!     `munav-paper` does (1 442 steps; 10 518 before).
//!
//!   Measured, before → after (`munav experiments --family F`, world seed
//!   0; the cheap release profile, bit-identical): s-shaped Ω 1.20 ± 1.53
//!   → 0.94 ± 0.30 (paper 0.8), office-bottom 2.48 ± 3.98 → 1.07 ± 0.80
//!   (1.4; n = 5–8: 41 463, 47 405, 2 265, 2 335 → 6 917, 7 307, 8 849,
//!   9 236 steps, and 6 912–9 245 over the start offsets above),
//!   office-top 0.78 → 0.79, spirals 0.90 ± 0.64 unchanged, rooms-n and
//!   rooms-d 1.19 unchanged, rooms-s 1.80 ± 0.57 → 1.53 ± 0.56 (2.5). The
//!   last moves away from the paper's number: the stacked rooms' releases
//!   are no longer counted twice, so µNav is faster. On the success
//!   benchmark (`munav experiments --family success --algorithm munav
//!   --noise-level 0|3 --seed S`, S = 0–7), noise-free 2 411 → 2 413 of
//!   2 424 runs, per seed 302, 300, 301, 300, 302, 301, 303, 302 → 303,
//!   302, 302, 302, 300, 301, 301, 302. At the noise bounds 799 → 798 of
//!   808: 101, 100, 99, 99, 101, 100, 99, 100 → 99, 101, 101, 99, 101,
//!   98, 101, 98. 0 contacts. Perfect mazes' median path ÷ shortest by
//!   seed 6.50, 7.35, 7.00, 7.77, 6.30, 7.95, 4.96, 5.88 → 6.88, 6.79,
//!   6.46, 7.51, 6.75, 6.89, 6.70, 6.49. The office class's median goes
//!   1.83 → 4.71 and its p95 41.1 → 8.4: the offices that used to escape
//!   the shuttle by chance now pay one period, and those that never did
//!   now pay only one. The release counted once alone gave 2 415 and 798
//!   runs, office median 4.71 and p95 41.1. Keeping the side already at
//!   the second reversing catch (not after it) gave office-bottom 0.86 ±
//!   0.58, but 299 of 303 noise-free runs with seed 1. The other rows of
//!   the table are unchanged within 0.02 (blocks-n 0.91 → 0.89). The noise
//!   study (`munav experiments`, full run) at 0°, 2°, 5°, 10°, 15°, 20°,
//!   30°: Ω 1.06, 0.99, 0.91, 1.28, 1.15, 1.49, 0.85 → 1.06, 1.02, 1.16,
//!   1.37, 1.28, 1.25, 0.92. Its least-squares trend is now negative
//!   (RESULTS.md's verdict "partly agrees" → "agrees"), but it rises at
//!   2° → 5° as well as at 5° → 10°. At 5° that is spirals (Ω 0.93 → 2.01
//!   over its 17 cases; RESULTS.md: Bug2's steps, not µNav's median,
//!   moved it) and office (0.40 → 0.95); at 10° rooms is 3.46 → 3.29.
//! - **The noise row's rise at 10° (rooms; `smooth_range`'s gain set by the
//!   noise it measures, changed).** The
//!   noise study's Ω rises from 5° to 10° in every block of 20 seeds
//!   (seeds 1–100), and the family that moves it is `rooms` (Ω 1.9 → 3.4,
//!   RESULTS.md's noise table). On the default `rooms` scene, 8 seeds per
//!   setting: noise-free 1 610 steps; bearing 10° alone 1 108–3 039
//!   (median ≈ 1 130); range 0.02 m alone 2 094–3 716; both 1 800–3 755.
//!   So it is the range noise: it jitters the command, F_R turns with it,
//!   and αub (13), which sums |γ̇| of the filtered γ, grows by 1.49 rad
//!   per metre of boundary following against 0.85 noise-free (0.93 with
//!   the bearing noise alone). Rule 2 then releases sooner, 4.4 times per
//!   run inside the inner room against 2 noise-free, at its corners,
//!   where the goal is behind the wall, and the robot shuttles between
//!   them until α has grown past that. Section IV says noise makes αub
//!   grow faster; this is that effect, not a Bug2 or measurement effect.
//!   Re-measured after the fix of "The release's winding" (which removed
//!   the shuttle's lost corners but not the faster αub): the study's Ω at
//!   0°, 2°, 5°, 10° is 1.06, 0.99, 0.91, 1.28, rooms 1.31, 1.30, 1.29,
//!   3.46, and case by case (RESULTS.md now says it, generated) µNav's
//!   steps on rooms rise ×2.55 from 5° to 10° (median; in 18 of the 18
//!   cases in Ω at both levels) while Bug2's mediated steps rise ×1.01: it
//!   is µNav that is slower, not Bug2 that is faster. On the default rooms
//!   scene (K2 and noise seed 1): noise-free 1 123 steps, bearing 10°
//!   alone 1 127, range 0.02 m alone 2 824, both 2 815. In boundary
//!   following the heading turns by 0.022 rad per step noise-free and with
//!   the bearing noise alone, 0.198 with the range noise alone (468 steps
//!   turning by more than 0.3 rad, 3 noise-free), and αub grows by 0.90,
//!   0.97 and 1.46 rad per metre: `smooth_range` (time constant 0.1 s)
//!   leaves enough of the 0.02 m to flip Wf. Tried, not kept: the range
//!   filter's time constant 0.1 → 0.25 s ([`GAMMA_FILTER_TIME`], the
//!   bearing's): that scene back to 1 118 steps at 10° (0.087 rad per
//!   step, αub 1.21 per metre), but the success benchmark noise-free
//!   1 203 → 1 201 of 1 212 runs (seeds 0–3), one run with a contact at
//!   the noise bounds (seed 0), and s-shaped Ω 1.20 ± 1.53 → 1.76 ± 3.52.
//!
//!   The quantity that flips is Wf (8). Near U = UL its sigmoid rises from
//!   ≈ 0 to ≈ 1 within ΔU ≈ 1 (λ2 = 5; at UL ≈ 11.8 its midpoint is
//!   U ≈ 12.5), while the range the 0.1 s filter leaves at 0.02 m of noise
//!   (σ ≈ 0.009 m) moves U by ≈ ±1.2 (dU/dρ ≈ −135 m⁻¹ at ρ_L = 0.23 m).
//!   Trace (seed 1, range noise alone, steps 760–820 on the inner room's
//!   wall): on single steps Wf jumps to 0.4–0.99. The command turns
//!   0.3–0.8 rad away from the wall, and up to 1.1 rad back at the next
//!   step. Each such kick adds ≈ 0.15 rad to αub through the filtered γ.
//!   The zig-zag is a real turn of F_R, so it does belong in αub (13)
//!   (`smooth_bearing` passes the robot's own turns, as it should, and
//!   αub's filter takes a sixth of each). What is wrong is the estimate of ρ
//!   that drives it. A fixed longer time constant lags without noise and is
//!   still too fast at 0.05 m.
//!
//!   So `smooth_range` now sets its gain from the noise it measures. The
//!   gain is the steady-state Kalman gain `2λ/(√(λ² + 4) + λ)`, with
//!   λ = q/σ̂ and q = [`RANGE_MODEL_RATE`]·dt = 0.002 m per step (what
//!   the prediction may miss per step). σ̂² is half the mean square, over
//!   [`RANGE_NOISE_TIME`] = 1 s, of the change of the innovation (reading −
//!   prediction) between steps. That is σ² for white noise and ≈ 0 for a
//!   smoothly changing prediction error, such as a corner rounded without
//!   noise. The gain is never above the 0.1 s filter's (1/3 per step).
//!   At 0.02 m it is ≈ 0.1 (≈ 0.45 s), at 0.03 m ≈ 0.065, at 0.05 m
//!   ≈ 0.04. While the gain is below 1/3, the prediction is the carried
//!   previous closest point seen along the reading's direction, which is
//!   exact for a flat wall and for a point. The carried point's distance
//!   (the prediction at 1/3) is s²/2ρ too far after a step s along a wall
//!   (0.0016 m at ρ = 0.2 m), which a slow filter accumulates to
//!   ≈ (1 − K)/K times that: ≈ 0.02 m at 0.03 m of noise, the robot riding
//!   2 cm inside the equipotential. Without noise, σ̂ = 0 and the filter
//!   is exactly as before: noise-free runs are bit-identical (the parity
//!   corpus' noise-free lines, every noise-free row of the table and the
//!   noise-free success benchmark unchanged).
//!
//!   Measured (`munav experiments`, world seed 0; the success benchmark
//!   `--family success --algorithm munav --noise-level 0|3 --seed 0..7`;
//!   before → after):
//!   - the noise study's Ω at 0°, 2°, 5°, 10°, 15°, 20°, 30°: 1.06, 0.99,
//!     0.91, 1.28, 1.15, 1.49, 0.85 → 1.06, 0.97, 1.01, 0.95, 0.84, 0.75,
//!     0.73. It now falls (least-squares slope < 0), and its one rise
//!     (2° → 5°, 0.97 → 1.01) does not appear in both halves of the seeds.
//!     Rooms at 10° 3.46 → 1.56, at 20° 4.54 → 1.50. The default rooms
//!     scene at 10° / 0.02 m, noise seeds 1–8: median 2 824 → 1 110 steps
//!     (noise-free 1 123);
//!   - every other row of the table unchanged;
//!   - success at the noise bounds: seeds 0–7 100, 99, 98, 98, 100, 99,
//!     98, 99 % → 98, 97, 99, 99, 99, 99, 100, 100 % (799 → 799 of 808
//!     runs), 0 contacts.
//!
//!   Re-measured on top of the item "The release counted once" (its
//!   figures are the "before"): the noise study's Ω 1.06, 1.02, 1.16,
//!   1.37, 1.28, 1.25, 0.92 → 1.06, 1.02, 1.03, 1.05, 0.88, 0.81, 0.57. It
//!   falls (slope < 0); its rises (2° → 5°, 1.02 → 1.03; 5° → 10°, 1.03 →
//!   1.05) do not appear in both halves of the seeds. At 10° the largest
//!   Ω is now spirals (1.86 over its 9 cases), no longer rooms (3.29 →
//!   1.54). The table's other rows and the noise-free runs are unchanged.
//!   Success at the noise bounds, seeds 0–7: 99, 101, 101, 99, 101, 98,
//!   101, 98 → 100, 100, 100, 101, 99, 101, 99, 100 of 101 (798 → 800 of
//!   808), 0 contacts.
//!
//!   Variants measured and not kept (the same commands):
//!   - the gain from the innovations' own mean square, with the carried
//!     point's distance as the prediction throughout: Ω 1.06, 1.04, 1.01,
//!     0.89, 0.90, 0.79, 0.58; at the noise bounds 100, 96, 99, 99, 99,
//!     100, 98, 99 % (790 of 808), with one run with a contact
//!     (`maze cols=15 rows=16 cell=2.68 thickness=0.26 placement=2 seed=66`,
//!     noise seed 67, step 22 456). There, with the 2 cm bias above, a
//!     held reading of the side wall led the robot into a wall end;
//!   - the projected prediction at every gain: the noise-free rows change
//!     (office-bottom 2.48 → 3.32, s-shaped 1.20 → 1.23), and Ω rises at
//!     2° → 5° and 15° → 20° in both halves of the seeds;
//!   - the projection only while slowed, σ̂² from the innovations' mean
//!     square: noise-free success 100.0, 99.0, 98.7, 98.7 % (seeds 0–3),
//!     because transients such as a corner rounded without noise read as
//!     noise.
//!
//!   Also measured and not kept (lead, after the two landings above): the
//!   free disc of `hold_dropouts` shrunk by 3σ̂ of the measured range noise,
//!   because the disc takes its radius from the raw, noisy reading. The
//!   noise-free runs are unchanged (no dropouts). Success over world seeds
//!   0–7 at the benchmark's noise levels 1, 2 and 3 (2°, 5°, 10°): 805,
//!   804, 800 → 801, 800, 801 of 808, 0 contacts either way. It loses 7
//!   runs at the lower levels, where the smaller disc slows the robot
//!   through every dropout, and saves none from a contact, so the raw
//!   reading stays the disc's radius.
//! - **Passing the goal with α > αub (extension `near_goal`).** After the
//!   noise section, the default failed on 16 of the benchmark's 303 worlds
//!   noise-free (13 perfect mazes, 3 with loops; all timeouts at 50× the
//!   shortest path). Traces of the 16 (`munav run --trace` with the
//!   benchmark's scenario seed and budget): 97 % of the steps in boundary
//!   following, 25–58 Rule 1 switches in up to 300 000 steps, α at 25–90
//!   rad, so each episode follows the walls for ≈ 200 m before αub ≥ α lets
//!   Rule 2 release it. 12 of the 16 came within 2 m of the goal with
//!   f·g > 0.5 (the goal on the free side of the followed wall) at least
//!   once, some of them 5–22 times. Step by step on `maze cols=10 rows=11
//!   cell=2.07 thickness=0.31 placement=2 method=1 seed=26` (scenario seed
//!   27, budget 42 433): at step 5 424 the robot enters the goal's
//!   dead-end cells and circles the goal 0.67 m from it (γ ≈ −1.37 rad,
//!   the goal beside it, f·g ≈ +0.98) with α = 26.5 and αub growing from
//!   11 to 16; it follows the walls out again, and the same happens at
//!   steps 6 251, 22 517, 34 215 and 38 045, never with αub ≥ α. Theorem 9
//!   needs long episodes to get out of loops, but it cannot tell a loop
//!   from the last wall before the goal: bearing alone does not say the
//!   goal is near. The paper's section VII assumes that both algorithms
//!   head straight for the goal whenever they can see a free path to it,
//!   and our Bug2 does (goal within sensing range, way free). The
//!   extension gives µNav the distance without a new sensor, by motion
//!   parallax: the goal bearing at the start of a 0.5·ρmax baseline is
//!   carried by the robot's own commands (as `hold_dropouts` carries a
//!   reading) and triangulated with the current one; two triangulations in
//!   a row must say "nearer than 2·ρmax", and then Rule 2 releases when
//!   f·g > 0 even though α > αub. Such a release that Rule 1 catches again
//!   (the next Rule 1 switch, whatever obstacle it meets: the goal was not
//!   in free sight) is undone for the paper's bookkeeping: it
//!   makes no `switch_segments` or `heading_segments` segment (α does not
//!   change) and Rule 1 does not restart αub (13), so the boundary
//!   following it interrupted goes on growing αub towards the paper's own
//!   release. That keeps Theorem 9's argument: in a loop made only of
//!   boundary following and caught releases, αub grows without bound
//!   (ε > 0) while α stays, so cond3 eventually holds and the paper's
//!   machinery (Algorithm 1, K2) runs as without the extension. A caught
//!   release also halves the release distance and forgets the estimate
//!   (noise made the estimate wrong, or a wall hides the goal), until the
//!   goal is estimated farther than 4·ρmax by two triangulations in a row
//!   (a new approach). In the maze
//!   above it reaches at step 5 430 with any of K2's seeds 1–12 (without
//!   it: 12 255 steps to timeouts). Noise-free the estimate is exact on a
//!   straight baseline (unit test); at the noise bounds (10°) on a noisy
//!   maze run, of the triangulations made 5–10 m from the goal 15 % said
//!   "< 2 m" when one was used alone, which the two-in-a-row rule and the
//!   halving cut down. Measured (`munav experiments --family success
//!   --algorithm munav --noise-level 0|3 --seed 0..3`; noise-free / at the
//!   noise bounds, 303 / 101 worlds per seed):
//!   - before: 94.7 / 93.1, 97.7 / 94.1, 95.0 / 94.1, 92.1 / 93.1 %
//!     (means 94.9 / 93.6 %);
//!   - with `near_goal` (and the held-reading guard of the next item):
//!     98.7 / 97.0, 98.7 / 98.0, 98.7 / 95.0, 97.4 / 99.0 % (means 98.4 /
//!     97.3 %), 0 contacts; seed 0's perfect mazes 82.7 → 96.0 % (median
//!     path ÷ shortest 7.79 → 7.21, p95 36.5 → 24.7);
//!   - variants, means over the same seeds (noise-free / noisy): the
//!     distance restored after a single far triangulation 98.4 / 97.5 %;
//!     with an earlier guard that shortened the uncapped command (it could
//!     overshoot the disc when the command exceeded Vref) 98.4 / 98.8 %;
//!     the
//!     distance never restored and αub restarted at a caught release 98.4
//!     / 95.8 %; restored but αub restarted 98.2 / 97.8 %; restored with a
//!     cap that shrinks ×0.9 per restoration 98.5 / 96.0 %; (before the
//!     guard) one triangulation enough 98.3 / 93.0 %, a caught release
//!     counted as a segment 98.3 / 93.0 %, distance 3·ρmax 98.6 / 94.3 %,
//!     baseline 0.75·ρmax 98.4 / 95.3 % with a contact, distance
//!     1.5·ρmax 97.7 / 94.1 % (seeds 0–1).
//!
//!   The failures left noise-free are perfect mazes whose goal the robot
//!   never comes within 2 m of in the budget (closest approach 2.4–13 m):
//!   the releases of Theorem 9 restart the wall following in a new
//!   direction every ≈ 200 m, so the search of the maze is a random walk.
//!   The paper's table does not change beyond office-bottom (Ω 5.93 →
//!   4.01): its goals lie in open space, where U = 0 already.
//!
//!   **Corridors much wider than ρmax (the release distance from the free
//!   run, 25 Dec 2026).** On occupancy maps of perfect mazes with
//!   corridors 8–32 m wide and ρmax = 1 m (MovingAI-style `.map` files
//!   with `.scen` problems, `munav scen`), the robot follows a wall past
//!   the goal 3–16 m away in the open and never comes within 2·ρmax of
//!   it, and with α far above αub it never releases there: 185 of 225
//!   problems reached within the budget (Bug2 left / right: 208 / 211).
//!   The full release distance is now the larger of 2·ρmax and the latest
//!   normal-law stretch that Rule 1 ended (the robot's own commanded
//!   distance from a switch to the normal law to the next catch): a free
//!   run that long showed open space of that size, so a goal estimated
//!   nearer than it on the open side (f·g > 0) is worth a release, undone
//!   as before if Rule 1 catches it (the halving applies to the whole
//!   distance). Only while `smooth_range` measures no range noise (below
//!   the level at which it slows its filter): a triangulation over the
//!   0.5·ρmax baseline several metres away is not trusted under noise, and
//!   without that gate the noisy benchmark lost 4 runs over four world
//!   seeds (a baseline grown with the distance instead did no better).
//!   Measured (noise-free, release build, 2-core VM at load 6–20):
//!   - 45 maze maps of 128²–512² cells (corridors 1–32 cells, walls 1 cell
//!     or as wide as the corridors, 5 problems each; 26 maps first, 19
//!     fresh ones after the rule was fixed): 185 → 213 of 225 reached, none
//!     lost;
//!   - `munav experiments`: the success benchmark's noisy levels unchanged
//!     (the gate), noise-free 100 % on world seed 0 (median path ÷ shortest
//!     2.10 → 2.04, p95 18.05 → 17.87; perfect mazes 5.87 → 5.67, loops
//!     2.44 → 2.18 with p95 27.20 → 18.05; `maze, large` 17.51 → 19.48,
//!     p95 33.39 → 43.07) and over world seeds 3, 4, 7 +1, −2, +1 runs of
//!     315 each; the paper's table unchanged but for rooms-s (1.53 →
//!     1.54) and the noise study at 2° (1.03 → 1.02, its range noise near
//!     the gate's level); robustness study obstacle contacts 4 810 →
//!     3 961.
//! - **A held reading hides a nearer obstacle (extension `hold_dropouts`,
//!   an implementation gap, mended).** Single contacts (one step clipped)
//!   appeared in ≈ 1 of 400 noisy benchmark runs while `near_goal` was
//!   being measured, e.g. `maze cols=16 rows=15 cell=2.51 thickness=0.44
//!   placement=2 seed=1126` at 10°, 0.03 m, 0.1 (scenario seed 1 048 703):
//!   at step 38 947 the robot touched a wall end with U = 16.6 (ρ ≈ 0.2 m
//!   read, 0.1 m true). The reading had dropped and the held one, carried
//!   by the robot's commands, was the wall it was following; the wall end
//!   ahead came within reach during the hold. A held reading is now used
//!   only within the disc the last real reading showed free (as exact as the reading): the command
//!   is shortened so that the body stays [`HOLD_CLEARANCE`] inside it
//!   (the simulation passes the robot's radius, [`MuNav::with_body_radius`]).
//!   That run: 0 contacts; noise-free runs are unchanged (nothing is held).
//! - **Mazes: a random walk of episodes (extension `keep_hand`).** With
//!   the six extensions above and `near_goal`, the default reached 98.4 %
//!   of the 303 worlds noise-free over world seeds 0–7 (`munav experiments
//!   --family success --algorithm munav --noise-level 0 --seed N`; 98.7,
//!   98.3, 98.7, 96.7, 98.3, 99.0, 98.3, 99.3 %). Most failures were
//!   perfect mazes (96.5 % of them reached), whose goal the robot never came
//!   near. Step by step on `maze cols=14 rows=7 cell=2.45 thickness=0.44
//!   placement=0 braid=0 rooms=0 method=1 seed=128` (scenario seed 129,
//!   budget 75 858 steps, a timeout): up to step ≈ 20 000 the robot
//!   explores, 62 of the 98 cells; then α ≈ 37 rad, and from step 19 855 on
//!   it shuttles between two release points, (31.6, 6.0) and (13.9, 0.4),
//!   ≈ 5 900 steps a round trip. At each end Rule 2 releases it (αub ≥ α),
//!   the goal is behind the next wall, Rule 1 switches back within a metre,
//!   and (5) picks the tangent closer to the robot's motion, which is the
//!   side that follows the walls back the way it came. α goes 36.8, 42.5,
//!   37.0, 44.4, 38.9, 45.6 at the successive switches (the legs wind in
//!   opposite senses, so Algorithm 1 also takes some back), and 9 new cells
//!   are entered in the last 56 000 steps. Theorem 9 still holds (α does
//!   grow, slowly), but the search is a random walk over the boundary.
//!   In a perfect maze every wall joins the outer one, so following one
//!   boundary with one hand visits every cell: the wall follower reaches
//!   all 75 of seed 0's perfect mazes. The extension keeps the side of the
//!   tangent once α reaches [`KEEP_HAND_ALPHA`] (8π, four loops, so a run
//!   that has not looped keeps (5) at every approach). Only a Rule 1 switch
//!   catching a `near_goal` release chooses it again by (5): that release
//!   was a false alarm that crossed to the facing wall, where the kept side
//!   would follow the walls back. Rules 1–3, Algorithm 1 and K2 are
//!   unchanged, so Theorem 9's releases still take the robot off a closed
//!   loop (an island in a maze with loops). In the maze above the robot
//!   keeps going at step 19 855 and reaches at step 24 499. Measured (world
//!   seeds 0–7, noise-free / at the noise bounds; 303 / 101 worlds per
//!   seed):
//!   - before: means 98.4 / 97.6 % (noisy 98, 98, 96, 99, 98, 97, 98,
//!     97 %); perfect mazes 96.5 % (median path ÷ shortest 5.60–9.06 by
//!     seed), mazes with loops 98.2 %;
//!   - with `keep_hand`: means 99.4 / 98.3 % (noise-free 100.0, 99.0,
//!     99.7, 99.0, 99.7, 99.3, 99.3, 99.0 %; noisy 99, 99, 98, 99, 99, 97,
//!     97, 98 %), 0 contacts; perfect mazes 98.7 % (median 5.92–8.87),
//!     mazes with loops 98.8 %; every other class 100 % on every seed;
//!   - variants, measured before the unit-vector step of the simulation
//!     (which changed the last bits of every run), seeds 0–3 (means,
//!     noise-free / noisy; before: 98.4 / 97.3 %): the side kept from α = 2π 99.2 / 97.5 %, from 4π 99.7 /
//!     98.0 %, from 8π 99.7 / 99.0 %, from 16π 99.2 / 98.3 %; from 2π and
//!     not chosen again after a caught `near_goal` release 99.2 / 94.3 %
//!     (the false alarms under noise then reverse the traversal); the side
//!     chosen once for the whole run 98.4 % noise-free (mazes with loops
//!     94.7–96.0 %: the islands); kept only at the Rule 1 switch after a
//!     Rule 2 release with U > 0 98.5 %.
//!
//!   The paper's table: office-bottom Ω 4.01 ± 7.38 → 2.48 ± 3.98,
//!   rooms-n 2.85 ± 1.63 → 3.40 ± 3.34 (the rings' doors: a kept side that
//!   is the long way round a ring costs up to a lap), the other rows
//!   unchanged within 0.01. The noise row at noise beyond the issue's
//!   bounds gets slower: 1.25, 1.24, 0.99, 0.97 → 1.29, 1.39, 1.41, 1.29
//!   at 10°, 15°, 20°, 30°.
//! - **The near-goal shuttle (`keep_hand`; landed).** After the items
//!   above the default failed on 11 of the 2 424 noise-free runs of the
//!   success benchmark over world seeds 0–7 (`munav experiments --family
//!   success --algorithm munav --noise-level 0 --seed S`), all timeouts.
//!   Three of them (world seeds 1, 2 and 6) are one limit cycle. Step by
//!   step on `maze cols=10 rows=12 cell=2.23 thickness=0.21 placement=1
//!   braid=0.12 rooms=0 method=1 seed=2089` (world seed 2; goal at (9.9,
//!   21.1)): from step ≈ 40 000 on, α ≈ 410–450 rad and the hand is kept.
//!   The robot follows a 13 m stretch of wall round the goal's cell, from
//!   (8.4, 21.7) to (10.6, 19.5) and back (≈ 526 steps a leg). At each end
//!   the goal is 1.7 m away and `near_goal` releases it (α > αub). Heading
//!   straight to the goal, it passes the end of a wall beside that line;
//!   f·g turns negative there and Rule 1 catches it within 35 steps,
//!   although the goal is in free sight. A caught `near_goal` release
//!   re-chooses the side by (5), and (5) picks the tangent back along the
//!   wall the robot came by. The next leg takes it to the other end, which
//!   does the same. Each leg winds α̂ by ≈ +5.5 rad (the side and the
//!   direction both reverse, so the sign of −γ̇·s does not). The release
//!   distance, halved at each catch, is restored on every leg, which goes
//!   farther than 4·ρmax from the goal. Since αub is not restarted at a
//!   caught release, cond3 comes every ≈ 40 legs (αub gains ≈ 16 rad a
//!   leg, α ≈ 5.5), but that release is caught the same way. No K2 is drawn, and the cycle is deterministic:
//!   a timeout at 60 000 steps with every one of K2's seeds 0–5. The other
//!   two (`maze cols=9 rows=14 cell=2.68 thickness=0.3 placement=2
//!   method=1 seed=1110`, a perfect maze, and `cols=16 rows=12 cell=2.09
//!   thickness=0.31 placement=1 braid=0.17 method=1 seed=6017`) show the
//!   same pattern: two catch points, the side alternating, α + 6 a leg.
//!   `keep_hand` already keeps the side after one period of the corridor
//!   shuttle of cond3 releases. It now also keeps the side at a caught
//!   `near_goal` release where (5) would reverse it for the second time in
//!   a row. A leave at U = 0 restarts that count. In the maze above the
//!   robot then goes on round the wall end and reaches the goal in 3 221–5
//!   356 steps over K2's seeds 0–5. `munav-paper` (no extension) takes
//!   17 459–17 500 steps or times out, as before. Measured, before → after
//!   (success benchmark, seeds 0–7; noise-free runs reached of 303):
//!   - per seed: 303, 302, 302, 302, 300, 301, 301, 302 → 303, 303, 303,
//!     302, 300, 300, 302, 302 (2 413 → 2 415 of 2 424). Seed 5 loses a
//!     small perfect maze (`cols=4 rows=10 cell=2.15 thickness=0.31
//!     placement=2 method=0 seed=5042`) that took 29.8 × the shortest
//!     before, in the cycles of episodes of the next item (it passed
//!     1.5 m from the goal again and again); a caught release now keeps a
//!     side that (5) reversed before, and the cycle outlasts the budget;
//!   - at the noise bounds (`--noise-level 3`, 101 worlds): 100, 100, 100,
//!     101, 99, 101, 99, 100 → 99, 100, 100, 101, 99, 101, 100, 100 (800 →
//!     800 of 808), 0 contacts; at noise levels 1 and 2 (2°, 5°)
//!     unchanged, 805 and 804 of 808;
//!   - path ÷ shortest (median / p95, the benchmark's RESULTS.md) where
//!     it changed; seeds 0 and 4 are unchanged. Perfect mazes: seed 1
//!     6.79 → 6.80 (the recovered run counted), seed 3 7.51 / 24.75 →
//!     7.30 / 24.75, seed 5 6.89 → 6.83, seed 6 6.70 / 27.15 → 6.63 /
//!     24.74, seed 7 6.49 / 37.44 → 6.49 / 29.25 (the shuttle also ended
//!     some runs that did reach, late). Mazes with loops: seed 2 2.47 →
//!     2.51, seed 3 1.90 / 18.67 → 1.90 / 16.86, seed 6 1.77 / 22.53 →
//!     1.82 / 24.58 (recovered runs counted).
//!   - the paper's table (`munav experiments`): every row unchanged; the
//!     noise study's Ω at 2°, 5°, 10°, 15°, 20°, 30°: 1.02, 1.03, 1.05,
//!     0.88, 0.81, 0.57 → 1.03, 1.02, 0.97, 0.87, 0.81, 0.66 (0°: 1.06),
//!     now not rising at any level (it rose at 2° → 5° and 5° → 10°).
//! - **The tail of path ÷ shortest in mazes: the kept hand's cycles of
//!   episodes (diagnosed; the fixes measured and not kept).** On world
//!   seed 0 the default's path ÷ shortest is 6.88 / 18.99 (median / p95)
//!   on the 75 perfect mazes and 2.44 / 21.39 on the 75 with loops. The
//!   wall followers get 3.84 / 14.57 (left) and 4.34 / 11.09 (right) on
//!   the perfect ones. In many of µNav's worst perfect mazes either hand
//!   of the wall follower is fast: maze seed 36 (15×13, 3.13 m cells)
//!   22.7 against 3.85 and 4.25, seed 76 17.0 against 1.90 and 2.19, seed
//!   112 16.7 against 2.16 and 3.68. Traces of the 16 worst maze runs of
//!   seed 0 (ratios 14.6–38.4): the hand is kept (α ≥ 8π) after 120–600 m
//!   of path, and in 11 of them most of the path comes after that, e.g.
//!   seed 36: 257 of 2 409 m before, seed 86: 409 of 2 071 m before. The
//!   waste is not in the hand: it is that Rule 2 still releases every
//!   ≈ α rad of boundary turning (αub restarts at each Rule 1 switch), 2–15
//!   times (median 8) after the hand is kept. Step by step on maze seed 36 from step
//!   10 478 (α = 27.8, side −1 → +1 kept): each episode follows the walls
//!   for 2 400–9 600 steps until αub ≥ α. Then Rule 2 releases the robot
//!   at a wall end with the goal on the free side. It crosses a cell (U =
//!   0, a real leave and hit) and the kept hand follows the wall it meets.
//!   In a perfect maze every wall is one boundary, so each release jumps
//!   to another point of the same traversal. The jumps chain into a cycle
//!   over the left half of the maze: release points (19.0, 8.8) at steps
//!   39 290 and 60 657, hit points (8.1, 7.8) at 13 430 and 86 332, and the
//!   goal's quarter of the maze (x > 35 m, y > 25 m) is entered only at
//!   step 93 542 (of 97 396). Each cycle
//!   winds α̂ by +2π (α̂ at the hits 20.5 → 77.1 over ≈ 9 turns), so
//!   Algorithm 1 does count it as a loop, and Theorem 9's argument holds:
//!   α grows (27.8 → 93.5) and the cycle ends. But that growth is
//!   additive, 2π a loop, while the episodes are already ≈ α ≥ 8π long, so
//!   one loop lengthens them by a few per cent and the same cycle comes
//!   round several times. With a kept hand a release in a corridor also
//!   reverses the travel: the facing wall, followed with the same hand, is
//!   followed backwards (the reason why keeping the hand from 4π measures
//!   worse, below). Measured (world seed 0 unless said; perfect / with
//!   loops, median / p95 over the runs that reached, and failures; the
//!   default: 6.88 / 18.99 and 2.44 / 21.39, no failure):
//!   - no cond3 release at all once the hand is kept (what a wall follower
//!     does): 5.86 / 13.46 and 2.39 / 10.37, but 10 mazes with loops
//!     fail (their goal is off the boundary being followed, or the robot
//!     circles an island). This bounds what the releases cost: ≈ 1 on the
//!     median and 5 on the p95 of perfect mazes;
//!   - cond3 releases once the hand is kept only after the episode has
//!     wound α̂ by 2π − π/4 (a lap of an island): 5.87 / 16.34 and 2.45 /
//!     16.10, 1 perfect and 5 loops fail;
//!   - the releases spaced geometrically once the hand is kept (cond3
//!     also needs αub ≥ a reach that starts at α and grows ×1.5 at each
//!     cond3 release): 5.87 / 16.17 and 2.44 / 25.51, no failure. Over
//!     seeds 0–7 the perfect mazes' p95 falls on every seed (18.99, 25.49,
//!     29.06, 24.75, 33.69, 29.99, 27.15, 37.44 → 16.17, 21.54, 24.39,
//!     23.31, 18.88, 23.02, 20.88, 19.91) and the median on six of eight;
//!     but a robot trapped round an island now waits exponentially longer
//!     for the release that takes it off: mazes with loops 94.7–100 %
//!     (noise-free success 98.3 % on seed 2, 98.7 % on seeds 3 and 4).
//!     With the near-goal fix above as well: 98.7–99.7 % noise-free and 95–
//!     98 % at the noise bounds. ×2: 4 mazes with loops fail on seed 0; ×2
//!     only while α ≥ 8π (α falls below it round an island wound the
//!     negative way): 1 fails on seed 0, 2 on seed 2; the reach doubled
//!     only at a leave whose Algorithm 1 branch is positive (a detected
//!     loop): perfect 6.17 / 16.86 (1 fails), loops 2.45 / 21.78, seed 2
//!     2 loops fail; ×1.5 that way: 6.23 / 18.25 and 2.45 / 21.42;
//!   - at the Rule 1 switch that ends a cond3 release with the hand kept,
//!     the side whose tangent is closer to the direction of travel at the
//!     release (carried into F_R by the robot's commands: the facing wall
//!     of a corridor is followed forwards), and that side kept: 5.86 /
//!     19.35 and 2.44 / 20.33 (seed 2: 6.16 / 26.47, 1 perfect and 1 loops
//!     fail, against 6.46 / 29.06 and 1). With the near-goal fix above,
//!     over seeds 0–7, the perfect mazes' median falls on 7 of 8 seeds
//!     (6.88, 6.80, 6.46, 7.30, 6.75, 6.83, 6.63, 6.49 → 5.86, 6.50, 5.91,
//!     6.96, 6.13, 6.99, 5.42, 5.77) but their p95 rises on 5 (18.99,
//!     25.49, 29.06, 24.75, 33.69, 29.99, 24.74, 29.25 → 19.35, 30.07,
//!     26.47, 31.87, 26.90, 25.75, 27.27, 38.36), and seed 5 reaches 98.7 %
//!     noise-free (801 of 808 runs at the noise bounds). Only where the
//!     release never reached U = 0 (a corridor crossing; a hit after a
//!     leave keeps the hand), seeds 0–3: perfect 6.66 / 19.64, 6.50 /
//!     27.51, 6.94 / 29.06, 6.55 / 24.75, and 97 % at the noise bounds on
//!     seed 0. On seed 0 again: the same side rule at every catch of a
//!     release, also before the hand is kept, 6.10 / 25.45; the rule with
//!     the side kept from α = 4π or from the start, 5.73 / 26.78 and
//!     5.40 / 21.58 (loops 2.79 / 17.84; seed 2: 5 fail);
//!   - `KEEP_HAND_ALPHA` 8π → 4π (re-measured on today's code): perfect
//!     mazes 8.07 / 22.82 (seed 0) and 9.44 / 26.96 (seed 2), worse: more
//!     of the run has a kept hand that reverses at corridor crossings.
//!
//!   None keeps success ≥ 99 % on every seed while shortening the tail, so
//!   the releases stay the paper's. Two more failure patterns: in these
//!   variants' traces (not among the default's failures), an island
//!   circled the negative way, where every lap is Algorithm 1's
//!   negative branch (d = −2π), so α falls without bound, cond3 always
//!   holds, and the robot is released at the same point of each lap and
//!   caught 9 steps later (`maze cols=14 rows=4 cell=1.48 thickness=0.18
//!   placement=3 braid=0.27 rooms=2 seed=91`: α = −272 at step 21 734,
//!   423 steps a lap; no K2 is drawn on that branch, so Theorem 11's
//!   randomness never comes); and, among the default's failures, the
//!   cycles of episodes above with α̂ + 0 a cycle (α + 2π/K1), e.g.
//!   `cols=15 rows=16 cell=3.33 braid=0.17 rooms=1 seed=5035` (world seed
//!   5): the same hit point (40.9, 28.0) every ≈ 4 100 steps with α 54.0,
//!   54.7, 55.5.
//! - **The kept side's cycle (extension `keep_hand`; mended: the kept
//!   side is reversed after eight more loops, then after twice as many
//!   each time).** On large random grid maps (self-made MovingAI maps of
//!   256² and 512² cells of 1 m, 10–30 % of them blocked, start and goal
//!   within a few cells of two corners or edges) the default timed out at
//!   3 000 000 steps on 5 of 18 problems, where `munav-paper` timed out on
//!   1 and Bug2-left on none; every one reached with `keep_hand` off. Step
//!   by step on the 512² map at 20 % (start cell (7, 509), goal (510, 7),
//!   1.5 m from the map's east edge): α reaches 8π at step 11 981, at
//!   (70.4, 92.6), 590 m from the goal, so the side is kept from the next
//!   Rule 1 switch on. The robot works its way across the clutter and, at
//!   step 193 188, Rule 2 releases it 0.85 m from the goal (α = 43). The
//!   goal is behind a block beside the edge; Rule 1 catches the release,
//!   and the kept side is the one that leads away, along the edge. From
//!   there each tour of the map's outer boundary (≈ 2 km, ≈ 80 000 steps)
//!   brings the robot back to the same approach, where the same side takes
//!   it away again: α swings between 5 and 250 (Algorithm 1 also takes
//!   back on the legs wound the other way) and K2 moves the release
//!   points, but nothing changes the side. Theorem 11's randomness acts on
//!   α and on when Rule 2 fires, not on the side, so a side kept for ever
//!   that leads away makes the run a deterministic cycle: keeping it undoes
//!   the probabilistic completeness the paper's re-choice (5) keeps. The
//!   mend: once kept, the side is reversed when α has grown by
//!   2·[`KEEP_HAND_ALPHA`] (eight loops without the goal) since it was
//!   kept, and again each time α has grown by twice the previous span
//!   since the last reversal. Both sides recur for ever, and each kept
//!   phase is longer than the last, so a world that needs one side for
//!   many loops (a spiral's turns, a maze's traversal) still gets it.
//!   On the 18 problems (`munav import MAP --start C,R --goal C,R`, then
//!   `munav run --algo munav --max-steps 3000000`): 18 of 18 reached, the
//!   five timeouts in 0.10–2.80 M steps, the six other runs that took over
//!   100 000 steps (0.19–2.57 M) in 0.07–0.50 M, seven unchanged. On 29
//!   smaller problems (96² and 128² maps, 20–30 % blocked, corner to
//!   corner, xorshift64 seeds 1–6) the 17 runs that took over 100 000
//!   steps (0.12–0.84 M, and two timeouts at 1 M) take 0.03–0.39 M; of the
//!   other 12, ten are unchanged, one is 1.2× faster and one 2.4× slower
//!   (0.10 → 0.24 M).
//!   Variants measured on the same problems and on the success benchmark:
//!   the side reversed after every further 8π (no doubling): the 18 in
//!   0.02–0.46 M steps, but the sweep's `spirals n=6 inside=1 angle=0`
//!   (world seed 3) timed out, its six turns needing more than four loops
//!   of one side; doubling from 8π: that spiral reached, the 18 in up to
//!   1.44 M and one of the small problems 0.32 M instead of 0.02 M for its
//!   other K2 seeds; the side kept only while α ≥ 8π (re-chosen
//!   by (5) when α falls below): 2 of the 6 worst still time out. Test:
//!   `a_kept_side_is_reversed_after_eight_more_loops` (a 96² map at 30 %:
//!   34 000–50 000 steps for K2 seeds 0–5, against 116 000 to more than
//!   400 000; 23 000–73 000 since the mend of the item "Large mazes: the
//!   kept side's negative laps").
//!
//!   A shorter cycle of the same kind (mended: a caught release that
//!   repeats the last one takes the other side). On fresh world seeds of
//!   the success benchmark's worlds (100–107, `examples/maze_sweep.rs`,
//!   noise-free) `maze cols=5 rows=13 cell=2.75 thickness=0.13
//!   placement=1 braid=0.08 rooms=0 seed=105025` timed out: from step
//!   ≈ 37 700 the kept side passed the goal 1.8 m away across a wall every
//!   ≈ 9 600 steps, `near_goal` released the robot there and Rule 1 caught
//!   the release 7 steps later with α 51.70, α̂ 28.55 and the side +1 each
//!   time (α and α̂ equal to 5·10⁻⁶ between the laps), and (5) chose the
//!   same side again: only αub and the release reach grew, and the side's
//!   span of α would not have run out before the budget. A Rule 1 switch
//!   that catches a `near_goal` release with α and α̂ within
//!   [`CATCH_REPEAT_TOLERANCE`] of the previous such catch's, on the same
//!   side, after at least a lap's worth of turning since it (αub's
//!   increments (13) summing to 2π), now takes the other side (kept, its
//!   releases no longer spaced, as at a reversal): that run reaches in
//!   47 353 steps. Without the turning, a release caught again where it
//!   was caught before counted as a repeat under noise (4 of 1 260 noisy
//!   runs on world seeds 100–103 changed, steps ×1.16, none lost or
//!   gained). Measured against the default before it (the same runs):
//!   world seeds 100–111 noise-free (3 780 runs) 3 742 → 3 743 (that run;
//!   one other run's steps ×1.08), 100–103 at 2°, 5° and the noise bounds
//!   (1 260 runs) none gained or lost, 4 runs' steps ×1.16 (0.75–1.89);
//!   fresh seeds 112–119 noise-free (2 520 runs) the same run for run;
//!   `munav experiments` (RESULTS.md) the same figure for figure; the
//!   parity corpus unchanged.
//!   Test: `a_caught_release_repeating_the_last_takes_the_other_side`.
//! - **Large mazes: the kept side's negative laps (extension `keep_hand`;
//!   mended: a kept side whose laps wind the negative way is given up).**
//!   On 16 `maze` presets of 24–40 cells a side
//!   (corridors 1.2–2.5 m, half with loops, preset seeds 700–715, one K2
//!   seed each, budget 50 × the shortest, at most 2 000 000 steps) the
//!   default reached 12, 7 of the 8 perfect mazes and 5 of the 8 with
//!   loops. Without `keep_hand`: 13, 5 perfect and 8 with loops;
//!   `munav-paper`: 7, 1 perfect and 6 with loops (median path ÷ shortest
//!   10.2, 10.2, 8.4). The kept side wins a perfect maze, whose walls all
//!   join, and loses one with loops, where it goes the long way round each
//!   island until its reversal span (eight loops, doubling) runs out. The
//!   success benchmark's class `maze, large` shows the same: µNav 10 of 12
//!   noise-free, a median path about twice Bug2-left's. One variant
//!   measured first, on world seed 0 only: the first reversal after 8π
//!   more (four loops) instead of 16π, still doubling: `maze, large` 10 →
//!   11 of 12, perfect mazes' p95 19.0 → 23.8.
//!
//!   Why the runs fail (traced; world seeds 0–15 of the success
//!   benchmark's large-maze draw, 192 mazes, noise-free, the benchmark's
//!   budget and K2 seeds): the default reached 163 (85 of 96 perfect, 78 of
//!   96 with loops). Of the 29 failures, all timeouts, the 18 in mazes
//!   with loops end with α̂ far below zero (−26 to −239 rad; one at −1):
//!   the kept side follows walls round a closed path the negative way.
//!   Every such lap is Algorithm 1's negative branch, so α falls, while
//!   the reversal span is measured on α's growth: the reversal comes late
//!   or never (two of them keep one side to the timeout). Step by step
//!   on `maze cols=36 rows=31 cell=2.08 thickness=0.41 placement=1
//!   braid=0.21 rooms=0 method=0 seed=501` (world seed 0, scenario seed
//!   305, budget 140 015 steps; Bug2-left reaches in 8 665, the left wall
//!   follower in 8 939): the side is kept at α = 28.3. From step ≈ 40 000
//!   to the timeout the robot follows the walls of two interlocked islands
//!   beside the start and the corridors round them, α̂ −13 → −194 (29
//!   laps' worth). Rule 2 releases it every ≈ 3 000 steps (αub reaches the
//!   falling α) and Rule 1 catches it 20–60 steps later on the same walls;
//!   α stays between 10 and 80 until one reversal, at step ≈ 134 000.
//!   The 11 failed perfect mazes (10 traced) end with α̂ large and
//!   positive (85–227) after one or two reversals: the traversal is too
//!   long, not cyclic (goals in the middle of 28 × 40 cells); the wall
//!   followers' traversal without releases is far shorter there: over
//!   world seeds 0–7 the left wall follower
//!   reaches 48 of 48 perfect large mazes (median path ÷ shortest 5.88),
//!   µNav 44 (20.4), Bug2-left 44 (14.4); with loops the wall followers
//!   reach 3 of 48, µNav 36, Bug2-left 48.
//!
//!   Reversal rules measured (the default first; success rate over the
//!   runs, median / p95 of path ÷ shortest over the runs that reached).
//!   Sets (`examples/maze_sweep.rs` makes and runs each): the large draw
//!   of world seeds 0–15 noise-free (192 runs) and 0–7 at the noise bounds
//!   (96); 16 mazes of 24–40 cells drawn the same way from their own
//!   stream (preset seeds 700–715, another draw than the 16 above); the
//!   small mazes of world seeds 0–7 (1 200); 36 random grid maps (96² and
//!   128², 20–30 % blocked, corner to corner, budget 50 × the shortest up
//!   to 3 M steps);
//!   24 grid mazes of 60–100 × 60–100 rooms (corridors two cells of
//!   0.6–1.2 m, half braided 5–30 %, up to 6 M steps); 72 spirals (n
//!   1–6, inside 0–2, four angles) noise-free and at the noise bounds;
//!   the whole benchmark at world seeds 0–3 (noise-free and the noise
//!   bounds) and 0–1 (2° and 5°):
//!   - the default: large 163 / 192 (perfect 20.4 / 40.1, loops 5.8 /
//!     41.3), at the noise bounds 78 / 96; the 16: 15 noise-free, 12 at
//!     the noise bounds; small mazes 597 + 592 of 600 + 600 (perfect 6.79
//!     / 26.78); random grids 32 / 36; grid mazes 18 / 24; spirals 72 and
//!     72 of 72;
//!   - first reversal after 8π, doubling (the lead above): large 165
//!     (perfect 88, loops 77), noise bounds 75; the 16: 14 and 14; small
//!     mazes 596 + 594; random grids 36; grid mazes 17; spirals 72 and 72,
//!     but `spirals n=6 inside=1 angle=0` lost at 2° (world seed 0); the
//!     small perfect mazes' p95 19.8 → 22.2 at 2° (world seeds 0–1) and
//!     27.6 → 31.7 at the noise bounds (0–3);
//!   - also reversed when α̂ has fallen by the span since the side was kept
//!     or reversed (the negative laps end a kept phase too), first span
//!     16π: large 161 (loops 76), noise bounds 77, the 16: 16 and 14,
//!     random grids 34, grid mazes 18, small mazes 597 + 593, spirals
//!     unchanged.
//!     With that fall at half the span: large 166 (loops 81). A reversal
//!     does not stop the negative winding: in the traced maze (reversed at
//!     step ≈ 74 000) α̂ went on falling with the other side, −44 → −154
//!     in 22 000 steps, though the robot did leave the islands and reached
//!     at step 103 973;
//!   - the same with the first span 8π: large 171 (perfect 88, loops 83),
//!     but noise bounds 74, and two of the 72 spirals lost noise-free (`n=5
//!     inside=1 angle=135`, `n=6 inside=1 angle=-135`; also `n=6 inside=1
//!     angle=0` of world seed 3);
//!   - the span counted as the sum of |Δα| over the leaves since the side
//!     was kept or reversed (both branches), first span 16π: large 167
//!     (perfect 85, loops 82), noise bounds 81; the 16: 13 and 13; small
//!     mazes 596 + 596; random grids 34; grid mazes 16; spirals 72 and 72;
//!     the whole benchmark at the noise bounds (world seeds 0–3) gains 5
//!     runs, at 2° loses one maze with loops, and the small perfect mazes'
//!     p95 rises 19.8 → 27.2 at 2° and 25.7 → 30.5 at 5°;
//!   - once the side is kept, a cond3 release only after the episode has
//!     wound α̂ by 2π − π/4 either way (a lap, as the Pledge algorithm
//!     counts turning): large 33 of 48 on world seeds 0–3 against the
//!     default's 39.
//!
//!
//!   None of these wins overall: each moves which runs reach (a few runs
//!   in 192, in both directions, the size of the spread between world
//!   seeds), and those with an earlier first reversal lose spirals or runs
//!   under noise. What the traces call for is not a reversal but an end
//!   to the kept side where it winds the negative way: the mend gives the
//!   side up once α̂ has fallen by half the reversal span (8π at first)
//!   since the side was kept or last reversed, and (5) chooses again, as
//!   in the paper, until α has grown by [`KEEP_HAND_ALPHA`] more; then the
//!   side is kept again with the first span. A perfect maze's traversal
//!   does not wind that way, so its runs are unchanged. Measured on the
//!   same sets, default before → after: large 163 → 171 of 192 (with
//!   loops 78 → 86, median / p95 5.8 / 41.3 → 7.1 / 42.4, the recovered
//!   runs being long; perfect 85 → 85, every run the same), at the noise
//!   bounds 78 → 80 of 96; the 16: 15 → 15 and 12 → 13; small mazes 597 +
//!   592 → 597 + 594; random grids 32 → 36 of 36 (p95 16.3 → 13.5, median
//!   steps 38 000 → 25 000); grid mazes 18 → 20 of 24 (with loops 8 → 10);
//!   spirals 72 and 72, unchanged; the whole benchmark at world seeds 0–3
//!   noise-free and at the noise bounds and 0–1 at 2° and 5°: 5 runs more
//!   reached (large mazes at 2° and at the noise bounds, a small maze with
//!   loops at 5°, `rooms n=6 s=3 d=8` at 2° and at the noise bounds) and
//!   one lost (`maze cols=26 rows=39 cell=2.33 thickness=0.21 placement=3
//!   braid=0.29 rooms=3 seed=503` at 5°, world seed 0: 83 781 steps before,
//!   a timeout at 136 700 now); the p95 of `rooms` at 2° 13.8 → 44.6 with
//!   the recovered run; every other class's distribution unchanged. In
//!   docs/RESULTS.md (world seed 0): `maze, large` 10 → 11 of 12 (median
//!   14.8 → 18.1: the recovered run is long), noise-free 99.4 → 99.7 %,
//!   at 2° 99.0 → 100.0 %, at 5° 99.0 → 98.1 % (that maze), at the noise
//!   bounds unchanged; the paper's table unchanged (only the s-shaped
//!   row's rerun without `heading_segments`: 2.91 → 5.12).
//!   Test: `a_kept_side_winding_the_negative_way_is_given_up` (a 16 × 24
//!   maze with loops: 50 488–51 461 steps for K2 seeds 0–2, against
//!   176 531–284 413).
//! - **Large mazes: releases spaced while the side is kept (extension
//!   `keep_hand`; landed).** Why the perfect large mazes still failed
//!   (traced with `examples/maze_probe.rs` on 5 of them; the large-maze
//!   draw of world seeds 0–47, 576 mazes, noise-free, the benchmark's
//!   budget and K2 seeds: the default reached 248 of 288 perfect and 257
//!   of 288 with loops): once the side is kept the robot is a wall
//!   follower, and a whole tour of a perfect maze's one wall system winds
//!   α̂ by about 0, but each cond3 release in a corridor (the goal across
//!   the facing wall) is caught 30–60 steps later on that wall, which the
//!   kept side then follows backwards: the heading turns by π, the goal
//!   bearing does not, so α̂ gains +π whichever the side. α̂ climbed to
//!   115–200 rad, α with it (the positive branch), and the 35–70 releases
//!   per run were each a jump to another point of the same tour: coverage
//!   stalled (world seed 43, index 309 of the draw: 363 of 841 cells at
//!   19 % of the budget, 386 at 39 %), where the left wall
//!   follower reaches 36 of those 40 failures, some in under 4 × the
//!   shortest. No cond3 release at all once the side is kept reaches 277
//!   perfect but only 103 with loops (islands are never left), so the
//!   releases are spaced instead: while a side kept from
//!   [`KEEP_HAND_ALPHA`] on is kept, a cond3 release also needs αub to
//!   reach α at the keeping, then twice the αub of the side's latest
//!   release; a negative lap (α̂ fallen by 2π − π/4) in the episode, or
//!   since the side was kept or reversed, lets cond3 alone release, and a
//!   release that ends such a lap puts the bound back to α. A side kept
//!   after a corridor shuttle is not spaced (spacing it too cost office
//!   4 % of its steps and the rooms' and clutter's p95s), and neither is
//!   a side once reversed: the reversal says the side has not led to the
//!   goal (kept spacing after the reversal reaches 267 perfect large mazes
//!   instead of 256, but `spirals n=6 inside=1 angle=0` at 2° then timed
//!   out on world seeds 0 and 1, the default's release 11.8 m from the
//!   goal held back and the spacing's bound doubling on to αub ≈ 200 for
//!   300 000 steps). Theorem 9's releases still come: the bound is finite
//!   and αub grows without bound.
//!   Default before → after (success counts; median / p95 of path ÷
//!   shortest over the runs that reached; `examples/maze_sweep.rs`):
//!   - large draw, world seeds 0–47, noise-free: perfect 248 → 256 of 288
//!     (17.97 / 41.91 → 15.26 / 41.71; 18 gained, 10 lost), with loops
//!     257 → 262 (5.97 / 39.52 → 6.06 / 39.10; 13 gained, 8 lost);
//!   - the success benchmark's worlds, world seeds 0–15, noise-free: 4 997
//!     → 5 003 of 5 040; office, rooms, random clutter, spirals, s-shaped,
//!     blocks, cluttered and empty the same run for run; small perfect
//!     mazes 1 193 → 1 198 (7.12 / 27.80 → 6.76 / 22.61), small mazes
//!     with loops 1 185 → 1 183 (2.38 / 23.31 → 2.38 / 21.20; 4 gained, 6
//!     lost);
//!   - the same worlds with noise (every third world): at 2°, world seeds
//!     0–3, 415 → 419 of 420 (spirals 29 → 31 of 32); at 5°, seeds 0–3,
//!     414 → 415 (the same spiral lost on seed 2, gained on seed 3); at
//!     the noise bounds, seeds 0–7, 827 → 830 of 840 (mazes
//!     with loops 197 → 200, perfect 197 → 198, rooms 44 → 44, large 29 →
//!     28);
//!   - 108 random grid maps (`maze_sweep rgrid:7:24`): 105 → 107 reached
//!     (4.59 / 17.89 → 4.68 / 27.27);
//!   - `munav experiments` (world seed 0): success noise-free 99.7 →
//!     100.0 % (`maze, large` 11 → 12 of 12), at 5° 98.1 → 99.0 %, at the
//!     noise bounds 99.0 → 100.0 %, at 2° 100 % unchanged; mazes with
//!     loops' p95 21.39 → 24.59 (its median 2.44 unchanged), perfect
//!     mazes' median 6.88 → 5.88; the paper's table: spirals 0.90 ± 0.64
//!     → 0.89 ± 0.63, every other row unchanged; the noise study's
//!     15°, 20° and 30° rows 0.89, 1.01, 0.53 → 0.85, 0.99, 0.49.
//!
//!   Test `a_kept_side_winding_the_negative_way_is_given_up` (16 × 24
//!   maze with loops, K2 seeds 0–3): 48 082, 103 463, 106 459 and 35 621
//!   steps; its seeds were a favourable sample of that maze before the
//!   rule too (K2 seeds 0–15: 32 850–277 983 steps before, 35 439–148 135
//!   after, 1 274 690 → 1 070 706 in all), so it now bounds the four
//!   runs' total (400 000; 524 875 without the give-up of the item above).
//! - **A held reading's disc under range noise (extensions `hold_dropouts`
//!   and `smooth_range`; mended).** The free disc of a held reading took
//!   its radius from the last real reading, which range noise makes up to
//!   ≈ 3σ too long (noted in the item "The noise row's rise at 10°"). At the
//!   noise bounds (10°, 0.03 m, 0.1), with the kept side reversed after
//!   every further 8π (the first variant of the item above), one
//!   benchmark run touched (`maze cols=11 rows=15 cell=3.1 thickness=0.17
//!   placement=2 seed=126`, scenario seed 127, step 70 274): following a
//!   wall up at ρ ≈ 0.2 m, the last real reading was 0.234 m, 0.03 m more
//!   than the filter's estimate of that step (0.202 m) and than the truth
//!   (0.205 m); five readings then dropped in a row, and in the disc of
//!   0.234 m the robot ran 0.1 m on into a wall end ahead (true clearance
//!   0.100 m = its radius at step 70 274, the held range still 0.232 m).
//!   With `smooth_range` on, the disc's radius is now at most that step's
//!   filtered range, the estimate the noise is filtered out of: that run
//!   reaches the goal without a contact. Shrinking the disc by 3σ̂ instead
//!   (item "The noise row's rise at 10°") cost runs; this takes away only
//!   what the noise added. Noise-free runs hold nothing and are unchanged. Test:
//!   `a_held_readings_disc_is_no_larger_than_the_filtered_range`.
//! - **Narrow gaps: the tangent kept through (extension `narrow_gaps`;
//!   landed).** On office floors of our own ROS-style generator
//!   (`examples/maze_sweep.rs`, set `ros:2:60`: `map_server` PGM + YAML at
//!   0.05–0.1 m a pixel with a SLAM map's speckles and ragged wall faces,
//!   read by the importer; 106 problems) the default reached 97 of 106
//!   noise-free (`munav-paper` 97 too); 8 of the 9 failures sat for the
//!   rest of the budget at one place, from steps 4 800–35 000 on: the robot
//!   went back and forth between two points 0.025 m apart, U ≈ 16–18 above
//!   UL (its distance ≈ 0.2 m), a wall on one side and a speckle (one
//!   occupied pixel) or a wall bump on the other, 0.35–0.40 m apart:
//!   closer together than twice the UL equipotential's distance. Each step
//!   the nearest point jumped to the other obstacle, f turned round, and
//!   the side s, kept, turned the tangent round with it: both laws then
//!   sent the robot back where it came from (status timeout, the position
//!   within 0.025 m for up to 40 000 steps). Where f turns by more than
//!   120° within one step (the previous f turned into the current F_R by
//!   the robot's own command) while U ≥ UL, at two steps in a row, the side
//!   is swapped at the second, so the tangent keeps its direction and the
//!   robot goes on along the gap following the other obstacle, as a wall
//!   follower entering a narrow corridor changes hands (s(φ) is the side
//!   the followed obstacle is on, as in (11)). A hit point still chooses by
//!   (5). Swapping at every single jump (the first form) also rescued 8 of
//!   the 9, but a person walking up beside the robot is one jump, and in
//!   the robustness study's dynamic worlds that form doubled µNav's
//!   robot-caused contacts (155 in 21 runs → 320 in 28; obstacle-caused
//!   4 767 → 6 510); with two jumps in a row they are 146 in 22 runs and
//!   4 810 (success 100 % both). Default before → after (the same runs;
//!   `maze_sweep`, the success benchmark's budgets and seeds):
//!   - ROS-style floors, noise-free: 97 → 104 of 106 (8 gained, 1 lost;
//!     the 13 other changed runs' steps ×0.82, geometric mean); at 5° 104
//!     → 105 (2 gained, 1 lost); at the noise bounds 106 → 105 (1 lost,
//!     `ros seed=2019 pair=1`, which noise-free fails either way: without
//!     the flag in the chatter, with it circling a lone speckle, α̂ ≈ −450
//!     at the end);
//!   - the success benchmark's worlds, world seeds 100–107 (2 520 runs
//!     noise-free, 840 a noise level at 2°, 5° and the noise bounds, every
//!     third world): the first form changed no run but one at the noise
//!     bounds (both reach), and the landed form swaps only where the first
//!     one did, so those runs are the same step for step (the one run at
//!     the noise bounds changes with the landed form too; it still
//!     reaches);
//!   - MovingAI-style maps (`mai:2:90`, 170 problems), noise-free, with the
//!     sweep's cap of 1 000 000 steps: 165 → 164 (the one lost is a maze of
//!     1 m corridors with a 1 900 m shortest path, which reaches at
//!     964 261 steps before and 1 044 208 after under the benchmark's
//!     2 000 000; the 8 other changed runs' steps ×0.75);
//!   - grid mazes `grid:9:24:8:30` and random grid maps `rgrid:30:35`
//!     (first form): the same but one run of the 36 random maps (steps
//!     ×2.53, both reach);
//!   - `munav experiments` (RESULTS.md regenerated): the paper's table,
//!     the noise study and the success benchmark (noise-free and noisy)
//!     the same run for run; the robustness study's success 100 % as
//!     before, robot-caused contacts 155 in 21 runs → 146 in 22,
//!     obstacle-caused 4 767 in 57 → 4 810 in 56 (walkers 111 → 106 and
//!     2 024 → 2 119, crowd 38 → 34 and 281 → 240, revolving door 6 → 6
//!     and 2 462 → 2 451).
//!
//!   Test: `a_nearest_point_jumping_across_keeps_the_tangent`.
//! - **Rooms under noise: the side after negative laps (tried, not
//!   landed).** On fresh world seeds of the success benchmark's worlds
//!   (100–107, `examples/maze_sweep.rs`; 2 520 runs noise-free and 840 a
//!   noise level) the one world that failed most was `rooms n=6 s=3 d=8`
//!   (three stacks of six concentric rooms, doors alternately away from
//!   and towards the goal; 237 m of shortest path): 10 of its 24 noisy
//!   runs timed out, none noise-free. Traced (`examples/maze_probe.rs`,
//!   world seed 101 at 2°): the robot stays 400 000 steps in the first
//!   stack (rings 1–3 for 84 % of the steps), α̂ falling to −542 while α
//!   hovers at 5–35, with 58 of 440 switches within 3 steps of the one
//!   before. One repeating cycle: released in the door of the innermost
//!   room (which faces away from the goal), the robot crosses the room,
//!   Rule 1 catches it on the far wall, (5) picks the side that follows
//!   the room's inside back to the door, a lap the negative way that
//!   Algorithm 1 takes off α, and at the door cond3 holds again (α 27.3 →
//!   21.1 → …, α̂ −43.9 → −50.2 a lap). Tried: after a segment on one
//!   side whose leave took a lap off α, the next tangent choice takes the
//!   other side (which winds the positive way), unless `keep_hand` keeps
//!   the side. Default before → after, the same runs (`maze_sweep`, the
//!   benchmark's budgets and seeds; `examples/maze_compare.rs`):
//!   - after one such lap: seeds 100–107 25 gained, 6 lost, 438 other
//!     runs' steps ×1.12 (geometric mean); fresh seeds 108–111 (2 520
//!     runs) 10 gained, 7 lost, steps ×1.16; ROS-style floors (`ros:2:60`,
//!     118 problems, noise-free) 116 → 115; `munav experiments`: the
//!     paper's spirals row 0.89 → 0.93 (`n=2 inside=1 angle=0` 3 484 →
//!     9 545 steps) and the noise study's Ω without noise 1.06 → 1.37;
//!   - after two in a row on one side (a zero segment between them leaves
//!     the count, a positive one ends it): seeds 100–107 16 gained, 6
//!     lost, 75 other runs' steps ×1.03; fresh seeds 6 gained, 4 lost,
//!     steps ×0.78; ROS-style floors 116 → 114 (1 gained, 3 lost); `munav
//!     experiments`: the paper's table and the noise study within ±0.02
//!     of their Ω, but the success benchmark at 5° 99.0 → 98.1 % (`rooms
//!     n=6 s=3 d=8` itself lost, 214 115 steps → timeout) and the
//!     robustness study's robot-caused contacts 146 → 165 (walkers 106 →
//!     125).
//!
//!   On the fresh seeds that world's noisy runs went 3 failures → 3 (one
//!   reversal) and 3 → 4 (two): a coin flip, not a fix. The runs that
//!   escape take 23 000–460 000 steps either way (noise-free: 25 800), so
//!   what decides them is not the side after a lap; the releases and
//!   catches a step or a few apart under noise are the lead left.
//! - **Large mazes on fresh world seeds (diagnosed; four rules measured,
//!   none kept).** On world seeds 100–107 of the success benchmark's
//!   worlds (`examples/maze_sweep.rs`, the benchmark's budgets and
//!   scenario seeds; 2 520 runs noise-free and 840 at each of 2°, 5° and
//!   the noise bounds) the default reached 2 503, 830, 824 and 828: 55
//!   failures, all timeouts, 28 of them `maze, large`, 15 small mazes, 10
//!   `rooms n=6 s=3 d=8` (item above), 2 spirals. Of the 43 maze failures,
//!   20 are mazes with loops whose start is the centre cell and whose
//!   goal a corner (`placement=3`; 20 of the 656 such runs fail, against
//!   6 of 640 with `placement=1`, 8 of 664 and 9 of 632 perfect mazes
//!   with `placement=0` and `2`). Traced with `examples/maze_probe.rs`
//!   (its `svg=` drawing of the path and the switches):
//!   - **A cycle made of two corridor crossings** (`maze cols=36 rows=28
//!     cell=2.2 thickness=0.28 placement=3 braid=0.07 rooms=2 method=0
//!     seed=104507`, world seed 104, noise-free, budget 134 930). The side
//!     is kept at step 4 725, after a corridor shuttle (α 14.2, α̂ 5.8;
//!     such a side's releases are not spaced). From step ≈ 31 000 the kept
//!     side follows both faces of a wall that hangs from the one above it.
//!     At each end of that wall cond3 releases the robot, which crosses
//!     the corridor, and Rule 1 catches it 25–75 steps later on the facing
//!     wall, 1.8 m away. The kept side then follows the other face back.
//!     One lap takes ≈ 6 000 steps and enters no new cell (282 cells from
//!     step 33 838 to 73 877). At the release at (70.0, 59.5), α̂ is 24.4,
//!     18.1, 18.1, 11.8 and 5.6 at steps 30 989–61 295: each lap is a
//!     negative one or a zero one. The give-up (item "Large mazes: the
//!     kept side's negative laps") needs α̂ 8π below its 5.8 at the
//!     keeping, which it never reaches. The reversal comes when α has
//!     grown by 16π, at step 116 371 (α 65.1). The other side then makes
//!     a shorter cycle of the same kind (α̂ −3.5 → −33.0 by the timeout,
//!     2 500 steps a lap).
//!   - **A shuttle through open space** (`maze cols=9 rows=12 cell=2.34
//!     thickness=0.16 placement=3 braid=0.09 rooms=3 method=1
//!     seed=105059`, world seed 105, index 59). From step 1 314 to
//!     7 463 Rule 2 releases the robot alternately at (14.1, 9.0) and
//!     (9.0, 9.5), and each leg reverses the side. α̂ at every catch is
//!     3.84–3.85, and α gains 2π/K1 a leg (zero segments). This is the
//!     corridor shuttle of the item "The release counted once", but each
//!     leg crosses open space (U = 0), a leave that restarts that item's
//!     count, so the side is kept only at α = 8π (step 11 754, spaced).
//!     Then the spaced releases leave the robot on one wall system for
//!     most of the rest: two releases in the last 23 800 steps (at steps
//!     17 359 and 25 557, αub 56.2 and 114.6, each about twice the last).
//!     In those steps the cells visited go from 24 to 87 of 108; the
//!     run's closest approach to the goal is 6.1 m (step 13 726).
//!   - **Perfect Wilson mazes** (`method=1`; 4 of the 9 noise-free large
//!     failures, e.g. `cols=28 rows=31 cell=2.36 placement=2 method=1
//!     seed=105502`): no cycle. 576 of the 868 cells are visited by the
//!     timeout, with α̂ rising steadily (35 → 86). The wall followers
//!     reach 7 of these 4 × 2 runs (path ÷ shortest 3.8–36.2; the other
//!     is a timeout), so µNav's traversal, with its releases and
//!     reversals, is the slower one here.
//!
//!   Rules tried (gained / lost runs against the default, the same runs,
//!   at 0°, 2°, 5° and the noise bounds, `examples/maze_compare.rs`):
//!   - the kept side's release reach capped at α at the keeping plus the
//!     side's span (no doubling past it): +4/−11, +1/−4, +6/−1, +5/−11
//!     (lost at 0°: 5 perfect mazes and 6 with loops; at the noise bounds
//!     7 of the 11 are perfect mazes);
//!   - the give-up at a quarter of the span (α̂ fallen by 4π) instead of
//!     half: +4/−6, +5/−3, +2/−4, +4/−3; the traced maze still times out;
//!   - the fall counted from α̂'s peak since the keeping: +6/−17, +5/−5,
//!     +9/−5, +7/−11 (lost at 0°: 7 perfect mazes and 10 with loops): a
//!     traversal's α̂ also falls by 8π from a peak without a cycle;
//!   - the shuttle through open space recognised: the side kept at a
//!     catch whose side differs from the side at its release, when the
//!     catch before did the same and α̂ is back within π/4 of its value
//!     two catches ago. Results +7/−8, +1/−1, +0/−5, +0/−1 (3 of the 4
//!     noise-free `placement=3` large failures reached, 104507 in 6 555
//!     steps; 105059 in 2 974). But the 201 other changed runs are ×1.32
//!     slower noise-free (geometric mean): α̂ also comes back wherever
//!     the legs between catches are zero segments, shuttle or not. With a
//!     tolerance of 0.05 rad: +4/−3, +1/−2, +0/−3, +0/−1, and ×1.40 on
//!     138 runs.
//!
//!   None gains on balance, so none is kept. The traces want two opposite
//!   things: fewer releases where a kept side's releases close a cycle
//!   (the first trace), and more where the kept side's wall system does
//!   not lead to the goal (the second). No quantity at a catch that these
//!   rules read tells the two cases apart.
//! - **Brief releases (extension `brief_releases`).**
//!   The lead of the item "Rooms under noise" above, tested. Under noise
//!   f·g flickers about 0 while the robot follows a wall, and with α ≤ αub
//!   each flicker above 0 is a cond3 release that Rule 1 catches a step or
//!   two later. Each such catch restarts αub (13), which puts the next
//!   real release back by α of turning, and chooses the side again by
//!   (5). In the traced run (`rooms n=6 s=3 d=8`, world seed 101, index
//!   189), 22 releases at 2° were caught at the very next step; at the
//!   noise bounds 120 were caught within 3 steps (101 at the next step, 16
//!   at the second, 3 at the third). The extension reads a cond3 release
//!   that Rule 1 catches within [`BRIEF_RELEASE_STEPS`] (3) steps, with
//!   U > 0 at each of them (the robot never left the boundary's band), as
//!   no release. The boundary following goes
//!   on: αub is not restarted, the side is kept, and `switch_segments`
//!   makes no leave and hit of it. Noise-free such catches come too, at
//!   some corners (7 in the run of `maze cols=37 rows=40 cell=2.42
//!   placement=3 braid=0.22 rooms=3 method=1 seed=100511`), and there
//!   they are real releases: read as none, they moved office-top's Ω from
//!   0.79 ± 0.33 to 0.89 ± 0.44 (paper ≈ 0.5; `n=4` 3 549 → 4 274 steps,
//!   `n=7` 5 703 → 8 853). So the rule acts only under measured noise:
//!   a release counts as brief only while `smooth_range`'s estimate σ̂²
//!   of the range noise is above the level at which it slows its filter
//!   (`Fixed::range_quiet_var`, 2.4·10⁻⁵ m², σ̂ ≈ 4.9 mm at the default
//!   `dt`), which no noise-free run among still obstacles measured here
//!   reached. Noise-free runs among still obstacles keep their bits (the
//!   parity corpus changed only in 9 noisy `munav` runs; `maze_sweep`
//!   noise-free on world seeds 100–115: 5 040 runs, none changed; 495
//!   noise-free worlds of random parameters of the ten families without
//!   moving obstacles, none changed), and so does a run whose noise is on
//!   the goal bearing alone (no range noise to measure; not mended). A
//!   moving obstacle can reach the level without noise: the range to it
//!   jumps from step to step as it sweeps by, and σ̂² reads the jumps as
//!   noise. Noise-free, with the flag on and off: 7 of 50
//!   `revolving-door` worlds of random `wings`, `rate` and `door` ran
//!   differently, each reaching in fewer steps with it on (`wings=4
//!   rate=84.291 door=3.265` 2 756 → 989, `wings=4 rate=-74.699
//!   door=4.241` 32 905 → 740), and 1 of 60 `corridor-walkers` runs
//!   (`seed=13 speed=0.8` 2 587 → 2 585); the presets' defaults are
//!   unchanged. The traced run
//!   reaches in 25 080 steps at 2° (a timeout at 474 212 before;
//!   25 800 noise-free), 87 895 at 5° and 32 567 at the noise bounds.
//!   Default before → after, the same runs (`examples/maze_sweep.rs`,
//!   the benchmark's budgets and scenario seeds; `examples/maze_compare.rs`;
//!   2°, 5° and the noise bounds; noise-free nothing changes):
//!   - world seeds 100–107 (840 runs at each noise level): 830 → 831,
//!     824 → 828, 828 → 831 (gained / lost 5 / 4, 11 / 7, 10 / 7);
//!     `rooms n=6 s=3 d=8` 14 → 24 of its 24 noisy runs; the other
//!     changed runs are mazes and spirals, a few each way. The other
//!     changed runs' steps ×1.02, ×1.04, ×1.01 (geometric means over 161,
//!     191 and 335 runs);
//!   - fresh world seeds 108–115, not looked at while the rule was made:
//!     834 → 835, 829 → 833, 833 → 836 (gained / lost 3 / 2, 9 / 5,
//!     5 / 2); that rooms world 14 → 24 of 24 again. Steps ×0.92, ×0.96,
//!     ×0.99 (144, 202 and 318 runs);
//!   - worlds outside the success benchmark (`maze_sweep`'s own sets,
//!     the flag against `OFF=brief_releases` in one build; 2°, 5°, the
//!     noise bounds): `grid:7:24:6:16` 24 → 24 reached at each level;
//!     `mai:7:18` 35 → 36, 36 → 36, 36 → 35; `ros:7:12` 22 → 22,
//!     22 → 22, 21 → 21 (gained / lost 1 / 1); `spirals` (72 presets)
//!     71 → 71 (1 / 1), 72 → 70, 72 → 72; `set16` (16 large mazes)
//!     13 → 12 (1 / 2), 13 → 13 (2 / 2), 13 → 12 (2 / 3): 8 gained and 12
//!     lost over 516 runs, the large mazes' churn again and two spirals
//!     at 5° (`n=3 inside=0 angle=135`, `n=5 inside=1 angle=-135`);
//!   - `munav experiments` (world seed 0): the paper's table unchanged
//!     (office-top 0.79 ± 0.33); the noise study's Ω at 5°, 10°, 15°,
//!     20°, 30° 1.02, 0.97, 0.85, 0.99, 0.49 → 1.02, 0.92, 0.86, 0.77,
//!     0.50, now not rising at any level (it rose from 15° to 20°, rooms
//!     moving it); success noise-free unchanged, at 2° 100.0 → 100.0 %
//!     (median path ÷ shortest 2.30 → 2.19), at 5° 99.0 → 100.0 %, at the
//!     noise bounds 100.0 → 99.0 % (`maze cols=32 rows=27 cell=2.3
//!     thickness=0.39 placement=0 seed=500` times out at 892 251 steps);
//!     the robustness study unchanged (its worlds are noise-free).
//!
//!   It mends the rooms world under noise (20 of 20 failures over 16 world
//!   seeds) and gains at every noise level on both seed sets (+16 runs
//!   net over 5 040 noisy runs); the price is one large maze at the noise
//!   bounds of world seed 0, and a few runs net (−4 of 516) on worlds
//!   outside the benchmark, large mazes and spirals.
//! - **A brief release and the kept side's release reach (tried, not
//!   landed).** A cond3 release from a kept side raises `keep_hand`'s
//!   release reach to 2·αub (the spacing of its releases), and a brief
//!   catch (item above) leaves it raised, so the side's next real release
//!   waits for αub to double. Putting the reach back as it was before the
//!   release, at a brief catch, changes only noisy runs (a brief release
//!   needs measured range noise). Measured on world seeds not used before
//!   (`maze_sweep success:S`, S = 200–207, 840 runs a noise level; the
//!   same runs before and after, `maze_compare`): at 2° 837 → 837 reached
//!   (the 8 runs that changed ×1.53 in steps, geometric mean); at 5° 831
//!   → 831 (2 gained, 2 lost; 33 runs ×1.19); at the noise bounds 829 →
//!   832 (6 gained, 3 lost; 56 runs ×1.13). That is +3 runs of 2 520 and
//!   longer runs at every level (on world seed 0 it lost one run at the
//!   noise bounds), so it is not kept.
//! - **Worlds outside the benchmark against Bug2 (measured).** Noise-free
//!   unless said, with the benchmark's budgets (`examples/maze_sweep.rs`),
//!   two problems a map (the importer's default pair and a random
//!   `.scen`-style pair). The columns are reached by `munav`, `bug2-left`
//!   and `bug2-right`, then `munav`'s steps ÷ `bug2-left`'s (geometric
//!   mean over the runs both reach):
//!   - open MovingAI-style maps read at the importer's defaults (1 m
//!     cells; set `open`, `open:3:100` and `open:2:60`): city blocks
//!     108 / 108 / 108, ×0.73; clutter 106 / 106 / 106, ×1.04; long thin
//!     walls with one-cell gaps 105 / 106 / 106, ×0.89; at 5°
//!     (`open:2:60`) 120 / 117 / 117;
//!   - MovingAI-style rooms, random and maze maps (`mai:9:45`): 89 / 90 /
//!     90 (rooms ×0.78, random ×1.32, mazes ×1.33); at 5° 88 / 89 / 90
//!     (mazes ×1.90);
//!   - cave maps (`caves:1:60` and `caves:2:60`; a game map's irregular
//!     walls, grown by a cellular automaton): 236 / 240 / 239, ×0.83; at
//!     5° (`caves:1:60`) 118 / 120 / 119. Here µNav fails where Bug2
//!     does not;
//!   - ROS-style office floors (`ros:3:40` and `ros:9:20`): 114 / 113 /
//!     108, ×1.11; at 5° (`ros:9:20`) 40 / 40 / 40. All six failures are
//!     random pairs. The floors' SLAM speckles (one occupied pixel each,
//!     0–0.2 % of the free pixels) cause them. Without speckles
//!     (`SPECKLE=0`, the floors otherwise the same) all three algorithms
//!     reach 120 of 120 (×0.85). With 0.2 % on every floor they reach
//!     108 / 103 / 97 of 113 (×1.18). Traced (`ros seed=9017 pair=1`, a
//!     timeout at 44 353 steps, 1 868 steps without its 226 speckles),
//!     a speckle is nearly always within ρmax (U = 0 at 169 of its
//!     44 353 steps), the robot is in boundary following at 94 % of them,
//!     going from speckle to speckle and wall and circling some speckles,
//!     α̂ falls to −364 and α (13–66) stays above αub most of the time,
//!     so Rule 2 seldom releases. Speckles hurt Bug2 as much or more.
//!
//!   The `open` failures (walls, random pairs: `open seed=3089 pair=1`, a
//!   timeout at 374 521 steps where Bug2 takes 22 228, and on `open:4:60`
//!   `open seed=4055 pair=1`, 318 680 against 22 954; 2 of 146 walls
//!   runs) are `keep_hand`'s spaced releases. The kept side tours the
//!   walls and the arena's bounds, lap after lap, past the goal in the
//!   open with α > αub, and each release is caught within 26–120 steps.
//!   In the first run the spacing's bound stays at αub ≈ 113, one whole
//!   tour, so every release comes at the same point of the tour, every
//!   52 000 steps. In the second it doubles (αub 54, 108, 216, 437 at
//!   the releases, the gaps between them 28 000, 51 000 and 104 000
//!   steps). With `keep_hand` off both reach (221 599 and 53 574 steps).
//!   Over the 440 `open` runs (`open:3:100`, `open:4:60`, `open:2:60`),
//!   `keep_hand` off reaches 439 against 438 (2 gained, 1 lost), and the
//!   60 runs whose steps change take ×0.91 as many steps. The cave
//!   failure traced (`caves seed=1008 pair=1`) is the same: the kept side
//!   tours the cave's walls past the goal. With `keep_hand` off all four
//!   cave failures reach, and the caves reach 239 of 240 (4 gained, 1
//!   lost; the 68 changed runs ×1.04 and ×0.76 in steps on the two
//!   sets). Of three cave failures traced, two are the doubling bound
//!   too (αub 57 → 114 → … → 1 845 and 90 → 180 → … → 2 920 at the
//!   releases, the gaps between them doubling); in the third α itself
//!   grows (α ≈ αub ≈ 117–133 at each release). Growing the bound by at most 8π or
//!   16π a release instead of doubling it (tried, not landed): open maps
//!   and caves (680 runs) 674 → 677 and → 678, but the large-maze draw
//!   of world seeds 0–47 (576 runs, noise-free) 520 → 519 (17 gained, 18
//!   lost; 170 changed runs ×1.13 in steps) and → 514 (15 / 21; ×1.17).
//!   A random bound (αub times a uniform draw from [1, 3], from the run's
//!   generator, so that releases do not come at one point of a repeated
//!   tour) is worse on both: 520 → 511 (18 / 27) and 674 → 672.
//!   The spacing stays: it was measured for mazes (item "Large mazes:
//!   releases spaced while the side is kept"), and a rule that tells a
//!   maze's corridor from an open floor or a cave at a catch is not
//!   known.
//! - **Measured choice of the default** (`munav experiments`, full run,
//!   docs/RESULTS.md; all the flags on in `munav` (eight then; the ninth
//!   and tenth, `narrow_gaps` and `brief_releases`, are measured in their
//!   own items above), none in `munav-paper`):
//!   - success benchmark, 303 worlds, noise-free: `munav` 100.0 %
//!     (median path ÷ shortest 2.00, p95 19.8), `munav-paper` 92.1 %;
//!     perfect mazes 100.0 % and 76.0 % (median 7.72 and 8.01); mazes with
//!     loops 100.0 % and 94.7 %; every class 100 % for `munav`; 0
//!     contacts (world seed 0; over seeds 0–7 the mean is 99.4 %, item
//!     "Mazes: a random walk of episodes");
//!   - at the issue's noise bounds (101 worlds): `munav` 99.0 %,
//!     `munav-paper` 33.7 %; 0 contacts for `munav`;
//!   - the paper's table: every row 100 % for both algorithms; s-shaped
//!     Ω 1.20 ± 1.53, spirals 0.97 ± 0.78, office-bottom 2.48 ± 3.98,
//!     rooms-n 3.40 ± 3.34 (the measured reasons are in RESULTS.md);
//!   - these figures are from before the fix of the item "The release's
//!     winding", whose measurements (the same commands) replace them where
//!     they differ: world seed 0 noise-free 99.7 % (over seeds 0–7
//!     99.5 %), at the noise bounds 100 %, rooms-n 1.19 ± 0.07, spirals
//!     0.90 ± 0.64.
//!
//!   Earlier settings on the same benchmark: λ1 = 0.6 with three flags,
//!   79.5 % noise-free and 73 % under noise; λ1 = 0.9 with six flags
//!   94.7 % and 93.1 %; seven flags (without `keep_hand`) 98.7 % and
//!   97.0 %. Earlier still (λ1 = 0.6): without
//!   `switch_segments`, the s-shaped row reached 61/64 and office-bottom
//!   4/8.

use crate::math;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::Vector2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::control::{Controller, Decision};
use crate::error::ScenarioError;
use crate::sensor::Percept;

/// Time step (s) assumed by [`MuNav::new`]: the scenario format's default.
pub const DEFAULT_TIME_STEP: f64 = 0.05;

/// Time constant (s) of the low-pass filter on γ whose increments feed αub
/// (module docs, "Noise filtering").
pub const GAMMA_FILTER_TIME: f64 = 0.25;

/// Tolerance (rad) within which α̂ − α̂h is snapped to a multiple of 2π at a
/// leave point (Algorithm 1).
pub const DEFAULT_ROUND_TOLERANCE: f64 = PI / 4.0;

/// Scale ξs of F (Rule 3), in the unit of its argument (rad for α, s for β):
/// F has covered 63 % of its range at ξ = ξs. 4π is two loops' worth of α.
pub const UL_GAIN_SCALE: f64 = 4.0 * PI;

/// 1/ξs ([`UL_GAIN_SCALE`]), by which F's argument is multiplied.
const UL_GAIN_SCALE_INV: f64 = 1.0 / UL_GAIN_SCALE;

/// Longest time (s) a dropped obstacle reading is bridged by the previous
/// one (extension `hold_dropouts`).
pub const HOLD_TIME: f64 = 0.25;

/// Longest time (s) after [`HOLD_TIME`] during which, with still no
/// reading, the robot's body is kept in the disc the last real reading
/// proved free (extension `hold_dropouts`): the laws see U = 0 (nothing is
/// held), but no step leaves the disc. Under a dropout probability p the
/// chance that a nearby obstacle goes unseen for this long is
/// p^((HOLD_TIME + BLIND_TIME)/dt): 2·10⁻⁵ at p = 0.9 and dt = 0.05 s.
pub const BLIND_TIME: f64 = 5.0;

/// Time constant (s) of the low-pass filter on the obstacle range
/// (extension `smooth_range`): two steps at the default `dt`. It is the
/// filter's fastest setting: measured range noise slows it
/// (module docs, "The noise row's rise at 10°").
pub const RANGE_FILTER_TIME: f64 = 0.1;

/// Rate (m/s) at which the range the robot's motion makes may differ from
/// the prediction of `smooth_range` (curved obstacles, a robot that does
/// not move exactly as commanded): the process noise of its gain,
/// q = 0.002 m per step at the default `dt` (module docs, "The noise row's rise at 10°").
pub const RANGE_MODEL_RATE: f64 = 0.04;

/// Time constant (s) over which `smooth_range` measures the spread of its
/// innovations (the readings less its predictions), i.e. the range noise.
pub const RANGE_NOISE_TIME: f64 = 1.0;

/// Largest amount (m) by which the filtered range of `smooth_range` may
/// exceed the current reading: two steps at the default speed and `dt`.
pub const RANGE_FILTER_MARGIN: f64 = 0.05;

/// Angle (rad) between the sensed obstacle direction and the filter's
/// prediction beyond which `smooth_range` restarts from the reading:
/// another obstacle point has become the closest.
pub const RANGE_FILTER_RESET_ANGLE: f64 = 0.5;

/// A reading closer than this fraction of ρmax (or of the sensor's range,
/// when shorter) cannot vanish in one step by motion (extension
/// `hold_dropouts`).
const HOLD_RANGE_FRACTION: f64 = 0.9;

/// Clearance (m) that extension `hold_dropouts` keeps between the robot's
/// body and the edge of the disc the last real reading showed free.
pub const HOLD_CLEARANCE: f64 = 0.01;

/// Distance (m), as a multiple of ρmax, within which extension `near_goal`
/// lets Rule 2 release boundary following without cond3 (or the latest
/// free run of the normal law, where that is longer and no range noise is
/// measured); halved after each release it made that Rule 1 caught again,
/// restored once the goal is estimated farther than twice this.
pub const NEAR_GOAL_RANGES: f64 = 2.0;

/// Baseline (m), as a multiple of ρmax, over which extension `near_goal`
/// triangulates the goal from two bearings.
pub const PARALLAX_BASELINE_RANGES: f64 = 0.5;

/// Smallest |sin| of the angle between the two bearings for which
/// `near_goal` trusts a triangulation (≈ 1.1°); below it the goal counts as
/// far.
const MIN_PARALLAX_SINE: f64 = 0.02;

/// Extension `narrow_gaps`: f turned by more than 120° within one step
/// (the cosine between the previous f, turned into the current F_R, and
/// the current one is below this) means the nearest obstacle point has
/// jumped to the far side of the robot.
pub const NARROW_GAP_COS: f64 = -0.5;

/// α (rad) from which extension `keep_hand` keeps the side of the tangent
/// choice: four loops' worth, so that a run that has not looped keeps the
/// paper's re-choice (5) at every approach. Twice this is how much further α
/// must grow, with the side kept, before the kept side is first reversed
/// (the span doubles at each reversal).
pub const KEEP_HAND_ALPHA: f64 = 8.0 * PI;

/// Extension `keep_hand`: a Rule 1 switch catching a `near_goal` release
/// whose α and α̂ (rad) are both within this of the previous such catch's,
/// on the same side and after αub's increments have summed to 2π since
/// it, repeats it.
pub const CATCH_REPEAT_TOLERANCE: f64 = 1e-3;

/// Extension `brief_releases`: a cond3 release caught by Rule 1 within this
/// many steps (with U > 0 at each, under measured range noise) is no
/// release.
pub const BRIEF_RELEASE_STEPS: u32 = 3;

/// Fall of α̂ (rad) that extension `keep_hand` reads as a negative lap
/// (round an island): a lap less Algorithm 1's rounding tolerance,
/// 2π − π/4.
const LAP_FALL: f64 = TAU - DEFAULT_ROUND_TOLERANCE;

/// How long (s) boundary following continues straight ahead with nothing
/// sensed before the normal law takes over again.
pub const LOST_TIME: f64 = 1.0;

/// Rounding slack (rad) of the test `αacc ≥ 2π` (line 15), so that K1
/// zero-branch increments of 2π/K1 sum to a jump despite float rounding.
const ACC_SLACK: f64 = 1e-9;

/// Smallest range (m) used in U, to keep it finite if a reading is 0.
const MIN_RHO: f64 = 1e-6;

/// µNav's tunable parameters (the paper gives no numbers; see each field).
///
/// The defaults are chosen for the scenario defaults (sensor range 1 m,
/// robot radius 0.1 m, speed 0.5 m/s). The equipotential `U = UL` lies at
/// distance `ρ_L = 1/(√UL + 1/ρmax)` from the closest obstacle point
/// ([`equipotential_distance`]); with ρmax = 1 m:
///
/// | UL | ρ_L (m) | clearance ρ_L − r (m) |
/// |---|---|---|
/// | UL0 = 1 | 0.50 | 0.40 |
/// | 4 | 0.33 | 0.23 |
/// | ULmax = 16 | 0.20 | 0.10 |
///
/// so the robot starts far from obstacles (0.4 m of clearance, four body
/// radii) and, when Rule 3 raises UL to ULmax, still keeps one body radius of
/// clearance, passing gaps wider than `2·ρ_L(ULmax) = 0.4 m` (twice its
/// diameter). Gaps narrower than `2·ρ_L(UL0) = 1 m` are closed at the start.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// ρmax: range beyond which obstacles do not contribute to U (m), > 0.
    /// Default 1 m, the scenario's default sensor range: U is then 0
    /// exactly where the sensor sees nothing. A smaller value shortens the
    /// obstacle segments; a larger one than the sensor range only means U
    /// jumps from 0 at the sensor's edge.
    pub rho_max: f64,
    /// UL0: initial (minimum) equipotential followed around obstacles
    /// (1/m²), > 0. Default 1: ρ_L = 0.5 m with ρmax = 1 m (table above).
    pub ul0: f64,
    /// ULmax: maximum equipotential (1/m²), ≥ UL0. Default 16: ρ_L = 0.2 m,
    /// one robot radius of clearance (table above).
    pub ul_max: f64,
    /// λ1 > 0 of the sigmoid Wf (8). Default 0.9: Wf passes `UL/(1 + UL)`
    /// (≥ 1/2 for UL ≥ 1) where `λ1·U = UL`, i.e. at U = UL/0.9 ≈ 1.11·UL,
    /// just inside the followed equipotential. Between U = UL and that point
    /// neither Wg (0 for U > UL, (6)) nor Wf pushes the robot back out, so
    /// λ1 sets the width of this dead band: at ULmax = 16 it is ρ from
    /// 0.200 to 0.191 m. On the equipotential itself Wf is ≈ 0.35 at UL = 1
    /// and < 0.01 at UL = 16, so Wg and Wt dominate there, as section III
    /// requires. The earlier default 0.6 made the band [UL, 1.67·UL]
    /// (0.200 to 0.162 m at ULmax). Law (9) parked the robot anywhere in
    /// it, and after Rule 2 the normal law (4) could not head to the goal,
    /// because Wg = 0 there. Module docs, "The dead band of Wf".
    pub lambda1: f64,
    /// λ2 ≥ 0 of the sigmoid Wf (8): its steepness (m²). Default 5.
    pub lambda2: f64,
    /// K1 > 1 of Algorithm 1 line 10: a segment with α̂ − α̂h = 0 raises α
    /// by 2π/K1. Default 8 (π/4 per obstacle passed without looping): large
    /// enough that passing many convex obstacles does not force long
    /// detours, small enough that a loop made of such segments (Fig. 4(b))
    /// is detected within a few turns. 32 was measured as an alternative
    /// and not kept (module docs, "α inflated by zero segments").
    pub k1: f64,
    /// Kgain ≥ 0, ≪ 1, scaling the random K2 of Algorithm 1 line 16
    /// (section VI). Default 0.01.
    pub k_gain: f64,
    /// ε ≥ 0 of αub (13) (rad/s). Default 0.01: αub grows by at least
    /// 0.01 rad per second of boundary following even along a straight wall.
    pub epsilon: f64,
    /// Vref > 0: reference speed of the motion laws (4), (9) (m/s). Default
    /// 0.5 m/s, the scenario's default robot speed.
    pub v_ref: f64,
    /// The extensions beyond the paper (module docs, "Extensions"), each a
    /// named flag. Default: [`Extensions::default`], the setting chosen by
    /// measurement; [`Extensions::NONE`] is the paper's algorithm exactly
    /// (algorithm `munav-paper` always uses it, whatever this field says).
    pub extensions: Extensions,
}

/// Extensions of µNav beyond the paper, each a named flag (scenario field
/// `munav.extensions.<name>`). All off ([`Extensions::NONE`]) is the
/// paper's algorithm exactly; [`Extensions::default`] is the setting of the
/// `munav` algorithm, chosen by measurement (module docs, "Extensions").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Extensions {
    /// `switch_segments`: where Rule 2 sends the robot to the goal while U
    /// is still > 0 and Rule 1 switches it back to boundary following before
    /// U returns to 0 (a corridor narrower than 2ρmax, a loop that is one
    /// obstacle segment), the Rule 1 switch counts as a leave point and the
    /// next hit point at once (α̂ taken there, where the robot was heading
    /// to the goal, the difference snapped to the nearest multiple of 2π),
    /// so Algorithm 1 runs once per boundary-following episode and α grows
    /// on every loop (Theorem 9). The winding the normal law makes between
    /// the release and the catch (rounding a corner with U > 0) stays in the
    /// segment, as in the paper's α = αh + (α̂ − α̂h) (module docs, "The
    /// release's winding").
    pub switch_segments: bool,
    /// `heading_segments`: after some boundary following on an obstacle
    /// segment, the robot heading to the goal again (γ crossing 0 under the
    /// normal law) with U still > 0 ends the segment and starts the next,
    /// as a leave and a hit: Theorem 2's endpoints (γ = 0), without U = 0,
    /// if Rule 1 switches before U returns to 0; otherwise the paper's leave
    /// at U = 0 is the segment's only one, so a release is counted once
    /// (module docs, "The release counted once, and the corridor shuttle").
    pub heading_segments: bool,
    /// `hold_dropouts`: an obstacle reading that vanishes although the
    /// obstacle was closer than 0.9·ρmax (it cannot have left the range in
    /// one step) is a dropped reading, not U = 0: the previous reading,
    /// carried into the current F_R by the robot's own last command (F_R
    /// turns with the direction of motion), is used for up to
    /// [`HOLD_TIME`], so a dropout fakes no leave and hit and does not
    /// blind the motion laws. While a reading is held, the command is
    /// shortened so that the robot's body stays in the disc the last real
    /// reading showed free ([`HOLD_CLEARANCE`] inside its edge): a held
    /// reading cannot show a nearer obstacle point coming into range. When
    /// the hold runs out with still no reading, the laws see U = 0 but the
    /// body stays in that disc for up to [`BLIND_TIME`] more, so a long run
    /// of dropouts (dropout probability near 1) does not drive it blind
    /// into the wall it was beside.
    pub hold_dropouts: bool,
    /// `smooth_winding`: α̂ (10) integrates the increments of the low-pass
    /// filtered γ that αub already uses ([`GAMMA_FILTER_TIME`]) instead of
    /// the raw wrapped differences. Under range noise the velocity, and so
    /// the frame F_R, can reverse within one step. γ then jumps by ≈ π, the
    /// wrapped difference may take the wrong branch, and α̂ gains a spurious
    /// ±2π that Algorithm 1 counts as a loop. The filtered γ moves by a
    /// fraction of the jump per step, so its branch is unambiguous. Without
    /// noise it sums the same winding, slightly later.
    pub smooth_winding: bool,
    /// `smooth_range`: the range ρ used in U (1) and the laws is a low-pass
    /// filter of the readings (time constant [`RANGE_FILTER_TIME`]) that
    /// predicts each step's range from the previous estimate carried by the
    /// robot's own last command, and is never more than
    /// [`RANGE_FILTER_MARGIN`] farther than the current reading, so the
    /// filter's lag cannot hide an approaching obstacle. Its gain follows
    /// the noise it measures in its innovations (a steady-state Kalman gain,
    /// module docs, "The noise row's rise at 10°"), at most that of the time constant; while the
    /// noise slows it, the prediction is the previous closest point seen
    /// along the reading's direction, exact for a flat wall and for a
    /// point. ρ is a continuous
    /// function of the robot's position, so filtering it removes only
    /// noise. It keeps range noise
    /// from flipping Wg, Wt and Wf between steps (at ULmax, 0.03 m of noise
    /// moves U from 11 to 24 around UL = 16). That flipping reverses the
    /// velocity and makes the robot chatter across the equipotential.
    pub smooth_range: bool,
    /// `smooth_bearing`: the goal bearing g used everywhere (γ, α̂, αub, β,
    /// Rules 1–2, the laws) is a low-pass filter of the sensed bearing
    /// (time constant [`GAMMA_FILTER_TIME`]) in a frame carried by the
    /// robot's own commands, so the filter removes the bearing noise but
    /// not the robot's turns. With 10° of bearing noise the sign of f·g
    /// flips from step to step where the goal is along the wall, and Rules
    /// 1–2 and `heading_segments` then fire on noise (module docs, "Noise:
    /// the frame F_R").
    pub smooth_bearing: bool,
    /// `near_goal`: the goal's distance is estimated by motion parallax
    /// (two goal bearings [`PARALLAX_BASELINE_RANGES`]·ρmax of the robot's
    /// own commanded motion apart, triangulated; no position is kept beyond
    /// that baseline), and Rule 2 releases boundary following without
    /// cond3 (α ≤ αub) when f·g > 0 and the goal is estimated nearer than
    /// [`NEAR_GOAL_RANGES`]·ρmax (or than the latest normal-law stretch
    /// that Rule 1 ended, where that is longer and `smooth_range` measures
    /// no range noise): the paper's section VII assumption that
    /// the robot heads straight for the goal when it can see a free path to
    /// it. Such a release that the next Rule 1 switch ends (the goal was
    /// not in free sight) is undone for the paper's bookkeeping: it ends no
    /// extension segment and αub (13) is not restarted, so the boundary
    /// following it interrupted goes on towards the paper's own release
    /// (Theorems 9–11 still apply); it also halves the release distance
    /// until two triangulations in a row put the goal farther than twice
    /// the full distance.
    pub near_goal: bool,
    /// `keep_hand`: once α has reached [`KEEP_HAND_ALPHA`] (four loops),
    /// the side chosen by the tangent choice (5) is kept at every later hit
    /// point and Rule 1 switch, as a wall follower keeps its hand, instead
    /// of being re-chosen towards the current direction of motion. Only a
    /// Rule 1 switch that catches a `near_goal` release (a false alarm)
    /// chooses it again by (5), and keeps that. Where the followed
    /// boundaries are connected (a perfect maze: every wall joins the outer
    /// one) the episodes of boundary following then continue one traversal
    /// of the boundary instead of reversing it at random, which made the
    /// search a random walk (module docs, "Mazes: a random walk of
    /// episodes"). The side is also kept after one period of a shuttle:
    /// two Rule 1 switches in a row on one obstacle segment that catch a
    /// release made with U > 0, end a zero segment and where (5) reverses
    /// the side (module docs, "The release counted once, and the corridor
    /// shuttle"). A Rule 1 switch that catches a `near_goal` release does
    /// not reverse the side a second time in a row: where (5) would, the
    /// side is kept (module docs, "The near-goal shuttle"); one that
    /// repeats the previous such catch (α and α̂ within
    /// [`CATCH_REPEAT_TOLERANCE`], the same side, after a lap's worth of
    /// turning) takes the other side (module docs, "The kept side's
    /// cycle"). A kept side is
    /// reversed once α has grown by 2·[`KEEP_HAND_ALPHA`] (eight loops)
    /// since it was kept, and again after twice as much each time: a side
    /// kept for ever can lead away from the goal at every approach, a cycle
    /// no K2 breaks (module docs, "The kept side's cycle"). A kept side is
    /// given up, and (5) chooses again until α has grown by
    /// [`KEEP_HAND_ALPHA`] more, once α̂ has fallen by half the current
    /// reversal span since the side was kept or last reversed: the side
    /// winds the robot round a closed path the negative way, laps that
    /// Algorithm 1 takes off α, so a span measured on α would not run out
    /// (module docs, "Large mazes: the kept side's negative laps"). While
    /// a side kept from [`KEEP_HAND_ALPHA`] on is kept, until its first
    /// reversal, its cond3 releases are spaced: a release also needs αub ≥ α at the side's keeping, then
    /// twice the αub of the side's latest release, except once α̂ has
    /// fallen by a lap (2π − π/4) in the episode or since the side was
    /// kept or reversed (round an island), where cond3 alone releases
    /// (module docs, "Large mazes: releases spaced while the side is
    /// kept"). Rules 1 and 3, Algorithm 1 and K2 are unchanged, and
    /// cond3's extra bound is finite while αub grows without bound
    /// (ε > 0), so Theorem 9's releases still come and take the robot off
    /// a closed loop.
    pub keep_hand: bool,
    /// `narrow_gaps`: where the repulsive direction f turns by more than
    /// 120° within one step ([`NARROW_GAP_COS`]; the previous f turned
    /// into the current F_R by the robot's own last command) while U ≥ UL,
    /// at two steps in a row, the nearest obstacle point is jumping from
    /// one side of the robot to the other: it is between two obstacles
    /// closer together than twice the UL equipotential's distance (a wall
    /// and a speckle of a SLAM map, a post by a wall). The side of the
    /// tangent is swapped at the second jump so that the tangent keeps its
    /// direction: the robot goes on along the gap, following the other
    /// obstacle, where the kept side would reverse the tangent at every
    /// step and the robot would go back and forth between two points for
    /// ever. A single jump (a person walking up beside the robot) changes
    /// nothing (module docs, "Narrow gaps: the tangent kept through").
    pub narrow_gaps: bool,
    /// `brief_releases`: while `smooth_range` measures range noise (its
    /// estimate σ̂² above the level at which it slows its filter), a cond3
    /// release that Rule 1 catches within [`BRIEF_RELEASE_STEPS`] steps,
    /// with U > 0 at each of them (the robot never left the boundary's
    /// band), is no release. The boundary following it interrupted goes
    /// on: αub (13) is not restarted, the side is not chosen again by (5),
    /// and `switch_segments` makes no leave and hit of it. Under noise f·g
    /// flickers about 0 along a wall, and each flicker restarted αub, which
    /// pushed the next cond3 release back, and chose the side again
    /// (module docs, "Brief releases"). Noise-free runs among still
    /// obstacles keep the paper's releases (brief catches come there too,
    /// at corners, and are real); a moving obstacle's jumps in range can
    /// read as noise, so a noise-free run among moving obstacles may change
    /// (7 of 50 random `revolving-door` worlds, in fewer steps). With
    /// `smooth_range` off nothing measures the noise and the flag does
    /// nothing.
    pub brief_releases: bool,
}

impl Extensions {
    /// Every extension off: the paper's algorithm exactly.
    pub const NONE: Extensions = Extensions {
        switch_segments: false,
        heading_segments: false,
        hold_dropouts: false,
        smooth_winding: false,
        smooth_range: false,
        smooth_bearing: false,
        near_goal: false,
        keep_hand: false,
        narrow_gaps: false,
        brief_releases: false,
    };

    /// Every extension on.
    pub const ALL: Extensions = Extensions {
        switch_segments: true,
        heading_segments: true,
        hold_dropouts: true,
        smooth_winding: true,
        smooth_range: true,
        smooth_bearing: true,
        near_goal: true,
        keep_hand: true,
        narrow_gaps: true,
        brief_releases: true,
    };
}

impl Default for Extensions {
    /// The setting of the `munav` algorithm, chosen by measurement (module
    /// docs, "Extensions").
    fn default() -> Self {
        Extensions::ALL
    }
}

impl Default for Params {
    fn default() -> Self {
        Params {
            rho_max: 1.0,
            ul0: 1.0,
            ul_max: 16.0,
            lambda1: 0.9,
            lambda2: 5.0,
            k1: 8.0,
            k_gain: 0.01,
            epsilon: 0.01,
            v_ref: 0.5,
            extensions: Extensions::default(),
        }
    }
}

fn invalid(name: &str, problem: String) -> ScenarioError {
    ScenarioError::InvalidParameter {
        field: format!("munav.{name}"),
        problem,
    }
}

impl Params {
    /// Checks the parameters.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::InvalidParameter`] naming the field (`munav.<name>`)
    /// when a value is not finite, when ρmax, UL0, Vref or λ1 is ≤ 0, when
    /// λ2, ε or Kgain is < 0, when K1 ≤ 1, or when UL0 > ULmax.
    ///
    /// # Example
    ///
    /// ```
    /// use munav::control::munav::Params;
    /// assert!(Params::default().validate().is_ok());
    /// let bad = Params { ul0: 20.0, ..Params::default() };
    /// assert!(bad.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), ScenarioError> {
        use crate::error::Number;
        let fields = [
            ("rho_max", self.rho_max),
            ("ul0", self.ul0),
            ("ul_max", self.ul_max),
            ("lambda1", self.lambda1),
            ("lambda2", self.lambda2),
            ("k1", self.k1),
            ("k_gain", self.k_gain),
            ("epsilon", self.epsilon),
            ("v_ref", self.v_ref),
        ];
        for (name, value) in fields {
            if !value.is_finite() {
                return Err(invalid(
                    name,
                    format!("must be finite (got {})", Number(value)),
                ));
            }
        }
        for (name, value) in [
            ("rho_max", self.rho_max),
            ("ul0", self.ul0),
            ("v_ref", self.v_ref),
            ("lambda1", self.lambda1),
        ] {
            if value <= 0.0 {
                return Err(invalid(
                    name,
                    format!("must be > 0 (got {})", Number(value)),
                ));
            }
        }
        for (name, value) in [
            ("lambda2", self.lambda2),
            ("epsilon", self.epsilon),
            ("k_gain", self.k_gain),
        ] {
            if value < 0.0 {
                return Err(invalid(
                    name,
                    format!("must be >= 0 (got {})", Number(value)),
                ));
            }
        }
        if self.k1 <= 1.0 {
            return Err(invalid(
                "k1",
                format!("must be > 1 (got {})", Number(self.k1)),
            ));
        }
        if self.ul0 > self.ul_max {
            return Err(invalid(
                "ul0",
                format!(
                    "must be <= ul_max (got ul0 = {}, ul_max = {})",
                    Number(self.ul0),
                    Number(self.ul_max)
                ),
            ));
        }
        Ok(())
    }
}

/// Wraps an angle (rad) into (−π, π]. Non-finite input is returned as is.
///
/// ```
/// use munav::control::munav::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_angle(-PI), PI);
/// ```
pub fn wrap_angle(angle: f64) -> f64 {
    // `angle.rem_euclid(TAU)` to the last bit: it is `angle % TAU`, plus
    // TAU when negative, and `%` (fmod, exact) returns `angle` itself when
    // |angle| < TAU, as every angle µNav wraps is; only larger ones pay for
    // the fmod, and for the test of a non-finite angle (which fails the
    // first comparison).
    let r = if angle.abs() < TAU {
        angle
    } else if !angle.is_finite() {
        return angle;
    } else {
        angle % TAU
    };
    let mut a = if r < 0.0 { r + TAU } else { r };
    if a > PI {
        a -= TAU;
    }
    a
}

/// The potential U (1) at range ρ (m) with sensing range ρmax (m):
/// `(1/ρ − 1/ρmax)²` if `ρ ≤ ρmax`, else 0 (unit 1/m²). ρ is clamped below
/// at 1 µm so U stays finite; a NaN range counts as no obstacle.
///
/// ```
/// use munav::control::munav::potential;
/// assert!((potential(0.5, 1.0) - 1.0).abs() < 1e-12);
/// assert_eq!(potential(1.5, 1.0), 0.0);
/// ```
pub fn potential(rho: f64, rho_max: f64) -> f64 {
    potential_inverted(rho, rho_max, 1.0 / rho_max)
}

/// [`potential`] given `inv_rho_max` = 1/ρmax (1/m), which a controller
/// computes once.
fn potential_inverted(rho: f64, rho_max: f64, inv_rho_max: f64) -> f64 {
    if rho.is_nan() || rho > rho_max {
        return 0.0;
    }
    // `rho.max(MIN_RHO)` for a non-NaN ρ, as one comparison.
    let rho = if rho < MIN_RHO { MIN_RHO } else { rho };
    let d = 1.0 / rho - inv_rho_max;
    d * d
}

/// dU/dρ (2) at range ρ (m): `−(2/ρ²)(1/ρ − 1/ρmax)` if `ρ ≤ ρmax`, else 0
/// (1/m³). Always ≤ 0: U decreases away from obstacles.
pub fn potential_derivative(rho: f64, rho_max: f64) -> f64 {
    if rho.is_nan() || rho > rho_max {
        return 0.0;
    }
    let rho = rho.max(MIN_RHO);
    -(2.0 / (rho * rho)) * (1.0 / rho - 1.0 / rho_max)
}

/// Distance ρ_L (m) of the equipotential `U = ul` from the closest obstacle
/// point: the inverse of (1), `1/(√UL + 1/ρmax)`. For UL = 0 it is ρmax.
///
/// ```
/// use munav::control::munav::equipotential_distance;
/// assert!((equipotential_distance(16.0, 1.0) - 0.2).abs() < 1e-12);
/// ```
pub fn equipotential_distance(ul: f64, rho_max: f64) -> f64 {
    1.0 / (ul.max(0.0).sqrt() + 1.0 / rho_max)
}

/// The unit repulsive direction f (Definition 1, item 4), F_R: `−r/|r|`
/// when an obstacle is sensed closer than ρmax (m), the zero vector
/// otherwise (at ρ = ρmax the gradient of U vanishes, so f = 0 there too).
pub fn repulsive_direction(obstacle: Option<Vector2<f64>>, rho_max: f64) -> Vector2<f64> {
    match obstacle {
        Some(r) => {
            let rho = r.norm();
            // ρ positive and finite (see `positive_finite`), below ρmax.
            if rho > 0.0 && rho <= f64::MAX && rho < rho_max {
                -r / rho
            } else {
                Vector2::zeros()
            }
        }
        None => Vector2::zeros(),
    }
}

/// The left and right tangents (3), F_R: `t1 = (f_y, −f_x)`,
/// `t2 = (−f_y, f_x)`. Both are zero when f is.
pub fn tangents(f: Vector2<f64>) -> (Vector2<f64>, Vector2<f64>) {
    (Vector2::new(f.y, -f.x), Vector2::new(-f.y, f.x))
}

/// Which tangent of (3) the robot follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Tangent {
    /// t1: the robot turns left and keeps the obstacle on its right (s = +1).
    Left,
    /// t2: the robot turns right and keeps the obstacle on its left (s = −1).
    Right,
}

impl Tangent {
    /// The value of s(φ) (11) along an obstacle segment followed with this
    /// tangent: +1 for [`Tangent::Left`] (obstacle on the right, sin φ > 0),
    /// −1 for [`Tangent::Right`].
    pub fn side_sign(self) -> f64 {
        match self {
            Tangent::Left => 1.0,
            Tangent::Right => -1.0,
        }
    }

    /// The other tangent.
    pub fn opposite(self) -> Tangent {
        match self {
            Tangent::Left => Tangent::Right,
            Tangent::Right => Tangent::Left,
        }
    }

    /// The vector of this tangent for repulsive direction f, F_R.
    pub fn vector(self, f: Vector2<f64>) -> Vector2<f64> {
        let (t1, t2) = tangents(f);
        match self {
            Tangent::Left => t1,
            Tangent::Right => t2,
        }
    }
}

/// The tangent choice (5): the tangent whose x component in F_R is larger,
/// i.e. the one closer to the current direction of motion. Ties (f_y = 0,
/// head-on) pick [`Tangent::Left`].
///
/// ```
/// use munav::control::munav::{choose_tangent, Tangent};
/// use nalgebra::Vector2;
/// // Obstacle ahead and to the right: r = (1, −1), f = (−1, 1)/√2.
/// let f = Vector2::new(-1.0, 1.0).normalize();
/// assert_eq!(choose_tangent(f), Tangent::Left);
/// ```
pub fn choose_tangent(f: Vector2<f64>) -> Tangent {
    let (t1, t2) = tangents(f);
    if t1.x >= t2.x {
        Tangent::Left
    } else {
        Tangent::Right
    }
}

/// φ (Definition 6): the angle of f in F_R (rad), 0 when f is zero (no
/// obstacle sensed).
fn direction_angle(f: Vector2<f64>) -> f64 {
    if f == Vector2::zeros() {
        0.0
    } else {
        atan2(f.y, f.x)
    }
}

/// s(φ) (11): the sign of sin φ, and 1 when sin φ = 0. φ in rad.
///
/// ```
/// use munav::control::munav::side_sign;
/// assert_eq!(side_sign(1.0), 1.0);
/// assert_eq!(side_sign(-1.0), -1.0);
/// assert_eq!(side_sign(0.0), 1.0);
/// ```
pub fn side_sign(phi: f64) -> f64 {
    let s = math::sin(phi);
    if s < 0.0 { -1.0 } else { 1.0 }
}

/// Wg (6): `1 − U/UL` if `U ≤ UL`, else 0.
pub fn w_g(u: f64, ul: f64) -> f64 {
    if u <= ul { 1.0 - u / ul } else { 0.0 }
}

/// Wt (7): `U/UL` if `U ≤ UL`, else 1.
pub fn w_t(u: f64, ul: f64) -> f64 {
    if u <= ul { u / ul } else { 1.0 }
}

/// Wf (8): `1 / (1 + (λ1·U)⁻¹ · exp((UL − λ1·U)·λ2))`; 0 when U = 0, and
/// its limit 1 when λ1·U is infinite. An exponential that overflows makes
/// the denominator infinite and Wf 0 (its exact value is then below
/// λ1·U·10⁻³⁰⁸). Never a NaN for finite UL and λ2 ≥ 0.
///
/// ```
/// use munav::control::munav::w_f;
/// // λ1·U = UL = 1: 1 / (1 + 1·e⁰) = 1/2.
/// assert!((w_f(1.0, 1.0, 1.0, 3.0) - 0.5).abs() < 1e-12);
/// assert_eq!(w_f(0.0, 1.0, 1.0, 3.0), 0.0);
/// // An infinite λ1·U with λ2 = 0 gives the limit, not (UL − ∞)·0 = NaN.
/// assert_eq!(w_f(f64::INFINITY, 1.0, 1.0, 0.0), 1.0);
/// ```
pub fn w_f(u: f64, ul: f64, lambda1: f64, lambda2: f64) -> f64 {
    let x = lambda1 * u;
    if x.is_nan() || x <= 0.0 {
        return 0.0;
    }
    if x.is_infinite() {
        return 1.0;
    }
    // 1/(1 + e/x) as x/(x + e): one division (an overflowing e gives 0).
    x / (x + math::exp((ul - x) * lambda2))
}

/// 2⁶⁰: below this ratio |y|/x (with x·2⁶⁰ finite), [`atan2`] takes the
/// quotient's arctangent.
const ATAN2_RATIO: f64 = (1u64 << 60) as f64;

/// `math::atan2(y, x)` within 1 ulp, as the arctangent of the quotient
/// where that is what atan2 computes: for finite x > 0 and |y| < 2⁶⁰·x (no
/// infinity, NaN or zero x, and a quotient far from the ±π/2 that atan2
/// returns past 2⁶⁴), the angle of (x, y) needs no quadrant correction and
/// libm's atan2 is `atan(|y/x|)` with y's sign. This takes
/// [`math::atan`] of y/x instead, the crate's lower-latency arctangent
/// (within 1 ulp of libm's, odd to the last bit): it is on the path of
/// the bearing filter. Everything else (x ≤ 0 in the step's uses: a goal
/// behind, a prediction more than π/2 off) goes to atan2 itself. A unit
/// test compares the two on random and edge arguments. A call in wasm,
/// where each inlined copy would cost the module's size.
#[cfg_attr(not(target_arch = "wasm32"), inline)]
#[cfg_attr(target_arch = "wasm32", inline(never))]
fn atan2(y: f64, x: f64) -> f64 {
    // x > 0 and a finite x·2⁶⁰ above |y| (so x and y are finite too);
    // tested this way rather than with `x < ∞`, which the compiler turns
    // into a float-class test of three times the instructions.
    let limit = x * ATAN2_RATIO;
    if x > 0.0 && y.abs() < limit && limit < f64::INFINITY {
        math::atan(y / x)
    } else {
        math::atan2(y, x)
    }
}

/// The noise variance σ̂² (m²) at or below which [`MuNav::range_gain`]'s
/// Kalman gain for process noise `q` (m) is at least its `cap`, so that the
/// gain is the cap without computing it: K(λ) = λ(√(λ² + 4) − λ)/2 solves
/// K²/(1 − K) = λ², which increases with K, so K ≥ cap exactly where
/// λ² = q²/σ̂² ≥ cap²/(1 − cap), i.e. σ̂² ≤ q²(1 − cap)/cap². The bound
/// is lowered by 10⁻⁶ of itself: λ is then above the exact limit by
/// 5·10⁻⁷ of itself, which moves K by at least 5·10⁻⁷·2(1 − K)/(2 − K)
/// of itself (K's elasticity in λ), above 10⁻⁹ for a cap up to 0.99 and
/// far beyond the few roundings of the gain's formula, so the formula
/// would give at least the cap too. A cap above 0.99 (a step longer than
/// a hundred filter time constants), where that margin shrinks towards
/// the rounding, or a degenerate `q`, gets 0: only σ̂² ≤ 0 is the cap
/// then, as without this bound.
/// `v.norm() < limit`, to the last bit, mostly without the square root:
/// |v|² (as computed) more than 10⁻⁹ of itself away from limit² decides
/// it, since the rounding of either square and of the root moves them by
/// a few 10⁻¹⁶ of themselves (nalgebra's norm is the root of the same
/// |v|²); only in between is the root taken. (NaN and infinite arguments,
/// and a limit ≤ 0 below |v|², go to the root too.)
fn within_length(v: Vector2<f64>, limit: f64) -> bool {
    let (n2, l2) = (v.norm_squared(), limit * limit);
    if n2 < l2 * (1.0 - 1e-9) && limit > 0.0 && l2 <= f64::MAX {
        true
    } else if n2 > l2 * (1.0 + 1e-9) && n2 <= f64::MAX {
        false
    } else {
        v.norm() < limit
    }
}

/// The steady-state Kalman gain `K = λ(√(λ² + 4) − λ)/2`, λ = q/σ̂, of a
/// range that the prediction misses by `q` (m) per step, measured with
/// noise variance `var` = σ̂² > 0 (m²); written without the cancellation
/// that makes it 0 instead of ≈ 1 for a large λ (σ̂ ≈ 0, no noise).
fn kalman_gain(q: f64, var: f64) -> f64 {
    let l = q / var.sqrt();
    2.0 * l / ((l * l + 4.0).sqrt() + l)
}

fn range_quiet_var(q: f64, cap: f64) -> f64 {
    if !(cap > 0.0 && cap <= 0.99 && positive_finite(q)) {
        return 0.0;
    }
    let bound = q * q * (1.0 - cap) / (cap * cap) * (1.0 - 1e-6);
    if positive_finite(bound) { bound } else { 0.0 }
}

/// `x.is_finite() && x > 0.0`, written as the two comparisons `0 < x ≤
/// f64::MAX` (a NaN fails both): the compiler turns `is_finite`, or
/// `x < ∞`, into a float-class test of about fifteen integer instructions.
#[inline]
fn positive_finite(x: f64) -> bool {
    x > 0.0 && x <= f64::MAX
}

/// tan of [`RANGE_FILTER_RESET_ANGLE`] less and plus a margin (about
/// 2·10⁻⁶ and 8·10⁻⁵ rad), for [`within_reset_angle`]; a unit test ties
/// them to the angle.
const RESET_TAN_INSIDE: f64 = 0.5463;
const RESET_TAN_OUTSIDE: f64 = 0.5464;

/// Whether the angle from `predicted` to `r` (both nonzero, finite, F_R)
/// is at most [`RANGE_FILTER_RESET_ANGLE`] in magnitude, as
/// `wrap_angle(atan2(r) − atan2(predicted)).abs() <= RANGE_FILTER_RESET_ANGLE`
/// answers it, to the last bit. Decided from their cross and dot products
/// when the angle is clearly inside or outside (by more than the margins
/// of [`RESET_TAN_INSIDE`] and [`RESET_TAN_OUTSIDE`], far beyond the
/// ≈ 10⁻¹⁵ rad that the rounding of either computation can move it);
/// only an angle within those margins of the limit pays for the two atan2.
fn within_reset_angle(r: Vector2<f64>, predicted: Vector2<f64>) -> bool {
    let (a, b) = (r.norm(), predicted.norm());
    // Lengths where the products neither overflow nor underflow.
    if a > 1e-100 && a < 1e100 && b > 1e-100 && b < 1e100 {
        let cross = (predicted.x * r.y - predicted.y * r.x).abs();
        let dot = predicted.x * r.x + predicted.y * r.y;
        if dot > 0.0 && cross <= dot * RESET_TAN_INSIDE {
            return true;
        }
        if dot <= 0.0 || cross >= dot * RESET_TAN_OUTSIDE {
            return false;
        }
    }
    let turn = wrap_angle(atan2(r.y, r.x) - atan2(predicted.y, predicted.x));
    turn.abs() <= RANGE_FILTER_RESET_ANGLE
}

/// F of Rule 3: `1 + (ratio − 1)·(1 − exp(−ξ/ξs))` for ξ > 0, 1 for ξ ≤ 0
/// (and for NaN), with `ratio = ULmax/UL0` and ξs = [`UL_GAIN_SCALE`].
/// Increasing, F(0) = 1, F(∞) = ratio.
///
/// ```
/// use munav::control::munav::ul_gain;
/// assert_eq!(ul_gain(-3.0, 16.0), 1.0);
/// assert!((ul_gain(1e9, 16.0) - 16.0).abs() < 1e-9);
/// ```
pub fn ul_gain(xi: f64, ratio: f64) -> f64 {
    if xi.is_nan() || xi <= 0.0 {
        return 1.0;
    }
    1.0 + (ratio - 1.0) * (1.0 - math::exp(xi * -UL_GAIN_SCALE_INV))
}

/// An argument ξ of [`ul_gain`] above which F(ξ) is at least every other
/// F (rad): 701·ξs, so that the computed −ξ/ξs (the product of ξ and the
/// rounded −1/ξs) is below −700 (its rounding moves it by 10⁻¹³ at most),
/// where `1 − exp(−ξ/ξs)` rounds to 1.
const F_SATURATED: f64 = 701.0 * UL_GAIN_SCALE;

/// A difference ξ − η (rad) at or above which F(ξ) ≥ F(η) as computed:
/// 2·10⁻⁶·ξs, so that the computed −η/ξs and −ξ/ξs (each within
/// 10⁻¹³ of its exact value below [`F_SATURATED`], and ξ − η computed
/// within 10⁻¹⁶ of itself) differ by more than 10⁻⁶, which [`math::exp`]
/// (error < 2 ulp) cannot reverse.
const F_ORDER_MARGIN: f64 = 2e-6 * UL_GAIN_SCALE;

/// The normal motion law (4), F_R (m/s): `[Wg·g + Wt·t + Wf·f]·Vref`.
pub fn normal_law(
    g: Vector2<f64>,
    t: Vector2<f64>,
    f: Vector2<f64>,
    u: f64,
    ul: f64,
    params: &Params,
) -> Vector2<f64> {
    normal_law_weighted(g, t, f, Weights::of(u, ul, params), params.v_ref)
}

/// Wg (6), Wt (7) and Wf (8) at one (U, UL): what the laws use and the
/// detectors report, computed once per step.
#[derive(Clone, Copy, Debug)]
struct Weights {
    wg: f64,
    wt: f64,
    wf: f64,
}

impl Weights {
    #[inline(always)]
    fn of(u: f64, ul: f64, params: &Params) -> Weights {
        Weights {
            wg: w_g(u, ul),
            wt: w_t(u, ul),
            wf: w_f(u, ul, params.lambda1, params.lambda2),
        }
    }
}

/// [`normal_law`] with its weights given.
fn normal_law_weighted(
    g: Vector2<f64>,
    t: Vector2<f64>,
    f: Vector2<f64>,
    w: Weights,
    v_ref: f64,
) -> Vector2<f64> {
    (g * w.wg + t * w.wt + f * w.wf) * v_ref
}

/// [`boundary_law`] with its weights given.
fn boundary_law_weighted(t: Vector2<f64>, f: Vector2<f64>, w: Weights, v_ref: f64) -> Vector2<f64> {
    (-f * w.wg + t * w.wt + f * w.wf) * v_ref
}

/// The forced boundary-following law (9), F_R (m/s):
/// `[−Wg·f + Wt·t + Wf·f]·Vref`.
pub fn boundary_law(
    t: Vector2<f64>,
    f: Vector2<f64>,
    u: f64,
    ul: f64,
    params: &Params,
) -> Vector2<f64> {
    boundary_law_weighted(t, f, Weights::of(u, ul, params), params.v_ref)
}

/// The branch Algorithm 1 took at a leave point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LeaveBranch {
    /// Lines 6–8: α̂ − α̂h = +2kπ (or positive, if not near a multiple).
    Positive,
    /// Lines 9–11: α̂ − α̂h = 0.
    Zero,
    /// Lines 12–13: α̂ − α̂h = −2kπ (or negative).
    Negative,
}

/// α, built by Algorithm 1 (`update_alpha`, section V) from α̂.
///
/// Holds the paper's four state variables αh, α̂h, αacc, αmax (all initially
/// 0) and α itself. Call [`AlphaBuilder::hit`] at a hit point,
/// [`AlphaBuilder::on_segment`] at every other step of an obstacle segment,
/// [`AlphaBuilder::leave`] at a leave point; α is unchanged elsewhere.
///
/// ```
/// use munav::control::munav::AlphaBuilder;
/// use std::f64::consts::PI;
/// let mut a = AlphaBuilder::new(4.0);
/// a.hit(0.0);
/// assert_eq!(a.on_segment(1.0), 1.0);
/// // Back to α̂ = 0 at the leave: d = 0, Δα = 2π/K1.
/// assert!((a.leave(0.0, 0.0) - PI / 2.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlphaBuilder {
    k1: f64,
    tolerance: f64,
    alpha: f64,
    alpha_h: f64,
    alpha_hat_h: f64,
    alpha_acc: f64,
    alpha_max: f64,
    last_delta: f64,
    last_branch: Option<LeaveBranch>,
}

impl AlphaBuilder {
    /// A builder with all state 0, K1 `k1` (> 1) and the rounding tolerance
    /// [`DEFAULT_ROUND_TOLERANCE`].
    pub fn new(k1: f64) -> AlphaBuilder {
        AlphaBuilder::with_tolerance(k1, DEFAULT_ROUND_TOLERANCE)
    }

    /// A builder with rounding tolerance `tolerance` (rad, clamped to
    /// [0, π]): at a leave, α̂ − α̂h is snapped to the nearest multiple of 2π
    /// when within `tolerance` of it.
    pub fn with_tolerance(k1: f64, tolerance: f64) -> AlphaBuilder {
        AlphaBuilder {
            k1,
            tolerance: if tolerance.is_nan() {
                0.0
            } else {
                tolerance.clamp(0.0, PI)
            },
            alpha: 0.0,
            alpha_h: 0.0,
            alpha_hat_h: 0.0,
            alpha_acc: 0.0,
            alpha_max: 0.0,
            last_delta: 0.0,
            last_branch: None,
        }
    }

    /// Lines 1–2, at a hit point: `αh ← α`, `α̂h ← α̂`.
    pub fn hit(&mut self, alpha_hat: f64) {
        self.alpha_h = self.alpha;
        self.alpha_hat_h = alpha_hat;
    }

    /// Lines 3–4, on an obstacle segment: `α ← αh + (α̂ − α̂h)`. Returns α.
    pub fn on_segment(&mut self, alpha_hat: f64) -> f64 {
        self.alpha = self.alpha_h + (alpha_hat - self.alpha_hat_h);
        self.alpha
    }

    /// α̂ − α̂h snapped to the nearest multiple of 2π when within the
    /// tolerance of it, else as given (rad).
    pub fn snapped_difference(&self, alpha_hat: f64) -> f64 {
        let d = alpha_hat - self.alpha_hat_h;
        let multiple = (d / TAU).round() * TAU;
        if (d - multiple).abs() <= self.tolerance {
            multiple
        } else {
            d
        }
    }

    /// The branch of lines 6, 9, 12 and the Δα (rad) a leave at this α̂
    /// would take, without changing the state.
    pub fn leave_delta(&self, alpha_hat: f64) -> (LeaveBranch, f64) {
        let d = self.snapped_difference(alpha_hat);
        if d > 0.0 {
            (LeaveBranch::Positive, d)
        } else if d == 0.0 {
            (LeaveBranch::Zero, TAU / self.k1)
        } else {
            (LeaveBranch::Negative, d)
        }
    }

    /// Lines 5–21, at a leave point, with the random `k2` ≥ 0 of line 16.
    /// Returns the new α.
    pub fn leave(&mut self, alpha_hat: f64, k2: f64) -> f64 {
        let (branch, delta) = self.leave_delta(alpha_hat);
        if branch != LeaveBranch::Negative {
            self.alpha_acc += delta;
        }
        if self.alpha_acc >= TAU - ACC_SLACK {
            self.alpha = self.alpha_max + delta + k2;
            self.alpha_acc = 0.0;
        } else {
            self.alpha = self.alpha_h + delta;
        }
        self.alpha_max = self.alpha_max.max(self.alpha);
        self.last_delta = delta;
        self.last_branch = Some(branch);
        self.alpha
    }

    /// α (rad).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// αh: α at the latest hit point (rad).
    pub fn alpha_h(&self) -> f64 {
        self.alpha_h
    }

    /// α̂h: α̂ at the latest hit point (rad).
    pub fn alpha_hat_h(&self) -> f64 {
        self.alpha_hat_h
    }

    /// αacc: the accumulated positive Δα since the latest jump (rad).
    pub fn alpha_acc(&self) -> f64 {
        self.alpha_acc
    }

    /// αmax: the largest α after any leave so far (rad).
    pub fn alpha_max(&self) -> f64 {
        self.alpha_max
    }

    /// Δα of the latest leave (rad), 0 before any.
    pub fn last_delta(&self) -> f64 {
        self.last_delta
    }

    /// The branch taken at the latest leave, `None` before any.
    pub fn last_branch(&self) -> Option<LeaveBranch> {
        self.last_branch
    }

    /// The rounding tolerance (rad).
    pub fn tolerance(&self) -> f64 {
        self.tolerance
    }

    /// Sets the rounding tolerance (rad, clamped to [0, π]; NaN counts
    /// as 0).
    pub fn set_tolerance(&mut self, tolerance: f64) {
        self.tolerance = if tolerance.is_nan() {
            0.0
        } else {
            tolerance.clamp(0.0, PI)
        };
    }
}

/// Which motion law is active (switch A of the paper's Fig. 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The normal law (4).
    Normal,
    /// The forced boundary-following law (9).
    BoundaryFollowing,
}

impl Mode {
    /// The telemetry code: 0 for [`Mode::Normal`], 1 for
    /// [`Mode::BoundaryFollowing`].
    pub fn code(self) -> f64 {
        match self {
            Mode::Normal => 0.0,
            Mode::BoundaryFollowing => 1.0,
        }
    }
}

/// Every detector after the latest step, for the browser's readouts.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Detectors {
    /// Potential U (1) (1/m²).
    pub u: f64,
    /// UL, the equipotential followed (Rule 3) (1/m²).
    pub ul: f64,
    /// γ: goal direction in F_R (rad, (−π, π]), as sensed.
    pub gamma: f64,
    /// φ: direction of f in F_R (rad), 0 when no obstacle is sensed.
    pub phi: f64,
    /// s(φ) (11), ±1, as used by α̂ and β: the chosen tangent's side on
    /// an obstacle segment (module docs).
    pub s_phi: f64,
    /// α̂ (10) (rad).
    pub alpha_hat: f64,
    /// α from Algorithm 1 (rad).
    pub alpha: f64,
    /// αub (13) (rad).
    pub alpha_ub: f64,
    /// β (16) (s).
    pub beta: f64,
    /// The active motion law.
    pub mode: Mode,
    /// Wg (6).
    pub wg: f64,
    /// Wt (7).
    pub wt: f64,
    /// Wf (8).
    pub wf: f64,
}

impl Default for Detectors {
    fn default() -> Self {
        Detectors {
            u: 0.0,
            ul: 0.0,
            gamma: 0.0,
            phi: 0.0,
            s_phi: 1.0,
            alpha_hat: 0.0,
            alpha: 0.0,
            alpha_ub: 0.0,
            beta: 0.0,
            mode: Mode::Normal,
            wg: 1.0,
            wt: 0.0,
            wf: 0.0,
        }
    }
}

/// Telemetry channel names of [`MuNav`], in order.
///
/// `s_phi` is the s that α̂ (10) and β (16) actually use: `sign(sin φ)` in
/// free space, the side of the chosen tangent on an obstacle segment (module
/// docs, "s(φ)").
pub const CHANNELS: [&str; 15] = [
    "U",
    "UL",
    "gamma",
    "phi",
    "s_phi",
    "alpha_hat",
    "alpha",
    "alpha_ub",
    "beta",
    "mode",
    "Wg",
    "Wt",
    "Wf",
    "hit",
    "leave",
];

/// The µNav controller (sections III–VI). Sees only the [`Percept`].
///
/// ```
/// use munav::control::munav::{MuNav, Params};
/// use munav::Controller;
/// let nav = MuNav::new(Params::default())?;
/// assert_eq!(nav.name(), "munav");
/// # Ok::<(), munav::ScenarioError>(())
/// ```
#[derive(Clone, Debug)]
pub struct MuNav {
    name: &'static str,
    params: Params,
    dt: f64,
    /// What depends only on the parameters and `dt`, computed once.
    fixed: Fixed,
    switching: bool,
    mode: Mode,
    tangent: Tangent,
    in_segment: bool,
    gamma_prev: Option<f64>,
    gamma_filtered: Option<f64>,
    alpha_hat: f64,
    alpha_ub: f64,
    beta: f64,
    segment_alpha_ub: f64,
    builder: AlphaBuilder,
    lost_time: f64,
    hit_now: bool,
    leave_now: bool,
    k2_draws: u64,
    last_k2: f64,
    ul_peak: f64,
    followed_since_hit: bool,
    /// Extension `switch_segments`: Rule 2 released boundary following
    /// while U > 0, and no leave point has come since.
    switched_to_goal: bool,
    /// Extension `heading_segments`: γ crossed 0 under the normal law after
    /// boundary following on this segment, with U > 0; α̂ and the segment's
    /// αub integral there. It is the segment's leave only if Rule 1 comes
    /// before U returns to 0 (module docs, "The release counted once, and
    /// the corridor shuttle").
    heading_crossing: Option<(f64, f64)>,
    /// Extension `keep_hand`: a Rule 1 switch catching a release with U > 0
    /// ended a zero segment where (5) reversed the side, and no other such
    /// switch, nor a leave at U = 0, has come since (module docs, "The
    /// corridor shuttle").
    shuttle_reversal: bool,
    /// Extension `brief_releases`: the steps of the normal law since the
    /// latest cond3 release, while U > 0 at each of them; `None` otherwise
    /// (the flag off, before the first, after U = 0, after a `near_goal`
    /// release, after a release with no range noise measured).
    brief_release: Option<u32>,
    /// Extension `keep_hand`: a Rule 1 switch catching a `near_goal`
    /// release reversed the side by (5), and no other such switch, nor a
    /// leave at U = 0, has come since (module docs, "The near-goal
    /// shuttle").
    caught_reversal: bool,
    /// Extension `keep_hand`: α, α̂ and the side (±1) at the latest Rule 1
    /// switch that caught a `near_goal` release (NaN before the first).
    caught_state: [f64; 3],
    /// Extension `keep_hand`: the sum of αub's increments (13) since that
    /// switch (a lap's worth, 2π, tells a cycle from a release caught again
    /// where it was).
    turned_since_caught: f64,
    last_reading: Option<Vector2<f64>>,
    held_time: f64,
    /// Time (s) since the hold of `hold_dropouts` ran out with still no
    /// reading, while the free disc is kept ([`BLIND_TIME`]); 0 otherwise.
    blind_time: f64,
    /// Extension `hold_dropouts`: the disc the last real reading proved
    /// free (its centre in the current F_R, carried by the robot's
    /// commands, and its radius, m), made at the first held step.
    free_disc: Option<(Vector2<f64>, f64)>,
    /// The robot's body radius (m), for the free disc ([`MuNav::with_body_radius`]).
    body_radius: f64,
    /// The sensor's range (m), for [`crate::control::within_sensed_disc`]
    /// ([`MuNav::with_sensor_range`]).
    sensor_range: f64,
    /// The robot's speed limit (m/s), for the same
    /// ([`MuNav::with_speed_limit`]).
    speed_limit: f64,
    /// The robot's own last command as the change of F_R it made, for
    /// [`MuNav::turned`] and [`MuNav::carried`] (computed once per step).
    frame: FrameChange,
    /// Whether an extension carries an estimate into the next frame
    /// (`hold_dropouts`, `smooth_range`, `smooth_bearing`, `near_goal`,
    /// `narrow_gaps`).
    carries_frame: bool,
    /// Extension `smooth_bearing`: the filtered γ (rad) and its unit
    /// vector g (F_R).
    goal_smooth: Option<(f64, Vector2<f64>)>,
    r_smooth: Option<Vector2<f64>>,
    /// Extension `smooth_range`: the mean square of the range filter's
    /// innovations (m²), its estimate of the range noise's variance.
    range_noise_var: f64,
    /// Extension `smooth_range`: the previous step's innovation (m), while
    /// the filter runs.
    range_innovation: Option<f64>,
    /// Extension `near_goal`: the anchor of the parallax baseline (its
    /// position and the goal bearing sensed there, both carried into the
    /// current F_R by the robot's commands).
    parallax_anchor: Option<(Vector2<f64>, Vector2<f64>)>,
    /// Extension `near_goal`: the last two triangulations of the goal's
    /// distance (m; infinite when unknown or far), the latest first. Both
    /// must agree: the larger is what Rule 2 compares with the release
    /// distance, the smaller what restores it.
    triangulations: [f64; 2],
    /// Extension `near_goal`: the share of the full release distance
    /// ([`MuNav::near_goal_range`]) that releases, 1 at first, halved after
    /// each release Rule 1 caught again, 1 again when the goal is far.
    near_goal_share: f64,
    /// Extension `near_goal`: the distance (m) commanded in the normal law
    /// since the start, the latest Rule 2 release or the latest Rule 1
    /// switch other than a `brief_releases` catch, whichever is latest. A
    /// catch and a lost obstacle's return to the normal law restart
    /// nothing, so after a catch and then such a return it counts the
    /// caught release's steps too.
    free_run: f64,
    /// Extension `near_goal`: [`MuNav::free_run`] as the latest Rule 1
    /// switch other than a `brief_releases` catch found it (0 before the
    /// first): the normal-law stretch that switch ended.
    open_run: f64,
    /// Extension `near_goal`: the current normal-law episode began with a
    /// release that cond3 alone would not have made.
    near_goal_release: bool,
    /// Extension `keep_hand`: the side of the tangent is kept from now on.
    hand_kept: bool,
    /// Extension `keep_hand`: α when the side was kept, or last reversed.
    hand_kept_alpha: f64,
    /// Extension `keep_hand`: how much further α must grow before the kept
    /// side is reversed (doubled at each reversal).
    hand_kept_span: f64,
    /// Extension `keep_hand`: α̂ when the side was kept, or last reversed.
    hand_kept_alpha_hat: f64,
    /// Extension `keep_hand`: the α from which the side is kept
    /// ([`KEEP_HAND_ALPHA`]; four loops more than α when a kept side was
    /// given up for winding the robot the negative way).
    hand_keep_from: f64,
    /// Extension `keep_hand`: α̂ at the latest Rule 1 switch that restarted
    /// αub (13), the start of the current episode of boundary following.
    episode_alpha_hat: f64,
    /// Extension `keep_hand`: the kept side's cond3 releases are spaced
    /// (the side was kept from [`KEEP_HAND_ALPHA`] on, not after a
    /// corridor shuttle, and has not been reversed since;
    /// [`MuNav::kept_release_allowed`]).
    releases_spaced: bool,
    /// Extension `keep_hand`: while the releases are spaced, the αub (13)
    /// a cond3 release needs besides α ≤ αub: α when the side was kept,
    /// twice the αub of each later release, α again after a release that
    /// ended a negative lap.
    release_reach: f64,
    /// The repulsive direction f of the latest step (F_R), for φ.
    f: Vector2<f64>,
    /// Extension `narrow_gaps`: the nearest point jumped to the far side
    /// at the latest step.
    gap_jumped: bool,
    /// The latest α given to F (Rule 3) and F(α), while α is unchanged.
    alpha_gain: Option<(f64, f64)>,
    /// The latest step's U, UL, γ, s, α and weights, for [`MuNav::detectors`]
    /// (the other detectors are the controller's own state).
    latest: Latest,
}

/// The per-step constants of a controller: functions of its parameters and
/// time step alone, computed when those are set (the same operations on
/// the same numbers as at each step, so the same bits).
#[derive(Clone, Copy, Debug)]
struct Fixed {
    /// The low-pass filters' fraction per step, `dt/(T + dt)`, for γ
    /// (T = [`GAMMA_FILTER_TIME`]) and for the range (T = [`RANGE_FILTER_TIME`]).
    gamma_fraction: f64,
    range_fraction: f64,
    /// The same for the range noise's variance (T = [`RANGE_NOISE_TIME`]),
    /// and the process noise q = [`RANGE_MODEL_RATE`]·dt of the range
    /// filter's gain (m).
    noise_fraction: f64,
    range_model_step: f64,
    /// A noise variance σ̂² (m²) at or below which the range filter's
    /// Kalman gain is provably at its cap, `range_fraction` (see
    /// [`MuNav::range_gain`]).
    range_quiet_var: f64,
    /// Rule 3's `ratio = ULmax/UL0`.
    ul_ratio: f64,
    /// `1/ρmax` (1/m), as the potential (1) computes it.
    inv_rho_max: f64,
}

impl Fixed {
    fn of(params: &Params, dt: f64) -> Fixed {
        let range_fraction = dt / (RANGE_FILTER_TIME + dt);
        let range_model_step = RANGE_MODEL_RATE * dt;
        Fixed {
            gamma_fraction: dt / (GAMMA_FILTER_TIME + dt),
            range_fraction,
            noise_fraction: dt / (RANGE_NOISE_TIME + dt),
            range_model_step,
            range_quiet_var: range_quiet_var(range_model_step, range_fraction),
            ul_ratio: params.ul_max / params.ul0,
            inv_rho_max: 1.0 / params.rho_max,
        }
    }
}

/// What [`MuNav::detectors`] reports that the controller does not keep as
/// its state: the latest step's U, UL, γ, s, α and weights.
#[derive(Clone, Copy, Debug)]
struct Latest {
    u: f64,
    ul: f64,
    gamma: f64,
    s_phi: f64,
    /// α as Rule 3 and Rule 2 used it (a Rule 1 switch may end a segment
    /// after that).
    alpha: f64,
    w: Weights,
}

/// The change of F_R that the robot's own command v made (F_R's x axis is
/// the direction of motion): the new frame is the old one turned by the
/// angle of v and moved by v·dt, |v| capped at Vref. Its cosine, sine and
/// shift are computed once per command, and give the same bits as
/// computing them at each use. A command too small to move the robot
/// (≤ 1e-9 m/s, or not finite) leaves the frame as it was.
///
/// The turn is kept as the images of the old frame's axes in the new one,
/// `(cos, −sin)` and `(sin, cos)`, so that turning a vector is two
/// products of a stored pair and a sum, which the compiler packs two-wide
/// without shuffling the cosine and sine into place first (the same
/// products and sums as the rotation written out, so the same bits: see
/// [`FrameChange::turned`]).
#[derive(Clone, Copy, Debug)]
struct FrameChange {
    /// Whether the command moved the robot (otherwise the frame is kept).
    moved: bool,
    /// The old x axis in the new frame: `(cos, −sin)` of the angle of v
    /// (cos, sin = v/|v|).
    x_axis: Vector2<f64>,
    /// The old y axis in the new frame: `(sin, cos)`.
    y_axis: Vector2<f64>,
    /// v·dt with |v| capped at Vref (m, old F_R).
    shift: Vector2<f64>,
}

impl FrameChange {
    const NONE: FrameChange = FrameChange {
        moved: false,
        x_axis: Vector2::new(1.0, -0.0),
        y_axis: Vector2::new(0.0, 1.0),
        shift: Vector2::new(0.0, 0.0),
    };

    fn of(v: Vector2<f64>, speed: f64, v_ref: f64, dt: f64) -> FrameChange {
        if !(speed > 1e-9 && speed <= f64::MAX) {
            return FrameChange::NONE;
        }
        let (cos, sin) = (v.x / speed, v.y / speed);
        FrameChange {
            moved: true,
            x_axis: Vector2::new(cos, -sin),
            y_axis: Vector2::new(sin, cos),
            // `speed.min(v_ref)` for a finite speed (a NaN v_ref gives the
            // speed), as one comparison.
            shift: v * (if v_ref < speed { v_ref } else { speed } / speed * dt),
        }
    }

    /// A direction of the old frame in the new one (turned, not moved):
    /// `(c·r.x + s·r.y, −s·r.x + c·r.y)`, computed as
    /// `r.x·(c, −s) + r.y·(s, c)`: the same four products (negating `s`
    /// before or after the product is exact) and the same two sums.
    fn turned(&self, r: Vector2<f64>) -> Vector2<f64> {
        if !self.moved {
            return r;
        }
        self.x_axis * r.x + self.y_axis * r.y
    }

    /// A point of the old frame in the new one (moved and turned).
    fn carried(&self, r: Vector2<f64>) -> Vector2<f64> {
        if !self.moved {
            return r;
        }
        self.turned(r - self.shift)
    }
}

impl MuNav {
    /// A controller with these parameters, time step [`DEFAULT_TIME_STEP`]
    /// and switching (Rules 1–2) enabled.
    ///
    /// # Errors
    ///
    /// Those of [`Params::validate`].
    pub fn new(params: Params) -> Result<MuNav, ScenarioError> {
        params.validate()?;
        Ok(MuNav {
            name: "munav",
            params,
            dt: DEFAULT_TIME_STEP,
            fixed: Fixed::of(&params, DEFAULT_TIME_STEP),
            switching: true,
            mode: Mode::Normal,
            tangent: Tangent::Left,
            in_segment: false,
            gamma_prev: None,
            gamma_filtered: None,
            alpha_hat: 0.0,
            alpha_ub: 0.0,
            beta: 0.0,
            segment_alpha_ub: 0.0,
            builder: AlphaBuilder::new(params.k1),
            lost_time: 0.0,
            hit_now: false,
            leave_now: false,
            k2_draws: 0,
            last_k2: 0.0,
            ul_peak: params.ul0,
            followed_since_hit: false,
            switched_to_goal: false,
            heading_crossing: None,
            shuttle_reversal: false,
            brief_release: None,
            caught_reversal: false,
            caught_state: [f64::NAN; 3],
            turned_since_caught: 0.0,
            last_reading: None,
            held_time: 0.0,
            blind_time: 0.0,
            free_disc: None,
            body_radius: 0.0,
            sensor_range: f64::INFINITY,
            speed_limit: f64::INFINITY,
            frame: FrameChange::NONE,
            carries_frame: {
                let e = params.extensions;
                e.hold_dropouts
                    || e.smooth_range
                    || e.smooth_bearing
                    || e.near_goal
                    || e.narrow_gaps
            },
            goal_smooth: None,
            r_smooth: None,
            range_noise_var: 0.0,
            range_innovation: None,
            parallax_anchor: None,
            triangulations: [f64::INFINITY; 2],
            near_goal_share: 1.0,
            free_run: 0.0,
            open_run: 0.0,
            near_goal_release: false,
            hand_kept: false,
            hand_kept_alpha: 0.0,
            hand_kept_span: 2.0 * KEEP_HAND_ALPHA,
            hand_kept_alpha_hat: 0.0,
            hand_keep_from: KEEP_HAND_ALPHA,
            episode_alpha_hat: 0.0,
            releases_spaced: false,
            release_reach: 0.0,
            f: Vector2::zeros(),
            gap_jumped: false,
            alpha_gain: None,
            latest: Latest {
                u: 0.0,
                ul: params.ul0,
                gamma: 0.0,
                s_phi: 1.0,
                alpha: 0.0,
                w: Weights {
                    wg: 1.0,
                    wt: 0.0,
                    wf: 0.0,
                },
            },
        })
    }

    /// The paper's algorithm exactly (algorithm `munav-paper`): these
    /// parameters with every extension off ([`Extensions::NONE`]).
    ///
    /// # Errors
    ///
    /// Those of [`Params::validate`].
    ///
    /// ```
    /// use munav::control::munav::{Extensions, MuNav, Params};
    /// use munav::Controller;
    /// let nav = MuNav::paper(Params::default())?;
    /// assert_eq!(nav.name(), "munav-paper");
    /// assert_eq!(nav.params().extensions, Extensions::NONE);
    /// # Ok::<(), munav::ScenarioError>(())
    /// ```
    pub fn paper(params: Params) -> Result<MuNav, ScenarioError> {
        let mut nav = MuNav::new(Params {
            extensions: Extensions::NONE,
            ..params
        })?;
        nav.name = "munav-paper";
        Ok(nav)
    }

    /// Sets the time step (s) between calls to [`Controller::step`], used by
    /// the integrals (10), (13), (16); the simulation passes its `dt`.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::InvalidParameter`] (`dt`) when `dt` is not finite
    /// and > 0.
    pub fn with_time_step(mut self, dt: f64) -> Result<MuNav, ScenarioError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ScenarioError::InvalidParameter {
                field: "dt".to_string(),
                problem: format!("must be finite and > 0 (got {})", crate::error::Number(dt)),
            });
        }
        self.dt = dt;
        self.fixed = Fixed::of(&self.params, dt);
        Ok(self)
    }

    /// Sets the robot's body radius (m, ≥ 0; default 0), which extension
    /// `hold_dropouts` keeps inside the disc the last real reading proved
    /// free while it holds a reading; the simulation passes the robot's.
    /// A radius that is not finite and ≥ 0 is taken as 0.
    pub fn with_body_radius(mut self, radius: f64) -> MuNav {
        self.body_radius = if radius.is_finite() && radius >= 0.0 {
            radius
        } else {
            0.0
        };
        self
    }

    /// Sets the sensor's range (m, > 0; default ∞): with nothing sensed,
    /// no step is longer than the range less the body radius
    /// ([`crate::control::within_sensed_disc`], which every step goes
    /// through, in both variants); the simulation passes the scenario's.
    /// A range that is not finite and > 0 is taken as ∞.
    pub fn with_sensor_range(mut self, range: f64) -> MuNav {
        self.sensor_range = if range.is_finite() && range > 0.0 {
            range
        } else {
            f64::INFINITY
        };
        self
    }

    /// Sets the robot's speed limit (m/s, > 0; default ∞), which the
    /// simulation applies to every command: the step
    /// [`crate::control::within_sensed_disc`] measures is at most this
    /// speed times dt (a Vref above the limit does not shorten steps that
    /// fit); the simulation passes the robot's. A speed that is not finite
    /// and > 0 is taken as ∞.
    pub fn with_speed_limit(mut self, speed: f64) -> MuNav {
        self.speed_limit = if speed.is_finite() && speed > 0.0 {
            speed
        } else {
            f64::INFINITY
        };
        self
    }

    /// Enables or disables switch A (Rules 1–2). With switching disabled
    /// the robot always uses the normal law (4); the detectors are still
    /// computed and recorded, and Rule 3 still sets UL. Section III's law
    /// alone, which loops forever in the paper's Fig. 4(a), is
    /// `with_switching(false)` with `ul_max == ul0` (UL fixed). Not a
    /// [`Params`] field: it exists to demonstrate why the rules are needed.
    pub fn with_switching(mut self, enabled: bool) -> MuNav {
        self.switching = enabled;
        self
    }

    /// Whether switch A (Rules 1–2) is enabled.
    pub fn switching(&self) -> bool {
        self.switching
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The time step (s).
    pub fn time_step(&self) -> f64 {
        self.dt
    }

    /// Every detector after the latest step.
    pub fn detectors(&self) -> Detectors {
        let l = self.latest;
        Detectors {
            u: l.u,
            ul: l.ul,
            gamma: l.gamma,
            phi: direction_angle(self.f),
            s_phi: l.s_phi,
            alpha_hat: self.alpha_hat,
            alpha: l.alpha,
            alpha_ub: self.alpha_ub,
            beta: self.beta,
            mode: self.mode,
            wg: l.w.wg,
            wt: l.w.wt,
            wf: l.w.wf,
        }
    }

    /// Algorithm 1's state.
    pub fn alpha_builder(&self) -> &AlphaBuilder {
        &self.builder
    }

    /// The tangent chosen at the latest hit point (5).
    pub fn tangent(&self) -> Tangent {
        self.tangent
    }

    /// How many K2 values have been drawn (one per leave point).
    pub fn k2_draws(&self) -> u64 {
        self.k2_draws
    }

    /// The latest K2 drawn (rad), 0 before any.
    pub fn last_k2(&self) -> f64 {
        self.last_k2
    }

    /// The largest UL so far (1/m²).
    pub fn ul_peak(&self) -> f64 {
        self.ul_peak
    }

    /// The obstacle reading the laws use: the percept's, or, with
    /// `hold_dropouts`, the previous one when the percept has none although
    /// the obstacle was too close to leave the range in one step (a dropped
    /// reading: missing information, not U = 0), for at most [`HOLD_TIME`].
    fn reading(&mut self, sensed: Option<Vector2<f64>>, hold: bool) -> Option<Vector2<f64>> {
        if sensed.is_some() || !hold {
            self.held_time = 0.0;
            self.blind_time = 0.0;
            self.last_reading = sensed;
            self.free_disc = None;
            return sensed;
        }
        // The free disc is the last real reading's (centred where it was
        // taken), made at the first held step: a step with a reading does
        // not pay for it. With `smooth_range` its radius is at most that
        // step's filtered range: a reading that range noise put farther
        // than the filter's estimate would make the disc too large by the
        // noise (module docs, "A held reading's disc under range noise").
        let disc = self.free_disc.or_else(|| {
            let filtered = self
                .r_smooth
                .filter(|_| self.params.extensions.smooth_range)
                .map_or(f64::INFINITY, |r| r.norm());
            self.last_reading
                .map(|r| (Vector2::zeros(), r.norm().min(filtered)))
        });
        self.free_disc = disc.map(|(c, rho)| (self.carried(c), rho));
        // Within the range the sensor sees (a sensor shorter than ρmax
        // loses every obstacle below ρmax: that is no dropout).
        let limit = HOLD_RANGE_FRACTION * self.params.rho_max.min(self.sensor_range);
        match self.last_reading {
            Some(r) if r.norm() < limit && self.held_time + self.dt <= HOLD_TIME + 1e-9 => {
                self.held_time += self.dt;
                let moved = self.carried(r);
                self.last_reading = Some(moved);
                Some(moved)
            }
            // The hold ran out (or had: blind) with still no reading: the
            // disc stays in force for up to BLIND_TIME.
            _ if (self.held_time > 0.0 || self.blind_time > 0.0)
                && self.blind_time + self.dt <= BLIND_TIME + 1e-9 =>
            {
                self.held_time = 0.0;
                self.blind_time += self.dt;
                self.last_reading = None;
                None
            }
            _ => {
                self.held_time = 0.0;
                self.blind_time = 0.0;
                self.last_reading = None;
                self.free_disc = None;
                None
            }
        }
    }

    /// Extension `hold_dropouts`: while a reading is held, the command `v`
    /// (F_R, m/s) shortened so that the robot's body stays in the disc the
    /// last real reading showed free of obstacles: a held reading cannot
    /// show another obstacle point coming closer (a wall end ahead). A
    /// command whose whole move v·dt stays in the disc is kept (a speed cap
    /// applied after it only shortens the move along the same direction,
    /// which stays in the disc); otherwise the command capped at Vref is
    /// shortened to the disc's edge. The disc is as exact as the reading
    /// (range noise makes it uncertain by as much) and its centre is carried
    /// as [`MuNav::carried`] carries it (a robot that moves as commanded, up
    /// to Vref). No change when nothing is held.
    fn within_free_disc(&self, v: Vector2<f64>) -> Vector2<f64> {
        let active = self.held_time > 0.0 || self.blind_time > 0.0;
        let Some((centre, rho)) = self.free_disc.filter(|_| active) else {
            return v;
        };
        let allowed = rho - self.body_radius - HOLD_CLEARANCE;
        if (v * self.dt - centre).norm() <= allowed {
            return v;
        }
        let speed = v.norm();
        let capped = v * (speed.min(self.params.v_ref) / speed);
        let d = capped * self.dt;
        // The largest t in [0, 1] with |t·d − c| ≤ allowed (the set of such
        // t is an interval that contains 0 while the robot is in the disc).
        let (dd, dc, cc) = (d.norm_squared(), d.dot(&centre), centre.norm_squared());
        let disc = dc * dc - dd * (cc - allowed * allowed);
        let t = (dc + disc.sqrt()) / dd;
        if allowed <= 0.0 || disc < 0.0 || !t.is_finite() {
            return Vector2::zeros();
        }
        capped * t.clamp(0.0, 1.0)
    }

    /// A reading `r` of the previous step's F_R, carried into the current
    /// one by the robot's own last command v (extension `hold_dropouts`):
    /// F_R's x axis is the direction of motion, so the new frame is the old
    /// one turned by the angle of v and moved by v·dt (|v| capped at Vref).
    /// No sensor is read: it is the command the controller itself issued.
    /// A command too small to move the robot (≤ 1e-9 m/s) leaves the frame
    /// as it was.
    fn carried(&self, r: Vector2<f64>) -> Vector2<f64> {
        self.frame.carried(r)
    }

    /// Extension `smooth_bearing`: the goal bearing of the sensed `raw`
    /// (F_R, nonzero and finite; its length does not matter) low-pass
    /// filtered with time constant [`GAMMA_FILTER_TIME`] in a frame carried
    /// by the robot's own commands, as its angle γ (rad, in (−π, π]) and
    /// its unit vector g. The previous estimate is turned into the current
    /// F_R by the angle of the last command ([`MuNav::turned`]), then moved
    /// towards the sensed bearing by the filter's fraction of the (wrapped)
    /// difference. The frame's rotation is taken out exactly, so only the
    /// noise is filtered, not the robot's turns.
    ///
    /// The wrapped difference from the prediction to the sensed bearing,
    /// in (−π, π], is the arctangent of their cross and dot products (at
    /// any length of `raw`); g is the prediction turned by the filter's
    /// fraction of it, and γ the prediction's angle (the previous γ less
    /// the command's angle) plus that fraction: no arctangent of g itself.
    fn bearing_smoothed(&mut self, raw: Vector2<f64>) -> (f64, Vector2<f64>) {
        let Some((prev_gamma, prev)) = self.goal_smooth else {
            let estimate = (atan2(raw.y, raw.x), raw / raw.norm());
            self.goal_smooth = Some(estimate);
            return estimate;
        };
        let (predicted_gamma, from) = if self.frame.moved {
            // The command's angle: the atan2 of its sine and cosine.
            let turn = atan2(self.frame.y_axis.x, self.frame.x_axis.x);
            let p = self.turned(prev);
            (wrap_angle(prev_gamma - turn), p / p.norm())
        } else {
            (prev_gamma, prev)
        };
        let cross = from.x * raw.y - from.y * raw.x;
        let dot = from.x * raw.x + from.y * raw.y;
        let step = self.fixed.gamma_fraction * atan2(cross, dot);
        let (sin, cos) = math::sin_cos(step);
        let g = Vector2::new(cos * from.x - sin * from.y, sin * from.x + cos * from.y);
        let estimate = (wrap_angle(predicted_gamma + step), g);
        self.goal_smooth = Some(estimate);
        estimate
    }

    /// Extension `near_goal`: the full release distance (m),
    /// [`NEAR_GOAL_RANGES`]·ρmax, or the latest normal-law stretch that
    /// Rule 1 ended where that is longer and `smooth_range` measures no
    /// range noise (below the level at which it slows its filter): a free
    /// run that long showed open space of that size here (measured by the
    /// robot's own commands, as the parallax is), and a triangulation that
    /// far is only trusted without noise.
    fn near_goal_full(&self) -> f64 {
        let base = NEAR_GOAL_RANGES * self.params.rho_max;
        if self.open_run > base && self.range_noise_var <= self.fixed.range_quiet_var {
            self.open_run
        } else {
            base
        }
    }

    /// Extension `near_goal`: the current release distance (m).
    #[cfg(test)]
    fn near_goal_range(&self) -> f64 {
        self.near_goal_share * self.near_goal_full()
    }

    /// Extension `near_goal`: carries the parallax anchor into the current
    /// F_R and, once the robot has moved [`PARALLAX_BASELINE_RANGES`]·ρmax
    /// from it, triangulates the goal from the anchor's bearing and `g`
    /// (both unit, F_R) and restarts the baseline here.
    fn parallax(&mut self, g: Vector2<f64>) {
        let Some((a, ga)) = self.parallax_anchor else {
            self.parallax_anchor = Some((Vector2::zeros(), g));
            return;
        };
        let (a, ga) = (self.carried(a), self.turned(ga));
        if within_length(a, PARALLAX_BASELINE_RANGES * self.params.rho_max) {
            self.parallax_anchor = Some((a, ga));
            return;
        }
        // The goal P = D·g = a + D_a·g_a; crossing with g_a and with g
        // gives both distances.
        let cross = |u: Vector2<f64>, w: Vector2<f64>| u.x * w.y - u.y * w.x;
        let sine = cross(g, ga);
        let latest = if sine.abs() >= MIN_PARALLAX_SINE {
            let d = cross(a, ga) / sine;
            let d_anchor = cross(a, g) / sine;
            if d > 0.0 && d_anchor > 0.0 {
                d
            } else {
                f64::INFINITY
            }
        } else {
            f64::INFINITY
        };
        self.triangulations = [latest, self.triangulations[0]];
        self.parallax_anchor = Some((Vector2::zeros(), g));
    }

    /// A direction of the previous step's F_R in the current one: turned by
    /// the angle of the robot's own last command (no translation).
    fn turned(&self, r: Vector2<f64>) -> Vector2<f64> {
        self.frame.turned(r)
    }

    /// Records the command `v` (F_R, m/s) just issued as the change of
    /// frame the next step carries its estimates by; only where an
    /// extension carries one (the paper's algorithm carries nothing).
    fn set_command(&mut self, v: Vector2<f64>, speed: f64) {
        if self.carries_frame {
            self.frame = FrameChange::of(v, speed, self.params.v_ref, self.dt);
        }
    }

    /// Extension `smooth_range`: the range of the reading `r` (F_R, m, given
    /// with its length |r|) replaced by a first-order low-pass filter of the
    /// ranges (time
    /// constant [`RANGE_FILTER_TIME`]) whose previous value is carried into
    /// the current F_R by the robot's own last command ([`MuNav::carried`]):
    /// the filter predicts the range the robot's motion makes, and filters
    /// only the difference between that prediction and the reading. It is
    /// never more than [`RANGE_FILTER_MARGIN`] farther than the current
    /// reading (so neither the filter's lag nor a moving obstacle can hide
    /// an approaching obstacle by more than that), and restarts from the
    /// reading when the reading's direction is more than
    /// [`RANGE_FILTER_RESET_ANGLE`] away from the prediction (another
    /// obstacle point became the closest). No reading (or a degenerate
    /// one, whose |r| is returned) resets the filter. The reading's
    /// direction is kept: only its range is filtered.
    fn smoothed(&mut self, reading: Option<(Vector2<f64>, f64)>) -> Option<f64> {
        match reading {
            Some((r, rho)) if positive_finite(rho) => {
                let filtered = match self.r_smooth {
                    None => rho,
                    Some(prev) => {
                        let predicted = self.carried(prev);
                        let range = predicted.norm();
                        // The previous closest point, carried, seen along the
                        // reading's direction: its distance for a point
                        // obstacle, and the distance of a flat wall through
                        // it (where `range` is s²/2ρ too far after a step s
                        // along the wall).
                        let along = predicted.dot(&r) / rho;
                        if positive_finite(range) && along > 0.0 && within_reset_angle(r, predicted)
                        {
                            let (gain, slowed) = self.range_gain(rho - along);
                            let base = if slowed { along } else { range };
                            // `a.min(b)` as one comparison: neither is NaN
                            // (ρ and the base are positive and finite, and
                            // the gain is below its finite cap).
                            let (a, b) = (base + gain * (rho - base), rho + RANGE_FILTER_MARGIN);
                            if b < a { b } else { a }
                        } else {
                            self.range_innovation = None;
                            rho
                        }
                    }
                };
                // The filtered closest point, for the next step's prediction.
                self.r_smooth = Some(r * (filtered / rho));
                Some(filtered)
            }
            _ => {
                self.r_smooth = None;
                self.range_innovation = None;
                reading.map(|(_, rho)| rho)
            }
        }
    }

    /// Extension `smooth_range`: the gain of the range filter for this
    /// step, given the innovation `nu` (m: the reading less the filter's
    /// prediction along the reading's direction), and whether the noise
    /// slows the filter below its fastest setting. Half the mean square of
    /// the change of the innovation from step to step is tracked (time
    /// constant [`RANGE_NOISE_TIME`]) as the noise's variance σ̂²: for white
    /// noise it is σ², while a prediction error that changes smoothly (a
    /// corner rounded without noise) adds almost nothing, so noise-free runs
    /// keep the fastest setting. The gain is the
    /// steady-state Kalman gain of a range that the prediction misses by
    /// q = [`RANGE_MODEL_RATE`]·dt per step, measured with noise σ̂
    /// (`K = λ(√(λ² + 4) − λ)/2`, λ = q/σ̂), and never above the gain of a
    /// first-order filter of time constant [`RANGE_FILTER_TIME`]. Without
    /// noise the innovations are ≈ 0 and the gain is that filter's; with
    /// 0.02 m of noise it is ≈ 0.1 (a time constant of ≈ 0.45 s).
    fn range_gain(&mut self, nu: f64) -> (f64, bool) {
        if let Some(prev) = self.range_innovation.replace(nu) {
            // Half the square of the change of the innovation: the noise's
            // variance for white noise; ≈ 0 for a prediction error that
            // changes smoothly (a corner rounded without noise).
            let d = nu - prev;
            let b = self.fixed.noise_fraction;
            self.range_noise_var += b * (0.5 * d * d - self.range_noise_var);
        }
        let cap = self.fixed.range_fraction;
        // No noise worth slowing for (σ̂² ≤ 0 included): the gain below
        // would be at least the cap (a noise-free run's every step).
        if self.range_noise_var.is_nan() || self.range_noise_var <= self.fixed.range_quiet_var {
            return (cap, false);
        }
        let gain = kalman_gain(self.fixed.range_model_step, self.range_noise_var);
        if gain < cap {
            (gain, true)
        } else {
            (cap, false)
        }
    }

    /// `ul_gain(alpha, ratio).max(ul_gain(self.beta, ratio))` (Rule 3), to
    /// the last bit, with fewer exp: F is increasing, so where one argument
    /// provably gives the larger F only that F is computed, and F(α) is
    /// kept while α is unchanged (α changes only on obstacle segments and
    /// at leave points). One argument ξ gives an F at least the other's, η,
    /// when η ≤ 0 or is NaN (F(η) = 1 ≤ F(ξ)), when F(ξ) rounds
    /// `1 − exp(−ξ/ξs)` to 1 (ξ/ξs > 700: every F is at most that), and when
    /// −η/ξs exceeds −ξ/ξs by 10⁻⁶ or more: the exact exponentials then
    /// differ by a factor above 1 + 10⁻⁶, which [`math::exp`] (within 1 ulp
    /// of libm's, itself within 1 ulp) cannot reverse, and every other operation of F
    /// rounds monotonically (ratio ≥ 1, validated). Both are computed only
    /// within that margin of each other. The tests are made on ξ and η
    /// themselves, with the margins scaled by ξs and widened ([`F_SATURATED`],
    /// [`F_ORDER_MARGIN`]) past the rounding of the −ξ/ξs that F computes,
    /// so that they take no division.
    fn rule3_gain(&mut self, alpha: f64, ratio: f64) -> f64 {
        let beta = self.beta;
        let alpha_dominates = beta.is_nan()
            || beta <= 0.0
            || (alpha > 0.0 && (alpha > F_SATURATED || alpha - beta >= F_ORDER_MARGIN));
        if !alpha_dominates {
            // β > 0 here.
            let beta_dominates = alpha.is_nan()
                || alpha <= 0.0
                || beta > F_SATURATED
                || beta - alpha >= F_ORDER_MARGIN;
            if beta_dominates {
                return ul_gain(beta, ratio);
            }
        }
        let gain_alpha = match self.alpha_gain {
            Some((a, g)) if a.to_bits() == alpha.to_bits() => g,
            _ => {
                let g = ul_gain(alpha, ratio);
                self.alpha_gain = Some((alpha, g));
                g
            }
        };
        if alpha_dominates {
            gain_alpha.max(1.0)
        } else {
            gain_alpha.max(ul_gain(beta, ratio))
        }
    }

    /// A hit point (Algorithm 1 lines 1–2); also the start of a segment
    /// made by an extension.
    fn begin_segment(&mut self) {
        self.hit_now = true;
        self.segment_alpha_ub = 0.0;
        self.followed_since_hit = false;
        self.switched_to_goal = false;
        self.builder.hit(self.alpha_hat);
        self.builder.on_segment(self.alpha_hat);
    }

    /// A segment made by an extension that began at α̂ = `alpha_hat_h`
    /// (an earlier step of this segment) and is read now.
    fn begin_segment_at(&mut self, alpha_hat_h: f64) {
        self.begin_segment();
        self.builder.hit(alpha_hat_h);
        self.builder.on_segment(self.alpha_hat);
    }

    /// A leave point at α̂ = `alpha_hat` (Algorithm 1 lines 5–21, with the
    /// rounding tolerance `tolerance`), K2 drawn from `rng`.
    fn end_segment(&mut self, alpha_hat: f64, tolerance: f64, rng: &mut ChaCha8Rng) {
        self.leave_now = true;
        self.switched_to_goal = false;
        let saved = self.builder.tolerance();
        self.builder.set_tolerance(tolerance);
        let (_, delta) = self.builder.leave_delta(alpha_hat);
        let bound = (self.params.k_gain * (self.segment_alpha_ub - delta)).max(0.0);
        let k2 = rng.random::<f64>() * bound;
        self.k2_draws += 1;
        self.last_k2 = k2;
        self.builder.leave(alpha_hat, k2);
        self.builder.set_tolerance(saved);
    }

    /// The tangent choice (5) at a hit point or a Rule 1 switch; `caught`:
    /// the switch catches a `near_goal` release. With extension `keep_hand`
    /// the side is kept once α has reached [`KEEP_HAND_ALPHA`] (or four
    /// loops more than where a kept side was given up), except at a caught
    /// release, and a caught release does not reverse the side a second
    /// time in a row (module docs, "The near-goal shuttle"); a caught
    /// release that repeats the previous one (α, α̂, side) takes the other
    /// side (module docs, "The kept side's cycle"). A kept side is
    /// reversed when α has grown by its span, and given up when α̂ has
    /// fallen by half of it (module docs, "Large mazes: the kept side's
    /// negative laps").
    fn choose_hand(&mut self, f: Vector2<f64>, caught: bool) {
        if !self.params.extensions.keep_hand {
            self.tangent = choose_tangent(f);
            return;
        }
        if self.hand_kept && !caught {
            let alpha = self.builder.alpha();
            if self.hand_kept_alpha_hat - self.alpha_hat >= 0.5 * self.hand_kept_span {
                // The kept side has wound the robot the negative way, laps
                // that Algorithm 1 takes off α, so its span would not run
                // out: (5) again (below), until α has grown by four loops
                // more (module docs, "Large mazes: the kept side's negative
                // laps").
                self.hand_kept = false;
                self.hand_keep_from = alpha + KEEP_HAND_ALPHA;
            } else {
                // The side's span of α used up without the goal: the other
                // side, for twice as long (module docs, "The kept side's
                // cycle").
                if alpha >= self.hand_kept_alpha + self.hand_kept_span {
                    self.tangent = self.tangent.opposite();
                    // The kept side has not led to the goal: the paper's
                    // releases again (module docs, "Large mazes: releases
                    // spaced while the side is kept").
                    self.releases_spaced = false;
                    self.hand_kept_alpha = alpha;
                    self.hand_kept_alpha_hat = self.alpha_hat;
                    self.hand_kept_span *= 2.0;
                }
                return;
            }
        }
        if caught {
            let alpha = self.builder.alpha();
            let [a0, h0, s0] = self.caught_state;
            let repeats = (alpha - a0).abs() <= CATCH_REPEAT_TOLERANCE
                && (self.alpha_hat - h0).abs() <= CATCH_REPEAT_TOLERANCE
                && self.tangent.side_sign() == s0
                && self.turned_since_caught >= TAU;
            self.caught_state = [alpha, self.alpha_hat, self.tangent.side_sign()];
            self.turned_since_caught = 0.0;
            if repeats {
                // This catch repeats the previous one (α, α̂ and the side):
                // the side has brought the robot round the same cycle to
                // the same false alarm; the other side (module docs, "The
                // kept side's cycle").
                self.tangent = self.tangent.opposite();
                self.caught_reversal = false;
                self.releases_spaced = false;
                return;
            }
            let reverses = choose_tangent(f) != self.tangent;
            // The second reversal in a row would send the robot back along
            // the wall it has just followed out and back: keep the side.
            if std::mem::replace(&mut self.caught_reversal, reverses) && reverses {
                self.caught_reversal = false;
                return;
            }
        }
        self.tangent = choose_tangent(f);
        if !self.hand_kept && self.builder.alpha() >= self.hand_keep_from {
            self.keep_the_hand(true);
        }
    }

    /// Extension `keep_hand`: the side of the tangent is kept from now on
    /// (reversed once α has grown by 2·[`KEEP_HAND_ALPHA`], then by twice
    /// as much for each later reversal); `spaced`: its cond3 releases are
    /// spaced ([`MuNav::kept_release_allowed`]).
    fn keep_the_hand(&mut self, spaced: bool) {
        self.hand_kept_alpha_hat = self.alpha_hat;
        self.hand_kept = true;
        self.hand_kept_alpha = self.builder.alpha();
        self.hand_kept_span = 2.0 * KEEP_HAND_ALPHA;
        self.releases_spaced = spaced;
        self.release_reach = self.builder.alpha();
    }

    /// Whether the current episode of boundary following has wound α̂ the
    /// negative way by a lap ([`LAP_FALL`]): round an island, whose every
    /// lap is Algorithm 1's negative branch.
    fn episode_lapped(&self) -> bool {
        self.episode_alpha_hat - self.alpha_hat >= LAP_FALL
    }

    /// Extension `keep_hand`: whether cond3 (α ≤ αub, which the caller
    /// tests) may release the robot. A side kept from [`KEEP_HAND_ALPHA`]
    /// on makes the robot a wall follower, and in a perfect maze each of
    /// its releases is a jump to another point of the one boundary it
    /// follows, mostly across a corridor, where the kept side follows the
    /// facing wall backwards (a U-turn that winds α̂ by +π). So those
    /// releases are spaced geometrically: αub must also reach
    /// [`MuNav::release_reach`]. A negative lap in this episode or since
    /// the side was kept or reversed (round an island) is the sign that
    /// the boundary followed does not lead to the goal: there cond3 alone
    /// releases, as in the paper, and so it does once the side has been
    /// reversed (module docs, "Large mazes: releases spaced while the side
    /// is kept").
    fn kept_release_allowed(&self) -> bool {
        !self.hand_kept
            || !self.releases_spaced
            || self.episode_lapped()
            || self.hand_kept_alpha_hat - self.alpha_hat >= LAP_FALL
            || self.alpha_ub >= self.release_reach
    }

    /// The tangent choice (5) at a Rule 1 switch that catches a Rule 2
    /// release made with U > 0, after the segment it ends has been counted.
    /// With extension `keep_hand`, where that segment was a zero segment
    /// (Algorithm 1 line 10) and (5) reverses the side at the second such
    /// switch in a row on one obstacle segment, the robot has gone out and
    /// back along one boundary between two release points (one period of
    /// Theorem 9's case 2a loop): the side is kept from then on, as from
    /// [`KEEP_HAND_ALPHA`] (module docs, "The release counted once, and the
    /// corridor shuttle").
    fn choose_hand_after_release(&mut self, f: Vector2<f64>) {
        if !self.params.extensions.keep_hand || self.hand_kept {
            self.choose_hand(f, false);
            return;
        }
        let before = self.tangent;
        self.choose_hand(f, false);
        let zero = self.builder.last_branch() == Some(LeaveBranch::Zero);
        if zero && self.tangent != before {
            // The second reversal in a row ends one period of the shuttle
            // (out and back): the side is kept from the next switch on.
            if std::mem::take(&mut self.shuttle_reversal) {
                self.keep_the_hand(false);
            } else {
                self.shuttle_reversal = true;
            }
        } else {
            self.shuttle_reversal = false;
        }
    }

    /// One step of the detectors and the rules; returns the velocity in F_R
    /// (m/s). Separated from [`Controller::step`] only to name the pieces.
    fn update(
        &mut self,
        percept: &Percept,
        sensed: Option<(Vector2<f64>, f64)>,
        rng: &mut ChaCha8Rng,
    ) -> Vector2<f64> {
        // The flags are read where used (copying all eight is not free).
        let dt = self.dt;

        // Definition 1: g, r, ρ, U, f, t; Definition 6: γ, φ, s(φ).
        // g (unit, or zero for a degenerate bearing), γ, and sin γ (0 when
        // g is zero, where γ = 0).
        let raw = percept.goal_bearing;
        let n2 = raw.norm_squared();
        let (g, gamma, sin_gamma) = if !positive_finite(n2) {
            (Vector2::zeros(), 0.0, 0.0)
        } else if self.params.extensions.smooth_bearing {
            let (gamma, g) = self.bearing_smoothed(raw);
            (g, gamma, g.y)
        } else {
            let g = raw / n2.sqrt();
            (g, atan2(g.y, g.x), g.y / g.norm())
        };
        if self.params.extensions.near_goal && g != Vector2::zeros() {
            self.parallax(g);
        }
        // The reading r with its length |r|: the sensed one's (which
        // `reading` returns whenever there is one), computed once per step,
        // or a held reading's.
        let obstacle = self.reading(percept.obstacle, self.params.extensions.hold_dropouts);
        let measured = if sensed.is_some() {
            sensed
        } else {
            obstacle.map(|r| (r, r.norm()))
        };
        // ρ: |r|, or the range filter's estimate with `smooth_range`, which
        // keeps r's direction. f (`repulsive_direction` of r at range ρ)
        // and U (1).
        let rho = if self.params.extensions.smooth_range {
            self.smoothed(measured)
        } else {
            measured.map(|(_, norm)| norm)
        };
        let (f, u) = match (measured, rho) {
            (Some((r, norm)), Some(rho))
                if positive_finite(rho) && rho < self.params.rho_max && positive_finite(norm) =>
            {
                let u = potential_inverted(rho, self.params.rho_max, self.fixed.inv_rho_max);
                (-r / norm, u)
            }
            _ => (Vector2::zeros(), 0.0),
        };
        let sensed = f != Vector2::zeros();
        // The tangent choice (5), at a hit point (U > 0 after U = 0).
        if u > 0.0 && !self.in_segment {
            self.choose_hand(f, false);
        } else if self.params.extensions.narrow_gaps {
            // Extension `narrow_gaps`: the nearest point jumped to the far
            // side within the UL equipotential at this step and the one
            // before; the other side keeps the tangent's direction (module
            // docs, "Narrow gaps: the tangent kept through").
            let jumped =
                u > 0.0 && u >= self.latest.ul && self.turned(self.f).dot(&f) < NARROW_GAP_COS;
            if std::mem::replace(&mut self.gap_jumped, jumped) && jumped {
                self.tangent = self.tangent.opposite();
            }
        }
        let s = if u > 0.0 {
            self.tangent.side_sign()
        } else {
            side_sign(direction_angle(f))
        };

        // γ̇·dt: the wrapped difference of successive γ samples, for α̂ (10)
        // and β (16); the same from the low-pass-filtered γ for αub (13).
        let raw = self.gamma_prev.map(|prev| (prev, wrap_angle(gamma - prev)));
        let (d_gamma, d_gamma_filtered) = match (raw, self.gamma_filtered) {
            (Some((_, d)), Some(prev_filtered)) => {
                let a = self.fixed.gamma_fraction;
                let step = a * wrap_angle(gamma - prev_filtered);
                self.gamma_filtered = Some(wrap_angle(prev_filtered + step));
                (d, step)
            }
            _ => {
                self.gamma_filtered = Some(gamma);
                (0.0, 0.0)
            }
        };
        // The goal came straight ahead during this step (γ crossed 0, not
        // ±π): the robot is heading to the goal.
        let heads_to_goal =
            raw.is_some_and(|(prev, d)| (prev <= 0.0) != (gamma < 0.0) && d.abs() < FRAC_PI_2);
        self.gamma_prev = Some(gamma);
        if self.params.extensions.smooth_winding {
            self.alpha_hat += -d_gamma_filtered * s;
        } else {
            self.alpha_hat += -d_gamma * s;
        }
        let ub_increment = d_gamma_filtered.abs() + self.params.epsilon * dt;
        self.alpha_ub += ub_increment;
        self.turned_since_caught += ub_increment;
        self.beta += -sin_gamma * s * dt;

        // Hit and leave points; Algorithm 1; K2 drawn at each leave.
        self.hit_now = false;
        self.leave_now = false;
        if u > 0.0 {
            if !self.in_segment {
                self.in_segment = true;
                self.begin_segment();
            } else if self.params.extensions.heading_segments
                && self.mode == Mode::Normal
                && self.followed_since_hit
                && heads_to_goal
                && !self.near_goal_release
                && self.heading_crossing.is_none()
            {
                // Extension `heading_segments`: heading to the goal again
                // after boundary following, with U still > 0, ends the
                // segment and starts the next one, as a leave and a hit
                // would, if Rule 1 switches before U returns to 0;
                // otherwise the paper's leave at U = 0 is the segment's
                // only one (module docs, "The release counted once, and the
                // corridor shuttle").
                self.heading_crossing = Some((self.alpha_hat, self.segment_alpha_ub));
                self.followed_since_hit = false;
                self.segment_alpha_ub += ub_increment;
                self.builder.on_segment(self.alpha_hat);
            } else {
                self.segment_alpha_ub += ub_increment;
                self.builder.on_segment(self.alpha_hat);
            }
        } else if self.in_segment {
            self.in_segment = false;
            self.heading_crossing = None;
            self.shuttle_reversal = false;
            self.caught_reversal = false;
            self.end_segment(self.alpha_hat, self.builder.tolerance(), rng);
        }
        let alpha = self.builder.alpha();

        // Rule 3.
        let ul = self.params.ul0 * self.rule3_gain(alpha, self.fixed.ul_ratio);
        // `ul_peak.max(ul)` as one comparison: the peak starts at the
        // (finite, validated) UL0 and a NaN UL leaves it.
        if ul > self.ul_peak {
            self.ul_peak = ul;
        }

        if self.mode == Mode::Normal && self.params.extensions.near_goal && self.frame.moved {
            self.free_run += self.frame.shift.norm();
        }

        // Rules 1 and 2 (switch A).
        let fg = f.dot(&g);
        if self.switching {
            match self.mode {
                Mode::Normal => {
                    // Extension `brief_releases`: the steps since a cond3
                    // release, all with U > 0.
                    self.brief_release = self
                        .brief_release
                        .filter(|_| u > 0.0)
                        .map(|n| n.saturating_add(1));
                    let brief = self.brief_release.is_some_and(|n| n <= BRIEF_RELEASE_STEPS);
                    if fg < 0.0 && brief {
                        // Extension `brief_releases`: caught before it left
                        // the boundary's band, the release was f·g
                        // flickering about 0; the boundary following goes
                        // on, its αub and side as they were (module docs,
                        // "Brief releases").
                        self.brief_release = None;
                        self.switched_to_goal = false;
                        self.heading_crossing = None;
                        self.mode = Mode::BoundaryFollowing;
                        self.followed_since_hit = true;
                        self.lost_time = 0.0;
                    } else if fg < 0.0 {
                        self.brief_release = None;
                        let released_with_u =
                            self.switched_to_goal || self.heading_crossing.is_some();
                        if let Some((crossing, ub)) = self.heading_crossing.take() {
                            // Extension `heading_segments`: the crossing was
                            // the segment's leave, and the next segment's hit.
                            let since = self.segment_alpha_ub - ub;
                            self.segment_alpha_ub = ub;
                            self.end_segment(crossing, self.builder.tolerance(), rng);
                            self.begin_segment_at(crossing);
                            self.segment_alpha_ub = since;
                        }
                        if std::mem::take(&mut self.switched_to_goal) {
                            // Extension `switch_segments`: the segment that
                            // Rule 2's release began to end ends here, with
                            // the robot heading to the goal (Theorem 2's
                            // endpoint), and this Rule 1 switch starts the
                            // next one. α̂ is read here, not at the release:
                            // the normal law's winding between the two
                            // (rounding a corner with U > 0) is part of the
                            // segment (module docs, "The release's winding").
                            self.end_segment(self.alpha_hat, PI, rng);
                            self.begin_segment();
                        }
                        let caught = self.near_goal_release;
                        if caught {
                            // Extension `near_goal`: the goal was not in
                            // free sight after all.
                            self.near_goal_release = false;
                            self.near_goal_share *= 0.5;
                            self.triangulations = [f64::INFINITY; 2];
                        }
                        // (5) again: Rule 1 is the paper's "approaching an
                        // obstacle" (module docs, "Tangent choice").
                        if released_with_u && !caught {
                            self.choose_hand_after_release(f);
                        } else {
                            self.choose_hand(f, caught);
                        }
                        self.mode = Mode::BoundaryFollowing;
                        self.open_run = self.free_run;
                        self.free_run = 0.0;
                        self.followed_since_hit = true;
                        // A caught `near_goal` release does not restart
                        // (13): the boundary following it interrupted goes
                        // on, and so does its αub.
                        if !caught {
                            self.alpha_ub = 0.0;
                            self.episode_alpha_hat = self.alpha_hat;
                        }
                        self.lost_time = 0.0;
                    }
                }
                Mode::BoundaryFollowing => {
                    // Two triangulations in a row must agree that the goal
                    // is far, or that it is near.
                    let [latest, previous] = self.triangulations;
                    // `latest.min(previous)` as one comparison: each is a
                    // positive distance or ∞, never NaN.
                    let far = if previous < latest { previous } else { latest };
                    // `far.is_finite() && far > k`: far > k rules out −∞
                    // and NaN, far ≤ f64::MAX rules out +∞.
                    let full = self.near_goal_full();
                    if far > 2.0 * full && far <= f64::MAX {
                        // Extension `near_goal`: a new approach to the
                        // goal gets the whole release distance again.
                        self.near_goal_share = 1.0;
                    }
                    let near = self.params.extensions.near_goal
                        && latest.max(previous) < self.near_goal_share * full;
                    // cond3, with extension `keep_hand`'s spacing of a
                    // kept side's releases.
                    let cond3 = alpha <= self.alpha_ub && self.kept_release_allowed();
                    if fg > 0.0 && (cond3 || near) {
                        if cond3 && self.hand_kept && self.releases_spaced {
                            // The side's next release needs twice this αub,
                            // unless this one ends a negative lap.
                            self.release_reach = if self.episode_lapped() {
                                alpha
                            } else {
                                2.0 * self.alpha_ub
                            };
                        }
                        self.mode = Mode::Normal;
                        self.free_run = 0.0;
                        // Made by `near_goal` alone: cond3 (with the
                        // spacing) would not have released.
                        self.near_goal_release = !cond3;
                        // Extension `brief_releases`: counted only while
                        // `smooth_range` measures range noise above the
                        // level at which it slows its filter, so that a
                        // noise-free run's releases stay the paper's
                        // (among still obstacles: a moving one's jumps in
                        // range can read as noise).
                        self.brief_release = Some(0).filter(|_| {
                            self.params.extensions.brief_releases
                                && cond3
                                && u > 0.0
                                && self.range_noise_var > self.fixed.range_quiet_var
                        });
                        // A `near_goal` release ends no episode for
                        // `switch_segments`: if Rule 1 catches it, the
                        // boundary following it interrupted goes on.
                        if self.params.extensions.switch_segments
                            && u > 0.0
                            && !self.near_goal_release
                        {
                            self.switched_to_goal = true;
                        }
                    } else if sensed {
                        self.lost_time = 0.0;
                    } else {
                        self.lost_time += dt;
                        if self.lost_time >= LOST_TIME {
                            self.mode = Mode::Normal;
                        }
                    }
                }
            }
        }

        let t = self.tangent.vector(f);
        // Wf's exp and ln only where U > 0, which is where a law reads it.
        let w = Weights::of(u, ul, &self.params);
        let velocity = match self.mode {
            Mode::Normal => normal_law_weighted(g, t, f, w, self.params.v_ref),
            Mode::BoundaryFollowing if !sensed => Vector2::new(self.params.v_ref, 0.0),
            Mode::BoundaryFollowing => boundary_law_weighted(t, f, w, self.params.v_ref),
        };

        self.f = f;
        // φ (an atan2) and the detectors kept as state are read by
        // `detectors()` when something asks: a step that nothing records
        // does not pay for them.
        self.latest = Latest {
            u,
            ul,
            gamma,
            s_phi: s,
            alpha,
            w,
        };
        velocity
    }
}

impl Controller for MuNav {
    type Input = Percept;

    fn name(&self) -> &'static str {
        self.name
    }

    fn channels(&self) -> &'static [&'static str] {
        &CHANNELS
    }

    fn step(&mut self, input: &Percept, rng: &mut ChaCha8Rng) -> Decision {
        // The reading's range and the command's speed are each computed
        // once, for the filters, the disc and the frame change.
        let sensed = input.obstacle.map(|r| (r, r.norm()));
        let mut v = self.update(input, sensed, rng);
        v = self.within_free_disc(v);
        let speed = v.norm();
        let fitted = crate::control::within_sensed_disc_measured(
            v,
            speed,
            sensed,
            self.sensor_range,
            self.body_radius,
            self.speed_limit,
            self.dt,
        );
        // Both components finite (|c| ≤ f64::MAX fails for ±∞ and NaN).
        let (v, speed) = if !(fitted.x.abs() <= f64::MAX && fitted.y.abs() <= f64::MAX) {
            (Vector2::zeros(), 0.0)
        } else if fitted == v {
            (v, speed)
        } else {
            (fitted, fitted.norm())
        };
        self.set_command(v, speed);
        Decision::Move(v)
    }

    fn telemetry(&self, out: &mut [f64]) {
        let d = &self.detectors();
        let values = [
            d.u,
            d.ul,
            d.gamma,
            d.phi,
            d.s_phi,
            d.alpha_hat,
            d.alpha,
            d.alpha_ub,
            d.beta,
            d.mode.code(),
            d.wg,
            d.wt,
            d.wf,
            if self.hit_now { 1.0 } else { 0.0 },
            if self.leave_now { 1.0 } else { 0.0 },
        ];
        for (slot, value) in out.iter_mut().zip(values) {
            *slot = value;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The step's `atan2` is libm's within 1 ulp (and to the last bit
    /// where it does not take the quotient's arctangent), on random
    /// arguments of every quadrant and scale and on the edges (zeros of
    /// either sign, x = 1, subnormals, infinities, NaN, ratios about 2⁶⁰ and
    /// 2⁶⁴).
    #[test]
    fn atan2_is_libms_atan2_within_one_ulp() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        let edges = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::MIN_POSITIVE,
            5e-324,
            1e-300,
            1e300,
            f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            ATAN2_RATIO,
            ATAN2_RATIO * (1.0 + f64::EPSILON),
            ATAN2_RATIO * (1.0 - f64::EPSILON),
            ATAN2_RATIO * 16.0,
            1.0 / ATAN2_RATIO,
        ];
        let check = |y: f64, x: f64| {
            let (got, want) = (atan2(y, x), math::atan2(y, x));
            let quotient = x > 0.0 && y.abs() < x * ATAN2_RATIO && x * ATAN2_RATIO < f64::INFINITY;
            let close = got == want
                || (quotient
                    && got.signum() == want.signum()
                    && got.to_bits().abs_diff(want.to_bits()) <= 1);
            assert!(
                got.to_bits() == want.to_bits() || close || (got.is_nan() && want.is_nan()),
                "atan2({y:e}, {x:e}): {got:e} vs {want:e}"
            );
        };
        for &y in &edges {
            for &x in &edges {
                check(y, x);
                check(-y, x);
                check(y, -x);
            }
        }
        for _ in 0..200_000 {
            let scale = |rng: &mut ChaCha8Rng| {
                let e: i32 = rng.random_range(-80..80);
                rng.random_range(-1.0..1.0) * f64::from_bits(((1023 + e) as u64) << 52)
            };
            let (y, x) = (scale(&mut rng), scale(&mut rng));
            check(y, x);
            // Unit vectors, as the step's arguments are.
            let (s, c) = math::sin_cos(rng.random_range(-4.0..4.0));
            check(s, c);
        }
    }

    /// `FrameChange::turned` (two stored axes, two products and a sum) is
    /// the rotation by the command's angle written out, to the last bit,
    /// signed zeros included.
    #[test]
    fn frame_change_turns_as_the_rotation_written_out() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let pick = |rng: &mut ChaCha8Rng| match rng.random_range(0..8) {
            0 => 0.0,
            1 => -0.0,
            2 => 1.0,
            _ => rng.random_range(-5.0..5.0),
        };
        for _ in 0..20_000 {
            let v = Vector2::new(pick(&mut rng), pick(&mut rng));
            let r = Vector2::new(pick(&mut rng), pick(&mut rng));
            let frame = FrameChange::of(v, v.norm(), 0.5, 0.1);
            let speed = v.norm();
            let want = if speed > 1e-9 {
                let (c, s) = (v.x / speed, v.y / speed);
                Vector2::new(c * r.x + s * r.y, -s * r.x + c * r.y)
            } else {
                r
            };
            let got = frame.turned(r);
            assert_eq!(
                (got.x.to_bits(), got.y.to_bits()),
                (want.x.to_bits(), want.y.to_bits()),
                "v {v:?}, r {r:?}"
            );
        }
    }

    /// Extension `keep_hand`'s side: re-chosen by (5) below
    /// [`KEEP_HAND_ALPHA`], kept from the first choice at or above it
    /// (also after α falls back), chosen again (and kept) only where Rule 1
    /// catches a `near_goal` release; never kept by the paper's algorithm.
    #[test]
    fn keep_hand_keeps_the_side_from_eight_pi() -> Result<(), ScenarioError> {
        // (5) picks t1 (Left) for f_y ≥ 0 and t2 (Right) for f_y < 0.
        let (left, right) = (Vector2::new(0.0, 1.0), Vector2::new(0.0, -1.0));
        let mut nav = MuNav::new(Params::default())?;
        nav.choose_hand(right, false);
        assert_eq!(nav.tangent, Tangent::Right);
        nav.builder.alpha = KEEP_HAND_ALPHA - 1e-9;
        nav.choose_hand(left, false);
        assert_eq!(nav.tangent, Tangent::Left, "below 8π: re-chosen");
        nav.builder.alpha = KEEP_HAND_ALPHA;
        nav.choose_hand(right, false);
        assert_eq!(nav.tangent, Tangent::Right, "at 8π: chosen once more");
        nav.choose_hand(left, false);
        assert_eq!(nav.tangent, Tangent::Right, "then kept");
        nav.builder.alpha = 0.0;
        nav.choose_hand(left, false);
        assert_eq!(nav.tangent, Tangent::Right, "kept after α falls back");
        nav.choose_hand(left, true);
        assert_eq!(nav.tangent, Tangent::Left, "a caught release re-chooses");
        nav.choose_hand(right, false);
        assert_eq!(nav.tangent, Tangent::Left, "and keeps that");
        let mut paper = MuNav::paper(Params::default())?;
        paper.builder.alpha = 10.0 * KEEP_HAND_ALPHA;
        paper.choose_hand(right, false);
        paper.choose_hand(left, false);
        assert_eq!(paper.tangent, Tangent::Left, "munav-paper: (5) every time");
        Ok(())
    }

    /// Extension `keep_hand`: a Rule 1 switch that catches a `near_goal`
    /// release with the α, α̂ and side of the previous such catch (the kept
    /// side has brought the robot round the same cycle to the same false
    /// alarm: `maze cols=5 rows=13 … seed=105025`, world seed 105, index
    /// 25) takes the other side, and keeps it; where α̂ differs, (5) as
    /// before. The old code chose by (5) at every caught release.
    #[test]
    fn a_caught_release_repeating_the_last_takes_the_other_side() -> Result<(), ScenarioError> {
        // (5) picks t2 (Right) for f_y < 0.
        let right = Vector2::new(0.0, -1.0);
        let mut nav = MuNav::new(Params::default())?;
        nav.builder.alpha = KEEP_HAND_ALPHA;
        nav.choose_hand(right, false);
        assert_eq!(nav.tangent, Tangent::Right, "kept from 8π");
        nav.choose_hand(right, true);
        assert_eq!(nav.tangent, Tangent::Right, "the first caught release: (5)");
        nav.alpha_hat += 0.5;
        nav.turned_since_caught = TAU;
        nav.choose_hand(right, true);
        assert_eq!(nav.tangent, Tangent::Right, "α̂ differs: (5)");
        nav.alpha_hat += 0.5 * CATCH_REPEAT_TOLERANCE;
        nav.turned_since_caught = 0.5 * TAU;
        nav.choose_hand(right, true);
        assert_eq!(
            nav.tangent,
            Tangent::Right,
            "caught again where it was: (5)"
        );
        nav.turned_since_caught = TAU;
        nav.choose_hand(right, true);
        assert_eq!(
            nav.tangent,
            Tangent::Left,
            "the same catch after a lap: the other side"
        );
        nav.choose_hand(right, false);
        assert_eq!(nav.tangent, Tangent::Left, "and kept");
        let mut paper = MuNav::paper(Params::default())?;
        paper.builder.alpha = KEEP_HAND_ALPHA;
        for _ in 0..3 {
            paper.choose_hand(right, true);
        }
        assert_eq!(paper.tangent, Tangent::Right, "munav-paper: (5) every time");
        Ok(())
    }

    /// Extension `smooth_range`'s gain: the first-order filter's without
    /// noise (innovations 0), ≈ 0.1 (the Kalman gain for q = 0.002 m per
    /// step and σ = 0.02 m) once it has measured 0.02 m of noise.
    #[test]
    fn range_gain_follows_the_measured_noise() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?;
        let cap = nav.dt / (RANGE_FILTER_TIME + nav.dt);
        for _ in 0..100 {
            assert_eq!(nav.range_gain(0.0), (cap, false));
        }
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut gains = Vec::new();
        for k in 0..400 {
            let g = nav.range_gain(0.02 * math::standard_normal(&mut rng));
            if k >= 100 {
                assert!(g.1, "slowed at step {k}");
                gains.push(g.0);
            }
        }
        let mean = gains.iter().sum::<f64>() / gains.len() as f64;
        assert!(mean > 0.08 && mean < 0.12, "mean gain {mean}");
        Ok(())
    }

    #[test]
    fn the_quiet_variance_bounds_the_capped_gain() {
        for dt in [1e-4, 0.01, 0.05, 0.1, 0.5, 2.0, 10.0, 1e3] {
            let (q, cap) = (RANGE_MODEL_RATE * dt, dt / (RANGE_FILTER_TIME + dt));
            let quiet = range_quiet_var(q, cap);
            if cap > 0.99 {
                assert_eq!(quiet, 0.0, "dt {dt}");
                continue;
            }
            // At and below the bound the formula gives at least the cap;
            // a little above it, less: the bound is within 10⁻⁵ of the
            // exact limit, not merely safe.
            for k in 0..200 {
                let var = quiet * (1.0 - k as f64 * 1e-3);
                if var > 0.0 {
                    assert!(kalman_gain(q, var) >= cap, "dt {dt}, var {var}");
                }
            }
            assert!(kalman_gain(q, quiet * (1.0 + 1e-5)) < cap, "dt {dt}");
        }
        assert_eq!(range_quiet_var(f64::NAN, 0.5), 0.0);
        assert_eq!(range_quiet_var(0.01, f64::NAN), 0.0);
    }

    #[test]
    fn reset_tangents_bracket_the_reset_angle() {
        let inside = math::atan(RESET_TAN_INSIDE);
        let outside = math::atan(RESET_TAN_OUTSIDE);
        assert!(inside < RANGE_FILTER_RESET_ANGLE - 1e-7, "{inside}");
        assert!(outside > RANGE_FILTER_RESET_ANGLE + 1e-7, "{outside}");
        assert!(outside - inside < 1e-3);
    }

    #[test]
    fn within_length_is_the_norm_comparison() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let specials = [0.0, -0.0, 1e-300, 1e300, f64::INFINITY, f64::NAN, 0.5, 1.0];
        for i in 0..200_000 {
            let v = if i % 10 == 0 {
                Vector2::new(specials[i % 8], specials[(i / 8) % 8])
            } else {
                Vector2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0))
            };
            // Limits near |v| (within a few ulps and within 1e-9), and far.
            let n = v.norm();
            let limit = match i % 5 {
                0 => n,
                1 => n * (1.0 + rng.random_range(-4e-16..4e-16)),
                2 => n * (1.0 + rng.random_range(-2e-9..2e-9)),
                3 => rng.random_range(-1.0..3.0),
                _ => specials[i % 8],
            };
            assert_eq!(within_length(v, limit), v.norm() < limit, "{v:?} {limit}");
        }
    }

    #[test]
    fn the_filtered_bearing_is_a_unit_vector_at_its_angle() -> Result<(), ScenarioError> {
        // γ is carried as the prediction's angle plus the filter's step,
        // g as the prediction turned by that step: over a long run of
        // turning commands and noisy bearings they stay each other's.
        let mut nav = MuNav::new(Params::default())?;
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for k in 0..100_000 {
            let a = rng.random_range(-PI..PI);
            let raw = Vector2::new(math::cos(a), math::sin(a)) * rng.random_range(0.1..10.0);
            let (gamma, g) = nav.bearing_smoothed(raw);
            assert!(
                (g.norm() - 1.0).abs() < 1e-13,
                "step {k}: |g| = {}",
                g.norm()
            );
            let off = wrap_angle(gamma - atan2(g.y, g.x)).abs();
            assert!(off < 1e-10, "step {k}: γ {gamma} is {off} from g's angle");
            assert!(gamma > -PI && gamma <= PI, "step {k}: γ {gamma}");
            let v = Vector2::new(rng.random_range(0.0..0.5), rng.random_range(-0.5..0.5));
            nav.set_command(v, v.norm());
        }
        Ok(())
    }

    #[test]
    fn within_reset_angle_is_the_atan2_comparison() {
        let exact = |r: Vector2<f64>, p: Vector2<f64>| {
            wrap_angle(atan2(r.y, r.x) - atan2(p.y, p.x)).abs() <= RANGE_FILTER_RESET_ANGLE
        };
        let mut rng = ChaCha8Rng::seed_from_u64(16);
        let mut boundary = 0;
        for i in 0..200_000 {
            let scale = [1e-120, 1e-7, 0.3, 1.0, 7.0, 1e120][i % 6];
            let from = rng.random_range(-PI..PI);
            // Half the turns within 10⁻⁵ rad of the limit, some exactly on it.
            let turn = match i % 4 {
                0 => rng.random_range(-PI..PI),
                1 => RANGE_FILTER_RESET_ANGLE,
                _ => {
                    let side = if rng.random::<bool>() { 1.0 } else { -1.0 };
                    side * (RANGE_FILTER_RESET_ANGLE + rng.random_range(-1e-5..1e-5))
                }
            };
            let (sf, cf) = math::sin_cos(from);
            let (st, ct) = math::sin_cos(from + turn);
            let p = Vector2::new(cf, sf) * (scale * rng.random_range(0.5..2.0));
            let r = Vector2::new(ct, st) * (scale * rng.random_range(0.5..2.0));
            let want = exact(r, p);
            assert_eq!(within_reset_angle(r, p), want, "{r:?} {p:?}");
            boundary += usize::from(want);
        }
        assert!(boundary > 50_000, "{boundary}");
    }

    #[test]
    fn rule3_gain_is_the_max_of_both_gains() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?;
        let ratio = nav.params.ul_max / nav.params.ul0;
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut alpha = 0.0;
        for i in 0..200_000 {
            // α changes now and then; β every call, often close to α.
            if i % 7 == 0 {
                alpha = match i % 5 {
                    0 => rng.random_range(-1.0..1.0),
                    1 => rng.random_range(0.0..20.0 * PI),
                    2 => rng.random_range(8000.0..9000.0),
                    3 => f64::NAN,
                    _ => 0.0,
                };
            }
            nav.beta = match i % 6 {
                0 => rng.random_range(-5.0..5.0),
                1 => alpha + rng.random_range(-2e-5..2e-5),
                2 => alpha * (1.0 + rng.random_range(-1e-9..1e-9)),
                3 => rng.random_range(0.0..9000.0),
                4 => f64::INFINITY,
                _ => alpha,
            };
            let want = ul_gain(alpha, ratio).max(ul_gain(nav.beta, ratio));
            let got = nav.rule3_gain(alpha, ratio);
            assert_eq!(got.to_bits(), want.to_bits(), "α {alpha} β {}", nav.beta);
        }
        Ok(())
    }

    #[test]
    fn wrap_angle_maps_into_half_open_interval() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert_eq!(wrap_angle(0.25), 0.25);
    }

    #[test]
    fn equipotential_distance_inverts_the_potential() {
        for ul in [1.0, 4.0, 16.0] {
            let rho = equipotential_distance(ul, 1.0);
            assert!((potential(rho, 1.0) - ul).abs() < 1e-9);
        }
        assert!((equipotential_distance(1.0, 1.0) - 0.5).abs() < 1e-12);
    }

    #[test]
    fn derivative_matches_finite_difference() {
        let h = 1e-6;
        let numeric = (potential(0.4 + h, 1.0) - potential(0.4 - h, 1.0)) / (2.0 * h);
        assert!((potential_derivative(0.4, 1.0) - numeric).abs() < 1e-4);
        assert_eq!(potential_derivative(1.2, 1.0), 0.0);
    }

    #[test]
    fn weights_follow_six_and_seven() {
        assert!((w_g(0.25, 1.0) - 0.75).abs() < 1e-12);
        assert!((w_t(0.25, 1.0) - 0.25).abs() < 1e-12);
        assert_eq!(w_g(2.0, 1.0), 0.0);
        assert_eq!(w_t(2.0, 1.0), 1.0);
    }

    #[test]
    fn wf_is_small_on_the_equipotential_and_large_inside_it() {
        let p = Params::default();
        for ul in [p.ul0, 4.0, p.ul_max] {
            assert!(w_f(ul, ul, p.lambda1, p.lambda2) < 0.4, "UL {ul}");
            assert!(w_f(3.0 * ul, ul, p.lambda1, p.lambda2) > 0.9, "UL {ul}");
            // The sigmoid's centre λ1·U = UL, where Wf = UL/(1 + UL): the
            // dead band [UL, UL/λ1] is at most 12 % of UL wide.
            let centre = ul / p.lambda1;
            assert!(centre <= 1.12 * ul, "UL {ul}");
            let wf = w_f(centre, ul, p.lambda1, p.lambda2);
            assert!((wf - ul / (1.0 + ul)).abs() < 1e-12, "UL {ul}");
        }
    }

    #[test]
    fn tangents_are_perpendicular_to_f() {
        let f = Vector2::new(0.6, 0.8);
        let (t1, t2) = tangents(f);
        assert!(t1.dot(&f).abs() < 1e-12 && t2.dot(&f).abs() < 1e-12);
        assert_eq!(t1, -t2);
        // Obstacle ahead-left: r = (1, 1), f = (−1, −1)/√2 → right tangent.
        assert_eq!(
            choose_tangent(Vector2::new(-1.0, -1.0).normalize()),
            Tangent::Right
        );
    }

    #[test]
    fn validate_names_the_field() {
        let cases = [
            (
                Params {
                    rho_max: 0.0,
                    ..Params::default()
                },
                "munav.rho_max",
            ),
            (
                Params {
                    ul0: 20.0,
                    ..Params::default()
                },
                "munav.ul0",
            ),
            (
                Params {
                    ul0: -1.0,
                    ..Params::default()
                },
                "munav.ul0",
            ),
            (
                Params {
                    k1: 1.0,
                    ..Params::default()
                },
                "munav.k1",
            ),
            (
                Params {
                    epsilon: -0.1,
                    ..Params::default()
                },
                "munav.epsilon",
            ),
            (
                Params {
                    k_gain: -0.1,
                    ..Params::default()
                },
                "munav.k_gain",
            ),
            (
                Params {
                    v_ref: 0.0,
                    ..Params::default()
                },
                "munav.v_ref",
            ),
            (
                Params {
                    lambda1: 0.0,
                    ..Params::default()
                },
                "munav.lambda1",
            ),
            (
                Params {
                    ul_max: f64::NAN,
                    ..Params::default()
                },
                "munav.ul_max",
            ),
            (
                Params {
                    lambda2: f64::INFINITY,
                    ..Params::default()
                },
                "munav.lambda2",
            ),
        ];
        for (params, field) in cases {
            let got = match params.validate() {
                Err(ScenarioError::InvalidParameter { field: got, .. }) => got,
                other => format!("{other:?}"),
            };
            assert_eq!(got, field);
            assert!(MuNav::new(params).is_err());
        }
    }

    #[test]
    fn a_held_reading_is_carried_into_the_new_frame() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params {
            extensions: Extensions {
                smooth_range: false,
                smooth_bearing: false,
                ..Extensions::ALL
            },
            ..Params::default()
        })?;
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        // An obstacle 0.3 m ahead-right, the goal to the left.
        let r = Vector2::new(0.2, -0.3);
        let first = Percept {
            goal_bearing: Vector2::new(0.0, 1.0),
            obstacle: Some(r),
        };
        let v = match nav.step(&first, &mut rng) {
            Decision::Move(v) => v,
            _ => Vector2::zeros(),
        };
        assert!(v.norm() > 0.1 && v.y.abs() > 0.1, "a turning command {v:?}");
        // The reading drops: the held one is r seen from the new frame,
        // whose x axis is v and whose origin moved by v·dt.
        let dropped = Percept {
            goal_bearing: Vector2::new(0.0, 1.0),
            obstacle: None,
        };
        nav.step(&dropped, &mut rng);
        let d = r - v * (v.norm().min(0.5) / v.norm() * DEFAULT_TIME_STEP);
        let theta = math::atan2(v.y, v.x);
        let expected = wrap_angle(math::atan2(-d.y, -d.x) - theta);
        let got = nav.detectors();
        assert!(
            (got.phi - expected).abs() < 1e-9,
            "φ {} vs {expected}",
            got.phi
        );
        assert!((got.u - potential(d.norm(), 1.0)).abs() < 1e-9);
        Ok(())
    }

    /// Extension `hold_dropouts`: a held reading moves the robot only
    /// within the disc the last real reading showed free. The wall 0.3 m to
    /// the right leaves a free disc of radius 0.3; with a 0.1 m body the
    /// centre may go 0.19 m from where the reading was taken, so the held
    /// steps run out of room after about eight steps of 0.025 m and the
    /// robot stops inside the disc (the hold timer is cleared before each
    /// step, so the hold outlasts [`HOLD_TIME`] and the limit binds).
    #[test]
    fn a_held_reading_keeps_the_robot_in_the_free_disc() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?.with_body_radius(0.1);
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        let real = Percept {
            goal_bearing: Vector2::new(1.0, 0.0),
            obstacle: Some(Vector2::new(0.0, -0.3)),
        };
        nav.step(&real, &mut rng);
        // The robot's own displacement since the real reading, in F_R
        // coordinates of that reading (its heading follows the command).
        let mut travelled = Vector2::zeros();
        let mut heading = 0.0;
        for _ in 0..12 {
            let held = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: None,
            };
            nav.held_time = 0.0;
            let Decision::Move(v) = nav.step(&held, &mut rng) else {
                continue;
            };
            let (c, s) = (math::cos(heading), math::sin(heading));
            let step = v * (v.norm().min(0.5) / v.norm().max(1e-12) * DEFAULT_TIME_STEP);
            travelled += Vector2::new(c * step.x - s * step.y, s * step.x + c * step.y);
            if v.norm() > 1e-9 {
                heading += math::atan2(v.y, v.x);
            }
            assert!(
                travelled.norm() <= 0.3 - 0.1 - HOLD_CLEARANCE + 1e-9,
                "{travelled:?} left the free disc"
            );
        }
        assert!(travelled.norm() > 0.15, "{travelled:?}: the robot did move");
        Ok(())
    }

    /// The free disc of a held reading under range noise: the last real
    /// reading (0.26 m) is 0.06 m farther than `smooth_range`'s estimate of
    /// that step (0.20 m), as a 2σ excursion of 0.03 m of noise puts it; the
    /// disc takes the estimate, so the robot may not move into the 0.06 m
    /// the noise added. With `smooth_range` off it is the reading's.
    #[test]
    fn a_held_readings_disc_is_no_larger_than_the_filtered_range() -> Result<(), ScenarioError> {
        for (smooth, radius) in [(true, 0.20), (false, 0.26)] {
            let params = Params {
                extensions: Extensions {
                    smooth_range: smooth,
                    ..Extensions::default()
                },
                ..Params::default()
            };
            let mut nav = MuNav::new(params)?.with_body_radius(0.1);
            nav.reading(Some(Vector2::new(0.0, -0.26)), true);
            nav.r_smooth = Some(Vector2::new(0.0, -0.20));
            assert_eq!(nav.reading(None, true), Some(Vector2::new(0.0, -0.26)));
            let disc = nav.free_disc.map(|(_, rho)| rho);
            assert_eq!(disc, Some(radius), "smooth_range {smooth}");
        }
        Ok(())
    }

    /// The free-disc guard on a command faster than Vref (boundary
    /// following can ask for up to √2·Vref): the move the simulation makes
    /// (the command capped at the robot's speed, here Vref) ends inside the
    /// disc, and a command that fits is left alone.
    #[test]
    fn the_free_disc_guard_caps_a_fast_command() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?.with_body_radius(0.1);
        nav.held_time = DEFAULT_TIME_STEP;
        // The last real reading 0.13 m away, taken 0.01 m behind the robot.
        nav.free_disc = Some((Vector2::new(-0.01, 0.0), 0.13));
        let fast = Vector2::new(2.0, 0.0);
        let v = nav.within_free_disc(fast);
        let moved = v * (v.norm().min(0.5) / v.norm() * DEFAULT_TIME_STEP);
        let allowed = 0.13 - 0.1 - HOLD_CLEARANCE;
        assert!(
            (moved - Vector2::new(-0.01, 0.0)).norm() <= allowed + 1e-12,
            "{v:?} moves {moved:?}"
        );
        assert!(v.norm() > 0.0 && v.norm() <= 0.5);
        let slow = Vector2::new(0.1, 0.0);
        assert_eq!(nav.within_free_disc(slow), slow);
        Ok(())
    }

    /// Extension `near_goal`'s triangulation: the robot drives straight
    /// along +x at Vref (its F_R is the world frame) past a goal at (3, 2);
    /// every 0.5 m it triangulates the true distance (the two bearings and
    /// the baseline are exact here), and keeps the one before it beside it
    /// (Rule 2 uses the larger of the two).
    #[test]
    fn parallax_finds_the_goal_distance_from_the_robots_own_motion() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?;
        nav.set_command(Vector2::new(0.5, 0.0), 0.5);
        let goal = Vector2::new(3.0, 2.0);
        let mut checked = 0;
        for k in 0..60_u32 {
            let position = Vector2::new(0.025 * f64::from(k), 0.0);
            let to_goal = goal - position;
            nav.parallax(to_goal / to_goal.norm());
            if k >= 40 && k % 20 == 0 {
                let truth = to_goal.norm();
                let before = (goal - Vector2::new(0.025 * f64::from(k - 20), 0.0)).norm();
                assert!(
                    (nav.triangulations[0] - truth).abs() < 1e-9 * truth,
                    "step {k}: estimate {} vs {truth}",
                    nav.triangulations[0]
                );
                assert!((nav.triangulations[1] - before).abs() < 1e-9 * before);
                checked += 1;
            }
        }
        assert_eq!(checked, 1);
        // Heading straight at the goal gives no parallax: the goal is far.
        let mut nav = MuNav::new(Params::default())?;
        nav.set_command(Vector2::new(0.5, 0.0), 0.5);
        for _ in 0..60 {
            nav.parallax(Vector2::new(1.0, 0.0));
        }
        assert_eq!(nav.triangulations, [f64::INFINITY; 2]);
        Ok(())
    }

    /// Extension `brief_releases`: a cond3 release that Rule 1 catches
    /// at the next step, the wall still within ρmax, while `smooth_range`
    /// measures range noise, is no release: αub goes on and the side is
    /// kept, where (5) would choose the other side and αub restart. Caught
    /// after U = 0 (the robot left the band), or with no range noise
    /// measured (a noise-free run), it is a release either way.
    #[test]
    fn a_release_caught_at_once_is_no_release() -> Result<(), ScenarioError> {
        for (on, leaves, noisy) in [
            (true, false, true),
            (false, false, true),
            (true, true, true),
            (true, false, false),
        ] {
            let params = Params {
                extensions: Extensions {
                    brief_releases: on,
                    ..Extensions::ALL
                },
                ..Params::default()
            };
            let mut nav = MuNav::new(params)?;
            // The range noise `smooth_range` measured: 0.01 m (σ̂² =
            // 10⁻⁴ m², above the level at which it slows its filter), or
            // none.
            nav.range_noise_var = if noisy { 1e-4 } else { 0.0 };
            assert!(nav.fixed.range_quiet_var < 1e-4);
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
            let goal_ahead = |obstacle| Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle,
            };
            nav.mode = Mode::BoundaryFollowing;
            nav.in_segment = true;
            nav.alpha_ub = 50.0;
            nav.tangent = Tangent::Right;
            // The wall behind: f·g > 0 and α ≤ αub, cond3 releases.
            nav.step(&goal_ahead(Some(Vector2::new(-0.3, 0.0))), &mut rng);
            assert_eq!(nav.mode, Mode::Normal, "{on} {leaves} {noisy}: released");
            if leaves {
                // No wall in range (after `hold_dropouts`' hold): U = 0.
                for _ in 0..100 {
                    nav.step(&goal_ahead(None), &mut rng);
                    if nav.latest.u == 0.0 {
                        break;
                    }
                }
                assert_eq!(nav.latest.u, 0.0, "left the band");
            }
            // A wall ahead, a little to the right: f·g < 0, and (5) would
            // take the left tangent t1.
            let ahead = Vector2::new(0.3, -0.05);
            nav.step(&goal_ahead(Some(ahead)), &mut rng);
            assert_eq!(
                nav.mode,
                Mode::BoundaryFollowing,
                "{on} {leaves} {noisy}: caught"
            );
            assert_eq!(choose_tangent(-ahead.normalize()), Tangent::Left);
            if on && !leaves && noisy {
                assert!(nav.alpha_ub > 50.0, "αub {} went on", nav.alpha_ub);
                assert_eq!(nav.tangent, Tangent::Right, "the side kept");
            } else {
                assert!(
                    nav.alpha_ub < 1.0,
                    "{on} {leaves} {noisy}: αub {} restarted",
                    nav.alpha_ub
                );
                assert_eq!(nav.tangent, Tangent::Left, "{on} {leaves} {noisy}: (5)");
            }
        }
        Ok(())
    }

    /// Extension `keep_hand`'s spacing with `near_goal` (7a905a2): a
    /// release that the spacing held back (α ≤ αub, but αub short of the
    /// release reach) and `near_goal` made is a near-goal release. The
    /// robot follows a kept side with the goal triangulated 0.5 m away; the
    /// obstacle behind it and the goal ahead (f·g > 0) release it. Rule 1
    /// then catches the release (the obstacle ahead, between robot and
    /// goal): the near-goal range halves and αub (13) goes on, where a
    /// cond3 release's catch would restart αub and leave the range. With the
    /// spacing off (the reach reached) the same release is cond3's.
    #[test]
    fn a_release_the_spacing_held_back_is_a_near_goal_release() -> Result<(), ScenarioError> {
        for spaced in [true, false] {
            // Without `brief_releases`, which would read the cond3 release
            // caught at the next step as no release.
            let mut nav = MuNav::new(Params {
                extensions: Extensions {
                    brief_releases: false,
                    ..Extensions::ALL
                },
                ..Params::default()
            })?;
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
            nav.mode = Mode::BoundaryFollowing;
            nav.keep_the_hand(true);
            nav.alpha_ub = 50.0;
            nav.release_reach = if spaced { 1e9 } else { 0.0 };
            nav.triangulations = [0.5, 0.5];
            let range = nav.near_goal_range();
            assert!(nav.builder.alpha() <= nav.alpha_ub && 0.5 < range);
            let behind = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: Some(Vector2::new(-0.3, 0.0)),
            };
            nav.step(&behind, &mut rng);
            assert_eq!(nav.mode, Mode::Normal, "spaced {spaced}: released");
            assert_eq!(nav.near_goal_release, spaced, "spaced {spaced}");
            let ahead = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: Some(Vector2::new(0.3, 0.0)),
            };
            nav.step(&ahead, &mut rng);
            assert_eq!(nav.mode, Mode::BoundaryFollowing, "spaced {spaced}: caught");
            if spaced {
                assert_eq!(nav.near_goal_range(), 0.5 * range);
                assert!(nav.alpha_ub > 50.0, "αub {} went on", nav.alpha_ub);
            } else {
                assert_eq!(nav.near_goal_range(), range);
                assert!(nav.alpha_ub < 1.0, "αub {} restarted", nav.alpha_ub);
            }
        }
        Ok(())
    }

    /// Extension `near_goal`'s release distance after a long free run: the
    /// robot drives 4 m in the normal law with nothing in range (ρmax = 1,
    /// so the base distance is 2 m), Rule 1 catches it at a wall, and in
    /// boundary following with α > αub (cond3 false) the goal is
    /// triangulated 3 m away on the open side (f·g > 0). With that free run
    /// behind it the robot releases (3 m < 4 m); a robot caught after a
    /// 1 m run keeps following (3 m > 2 m), as every robot did before.
    #[test]
    fn a_long_free_run_widens_the_near_goal_release() -> Result<(), ScenarioError> {
        for (run_steps, released) in [(160, true), (40, false)] {
            let mut nav = MuNav::new(Params::default())?;
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
            let open = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: None,
            };
            for _ in 0..run_steps {
                nav.step(&open, &mut rng);
            }
            assert_eq!(nav.mode, Mode::Normal);
            let ahead = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: Some(Vector2::new(0.3, 0.0)),
            };
            nav.step(&ahead, &mut rng);
            assert_eq!(
                nav.mode,
                Mode::BoundaryFollowing,
                "{run_steps} steps: caught"
            );
            let run = 0.025 * f64::from(run_steps);
            assert!(
                (nav.open_run - run).abs() < 1e-9,
                "open run {}",
                nav.open_run
            );
            // α > αub, and the goal 3 m away by two triangulations; the
            // next step makes no new one (its baseline starts there).
            nav.alpha_ub = -1.0;
            nav.triangulations = [3.0, 3.0];
            nav.parallax_anchor = None;
            // The boundary following turned the robot, which the percepts
            // here do not show: the goal filter starts again.
            nav.goal_smooth = None;
            let behind = Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: Some(Vector2::new(-0.3, 0.0)),
            };
            nav.step(&behind, &mut rng);
            let mode = if released {
                Mode::Normal
            } else {
                Mode::BoundaryFollowing
            };
            assert_eq!(nav.mode, mode, "{run_steps} steps");
            assert_eq!(nav.near_goal_release, released, "{run_steps} steps");
        }
        Ok(())
    }

    /// Extension `narrow_gaps`: the robot between two obstacle points on
    /// opposite sides, each inside the UL equipotential (0.19 m, U ≈ 18.2
    /// with UL0 = 15), whose nearest point jumps from one to the other at
    /// two steps in a row (a wall and a speckle of a SLAM map 0.38 m
    /// apart). At the second jump, with the flag, the tangent t goes the
    /// way the previous step's went (turned into the new F_R by the robot's
    /// command); without it the side stays and t turns round with f at
    /// every jump: the period-2 chatter that held generated office maps'
    /// runs for the whole budget (module docs, "Narrow gaps: the tangent
    /// kept through").
    #[test]
    fn a_nearest_point_jumping_across_keeps_the_tangent() -> Result<(), ScenarioError> {
        for on in [true, false] {
            let params = Params {
                ul0: 15.0,
                extensions: Extensions {
                    narrow_gaps: on,
                    ..Extensions::ALL
                },
                ..Params::default()
            };
            // Without Rules 1–2, whose switch to boundary following would
            // choose the side again by (5).
            let mut nav = MuNav::new(params)?.with_switching(false);
            let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
            let percept = |obstacle| Percept {
                goal_bearing: Vector2::new(1.0, 0.0),
                obstacle: Some(obstacle),
            };
            let mut point = Vector2::new(0.0, -0.19);
            nav.step(&percept(point), &mut rng);
            let mut along = Vec::new();
            for _ in 0..2 {
                // The previous tangent and point seen from the moved frame;
                // the point opposite that one at the same range.
                let before = nav.frame.turned(nav.tangent.vector(nav.f));
                let carried = nav.frame.carried(point);
                point = -carried * (0.19 / carried.norm());
                nav.step(&percept(point), &mut rng);
                assert!(nav.latest.u > nav.latest.ul, "inside UL: {}", nav.latest.u);
                along.push(nav.tangent.vector(nav.f).dot(&before));
            }
            // The first jump turns t round either way.
            assert!(along[0] < -0.9, "narrow_gaps {on}: first jump {along:?}");
            if on {
                assert!(along[1] > 0.9, "narrow_gaps on: t goes on ({along:?})");
            } else {
                assert!(
                    along[1] < -0.9,
                    "narrow_gaps off: t turns round ({along:?})"
                );
            }
        }
        Ok(())
    }

    #[test]
    fn telemetry_has_one_value_per_channel() -> Result<(), ScenarioError> {
        let mut nav = MuNav::new(Params::default())?;
        let mut rng = <ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        let percept = Percept {
            goal_bearing: Vector2::new(1.0, 0.0),
            obstacle: Some(Vector2::new(0.5, 0.0)),
        };
        nav.step(&percept, &mut rng);
        let mut out = vec![f64::NAN; nav.channels().len()];
        nav.telemetry(&mut out);
        assert!(out.iter().all(|v| v.is_finite()));
        assert_eq!(out[0], 1.0); // U at 0.5 m
        assert_eq!(out[9], 1.0); // obstacle between robot and goal: Rule 1
        assert_eq!(out[13], 1.0); // hit
        Ok(())
    }
}
