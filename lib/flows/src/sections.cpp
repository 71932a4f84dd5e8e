// SPDX-License-Identifier: MIT
// Section runs of a catalogue flow: the request's check, the run (plane or strobe) and its table.
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/flows/catalogue.hpp"

namespace tapdyn::flows {

void validate(const SectionRequest& r, const AnyFlow& f) {
  const SystemInfo& e = info(f);
  if (r.plane.has_value() == r.strobe_phase.has_value())
    throw InvalidArgument("give exactly one of --plane EXPR and --strobe PHASE");
  if (r.plane) {
    if (r.plane->normal.size() != dimension(f))
      throw InvalidArgument("plane normal has " + std::to_string(r.plane->normal.size()) + " components; " + e.name +
                            " has " + std::to_string(dimension(f)) + " variables");
    if (!(r.plane->normal.norm() > 0.0) || !r.plane->normal.allFinite() || !std::isfinite(r.plane->offset))
      throw InvalidArgument("plane normal must be finite and non-zero");
  }
  if (r.strobe_phase) {
    if (!(*r.strobe_phase >= 0.0 && *r.strobe_phase < 2.0 * std::numbers::pi))
      throw InvalidArgument("--strobe = " + format_double(*r.strobe_phase) + "; must be a forcing phase in [0, 2 pi) (rad)");
    (void)forcing_period(f);
  }
  if (r.strobe_phase && r.options.henon)
    throw InvalidArgument("--henon locates crossings of a --plane section; a --strobe section samples at fixed times");
  if (r.crossings < 1) throw InvalidArgument("--crossings = " + std::to_string(r.crossings) + "; must be >= 1");
  if (r.transient < 0) throw InvalidArgument("--transient = " + std::to_string(r.transient) + "; must be >= 0");
  if (!(r.time_limit > 0.0) || !std::isfinite(r.time_limit))
    throw InvalidArgument("--time = " + format_double(r.time_limit) + "; must be finite and > 0");
  // Work bound: a step cap so small that --time needs more than 1e12 steps never finishes
  // (--max-dt 1e-320 ran forever in denormal steps; issue 14).
  constexpr double max_steps = 1e12;
  const double cap = r.options.integrator.max_dt;
  if (cap > 0.0 && r.time_limit / cap > max_steps)
    throw InvalidArgument("--max-dt = " + format_double(cap) + " with --time = " + format_double(r.time_limit) +
                          " needs more than 1e12 steps; must be >= " + format_double(r.time_limit / max_steps) +
                          " (or 0: no cap)");
  SectionOptions o = r.options;
  o.max_time = 1.0;
  validate(o);
}

namespace {

/// Beyond this max |x_i| an orbit counts as escaped (state units): far outside every
/// catalogue flow's attractor, and far below overflow.
constexpr double escape_radius = 1e8;

template <class F>
SectionRun section_of(const F& f, const Eigen::VectorXd& ic, const SectionRequest& r) {
  using State = state_t<F>;
  SectionRun run;
  State x = ic;
  double t = r.t0;
  const double t_end = r.t0 + r.time_limit;
  const long long wanted = r.transient + r.crossings;
  Progress progress("crossings", wanted);
  const auto record = [&](Crossing c) {
    ++run.found;
    progress.advance();
    if (run.found > r.transient) run.points.push_back(std::move(c));
  };
  try {
    if (r.plane) {
      const State n = r.plane->normal;
      while (run.found < wanted) {
        SectionOptions o = r.options;
        o.max_time = t_end - t;
        if (!(o.max_time > 0.0)) {
          run.status = Status::not_converged;
          break;
        }
        const PoincareMap<F> pm(f, n, r.plane->offset, o);
        Crossing c = pm.next(x, t);
        if (c.status != Status::ok) {
          run.status = c.timed_out ? Status::not_converged : Status::non_finite;
          if (!c.timed_out)
            run.message = "integration failed (step underflow or non-finite state) " +
                          (run.found == 0 ? "before the first crossing" : "after the crossing at t = " + format_double(t));
          break;
        }
        x = c.state;
        t = c.time;
        record(std::move(c));
      }
    } else {
      if constexpr (periodically_forced<F>) {
        const double period = f.period();
        double phase = std::fmod(*r.strobe_phase, 2.0 * std::numbers::pi);
        if (phase < 0) phase += 2.0 * std::numbers::pi;
        const double t_phi = phase / (2.0 * std::numbers::pi) * period;
        // First sample time strictly after t0: t_phi + k T.
        long long k = static_cast<long long>(std::floor((r.t0 - t_phi) / period)) + 1;
        detail::Stepper<F> st(f, x, t, r.options.integrator);
        while (run.found < wanted) {
          const double tk = t_phi + static_cast<double>(k) * period;
          if (tk > t_end) {
            run.status = Status::not_converged;
            break;
          }
          bool bad = false;
          while (st.time() < tk) {
            if (!st.step()) {
              bad = true;
              break;
            }
            if (st.state().cwiseAbs().maxCoeff() > escape_radius) {
              run.status = Status::escaped;
              run.message = "orbit escaped (max |x_i| > " + format_double(escape_radius) + ") at t = " + format_double(st.time());
              bad = true;
              break;
            }
          }
          if (bad) {
            if (run.status != Status::escaped) {
              run.status = Status::non_finite;
              run.message = "integration failed (step underflow or non-finite state) at t = " + format_double(st.time());
            }
            break;
          }
          x = st.state_at(tk);
          t = tk;
          Crossing c;
          c.status = Status::ok;
          c.state = x;
          c.time = tk;
          c.direction = 1;
          record(std::move(c));
          ++k;
        }
      }
    }
  } catch (const InvalidArgument&) {
    throw;
  } catch (const std::exception& e) {
    run.status = Status::non_finite;
    run.message = std::string("integrator failed after t = ") + format_double(t) + ": " + e.what();
  }
  if (run.found >= wanted) run.status = Status::ok;
  if (run.status == Status::not_converged)
    run.message = "found " + std::to_string(run.points.size()) + " of " + std::to_string(r.crossings) +
                  " crossings within the time limit (" + std::to_string(run.found) +
                  " in all, transient included); the orbit may not reach the section";
  return run;
}

}  // namespace

SectionRun run_section(const AnyFlow& f, const Eigen::VectorXd& ic, const SectionRequest& r) {
  validate(r, f);
  info(f).check_ic(std::span(ic.data(), static_cast<std::size_t>(ic.size())));
  return std::visit([&](const auto& ff) { return section_of(ff, ic, r); }, f);
}

void describe(const SectionRequest& r, const SystemInfo& e, Provenance& p) {
  if (r.plane) {
    std::string s;
    for (Eigen::Index i = 0; i < r.plane->normal.size(); ++i) {
      if (r.plane->normal(i) == 0.0) continue;
      s += (s.empty() ? "" : " + ") + format_double(r.plane->normal(i)) + "*" + e.variables[static_cast<std::size_t>(i)];
    }
    p.add("plane", s + " = " + format_double(r.plane->offset));
    p.add("direction", std::string(to_string(r.options.direction)));
  } else {
    p.add("strobe_phase", *r.strobe_phase);
  }
  p.add("crossings", r.crossings);
  p.add("transient_crossings", r.transient);
  p.add("time_limit", r.time_limit);
  p.add("stepper", std::string(to_string(r.options.integrator.method)));
  p.add("rtol", r.options.integrator.rtol);
  p.add("atol", r.options.integrator.atol);
  p.add("initial_dt", r.options.integrator.initial_dt);
  p.add("max_dt", r.options.integrator.max_dt);
  p.add("interior_samples", static_cast<long long>(r.options.interior_samples));
  if (r.plane) p.add("locator", std::string(r.options.henon ? "Henon's trick" : "Brent on the interpolant"));
}

void append_crossing(std::string& row, const Crossing& c) {
  append_double(row, c.time);
  row += c.direction > 0 ? " 1" : " -1";
  for (Eigen::Index i = 0; i < c.state.size(); ++i) {
    row += ' ';
    append_double(row, c.state(i));
  }
  row += '\n';
}

void write_section_table(const std::vector<SectionRun>& runs, const std::vector<std::vector<double>>& ics,
                         const SystemInfo& e, Provenance prov, AtomicFile& out) {
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::string ic;
    for (double v : ics[k]) ic += (ic.empty() ? "" : ",") + format_double(v);
    prov.add("orbit " + std::to_string(k), "ic = " + ic + ", status = " + std::string(tapdyn::to_string(runs[k].status)) +
                                               ", crossings = " + std::to_string(runs[k].points.size()) +
                                               (runs[k].message.empty() ? "" : ", " + runs[k].message));
  }
  std::vector<std::string> cols{"t", "direction"};
  for (const auto& v : e.variables) cols.push_back(v);
  std::string text = table_header(prov, cols);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (k > 0) text += "\n\n";
    for (const auto& c : runs[k].points) append_crossing(text, c);
  }
  out.write(text);
}

}  // namespace tapdyn::flows
