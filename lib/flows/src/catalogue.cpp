// SPDX-License-Identifier: MIT
#include "tapdyn/flows/catalogue.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/core/progress.hpp"
#include "tapdyn/core/runtime_system.hpp"

namespace tapdyn::flows {

namespace {

template <class F>
inline constexpr bool is_runtime = false;
template <int D>
inline constexpr bool is_runtime<RuntimeFlow<D>> = true;
// The built-in alternatives come first, then the run-time ones: keep builtin_flow_count in step.
static_assert(!is_runtime<std::variant_alternative_t<builtin_flow_count - 1, AnyFlow>> &&
              is_runtime<std::variant_alternative_t<builtin_flow_count, AnyFlow>>);

/// The run-time flow called `name`, or nullptr.
const SystemInfo* runtime_flow(std::string_view name) {
  const SystemInfo* e = SystemRegistry::instance().lookup(name);
  return e != nullptr && e->kind == SystemKind::flow && runtime_system(*e) != nullptr ? e : nullptr;
}

const std::vector<const SystemInfo*>& storage() {
  static const std::vector<const SystemInfo*> e = register_alternatives<AnyFlow, builtin_flow_count>();
  return e;
}

// Registered when the module is loaded (see maps/src/catalogue.cpp).
[[maybe_unused]] const bool registered = !storage().empty();

template <std::size_t I = 0>
AnyFlow default_by_index(std::size_t i) {
  if constexpr (I < builtin_flow_count) {
    if (i == I) return AnyFlow(std::in_place_index<I>);
    return default_by_index<I + 1>(i);
  } else {
    return AnyFlow{};
  }
}

std::string known_names() {
  std::string s;
  for (const SystemInfo* e : storage()) s += (s.empty() ? "" : ", ") + e->name;
  return s;
}

std::string variable_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::span<const SystemInfo* const> flow_catalogue() { return storage(); }

bool is_flow(std::string_view name) {
  for (const SystemInfo* e : storage())
    if (e->name == name) return true;
  return runtime_flow(name) != nullptr;
}

const SystemInfo& find_flow(std::string_view name) {
  std::vector<std::string> names;
  for (const SystemInfo* e : storage()) {
    if (e->name == name) return *e;
    names.push_back(e->name);
  }
  if (const SystemInfo* e = runtime_flow(name)) return *e;
  const std::string near = nearest_name(name, names);
  throw InvalidArgument("unknown flow '" + std::string(name) + "'" +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; known: " + known_names());
}

const SystemInfo& info(const AnyFlow& f) {
  return std::visit([&](const auto& ff) -> const SystemInfo& {
    if constexpr (is_runtime<std::decay_t<decltype(ff)>>) return ff.info();
    else return *storage()[f.index()];
  }, f);
}

AnyFlow make_flow(std::string_view name, std::span<const Assignment> sets) {
  const SystemInfo& entry = find_flow(name);
  AnyFlow f;
  if (const auto sys = runtime_system(entry)) {
    switch (sys->dimension()) {
      case 2: f = RuntimeFlow<2>(sys, &entry); break;
      case 3: f = RuntimeFlow<3>(sys, &entry); break;
      case 4: f = RuntimeFlow<4>(sys, &entry); break;
      default:
        throw InvalidArgument("system " + entry.name + " (" + entry.origin + ") has " + std::to_string(sys->dimension()) +
                              " variables; the command-line tools take run-time flows of 2 to 4 variables");
    }
  } else {
    std::size_t index = 0;
    while (storage()[index] != &entry) ++index;
    f = default_by_index(index);
  }
  for (const auto& a : sets) {
    const ParameterInfo* p = entry.find_parameter(a.name);
    if (p == nullptr)
      throw InvalidArgument("unknown parameter '" + a.name + "' of system " + entry.name +
                            "; known: " + (entry.parameters.empty() ? "none" : entry.parameter_names()));
    entry.check_value(*p, a.value);
  }
  std::visit([&](auto& ff) {
    std::decay_t<decltype(ff)>::visit_parameters(ff, [&](const ParameterSpec& spec, double& field) {
      for (const auto& a : sets)
        if (a.name == spec.name) field = a.value;
    });
  }, f);
  return f;
}

std::vector<Assignment> parameters(const AnyFlow& f) {
  AnyFlow copy = f;
  std::vector<Assignment> out;
  std::visit([&](auto& ff) {
    std::decay_t<decltype(ff)>::visit_parameters(ff, [&](const ParameterSpec& spec, double& field) {
      out.push_back({spec.name, field});
    });
  }, copy);
  return out;
}

int dimension(const AnyFlow& f) {
  return std::visit([](const auto& ff) { return static_cast<int>(std::decay_t<decltype(ff)>::State::RowsAtCompileTime); }, f);
}

double forcing_period(const AnyFlow& f) {
  return std::visit([](const auto& ff) -> double {
    if constexpr (periodically_forced<std::decay_t<decltype(ff)>>) {
      using F = std::decay_t<decltype(ff)>;
      const double period = ff.period();  // run-time flows: NaN if autonomous
      if constexpr (is_runtime<F>)
        if (!std::isfinite(period))
          throw InvalidArgument("--strobe needs a periodically forced flow; " + ff.info().name + " is autonomous; use --plane");
      return period;
    } else {
      throw InvalidArgument("--strobe needs a periodically forced flow (duffing, pendulum); use --plane");
    }
  }, f);
}

double divergence(const AnyFlow& f, const Eigen::VectorXd& x, double t) {
  return std::visit([&](const auto& ff) {
    using F = std::decay_t<decltype(ff)>;
    const typename F::State s = x;
    return flow_jacobian(ff, s, t).trace();
  }, f);
}

Plane parse_plane(std::string_view text, const std::vector<std::string>& variables) {
  const std::string whole(text);
  const auto fail = [&](const std::string& what) {
    throw InvalidArgument("--plane '" + whole + "': " + what +
                          "; expected a linear equation in " + variable_list(variables) + ", e.g. '" +
                          variables.back() + "=1' or '2*" + variables.front() + "-" + variables.back() + "=0'");
  };
  const auto eq = whole.find('=');
  if (eq == std::string::npos) fail("no '='");
  if (whole.find('=', eq + 1) != std::string::npos) fail("more than one '='");
  Plane p;
  p.normal = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(variables.size()));
  double constant = 0.0;  // Σ constants moved to the left: n·x + constant = 0
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? whole.substr(0, eq) : whole.substr(eq + 1);
    const double side_sign = side == 0 ? 1.0 : -1.0;
    std::size_t i = 0;
    int terms = 0;
    const auto skip = [&] {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    };
    skip();
    while (i < s.size()) {
      double sign = 1.0;
      bool had_sign = false;
      while (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        if (s[i] == '-') sign = -sign;
        had_sign = true;
        ++i;
        skip();
      }
      if (terms > 0 && !had_sign) {
        const unsigned char ch = static_cast<unsigned char>(s[i]);
        fail(std::isalnum(ch) || ch == '.' || ch == '_' ? "terms must be joined by + or -"
                                                        : "unexpected '" + s.substr(i, 1) + "'");
      }
      if (i >= s.size()) fail("missing term after a sign");
      double coef = 1.0;
      bool has_number = false;
      if (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.') {
        const char* begin = s.c_str() + i;
        char* end = nullptr;
        coef = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(coef)) fail("bad number at '" + s.substr(i) + "'");
        i += static_cast<std::size_t>(end - begin);
        has_number = true;
        skip();
        if (i < s.size() && s[i] == '*') {
          ++i;
          skip();
          if (i >= s.size() || !(std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_'))
            fail("a variable name must follow '*'");
        }
      }
      if (i < s.size() && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_')) {
        std::size_t j = i;
        while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
        const std::string name = s.substr(i, j - i);
        std::size_t k = 0;
        while (k < variables.size() && variables[k] != name) ++k;
        if (k == variables.size()) fail("unknown variable '" + name + "'");
        p.normal(static_cast<Eigen::Index>(k)) += side_sign * sign * coef;
        i = j;
      } else if (has_number) {
        constant += side_sign * sign * coef;
      } else {
        fail("unexpected '" + s.substr(i, 1) + "'");
      }
      ++terms;
      skip();
    }
    if (terms == 0) fail(side == 0 ? "empty left side" : "empty right side");
  }
  if (!(p.normal.norm() > 0.0)) fail("the normal (coefficients of the variables) is zero");
  p.offset = 0.0 - constant;  // not -constant: no "-0" for a zero offset
  return p;
}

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

FlowLyapunovResult lyapunov(const AnyFlow& f, const Eigen::VectorXd& ic, const FlowLyapunovOptions& o) {
  info(f).check_ic(std::span(ic.data(), static_cast<std::size_t>(ic.size())));
  return std::visit([&](const auto& ff) {
    using F = std::decay_t<decltype(ff)>;
    validate(o, dimension_v<F>);
    try {
      return flow_lyapunov_spectrum(ff, state_t<F>(ic), o);
    } catch (const InvalidArgument&) {
      throw;
    } catch (const std::exception& e) {
      FlowLyapunovResult r;
      r.status = Status::non_finite;
      r.message = std::string("integrator failed: ") + e.what();
      return r;
    }
  }, f);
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
