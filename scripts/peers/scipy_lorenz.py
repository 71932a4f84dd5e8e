#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""SciPy peer of scripts/bench/flows_bench.cpp (issue 5 benchmark, docs/performance.md "Flows").

The same three jobs, with scipy.integrate.solve_ivp written the way its documentation shows:

  section METHOD RTOL ATOL T_END OUT
      Lorenz (10, 28, 8/3) from (1, 1, 1) over [0, T_END] with an event function z - 27,
      direction = +1 (dz/dt > 0); crossings with t > 100 (the transient) are written to OUT as
      "t x y z". Prints "crossings N seconds S" (S: wall time of solve_ivp, transient included).
  images METHOD RTOL ATOL IN OUT
      For each point "x y z" of IN (on z = 27) the first event z - 27 = 0, direction +1, with
      t > 1e-6 (the start itself lies on the section), integrating from t = 0 for at most 5
      time units (return times on the attractor are 0.59-1.17). OUT: "t x y z" per point.
  spectrum METHOD RTOL ATOL TIME INTERVAL
      Benettin: the 12-D system (x, Phi) with Phi' = J(x) Phi integrated by solve_ivp over each
      INTERVAL, then Phi = QR (numpy.linalg.qr), lambda_i = <ln|R_ii|>/INTERVAL; transient 100
      (QR steps not averaged), 20 blocks for the standard error, as in tapdyn's
      flow_lyapunov_spectrum. Prints "seconds S l1 l2 l3 se1 se2 se3 sum".

METHOD is a solve_ivp method name (DOP853, RK45). Exit status 2 on bad arguments.
"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

SIGMA, RHO, BETA = 10.0, 28.0, 8.0 / 3.0
TRANSIENT = 100.0


def lorenz(t, u):
    x, y, z = u
    return [SIGMA * (y - x), x * (RHO - z) - y, x * y - BETA * z]


def section_event(t, u):
    return u[2] - 27.0


section_event.direction = 1.0


def write_rows(path, ts, ys):
    with open(path, "w") as f:
        for t, y in zip(ts, ys):
            f.write("%.17g %.17g %.17g %.17g\n" % (t, y[0], y[1], y[2]))


def section(method, rtol, atol, t_end, out):
    t0 = time.perf_counter()
    sol = solve_ivp(lorenz, (0.0, t_end), [1.0, 1.0, 1.0], method=method, rtol=rtol, atol=atol,
                    events=section_event)
    seconds = time.perf_counter() - t0
    if sol.status != 0:
        print("scipy_lorenz: solve_ivp failed: %s" % sol.message, file=sys.stderr)
        return 1
    te, ye = sol.t_events[0], sol.y_events[0]
    keep = te > TRANSIENT
    write_rows(out, te[keep], ye[keep])
    print("crossings %d seconds %.6f" % (int(keep.sum()), seconds))
    return 0


def images(method, rtol, atol, path_in, out):
    starts = np.loadtxt(path_in, ndmin=2)
    ts, ys = [], []
    t0 = time.perf_counter()
    for p in starts:
        sol = solve_ivp(lorenz, (0.0, 5.0), p, method=method, rtol=rtol, atol=atol,
                        events=section_event)
        te, ye = sol.t_events[0], sol.y_events[0]
        k = np.nonzero(te > 1e-6)[0]
        if len(k) == 0:
            print("scipy_lorenz: no image of %s" % p, file=sys.stderr)
            return 1
        ts.append(te[k[0]])
        ys.append(ye[k[0]])
    seconds = time.perf_counter() - t0
    write_rows(out, ts, ys)
    print("images %d seconds %.6f" % (len(ts), seconds))
    return 0


def variational(t, w):
    x, y, z = w[0], w[1], w[2]
    j = np.array([[-SIGMA, SIGMA, 0.0], [RHO - z, -1.0, -x], [y, x, -BETA]])
    phi = w[3:].reshape(3, 3)
    return np.concatenate((lorenz(t, w[:3]), (j @ phi).ravel()))


def spectrum(method, rtol, atol, total, interval):
    n_transient = int(round(TRANSIENT / interval))
    blocks = 20
    n_avg = max(blocks, int(round(total / interval)))
    block_len = n_avg // blocks
    w = np.concatenate(([1.0, 1.0, 1.0], np.eye(3).ravel()))
    t = 0.0
    sums = np.zeros(3)
    block_sum = np.zeros(3)
    block_means = []
    in_block = 0
    t0 = time.perf_counter()
    for n in range(n_transient + n_avg):
        sol = solve_ivp(variational, (t, t + interval), w, method=method, rtol=rtol, atol=atol)
        if sol.status != 0:
            print("scipy_lorenz: solve_ivp failed: %s" % sol.message, file=sys.stderr)
            return 1
        t += interval
        w = sol.y[:, -1].copy()
        q, r = np.linalg.qr(w[3:].reshape(3, 3))
        w[3:] = q.ravel()
        if n < n_transient:
            continue
        l = np.log(np.abs(np.diag(r))) / interval
        sums += l
        block_sum += l
        in_block += 1
        if in_block == block_len and len(block_means) < blocks:
            block_means.append(block_sum / block_len)
            block_sum = np.zeros(3)
            in_block = 0
    seconds = time.perf_counter() - t0
    mean = sums / n_avg
    b = len(block_means)
    se = np.sqrt(sum((m - mean) ** 2 for m in block_means) / (b * (b - 1)))
    print("seconds %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.9f"
          % (seconds, mean[0], mean[1], mean[2], se[0], se[1], se[2], mean.sum()))
    return 0


def main(argv):
    try:
        mode = argv[1] if len(argv) > 1 else ""
        if mode == "section" and len(argv) == 7:
            return section(argv[2], float(argv[3]), float(argv[4]), float(argv[5]), argv[6])
        if mode == "images" and len(argv) == 7:
            return images(argv[2], float(argv[3]), float(argv[4]), argv[5], argv[6])
        if mode == "spectrum" and len(argv) == 7:
            return spectrum(argv[2], float(argv[3]), float(argv[4]), float(argv[5]), float(argv[6]))
    except ValueError as e:
        print("scipy_lorenz: %s" % e, file=sys.stderr)
        return 2
    print("usage: scipy_lorenz.py section METHOD RTOL ATOL T_END OUT | images METHOD RTOL ATOL IN OUT"
          " | spectrum METHOD RTOL ATOL TIME INTERVAL", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
