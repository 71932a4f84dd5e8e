// SPDX-License-Identifier: MIT
// Invariant analysis of a finished run: relative errors of H and the impulses, their summary.
#include <algorithm>
#include <array>
#include <cmath>

#include "system_kind.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/hamiltonian/run.hpp"

namespace tapdyn::hamiltonian {

namespace {
using detail::is_magnets;
using detail::space_dimension;

/// The initial state of a run and how it is laid out: n bodies in d dimensions, magnets as
/// (positions, momenta), vortices as (x, y) pairs.
struct Layout {
  const Eigen::VectorXd& z;
  bool magnets;
  int n, d;
  explicit Layout(const RunOutput& o)
      : z(o.result.states.front()), magnets(is_magnets(o.system)), n(static_cast<int>(o.gamma.size())),
        d(space_dimension(o.system)) {}
};

double scale_linear(const RunOutput& o) {
  const auto [z, magnets, n, d] = Layout(o);
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Index off = magnets ? static_cast<Eigen::Index>(n * d + k * d) : 2 * k;
    s += std::abs(o.gamma[static_cast<std::size_t>(k)]) * z.segment(off, d).norm();
  }
  return s > 0.0 ? s : 1.0;
}
double scale_angular(const RunOutput& o) {
  const auto [z, magnets, n, d] = Layout(o);
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    const double g = std::abs(o.gamma[static_cast<std::size_t>(k)]);
    if (magnets) s += g * z.segment(k * d, d).norm() * z.segment(n * d + k * d, d).norm();
    else s += g * z.segment(2 * k, 2).squaredNorm();
  }
  return s > 0.0 ? s : 1.0;
}

double norm3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

InvariantErrors invariant_errors(const RunOutput& o) {
  InvariantErrors e;
  const auto& inv = o.result.invariants;
  if (inv.empty()) return e;
  const double h0 = inv.front().energy;
  const double hs = h0 != 0.0 ? std::abs(h0) : 1.0;
  const double ls = scale_linear(o), as = scale_angular(o);
  for (std::size_t i = 0; i < inv.size(); ++i) {
    e.t.push_back(o.result.times[i]);
    e.energy.push_back((inv[i].energy - h0) / hs);
    e.linear.push_back(norm3(inv[i].linear, inv.front().linear) / ls);
    e.angular.push_back(norm3(inv[i].angular, inv.front().angular) / as);
  }
  return e;
}

std::string drift_message(const RunOutput& o, double max_drift) {
  const InvariantErrors e = invariant_errors(o);
  struct Worst {
    const char* name;
    bool conserved;
    const std::vector<double>* err;
  };
  std::string worst;
  double worst_value = 0.0;
  for (const Worst& w : {Worst{"H", o.conserved.energy, &e.energy}, Worst{"the linear impulse", o.conserved.linear, &e.linear},
                         Worst{"the angular impulse", o.conserved.angular, &e.angular}}) {
    if (!w.conserved) continue;
    for (std::size_t i = 0; i < w.err->size(); ++i) {
      const double a = std::abs((*w.err)[i]);
      if (!(a <= max_drift) && !(a <= worst_value)) {  // NaN counts as a drift
        worst_value = std::isnan(a) ? HUGE_VAL : a;
        worst = std::string(w.name) + " drifted by " + format_double(a) + " (relative, at t = " + format_double(e.t[i]) +
                "), more than --max-drift = " + format_double(max_drift) +
                "; the trajectory is not a solution there (smaller --dt, or a structure-preserving scheme)";
      }
    }
  }
  return worst;
}

InvariantSummary summarise(const RunOutput& o, const InvariantErrors& e, double tolerance) {
  InvariantSummary s;
  // The configured run is [0, 10T]; T from the configuration, so a run that failed early
  // still has the right [0, T] window.
  const double t1 = 0.1 * static_cast<double>(o.config.integrate.steps) * o.config.integrate.dt;
  double st = 0, se = 0, stt = 0, ste = 0;
  for (std::size_t i = 0; i < e.t.size(); ++i) {
    const double a = std::abs(e.energy[i]);
    if (std::abs(e.t[i]) <= std::abs(t1) * (1.0 + 1e-12)) s.max_energy_T = std::max(s.max_energy_T, a);
    s.max_energy_10T = std::max(s.max_energy_10T, a);
    if (o.conserved.linear) s.max_linear = std::max(s.max_linear, e.linear[i]);
    if (o.conserved.angular) s.max_angular = std::max(s.max_angular, e.angular[i]);
    st += e.t[i];
    se += e.energy[i];
    stt += e.t[i] * e.t[i];
    ste += e.t[i] * e.energy[i];
  }
  const double n = static_cast<double>(e.t.size());
  const double den = n * stt - st * st;
  s.slope = den != 0.0 ? (n * ste - st * se) / den : 0.0;
  s.ratio = s.max_energy_T > 0.0 ? s.max_energy_10T / s.max_energy_T : (s.max_energy_10T > 0.0 ? HUGE_VAL : 1.0);
  s.pass = o.result.status == Status::ok && s.max_energy_10T <= tolerance && s.max_linear <= tolerance &&
           s.max_angular <= tolerance;
  return s;
}

}  // namespace tapdyn::hamiltonian
