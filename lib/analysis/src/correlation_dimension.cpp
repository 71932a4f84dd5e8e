// SPDX-License-Identifier: MIT
#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/core/progress.hpp"

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::analysis {
namespace {

/// A point of the set: its coordinates (owned by the caller's vector) and its index.
struct IndexedPoint {
  const double* coords = nullptr;
  int dim = 0;
  long long index = 0;
};
struct CoordIterator {
  using result_type = const double*;
  const double* operator()(const IndexedPoint& p) const { return p.coords; }
  const double* operator()(const IndexedPoint& p, int) const { return p.coords + p.dim; }
};
using Traits = CGAL::Search_traits<double, IndexedPoint, const double*, CoordIterator, CGAL::Dynamic_dimension_tag>;
using Tree = CGAL::Kd_tree<Traits>;
using Sphere = CGAL::Fuzzy_sphere<Traits>;

}  // namespace

void validate(const CorrelationDimensionOptions& o) {
  const auto fail = [](const char* field, double v, const char* c) {
    throw InvalidArgument(std::string("CorrelationDimensionOptions::") + field + " = " + format_double(v) +
                          "; must be " + c);
  };
  if (o.radii < 4) fail("radii", o.radii, ">= 4");
  if (!(o.r_min_fraction > 0.0)) fail("r_min_fraction", o.r_min_fraction, "> 0");
  if (!(o.r_max_fraction > o.r_min_fraction && o.r_max_fraction <= 1.0))
    fail("r_max_fraction", o.r_max_fraction, "in (r_min_fraction, 1]");
  // The radii are r_min·(r_max/r_min)^(i/(radii-1)): the ratio must be finite (1e-320 overflowed
  // it and gave r = inf rows) and r_min a normal number (not subnormal: its log loses digits).
  if (!(o.r_min_fraction >= 1e-300))
    fail("r_min_fraction", o.r_min_fraction, ">= 1e-300 (r_max_fraction / r_min_fraction must be finite)");
  if (o.theiler < 0) fail("theiler", static_cast<double>(o.theiler), ">= 0");
  if (o.fit_points < 3 || o.fit_points > o.radii) fail("fit_points", o.fit_points, "in [3, radii]");
  if (o.min_pairs < 1) fail("min_pairs", static_cast<double>(o.min_pairs), ">= 1");
  if (!(o.fit_max_fraction > 0.0 && o.fit_max_fraction <= 1.0)) fail("fit_max_fraction", o.fit_max_fraction, "in (0, 1]");
}

CorrelationDimensionResult correlation_dimension(const std::vector<Eigen::VectorXd>& points,
                                                 const CorrelationDimensionOptions& o) {
  validate(o);
  const auto n = static_cast<long long>(points.size());
  if (n < 2) throw InvalidArgument("correlation_dimension needs at least 2 points; got " + std::to_string(n));
  const int dim = static_cast<int>(points.front().size());
  CorrelationDimensionResult r;
  std::vector<IndexedPoint> pts;
  pts.reserve(points.size());
  Eigen::VectorXd lo = points.front(), hi = points.front();
  for (long long i = 0; i < n; ++i) {
    const auto& p = points[static_cast<std::size_t>(i)];
    if (p.size() != dim)
      throw InvalidArgument("correlation_dimension: point " + std::to_string(i) + " has dimension " +
                            std::to_string(p.size()) + "; expected " + std::to_string(dim));
    if (!p.allFinite()) {
      r.status = Status::non_finite;
      r.message = "point " + std::to_string(i) + " is not finite";
      return r;
    }
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
    pts.push_back({p.data(), dim, i});
  }
  const double diag = (hi - lo).norm();
  if (!(diag > 0.0)) {
    r.status = Status::not_converged;
    r.message = "all points coincide";
    return r;
  }
  const int m = o.radii;
  const double r0 = o.r_min_fraction * diag, r1 = o.r_max_fraction * diag;
  for (int k = 0; k < m; ++k) r.radius.push_back(r0 * std::pow(r1 / r0, static_cast<double>(k) / (m - 1)));
  // Pairs at distance in [r_{k−1}, r_k) go to bin k; C(r_k) is the cumulative sum. Each
  // unordered pair is counted once, from its smaller index.
  std::vector<long long> bins(static_cast<std::size_t>(m), 0);
  Tree tree(pts.begin(), pts.end());
  tree.build();
  std::vector<IndexedPoint> found;
  Progress progress("pair search (points)", n);
  for (const IndexedPoint& p : pts) {
    progress.advance();
    found.clear();
    tree.search(std::back_inserter(found), Sphere(p, r1, 0.0));
    for (const IndexedPoint& q : found) {
      if (q.index - p.index <= o.theiler) continue;
      double d2 = 0.0;
      for (int c = 0; c < dim; ++c) d2 += (p.coords[c] - q.coords[c]) * (p.coords[c] - q.coords[c]);
      const double d = std::sqrt(d2);
      const auto k = std::upper_bound(r.radius.begin(), r.radius.end(), d) - r.radius.begin();
      if (k < m) ++bins[static_cast<std::size_t>(k)];
    }
  }
  // Admissible pairs: i < j with j − i > w, i.e. Σ_{g = w+1}^{n−1} (n − g).
  const long long w = std::min(o.theiler, n - 1);
  const double total = 0.5 * static_cast<double>(n - 1 - w) * static_cast<double>(n - w);
  long long cum = 0;
  for (int k = 0; k < m; ++k) {
    cum += bins[static_cast<std::size_t>(k)];
    r.pairs.push_back(cum);
    r.correlation.push_back(static_cast<double>(cum) / total);
  }
  // Scaling region: among windows of f consecutive radii whose first radius has at least
  // min_pairs pairs (counting noise) and whose last radius is at most fit_max_fraction of the
  // diagonal (finite-size bias), the one whose local slopes d ln C / d ln r between
  // neighbouring radii are most nearly constant (smallest max − min): the plateau of the local
  // slope. D₂ is the least-squares slope of ln C on ln r over that window.
  const int f = o.fit_points;
  const double r_fit_max = o.fit_max_fraction * diag * (1.0 + 1e-12);
  std::vector<double> lr(static_cast<std::size_t>(m)), lc(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    lr[static_cast<std::size_t>(k)] = std::log(r.radius[static_cast<std::size_t>(k)]);
    lc[static_cast<std::size_t>(k)] = r.pairs[static_cast<std::size_t>(k)] > 0
                                          ? std::log(r.correlation[static_cast<std::size_t>(k)])
                                          : -std::numeric_limits<double>::infinity();
  }
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b + f <= m; ++b) {
    if (r.pairs[static_cast<std::size_t>(b)] < o.min_pairs) continue;
    if (r.radius[static_cast<std::size_t>(b + f - 1)] > r_fit_max) break;
    double lo_s = std::numeric_limits<double>::infinity(), hi_s = -lo_s;
    for (int k = b; k + 1 < b + f; ++k) {
      const auto u = static_cast<std::size_t>(k);
      const double slope_k = (lc[u + 1] - lc[u]) / (lr[u + 1] - lr[u]);
      lo_s = std::min(lo_s, slope_k);
      hi_s = std::max(hi_s, slope_k);
    }
    const double spread = hi_s - lo_s;
    if (!(spread < best)) continue;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = b; k < b + f; ++k) {
      const double x = lr[static_cast<std::size_t>(k)], y = lc[static_cast<std::size_t>(k)];
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    const double fn = f, den = fn * sxx - sx * sx;
    const double slope = (fn * sxy - sx * sy) / den, icpt = (sy - slope * sx) / fn;
    double ss = 0;
    for (int k = b; k < b + f; ++k) {
      const double x = lr[static_cast<std::size_t>(k)], y = lc[static_cast<std::size_t>(k)];
      ss += (y - icpt - slope * x) * (y - icpt - slope * x);
    }
    best = spread;
    r.dimension = slope;
    r.standard_error = std::sqrt(ss / (fn - 2.0) * fn / den);
    r.slope_spread = spread;
    r.fit_begin = b;
    r.fit_r_min = r.radius[static_cast<std::size_t>(b)];
    r.fit_r_max = r.radius[static_cast<std::size_t>(b + f - 1)];
  }
  if (!std::isfinite(best)) {
    r.status = Status::not_converged;
    r.message = "no window of " + std::to_string(f) + " radii below " + format_double(o.fit_max_fraction) +
                " of the diagonal has at least " + std::to_string(o.min_pairs) +
                " pairs; use more points, a larger --fit-max-fraction or fewer --fit-points";
    return r;
  }
  r.status = Status::ok;
  return r;
}

}  // namespace tapdyn::analysis
