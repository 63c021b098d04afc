//! Before and after a change to µNav, run for run: pairs of `maze_sweep`
//! outputs (`OUT.tsv`) of the same set and noise level, one from each build,
//! compared by world index.
//!
//!     cargo run --release --example maze_compare -- BEFORE.tsv AFTER.tsv [BEFORE2.tsv AFTER2.tsv ...]
//!
//! Prints, per pair and class, the runs that reached before → after where
//! that changed or some run's steps did; then over all pairs the runs
//! gained and lost (file, index, world, steps before and after: a timeout
//! shows its budget) and, over the runs that reached both times with a
//! different step count, how many, the geometric mean, median and range of
//! their step ratios (after ÷ before). A run present in only one file of a
//! pair is counted in neither.

use std::collections::BTreeMap;

type Error = Box<dyn std::error::Error + Send + Sync>;

/// One line of a `maze_sweep` OUT.tsv.
struct Run {
    class: String,
    world: String,
    reached: bool,
    steps: u64,
}

fn read(path: &str) -> Result<BTreeMap<u64, Run>, Error> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut runs = BTreeMap::new();
    for (n, line) in text.lines().enumerate() {
        let bad = || format!("{path}:{}: not a maze_sweep line", n + 1);
        let cols: Vec<&str> = line.split('\t').collect();
        let [index, class, world, _status, reached, steps, ..] = cols[..] else {
            return Err(bad().into());
        };
        let run = Run {
            class: class.to_string(),
            world: world.to_string(),
            reached: reached == "true",
            steps: steps.parse().map_err(|_| bad())?,
        };
        runs.insert(index.parse().map_err(|_| bad())?, run);
    }
    Ok(runs)
}

fn main() -> Result<(), Error> {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() || files.len() % 2 != 0 {
        return Err("usage: maze_compare BEFORE.tsv AFTER.tsv [BEFORE2.tsv AFTER2.tsv ...]".into());
    }
    let (mut gained, mut lost) = (Vec::new(), Vec::new());
    let mut ratios = Vec::new();
    let (mut common, mut before_total, mut after_total) = (0usize, 0usize, 0usize);
    for pair in files.chunks(2) {
        let [before_path, after_path] = pair else {
            unreachable!("chunks of two");
        };
        let (before, after) = (read(before_path)?, read(after_path)?);
        // class → (runs, reached before, reached after, steps changed)
        let mut classes: BTreeMap<&str, [usize; 4]> = BTreeMap::new();
        for (index, b) in &before {
            let Some(a) = after.get(index) else {
                continue;
            };
            common += 1;
            before_total += usize::from(b.reached);
            after_total += usize::from(a.reached);
            let c = classes.entry(&b.class).or_default();
            c[0] += 1;
            c[1] += usize::from(b.reached);
            c[2] += usize::from(a.reached);
            let line = || {
                format!(
                    "{after_path} {index} {}: {} → {}",
                    b.world, b.steps, a.steps
                )
            };
            match (b.reached, a.reached) {
                (false, true) => gained.push(line()),
                (true, false) => lost.push(line()),
                (true, true) if a.steps != b.steps => {
                    c[3] += 1;
                    ratios.push(a.steps as f64 / b.steps.max(1) as f64);
                }
                _ => {}
            }
        }
        println!("{before_path} → {after_path}");
        for (class, [runs, b, a, changed]) in classes {
            if b != a || changed > 0 {
                println!("  {class:16} {b} → {a} of {runs}; both reach, steps changed: {changed}");
            }
        }
    }
    println!("{common} runs: {before_total} → {after_total} reached");
    println!("gained {}", gained.len());
    for g in &gained {
        println!("  {g}");
    }
    println!("lost {}", lost.len());
    for l in &lost {
        println!("  {l}");
    }
    ratios.sort_by(f64::total_cmp);
    if let (Some(first), Some(last)) = (ratios.first(), ratios.last()) {
        let mean_log =
            ratios.iter().map(|&r| munav::math::ln(r)).sum::<f64>() / ratios.len() as f64;
        println!(
            "both reach, steps changed: {} runs, after ÷ before ×{:.3} (geometric mean), median ×{:.3}, range {first:.3}–{last:.3}",
            ratios.len(),
            munav::math::exp(mean_log),
            ratios[ratios.len() / 2],
        );
    }
    Ok(())
}
