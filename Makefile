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
