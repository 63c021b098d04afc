//! The CLI's argument parsing (`src/cli/`), in process: any argument list
//! parses or is refused with a one-line message; nothing panics. Only the
//! parser runs (no command is executed).
#![no_main]

#[path = "../../src/cli/mod.rs"]
#[expect(dead_code, reason = "only the parser is fuzzed")]
mod cli;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let args = std::iter::once(std::ffi::OsString::from("munav"))
        .chain(data.split(|&b| b == 0).map(|w| {
            std::ffi::OsString::from(String::from_utf8_lossy(w).into_owned())
        }));
    if let Err(message) = cli::check_args(args) {
        assert!(!message.contains('\n'), "{message}");
    }
});
