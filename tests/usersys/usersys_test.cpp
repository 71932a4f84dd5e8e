// SPDX-License-Identifier: MIT
// User systems (issue 17): equation files against the built-in systems, exact derivatives
// against finite differences, compiled against interpreted evaluation, the cache, errors,
// and the XPPAUT .ode subset.
#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "support/catch.hpp"
#include "tapdyn/analysis/lyapunov.hpp"
#include "tapdyn/core/error.hpp"
#include "tapdyn/core/jacobian.hpp"
#include "tapdyn/flows/integrate.hpp"
#include "tapdyn/flows/poincare.hpp"
#include "tapdyn/flows/systems.hpp"
#include "tapdyn/maps/catalogue.hpp"
#include "tapdyn/usersys/user_system.hpp"

using namespace tapdyn;
using namespace tapdyn::usersys;

namespace {

const std::filesystem::path systems_dir = std::filesystem::path(TAPDYN_SOURCE_DIR) / "data" / "systems";

/// A fresh cache directory per test binary run (under the build tree).
BuildOptions options(Backend b) {
  BuildOptions o;
  o.backend = b;
  o.cache_dir = std::filesystem::path(TAPDYN_BINARY_DIR) / "usersys-cache";
  return o;
}

std::shared_ptr<const Model> load(const std::string& file, Backend b = Backend::compiled) {
  return load_model(systems_dir / file, options(b));
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no exception)";
}

std::string parse_message(std::string_view text, std::string_view format = "toml") {
  return message_of([&] { (void)parse_system_text(text, "test." + std::string(format), format); });
}

/// Iterates built-in and user map side by side; returns the largest |difference| (0 if identical).
template <class B, class U>
double max_orbit_difference(const B& builtin, const U& user, typename B::State x, long long steps) {
  typename U::State y = x;
  double d = 0.0;
  for (long long k = 0; k < steps; ++k) {
    x = builtin(x);
    y = user(y);
    for (int i = 0; i < x.size(); ++i) {
      if (x(i) != y(i)) d = std::max(d, std::abs(x(i) - y(i)));
      if (std::isnan(x(i)) != std::isnan(y(i))) return std::numeric_limits<double>::infinity();
    }
  }
  return d;
}

constexpr long long orbit_steps = 1000;  // the issue's target: 10^3 steps

}  // namespace

TEST_CASE("user maps give the built-in orbits byte for byte", "[physics]") {
  const Backend backend = GENERATE(Backend::compiled, Backend::interpreted);
  CAPTURE(to_string(backend));
  SECTION("henon") {
    const UserMap<2> u(load("henon.toml", backend));
    CHECK(max_orbit_difference(maps::HenonMap{}, u, Eigen::Vector2d(0.1, 0.1), orbit_steps) == 0.0);
  }
  SECTION("com-map") {
    const UserMap<2> u(load("com_map.toml", backend));
    CHECK(max_orbit_difference(maps::ComMap{}, u, Eigen::Vector2d(1.0, 0.5), orbit_steps) == 0.0);
    maps::ComMap b;
    b.gamma = 10.0;
    UserMap<2> u2 = u;
    u2.set("gamma", 10.0);
    CHECK(max_orbit_difference(b, u2, Eigen::Vector2d(1.0, 0.5), orbit_steps) == 0.0);
  }
  SECTION("holmes") {
    const UserMap<2> u(load("holmes.toml", backend));
    CHECK(max_orbit_difference(maps::HolmesMap{}, u, Eigen::Vector2d(1.0, 6.0), orbit_steps) == 0.0);
  }
  SECTION("standard") {
    const UserMap<2> u(load("standard.toml", backend));
    CHECK(max_orbit_difference(maps::StandardMap{}, u, Eigen::Vector2d(1.0, 0.5), orbit_steps) == 0.0);
  }
  SECTION("logistic") {
    const UserMap<1> u(load("logistic.toml", backend));
    CHECK(max_orbit_difference(maps::LogisticMap{}, u, Eigen::Matrix<double, 1, 1>(0.3), orbit_steps) == 0.0);
  }
  SECTION("lozi") {
    const UserMap<2> u(load("lozi.toml", backend));
    CHECK(max_orbit_difference(maps::LoziMap{}, u, Eigen::Vector2d(0.1, 0.1), orbit_steps) == 0.0);
  }
  SECTION("ikeda") {
    const UserMap<2> u(load("ikeda.toml", backend));
    CHECK(max_orbit_difference(maps::IkedaMap{}, u, Eigen::Vector2d(0.1, 0.1), orbit_steps) == 0.0);
  }
  SECTION("delayed logistic") {
    const UserMap<2> u(load("delayed_logistic.toml", backend));
    CHECK(max_orbit_difference(maps::DelayedLogisticMap{}, u, Eigen::Vector2d(0.1, 0.2), orbit_steps) == 0.0);
  }
}

