// SPDX-License-Identifier: MIT
// tapdyn fit's library: parameter recovery from synthetic section data of each model (noise-free:
// to round-off; with Gaussian noise of known σ: coverage of the reported standard errors over many
// seeds), the one-step prediction against the maps themselves, and the input checks.
#include <cmath>
#include <numbers>
#include <random>

#include "support/catch.hpp"
#include "tapdyn/app/fit.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/wrap.hpp"
#include "tapdyn/maps/com_map.hpp"
#include "tapdyn/maps/holmes.hpp"
#include "tapdyn/maps/tapped_ball.hpp"

using tapdyn::app::FitOptions;
using tapdyn::app::FitPhysical;
using tapdyn::app::FitResult;
using tapdyn::app::FitStatus;
using tapdyn::dem::TapSection;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

constexpr double pi = std::numbers::pi;

FitPhysical synthetic_physical() {
  FitPhysical p;  // the Fig. 5 tap: a = 0.15 cm, τ = 0.05 s, T = 0.1 s, e = 0.9, N = 20
  p.min_flight_s = 0.0;
  return p;
}

/// A chain of taps whose impacts follow the com-map (or Holmes' map) from x0 with dynamical noise
/// of σ (σ_θ, σ_v) added to each image: the one-step residuals are then exactly that noise.
/// Data mapping inverted (docs/methods/fit.md): phase_impact_n = θ_n/P, v_impact_(n+1) = −v_n g*/(2ω).
template <class Map>
std::vector<TapSection> impact_chain(const Map& m, double period, double v_unit, Eigen::Vector2d x, int steps,
                                     double sigma_theta, double sigma_v, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<TapSection> taps(static_cast<std::size_t>(steps + 1));
  for (int n = 0; n <= steps; ++n) {
    auto& t = taps[static_cast<std::size_t>(n)];
    t.tap = n;
    t.took_off = t.impacted = true;
    t.outcome = tapdyn::dem::TapOutcome::flew;
    t.phase_impact = x(0) / period;
    if (n + 1 <= steps) taps[static_cast<std::size_t>(n + 1)].v_impact = -x(1) / v_unit;
    Eigen::Vector2d y = m(x);
    y(0) = tapdyn::wrap(y(0) + sigma_theta * n01(rng), period);
    y(1) += sigma_v * n01(rng);
    x = y;
  }
  taps.front().v_impact = -1.0;
  taps.pop_back();  // its v_impact (the last state's speed) is not known
  return taps;
}

/// Speed-to-phase-units factors: com-map v = 2ωV/g*, g* = g/N, ω = π/τ; Holmes v = 2ΩV/g, Ω = 2π/T.
double com_v_unit(const FitPhysical& p) { return 2 * (pi / p.tau_s) * p.N / p.g_cm_s2; }
double holmes_v_unit(const FitPhysical& p) { return 2 * (2 * pi / p.T_s) / p.g_cm_s2; }

/// Taps with independent random start states of the tapped ball (half at rest, half in flight) and
/// the ball's events with Gaussian noise σ on each observed event (rise, v_takeoff, phase_impact,
/// v_impact); the start states are exact. Only starts whose tap has a take-off and an impact.
template <class Map>
std::vector<TapSection> ball_taps(const Map& m, int count, const double sigma[4], std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> uh(0.05, 0.3), uv(-12.0, 4.0);
  constexpr double rest = 2.0;  // com height of the resting column (cm)
  std::vector<TapSection> taps;
  for (long long k = 0; static_cast<int>(taps.size()) < count; ++k) {
    const bool at_rest = k % 2 == 0;
    const Eigen::Vector2d x = at_rest ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(uh(rng), uv(rng));
    const auto ev = m.events(x);
    if (ev.failed || !ev.took_off || !ev.impacted) continue;
    TapSection t;
    t.tap = static_cast<long long>(taps.size());
    t.com_y_start = rest + x(0);
    t.com_v_start = x(1);
    t.took_off = true;
    t.impacted = true;
    t.com_y_apex = rest + ev.y_apex + sigma[0] * n01(rng);
    t.v_takeoff = ev.v_takeoff + sigma[1] * n01(rng);
    t.phase_impact = ev.t_impact / m.period + sigma[2] * n01(rng);
    t.v_impact = ev.v_impact + sigma[3] * n01(rng);
    taps.push_back(t);
  }
  return taps;
}

FitOptions ball_options() {
  FitOptions o;
  o.physical = synthetic_physical();
  o.observables = {"rise", "v_takeoff", "phase_impact", "v_impact"};
  o.rest_height_cm = 2.0;
  return o;
}

