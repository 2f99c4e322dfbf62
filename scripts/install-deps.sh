#!/usr/bin/env bash
# Installs every Debian package quasar's build, tests and benchmarks need.
# Idempotent: when everything is present it only checks and returns.
set -euo pipefail
pkgs=(build-essential cmake ninja-build pkg-config git
      libgtest-dev libgmock-dev googletest libbenchmark-dev
      libbdd-dev mona nlohmann-json3-dev libcli11-dev ccache
      python3-matplotlib pybind11-dev python3-dev python3-pytest graphviz chromium tmux
      clang libclang-rt-14-dev  # clang++ and libFuzzer (a recommendation of clang, not a dependency)
      clang-format  # the clang_format test
      parallel)  # GNU parallel: the sharded analyze test (quasar analyze --jobs-file)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
