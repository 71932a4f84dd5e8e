// SPDX-License-Identifier: MIT
#include "tapdyn/dem/column.hpp"

#include <cmath>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/dem/contact.hpp"

namespace tapdyn::dem {

double ColumnParams::restitution() const { return std::sqrt(k1 / k2); }

double ColumnParams::mass(long long k) const {
  const auto i = static_cast<std::size_t>(k);
  return densities[i] * std::numbers::pi * diameters[i] * diameters[i] * diameters[i] / 6.0;
}

namespace {
void require(bool ok, const std::string& field, double value, const char* constraint) {
  if (!ok) throw InvalidArgument("ColumnParams::" + field + " = " + format_double(value) + "; " + constraint);
}
}  // namespace

void validate(const ColumnParams& p) {
  if (p.diameters.empty()) throw InvalidArgument("ColumnParams::diameters is empty; need at least one sphere");
  if (p.densities.size() != p.diameters.size())
    throw InvalidArgument("ColumnParams::densities has " + std::to_string(p.densities.size()) + " values; need " +
                          std::to_string(p.diameters.size()) + " (one per sphere)");
  for (std::size_t k = 0; k < p.diameters.size(); ++k) {
    require(std::isfinite(p.diameters[k]) && p.diameters[k] > 0.0, "diameters[" + std::to_string(k) + "]",
            p.diameters[k], "must be > 0");
    require(std::isfinite(p.densities[k]) && p.densities[k] > 0.0, "densities[" + std::to_string(k) + "]",
            p.densities[k], "must be > 0 (masses must be positive)");
  }
  require(std::isfinite(p.k1) && p.k1 > 0.0, "k1", p.k1, "must be > 0");
  require(std::isfinite(p.k2) && p.k2 > p.k1, "k2", p.k2, "must be > k1 (restitution e = sqrt(k1/k2) < 1)");
  require(std::isfinite(p.gravity) && p.gravity >= 0.0, "gravity", p.gravity, "must be >= 0");
  validate(p.floor);
}

ColumnParams identical_spheres(long long n, double diameter, double density, double k1, double restitution,
                               double gravity, const Floor& floor) {
  if (n < 1) throw InvalidArgument("n_spheres = " + std::to_string(n) + "; must be >= 1");
  if (!(restitution > 0.0 && restitution < 1.0))
    throw InvalidArgument("restitution = " + format_double(restitution) +
                          "; must be in (0, 1), i.e. K2 = K1/e^2 > K1");
  ColumnParams p;
  p.diameters.assign(static_cast<std::size_t>(n), diameter);
  p.densities.assign(static_cast<std::size_t>(n), density);
  p.k1 = k1;
  p.k2 = k1 / (restitution * restitution);
  p.gravity = gravity;
  p.floor = floor;
  return p;
}

ColumnConstants constants(const ColumnParams& p) {
  ColumnConstants c;
  const auto n = static_cast<std::size_t>(p.n_spheres());
  c.radius.resize(n);
  c.mass.resize(n);
  c.inv_mass.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    c.radius[k] = 0.5 * p.diameters[k];
    c.mass[k] = p.mass(static_cast<long long>(k));
    c.inv_mass[k] = 1.0 / c.mass[k];
    c.total_mass += c.mass[k];
  }
  c.k1 = p.k1;
  c.k2 = p.k2;
  c.one_minus_ratio = 1.0 - p.k1 / p.k2;
  c.gravity = p.gravity;
  c.floor = p.floor;
  return c;
}

std::vector<double> resting_positions(const ColumnParams& p, double gap) {
  if (!(gap >= 0.0)) throw InvalidArgument("initial_gap = " + format_double(gap) + "; initial positions overlap (must be >= 0)");
  const auto n = static_cast<std::size_t>(p.n_spheres());
  std::vector<double> y(n);
  // Weight carried by contact c (under sphere c): g Σ_{j>=c} m_j.
  std::vector<double> load(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;) load[k] = load[k + 1] + p.mass(static_cast<long long>(k)) * p.gravity;
  const double y_floor = floor_position(p.floor, 0.0);
  double below = y_floor;  // top of whatever is underneath (floor surface, then sphere k − 1's centre + r)
  for (std::size_t k = 0; k < n; ++k) {
    const double r = 0.5 * p.diameters[k];
    const double delta = gap > 0.0 ? -gap : load[k] / p.k1;
    y[k] = below + r - delta;
    below = y[k] + r;
  }
  return y;
}

