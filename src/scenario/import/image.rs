//! Pictures as maps: PGM (Netpbm `P5` binary and `P2` text, 8 or 16 bits)
//! and PNG (any colour type and depth, decoded by `minipng`; Adam7-interlaced
//! pictures by the `png` crate, natively only), turned
//! into an occupancy grid by a brightness threshold.
//!
//! Colour pixels are reduced to grey as the mean of their red, green and
//! blue samples (what ROS `map_server` does), and a pixel with an alpha
//! channel is composited over white first, so a transparent pixel is
//! light (a ROS map's picture is read by its alpha as `map_server` reads
//! it: [`decode_with_alpha`], `ros`). By default a pixel darker than the threshold is an obstacle:
//! walls drawn in black on white.

#[cfg(not(target_arch = "wasm32"))]
use std::io::Cursor;

use crate::scenario::import::ImportError;
use crate::world::occupancy::{Occupancy, check_size};

/// Largest number of bytes the `png` crate's decoder may allocate (64 MiB: a
/// 4096 × 4096 RGBA picture).
#[cfg(not(target_arch = "wasm32"))]
const PNG_MEMORY: usize = 64 << 20;

/// A decoded greyscale picture, top row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Picture {
    /// Width (pixels).
    pub width: usize,
    /// Height (pixels).
    pub height: usize,
    /// Full brightness (white): 255 for 8-bit pictures, up to 65535.
    pub max: u16,
    /// Brightness of each pixel, 0 (black) to `max`, row-major, the top
    /// row first.
    pub values: Vec<u16>,
}

impl Picture {
    /// Brightness of pixel (`col`, `row` from the top) as a fraction of
    /// full brightness, in [0, 1]; 1 outside the picture.
    pub fn brightness(&self, col: usize, row: usize) -> f64 {
        if col >= self.width || row >= self.height || self.max == 0 {
            return 1.0;
        }
        let v = self
            .values
            .get(row * self.width + col)
            .copied()
            .unwrap_or(self.max);
        f64::from(v.min(self.max)) / f64::from(self.max)
    }

    /// The occupancy grid: a pixel darker than `threshold` (a fraction of
    /// full brightness) is an obstacle, or lighter than it with `invert`.
    /// Rows are flipped (the picture's top row is the grid's last).
    ///
    /// # Errors
    /// A picture over the grid size limit.
    pub fn threshold(&self, threshold: f64, invert: bool) -> Result<Occupancy, ImportError> {
        let mut grid = Occupancy::new_checked(self.width as u64, self.height as u64)?;
        let h = self.height;
        for row in 0..h {
            for col in 0..self.width {
                let dark = self.brightness(col, row) < threshold;
                grid.set(col, h - 1 - row, dark != invert);
            }
        }
        Ok(grid)
    }
}

/// The samples a picture with an alpha channel had before [`Picture`]
/// composited them over white, which ROS `map_server` reads
/// ([`decode_with_alpha`]): row-major, the top row first, as
/// [`Picture::values`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Alpha {
    /// Each pixel's opacity, 0 (transparent) to 255 (opaque).
    pub alpha: Vec<u8>,
    /// Each pixel's red, green and blue samples added (0–765; three times
    /// the grey of a grey pixel), 8 bits each, before compositing.
    pub rgb_sum: Vec<u16>,
}

/// Decodes a PGM or PNG picture, recognised by its first bytes.
///
/// # Errors
/// Neither format, or a malformed, truncated or too large picture.
pub fn decode(bytes: &[u8]) -> Result<Picture, ImportError> {
    decode_with_alpha(bytes).map(|(picture, _)| picture)
}

/// [`decode`], with the picture's [`Alpha`] when it has an alpha channel
/// (a grey-alpha or RGBA PNG, or a palette with transparent entries;
/// never a PGM): `None` for an opaque picture.
///
/// # Errors
/// As [`decode`].
pub fn decode_with_alpha(bytes: &[u8]) -> Result<(Picture, Option<Alpha>), ImportError> {
    if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        decode_png(bytes)
    } else if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        decode_pgm(bytes).map(|picture| (picture, None))
    } else {
        Err(ImportError::new(
            "image: not a PGM (P5 or P2) or PNG picture",
        ))
    }
}

/// Reads the whitespace-separated header numbers of a Netpbm file,
/// skipping `#` comments; returns the number and the position after it.
fn pgm_number(bytes: &[u8], mut at: usize, name: &str) -> Result<(u64, usize), ImportError> {
    loop {
        match bytes.get(at) {
            Some(b'#') => {
                while bytes.get(at).is_some_and(|&b| b != b'\n') {
                    at += 1;
                }
            }
            Some(b) if b.is_ascii_whitespace() => at += 1,
            _ => break,
        }
    }
    let start = at;
    while bytes.get(at).is_some_and(u8::is_ascii_digit) {
        at += 1;
    }
    let digits = bytes.get(start..at).unwrap_or_default();
    if digits.is_empty() {
        // A word that is not a whole number (`P5 -2 2 255`) is named, not
        // called missing.
        let rest = bytes.get(at..).unwrap_or_default();
        let end = rest
            .iter()
            .position(|b| b.is_ascii_whitespace() || *b == b'#')
            .unwrap_or(rest.len());
        if end == 0 {
            return Err(ImportError(format!("image: PGM header: missing {name}")));
        }
        let word = String::from_utf8_lossy(&rest[..end]);
        return Err(ImportError(format!(
            "image: PGM header: {name} must be a whole number (got {})",
            crate::error::Quoted(crate::error::first_chars(
                &word,
                crate::error::MAX_QUOTED_CHARS
            ))
        )));
    }
    let text = std::str::from_utf8(digits).unwrap_or("");
    let v = text
        .parse()
        .map_err(|_| ImportError(format!("image: PGM header: {name} too large ({text})")))?;
    Ok((v, at))
}

