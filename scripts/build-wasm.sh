#!/usr/bin/env bash
# Builds the wasm package into www/pkg/ (git-ignored): two modules from the
# one crate, each a cargo build of one feature (Cargo.toml [features]):
#   wasm-core -> munav_bg.wasm + munav_bindgen.js: what the page needs to
#                start (presets, validation, Simulation);
#   wasm-maps -> munav_maps_bg.wasm + munav_maps_bindgen.js: importMap,
#                parseScen, shortestLength, which the package's entries
#                (npm/entries/munav.js, node.js) load on first use;
# plus those entries (munav.js, node.js, their .d.ts and the maps-loader.js
# they share). Each module:
# cargo (profile wasm-release: the crate at opt-level 2 with an inlining
# threshold of 180, its dependencies at "s", one codegen unit, no LTO;
# Cargo.toml), binaryen's wasm-opt -Oz
# --converge --low-memory-unused --zero-filled-memory when installed, then
# the wasm-bindgen CLI (--target web, without the name and producers
# sections). Checks
# that the package loads and runs under Node (both modules) and that the
# modules name no directory of this machine, and prints the raw and gzipped
# size of each .wasm.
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
DIR=${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/$PROFILE
WASM=$DIR/munav.wasm

# LLVM's inlining threshold for the crate's own code (cargo rustc passes it
# to this crate only; the dependencies keep their profile's): 180 instead of
# opt-level 2's 225. The core module is 1.5 kB gzip smaller (150,319 ->
# 148,814 B at f53cbeb) with the same steps per CPU second under Node
# (bench/wasm-native.mjs; docs/PERFORMANCE.md). Smaller thresholds shrink it
# further but slow Bug2 (120: -2.0 kB, Bug2 about 5 % slower; 50: -4.7 kB,
# 10-20 % slower), and the size does not fall monotonically between 140 and
# 225 (inlining decisions move in steps), so the value is a measured point.
INLINE_THRESHOLD=${INLINE_THRESHOLD:-180}

# The two modules (cargo writes both to $WASM, so each is copied away):
# $DIR/munav_core.wasm and $DIR/munav_maps.wasm.
for module in core maps; do
    scripts/wasm-cargo.sh rustc --lib --profile "$PROFILE" --no-default-features --features "wasm-$module" \
        -- -C "llvm-args=-inline-threshold=$INLINE_THRESHOLD"
    cp "$WASM" "$DIR/munav_$module.wasm"
done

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
    # The maps module: its glue fetches munav_maps_bg.wasm from next to
    # itself (the entries import it only when a map function is called).
    wasm-bindgen --target web --remove-name-section --remove-producers-section \
        --out-dir "$OUT" --out-name munav_maps "$2"
    mv "$OUT/munav_maps.js" "$OUT/munav_maps_bindgen.js"
    mv "$OUT/munav_maps.d.ts" "$OUT/munav_maps_bindgen.d.ts"
    cp npm/entries/munav.js npm/entries/munav.d.ts npm/entries/node.js npm/entries/node.d.ts npm/entries/maps-loader.js "$OUT/"
}

# Loads the package under Node (its Node entry, which finds the wasm files
# next to itself), runs a short simulation and calls the maps module.
smoke() {
    node --input-type=module -e "
        const m = await import('./$OUT/node.js');
        const scenario = m.preset('empty', {});
        const sim = new m.Simulation(scenario, 'munav');
        if (sim.step(10) !== 10 || !(m.memory().buffer.byteLength > 0)) throw new Error('bad run');
        sim.free();
        const map = await m.importMap('type octile\\nheight 1\\nwidth 2\\nmap\\n..\\n', 'movingai');
        if (map.obstacles[0].width !== 2 || !((await m.shortestLength(scenario)) > 0)) throw new Error('bad maps module');
    "
}

# wasm-opt runs before wasm-bindgen: binaryen 108 (Debian 12) mistypes the
# externref table that wasm-bindgen adds, and the module then fails to load.
# The features are those rustc's wasm32 target enables by default.
optimised=0
if command -v wasm-opt >/dev/null 2>&1; then
    ok=1
    for module in core maps; do
        # shellcheck disable=SC2086 # WASM_OPT_FLAGS is a list of flags
        wasm-opt $WASM_OPT_FLAGS --enable-bulk-memory --enable-mutable-globals \
            --enable-nontrapping-float-to-int --enable-sign-ext \
            --enable-reference-types --enable-multivalue \
            "$DIR/munav_$module.wasm" -o "$DIR/munav_$module.opt.wasm" || ok=0
    done
    if [ "$ok" = 1 ]; then
        bindgen "$DIR/munav_core.opt.wasm" "$DIR/munav_maps.opt.wasm"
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
    bindgen "$DIR/munav_core.wasm" "$DIR/munav_maps.wasm"
    smoke
fi

# The modules are published (npm package, page): they must not name this
# machine's directories (scripts/wasm-cargo.sh remaps the cargo home).
for wasm in "$OUT/munav_bg.wasm" "$OUT/munav_maps_bg.wasm"; do
    for dir in "${CARGO_HOME:-${HOME:-}/.cargo}" "${HOME:-}" "$PWD"; do
        if [ "${#dir}" -gt 1 ] && grep -qF "$dir/" "$wasm"; then
            echo "build-wasm: $wasm contains the path $dir/ of this machine" >&2
            exit 1
        fi
    done
done

# The example maps, for the page's "open example map" menu (www/maps.js).
mkdir -p "$OUT/maps"
cp examples/maps/* "$OUT/maps/"

for wasm in "$OUT/munav_bg.wasm" "$OUT/munav_maps_bg.wasm"; do
    raw=$(wc -c <"$wasm")
    gz=$(gzip -9 -c "$wasm" | wc -c)
    printf '%s: %d bytes raw, %d bytes gzipped (gzip -9)%s\n' \
        "$wasm" "$raw" "$gz" "$([ "$optimised" = 1 ] && echo ", wasm-opt $WASM_OPT_FLAGS" || echo ', not wasm-opt optimised')"
done
