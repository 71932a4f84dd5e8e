// SPDX-License-Identifier: MIT
#include <cmath>

#include "support/catch.hpp"
#include "support/reference_values.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/flows/lyapunov.hpp"
#include "tapdyn/flows/systems.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace tapdyn;
using namespace tapdyn::flows;

TEST_CASE("flow Lyapunov options are validated", "[unit]") {
  CHECK_THROWS_WITH(validate(FlowLyapunovOptions{.interval = 0.0}, 3), Catch::Contains("interval"));
  CHECK_THROWS_WITH(validate(FlowLyapunovOptions{.exponents = 4}, 3), Catch::Contains("exponents"));
}

TEST_CASE("Lorenz (10, 28, 8/3): Sprott's spectrum, sum = -(sigma + 1 + beta), Kaplan-Yorke", "[physics]") {
  const Lorenz f{};
  const auto r = flow_lyapunov_spectrum(f, Lorenz::State(1, 1, 1),
                                        {.integrator = {.atol = 1e-9, .rtol = 1e-9}, .time = 2e4, .transient = 50,
                                         .interval = 0.5});
  REQUIRE(r.status == Status::ok);
  CAPTURE(r.exponents.transpose(), r.standard_errors.transpose());
  // Issue tolerances; the run's own standard errors (captured) are a few 1e-3 at most.
  CHECK_THAT(r.exponents(0), WithinAbs(reference::lorenz_lambda1, 5e-3));
  CHECK_THAT(r.exponents(1), WithinAbs(0.0, 5e-3));
  CHECK_THAT(r.exponents(2), WithinAbs(reference::lorenz_lambda3, 2e-2));
  // Exact: Σλ = ⟨tr J⟩ = −(σ + 1 + β); the error is the integrator's, ~1e-9 per interval.
  CHECK_THAT(r.exponents.sum(), WithinRel(-(f.sigma + 1.0 + f.beta), 1e-6));
  // Kaplan–Yorke 2 + λ1/|λ3| = 2.06215 (Sprott 2003); ±0.005 from λ1's tolerance / |λ3|.
  CHECK_THAT(analysis::kaplan_yorke_dimension(r.exponents), WithinAbs(reference::lorenz_kaplan_yorke, 5e-3));
}

TEST_CASE("Lorenz rho = 20: stable spiral, lambda1 = -0.1548", "[physics]") {
  const Lorenz f{.rho = 20.0};
  const double c = std::sqrt(f.beta * (f.rho - 1.0));
  const auto r = flow_lyapunov_spectrum(f, Lorenz::State(c + 1.0, c, f.rho), {.time = 500, .transient = 100});
  REQUIRE(r.status == Status::ok);
  CAPTURE(r.exponents.transpose());
  // λ1 = λ2 = Re of the complex pair at C±; issue tolerance 5e-3.
  CHECK_THAT(r.exponents(0), WithinAbs(reference::lorenz_rho20_lambda1, 5e-3));
}

TEST_CASE("Rossler (0.2, 0.2, 5.7): Sprott's spectrum, fast version", "[physics]") {
  const Rossler f{};
  const auto r = flow_lyapunov_spectrum(f, Rossler::State(1, 1, 0),
                                        {.integrator = {.atol = 1e-9, .rtol = 1e-9}, .time = 2e4, .transient = 100,
                                         .interval = 1.0});
  REQUIRE(r.status == Status::ok);
  CAPTURE(r.exponents.transpose(), r.standard_errors.transpose());
  CHECK_THAT(r.exponents(0), WithinAbs(reference::rossler_lambda1, 3e-3));
  CHECK_THAT(r.exponents(1), WithinAbs(0.0, 3e-3));
  CHECK_THAT(r.exponents(2), WithinAbs(reference::rossler_lambda3, 1e-2));
}

TEST_CASE("finite-difference Jacobian path agrees with the analytic one", "[physics]") {
  struct LorenzFd {
    using State = Lorenz::State;
    Lorenz l;
    void operator()(const State& x, State& d, double t) const { l(x, d, t); }
  };
  FlowLyapunovOptions o{.time = 200, .transient = 20, .interval = 0.5};
  const auto a = flow_lyapunov_spectrum(Lorenz{}, Lorenz::State(1, 1, 1), o);
  const auto b = flow_lyapunov_spectrum(LorenzFd{}, Lorenz::State(1, 1, 1), o);
  REQUIRE(b.status == Status::ok);
  CHECK_FALSE(b.analytic_jacobian);
  // Exact identity for both: Σλ = −(σ + 1 + β); FD Jacobian errors ~1e-10 relative.
  CHECK_THAT(b.exponents.sum(), WithinRel(a.exponents.sum(), 1e-6));
}
