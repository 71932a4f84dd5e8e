// SPDX-License-Identifier: MIT
// Consumer of an installed tapdyn: the Lyapunov spectrum of the Hénon map, whose exponents sum
// to ln|det J| = ln 0.3 exactly (det J = −b at every point), and a compiled function of
// libtapdyn_analysis that needs its private dependencies (GSL, CGAL) at link time.
#include <cmath>
#include <cstdio>
#include <string_view>

#include "tapdyn/analysis/correlation_dimension.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/version.hpp"
#include "tapdyn/maps/henon.hpp"
#include "tapdyn/usersys/equation_file.hpp"

int main() {
  const tapdyn::maps::HenonMap henon;  // a = 1.4, b = 0.3
  const auto r = tapdyn::analysis::lyapunov_spectrum(henon, Eigen::Vector2d(0.1, 0.1), {.iterations = 20000});
  const double sum = r.exponents.sum();
  // Σ ln|R_ii| = ln|det J| per step, so only round-off separates the sum from ln 0.3 (~1e-16 per step).
  const double err = std::abs(sum - std::log(0.3));
  std::printf("tapdyn %s: henon lambda1 + lambda2 = %.15g, ln 0.3 = %.15g, |difference| = %.3g\n",
              tapdyn::version, sum, std::log(0.3), err);
  if (r.status != tapdyn::Status::ok || !(err < 1e-10)) return 1;
  // validate() lives in the compiled library: a bad option must be refused by name.
  try {
    tapdyn::analysis::validate(tapdyn::analysis::CorrelationDimensionOptions{.radii = 1});
    return 1;
  } catch (const tapdyn::InvalidArgument& e) {
    std::printf("refused as it should: %s\n", e.what());
  }
  // tapdyn::usersys (GiNaC behind it) is in the package too: read and check an equation file.
  const auto spec = tapdyn::usersys::parse_system_text(
      "name = \"halving\"\nkind = \"map\"\nequations = '''\nx' = a*x\n'''\n[[variable]]\nname = \"x\"\n"
      "[[parameter]]\nname = \"a\"\ndefault = 0.5\n",
      "halving.toml", "toml");
  std::printf("usersys: %s, %zu variable, %zu parameter\n", spec.name.c_str(), spec.variables.size(), spec.parameters.size());
  if (spec.variables.size() != 1 || spec.parameters.size() != 1) return 1;
  return std::string_view(tapdyn::version) == TAPDYN_PACKAGE_VERSION ? 0 : 1;
}
