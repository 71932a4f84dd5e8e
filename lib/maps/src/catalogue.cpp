// SPDX-License-Identifier: MIT
#include "tapdyn/maps/catalogue.hpp"

#include <cmath>
#include <numbers>
#include <type_traits>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::maps {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double pi = std::numbers::pi;

ParameterInfo param(std::string name, double def, double lo, double hi, bool lo_open, bool hi_open,
                    std::string units, std::string help) {
  return ParameterInfo{std::move(name), def, lo, hi, lo_open, hi_open, std::move(units), std::move(help)};
}

/// Pointers to the fields of each map, in the order of its MapInfo::parameters.
std::vector<double*> fields(ComMap& m) { return {&m.rho, &m.gamma, &m.period}; }
std::vector<double*> fields(HolmesMap& m) { return {&m.alpha, &m.gamma}; }
std::vector<double*> fields(BouncingBallMap& m) { return {&m.big_gamma, &m.e}; }
std::vector<double*> fields(StandardMap& m) { return {&m.k}; }
std::vector<double*> fields(LogisticMap& m) { return {&m.r}; }
std::vector<double*> fields(HenonMap& m) { return {&m.a, &m.b}; }
std::vector<double*> fields(LoziMap& m) { return {&m.a, &m.b}; }
std::vector<double*> fields(IkedaMap& m) { return {&m.u, &m.a, &m.kappa, &m.eta}; }
std::vector<double*> fields(DelayedLogisticMap& m) { return {&m.r}; }
std::vector<double*> fields(TappedBallMap& m) { return {&m.a, &m.tau, &m.period, &m.e, &m.g}; }
std::vector<double*> fields(TappedBallTwoRestitutionMap& m) {
  return {&m.a, &m.tau, &m.period, &m.e, &m.e_launch, &m.g};
}

