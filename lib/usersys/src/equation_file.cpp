// SPDX-License-Identifier: MIT
#include "tapdyn/usersys/equation_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <toml++/toml.h>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

#include "tapdyn/core/table.hpp"

namespace tapdyn::usersys {

std::string_view to_string(SystemKind k) { return k == SystemKind::map ? "map" : "flow"; }

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// "FILE:LINE:COLUMN: " (a message about a whole line or file points at its first column).
std::string at(std::string_view file, SourcePos p) {
  return std::string(file) + ":" + std::to_string(std::max(1, p.line)) + ":" + std::to_string(std::max(1, p.column)) + ": ";
}


bool reserved(std::string_view n) {
  if (n == "t" || n == "pi" || n == "pow" || n == "heaviside" || n == "fabs" || n == "ln") return true;
  for (int o = static_cast<int>(Op::neg); o <= static_cast<int>(Op::max); ++o)
    if (function_name(static_cast<Op>(o)) == n) return true;
  return false;
}

/// One line of equations, classified.
struct EquationLine {
  enum Kind { aux, next, derivative, function } kind = aux;
  std::string name;
  std::vector<std::string> formals;  ///< function: argument names
  NodePtr rhs;
  SourcePos pos;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

/// Parses "x' = e", "dx/dt = e", "x(t+1) = e" or "name = e". `col0` is the 1-based column of
/// line[0]. Returns nullopt if the left side is none of these (the caller decides).
std::optional<EquationLine> parse_equation(std::string_view line, int lineno, int col0, std::string_view file) {
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos || (eq + 1 < line.size() && line[eq + 1] == '=')) return std::nullopt;
  std::string lhs;
  for (char c : line.substr(0, eq))
    if (c != ' ' && c != '\t') lhs += c;
  EquationLine r;
  std::size_t lead = 0;
  while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
  r.pos = {lineno, col0 + static_cast<int>(lead)};
  if (lhs.size() > 1 && lhs.back() == '\'') {
    r.kind = EquationLine::next;
    r.name = lhs.substr(0, lhs.size() - 1);
  } else if (lhs.size() > 4 && lhs[0] == 'd' && lhs.ends_with("/dt")) {
    r.kind = EquationLine::derivative;
    r.name = lhs.substr(1, lhs.size() - 4);
  } else if (lhs.ends_with("(t+1)")) {
    r.kind = EquationLine::next;
    r.name = lhs.substr(0, lhs.size() - 5);
  } else if (const std::size_t open = lhs.find('('); open != std::string::npos && lhs.back() == ')' &&
             lhs != "" && !lhs.ends_with("(0)")) {
    // f(u, v) = expr: a one-line function, expanded at its calls.
    r.kind = EquationLine::function;
    r.name = lhs.substr(0, open);
    std::string_view args(lhs);
    args = args.substr(open + 1, args.size() - open - 2);
    while (!args.empty()) {
      const std::size_t c = args.find(',');
      const std::string formal(args.substr(0, c));
      if (!is_identifier(formal)) return std::nullopt;
      r.formals.push_back(formal);
      if (c == std::string_view::npos) break;
      args.remove_prefix(c + 1);
    }
    if (r.formals.empty()) return std::nullopt;
  } else {
    r.kind = EquationLine::aux;
    r.name = lhs;
  }
  if (!is_identifier(r.name)) return std::nullopt;
  r.rhs = parse_expression(line.substr(eq + 1), {lineno, col0 + static_cast<int>(eq) + 1}, file);
  return r;
}

/// What both readers collect before the common checks.
struct Draft {
  SystemSpec spec;
  std::vector<EquationLine> lines;  ///< equations and aux, in file order
  std::vector<SourcePos> param_pos;    ///< where each parameter's default value is
  /// .ode `# tapdyn: units NAME = UNITS` comments: name, units, position of the name.
  std::vector<std::tuple<std::string, std::string, SourcePos>> units;
  bool variables_from_equations = false;  ///< .ode: variables are declared by their equations
  std::map<std::string, std::pair<double, SourcePos>> inits;  ///< .ode init values
  std::vector<std::pair<std::string, std::string>> derived_periods;  // unused
};

bool depends_on_state(const NodePtr& e, const std::vector<bool>& aux_state) {
  bool d = false;
  for_each_node(e, [&](const Node& n) {
    if (n.op == Op::variable || n.op == Op::time) d = true;
    if (n.op == Op::aux && aux_state[static_cast<std::size_t>(n.index)]) d = true;
  });
  return d;
}

/// Evaluates an expression free of state at parameters p (aux values of earlier slots given).
double eval_params(const NodePtr& e, const std::vector<double>& p, const std::vector<double>& aux_values) {
  const Program prog = compile_program({}, {e});
  double out = 0.0;
  std::vector<double> aux_work = aux_values;
  aux_work.resize(std::max<std::size_t>(aux_work.size(), 1));
  const double zero_state[1] = {0.0};
  // State and time never appear (checked by the caller); pass zeros of the right shape.
  std::vector<double> x(64, 0.0);
  (void)zero_state;
  run(prog, x.data(), p.data(), 0.0, aux_work.data(), &out);
  return out;
}

/// Replaces calls of one-line user functions by their bodies with the arguments substituted
/// (macro expansion; a function may call earlier or later ones, up to a nesting depth of 32).
void expand_functions(Draft& d) {
  std::map<std::string, const EquationLine*> fns;
  for (const auto& l : d.lines)
    if (l.kind == EquationLine::function) {
      if (!fns.emplace(l.name, &l).second)
        throw InvalidArgument(at(d.spec.file, l.pos) + "function '" + l.name + "' is defined twice");
    }
  if (fns.empty()) return;
  std::function<NodePtr(const NodePtr&, const std::map<std::string, NodePtr>&, int)> expand =
      [&](const NodePtr& e, const std::map<std::string, NodePtr>& formals, int depth) -> NodePtr {
    if (depth > 32) throw InvalidArgument(at(d.spec.file, e->pos) + "user functions nested more than 32 deep (recursive?)");
    if (e->op == Op::ident && e->args.empty()) {
      if (auto it = formals.find(e->name); it != formals.end()) return it->second;
      return e;
    }
    std::vector<NodePtr> args;
    for (const auto& a : e->args) args.push_back(expand(a, formals, depth));
    if (e->op == Op::ident) {
      auto it = fns.find(e->name);
      if (it == fns.end()) {
        auto n = std::make_shared<Node>(*e);
        n->args = std::move(args);
        return n;  // unknown: refused by resolve
      }
      const EquationLine& f = *it->second;
      if (args.size() != f.formals.size())
        throw InvalidArgument(at(d.spec.file, e->pos) + e->name + " takes " + std::to_string(f.formals.size()) +
                              " arguments, given " + std::to_string(args.size()));
      std::map<std::string, NodePtr> bind;
      for (std::size_t k = 0; k < args.size(); ++k) bind[f.formals[k]] = args[k];
      return expand(f.rhs, bind, depth + 1);
    }
    auto n = std::make_shared<Node>(*e);
    n->args = std::move(args);
    return n;
  };
  std::vector<EquationLine> kept;
  for (auto& l : d.lines) {
    if (l.kind == EquationLine::function) continue;
    l.rhs = expand(l.rhs, {}, 0);
    kept.push_back(std::move(l));
  }
  d.lines = std::move(kept);
}

void finish(Draft& d) {
  SystemSpec& s = d.spec;
  const std::string& file = s.file;
  std::set<std::string> names;
  const auto claim = [&](const std::string& n, SourcePos p, const char* what) {
    if (!is_identifier(n)) throw InvalidArgument(at(file, p) + what + " name '" + n + "' is not an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    if (reserved(n)) throw InvalidArgument(at(file, p) + what + " name '" + n + "' is reserved (t, pi and function names)");
    if (!names.insert(n).second) throw InvalidArgument(at(file, p) + "'" + n + "' is defined twice");
  };
  expand_functions(d);
  if (d.variables_from_equations) {
    for (const auto& l : d.lines) {
      if (l.kind == EquationLine::aux) continue;
      bool seen = false;
      for (const auto& v : s.variables) seen = seen || v.name == l.name;
      if (seen) throw InvalidArgument(at(file, l.pos) + "variable '" + l.name + "' has two equations");
      VariableSpec v;
      v.name = l.name;
      v.pos = l.pos;
      v.units = "unspecified";  // unless a "# tapdyn: units" comment gives them
      s.variables.push_back(v);
    }
    for (auto& v : s.variables) {
      if (auto it = d.inits.find(v.name); it != d.inits.end()) v.initial = it->second.first;
      v.box_low = v.initial - 1.0;
      v.box_high = v.initial + 1.0;
    }
    for (const auto& [n, vp] : d.inits) {
      bool found = false;
      for (const auto& v : s.variables) found = found || v.name == n;
      if (!found) throw InvalidArgument(at(file, vp.second) + "init of '" + n + "', which has no equation");
    }
  }
  if (s.variables.empty()) throw InvalidArgument(at(file, {}) + "no state variables (no equations x' = ... or dx/dt = ...)");
  for (const auto& [n, u, p] : d.units) {
    bool found = false;
    for (auto& q : s.parameters)
      if (q.name == n) {
        found = true;
        q.units = u;
      }
    for (auto& v : s.variables)
      if (v.name == n) {
        found = true;
        v.units = u;
      }
    if (!found) throw InvalidArgument(at(file, p) + "units for '" + n + "', which is neither a parameter nor a variable");
  }
  for (const auto& v : s.variables) claim(v.name, v.pos, "variable");
  for (std::size_t i = 0; i < s.parameters.size(); ++i) claim(s.parameters[i].name, d.param_pos[i], "parameter");
  SymbolTable symbols;
  for (const auto& v : s.variables) symbols.variables.push_back(v.name);
  for (const auto& p : s.parameters) symbols.parameters.push_back(p.name);
  symbols.has_time = s.kind == SystemKind::flow;
  // Aux: collect, then order by dependency (forward references are allowed, as in XPPAUT).
  std::vector<const EquationLine*> aux_lines;
  for (const auto& l : d.lines)
    if (l.kind == EquationLine::aux) {
      claim(l.name, l.pos, "auxiliary");
      aux_lines.push_back(&l);
      symbols.aux.push_back(l.name);
    }
  std::vector<NodePtr> aux_resolved;
  for (const auto* l : aux_lines) aux_resolved.push_back(resolve(l->rhs, symbols, file));
  const std::size_t n_aux = aux_lines.size();
  std::vector<int> order, state(n_aux, 0);  // 0 new, 1 visiting, 2 done
  std::vector<int> new_index(n_aux, -1);
  std::function<void(std::size_t)> visit = [&](std::size_t k) {
    if (state[k] == 2) return;
    if (state[k] == 1) throw InvalidArgument(at(file, aux_lines[k]->pos) + "auxiliary '" + aux_lines[k]->name + "' depends on itself");
    state[k] = 1;
    for_each_node(aux_resolved[k], [&](const Node& n) {
      if (n.op == Op::aux) visit(static_cast<std::size_t>(n.index));
    });
    state[k] = 2;
    new_index[k] = static_cast<int>(order.size());
    order.push_back(static_cast<int>(k));
  };
  for (std::size_t k = 0; k < n_aux; ++k) visit(k);
  // Renumber aux slots into evaluation order.
  std::function<NodePtr(const NodePtr&)> renumber = [&](const NodePtr& e) -> NodePtr {
    if (e->op == Op::aux) {
      auto n = std::make_shared<Node>(*e);
      n->index = new_index[static_cast<std::size_t>(e->index)];
      return n;
    }
    if (e->args.empty()) return e;
    auto n = std::make_shared<Node>(*e);
    for (auto& a : n->args) a = renumber(a);
    return n;
  };
  for (int k : order) {
    s.aux_names.push_back(aux_lines[static_cast<std::size_t>(k)]->name);
    s.aux.push_back(renumber(aux_resolved[static_cast<std::size_t>(k)]));
  }
  symbols.aux = s.aux_names;
  // Equations: one per variable.
  s.equations.assign(s.variables.size(), nullptr);
  for (const auto& l : d.lines) {
    if (l.kind == EquationLine::aux) continue;
    if (s.kind == SystemKind::map && l.kind == EquationLine::derivative)
      throw InvalidArgument(at(file, l.pos) + "d" + l.name + "/dt in a map; write " + l.name + "' = ... for the next value");
    int idx = -1;
    for (std::size_t i = 0; i < s.variables.size(); ++i)
      if (s.variables[i].name == l.name) idx = static_cast<int>(i);
    if (idx < 0)
      throw InvalidArgument(at(file, l.pos) + "equation for '" + l.name + "', which is not a declared variable");
    auto& slot = s.equations[static_cast<std::size_t>(idx)];
    if (slot) throw InvalidArgument(at(file, l.pos) + "variable '" + l.name + "' has two equations");
    slot = renumber(resolve(l.rhs, symbols, file));
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i)
    if (!s.equations[i])
      throw InvalidArgument(at(file, s.variables[i].pos) + "variable '" + s.variables[i].name +
                            "' is used but not defined: no equation " + s.variables[i].name +
                            (s.kind == SystemKind::map ? "' = ..." : "' = ... or d" + s.variables[i].name + "/dt = ..."));
  // Periods and offsets: expressions in the parameters only.
  SymbolTable psym;
  psym.parameters = symbols.parameters;
  psym.has_time = false;
  for (auto& v : s.variables) {
    if (v.period) v.period = resolve(v.period, psym, file);
    if (v.offset) v.offset = resolve(v.offset, psym, file);
  }
  if (s.forcing_period) s.forcing_period = resolve(s.forcing_period, psym, file);
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    const auto& p = s.parameters[i];
    if (!p.allows(p.default_value))
      throw InvalidArgument(at(file, d.param_pos[i]) + "parameter " + p.name + " default " +
                            format_double(p.default_value) + " is outside its interval " + p.interval());
  }
  check_parameters(s, default_parameters(s));
}

// ---------------------------------------------------------------------------------------
// TOML equation files

double toml_number(const toml::node& n, std::string_view file, std::string_view key) {
  if (auto v = n.value<double>()) return *v;
  const auto& r = n.source();
  throw InvalidArgument(at(file, {static_cast<int>(r.begin.line), static_cast<int>(r.begin.column)}) + std::string(key) +
                        ": expected a number");
}

SourcePos pos_of(const toml::node& n) {
  return {static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)};
}

