# robocop — one-word entry points. `make demo` and `make test` each set up a
# fresh Debian 12 machine first (scripts/install-deps.sh; sudo when not root).
#
#   make demo    install, build, run the simulated mission on the default arena
#   make test    install, build with ASan+UBSan, run every test but the slow closed loop
#                (real time: `make check` runs it), fuzz briefly (what CI runs)
#   make check   install, build (Release), run every test, the closed loop included
#   make bench   run the benchmarks (bench/), results in build/bench-*.json
#   make build   build only (Release, in build/)

JOBS    ?= $(shell nproc 2>/dev/null || echo 2)
BUILD   ?= build
ASAN    ?= build-asan
OUT     ?= robocop-out
FUZZ_SECONDS ?= 15

.PHONY: all setup build demo test check asan fuzz bench clean

all: build

setup:
	bash scripts/install-deps.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	./$(BUILD)/apps/robocop sim --record $(OUT)
	@echo
	@echo "Look at: $(OUT)/report.html (the run's report), $(OUT)/video.avi (what the robot saw and made of it)"

check: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --timeout 600

asan: setup
	cmake -S . -B $(ASAN) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" -DCMAKE_C_FLAGS_RELEASE="-O1" \
	  -DROBOCOP_SANITIZE=ON -DROBOCOP_BENCH=OFF
	cmake --build $(ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(ASAN) --output-on-failure -j $(JOBS) --timeout 1200 -LE slow

fuzz: setup
	@if [ -x scripts/run-fuzzers.sh ]; then bash scripts/run-fuzzers.sh $(FUZZ_SECONDS); else echo "no fuzzers"; fi

test: asan fuzz

bench: build
	./$(BUILD)/bench/bench_sim --benchmark_out=$(BUILD)/bench-sim.json --benchmark_out_format=json
	@for b in $(BUILD)/bench/bench_*; do [ "$$b" = "$(BUILD)/bench/bench_sim" ] || $$b; done

clean:
	rm -rf $(BUILD) $(ASAN) build-fuzz $(OUT)
