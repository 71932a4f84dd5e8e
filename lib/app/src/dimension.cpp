// SPDX-License-Identifier: MIT
#include "tapdyn/app/dimension.hpp"

#include "tapdyn/core/memory.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/gnuplot.hpp"
#include "tapdyn/core/number.hpp"
#include "common.hpp"

namespace tapdyn::app {

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}
}  // namespace

std::vector<Eigen::VectorXd> read_points(const std::string& path, const std::string& columns,
                                         std::vector<std::string>& used) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read '" + path + "'");
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::string line;
  long long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.rfind("#", 0) == 0) {
      if (rows.empty()) {
        names.clear();
        std::istringstream s(line.substr(1));
        for (std::string n; s >> n;) names.push_back(n);
      }
      continue;
    }
    std::istringstream s(line);
    std::vector<double> row;
    for (std::string w; s >> w;) row.push_back(parse_double(w, "--input '" + path + "' line " + std::to_string(lineno)));
    if (row.empty()) continue;
    if (!rows.empty() && row.size() != rows.front().size())
      throw InvalidArgument("--input '" + path + "' line " + std::to_string(lineno) + " has " + std::to_string(row.size()) +
                            " columns; earlier rows have " + std::to_string(rows.front().size()));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InvalidArgument("--input '" + path + "' has no data rows");
  const std::size_t width = rows.front().size();
  if (names.size() != width) names.clear();  // the last '#' line is not a list of column names
  std::vector<std::size_t> pick;
  if (columns.empty()) {
    for (std::size_t c = 0; c < width; ++c) {
      const std::string n = names.empty() ? "" : names[c];
      if (n == "t" || n == "direction" || n == "ic" || n == "n" || n == "crossing") continue;
      pick.push_back(c);
    }
  } else {
    std::stringstream s(columns);
    for (std::string w; std::getline(s, w, ',');) {
      std::size_t c = width;
      for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == w) c = k;
      if (c == width && names.empty() && !w.empty() && w.size() < 10 &&
          w.find_first_not_of("0123456789") == std::string::npos) {
        const std::size_t number = std::stoul(w);
        if (number >= 1 && number <= width) c = number - 1;
      }
      if (c == width) {
        throw InvalidArgument("--columns: no column '" + w + "' in '" + path + "'; " +
                              (names.empty() ? "the file has no names, use numbers 1.." + std::to_string(width)
                                             : "known: " + join(names)));
      }
      pick.push_back(c);
    }
  }
  if (pick.empty()) throw InvalidArgument("--input '" + path + "': no columns selected; use --columns");
  for (auto c : pick) used.push_back(names.empty() ? std::to_string(c + 1) : names[c]);
  std::vector<Eigen::VectorXd> pts;
  pts.reserve(rows.size());
  for (const auto& row : rows) {
    Eigen::VectorXd p(static_cast<Eigen::Index>(pick.size()));
    for (std::size_t k = 0; k < pick.size(); ++k) p(static_cast<Eigen::Index>(k)) = row[pick[k]];
    pts.push_back(p);
  }
  return pts;
}

double dimension_memory(long long points, int dim) {
  const double n = static_cast<double>(points), d = static_cast<double>(dim);
  const double vec = vector_bytes(n, static_cast<double>(sizeof(Eigen::VectorXd))) + heap_blocks_bytes(n, 8.0 * d);
  return vector_bytes(n, 8.0 * d) + 2.0 * vec + vector_bytes(n, 24.0) + vector_bytes(n, 64.0);
}

void write_dimension_table(const analysis::CorrelationDimensionResult& r,
                           const analysis::CorrelationDimensionOptions& o, std::size_t n_points,
                           const std::vector<std::string>& used, Provenance prov, AtomicFile& out) {
  prov.add("columns", join(used));
  prov.add("n_points", static_cast<long long>(n_points));
  detail::describe_options("", o, prov);
  prov.add("status", std::string(to_string(r.status)));
  if (r.status == Status::ok) {
    prov.add("D2", r.dimension);
    prov.add("D2_standard_error", r.standard_error);
    prov.add("fit_r_min", r.fit_r_min);
    prov.add("fit_r_max", r.fit_r_max);
    prov.add("slope_spread", r.slope_spread);
  }
  prov.note("fitted: 1 for the radii of the fitted scaling window");
  std::string text = table_header(prov, {"r", "C", "pairs", "fitted"});
  for (std::size_t k = 0; k < r.radius.size(); ++k) {
    append_double(text, r.radius[k]);
    text += ' ';
    append_double(text, r.correlation[k]);
    const bool fitted = r.status == Status::ok && static_cast<int>(k) >= r.fit_begin &&
                        static_cast<int>(k) < r.fit_begin + o.fit_points;
    text += ' ' + std::to_string(r.pairs[k]) + (fitted ? " 1\n" : " 0\n");
  }
  out.write(text);
}

std::string dimension_report(const analysis::CorrelationDimensionResult& r,
                             const analysis::CorrelationDimensionOptions& o, std::size_t n_points,
                             const std::vector<std::string>& used) {
  const auto four = [](double x) { return format_double(std::round(x * 1e4) / 1e4); };
  return "D2 = " + four(r.dimension) + " +- " + four(r.standard_error) + " (" + std::to_string(n_points) +
         " points in " + join(used) + "; fit over r = " + format_double(r.fit_r_min) + " .. " +
         format_double(r.fit_r_max) + ", " + std::to_string(o.fit_points) + " radii, local-slope spread " +
         format_double(r.slope_spread) + ")\n";
}

void plot_correlation_sum(const std::string& data, const std::string& png, const std::string& source,
                          const analysis::CorrelationDimensionResult& r) {
  const auto three = [](double x) { return format_double(std::round(x * 1e3) / 1e3); };
  // ln C = a + D2 ln r on the fitted window.
  const double a = std::log(r.correlation[static_cast<std::size_t>(r.fit_begin)]) - r.dimension * std::log(r.fit_r_min);
  std::string s = "set datafile commentschars '#'\nset logscale xy\nset format y '10^{%L}'\n";
  s += "set title " + gnuplot_quote(source + ": correlation sum, D_2 = " + three(r.dimension) + " +- " +
                                    three(r.standard_error)) + "\n";
  s += "set xlabel 'r'\nset ylabel 'C(r)'\nset key top left\n";
  s += "plot " + gnuplot_quote(data) +
       " using 1:($2 > 0 ? $2 : 1/0) with linespoints pt 7 ps 0.6 lc rgb '#102040' title 'C(r)', " +
       gnuplot_quote(data) + " using 1:($4 > 0 ? $2 : 1/0) with points pt 6 ps 1.6 lc rgb '#b02020' title 'fitted window', " +
       "exp(" + format_double(a) + ") * x**" + format_double(r.dimension) + " with lines lc rgb '#b02020' dt 2 title 'fit'\n";
  render_png(png, s, 900, 700);
}

}  // namespace tapdyn::app
