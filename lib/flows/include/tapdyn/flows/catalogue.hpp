// SPDX-License-Identifier: MIT
#pragma once
/// The flow catalogue (beside the map catalogue of lib/maps): names, variables, parameters
/// with defaults, intervals and units, construction from `NAME=VALUE` overrides, and the
/// type-erased section runs used by the command line (`tapdyn poincare`, `sweep`, `dimension`).
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tapdyn/core/spec.hpp"
#include "tapdyn/core/status.hpp"
#include "tapdyn/core/table.hpp"
#include "tapdyn/flows/lyapunov.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/runtime_flow.hpp"
#include "tapdyn/flows/systems.hpp"
#include "tapdyn/core/system.hpp"

namespace tapdyn::flows {

/// Every built-in flow, in catalogue order: the one registration of a flow (its entry is
/// the type's `describe()`, registered in the SystemRegistry as SystemKind::flow).
/// Then the flows defined at run time (equation files, RuntimeFlow<D>) of dimension 2 to 4.
using AnyFlow = std::variant<Lorenz, Rossler, Duffing, Pendulum, HenonHeiles,
                             RuntimeFlow<2>, RuntimeFlow<3>, RuntimeFlow<4>>;
/// Number of built-in alternatives (the first ones of AnyFlow).
inline constexpr std::size_t builtin_flow_count = 5;

/// All entries, in the order of AnyFlow's alternatives.
std::span<const SystemInfo* const> flow_catalogue();
/// True if `name` is a flow of the catalogue.
bool is_flow(std::string_view name);
/// The entry called `name`; throws InvalidArgument "unknown flow 'x'; known: …".
const SystemInfo& find_flow(std::string_view name);
/// Entry of the flow held by `f`.
const SystemInfo& info(const AnyFlow& f);
/// Builds flow `name` with defaults, then applies `sets`, each checked against its interval.
AnyFlow make_flow(std::string_view name, std::span<const Assignment> sets = {});
/// Current parameter values, in catalogue order.
std::vector<Assignment> parameters(const AnyFlow& f);
/// Dimension of the state.
int dimension(const AnyFlow& f);
/// Forcing period 2 pi / omega of a forced flow; throws InvalidArgument for autonomous ones.
double forcing_period(const AnyFlow& f);
/// div f at (x, t) (trace of the Jacobian): Σλ of the full spectrum equals its time average.
double divergence(const AnyFlow& f, const Eigen::VectorXd& x, double t);

/// A hyperplane n·x = c in the flow's variables.
struct Plane {
  Eigen::VectorXd normal;
  double offset = 0.0;
};
/// Parses a linear equation in the variable names, e.g. "z=27", "x+y=0", "2*x-y=1",
/// "x = 0.5*y + 1", "-px=0": terms [±][COEF[*]]NAME or ±NUMBER on either side of one '='.
/// Throws InvalidArgument (one line naming what was wrong and what is allowed) for an
/// unknown variable, a zero normal, a missing or repeated '=', or a malformed term.
Plane parse_plane(std::string_view text, const std::vector<std::string>& variables);

/// What a section run computes.
struct SectionRequest {
  std::optional<Plane> plane;            ///< hyperplane section, or
  std::optional<double> strobe_phase;    ///< stroboscopic section at this forcing phase (rad)
  SectionOptions options{};              ///< integrator, direction, interior samples (max_time unused)
  long long crossings = 100;             ///< crossings recorded (after the transient)
  long long transient = 0;               ///< crossings dropped first
  double time_limit = 1e4;               ///< total integration time allowed (time units, > 0)
  double t0 = 0.0;                       ///< start time of the orbit
};
/// Throws InvalidArgument naming the first bad field.
void validate(const SectionRequest& r, const AnyFlow& f);
/// Adds the section settings to a data file's provenance: "plane = 1*z = 27" and direction, or
/// the strobe phase; crossings, transient, time limit and the integrator settings.
void describe(const SectionRequest& r, const SystemInfo& e, Provenance& p);

/// Recorded crossings of one orbit.
struct SectionRun {
  Status status = Status::not_run;   ///< ok, not_converged (time limit before N crossings),
                                     ///< non_finite (state or integrator failure)
  std::string message;               ///< empty when ok; otherwise what happened
  std::vector<Crossing> points;      ///< recorded crossings (transient excluded), in time order
  long long found = 0;               ///< crossings found in all, transient included
};
/// Integrates the flow from `ic` and records crossings until `crossings` are recorded or the
/// time limit is reached. Stroboscopic points have direction +1 and times t0 + t_phi + kT.
SectionRun run_section(const AnyFlow& f, const Eigen::VectorXd& ic, const SectionRequest& r);

/// Appends one section row: t, direction (+1/−1) and the state, shortest round-trip numbers.
void append_crossing(std::string& row, const Crossing& c);

/// Writes a section data file: `prov` plus one "orbit k" line per run (its initial condition,
/// status, crossings and message), the columns t, direction and the variables of `e`, and
/// the runs' rows as blocks separated by two blank lines (gnuplot's `index`).
void write_section_table(const std::vector<SectionRun>& runs, const std::vector<std::vector<double>>& ics,
                         const SystemInfo& e, Provenance prov, AtomicFile& out);

/// Lyapunov spectrum of a catalogue flow (see flow_lyapunov_spectrum).
FlowLyapunovResult lyapunov(const AnyFlow& f, const Eigen::VectorXd& ic, const FlowLyapunovOptions& o);

}  // namespace tapdyn::flows
