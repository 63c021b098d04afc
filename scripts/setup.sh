#!/usr/bin/env bash
# Installs everything a fresh machine lacks to build, test and serve munav.
# Idempotent: each step checks first and does nothing when already satisfied.
#
#   1. the wasm32-unknown-unknown standard library: `rustup target add`, or,
#      where that cannot download, Debian's rustc-web/cargo-web with the
#      standard library source (the route is chosen by scripts/wasm-cargo.sh);
#   2. the wasm-bindgen CLI (and wasm-bindgen-test-runner) at exactly the
#      version of the wasm-bindgen crate in Cargo.lock;
#   3. Node packages (`npm ci`) when package.json exists;
#   4. Chromium (Debian's package) for the browser tests, when package.json exists;
#   5. binaryen's wasm-opt (optional: the build works without it, larger).
#
# Needs root (or sudo) for apt-get. SKIP_BROWSER=1 skips Chromium.
set -euo pipefail

cd "$(dirname "$0")/.."

log() { printf 'setup: %s\n' "$*" >&2; }

if [ "$(id -u)" -eq 0 ]; then
    SUDO=()
elif command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
else
    SUDO=()
fi

APT_UPDATED=0
apt_install() {
    if ! command -v apt-get >/dev/null 2>&1; then
        log "apt-get not available; cannot install $*"
        return 1
    fi
    if [ "$APT_UPDATED" -eq 0 ]; then
        log "apt-get update"
        "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
        APT_UPDATED=1
    fi
    log "apt-get install $*"
    "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
}

# 1. The wasm32 target.
if [ "$(scripts/wasm-cargo.sh --route)" = none ]; then
    if command -v rustup >/dev/null 2>&1 && rustup target add wasm32-unknown-unknown; then
        log "wasm32 target installed with rustup"
    else
        log "rustup cannot install the wasm32 target; falling back to Debian's rustc-web"
        apt_install rustc-web cargo-web rust-web-src rust-web-clippy lld-19
    fi
fi
route=$(scripts/wasm-cargo.sh --route)
if [ "$route" = none ]; then
    log "error: no wasm32 toolchain after setup"
    exit 1
fi
log "wasm32 toolchain: $route"

# 2. The wasm-bindgen CLI, matching Cargo.lock.
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ -z "$want" ]; then
    log "error: no wasm-bindgen in Cargo.lock"
    exit 1
fi
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ] || ! command -v wasm-bindgen-test-runner >/dev/null 2>&1; then
    # An install of the same version may already be running (another shell,
    # another checkout): wait for it instead of building twice.
    while pgrep -f "cargo install wasm-bindgen-cli" >/dev/null 2>&1; do
        log "waiting for a running 'cargo install wasm-bindgen-cli'"
        sleep 15
    done
    have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
    if [ "$have" != "$want" ] || ! command -v wasm-bindgen-test-runner >/dev/null 2>&1; then
        log "cargo install wasm-bindgen-cli --version $want (takes a few minutes)"
        # Without --locked: a locked dependency version of the CLI is not served.
        cargo install wasm-bindgen-cli --version "$want" --force
    fi
fi
log "wasm-bindgen $(wasm-bindgen --version | awk '{ print $2 }')"

# 3. Node packages.
if [ -f package.json ]; then
    if ! command -v npm >/dev/null 2>&1; then
        apt_install nodejs npm
    fi
    stamp=node_modules/.munav-setup-stamp
    sum=$(cat package.json package-lock.json 2>/dev/null | sha256sum | cut -d' ' -f1)
    if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$sum" ]; then
        if [ -f package-lock.json ]; then
            log "npm ci"
            npm ci --no-audit --no-fund
        else
            log "npm install (no package-lock.json)"
            npm install --no-audit --no-fund
        fi
        echo "$sum" >"$stamp"
    fi
fi

# 4. Chromium for the browser tests.
if [ -f package.json ] && [ "${SKIP_BROWSER:-0}" != 1 ] && ! command -v chromium >/dev/null 2>&1; then
    apt_install chromium
fi

# 5. wasm-opt (optional).
if ! command -v wasm-opt >/dev/null 2>&1; then
    apt_install binaryen || log "binaryen unavailable; the wasm will not be size-optimised"
fi

log "done"
