# The two commands of the README, and the rest of the developer loop.
#   make run    set-up, Release build, the thesis, beyond and maps scenarios with the default planner into out/
#   make test   set-up, build, ctest
#   make bench  set-up, build, Google Benchmark microbenchmarks

BUILD ?= build
JOBS ?= 2
FORAGE := $(BUILD)/forage
SCENARIOS := $(sort $(wildcard scenarios/thesis/*.yaml)) $(sort $(wildcard scenarios/beyond/*.yaml)) \
             $(sort $(wildcard scenarios/maps/*.yaml))

.PHONY: all setup build run test bench clean

all: build

setup:
	@scripts/setup-deps

build: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j $(JOBS) -- --no-print-directory

run: build
	@for f in $(SCENARIOS); do \
	  $(FORAGE) run $$f --out out/$$(basename $$f .yaml) || exit $$?; \
	done
	@echo "Results: out/<scenario>/ (map, heading and distance .png/.svg, viewer.html, trajectory.csv, summary.json)"

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Microbenchmarks (Google Benchmark). Results go to build/bench-results.json and the console;
# docs/PERFORMANCE.md records them with the machine and this command.
bench: build
	@$(BUILD)/bench/forage_bench --benchmark_out=$(BUILD)/bench-results.json --benchmark_out_format=json \
	  $(BENCH_ARGS)

clean:
	rm -rf $(BUILD) out
