# Entry points. On a fresh machine `make demo` and `make test` set up everything they need:
# Debian packages (tools/ensure-system), .venv with requirements-dev.txt, the C++ builds, the package.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
JOBS ?= 2
CMAKE_GEN := -G Ninja

.PHONY: all demo test test-cpp test-asan test-python install embedded bench bench-cpp dev dev-test clean system \
	fuzz fuzz-short fuzz-build web test-web

all: test

system:
	@tools/ensure-system host

$(VENV)/.stamp: requirements-dev.txt | system
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r requirements-dev.txt
	touch $@

# --- C++ -------------------------------------------------------------------------------------
build/release/build.ninja: CMakeLists.txt | system
	cmake -S . -B build/release $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DTREAD_BUILD_TESTS=ON

# The sanitizer build at -O1 -g1 (line tables only): ASan's recommended level, and about 40 % less
# compile time than RelWithDebInfo's -O2 -g (a chassis test file: 9.0 s against 16.2 s).
build/asan/build.ninja: CMakeLists.txt | system
	cmake -S . -B build/asan $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTREAD_BUILD_TESTS=ON -DTREAD_SANITIZE=ON \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"

test-cpp: build/release/build.ninja
	cmake --build build/release -j $(JOBS)
	ctest --test-dir build/release -j $(JOBS) --output-on-failure

test-asan: build/asan/build.ninja
	cmake --build build/asan -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir build/asan -j $(JOBS) --output-on-failure

# --- Python ----------------------------------------------------------------------------------
install: $(VENV)/.stamp
	$(PY) -m pip install -q --no-build-isolation --no-deps .

# Strict: a missing peer library or C++ twin example fails instead of skipping (tests/strict_peers.py).
# On JOBS cores (pytest-xdist), a test file per worker, so each module's fixtures are built once.
test-python: install build/release/build.ninja
	cmake --build build/release -j $(JOBS)
	TREAD_STRICT_TESTS=1 TREAD_EXAMPLES_BIN=$(abspath build/release/examples) $(PY) -m pytest -q \
	  -n $(JOBS) --dist loadfile tests/python

# --- The editor page (tread edit): TypeScript in web/, bundled by esbuild into the committed
# python/tread/editor/static/editor.js. `make web` rebuilds it; test-web runs the page's unit tests
# (node --test) and fails if the committed bundle is stale. The browser tests are in test-python.
web/node_modules/.stamp: web/package.json web/package-lock.json | system
	cd web && npm ci --no-audit --no-fund
	touch $@

web: web/node_modules/.stamp
	cd web && npm run build

test-web: web/node_modules/.stamp
	cd web && npm test

# --- Fuzzing (docs/reliability.md) ---------------------------------------------------------------
# libFuzzer harnesses in fuzz/ (clang, -fsanitize=fuzzer,address,undefined) and the Hypothesis
# fuzz tests in tests/python/test_fuzz_*.py. `make test` runs a short pass of both
# (fixed seeds and run counts); `make fuzz` the long one: FUZZ_SECONDS per harness, FUZZ_EXAMPLES
# Hypothesis examples per test.
FUZZ_SECONDS ?= 600
FUZZ_EXAMPLES ?= 20000
# (clang warns of an unused constant in the core that gcc does not: a warning there, not an error.
# -ffile-prefix-map: the binaries do not depend on the checkout's folder. The short pass can still
# explore slightly different inputs in two clones, see docs/reliability.md.)
FUZZ_FLAGS := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
  -Wno-error=unused-const-variable -ffile-prefix-map=$(CURDIR)=.

build/fuzz/build.ninja: CMakeLists.txt fuzz/CMakeLists.txt
	@tools/ensure-system fuzz
	cmake -S . -B build/fuzz $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" -DTREAD_BUILD_FUZZERS=ON

fuzz-build: build/fuzz/build.ninja
	cmake --build build/fuzz -j $(JOBS)

fuzz-short: fuzz-build
	fuzz/run short

# Both campaigns run even when the first one has findings; the target fails if either had any.
fuzz: fuzz-build install
	status=0; fuzz/run long $(FUZZ_SECONDS) || status=1; \
	TREAD_FUZZ_EXAMPLES=$(FUZZ_EXAMPLES) nice -n 10 $(PY) -m pytest -q -p no:cacheprovider \
	  tests/python/test_fuzz_python.py || status=1; exit $$status

# --- Main entry points -------------------------------------------------------------------------
test: test-cpp test-asan test-python test-web fuzz-short

demo: install
	$(VENV)/bin/tread demo

bench: install
	@tools/ensure-system bench
	$(PY) bench/run.py

# C++ against C++ (WPILib's libwpimath.so, Ruckig from source): also part of make bench.
bench-cpp: $(VENV)/.stamp
	$(PY) bench/bench_cpp_peers.py

# Cross-compile the core for the VEX V5 CPU and print its size.
embedded:
	@tools/ensure-system arm
	cmake -S . -B build/embedded $(CMAKE_GEN) -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=MinSizeRel
	cmake --build build/embedded -j $(JOBS)
	arm-none-eabi-size -t build/embedded/libtread.a | tail -n 1

# Fast developer loop: C++ tests and the module in build/dev, pytest against the build tree.
dev: $(VENV)/.stamp
	cmake -S . -B build/dev $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DTREAD_BUILD_TESTS=ON -DTREAD_BUILD_PYTHON=ON -DPython_EXECUTABLE=$(abspath $(PY))
	cmake --build build/dev -j $(JOBS)

dev-test: dev
	ctest --test-dir build/dev -j $(JOBS) --output-on-failure
	PYTHONPATH=build/dev/python $(PY) -m pytest -q tests/python

clean:
	rm -rf build
