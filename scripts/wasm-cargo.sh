#!/usr/bin/env bash
# Runs `cargo SUBCOMMAND ARGS...` for the wasm32-unknown-unknown target with
# whichever toolchain this machine has for it. This is the one place that
# knows the two routes (see ../shared/TOOLCHAIN.md of the project):
#
#   rustup: the active toolchain has the wasm32 standard library
#           (`rustup target add wasm32-unknown-unknown` worked);
#   debian: Debian's rustc-web / cargo-web 1.96 in /usr/bin build the standard
#           library from source (rust-web-src) with -Zbuild-std and link with
#           lld-19's wasm-ld.
#
# scripts/setup.sh installs one of them. MUNAV_WASM_ROUTE=rustup|debian forces
# a route; `scripts/wasm-cargo.sh --route` prints the route that would be used.
set -euo pipefail

TARGET=wasm32-unknown-unknown

route() {
    if [ -n "${MUNAV_WASM_ROUTE:-}" ]; then
        echo "$MUNAV_WASM_ROUTE"
        return
    fi
    local libdir
    if libdir=$(rustc --print target-libdir --target "$TARGET" 2>/dev/null) \
        && compgen -G "$libdir/libstd-*.rlib" >/dev/null; then
        echo rustup
    elif [ -x /usr/bin/rustc ] && [ -x /usr/bin/cargo ] && [ -d /usr/lib/rustlib/src/rust/library ]; then
        echo debian
    else
        echo none
    fi
}

if [ "${1:-}" = "--route" ]; then
    route
    exit 0
fi

if [ $# -lt 1 ]; then
    echo "usage: $0 SUBCOMMAND [ARGS...] | --route" >&2
    exit 2
fi
sub=$1
shift

# Panic messages carry the source path of the code that panics, and the
# .wasm ships in the npm package: dependencies' paths under this machine's
# cargo home are written as /cargo/... (the crate's own are relative, the
# standard library's are /rustc/<commit>/...). scripts/build-wasm.sh checks
# that no path of the machine is left in the module.
export RUSTFLAGS="${RUSTFLAGS:+$RUSTFLAGS }--remap-path-prefix=${CARGO_HOME:-${HOME:-}/.cargo}=/cargo"

case "$(route)" in
rustup)
    exec cargo "$sub" --target "$TARGET" "$@"
    ;;
debian)
    # /usr/bin first so that cargo finds Debian's cargo-clippy and rustdoc,
    # not rustup's proxies; the wasm-bindgen CLI stays reachable in ~/.cargo/bin.
    PATH="/usr/bin:$PATH" RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 \
        exec /usr/bin/cargo "$sub" --target "$TARGET" \
        -Zbuild-std=std,panic_abort \
        --config "target.$TARGET.linker=\"wasm-ld-19\"" "$@"
    ;;
*)
    echo "error: no toolchain for $TARGET; run scripts/setup.sh first" >&2
    exit 1
    ;;
esac
