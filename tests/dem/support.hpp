// SPDX-License-Identifier: MIT
#pragma once
// Small builders shared by the DEM tests.
#include <vector>

#include "tapdyn/dem/column.hpp"
#include "tapdyn/dem/run.hpp"

namespace tapdyn::testing {

/// Glass sphere of the paper's cases: d = 0.2 cm, ρ = 2.5 g/cm³.
inline constexpr double glass_d = 0.2;
inline constexpr double glass_rho = 2.5;

inline dem::ColumnParams column(long long n, double k1, double e, double g = 981.0, Floor floor = {}) {
  return dem::identical_spheres(n, glass_d, glass_rho, k1, e, g, floor);
}

/// Time step resolving the shortest contact of `p` with `steps` steps.
inline double contact_dt(const dem::ColumnParams& p, double steps) {
  dem::RunOptions o;
  o.steps_per_contact = steps;
  o.max_refinements = 0;
  o.duration = 1e-9;
  const std::vector<double> y = dem::resting_positions(p, 1.0), v(y.size(), 0.0);
  return dem::choose_time_step(p, y, v, o).contact_time / steps;
}

}  // namespace tapdyn::testing
