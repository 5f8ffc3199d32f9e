# mrsc: the two set-up commands of the README (make demo, make test) and make build.
# Each installs missing Debian packages (as root), configures and builds with CMake.

JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
BUILD   ?= build
ASAN    ?= build-asan
CMAKE   ?= cmake

.PHONY: all deps build build-asan test test-fast test-asan demo demo-construction bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	$(CMAKE) --build $(BUILD) -j $(JOBS)

$(ASAN)/CMakeCache.txt: | deps
	$(CMAKE) -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Debug -DMRSC_SANITIZE=ON -DMRSC_BUILD_BENCH=OFF

build-asan: deps $(ASAN)/CMakeCache.txt
	$(CMAKE) --build $(ASAN) -j $(JOBS)

# Every test through ctest: once on the release build, once under AddressSanitizer + UBSan.
test: build build-asan
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cd $(ASAN) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -LE slow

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

# The benchmarks of docs/performance.md (minutes; not part of make test).
bench: build
	./$(BUILD)/bin/mrsc-bench-mc
	./$(BUILD)/bin/mrsc-bench-chain
	./$(BUILD)/bin/mrsc-bench-solver
	./$(BUILD)/bin/mrsc-bench-foraging

clean:
	rm -rf $(BUILD) $(ASAN)
