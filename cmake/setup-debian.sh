#!/usr/bin/env bash
# Installs every Debian 12 package soccerbiped needs to build, test and run.
# Run as root (or with sudo available). Skips apt entirely when all are present.
set -euo pipefail

packages=(
  cmake g++ make pkg-config          # toolchain
  libeigen3-dev                      # Eigen: math and quaternions (core)
  libfmt-dev                         # fmt: formatting (core)
  nlohmann-json3-dev                 # nlohmann_json: data files (core)
  libode-dev                         # ODE 0.16 backend
  libbullet-dev libbullet-extras-dev # Bullet 3.24 backend (double precision)
  libmujoco-dev                      # MuJoCo 2.2 backend
  catch2                             # Catch2 v2: tests
  libcli11-dev                       # CLI11: example command lines
  libbenchmark-dev                   # Google Benchmark: tests/benchmarks
  libpagmo-dev                       # pagmo2 2.18: CMA-ES of soccerbiped-optimize
  slurmctld slurmd slurm-client munge  # Slurm: the eval's and optimiser's --launcher slurm (a local test cluster)
  libglfw3-dev libgl-dev libpng-dev  # soccerbiped-view (optional): window, OpenGL, PNG frames
  xvfb xauth                         # xvfb-run: the viewer's screenshot tests without a display
  python3                            # tests/style: the function-length check
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-debian: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup-debian: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
