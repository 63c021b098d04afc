//! ROS `map_server` maps: a YAML file describing an image (PGM or PNG),
//! as documented for ROS `map_server` (and ROS 2 `nav2_map_server`):
//!
//! ```yaml
//! image: office.pgm
//! resolution: 0.05
//! origin: [-10.0, -5.0, 0.0]
//! negate: 0
//! occupied_thresh: 0.65
//! free_thresh: 0.196
//! mode: trinary
//! ```
//!
//! - `image`: the picture's file name, relative to the YAML file;
//! - `resolution`: metres per pixel;
//! - `origin`: the world pose `[x, y, yaw]` of the **lower-left** pixel;
//!   only `yaw = 0` is supported (the grid obstacle is axis-aligned);
//! - `negate`: 0 or 1 (or `false`/`true`): whether white is occupied;
//!   optional here (default 0), though `map_server` requires it;
//! - `occupied_thresh`, `free_thresh`: a pixel's occupancy probability
//!   `p = (255 − v) / 255` (or `v / 255` with `negate`), `v` the mean of its
//!   red, green and blue samples (0–255), is occupied above
//!   `occupied_thresh`, free below `free_thresh`, and unknown in between;
//! - `mode` (optional): `trinary` (default) or `scale` read as above;
//!   `raw` reads `v` itself, rounded, as the occupancy in percent (`v >
//!   100` unknown), compared with the two thresholds as `p` is, and
//!   ignores `negate`.
//!
//! A picture with an alpha channel is read as ROS 2's `nav2_map_server`
//! reads it (`map_io.cpp`): in `trinary` mode its alpha `a` is averaged in
//! with the colour, `v = (r + g + b + a) / 4`; in `scale` mode a pixel that
//! is not opaque is unknown (`map_saver` writes unknown cells so); `raw`
//! ignores it. Elsewhere (the image importer) a pixel is composited over
//! white, which made a `scale` map's unknown cells free. Where ROS 1's
//! `map_server` differs, ROS 2 is followed: ROS 1 negates `raw` values
//! and reads a transparent `scale` pixel by its colour when that is past a
//! threshold. A picture whose full brightness is not 255 (a 16-bit PGM, a
//! PGM of `maxval` 100) is scaled to 0–255 first, as both do.
//!
//! Unknown cells are obstacles by default ([`Options::unknown_free`]
//! makes them free): a robot should not plan through what the map does not
//! know. Unknown keys are ignored, as `map_server` ignores them.
//!
//! The YAML is read by a small reader of the flat mapping `map_server`
//! writes (`key: value` lines, quoted strings, the flow list of `origin`,
//! comments; also `origin` as a block sequence of `- x` lines, as PyYAML
//! writes it, and a `%YAML` directive), not by a full YAML parser: `serde-saphyr` (maintained,
//! panic-free) was tried and made the wasm module almost twice as large
//! (1,084,752 bytes against 557,367 with this reader, after `wasm-opt
//! -Os`), for files of seven scalar keys.

use crate::scenario::import::image::decode_with_alpha;
use crate::scenario::import::{GridMap, ImportError, Options};

/// `negate` as ROS writes it: 0/1 or a boolean.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Flag {
    Bool(bool),
    Int(i64),
}

#[derive(Debug, Default)]
struct Yaml {
    image: Option<String>,
    resolution: Option<f64>,
    origin: Option<Vec<f64>>,
    negate: Option<Flag>,
    occupied_thresh: Option<f64>,
    free_thresh: Option<f64>,
    mode: Option<String>,
}

/// A scalar without its quotes and trailing comment.
fn scalar(raw: &str) -> String {
    let v = raw.trim();
    for q in ['"', '\''] {
        if let Some(inner) = v.strip_prefix(q) {
            if let Some(end) = inner.find(q) {
                return inner.get(..end).unwrap_or("").to_owned();
            }
        }
    }
    v.split(" #").next().unwrap_or("").trim().to_owned()
}

