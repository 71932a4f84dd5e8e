// SPDX-License-Identifier: MIT
#include "tapdyn/usersys/expression.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "tapdyn/core/error.hpp"
#include "tapdyn/core/number.hpp"

namespace tapdyn::usersys {

NodePtr make_number(double v) {
  auto n = std::make_shared<Node>();
  n->op = Op::number;
  n->value = v;
  return n;
}

NodePtr make_node(Op op, std::vector<NodePtr> args) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->args = std::move(args);
  return n;
}

namespace {

struct FunctionEntry {
  std::string_view name;
  Op op;
  int arity;
};
constexpr std::array<FunctionEntry, 25> functions{{
    {"sin", Op::sin, 1},     {"cos", Op::cos, 1},     {"tan", Op::tan, 1},   {"asin", Op::asin, 1},
    {"acos", Op::acos, 1},   {"atan", Op::atan, 1},   {"sinh", Op::sinh, 1}, {"cosh", Op::cosh, 1},
    {"tanh", Op::tanh, 1},   {"exp", Op::exp, 1},     {"ln", Op::log, 1},    {"log", Op::log, 1},
    {"log10", Op::log10, 1}, {"sqrt", Op::sqrt, 1},   {"abs", Op::abs, 1},   {"floor", Op::floor, 1},
    {"ceil", Op::ceil, 1},   {"sign", Op::sign, 1},   {"heav", Op::heav, 1}, {"atan2", Op::atan2, 2},
    {"mod", Op::mod, 2},     {"min", Op::min, 2},     {"max", Op::max, 2},   {"if", Op::if_, 3},
    {"not", Op::not_, 1},
}};

std::string known_functions() {
  std::string s;
  for (const auto& f : functions) {
    if (!s.empty()) s += ", ";
    s += f.name;
  }
  return s + ", pow, heaviside";
}

const FunctionEntry* find_function(std::string_view name) {
  if (name == "heaviside") return find_function("heav");
  if (name == "fabs") return find_function("abs");
  for (const auto& f : functions)
    if (f.name == name) return &f;
  return nullptr;
}

class Parser {
 public:
  Parser(std::string_view text, SourcePos origin, std::string_view file)
      : text_(text), origin_(origin), file_(file) {}

  NodePtr parse_all() {
    skip_space();
    if (at_end()) fail("expected an expression");
    NodePtr e = parse_or();
    skip_space();
    if (!at_end()) fail("expected an operator or the end of the expression");
    return e;
  }

 private:
  std::string_view text_;
  SourcePos origin_;
  std::string_view file_;
  std::size_t i_ = 0;

  bool at_end() const { return i_ >= text_.size(); }
  char peek(std::size_t k = 0) const { return i_ + k < text_.size() ? text_[i_ + k] : '\0'; }
  SourcePos pos() const { return {origin_.line, origin_.column + static_cast<int>(i_)}; }

  [[noreturn]] void fail(const std::string& what) const {
    const SourcePos p = pos();
    std::string found = at_end() ? "end of line" : "'" + std::string(1, peek()) + "'";
    throw InvalidArgument(std::string(file_) + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                          ": " + what + ", found " + found);
  }

  void skip_space() {
    while (!at_end() && (peek() == ' ' || peek() == '\t')) ++i_;
  }
  bool accept(std::string_view tok) {
    skip_space();
    if (text_.substr(i_, tok.size()) == tok) {
      i_ += tok.size();
      return true;
    }
    return false;
  }

  NodePtr node(Op op, std::vector<NodePtr> args, SourcePos p) {
    auto n = std::make_shared<Node>();
    n->op = op;
    n->args = std::move(args);
    n->pos = p;
    return n;
  }

