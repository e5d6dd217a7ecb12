#!/usr/bin/env bash
# Installs, from Debian 12's archive, what building and testing prisme needs and is not
# already installed. Idempotent: a second run installs nothing. Run as root.
set -euo pipefail
packages=(
  build-essential cmake
  libembree-dev libopenexr-dev libopencolorio-dev libglm-dev libtinyobjloader-dev
  libtbb-dev libcli11-dev libpng-dev libgtest-dev libbenchmark-dev
  # PLY and glTF meshes (assimp); image textures (OpenImageIO). Debian 12's OpenImageIO
  # CMake package names its command-line tools as imported targets and fails to configure
  # when they are absent, so openimageio-tools is needed although prisme runs none of them.
  libassimp-dev libopenimageio-dev openimageio-tools
  # fuzz/run.sh: clang 14, its runtimes (libclang_rt.fuzzer and the sanitizers), and
  # llvm-symbolizer for readable stack traces in findings.
  clang libclang-rt-14-dev llvm-14
  # The cluster test (scripts/slurm-local-cluster.sh): Slurm with munge, and ss for free ports.
  slurm-wlm munge iproute2
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