/// The items of `origin`: x, y and yaw.
const ORIGIN_ITEMS: usize = 3;

/// Reads the flat `key: value` mapping `map_server` writes (scalars, quoted
/// strings, a flow list `[x, y, yaw]`, `#` comments), keys named above;
/// other keys are ignored, as `map_server` ignores them.
fn read_mapping(text: &str) -> Result<Yaml, ImportError> {
    let mut y = Yaml::default();
    let mut seen: [Option<usize>; 7] = [None; 7];
    let mut first_indent: Option<(usize, usize)> = None;
    // `origin:` with nothing after it: its items follow as a block
    // sequence, one `- x` line each (what PyYAML's `yaml.dump` writes).
    let mut items: Option<Vec<f64>> = None;
    for (n, line) in
        crate::scenario::import::text_lines(crate::scenario::import::without_bom(text)).enumerate()
    {
        let n = n + 1;
        let line = line.trim_end_matches('\r');
        let content = line.trim_start();
        if content.is_empty() || content.starts_with('#') || content == "---" || content == "..." {
            continue;
        }
        // A directive (`%YAML 1.2`) before the document: yaml-cpp reads it.
        if first_indent.is_none() && content.starts_with('%') {
            continue;
        }
        let indent = line.len() - content.len();
        if let Some(list) = items.as_mut() {
            // The sequence's items, at the key's indentation or deeper.
            if let Some(item) = content
                .strip_prefix('-')
                .filter(|_| first_indent.is_some_and(|(_, base)| indent >= base))
            {
                let item = scalar(item);
                let bad = |why: &str| {
                    ImportError(format!(
                        "origin: expected [x, y, yaw] of finite numbers (yaml line {n}: {why})"
                    ))
                };
                if list.len() == ORIGIN_ITEMS {
                    // Refused here, not after a file of `- 1` lines has
                    // been read into a list twice its size.
                    return Err(bad("a 4th item"));
                }
                list.push(item.parse::<f64>().map_err(|_| bad(&format!("{item:?}")))?);
                continue;
            }
            y.origin = items.take();
        }
        // The mapping's lines are those indented as its first one (a
        // whole document indented by two spaces is one mapping: it was read
        // as nested values, `image: missing`).
        let base = *first_indent.get_or_insert((n, indent));
        if indent > base.1 {
            // A more indented line continues a nested value: none of the
            // keys read here has one.
            continue;
        }
        if indent < base.1 {
            return Err(ImportError(format!(
                "yaml line {n}: indented less than the mapping's first line (line {})",
                base.0
            )));
        }
        if content.starts_with('{') {
            // `{image: a.pgm, resolution: 0.05}` read as the key `{image`
            // said `image: missing`.
            return Err(ImportError(format!(
                "yaml line {n}: a flow mapping {{…}} is not read: write one `key: value` line per key, as map_server does"
            )));
        }
        let Some((key, value)) = content.split_once(':') else {
            return Err(ImportError(format!(
                "yaml line {n}: expected `key: value` (got {:?})",
                content.chars().take(40).collect::<String>()
            )));
        };
        let key = scalar(key);
        // YAML keys are unique; which of two `resolution`s a reader takes
        // is the reader's (this one took the last).
        const KNOWN: [&str; 7] = [
            "image",
            "resolution",
            "origin",
            "negate",
            "occupied_thresh",
            "free_thresh",
            "mode",
        ];
        if let Some(slot) = KNOWN
            .iter()
            .position(|&k| k == key)
            .and_then(|k| seen.get_mut(k))
        {
            if let Some(first) = slot {
                return Err(ImportError(format!(
                    "{key}: given twice in the YAML (lines {first} and {n})"
                )));
            }
            *slot = Some(n);
        }
        let number = |v: &str| -> Result<f64, ImportError> {
            let t = scalar(v);
            t.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| ImportError(format!("{key}: not a number (got {t:?})")))
        };
        match key.as_str() {
            "image" => y.image = Some(scalar(value)),
            "resolution" => y.resolution = Some(number(value)?),
            "occupied_thresh" => y.occupied_thresh = Some(number(value)?),
            "free_thresh" => y.free_thresh = Some(number(value)?),
            "mode" => y.mode = Some(scalar(value)),
            "negate" => {
                let t = scalar(value);
                y.negate = Some(match t.as_str() {
                    "true" | "True" => Flag::Bool(true),
                    "false" | "False" => Flag::Bool(false),
                    other => Flag::Int(other.parse().map_err(|_| {
                        ImportError(format!("negate: must be 0 or 1 (got {other:?})"))
                    })?),
                });
            }
            "origin" => {
                let v = value.split(" #").next().unwrap_or("").trim();
                if v.is_empty() {
                    items = Some(Vec::new());
                    continue;
                }
                let inner = v
                    .strip_prefix('[')
                    .and_then(|v| v.strip_suffix(']'))
                    .ok_or_else(|| ImportError::new("origin: expected [x, y, yaw]"))?;
                // At most one item past the three (enough to refuse the
                // list as too long): a one-line list of a million numbers
                // was read whole into a list four times the text's size.
                y.origin = Some(
                    inner
                        .split(',')
                        .take(ORIGIN_ITEMS + 1)
                        .map(|x| {
                            x.trim().parse::<f64>().map_err(|_| {
                                ImportError::new("origin: expected [x, y, yaw] of finite numbers")
                            })
                        })
                        .collect::<Result<_, _>>()?,
                );
            }
            _ => {}
        }
    }
    if items.is_some() {
        y.origin = items;
    }
    Ok(y)
}

