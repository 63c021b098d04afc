//! Generated sweeps (seeded) of hostile and extreme input through the
//! entry points the other sweeps leave out: map files whose headers
//! declare extreme sizes over little or no data (10^8 cells in a few
//! bytes), maps with no free cell or one, ROS YAML with extreme numbers,
//! and the Rust API's edits of a running simulation with extreme values.
//! Whatever the input: nothing panics, a refusal is one line that names
//! the part at fault (a field, a line, an option), an accepted input gives
//! a scenario the simulation runs. tests/property.rs sweeps scenario JSON,
//! tests/maps.rs byte-level corruptions of valid map files, src/cli/mod.rs
//! command lines; tests/wasm_hostile.rs the JavaScript values.

#![expect(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use munav::scenario::import::{Kind, Options, Pair, import, movingai};
use munav::sim::Simulation;
use munav::{Algorithm, Scenario};

#[path = "../src/xorshift.rs"]
mod xorshift;

/// Draws from a fixed, dependency-free stream (`Rng(xorshift64(seed))`).
struct Rng<F>(F);

impl<F: FnMut() -> u64> Rng<F> {
    fn next(&mut self) -> u64 {
        (self.0)()
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
    /// `good` seven times in ten, else one of `items`.
    fn mostly<'a>(&mut self, good: &'a str, items: &[&'a str]) -> &'a str {
        if self.below(10) < 7 {
            good
        } else {
            self.pick::<&str>(items)
        }
    }
}

/// Sizes a header may declare: none, tiny, around the cell limit
/// (2^24), 10^8, beyond u32 and u64.
const SIZES: [&str; 14] = [
    "0",
    "1",
    "2",
    "3",
    "7",
    "4096",
    "4097",
    "16777216",
    "16777217",
    "100000000",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "-1",
];

/// A refusal is one line that names what is at fault: a field or part
/// (`map:`, `image:`, `width:`), a line (`line 3`), a header.
fn check_refusal(what: &str, message: &str) {
    assert!(
        !message.is_empty() && !message.contains('\n') && !message.contains('\r'),
        "{what}: {message:?}"
    );
    assert!(message.chars().count() <= 700, "{what}: {message:?}");
    let head = message.split(':').next().unwrap_or_default();
    assert!(
        message.contains(':') && !head.is_empty() && head.len() < 60,
        "{what}: names nothing: {message:?}"
    );
}

/// A `.map` file of `width × height` cells as declared, with `rows` rows of
/// `cols` cells of `cell` (fewer or more than declared).
fn map_text(width: &str, height: &str, rows: usize, cols: usize, cell: char) -> String {
    let mut text = format!("type octile\nheight {height}\nwidth {width}\nmap\n");
    for _ in 0..rows {
        text.extend(std::iter::repeat_n(cell, cols));
        text.push('\n');
    }
    text
}

/// A binary PGM of `width × height` as declared with `bytes` bytes of
/// raster of value `v`.
fn pgm(width: &str, height: &str, max: &str, bytes: usize, v: u8) -> Vec<u8> {
    let mut out = format!("P5\n{width} {height}\n{max}\n").into_bytes();
    out.extend(std::iter::repeat_n(v, bytes));
    out
}

/// A PNG whose header declares `width × height` (grey, 8 bits) over the
/// zlib stream of `raw` bytes of `v` (CRCs right, so only the sizes are
/// wrong).
fn png(width: u32, height: u32, raw: usize, v: u8) -> Vec<u8> {
    fn crc(bytes: &[u8]) -> u32 {
        let mut c = 0xffff_ffff_u32;
        for &b in bytes {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    0xedb8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8], body: &[u8]) {
        out.extend((body.len() as u32).to_be_bytes());
        let mut typed = kind.to_vec();
        typed.extend(body);
        out.extend(&typed);
        out.extend(crc(&typed).to_be_bytes());
    }
    // A stored (uncompressed) zlib stream: blocks of at most 65535 bytes.
    let data = vec![v; raw];
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = if data.is_empty() {
        vec![&[][..]]
    } else {
        data.chunks(65535).collect()
    };
    for (k, block) in blocks.iter().enumerate() {
        z.push(u8::from(k + 1 == blocks.len()));
        let n = block.len() as u16;
        z.extend(n.to_le_bytes());
        z.extend((!n).to_le_bytes());
        z.extend(*block);
    }
    let (mut a, mut b) = (1_u32, 0_u32);
    for &x in &data {
        a = (a + u32::from(x)) % 65521;
        b = (b + a) % 65521;
    }
    z.extend(((b << 16) | a).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend(width.to_be_bytes());
    ihdr.extend(height.to_be_bytes());
    ihdr.extend([8, 0, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// An accepted map gives a scenario (or a one-line refusal) by each way
/// of choosing a start and goal, and a scenario the simulation runs.
fn use_map(what: &str, map: &munav::scenario::import::GridMap, scen: &str) {
    let pairs = [
        Pair::Default,
        Pair::Cells(((0, 0), (map.width() - 1, map.height() - 1))),
        Pair::Cells(((usize::MAX, 0), (0, 0))),
        Pair::Scen {
            text: scen,
            index: 0,
        },
    ];
    for pair in pairs {
        match map.scenario_for(pair) {
            Err(e) => check_refusal(&format!("{what} {pair:?}"), &e.to_string()),
            Ok(s) => {
                let mut sim = Simulation::new(&s, Algorithm::MuNav)
                    .unwrap_or_else(|e| panic!("{what}: validated but refused: {e}"));
                sim.set_recording(false);
                sim.run(20);
            }
        }
    }
}

/// Map files whose headers declare every size of [`SIZES`] over no data,
/// too little, the right amount or too much (only where the declared size
/// is small enough to write), of free or occupied cells, in every format:
/// imported or refused on one line naming the part, never a panic, never
/// an allocation of the declared size before the data is there (10^8
/// cells declared in a header of a few bytes, the cap being 2^24).
#[test]
fn declared_sizes_over_little_data_are_refused_or_read() {
    let mut rng = Rng(xorshift::xorshift64(0x853c_49e6_748f_ea9b));
    let mut imported = 0;
    for case in 0..600 {
        // Half the cases small enough to be written out in full.
        let sizes: &[&str] = if case % 2 == 0 { &SIZES[..7] } else { &SIZES };
        let (w, h) = (*rng.pick(sizes), *rng.pick(sizes));
        let small = |s: &str| s.parse::<usize>().ok().filter(|&n| n <= 64);
        // Rows and columns actually written: as declared (when small), one
        // fewer or more, or none.
        let vary = |rng: &mut Rng<_>, s: &str| match (small(s), rng.below(4)) {
            (Some(n), 0) => n,
            (Some(n), 1) => n.saturating_sub(1),
            (Some(n), 2) => n + 1,
            (Some(n), _) => n,
            (None, _) => rng.below(3),
        };
        let (cols, rows) = (vary(&mut rng, w), vary(&mut rng, h));
        let occupied = rng.below(3) == 0;
        let scen = format!(
            "version 1\n0\tm.map\t{w}\t{h}\t{}\t{}\t0\t0\t1\n",
            rng.pick(&SIZES),
            rng.pick(&SIZES)
        );
        let cell = if occupied { '@' } else { '.' };
        let files: Vec<(Kind, Vec<u8>)> = vec![
            (
                Kind::MovingAi,
                map_text(w, h, rows, cols, cell).into_bytes(),
            ),
            (
                Kind::Image,
                pgm(
                    w,
                    h,
                    rng.mostly("255", &["65535", "0", "65536", "1"]),
                    rows * cols * (1 + rng.below(2)),
                    if occupied { 0 } else { 255 },
                ),
            ),
            (
                Kind::Image,
                png(
                    w.parse().unwrap_or(u32::MAX),
                    h.parse().unwrap_or(7),
                    rows * (cols + 1),
                    0,
                ),
            ),
        ];
        let options = Options {
            cell: Some(*rng.pick(&[1.0, 0.05, 1e-9, 1e5, 0.3])),
            ..Options::default()
        };
        for (kind, bytes) in files {
            let what = format!("case {case}: {kind:?} {w} × {h} ({cols} × {rows} written)");
            match import(kind, &bytes, None, &options) {
                Err(e) => check_refusal(&what, &e.to_string()),
                Ok(map) => {
                    imported += 1;
                    assert!(map.width() * map.height() <= 1 << 24, "{what}");
                    use_map(&what, &map, &scen);
                }
            }
        }
        if let Err(e) = movingai::parse_scen(&scen) {
            check_refusal("scen", &e.to_string());
        }
    }
    assert!(imported > 60, "only {imported} imported");
}

/// A PNG whose header declares more pixels than a map may have is refused
/// for its size, as a PGM or a `.map` is, whatever data follows: it was
/// `image: PNG: compressed data too small` (`minipng` checks the data
/// against the size first; found by the sweep above).
#[test]
fn a_png_too_large_is_refused_for_its_size() {
    for (w, h) in [(100_000, 100_000), (u32::MAX, 1), (4097, 4097)] {
        let e = import(Kind::Image, &png(w, h, 100, 0), None, &Options::default())
            .expect_err("too large");
        assert!(
            e.to_string().starts_with(&format!(
                "image: width: grid of {w} × {h} cells is too large"
            )),
            "{w} × {h}: {e}"
        );
    }
}

/// ROS YAML files with extreme and malformed values of every key, over a
/// small valid picture: imported, or refused naming the key (or the
/// line).
#[test]
fn ros_yaml_values_are_read_or_refused_by_name() {
    let numbers = [
        "0", "-0", "1", "0.05", "-1", "1e-9", "1e-300", "1e300", "1e309", "nan", ".nan", ".inf",
        "-.inf", "0x10", "1_000", "", "\"0.05\"", "[]", "{}", "~", "null", "true",
    ];
    // 1e-300 m cells included: such a world is refused (the robot does not
    // fit), which took about a second while the world's index sized its
    // cells by an area that underflowed (4097 × 4097 cells).
    let resolutions = numbers;
    let origins = [
        "[0, 0, 0]",
        "[-10.5, 3, 0]",
        "[0, 0]",
        "[0, 0, 0, 0]",
        "[1e308, 0, 0]",
        "[nan, 0, 0]",
        "[0, 0, 1.57]",
        "[]",
        "[a, b, c]",
        "0",
        "[0, 0, 0",
        "[[0], 0, 0]",
    ];
    let images = [
        "m.pgm",
        "\"m.pgm\"",
        "'m.pgm'",
        "",
        "é.pgm",
        "../../m.pgm",
        "m.pgm # the picture",
    ];
    let mut picture = b"P5\n6 4\n255\n".to_vec();
    for r in 0..4 {
        for c in 0..6 {
            picture.push(if r == 0 || c == 0 { 0 } else { 255 });
        }
    }
    let mut rng = Rng(xorshift::xorshift64(0x2545_f491_4f6c_dd1d));
    let mut imported = 0;
    for case in 0..3000 {
        let keys = [
            format!("image: {}", rng.mostly("m.pgm", &images)),
            format!("resolution: {}", rng.mostly("0.5", &resolutions)),
            format!("origin: {}", rng.mostly("[0, 0, 0]", &origins)),
            format!(
                "negate: {}",
                rng.mostly("0", &["0", "1", "2", "-1", "true", "no", "0.5"])
            ),
            format!("occupied_thresh: {}", rng.mostly("0.65", &numbers)),
            format!("free_thresh: {}", rng.mostly("0.196", &numbers)),
            format!(
                "mode: {}",
                rng.mostly("trinary", &["trinary", "scale", "raw", "Trinary", "", "42"])
            ),
        ];
        let mut lines: Vec<String> = Vec::new();
        for key in &keys {
            match rng.below(30) {
                0 => {}                                        // left out
                1 => lines.extend([key.clone(), key.clone()]), // twice
                2 => lines.push(format!("  {key}")),           // indented
                _ => lines.push(key.clone()),
            }
        }
        let yaml = lines.join("\n");
        let options = Options {
            unknown_free: rng.below(2) == 0,
            ..Options::default()
        };
        match import(Kind::Ros, yaml.as_bytes(), Some(&picture), &options) {
            Err(e) => check_refusal(&format!("case {case}:\n{yaml}\n"), &e.to_string()),
            Ok(map) => {
                imported += 1;
                use_map(&format!("case {case}:\n{yaml}\n"), &map, "version 1\n");
            }
        }
    }
    assert!(imported > 50, "only {imported} imported");
}

/// The Rust API's edits of a running simulation (`set_start`, `set_goal`,
/// `push_robot`, `move_obstacle`, `set_obstacle`) with extreme values:
/// each is applied or refused on one line naming the field, and the
/// simulation keeps stepping either way (what the wasm `Simulation`
/// delegates to).
#[test]
fn edits_of_a_running_simulation_with_extreme_values() {
    let base = Scenario::from_json(
        r#"{"version": 1, "start": [1, 1], "goal": [9, 9],
            "bounds": {"min": [0, 0], "max": [10, 10]},
            "obstacles": [
              {"type": "circle", "center": [5, 5], "radius": 1,
               "motion": {"type": "oscillate", "direction": [1, 0], "amplitude": 1, "period": 4}},
              {"type": "rect", "min": [2, 6], "max": [3, 7]}
            ]}"#,
    )
    .unwrap();
    let xs = [
        0.0,
        -0.0,
        0.5,
        -3.0,
        9.9,
        1e6,
        -1e6,
        1e6 + 1.0,
        1e300,
        f64::MIN_POSITIVE,
        f64::MAX,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    let mut rng = Rng(xorshift::xorshift64(0x9e37_79b9_7f4a_7c15));
    for algorithm in Algorithm::ALL {
        let mut sim = Simulation::new(&base, algorithm).unwrap();
        for case in 0..400 {
            let p = [*rng.pick(&xs), *rng.pick(&xs)];
            let index = *rng.pick(&[0, 1, 2, usize::MAX]);
            let result = match rng.below(5) {
                0 => sim.set_start(p),
                1 => sim.set_goal(p),
                2 => sim.push_robot(p),
                3 => sim.move_obstacle(index, p),
                _ => {
                    let shape = munav::scenario::Obstacle::Circle {
                        center: p,
                        radius: *rng.pick(&xs),
                    };
                    sim.set_obstacle(
                        index,
                        munav::scenario::ObstacleEntry {
                            shape,
                            motion: None,
                        },
                    )
                }
            };
            if let Err(e) = result {
                check_refusal(
                    &format!("{} case {case} {p:?} {index}", algorithm.name()),
                    &e.to_string(),
                );
            }
            for _ in 0..3 {
                sim.step();
            }
            let at = sim.position();
            assert!(
                at.x.is_finite() && at.y.is_finite(),
                "{}: case {case}: the robot at {at}",
                algorithm.name()
            );
        }
    }
}

/// A value of 100 000 characters in a map file is quoted cut: the
/// importers quoted header values, YAML keys and values, pixel words and
/// `.scen` fields whole (messages of 100 kB; found by this sweep).
#[test]
fn long_values_in_map_files_are_quoted_cut() {
    let long = "9".repeat(100_000);
    let word = "k".repeat(100_000);
    let picture = b"P5\n1 1\n255\n\xff".to_vec();
    let cases: Vec<(Kind, String)> = vec![
        (
            Kind::MovingAi,
            format!("type octile\nheight {long}\nwidth 3\nmap\n...\n"),
        ),
        (
            Kind::MovingAi,
            format!("type octile\n{word}\nwidth 3\nmap\n...\n"),
        ),
        (
            Kind::MovingAi,
            format!("type octile\nheight 1\nwidth 3\nmap\n...\n{word}\n"),
        ),
        (
            Kind::Ros,
            format!("image: m.pgm\nresolution: {long}x\norigin: [0, 0, 0]\n"),
        ),
        (Kind::Ros, format!("image: m.pgm\n{word}\n")),
        (Kind::Image, format!("P2\n1 1\n255\n{word}\n")),
    ];
    for (kind, text) in cases {
        let e = import(kind, text.as_bytes(), Some(&picture), &Options::default())
            .expect_err("refused");
        check_refusal(&format!("{kind:?}"), &e.to_string());
    }
    for scen in [
        format!("version {long}\n"),
        format!("version 1\n0\tm.map\t3\t1\t{long}\t0\t2\t0\t2\n"),
        format!("version 1\n{word}\n"),
    ] {
        let e = movingai::parse_scen(&scen).expect_err("refused");
        check_refusal("scen", &e.to_string());
    }
}

/// A ROS `origin` beyond the format's limit is refused before the image is
/// decoded: it was refused after (2.9 s for a 4096 × 4096 PNG on the loaded
/// shared machine), so an image that does not decode was named first.
#[test]
fn a_ros_origin_too_far_is_refused_before_the_image_is_read() {
    let yaml = "image: m.png\nresolution: 0.05\norigin: [1e308, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let e = import(
        Kind::Ros,
        yaml.as_bytes(),
        Some(b"not a picture"),
        &Options::default(),
    )
    .expect_err("too far");
    assert_eq!(
        e.to_string(),
        "origin: must be within ±1e6 m (got [1e308, 0])"
    );
}

/// An empty map, image or `.scen` (a file emptied by mistake, an empty
/// file dropped on the page) is refused as empty, naming which: it said
/// `image: not a PGM (P5 or P2) or PNG picture`, `truncated header`,
/// `image: missing` (a ROS YAML) or `a .scen file starts with version 1`.
#[test]
fn empty_files_are_refused_as_empty() {
    let yaml = b"image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    let picture = b"P2\n1 1\n255\n255\n";
    for (kind, bytes, image, expected) in [
        (Kind::Image, &b""[..], None, "image: the file is empty"),
        (Kind::MovingAi, b"", None, "map: the file is empty"),
        (Kind::Ros, b"", Some(&picture[..]), "map: the file is empty"),
        (Kind::Ros, yaml, Some(&b""[..]), "image: the file is empty"),
    ] {
        let e = import(kind, bytes, image, &Options::default()).expect_err("empty");
        assert_eq!(e.to_string(), expected, "{kind:?}");
    }
    // One byte more is a file: read, and judged on what it holds.
    let map = import(Kind::Ros, yaml, Some(picture), &Options::default()).expect("one pixel");
    assert_eq!((map.width(), map.height()), (1, 1));
    let e = movingai::parse_scen("").expect_err("empty");
    assert_eq!(e.to_string(), "the file is empty");
}