/// "(0, 1]", "[0, inf)": the notation of ParameterInfo::interval().
void parse_interval(std::string_view text, ParameterInfo& p, SourcePos pos, std::string_view file) {
  const std::string_view t = trim(text);
  const std::size_t comma = t.find(',');
  if (t.size() < 5 || (t.front() != '(' && t.front() != '[') || (t.back() != ')' && t.back() != ']') ||
      comma == std::string_view::npos)
    throw InvalidArgument(at(file, pos) + "interval '" + std::string(text) +
                          "': expected the form (LO, HI], [LO, HI), ... with LO, HI numbers or -inf, inf");
  const auto bound = [&](std::string_view b) {
    b = trim(b);
    if (b == "inf" || b == "+inf") return inf;
    if (b == "-inf") return -inf;
    return parse_double(b, "interval bound");
  };
  try {
    p.min = bound(t.substr(1, comma - 1));
    p.max = bound(t.substr(comma + 1, t.size() - comma - 2));
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(at(file, pos) + "interval '" + std::string(text) + "': " + e.what());
  }
  p.min_open = t.front() == '(';
  p.max_open = t.back() == ')';
  if (!(p.min <= p.max)) throw InvalidArgument(at(file, pos) + "interval '" + std::string(text) + "' is empty");
}

