# lnslab front door. `make demo` and `make test` install missing Debian packages first.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
export NODE_PATH := /usr/share/nodejs

.PHONY: all deps deps-native build demo bench test test-native test-sanitize test-wasm clean

all: build

deps-native:
	@scripts/install-deps.sh native

deps:
	@scripts/install-deps.sh all

build: deps-native
	cmake --preset native >/dev/null
	cmake --build --preset native -j $(JOBS)

# Solve one of lnslab's own bundled instances and print the result.
demo: build
	build/native/native/lnslab solve --map maps/lnslab-random-32-32-15.map --time-limit 5 \
	  --scen maps/lnslab-random-32-32-15-1.scen --agents 150 --seed 0

# Microbenchmarks on the paper's maps ($$LNSLAB_MAPS, default ../shared/maps) and the bundled
# instances: JSON in build/bench/results.json, a PP-vs-PBS markdown table in build/bench/summary.md.
bench: build
	mkdir -p build/bench
	build/native/bench/lnslab-bench --benchmark_out=build/bench/results.json --benchmark_out_format=json \
	  $(BENCH_ARGS)
	node bench/summarize.mjs build/bench/results.json > build/bench/summary.md
	cat build/bench/summary.md

# Every test: native Release, native Debug with sanitizers, and the WebAssembly build.
test: deps test-native test-sanitize test-wasm

test-native:
	cmake --preset native >/dev/null
	cmake --build --preset native -j $(JOBS)
	ctest --preset native -j $(JOBS)

test-sanitize:
	cmake --preset native-debug >/dev/null
	cmake --build --preset native-debug -j $(JOBS)
	ctest --preset native-debug -j $(JOBS)

test-wasm:
	cmake --preset wasm >/dev/null
	cmake --build --preset wasm -j $(JOBS)
	ctest --preset wasm -j $(JOBS)

clean:
	rm -rf build
