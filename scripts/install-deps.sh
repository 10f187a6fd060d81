#!/usr/bin/env bash
# Installs the Debian 12 packages hangarplan builds against. Idempotent: packages already
# present are skipped, and apt-get is only called when something is missing.
# --dev adds what the sanitizer and fuzzing build needs (clang with its sanitizer and libFuzzer runtimes).
set -euo pipefail

packages=(
  build-essential cmake ccache pkg-config
  libeigen3-dev liboctomap-dev libfcl-dev libcgal-dev libassimp-dev
  catch2 nlohmann-json3-dev libcli11-dev libompl-dev libboost-filesystem-dev
  libgeographiclib-dev libproj-dev proj-data proj-bin libminizip-dev zlib1g-dev libsqlite3-dev libpq-dev postgresql
  chromium fonts-dejavu-core
)
# Node.js and npm (for the glTF validator the tests run): the machine's own if it has them.
command -v npm > /dev/null || packages+=(nodejs npm)

if [ "${1:-}" = "--dev" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Khronos' glTF validator from npm's registry, as the lock file pins it (tests/test_export.cpp).
validator="$(dirname "$0")/../tools/gltf-validator"
if [ ! -f "$validator/node_modules/gltf-validator/package.json" ] || [ "$validator/package-lock.json" -nt "$validator/node_modules" ]; then
  echo "install-deps: npm ci in tools/gltf-validator"
  npm ci --prefix "$validator" --no-audit --no-fund --loglevel=error
fi
