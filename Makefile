# The two set-up commands of the README:
#   make sim    install what is missing, build, run the main job
#   make test   install what is missing, build and run every test (host release,
#               ASan+UBSan with the allocation check, and the aarch64 cross build under qemu)
JOBS ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
# Each stage prints its wall-clock start and end, so a CI log shows where the time goes.
STAMP = @echo "== make $@ $(1) $$(date -u +%H:%M:%S)"

.PHONY: sim test deps build test-release test-alloc test-asan test-aarch64 bench clean

deps:
	scripts/install-deps.sh --cross

build: deps
	$(call STAMP,start)
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

sim: build
	scripts/main-job.sh build/release

# The allocation tests run in three of them: release and aarch64 count every malloc of the
# cycle (ramo::alloc_count), asan counts through ASan's hook with RAMO_ALLOC_CHECK on (Eigen's
# no-malloc assert and core's asserts live), which is all the separate alloc preset added; it
# is not a stage of its own any more (one whole build less), `make test-alloc` still runs it.
test: deps test-release test-asan test-aarch64
	@echo "make test: all suites passed"

test-release: build
	$(call STAMP,start)
	ctest --preset release -j $(CTEST_JOBS)
	$(call STAMP,end)

test-alloc: deps
	$(call STAMP,start)
	cmake --preset alloc
	cmake --build --preset alloc -j $(JOBS)
	ctest --preset alloc -j $(CTEST_JOBS)
	$(call STAMP,end)

test-asan: deps
	$(call STAMP,start)
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(CTEST_JOBS)
	$(call STAMP,end)

test-aarch64: deps
	$(call STAMP,start)
	cmake --preset aarch64
	cmake --build --preset aarch64 -j $(JOBS)
	ctest --preset aarch64 -j $(CTEST_JOBS)
	$(call STAMP,end)

# The benchmarks are not in `all` (no test runs them): built here only.
bench: build
	cmake --build --preset release -j $(JOBS) --target ramo_benchmarks
	scripts/run-benchmarks.sh build/release

clean:
	rm -rf build
