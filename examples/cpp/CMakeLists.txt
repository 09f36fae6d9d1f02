# A standalone consumer of an installed grasptune:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.20)
project(grasptune_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(grasptune CONFIG REQUIRED)

# Data set, training and an experiment: the full library.
add_executable(train_and_estimate train_and_estimate.cpp)
target_link_libraries(train_and_estimate PRIVATE grasptune::grasptune)
# Loading a model and estimating only: no HDF5, glTF or renderer.
add_executable(estimate_only estimate_only.cpp)
target_link_libraries(estimate_only PRIVATE grasptune::inference)
# PNG files of any size, the hand found in each: the inference library alone.
add_executable(estimate_png estimate_png.cpp)
target_link_libraries(estimate_png PRIVATE grasptune::inference)