/// How pixel values are read ([`RosMap::mode`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Occupied, free or unknown by the two thresholds.
    Trinary,
    /// As `Trinary` for a binary grid (intermediate values are unknown),
    /// but a pixel that is not opaque is unknown and the alpha channel is
    /// not averaged in.
    Scale,
    /// The pixel value (0–255) is the occupancy in percent; `negate` and
    /// the alpha channel are ignored.
    Raw,
}

/// The map's description, from the YAML file.
#[derive(Clone, Debug, PartialEq)]
pub struct RosMap {
    /// The image's file name, relative to the YAML file.
    pub image: String,
    /// Metres per pixel, > 0.
    pub resolution: f64,
    /// World position (m) of the lower-left pixel's lower-left corner.
    pub origin: [f64; 2],
    /// Whether white is occupied.
    pub negate: bool,
    /// Occupancy probability above which a pixel is occupied.
    pub occupied_thresh: f64,
    /// Occupancy probability below which a pixel is free.
    pub free_thresh: f64,
    /// How pixel values are read.
    pub mode: Mode,
}

/// Reads the YAML description of a ROS map.
///
/// # Errors
/// Text that is not YAML, a missing `image`, `resolution`, `origin`,
/// `occupied_thresh` or `free_thresh`, a value out of range, a rotated
/// origin; the message names the key.
pub fn parse_yaml(text: &str) -> Result<RosMap, ImportError> {
    let yaml = read_mapping(text)?;
    let missing = |key: &str| {
        ImportError(format!(
            "{key}: missing (a ROS map YAML needs image, resolution, origin, occupied_thresh and free_thresh)"
        ))
    };
    let image = yaml.image.ok_or_else(|| missing("image"))?;
    if image.trim().is_empty() {
        return Err(ImportError::new("image: empty file name"));
    }
    let resolution = yaml.resolution.ok_or_else(|| missing("resolution"))?;
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(ImportError(format!(
            "resolution: must be > 0 (got {})",
            crate::error::Number(resolution)
        )));
    }
    let origin = yaml.origin.ok_or_else(|| missing("origin"))?;
    let [x, y, rest @ ..] = origin.as_slice() else {
        return Err(ImportError::new("origin: expected [x, y, yaw]"));
    };
    if rest.len() > 1 || !origin.iter().all(|v| v.is_finite()) {
        return Err(ImportError::new(
            "origin: expected [x, y, yaw] of finite numbers",
        ));
    }
    if let Some(&yaw) = rest.first() {
        if yaw != 0.0 {
            return Err(ImportError(format!(
                "origin: a rotated map (yaw {} rad) is not supported; only yaw 0",
                crate::error::Number(yaw)
            )));
        }
    }
    let negate = match yaml.negate {
        None | Some(Flag::Bool(false) | Flag::Int(0)) => false,
        Some(Flag::Bool(true) | Flag::Int(1)) => true,
        Some(Flag::Int(v)) => return Err(ImportError(format!("negate: must be 0 or 1 (got {v})"))),
    };
    let occupied_thresh = yaml
        .occupied_thresh
        .ok_or_else(|| missing("occupied_thresh"))?;
    let free_thresh = yaml.free_thresh.ok_or_else(|| missing("free_thresh"))?;
    for (key, v) in [
        ("occupied_thresh", occupied_thresh),
        ("free_thresh", free_thresh),
    ] {
        if !(0.0..=1.0).contains(&v) {
            return Err(ImportError(format!(
                "{key}: must be in [0, 1] (got {})",
                crate::error::Number(v)
            )));
        }
    }
    if free_thresh > occupied_thresh {
        return Err(ImportError(format!(
            "free_thresh: must not exceed occupied_thresh ({} > {})",
            crate::error::Number(free_thresh),
            crate::error::Number(occupied_thresh)
        )));
    }
    let mode = match yaml.mode.as_deref() {
        None | Some("trinary") => Mode::Trinary,
        Some("scale") => Mode::Scale,
        Some("raw") => Mode::Raw,
        Some(other) => {
            return Err(ImportError(format!(
                "mode: unknown mode {other:?} (expected trinary, scale or raw)"
            )));
        }
    };
    Ok(RosMap {
        image,
        resolution,
        origin: [*x, *y],
        negate,
        occupied_thresh,
        free_thresh,
        mode,
    })
}

