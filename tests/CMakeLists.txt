find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per concept group; each test case is registered with ctest.
function(vinesim_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vinesim::options GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(group controller body_model body_sim base_station scenes sim cli scenario batch fit python fuzz soak)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${group}/CMakeLists.txt)
    add_subdirectory(${group})
  endif()
endforeach()
