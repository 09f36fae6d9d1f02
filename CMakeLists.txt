cmake_minimum_required(VERSION 3.20)
project(grasptune VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every object can go into a shared library or the Python module.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# A library records only what it uses (GCC on Debian links so by default,
# clang does not: libz came in through PNG::PNG's interface).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_link_options("LINKER:--as-needed")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O2 plus the machine's vector units; no -ffast-math so results stay reproducible.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Portable by default: every object is built for one fixed baseline (x86-64-v3,
# AVX2 + FMA, on x86-64; the compiler's default elsewhere), never for the host,
# so that a binary and its results do not depend on the machine that built it.
option(GRASPTUNE_NATIVE "Compile for this machine's CPU (-march=native) instead of the baseline" OFF)
option(GRASPTUNE_TESTS "Build the tests and benchmarks" ON)
option(GRASPTUNE_PYTHON "Build the Python module (pybind11, numpy)" ON)
# Debian's interpreter: it has numpy and pybind11 (a python3 earlier on PATH may not).
set(GRASPTUNE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
# make test-sanitize: address,undefined for the whole suite; thread for the
# threaded tests. make fuzz: libFuzzer harnesses (clang) in fuzz/.
set(GRASPTUNE_SANITIZE "" CACHE STRING "Sanitizers for every object, e.g. address,undefined or thread")
option(GRASPTUNE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
if(GRASPTUNE_FUZZ)
  set(GRASPTUNE_SANITIZE "address,undefined")
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GRASPTUNE_SANITIZE)
  add_compile_options(-fsanitize=${GRASPTUNE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=${GRASPTUNE_SANITIZE})
  # Programs not built here (python3, the installed-consumer example) load
  # our sanitized shared libraries: the example links with the same flags,
  # python3 gets ASan's shared runtime preloaded (its own leaks at exit are
  # not ours: leak checking is off there).
  set(GT_SANITIZE_CONSUMER_FLAGS "-fsanitize=${GRASPTUNE_SANITIZE}")
  if(GRASPTUNE_SANITIZE MATCHES "address")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE GT_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(GT_SANITIZE_PYTHON_ENV "LD_PRELOAD=${GT_ASAN_RUNTIME};ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()
# Unity builds: each target's sources compiled in batches, so the heavy headers
# (Eigen, fmt, nlohmann-json, CLI11, GoogleTest) are parsed and their common
# templates compiled once per batch instead of once per file: a cold build
# takes about 40% of the time. By default a target is one batch: its
# templates (Eigen's products, nlohmann-json's parser) are then instantiated
# once, which saved 3 to 12 s of compiling per target split in batches of 8
# (gt_nn 43 -> 35 s, gt_cli 41 -> 28 s, test_nn 38 -> 26 s). Sources with
# their own compile options (the projection kernels) are always compiled
# alone. OFF compiles every file alone, which also shows a file that misses an
# include.
option(GRASPTUNE_UNITY_BUILD "Compile each target's sources in batches" ON)
set(GRASPTUNE_UNITY_BATCH 0 CACHE STRING "Sources per unity batch (0: all of a target's sources in one)")
if(GRASPTUNE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${GRASPTUNE_UNITY_BATCH})
endif()
# Code off the hot paths (the tests, the CLI's commands, the Python bindings)
# is compiled with less optimisation: most of a cold build's time is there,
# and the work they time runs in the libraries, at -O3. Without contraction
# (-ffp-contract=off, below) the level changes no floating-point result.
set(GRASPTUNE_GLUE_OPTIMIZATION "-O1" CACHE STRING "Optimisation flag for the tests, the CLI and the Python bindings in a Release build")
# The glue code shares one precompiled header of its own (below): the first
# glue target made (test_util, or gt_cli without tests) makes it, with
# GoogleTest in it when the tests are built, and the others reuse it. A
# precompiled header serves only compiles with its flags and the definitions
# its headers read: every glue object is position independent code (-fPIC,
# also in the test programs, which links into a PIE all the same) and sees
# GoogleTest's definitions. NO_PCH: a target compiled with other visibility
# (the Python module: pybind11's -fvisibility=hidden) takes none, as the
# header's declarations would keep the default visibility (clang refuses
# such a header; GCC takes it and exports what it should hide).
function(grasptune_glue_code target)
  cmake_parse_arguments(G "NO_PCH" "" "" ${ARGN})
  if(CMAKE_BUILD_TYPE STREQUAL "Release" AND GRASPTUNE_GLUE_OPTIMIZATION)
    target_compile_options(${target} PRIVATE ${GRASPTUNE_GLUE_OPTIMIZATION})
  endif()
  if(GRASPTUNE_PCH AND NOT G_NO_PCH)
    target_compile_options(${target} PRIVATE -fPIC)
    if(GRASPTUNE_TESTS)
      target_compile_definitions(${target} PRIVATE $<TARGET_PROPERTY:GTest::gtest,INTERFACE_COMPILE_DEFINITIONS>)
      target_compile_options(${target} PRIVATE $<TARGET_PROPERTY:GTest::gtest,INTERFACE_COMPILE_OPTIONS>)
    endif()
    get_property(maker GLOBAL PROPERTY GT_GLUE_PCH_TARGET)
    if(maker)
      target_precompile_headers(${target} REUSE_FROM ${maker})
    else()
      set(headers ${GT_PCH_HEADERS})
      if(GRASPTUNE_TESTS)
        list(APPEND headers <gtest/gtest.h>)
      endif()
      target_precompile_headers(${target} PRIVATE ${headers})
      set_property(GLOBAL PROPERTY GT_GLUE_PCH_TARGET ${target})
    endif()
  endif()
endfunction()
# Precompiled headers: the heavy headers (Eigen, fmt, nlohmann-json, the C++
# library; GoogleTest for the tests) parsed once for all the stages'
# libraries and once for all the glue code (the tests, the CLI, the Python
# module), instead of once per unity batch (3 to 10 s each). Like unity
# builds they can hide a missing include: configure with
# -DGRASPTUNE_PCH=OFF -DGRASPTUNE_UNITY_BUILD=OFF to see one.
option(GRASPTUNE_PCH "Precompile the heavy headers" ON)
set(GT_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <functional> <limits> <memory> <random>
                   <string> <vector> <Eigen/Dense> <fmt/format.h> <nlohmann/json.hpp>
                   ${CMAKE_SOURCE_DIR}/src/util/eigen_kernels.h)
# The compiler cache, off by default with precompiled headers: the header
# holds its build folder's absolute paths, so no other clone or folder ever
# hits the cache, and the misses cost a fresh clone's make test about 15 s
# (preprocessing and storing every object). Without precompiled headers it
# is on when ccache is installed.
if(GRASPTUNE_PCH)
  set(gt_ccache_default OFF)
else()
  set(gt_ccache_default ON)
endif()
option(GRASPTUNE_CCACHE "Compile through ccache when it is installed" ${gt_ccache_default})
if(GRASPTUNE_CCACHE)
  find_program(CCACHE_PROGRAM ccache)
endif()
if(GRASPTUNE_CCACHE AND CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache takes a precompiled header given with -include (as CMake does)
  # only with these sloppinesses.
  set(gt_launcher ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
                  ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${gt_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${gt_launcher})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
include(cmake/json_without_literals.cmake)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenMP REQUIRED)
if(GRASPTUNE_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
endif()
find_package(Threads REQUIRED)

add_library(grasptune_warnings INTERFACE)
target_compile_options(grasptune_warnings INTERFACE -Wall -Wextra)
# GCC 12 reports false positives from its own headers once Eigen is inlined
# with AVX-512 (GCC bug 105593: '__Y' may be used uninitialized in
# avx512fintrin.h) and from std::string copies (bug 105651, -Wrestrict). They
# are fixed in GCC 13; silence only these, only for GCC 12 and older.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(grasptune_warnings INTERFACE -Wno-maybe-uninitialized -Wno-restrict)
  # The same bug as a definite '__Y is used uninitialized' in Eigen's exp().
  set_source_files_properties(src/nn/mdn_core.cpp src/nn/mdn_loss.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-uninitialized)
endif()
# For every target alike: Eigen's alignment must agree across all objects.
if(GRASPTUNE_NATIVE)
  add_compile_options(-march=native)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-march=x86-64-v3)
endif()

# No contraction of a * b + c into fused multiply-adds, for every compiler.
# GCC contracts C++ by default (-ffp-contract=fast: only its C front end
# turns it off in ISO mode; `a * b + c` at -O2 for x86-64-v3 compiles to
# vfmadd132sd; at -O1, without -fexpensive-optimizations, it does not),
# wherever its optimiser finds the pattern after inlining, so the bytes of a
# result depended on the optimisation level, on the unity batch and the
# precompiled header that decide which copy of an inline function a unit
# uses, and on the compiler. Without it each operation rounds as the source
# says, and the bytes are the same whatever the build switches (.ci/run
# compares a build without unity batches or precompiled headers, every file at
# -O2, with the default one: scripts/compare_builds.py). Fused multiply-adds
# written as such (Eigen's packet math, the projection kernels' intrinsics)
# are kept. (The clang-only contact failure was an unsequenced order of
# random draws, src/grasp/placement.cpp, not rounding.)
add_compile_options(-ffp-contract=off)

# Eigen's matrix products the same on every machine and thread count: Eigen
# splits a large product among OpenMP's threads (by omp_get_max_threads(),
# so the bytes followed OMP_NUM_THREADS and the machine's cores, not
# --threads) and blocks it by the cache sizes it reads with CPUID (so the
# bytes could follow the CPU; the same seed gave other MDNs on a Zen 4 than
# on a Zen 5). Every product now runs on its caller's thread (our own loops
# share the work in fixed blocks) and is blocked for fixed cache sizes.
add_compile_definitions(EIGEN_DONT_PARALLELIZE EIGEN_NO_CPUID EIGEN_DEFAULT_L1_CACHE_SIZE=32768
                        EIGEN_DEFAULT_L2_CACHE_SIZE=1048576 EIGEN_DEFAULT_L3_CACHE_SIZE=33554432)

# The int16 projection kernels: one file per instruction set, each built for
# just that set and chosen at run time (src/features/projection_kernel_choice.h).
# The 256-bit ones are kept free of AVX-512 even in a native build.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(kernel_dir ${CMAKE_SOURCE_DIR}/src/features)
  set_source_files_properties(${kernel_dir}/projection_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-mno-avx512f")
  set_source_files_properties(${kernel_dir}/projection_kernel_avxvnni.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mavxvnni;-mno-avx512f")
  set_source_files_properties(${kernel_dir}/projection_kernel_avx512bw.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw")
  set_source_files_properties(${kernel_dir}/projection_kernel_avx512vnni.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vnni")
endif()
# The kernels include no C++ library (features/projection_kernel_isa.h): no
# precompiled header either.
foreach(isa avx2 avxvnni avx512bw avx512vnni)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/features/projection_kernel_${isa}.cpp PROPERTIES
                              SKIP_PRECOMPILE_HEADERS ON)
endforeach()
# The check that the CPU has the baseline, built below it and linked into every
# executable (gt_cpu_check: it exits before main) and every library
# (gt_cpu_check_library: it records, and the entry points report), as an
# object, so that its constructor is never left out.
foreach(check gt_cpu_check gt_cpu_check_library)
  add_library(${check} OBJECT src/cpu_baseline_check.cpp)
  target_include_directories(${check} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${check} PRIVATE grasptune_warnings)
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    target_compile_options(${check} PRIVATE -march=x86-64 -mtune=generic)
  endif()
  if(GRASPTUNE_NATIVE)
    target_compile_definitions(${check} PRIVATE GRASPTUNE_NATIVE_BUILD)
  endif()
endforeach()
target_compile_definitions(gt_cpu_check PRIVATE GRASPTUNE_CPU_CHECK_EXITS)

configure_file(src/util/version.h.in ${CMAKE_BINARY_DIR}/generated/util/version.h @ONLY)
# The source tree's path for the tests that read its files (a header, not a
# definition on the command line, so that the glue code's compiles all agree).
configure_file(tests/test_paths.h.in ${CMAKE_BINARY_DIR}/generated/test_paths.h @ONLY)

# One static library per stage of the data flow. Sources are every .cpp in
# src/<name>/; tests are every tests/<name>/*_test.cpp, built into test_<name>.
function(grasptune_module name)
  cmake_parse_arguments(M "GLUE" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    add_library(gt_${name} STATIC ${srcs})
    # include/: the public headers of plain option structs the libraries share
    # with the API (grasptune/train_settings.h, grasptune/reproduce_settings.h).
    target_include_directories(gt_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include
                                                 ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(gt_${name} PUBLIC ${M_DEPS} PRIVATE grasptune_warnings)
    # GLUE: off the hot paths, compiled as glue code (above); the others
    # share one precompiled header (gt_util makes it).
    if(M_GLUE)
      grasptune_glue_code(gt_${name})
    elseif(GRASPTUNE_PCH)
      if(name STREQUAL "util")
        target_precompile_headers(gt_util PRIVATE ${GT_PCH_HEADERS})
      else()
        target_precompile_headers(gt_${name} REUSE_FROM gt_util)
      endif()
    endif()
  else()
    add_library(gt_${name} INTERFACE)
    target_include_directories(gt_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include
                                                    ${CMAKE_BINARY_DIR}/generated)
    target_link_libraries(gt_${name} INTERFACE ${M_DEPS})
  endif()
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${name}/*_test.cpp)
  if(tests AND GRASPTUNE_TESTS)
    add_executable(test_${name} ${tests})
    grasptune_glue_code(test_${name})
    target_link_libraries(test_${name} PRIVATE gt_${name} gt_cpu_check GTest::gtest GTest::gtest_main grasptune_warnings)
    gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "GRASPTUNE_HAND=${CMAKE_SOURCE_DIR}/data/hand/right.glb"
                 ENVIRONMENT_MODIFICATION "${GT_TEST_ENV_MODIFICATION}" LABELS ${name})
  endif()
endfunction()

include(GoogleTest)
enable_testing()
# Every test runs with OpenMP's idle threads asleep, not spinning: ctest -j
# runs as many tests as there are cores, most of them with a thread per core,
# and threads spinning while they wait took the cores from the other tests.
# A fresh clone's tests (make test, 2 cores): 25.8-28.6 s against 33.4-35.0 s.
# Results do not depend on it. (A property of its own: gtest_discover_tests
# cannot pass a second variable in ENVIRONMENT.) Set on every test below.
set(GT_TEST_ENV_MODIFICATION "OMP_WAIT_POLICY=set:passive")

# The Python module is made first: Ninja (1.11, Debian's) starts the jobs that
# are ready in the order build.ninja lists them, which is the order the
# targets are made here, directory by directory. Its one batch (about 20 s,
# with no precompiled header) listed last was left compiling alone at the end
# of a fresh build, one core idle for 17 s.
if(GRASPTUNE_PYTHON)
  include(python/module.cmake)
endif()
grasptune_module(util DEPS Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt PNG::PNG OpenMP::OpenMP_CXX)
grasptune_module(pose DEPS gt_util)
grasptune_module(hand DEPS gt_pose TinyGLTF::TinyGLTF)
grasptune_module(grasp DEPS gt_hand)
# The built-in grasp classes: data/grasp_classes.json compiled into gt_grasp as
# a string (so the library needs no data files at run time), re-embedded
# whenever the file changes.
set(gt_grasp_json ${CMAKE_SOURCE_DIR}/data/grasp_classes.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${gt_grasp_json})
file(READ ${gt_grasp_json} GT_GRASP_TABLE_JSON)
string(FIND "${GT_GRASP_TABLE_JSON}" ")gtjson\"" gt_delimiter_at)
if(NOT gt_delimiter_at EQUAL -1)
  message(FATAL_ERROR "data/grasp_classes.json contains the raw-string delimiter )gtjson\"")
endif()
configure_file(cmake/builtin_grasp_table.cpp.in ${CMAKE_BINARY_DIR}/generated/grasp/builtin_grasp_table.cpp @ONLY)
target_sources(gt_grasp PRIVATE ${CMAKE_BINARY_DIR}/generated/grasp/builtin_grasp_table.cpp)
grasptune_module(render DEPS gt_hand)
grasptune_module(dataset DEPS gt_grasp gt_render hdf5::hdf5 ZLIB::ZLIB)
grasptune_module(features DEPS gt_util gt_nn)
grasptune_module(nn DEPS gt_util)
grasptune_module(bank DEPS gt_features gt_nn gt_pose)
grasptune_module(model DEPS gt_bank)
grasptune_module(experiments DEPS gt_model gt_dataset)
grasptune_module(reproduce DEPS gt_experiments)
grasptune_module(cli GLUE DEPS gt_reproduce CLI11::CLI11)
if(GRASPTUNE_TESTS)
  # The helper program of tests/util/isolated_call_test.cpp; the tests that
  # read data set files need the real one.
  add_executable(test_isolated_helper tests/util/isolated_helper_program.cpp)
  target_link_libraries(test_isolated_helper PRIVATE gt_util grasptune_warnings)
  add_dependencies(test_util test_isolated_helper)
  foreach(t test_dataset test_experiments test_reproduce test_cli)
    add_dependencies(${t} grasptune-isolated-read)
  endforeach()
endif()

add_executable(grasptune src/main.cpp)
target_link_libraries(grasptune PRIVATE gt_cli gt_cpu_check grasptune_warnings)
# The helper program that reads a data set file first, in a process of its
# own (util/isolated_call.h): found beside whatever reads a data set (the CLI,
# the libraries, the tests; the Python module one folder down), or in
# libexec/grasptune/ once installed.
add_executable(grasptune-isolated-read src/isolated_read_main.cpp)
target_link_libraries(grasptune-isolated-read PRIVATE gt_dataset gt_cpu_check grasptune_warnings)
add_dependencies(grasptune grasptune-isolated-read)

# The installable libraries behind include/grasptune/, made of the stages'
# static archives (every object is position independent) and the API:
#   grasptune::inference  libgrasptune_inference.so: load a model, estimate
#                         (util, nn, features, bank; no HDF5, glTF, renderer)
#   grasptune::grasptune  libgrasptune.so: data sets, training, experiments
function(grasptune_whole_archives target)
  set(items -Wl,--whole-archive)
  foreach(lib ${ARGN})
    list(APPEND items $<TARGET_FILE:${lib}>)
  endforeach()
  target_link_libraries(${target} PRIVATE ${items} -Wl,--no-whole-archive)
  add_dependencies(${target} ${ARGN})
endfunction()
add_library(grasptune_inference SHARED src/api/model_api.cpp $<TARGET_OBJECTS:gt_cpu_check_library>)
grasptune_whole_archives(grasptune_inference gt_util gt_pose gt_nn gt_features gt_bank gt_model)
target_link_libraries(grasptune_inference PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt PNG::PNG
                      OpenMP::OpenMP_CXX grasptune_warnings)
add_library(grasptune_library SHARED src/api/full_api.cpp)
grasptune_whole_archives(grasptune_library gt_hand gt_grasp gt_render gt_dataset gt_experiments gt_reproduce)
target_link_libraries(grasptune_library PUBLIC grasptune_inference
                      PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt PNG::PNG OpenMP::OpenMP_CXX
                              TinyGLTF::TinyGLTF hdf5::hdf5 ZLIB::ZLIB grasptune_warnings)
foreach(lib grasptune_inference grasptune_library)
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
                             PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
  set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                        INSTALL_RPATH "$ORIGIN")
endforeach()
if(GRASPTUNE_PCH)
  target_precompile_headers(grasptune_inference REUSE_FROM gt_util)
  target_precompile_headers(grasptune_library REUSE_FROM gt_util)
endif()
set_target_properties(grasptune_inference PROPERTIES EXPORT_NAME inference)
set_target_properties(grasptune_library PROPERTIES OUTPUT_NAME grasptune EXPORT_NAME grasptune)
add_dependencies(grasptune_library grasptune-isolated-read)
if(GRASPTUNE_TESTS)
  # A program of the library's alone, for the CPU check's test in test_bank.
  add_executable(test_cpu_check_library tests/bank/cpu_check_library_program.cpp)
  target_link_libraries(test_cpu_check_library PRIVATE grasptune_inference)
  add_dependencies(test_bank test_cpu_check_library)
endif()

# cmake --install build --prefix P: headers, both libraries and their CMake
# package (find_package(grasptune CONFIG)), the CLI, the Python module, the
# default hand mesh.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS grasptune_inference grasptune_library EXPORT grasptuneTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/grasptune DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS grasptune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS grasptune-isolated-read RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/grasptune)
set(gt_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/grasptune)
install(EXPORT grasptuneTargets NAMESPACE grasptune:: DESTINATION ${gt_cmake_dir})
configure_package_config_file(cmake/grasptuneConfig.cmake.in ${CMAKE_BINARY_DIR}/grasptuneConfig.cmake
                              INSTALL_DESTINATION ${gt_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/grasptuneConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/grasptuneConfig.cmake ${CMAKE_BINARY_DIR}/grasptuneConfigVersion.cmake
        DESTINATION ${gt_cmake_dir})
install(FILES data/hand/right.glb data/hand/LICENSE.md DESTINATION ${CMAKE_INSTALL_DATADIR}/grasptune/hand OPTIONAL)
# The built-in grasp classes (compiled in; installed as a start for one's own
# --grasp-table file) and the example table.
install(FILES data/grasp_classes.json examples/grasp_tripod.json DESTINATION ${CMAKE_INSTALL_DATADIR}/grasptune)

# End to end: `grasptune reproduce` on a tiny set (6 actions, views 0 and 20,
# 8 frames, split 2/1/3, quick grid, 2 repeats, both data sets, every method),
# then tests/experiments/check_results.py on what it wrote.
set(GT_REPRODUCE_DIR ${CMAKE_BINARY_DIR}/test-reproduce)
add_test(NAME reproduce_small_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${GT_REPRODUCE_DIR})
set_tests_properties(reproduce_small_clean PROPERTIES FIXTURES_SETUP reproduce_clean)
add_test(NAME reproduce_small
         COMMAND grasptune reproduce --out ${GT_REPRODUCE_DIR}/out --cache ${GT_REPRODUCE_DIR}/cache
                 --actions 6 --frames 8 --views 0,20 --split 2/1/3 --components 8 --quick --repeats 2 --quiet
                 --hand ${CMAKE_SOURCE_DIR}/data/hand/right.glb)
set_tests_properties(reproduce_small PROPERTIES FIXTURES_REQUIRED reproduce_clean FIXTURES_SETUP reproduce_results
                     TIMEOUT 300)
add_test(NAME check_results
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/check_results.py ${GT_REPRODUCE_DIR}/out)
set_tests_properties(check_results PROPERTIES FIXTURES_REQUIRED reproduce_results TIMEOUT 300)

# The installed package used as a consumer would: install into a temporary
# prefix, build examples/cpp against it, run it (tests/install/consumer.sh).
if(GRASPTUNE_TESTS)
  add_test(NAME installed_consumer
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/test-install ${CMAKE_CXX_COMPILER}
                   $<IF:$<BOOL:${GRASPTUNE_PYTHON}>,${GRASPTUNE_PYTHON_EXECUTABLE},none> "${GRASPTUNE_PYTHON_INSTALL_DIR}")
  # (Not RUN_SERIAL: it reads the build folder, which no other test writes,
  # and runs beside them like the other script tests.)
  set_tests_properties(installed_consumer PROPERTIES TIMEOUT 600 COST 60
    ENVIRONMENT "GT_CONSUMER_LINK_FLAGS=${GT_SANITIZE_CONSUMER_FLAGS};GT_PYTHON_PRELOAD=${GT_ASAN_RUNTIME}")
endif()

# SIGINT and SIGTERM during generate and reproduce leave no partial output; a
# reproduce rerun reuses the finished runs and equals an uninterrupted run.
add_test(NAME cli_interrupt_and_reuse
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/interrupt_test.py $<TARGET_FILE:grasptune>
                 ${CMAKE_SOURCE_DIR}/data/hand/right.glb ${CMAKE_BINARY_DIR}/test-interrupt)
set_tests_properties(cli_interrupt_and_reuse PROPERTIES TIMEOUT 300)

# A user's grasp class (examples/grasp_tripod.json) through generate, train,
# estimate and eval; bad tables exit 1 naming file, class and field.
add_test(NAME cli_grasp_table
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/grasp_table_test.py $<TARGET_FILE:grasptune>
                 ${CMAKE_SOURCE_DIR}/data/hand/right.glb ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-grasp-table)
set_tests_properties(cli_grasp_table PROPERTIES TIMEOUT 300)
# README.md and docs/, the results tables script, pip install (cmake/docs_tests.cmake).
include(cmake/docs_tests.cmake)
# Issue 28: a model with image normalisation finds the hand in 640 x 480 PNGs
# (frames pasted at a random place and scale) as well as in the frames alone.
add_test(NAME cli_large_frame
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/large_frame_test.py $<TARGET_FILE:grasptune>
                 ${CMAKE_SOURCE_DIR}/data/hand/right.glb ${CMAKE_BINARY_DIR}/test-large-frame)
set_tests_properties(cli_large_frame PROPERTIES TIMEOUT 300 COST 50)
# The longest tests first (CTest starts tests by decreasing COST), so that
# none of them is left running alone at the end of `ctest -j`.
set_tests_properties(cli_interrupt_and_reuse PROPERTIES COST 100)
set_tests_properties(cli_grasp_table reproduce_small PROPERTIES COST 50)
# Every test added here (the scripts, the Python tests) gets the test
# environment above; the GoogleTest cases get it through gtest_discover_tests.
get_property(gt_script_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${gt_script_tests} PROPERTIES ENVIRONMENT_MODIFICATION "${GT_TEST_ENV_MODIFICATION}")

file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*_bench.cpp)
if(bench_srcs AND GRASPTUNE_TESTS)
  # Built by `make bench` (cmake --build build --target grasptune_bench),
  # not by the default build that `make test` and `make reproduce` need.
  add_executable(grasptune_bench EXCLUDE_FROM_ALL ${bench_srcs})
  target_link_libraries(grasptune_bench PRIVATE gt_experiments gt_cpu_check benchmark::benchmark_main grasptune_warnings)
endif()

if(GRASPTUNE_FUZZ)
  add_subdirectory(fuzz)
endif()
