# The Python module's pytest suite (python/, docs/python.md): one ctest per
# test file, run by Debian's python3 with the package built into
# build/python and the CLI it is compared with. Short runs only (a few
# simulated seconds each), so the group stays within a couple of minutes.
if(NOT VINESIM_BUILD_PYTHON)
  return()
endif()
if(VINESIM_SANITIZE)
  # The interpreter is not built with the sanitizers: the module cannot load.
  message(STATUS "vinesim: the Python tests are skipped in the sanitizer build")
  return()
endif()

set(VINESIM_PYTEST_FILES
  test_scene
  test_run
  test_state
  test_operator
  test_capture
  test_render
  test_threads
  test_batch
  test_examples)
foreach(t ${VINESIM_PYTEST_FILES})
  add_test(NAME python.${t}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py)
  set_tests_properties(python.${t} PROPERTIES
    LABELS python
    TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${VINESIM_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;VINESIM_CLI=$<TARGET_FILE:vinesim>;VINESIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
