# Thin wrapper over CMake. `make run` and `make test` are the two set-up commands of the README.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
NPM_DIR := client/web

.PHONY: all deps build run test unit bench sanitize tsan format format-check fuzz clean

all: build

deps:
	@.ci/install-deps
	@if [ -f $(NPM_DIR)/package.json ] && [ ! -f $(NPM_DIR)/node_modules/.package-lock.json ]; then \
	  echo "npm: installing $(NPM_DIR) packages" >&2; \
	  cd $(NPM_DIR) && npm ci --no-audit --no-fund --loglevel=error; fi

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@tests/run_main.sh $(BUILD)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	@tests/bench/run.sh $(BUILD)

# The sanitizer and fuzzing builds: line tables only (-g1 keeps file:line in reports at half the
# object size), no benchmarks, and only the targets their tests run (vp_tests_LABEL, see
# tests/CMakeLists.txt). The sanitizer builds compile at -O1, as the sanitizers' authors advise:
# instrumented -O2 of the Beast and JSON templates took twice as long; the fuzzers keep -O2 for
# executions per second.
SANITIZER_CMAKE = -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DVP_BENCH=OFF
FUZZ_CMAKE = -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  -DVP_BENCH=OFF

# ASan+UBSan build of the unit tests and the server tests over loopback HTTP (label sanitize),
# with no leak suppressed.
sanitize: deps
	cmake -S . -B build-asan $(SANITIZER_CMAKE) -DVP_SANITIZE=address,undefined
	cmake --build build-asan -j $(JOBS) --target vp_tests_unit vp_tests_sanitize
	ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j $(JOBS) -L 'unit|sanitize' -E '^web_unit$$'

# ThreadSanitizer build of the server tests (label tsan), with clang: GCC 12 reports false
# -Wstringop-overflow warnings on TSan-instrumented code. A race stops the process at once.
tsan: deps
	cmake -S . -B build-tsan $(SANITIZER_CMAKE) -DCMAKE_CXX_COMPILER=clang++ -DVP_SANITIZE=thread
	cmake --build build-tsan -j $(JOBS) --target vp_tests_tsan
	TSAN_OPTIONS=halt_on_error=1:suppressions=$(CURDIR)/tests/tsan.supp \
	  ctest --test-dir build-tsan --output-on-failure -j $(JOBS) -L tsan

# libFuzzer targets (clang, ASan+UBSan) for the mesh loader, each run for FUZZ_SECONDS.
FUZZ_SECONDS ?= 10
fuzz: deps
	cmake -S . -B build-fuzz $(FUZZ_CMAKE) -DCMAKE_CXX_COMPILER=clang++ \
	  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -DVP_SANITIZE=address,undefined -DVP_FUZZ=ON
	cmake --build build-fuzz -j $(JOBS) --target vp_fuzz_targets
	tests/fuzz/run.sh build-fuzz $(FUZZ_SECONDS)

FORMAT_FILES = $(shell git ls-files '*.cpp' '*.h')
format:
	clang-format -i $(FORMAT_FILES)

format-check:
	clang-format --dry-run -Werror $(FORMAT_FILES)

clean:
	rm -rf $(BUILD) build-asan build-tsan build-fuzz