NodePtr toml_expression(const toml::node& n, std::string_view file, std::string_view key) {
  if (auto v = n.value<double>()) return make_number(*v);
  if (auto s = n.value<std::string>()) {
    SourcePos p = pos_of(n);
    p.column += 1;  // after the opening quote
    return parse_expression(*s, p, file);
  }
  throw InvalidArgument(at(file, pos_of(n)) + std::string(key) + ": expected a number or an expression in quotes");
}

const std::set<std::string>& allowed_keys(std::string_view table) {
  static const std::set<std::string> top{"name", "kind", "description", "reference", "equations", "forcing_period",
                                         "plot_variable", "variable", "parameter"};
  static const std::set<std::string> var{"name", "initial", "units", "period", "offset", "box"};
  static const std::set<std::string> par{"name", "default", "interval", "units", "help"};
  return table == "top" ? top : table == "variable" ? var : par;
}

void check_keys(const toml::table& t, std::string_view which, std::string_view file) {
  for (const auto& [k, v] : t) {
    if (!allowed_keys(which).count(std::string(k.str()))) {
      std::string allowed;
      for (const auto& a : allowed_keys(which)) allowed += (allowed.empty() ? "" : ", ") + a;
      throw InvalidArgument(at(file, pos_of(v)) + "unknown key '" + std::string(k.str()) + "'" +
                            (which == "top" ? "" : " in [[" + std::string(which) + "]]") + "; allowed: " + allowed);
    }
  }
}

