# grasptune: the two commands of the README, plus benchmarks.
#   make test       set up, configure, build, run every test (CTest)
#   make reproduce  set up, build, run the main job (grasptune reproduce)
#   make bench      set up, build, run the benchmarks
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out

.PHONY: all setup configure build test reproduce bench clean

all: build

setup:
	@bash scripts/setup

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || { cat $(BUILD).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

reproduce: build
	./$(BUILD)/grasptune reproduce --out $(OUT)

bench: build
	./$(BUILD)/grasptune_bench

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
