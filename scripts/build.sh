#!/usr/bin/env bash
# Installs the dependencies (if missing), configures and builds hangarplan into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache may reuse objects across clones in other folders (as CI's are): paths below here count as relative.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(pwd)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)"
