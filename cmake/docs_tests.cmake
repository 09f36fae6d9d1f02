# Tests of what a user reads and installs: README.md and docs/ (lengths, no
# history), the results tables script, pip install of the Python module and
# the README's command-line quick start.
add_test(NAME docs_check COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_docs.py ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES TIMEOUT 60)

# docs/results.md is the results.md of a reproduce: the parts that do not
# depend on the run must be what the tiny reproduce's results.md says.
add_test(NAME results_page
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_results_page.py ${CMAKE_SOURCE_DIR}/docs/results.md
                 ${GT_REPRODUCE_DIR}/out/results.md --static)
set_tests_properties(results_page PROPERTIES FIXTURES_REQUIRED reproduce_results TIMEOUT 60)

# scripts/results_tables.py on the tiny reproduce's results.json.
add_test(NAME results_tables
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/experiments/results_tables_test.py
                 ${CMAKE_SOURCE_DIR}/scripts/results_tables.py ${GT_REPRODUCE_DIR}/out)
set_tests_properties(results_tables PROPERTIES FIXTURES_REQUIRED reproduce_results TIMEOUT 120)

if(GRASPTUNE_PYTHON)
  # pip into a fresh venv, offline, reusing this build folder's module.
  add_test(NAME python_pip_install
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/pip_install.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_BINARY_DIR}/test-pip ${GRASPTUNE_PYTHON_EXECUTABLE})
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 300 COST 40
                       ENVIRONMENT "${GT_SANITIZE_PYTHON_ENV}")
endif()

# The README's command-line quick start, as written there.
add_test(NAME readme_quick_start
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/readme_quick_start.sh ${CMAKE_SOURCE_DIR}/README.md
                 $<TARGET_FILE:grasptune> ${CMAKE_BINARY_DIR}/test-readme)
set_tests_properties(readme_quick_start PROPERTIES TIMEOUT 300 COST 45
                     ENVIRONMENT "GRASPTUNE_HAND=${CMAKE_SOURCE_DIR}/data/hand/right.glb")
