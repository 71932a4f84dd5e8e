// SPDX-License-Identifier: MIT
// KdV on a periodic grid: Magri's operators with a spectral derivative built by GSL's FFT.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::bihamiltonian {

namespace {
void check_gsl(int code, const char* what) {
  if (code != GSL_SUCCESS) throw Error(std::string("kdv: ") + what + " failed: " + gsl_strerror(code));
}

// Spectral derivative on n points of period L as a dense matrix: column j = D e_j, computed
// with GSL's mixed-radix real FFT (halfcomplex layout: c_0, Re c_1, Im c_1, …). Mode k is
// multiplied by iκ_k, κ_k = 2πk/L; the Nyquist mode (even n) is dropped, which makes D
// real and skew (Dᵀ = −D) and exact on trigonometric polynomials of degree < n/2.
// Trefethen, Spectral Methods in MATLAB (SIAM 2000), Ch. 3.
Eigen::MatrixXd spectral_derivative(int n, double length) {
  const auto nn = static_cast<std::size_t>(n);
  std::unique_ptr<gsl_fft_real_wavetable, decltype(&gsl_fft_real_wavetable_free)> rw(gsl_fft_real_wavetable_alloc(nn),
                                                                                      gsl_fft_real_wavetable_free);
  std::unique_ptr<gsl_fft_halfcomplex_wavetable, decltype(&gsl_fft_halfcomplex_wavetable_free)> hw(
      gsl_fft_halfcomplex_wavetable_alloc(nn), gsl_fft_halfcomplex_wavetable_free);
  std::unique_ptr<gsl_fft_real_workspace, decltype(&gsl_fft_real_workspace_free)> ws(gsl_fft_real_workspace_alloc(nn),
                                                                                     gsl_fft_real_workspace_free);
  if (!rw || !hw || !ws) throw Error("kdv: GSL FFT allocation failed for n = " + std::to_string(n));
  Eigen::MatrixXd d(n, n);
  std::vector<double> v(nn);
  for (int j = 0; j < n; ++j) {
    std::fill(v.begin(), v.end(), 0.0);
    v[static_cast<std::size_t>(j)] = 1.0;
    check_gsl(gsl_fft_real_transform(v.data(), 1, nn, rw.get(), ws.get()), "gsl_fft_real_transform");
    v[0] = 0.0;
    for (int k = 1; 2 * k < n; ++k) {
      const double kappa = 2.0 * std::numbers::pi * k / length;
      const auto re = static_cast<std::size_t>(2 * k - 1), im = re + 1;
      const double a = v[re], b = v[im];
      v[re] = -kappa * b;
      v[im] = kappa * a;
    }
    if (n % 2 == 0) v[nn - 1] = 0.0;
    check_gsl(gsl_fft_halfcomplex_inverse(v.data(), 1, nn, hw.get(), ws.get()), "gsl_fft_halfcomplex_inverse");
    for (int i = 0; i < n; ++i) d(i, j) = v[static_cast<std::size_t>(i)];
  }
  // The FFT round-off leaves D skew only to ~1e-16; make it exactly skew (the structure's
  // skewness is then exact and Dᵀ = −D holds in the gradient identities).
  return 0.5 * (d - d.transpose());
}

struct Grid {
  Eigen::MatrixXd d, d2, d3, d4;
  double dx = 0.0;
};
}  // namespace