std::string required_string(const toml::table& t, std::string_view key, std::string_view file, SourcePos where) {
  const toml::node* n = t.get(key);
  if (n == nullptr) throw InvalidArgument(at(file, where) + "missing key '" + std::string(key) + "'");
  if (auto s = n->value<std::string>()) return *s;
  throw InvalidArgument(at(file, pos_of(*n)) + std::string(key) + ": expected a string");
}

Draft read_toml(std::string_view text, std::string_view file) {
  Draft d;
  SystemSpec& s = d.spec;
  s.file = std::string(file);
  s.format = "toml";
  toml::table top;
  try {
    top = toml::parse(text, std::string(file));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InvalidArgument(at(file, {static_cast<int>(b.line), static_cast<int>(b.column)}) +
                          std::string(e.description()));
  }
  check_keys(top, "top", file);
  s.name = required_string(top, "name", file, {1, 0});
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      throw InvalidArgument(at(file, pos_of(*top.get("name"))) + "name '" + s.name + "': use letters, digits, '-' and '_'");
  const std::string kind = required_string(top, "kind", file, {1, 0});
  if (kind == "map") s.kind = SystemKind::map;
  else if (kind == "flow") s.kind = SystemKind::flow;
  else throw InvalidArgument(at(file, pos_of(*top.get("kind"))) + "kind = '" + kind + "'; must be map or flow");
  s.description = top["description"].value_or(std::string{});
  s.reference = top["reference"].value_or(std::string{});
  if (const toml::node* fp = top.get("forcing_period")) {
    if (s.kind == SystemKind::map) throw InvalidArgument(at(file, pos_of(*fp)) + "forcing_period is for flows only");
    s.forcing_period = toml_expression(*fp, file, "forcing_period");
    if (auto str = fp->value<std::string>()) s.forcing_period_text = *str;
    else if (auto num = fp->value<double>()) s.forcing_period_text = format_double(*num);
  }
  // Variables.
  const toml::array* vars = top["variable"].as_array();
  if (vars == nullptr || vars->empty())
    throw InvalidArgument(at(file, {1, 0}) + "missing [[variable]] tables (one per state variable, in state order)");
  for (const auto& vn : *vars) {
    const toml::table* vt = vn.as_table();
    if (vt == nullptr) throw InvalidArgument(at(file, pos_of(vn)) + "variable: expected a table");
    check_keys(*vt, "variable", file);
    VariableSpec v;
    v.pos = pos_of(vn);
    v.name = required_string(*vt, "name", file, v.pos);
    v.pos = pos_of(*vt->get("name"));  // messages about the variable point at its name
    if (const toml::node* n = vt->get("initial")) v.initial = toml_number(*n, file, "initial");
    v.units = (*vt)["units"].value_or(std::string("1"));
    if (const toml::node* n = vt->get("period")) v.period = toml_expression(*n, file, "period");
    if (const toml::node* n = vt->get("offset")) v.offset = toml_expression(*n, file, "offset");
    v.box_low = v.initial - 1.0;
    v.box_high = v.initial + 1.0;
    if (const toml::node* n = vt->get("box")) {
      const toml::array* b = n->as_array();
      if (b == nullptr || b->size() != 2) throw InvalidArgument(at(file, pos_of(*n)) + "box: expected [LOW, HIGH]");
      v.box_low = toml_number(*b->get(0), file, "box");
      v.box_high = toml_number(*b->get(1), file, "box");
      if (!(v.box_low < v.box_high)) throw InvalidArgument(at(file, pos_of(*n)) + "box: LOW must be < HIGH");
    }
    s.variables.push_back(std::move(v));
  }
  // Parameters.
  if (const toml::node* pn = top.get("parameter")) {
    const toml::array* pars = pn->as_array();
    if (pars == nullptr) throw InvalidArgument(at(file, pos_of(*pn)) + "parameter: expected [[parameter]] tables");
    for (const auto& e : *pars) {
      const toml::table* pt = e.as_table();
      if (pt == nullptr) throw InvalidArgument(at(file, pos_of(e)) + "parameter: expected a table");
      check_keys(*pt, "parameter", file);
      ParameterInfo p;
      const SourcePos ppos = pos_of(e);
      p.name = required_string(*pt, "name", file, ppos);
      const toml::node* dv = pt->get("default");
      if (dv == nullptr) throw InvalidArgument(at(file, ppos) + "parameter " + p.name + ": missing key 'default'");
      p.default_value = toml_number(*dv, file, "default");
      SourcePos default_pos = pos_of(*dv);
      if (const toml::node* iv = pt->get("interval")) {
        auto str = iv->value<std::string>();
        if (!str) throw InvalidArgument(at(file, pos_of(*iv)) + "interval: expected a string such as \"(0, 1]\"");
        parse_interval(*str, p, pos_of(*iv), file);
      }
      p.units = (*pt)["units"].value_or(std::string("1"));
      p.help = (*pt)["help"].value_or(std::string{});
      s.parameters.push_back(std::move(p));
      d.param_pos.push_back(default_pos);
    }
  }
  if (const toml::node* pv = top.get("plot_variable")) {
    auto name = pv->value<std::string>();
    int found = -1;
    for (std::size_t i = 0; name && i < s.variables.size(); ++i)
      if (s.variables[i].name == *name) found = static_cast<int>(i);
    if (found < 0) throw InvalidArgument(at(file, pos_of(*pv)) + "plot_variable: expected the name of a variable");
    s.plot_variable = found;
  }
  // Equations: one per line; positions mapped back into the file.
  const toml::node* en = top.get("equations");
  if (en == nullptr) throw InvalidArgument(at(file, {1, 0}) + "missing key 'equations' (a string, one equation per line)");
  auto eqs = en->value<std::string>();
  if (!eqs) throw InvalidArgument(at(file, pos_of(*en)) + "equations: expected a string");
  SourcePos start = pos_of(*en);
  // Where the string's content starts: a multi-line string ('''/""") whose delimiter ends
  // its line starts on the next line at column 1; otherwise just after the delimiter.
  std::vector<std::string_view> raw_lines;
  {
    std::string_view rest = text;
    while (!rest.empty()) {
      const std::size_t nl = rest.find('\n');
      raw_lines.push_back(rest.substr(0, nl));
      if (nl == std::string_view::npos) break;
      rest.remove_prefix(nl + 1);
    }
  }
  int line0 = start.line, col0 = start.column + 1;
  if (start.line >= 1 && static_cast<std::size_t>(start.line) <= raw_lines.size()) {
    std::string_view l = raw_lines[static_cast<std::size_t>(start.line - 1)];
    const std::size_t c = static_cast<std::size_t>(std::max(0, start.column - 1));
    if (l.substr(c, 3) == "'''" || l.substr(c, 3) == "\"\"\"") {
      if (trim(l.substr(c + 3)).empty()) {
        line0 = start.line + 1;
        col0 = 1;
      } else {
        col0 = start.column + 3;
      }
    }
  }
  std::string_view body = *eqs;
  int lineno = line0;
  for (;;) {
    const std::size_t nl = body.find('\n');
    std::string_view line = body.substr(0, nl);
    const int col = lineno == line0 ? col0 : 1;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (!trim(line).empty()) {
      auto eq = parse_equation(line, lineno, col, file);
      if (!eq) {
        std::size_t lead = 0;
        while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
        throw InvalidArgument(at(file, {lineno, col + static_cast<int>(lead)}) +
                              "expected an equation: x' = EXPR" + (s.kind == SystemKind::flow ? ", dx/dt = EXPR" : "") +
                              " or NAME = EXPR (auxiliary)");
      }
      if (s.kind == SystemKind::flow && eq->kind == EquationLine::next && line.find("(t+1)") != std::string_view::npos)
        throw InvalidArgument(at(file, eq->pos) + eq->name + "(t+1) in a flow; write d" + eq->name + "/dt = ...");
      d.lines.push_back(std::move(*eq));
    }
    if (nl == std::string_view::npos) break;
    body.remove_prefix(nl + 1);
    ++lineno;
  }
  return d;
}

