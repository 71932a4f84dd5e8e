// SPDX-License-Identifier: MIT
// libFuzzer target: the case-file readers (toml++ underneath). Any input must give a case or a
// tapdyn::Error (InvalidArgument, IoError) naming what is wrong; anything else (another
// exception, a crash, a sanitizer report, a hang) is a defect.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "tapdyn/core/error.hpp"
#include "tapdyn/dem/case.hpp"
#include "tapdyn/hamiltonian/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The readers take a path: the input goes to one scratch file per process.
  static const std::string path = "/tmp/tapdyn_fuzz_case_" + std::to_string(::getpid()) + ".toml";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const tapdyn::dem::DemCase c = tapdyn::dem::load_case(path);
    (void)tapdyn::dem::build(c);  // the checks of the values, too
  } catch (const tapdyn::Error&) {
  }
  try {
    (void)tapdyn::hamiltonian::read_case_file(path);
  } catch (const tapdyn::Error&) {
  }
  return 0;
}
