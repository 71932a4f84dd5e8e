// SPDX-License-Identifier: MIT
// tapdyn fit: fit a reduced model to the DEM column's section data (docs/methods/fit.md).
#include <algorithm>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/app/fit.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/spec.hpp"

namespace tapdyn::tools {

cli::Subcommand add_fit(CLI::App& app) {
  struct Flags {
    std::string model, input, output = "-", plot, observables;
    std::vector<std::string> sets, free, fixes, initials, sigmas;
    long long skip = 0;
    app::FitOptions options;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("fit", "Fit a reduced model (com-map, holmes, tapped-ball, tapped-ball-2e) to DEM section data");
  sub->footer(
      "Examples:\n"
      "  tapdyn fit --model tapped-ball-2e --input out/fig5/taps.dat -o fit.dat\n"
      "  tapdyn fit --model com-map --input sweep.dat --skip 20 -o fit.dat --plot fit.png\n"
      "Input: taps.dat of tapdyn dem, or a tapdyn sweep --system dem-column file (one fit per sweep value).\n"
      "Fitted by one-step (tap-to-tap) residuals, GSL multifit_nlinear (trust region, Levenberg-Marquardt):\n"
      "  com-map: rho, gamma (P = pi T/tau fixed). State per tap: theta = P*phase_impact (rad), v = 2 omega V N/g with\n"
      "    omega = pi/tau and V = -v_impact of the next tap (the published scaling, g* = g/N); observables theta_next (rad), v_next (1)\n"
      "  holmes: alpha, gamma. phi = 2 pi phase_impact, v = 2 Omega V/g, Omega = 2 pi/T; observables phi_next (rad), v_next (1)\n"
      "  tapped-ball: e; tapped-ball-2e: e, e_launch (a_cm, tau_s, T_s, g_cm_s2 fixed; --free a_cm fits an effective\n"
      "    amplitude). State at a tap's start: h = com_y_start - rest height (cm), v = com_v_start (cm/s); observables\n"
      "    rise (cm), v_takeoff (cm/s), phase_impact (1), v_impact (cm/s), h_next (cm), v_next (cm/s)\n"
      "Fixed physical parameters come from the input's header (the DEM case); --set KEY=VALUE overrides them, in the\n"
      "DEM's units with the unit in the key: a_cm (cm), tau_s (s), T_s (s), g_cm_s2 (cm/s^2), e, N, min_flight_s (s).\n"
      "A unit-less key (a, tau, T, g, omega) is refused: the com-map's SI amplitude a (m) is a_cm/100.\n"
      "Output: one row per sweep value (or one row): status, parameters, standard errors, physical counterparts,\n"
      "residual RMS per observable, taps used, dof; the header and stdout state how the effective parameters scale\n"
      "with the physical ones. Exit 1 if a single fit does not converge or is singular; 2 on bad input.");
  sub->add_option("--model", f->model, "reduced model: com-map, holmes, tapped-ball, tapped-ball-2e")->required()->type_name("NAME");
  sub->add_option("--input", f->input, "section data: taps.dat (tapdyn dem) or a dem-column sweep file")->required()->type_name("FILE");
  sub->add_option("-o,--output", f->output, "fit table ('-' for stdout)")->default_str("-")->type_name("FILE");
  sub->add_option("--plot", f->plot, "draw the fitted parameters (sweep: against the sweep value, with error bars) into PNG")
      ->type_name("PNG");
  sub->add_option("--set", f->sets, "KEY=VALUE: a fixed physical parameter, with its unit in the key (a_cm, tau_s, T_s, "
                                     "g_cm_s2, e, N, min_flight_s); default: the input's case")
      ->type_name("KEY=VALUE");
  sub->add_option("--free", f->free, "also fit a parameter the model fixes from the case (tapped-ball: a_cm)")->type_name("NAME");
  sub->add_option("--fix", f->fixes, "NAME=VALUE: hold a fitted parameter at VALUE (its unit)")->type_name("NAME=VALUE");
  sub->add_option("--initial", f->initials, "NAME=VALUE: starting value (default: the physical conversion)")
      ->type_name("NAME=VALUE");
  sub->add_option("--sigma", f->sigmas, "OBS=VALUE: known noise of an observable (its unit); default: estimated, two-stage")
      ->type_name("OBS=VALUE");
  sub->add_option("--observables", f->observables, "comma-separated observables to compare (default: all of the model's)")
      ->type_name("LIST");
  sub->add_option("--skip", f->skip, "taps left out at the start of each run (a transient); default 0")->type_name("N");
  sub->add_option("--rest-height", f->options.rest_height_cm,
                  "com height of the resting column (cm), the tapped ball's h = 0; default: the first tap's com_y_start")
      ->type_name("CM");
  sub->add_option("--max-iterations", f->options.max_iterations, "trust-region iterations (default 200)")->type_name("N");
  return {sub, [f]() {
            app::FitRunConfig c;
            c.model = f->model;
            c.input = f->input;
            c.skip = f->skip;
            c.options = f->options;
            for (const auto& s : f->sets) {
              const Assignment a = parse_assignment(s, "--set");
              app::FitPhysical probe;
              app::set_physical(probe, a.name, a.value);  // names a unit-less or unknown key before reading
              c.sets.emplace_back(a.name, a.value);
            }
            c.options.free = f->free;
            for (const auto& s : f->fixes) {
              const Assignment a = parse_assignment(s, "--fix");
              c.options.fixed.emplace_back(a.name, a.value);
            }
            for (const auto& s : f->initials) {
              const Assignment a = parse_assignment(s, "--initial");
              c.options.initial.emplace_back(a.name, a.value);
            }
            for (const auto& s : f->sigmas) {
              const Assignment a = parse_assignment(s, "--sigma");
              c.options.sigma.emplace_back(a.name, a.value);
            }
            for (std::size_t at = 0; at < f->observables.size();) {
              const std::size_t comma = std::min(f->observables.find(',', at), f->observables.size());
              c.options.observables.push_back(f->observables.substr(at, comma - at));
              at = comma + 1;
            }
            app::validate(c.model, c.options);
            if (!f->plot.empty() && f->output == "-")
              throw InvalidArgument("--plot draws from the fit file; give -o FILE");
            check_distinct_paths({{f->output, "output file (-o)"}, {f->plot, "--plot"}}, {{f->input, "--input"}});
            check_writable(f->output, "output file (-o)");
            if (!f->plot.empty()) {
              check_writable(f->plot, "--plot");
              require_gnuplot();
            }
            const app::SectionData data = app::read_section_data(f->input);
            AtomicFile out(f->output);
            const app::FitRunSummary s = app::run_fit(c, data, Provenance{"fit", cli::command_line(), {}, {}}, out);
            // The summary goes to stdout, or to stderr when the table does.
            std::ostream& text = f->output == "-" ? std::cerr : std::cout;
            const bool single_failed = !s.sweep && s.fits.front().status != app::FitStatus::converged;
            if (single_failed) {
              out.discard();
              text << s.text;
              cli::inform("fit", "error: " + std::string(app::to_string(s.fits.front().status)) + ": " +
                                     s.fits.front().message + "; nothing written");
              return cli::exit_failure;
            }
            out.commit();
            text << s.text;
            if (f->output != "-") cli::inform("fit", "wrote " + f->output);
            if (!f->plot.empty()) {
              app::plot_fit(f->output, f->plot, s, "tapdyn fit --model " + c.model + ": " + f->input);
              cli::inform("fit", "wrote " + f->plot);
            }
            return cli::exit_ok;
          }};
}

const Registration register_fit{"fit", 95, add_fit};

}  // namespace tapdyn::tools
