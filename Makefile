# The two set-up commands of the README:
#   make sim    install what is missing, build, run the main job
#   make test   install what is missing, build and run every test (host release,
#               ASan+UBSan with the allocation check, and the aarch64 cross build under qemu)
JOBS ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
# Each stage prints its wall-clock start and end, so a CI log shows where the time goes.
STAMP = @echo "== make $@ $(1) $$(date -u +%H:%M:%S)"

.PHONY: sim test deps deps-cross build test-release test-alloc test-asan test-aarch64 bench clean

# The host packages (make sim, and make test's release and asan stages); deps-cross adds the
# aarch64 stage's. The fuzz preset's clang and scripts/callgrind-bench.sh's valgrind are not
# in either: scripts/install-deps.sh --dev.
deps:
	scripts/install-deps.sh

deps-cross:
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
#
# The aarch64 packages (cross toolchain, qemu-user, the :arm64 -dev packages) install in the
# background while the release and asan stages build, after the host packages (one apt at a
# time: dpkg's lock), when that only adds packages: install-deps.sh --check-cross says 3 if it
# would upgrade an installed one (an :arm64 library must match its amd64 version, e.g. libc6,
# gcc-12-base), and then they install first, in the foreground, so nothing the build is using
# changes under it. The background install's output goes to $(CROSS_LOG) and is printed after
# the asan stage; make test waits for it before the aarch64 stage, and fails if it failed (a
# failed release or asan stage still waits for it, then fails: dpkg is not interrupted).
CROSS_LOG = build/install-deps-cross.log
test: deps
	@mkdir -p build; rc=0; scripts/install-deps.sh --check-cross || rc=$$?; \
	if [ $$rc -eq 3 ]; then scripts/install-deps.sh --cross-only --no-update; \
	elif [ $$rc -ne 0 ]; then exit $$rc; fi
	@scripts/install-deps.sh --cross-only --no-update > $(CROSS_LOG) 2>&1 & pid=$$!; \
	echo "== make test: aarch64 packages installing in the background (pid $$pid, log $(CROSS_LOG)) $$(date -u +%H:%M:%S)"; \
	rc=0; $(MAKE) --no-print-directory test-release test-asan || rc=$$?; \
	crc=0; wait $$pid || crc=$$?; \
	echo "== make test: background install-deps.sh --cross-only ended (exit $$crc) $$(date -u +%H:%M:%S):"; \
	sed 's/^/   | /' $(CROSS_LOG); \
	if [ $$crc -ne 0 ]; then echo "make test: installing the aarch64 packages failed (exit $$crc), see above" >&2; exit $$crc; fi; \
	if [ $$rc -ne 0 ]; then exit $$rc; fi
	@$(MAKE) --no-print-directory test-aarch64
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

test-aarch64: deps-cross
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