tapdyn::maps::TappedBallTwoRestitutionMap ball2(double e, double el) {
  tapdyn::maps::TappedBallTwoRestitutionMap m;
  const FitPhysical p = synthetic_physical();
  m.a = p.a_cm, m.tau = p.tau_s, m.period = p.T_s, m.g = p.g_cm_s2, m.min_flight = 0.0;
  m.e = e, m.e_launch = el;
  return m;
}

double value_of(const FitResult& r, const std::string& name) {
  for (std::size_t j = 0; j < r.names.size(); ++j)
    if (r.names[j] == name) return r.params[j];
  FAIL("no parameter " << name);
  return 0.0;
}
double se_of(const FitResult& r, const std::string& name) {
  for (std::size_t j = 0; j < r.names.size(); ++j)
    if (r.names[j] == name) return r.std_errors[j];
  return 0.0;
}

/// Coverage band: with S seeds and nominal p = 0.95 the count of |p̂ − p| < 1.96 σ̂ is Binomial(S, p),
/// mean S p, sd √(S p (1 − p)); the band mean ± 3 sd (S = 200: 190 ± 9.2 → [181, 199]) fails a
/// correct method with probability ~0.3 % (normal approximation; the exact binomial lower tail
/// P(X ≤ 180) = 0.0012) and catches standard errors off by 25 % (true coverage 0.88: 176 expected).
struct Band {
  int lo, hi;
};
Band coverage_band(int seeds) {
  const double mean = 0.95 * seeds, sd = std::sqrt(seeds * 0.95 * 0.05);
  return {static_cast<int>(std::ceil(mean - 3 * sd)), std::min(seeds, static_cast<int>(std::floor(mean + 3 * sd)))};
}

}  // namespace

TEST_CASE("fit: noise-free com-map and Holmes chains recover the parameters to round-off", "[physics]") {
  const FitPhysical ph = synthetic_physical();
  FitOptions o;
  o.physical = ph;
  tapdyn::maps::ComMap cm;
  cm.rho = 0.8, cm.gamma = 10.0, cm.period = pi * ph.T_s / ph.tau_s;  // chaotic and bounded over 300 steps
  tapdyn::maps::HolmesMap hm;
  hm.alpha = 0.8, hm.gamma = 10.0;
  const struct {
    const char* model;
    const char* restitution;
    std::vector<TapSection> taps;
  } cases[] = {{"com-map", "rho", impact_chain(cm, cm.period, com_v_unit(ph), {1.5, 1.1}, 300, 0.0, 0.0, 1)},
               {"holmes", "alpha", impact_chain(hm, 2 * pi, holmes_v_unit(ph), {0.7, 1.4}, 300, 0.0, 0.0, 1)}};
  for (const auto& c : cases) {
    const FitResult r = tapdyn::app::fit_model(c.model, c.taps, o);
    CAPTURE(c.model, r.message);
    // Linear least squares in (ρ or α, γ) with exact data: the optimum is the truth up to the
    // rounding of the data mapping (θ/P·P, v/unit·unit: a few ulp) amplified by cond(J) ~ 10.
    REQUIRE(r.status == FitStatus::converged);
    CHECK_THAT(value_of(r, c.restitution), WithinAbs(0.8, 1e-10));
    CHECK_THAT(value_of(r, "gamma"), WithinAbs(10.0, 1e-9));
    CHECK(r.rms[1] < 1e-10);
  }
}

TEST_CASE("fit: noise-free tapped-ball-2e events recover e and e_launch to round-off", "[physics]") {
  const double zero[4] = {0, 0, 0, 0};
  const auto m = ball2(0.3, 0.85);
  const auto taps = ball_taps(m, 40, zero, 7);
  FitOptions o = ball_options();
  o.initial = {{"e", 0.5}, {"e_launch", 0.7}};
  const FitResult r = tapdyn::app::fit_model("tapped-ball-2e", taps, o);
  CAPTURE(r.message);
  REQUIRE(r.status == FitStatus::converged);
  // The events are computed to 1e-15 s (Brent) and summed in closed form: the residuals at the
  // truth are ~1e-13 in their units, so the parameters agree to ~1e-10 (cond(J) ~ 100).
  CHECK_THAT(value_of(r, "e"), WithinAbs(0.3, 1e-8));
  CHECK_THAT(value_of(r, "e_launch"), WithinAbs(0.85, 1e-8));
  // The effective amplitude too, when freed: from a = 0.15 cm as the start and e fixed.
  FitOptions o2 = ball_options();
  o2.free = {"a_cm"};
  o2.initial = {{"a_cm", 0.12}, {"e_launch", 0.7}};
  o2.fixed = {{"e", 0.3}};
  const FitResult r2 = tapdyn::app::fit_model("tapped-ball-2e", taps, o2);
  CAPTURE(r2.message);
  REQUIRE(r2.status == FitStatus::converged);
  CHECK_THAT(value_of(r2, "a_cm"), WithinAbs(0.15, 1e-8));
  CHECK_THAT(value_of(r2, "e_launch"), WithinAbs(0.85, 1e-8));
}

