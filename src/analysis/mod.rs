//! What is computed *about* runs rather than during them: the shortest-path
//! yardstick, the yardstick of a planner that knows its position and maps
//! what it senses ([`explorer`]), the experiment harness behind `munav
//! experiments` (native only) and the SVG drawings of worlds and
//! trajectories.

#[cfg(not(target_arch = "wasm32"))]
pub mod experiments;
pub mod explorer;
pub mod shortest;
pub mod svg;

/// Writes a file through a temporary one: `write` fills a new file beside
/// `path` (`.NAME.munav-PID.tmp`), which is renamed over `path` once
/// `write` succeeds, so a write that fails (a full disk, a file-size limit)
/// leaves the file that was there as it was, and no partial one. Through a
/// symbolic link, the file it names is replaced. For regular files: the
/// caller writes a device or pipe directly. Used by `munav experiments`
/// (RESULTS.md, figures) and `munav run --trace`.
#[cfg(not(target_arch = "wasm32"))]
pub fn replace_file<T>(
    path: &std::path::Path,
    write: impl FnOnce(std::fs::File) -> std::io::Result<T>,
) -> std::io::Result<T> {
    let target = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    let name = target.file_name().unwrap_or_default().to_string_lossy();
    let temp = target.with_file_name(format!(".{name}.munav-{}.tmp", std::process::id()));
    let written = std::fs::File::create_new(&temp)
        .and_then(write)
        .and_then(|value| {
            std::fs::rename(&temp, &target)?;
            Ok(value)
        });
    if written.is_err() {
        let _ = std::fs::remove_file(&temp);
    }
    written
}
