#!/usr/bin/env bash
# Builds the wasm package into www/pkg/ (munav.js, node.js, munav_bindgen.js,
# munav_bg.wasm and their .d.ts; git-ignored):
# cargo (profile wasm-release: the crate at opt-level 2, its dependencies at
# "z", one codegen unit, no LTO; Cargo.toml), binaryen's wasm-opt -Oz
# --converge --low-memory-unused --zero-filled-memory when installed, then
# the wasm-bindgen CLI (--target web, without the name and producers
# sections). Checks
# that the package loads and runs under Node and that the module names no
# directory of this machine, and prints the raw and gzipped
# size of the .wasm.
set -euo pipefail

cd "$(dirname "$0")/.."

OUT=www/pkg
PROFILE=wasm-release
# binaryen's passes; WASM_OPT_FLAGS=-Os etc. to compare (docs/PERFORMANCE.md).
# --low-memory-unused: nothing reads or writes the first KiB of
# memory (wasm-ld puts the 1 MiB stack first, growing down towards 0, and
# the data above it; only a stack overflow, which wasm32 does not guard
# against anyway, would reach it), so binaryen may fold constant offsets
# into loads and stores; --zero-filled-memory: the module defines its own
# memory (not imported), which starts zeroed. -Oz --converge and the two
# assumptions saved 2.5 kB gzipped at the same speed (measured 24 Dec 2026).
WASM_OPT_FLAGS=${WASM_OPT_FLAGS:--Oz --converge --low-memory-unused --zero-filled-memory}
WASM=${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/$PROFILE/munav.wasm
OPT=${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/$PROFILE/munav.opt.wasm

scripts/wasm-cargo.sh build --lib --profile "$PROFILE"

# wasm-bindgen writes munav.js and munav_bg.wasm from INPUT; the glue then
# moves to munav_bindgen.js and the package's own entries, npm/entries/ (the same
# files the npm package carries: scripts/build-npm.mjs), take its place:
# munav.js re-exports it, adding `memory` (docs/JS_API.md): a Rust export of
# that name would clash with the wasm file's own `memory` export
# (wasm-bindgen issue 1116), so the binding exports `wasmMemory` and munav.js
# re-exports it as `memory`; node.js is the same API instantiated at import
# under Node.
bindgen() {
    mkdir -p "$OUT"
    # The name section (function names for stack traces; wasm-opt has
    # already dropped those of the Rust code) and the producers section are
    # not needed to run: 0.5 kB gzipped.
    wasm-bindgen --target web --remove-name-section --remove-producers-section \
        --out-dir "$OUT" --out-name munav "$1"
    mv "$OUT/munav.js" "$OUT/munav_bindgen.js"
    mv "$OUT/munav.d.ts" "$OUT/munav_bindgen.d.ts"
    cp npm/entries/munav.js npm/entries/munav.d.ts npm/entries/node.js npm/entries/node.d.ts "$OUT/"
}

# Loads the package under Node (its Node entry, which finds the wasm file
# next to itself) and runs a short simulation.
smoke() {
    node --input-type=module -e "
        const m = await import('./$OUT/node.js');
        const sim = new m.Simulation(m.preset('empty', {}), 'munav');
        if (sim.step(10) !== 10 || !(m.memory().buffer.byteLength > 0)) throw new Error('bad run');
        sim.free();
    "
}

# wasm-opt runs before wasm-bindgen: binaryen 108 (Debian 12) mistypes the
# externref table that wasm-bindgen adds, and the module then fails to load.
# The features are those rustc's wasm32 target enables by default.
optimised=0
if command -v wasm-opt >/dev/null 2>&1; then
    # shellcheck disable=SC2086 # WASM_OPT_FLAGS is a list of flags
    if wasm-opt $WASM_OPT_FLAGS --enable-bulk-memory --enable-mutable-globals \
        --enable-nontrapping-float-to-int --enable-sign-ext \
        --enable-reference-types --enable-multivalue \
        "$WASM" -o "$OPT"; then
        bindgen "$OPT"
        if smoke; then
            optimised=1
        else
            echo "build-wasm: the wasm-opt output does not load; building without it" >&2
        fi
    else
        echo "build-wasm: wasm-opt failed; building without it" >&2
    fi
else
    echo "build-wasm: wasm-opt not installed; skipping size optimisation" >&2
fi
if [ "$optimised" = 0 ]; then
    bindgen "$WASM"
    smoke
fi

# The module is published (npm package, page): it must not name this
# machine's directories (scripts/wasm-cargo.sh remaps the cargo home).
for dir in "${CARGO_HOME:-${HOME:-}/.cargo}" "${HOME:-}" "$PWD"; do
    if [ "${#dir}" -gt 1 ] && grep -qF "$dir/" "$OUT/munav_bg.wasm"; then
        echo "build-wasm: $OUT/munav_bg.wasm contains the path $dir/ of this machine" >&2
        exit 1
    fi
done

# The example maps, for the page's "open example map" menu (www/maps.js).
mkdir -p "$OUT/maps"
cp examples/maps/* "$OUT/maps/"

raw=$(wc -c <"$OUT/munav_bg.wasm")
gz=$(gzip -9 -c "$OUT/munav_bg.wasm" | wc -c)
printf 'www/pkg/munav_bg.wasm: %d bytes raw, %d bytes gzipped (gzip -9)%s\n' \
    "$raw" "$gz" "$([ "$optimised" = 1 ] && echo ", wasm-opt $WASM_OPT_FLAGS" || echo ', not wasm-opt optimised')"