/// The image file name a ROS map YAML refers to (for the caller to read).
///
/// # Errors
/// As [`parse_yaml`].
pub fn image_name(text: &str) -> Result<String, ImportError> {
    parse_yaml(text).map(|m| m.image)
}

/// The map from its description and the bytes of its image. The cell size
/// is the YAML's `resolution` unless `options.cell` overrides it.
///
/// # Errors
/// An image that does not decode or is over the size limit.
pub fn import(meta: &RosMap, image: &[u8], options: &Options) -> Result<GridMap, ImportError> {
    // Before the image is decoded (seconds for a large one).
    crate::scenario::import::check_origin(meta.origin)?;
    let (picture, alpha) = decode_with_alpha(image)?;
    let mut grid = crate::world::occupancy::Occupancy::new_checked(
        picture.width as u64,
        picture.height as u64,
    )?;
    let h = picture.height;
    for row in 0..h {
        for col in 0..picture.width {
            // The pixel's brightness in [0, 1] (`nav2_map_server`'s
            // `shade`) and whether it is opaque.
            let i = row * picture.width + col;
            let (shade, opaque) = match &alpha {
                Some(a) => {
                    let sum = f64::from(a.rgb_sum.get(i).copied().unwrap_or(765));
                    let opacity = a.alpha.get(i).copied().unwrap_or(255);
                    let shade = if meta.mode == Mode::Trinary {
                        (sum + f64::from(opacity)) / (4.0 * 255.0)
                    } else {
                        sum / (3.0 * 255.0)
                    };
                    (shade, opacity == 255)
                }
                None => (picture.brightness(col, row), true),
            };
            let occupied = match meta.mode {
                Mode::Raw => {
                    let v = (shade * 255.0).round();
                    if v > 100.0 {
                        None
                    } else {
                        classify(meta, v / 100.0)
                    }
                }
                Mode::Scale if !opaque => None,
                Mode::Trinary | Mode::Scale => {
                    classify(meta, if meta.negate { shade } else { 1.0 - shade })
                }
            };
            let blocked = occupied.unwrap_or(!options.unknown_free);
            grid.set(col, h - 1 - row, blocked);
        }
    }
    Ok(GridMap {
        occupancy: grid,
        resolution: options.cell.unwrap_or(meta.resolution),
        origin: meta.origin,
    })
}

