// SPDX-License-Identifier: MIT
// The scheme registry. The only translation unit that instantiates every stepper for every
// system; a new scheme is one register line below (plus its coefficients).
#include "tapdyn/hamiltonian/schemes.hpp"

#include <algorithm>
#include <mutex>

#include "tapdyn/hamiltonian/integrators/gauss_legendre.hpp"
#include "tapdyn/hamiltonian/integrators/pair_splitting.hpp"
#include "tapdyn/hamiltonian/integrators/runge_kutta.hpp"
#include "tapdyn/hamiltonian/integrators/separable.hpp"

namespace tapdyn::hamiltonian {

namespace {
constexpr std::string_view system_names[] = {"vortices", "magnets", "bec"};
static_assert(std::size(system_names) == std::variant_size_v<System>);

const std::string hlw = "E. Hairer, C. Lubich, G. Wanner, Geometric Numerical Integration, 2nd ed. (Springer 2006)";

std::string composition_reference(CompositionMethod m) {
  switch (m) {
    case CompositionMethod::yoshida4:
    case CompositionMethod::yoshida6:
    case CompositionMethod::yoshida8: return "H. Yoshida, Phys. Lett. A 150, 262 (1990)";
    case CompositionMethod::suzuki4: return "M. Suzuki, Phys. Lett. A 146, 319 (1990)";
    case CompositionMethod::kahan_li6:
    case CompositionMethod::kahan_li8: return "W. Kahan, R.-C. Li, Math. Comp. 66, 1089 (1997)";
  }
  return {};
}

// A symmetric composition of a symmetric symplectic base: symplectic and symmetric.
template <class Base>
Scheme composed(const std::string& prefix, CompositionMethod m, const std::string& base_reference,
                const std::string& base_summary) {
  const std::string tag(to_string(m));
  return make_scheme(prefix + "-" + tag, composition_order(m), true, true,
                     composition_reference(m) + (base_reference.empty() ? "" : "; " + base_reference),
                     tag + " composition of " + base_summary, Composition<Base>{m});
}

std::vector<Scheme> builtin() {
  using CM = CompositionMethod;
  std::vector<Scheme> v;
  // Any Hamiltonian (the first is every system's default unless a separable one comes first).
  v.push_back(make_scheme("gauss4", 4, true, true, hlw, "Gauss-Legendre, 2 stages (implicit)", GaussLegendre<2>{}));
  v.push_back(make_scheme("midpoint", 2, true, true, hlw, "implicit midpoint (Gauss-Legendre, 1 stage)",
                          GaussLegendre<1>{}));
  v.push_back(make_scheme("gauss6", 6, true, true, hlw, "Gauss-Legendre, 3 stages (implicit)", GaussLegendre<3>{}));
  for (CM m : {CM::yoshida4, CM::suzuki4, CM::yoshida6})
    v.push_back(composed<ImplicitMidpoint>("midpoint", m, hlw, "the implicit midpoint rule"));
  v.push_back(make_scheme("rk4", 4, false, false, "classical Runge-Kutta; Hairer, Norsett, Wanner, Solving ODEs I",
                          "classical Runge-Kutta (not symplectic: a negative control)", RungeKutta4{}));
  v.push_back(make_scheme("dopri5", 5, false, false,
                          "J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6, 19 (1980) (Boost.Odeint)",
                          "adaptive Dormand-Prince 5(4), tolerances 1e-10 (not symplectic)", DormandPrince5{}, true));
  // Separable H = T(p) + V(q) (magnets).
  v.push_back(make_scheme("verlet", 2, true, true, "L. Verlet, Phys. Rev. 159, 98 (1967)",
                          "Stormer-Verlet (kick-drift-kick)", DriftKick{}));
  v.push_back(make_scheme("pefrl", 4, true, true,
                          "I. P. Omelyan, I. M. Mryglod, R. Folk, Comput. Phys. Commun. 146, 188 (2002)",
                          "position-extended Forest-Ruth-like, 4 force evaluations", DriftKick{pefrl_coefficients()}));
  v.push_back(make_scheme("blanes-moan-s6", 4, true, true, "S. Blanes, P. C. Moan, J. Comput. Appl. Math. 142, 313 (2002)",
                          "Blanes-Moan SRKN_6^b, six stages", DriftKick{blanes_moan_s6_coefficients()}));
  v.push_back(make_scheme(
      "mclachlan", 4, true, true,
      "R. I. McLachlan, SIAM J. Sci. Comput. 16, 151 (1995) (Boost.Odeint symplectic_rkn_sb3a_mclachlan)",
      "Boost.Odeint's McLachlan SB3A Runge-Kutta-Nystrom", McLachlanRkn{}));
  for (CM m : {CM::yoshida4, CM::suzuki4, CM::yoshida6, CM::kahan_li6, CM::yoshida8, CM::kahan_li8})
    v.push_back(composed<DriftKick>("verlet", m, "", "Stormer-Verlet"));
  // Point vortices and BEC vortices: exact pair flows.
  v.push_back(make_scheme("pair", 2, true, true, "R. I. McLachlan, G. R. W. Quispel, Acta Numerica 11, 341 (2002)",
                          "Strang-symmetrised splitting into exact pair flows (explicit)", PairSplitting{}));
  for (CM m : {CM::yoshida4, CM::suzuki4, CM::yoshida6, CM::kahan_li6, CM::yoshida8, CM::kahan_li8})
    v.push_back(composed<PairSplitting>("pair", m, "", "the pair splitting"));
  return v;
}

std::mutex registry_mutex;
std::vector<Scheme>& registry() {
  static std::vector<Scheme> r = builtin();
  return r;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

std::string_view system_name(std::size_t index) {
  TAPDYN_ASSERT(index < std::size(system_names));
  return system_names[index];
}
std::string_view system_name(const System& s) { return system_name(s.index()); }

std::size_t system_index(std::string_view name) {
  for (std::size_t i = 0; i < std::size(system_names); ++i)
    if (system_names[i] == name) return i;
  throw InvalidArgument("unknown system '" + std::string(name) + "'; known: vortices, magnets, bec");
}

const std::vector<Scheme>& schemes() { return registry(); }

void register_scheme(Scheme s) {
  if (!s.make) throw InvalidArgument("register_scheme: scheme '" + s.name + "' has no factory");
  if (s.name.empty()) throw InvalidArgument("register_scheme: empty name");
  std::lock_guard lock(registry_mutex);
  auto& r = registry();
  if (std::any_of(r.begin(), r.end(), [&](const Scheme& x) { return x.name == s.name; }))
    throw InvalidArgument("register_scheme: scheme '" + s.name + "' is already registered");
  r.push_back(std::move(s));
}

std::vector<std::string> scheme_names(std::string_view system) {
  const std::size_t k = system_index(system);
  std::vector<std::string> v;
  for (const auto& s : schemes())
    if (s.applies_to(k)) v.push_back(s.name);
  return v;
}

const Scheme& find_scheme(std::string_view name, std::string_view system) {
  const std::size_t k = system_index(system);
  for (const auto& s : schemes())
    if (s.name == name && s.applies_to(k)) return s;
  throw InvalidArgument("unknown scheme '" + std::string(name) + "' for system " + std::string(system) +
                        "; known: " + join(scheme_names(system)));
}

}  // namespace tapdyn::hamiltonian