std::vector<MapInfo> build_catalogue() {
  std::vector<MapInfo> c;
  const TapPhysical tp{};
  const ComMap cm{};
  c.push_back(MapInfo{
      "com-map",
      "centre of mass of a periodically tapped column: th' = (th + v) mod P, v' = rho v + gamma W(th'), "
      "W(s) = cos s on [0, pi], 0 on (pi, P)",
      "Blackmore, Rosato, Tricoche, Urban, Zou, Physica D 273-274, 14 (2014)",
      {"theta", "v"},
      {param("rho", cm.rho, 0, 1, true, false, "1", "restitution rho = e"),
       param("gamma", cm.gamma, 0, inf, false, false, "1",
             "forcing gamma = 2 omega^2 a (1 + rho) / g*, g* = g/N"),
       param("P", cm.period, 0, inf, true, false, "rad", "tap period in phase units, P = omega T")},
      {param("e", tp.e, 0, 1, true, false, "1", "restitution coefficient (sets rho)"),
       param("a", tp.a, 0, inf, false, false, "m", "tap amplitude"),
       param("omega", tp.omega, 0, inf, true, false, "rad/s", "tap angular frequency (half sine lasts pi/omega)"),
       param("T", tp.tap_period, 0, inf, true, false, "s", "tap period (1/f)"),
       param("N", tp.n_particles, 1, inf, false, false, "1", "number of particles in the column"),
       param("g", tp.g, 0, inf, true, false, "m/s^2", "gravitational acceleration")},
      {1.0, 0.5},
      {0.0, 0.0},
      {2 * pi, 10.0},
      true,
      1});
  c.push_back(MapInfo{
      "holmes",
      "Holmes' bouncing-ball map (high-bounce limit): phi' = phi + v, v' = alpha v - gamma cos(phi + v)",
      "P. J. Holmes, J. Sound Vib. 84, 173 (1982)",
      {"phi", "v"},
      {param("alpha", 0.8, 0, 1, true, false, "1", "dissipation (restitution), det J = alpha"),
       param("gamma", 3.0, 0, inf, false, false, "1", "forcing amplitude")},
      {},
      {1.0, 6.0},
      {0.0, 0.0},
      {2 * pi, 12.0},
      true,
      1});
  c.push_back(MapInfo{
      "bouncing-ball",
      "exact impact map of a ball on a table s = A sin(omega t); phase phi = omega t, velocity in g/omega",
      "Holmes, J. Sound Vib. 84, 173 (1982); Luck & Mehta, Phys. Rev. E 48, 3988 (1993)",
      {"phi", "v"},
      {param("Gamma", 1.3, 0, inf, true, false, "1", "normalised table acceleration A omega^2 / g"),
       param("e", 0.5, 0, 1, true, false, "1", "restitution coefficient")},
      {},
      {0.6, 3.2},
      {0.0, 2.0},
      {2 * pi, 6.0},
      false,
      1});
  c.push_back(MapInfo{
      "standard",
      "Chirikov standard map on the torus: p' = p + K sin th, th' = th + p' (both mod 2 pi)",
      "B. V. Chirikov, Phys. Rep. 52, 263 (1979)",
      {"theta", "p"},
      {param("k", StandardMap{}.k, -inf, inf, false, false, "1", "kick strength K (default: Greene's K_c)")},
      {},
      {1.0, 0.5},
      {0.0, -pi},
      {2 * pi, pi},
      true,
      1});
  c.push_back(MapInfo{
      "logistic",
      "logistic map x' = r x (1 - x)",
      "R. M. May, Nature 261, 459 (1976)",
      {"x"},
      {param("r", 4.0, 0, 4, false, false, "1", "growth rate (orbits of [0,1] stay there for 0 <= r <= 4)")},
      {},
      {0.3},
      {0.0},
      {1.0},
      false,
      0});
  c.push_back(MapInfo{
      "henon",
      "Henon map x' = 1 - a x^2 + y, y' = b x",
      "M. Henon, Commun. Math. Phys. 50, 69 (1976)",
      {"x", "y"},
      {param("a", 1.4, -inf, inf, false, false, "1", "nonlinearity"),
       param("b", 0.3, -inf, inf, false, false, "1", "contraction, det J = -b")},
      {},
      {0.1, 0.1},
      {-0.5, -0.2},
      {0.5, 0.2},
      true,
      0});
  c.push_back(MapInfo{
      "lozi",
      "Lozi map x' = 1 - a |x| + y, y' = b x",
      "R. Lozi, J. Phys. Colloques 39, C5-9 (1978)",
      {"x", "y"},
      {param("a", 1.7, -inf, inf, false, false, "1", "slope"),
       param("b", 0.5, -inf, inf, false, false, "1", "contraction, det J = -b")},
      {},
      {0.1, 0.1},
      {-0.5, -0.2},
      {0.5, 0.2},
      true,
      0});
  c.push_back(MapInfo{
      "ikeda",
      "Ikeda map z' = a + u z exp(i (kappa - eta / (1 + |z|^2))), z = x + i y",
      "K. Ikeda, Opt. Commun. 30, 257 (1979)",
      {"x", "y"},
      {param("u", 0.9, 0, 1, true, false, "1", "dissipation, det J = u^2"),
       param("a", 1.0, -inf, inf, false, false, "1", "input field amplitude"),
       param("kappa", 0.4, -inf, inf, false, false, "rad", "cavity phase offset"),
       param("eta", 6.0, -inf, inf, false, false, "rad", "nonlinear phase strength")},
      {},
      {0.1, 0.1},
      {-1.0, -1.0},
      {1.0, 1.0},
      true,
      0});
  c.push_back(MapInfo{
      "delayed-logistic",
      "delayed logistic map x' = y, y' = r y (1 - x); Neimark-Sacker of the fixed point at r = 2",
      "Aronson, Chory, Hall, McGehee, Commun. Math. Phys. 83, 303 (1982)",
      {"x", "y"},
      {param("r", 1.9, -inf, inf, false, false, "1", "growth rate")},
      {},
      {0.4, 0.4},
      {0.1, 0.1},
      {0.9, 0.9},
      false,
      0});
  // Tapped balls: physical parameters in the DEM's units (cm, s), the unit in every name, so that a
  // value meant for the com-map's SI parameters (a in m) cannot pass as one of these silently.
  auto tap_parameters = [](bool two) {
    std::vector<ParameterInfo> v{
        param("a_cm", 0.2, 0, inf, true, false, "cm", "tap amplitude a (half sine a sin(pi s/tau))"),
        param("tau_s", 0.05, 0, inf, true, false, "s", "tap duration tau"),
        param("T_s", 0.1, 0, inf, true, false, "s", "tap period T (>= tau_s)"),
        param("e", two ? 0.1 : 0.9, 0, 1, true, true, "1",
              two ? "restitution of a flying ball's impacts" : "restitution of every impact (launch too)")};
    if (two)
      v.push_back(param("e_launch", 0.9, 0, 1, false, false, "1",
                        "restitution of the launch of a ball resting on the floor (the tap's velocity jumps)"));
    v.push_back(param("g_cm_s2", 981.0, 0, inf, true, false, "cm/s^2", "gravitational acceleration"));
    return v;
  };
  c.push_back(MapInfo{
      "tapped-ball",
      "exact tap-to-tap map of a ball on a floor tapped by half sines a sin(pi s/tau), 0 <= s < tau, at rest "
      "until the next tap at T; state at each tap's start: height h (cm) and velocity v (cm/s)",
      "exact impacts as the bouncing ball; inelastic-ball picture: Mehta & Luck, PRL 65, 393 (1990); "
      "Douady, Fauve & Laroche, Europhys. Lett. 8, 621 (1989)",
      {"h", "v"},
      tap_parameters(false),
      {},
      {0.0, 0.0},
      {0.0, -20.0},
      {1.0, 20.0},
      false,
      0});
  c.push_back(MapInfo{
      "tapped-ball-2e",
      "tapped-ball with two restitutions: e for a flying ball's impacts, e_launch for the launch of a ball "
      "resting on the floor; state h (cm), v (cm/s) at each tap's start",
      "as tapped-ball; two restitutions: this toolkit (issue 13), from the DEM column's launch and landing",
      {"h", "v"},
      tap_parameters(true),
      {},
      {0.0, 0.0},
      {0.0, -20.0},
      {1.0, 20.0},
      false,
      0});
  return c;
}

