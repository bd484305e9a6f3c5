# attsim — thin front door over the CMake presets. Generated files go to build/ and out/.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: demo test deps host clean

demo: host                        ## the main job: the firmware against the reference, default satellite
	./build/host/bin/attsim compare

test: host                        ## everything CI checks
	ctest --preset host -j $(JOBS)
	$(MAKE) cross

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
	/usr/bin/python3 tests/cross/check_image.py --table $(foreach t,$(CROSS_TARGETS),build/cross-$(t)/tests/cross/budgets_*.json)

# Performance (docs/performance.md; not part of make test): host benchmarks (attsim, Boost.Odeint, plain),
# the flop count, instructions per step on Cortex-M4F/M7 under qemu, the work-precision table; writes
# out/bench.json and prints the tables.
.PHONY: bench
bench: deps
	./.ci/install-deps bench
	cmake -S . -B build/bench -DCMAKE_BUILD_TYPE=RelWithDebInfo -DATTSIM_BUILD_BENCH=ON
	cmake --build build/bench -j $(JOBS) --target attsim_bench_step attsim_bench_flops \
	  attsim_bench_work_precision attsim_insn_count
	cmake -S host/bench/target -B build/bench-m4f --toolchain $(CURDIR)/toolchains/cortex-m4f.cmake \
	  -DATTSIM_BENCH_SCALAR=float
	cmake --build build/bench-m4f -j $(JOBS)
	cmake -S host/bench/target -B build/bench-m7 --toolchain $(CURDIR)/toolchains/cortex-m7.cmake \
	  -DATTSIM_BENCH_SCALAR=double
	cmake --build build/bench-m7 -j $(JOBS)
	/usr/bin/python3 host/bench/bench_report.py --out out/bench.json
