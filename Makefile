# lnslab front door. `make demo` and `make test` install missing Debian packages first.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
export NODE_PATH := /usr/share/nodejs

.PHONY: all deps deps-native build demo test test-native test-sanitize test-wasm clean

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
	build/native/native/lnslab solve --map maps/lnslab-random-32-32-15.map \
	  --scen maps/lnslab-random-32-32-15-1.scen --agents 150 --seed 0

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