const std::vector<MapInfo>& catalogue_storage() {
  static const std::vector<MapInfo> c = build_catalogue();
  return c;
}

template <std::size_t I = 0>
AnyMap default_by_index(std::size_t i) {
  if constexpr (I < std::variant_size_v<AnyMap>) {
    if (i == I) return AnyMap(std::in_place_index<I>);
    return default_by_index<I + 1>(i);
  } else {
    TAPDYN_ASSERT(false);
    return AnyMap{};
  }
}

std::string known_names() {
  std::string s;
  for (const auto& e : catalogue_storage()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

void check_value(const MapInfo& entry, const ParameterInfo& p, double v) {
  if (!p.allows(v)) {
    throw InvalidArgument(entry.name + " parameter " + p.name + " = " + format_double(v) +
                          "; must be in " + p.interval() + " (" + p.help + ")");
  }
}

const ParameterInfo* find_in(const std::vector<ParameterInfo>& list, std::string_view name) {
  for (const auto& p : list)
    if (p.name == name) return &p;
  return nullptr;
}

std::string parameter_names(const MapInfo& e) {
  std::string s;
  for (const auto& p : e.parameters) s += (s.empty() ? "" : ", ") + p.name;
  for (const auto& p : e.physical) s += ", " + p.name;
  return s;
}

}  // namespace

bool ParameterInfo::allows(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string ParameterInfo::interval() const {
  auto bound = [](double b) {
    if (std::isinf(b)) return std::string(b < 0 ? "-inf" : "inf");
    return format_double(b);
  };
  return std::string(min_open || std::isinf(min) ? "(" : "[") + bound(min) + ", " + bound(max) +
         (max_open || std::isinf(max) ? ")" : "]");
}

std::span<const MapInfo> map_catalogue() { return catalogue_storage(); }

const MapInfo& find_map(std::string_view name) {
  for (const auto& e : catalogue_storage())
    if (e.name == name) return e;
  throw InvalidArgument("unknown system '" + std::string(name) + "'; known: " + known_names());
}

const MapInfo& info(const AnyMap& m) { return catalogue_storage()[m.index()]; }

bool has_parameter(const MapInfo& entry, std::string_view name) {
  return find_in(entry.parameters, name) || find_in(entry.physical, name);
}

AnyMap make_map(std::string_view name, std::span<const Assignment> sets) {
  const MapInfo& entry = find_map(name);
  const auto index = static_cast<std::size_t>(&entry - catalogue_storage().data());
  AnyMap m = default_by_index(index);
  bool any_own = false, any_physical = false;
  std::string own_name, physical_name;
  for (const auto& a : sets) {
    if (find_in(entry.parameters, a.name)) {
      any_own = true;
      own_name = a.name;
    } else if (find_in(entry.physical, a.name)) {
      any_physical = true;
      physical_name = a.name;
    } else {
      throw InvalidArgument("unknown parameter '" + a.name + "' of system " + entry.name +
                            "; known: " + parameter_names(entry));
    }
  }
  if (any_own && any_physical) {
    throw InvalidArgument("system " + entry.name + ": physical parameter '" + physical_name +
                          "' cannot be combined with map parameter '" + own_name +
                          "'; give either the map's (rho, gamma, P) or the physical (e, a, omega, T, N, g)");
  }
  if (any_physical) {
    TapPhysical tp;
    double* pf[] = {&tp.e, &tp.a, &tp.omega, &tp.tap_period, &tp.n_particles, &tp.g};
    for (const auto& a : sets) {
      const ParameterInfo* p = find_in(entry.physical, a.name);
      check_value(entry, *p, a.value);
      *pf[p - entry.physical.data()] = a.value;
    }
    m = ComMap::from_physical(tp);
    // The derived map parameters must be valid too (e.g. rho in (0, 1]).
    std::visit([&](auto& mm) {
      auto f = fields(mm);
      for (std::size_t i = 0; i < f.size(); ++i) check_value(entry, entry.parameters[i], *f[i]);
    }, m);
    return m;
  }
  std::visit([&](auto& mm) {
    auto f = fields(mm);
    for (const auto& a : sets) {
      const ParameterInfo* p = find_in(entry.parameters, a.name);
      check_value(entry, *p, a.value);
      *f[static_cast<std::size_t>(p - entry.parameters.data())] = a.value;
    }
    using M = std::decay_t<decltype(mm)>;
    if constexpr (std::is_same_v<M, TappedBallMap> || std::is_same_v<M, TappedBallTwoRestitutionMap>) {
      if (mm.period < mm.tau)
        throw InvalidArgument(entry.name + " parameter T_s = " + format_double(mm.period) +
                              " s; must be >= tau_s = " + format_double(mm.tau) + " s (one tap per period)");
    }
  }, m);
  return m;
}

std::vector<Assignment> parameters(const AnyMap& m) {
  const MapInfo& entry = info(m);
  std::vector<Assignment> out;
  AnyMap copy = m;
  std::visit([&](auto& mm) {
    auto f = fields(mm);
    for (std::size_t i = 0; i < f.size(); ++i) out.push_back({entry.parameters[i].name, *f[i]});
  }, copy);
  return out;
}

double* parameter_field(AnyMap& m, std::string_view name) {
  const MapInfo& entry = info(m);
  return std::visit([&](auto& mm) -> double* {
    auto f = fields(mm);
    for (std::size_t i = 0; i < f.size(); ++i)
      if (entry.parameters[i].name == name) return f[i];
    return nullptr;
  }, m);
}

int dimension(const AnyMap& m) {
  return std::visit([](const auto& mm) { return static_cast<int>(std::decay_t<decltype(mm)>::State::RowsAtCompileTime); }, m);
}

}  // namespace tapdyn::maps
