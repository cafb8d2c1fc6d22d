#!/usr/bin/env bash
# Installs the Debian packages sfnn-bench needs (only those missing: no apt work when all are
# present), then configures and builds into build/ (Release, -O2, no -march=native).
#
#   scripts/setup.sh            # install what is missing, configure, build
#   SFNN_JOBS=1 scripts/setup.sh
#   SFNN_SANITIZE=1 scripts/setup.sh   # an ASan + UBSan build in build-sanitize/ instead
#   SFNN_FUZZ=1 scripts/setup.sh       # the libFuzzer programs in build-fuzz/bin/fuzz/ instead
set -euo pipefail
cd "$(dirname "$0")/.."

# How long each phase took, for the fresh-machine budget (docs/PERFORMANCE.md).
phase_start=$SECONDS
phase_done() {
  echo "setup: $1 took $((SECONDS - phase_start)) s"
  phase_start=$SECONDS
}

packages=(
  build-essential cmake pkg-config clang-format-14
  libeigen3-dev libyaml-cpp-dev libcli11-dev
  libembree-dev libbullet-dev libpcl-dev liburdfdom-dev libassimp-dev
  libopencv-dev libosmesa6-dev
  libgtest-dev libgmock-dev libbenchmark-dev liboctomap-dev ompl-demos
  python3-matplotlib python3-numpy python3-open3d
  python3-dev pybind11-dev python3-pybind11 python3-pandas python3-pytest python3-yaml
  libcmark-gfm-dev libcmark-gfm-extensions-dev chromium chromium-driver python3-selenium
)
if [ "${SFNN_FUZZ:-0}" = 1 ]; then
  packages+=(clang-14 libfuzzer-14-dev libomp-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages present"
fi
phase_done apt

jobs=${SFNN_JOBS:-$(nproc)}
build=build
options=(-DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON -DBUILD_BENCHMARKS=ON)
targets=(all)
if [ "${SFNN_SANITIZE:-0}" = 1 ]; then
  # Benchmarks are left out: their timings mean nothing under the sanitizers. So is the Python
  # module: an ASan library cannot load into Debian's uninstrumented python3.
  build=build-sanitize
  options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON -DBUILD_BENCHMARKS=OFF -DSFNN_PYTHON=OFF
           "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
           "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined"
           "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined")
fi
if [ "${SFNN_FUZZ:-0}" = 1 ]; then
  # clang for libFuzzer; the project's code is instrumented for coverage and the sanitizers, the
  # Debian libraries (GCC-built) link as they are.
  build=build-fuzz
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  options=(-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
           -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF -DBUILD_BENCHMARKS=OFF -DSFNN_PYTHON=OFF -DSFNN_FUZZ=ON
           "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
  targets=(fuzz_config fuzz_robot fuzz_mesh)
fi
cmake -S . -B "$build" "${options[@]}" > "$build.log" 2>&1 || { cat "$build.log"; exit 1; }
phase_done configure
cmake --build "$build" -j"$jobs" --target "${targets[@]}" >> "$build.log" 2>&1 || { tail -n 60 "$build.log"; exit 1; }
phase_done build
echo "setup: built ${targets[*]} in $build/ (log in $build.log)"