namespace {
// Overlap of contact c (c = 0: floor).
inline double overlap(const std::vector<double>& y, const ColumnConstants& c, std::size_t i, double y_floor) {
  return i == 0 ? y_floor + c.radius[0] - y[0] : c.radius[i - 1] + c.radius[i] - (y[i] - y[i - 1]);
}
}  // namespace

ColumnState initial_state(const ColumnParams& p, const std::vector<double>& y, const std::vector<double>& v, double dt,
                          double overlap_limit) {
  validate(p);
  const auto n = static_cast<std::size_t>(p.n_spheres());
  if (y.size() != n || v.size() != n)
    throw InvalidArgument("initial positions/velocities have " + std::to_string(y.size()) + "/" +
                          std::to_string(v.size()) + " values; need " + std::to_string(n));
  if (!(std::isfinite(dt) && dt > 0.0)) throw InvalidArgument("dt = " + format_double(dt) + "; must be > 0");
  const ColumnConstants c = constants(p);
  ColumnState s;
  s.dt = dt;
  s.y = y;
  s.v = v;
  s.overlap_limit = overlap_limit;
  s.delta_max.assign(n, 0.0);
  s.delta_prev.assign(n, 0.0);
  s.force_prev.assign(n, 0.0);
  const double yf = floor_position(p.floor, 0.0);
  s.floor_prev = yf;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i]) || !std::isfinite(v[i]))
      throw InvalidArgument("initial state of sphere " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(y[i] > y[i - 1]))
      throw InvalidArgument("initial positions are not increasing at sphere " + std::to_string(i + 1));
    const double d = overlap(y, c, i, yf);
    if (overlap_limit > 0.0 && d > overlap_limit)
      throw InvalidArgument("initial positions overlap: " + contact_name(static_cast<long long>(i)) + " overlap " +
                            format_double(d) + " cm > limit " + format_double(overlap_limit) + " cm");
    s.delta_max[i] = d > 0.0 ? d : 0.0;
  }
  // Forces at t = 0 on the loading branch; v^(−1/2) = v(0) − a(0) Δt/2.
  double e0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = overlap(y, c, i, yf);
    double dm = s.delta_max[i];
    const double f = walton_braun_force(d, dm, c.k1, c.k2, c.one_minus_ratio);
    s.delta_prev[i] = d;
    s.force_prev[i] = f;
    e0 += d > 0.0 ? 0.5 * c.k1 * d * d : 0.0;  // work done to load the contact from δ = 0
  }
  s.contact_work = e0;
  for (std::size_t k = 0; k < n; ++k) {
    const double above = k + 1 < n ? s.force_prev[k + 1] : 0.0;
    const double a = (s.force_prev[k] - above) * c.inv_mass[k] - c.gravity;
    s.v[k] = v[k] - 0.5 * a * dt;
    e0 += 0.5 * c.mass[k] * v[k] * v[k] + c.mass[k] * c.gravity * y[k];
    s.mass_y += c.mass[k] * y[k];
    s.mass_v += c.mass[k] * s.v[k];
  }
  // E0 uses the leapfrog kinetic energy ½ m v^(−1/2) v^(1/2) = ½ m (v² − a²Δt²/4) so that the audit
  // is exact; the difference from ½ m v(0)² is O(Δt²) and zero for a column at rest.
  for (std::size_t k = 0; k < n; ++k) {
    const double above = k + 1 < n ? s.force_prev[k + 1] : 0.0;
    const double a = (s.force_prev[k] - above) * c.inv_mass[k] - c.gravity;
    e0 -= 0.125 * c.mass[k] * a * a * dt * dt;
  }
  s.initial_energy = e0;
  return s;
}

