// SPDX-License-Identifier: MIT
// A Hamiltonian run by name: settings from flags and a case file, checked, the system built,
// the scheme taken from the registry (schemes.cpp), the trajectory integrated.
#include "tapdyn/hamiltonian/run.hpp"

#include <cmath>
#include <variant>

#include "system_kind.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/hamiltonian/case.hpp"
#include "tapdyn/hamiltonian/configurations.hpp"

namespace tapdyn::hamiltonian {

std::optional<std::string> setting_error(std::string_view key, const RunConfig& c) {
  const auto bad = [](bool ok, const char* allowed) { return ok ? std::nullopt : std::optional<std::string>(allowed); };
  if (key == "system")
  {
    bool known = c.system.empty();
    for (std::size_t i = 0; i < std::variant_size_v<System>; ++i) known = known || c.system == system_name(i);
    return bad(known, "must be vortices, magnets or bec");
  }
  if (key == "dt") return bad(std::isfinite(c.integrate.dt) && c.integrate.dt != 0.0, "must be finite and non-zero");
  if (key == "steps") return bad(c.integrate.steps >= 1, "must be >= 1");
  if (key == "record_every") return bad(c.integrate.record_every >= 1, "must be >= 1");
  if (key == "seed") return bad(c.seed >= 0, "must be >= 0");
  if (key == "omega0") return bad(std::isfinite(c.omega0), "must be finite");
  // The BEC Hamiltonian and its image vortices use R² (images at R²/z̄): R² must be finite,
  // R < DBL_MAX^(1/2) = 1.3e154, bound 1e150; R = 1e308 gave nan and inf rows.
  if (key == "radius")
    return bad(std::isfinite(c.radius) && c.radius > 0.0 && c.radius <= 1e150, "must be finite, > 0 and <= 1e150 (R^2 finite)");
  if (key == "trap") return bad(std::isfinite(c.trap) && c.trap >= 0.0, "must be finite and >= 0");
  if (key == "space_dimension") return bad(c.space_dimension >= 1 && c.space_dimension <= 3, "must be 1, 2 or 3");
  return std::nullopt;  // scheme and config: checked against the system by resolve()
}

namespace {

template <class T>
std::string shown(const T& v) {
  if constexpr (std::is_same_v<T, std::string>) return "'" + v + "'";
  else if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
  else if constexpr (std::is_same_v<T, double>) return format_double(v);
  else return std::to_string(v);
}

std::string flag(std::string_view key) {
  std::string f = "--";
  for (char ch : key) f += ch == '_' ? '-' : ch;
  return f;
}

// The checks of every setting given as a flag, naming the flag (case keys were checked by the reader).
void check_given(const RunConfig& c) {
  RunConfig copy = c;
  const auto check = [&](std::string_view key, const auto& value) {
    // system: resolve() names the known ones ("unknown system 'fluid'; known: ...").
    if (key == "system" || !c.given.contains(std::string(key))) return;
    if (auto bad = setting_error(key, c)) throw InvalidArgument(flag(key) + " = " + shown(value) + "; " + *bad);
  };
  visit_fields(copy, [&](std::string_view key, auto& ref, const char*) { check(key, ref); });
  check("record_every", c.integrate.record_every);
  check("seed", c.seed);
}

struct Built {
  System system;
  Eigen::VectorXd z0;
};

Built build(const RunConfig& c) {
  CaseFile cf;
  if (!c.case_file.empty()) cf = read_case_file(c.case_file);
  Configuration conf;
  const std::size_t kind = system_index(c.system);
  const bool magnets = kind == detail::index_of<PointMagnets>();
  const int d = magnets ? c.space_dimension : 2;
  if (!c.config.empty()) {
    if (magnets && c.config.rfind("line:", 0) == 0) {
      const long long n = parse_integer(c.config.substr(5), "--config line:N");
      if (n < 1 || n > 1000000) throw InvalidArgument("--config " + c.config + ": N must be in 1..1000000");
      if (c.space_dimension != 1) throw InvalidArgument("--config line:N needs --space-dimension 1");
      conf.gamma.assign(static_cast<std::size_t>(n), 1.0);
      conf.z = Eigen::VectorXd::LinSpaced(n, -0.5 * static_cast<double>(n - 1), 0.5 * static_cast<double>(n - 1));
    } else {
      if (magnets && c.space_dimension != 2)
        throw InvalidArgument("--config " + c.config + " for magnets needs --space-dimension 2 (or use line:N)");
      conf = builtin_configuration(c.config, static_cast<std::uint64_t>(c.seed));
      if (kind == detail::index_of<BecVortices>()) conf.z *= 0.5 * c.radius;  // keep the vortices well inside R
    }
  } else {
    if (cf.gamma.empty()) throw InvalidArgument("no initial data: give --config or a case file with gamma, x, y");
    const std::size_t n = cf.gamma.size();
    conf.gamma = cf.gamma;
    const std::size_t need = n * static_cast<std::size_t>(magnets ? d : 1);
    if (cf.x.size() != need)
      throw InvalidArgument("case file '" + c.case_file + "': x has " + std::to_string(cf.x.size()) + " values; need " +
                            std::to_string(need));
    if (magnets) {
      if (!cf.y.empty() && cf.y.size() != need)
        throw InvalidArgument("case file '" + c.case_file + "': y (velocities) has " + std::to_string(cf.y.size()) +
                              " values; need " + std::to_string(need) + " or none");
      conf.z = Eigen::Map<const Eigen::VectorXd>(cf.x.data(), static_cast<Eigen::Index>(need));
    } else {
      if (cf.y.size() != n)
        throw InvalidArgument("case file '" + c.case_file + "': y has " + std::to_string(cf.y.size()) +
                              " values; need " + std::to_string(n));
      conf.z.resize(static_cast<Eigen::Index>(2 * n));
      for (std::size_t k = 0; k < n; ++k) {
        conf.z(static_cast<Eigen::Index>(2 * k)) = cf.x[k];
        conf.z(static_cast<Eigen::Index>(2 * k + 1)) = cf.y[k];
      }
    }
  }
  Built b;
  if (magnets) {
    PointMagnets m{conf.gamma, c.space_dimension, c.trap};
    validate(m);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(m.dimension());
    if (conf.z.size() != m.n_positions())
      throw InvalidArgument("initial positions have " + std::to_string(conf.z.size()) + " values; the magnets need " +
                            std::to_string(m.n_positions()));
    z.head(m.n_positions()) = conf.z;
    if (c.config.empty() && !cf.y.empty())
      z.tail(m.n_positions()) = Eigen::Map<const Eigen::VectorXd>(cf.y.data(), m.n_positions());
    b.system = m;
    b.z0 = z;
  } else if (kind == detail::index_of<BecVortices>()) {
    BecVortices s{{conf.gamma, c.kirchhoff_units}, c.omega0, c.radius};
    validate(s);
    b.system = s;
    b.z0 = conf.z;
  } else {
    PointVortices s{conf.gamma, c.kirchhoff_units};
    validate(s);
    b.system = s;
    b.z0 = conf.z;
  }
  return b;
}

std::vector<std::string> state_columns(const System& s, int n) {
  std::vector<std::string> v;
  if (detail::is_magnets(s)) {
    const int d = detail::space_dimension(s);
    const char* ax[] = {"x", "y", "z"};
    for (const char* kind : {"", "v"})
      for (int k = 1; k <= n; ++k)
        for (int a = 0; a < d; ++a)
          v.push_back(std::string(kind) + ax[a] + std::to_string(k));
  } else {
    for (int k = 1; k <= n; ++k) {
      v.push_back("x" + std::to_string(k));
      v.push_back("y" + std::to_string(k));
    }
  }
  return v;
}

}  // namespace

RunConfig resolve(const RunConfig& in) {
  check_given(in);
  RunConfig c = in;
  if (!c.case_file.empty()) {
    CaseFile cf = read_case_file(c.case_file);
    // Each key the file sets fills the setting unless its flag was given (issue 12: the merge
    // used to compare with the default, so `--omega0 1` lost to the file's omega0).
    visit_fields(c, [&](std::string_view key, auto& ref, const char*) {
      if (c.given.contains(std::string(key)) || !cf.keys.contains(std::string(key))) return;
      visit_fields(cf.settings, [&](std::string_view k2, auto& from, const char*) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(from)>, std::remove_cvref_t<decltype(ref)>>)
          if (k2 == key) ref = from;
      });
    });
  }
  if (c.system.empty()) c.system = "vortices";
  const std::size_t kind = system_index(c.system);
  if (c.scheme.empty()) c.scheme = scheme_names(c.system).front();
  find_scheme(c.scheme, c.system);  // throws naming the schemes the system accepts
  if (kind == detail::index_of<PointMagnets>()) validate(PointMagnets{{1.0}, c.space_dimension, c.trap});
  if (kind == detail::index_of<BecVortices>()) validate(BecVortices{{{1.0}, false}, c.omega0, c.radius});
  if (c.config.empty() && c.case_file.empty()) c.config = kind == detail::index_of<PointMagnets>() ? "line:3" : "ngon:3";
  validate(c.integrate);
  // Every remaining check of the data, before any output is opened.
  const Built b = build(c);
  std::visit(
      [&](const auto& s) {
        if (auto bad = singularity(s, b.z0)) throw InvalidArgument("initial state: " + *bad);
      },
      b.system);
  return c;
}

