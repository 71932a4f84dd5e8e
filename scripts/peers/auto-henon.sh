#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Peer check: AUTO-07p (Debian package auto-07p) continues the fixed point of the Henon map
# x' = 1 - a x^2 + y, y' = b x (b = 0.3) over a in [-0.5, 1] in both directions from a = 0.2
# (IPS = -1: maps) and reports its fold (LP) and flip (PD) values, one per line:
#   LP <a>
#   PD <a>
# Exit 3 (and a message) if auto-07p is not installed. Used by tests/analysis/auto_peer_test.cpp.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v auto-07p >/dev/null 2>&1; then
  echo "auto-07p not installed (Debian package auto-07p; scripts/setup-deps.sh installs it)" >&2
  exit 3
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$here/auto-henon/henon.f90" "$here/auto-henon/c.henon" "$here/auto-henon/henon.auto" "$work/"
cd "$work"
# AUTO's driver is Python; use Debian's interpreter, whose path the package was built for.
PATH="/usr/bin:$PATH" auto-07p henon.auto > auto.log 2>&1 || { cat auto.log >&2; exit 1; }
# b.henon rows: BR PT TY LAB PAR(1) ...; type codes 2 = LP, 7 = PD (AUTO-07p manual, ch. 10).
awk '$1 != 0 && NF >= 5 && ($3 == 2 || $3 == 7) { print ($3 == 2 ? "LP" : "PD"), $5 }' b.henon