// ---------------------------------------------------------------------------------------
// XPPAUT .ode files

std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

/// Splits "a=1, b=2 c=3" into (name, value text, column) triples.
std::vector<std::tuple<std::string, std::string, int>> assignments(std::string_view list, int col0) {
  std::vector<std::tuple<std::string, std::string, int>> out;
  std::size_t i = 0;
  while (i < list.size()) {
    while (i < list.size() && (list[i] == ' ' || list[i] == '\t' || list[i] == ',')) ++i;
    if (i >= list.size()) break;
    const std::size_t b = i;
    while (i < list.size() && list[i] != '=' && list[i] != ',' && list[i] != ' ' && list[i] != '\t') ++i;
    std::string name(list.substr(b, i - b));
    std::size_t j = i;
    while (j < list.size() && (list[j] == ' ' || list[j] == '\t')) ++j;
    std::string value;
    if (j < list.size() && list[j] == '=') {
      ++j;
      while (j < list.size() && (list[j] == ' ' || list[j] == '\t')) ++j;
      const std::size_t vb = j;
      while (j < list.size() && list[j] != ',' && list[j] != ' ' && list[j] != '\t') ++j;
      value = std::string(list.substr(vb, j - vb));
      i = j;
    }
    out.emplace_back(std::move(name), std::move(value), col0 + static_cast<int>(b));
  }
  return out;
}