TEST_CASE("fit: com-map and Holmes standard errors cover the truth at 95 % over 200 seeds", "[physics]") {
  const FitPhysical ph = synthetic_physical();
  FitOptions o;
  o.physical = ph;
  const int seeds = 200;
  const Band band = coverage_band(seeds);
  int com_rho = 0, com_gamma = 0, h_alpha = 0, h_gamma = 0;
  tapdyn::maps::ComMap cm;
  cm.rho = 0.8, cm.gamma = 10.0, cm.period = 2 * pi;
  tapdyn::maps::HolmesMap hm;
  hm.alpha = 0.8, hm.gamma = 10.0;
  for (int s = 0; s < seeds; ++s) {
    // Dynamical noise σ_θ = 0.01 rad, σ_v = 0.05 (phase units) on 150 steps.
    const auto tc = impact_chain(cm, cm.period, com_v_unit(ph), {1.5, 1.1}, 150, 0.01, 0.05, 1000 + s);
    const FitResult rc = tapdyn::app::fit_model("com-map", tc, o);
    REQUIRE(rc.status == FitStatus::converged);
    com_rho += std::abs(value_of(rc, "rho") - 0.8) < 1.96 * se_of(rc, "rho");
    com_gamma += std::abs(value_of(rc, "gamma") - 10.0) < 1.96 * se_of(rc, "gamma");
    // The estimated σ of v_next is the noise's σ (two-stage weights): 0.05 within the sampling
    // error of an RMS over 148 residuals, σ/√(2·148) = 6 % (5 sd: 30 %).
    CHECK_THAT(rc.sigma[1], WithinRel(0.05, 0.3));
    const auto th = impact_chain(hm, 2 * pi, holmes_v_unit(ph), {0.7, 1.4}, 150, 0.01, 0.05, 5000 + s);
    const FitResult rh = tapdyn::app::fit_model("holmes", th, o);
    CAPTURE(s, rh.message);
    REQUIRE(rh.status == FitStatus::converged);
    h_alpha += std::abs(value_of(rh, "alpha") - 0.8) < 1.96 * se_of(rh, "alpha");
    h_gamma += std::abs(value_of(rh, "gamma") - 10.0) < 1.96 * se_of(rh, "gamma");
  }
  CAPTURE(band.lo, band.hi);
  CHECK((com_rho >= band.lo && com_rho <= band.hi));
  CHECK((com_gamma >= band.lo && com_gamma <= band.hi));
  CHECK((h_alpha >= band.lo && h_alpha <= band.hi));
  CHECK((h_gamma >= band.lo && h_gamma <= band.hi));
}

TEST_CASE("fit: tapped-ball standard errors cover the truth at 95 % over 25 seeds", "[physics]") {
  // Fewer seeds than the maps (each fit evaluates the exact tap map some 10⁴ times): the band for
  // S = 25 is 23.75 ± 3·1.09 → [21, 25], which still catches errors off by a factor 2 (coverage
  // 0.66: 16.5 expected); 20 taps each; the full 200 seeds of 40 taps run in the slow tier below.
  const double sigma[4] = {0.002, 0.05, 0.002, 0.05};  // cm, cm/s, 1, cm/s
  const int seeds = 25;
  const Band band = coverage_band(seeds);
  int e_in = 0, el_in = 0, b_in = 0;
  const auto m2 = ball2(0.3, 0.85);
  tapdyn::maps::TappedBallMap m1;
  m1.a = 0.15, m1.tau = 0.05, m1.period = 0.1, m1.g = 981.0, m1.e = 0.5, m1.min_flight = 0.0;
  for (int s = 0; s < seeds; ++s) {
    const FitResult r = tapdyn::app::fit_model("tapped-ball-2e", ball_taps(m2, 20, sigma, 100 + s), ball_options());
    REQUIRE(r.status == FitStatus::converged);
    e_in += std::abs(value_of(r, "e") - 0.3) < 1.96 * se_of(r, "e");
    el_in += std::abs(value_of(r, "e_launch") - 0.85) < 1.96 * se_of(r, "e_launch");
    const FitResult r1 = tapdyn::app::fit_model("tapped-ball", ball_taps(m1, 20, sigma, 900 + s), ball_options());
    REQUIRE(r1.status == FitStatus::converged);
    b_in += std::abs(value_of(r1, "e") - 0.5) < 1.96 * se_of(r1, "e");
  }
  CAPTURE(band.lo, band.hi, e_in, el_in, b_in);
  CHECK((e_in >= band.lo && e_in <= band.hi));
  CHECK((el_in >= band.lo && el_in <= band.hi));
  CHECK((b_in >= band.lo && b_in <= band.hi));
}

