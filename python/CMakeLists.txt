# The Python module `vinesim` (pybind11): the package python/vinesim (pure
# Python: argument shapes, tables) around the extension vinesim._core, a thin
# layer over the same libraries as the CLI. Both land in build/python/vinesim,
# so PYTHONPATH=build/python makes `import vinesim` work after the build.
# Python and pybind11 are found in cmake/Dependencies.cmake.
#
# NO_EXTRAS: no link-time optimisation of the module (the libraries it wraps
# are built like the CLI's, and the module's own code is glue).
set(VINESIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the importable package is built")

pybind11_add_module(vinesim_python MODULE NO_EXTRAS
  src/module.cpp
  src/input_error.cpp
  src/json_convert.cpp
  src/scene_binding.cpp
  src/operator_args.cpp
  src/simulation.cpp
  src/simulation_binding.cpp
  src/batch_binding.cpp)
set_target_properties(vinesim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${VINESIM_PYTHON_DIR}/vinesim)
target_include_directories(vinesim_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(vinesim_python PRIVATE VINESIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(vinesim_python PRIVATE vinesim::options vine_sim vine_batch vine_scenes vine_render
  nlohmann_json::nlohmann_json fmt::fmt)
# The libraries' symbols stay inside the module: calls between them are then
# direct, as in the CLI, instead of going through the PLT of an exported
# symbol (measured: bench_python), and they cannot clash with another module's.
target_link_options(vinesim_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python files, copied next to the extension whenever they change.
set(VINESIM_PY_FILES __init__.py)
set(copied)
foreach(f ${VINESIM_PY_FILES})
  add_custom_command(OUTPUT ${VINESIM_PYTHON_DIR}/vinesim/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/vinesim/${f}
            ${VINESIM_PYTHON_DIR}/vinesim/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vinesim/${f}
    COMMENT "vinesim (Python): ${f}")
  list(APPEND copied ${VINESIM_PYTHON_DIR}/vinesim/${f})
endforeach()
add_custom_target(vinesim_python_files ALL DEPENDS ${copied})
add_dependencies(vinesim_python vinesim_python_files)

# `cmake --install build` puts the package where Debian's python3 finds it
# (dist-packages under the prefix).
set(VINESIM_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "install folder of the vinesim package, relative to the prefix")
install(TARGETS vinesim_python LIBRARY DESTINATION ${VINESIM_PYTHON_INSTALL_DIR}/vinesim)
foreach(f ${VINESIM_PY_FILES})
  install(FILES vinesim/${f} DESTINATION ${VINESIM_PYTHON_INSTALL_DIR}/vinesim)
endforeach()
