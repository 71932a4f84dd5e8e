// SPDX-License-Identifier: MIT
#include "tapdyn/core/gnuplot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn {

bool gnuplot_available() {
  return std::system("gnuplot -e \"set terminal pngcairo\" >/dev/null 2>&1") == 0;
}

void require_gnuplot() {
  if (!gnuplot_available()) {
    throw IoError("--plot needs gnuplot with the pngcairo terminal; install it with "
                  "scripts/setup-deps.sh (Debian package gnuplot-nox)");
  }
}

std::string gnuplot_quote(std::string_view s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "''";
    else q += c;
  }
  return q + "'";
}

void render_png(const std::string& png_path, const std::string& script, int width, int height) {
  const std::string pid = std::to_string(::getpid());
  const std::string tmp_png = png_path + ".tmp." + pid + ".png";
  const std::string tmp_gp = png_path + ".tmp." + pid + ".gp";
  const std::string tmp_err = png_path + ".tmp." + pid + ".err";
  {
    std::ofstream gp(tmp_gp);
    if (!gp) throw IoError("cannot write plot '" + png_path + "': its directory is not writable");
    gp << "set terminal pngcairo size " << width << "," << height
       << " enhanced font 'DejaVu Sans,11'\n"
       << "set output " << gnuplot_quote(tmp_png) << "\n"
       << script << "\nunset output\n";
  }
  const std::string cmd = shell_join(std::vector<std::string>{"gnuplot", tmp_gp}) + " 2>" +
                          shell_join(std::vector<std::string>{tmp_err});
  const int rc = std::system(cmd.c_str());
  std::string err;
  {
    std::ifstream e(tmp_err);
    std::ostringstream ss;
    ss << e.rdbuf();
    err = ss.str();
  }
  std::remove(tmp_gp.c_str());
  std::remove(tmp_err.c_str());
  if (rc != 0 || !std::filesystem::exists(tmp_png)) {
    std::remove(tmp_png.c_str());
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    const auto nl = err.rfind('\n');
    throw IoError("gnuplot failed to draw '" + png_path + "': " +
                  (nl == std::string::npos ? err : err.substr(nl + 1)));
  }
  if (std::rename(tmp_png.c_str(), png_path.c_str()) != 0) {
    std::remove(tmp_png.c_str());
    throw IoError("cannot move plot into place at '" + png_path + "'");
  }
}

}  // namespace tapdyn
