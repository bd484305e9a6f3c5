# attsim — thin front door over the CMake presets. Generated files go to build/ and out/.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: demo test deps host clean

demo: host                        ## the main job: the firmware against the reference, default satellite
	./build/host/bin/attsim compare

# make test runs each stage through tests/ci/stage, which times it; the table and the total close the run.
# cross and bench-check run side by side (cross-and-bench-check): neither keeps both cores busy on its own
# (configure steps, links, qemu runs) and nothing in bench-check is timed.
STAGE = tests/ci/stage
TEST_STAGES = host-build:host host-tests:host-tests asan:asan fuzz-short:fuzz-short lint:lint \
              cross+bench-check:cross-and-bench-check
test:                             ## everything CI checks, with the wall and CPU time of each stage
	@rm -f build/make-test-stages.tsv
	@for s in $(TEST_STAGES); do \
	  $(STAGE) $${s%%:*} $(MAKE) --no-print-directory $${s#*:} || { $(STAGE) --summary; exit 1; }; \
	done
	@$(STAGE) --summary

# Both at once, each one's output printed whole when it ends (--output-sync); the packages first, once.
.PHONY: cross-and-bench-check
cross-and-bench-check: deps
	./.ci/install-deps cross
	./.ci/install-deps bench
	$(MAKE) --no-print-directory -j2 --output-sync=target cross bench-check

.PHONY: host-tests
host-tests: host
	ctest --preset host -j $(JOBS)

deps:
	./.ci/install-deps

host: deps
	cmake --preset host
	cmake --build --preset host -j $(JOBS)

clean:
	rm -rf build out

# The firmware on every target (docs/integration.md): builds with -Werror, image checks and budgets at
# link time, golden vectors (and on Linux the CppUTest suites) under qemu, then the budget table.
CROSS_TARGETS := cortex-m4f cortex-m7 cortex-m0plus aarch64 armhf
CROSS_BUILD_ONLY := cortex-m0plus
.PHONY: cross
cross: deps
	./.ci/install-deps cross
	cmake --preset cross-host
	cmake --build --preset cross-host -j $(JOBS)
	ctest --preset cross-host
	@set -e; for t in $(CROSS_TARGETS); do \
	  cmake --preset cross-$$t; \
	  cmake --build --preset cross-$$t -j $(JOBS); \
	  case " $(CROSS_BUILD_ONLY) " in *" $$t "*) ;; *) ctest --preset cross-$$t -j $(JOBS);; esac; \
	done
	/usr/bin/python3 tests/cross/check_image.py --table $(foreach t,$(CROSS_TARGETS),build/cross-$(t)/tests/cross/budgets_*.json) \
	  build/cross-*/tests/cross/closed_loop/budgets_*.json

# Performance (docs/performance.md; not part of make test): host benchmarks (attsim, Boost.Odeint, plain),
# the flop count, instructions per step on Cortex-M4F/M7 under qemu, the work-precision table; writes
# out/bench.json and prints the tables. `make bench-check` (in make test) builds the same programs and
# runs what has a pass/fail answer without timing anything: the three implementations must agree, the
# flop counter must run, and the M4F image must keep its instruction budgets (instruction_budgets.py).
.PHONY: bench bench-build bench-check
bench: bench-build                # the campaign bench and the IGRF step image build here only (not in make test)
	cmake --build build/host -j $(JOBS) --target attsim_bench_campaign attsim
	cmake -S host/bench/target -B build/bench-m4f-igrf --toolchain $(CURDIR)/toolchains/cortex-m4f.cmake \
	  -DATTSIM_BENCH_SCALAR=float -DATTSIM_BENCH_IGRF_STEP=ON
	cmake --build build/bench-m4f-igrf -j $(JOBS)
	/usr/bin/python3 host/bench/bench_report.py --out out/bench.json

bench-check: bench-build
	./build/host/host/bench/attsim_bench_step --benchmark_filter='^$$'
	./build/host/host/bench/attsim_bench_flops > /dev/null
	/usr/bin/python3 host/bench/instruction_budgets.py

# The host programs of the bench build in the host tree (same flags), so make test compiles them once.
bench-build: deps
	./.ci/install-deps bench
	cmake --preset host -DATTSIM_BUILD_BENCH=ON
	cmake --build build/host -j $(JOBS) --target attsim_bench_step attsim_bench_flops \
	  attsim_bench_work_precision attsim_insn_count
	cmake -S host/bench/target -B build/bench-m4f --toolchain $(CURDIR)/toolchains/cortex-m4f.cmake \
	  -DATTSIM_BENCH_SCALAR=float
	cmake --build build/bench-m4f -j $(JOBS)
	cmake -S host/bench/target -B build/bench-m7 --toolchain $(CURDIR)/toolchains/cortex-m7.cmake \
	  -DATTSIM_BENCH_SCALAR=double
	cmake --build build/bench-m7 -j $(JOBS)

# Reliability (docs/reliability.md): the whole suite under ASan + UBSan, fuzzing, static analysis, soak.
FUZZ_SECONDS ?= 300
FUZZ_SHORT_SECONDS ?= 20
SOAK_STEPS ?= 1e8
.PHONY: asan fuzz fuzz-short lint soak
asan: deps                        ## every test again under AddressSanitizer + UndefinedBehaviorSanitizer
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

fuzz-short: deps                  ## each fuzz target for FUZZ_SHORT_SECONDS, from its seeds (in make test)
	cmake --preset fuzz -DATTSIM_FUZZ_SECONDS=$(FUZZ_SHORT_SECONDS)
	cmake --build --preset fuzz -j $(JOBS)
	ctest --preset fuzz -j $(JOBS)

fuzz: deps                        ## each fuzz target for FUZZ_SECONDS, then the run's figures
	cmake --preset fuzz -DATTSIM_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build --preset fuzz -j $(JOBS)
	ctest --preset fuzz -j $(JOBS); status=$$?; tests/fuzz/fuzz-report build/fuzz; exit $$status

lint: deps                        ## clang-tidy and cppcheck on firmware/ and host/, every finding an error
	JOBS=$(JOBS) tests/lint/run-lint build/lint

soak: deps                        ## the default satellite for SOAK_STEPS steps, float and double (not in make test)
	cmake -S . -B build/soak -DCMAKE_BUILD_TYPE=Release -DATTSIM_BUILD_HOST=OFF
	cmake --build build/soak -j $(JOBS) --target attsim_soak
	./build/soak/tests/soak/attsim_soak --steps $(SOAK_STEPS)
