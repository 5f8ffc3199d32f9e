# mrsc: the two set-up commands of the README (make demo, make test) and make build.
# Each installs missing Debian packages (as root), configures and builds with CMake.

JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
BUILD   ?= build
ASAN    ?= build-asan
CMAKE   ?= cmake
FUZZ    ?= build-fuzz
FUZZ_CXX ?= clang++-14
FUZZ_SECONDS ?= 60
FUZZ_TEST_SECONDS ?= 10

.PHONY: all deps build build-asan build-fuzz fuzz-available test test-fast test-asan fuzz demo demo-construction bench clean

all: build

deps:
	@./scripts/install-deps.sh

# Ninja (Debian ninja-build) keeps both cores busy across targets, where the Makefile generator waits
# at each library; an existing tree keeps the generator it was configured with.
GENERATOR ?= Ninja

$(BUILD)/CMakeCache.txt: | deps
	$(CMAKE) -S . -B $(BUILD) -G $(GENERATOR) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	$(CMAKE) --build $(BUILD) -j $(JOBS)

# The sanitizer tree is for the unit tests and the fuzz corpus: no benchmarks, no slow tests (ctest -LE
# slow would skip them), no tests that run the mrsc command (the release tree runs those end to end),
# and line tables only (-g1: what ASan's reports need; measured 16% less compile time than full -g).
# Nor the synthesis layer and its tests (MRSC_BUILD_SYNTH_TESTS=OFF: about 230 CPU-s of this tree's
# compile and 40 s of its tests): synth/ then runs under no sanitizer (the fuzz targets do not reach it
# either), only in the release tree (docs/testing.md). One ctest entry per test program, not per test
# case (MRSC_TEST_PER_CASE=OFF): most cases take less than the start of an instrumented process.
$(ASAN)/CMakeCache.txt: | deps
	$(CMAKE) -S . -B $(ASAN) -G $(GENERATOR) -DCMAKE_BUILD_TYPE=Debug -DMRSC_SANITIZE=ON -DMRSC_BUILD_BENCH=OFF \
	  -DMRSC_BUILD_SLOW_TESTS=OFF -DMRSC_BUILD_CLI_TESTS=OFF -DMRSC_BUILD_SYNTH_TESTS=OFF -DMRSC_TEST_PER_CASE=OFF \
	  -DCMAKE_CXX_FLAGS_DEBUG=-g1

build-asan: deps $(ASAN)/CMakeCache.txt
	$(CMAKE) --build $(ASAN) -j $(JOBS)

# The libFuzzer targets of fuzz/ (clang only): the libraries instrumented, tests and benchmarks left out.
fuzz-available:
	@./fuzz/run.sh --available $(FUZZ_CXX) || { echo "mrsc: the fuzz build needs $(FUZZ_CXX) and its libFuzzer runtime" \
	  "(Debian 12: apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 1; }

$(FUZZ)/CMakeCache.txt: | deps fuzz-available
	$(CMAKE) -S . -B $(FUZZ) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) \
	  -DMRSC_BUILD_FUZZ=ON -DMRSC_BUILD_TESTS=OFF -DMRSC_BUILD_BENCH=OFF

build-fuzz: deps fuzz-available $(FUZZ)/CMakeCache.txt
	$(CMAKE) --build $(FUZZ) --target mrsc_fuzz -j $(JOBS)

# Each fuzz target for FUZZ_SECONDS on its corpus in $(FUZZ)/fuzz-corpus (seeds from examples/ and docs/).
fuzz: build-fuzz
	./fuzz/run.sh $(FUZZ) $(FUZZ_SECONDS) $(JOBS)

# Every test through ctest: once on the release build, once under AddressSanitizer + UBSan; then, when
# clang++-14 and its libFuzzer runtime are installed, each fuzz target for FUZZ_TEST_SECONDS.
test: build build-asan
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan-suppressions.txt UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -LE slow
	@if ./fuzz/run.sh --available $(FUZZ_CXX); then \
	  $(MAKE) --no-print-directory build-fuzz && ./fuzz/run.sh $(FUZZ) $(FUZZ_TEST_SECONDS) $(JOBS); \
	else \
	  echo "mrsc: fuzz smoke run skipped ($(FUZZ_CXX) or its libFuzzer runtime, Debian package libclang-rt-14-dev, is missing)"; \
	fi

test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The headline job on an example: check it, simulate it (Fig. 4.2), analyse it exactly, and
# cross-validate the two methods.
DEMO_MODEL ?= examples/aliasing/internal-state.yaml
demo: build
	./$(BUILD)/bin/mrsc check $(DEMO_MODEL) --robots 3
	./$(BUILD)/bin/mrsc simulate $(DEMO_MODEL) --robots 3 --trials 100000 --seed 1 --quiet
	./$(BUILD)/bin/mrsc analyze $(DEMO_MODEL) --robots 3 --solver rational
	./$(BUILD)/bin/mrsc crosscheck $(DEMO_MODEL) --robots 3 --trials 100000 --seed 1 --quiet

# The second demo: Construction Task 1 of the dissertation (Section 5.1.3.1), its four controllers exact
# and by Monte Carlo, against the claims of the text (docs/reproduction.md). A few seconds after the build.
demo-construction: build
	./examples/construction/demo-task1.sh ./$(BUILD)/bin/mrsc

# The benchmarks of docs/performance.md (minutes; not part of make test, nor of the default build).
bench: build
	$(CMAKE) --build $(BUILD) --target mrsc_bench -j $(JOBS)
	./$(BUILD)/bin/mrsc-bench-mc
	./$(BUILD)/bin/mrsc-bench-chain
	./$(BUILD)/bin/mrsc-bench-solver
	./$(BUILD)/bin/mrsc-bench-foraging
	./$(BUILD)/bin/mrsc-bench-bounds
	./$(BUILD)/bin/mrsc-bench-parametric

clean:
	rm -rf $(BUILD) $(ASAN) $(FUZZ)
