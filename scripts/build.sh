#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Configure and build one CMake preset (default: ci), optionally only some targets:
#   scripts/build.sh [PRESET] [--target T ...]
# demo.sh and test.sh both use the ci preset (warnings as errors, asserts on), so running
# both builds the libraries and the tool once (demo.sh builds the tool only, test.sh the rest).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-ci}"
shift || true
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$(nproc)" "$@"