/// Whether the byte at `at` may end a header token: whitespace or the `#`
/// of a comment.
fn pgm_separator(bytes: &[u8], at: usize) -> bool {
    bytes
        .get(at)
        .is_some_and(|&b| b == b'#' || b.is_ascii_whitespace())
}

fn decode_pgm(bytes: &[u8]) -> Result<Picture, ImportError> {
    let binary = bytes.starts_with(b"P5");
    // `P512 512 255` is not a 12 × 512 picture: a separator must follow the
    // magic number and every header number, or the raster would be read
    // from the wrong byte without a word.
    if !pgm_separator(bytes, 2) {
        return Err(ImportError::new(
            "image: PGM header: expected whitespace after the magic number P5 or P2",
        ));
    }
    let (width, at) = pgm_number(bytes, 2, "width")?;
    let (height, at) = pgm_number(bytes, at, "height")?;
    let (max, mut at) = pgm_number(bytes, at, "maximum value")?;
    if at < bytes.len() && !pgm_separator(bytes, at) {
        return Err(ImportError::new(
            "image: PGM header: expected whitespace after the maximum value",
        ));
    }
    // A comment after the maximum value runs to the end of its line, whose
    // newline is then the byte before the raster (as Netpbm reads it).
    if bytes.get(at) == Some(&b'#') {
        while bytes.get(at).is_some_and(|&b| b != b'\n') {
            at += 1;
        }
    }
    let n = check_size(width, height).map_err(|e| ImportError(format!("image: {e}")))?;
    if max == 0 || max > 65535 {
        return Err(ImportError(format!(
            "image: PGM maximum value must be in [1, 65535] (got {max})"
        )));
    }
    let max = max as u16;
    let mut values = Vec::with_capacity(n);
    if binary {
        // One whitespace byte separates the header from the raster. A
        // header whose lines end in `\r\n` (written on Windows) has two:
        // read as the format says, its `\n` would be the first pixel and
        // every row would shift by one, in silence. It is told apart by
        // the length: exactly one byte more than the raster after the `\r`.
        let per = if max < 256 { 1 } else { 2 };
        let crlf = bytes.get(at) == Some(&b'\r')
            && bytes.get(at + 1) == Some(&b'\n')
            && bytes.len() - at - 1 == n * per + 1;
        let raster = bytes
            .get(at + if crlf { 2 } else { 1 }..)
            .unwrap_or_default();
        if raster.len() < n * per {
            return Err(ImportError(format!(
                "image: PGM raster truncated: {width} × {height} pixels need {} bytes, got {}",
                n * per,
                raster.len()
            )));
        }
        if per == 1 {
            values.extend(raster.iter().take(n).map(|&b| u16::from(b)));
        } else {
            values.extend(
                raster
                    .chunks_exact(2)
                    .take(n)
                    .map(|p| u16::from_be_bytes([p[0], p[1]])),
            );
        }
    } else {
        let text = std::str::from_utf8(bytes.get(at..).unwrap_or_default())
            .map_err(|_| ImportError::new("image: P2 raster is not text"))?;
        // Comments run from `#` to the end of the line, in the raster too
        // (as Netpbm's reader skips them between any two values).
        let mut words = text.split(['\n', '\r']).flat_map(|line| {
            line.split('#')
                .next()
                .unwrap_or("")
                .split_ascii_whitespace()
        });
        for word in words.by_ref().take(n) {
            let v: u16 = word.parse().map_err(|_| {
                ImportError(format!("image: P2 raster: not a pixel value ({word:?})"))
            })?;
            values.push(v);
        }
        if values.len() < n {
            return Err(ImportError(format!(
                "image: PGM raster truncated: {width} × {height} pixels, got {}",
                values.len()
            )));
        }
        // A plain PGM holds one picture: more values mean the header's
        // width or height is wrong, and reading on would shift every row.
        if let Some(extra) = words.next() {
            return Err(ImportError(format!(
                "image: P2 raster: more than the {width} × {height} pixel values of the header (extra {:?})",
                extra.chars().take(20).collect::<String>()
            )));
        }
    }
    if let Some(v) = values.iter().find(|&&v| v > max) {
        return Err(ImportError(format!(
            "image: pixel value {v} exceeds the maximum {max}"
        )));
    }
    Ok(Picture {
        width: width as usize,
        height: height as usize,
        max,
        values,
    })
}

