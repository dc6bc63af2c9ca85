# The two README commands. Everything else is plain CMake presets.
JOBS ?= $(shell nproc)

.PHONY: deps build demo test test-release test-asan test-fuzz bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

demo: build
	@bash scripts/demo.sh build/release/myodyn

test-release: build
	ctest --preset release -j $(JOBS)

test-asan: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS) --target unit_tests
	ctest --preset asan -j $(JOBS)

# The deck reader under libFuzzer (clang, ASan + UBSan) for 60 s on the project's decks.
test-fuzz: deps
	bash scripts/fuzz.sh 60 $(JOBS)

test: test-release test-asan test-fuzz

bench: build
	build/release/bench/bench_tet4 --benchmark_counters_tabular=true

clean:
	rm -rf build
