// SPDX-License-Identifier: MIT
// tapdyn validate: the DEM column against its reduced maps over a case key (lib/app validate).
#include <filesystem>
#include <iostream>
#include <memory>

#include "subcommands.hpp"
#include "tapdyn/app/validate.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/dem/case.hpp"

namespace tapdyn::tools {

cli::Subcommand add_validate(CLI::App& app) {
  struct Flags {
    app::ValidateConfig config;
    std::string case_file, param, models = "com-map,holmes,tapped-ball,tapped-ball-2e", dir;
    std::vector<std::string> sets;
    bool plot = false;
  };
  auto f = std::make_shared<Flags>();
  auto* sub = app.add_subcommand("validate", "the DEM column against its reduced maps: orbit diagrams, first flip, "
                                             "one-step error, lambda1 vs DEM divergence");
  sub->footer("Example: tapdyn validate --case data/cases/fig5.toml --param amplitude=0.1:0.6:51 -o out/validate --plot\n"
              "Units: the case's (cm, g, s); --param values may carry a unit (0.1cm, 1mm, 0.001m; ms; Hz).\n"
              "Models: com-map (published conversion gamma = 2 omega^2 a (1 + e) N / g, Blackmore et al., Physica D\n"
              "273-274, 14 (2014)), holmes (gamma = 2 omega^2 a (1 + e) / g, omega = 2 pi f), tapped-ball (exact, e of the\n"
              "case), tapped-ball-2e (e_launch = e of the case, landing restitution --landing-e). Observable: rise of\n"
              "the centre of mass per tap (cm). Writes dem_orbits.dat, models_orbits.dat, summary.dat, report.md\n"
              "(and validation.png) into DIR, all together. Exit 1 if a DEM run failed. Method: docs/validation.md.");
  sub->add_option("--case", f->case_file, "DEM case file (TOML; floor = \"periodic\")")->required()->type_name("FILE");
  sub->add_option("--set", f->sets, "KEY=VALUE: override a case key, in the case's units (cm, g, s) (repeatable)")->type_name("KEY=VALUE");
  sub->add_option("--param", f->param, "swept case key and grid KEY=FROM:TO:COUNT (amplitude in cm, or with a unit: 0.1cm)")
      ->required()
      ->type_name("KEY=FROM:TO:COUNT");
  sub->add_option("--model", f->models, "model families, comma-separated: com-map, holmes, tapped-ball, tapped-ball-2e")
      ->capture_default_str()
      ->type_name("M[,M2,...]");
  sub->add_option("-o,--output", f->dir, "output directory (created if missing)")->required()->type_name("DIR");
  sub->add_flag("--plot", f->plot, "also draw validation.png: the DEM's orbit diagram beside the models'");
  app::ValidateConfig& c = f->config;
  sub->add_option("--taps", c.taps, "DEM taps per value")->capture_default_str();
  sub->add_option("--transient", c.transient, "DEM taps left out of period detection, plots and errors")->capture_default_str();
  sub->add_option("--trial-taps", c.trial_taps,
                  "the DEM time-step rule's trial run covers tap_start + this many taps (0: the whole run; the overlap "
                  "guard watches every step of every run)")
      ->capture_default_str();
  sub->add_option("--model-transient", c.model_transient, "model iterations before its orbit is recorded")->capture_default_str();
  sub->add_option("--max-period", c.period.max_period, "largest period detected")->capture_default_str();
  sub->add_option("--period-tolerance", c.period.tolerance, "DEM period detection: tolerance per section variable on physical scales (d, a pi/tau, 1); docs/validation.md")
      ->capture_default_str();
  sub->add_option("--flip-tolerance", c.flip_tolerance, "flips are refined until the bracket is this fraction of its upper end")
      ->capture_default_str();
  sub->add_option("--flip-points", c.flip_points, "DEM runs per refinement round (in parallel)")->capture_default_str();
  sub->add_option("--flip-rounds", c.flip_rounds, "largest number of refinement rounds")->capture_default_str();
  sub->add_option("--holdout", c.holdout, "fraction of each run's taps after the transient held back for the one-step error")
      ->capture_default_str();
  sub->add_option("--divergence-values", c.divergence_values, "grid values with a perturbed twin DEM run")->capture_default_str();
  sub->add_option("--divergence-shift", c.divergence_shift, "twin run: added to every sphere's initial velocity (cm/s)")
      ->capture_default_str();
  sub->add_option("--divergence-taps", c.divergence_taps, "taps of a twin pair")->capture_default_str();
  sub->add_option("--fit-values", c.fit_values,
                  "grid values fitted (tapdyn fit's least squares, app/fit.hpp) for the '(fitted)' rows; 0: no fitted rows")
      ->capture_default_str();
  sub->add_option("--landing-e", c.landing_e, "tapped-ball-2e: restitution of a flying ball's impacts (1; no fit)")
      ->capture_default_str();
  sub->add_option("--threads", c.threads, "OpenMP threads (0: all cores)")->capture_default_str();
  return {sub, [f]() {
            app::ValidateConfig& cfg = f->config;
            cfg.base = dem::load_case(f->case_file);
            for (const auto& s : f->sets) dem::apply_setting(cfg.base, s);
            // The case's title describes the file; say what --set changed (a 1-sphere run of the
            // 20-sphere Fig. 5 case must not be titled "20 spheres" alone in the picture and report).
            if (!f->sets.empty()) {
              std::string changed;
              for (const auto& s : f->sets) changed += (changed.empty() ? "" : ", ") + s;
              cfg.base.title += " [--set " + changed + "]";
            }
            cfg.param = app::parse_case_range(f->param, "--param");
            cfg.models.clear();
            std::size_t at = 0;
            while (at <= f->models.size()) {
              const auto comma = f->models.find(',', at);
              const std::string m = f->models.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
              if (!m.empty()) cfg.models.push_back(m);
              if (comma == std::string::npos) break;
              at = comma + 1;
            }
            app::validate(cfg);
            if (f->plot) require_gnuplot();
            check_output_directory(f->dir);
            const app::ValidationResult r = app::run_validation(cfg);
            const auto files = app::write_validation(cfg, r, Provenance{"validate", cli::command_line(), {}, {}}, f->dir, f->plot);
            std::cout << app::validation_table(cfg, r);
            for (const auto& file : files) cli::inform("validate", "wrote " + file);
            cli::inform("validate", std::to_string(r.dem.dem_runs) + " DEM runs, " + std::to_string(r.dem.particle_steps) +
                                        " particle-steps, wall " + std::to_string(r.wall_seconds) + " s");
            const auto failed = app::failed_run_lines(cfg, r);
            for (const auto& line : failed) std::cerr << "tapdyn validate: DEM run failed at " << line << '\n';
            return failed.empty() ? cli::exit_ok : cli::exit_failure;
          }};
}

const Registration register_validate{"validate", 95, add_validate};

}  // namespace tapdyn::tools
