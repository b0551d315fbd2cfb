# Compile options shared by every vinesim target, through one INTERFACE target.
#
# Determinism: -ffp-contract=off stops the compiler fusing a*b+c into an FMA,
# which would make results depend on the instruction set; no -ffast-math,
# which would let it reorder floating-point sums.
add_library(vinesim_options INTERFACE)
add_library(vinesim::options ALIAS vinesim_options)
target_compile_options(vinesim_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off -fno-fast-math)
# Position-independent code (for the Python module) would otherwise let GCC
# assume any exported function may be replaced at load time and stop it
# inlining them; nothing in vinesim is meant to be interposed.
if(CMAKE_POSITION_INDEPENDENT_CODE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(vinesim_options INTERFACE -fno-semantic-interposition)
endif()
if(VINESIM_SANITIZE AND VINESIM_TSAN)
  message(FATAL_ERROR "VINESIM_SANITIZE (ASan + UBSan) and VINESIM_TSAN cannot be combined")
endif()
if(VINESIM_SANITIZE)
  target_compile_options(vinesim_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(vinesim_options INTERFACE -fsanitize=address,undefined)
endif()
if(VINESIM_TSAN)
  target_compile_options(vinesim_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(vinesim_options INTERFACE -fsanitize=thread)
endif()
# libFuzzer's coverage instrumentation in every vinesim target, so that the
# fuzzers of tests/fuzz see which branches of the loaders an input reaches.
if(VINESIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VINESIM_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  target_compile_options(vinesim_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