namespace {
template <class B, class U>
void check_flow_matches(const B& builtin, const U& user, typename B::State x0, double t_end) {
  // Same right-hand side bit for bit at random points, then the same adaptive orbit.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-10.0, 10.0);
  for (int k = 0; k < 100; ++k) {
    typename B::State x;
    for (int i = 0; i < x.size(); ++i) x(i) = d(rng);
    const double t = d(rng);
    typename B::State fb, fu;
    builtin(x, fb, t);
    user(x, fu, t);
    for (int i = 0; i < x.size(); ++i) CHECK(fb(i) == fu(i));
  }
  typename B::State xb = x0, xu = x0;
  flows::detail::integrate_to(builtin, xb, 0.0, t_end, {});
  flows::detail::integrate_to(user, xu, 0.0, t_end, {});
  for (int i = 0; i < x0.size(); ++i) CHECK(xb(i) == xu(i));
}
}  // namespace

TEST_CASE("user flows give the built-in right-hand sides and orbits", "[physics]") {
  const Backend backend = GENERATE(Backend::compiled, Backend::interpreted);
  CAPTURE(to_string(backend));
  // t_end: about 10^3 adaptive steps of dopri5 at the default tolerances 1e-10.
  check_flow_matches(flows::Lorenz{}, UserFlow<3>(load("lorenz.toml", backend)), Eigen::Vector3d(1, 1, 1), 20.0);
  check_flow_matches(flows::Rossler{}, UserFlow<3>(load("rossler.toml", backend)), Eigen::Vector3d(1, 1, 0), 100.0);
  check_flow_matches(flows::Duffing{}, UserFlow<2>(load("duffing.toml", backend)), Eigen::Vector2d(1, 0), 100.0);
  check_flow_matches(flows::Pendulum{}, UserFlow<2>(load("pendulum.toml", backend)), Eigen::Vector2d(0.2, 0), 100.0);
  check_flow_matches(flows::HenonHeiles{}, UserFlow<4>(load("henon_heiles.toml", backend)),
                     Eigen::Vector4d(0, 0.1, 0.4, 0), 50.0);
  const UserFlow<2> duffing(load("duffing.toml", backend));
  CHECK(duffing.period() == flows::Duffing{}.period());
}

