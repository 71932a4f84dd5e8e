// SPDX-License-Identifier: MIT
// User systems against the built-ins (issue 17), side by side in one process, through the same
// analysis code the subcommands use: a Hénon Lyapunov spectrum (the inner loop of
// `sweep --lyapunov`) and Lorenz z = 27 section crossings (the inner loop of `poincare`), each
// with the built-in type, the compiled equation file and the interpreted one, interleaved,
// REPEAT times; median wall time. Also the first-use compile time and a cached second load.
// Usage: usersys_bench SOURCE_DIR [REPEAT]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"
#include "tapdyn/maps/henon.hpp"
#include "tapdyn/usersys/user_system.hpp"

using namespace tapdyn;
using clock_type = std::chrono::steady_clock;

template <class F>
double seconds(F&& f) {
  const auto t0 = clock_type::now();
  f();
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::filesystem::path dir = std::filesystem::path(argv[1]) / "data" / "systems";
  const int repeat = argc > 2 ? std::stoi(argv[2]) : 5;
  const auto cache = std::filesystem::temp_directory_path() / "tapdyn-usersys-bench-cache";
  std::filesystem::remove_all(cache);
  usersys::BuildOptions compiled{.backend = usersys::Backend::compiled, .cache_dir = cache, .compiler = ""};
  usersys::BuildOptions interp{.backend = usersys::Backend::interpreted, .cache_dir = cache, .compiler = ""};
  for (const char* f : {"henon.toml", "lorenz.toml"}) {
    const auto first = usersys::load_model(dir / f, compiled);
    double load2 = 0.0;
    bool hit = false;
    load2 = seconds([&] { hit = usersys::load_model(dir / f, compiled)->build().cache_hit; });
    std::printf("%-12s first use: compile %.3f s; second load %.4f s (cache hit %s)\n", f,
                first->build().compile_seconds, load2, hit ? "yes" : "no");
  }
  const usersys::UserMap<2> henon_c(usersys::load_model(dir / "henon.toml", compiled));
  const usersys::UserMap<2> henon_i(usersys::load_model(dir / "henon.toml", interp));
  const usersys::UserFlow<3> lorenz_c(usersys::load_model(dir / "lorenz.toml", compiled));
  const usersys::UserFlow<3> lorenz_i(usersys::load_model(dir / "lorenz.toml", interp));
  const analysis::LyapunovOptions lo{.iterations = 2'000'000};
  const Eigen::Vector2d h0(0.1, 0.1);
  const Eigen::Vector3d n(0, 0, 1);
  const int crossings = 5000;
  double sink = 0.0;
  const auto lyap = [&](const auto& m) { sink += analysis::lyapunov_spectrum(m, h0, lo).exponents(0); };
  const auto section = [&](const auto& fl) {
    const flows::PoincareMap<std::decay_t<decltype(fl)>> pm(fl, n, 27.0);
    Eigen::Vector3d x(1, 1, 27);
    for (int k = 0; k < crossings; ++k) x = pm(x);
    sink += x(0);
  };
  std::vector<double> lb, lc, li, pb, pc, pi;
  for (int r = 0; r < repeat; ++r) {
    lb.push_back(seconds([&] { lyap(maps::HenonMap{}); }));
    lc.push_back(seconds([&] { lyap(henon_c); }));
    li.push_back(seconds([&] { lyap(henon_i); }));
    pb.push_back(seconds([&] { section(flows::Lorenz{}); }));
    pc.push_back(seconds([&] { section(lorenz_c); }));
    pi.push_back(seconds([&] { section(lorenz_i); }));
  }
  std::printf("# median of %d interleaved runs (s) and ratio to the built-in\n", repeat);
  std::printf("henon lyapunov 2e6 it   built-in %.4f  compiled %.4f (%.3f)  interpreted %.4f (%.3f)\n", median(lb),
              median(lc), median(lc) / median(lb), median(li), median(li) / median(lb));
  std::printf("lorenz %d crossings   built-in %.4f  compiled %.4f (%.3f)  interpreted %.4f (%.3f)\n", crossings,
              median(pb), median(pc), median(pc) / median(pb), median(pi), median(pi) / median(pb));
  std::printf("(checksum %g)\n", sink);
  std::filesystem::remove_all(cache);
  return 0;
}