/// Decodes a PNG with `minipng` (every colour type and bit depth; small
/// enough for the wasm build, where the `png` crate cost ≈ 49 kB of the
/// gzipped module). `minipng` does not read Adam7-interlaced pictures: the
/// native build decodes those with the `png` crate, the wasm build refuses
/// them with a one-line error.
fn decode_png(bytes: &[u8]) -> Result<(Picture, Option<Alpha>), ImportError> {
    let png_error = |e: minipng::Error| ImportError(format!("image: PNG: {e}"));
    // The size its header declares, checked before `minipng` reads the
    // header: a 100000 × 100000 picture of a few bytes was `compressed data
    // too small` (its check of the data against the size comes first).
    if let (Some(b"IHDR"), Some(w), Some(h)) = (
        bytes.get(12..16),
        bytes.get(16..20).and_then(|b| <[u8; 4]>::try_from(b).ok()),
        bytes.get(20..24).and_then(|b| <[u8; 4]>::try_from(b).ok()),
    ) {
        check_size(
            u64::from(u32::from_be_bytes(w)),
            u64::from(u32::from_be_bytes(h)),
        )
        .map_err(|e| ImportError(format!("image: {e}")))?;
    }
    let header = match minipng::decode_png_header(bytes) {
        Ok(header) => header,
        #[cfg(not(target_arch = "wasm32"))]
        Err(minipng::Error::UnsupportedInterlace) => return decode_interlaced_png(bytes),
        #[cfg(target_arch = "wasm32")]
        Err(minipng::Error::UnsupportedInterlace) => {
            return Err(ImportError::new(
                "image: PNG: interlaced (Adam7) pictures are read by the munav CLI only; save the picture without interlacing",
            ));
        }
        Err(e) => return Err(png_error(e)),
    };
    let (width, height) = (u64::from(header.width()), u64::from(header.height()));
    let n = check_size(width, height).map_err(|e| ImportError(format!("image: {e}")))?;
    // Rows of filtered samples: at most 8 bytes a pixel (RGBA, 16 bits)
    // and a filter byte a row.
    let raw = header
        .required_bytes_rgba8bpc()
        .saturating_mul(2)
        .saturating_add(header.height() as usize);
    check_image_data(bytes, raw)?;
    let palette = palette_entries(bytes)?;
    let mut buf = vec![0; header.required_bytes_rgba8bpc()];
    let mut image = minipng::decode_png(bytes, &mut buf).map_err(png_error)?;
    if let Some(entries) = palette {
        check_indices(
            image.pixels(),
            image.bytes_per_row(),
            (image.width() as usize, image.height() as usize),
            image.bit_depth() as usize,
            entries,
        )?;
    }
    let channel = matches!(
        image.color_type(),
        minipng::ColorType::GrayAlpha | minipng::ColorType::Rgba
    );
    // A palette may hold transparent entries (`tRNS`).
    let keep = channel || image.color_type() == minipng::ColorType::Indexed;
    image.convert_to_rgba8bpc().map_err(png_error)?;
    let mut values = Vec::with_capacity(n);
    let mut alpha = Alpha {
        alpha: Vec::new(),
        rgb_sum: Vec::new(),
    };
    for px in image.pixels().chunks_exact(4).take(n) {
        let sum = u16::from(px[0]) + u16::from(px[1]) + u16::from(px[2]);
        values.push(over_white(f64::from(sum) / 3.0, px[3]));
        if keep {
            alpha.alpha.push(px[3]);
            alpha.rgb_sum.push(sum);
        }
    }
    if values.len() < n {
        return Err(ImportError::new("image: PNG: truncated frame"));
    }
    Ok((
        Picture {
            width: width as usize,
            height: height as usize,
            max: 255,
            values,
        },
        with_alpha(alpha, channel),
    ))
}

/// The [`Alpha`] of a picture that has an alpha channel (`channel`) or a
/// transparent pixel (a palette's transparent entry), else `None` (also
/// where no sample was kept).
fn with_alpha(alpha: Alpha, channel: bool) -> Option<Alpha> {
    (!alpha.alpha.is_empty() && (channel || alpha.alpha.iter().any(|&a| a < 255))).then_some(alpha)
}

/// The chunks of a PNG after its signature (type, data), up to `IEND` or
/// the first truncated chunk (which the decoder reports).
fn png_chunks(bytes: &[u8]) -> impl Iterator<Item = (&[u8], &[u8])> {
    let mut at = 8_usize;
    std::iter::from_fn(move || {
        let head = bytes.get(at..at.saturating_add(8))?;
        let len = u32::from_be_bytes([head[0], head[1], head[2], head[3]]) as usize;
        let body = bytes.get(at + 8..(at + 8).saturating_add(len))?;
        at = at.saturating_add(12).saturating_add(len);
        Some((&head[4..8], body))
    })
    .take_while(|(kind, _)| *kind != b"IEND")
}

/// The number of entries of an indexed-colour PNG's palette (`None` for
/// another colour type). `minipng` reads a missing `PLTE` chunk, or a pixel
/// past the palette's end, as opaque black: a picture of walls, refused
/// as `every cell is occupied` far from the cause.
///
/// # Errors
/// An indexed picture without a palette.
fn palette_entries(bytes: &[u8]) -> Result<Option<usize>, ImportError> {
    if bytes.get(12..16) != Some(b"IHDR") || bytes.get(25) != Some(&3) {
        return Ok(None);
    }
    png_chunks(bytes)
        .find(|(kind, _)| *kind == b"PLTE")
        .map(|(_, body)| Some(body.len() / 3))
        .ok_or_else(|| {
            ImportError::new(
                "image: PNG: an indexed-colour picture without its palette (no PLTE chunk)",
            )
        })
}

