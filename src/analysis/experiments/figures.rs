//! The figures: trajectory panels in the style of the paper's Figs. 13–21,
//! the charts, and the files `munav experiments` writes for them.

use super::*;

/// A recorded run for a figure: the trajectory (world frame, m) and outcome.
#[derive(Clone, Debug)]
pub struct Trace {
    /// Panel title.
    pub title: String,
    /// The algorithm that ran.
    pub algorithm: Algorithm,
    /// Robot centre positions (m), in order.
    pub path: Vec<[f64; 2]>,
    /// Simulated time of each recorded sample (s), aligned with `path` and
    /// the channel series.
    pub times: Vec<f64>,
    /// The run's outcome.
    pub record: RunRecord,
}

/// Runs `algorithm` on `scenario` with recording on and returns the trace
/// and, for each requested channel, its samples.
pub fn trace(
    scenario: &Scenario,
    algorithm: Algorithm,
    cap: u64,
    channels: &[&str],
) -> (Trace, Vec<Vec<f64>>) {
    let mut s = scenario.clone();
    s.max_steps = s.max_steps.min(cap);
    let max_steps = s.max_steps;
    let title = algorithm_title(algorithm).to_string();
    match Simulation::new(&s, algorithm) {
        Err(e) => (
            Trace {
                title,
                algorithm,
                path: Vec::new(),
                times: Vec::new(),
                record: RunRecord::error(e.to_string()),
            },
            vec![Vec::new(); channels.len()],
        ),
        Ok(mut sim) => {
            sim.set_recording(true);
            let o = sim.run(max_steps);
            let rec = sim.recorder();
            let path = rec
                .trajectory()
                .chunks_exact(2)
                .map(|p| [p[0], p[1]])
                .collect();
            let times = rec.steps().iter().map(|k| k * s.dt).collect();
            let series = channels
                .iter()
                .map(|c| {
                    rec.channel_by_name(c)
                        .map(<[f64]>::to_vec)
                        .unwrap_or_default()
                })
                .collect();
            (
                Trace {
                    title,
                    algorithm,
                    path,
                    times,
                    record: RunRecord::of(&o, RunTelemetry::default()),
                },
                series,
            )
        }
    }
}

pub(super) fn algorithm_title(a: Algorithm) -> &'static str {
    match a {
        Algorithm::MuNav => "µNav",
        Algorithm::MuNavPaper => "µNav (paper)",
        Algorithm::Bug2Left => "Bug2 left",
        Algorithm::Bug2Right => "Bug2 right",
        Algorithm::Apf => "APF",
        Algorithm::Bug1 => "Bug1",
        Algorithm::DistBug => "DistBug",
        Algorithm::TangentBug => "TangentBug",
        Algorithm::WallLeft => "wall follower left",
        Algorithm::WallRight => "wall follower right",
    }
}

/// World-frame box of a scenario: its bounds, or the box around start,
/// goal and obstacles, with a margin.
pub fn world_box(s: &Scenario) -> ([f64; 2], [f64; 2]) {
    if let Some(b) = &s.bounds {
        return (b.min, b.max);
    }
    let mut min = [s.start[0].min(s.goal[0]), s.start[1].min(s.goal[1])];
    let mut max = [s.start[0].max(s.goal[0]), s.start[1].max(s.goal[1])];
    let mut grow = |p: [f64; 2], r: f64| {
        min = [min[0].min(p[0] - r), min[1].min(p[1] - r)];
        max = [max[0].max(p[0] + r), max[1].max(p[1] + r)];
    };
    for o in &s.obstacles {
        let (lo, hi) = crate::world::motion::shape_box(o);
        grow(lo, 0.0);
        grow(hi, 0.0);
    }
    let m = 0.5;
    ([min[0] - m, min[1] - m], [max[0] + m, max[1] + m])
}

