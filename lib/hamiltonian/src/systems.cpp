// SPDX-License-Identifier: MIT
#include "tapdyn/hamiltonian/systems.hpp"

#include <cmath>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::hamiltonian {

namespace {

// Below this many particles the OpenMP fork costs more than the O(N²) sum saves.
constexpr int parallel_threshold = 128;

// ż_k = i c Σ_{j≠k} γ_j (z_k − z_j)/|z_k − z_j|² for k in [k0, k1), written into dz
// (interleaved x, y). Each k is summed over j in increasing order by whichever thread owns it,
// so the result does not depend on the thread count.
inline void vortex_velocity_rows(const std::vector<double>& gamma, double c, const double* z, double* dz, int k0,
                                 int k1) {
  const int n = static_cast<int>(gamma.size());
  for (int k = k0; k < k1; ++k) {
    const double xk = z[2 * k], yk = z[2 * k + 1];
    double u = 0.0, v = 0.0;
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      const double dx = xk - z[2 * j], dy = yk - z[2 * j + 1];
      const double w = gamma[static_cast<std::size_t>(j)] / (dx * dx + dy * dy);
      u -= w * dy;
      v += w * dx;
    }
    dz[2 * k] = c * u;
    dz[2 * k + 1] = c * v;
  }
}

void vortex_velocity(const std::vector<double>& gamma, double c, const double* z, double* dz) {
  const int n = static_cast<int>(gamma.size());
  // Below the threshold even an `if(false)` parallel region costs ~1 µs: call the loop directly.
  if (n < parallel_threshold) {
    vortex_velocity_rows(gamma, c, z, dz, 0, n);
    return;
  }
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) vortex_velocity_rows(gamma, c, z, dz, k, k + 1);
}

// −c Σ_{j<k} γ_j γ_k log|z_j − z_k|: per-k partial sums, then a serial fixed-order total.
double vortex_energy(const std::vector<double>& gamma, double c, const double* z) {
  const int n = static_cast<int>(gamma.size());
  std::vector<double> part(static_cast<std::size_t>(n), 0.0);
#pragma omp parallel for schedule(dynamic, 16) if (n >= parallel_threshold)
  for (int k = 0; k < n; ++k) {
    double s = 0.0;
    for (int j = 0; j < k; ++j) {
      const double dx = z[2 * k] - z[2 * j], dy = z[2 * k + 1] - z[2 * j + 1];
      s += gamma[static_cast<std::size_t>(j)] * 0.5 * std::log(dx * dx + dy * dy);
    }
    part[static_cast<std::size_t>(k)] = gamma[static_cast<std::size_t>(k)] * s;
  }
  double h = 0.0;
  for (double p : part) h += p;
  return -c * h;
}

std::string pair_name(const char* what, int j, int k, double d) {
  return std::string(what) + " " + std::to_string(j) + " and " + std::to_string(k) +
         " coincide (distance " + format_double(d) + "): log singularity";
}

std::optional<std::string> coincidence(int n, int dim, const double* x, const char* what) {
  for (int i = 0; i < n * dim; ++i)
    if (!std::isfinite(x[i])) return std::string(what) + " " + std::to_string(i / dim) + " has a non-finite coordinate";
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < k; ++j) {
      double d2 = 0.0;
      for (int a = 0; a < dim; ++a) d2 += (x[k * dim + a] - x[j * dim + a]) * (x[k * dim + a] - x[j * dim + a]);
      // log|d| and 1/d overflow or lose all digits below this separation.
      if (!(d2 > 1e-300)) return pair_name(what, j, k, std::sqrt(d2));
    }
  return std::nullopt;
}

void check_gamma(const std::vector<double>& g, const char* who) {
  if (g.empty()) throw InvalidArgument(std::string(who) + "::gamma is empty; need at least one particle");
  for (std::size_t k = 0; k < g.size(); ++k)
    if (!std::isfinite(g[k]) || g[k] == 0.0)
      throw InvalidArgument(std::string(who) + "::gamma[" + std::to_string(k) + "] = " + format_double(g[k]) +
                            "; must be finite and non-zero");
}

}  // namespace

double PointVortices::coupling() const { return kirchhoff_units ? 0.5 / std::numbers::pi : 1.0; }

void PointVortices::operator()(const State& z, State& dzdt, double) const {
  dzdt.resize(z.size());
  vortex_velocity(gamma, coupling(), z.data(), dzdt.data());
}

void PointMagnets::acceleration(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> a) const {
  const int n = n_particles(), d = space_dimension;
  const double* x = q.data();
  double* out = a.data();
  auto rows = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      double acc[3] = {0.0, 0.0, 0.0};
      for (int j = 0; j < n; ++j) {
        if (j == k) continue;
        double dx[3] = {0.0, 0.0, 0.0}, r2 = 0.0;
        for (int c = 0; c < d; ++c) {
          dx[c] = x[k * d + c] - x[j * d + c];
          r2 += dx[c] * dx[c];
        }
        const double w = gamma[static_cast<std::size_t>(j)] / r2;
        for (int c = 0; c < d; ++c) acc[c] += w * dx[c];
      }
      const double t = trap / gamma[static_cast<std::size_t>(k)];
      for (int c = 0; c < d; ++c) out[k * d + c] = acc[c] - t * x[k * d + c];
    }
  };
  if (n < parallel_threshold) {
    rows(0, n);
    return;
  }
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) rows(k, k + 1);
}

