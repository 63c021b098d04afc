# The two commands a newcomer needs:
#   make demo   set up, build the wasm package and serve the demo on 127.0.0.1:$(PORT)
#   make test   set up and run every check and test
# and, for development:
#   make build  set up and build the wasm package into www/pkg/
#   make bench  build, then benchmark the wasm module under Node
#   make bench-ratio  build, then the wasm module against the native build
#               (interleaved rounds, wall clock and CPU time)
#   make bench-page  build, then benchmark the demo page in headless Chromium
#   make package  build, then pack the npm package into target/npm/ and list
#               the files the crate would carry (cargo package --list, offline)
#
# scripts/setup.sh installs what the machine lacks (idempotent);
# scripts/wasm-cargo.sh runs cargo for wasm32 with whichever toolchain setup found.

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
PORT ?= 8000
WASM_CARGO := scripts/wasm-cargo.sh
WASM_RUNNER := CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner

# Builds www/pkg/, then lets the front end vendor its libraries when it has a step for that.
define build_pkg
	bash scripts/build-wasm.sh
	if [ -f scripts/vendor.mjs ]; then node scripts/vendor.mjs; fi
endef

.PHONY: setup build demo test bench bench-ratio bench-page package

setup:
	bash scripts/setup.sh

build: setup
	$(build_pkg)

demo: build
	node scripts/serve.mjs --root www --host 127.0.0.1 --port $(PORT)

# The wasm tests build the crate's default features (wasm-core and wasm-maps:
# one module with every export), so wasm_maps reaches importMap and Simulation.
test: setup
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	$(WASM_CARGO) clippy --lib -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
	RUSTDOCFLAGS="-D warnings" $(WASM_CARGO) doc --lib --no-deps
	cargo test
	$(WASM_RUNNER) $(WASM_CARGO) test --test wasm_api --test parity --test wasm_maps --test wasm_hostile
	$(build_pkg)
	if [ -f package.json ]; then npm test; fi

bench: build
	node bench/wasm-bench.mjs

bench-ratio: build
	cargo build --release
	node bench/wasm-native.mjs

# The page in headless Chromium at max speed: steps/s and fps (not part of `make test`).
bench-page: build
	node bench/page-bench.mjs

package: build
	node scripts/build-npm.mjs --pack
	cargo package --list --allow-dirty --offline