/// Occupied (`Some(true)`), free (`Some(false)`) or unknown (`None`) for an
/// occupancy probability `p`.
fn classify(meta: &RosMap, p: f64) -> Option<bool> {
    if p > meta.occupied_thresh {
        Some(true)
    } else if p < meta.free_thresh {
        Some(false)
    } else {
        None
    }
}

/// The YAML text for a map image `image` of this resolution and origin,
/// with `map_server`'s usual thresholds.
pub fn write_yaml(image: &str, resolution: f64, origin: [f64; 2]) -> String {
    format!(
        "image: {image}\nresolution: {resolution}\norigin: [{}, {}, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
        origin[0], origin[1]
    )
}

#[cfg(test)]
#[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
mod tests {
    use super::*;

    const YAML: &str = "image: room.pgm\nresolution: 0.05\norigin: [-1.0, 2.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

    #[test]
    fn reads_the_yaml() {
        let m = parse_yaml(YAML).unwrap();
        assert_eq!(m.image, "room.pgm");
        assert_eq!(
            (m.resolution, m.origin, m.negate),
            (0.05, [-1.0, 2.5], false)
        );
        assert_eq!(m.mode, Mode::Trinary);
        assert_eq!(image_name(YAML).unwrap(), "room.pgm");
        // A document indented as a whole is the same mapping (it was read
        // as nested values: `image: missing`); a nested value is skipped.
        let indented: String = YAML.lines().map(|l| format!("  {l}\n")).collect();
        assert_eq!(parse_yaml(&indented).unwrap(), m);
        let nested = YAML.replace("negate: 0\n", "negate: 0\nextra:\n  image: other.pgm\n");
        assert_eq!(parse_yaml(&nested).unwrap(), m);
        // `origin` as a block sequence, as PyYAML's `yaml.dump` writes it
        // (items at the key's indentation) or indented, and a `%YAML`
        // directive before the document, as yaml-cpp reads them (they were
        // refused: `expected key: value`, `origin: expected [x, y, yaw]`).
        for list in [
            "origin:\n- -1.0\n- 2.5\n- 0.0\n",
            "origin:   # the lower-left pixel\n  - -1.0\n  - 2.5  # y\n\n  - 0\n",
        ] {
            let block = YAML.replace("origin: [-1.0, 2.5, 0.0]\n", list);
            assert_eq!(parse_yaml(&block).unwrap(), m, "{block:?}");
            assert_eq!(parse_yaml(&format!("%YAML 1.2\n---\n{block}")).unwrap(), m);
            let last = YAML.replace("origin: [-1.0, 2.5, 0.0]\n", "") + list;
            assert_eq!(parse_yaml(&last).unwrap(), m, "{last:?}");
        }
        for (list, expected) in [
            (
                "origin:\n- -1.0\n- north\n",
                "origin: expected [x, y, yaw] of finite numbers (yaml line 5: \"north\")",
            ),
            ("origin:\n", "origin: expected [x, y, yaw]"),
            ("origin:\n- 1\n", "origin: expected [x, y, yaw]"),
            (
                "origin:\n- 1\n- 2\n- 3\n- 4\n",
                "origin: expected [x, y, yaw] of finite numbers",
            ),
            // Refused at the 4th item (the list was read to its end: a
            // file of `- 1` lines made a list twice the file's size).
            (
                "origin:\n- 1\n- 2\n- 3\n- 4\n- north\n",
                "origin: expected [x, y, yaw] of finite numbers (yaml line 7: a 4th item)",
            ),
        ] {
            let block = YAML.replace("origin: [-1.0, 2.5, 0.0]\n", list);
            let e = parse_yaml(&block).unwrap_err().to_string();
            assert!(e.contains(expected), "{block:?}: {e}");
        }
        let negated = parse_yaml(&YAML.replace("negate: 0", "negate: true")).unwrap();
        assert!(negated.negate);
    }

