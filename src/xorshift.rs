//! Marsaglia's xorshift64 (shifts 13, 7, 17; "Xorshift RNGs", J. Stat.
//! Softw. 8(14), 2003): the tests' small deterministic source of raw
//! 64-bit draws, where a test wants many cheap random worlds or inputs
//! without the simulation's generator.
//!
//! Test code only, written once for three kinds of crate: the library's
//! unit tests (`crate::xorshift64`), the binary's (the CLI's parser test)
//! and the integration tests that draw from it, which include this file
//! (`#[path = "../src/xorshift.rs"] mod xorshift;`): none of them can reach
//! another's test items.

/// The stream of draws from `state` (nonzero; zero stays zero).
pub(crate) fn xorshift64(mut state: u64) -> impl FnMut() -> u64 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    }
}