  NodePtr parse_or() {
    NodePtr l = parse_and();
    for (;;) {
      const SourcePos p = pos();
      if (accept("||") || accept("|")) l = node(Op::or_, {l, parse_and()}, p);
      else return l;
    }
  }
  NodePtr parse_and() {
    NodePtr l = parse_cmp();
    for (;;) {
      const SourcePos p = pos();
      if (accept("&&") || accept("&")) l = node(Op::and_, {l, parse_cmp()}, p);
      else return l;
    }
  }
  NodePtr parse_cmp() {
    NodePtr l = parse_sum();
    const SourcePos p = pos();
    Op op;
    if (accept("<=")) op = Op::le;
    else if (accept(">=")) op = Op::ge;
    else if (accept("==")) op = Op::eq;
    else if (accept("!=")) op = Op::ne;
    else if (accept("<")) op = Op::lt;
    else if (accept(">")) op = Op::gt;
    else return l;
    NodePtr r = parse_sum();
    skip_space();
    if (peek() == '<' || peek() == '>' || (peek() == '=' && peek(1) == '=') || (peek() == '!' && peek(1) == '='))
      fail("expected one comparison (chains like a < b < c are not allowed)");
    return node(op, {l, r}, p);
  }
  NodePtr parse_sum() {
    NodePtr l = parse_prod();
    for (;;) {
      const SourcePos p = pos();
      if (accept("+")) l = node(Op::add, {l, parse_prod()}, p);
      else if (accept("-")) l = node(Op::sub, {l, parse_prod()}, p);
      else return l;
    }
  }
  NodePtr parse_prod() {
    NodePtr l = parse_unary();
    for (;;) {
      skip_space();
      const SourcePos p = pos();
      if (peek() == '*' && peek(1) == '*') return l;  // power, handled below
      if (accept("*")) l = node(Op::mul, {l, parse_unary()}, p);
      else if (accept("/")) l = node(Op::div, {l, parse_unary()}, p);
      else return l;
    }
  }
  // Unary minus binds tighter than * and / (as in C++: -a*b is (-a)*b) but looser than ^
  // (-x^2 is -(x^2), as in mathematics and XPPAUT).
  NodePtr parse_unary() {
    const SourcePos p = pos();
    if (accept("-")) return node(Op::neg, {parse_unary()}, p);
    if (accept("+")) return parse_unary();
    if (accept("!")) return node(Op::not_, {parse_unary()}, p);
    return parse_power();
  }
  NodePtr parse_power() {
    NodePtr base = parse_primary();
    const SourcePos p = pos();
    if (accept("^") || accept("**")) return node(Op::pow, {base, parse_unary()}, p);
    return base;
  }
  NodePtr parse_primary() {
    skip_space();
    const SourcePos p = pos();
    const char c = peek();
    if (c == '(') {
      ++i_;
      NodePtr e = parse_or();
      if (!accept(")")) fail("expected ')'");
      return e;
    }
    if ((c >= '0' && c <= '9') || c == '.') return parse_number();
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_') {
      const std::size_t b = i_;
      while (!at_end() && (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_')) ++i_;
      std::string name(text_.substr(b, i_ - b));
      skip_space();
      if (peek() == '(') {
        ++i_;
        std::vector<NodePtr> args;
        skip_space();
        if (peek() != ')') {
          for (;;) {
            args.push_back(parse_or());
            if (accept(",")) continue;
            if (accept(")")) break;
            fail("expected ',' or ')' in the arguments of " + name);
          }
        } else {
          ++i_;
        }
        if (name == "if" && args.size() == 1 && accept("then")) {
          // XPPAUT's if(c)then(a)else(b).
          if (!accept("(")) fail("expected '(' after then");
          args.push_back(parse_or());
          if (!accept(")")) fail("expected ')'");
          if (!accept("else")) fail("expected else(...) after if(...)then(...)");
          if (!accept("(")) fail("expected '(' after else");
          args.push_back(parse_or());
          if (!accept(")")) fail("expected ')'");
        }
        if (name == "pow") {
          if (args.size() != 2) throw_at(p, "pow takes 2 arguments, given " + std::to_string(args.size()));
          return node(Op::pow, std::move(args), p);
        }
        const FunctionEntry* f = find_function(name);
        if (f == nullptr) {
          // A call of a user-defined function (expanded by the reader) or an unknown one
          // (refused by resolve).
          auto n = std::make_shared<Node>();
          n->op = Op::ident;
          n->name = std::move(name);
          n->pos = p;
          n->args = std::move(args);
          return n;
        }
        if (static_cast<int>(args.size()) != f->arity)
          throw_at(p, name + " takes " + std::to_string(f->arity) + " argument" + (f->arity == 1 ? "" : "s") +
                          ", given " + std::to_string(args.size()));
        return node(f->op, std::move(args), p);
      }
      auto n = std::make_shared<Node>();
      n->op = Op::ident;
      n->name = std::move(name);
      n->pos = p;
      return n;
    }
    fail("expected a number, a name, a function call or '('");
  }
  NodePtr parse_number() {
    const SourcePos p = pos();
    const std::size_t b = i_;
    while (!at_end() && std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
    if (peek() == '.') {
      ++i_;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
    }
    if ((peek() == 'e' || peek() == 'E') &&
        (std::isdigit(static_cast<unsigned char>(peek(1))) ||
         ((peek(1) == '+' || peek(1) == '-') && std::isdigit(static_cast<unsigned char>(peek(2)))))) {
      i_ += 2;
      while (!at_end() && std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
    }
    const std::string_view lit = text_.substr(b, i_ - b);
    double v = 0.0;
    // std::from_chars: correctly rounded and locale-independent.
    const auto r = std::from_chars(lit.data(), lit.data() + lit.size(), v);
    if (r.ec != std::errc{} || r.ptr != lit.data() + lit.size() || lit == ".")
      throw_at(p, "malformed number '" + std::string(lit) + "'");
    if (!std::isfinite(v)) throw_at(p, "number '" + std::string(lit) + "' is out of range");
    auto n = std::make_shared<Node>();
    n->op = Op::number;
    n->value = v;
    n->pos = p;
    return n;
  }
  [[noreturn]] void throw_at(SourcePos p, const std::string& what) const {
    throw InvalidArgument(std::string(file_) + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                          ": " + what);
  }
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) {
    if (!s.empty()) s += ", ";
    s += x;
  }
  return s;
}

int index_of(const std::vector<std::string>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == name) return static_cast<int>(i);
  return -1;
}

void emit(const NodePtr& e, std::vector<Program::Instr>& code, int depth, int& max_depth) {
  max_depth = std::max(max_depth, depth + 1);
  int k = 0;
  for (const auto& a : e->args) emit(a, code, depth + k++, max_depth);
  code.push_back({e->op, e->index, e->value});
}

}  // namespace

std::string_view function_name(Op op) {
  if (op == Op::pow) return "pow";
  if (op == Op::log) return "log";
  for (const auto& f : functions)
    if (f.op == op) return f.name;
  return "";
}

int arity(Op op) {
  if (op == Op::pow) return 2;
  for (const auto& f : functions)
    if (f.op == op) return f.arity;
  return 0;
}

bool is_identifier(std::string_view s) {
  if (s.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

NodePtr parse_expression(std::string_view text, SourcePos origin, std::string_view file) {
  return Parser(text, origin, file).parse_all();
}

NodePtr resolve(const NodePtr& e, const SymbolTable& s, std::string_view file) {
  if (e->op == Op::ident) {
    auto n = std::make_shared<Node>(*e);
    const std::string where = std::string(file) + ":" + std::to_string(e->pos.line) + ":" +
                              std::to_string(e->pos.column) + ": ";
    if (!e->args.empty()) throw InvalidArgument(where + "unknown function '" + e->name + "'; known: " + known_functions());
    if (int i = index_of(s.variables, e->name); i >= 0) {
      n->op = Op::variable;
      n->index = i;
    } else if (int j = index_of(s.parameters, e->name); j >= 0) {
      n->op = Op::parameter;
      n->index = j;
    } else if (int k = index_of(s.aux, e->name); k >= 0) {
      n->op = Op::aux;
      n->index = k;
    } else if (e->name == "t") {
      if (!s.has_time) throw InvalidArgument(where + "'t' is not defined in a map (maps have no time)");
      n->op = Op::time;
    } else if (e->name == "pi") {
      n->op = Op::number;
      n->value = std::numbers::pi;
    } else {
      std::vector<std::string> known = s.variables;
      known.insert(known.end(), s.parameters.begin(), s.parameters.end());
      known.insert(known.end(), s.aux.begin(), s.aux.end());
      if (s.has_time) known.push_back("t");
      known.push_back("pi");
      throw InvalidArgument(where + "unknown symbol '" + e->name + "'; known: " + join(known));
    }
    return n;
  }
  if (e->args.empty()) return e;
  auto n = std::make_shared<Node>(*e);
  for (auto& a : n->args) a = resolve(a, s, file);
  return n;
}

Program compile_program(const std::vector<NodePtr>& aux, const std::vector<NodePtr>& outputs) {
  Program p;
  for (const auto& a : aux) {
    p.aux.emplace_back();
    emit(a, p.aux.back(), 0, p.max_depth);
  }
  for (const auto& o : outputs) {
    p.outputs.emplace_back();
    emit(o, p.outputs.back(), 0, p.max_depth);
  }
  if (p.max_depth > max_stack_depth)
    throw InvalidArgument("expression nesting depth " + std::to_string(p.max_depth) + " exceeds " +
                          std::to_string(max_stack_depth));
  return p;
}

double apply(Op op, double a) {
  switch (op) {
    case Op::neg: return -a;
    case Op::not_: return a == 0.0 ? 1.0 : 0.0;
    case Op::sin: return std::sin(a);
    case Op::cos: return std::cos(a);
    case Op::tan: return std::tan(a);
    case Op::asin: return std::asin(a);
    case Op::acos: return std::acos(a);
    case Op::atan: return std::atan(a);
    case Op::sinh: return std::sinh(a);
    case Op::cosh: return std::cosh(a);
    case Op::tanh: return std::tanh(a);
    case Op::exp: return std::exp(a);
    case Op::log: return std::log(a);
    case Op::log10: return std::log10(a);
    case Op::sqrt: return std::sqrt(a);
    case Op::abs: return std::fabs(a);
    case Op::floor: return std::floor(a);
    case Op::ceil: return std::ceil(a);
    case Op::sign: return a > 0.0 ? 1.0 : (a < 0.0 ? -1.0 : 0.0);
    case Op::heav: return a >= 0.0 ? 1.0 : 0.0;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

double apply(Op op, double a, double b) {
  switch (op) {
    case Op::add: return a + b;
    case Op::sub: return a - b;
    case Op::mul: return a * b;
    case Op::div: return a / b;
    case Op::pow: return std::pow(a, b);
    case Op::lt: return a < b ? 1.0 : 0.0;
    case Op::le: return a <= b ? 1.0 : 0.0;
    case Op::gt: return a > b ? 1.0 : 0.0;
    case Op::ge: return a >= b ? 1.0 : 0.0;
    case Op::eq: return a == b ? 1.0 : 0.0;
    case Op::ne: return a != b ? 1.0 : 0.0;
    case Op::and_: return (a != 0.0 && b != 0.0) ? 1.0 : 0.0;
    case Op::or_: return (a != 0.0 || b != 0.0) ? 1.0 : 0.0;
    case Op::atan2: return std::atan2(a, b);
    case Op::mod: {  // tapdyn::wrap(a, b)
      double r = std::fmod(a, b);
      if (r < 0.0) r += b;
      if (r >= b) r = 0.0;
      return r;
    }
    case Op::min: return b < a ? b : a;
    case Op::max: return a < b ? b : a;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

void run(const Program& prog, const double* x, const double* p, double t, double* aux_work, double* out) {
  double stack[max_stack_depth];
  const auto exec = [&](const std::vector<Program::Instr>& code) {
    int sp = 0;
    for (const auto& in : code) {
      switch (in.op) {
        case Op::number: stack[sp++] = in.value; break;
        case Op::variable: stack[sp++] = x[in.index]; break;
        case Op::parameter: stack[sp++] = p[in.index]; break;
        case Op::aux: stack[sp++] = aux_work[in.index]; break;
        case Op::time: stack[sp++] = t; break;
        case Op::if_:
          sp -= 2;
          stack[sp - 1] = stack[sp - 1] != 0.0 ? stack[sp] : stack[sp + 1];
          break;
        default:
          if (arity(in.op) == 2 || (in.op >= Op::add && in.op <= Op::or_ && in.op != Op::not_)) {
            --sp;
            stack[sp - 1] = apply(in.op, stack[sp - 1], stack[sp]);
          } else {
            stack[sp - 1] = apply(in.op, stack[sp - 1]);
          }
      }
    }
    return stack[0];
  };
  for (std::size_t k = 0; k < prog.aux.size(); ++k) aux_work[k] = exec(prog.aux[k]);
  for (std::size_t k = 0; k < prog.outputs.size(); ++k) out[k] = exec(prog.outputs[k]);
}

namespace {
std::string number_cpp(double v) {
  if (std::isnan(v)) return "std::numeric_limits<double>::quiet_NaN()";
  if (std::isinf(v)) return v > 0 ? "std::numeric_limits<double>::infinity()" : "(-std::numeric_limits<double>::infinity())";
  std::string s = format_double(v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return v < 0 || s[0] == '-' ? "(" + s + ")" : s;
}

const char* infix(Op op) {
  switch (op) {
    case Op::add: return " + ";
    case Op::sub: return " - ";
    case Op::mul: return " * ";
    case Op::div: return " / ";
    default: return nullptr;
  }
}

std::string render(const NodePtr& e, bool cpp) {
  const auto arg = [&](std::size_t k) { return render(e->args[k], cpp); };
  switch (e->op) {
    case Op::number: return cpp ? number_cpp(e->value) : format_double(e->value);
    case Op::variable: return cpp ? "x[" + std::to_string(e->index) + "]" : e->name;
    case Op::parameter: return cpp ? "p[" + std::to_string(e->index) + "]" : e->name;
    case Op::aux: return cpp ? "a[" + std::to_string(e->index) + "]" : e->name;
    case Op::time: return "t";
    case Op::ident: return cpp ? "0.0" : e->name;  // unresolved: never reaches codegen
    case Op::neg: return "(-" + arg(0) + ")";
    case Op::add: case Op::sub: case Op::mul: case Op::div:
      return "(" + arg(0) + infix(e->op) + arg(1) + ")";
    case Op::pow: return cpp ? "std::pow(" + arg(0) + ", " + arg(1) + ")" : "(" + arg(0) + "^" + arg(1) + ")";
    case Op::if_:
      return cpp ? "((" + arg(0) + ") != 0.0 ? " + arg(1) + " : " + arg(2) + ")"
                 : "if(" + arg(0) + ", " + arg(1) + ", " + arg(2) + ")";
    default: break;
  }
  // Comparisons and logic: C++ operators (1.0/0.0); functions: td_ helpers or std::.
  const char* rel = nullptr;
  switch (e->op) {
    case Op::lt: rel = " < "; break;
    case Op::le: rel = " <= "; break;
    case Op::gt: rel = " > "; break;
    case Op::ge: rel = " >= "; break;
    case Op::eq: rel = " == "; break;
    case Op::ne: rel = " != "; break;
    default: break;
  }
  if (rel != nullptr) return cpp ? "((" + arg(0) + rel + arg(1) + ") ? 1.0 : 0.0)" : "(" + arg(0) + rel + arg(1) + ")";
  if (e->op == Op::and_)
    return cpp ? "((" + arg(0) + " != 0.0 && " + arg(1) + " != 0.0) ? 1.0 : 0.0)" : "(" + arg(0) + " && " + arg(1) + ")";
  if (e->op == Op::or_)
    return cpp ? "((" + arg(0) + " != 0.0 || " + arg(1) + " != 0.0) ? 1.0 : 0.0)" : "(" + arg(0) + " || " + arg(1) + ")";
  const std::string_view fname = function_name(e->op);
  std::string s;
  if (cpp) {
    switch (e->op) {
      case Op::abs: s = "std::fabs"; break;
      case Op::not_: case Op::sign: case Op::heav: case Op::mod: case Op::min: case Op::max:
        s = "td_" + std::string(fname);
        break;
      default: s = "std::" + std::string(fname);
    }
  } else {
    s = std::string(fname);
  }
  s += "(";
  for (std::size_t k = 0; k < e->args.size(); ++k) s += (k ? ", " : "") + arg(k);
  return s + ")";
}
}  // namespace

std::string to_cpp(const NodePtr& e) { return render(e, true); }
std::string to_text(const NodePtr& e) { return render(e, false); }

}  // namespace tapdyn::usersys