    #[test]
    fn trinary_with_unknown_cells() {
        // 3 × 1: black (occupied), white (free), mid grey 128 (unknown).
        let mut pgm = b"P5 3 1 255\n".to_vec();
        pgm.extend_from_slice(&[0, 255, 128]);
        let m = parse_yaml(YAML).unwrap();
        let map = import(&m, &pgm, &Options::default()).unwrap();
        assert_eq!((map.resolution, map.origin), (0.05, [-1.0, 2.5]));
        let cells: Vec<bool> = (0..3).map(|c| map.occupancy.get(c, 0)).collect();
        assert_eq!(cells, [true, false, true]);
        let free = Options {
            unknown_free: true,
            cell: Some(0.5),
            ..Options::default()
        };
        let map = import(&m, &pgm, &free).unwrap();
        assert_eq!(map.resolution, 0.5);
        let cells: Vec<bool> = (0..3).map(|c| map.occupancy.get(c, 0)).collect();
        assert_eq!(cells, [true, false, false]);
        // Negated: white is occupied.
        let neg = RosMap { negate: true, ..m };
        let map = import(&neg, &pgm, &Options::default()).unwrap();
        let cells: Vec<bool> = (0..3).map(|c| map.occupancy.get(c, 0)).collect();
        assert_eq!(cells, [false, true, true]);
    }

    /// The cells of a one-row map (column 0 first).
    fn row_of(meta: &RosMap, image: &[u8], unknown_free: bool) -> Vec<bool> {
        let options = Options {
            unknown_free,
            ..Options::default()
        };
        let map = import(meta, image, &options).unwrap();
        (0..map.occupancy.width())
            .map(|c| map.occupancy.get(c, 0))
            .collect()
    }