Draft read_ode(std::string_view text, std::string_view file) {
  Draft d;
  SystemSpec& s = d.spec;
  s.file = std::string(file);
  s.format = "ode";
  s.kind = SystemKind::flow;
  d.variables_from_equations = true;
  {
    std::string stem(std::filesystem::path(std::string(file)).stem().string());
    std::string clean;
    for (char c : stem) clean += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
    s.name = clean.empty() ? "ode" : clean;
  }
  s.description = "XPPAUT file " + std::string(std::filesystem::path(std::string(file)).filename().string());
  bool has_next = false, has_derivative = false, discrete = false;
  std::vector<std::string> ignored;
  std::string_view rest = text;
  int lineno = 0;
  const std::string supported =
      "supported: par/p, init/i, x'=, dx/dt=, x(t+1)=, x(0)=, aux, !name=, number, name=expr, f(u,v)=expr, "
      "@ options (ignored), # comments, done";
  while (!rest.empty()) {
    ++lineno;
    const std::size_t nl = rest.find('\n');
    std::string_view raw = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    std::string_view line = raw;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      // tapdyn's extension, a comment to XPPAUT: "# tapdyn: units NAME = UNITS" (docs/user-systems.md).
      std::string_view c = trim(line.substr(hash + 1));
      if (c.starts_with("tapdyn:")) {
        const std::string_view what = trim(c.substr(7));
        const int ccol = static_cast<int>(c.data() - raw.data()) + 1;
        const std::size_t eq = what.find('=');
        std::string_view n = eq == std::string_view::npos ? std::string_view{} : trim(what.substr(0, eq));
        if (!n.starts_with("units") || eq == std::string_view::npos)
          throw InvalidArgument(at(file, {lineno, ccol}) + "'# tapdyn: " + std::string(what) +
                                "': expected '# tapdyn: units NAME = UNITS'");
        n = trim(n.substr(5));
        const std::string_view u = trim(what.substr(eq + 1));
        const int ncol = static_cast<int>(n.data() - raw.data()) + 1;
        if (!is_identifier(n) || u.empty())
          throw InvalidArgument(at(file, {lineno, ncol}) + "'# tapdyn: " + std::string(what) +
                                "': expected '# tapdyn: units NAME = UNITS' with a parameter or variable name");
        d.units.emplace_back(std::string(n), std::string(u), SourcePos{lineno, ncol});
      }
      line = line.substr(0, hash);
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t lead = 0;
    while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
    const std::string_view body = line.substr(lead);
    const int col = static_cast<int>(lead) + 1;
    if (trim(body).empty()) continue;
    if (body[0] == '"') continue;  // XPPAUT's quoted comment lines
    if (body[0] == '@') {
      const auto opts = assignments(body.substr(1), col + 1);
      for (const auto& [n, v, c] : opts) {
        if (lower(n) == "meth" && lower(v) == "discrete") discrete = true;
        else ignored.push_back(n + (v.empty() ? "" : "=" + v));
      }
      continue;
    }
    if (body[0] == '!') {
      auto eq = parse_equation(body.substr(1), lineno, col + 1, file);
      if (!eq || eq->kind != EquationLine::aux)
        throw InvalidArgument(at(file, {lineno, col}) + "expected !name = expression (a derived constant)");
      d.lines.push_back(std::move(*eq));
      continue;
    }
    // The first word decides.
    std::size_t w = 0;
    while (w < body.size() && (std::isalnum(static_cast<unsigned char>(body[w])) || body[w] == '_')) ++w;
    const std::string word = lower(body.substr(0, w));
    std::size_t after = w;
    while (after < body.size() && (body[after] == ' ' || body[after] == '\t')) ++after;
    const bool keyword_form = w > 0 && after > w && after < body.size() && body[after] != '=' && body[after] != '\'' &&
                              body[after] != '(';
    if (word == "done" || word == "d") {
      if (trim(body.substr(w)).empty()) break;
    }
    if (keyword_form && (word == "p" || word == "par" || word == "param" || word == "parameter" || word == "parameters" ||
                         word == "number" || word == "num" || word == "n")) {
      const bool is_number = word.starts_with("n");
      for (const auto& [n, v, c] : assignments(body.substr(after), col + static_cast<int>(after))) {
        if (v.empty()) throw InvalidArgument(at(file, {lineno, c}) + "'" + n + "': expected name=number");
        double value = 0.0;
        try {
          value = parse_double(v, n);
        } catch (const InvalidArgument&) {
          throw InvalidArgument(at(file, {lineno, c}) + "'" + n + "=" + v + "': expected a number (XPPAUT parameters are numbers; use ! for derived ones)");
        }
        if (is_number) {
          EquationLine l;
          l.kind = EquationLine::aux;
          l.name = n;
          l.rhs = make_number(value);
          l.pos = {lineno, c};
          d.lines.push_back(std::move(l));
        } else {
          ParameterInfo p;
          p.name = n;
          p.default_value = value;
          p.units = "unspecified";
          p.help = "from " + std::string(std::filesystem::path(std::string(file)).filename().string());
          s.parameters.push_back(std::move(p));
          d.param_pos.push_back({lineno, c});
        }
      }
      continue;
    }
    if (keyword_form && (word == "i" || word == "init")) {
      for (const auto& [n, v, c] : assignments(body.substr(after), col + static_cast<int>(after))) {
        double value = 0.0;
        if (!v.empty()) {
          try {
            value = parse_double(v, n);
          } catch (const InvalidArgument&) {
            throw InvalidArgument(at(file, {lineno, c}) + "init '" + n + "=" + v + "': expected a number");
          }
        }
        d.inits[n] = {value, {lineno, c}};
      }
      continue;
    }
    if (keyword_form && (word == "aux" || word == "a")) {
      auto eq = parse_equation(body.substr(after), lineno, col + static_cast<int>(after), file);
      if (!eq || eq->kind != EquationLine::aux) throw InvalidArgument(at(file, {lineno, col}) + "expected aux name = expression");
      d.lines.push_back(std::move(*eq));
      continue;
    }
    static const std::set<std::string> unsupported{
        "table", "markov", "wiener", "global", "bdry", "b", "volterra", "set", "special", "export", "include",
        "solv", "only", "bndry", "option", "options", "o"};
    if (keyword_form || unsupported.count(word)) {
      throw InvalidArgument(at(file, {lineno, col}) + "'" + std::string(trim(body)) + "': '" + word +
                            "' is not supported (" + supported + ")");
    }
    // x(0)=v initial data.
    {
      const std::size_t eqpos = body.find('=');
      std::string lhs;
      for (char c : body.substr(0, eqpos)) if (c != ' ' && c != '\t') lhs += c;
      if (lhs.size() > 3 && lhs.ends_with("(0)") && is_identifier(lhs.substr(0, lhs.size() - 3))) {
        const std::string n = lhs.substr(0, lhs.size() - 3);
        try {
          d.inits[n] = {parse_double(trim(body.substr(eqpos + 1)), n), {lineno, col}};
        } catch (const InvalidArgument&) {
          throw InvalidArgument(at(file, {lineno, col}) + n + "(0): expected a number");
        }
        continue;
      }
      if (eqpos != std::string_view::npos && lhs.find('[') != std::string::npos)
        throw InvalidArgument(at(file, {lineno, col}) + "'" + std::string(trim(body)) + "': arrays x[1..n] are not supported");
      if (eqpos != std::string_view::npos && lhs.size() > 0 && std::isdigit(static_cast<unsigned char>(lhs[0])))
        throw InvalidArgument(at(file, {lineno, col}) + "'" + std::string(trim(body)) + "': algebraic constraints (0=...) are not supported");
    }
    auto eq = parse_equation(body, lineno, col, file);
    if (!eq)
      throw InvalidArgument(at(file, {lineno, col}) + "'" + std::string(trim(body)) + "': expected an equation or a declaration (" +
                            supported + ")");
    if (eq->kind == EquationLine::next) {
      if (body.find("(t+1)") != std::string_view::npos) has_next = true;
      else has_derivative = true;
    } else if (eq->kind == EquationLine::derivative) {
      has_derivative = true;
    }
    d.lines.push_back(std::move(*eq));
  }
  if (has_next && has_derivative && !discrete)
    throw InvalidArgument(at(file, {}) + "both x(t+1)= (map) and x'=/dx/dt= (flow) equations; use one kind, or @ meth=discrete");
  if (has_next || discrete) {
    s.kind = SystemKind::map;
    for (auto& l : d.lines)
      if (l.kind == EquationLine::derivative) l.kind = EquationLine::next;
  }
  if (discrete) s.notes.push_back("@ meth=discrete: x' = ... read as the next value (a map)");
  if (!ignored.empty()) {
    std::string n = "ignored XPPAUT @ options:";
    for (const auto& o : ignored) n += " " + o;
    s.notes.push_back(n);
  }
  return d;
}

}  // namespace

