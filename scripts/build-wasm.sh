#!/usr/bin/env bash
# Builds the wasm package into www/pkg/ (munav.js + munav_bg.wasm, git-ignored):
# cargo (profile wasm-release: opt-level "s", LTO, one codegen unit), then the
# wasm-bindgen CLI (--target web), then binaryen's wasm-opt -Os when installed.
# Prints the raw and gzipped size of the .wasm.
set -euo pipefail

cd "$(dirname "$0")/.."

OUT=www/pkg
PROFILE=wasm-release
WASM=target/wasm32-unknown-unknown/$PROFILE/munav.wasm

scripts/wasm-cargo.sh build --lib --profile "$PROFILE"

mkdir -p "$OUT"
wasm-bindgen --target web --out-dir "$OUT" --out-name munav "$WASM"

if command -v wasm-opt >/dev/null 2>&1; then
    # The features rustc's wasm32 target enables by default; binaryen must
    # be told, or it refuses them.
    if wasm-opt -Os --enable-bulk-memory --enable-mutable-globals \
        --enable-nontrapping-float-to-int --enable-sign-ext \
        --enable-reference-types --enable-multivalue \
        "$OUT/munav_bg.wasm" -o "$OUT/munav_bg.opt.wasm"; then
        mv "$OUT/munav_bg.opt.wasm" "$OUT/munav_bg.wasm"
    else
        rm -f "$OUT/munav_bg.opt.wasm"
        echo "build-wasm: wasm-opt failed; keeping the unoptimised module" >&2
    fi
else
    echo "build-wasm: wasm-opt not installed; skipping size optimisation" >&2
fi

raw=$(wc -c <"$OUT/munav_bg.wasm")
gz=$(gzip -9 -c "$OUT/munav_bg.wasm" | wc -c)
printf 'www/pkg/munav_bg.wasm: %d bytes raw, %d bytes gzipped (gzip -9)\n' "$raw" "$gz"