TEST_CASE("symbolic Jacobians agree with central differences at random points", "[conformance]") {
  // Central differences with h = cbrt(eps) max(1, |x|) are good to ~eps^(2/3) ~ 4e-11 relative
  // (lib/core/jacobian.hpp); rtol 1e-6 and atol 1e-7 (house style) allow for curvature yet catch a
  // wrong sign, factor or index. Points avoid the switching lines of piecewise systems.
  constexpr double rtol = 1e-6, atol = 1e-7;
  const std::string file = GENERATE(as<std::string>{}, "henon.toml", "com_map.toml", "holmes.toml", "standard.toml",
                                    "logistic.toml", "lozi.toml", "ikeda.toml", "delayed_logistic.toml", "lorenz.toml",
                                    "rossler.toml", "duffing.toml", "pendulum.toml", "henon_heiles.toml");
  CAPTURE(file);
  const auto model = load(file);
  const int n = model->dimension(), m = model->parameter_count();
  std::vector<double> p = default_parameters(model->spec());
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (auto& v : x) v = d(rng);
    if (file == "com_map.toml") x[0] = 0.25 + 0.5 * (x[0] + 2.0), x[1] = 0.1 * x[1];  // th + v inside (0, pi)
    if (file == "lozi.toml" && std::abs(x[0]) < 0.01) continue;
    double t = d(rng);
    std::vector<double> j(static_cast<std::size_t>(n * n)), jp(static_cast<std::size_t>(n * m)), jt(static_cast<std::size_t>(n));
    model->jacobian(x.data(), p.data(), t, j.data());
    model->parameter_jacobian(x.data(), p.data(), t, jp.data());
    model->time_derivative(x.data(), p.data(), t, jt.data());
    std::vector<double> fp(static_cast<std::size_t>(n)), fm(static_cast<std::size_t>(n));
    const auto check = [&](const std::vector<double>& exact, std::size_t stride, std::size_t col, auto perturb) {
      double h = 0.0;
      perturb(+1, h);
      model->f(x.data(), p.data(), t, fp.data());
      perturb(-1, h);
      model->f(x.data(), p.data(), t, fm.data());
      perturb(0, h);
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        const double fd = (fp[i] - fm[i]) / (2 * h);
        const double ex = exact[i * stride + col];
        CAPTURE(trial, i, col, ex, fd);
        CHECK(std::abs(ex - fd) <= atol + rtol * std::abs(fd));
      }
    };
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
      const double x0 = x[k];
      check(j, static_cast<std::size_t>(n), k, [&](int s, double& h) {
        h = cbrt_eps * std::max(1.0, std::abs(x0));
        x[k] = x0 + s * h;
      });
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(m); ++k) {
      const double p0 = p[k];
      check(jp, static_cast<std::size_t>(m), k, [&](int s, double& h) {
        h = cbrt_eps * std::max(1.0, std::abs(p0));
        p[k] = p0 + s * h;
      });
    }
    const double t0 = t;
    check(jt, 1, 0, [&](int s, double& h) {
      h = cbrt_eps * std::max(1.0, std::abs(t0));
      t = t0 + s * h;
    });
  }
}

TEST_CASE("user maps satisfy the analyses' concepts and give the built-in Lyapunov spectra", "[physics]") {
  static_assert(iterated_map<UserMap<2>> && has_jacobian<UserMap<2>> && has_periods<UserMap<2>> &&
                has_pieces<UserMap<2>>);
  static_assert(flows::vector_field<UserFlow<3>> && flows::has_flow_jacobian<UserFlow<3>>);
  static_assert(jacobian_source<UserMap<2>>() == JacobianSource::analytic);
  const UserMap<2> u(load("henon.toml"));
  const analysis::LyapunovOptions o{.iterations = 100000};
  const auto rb = analysis::lyapunov_spectrum(maps::HenonMap{}, Eigen::Vector2d(0.1, 0.1), o);
  const auto ru = analysis::lyapunov_spectrum(u, Eigen::Vector2d(0.1, 0.1), o);
  REQUIRE(ru.status == Status::ok);
  // Same orbit bit for bit; the Jacobian entries differ at most in rounding order, so the
  // exponents agree far below their standard errors (~1e-3): asserted to 1e-12.
  for (int i = 0; i < 2; ++i) CHECK_THAT(ru.exponents(i), Catch::Matchers::WithinAbs(rb.exponents(i), 1e-12));
  // Exact identity: Σλ = ln|det J| = ln 0.3.
  CHECK_THAT(ru.exponents.sum(), Catch::Matchers::WithinAbs(std::log(0.3), 1e-10));
}

TEST_CASE("a user flow's Poincaré section agrees with the built-in Lorenz", "[physics]") {
  const UserFlow<3> u(load("lorenz.toml"));
  const Eigen::Vector3d n(0, 0, 1);
  const flows::PoincareMap pb(flows::Lorenz{}, n, 27.0);
  const flows::PoincareMap pu(u, n, 27.0);
  Eigen::Vector3d xb(1, 1, 27), xu = xb;
  for (int k = 0; k < 50; ++k) {
    xb = pb(xb);
    xu = pu(xu);
  }
  for (int i = 0; i < 3; ++i) CHECK(xb(i) == xu(i));  // same right-hand side bit for bit
}

