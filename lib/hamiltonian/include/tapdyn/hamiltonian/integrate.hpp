// SPDX-License-Identifier: MIT
#pragma once
/// Fixed-step integration of a Hamiltonian system with invariant monitoring.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

namespace tapdyn::hamiltonian {

/// Options of `integrate`.
struct IntegrateOptions {
  double dt = 1e-3;          ///< time step (system time units); negative integrates backwards, 0 is invalid
  long long steps = 1000;    ///< number of steps (>= 1)
  long long record_every = 1;  ///< keep the state and invariants every this many steps (>= 1)
};
void validate(const IntegrateOptions& o);

template <class V>
void visit_fields(IntegrateOptions& o, V&& v) {
  v("dt", o.dt, "time step");
  v("steps", o.steps, "number of steps");
  v("record_every", o.record_every, "record the state and invariants every this many steps");
}

/// A recorded trajectory with its invariants.
struct IntegrateResult {
  Status status = Status::not_run;
  std::string message;                ///< why the status is what it is (names step and particles)
  long long steps_done = 0;           ///< steps completed successfully
  std::vector<double> times;          ///< recorded times (t = 0 first)
  std::vector<Eigen::VectorXd> states;
  std::vector<Invariants> invariants;
};

/// Integrates `sys` from `z0` with `stepper` (any odeint-style stepper of this module) for
/// `opt.steps` steps of `opt.dt`, recording every `record_every` steps and the last step.
/// Fails with a status, never with NaN output: Status::non_finite when the state leaves
/// the domain (coincident particles, a BEC vortex reaching R, non-finite values), naming
/// the step and the particles; Status::not_converged when an implicit stepper's
/// iteration failed, naming the step. The states before the failure are kept.
template <class System, class Stepper>
IntegrateResult integrate(const System& sys, Stepper& stepper, const Eigen::VectorXd& z0,
                          const IntegrateOptions& opt = {}) {
  validate(opt);
  validate(sys);
  if (z0.size() != sys.dimension())
    throw InvalidArgument("initial state has " + std::to_string(z0.size()) + " coordinates; the system needs " +
                          std::to_string(sys.dimension()));
  IntegrateResult r;
  if (auto bad = singularity(sys, z0)) throw InvalidArgument("initial state: " + *bad);
  Eigen::VectorXd z = z0;
  auto record = [&](double t) {
    r.times.push_back(t);
    r.states.push_back(z);
    r.invariants.push_back(invariants(sys, z));
  };
  record(0.0);
  Progress progress("steps", opt.steps);
  for (long long n = 1; n <= opt.steps; ++n) {
    progress.advance();
    const double t = static_cast<double>(n - 1) * opt.dt;
    const Eigen::VectorXd before = z;
    stepper.do_step(sys, z, t, opt.dt);
    if constexpr (requires { stepper.converged(); }) {
      if (!stepper.converged()) {
        r.status = Status::not_converged;
        r.message = "step " + std::to_string(n) + " (t = " + format_double(t) +
                    "): the implicit stage equations did not converge; reduce dt";
        return r;
      }
    }
    const bool finite = z.allFinite();
    const bool due = n % opt.record_every == 0 || n == opt.steps;
    std::optional<std::string> bad;
    if (!finite || due) bad = singularity(sys, z);
    if (bad) {
      if (!finite) {
        if (auto before_bad = singularity(sys, before)) bad = before_bad;
        else bad = *bad + " (state before the step was regular; reduce dt)";
      }
      r.status = Status::non_finite;
      r.message = "step " + std::to_string(n) + ": " + *bad;
      return r;
    }
    r.steps_done = n;
    if (due) {
      record(static_cast<double>(n) * opt.dt);
      if (!std::isfinite(r.invariants.back().energy)) {
        r.status = Status::non_finite;
        r.message = "step " + std::to_string(n) + ": the energy is not finite";
        return r;
      }
    }
  }
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::hamiltonian
