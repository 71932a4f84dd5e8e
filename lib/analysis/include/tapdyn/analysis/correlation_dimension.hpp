// SPDX-License-Identifier: MIT
#pragma once
/// Correlation dimension of a point set (Grassberger–Procaccia) with a kd-tree.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "tapdyn/core/status.hpp"

namespace tapdyn::analysis {

/// Options of `correlation_dimension`.
struct CorrelationDimensionOptions {
  int radii = 30;                 ///< points of the logarithmic radius grid (>= 4)
  double r_min_fraction = 1e-3;   ///< smallest radius, as a fraction of the bounding-box diagonal (> 0)
  double r_max_fraction = 0.3;    ///< largest radius, as a fraction of the diagonal (> r_min_fraction, <= 1)
  long long theiler = 0;          ///< pairs with |i − j| <= theiler are left out (temporal neighbours; >= 0)
  int fit_points = 10;            ///< consecutive radii in the fitted scaling region (>= 3, <= radii)
  long long min_pairs = 200;      ///< radii with fewer pairs than this are not fitted (counting noise)
  double fit_max_fraction = 0.05; ///< fitted radii are at most this fraction of the diagonal (finite-size
                                  ///< bias: for a segment of length L the local slope is 1 − r/(2L) + …)
};
void validate(const CorrelationDimensionOptions& o);
template <class V>
void visit_fields(CorrelationDimensionOptions& o, V&& v) {
  v("radii", o.radii, "points of the logarithmic radius grid");
  v("r_min_fraction", o.r_min_fraction, "smallest radius / bounding-box diagonal");
  v("r_max_fraction", o.r_max_fraction, "largest radius / bounding-box diagonal");
  v("theiler", o.theiler, "Theiler window: pairs closer than this in index are skipped");
  v("fit_points", o.fit_points, "consecutive radii in the fitted scaling region");
  v("min_pairs", o.min_pairs, "radii with fewer pairs are not fitted");
  v("fit_max_fraction", o.fit_max_fraction, "fitted radii are at most this fraction of the bounding-box diagonal");
}

/// Correlation sum on a radius grid and the fitted slope.
struct CorrelationDimensionResult {
  Status status = Status::not_run;
  std::string message;
  std::vector<double> radius;        ///< the radius grid r_k (state units)
  std::vector<double> correlation;   ///< C(r_k): fraction of admissible pairs closer than r_k
  std::vector<long long> pairs;      ///< number of pairs closer than r_k
  double dimension = 0.0;            ///< fitted slope d ln C / d ln r
  double standard_error = 0.0;       ///< standard error of the slope from the fit residuals
  double slope_spread = 0.0;         ///< max − min of the local slopes inside the fitted window
  double fit_r_min = 0.0, fit_r_max = 0.0;  ///< radius range of the fitted scaling region
  int fit_begin = 0;                 ///< index of the first fitted radius
};

/// Correlation dimension D₂ of points x_0 … x_{N−1} (all of one dimension):
/// C(r) = #{i < j, j − i > w : ‖x_i − x_j‖ < r} / #{i < j, j − i > w}, counted with a
/// CGAL kd-tree (one Fuzzy_sphere range query of radius r_max per point). The scaling
/// region is the window of `fit_points` consecutive radii, with at least `min_pairs` pairs
/// at its first radius and its last radius at most `fit_max_fraction` of the bounding-box
/// diagonal, over which the local slope d ln C / d ln r between neighbouring radii varies
/// least (smallest max − min: the plateau); D₂ is the least-squares slope of ln C on ln r
/// over it, and the window is reported. P. Grassberger, I. Procaccia,
/// Physica D 9, 189 (1983); Theiler window: J. Theiler, Phys. Rev. A 34, 2427 (1986).
/// Status::not_converged if no window has enough pairs. Throws InvalidArgument for fewer
/// than 2 points or mixed dimensions.
CorrelationDimensionResult correlation_dimension(const std::vector<Eigen::VectorXd>& points,
                                                 const CorrelationDimensionOptions& options = {});

}  // namespace tapdyn::analysis
