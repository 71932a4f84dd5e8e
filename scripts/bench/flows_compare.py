#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Accuracy figures for scripts/bench-flows.sh (files of "t x y z" rows, section z = 27).

  flows_compare.py images REF FILE   one-step images of the same start points, row by row:
      prints "pos_max pos_median t_max t_median": the distance |(x, y) - (x, y)_ref| on the
      section and |t - t_ref| (the return time), maximum and median over the points.
  flows_compare.py residual FILE     prints max |z - 27| over the rows.
"""
import sys

import numpy as np


def main(argv):
    if len(argv) == 4 and argv[1] == "images":
        ref, code = np.loadtxt(argv[2], ndmin=2), np.loadtxt(argv[3], ndmin=2)
        if ref.shape != code.shape:
            print("flows_compare: %s has %d rows, %s has %d" % (argv[2], len(ref), argv[3], len(code)),
                  file=sys.stderr)
            return 1
        pos = np.hypot(code[:, 1] - ref[:, 1], code[:, 2] - ref[:, 2])
        dt = np.abs(code[:, 0] - ref[:, 0])
        print("%.2e %.2e %.2e %.2e" % (pos.max(), np.median(pos), dt.max(), np.median(dt)))
        return 0
    if len(argv) == 3 and argv[1] == "residual":
        rows = np.loadtxt(argv[2], ndmin=2)
        print("%.1e" % np.abs(rows[:, 3] - 27.0).max())
        return 0
    print("usage: flows_compare.py images REF FILE | residual FILE", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
