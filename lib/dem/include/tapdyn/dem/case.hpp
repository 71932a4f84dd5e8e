// SPDX-License-Identifier: MIT
#pragma once
/// DEM cases: flat `key = value` TOML files (data/cases/*.toml) with command-line overrides.
#include <string>
#include <string_view>
#include <vector>

#include "tapdyn/dem/column.hpp"
#include "tapdyn/dem/run.hpp"

namespace tapdyn::dem {

/// Every setting of a column run, as written in a case file. Units: cm, g, s.
/// Defaults: the paper's Fig. 6 column (glass, d = 0.2 cm, e = 0.9, one tap a = d, τ = 0.05 s).
struct DemCase {
  std::string title = "tapped column";  ///< free text for plots and provenance
  long long n_spheres = 20;             ///< N
  double diameter = 0.2;                ///< d (cm), every sphere
  double density = 2.5;                 ///< ρ (g/cm³), glass
  double k1 = 1e8;                      ///< loading stiffness K1 (dyn/cm); 1% overlap rule, <2% stiffness dependence (docs/dem.md)
  double restitution = 0.9;             ///< e in (0, 1); K2 = K1/e²
  double gravity = 981.0;               ///< g (cm/s²)
  std::string floor = "single_tap";     ///< fixed, single_tap, periodic or vibration
  double amplitude = 0.2;               ///< a (cm)
  double tap_duration = 0.05;           ///< τ (s)
  double tap_start = 0.4;               ///< t0 (s), >= 0
  double frequency = 10.0;              ///< f (Hz) of periodic taps / vibration
  long long n_taps = 0;                 ///< periodic: number of taps (0: unlimited)
  double initial_gap = 0.0;             ///< 0: column at rest on the loading branch; > 0: gaps (cm) between spheres
  double duration = 1.0;                ///< simulated time (s)
  double dt = 0.0;                      ///< time step (s); 0: the time-step rule
  double steps_per_contact = 50.0;      ///< resolution of the rule
  double max_overlap_fraction = 0.01;   ///< overlap limit / d
  double trial_duration = 0.0;          ///< trial run length (s); 0: the whole run
  double output_interval = 1e-3;        ///< sampling interval of the outputs (s)
  double min_flight = 5e-4;             ///< section events: shortest floor-free interval that counts as a flight (s)
  bool write_trajectories = true;       ///< trajectories.dat: t, y_k, v_k
  bool write_com = true;                ///< com.dat: centre of mass, KE, KE/KE_max
  bool write_energy = true;             ///< energy.dat: the energy audit
  bool write_taps = true;               ///< taps.dat: per-tap section records
};

/// Calls v(name, ref, help) for every field (ref: std::string&, long long&, double& or bool&).
template <class V>
void visit_fields(DemCase& c, V&& v) {
  v("title", c.title, "free text for plots and provenance");
  v("n_spheres", c.n_spheres, "number of spheres N");
  v("diameter", c.diameter, "sphere diameter d (cm)");
  v("density", c.density, "sphere density (g/cm^3)");
  v("k1", c.k1, "Walton-Braun loading stiffness K1 (dyn/cm)");
  v("restitution", c.restitution, "coefficient of restitution e in (0, 1); K2 = K1/e^2");
  v("gravity", c.gravity, "gravitational acceleration g (cm/s^2)");
  v("floor", c.floor, "floor motion: fixed, single_tap, periodic or vibration");
  v("amplitude", c.amplitude, "tap or vibration amplitude a (cm)");
  v("tap_duration", c.tap_duration, "tap duration tau (s)");
  v("tap_start", c.tap_start, "start of the first tap or of the vibration t0 (s)");
  v("frequency", c.frequency, "frequency of periodic taps or of the vibration (Hz)");
  v("n_taps", c.n_taps, "number of periodic taps (0: unlimited)");
  v("initial_gap", c.initial_gap, "0: column at rest; > 0: gap between spheres (cm)");
  v("duration", c.duration, "simulated time (s)");
  v("dt", c.dt, "time step (s); 0: chosen by the time-step rule");
  v("steps_per_contact", c.steps_per_contact, "time-step rule: steps per shortest contact");
  v("max_overlap_fraction", c.max_overlap_fraction, "overlap limit as a fraction of d");
  v("trial_duration", c.trial_duration, "time-step rule: trial run length (s); 0: whole run");
  v("output_interval", c.output_interval, "sampling interval of the outputs (s)");
  v("min_flight", c.min_flight, "section events: shortest floor-free interval counted as a flight (s)");
  v("write_trajectories", c.write_trajectories, "write trajectories.dat");
  v("write_com", c.write_com, "write com.dat");
  v("write_energy", c.write_energy, "write energy.dat");
  v("write_taps", c.write_taps, "write taps.dat");
}

/// Names of every case key, in order.
std::vector<std::string> case_keys();

/// Reads a case file: top-level `key = value` pairs of the right types. Throws IoError if unreadable,
/// InvalidArgument on a TOML syntax error, a wrong type, or an unknown key (listing the valid keys).
DemCase load_case(const std::string& path);

/// Applies "key=value" (an override from --set); same checks as the file.
void apply_setting(DemCase& c, std::string_view assignment);

/// Output times of a run of the case: duration / output_interval + 2, an upper bound (an interval
/// shorter than the step is one sample a step, fewer). 2 when either key is not positive.
double output_times(const DemCase& c);
/// Bytes a DEM run of the case holds at its peak: the per-sphere parameters and state (about 24
/// doubles a sphere), the records kept (trajectories: 1 + 2N numbers an output time; samples: a
/// Sample) and the text of the largest file, written from memory. For require_memory.
double memory_estimate(const DemCase& c);
/// The case keys that size a run, for messages: "case keys n_spheres = N, duration = D s,
/// output_interval = I s (R output times)".
std::string size_keys(const DemCase& c);

/// A case turned into the solver's inputs.
struct DemSetup {
  ColumnParams params;
  std::vector<double> y0, v0;  ///< initial positions and velocities
  RunOptions options;
};
/// Validates the case (InvalidArgument naming the key and the constraint), checks memory_estimate
/// against the memory limit (require_memory) and builds the setup.
DemSetup build(const DemCase& c);

}  // namespace tapdyn::dem
