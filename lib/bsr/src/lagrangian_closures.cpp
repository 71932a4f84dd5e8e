// SPDX-License-Identifier: MIT
#include "lagrangian_closures.hpp"

#include <algorithm>
#include <cmath>

namespace tapdyn::bsr::lagrangian::detail {
namespace {

/// The pair law of a closure as a function of the separation z >= 0 (cm): repulsive force F (dyn,
/// weight 1), its energy E with −dE/dz = F, and the stiffness k = −dF/dz (where in contact).
struct Law {
  double kb = 0.0, d = 0.0, q = 1.0;
  bool contact = true;
  double force(double z) const {
    const double o = contact ? d - q * z : d - z;
    return o > 0.0 ? (contact ? kb : kb / (q * q)) * o : 0.0;
  }
  double energy(double z) const {
    const double o = contact ? d - q * z : d - z;
    return o > 0.0 ? (contact ? 0.5 * kb * o * o / q : 0.5 * kb / (q * q) * o * o) : 0.0;
  }
  double stiffness() const { return contact ? kb * q : kb / (q * q); }
  double reach() const { return contact ? d / q : d; }
};
Law law(const Params& p) {
  return Law{p.stiffness(), p.diameter, static_cast<double>(p.cells_per_sphere), p.closure == Closure::contact};
}

enum class Kind { pair, floor_image, floor_self, top_image, top_self };

/// Calls fn(kind, a, b, z) for every interacting pair: pair (b above a, z = x_b − x_a), the images
/// of the floor mirror (z = x_a + x_b − 2 y0; self: b = a, z = 2 (x_a − y0)) and of a top wall
/// (z = 2H − x_a − x_b). Only pairs with |z| below the reach are visited (contact: every bond).
template <class Fn>
void visit(const Params& p, const std::vector<double>& x, double y0, Scratch& sc, Fn&& fn) {
  const std::size_t n = x.size();
  if (n == 0) return;
  const double H = p.top_wall;
  if (p.closure == Closure::contact) {
    for (std::size_t i = 0; i + 1 < n; ++i) fn(Kind::pair, i, i + 1, x[i + 1] - x[i]);
    if (p.floor) fn(Kind::floor_self, 0, 0, 2.0 * (x[0] - y0));
    if (H > 0.0) fn(Kind::top_self, n - 1, n - 1, 2.0 * (H - x[n - 1]));
    return;
  }
  auto& o = sc.order;
  if (o.size() != n) {
    o.resize(n);
    for (std::size_t i = 0; i < n; ++i) o[i] = i;
  }
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort: O(n) when nearly sorted
    const std::size_t v = o[i];
    std::size_t j = i;
    while (j > 0 && x[o[j - 1]] > x[v]) {
      o[j] = o[j - 1];
      --j;
    }
    o[j] = v;
  }
  const double d = p.diameter;
  for (std::size_t ia = 0; ia < n; ++ia) {
    const std::size_t a = o[ia];
    for (std::size_t ib = ia + 1; ib < n && x[o[ib]] - x[a] < d; ++ib) fn(Kind::pair, a, o[ib], x[o[ib]] - x[a]);
  }
  if (p.floor) {
    const double low = std::max(0.0, y0 - x[o[0]]);
    std::size_t nl = 0;
    while (nl < n && x[o[nl]] - y0 < d + low) ++nl;
    for (std::size_t ia = 0; ia < nl; ++ia)
      for (std::size_t ib = ia; ib < nl; ++ib) {
        const std::size_t a = o[ia], b = o[ib];
        const double z = x[a] + x[b] - 2.0 * y0;
        if (std::abs(z) < d) fn(ia == ib ? Kind::floor_self : Kind::floor_image, a, b, z);
      }
  }
  if (H > 0.0) {
    const double high = std::max(0.0, x[o[n - 1]] - H);
    std::size_t first = n;
    while (first > 0 && H - x[o[first - 1]] < d + high) --first;
    for (std::size_t ia = first; ia < n; ++ia)
      for (std::size_t ib = ia; ib < n; ++ib) {
        const std::size_t a = o[ia], b = o[ib];
        const double z = 2.0 * H - x[a] - x[b];
        if (std::abs(z) < d) fn(ia == ib ? Kind::top_self : Kind::top_image, a, b, z);
      }
  }
}

double sign(double z) { return z > 0.0 ? 1.0 : (z < 0.0 ? -1.0 : 0.0); }

}  // namespace

