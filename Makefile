# The README's two commands. Both install what they need first (Debian packages).
#   make demo  — build and solve the ARIA LAB demo: the regret-minimising strategy, a play
#                against an adversarial human and its replay page (min-max: add --objective minmax)
#   make test  — build and run every test: release build, the unit tests under ASan+UBSan,
#                then a short libFuzzer run of every parser (test-fuzz)
JOBS ?= $(shell nproc)
QUASAR := build/quasar

.PHONY: deps build build-asan demo test test-release test-asan test-fuzz fuzz bench figures figures-quick clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

build-asan: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS)

demo: build
	$(QUASAR) solve examples/aria-lab/demo.json --rollout adversarial --html build/aria-lab-play.html

test-release: build
	cd build && ctest --output-on-failure -j $(JOBS)

# Sanitizers: every unit test; the whole-pipeline (e2e) tests run in the release build only.
test-asan: build-asan
	cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -LE e2e

# libFuzzer smoke run in CI: 5 s per target (25 s in all) after building only the fuzz
# targets (clang++, preset fuzz); fails on a crash, hang, leak or sanitizer report.
test-fuzz: deps
	JOBS=$(JOBS) bash tests/fuzz/run.sh 5

test: test-release test-asan test-fuzz

# A longer smoke run (15 s per target, 75 s in all): docs/fuzzing.md.
fuzz: deps
	@JOBS=$(JOBS) bash tests/fuzz/run.sh 15

bench: build
	build/bench/dd_bench

# The paper's experiments: CSV + SVG/PNG plots under docs/figures/ and docs/figures.md
# (Debian's python3, which has matplotlib; a python3 earlier on PATH may not).
PYTHON ?= /usr/bin/python3
figures: build
	$(PYTHON) bench/figures/figures.py
	$(PYTHON) bench/figures/robot_types.py

figures-quick: build
	$(PYTHON) bench/figures/figures.py --quick

clean:
	rm -rf build build-asan build-fuzz
