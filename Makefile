# attsim — thin front door over the CMake presets. Generated files go to build/ and out/.
JOBS ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: demo test deps host clean

demo: host                        ## the main job: the firmware against the reference, default satellite
	./build/host/bin/attsim compare

test: host                        ## everything CI checks
	ctest --preset host -j $(JOBS)

deps:
	./.ci/install-deps

host: deps
	cmake --preset host
	cmake --build --preset host -j $(JOBS)

clean:
	rm -rf build out
