# grasptune: the two commands of the README, plus benchmarks.
#   make test       set up, configure, build, run every test (CTest)
#   make reproduce  set up, build, run the main job (grasptune reproduce)
#   make bench      set up, build, run the benchmarks
#   make ablation   each departure of preset best from the paper switched off alone, on `paper`
#   make test-sanitize  the suite under ASan+UBSan, the threaded tests under TSan
#   make test-sanitize-inputs  (.ci/run) the input readers' tests under ASan+UBSan
#   make fuzz [FUZZ_SECONDS=N]  every libFuzzer harness in fuzz/ for N s each
BUILD ?= build
JOBS ?= $(shell nproc)
OUT ?= out

FUZZ_SECONDS ?= 60
# The tests that run threads (generator, bank training, estimation, PCA, the
# networks' blocked losses).
TSAN_TESTS ?= Generator|Bank|Estimate|Thread|Parallel|Concurrent|Pca|Hog|BlockedLoss|IntegerGram|ImageChecks

# The CI's sanitizer run: the readers of untrusted input (data sets, models,
# PNG, glTF, grasp tables) and the stages they feed, under ASan + UBSan; the
# pose sampling tests (minutes under ASan) are left to test-sanitize.
SAN_INPUT_TARGETS = test_util test_pose test_hand test_grasp test_dataset test_nn test_bank test_model
SAN_INPUT_LABELS = ^(util|pose|hand|grasp|dataset|nn|bank|model)$$
SAN_INPUT_EXCLUDE = ^(PaperProtocol\.|Action\.|Synergy\.PaperRepeats)

# Ninja (scripts/setup installs it) schedules the whole build at once, where
# Make builds target by target. A build folder configured with another
# generator is configured afresh.
GENERATOR ?= Ninja
comma := ,
gt_configure = if [ -f $(1)/CMakeCache.txt ] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=$(GENERATOR)' $(1)/CMakeCache.txt; \
  then rm -rf $(1)/CMakeCache.txt $(1)/CMakeFiles; fi; \
  cmake -S . -B $(1) -G '$(GENERATOR)' $(2) > $(1).configure.log 2>&1 || { cat $(1).configure.log; exit 1; }

.PHONY: all setup configure configure-asan build test reproduce bench clean test-sanitize test-sanitize-inputs fuzz ablation

all: build

setup:
	@bash scripts/setup

gt_configure_release = $(call gt_configure,$(BUILD),-DCMAKE_BUILD_TYPE=Release)

configure: setup
	@$(gt_configure_release)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The hand mesh (an npm fetch of about 6 s, which only the tests read) comes
# while CMake configures on the other core and the build runs.
test:
	@bash scripts/setup --packages
	@bash scripts/setup --hand & hand=$$!; \
	  ( $(gt_configure_release) ) && cmake --build $(BUILD) -j $(JOBS); built=$$?; \
	  wait $$hand; fetched=$$?; [ $$built = 0 ] && [ $$fetched = 0 ]
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# docs/results.md is the results.md that reproduce writes: copied here, never
# edited by hand (the CTest test results_page checks the copy).
reproduce: build
	./$(BUILD)/grasptune reproduce --out $(OUT)
	cp $(OUT)/results.md docs/results.md

# The ablation of issue 7: action-tuned with preset best, paper, and best with
# one departure switched off (no-<departure>), on the `paper` data set.
ABLATION_REPEATS ?= 3
ablation: build
	./$(BUILD)/grasptune reproduce --out $(OUT)/ablation --datasets paper --experiments DA-TEST,DV-TEST-1 \
	  --methods action-tuned --preset ablation --repeats $(ABLATION_REPEATS)
	/usr/bin/python3 scripts/ablation_table.py $(OUT)/ablation

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target grasptune_bench
	./$(BUILD)/grasptune_bench

# clang + LLVM's OpenMP for the sanitizer builds: its Archer tool tells
# ThreadSanitizer about OpenMP's own synchronisation (libgomp cannot).
# -O1: a quarter less compile time than -O2 under ASan + UBSan, and what the
# sanitizers' and libFuzzer's documentation use.
SAN_CMAKE = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG"

ASAN_CTEST = UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS) --timeout 1800

# One ASan + UBSan build for the sanitizer tests and the fuzzers: its
# objects also carry libFuzzer's coverage instrumentation (GRASPTUNE_FUZZ),
# so that .ci/run, which runs both, builds the libraries under clang once.
configure-asan:
	@GRASPTUNE_WITH_CLANG=1 bash scripts/setup
	@$(call gt_configure,build-asan,$(SAN_CMAKE) -DGRASPTUNE_SANITIZE=address$(comma)undefined -DGRASPTUNE_FUZZ=ON)

test-sanitize-inputs: configure-asan
	@cmake --build build-asan -j $(JOBS) --target $(SAN_INPUT_TARGETS)
	cd build-asan && $(ASAN_CTEST) -L '$(SAN_INPUT_LABELS)' -E '$(SAN_INPUT_EXCLUDE)'

test-sanitize: configure-asan
	@cmake --build build-asan -j $(JOBS)
	cd build-asan && $(ASAN_CTEST)
	@$(call gt_configure,build-tsan,$(SAN_CMAKE) -DGRASPTUNE_SANITIZE=thread)
	@cmake --build build-tsan -j $(JOBS)
	cd build-tsan && OMP_TOOL_LIBRARIES=$$(ls /usr/lib/llvm-*/lib/libarcher.so | tail -1) \
	  TSAN_OPTIONS="halt_on_error=1 suppressions=$(CURDIR)/tests/tsan.supp" \
	  ctest --output-on-failure -j $(JOBS) --timeout 1800 -R '$(TSAN_TESTS)'

fuzz: configure-asan
	@cmake --build build-asan -j $(JOBS) --target fuzz_archive fuzz_hdf5 fuzz_gltf fuzz_png fuzz_options fuzz_grasp_table
	@bash scripts/fuzz build-asan $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) $(BUILD).configure.log build-asan build-tsan build-fuzz build-plain *.configure.log
