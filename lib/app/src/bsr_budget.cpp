// SPDX-License-Identifier: MIT
#include "bsr_budget.hpp"

#include <cmath>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/memory.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::app {

double grid_cells(const dem::DemCase& c, const BsrCaseOptions& o) {
  const double n = static_cast<double>(c.n_spheres);
  if (o.scheme == BsrScheme::lagrangian) return o.cells_per_sphere >= 1 ? n * static_cast<double>(o.cells_per_sphere) : 0.0;
  if (o.cells_per_radius < 1 || !(c.diameter > 0.0) || !(o.height >= 0.0) || !std::isfinite(o.height)) return 0.0;
  const double height = o.height > 0.0 ? o.height : n * c.diameter + 2.0;
  return std::ceil(height / (0.5 * c.diameter / static_cast<double>(o.cells_per_radius)));
}

double memory_estimate(const dem::DemCase& c, const BsrCaseOptions& o) {
  constexpr double text = 25.0;  // characters a number in a data file, at most (shortest round-trip form)
  const double n = static_cast<double>(c.n_spheres), cells = grid_cells(c, o), records = dem::output_times(c);
  const double fields = o.scheme == BsrScheme::eulerian ? 2.0 * cells : 0.0;
  return vector_bytes(cells, 40.0 * 8.0) + records * (4.0 + n + fields) * 8.0 +
         records * (2.0 + n) * text + records * 2.0 * fields * text;
}

void require_output_times(const dem::DemCase& c, long long max_steps) {
  const double outputs = c.duration / c.output_interval;
  if (outputs > static_cast<double>(max_steps))
    throw InvalidArgument("duration = " + format_double(c.duration) + " s, output_interval = " +
                          format_double(c.output_interval) + " s: " + format_double(outputs) +
                          " output times, each the end of a step; the BSR step limit is " + std::to_string(max_steps) +
                          " (lengthen output_interval or shorten duration)");
}

void require_work(const dem::DemCase& c, double dt0, long long max_steps) {
  const double limit = static_cast<double>(max_steps);
  require_output_times(c, max_steps);
  if (!(dt0 > 0.0 && std::isfinite(dt0)))
    throw InvalidArgument("the stable time step of the initial column is dt = " + format_double(dt0) +
                          " s: the stiffness K1/(m m0) from k1 = " + format_double(c.k1) + " dyn/cm, density = " +
                          format_double(c.density) + " g/cm^3, diameter = " + format_double(c.diameter) +
                          " cm and --m0 must be finite (raise --m0, or lower k1)");
  const double steps = c.duration / dt0;
  if (steps > limit)
    throw InvalidArgument("duration = " + format_double(c.duration) + " s: about " + format_double(steps) +
                          " steps of dt = " + format_double(dt0) +
                          " s (the Courant step of the initial column); the BSR step limit is " +
                          std::to_string(max_steps) + " (shorten duration)");
}

}  // namespace tapdyn::app
