# vine_scenes: scene, robot and teleop files. yaml-cpp is included by one file
# of this directory only; assimp loads meshes.
add_library(vine_scenes STATIC
  build_info.cpp
  diagnostic.cpp
  document.cpp
  text_file.cpp
  yaml_document.cpp
  schema.cpp
  overrides.cpp
  robot_loader.cpp
  teleop.cpp
  teleop_loader.cpp
  csv_rows.cpp
  measured_log.cpp
  fit_file.cpp
  isolated_call.cpp
  mesh.cpp
  scene_loader.cpp
  start_clearance.cpp
  batch.cpp
  validate.cpp
  scoring.cpp
)
target_include_directories(vine_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(vine_scenes PRIVATE VINESIM_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
target_link_libraries(vine_scenes
  PUBLIC vine_model vine_controller
  PRIVATE vinesim::options vinesim::dep_yaml vinesim::dep_assimp)