    /// A one-row 8-bit RGBA PNG of these pixels.
    #[cfg(not(target_arch = "wasm32"))]
    fn rgba_png(pixels: &[[u8; 4]]) -> Vec<u8> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, pixels.len() as u32, 1);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(&pixels.concat()).unwrap();
        writer.finish().unwrap();
        out
    }

    #[test]
    #[cfg(not(target_arch = "wasm32"))]
    fn alpha_is_read_as_nav2_map_server_reads_it() {
        let trinary = parse_yaml(YAML).unwrap();
        let scale = RosMap {
            mode: Mode::Scale,
            ..trinary.clone()
        };
        // `map_saver`'s scale mode writes an unknown cell as transparent
        // grey: unknown, not free as composited over white.
        let png = rgba_png(&[[0, 0, 0, 255], [254, 254, 254, 255], [128, 128, 128, 0]]);
        assert_eq!(row_of(&scale, &png, false), [true, false, true]);
        assert_eq!(row_of(&scale, &png, true), [true, false, false]);
        // Trinary averages the alpha in: transparent black is (0 + 0 + 0 +
        // 0) / 4, occupied; opaque grey 60 is (180 + 255) / 4 = 108.75, p =
        // 0.57, unknown (p = 0.76 without the alpha: occupied).
        let png = rgba_png(&[[0, 0, 0, 0], [60, 60, 60, 255], [255, 255, 255, 255]]);
        assert_eq!(row_of(&trinary, &png, true), [true, false, false]);
        assert_eq!(row_of(&trinary, &png, false), [true, true, false]);
        // Raw reads the colour, whatever the alpha.
        let raw = RosMap {
            mode: Mode::Raw,
            ..trinary
        };
        let png = rgba_png(&[[90, 90, 90, 0], [10, 10, 10, 0], [200, 200, 200, 255]]);
        assert_eq!(row_of(&raw, &png, true), [true, false, false]);
        assert_eq!(row_of(&raw, &png, false), [true, false, true]);
    }

    #[test]
    fn raw_values_are_scaled_to_255_and_not_negated() {
        let raw = RosMap {
            mode: Mode::Raw,
            ..parse_yaml(YAML).unwrap()
        };
        // A 16-bit PGM: 17990 of 65535 is 70 of 255, 70 % (occupied); 65535
        // is 255 (unknown); 0 is 0 % (free). It read 17990 as 17990 %.
        let mut pgm = b"P5 3 1 65535\n".to_vec();
        for v in [17990u16, 65535, 0] {
            pgm.extend_from_slice(&v.to_be_bytes());
        }
        assert_eq!(row_of(&raw, &pgm, true), [true, false, false]);
        assert_eq!(row_of(&raw, &pgm, false), [true, true, false]);
        // A PGM of maxval 100 is scaled too: 100 is white (255, unknown).
        let pgm = b"P2 3 1 100 27 100 0\n";
        assert_eq!(row_of(&raw, pgm, true), [true, false, false]);
        // `negate` does not apply to raw values (nav2_map_server).
        let negated = RosMap {
            negate: true,
            ..raw
        };
        assert_eq!(
            row_of(&negated, &pgm_of(&[70, 10, 255]), true),
            [true, false, false]
        );
    }

    /// A one-row 8-bit P5 of these values.
    fn pgm_of(values: &[u8]) -> Vec<u8> {
        let mut pgm = format!("P5 {} 1 255\n", values.len()).into_bytes();
        pgm.extend_from_slice(values);
        pgm
    }

    #[test]
    fn bad_yaml_is_refused_naming_the_key() {
        let cases = [
            (YAML.replace("image: room.pgm\n", ""), "image: missing"),
            (YAML.replace("0.05", "-1"), "resolution: must be > 0"),
            (
                YAML.replace("[-1.0, 2.5, 0.0]", "[1.0]"),
                "origin: expected",
            ),
            (
                YAML.replace("[-1.0, 2.5, 0.0]", "[1.0, 2.0, 0.5]"),
                "rotated",
            ),
            // A yaw of NaN is not a number, not "a rotated map (yaw NaN rad)".
            (
                YAML.replace("[-1.0, 2.5, 0.0]", "[1.0, 2.0, nan]"),
                "origin: expected [x, y, yaw] of finite numbers",
            ),
            (
                YAML.replace("[-1.0, 2.5, 0.0]", "[1.0, 2.0, -.inf]"),
                "origin: expected [x, y, yaw] of finite numbers",
            ),
            (
                YAML.replace("negate: 0", "negate: 3"),
                "negate: must be 0 or 1",
            ),
            (YAML.replace("0.65", "1.5"), "occupied_thresh: must be in"),
            (YAML.replace("0.196", "0.9"), "free_thresh: must not exceed"),
            (format!("{YAML}mode: fancy\n"), "mode: unknown"),
            (
                "- a list\n".to_owned(),
                "yaml line 1: expected `key: value`",
            ),
            (YAML.replace("0.05", "fine"), "resolution: not a number"),
            (
                format!("{YAML}resolution: 1.0\n"),
                "resolution: given twice in the YAML (lines 2 and 7)",
            ),
            (
                "{image: room.pgm, resolution: 0.05}\n".to_owned(),
                "yaml line 1: a flow mapping {…} is not read",
            ),
            (
                format!("image: other.pgm\n{YAML}"),
                "image: given twice in the YAML (lines 1 and 2)",
            ),
            (
                format!("# map\n  {YAML}"),
                "yaml line 3: indented less than the mapping's first line (line 2)",
            ),
        ];
        for (text, expected) in cases {
            let e = parse_yaml(&text).unwrap_err().to_string();
            assert!(e.contains(expected), "{text:?}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }
}
