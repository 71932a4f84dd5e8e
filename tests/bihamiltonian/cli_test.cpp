// SPDX-License-Identifier: MIT
// tapdyn bihamiltonian as a user meets it: help, a run with a data file, FAIL exit, bad input.
#include <filesystem>
#include <fstream>

#include "support/files.hpp"
#include "support/catch.hpp"
#include "tapdyn/core/table.hpp"
#include "support/run.hpp"

using namespace tapdyn::testing;
namespace fs = std::filesystem;

TEST_CASE("bihamiltonian --help lists the systems and exits 0", "[unit]") {
  const auto r = run_tapdyn("bihamiltonian --help");
  CHECK(r.status == 0);
  for (const char* s : {"toda", "calogero-moser", "kdv", "harmonic-chain", "vortices", "magnets", "Example", "--samples"}) {
    CAPTURE(s);
    CHECK(r.out.find(s) != std::string::npos);
  }
}

TEST_CASE("bihamiltonian --system toda --n 6 --samples 20 writes the table with provenance and exits 0", "[unit]") {
  TempDir d("bih_toda");
  const std::string out = d.file("toda.tsv");
  const auto r = run_tapdyn("bihamiltonian --system toda --n 6 --samples 20 -o '" + out + "'");
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find("every check passed") != std::string::npos);
  REQUIRE(fs::exists(out));
  const auto t = tapdyn::read_table_text(out);
  CHECK(t.columns == std::vector<std::string>{"check", "subject", "residual", "tolerance", "verdict"});
  bool has_system = false, has_origin = false;
  for (const auto& h : t.header) {
    has_system = has_system || h.find("system = toda") != std::string::npos;
    has_origin = has_origin || h.find("tolerance of jacobi") != std::string::npos;
  }
  CHECK(has_system);
  CHECK(has_origin);
  std::istringstream body(t.body);
  std::string line;
  int rows = 0;
  while (std::getline(body, line)) {
    if (line.empty()) continue;
    ++rows;
    CHECK(line.find("PASS") != std::string::npos);
  }
  // 2 skew + 2 jacobi + 1 compatibility + 5 lenard + 30 involution + 6 conservation
  CHECK(rows == 46);
}

TEST_CASE("bihamiltonian exits 1 when a check fails (the broken Toda bracket)", "[unit]") {
  const auto r = run_tapdyn("bihamiltonian --system toda --n 4 --samples 3 --quadratic-half 0.6 --no-trajectory");
  CHECK(r.status == 1);
  CHECK(r.out.find("FAIL") != std::string::npos);
}

TEST_CASE("bihamiltonian: bad input is one line, exit 2, no file", "[unit]") {
  TempDir d("bih_bad");
  const std::string out = d.file("out.tsv");
  check_refused({
      {"--system fluid", "unknown system 'fluid'"},
      {"--system toda --n 1", "n = 1"},
      {"--samples 0", "samples = 0"},
      {"--seed -3", "seed = -3"},
      {"--system kdv --length -1", "length = -1"},
      {"--system calogero-moser --coupling 0", "coupling = 0"},
      {"--system kdv --quadratic-half 0.6", "--quadratic-half applies to --system toda only"},
      {"--bogus", "bogus"},
  }, out, "bihamiltonian ");
}
