#!/usr/bin/env bash
# Installs the Debian bookworm packages vinesim needs, only those missing.
# Runs as root (or through sudo when it is available). Idempotent: a second
# run with everything present does nothing and touches no network.
#   install-deps.sh          what the build, the test suite and the main job need
#   install-deps.sh --fuzz   also clang and libFuzzer, for scripts/fuzz.sh
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache git
  libbullet-dev libbullet-extras-dev   # Bullet 3.24, with the float64 build
  libeigen3-dev
  libsundials-dev                      # SUNDIALS 6 (CVODE)
  libassimp-dev
  libosmesa6-dev libegl-dev libegl-mesa0   # OSMesa (default) and surfaceless EGL on llvmpipe
  libyaml-cpp-dev
  libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libceres-dev                         # Ceres Solver: vinesim fit (docs/design/fit.md)
  gnuplot-nox                          # figures: plots of a run (scripts/plot_trajectory.sh), vinesim bench
  python3-jsonschema                   # test: vinesim bench --json against docs/bench_report.schema.json
  slurm-wlm munge                      # one-node Slurm for ctest batch.slurm_job_array (docs/batch.md)
  python3-dev python3-pybind11 python3-numpy   # the Python module (python/, docs/python.md)
  python3-pytest python3-matplotlib python3-pil   # its test suite (PIL reads PNGs) and examples
)

if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libfuzzer-14-dev)   # the libFuzzer harnesses of tests/fuzz (scripts/fuzz.sh)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: error: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
