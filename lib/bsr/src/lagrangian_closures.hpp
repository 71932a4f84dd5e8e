// SPDX-License-Identifier: MIT
#pragma once
/// The two closures of the mass-coordinate BSR column (internal to lib/bsr; docs/methods/bsr.md,
/// "Mass coordinates"): conservative forces and potential with a weight W, the Gershgorin bound of
/// the loading stiffness, and the dissipative impulses of the Walton–Braun weights.
#include <cstddef>
#include <vector>

#include "tapdyn/bsr/lagrangian.hpp"

namespace tapdyn::bsr::lagrangian::detail {

/// Workspace: the cells' order by height (kernel closure; insertion-sorted, nearly sorted already).
struct Scratch {
  std::vector<std::size_t> order;
};

/// Adds the closure's conservative forces (weight `w` on the pair law) to f (dyn), returns the
/// potential (erg) without gravity; `floor_force` gets the force of the floor mirror on the column.
/// y0: floor position (cm), used only if p.floor.
double closure_forces(const Params& p, const std::vector<double>& x, double y0, double w, std::vector<double>& f,
                      double& floor_force, Scratch& sc);
/// Largest row sum of |stiffness| (weight 1) over the cell mass: a bound on ω² (1/s²).
double stiffness_bound(const Params& p, const std::vector<double>& x, double y0, Scratch& sc);
/// The dissipative part −((1 − e²)/2) σ(w) F of every pair (and of the mirrors) over a time dt,
/// applied as pairwise impulses to the momenta, each capped so that it does not reverse the pair's
/// relative velocity; `reverse` sweeps the pairs in the opposite order (for a symmetric splitting).
/// y0, v0: floor position and velocity.
void dissipate(const Params& p, const std::vector<double>& x, std::vector<double>& mom, double y0, double v0, double dt,
               bool reverse, Scratch& sc);

}  // namespace tapdyn::bsr::lagrangian::detail