void advance(ColumnState& s, const ColumnConstants& c) {
  const std::size_t n = s.y.size();
  const double dt = s.dt;
  const double t = s.time();
  const double yf = floor_position(c.floor, t);
  const double k1 = c.k1, k2 = c.k2, omr = c.one_minus_ratio, g = c.gravity, limit = s.overlap_limit;
  double* y = s.y.data();
  double* v = s.v.data();
  double* dmax = s.delta_max.data();
  double* dprev = s.delta_prev.data();
  double* fprev = s.force_prev.data();
  const double* r = c.radius.data();
  const double* im = c.inv_mass.data();
  const double* m = c.mass.data();

  double work = 0.0, worst = s.worst_overlap, mass_y = 0.0, mass_v = 0.0;
  long long worst_c = s.worst_contact;
  // Floor contact (c = 0).
  double d = yf + r[0] - y[0];
  double f_below = walton_braun_force(d, dmax[0], k1, k2, omr);
  work += 0.5 * (fprev[0] + f_below) * (d - dprev[0]);
  s.floor_work += 0.5 * (fprev[0] + f_below) * (yf - s.floor_prev);
  if (d > worst) { worst = d; worst_c = 0; }
  dprev[0] = d;
  fprev[0] = f_below;
  for (std::size_t k = 0; k < n; ++k) {
    double f_above = 0.0;
    if (k + 1 < n) {
      // Contact k + 1 joins spheres k and k + 1; it uses y_k before y_k is drifted below.
      d = r[k] + r[k + 1] - (y[k + 1] - y[k]);
      f_above = walton_braun_force(d, dmax[k + 1], k1, k2, omr);
      work += 0.5 * (fprev[k + 1] + f_above) * (d - dprev[k + 1]);
      if (d > worst) { worst = d; worst_c = static_cast<long long>(k + 1); }
      dprev[k + 1] = d;
      fprev[k + 1] = f_above;
    }
    v[k] += ((f_below - f_above) * im[k] - g) * dt;  // eq. (2)
    y[k] += v[k] * dt;                               // eq. (3)
    mass_y += m[k] * y[k];
    mass_v += m[k] * v[k];
    f_below = f_above;
  }
  s.contact_work += work;
  s.floor_prev = yf;
  s.mass_y = mass_y;
  s.mass_v = mass_v;
  if (limit > 0.0 && worst > limit && !s.overlap_exceeded) {
    s.overlap_exceeded = true;
    s.violation_contact = worst_c;
    s.violation_overlap = worst;
    s.violation_time = t;
  }
  s.worst_overlap = worst;
  s.worst_contact = worst_c;
  ++s.step;
}

Sample sample(const ColumnState& s, const ColumnConstants& c, std::vector<double>& v_sync) {
  const std::size_t n = s.y.size();
  v_sync.resize(n);
  Sample out;
  out.t = s.time();
  const double yf = floor_position(c.floor, out.t);
  out.floor_y = yf;
  out.floor_v = floor_velocity(c.floor, out.t);
  double work = 0.0, floor_work = 0.0, elastic = 0.0;
  double f_below = 0.0;
  std::vector<double>::size_type i = 0;
  for (; i < n; ++i) {
    const double d = overlap(s.y, c, i, yf);
    double dm = s.delta_max[i];
    const double f = walton_braun_force(d, dm, c.k1, c.k2, c.one_minus_ratio);
    work += 0.5 * (s.force_prev[i] + f) * (d - s.delta_prev[i]);
    if (i == 0) floor_work = 0.5 * (s.force_prev[0] + f) * (yf - s.floor_prev);
    elastic += walton_braun_energy(d, dm, c.k2, c.one_minus_ratio);
    if (i > 0) {
      // Sphere i − 1 now has both its forces.
      const std::size_t k = i - 1;
      const double a = (f_below - f) * c.inv_mass[k] - c.gravity;
      const double v_next = s.v[k] + a * s.dt;
      v_sync[k] = 0.5 * (s.v[k] + v_next);
      out.ke_leapfrog += 0.5 * c.mass[k] * s.v[k] * v_next;
    }
    f_below = f;
  }
  {
    const std::size_t k = n - 1;
    const double a = f_below * c.inv_mass[k] - c.gravity;
    const double v_next = s.v[k] + a * s.dt;
    v_sync[k] = 0.5 * (s.v[k] + v_next);
    out.ke_leapfrog += 0.5 * c.mass[k] * s.v[k] * v_next;
  }
  double my = 0.0, mv = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    out.ke += 0.5 * c.mass[k] * v_sync[k] * v_sync[k];
    out.pe += c.mass[k] * c.gravity * s.y[k];
    my += c.mass[k] * s.y[k];
    mv += c.mass[k] * v_sync[k];
  }
  out.com_y = my / c.total_mass;
  out.com_v = mv / c.total_mass;
  out.elastic = elastic;
  const double contact_work = s.contact_work + work;
  out.dissipated = contact_work - elastic;
  out.floor_work = s.floor_work + floor_work;
  out.residual = out.ke_leapfrog + out.pe + contact_work - s.initial_energy - out.floor_work;
  out.residual_sync = out.ke + out.pe + contact_work - s.initial_energy - out.floor_work;
  return out;
}

std::string contact_name(long long c) {
  if (c <= 0) return "floor-sphere 1";
  return "spheres " + std::to_string(c) + "-" + std::to_string(c + 1);
}

}  // namespace tapdyn::dem