TEST_CASE("compiled objects are cached and reused", "[unit]") {
  const auto dir = std::filesystem::path(TAPDYN_BINARY_DIR) / "usersys-cache-test";
  std::filesystem::remove_all(dir);
  BuildOptions o;
  o.backend = Backend::compiled;
  o.cache_dir = dir;
  const auto first = load_model(systems_dir / "henon.toml", o);
  CHECK(first->build().backend == Backend::compiled);
  CHECK_FALSE(first->build().cache_hit);
  CHECK(first->build().compile_seconds > 0.0);
  const auto second = load_model(systems_dir / "henon.toml", o);
  CHECK(second->build().cache_hit);
  CHECK(second->build().compile_seconds == 0.0);
  CHECK(second->build().key == first->build().key);
  // Concurrent first uses of a new key: every thread gets a working object.
  std::filesystem::remove_all(dir);
  std::vector<std::thread> threads;
  std::vector<double> results(4, 0.0);
  for (std::size_t k = 0; k < results.size(); ++k)
    threads.emplace_back([&, k] {
      const UserMap<2> u(load_model(systems_dir / "henon.toml", o));
      results[k] = u(Eigen::Vector2d(0.1, 0.1))(0);
    });
  for (auto& t : threads) t.join();
  for (double r : results) CHECK(r == maps::HenonMap{}(Eigen::Vector2d(0.1, 0.1))(0));
  // No temporaries left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir / "usersys")) {
    const std::string name = e.path().filename().string();
    CAPTURE(name);
    CHECK((name.ends_with(".so") || name.ends_with(".cpp")));
  }
}

TEST_CASE("no compiler: the interpreter is used with a note", "[unit]") {
  BuildOptions o = options(Backend::automatic);
  o.compiler = "tapdyn-no-such-compiler";
  o.cache_dir = std::filesystem::path(TAPDYN_BINARY_DIR) / "usersys-cache-none";
  const auto m = load_model(systems_dir / "henon.toml", o);
  CHECK(m->build().backend == Backend::interpreted);
  CHECK(m->build().note.find("tapdyn-no-such-compiler") != std::string::npos);
  o.backend = Backend::compiled;
  CHECK_THROWS_AS(load_model(systems_dir / "henon.toml", o), InvalidArgument);
}

namespace {
constexpr std::string_view good_header = R"(name = "t"
kind = "map"
equations = '''
x' = a*x
'''
[[variable]]
name = "x"
[[parameter]]
name = "a"
default = 0.5
interval = "(0, 1]"
)";
}  // namespace

TEST_CASE("equation-file errors are one line with file, line and column", "[unit]") {
  CHECK_NOTHROW(parse_system_text(good_header, "t.toml", "toml"));
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = a*(x + \n'''\n[[variable]]\nname = \"x\"\n[[parameter]]\nname=\"a\"\ndefault=1\n") ==
        "test.toml:4:13: expected a number, a name, a function call or '(', found end of line");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = q*x\n'''\n[[variable]]\nname = \"x\"\n") ==
        "test.toml:4:6: unknown symbol 'q'; known: x, pi");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = y\n'''\n[[variable]]\nname = \"x\"\n[[variable]]\nname = \"y\"\n") ==
        "test.toml:9:8: variable 'y' is used but not defined: no equation y' = ...");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = x/c\n'''\n[[variable]]\nname = \"x\"\n[[parameter]]\nname = \"c\"\ndefault = 0\n") ==
        "test.toml:4:7: division by c, which is zero at these parameters (c = 0)");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = a*x\n'''\n[[variable]]\nname = \"x\"\n[[parameter]]\nname = \"a\"\ndefault = 2\ninterval = \"(0, 1]\"\n") ==
        "test.toml:10:11: parameter a default 2 is outside its interval (0, 1]");
  CHECK(parse_message("name = \"t\"\nkind = \"flow\"\nequations = '''\ndx/dt = sin(x, 2)\n'''\n[[variable]]\nname = \"x\"\n") ==
        "test.toml:4:9: sin takes 1 argument, given 2");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = x\n'''\nbogus = 1\n[[variable]]\nname = \"x\"\n")
            .starts_with("test.toml:6:9: unknown key 'bogus'"));
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = t\n'''\n[[variable]]\nname = \"x\"\n") ==
        "test.toml:4:6: 't' is not defined in a map (maps have no time)");
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = b\nb = c\nc = b\n'''\n[[variable]]\nname = \"x\"\n")
            .find("depends on itself") != std::string::npos);
  CHECK(parse_message("name = \"t\nkind") .starts_with("test.toml:1:"));
  // Parameters set at run time are checked too.
  UserMap<1> u(make_model(parse_system_text(good_header, "t.toml", "toml"), options(Backend::interpreted)));
  CHECK(message_of([&] { u.set("a", 1.5); }) == "t parameter a = 1.5; must be in (0, 1]");
  CHECK(message_of([&] { u.set("zz", 1.5); }) == "unknown parameter 'zz' of t; known: a");
  CHECK(u.get("a") == 0.5);
}

