# Finds the six libraries of the design card (Bullet, Eigen, SUNDIALS, assimp,
# OSMesa, yaml-cpp) plus the helpers, all from Debian bookworm packages, and
# wraps each in a small INTERFACE target `vinesim::dep_<name>` so that a layer
# states which outside library it may see by linking exactly that target.
find_package(PkgConfig REQUIRED)

# Bullet: Debian's FindBullet/BulletConfig give the single-precision build or
# broken relative paths; the float64 .pc gives the double build and carries
# -DBT_USE_DOUBLE_PRECISION. sim/ checks the precision at compile time.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(vinesim_dep_bullet INTERFACE)
target_link_libraries(vinesim_dep_bullet INTERFACE PkgConfig::BULLET)
add_library(vinesim::dep_bullet ALIAS vinesim_dep_bullet)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(vinesim_dep_eigen INTERFACE)
target_link_libraries(vinesim_dep_eigen INTERFACE Eigen3::Eigen)
add_library(vinesim::dep_eigen ALIAS vinesim_dep_eigen)

find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
add_library(vinesim_dep_sundials INTERFACE)
target_link_libraries(vinesim_dep_sundials INTERFACE
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
add_library(vinesim::dep_sundials ALIAS vinesim_dep_sundials)

find_package(assimp 5 REQUIRED)
add_library(vinesim_dep_assimp INTERFACE)
target_link_libraries(vinesim_dep_assimp INTERFACE assimp::assimp)
add_library(vinesim::dep_assimp ALIAS vinesim_dep_assimp)

# yaml-cpp 0.7 (bookworm) names its target `yaml-cpp`; 0.8 adds `yaml-cpp::yaml-cpp`.
find_package(yaml-cpp REQUIRED)
add_library(vinesim_dep_yaml INTERFACE)
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(vinesim_dep_yaml INTERFACE yaml-cpp::yaml-cpp)
else()
  target_link_libraries(vinesim_dep_yaml INTERFACE yaml-cpp)
endif()
add_library(vinesim::dep_yaml ALIAS vinesim_dep_yaml)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(vinesim_dep_osmesa INTERFACE)
target_link_libraries(vinesim_dep_osmesa INTERFACE PkgConfig::OSMESA)
add_library(vinesim::dep_osmesa ALIAS vinesim_dep_osmesa)

find_package(PNG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Ceres Solver: the least-squares solver of `vinesim fit` (sim/fit/; why Ceres: docs/design/fit.md).
find_package(Ceres REQUIRED)
add_library(vinesim_dep_ceres INTERFACE)
target_link_libraries(vinesim_dep_ceres INTERFACE Ceres::ceres)
add_library(vinesim::dep_ceres ALIAS vinesim_dep_ceres)

# The Python module (python/) and its benchmark. Debian's interpreter is
# preferred over whatever `python3` is first on PATH (pyenv, a venv):
# pybind11, NumPy and pytest come from Debian packages
# (scripts/install-deps.sh), installed for /usr/bin/python3.
if(VINESIM_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG REQUIRED)
endif()
