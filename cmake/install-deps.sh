#!/usr/bin/env bash
# Installs the Debian packages nsc needs, and only the missing ones.
#   cmake/install-deps.sh          build and run dependencies
#   cmake/install-deps.sh --test   also what the test suite and benchmarks need (POV-Ray for parity
#                                  and tests/bench/targets.sh, gnuplot, Google Benchmark, time,
#                                  dpkg-dev and file for the package test, man-db for the man page,
#                                  clang-format for the style check, slurm-wlm and munge for the
#                                  one-node cluster of tests/farm/slurm_test.sh)
#   cmake/install-deps.sh --fuzz   also clang and its libFuzzer runtime (tests/fuzz/run_fuzz.sh)
#   cmake/install-deps.sh --package  also what `cpack -G DEB` needs (dpkg-shlibdeps, file)
set -euo pipefail

packages=(cmake g++ ninja-build pkg-config make
          libglm-dev libosmesa6-dev libosd-dev zlib1g-dev libpng-dev libopenexr-dev
          libopenimageio-dev libfreetype-dev catch2 python3
          libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev
          libocct-ocaf-dev libocct-foundation-dev)
case "${1:-}" in
  --test) packages+=(povray povray-includes povray-examples gnuplot-nox libbenchmark-dev time
                   dpkg-dev file man-db clang-format slurm-wlm munge) ;;
  --fuzz) packages+=(clang libclang-rt-14-dev) ;;
  --package) packages+=(dpkg-dev file) ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if ! command -v apt-get >/dev/null 2>&1; then
  echo "nsc: these packages are missing and apt-get is not available to install them:" >&2
  echo "  ${missing[*]}" >&2
  echo "Install their equivalents with your system's package manager, then run make again." >&2
  exit 1
fi
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then sudo=(sudo); else
    echo "nsc: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
  fi
fi
echo "nsc: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