/// Refuses an indexed picture with a pixel past the palette's `entries`:
/// `pixels` are its rows of `row_bytes` bytes, top row first, of
/// `(width, height)` palette indices packed `depth` bits each (as both
/// `minipng` and, untransformed, the `png` crate give them, so every
/// decode of an indexed PNG, interlaced or not, takes this one check).
///
/// # Errors
/// The first such pixel (column, row from the top) and its index.
fn check_indices(
    pixels: &[u8],
    row_bytes: usize,
    (width, height): (usize, usize),
    depth: usize,
    entries: usize,
) -> Result<(), ImportError> {
    if depth == 0 || depth > 8 || entries >= 1 << depth {
        return Ok(());
    }
    let rows = pixels.chunks(row_bytes.max(1));
    for (r, row) in rows.take(height).enumerate() {
        for c in 0..width {
            let bit = c * depth;
            let byte = row.get(bit / 8).copied().unwrap_or(0);
            let index = usize::from(byte >> (8 - depth - bit % 8)) & ((1 << depth) - 1);
            if index >= entries {
                return Err(ImportError(format!(
                    "image: PNG: pixel ({c}, {r}) is palette entry {index}, past the palette's {entries} entries"
                )));
            }
        }
    }
    Ok(())
}

/// Checks the zlib stream of a PNG's `IDAT` chunks with `miniz_oxide`'s
/// inflater before `minipng` reads it: `minipng` 1.0.0 indexes out of
/// bounds (a panic natively, a trap in wasm) on a stream whose Huffman code
/// lengths are over-subscribed, which `miniz_oxide` refuses (it checks each
/// code is complete, as zlib does). The data is inflated through a 32 KiB
/// ring buffer, nothing kept, and at most `limit` bytes of it, so a stream
/// that inflates far past what the picture needs (a "zip bomb") stops there.
///
/// # Errors
/// A corrupt or truncated stream, or one longer than `limit`.
fn check_image_data(bytes: &[u8], limit: usize) -> Result<(), ImportError> {
    use miniz_oxide::inflate::TINFLStatus;
    use miniz_oxide::inflate::core::{DecompressorOxide, decompress, inflate_flags};
    // The chunks after the 8-byte signature: length, type, data, CRC.
    let mut data = Vec::new();
    for (_, body) in png_chunks(bytes).filter(|(kind, _)| *kind == b"IDAT") {
        data.extend_from_slice(body);
    }
    let corrupt = |what: &str| ImportError(format!("image: PNG: corrupt image data ({what})"));
    let mut inflater = DecompressorOxide::new();
    let mut ring = vec![0_u8; 1 << 15];
    let (mut input, mut out_pos, mut total) = (&data[..], 0_usize, 0_usize);
    loop {
        let (status, read, written) = decompress(
            &mut inflater,
            input,
            &mut ring,
            out_pos,
            inflate_flags::TINFL_FLAG_PARSE_ZLIB_HEADER,
        );
        input = input.get(read..).unwrap_or_default();
        out_pos = (out_pos + written) & (ring.len() - 1);
        total = total.saturating_add(written);
        if total > limit {
            return Err(corrupt("it inflates to more than the picture needs"));
        }
        match status {
            TINFLStatus::Done => return Ok(()),
            TINFLStatus::HasMoreOutput => {}
            TINFLStatus::NeedsMoreInput | TINFLStatus::FailedCannotMakeProgress => {
                return Err(corrupt("truncated"));
            }
            TINFLStatus::Adler32Mismatch => return Err(corrupt("checksum mismatch")),
            _ => return Err(corrupt("invalid deflate stream")),
        }
    }
}

/// The brightness (0–255) of a pixel of mean colour `colour` and opacity
/// `alpha` (0–255) composited over white: a transparent pixel is light.
fn over_white(colour: f64, alpha: u8) -> u16 {
    let alpha = f64::from(alpha) / 255.0;
    let v = alpha * colour + (1.0 - alpha) * 255.0;
    v.round().clamp(0.0, 255.0) as u16
}

/// An Adam7-interlaced PNG, which `minipng` does not read, decoded by the
/// `png` crate (native builds only) to the same [`Picture`].
#[cfg(not(target_arch = "wasm32"))]
fn decode_interlaced_png(bytes: &[u8]) -> Result<(Picture, Option<Alpha>), ImportError> {
    let png_error = |e: png::DecodingError| ImportError(format!("image: PNG: {e}"));
    // The whole frame, de-interlaced, with `transformations` applied.
    let read = |transformations| {
        let mut decoder =
            png::Decoder::new_with_limits(Cursor::new(bytes), png::Limits { bytes: PNG_MEMORY });
        decoder.set_transformations(transformations);
        let mut reader = decoder.read_info().map_err(png_error)?;
        let info = reader.info();
        check_size(u64::from(info.width), u64::from(info.height))
            .map_err(|e| ImportError(format!("image: {e}")))?;
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| ImportError::new("image: PNG too large"))?;
        let mut buf = vec![0; size];
        let frame = reader.next_frame(&mut buf).map_err(png_error)?;
        Ok::<_, ImportError>((buf, frame))
    };
    // An indexed picture is first read as its indices, which the `png`
    // crate's expansion to colours would hide, and checked as `minipng`'s
    // are: the same palette rules whichever decoder reads the file.
    if let Some(entries) = palette_entries(bytes)? {
        let (indices, frame) = read(png::Transformations::IDENTITY)?;
        check_indices(
            &indices,
            frame.line_size,
            (frame.width as usize, frame.height as usize),
            frame.bit_depth as usize,
            entries,
        )?;
    }
    let (buf, frame) = read(png::Transformations::normalize_to_color8())?;
    let (width, height) = (u64::from(frame.width), u64::from(frame.height));
    let n = check_size(width, height).map_err(|e| ImportError(format!("image: {e}")))?;
    let samples = frame.color_type.samples();
    let line = frame.line_size;
    let channel = matches!(
        frame.color_type,
        png::ColorType::GrayscaleAlpha | png::ColorType::Rgba
    );
    let mut values = Vec::with_capacity(n);
    let mut alpha = Alpha {
        alpha: Vec::new(),
        rgb_sum: Vec::new(),
    };
    for row in 0..height as usize {
        let Some(scan) = buf.get(row * line..row * line + width as usize * samples) else {
            return Err(ImportError::new("image: PNG: truncated frame"));
        };
        for px in scan.chunks_exact(samples) {
            let (c, a) = if channel {
                let (c, a) = px.split_at(samples - 1);
                (c, a.first().copied().unwrap_or(255))
            } else {
                (px, 255)
            };
            // A grey sample counts as its red, green and blue.
            let sum: u16 = c.iter().map(|&v| u16::from(v)).sum();
            let sum = if c.len() == 1 { 3 * sum } else { sum };
            let grey = c.iter().map(|&v| f64::from(v)).sum::<f64>() / c.len().max(1) as f64;
            values.push(over_white(grey, a));
            if channel {
                alpha.alpha.push(a);
                alpha.rgb_sum.push(sum);
            }
        }
    }
    Ok((
        Picture {
            width: width as usize,
            height: height as usize,
            max: 255,
            values,
        },
        with_alpha(alpha, channel),
    ))
}

