// SPDX-License-Identifier: MIT
#include "tapdyn/bihamiltonian/systems.hpp"
#include "tapdyn/core/error.hpp"

namespace tapdyn::bihamiltonian {

const std::vector<SystemEntry>& catalogue() {
  static const std::vector<SystemEntry> entries = {
      {"toda", "open Toda lattice, Flaschka (a, b); linear + quadratic brackets, H_k = tr L^k/k; --n sites (default 6); dimensionless"},
      {"calogero-moser", "rational Calogero-Moser, canonical (q, p), I_k = tr L^k/k; --n particles (default 4), --coupling g; dimensionless"},
      {"kdv", "KdV u_t = 2u_xxx + 12uu_x on a periodic grid, B0 = d/dx, B1 = d3/dx3 + 4u d/dx + 2u_x, H0..H3; --n points (default 128), "
              "--length L (x units), --speed c of the soliton trajectory"},
      {"harmonic-chain", "harmonic chain, fixed ends, canonical (q, p), H and the mode energies E_m; --n masses (default 8); unit mass and spring"},
      {"vortices", "point vortices of lib/hamiltonian (seed units), weighted bracket 1/gamma_k, H, I, Q, P, Q^2+P^2; --n vortices (default 3)"},
      {"magnets", "point-magnet chain of lib/hamiltonian in 1-D, weighted bracket, H and momentum M; --n magnets (default 4), --trap coefficient"},
      {"bsr-elastic", "elastic BSR column in mass coordinates (e = 1, no gravity, ring), canonical (x cm, p g cm/s), H, momentum, "
                      "mode energies E_m; --n spheres (default 4), --cells-per-sphere q, --compression, --amplitude (<1: contacts stay closed)"},
  };
  return entries;
}

CheckedSystem make_system(const std::string& name, const SystemParameters& p) {
  auto size = [&p](int fallback) { return p.n > 0 ? p.n : fallback; };
  if (name == "toda") return toda(size(6));
  if (name == "calogero-moser") return calogero_moser(size(4), p.coupling);
  if (name == "kdv") return kdv(size(128), p.length, p.speed);
  if (name == "harmonic-chain") return harmonic_chain(size(8));
  if (name == "vortices") return vortices(size(3));
  if (name == "magnets") return magnets(size(4), p.trap);
  if (name == "bsr-elastic") return bsr_elastic(size(4), p.cells_per_sphere, p.compression, p.amplitude);
  std::string known;
  for (const auto& e : catalogue()) known += (known.empty() ? "" : ", ") + e.name;
  throw InvalidArgument("unknown system '" + name + "'; known: " + known);
}

}  // namespace tapdyn::bihamiltonian