RunOutput run(const RunConfig& c) {
  Built b = build(c);
  const Scheme& scheme = find_scheme(c.scheme, c.system);
  RunOutput out;
  out.config = c;
  std::visit(
      [&](const auto& s) {
        AnyStepper stepper = scheme.make();
        out.result = integrate(s, stepper, b.z0, c.integrate);
        out.conserved = conserved(s);
        using S = std::remove_cvref_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BecVortices>) out.gamma = s.vortices.gamma;
        else out.gamma = s.gamma;
      },
      b.system);
  out.order = scheme.order;
  out.symplectic = scheme.symplectic;
  out.state_columns = state_columns(b.system, static_cast<int>(out.gamma.size()));
  out.references.push_back(scheme.reference);
  if (detail::is_magnets(b.system)) out.references.emplace_back("point magnets: D. Blackmore et al. (paper ref. 40), eq. 11");
  else out.references.emplace_back("point vortices: H. Aref, Phys. Fluids 22, 393 (1979)");
  if (std::holds_alternative<BecVortices>(b.system))
    out.references.emplace_back("BEC precession: A. L. Fetter, A. A. Svidzinsky, J. Phys. Condens. Matter 13, R135 (2001)");
  out.system = std::move(b.system);
  return out;
}

}  // namespace tapdyn::hamiltonian
