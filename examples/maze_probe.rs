//! One run of the success benchmark, probed: how much of a maze µNav has
//! visited as the run goes on, and where Rule 2 releases it and Rule 1
//! catches it (for diagnosing maze failures; `maze_sweep` finds them).
//!
//!     cargo build --release --example maze_probe
//!     target/release/examples/maze_probe S W ALGORITHM [NOISE] [events] [svg=OUT.svg] [window=A:B]... [json=OUT.json]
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
//!
//! Options after `ALGORITHM` (any order; `NOISE` is the bare number):
//! - `svg=OUT.svg` draws the world at true scale with the robot's path,
//!   one colour per window (red, green, blue, orange, purple, teal, in
//!   turn), a release (switch to the normal law) as a magenta dot and a
//!   catch (switch to boundary following) as a cyan one, the start green
//!   and the goal red;
//! - `window=A:B` (repeatable) draws steps `A` to `B` only, in the next
//!   colour; without one the whole run is drawn as ten windows of a tenth
//!   of the budget each, so the colours cycle through the run;
//! - `json=OUT.json` writes the run's scenario (its seed, budget and
//!   noise included), for `munav run --trace` or the page.

use munav::Algorithm;
use munav::analysis::experiments::success::worlds_seeded;
use munav::analysis::experiments::{Mode, decimate, draw_world, world_box};
use munav::analysis::svg::{Anchor, Frame, Style, Svg};
use munav::scenario::import::budget_at_most;
use munav::sim::{Simulation, Status};

type Error = Box<dyn std::error::Error + Send + Sync>;

fn main() -> Result<(), Error> {
    let args: Vec<String> = std::env::args().collect();
    let usage =
        "maze_probe S W ALGORITHM [NOISE] [events] [svg=OUT.svg] [window=A:B]... [json=OUT.json]";
    let (Some(s), Some(w), Some(algorithm)) = (args.get(1), args.get(2), args.get(3)) else {
        return Err(usage.into());
    };
    let world_seed: u64 = s.parse()?;
    let w: usize = w.parse()?;
    let algorithm = Algorithm::from_name(algorithm).ok_or("unknown algorithm")?;
    let (mut noise, mut events) = (0usize, false);
    let (mut svg_out, mut json_out, mut windows) = (None, None, Vec::new());
    for a in args.iter().skip(4) {
        if a == "events" {
            events = true;
        } else if let Some(path) = a.strip_prefix("svg=") {
            svg_out = Some(path.to_string());
        } else if let Some(path) = a.strip_prefix("json=") {
            json_out = Some(path.to_string());
        } else if let Some(range) = a.strip_prefix("window=") {
            let (from, to) = range
                .split_once(':')
                .ok_or_else(|| format!("{a}: window=A:B, two step numbers"))?;
            let (from, to): (u64, u64) = (from.parse()?, to.parse()?);
            if from > to {
                return Err(format!("{a}: A must not exceed B").into());
            }
            windows.push((from, to));
        } else {
            noise = a
                .parse()
                .map_err(|_| format!("{a}: not a noise level, `events` or an option ({usage})"))?;
        }
    }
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
    if let Some(path) = &json_out {
        std::fs::write(path, serde_json::to_string(&sc)?).map_err(|e| format!("{path}: {e}"))?;
    }
    if windows.is_empty() {
        let tenth = (sc.max_steps / 10).max(1);
        windows = (0..10).map(|k| (k * tenth, (k + 1) * tenth)).collect();
    }
    // The path in each window, and the switches in any, for `svg=`.
    let mut drawn: Vec<Vec<[f64; 2]>> = vec![Vec::new(); windows.len()];
    let mut switches: Vec<([f64; 2], bool)> = Vec::new();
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
        if svg_out.is_some() {
            for (k, &(from, to)) in windows.iter().enumerate() {
                if (from..=to).contains(&step) {
                    drawn[k].push([p.x, p.y]);
                }
            }
            if now != mode
                && windows
                    .iter()
                    .any(|&(from, to)| (from..=to).contains(&step))
            {
                switches.push(([p.x, p.y], now == 0.0));
            }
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
    if let Some(path) = &svg_out {
        std::fs::write(path, drawing(&sc, &spec.label(), &drawn, &switches))
            .map_err(|e| format!("{path}: {e}"))?;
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

/// The world with the drawn windows of the path and the switches (see the
/// module docs, `svg=`).
fn drawing(
    sc: &munav::scenario::Scenario,
    title: &str,
    drawn: &[Vec<[f64; 2]>],
    switches: &[([f64; 2], bool)],
) -> String {
    const COLOURS: [&str; 6] = [
        "#d62728", "#2ca02c", "#1f77b4", "#ff7f0e", "#9467bd", "#17becf",
    ];
    let (min, max) = world_box(sc);
    // At most 30 px a metre and 1600 px on the longer side.
    let scale = (1600.0 / (max[0] - min[0]).max(max[1] - min[1]).max(1.0)).min(30.0);
    let (w, h) = ((max[0] - min[0]) * scale, (max[1] - min[1]) * scale);
    let mut svg = Svg::new(w + 20.0, h + 40.0);
    svg.text(10.0, 18.0, 13.0, Anchor::Start, "black", title);
    let f = Frame::fit(min, max, 10.0, 30.0, w, h);
    draw_world(&mut svg, &f, sc);
    for (k, path) in drawn.iter().enumerate() {
        let pts: Vec<(f64, f64)> = decimate(path, 20_000)
            .iter()
            .map(|p| f.map(p[0], p[1]))
            .collect();
        if pts.len() > 1 {
            svg.polyline(&pts, &Style::stroke(COLOURS[k % COLOURS.len()], 1.2));
        }
    }
    for (p, release) in switches {
        let (x, y) = f.map(p[0], p[1]);
        let colour = if *release { "#e377c2" } else { "#00bcd4" };
        svg.circle(x, y, 2.5, &Style::fill(colour));
    }
    let (sx, sy) = f.map(sc.start[0], sc.start[1]);
    svg.circle(sx, sy, 5.0, &Style::fill("#2ca02c"));
    let (gx, gy) = f.map(sc.goal[0], sc.goal[1]);
    svg.circle(gx, gy, 5.0, &Style::fill("#d62728"));
    svg.finish()
}