TEST_CASE("generated code contains no user text outside checked identifiers and numbers", "[unit]") {
  // Names that are not identifiers are refused before any code exists.
  CHECK(parse_message("name = \"t\"\nkind = \"map\"\nequations = '''\nx' = x\n'''\n[[variable]]\nname = \"x\\\"); system(\\\"rm\"\n")
            .find("not an identifier") != std::string::npos);
  // A description, reference and help with C++ in them never reach the source.
  const std::string text = std::string(R"(name = "evil"
kind = "map"
description = "*/ #include <cstdlib> int x = system(\"echo pwned\"); /*"
reference = "\"); abort(); //"
equations = '''
x' = a*x   # comment */ system("x")
'''
[[variable]]
name = "x"
[[parameter]]
name = "a"
default = 0.5
help = "*/ system(\"y\"); /*"
)");
  const SystemSpec s = parse_system_text(text, "evil.toml", "toml");
  const std::string src = generate_source(s, derive(s), "0123456789abcdef");
  CHECK(src.find("system") == std::string::npos);
  CHECK(src.find("pwned") == std::string::npos);
  CHECK(src.find("abort") == std::string::npos);
  CHECK(src.find("out[0] = (p[0] * x[0]);") != std::string::npos);
}

TEST_CASE("XPPAUT .ode files: the common subset is read, the rest refused with the line", "[unit]") {
  const std::string lorenz = R"(# Lorenz (10, 28, 8/3)
par sigma=10, rho=28, beta=2.6666666666666667
init x=1, y=1, z=1
x'=sigma*(y-x)
y'=x*(rho-z)-y
z'=x*y-beta*z
@ meth=83dp, tol=1e-10, atoler=1e-10, dt=0.01, total=1000, trans=100, maxstor=2000000, bound=1000
@ poimap=section, poivar=z, poipln=27, poisgn=1
@ output=out.dat
done
)";
  const SystemSpec s = parse_system_text(lorenz, "lorenz.ode", "ode");
  CHECK(s.kind == usersys::SystemKind::flow);
  REQUIRE(s.variables.size() == 3);
  CHECK(s.variables[2].name == "z");
  CHECK(s.variables[0].initial == 1.0);
  CHECK(s.parameters[2].default_value == 8.0 / 3.0);
  REQUIRE(s.notes.size() == 1);
  CHECK(s.notes[0].starts_with("ignored XPPAUT @ options: meth=83dp"));
  const UserFlow<3> u(make_model(s, options(Backend::compiled)));
  Eigen::Vector3d x(1.5, -2.0, 20.0), fb, fu;
  flows::Lorenz{}(x, fb, 0.0);
  u(x, fu, 0.0);
  CHECK(fb == fu);
  // Its z = 27 crossings are the built-in's (same right-hand side bit for bit).
  const flows::PoincareMap pb(flows::Lorenz{}, Eigen::Vector3d(0, 0, 1), 27.0);
  const flows::PoincareMap pu(u, Eigen::Vector3d(0, 0, 1), 27.0);
  Eigen::Vector3d cb(1, 1, 27), cu = cb;
  for (int k = 0; k < 20; ++k) {
    cb = pb(cb);
    cu = pu(cu);
  }
  CHECK(cb == cu);

  // Maps, aux, derived constants, numbers, x(0)=, forward references.
  const SystemSpec m = parse_system_text(R"(# a map
number two=2
!b2=b*two
x(t+1) = y + c
y(t+1) = b2*x
c = a*0
p a=1.4 b=0.15
x(0)=0.1
init y
)", "m.ode", "ode");
  CHECK(m.kind == usersys::SystemKind::map);
  CHECK(m.variables[0].initial == 0.1);
  CHECK(m.variables[1].initial == 0.0);
  CHECK(m.aux_names.size() == 3);

  CHECK(parse_message("x'=x\nmarkov z 2\n", "ode") ==
        "test.ode:2:1: 'markov z 2': 'markov' is not supported (supported: par/p, init/i, x'=, dx/dt=, x(t+1)=, x(0)=, "
        "aux, !name=, number, name=expr, f(u,v)=expr, @ options (ignored), # comments, done)");
  // One-line functions are expanded at their calls; unknown ones are refused.
  const SystemSpec fn = parse_system_text("f(u,v)=u^2-v\nx'=f(x,1)+f(2,x)\n", "f.ode", "ode");
  CHECK(to_text(fn.equations[0]) == "(((x^2) - 1) + ((2^2) - x))");
  CHECK(to_text(parse_system_text("x'=if(x<1)then(x)else(-x)\n", "i.ode", "ode").equations[0]) ==
        "if((x < 1), x, (-x))");
  CHECK(parse_message("x'=g(x)\n", "ode").starts_with("test.ode:1:4: unknown function 'g'; known: sin"));
  CHECK(parse_message("x'=x+q\n", "ode") == "test.ode:1:6: unknown symbol 'q'; known: x, t, pi");
  CHECK(parse_message("p a=b\nx'=a*x\n", "ode").starts_with("test.ode:1:3: 'a=b': expected a number"));
  CHECK(parse_message("x'=x*(1\n", "ode") == "test.ode:1:8: expected ')', found end of line");
}

