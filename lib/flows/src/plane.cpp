// SPDX-License-Identifier: MIT
// Parsing a section plane given as a linear equation in the variables (`--plane z=27`).
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"
#include "tapdyn/flows/catalogue.hpp"

namespace tapdyn::flows {

namespace {
std::string variable_list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
  return s;
}
}  // namespace

Plane parse_plane(std::string_view text, const std::vector<std::string>& variables) {
  const std::string whole(text);
  const auto fail = [&](const std::string& what) {
    throw InvalidArgument("--plane '" + whole + "': " + what +
                          "; expected a linear equation in " + variable_list(variables) + ", e.g. '" +
                          variables.back() + "=1' or '2*" + variables.front() + "-" + variables.back() + "=0'");
  };
  const auto eq = whole.find('=');
  if (eq == std::string::npos) fail("no '='");
  if (whole.find('=', eq + 1) != std::string::npos) fail("more than one '='");
  Plane p;
  p.normal = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(variables.size()));
  double constant = 0.0;  // Σ constants moved to the left: n·x + constant = 0
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? whole.substr(0, eq) : whole.substr(eq + 1);
    const double side_sign = side == 0 ? 1.0 : -1.0;
    std::size_t i = 0;
    int terms = 0;
    const auto skip = [&] {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    };
    skip();
    while (i < s.size()) {
      double sign = 1.0;
      bool had_sign = false;
      while (i < s.size() && (s[i] == '+' || s[i] == '-')) {
        if (s[i] == '-') sign = -sign;
        had_sign = true;
        ++i;
        skip();
      }
      if (terms > 0 && !had_sign) {
        const unsigned char ch = static_cast<unsigned char>(s[i]);
        fail(std::isalnum(ch) || ch == '.' || ch == '_' ? "terms must be joined by + or -"
                                                        : "unexpected '" + s.substr(i, 1) + "'");
      }
      if (i >= s.size()) fail("missing term after a sign");
      double coef = 1.0;
      bool has_number = false;
      if (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.') {
        const char* begin = s.c_str() + i;
        char* end = nullptr;
        coef = std::strtod(begin, &end);
        if (end == begin || !std::isfinite(coef)) fail("bad number at '" + s.substr(i) + "'");
        i += static_cast<std::size_t>(end - begin);
        has_number = true;
        skip();
        if (i < s.size() && s[i] == '*') {
          ++i;
          skip();
          if (i >= s.size() || !(std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_'))
            fail("a variable name must follow '*'");
        }
      }
      if (i < s.size() && (std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_')) {
        std::size_t j = i;
        while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
        const std::string name = s.substr(i, j - i);
        std::size_t k = 0;
        while (k < variables.size() && variables[k] != name) ++k;
        if (k == variables.size()) fail("unknown variable '" + name + "'");
        p.normal(static_cast<Eigen::Index>(k)) += side_sign * sign * coef;
        i = j;
      } else if (has_number) {
        constant += side_sign * sign * coef;
      } else {
        fail("unexpected '" + s.substr(i, 1) + "'");
      }
      ++terms;
      skip();
    }
    if (terms == 0) fail(side == 0 ? "empty left side" : "empty right side");
  }
  if (!(p.normal.norm() > 0.0)) fail("the normal (coefficients of the variables) is zero");
  p.offset = 0.0 - constant;  // not -constant: no "-0" for a zero offset
  return p;
}

}  // namespace tapdyn::flows