/// Writes a picture as a binary PGM (`P5`, 8 bits if `max` < 256).
pub fn write_pgm(picture: &Picture) -> Vec<u8> {
    let mut out = format!(
        "P5\n{} {}\n{}\n",
        picture.width, picture.height, picture.max
    )
    .into_bytes();
    for &v in &picture.values {
        if picture.max < 256 {
            out.push(v.min(255) as u8);
        } else {
            out.extend_from_slice(&v.to_be_bytes());
        }
    }
    out
}

/// The picture of a grid: black (0) for occupied cells, white (255) for
/// free ones, the grid's top row first.
pub fn picture_of(grid: &Occupancy) -> Picture {
    let (w, h) = (grid.width(), grid.height());
    let mut values = Vec::with_capacity(w * h);
    for row in (0..h).rev() {
        for col in 0..w {
            values.push(if grid.get(col, row) { 0 } else { 255 });
        }
    }
    Picture {
        width: w,
        height: h,
        max: 255,
        values,
    }
}

/// Encodes a picture with at most 255 as full brightness as an 8-bit
/// greyscale PNG (native builds only: the `png` crate is not in the wasm
/// build).
///
/// # Errors
/// A picture too large for PNG, or an encoder failure.
#[cfg(not(target_arch = "wasm32"))]
pub fn write_png(picture: &Picture) -> Result<Vec<u8>, ImportError> {
    let mut out = Vec::new();
    let w = u32::try_from(picture.width).map_err(|_| ImportError::new("image: too wide"))?;
    let h = u32::try_from(picture.height).map_err(|_| ImportError::new("image: too tall"))?;
    let mut encoder = png::Encoder::new(&mut out, w, h);
    encoder.set_color(png::ColorType::Grayscale);
    encoder.set_depth(png::BitDepth::Eight);
    let e = |e: png::EncodingError| ImportError(format!("image: PNG: {e}"));
    let mut writer = encoder.write_header().map_err(e)?;
    let data: Vec<u8> = picture.values.iter().map(|&v| v.min(255) as u8).collect();
    writer.write_image_data(&data).map_err(e)?;
    writer.finish().map_err(e)?;
    Ok(out)
}

#[cfg(test)]
#[expect(clippy::unwrap_used, reason = "a test fails by panicking")]
mod tests {
    use super::*;

