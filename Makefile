# The two commands of the README, and the rest of the developer loop.
#   make run    set-up, Release build, the thesis, beyond and maps scenarios with the default planner into out/
#   make test   set-up, build, ctest
#   make bench  set-up, build, Google Benchmark microbenchmarks
#   make sanitize  set-up, an ASan + UBSan build in build-asan/, ctest there
#   make fuzz   clang-16 libFuzzer targets in build-fuzz/, FUZZ_SECONDS (60) each (scripts/fuzz)

BUILD ?= build
JOBS ?= 2
FORAGE := $(BUILD)/forage
SCENARIOS := $(sort $(wildcard scenarios/thesis/*.yaml)) $(sort $(wildcard scenarios/beyond/*.yaml)) \
             $(sort $(wildcard scenarios/maps/*.yaml))

.PHONY: all setup configure build build-forage run test bench sanitize fuzz clean

all: build

setup:
	@scripts/setup-deps

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

# Only the tool `make run` runs, not the tests and benchmarks.
build-forage: configure
	@cmake --build $(BUILD) -j $(JOBS) --target forage -- --no-print-directory

run: build-forage
	@for f in $(SCENARIOS); do \
	  $(FORAGE) run $$f --out out/$$(basename $$f .yaml) || exit $$?; \
	done
	@echo "Results: out/<scenario>/ (map, heading and distance .png/.svg, viewer.html, trajectory.csv, summary.json)"

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Microbenchmarks (Google Benchmark). Results go to build/bench-results.json and the console;
# docs/PERFORMANCE.md records them with the machine and this command.
# Then the cost of a planner written in Python (bench/python_planner_bench.py), when the Python
# package is built: build/bench-python.json.
PYTHON ?= /usr/bin/python3
bench: build
	@$(BUILD)/bench/forage_bench --benchmark_out=$(BUILD)/bench-results.json --benchmark_out_format=json \
	  $(BENCH_ARGS)
	@if [ -d $(BUILD)/python/forage ]; then \
	  PYTHONPATH=$(BUILD)/python $(PYTHON) bench/python_planner_bench.py --out $(BUILD)/bench-python.json; \
	fi

# Every test under AddressSanitizer and UndefinedBehaviorSanitizer, with assertions on. A
# sanitizer report fails its test: UBSan does not recover, ASan and LSan stop the process.
# .ci/lsan.supp says why fontconfig's cache is suppressed. The browser test is left out: it
# measures a page, not our code, and would only run the instrumented forage slowly. The Python
# package is left out: an ASan-built extension cannot load into an interpreter built without it.
SANITIZE_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
sanitize: setup
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DFORAGE_BUILD_BENCH=OFF -DFORAGE_PYTHON=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS) -- --no-print-directory
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/.ci/lsan.supp:print_suppressions=0 \
	  ctest --test-dir build-asan --output-on-failure -j $(JOBS) -E '^browser\.'

FUZZ_SECONDS ?= 60
fuzz:
	@FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) scripts/fuzz

clean:
	rm -rf $(BUILD) build-asan build-fuzz out