double closure_forces(const Params& p, const std::vector<double>& x, double y0, double w, std::vector<double>& f,
                      double& floor_force, Scratch& sc) {
  const Law L = law(p);
  double v = 0.0;
  floor_force = 0.0;
  if (p.closure == Closure::contact) {
    // Direct loops over the bonds (the same law as `visit`, without the indirection: the hot path).
    const std::size_t n = x.size();
    const double kw = w * L.kb, q = L.q, d = L.d;
    double e2 = 0.0;  // Σ o² of the bonds
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double o = d - q * (x[i + 1] - x[i]);
      if (o > 0.0) {
        const double F = kw * o;
        f[i + 1] += F;
        f[i] -= F;
        e2 += o * o;
      }
    }
    v = 0.5 * kw * e2 / q;
    if (p.floor && n > 0) {
      const double o = d - 2.0 * q * (x[0] - y0);
      if (o > 0.0) {
        floor_force = kw * o;
        f[0] += floor_force;
        v += 0.25 * kw * o * o / q;
      }
    }
    if (p.top_wall > 0.0 && n > 0) {
      const double o = d - 2.0 * q * (p.top_wall - x[n - 1]);
      if (o > 0.0) {
        f[n - 1] -= kw * o;
        v += 0.25 * kw * o * o / q;
      }
    }
    return v;
  }
  visit(p, x, y0, sc, [&](Kind k, std::size_t a, std::size_t b, double z) {
    const double az = std::abs(z), F = w * L.force(az) * sign(z), E = w * L.energy(az);
    switch (k) {
      case Kind::pair:
        f[b] += F;
        f[a] -= F;
        v += E;
        break;
      case Kind::floor_image:
        f[a] += F;
        f[b] += F;
        floor_force += 2.0 * F;
        v += E;
        break;
      case Kind::floor_self:
        f[a] += F;
        floor_force += F;
        v += 0.5 * E;
        break;
      case Kind::top_image:
        f[a] -= F;
        f[b] -= F;
        v += E;
        break;
      case Kind::top_self:
        f[a] -= F;
        v += 0.5 * E;
        break;
    }
  });
  return v;
}

double stiffness_bound(const Params& p, const std::vector<double>& x, double y0, Scratch& sc) {
  const Law L = law(p);
  const double mu = p.cell_mass();
  if (p.closure == Closure::contact) return 4.0 * L.stiffness() / mu;  // every row: 2 bonds × 2k (floor: 2k + the bond)
  // Kernel: pairs within 1.5 d (cells that close in by d/2 during a step are covered), and at least
  // one neighbour's worth for every cell (two cells just out of reach would otherwise get Δt = cap).
  Params wide = p;
  wide.diameter = 1.5 * p.diameter;
  std::vector<double> row(x.size(), 2.0 * L.stiffness());
  visit(wide, x, y0, sc, [&](Kind, std::size_t a, std::size_t b, double) {
    row[a] += 2.0 * L.stiffness();
    if (b != a) row[b] += 2.0 * L.stiffness();
  });
  double m = 0.0;
  for (double r : row) m = std::max(m, r);
  return m / mu;
}

