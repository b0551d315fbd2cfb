vinesim_add_test(test_scenes
  test_util.cpp
  shipped_files_test.cpp
  broken_files_test.cpp
  fuzz_findings_test.cpp
  overrides_test.cpp
  teleop_test.cpp
  units_geometry_test.cpp
  start_clearance_test.cpp
  scoring_batch_test.cpp
  docs_examples_test.cpp
  layering_test.cpp)
target_link_libraries(test_scenes PRIVATE vine_scenes)
target_compile_definitions(test_scenes PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Its memory-bound tests need operator new to throw under ASan (tests/asan_throwing_new.cpp).
if(VINESIM_SANITIZE)
  target_sources(test_scenes PRIVATE ${PROJECT_SOURCE_DIR}/tests/asan_throwing_new.cpp)
endif()
