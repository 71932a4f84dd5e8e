// SPDX-License-Identifier: MIT
#pragma once
/// The flags that `tapdyn bsr` and `tapdyn compare` share: the case, its overrides, the output
/// directory and the continuum solver's BsrCaseOptions (docs/cli.md, docs/bsr.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tapdyn/app/bsr_run.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::tools {

struct BsrCaseFlags {
  std::string case_file;
  std::vector<std::string> sets;
  std::string dir;
  app::BsrCaseOptions options;
  std::string scheme = "eulerian", closure = "contact";
  CLI::Option* courant = nullptr;
  /// Parses the text flags into `options` (InvalidArgument naming the flag).
  void finish() {
    // BsrCaseOptions::courant = 0 means the scheme's default; a value given on the command line must be
    // a Courant number.
    if (courant && courant->count() > 0 && !(options.courant > 0.0 && options.courant <= 1.0))
      throw InvalidArgument("--courant: courant = " + format_double(options.courant) + "; must be in (0, 1]");
    options.scheme = app::parse_bsr_scheme(scheme, "--scheme");
    options.closure = bsr::lagrangian::parse_closure(closure, "--closure");
  }
};

inline void add_bsr_case_flags(CLI::App& sub, BsrCaseFlags& f) {
  sub.add_option("--case", f.case_file, "case file (TOML, as for tapdyn dem); default: the built-in Fig. 6 case")
      ->type_name("FILE");
  sub.add_option("--set", f.sets, "KEY=VALUE: override a case key (repeatable)")->type_name("KEY=VALUE");
  sub.add_option("-o,--output", f.dir, "output directory (created if missing)")->required()->type_name("DIR");
  sub.add_option("--scheme", f.scheme, "eulerian (the paper's central scheme, default) or lagrangian (mass coordinates, docs/bsr.md)")
      ->type_name("NAME");
  sub.add_option("--closure", f.closure,
                 "lagrangian scheme: contact (P = K1 (d - 1/rho)+, default) or kernel (eq. 8); eulerian: always kernel")
      ->type_name("NAME");
  sub.add_option("--cells-per-sphere", f.options.cells_per_sphere, "lagrangian scheme: cells per sphere q (default 4)");
  sub.add_option("--m0", f.options.m0,
                 "stiffness divisor m0 (dimensionless; compare --fit-m0: the fit's start); 0: derived (kernel: the "
                 "hydrostatic value; contact: 1)");
  sub.add_option("--cells-per-radius", f.options.cells_per_radius, "eulerian scheme: grid cells per sphere radius (default 5)");
  f.courant = sub.add_option("--courant", f.options.courant,
                 "Courant number, in (0, 1] (default: eulerian 0.5; lagrangian 0.25, dt = C (d/q)/c, c the sound speed in cm/s)");
  sub.add_option("--height", f.options.height, "grid top (cm); 0: N d + 2 cm");
  sub.add_option("--dissipation-velocity", f.options.dissipation_velocity,
                 "v_D (cm/s) of the smoothed switch (default 0.1)");
}

}  // namespace tapdyn::tools