/// Draws a scenario's world at `t = 0` into `svg` through `f`: the arena's
/// outline and every obstacle at true scale (walls with their thickness,
/// grids as their merged rectangles), as the trajectory figures show it.
pub fn draw_world(svg: &mut Svg, f: &Frame, s: &Scenario) {
    let obstacle = Style::fill("#6b6b6b");
    if let Some(b) = &s.bounds {
        let (x0, y0) = f.map(b.min[0], b.max[1]);
        svg.rect(
            x0,
            y0,
            f.len(b.max[0] - b.min[0]),
            f.len(b.max[1] - b.min[1]),
            &Style::stroke("#333333", 2.0),
        );
    }
    for o in &s.obstacles {
        match o {
            Obstacle::Polygon { points } => {
                let pts: Vec<(f64, f64)> = points.iter().map(|p| f.map(p[0], p[1])).collect();
                svg.polygon(&pts, &obstacle);
            }
            Obstacle::Circle { center, radius } => {
                let (x, y) = f.map(center[0], center[1]);
                svg.circle(x, y, f.len(*radius), &obstacle);
            }
            Obstacle::Rect { min, max } => {
                let (x, y) = f.map(min[0], max[1]);
                svg.rect(
                    x,
                    y,
                    f.len(max[0] - min[0]),
                    f.len(max[1] - min[1]),
                    &obstacle,
                );
            }
            Obstacle::Wall { points, thickness } => {
                let pts: Vec<(f64, f64)> = points.iter().map(|p| f.map(p[0], p[1])).collect();
                if pts.len() == 1 {
                    if let Some((x, y)) = pts.first() {
                        svg.circle(*x, *y, f.len(thickness / 2.0), &obstacle);
                    }
                } else {
                    svg.polyline(&pts, &Style::stroke("#6b6b6b", f.len(*thickness)));
                }
            }
            Obstacle::Grid { .. } => {
                // One path of the grid's merged rectangles, not one element per cell.
                let rects: Vec<(f64, f64, f64, f64)> =
                    crate::world::occupancy::obstacle_geometry(o)
                        .rects
                        .iter()
                        .map(|[min, max]| {
                            let (x, y) = f.map(min[0], max[1]);
                            (x, y, f.len(max[0] - min[0]), f.len(max[1] - min[1]))
                        })
                        .collect();
                svg.rects(&rects, &obstacle);
            }
        }
    }
}

/// Keeps at most `max` points of a path (first and last always kept).
pub fn decimate(path: &[[f64; 2]], max: usize) -> Vec<[f64; 2]> {
    if path.len() <= max || max < 2 {
        return path.to_vec();
    }
    let stride = path.len().div_ceil(max - 1);
    let mut out: Vec<[f64; 2]> = path.iter().step_by(stride).copied().collect();
    if let Some(last) = path.last() {
        out.push(*last);
    }
    out
}

/// Trajectory colour of each algorithm in the figures.
pub(super) fn algorithm_colour(a: Algorithm) -> &'static str {
    match a {
        Algorithm::Bug2Left => "#1f77b4",
        Algorithm::Bug2Right => "#d62728",
        Algorithm::MuNav => "#2ca02c",
        Algorithm::MuNavPaper => "#8c564b",
        Algorithm::Apf => "#9467bd",
        Algorithm::Bug1 => "#ff7f0e",
        Algorithm::DistBug => "#17becf",
        Algorithm::TangentBug => "#e377c2",
        Algorithm::WallLeft => "#7f7f7f",
        Algorithm::WallRight => "#bcbd22",
    }
}

/// µNav, Bug2-left and Bug2-right run on family `family`'s default
/// scenario to the end of its budget, and the figure of their three paths
/// side by side: the README's picture (`examples/readme_figure.rs` writes
/// it, `tests/docs.rs` checks it is today's).
pub fn default_scenario_figure(family: &str) -> Result<(String, Vec<Trace>), crate::ScenarioError> {
    let scenario = crate::scenario::presets::default_scenario(family)?;
    let traces: Vec<Trace> = [Algorithm::MuNav, Algorithm::Bug2Left, Algorithm::Bug2Right]
        .iter()
        .map(|&a| trace(&scenario, a, scenario.max_steps, &[]).0)
        .collect();
    let panels: Vec<_> = traces.iter().map(|t| (&scenario, t)).collect();
    let title = format!("default '{family}' scenario (start: green dot, goal: red ring)");
    Ok((trajectory_figure(&title, &panels), traces))
}