CheckedSystem kdv(int n, double length, double speed) {
  if (n < 8 || n > 512) throw InvalidArgument("kdv: n = " + std::to_string(n) + "; must be in [8, 512]");
  if (!std::isfinite(length) || !(length > 0.0)) throw InvalidArgument("kdv: length = " + format_double(length) + "; must be > 0");
  if (!std::isfinite(speed) || !(speed > 0.0)) throw InvalidArgument("kdv: speed = " + format_double(speed) + "; must be > 0");
  auto g = std::make_shared<Grid>();
  g->d = spectral_derivative(n, length);
  g->d2 = g->d * g->d;
  g->d3 = g->d2 * g->d;
  g->d4 = g->d2 * g->d2;
  g->dx = length / n;
  CheckedSystem s;
  s.name = "kdv";
  s.description = "KdV u_t = 2u_xxx + 12uu_x, periodic, n = " + std::to_string(n) + " points, L = " + format_double(length) +
                  ", spectral D (GSL FFT); soliton speed c = " + format_double(speed);
  s.dimension = n;
  s.structures.push_back(constant_structure("P0 = D/dx", g->d / g->dx));
  PoissonStructure p1;
  p1.name = "P1 = (D^3 + 2(UD + DU))/dx";
  p1.dimension = n;
  p1.source = DerivativeSource::analytic;
  p1.matrix = [g](const Eigen::VectorXd& u) -> Eigen::MatrixXd {
    return (g->d3 + 2.0 * (u.asDiagonal() * g->d + g->d * u.asDiagonal())) / g->dx;
  };
  p1.derivatives = [g, n](const Eigen::VectorXd&) {
    // P1 is linear in u: ∂P1/∂u_l = 2(E_l D + D E_l)/Δx, E_l = e_l e_lᵀ.
    std::vector<Eigen::MatrixXd> out(static_cast<std::size_t>(n), Eigen::MatrixXd::Zero(n, n));
    for (int l = 0; l < n; ++l) {
      auto& m = out[static_cast<std::size_t>(l)];
      m.row(l) += 2.0 * g->d.row(l) / g->dx;
      m.col(l) += 2.0 * g->d.col(l) / g->dx;
    }
    return out;
  };
  s.structures.push_back(p1);
  s.jacobi_info = {{1, "B1 truncated to the grid is not a Poisson tensor: pointwise products do not close on n modes"}};
  s.max_jacobi_samples = 2;

  // H_k = Δx Σ h_k, ∇H_k = Δx·δH_k with the exact discrete variational derivatives (Dᵀ = −D).
  auto make = [g](std::string name, auto value_terms, auto grad) {
    Function f;
    f.name = std::move(name);
    f.source = DerivativeSource::analytic;
    f.value = [g, value_terms](const Eigen::VectorXd& u) { return g->dx * value_terms(*g, u, false); };
    f.magnitude = [g, value_terms](const Eigen::VectorXd& u) { return g->dx * value_terms(*g, u, true); };
    f.gradient = [g, grad](const Eigen::VectorXd& u) -> Eigen::VectorXd { return g->dx * grad(*g, u); };
    return f;
  };
  s.functions.push_back(make(
      "H0", [](const Grid&, const Eigen::VectorXd& u, bool abs) { return abs ? u.cwiseAbs().sum() : u.sum(); },
      [](const Grid&, const Eigen::VectorXd& u) -> Eigen::VectorXd { return Eigen::VectorXd::Ones(u.size()); }));
  s.functions.push_back(make(
      "H1", [](const Grid&, const Eigen::VectorXd& u, bool) { return u.squaredNorm(); },
      [](const Grid&, const Eigen::VectorXd& u) -> Eigen::VectorXd { return 2.0 * u; }));
  s.functions.push_back(make(
      "H2",
      [](const Grid& gr, const Eigen::VectorXd& u, bool abs) {
        const Eigen::VectorXd ux = gr.d * u;
        const Eigen::ArrayXd cube = 2.0 * u.array().cube();
        return abs ? cube.abs().sum() + ux.squaredNorm() : cube.sum() - ux.squaredNorm();
      },
      [](const Grid& gr, const Eigen::VectorXd& u) -> Eigen::VectorXd {
        return 6.0 * u.array().square().matrix() + 2.0 * gr.d2 * u;
      }));
  s.functions.push_back(make(
      "H3",
      [](const Grid& gr, const Eigen::VectorXd& u, bool abs) {
        const Eigen::ArrayXd ux = (gr.d * u).array(), uxx = (gr.d2 * u).array(), ua = u.array();
        const Eigen::ArrayXd t1 = 5.0 * ua.pow(4), t2 = -10.0 * ua * ux.square(), t3 = uxx.square();
        return abs ? t1.abs().sum() + t2.abs().sum() + t3.sum() : t1.sum() + t2.sum() + t3.sum();
      },
      [](const Grid& gr, const Eigen::VectorXd& u) -> Eigen::VectorXd {
        const Eigen::VectorXd ux = gr.d * u;
        const Eigen::VectorXd uux = u.cwiseProduct(ux);
        return 20.0 * u.array().cube().matrix() - 10.0 * ux.cwiseProduct(ux) + 20.0 * gr.d * uux + 2.0 * gr.d4 * u;
      }));
  s.lenard = true;
  s.algebraic_tolerance = 1e-10;
  s.algebraic_origin =
      "issue target; derived: spectral D exact on the band-limited samples (degree 3, products < n/2), round-off ~|D|^4 eps";
  s.sample = [n, length](std::uint64_t seed) {
    // u = c0 + Σ_{m=1}^{3} (a_m cos + b_m sin)(2πmx/L): band-limited, so every product in the
    // checks (degree ≤ 12) is resolved by n ≥ 26 points without aliasing.
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    const double c0 = u(rng);
    double a[3], b[3];
    for (int m = 0; m < 3; ++m) {
      a[m] = u(rng);
      b[m] = u(rng);
    }
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
      const double x = length * i / n;
      v(i) = c0;
      for (int m = 0; m < 3; ++m) {
        const double th = 2.0 * std::numbers::pi * (m + 1) * x / length;
        v(i) += a[m] * std::cos(th) + b[m] * std::sin(th);
      }
    }
    return v;
  };
  // Soliton u = (c/2) sech²(√c (x − L/2)/2), a solution of u_τ + 6uu_x + u_xxx = 0 (τ = −2t) moving
  // at speed c in τ. The periodic image differs from it by ~2c·exp(−√c L/2).
  s.initial = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    const double x = length * i / n - 0.5 * length;
    const double sech = 1.0 / std::cosh(0.5 * std::sqrt(speed) * x);
    s.initial(i) = 0.5 * speed * sech * sech;
  }
  s.flow_structure = 0;
  s.flow_function = 2;  // u_t = D δH2 = 2u_xxx + 12uu_x
  // Stability of the fixed-point stage iteration needs dt·2κ_max³ ≲ 1 (κ_max = πn/L).
  const double kmax = std::numbers::pi * n / length;
  s.dt = 0.4 / (2.0 * kmax * kmax * kmax);
  s.duration = 2000 * s.dt;
  const std::string aliasing =
      "derived: H1, H3 are conserved by the semi-discrete flow only up to aliasing of the soliton's products, "
      "~exp(-pi*sqrt(n/2))";
  s.conservation_overrides = {{1, {1e-10, aliasing}}, {3, {1e-10, aliasing}}};
  s.notes = {"Magri, J. Math. Phys. 19, 1156 (1978); Gardner, J. Math. Phys. 12, 1548 (1971)",
             "H0 and H2 are exact invariants of the semi-discrete flow u' = P0 grad H2 (P0 constant and skew)"};
  return s;
}

}  // namespace tapdyn::bihamiltonian
