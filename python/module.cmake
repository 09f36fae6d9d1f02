# The Python module `grasptune`: build/python/grasptune.<abi>.so with its type
# stubs beside it, importable with PYTHONPATH=build/python.
set(Python_EXECUTABLE ${GRASPTUNE_PYTHON_EXECUTABLE})
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pybind11; print(pybind11.get_cmake_dir())"
                OUTPUT_VARIABLE pybind11_cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE pybind11_found)
if(NOT pybind11_found EQUAL 0)
  message(FATAL_ERROR "pybind11 is not importable by ${Python_EXECUTABLE} (Debian: python3-pybind11; scripts/setup installs it)")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED HINTS ${pybind11_cmake_dir})
execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_found)
if(NOT numpy_found EQUAL 0)
  message(FATAL_ERROR "numpy is not importable by ${Python_EXECUTABLE} (Debian: python3-numpy)")
endif()

set(GT_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (a slow link for nothing measurable here).
pybind11_add_module(grasptune_python NO_EXTRAS ${py_srcs})
grasptune_glue_code(grasptune_python NO_PCH)
set_target_properties(grasptune_python PROPERTIES OUTPUT_NAME grasptune LIBRARY_OUTPUT_DIRECTORY ${GT_PYTHON_DIR})
target_link_libraries(grasptune_python PRIVATE gt_reproduce gt_cpu_check_library grasptune_warnings)
add_dependencies(grasptune_python grasptune-isolated-read)
add_custom_command(TARGET grasptune_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_LIST_DIR}/grasptune.pyi
                           ${GT_PYTHON_DIR}/grasptune.pyi)

if(GRASPTUNE_TESTS)
  # pytest on tests/python against the module in the build tree and the CLI.
  add_test(NAME python_tests
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600 COST 80
    ENVIRONMENT "PYTHONPATH=${GT_PYTHON_DIR};GRASPTUNE_CLI=$<TARGET_FILE:grasptune>;GRASPTUNE_HAND=${CMAKE_SOURCE_DIR}/data/hand/right.glb;${GT_SANITIZE_PYTHON_ENV}")
endif()

# Installed beside Debian's own modules unless told otherwise.
set(GRASPTUNE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS grasptune_python LIBRARY DESTINATION ${GRASPTUNE_PYTHON_INSTALL_DIR})
install(FILES ${CMAKE_CURRENT_LIST_DIR}/grasptune.pyi DESTINATION ${GRASPTUNE_PYTHON_INSTALL_DIR})