    /// A PNG chunk's CRC-32 (ISO 3309, the polynomial 0xedb88320
    /// reflected), for the pictures the tests build by hand.
    fn crc(data: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in data {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 {
                    (c >> 1) ^ 0xedb8_8320
                } else {
                    c >> 1
                };
            }
        }
        !c
    }

    #[test]
    fn reads_binary_and_text_pgm() {
        // 3 × 2: top row black, white, grey 100; bottom row white, black, 200.
        let mut p5 = b"P5\n# a comment\n3 2\n255\n".to_vec();
        p5.extend_from_slice(&[0, 255, 100, 255, 0, 200]);
        let p2 = b"P2 3 2 255\n0 255 100\n255 0 200\n";
        for bytes in [&p5[..], &p2[..]] {
            let pic = decode(bytes).unwrap();
            assert_eq!((pic.width, pic.height, pic.max), (3, 2, 255));
            let g = pic.threshold(0.5, false).unwrap();
            // Grid row 1 is the picture's top row.
            assert_eq!(
                (0..3).map(|c| g.get(c, 1)).collect::<Vec<_>>(),
                [true, false, true]
            );
            assert_eq!(
                (0..3).map(|c| g.get(c, 0)).collect::<Vec<_>>(),
                [false, true, false]
            );
            let inverted = pic.threshold(0.5, true).unwrap();
            assert!(!inverted.get(0, 1) && inverted.get(1, 1));
        }
    }

    /// Found by probing: `P52 2 255` was read as a 2 × 2 picture from the
    /// byte after `P5`, and `255#c` took the comment's bytes as pixels. A
    /// comment in a P2 raster (which Netpbm's reader skips) was refused as
    /// `not a pixel value ("#c")`, and after the last value as one too many.
    #[test]
    fn pgm_header_tokens_are_separated() {
        for glued in [
            &b"P52 2 255\n\x00\xff\xff\x00"[..],
            b"P5 2 2 255x\x00\xff\xff\x00",
        ] {
            let e = decode(glued).unwrap_err().to_string();
            assert!(
                e.starts_with("image: PGM header: expected whitespace after"),
                "{e}"
            );
        }
        let pic = decode(b"P5 2 2 255#comment\n\x00\xff\xff\x00").unwrap();
        assert_eq!(pic.values, [0, 255, 255, 0]);
        let pic = decode(b"P2 3 1 255\n255 #c\n 255 0#d\n# end\n").unwrap();
        assert_eq!(pic.values, [255, 255, 0]);
        let pic = decode(b"P2 2 2 255#comment\n0 255 255 0\n").unwrap();
        assert_eq!(pic.values, [0, 255, 255, 0]);
    }

    /// A header word that is not a whole number is named (`P5 -2 2 255`
    /// said `missing width`); a header that ends early is still `missing`.
    #[test]
    fn a_pgm_header_word_that_is_no_number_is_named() {
        for (bytes, message) in [
            (
                &b"P5 -2 2 255\n\x00\x00\x00\x00"[..],
                "image: PGM header: width must be a whole number (got \"-2\")",
            ),
            (
                b"P2 2 x2 255\n0 0 0 0",
                "image: PGM header: height must be a whole number (got \"x2\")",
            ),
            (
                b"P5 2 2 max#c\n",
                "image: PGM header: maximum value must be a whole number (got \"max\")",
            ),
            (b"P5 2 2 #c", "image: PGM header: missing maximum value"),
            (b"P5\n", "image: PGM header: missing width"),
        ] {
            assert_eq!(decode(bytes).unwrap_err().to_string(), message);
        }
    }

    /// Found by the seeded fuzzing in tests/maps.rs: a corrupted 9 × 7 PNG
    /// on which `minipng` 1.0.0 indexed out of bounds (a panic natively, a
    /// trap in wasm). Its image data is refused before `minipng` reads it.
    #[test]
    fn a_png_that_panicked_minipng_is_refused() {
        let hex = concat!(
            "89504e470d0a1a0a0000000d4948445200000009000000070800000000fff038",
            "bc0000002649444154789c3dca81090000083635353335300dff7fb9a2324198",
            "a090d8c4805dcdce135ffb0c383258ea7a0517300dff7fb9a2324198a090d8c4",
            "805dcdce135ffb0c383258ea7a05170a26477f0000000049454e44ae426082",
        );
        let bytes: Vec<u8> = (0..hex.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap())
            .collect();
        let e = decode(&bytes).unwrap_err().to_string();
        assert!(e.starts_with("image: PNG: corrupt image data"), "{e}");
    }

    #[test]
    fn a_binary_pgm_whose_header_lines_end_in_crlf() {
        // 3 × 2 pixels; the CRLF file's `\n` after `255\r` is not a pixel.
        let raster = [0_u8, 255, 10, 255, 0, 13];
        let lf = [&b"P5\n3 2\n255\n"[..], &raster].concat();
        let crlf = [&b"P5\r\n3 2\r\n255\r\n"[..], &raster].concat();
        let (a, b) = (decode(&lf).unwrap(), decode(&crlf).unwrap());
        assert_eq!(b.values, vec![0, 255, 10, 255, 0, 13]);
        assert_eq!(a.values, b.values);
        // A raster exactly as long as the picture after a lone `\r` is
        // read as the format says: its first byte, `\n` (10), is a pixel.
        let spec = [&b"P5\r3 2\r255\r\n"[..], &raster[..5]].concat();
        assert_eq!(decode(&spec).unwrap().values, vec![10, 0, 255, 10, 255, 0]);
        // 16 bits: two bytes a pixel.
        let wide = [&b"P5\r\n2 1\r\n65535\r\n"[..], &[1, 0, 0, 2]].concat();
        assert_eq!(decode(&wide).unwrap().values, vec![256, 2]);
    }

    #[test]
    fn sixteen_bit_pgm() {
        let mut p5 = b"P5 2 1 65535\n".to_vec();
        p5.extend_from_slice(&[0x00, 0x10, 0xff, 0x00]);
        let pic = decode(&p5).unwrap();
        assert_eq!(pic.values, [0x0010, 0xff00]);
        let g = pic.threshold(0.5, false).unwrap();
        assert!(g.get(0, 0) && !g.get(1, 0));
    }

    #[test]
    fn png_round_trip() {
        let mut g = Occupancy::new(5, 3).unwrap();
        g.set(0, 0, true);
        g.set(4, 2, true);
        g.set(2, 1, true);
        let png = write_png(&picture_of(&g)).unwrap();
        let back = decode(&png).unwrap().threshold(0.5, false).unwrap();
        assert_eq!(back, g);
        let pgm = write_pgm(&picture_of(&g));
        assert_eq!(decode(&pgm).unwrap().threshold(0.5, false).unwrap(), g);
    }

    /// A `w` × `h` PNG of `color` at `depth` with pseudo-random samples
    /// (fixed seed) and, for indexed pictures, a palette with transparency.
    fn random_png(color: png::ColorType, depth: png::BitDepth, w: u32, h: u32) -> Vec<u8> {
        let bits = color.samples() * depth as usize;
        let row = (w as usize * bits).div_ceil(8);
        let mut state = 0x2545_f491_u32;
        let mut data = vec![0u8; row * h as usize];
        for b in &mut data {
            state ^= state << 13;
            state ^= state >> 17;
            state ^= state << 5;
            *b = (state >> 24) as u8;
        }
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(color);
        encoder.set_depth(depth);
        if color == png::ColorType::Indexed {
            let palette: Vec<u8> = (0..=255u8)
                .flat_map(|i| [i, i.wrapping_mul(7), 255 - i])
                .collect();
            encoder.set_palette(palette);
            encoder.set_trns((0..=255u8).map(|i| i.wrapping_mul(13)).collect::<Vec<u8>>());
        }
        let mut writer = encoder.write_header().unwrap();
        writer.write_image_data(&data).unwrap();
        writer.finish().unwrap();
        out
    }

    #[test]
    fn minipng_decodes_as_the_png_crate() {
        use png::BitDepth::{Eight, Four, One, Sixteen, Two};
        use png::ColorType::{Grayscale, GrayscaleAlpha, Indexed, Rgb, Rgba};
        let cases = [
            (Grayscale, [One, Two, Four, Eight, Sixteen].as_slice()),
            (Indexed, &[One, Two, Four, Eight]),
            (Rgb, &[Eight, Sixteen]),
            (GrayscaleAlpha, &[Eight, Sixteen]),
            (Rgba, &[Eight, Sixteen]),
        ];
        for (color, depths) in cases {
            for &depth in depths {
                // Odd sizes: rows that end inside a byte.
                for (w, h) in [(7, 5), (1, 1), (33, 2)] {
                    let bytes = random_png(color, depth, w, h);
                    let ours = decode(&bytes).unwrap();
                    let reference = decode_interlaced_png(&bytes).unwrap().0;
                    assert_eq!(ours, reference, "{color:?} {depth:?} {w} x {h}");
                }
            }
        }
    }

    #[test]
    fn interlaced_png_is_decoded_natively() {
        // A 1 × 1 picture's only pixel is Adam7 pass 1, so the raster of the
        // non-interlaced file is also the interlaced one: set the IHDR's
        // interlace byte and its CRC.
        let mut bytes = random_png(png::ColorType::Grayscale, png::BitDepth::Eight, 1, 1);
        let ihdr = 8 + 8..8 + 8 + 13;
        bytes[ihdr.end - 1] = 1;
        let sum = crc(&bytes[ihdr.start - 4..ihdr.end]);
        bytes[ihdr.end..ihdr.end + 4].copy_from_slice(&sum.to_be_bytes());
        assert!(matches!(
            minipng::decode_png_header(&bytes),
            Err(minipng::Error::UnsupportedInterlace)
        ));
        let plain = random_png(png::ColorType::Grayscale, png::BitDepth::Eight, 1, 1);
        assert_eq!(decode(&bytes).unwrap(), decode(&plain).unwrap());
    }

    /// An indexed picture without a palette, or with a pixel past its
    /// palette, is refused: `minipng` read both as opaque black (walls),
    /// so `every cell is occupied` or a wall that is not in the picture.
    #[test]
    fn an_indexed_png_needs_a_palette_covering_its_pixels() {
        let encode = |depth: png::BitDepth, palette: Option<Vec<u8>>, data: &[u8], w: u32| {
            let mut out = Vec::new();
            let mut encoder = png::Encoder::new(&mut out, w, 2);
            encoder.set_color(png::ColorType::Indexed);
            encoder.set_depth(depth);
            if let Some(p) = palette {
                encoder.set_palette(p);
            }
            let mut writer = encoder.write_header().unwrap();
            writer.write_image_data(data).unwrap();
            writer.finish().unwrap();
            out
        };
        let black_white = vec![0, 0, 0, 255, 255, 255];
        // 8 bits: 3 × 2 pixels, the last one index 2 of a 2-entry palette.
        let ok = encode(
            png::BitDepth::Eight,
            Some(black_white.clone()),
            &[0, 1, 1, 1, 1, 1],
            3,
        );
        assert_eq!(decode(&ok).unwrap().values, [0, 255, 255, 255, 255, 255]);
        let past = encode(
            png::BitDepth::Eight,
            Some(black_white.clone()),
            &[0, 1, 1, 1, 1, 2],
            3,
        );
        assert_eq!(
            decode(&past).unwrap_err().to_string(),
            "image: PNG: pixel (2, 1) is palette entry 2, past the palette's 2 entries"
        );
        // 2 bits: 5 pixels a row, packed; index 3 at column 4 of row 0.
        let packed = encode(
            png::BitDepth::Two,
            Some(black_white.clone()),
            &[0b0101_0101, 0b1100_0000, 0, 0],
            5,
        );
        assert_eq!(
            decode(&packed).unwrap_err().to_string(),
            "image: PNG: pixel (4, 0) is palette entry 3, past the palette's 2 entries"
        );
        let full = encode(
            png::BitDepth::Two,
            Some([black_white.clone(), black_white].concat()),
            &[0b0101_0101, 0b1100_0000, 0, 0],
            5,
        );
        assert_eq!(decode(&full).unwrap().values[4], 255);
        refused_without_its_palette(&ok);
    }

    /// `png`, an indexed-colour PNG, with its PLTE chunk cut out (encoders
    /// insist on one), is refused for want of it. The palette must be the
    /// two entries black and white (6 bytes).
    fn refused_without_its_palette(png: &[u8]) {
        let mut bytes = png.to_vec();
        let at = bytes.windows(4).position(|w| w == b"PLTE").unwrap() - 4;
        bytes.drain(at..at + 12 + 6);
        assert_eq!(
            decode(&bytes).unwrap_err().to_string(),
            "image: PNG: an indexed-colour picture without its palette (no PLTE chunk)"
        );
    }

    /// An Adam7-interlaced, 8-bit indexed PNG of `w` × `h` pixels
    /// (`indices` row-major, top row first), written by hand: the `png`
    /// crate's encoder does not interlace. The image data is one stored
    /// (uncompressed) deflate block.
    fn interlaced_indexed_png(w: usize, h: usize, palette: &[u8], indices: &[u8]) -> Vec<u8> {
        const PASSES: [(usize, usize, usize, usize); 7] = [
            (0, 0, 8, 8),
            (4, 0, 8, 8),
            (0, 4, 4, 8),
            (2, 0, 4, 4),
            (0, 2, 2, 4),
            (1, 0, 2, 2),
            (0, 1, 1, 2),
        ];
        let mut raw = Vec::new();
        for (x0, y0, dx, dy) in PASSES {
            if x0 >= w || y0 >= h {
                continue;
            }
            for y in (y0..h).step_by(dy) {
                raw.push(0);
                raw.extend((x0..w).step_by(dx).map(|x| indices[y * w + x]));
            }
        }
        let (mut a, mut b) = (1_u32, 0_u32);
        for &v in &raw {
            a = (a + u32::from(v)) % 65521;
            b = (b + a) % 65521;
        }
        let len = u16::try_from(raw.len()).unwrap();
        let mut zlib = vec![0x78, 0x01, 0x01];
        zlib.extend(len.to_le_bytes());
        zlib.extend((!len).to_le_bytes());
        zlib.extend(&raw);
        zlib.extend(((b << 16) | a).to_be_bytes());
        let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
        let mut chunk = |kind: &[u8], body: &[u8]| {
            out.extend(u32::try_from(body.len()).unwrap().to_be_bytes());
            let typed = [kind, body].concat();
            out.extend(&typed);
            out.extend(crc(&typed).to_be_bytes());
        };
        let (w32, h32) = (u32::try_from(w).unwrap(), u32::try_from(h).unwrap());
        let ihdr = [&w32.to_be_bytes()[..], &h32.to_be_bytes(), &[8, 3, 0, 0, 1]].concat();
        chunk(b"IHDR", &ihdr);
        chunk(b"PLTE", palette);
        chunk(b"IDAT", &zlib);
        chunk(b"IEND", &[]);
        out
    }

    /// The interlaced path (the `png` crate, native only) refuses what the
    /// `minipng` path refuses: a pixel past the palette, found at its
    /// place in the picture (not in its pass), and a missing palette. The
    /// `png` crate decoded a pixel past the palette without a complaint.
    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn an_interlaced_indexed_png_needs_a_palette_covering_its_pixels() {
        let black_white = [0, 0, 0, 255, 255, 255];
        let (w, h) = (11, 9);
        let mut indices = vec![1_u8; w * h];
        indices[0] = 0;
        let ok = interlaced_indexed_png(w, h, &black_white, &indices);
        assert!(matches!(
            minipng::decode_png_header(&ok),
            Err(minipng::Error::UnsupportedInterlace)
        ));
        let picture = decode(&ok).unwrap();
        assert_eq!((picture.width, picture.height), (w, h));
        assert_eq!(picture.values[..3], [0, 255, 255]);
        assert!(picture.values[1..].iter().all(|&v| v == 255));
        // Every place of the picture, so every Adam7 pass.
        for at in [1, 4, 7 * w + 3, w * h - 1, 5 * w + 6] {
            let mut past = indices.clone();
            past[at] = 7;
            let bytes = interlaced_indexed_png(w, h, &black_white, &past);
            assert_eq!(
                decode(&bytes).unwrap_err().to_string(),
                format!(
                    "image: PNG: pixel ({}, {}) is palette entry 7, past the palette's 2 entries",
                    at % w,
                    at / w
                )
            );
        }
        refused_without_its_palette(&ok);
    }

    #[test]
    fn bad_pictures_are_refused() {
        let cases: [(&[u8], &str); 10] = [
            (b"GIF89a", "not a PGM"),
            (b"P2 2 1 10\n3 1 4\n", "more than the 2 × 1 pixel values"),
            (b"P2 1 2 10\n3\n1\n\n5 9\n", "extra \"5\""),
            (b"P5\n3 2\n255\n\x00\x00", "truncated"),
            (b"P5\n3\n", "missing height"),
            (b"P5\n0 0\n255\n", "width: must be"),
            (b"P5\n100000 100000\n255\n", "too large"),
            (b"P5\n1 1\n0\n\x00", "maximum value"),
            (b"P2 2 1 10\n3 11\n", "exceeds"),
            (b"\x89PNG\r\n\x1a\n\x00\x00", "PNG"),
        ];
        for (bytes, expected) in cases {
            let e = decode(bytes).unwrap_err().to_string();
            assert!(e.contains(expected), "{bytes:?}: {e}");
            assert!(!e.contains('\n'), "{e}");
        }
    }
}