/// Draws one panel per trace, side by side, each on the same world.
/// `scenes` gives the world per panel (usually the same scenario).
pub fn trajectory_figure(title: &str, panels: &[(&Scenario, &Trace)]) -> String {
    let panel_w = 320.0;
    // Panel height follows the first world's aspect ratio, within limits.
    let panel_h = panels.first().map_or(320.0, |(s, _)| {
        let (min, max) = world_box(s);
        let aspect = (max[1] - min[1]) / (max[0] - min[0]).max(1e-9);
        ((panel_w - 20.0) * aspect).clamp(160.0, 480.0)
    });
    let top = 46.0;
    let bottom = 40.0;
    let width = panel_w * panels.len().max(1) as f64;
    let mut svg = Svg::new(width, top + panel_h + bottom);
    svg.text(8.0, 18.0, 14.0, Anchor::Start, "black", title);
    for (i, (scenario, trace)) in panels.iter().enumerate() {
        let x0 = i as f64 * panel_w;
        let (min, max) = world_box(scenario);
        let f = Frame::fit(min, max, x0 + 10.0, top, panel_w - 20.0, panel_h);
        draw_world(&mut svg, &f, scenario);
        let pts: Vec<(f64, f64)> = decimate(&trace.path, 3000)
            .iter()
            .map(|p| f.map(p[0], p[1]))
            .collect();
        let colour = algorithm_colour(trace.algorithm);
        svg.polyline(&pts, &Style::stroke(colour, 1.6));
        let (sx, sy) = f.map(scenario.start[0], scenario.start[1]);
        svg.circle(sx, sy, 5.0, &Style::fill("#2ca02c"));
        let (gx, gy) = f.map(scenario.goal[0], scenario.goal[1]);
        svg.circle(gx, gy, 6.0, &Style::stroke("#d62728", 2.5));
        svg.circle(gx, gy, 2.0, &Style::fill("#d62728"));
        if let Some((ex, ey)) = pts.last() {
            svg.circle(
                *ex,
                *ey,
                f.len(scenario.robot.radius).max(2.0),
                &Style::stroke(colour, 1.5),
            );
        }
        svg.text(
            x0 + panel_w / 2.0,
            top - 8.0,
            13.0,
            Anchor::Middle,
            "black",
            &trace.title,
        );
        let r = &trace.record;
        let status: String = r.status.chars().take(48).collect();
        let lines = [
            format!("{status}, {} steps", r.steps),
            format!("path {:.1} m, {} contacts", r.path_length, r.contacts),
        ];
        for (k, line) in lines.iter().enumerate() {
            svg.text(
                x0 + panel_w / 2.0,
                top + panel_h + 16.0 + 14.0 * k as f64,
                11.0,
                Anchor::Middle,
                "#333333",
                line,
            );
        }
    }
    svg.finish()
}

/// The figure case of a row: the case whose Ω is closest to the row's
/// median (a representative case), or the middle of the sweep when no
/// case has an Ω.
pub(super) fn figure_case(row: &RowResult) -> Option<&Vec<(String, f64)>> {
    let by_median = row.stats.omega_median.and_then(|m| {
        row.cases
            .iter()
            .zip(&row.spec.cases)
            .filter_map(|(c, p)| Some(((case_omega(&c.steps())? - m).abs(), p)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, p)| p)
    });
    by_median.or_else(|| row.spec.cases.get(row.spec.cases.len() / 2))
}

pub(super) fn row_figures(
    rows: &[RowResult],
    mode: Mode,
    dir: &Path,
) -> Result<Vec<(String, String)>, String> {
    let jobs: Vec<(String, String, Scenario)> = rows
        .iter()
        .filter_map(|r| {
            let params = figure_case(r)?;
            let s = build_case(r.spec.family, params).ok()?;
            let title = format!(
                "{} — {}: {} (the case closest to the row's median Ω)",
                r.spec.family,
                r.spec.varied,
                label_of(params)
            );
            Some((r.spec.id.to_string(), title, s))
        })
        .collect();
    let rendered: Vec<(String, String, String)> = jobs
        .par_iter()
        .map(|(id, title, s)| {
            let traces: Vec<Trace> = COMPARED
                .iter()
                .map(|a| trace(s, *a, mode.max_steps(), &[]).0)
                .collect();
            let panels: Vec<(&Scenario, &Trace)> = traces.iter().map(|t| (s, t)).collect();
            (id.clone(), title.clone(), trajectory_figure(title, &panels))
        })
        .collect();
    let mut out = Vec::new();
    for (id, title, svg) in rendered {
        let name = format!("figures/{id}.svg");
        write_file(&dir.join(format!("{id}.svg")), &svg)?;
        out.push((name, title));
    }
    Ok(out)
}