TEST_CASE("XPPAUT .ode files: units in '# tapdyn: units NAME = UNITS' comments", "[unit]") {
  const SystemSpec s = parse_system_text("par a=2, b=1\n# tapdyn: units a = 1/s\n#tapdyn: units x = cm\nx'=-a*x+b\n",
                                         "u.ode", "ode");
  CHECK(s.parameters[0].units == "1/s");
  CHECK(s.parameters[1].units == "unspecified");
  CHECK(s.variables[0].units == "cm");
  // Errors name line and column (1-based): an unknown name at the name ("q" is the 17th character), a
  // malformed comment at "tapdyn:".
  CHECK(parse_message("par a=2\n# tapdyn: units q = cm\nx'=-a*x\n", "ode") ==
        "test.ode:2:17: units for 'q', which is neither a parameter nor a variable");
  CHECK(parse_message("par a=2\n  # tapdyn: colour a = red\nx'=-a*x\n", "ode")
            .starts_with("test.ode:2:5: '# tapdyn: colour a = red': expected '# tapdyn: units NAME = UNITS'"));
  // Ordinary comments stay comments.
  CHECK_NOTHROW(parse_system_text("par a=2\n# units are seconds\nx'=-a*x\n", "u.ode", "ode"));
}

TEST_CASE("XPPAUT's own example files", "[unit]") {
  const std::filesystem::path dir = "/usr/share/doc/xppaut/examples/ode";
  if (!std::filesystem::exists(dir)) {
    WARN("SKIPPED: xppaut examples not installed (apt-get install xppaut)");
    return;
  }
  // Read as they are (del_log.ode: @ meth=discrete makes it a map).
  for (const char* f : {"lo.ode", "lorenz.ode", "rossler.ode", "del_log.ode", "torus.ode", "fhn.ode", "ml1.ode"}) {
    CAPTURE(f);
    if (!std::filesystem::exists(dir / f)) continue;
    const SystemSpec s = load_system_file(dir / f);
    CHECK(s.variables.size() >= 2);
    const auto model = make_model(s, options(Backend::interpreted));
    CHECK(model->dimension() == static_cast<int>(s.variables.size()));
  }
  CHECK(load_system_file(dir / "del_log.ode").kind == usersys::SystemKind::map);
  // Outside the subset: the line and what is not supported.
  const std::string kepler = message_of([&] { (void)load_system_file(dir / "kepler.ode"); });
  CHECK(kepler.find("kepler.ode:8:1: 'markov z 2': 'markov' is not supported") != std::string::npos);
  const std::string vdp = message_of([&] { (void)load_system_file(dir / "vdp.ode"); });
  CHECK(vdp.find("vdp.ode:7:1: 'bndry x-x'': 'bndry' is not supported") != std::string::npos);
  // Morris-Lecar: one-line functions, forward references, v(0)= initial data.
  const SystemSpec ml = load_system_file(dir / "ml1.ode");
  REQUIRE(ml.variables.size() == 2);
  CHECK(ml.variables[0].initial == 0.05);
}
