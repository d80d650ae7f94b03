#!/usr/bin/env bash
# Install what is missing (Debian 12, as root), configure and build selm in ./build.
#   ./setup.sh            build type RelWithDebInfo
#   BUILD=dir ./setup.sh  another build directory; extra arguments go to cmake
set -euo pipefail
cd "$(dirname "$0")"
build=${BUILD:-build}

missing=()
while read -r pkg; do
  case "$pkg" in ''|'#'*) continue ;; esac
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$pkg")
done < .ci/debian-packages
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" > "$build.cmake.log" 2>&1 ||
  { cat "$build.cmake.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
