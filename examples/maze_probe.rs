//! One run of the success benchmark, probed: how much of a maze µNav has
//! visited as the run goes on, and where Rule 2 releases it and Rule 1
//! catches it (for diagnosing maze failures; `maze_sweep` finds them).
//!
//!     cargo build --release --example maze_probe
//!     target/release/examples/maze_probe S W ALGORITHM [NOISE] [events]
//!
//! `S` is the world seed and `W` the world's index, as in the first
//! column of `maze_sweep`'s `OUT.tsv`; the run gets the benchmark's budget
//! (50 × the shortest length, at most 2 000 000 steps) and scenario seed.
//! `NOISE` is an index into the success benchmark's noise levels (0, the
//! default, is noise-free; 3 = 10°, 0.03 m, 0.1). At every tenth of the
//! budget it prints the cells visited (squares of the maze's cell size;
//! 1 m for other worlds), α, α̂, the releases (switches to the normal law)
//! and catches (switches to boundary following) so far, how many catches
//! changed the side s(φ), and the distance to the goal; with `events`,
//! also one line per switch. At the end: the status, the share of steps in
//! boundary following, the closest approach to the goal and the step of
//! the last newly visited cell.

use munav::Algorithm;
use munav::analysis::experiments::Mode;
use munav::analysis::experiments::success::worlds_seeded;
use munav::scenario::import::budget_at_most;
use munav::sim::{Simulation, Status};

type Error = Box<dyn std::error::Error + Send + Sync>;

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().collect();
    let usage = "maze_probe S W ALGORITHM [NOISE] [events]";
    let (Some(s), Some(w), Some(algorithm)) = (args.get(1), args.get(2), args.get(3)) else {
        return Err(usage.into());
    };
    let world_seed: u64 = s.parse()?;
    let w: usize = w.parse()?;
    let algorithm = Algorithm::from_name(algorithm).ok_or("unknown algorithm")?;
    let noise: usize = match args.get(4) {
        Some(n) if n != "events" => n.parse()?,
        _ => 0,
    };
    let events = args.iter().skip(4).any(|a| a == "events");
    let worlds = worlds_seeded(Mode::Full, world_seed);
    let spec = worlds.get(w).ok_or("no such world")?;
    let mut sc = munav::scenario::presets::generate(spec.family, &spec.params)?;
    let shortest = munav::analysis::shortest::for_scenario(&sc)
        .ok_or("no path from start to goal")?
        .length;
    sc.max_steps = budget_at_most(shortest, &sc, 2_000_000);
    sc.seed = 1 + w as u64 + (world_seed << 20);
    let levels = [
        (0.0, 0.0, 0.0),
        (2.0, 0.01, 0.02),
        (5.0, 0.02, 0.05),
        (10.0, 0.03, 0.1),
    ];
    let &(bearing_deg, range, dropout) = levels.get(noise).ok_or("NOISE: 0–3")?;
    sc.sensor.bearing_noise = f64::to_radians(bearing_deg);
    sc.sensor.range_noise = range;
    sc.sensor.dropout = dropout;
    let param = |name: &str| spec.params.iter().find(|p| p.0 == name).map(|p| p.1);
    let cell = param("cell").unwrap_or(1.0);
    let (min, max) = sc
        .bounds
        .map_or(([0.0, 0.0], [100.0, 100.0]), |b| (b.min, b.max));
    let cols = ((max[0] - min[0]) / cell).ceil() as usize + 1;
    let rows = ((max[1] - min[1]) / cell).ceil() as usize + 1;
    let mut sim = Simulation::new(&sc, algorithm)?;
    sim.set_recording(false);
    let names = sim.channels();
    let channel = |n: &str| names.iter().position(|c| *c == n);
    let (mode_i, alpha_i, alpha_hat_i, alpha_ub_i, side_i) = (
        channel("mode"),
        channel("alpha"),
        channel("alpha_hat"),
        channel("alpha_ub"),
        channel("s_phi"),
    );
    let read = |t: &[f64], i: Option<usize>| i.and_then(|i| t.get(i).copied()).unwrap_or(f64::NAN);
    let goal = sim.goal();
    println!(
        "{} budget {} shortest {shortest:.1} m, start ({:.1}, {:.1}), goal ({:.1}, {:.1})",
        spec.label(),
        sc.max_steps,
        sim.position().x,
        sim.position().y,
        goal.x,
        goal.y
    );
    let mut visited = vec![false; cols * rows];
    let (mut cells, mut last_new) = (0usize, 0u64);
    let (mut releases, mut catches, mut side_changes, mut following) = (0u32, 0u32, 0u32, 0u64);
    let (mut mode, mut side) = (0.0, 1.0);
    let (mut closest, mut closest_step) = (f64::INFINITY, 0u64);
    let tenth = (sc.max_steps / 10).max(1);
    let mut step = 0u64;
    loop {
        let status = sim.step();
        step += 1;
        let p = sim.position();
        let cx = (((p.x - min[0]) / cell).max(0.0) as usize).min(cols - 1);
        let cy = (((p.y - min[1]) / cell).max(0.0) as usize).min(rows - 1);
        if let Some(v) = visited.get_mut(cy * cols + cx) {
            if !*v {
                *v = true;
                cells += 1;
                last_new = step;
            }
        }
        let d = (p - goal).norm();
        if d < closest {
            (closest, closest_step) = (d, step);
        }
        let t = sim.telemetry();
        let now = read(&t, mode_i);
        if now == 1.0 {
            following += 1;
        }
        if now != mode {
            if now == 0.0 {
                releases += 1;
            } else {
                catches += 1;
                let s = read(&t, side_i);
                if s != side {
                    side_changes += 1;
                }
                side = s;
            }
            if events {
                println!(
                    "{step:9} {} at ({:6.1}, {:6.1})  α {:7.2}  α̂ {:7.2}  αub {:7.2}  s {:+}  cells {cells}  goal {d:.1} m",
                    if now == 0.0 { "release" } else { "catch  " },
                    p.x,
                    p.y,
                    read(&t, alpha_i),
                    read(&t, alpha_hat_i),
                    read(&t, alpha_ub_i),
                    read(&t, side_i),
                );
            }
            mode = now;
        }
        if step % tenth == 0 {
            println!(
                "  {:3} %  cells {cells}  α {:7.2}  α̂ {:7.2}  releases {releases}  catches {catches} (side changed {side_changes})  goal {d:.1} m",
                step * 100 / sc.max_steps,
                read(&t, alpha_i),
                read(&t, alpha_hat_i),
            );
        }
        if status != Status::Running {
            break;
        }
    }
    let o = sim.outcome();
    println!(
        "{} after {} steps, path ÷ shortest {:.2}, boundary following {:.0} % of the steps, closest to the goal {closest:.2} m (step {closest_step}), last new cell at step {last_new}",
        o.status,
        o.steps,
        o.path_length / shortest,
        following as f64 * 100.0 / step as f64,
    );
    Ok(())
}