void PointMagnets::operator()(const State& s, State& dsdt, double) const {
  const int m = n_positions();
  dsdt.resize(s.size());
  dsdt.head(m) = s.tail(m);
  acceleration(s.head(m), dsdt.tail(m));
}

double BecVortices::precession_rate(int k, double r2) const {
  return vortices.gamma[static_cast<std::size_t>(k)] * omega0 / (1.0 - r2 / (radius * radius));
}

void BecVortices::operator()(const State& z, State& dzdt, double t) const {
  vortices(z, dzdt, t);
  // Trap term: ż_k = i ω_k z_k (each vortex precesses about the trap centre).
  for (int k = 0; k < n_particles(); ++k) {
    const double x = z(2 * k), y = z(2 * k + 1);
    const double w = precession_rate(k, x * x + y * y);
    dzdt(2 * k) -= w * y;
    dzdt(2 * k + 1) += w * x;
  }
}

double hamiltonian(const PointVortices& s, const Eigen::VectorXd& z) {
  return vortex_energy(s.gamma, s.coupling(), z.data());
}

double hamiltonian(const PointMagnets& s, const Eigen::VectorXd& z) {
  const int n = s.n_particles(), d = s.space_dimension, m = s.n_positions();
  const double* x = z.data();
  std::vector<double> part(static_cast<std::size_t>(n), 0.0);
#pragma omp parallel for schedule(dynamic, 16) if (n >= parallel_threshold)
  for (int k = 0; k < n; ++k) {
    double acc = 0.0;
    for (int j = 0; j < k; ++j) {
      double r2 = 0.0;
      for (int c = 0; c < d; ++c) r2 += (x[k * d + c] - x[j * d + c]) * (x[k * d + c] - x[j * d + c]);
      acc += s.gamma[static_cast<std::size_t>(j)] * 0.5 * std::log(r2);
    }
    part[static_cast<std::size_t>(k)] = -s.gamma[static_cast<std::size_t>(k)] * acc;
  }
  double h = 0.0;
  for (double p : part) h += p;
  for (int k = 0; k < n; ++k) {
    double v2 = 0.0, x2 = 0.0;
    for (int c = 0; c < d; ++c) {
      v2 += z(m + k * d + c) * z(m + k * d + c);
      x2 += z(k * d + c) * z(k * d + c);
    }
    h += 0.5 * s.gamma[static_cast<std::size_t>(k)] * v2 + 0.5 * s.trap * x2;
  }
  return h;
}

double hamiltonian(const BecVortices& s, const Eigen::VectorXd& z) {
  double h = hamiltonian(s.vortices, z);
  const double r2max = s.radius * s.radius;
  for (int k = 0; k < s.n_particles(); ++k) {
    const double g = s.vortices.gamma[static_cast<std::size_t>(k)];
    const double r2 = z(2 * k) * z(2 * k) + z(2 * k + 1) * z(2 * k + 1);
    h += 0.5 * g * g * s.omega0 * r2max * std::log1p(-r2 / r2max);
  }
  return h;
}

Invariants invariants(const PointVortices& s, const Eigen::VectorXd& z) {
  Invariants inv;
  inv.energy = hamiltonian(s, z);
  for (int k = 0; k < s.n_particles(); ++k) {
    const double g = s.gamma[static_cast<std::size_t>(k)], x = z(2 * k), y = z(2 * k + 1);
    inv.linear[0] += g * x;
    inv.linear[1] += g * y;
    inv.angular[0] += g * (x * x + y * y);
  }
  return inv;
}

Invariants invariants(const BecVortices& s, const Eigen::VectorXd& z) {
  Invariants inv = invariants(s.vortices, z);
  inv.energy = hamiltonian(s, z);
  return inv;
}

Invariants invariants(const PointMagnets& s, const Eigen::VectorXd& z) {
  Invariants inv;
  inv.energy = hamiltonian(s, z);
  const int d = s.space_dimension, m = s.n_positions();
  for (int k = 0; k < s.n_particles(); ++k) {
    const double g = s.gamma[static_cast<std::size_t>(k)];
    double x[3] = {0, 0, 0}, y[3] = {0, 0, 0};
    for (int c = 0; c < d; ++c) {
      x[c] = z(k * d + c);
      y[c] = z(m + k * d + c);
      inv.linear[static_cast<std::size_t>(c)] += g * y[c];
    }
    inv.angular[0] += g * (x[1] * y[2] - x[2] * y[1]);
    inv.angular[1] += g * (x[2] * y[0] - x[0] * y[2]);
    inv.angular[2] += g * (x[0] * y[1] - x[1] * y[0]);
  }
  return inv;
}

