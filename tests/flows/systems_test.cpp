// SPDX-License-Identifier: MIT
#include <tuple>

#include "support/catch.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/flows/catalogue.hpp"
#include "tapdyn/flows/integrate.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"

using namespace tapdyn;
using namespace tapdyn::flows;

namespace {
/// The field without its Jacobian, to get the finite-difference path.
template <class F>
struct NoJacobian {
  using State = state_t<F>;
  F f;
  void operator()(const State& x, State& d, double t) const { f(x, d, t); }
};
}  // namespace

// Every registered flow (the alternatives of AnyFlow): a new flow is tested without editing a list.
namespace {
template <class Seq>
struct builtin_flows;
template <std::size_t... I>
struct builtin_flows<std::index_sequence<I...>> {
  using type = std::tuple<std::variant_alternative_t<I, AnyFlow>...>;
};
// The built-in flows (the run-time alternatives of AnyFlow have nothing to evaluate without a file).
using BuiltinFlows = builtin_flows<std::make_index_sequence<builtin_flow_count>>::type;
}  // namespace

TEMPLATE_LIST_TEST_CASE("analytic flow Jacobians match central differences", "[conformance]", BuiltinFlows) {
  using State = state_t<TestType>;
  const TestType f{};
  State x = State::LinSpaced(0.3, 1.7);
  const auto ja = flow_jacobian(f, x, 0.4);
  const auto jf = flow_jacobian(NoJacobian<TestType>{f}, x, 0.4);
  static_assert(has_flow_jacobian<TestType> && !has_flow_jacobian<NoJacobian<TestType>>);
  // Central differences are good to ~ε^(2/3) ≈ 4e-11 relative; 1e-6 (house style) catches
  // a wrong sign or index while allowing for curvature.
  CHECK((ja - jf).cwiseAbs().maxCoeff() <= 1e-6 * std::max(1.0, ja.cwiseAbs().maxCoeff()));
}

TEST_CASE("integrator and section options are validated with the field named", "[unit]") {
  CHECK_THROWS_WITH(validate(IntegratorOptions{.rtol = -1.0}), Catch::Contains("IntegratorOptions::rtol"));
  CHECK_THROWS_WITH(validate(SectionOptions{.max_time = 0.0}), Catch::Contains("SectionOptions::max_time"));
  CHECK_THROWS_WITH(parse_method("euler"), Catch::Contains("known: dopri5, rkf78"));
  CHECK(parse_direction("-") == Direction::negative);
  CHECK_THROWS_AS(parse_direction("up"), InvalidArgument);
  CHECK_THROWS_AS(PoincareMap<Lorenz>(Lorenz{}, Lorenz::State::Zero(), 27.0), InvalidArgument);
}

TEST_CASE("Henon-Heiles at E = 1/8: energy conserved to integrator tolerance", "[physics]") {
  const HenonHeiles f{};
  // (x, y, px) = (0, 0.1, 0), py from H = 1/8.
  HenonHeiles::State x(0.0, 0.1, 0.0, 0.0);
  x(3) = std::sqrt(2.0 * (0.125 - HenonHeiles::energy(x)));
  REQUIRE_THAT(HenonHeiles::energy(x), Catch::Matchers::WithinAbs(0.125, 1e-15));
  for (Method m : {Method::dopri5, Method::rkf78}) {
    HenonHeiles::State y = x;
    flows::detail::integrate_to(f, y, 0.0, 500.0, {.method = m, .atol = 1e-12, .rtol = 1e-12});
    CAPTURE(to_string(m));
    // Derived: local errors ≤ 1e-12 per step, ~1e4–1e5 steps over t = 500, with |∇H| ≈ 0.5:
    // the drift is bounded by ~5e-8; observed ≈ 1e-10 (2026-12, x86-64 GCC 12).
    CHECK_THAT(HenonHeiles::energy(y), Catch::Matchers::WithinAbs(0.125, 5e-8));
  }
}
