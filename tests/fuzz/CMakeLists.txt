# Fuzz harnesses of the input parsers (docs/design/reliability.md, "Fuzzing"): one
# LLVMFuzzerTestOneInput per parser, NAME_fuzz.cpp, with its seed corpus
# listed in seeds/NAME.txt (shipped files and tests/fuzz/corpus/NAME).
#  * Always: the harness linked into smoke_driver.cpp (this compiler, no
#    sanitizer) as fuzz_smoke_NAME, and ctest fuzz.NAME runs 10^4 seeded
#    mutations of its seeds.
#  * With -DVINESIM_FUZZ=ON (clang): the harness linked into libFuzzer as
#    fuzz_NAME; scripts/fuzz.sh builds these under ASan + UBSan and runs
#    each for N executions.
set(VINESIM_FUZZ_HARNESSES scene robot teleop log measured cases sweep set mesh)

add_library(fuzz_smoke_driver OBJECT smoke_driver.cpp)
target_link_libraries(fuzz_smoke_driver PRIVATE vinesim::options)

foreach(h ${VINESIM_FUZZ_HARNESSES})
  # Seed lines marked "# long" are left to the long campaigns (seeds/scene.txt).
  # ENCODING UTF-8: by default a non-ASCII byte (the í of Chavín in a comment) ends a string and splits the line.
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h}.txt seeds REGEX "^[^#]" ENCODING UTF-8)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${h}.txt)
  list(FILTER seeds EXCLUDE REGEX "# long")
  list(TRANSFORM seeds PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(fuzz_smoke_${h} ${h}_fuzz.cpp $<TARGET_OBJECTS:fuzz_smoke_driver>)
  target_link_libraries(fuzz_smoke_${h} PRIVATE vinesim::options vine_scenes)
  target_compile_definitions(fuzz_smoke_${h} PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz.${h} COMMAND fuzz_smoke_${h} --runs 10000 ${seeds})
  set_tests_properties(fuzz.${h} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(VINESIM_FUZZ)
    add_executable(fuzz_${h} ${h}_fuzz.cpp)
    target_link_libraries(fuzz_${h} PRIVATE vinesim::options vine_scenes)
    target_compile_definitions(fuzz_${h} PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
# The mesh reader's child has a memory bound; under ASan, operator new must
# throw at it as libstdc++'s does (tests/asan_throwing_new.cpp).
if(VINESIM_SANITIZE)
  target_sources(fuzz_smoke_mesh PRIVATE ${PROJECT_SOURCE_DIR}/tests/asan_throwing_new.cpp)
  if(VINESIM_FUZZ)
    target_sources(fuzz_mesh PRIVATE ${PROJECT_SOURCE_DIR}/tests/asan_throwing_new.cpp)
  endif()
endif()