TEST_CASE("fit: tapped-ball-2e coverage over 200 seeds", "[.slow]") {
  const double sigma[4] = {0.002, 0.05, 0.002, 0.05};
  const int seeds = 200;
  const Band band = coverage_band(seeds);
  int e_in = 0, el_in = 0;
  const auto m2 = ball2(0.3, 0.85);
  for (int s = 0; s < seeds; ++s) {
    const FitResult r = tapdyn::app::fit_model("tapped-ball-2e", ball_taps(m2, 40, sigma, 100 + s), ball_options());
    REQUIRE(r.status == FitStatus::converged);
    e_in += std::abs(value_of(r, "e") - 0.3) < 1.96 * se_of(r, "e");
    el_in += std::abs(value_of(r, "e_launch") - 0.85) < 1.96 * se_of(r, "e_launch");
  }
  CAPTURE(band.lo, band.hi, e_in, el_in);
  CHECK((e_in >= band.lo && e_in <= band.hi));
  CHECK((el_in >= band.lo && el_in <= band.hi));
}

TEST_CASE("fit: predict_one_step is the map's own step on the mapped data", "[unit]") {
  const FitPhysical ph = synthetic_physical();
  FitOptions o;
  o.physical = ph;
  tapdyn::maps::ComMap m;
  m.rho = 0.8, m.gamma = 10.0, m.period = 2 * pi;
  const auto taps = impact_chain(m, m.period, com_v_unit(ph), {1.5, 1.1}, 20, 0.0, 0.0, 1);
  const auto st = tapdyn::app::predict_one_step("com-map", {{"rho", 0.8}, {"gamma", 10.0}}, taps, 3, o);
  REQUIRE(st.defined);
  CHECK(st.tap == 3);
  CHECK_THAT(st.predicted(1), WithinAbs(st.observed(1), 1e-12));
  // The last steps need taps beyond the end.
  CHECK_FALSE(tapdyn::app::predict_one_step("com-map", {{"rho", 0.8}, {"gamma", 10.0}}, taps, taps.size() - 2, o).defined);
  // The tapped ball's next state (h_next, v_next) is the map's image of (h, v).
  tapdyn::maps::TappedBallMap b;
  b.a = ph.a_cm, b.tau = ph.tau_s, b.period = ph.T_s, b.g = ph.g_cm_s2, b.e = 0.9, b.min_flight = 0.0;
  std::vector<TapSection> chain(2);
  chain[0].tap = 0, chain[0].com_y_start = 2.0;
  chain[1].tap = 1;
  const Eigen::Vector2d img = b(Eigen::Vector2d(0.0, 0.0));
  FitOptions ob = o;
  ob.rest_height_cm = 2.0;
  const auto sb = tapdyn::app::predict_one_step("tapped-ball", {{"e", 0.9}}, chain, 0, ob);
  REQUIRE(sb.defined);
  CHECK(sb.predicted(4) == img(0));
  CHECK(sb.predicted(5) == img(1));
}

TEST_CASE("fit: bad input names the model, parameter or count", "[unit]") {
  std::vector<TapSection> few(2);
  few[1].tap = 1;
  CHECK_THROWS_WITH(tapdyn::app::fit_model("com-mapp", few), Catch::Contains("did you mean 'com-map'"));
  CHECK_THROWS_WITH(tapdyn::app::fit_model("com-map", few), Catch::Contains("needs at least"));
  FitOptions o;
  o.free = {"zeta"};
  CHECK_THROWS_WITH(tapdyn::app::validate("tapped-ball", o), Catch::Contains("'zeta' is not a parameter"));
  FitPhysical p;
  CHECK_THROWS_WITH(tapdyn::app::set_physical(p, "a", 0.0015), Catch::Contains("use a_cm"));
  CHECK_THROWS_WITH(tapdyn::app::set_physical(p, "a_cm", -1), Catch::Contains("must be > 0"));
  tapdyn::app::set_physical(p, "a_cm", 0.2);
  CHECK(p.a_cm == 0.2);
  // The published conversion, in cm: γ = 2ω²a(1+e)N/g with a = 0.15 cm, g = 981 cm/s² equals the
  // com-map's own conversion in SI (a = 0.0015 m, g = 9.81 m/s²), ComMap's default 45.877...
  CHECK_THAT(tapdyn::app::physical_counterpart("com-map", "gamma", FitPhysical{}),
             WithinRel(tapdyn::maps::com_gamma(tapdyn::maps::TapPhysical{}), 1e-14));
}
