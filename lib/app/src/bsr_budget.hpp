// SPDX-License-Identifier: MIT
#pragma once
/// What a BSR run of a case will cost, checked by build_bsr_case() before anything is allocated or run:
/// the memory it holds (records, grid) and the steps it takes.
#include "tapdyn/app/bsr_run.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::app {

/// Cells of the grid the case and options give: Eulerian ⌈height/h⌉, h = d/(2 cells_per_radius),
/// height N d + 2 cm by default; Lagrangian N × cells_per_sphere. 0 if the options are invalid
/// (left to validation).
double grid_cells(const dem::DemCase& c, const BsrCaseOptions& o);

/// Bytes a run holds at its peak: the grid's state and work arrays (about 40 doubles a cell), the
/// records (4 + N numbers an output time, and the 2 fields of every cell with the Eulerian
/// scheme) and the text of markers.dat and fields.dat, written from memory.
double memory_estimate(const dem::DemCase& c, const BsrCaseOptions& o);

/// Throws InvalidArgument naming duration and output_interval if duration / output_interval output
/// times (each the end of a step) exceed `max_steps`; checked first, before any allocation.
void require_output_times(const dem::DemCase& c, long long max_steps);

/// Throws InvalidArgument naming the key if the run cannot finish within `max_steps` steps:
/// output times (duration / output_interval; every output time ends a step) above it, or the
/// steps duration / dt0 above it, dt0 the step the scheme takes on the initial column (the
/// Courant step; an estimate, as the step follows the column's sound speed).
void require_work(const dem::DemCase& c, double dt0, long long max_steps);

}  // namespace tapdyn::app
