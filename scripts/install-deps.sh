#!/usr/bin/env bash
# Installs every build, test and report dependency of cellbreak from Debian 12
# packages. Idempotent: apt-get skips what is already there. Run as root (or with sudo).
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ ccache pkg-config clang-format
  # FEM (pulls PETSc, Trilinos, p4est, OpenMPI, TBB)
  libdeal.ii-dev
  # KLU, the rigid grains' reduced solve (deal.II pulls it too; named because fem/ links it)
  libsuitesparse-dev
  # geometry, linear algebra, output, CLI, files, logging
  libcgal-dev libeigen3-dev libvtk9-dev libcli11-dev nlohmann-json3-dev
  libspdlog-dev libfmt-dev
  # the limit-load LP (limit/)
  coinor-libclp-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # report figures and the headless rendering check
  gnuplot-nox chromium
)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"
