// SPDX-License-Identifier: MIT
#pragma once
/// Poincaré section of a flow as a map: PoincareMap<F> models iterated_map.
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

#include <numbers>
#include <optional>
#include <utility>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/root.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/flows/integrate.hpp"

namespace tapdyn::flows {

/// Which crossings of the hyperplane n·x = c count.
enum class Direction {
  positive,  ///< n·x increasing through c ("+")
  negative,  ///< n·x decreasing through c ("−")
  both,      ///< either
};
std::string_view to_string(Direction d);
/// "+", "-" or "both" (also "positive", "negative"); throws InvalidArgument otherwise.
Direction parse_direction(std::string_view s);

/// Options of a Poincaré section.
struct SectionOptions {
  IntegratorOptions integrator{};  ///< how the flow is integrated between crossings
  Direction direction = Direction::positive;  ///< crossings that count
  double max_time = 1e3;     ///< give up if no crossing within this time (time units)
  int interior_samples = 4;  ///< sign checks of n·x − c at interior points of each step (>= 0),
                             ///< so two crossings inside one step are still bracketed
  double time_tolerance = 1e-12;  ///< root tolerance in t, relative to the bracketing step
  bool henon = false;  ///< locate the crossing by Hénon's trick instead of Brent on the interpolant
};
void validate(const SectionOptions& o);

/// One crossing of the section.
struct Crossing {
  Status status = Status::not_run;  ///< ok, or non_finite if none within max_time / the flow failed
  Eigen::VectorXd state;            ///< state on the section (NaN if none)
  double time = std::numeric_limits<double>::quiet_NaN();  ///< absolute time of the crossing
  int direction = 0;                ///< +1 if n·x increases through c, −1 if it decreases
  bool timed_out = false;           ///< true if the status is not ok because max_time ran out
                                    ///< (false: the integrator failed or the state is non-finite)
};

/// Poincaré map of an autonomous flow on the hyperplane n·x = c: the image of x is the
/// state at the next crossing in the chosen direction, integrating from t = 0 (`next`
/// gives absolute times for flows started elsewhere). Crossings are bracketed on each
/// accepted step, checking the sign of g = n·x − c at the step's ends and at
/// `interior_samples` interior points of the continuous extension, then located by
/// Brent's method (tapdyn::brent_root, GSL's) on that extension to `time_tolerance`, so
/// g = 0 holds at the image to round-off (≈ 1e-15·|x|). Starting on the section does not count as a crossing.
/// No crossing within `max_time`: the image is NaN (Status::non_finite).
/// With `SectionOptions::henon`, M. Hénon's trick (Physica D 5, 412, 1982) locates the crossing
/// instead, falling back to Brent where it does not apply (see henon_step). See also: StroboscopicMap.
template <vector_field F>
class PoincareMap {
 public:
  using State = state_t<F>;
  PoincareMap(F flow, const State& normal, double offset, SectionOptions options = {})
      : flow_(flow), normal_(normal), offset_(offset), options_(options) {
    validate(options_);
    if (!(normal_.norm() > 0.0) || !normal_.allFinite())
      throw InvalidArgument("PoincareMap normal must be finite and non-zero");
  }

  /// The next crossing after (x, t0).
  Crossing next(const State& x, double t0 = 0.0) const {
    Crossing c;
    // Local time τ = t − t0 (see detail::Shifted): the crossing is located to the
    // resolution of τ, and only its reported time t0 + τ is rounded to ulp(t).
    detail::Stepper<detail::Shifted<F>> s(detail::Shifted<F>{flow_, t0}, x, 0.0, options_.integrator);
    const auto g = [this](const State& y) { return normal_.dot(y) - offset_; };
    const double scale = std::max(1.0, std::abs(offset_)) * normal_.norm();
    double g_prev = g(x);
    // A start on the section (as after a previous crossing) takes its sign from the flow.
    bool have_prev = std::abs(g_prev) > 1e-9 * scale;
    const int n = options_.interior_samples + 1;
    bool failed = false;
    while (s.time() < options_.max_time) {
      if (!s.step()) {
        failed = true;
        break;
      }
      const double ta = s.previous_time(), tb = s.time();
      double t_prev = ta;
      for (int i = 1; i <= n; ++i) {
        const double ti = i == n ? tb : ta + (tb - ta) * i / n;
        const double gi = i == n ? g(s.state()) : g(s.state_at(ti));
        if (!have_prev) {
          if (std::abs(gi) > 1e-9 * scale) {
            have_prev = true;
            g_prev = gi;
            t_prev = ti;
          }
          continue;
        }
        const int dir = gi > 0.0 && g_prev <= 0.0 ? 1 : (gi < 0.0 && g_prev >= 0.0 ? -1 : 0);
        if (dir != 0 && wanted(dir)) {
          // Hénon's trick when asked and applicable (see henon_step), else Brent on the
          // continuous extension: τ_r and the state there.
          std::optional<std::pair<double, State>> hit;
          if (options_.henon) hit = henon_step(s.state_at(t_prev), t_prev, g_prev, t0, dir);
          if (!hit) {
            // The bracket's ends keep the signs already found there (no re-evaluation).
            const auto gt = [&](double t) { return t == t_prev ? g_prev : t == ti ? gi : g(s.state_at(t)); };
            // Relative to the bracket (a fraction of one step), so the residual |g| at the
            // image is ≈ |dg/dt|·time_tolerance·step, far below the integrator's own error.
            const double tol = options_.time_tolerance * (ti - t_prev);
            const double tr = tapdyn::brent_root(gt, t_prev, ti, tol, 0.0);
            hit.emplace(tr, s.state_at(tr));
          }
          if (hit->first > options_.max_time) {
            c.timed_out = true;
            c.status = Status::non_finite;
            c.state = State::Constant(std::numeric_limits<double>::quiet_NaN());
            return c;
          }
          c.state = hit->second;
          c.time = t0 + hit->first;
          c.direction = dir;
          c.status = c.state.allFinite() ? Status::ok : Status::non_finite;
          return c;
        }
        g_prev = gi;
        t_prev = ti;
      }
    }
    c.status = Status::non_finite;
    c.timed_out = !failed;
    c.state = State::Constant(std::numeric_limits<double>::quiet_NaN());
    return c;
  }

