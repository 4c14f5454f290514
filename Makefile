# lnslab front door. Every target installs the Debian packages it needs first (the wasm, web and
# test targets also Emscripten, Node.js and Chromium).
SHELL := /bin/bash
JOBS ?= $(shell nproc)
export NODE_PATH := /usr/share/nodejs

.PHONY: fuzz test-fuzz deps-fuzz
.PHONY: all deps deps-native build build-wasm demo bench test test-native test-sanitize test-wasm web serve test-web bench-wasm bench-fps npm scale-check clean

all: build

deps-native:
	@scripts/install-deps.sh native

deps:
	@scripts/install-deps.sh all

build: deps-native
	cmake --preset native >/dev/null
	cmake --build --preset native -j $(JOBS)

build-wasm: deps
	cmake --preset wasm >/dev/null
	cmake --build --preset wasm -j $(JOBS)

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

# Every test: native Release, native Debug with sanitizers, the fuzz targets briefly, the
# WebAssembly build, the page.
test: deps test-native test-sanitize test-fuzz test-wasm test-web

deps-fuzz:
	@scripts/install-deps.sh fuzz

# Each libFuzzer target (map, scenario, paths parsers; a Session on fuzzed instances with every
# registered solver choice) for FUZZ_SECONDS (default 300), ASan + UBSan, from the seed corpora in
# tests/fuzz/corpus; new inputs go to build/fuzz/corpus, crashes to build/fuzz/crash-*.
FUZZ_SECONDS ?= 300
fuzz: deps-fuzz
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j $(JOBS)
	@for t in map scenario paths session; do \
	  mkdir -p build/fuzz/corpus/$$t; \
	  echo "fuzz_$$t for $(FUZZ_SECONDS) s"; \
	  build/fuzz/tests/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	    -artifact_prefix=build/fuzz/crash-$$t- -print_final_stats=1 \
	    build/fuzz/corpus/$$t tests/fuzz/corpus/$$t >build/fuzz/$$t.log 2>&1 \
	    || { tail -40 build/fuzz/$$t.log; exit 1; }; \
	  grep -E 'stat::number_of_executed_units' build/fuzz/$$t.log; \
	done

# The same, 20 s per target: regressions surface in CI.
test-fuzz:
	$(MAKE) fuzz FUZZ_SECONDS=20

test-native: build
	ctest --preset native -j $(JOBS)

test-sanitize: deps-native
	cmake --preset native-debug >/dev/null
	cmake --build --preset native-debug -j $(JOBS)
	ctest --preset native-debug -j $(JOBS)

test-wasm: build-wasm
	ctest --preset wasm -j $(JOBS)

# The page and the wasm module in build/web, with lnslab's instances and, when on disk, the
# MovingAI benchmark ($$LNSLAB_MAPS, default ../shared/maps).
web: build-wasm
	node scripts/build-web.mjs build/web

# Serves build/web on http://127.0.0.1:$${PORT:-8080}/.
serve: web
	node scripts/serve.mjs build/web

# The page's npm packages (playwright-core for the browser tests), exactly as locked.
npm: node_modules/.package-lock.json
node_modules/.package-lock.json: package.json package-lock.json | deps
	npm ci --no-audit --no-fund

# Node (wasm module against the native CLI) and headless Chromium (the page) tests.
test-web: build web npm
	LNSLAB_CLI=build/native/native/lnslab LNSLAB_WEB=build/web node --test web/tests/

# Iterations per second of the wasm module under Node and of the native CLI, same initial solution.
bench-wasm: build web
	nice -n 10 node bench/wasm_vs_native.mjs build/native/native/lnslab build/web

# The page's frame rate while solving and animating den520d with 700 agents (headless Chromium).
bench-fps: web npm
	node web/tests/frame_rate.mjs build/web

# Peak memory and time to the first LNS iteration on large instances, this build against REV
# (default: the commit before the lazy distance tables); see scripts/scale-check.sh.
scale-check: build
	scripts/scale-check.sh $(REV)

clean:
	rm -rf build
