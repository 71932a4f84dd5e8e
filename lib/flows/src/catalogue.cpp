// SPDX-License-Identifier: MIT
// The flow catalogue: registration of the built-in flows, find/make by name, a flow's
// parameters, forcing period and divergence, and its Lyapunov spectrum by name.
#include "tapdyn/flows/catalogue.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <numbers>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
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
    (void)entry.bound_value(*p, a);
  }
  std::visit([&](auto& ff) {
    std::decay_t<decltype(ff)>::visit_parameters(ff, [&](const ParameterSpec& spec, double& field) {
      for (const auto& a : sets)
        if (a.name == spec.name) field = entry.bound_value(*entry.find_parameter(a.name), a);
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

}  // namespace tapdyn::flows