  /// Image on the section (NaN state if there is none within max_time).
  State operator()(const State& x) const {
    const Crossing c = next(x, 0.0);
    return c.state;
  }

  const F& flow() const { return flow_; }
  const State& normal() const { return normal_; }
  double offset() const { return offset_; }
  const SectionOptions& options() const { return options_; }

 private:
  /// M. Hénon, Physica D 5, 412 (1982): from (x_a, τ_a) at the bracket's start, with
  /// u = n·x − c = g_a there, integrate dx/du = f/(n·f), dτ/du = 1/(n·f) from u = g_a to 0
  /// (adaptive, same method and tolerances). Every Runge–Kutta stage keeps the linear
  /// invariant n·x − u, so the image lies on the plane to round-off by construction, and the
  /// last piece is integrated from the flow (x_a itself is on the continuous extension when
  /// τ_a is an interior sample). u is a coordinate only while n·f keeps the crossing's sign:
  /// if it does not at x_a (the orbit first moves away and turns back inside the bracket),
  /// if n·f vanishes or changes sign on the way, or if the integration fails, this returns
  /// nothing and the caller uses Brent's method on the same bracket.
  std::optional<std::pair<double, State>> henon_step(const State& xa, double tau_a, double ga, double t0,
                                                     int dir) const {
    constexpr int d = State::RowsAtCompileTime;
    const detail::Shifted<F> shifted{flow_, t0};
    State fa;
    shifted(xa, fa, tau_a);
    if (!(dir * normal_.dot(fa) > 0.0)) return std::nullopt;
    Eigen::VectorXd y(d + 1);
    y.template head<d>() = xa;
    y(d) = tau_a;
    bool turned = false;
    const auto sys = [&](const Eigen::VectorXd& z, Eigen::VectorXd& dz, double /*u*/) {
      const State x = z.template head<d>();
      State fx;
      shifted(x, fx, z(d));
      const double nf = normal_.dot(fx);
      if (!(dir * nf > 0.0)) turned = true;  // tangent or reversed: u is no longer a coordinate
      dz.resize(d + 1);
      dz.template head<d>() = fx / nf;
      dz(d) = 1.0 / nf;
    };
    try {
      detail::integrate_dynamic(sys, y, ga, 0.0, options_.integrator);
    } catch (const std::exception&) {  // odeint's step-size failure near a tangency
      return std::nullopt;
    }
    if (turned || !y.allFinite() || !(y(d) >= tau_a)) return std::nullopt;
    return std::make_pair(y(d), State(y.template head<d>()));
  }
  bool wanted(int dir) const {
    return options_.direction == Direction::both || (dir > 0) == (options_.direction == Direction::positive);
  }
  F flow_;
  State normal_;
  double offset_;
  SectionOptions options_;
};

/// Stroboscopic map of a periodically forced flow: x ↦ x(t_φ + T), T = f.period(),
/// t_φ = φ0·T/(2π), i.e. sampling once per forcing period at forcing phase φ0 (rad).
/// Because f is T-periodic in t, every iterate may restart at t_φ, so the map is
/// autonomous and models iterated_map. See also: PoincareMap.
template <vector_field F>
  requires periodically_forced<F>
class StroboscopicMap {
 public:
  using State = state_t<F>;
  explicit StroboscopicMap(F flow, double phase = 0.0, IntegratorOptions options = {})
      : flow_(flow), phase_(phase), options_(options) {
    validate(options_);
    if (!std::isfinite(phase)) throw InvalidArgument("StroboscopicMap phase must be finite");
  }
  State operator()(const State& x) const {
    const double t_period = flow_.period();
    const double t0 = phase_ / (2.0 * std::numbers::pi) * t_period;
    State y = x;
    detail::integrate_to(flow_, y, t0, t0 + t_period, options_);
    return y;
  }
  const F& flow() const { return flow_; }

 private:
  F flow_;
  double phase_;
  IntegratorOptions options_;
};

}  // namespace tapdyn::flows