Conserved conserved(const PointVortices&) { return {true, true, true}; }
Conserved conserved(const PointMagnets& s) { return {true, s.trap == 0.0, s.space_dimension >= 2}; }
Conserved conserved(const BecVortices&) { return {true, false, true}; }

Eigen::MatrixXd symplectic_form(const PointVortices& s) {
  const int n = s.n_particles();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int k = 0; k < n; ++k) {
    w(2 * k, 2 * k + 1) = s.gamma[static_cast<std::size_t>(k)];
    w(2 * k + 1, 2 * k) = -s.gamma[static_cast<std::size_t>(k)];
  }
  return w;
}
Eigen::MatrixXd symplectic_form(const BecVortices& s) { return symplectic_form(s.vortices); }
Eigen::MatrixXd symplectic_form(const PointMagnets& s) {
  const int m = s.n_positions(), d = s.space_dimension;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (int i = 0; i < m; ++i) {
    w(i, m + i) = s.gamma[static_cast<std::size_t>(i / d)];
    w(m + i, i) = -s.gamma[static_cast<std::size_t>(i / d)];
  }
  return w;
}

Eigen::MatrixXd potential_hessian(const PointMagnets& s, const Eigen::VectorXd& q) {
  const int n = s.n_particles(), d = s.space_dimension, m = s.n_positions();
  Eigen::MatrixXd h = s.trap * Eigen::MatrixXd::Identity(m, m);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) {
      if (j == k) continue;
      Eigen::VectorXd r = q.segment(k * d, d) - q.segment(j * d, d);
      const double r2 = r.squaredNorm();
      // ∇²(−log|r|) = −I/|r|² + 2 r rᵀ/|r|⁴, weighted γ_j γ_k.
      const Eigen::MatrixXd b = s.gamma[static_cast<std::size_t>(j)] * s.gamma[static_cast<std::size_t>(k)] *
                                (-Eigen::MatrixXd::Identity(d, d) / r2 + 2.0 * r * r.transpose() / (r2 * r2));
      h.block(k * d, k * d, d, d) += b;
      h.block(k * d, j * d, d, d) -= b;
    }
  return h;
}

std::optional<std::string> singularity(const PointVortices& s, const Eigen::VectorXd& z) {
  return coincidence(s.n_particles(), 2, z.data(), "vortices");
}
std::optional<std::string> singularity(const PointMagnets& s, const Eigen::VectorXd& z) {
  for (int i = 0; i < z.size(); ++i)
    if (!std::isfinite(z(i))) return "magnet " + std::to_string((i % s.n_positions()) / s.space_dimension) + " has a non-finite coordinate";
  return coincidence(s.n_particles(), s.space_dimension, z.data(), "magnets");
}
std::optional<std::string> singularity(const BecVortices& s, const Eigen::VectorXd& z) {
  if (auto m = singularity(s.vortices, z)) return m;
  for (int k = 0; k < s.n_particles(); ++k) {
    const double r = std::hypot(z(2 * k), z(2 * k + 1));
    if (!(r < s.radius))
      return "vortex " + std::to_string(k) + " at r = " + format_double(r) + " is not inside the Thomas-Fermi radius R = " +
             format_double(s.radius);
  }
  return std::nullopt;
}

void validate(const PointVortices& s) { check_gamma(s.gamma, "PointVortices"); }
void validate(const PointMagnets& s) {
  check_gamma(s.gamma, "PointMagnets");
  if (s.space_dimension < 1 || s.space_dimension > 3)
    throw InvalidArgument("PointMagnets::space_dimension = " + std::to_string(s.space_dimension) + "; must be 1, 2 or 3");
  if (!std::isfinite(s.trap) || s.trap < 0.0)
    throw InvalidArgument("PointMagnets::trap = " + format_double(s.trap) + "; must be finite and >= 0");
}
void validate(const BecVortices& s) {
  check_gamma(s.vortices.gamma, "BecVortices");
  if (!std::isfinite(s.omega0)) throw InvalidArgument("BecVortices::omega0 = " + format_double(s.omega0) + "; must be finite");
  if (!std::isfinite(s.radius) || s.radius <= 0.0)
    throw InvalidArgument("BecVortices::radius = " + format_double(s.radius) + "; must be finite and > 0");
}

double total_strength(const std::vector<double>& gamma) {
  double g = 0.0;
  for (double x : gamma) g += x;
  return g;
}

std::array<double, 2> centre_of_vorticity(const PointVortices& s, const Eigen::VectorXd& z) {
  const double g = total_strength(s.gamma);
  if (g == 0.0) throw InvalidArgument("centre of vorticity: total strength sum(gamma) = 0; the centre is undefined");
  const Invariants inv = invariants(s, z);
  return {inv.linear[0] / g, inv.linear[1] / g};
}

}  // namespace tapdyn::hamiltonian