pub(super) fn noise_figures(
    noise: &[NoiseResult],
    mode: Mode,
    dir: &Path,
) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    // Fig. 21 style: one scene, Bug2 without noise, both Bug2 hands and µNav
    // with the largest noise.
    if let (Some(quiet), Some(loud)) = (noise.first(), noise.last()) {
        // The scene and seed: the first case at the largest noise where a
        // Bug2 run fails (the paper's Fig. 21(c)), else where Bug2's mean
        // steps grew most over the noise-free run of the same case.
        let (scenes, seeds) = noise_scenes(mode);
        let growth = |k: usize| {
            let mean = |c: &CaseRecord| (c.bug2_left.steps + c.bug2_right.steps) as f64 / 2.0;
            match (loud.cases.get(k), quiet.cases.get(k)) {
                (Some(l), Some(q)) if mean(q) > 0.0 => mean(l) / mean(q),
                _ => 0.0,
            }
        };
        let k = loud
            .cases
            .iter()
            .position(|c| !c.bug2_left.reached || !c.bug2_right.reached)
            .or_else(|| {
                (0..loud.cases.len())
                    .filter(|&k| loud.cases.get(k).is_some_and(|c| c.munav.reached))
                    .max_by(|&a, &b| growth(a).total_cmp(&growth(b)))
            })
            .unwrap_or(0);
        let per_scene = seeds.len().max(1);
        let scene = scenes.get(k / per_scene).copied().unwrap_or("blocks");
        let seed = seeds.get(k % per_scene).copied().unwrap_or(1);
        if let Ok(base) = build_case(scene, &[]) {
            let s0 = with_noise(base.clone(), quiet.level, seed);
            let s1 = with_noise(base, loud.level, seed);
            let mut t = [
                trace(&s0, Algorithm::Bug2Left, mode.max_steps(), &[]).0,
                trace(&s1, Algorithm::Bug2Left, mode.max_steps(), &[]).0,
                trace(&s1, Algorithm::Bug2Right, mode.max_steps(), &[]).0,
                trace(&s1, Algorithm::MuNav, mode.max_steps(), &[]).0,
            ];
            let loud_name = loud.varied();
            if let Some(x) = t.get_mut(0) {
                x.title = "Bug2 left, no noise".to_string();
            }
            for x in t.iter_mut().skip(1) {
                x.title = format!("{}, noisy", x.title);
            }
            let title = format!("sensing noise — {scene}, {loud_name}, seed {seed}");
            let panels: Vec<(&Scenario, &Trace)> =
                vec![(&s0, &t[0]), (&s1, &t[1]), (&s1, &t[2]), (&s1, &t[3])];
            write_file(&dir.join("noise.svg"), &trajectory_figure(&title, &panels))?;
            out.push(("figures/noise.svg".to_string(), title));
        }
    }
    let x: Vec<f64> = noise.iter().map(|n| n.level.bearing.to_degrees()).collect();
    let omega: Vec<f64> = noise
        .iter()
        .map(|n| n.stats.omega.unwrap_or(f64::NAN))
        .collect();
    let omega_median: Vec<f64> = noise
        .iter()
        .map(|n| n.stats.omega_median.unwrap_or(f64::NAN))
        .collect();
    let ms: Vec<f64> = noise.iter().map(|n| n.stats.munav_success).collect();
    let bs: Vec<f64> = noise.iter().map(|n| n.stats.bug2_success).collect();
    let charts = [
        Chart {
            title: "Ω = ω_µNav / ω_Bug2 against noise",
            x_label: "bearing noise σ (°); range noise grows with it",
            y_label: "Ω",
            x: &x,
            series: vec![
                ("mean Ω", &omega, "#1f77b4", ""),
                ("median Ω", &omega_median, "#1f77b4", "5 3"),
            ],
        },
        Chart {
            title: "success rate against noise",
            x_label: "bearing noise σ (°); range noise grows with it",
            y_label: "fraction",
            x: &x,
            series: vec![
                ("µNav", &ms, "#2ca02c", ""),
                ("Bug2", &bs, "#d62728", "5 3"),
            ],
        },
    ];
    write_file(
        &dir.join("noise-omega.svg"),
        &charts_figure(&charts, 640.0, 260.0),
    )?;
    out.push((
        "figures/noise-omega.svg".to_string(),
        "Ω and success rates against sensing noise".to_string(),
    ));
    Ok(out)
}

pub(super) fn fig4_figures(mode: Mode, dir: &Path) -> Result<Vec<(String, String)>, String> {
    let scenes = [
        (
            "fig4a-detectors",
            "Fig. 4(a): U-shaped concavity facing the start, goal behind it",
            fig4a_scene(),
            Ablation::NormalLawOnly,
        ),
        (
            "fig4b-detectors",
            "Fig. 4(b): goal inside a ring whose gap opens only for a raised UL",
            fig4b_scene(),
            Ablation::FixedUl,
        ),
    ];
    let rendered: Vec<(String, String, String)> = scenes
        .par_iter()
        .map(|(id, title, s, ablation)| {
            let (svg, _) = detector_figure(title, s, mode.max_steps(), Some(*ablation));
            ((*id).to_string(), (*title).to_string(), svg)
        })
        .collect();
    let mut out = Vec::new();
    for (id, title, svg) in rendered {
        write_file(&dir.join(format!("{id}.svg")), &svg)?;
        out.push((format!("figures/{id}.svg"), title));
    }
    Ok(out)
}
