#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Install what is missing, build the ci preset (warnings as errors, asserts on) and run the
# whole suite with ctest (the [.slow] tier is excluded; run it with: ctest --preset slow).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh
bash scripts/build.sh ci
ctest --preset ci -j "$(nproc)"
