// SPDX-License-Identifier: MIT
#include "tapdyn/app/plots.hpp"

#include "tapdyn/core/gnuplot.hpp"
#include <algorithm>
#include <cmath>

#include "tapdyn/core/number.hpp"
#include "tapdyn/core/table.hpp"

namespace tapdyn::app {

namespace {
std::string q(const std::string& s) { return gnuplot_quote(s); }
std::string col(int c) { return std::to_string(c); }
}  // namespace

void plot_orbit_diagram(const std::string& data, const std::string& png, const std::string& title,
                        const std::string& param_label, const std::string& var_label, int var_column,
                        int lambda_column) {
  std::string s;
  s += "set datafile commentschars '#'\n";
  if (lambda_column > 0) {
    s += "set multiplot layout 2,1 title " + q(title) + " font ',13'\n";
    s += "set lmargin 10; set rmargin 3\n";
    s += "set tmargin 1; set bmargin 0.6; set format x ''\n";
    s += "set offsets graph 0, 0, 0.04, 0.04\n";
    s += "set ylabel " + q(var_label) + "\n";
    s += "plot " + q(data) + " using 1:" + col(var_column) + " with dots lc rgb '#102040' notitle\n";
    s += "set tmargin 0.6; set bmargin 4; set format x '%g'\n";
    s += "set xlabel " + q(param_label) + "\n";
    s += "set ylabel 'largest Lyapunov exponent {/Symbol l}_1'\n";
    s += "set grid ytics\n";
    s += "plot " + q(data) + " using 1:" + col(lambda_column) +
         " with points pt 7 ps 0.25 lc rgb '#b02020' notitle, 0 with lines lc rgb '#606060' dt 2 notitle\n";
    s += "unset multiplot\n";
  } else {
    s += "set title " + q(title) + "\n";
    s += "set xlabel " + q(param_label) + "\nset ylabel " + q(var_label) + "\n";
    s += "plot " + q(data) + " using 1:" + col(var_column) + " with dots lc rgb '#102040' notitle\n";
  }
  render_png(png, s, 1200, lambda_column > 0 ? 900 : 700);
}

void plot_phase_portrait(const std::string& data, const std::string& png, const std::string& title,
                         const std::string& x_label, const std::string& y_label, int x_column, int y_column,
                         int ic_column) {
  std::string s;
  s += "set title " + q(title) + "\n";
  s += "set xlabel " + q(x_label) + "\nset ylabel " + q(y_label) + "\n";
  s += "plot " + q(data) + " using " + col(x_column) + ":" + col(y_column) + ":" + col(ic_column) +
       " with points pt 7 ps 0.2 lc variable notitle\n";
  render_png(png, s, 900, 800);
}

void plot_scan2d(const std::string& data, const std::string& png, const std::string& title, const ParamRange& r1,
                 const ParamRange& r2) {
  // Symmetric colour range: the largest |λ1| of the file.
  double m = 0.0;
  for (const auto& row : read_table_rows(data)) m = std::max(m, std::abs(row.at(3)));
  if (!(m > 0)) m = 1.0;
  const auto cell = [](const ParamRange& r) { return r.count > 1 ? (r.to - r.from) / static_cast<double>(r.count - 1) : 1.0; };
  const double cell1 = cell(r1), cell2 = cell(r2);
  const std::string& p1 = r1.name;
  const std::string& p2 = r2.name;
  std::string s;
  s += "set xrange [" + format_double(r1.from - cell1 / 2) + ":" + format_double(r1.to + cell1 / 2) + "]\n";
  s += "set yrange [" + format_double(r2.from - cell2 / 2) + ":" + format_double(r2.to + cell2 / 2) + "]\n";
  s += "set multiplot layout 1,2 title " + q(title) + " font ',13'\n";
  s += "set xlabel " + q(p1) + "\nset ylabel " + q(p2) + "\n";
  s += "set style fill solid noborder\n";
  s += "set title 'largest Lyapunov exponent (white: no data, orbit escaped)'\n";
  s += "set palette defined (-1 '#2040b0', 0 '#f4f4f4', 1 '#c02020')\n";
  s += "set cbrange [" + format_double(-m) + ":" + format_double(m) + "]\n";
  const std::string boxes = "using 1:2:(" + format_double(cell1 / 2) + "):(" + format_double(cell2 / 2) + "):";
  s += "plot " + q(data) + " " + boxes + "4 with boxxyerror fc palette notitle\n";
  s += "set title 'detected period (0: none up to max-period)'\n";
  s += "set palette defined (0 '#202020', 1 '#1f77b4', 2 '#2ca02c', 3 '#d62728', 4 '#9467bd', 5 '#ff7f0e', "
       "6 '#8c564b', 7 '#e377c2', 8 '#bcbd22')\n";
  s += "set cbrange [0:8]\n";
  s += "plot " + q(data) + " " + boxes + "($3 > 8 ? 8 : $3) with boxxyerror fc palette notitle\n";
  s += "unset multiplot\n";
  render_png(png, s, 1500, 650);
}

void plot_lyapunov_convergence(const std::string& data, const std::string& png, const std::string& title, int k) {
  // One panel per exponent, each on its own scale, so the convergence of every λ_i shows.
  std::string s;
  s += "set multiplot layout " + std::to_string(k) + ",1 title " + q(title) + " font ',13'\n";
  s += "set logscale x\nset grid\nset format y '%.4g'\n";
  for (int i = 0; i < k; ++i) {
    if (i == k - 1) s += "set xlabel 'iterations averaged'\n";
    s += "set ylabel 'running {/Symbol l}_" + std::to_string(i + 1) + "'\n";
    s += "plot " + q(data) + " using 1:" + col(i + 2) + " with linespoints pt 7 ps 0.6 lc rgb '#b02020' notitle\n";
  }
  s += "unset multiplot\n";
  render_png(png, s, 1000, 300 + 250 * k);
}

void plot_section_cloud(const std::string& data, const std::string& png, const std::string& title,
                        const std::string& xlabel, const std::string& ylabel, int col_x, int col_y, std::size_t blocks) {
  std::string s = "set datafile commentschars '#'\n";
  s += "set title " + gnuplot_quote(title) + "\n";
  s += "set xlabel " + gnuplot_quote(xlabel) + "\n";
  s += "set ylabel " + gnuplot_quote(ylabel) + "\n";
  s += "set key off\n";
  const std::string u = " using " + std::to_string(col_x) + ":" + std::to_string(col_y);
  // Twelve distinguishable colours, cycled over the orbits.
  s += "colours = '#1f3f9f #d95f02 #1b9e77 #e7298a #66a61e #7570b3 #a6761d #e6ab02 #000000 #17becf #b22222 #808080'\n";
  s += "plot for [k=0:" + std::to_string(blocks - 1) + "] " + gnuplot_quote(data) + " index k" + u +
       " with points pt 7 ps 0.35 lc rgb word(colours, k % 12 + 1)\n";
  render_png(png, s, 900, 800);
}

}  // namespace tapdyn::app