std::vector<double> default_parameters(const SystemSpec& s) {
  std::vector<double> p;
  for (const auto& q : s.parameters) p.push_back(q.default_value);
  return p;
}

void check_parameters(const SystemSpec& s, const std::vector<double>& p) {
  if (p.size() != s.parameters.size())
    throw InvalidArgument(s.name + ": " + std::to_string(p.size()) + " parameter values for " +
                          std::to_string(s.parameters.size()) + " parameters");
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!s.parameters[i].allows(p[i]))
      throw InvalidArgument(s.name + " parameter " + s.parameters[i].name + " = " + format_double(p[i]) + "; must be in " +
                            s.parameters[i].interval() + (s.parameters[i].help.empty() ? "" : " (" + s.parameters[i].help + ")"));
  // Divisions by expressions of the parameters alone (evaluated at p).
  std::vector<bool> aux_state(s.aux.size(), false);
  std::vector<double> aux_values(s.aux.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < s.aux.size(); ++k) {
    aux_state[k] = depends_on_state(s.aux[k], aux_state);
    if (!aux_state[k]) aux_values[k] = eval_params(s.aux[k], p, aux_values);
  }
  std::vector<NodePtr> all = s.aux;
  all.insert(all.end(), s.equations.begin(), s.equations.end());
  for (const auto& v : s.variables) {
    if (v.period) all.push_back(v.period);
    if (v.offset) all.push_back(v.offset);
  }
  for (const auto& e : all) {
    for_each_node(e, [&](const Node& n) {
      if ((n.op != Op::div && n.op != Op::mod) || depends_on_state(n.args[1], aux_state)) return;
      const double den = eval_params(n.args[1], p, aux_values);
      if (den == 0.0) {
        std::string values;
        for_each_node(n.args[1], [&](const Node& m) {
          if (m.op == Op::parameter)
            values += (values.empty() ? " (" : ", ") + m.name + " = " + format_double(p[static_cast<std::size_t>(m.index)]);
        });
        if (!values.empty()) values += ")";
        throw InvalidArgument(at(s.file, n.pos) + (n.op == Op::div ? "division by " : "mod by ") + to_text(n.args[1]) +
                              ", which is zero at these parameters" + values);
      }
    });
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    const auto& v = s.variables[i];
    if (!v.period) continue;
    const double per = eval_params(v.period, p, aux_values);
    if (!(per > 0.0) || !std::isfinite(per))
      throw InvalidArgument(at(s.file, v.pos) + "variable " + v.name + ": period " + to_text(v.period) + " = " +
                            format_double(per) + "; must be > 0");
  }
}

SystemSpec parse_system_text(std::string_view text, std::string_view file, std::string_view format) {
  Draft d;
  if (format == "toml") d = read_toml(text, file);
  else if (format == "ode") d = read_ode(text, file);
  else throw InvalidArgument("system file " + std::string(file) + ": format '" + std::string(format) + "'; must be toml or ode");
  d.spec.content_hash = fnv1a_hex(text);
  finish(d);
  return std::move(d.spec);
}

SystemSpec load_system_file(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  std::string format;
  if (ext == ".toml") format = "toml";
  else if (ext == ".ode") format = "ode";
  else throw InvalidArgument("--system-file " + path.string() + ": unknown extension '" + ext + "'; must be .toml or .ode");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument("--system-file " + path.string() + ": cannot be read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_system_text(ss.str(), path.string(), format);
}

std::string fnv1a_hex(std::string_view bytes) {
  const std::uint64_t h = fnv1a(bytes);  // core's FNV-1a (the shard check uses the same)
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  std::uint64_t v = h;
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 15u];
  return s;
}

}  // namespace tapdyn::usersys