void dissipate(const Params& p, const std::vector<double>& x, std::vector<double>& mom, double y0, double v0, double dt,
               bool reverse, Scratch& sc) {
  const double e2 = p.restitution * p.restitution, kd = 0.5 * (1.0 - e2);
  if (kd == 0.0 || dt <= 0.0) return;
  const Law L = law(p);
  const double mu = p.cell_mass(), vd = p.dissipation_velocity;
  // The switch acts on the closure's overlap rate: contact q·ds/dt (a sphere pair's approach speed),
  // kernel the velocity difference of the pair (as eq. 8).
  const double scale = p.closure == Closure::contact ? static_cast<double>(p.cells_per_sphere) : 1.0;
  if (p.closure == Closure::contact) {
    // Direct loops (the hot path): bond i between cells i and i + 1, the floor and top half-bonds.
    const std::size_t n = x.size();
    const double q = L.q, d = L.d, kb = L.kb;
    auto pair_impulse = [&](double o, double wsep) {  // the capped impulse J of a bond with overlap o
      if (!(o > 0.0)) return 0.0;
      const double sw = vd > 0.0 ? std::tanh(q * wsep / vd) : sign(wsep);
      const double cap = 0.5 * mu * std::abs(wsep);
      return std::clamp(dt * kd * kb * o * sw, -cap, cap);
    };
    auto bond = [&](std::size_t i) {
      const double o = d - q * (x[i + 1] - x[i]);
      if (!(o > 0.0)) return;
      const double J = pair_impulse(o, (mom[i + 1] - mom[i]) / mu);
      mom[i + 1] -= J;
      mom[i] += J;
    };
    auto floor_bond = [&]() {
      if (!p.floor || n == 0) return;
      const double o = d - 2.0 * q * (x[0] - y0);
      mom[0] -= pair_impulse(o, 2.0 * (mom[0] / mu - v0));
    };
    auto top_bond = [&]() {
      if (!(p.top_wall > 0.0) || n == 0) return;
      const double o = d - 2.0 * q * (p.top_wall - x[n - 1]);
      mom[n - 1] += pair_impulse(o, -2.0 * mom[n - 1] / mu);
    };
    if (!reverse) {
      for (std::size_t i = 0; i + 1 < n; ++i) bond(i);
      floor_bond();
      top_bond();
    } else {
      top_bond();
      floor_bond();
      for (std::size_t i = n - 1; i-- > 0;) bond(i);
    }
    return;
  }
  struct Item {
    Kind k;
    std::size_t a, b;
    double z;
  };
  static thread_local std::vector<Item> items;
  items.clear();
  visit(p, x, y0, sc, [&](Kind k, std::size_t a, std::size_t b, double z) { items.push_back({k, a, b, z}); });
  auto one = [&](const Item& it) {
    const double F = L.force(std::abs(it.z));
    if (F == 0.0) return;
    const double va = mom[it.a] / mu, vb = mom[it.b] / mu;
    double zdot = 0.0;
    switch (it.k) {
      case Kind::pair: zdot = vb - va; break;
      case Kind::floor_image: zdot = va + vb - 2.0 * v0; break;
      case Kind::floor_self: zdot = 2.0 * (va - v0); break;
      case Kind::top_image: zdot = -(va + vb); break;
      case Kind::top_self: zdot = -2.0 * va; break;
    }
    const double sz = sign(it.z), wsep = sz * zdot;  // separating speed (> 0: separating)
    const double sw = vd > 0.0 ? std::tanh(scale * wsep / vd) : sign(wsep);
    double J = dt * kd * F * sw;  // the dissipative force −kd F σ(w) in the elastic force's direction
    const double cap = 0.5 * mu * std::abs(wsep);
    J = std::clamp(J, -cap, cap);
    const double I = -J * sz;  // impulse along the elastic force's direction
    switch (it.k) {
      case Kind::pair:
        mom[it.b] += I;
        mom[it.a] -= I;
        break;
      case Kind::floor_image:
        mom[it.a] += I;
        mom[it.b] += I;
        break;
      case Kind::floor_self: mom[it.a] += I; break;
      case Kind::top_image:
        mom[it.a] -= I;
        mom[it.b] -= I;
        break;
      case Kind::top_self: mom[it.a] -= I; break;
    }
  };
  if (reverse)
    for (std::size_t i = items.size(); i-- > 0;) one(items[i]);
  else
    for (const Item& it : items) one(it);
}

}  // namespace tapdyn::bsr::lagrangian::detail
