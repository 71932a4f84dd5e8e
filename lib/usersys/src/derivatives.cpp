// SPDX-License-Identifier: MIT
#include "tapdyn/usersys/derivatives.hpp"

#include <ginac/ginac.h>

#include <cmath>
#include <map>
#include <string>

#include "tapdyn/core/error.hpp"

// Piecewise and non-smooth functions as GiNaC functions with their own derivative rules, so
// GiNaC's chain rule handles them. They never evaluate (no eval_func): they stay symbolic and
// are turned back into tapdyn nodes.
namespace tapdyn::usersys::detail {
DECLARE_FUNCTION_3P(td_if)
DECLARE_FUNCTION_2P(td_cmp_lt)
DECLARE_FUNCTION_2P(td_cmp_le)
DECLARE_FUNCTION_2P(td_cmp_gt)
DECLARE_FUNCTION_2P(td_cmp_ge)
DECLARE_FUNCTION_2P(td_cmp_eq)
DECLARE_FUNCTION_2P(td_cmp_ne)
DECLARE_FUNCTION_2P(td_and)
DECLARE_FUNCTION_2P(td_or)
DECLARE_FUNCTION_1P(td_not)
DECLARE_FUNCTION_1P(td_abs)
DECLARE_FUNCTION_1P(td_sign)
DECLARE_FUNCTION_1P(td_heav)
DECLARE_FUNCTION_1P(td_floor)
DECLARE_FUNCTION_1P(td_ceil)
DECLARE_FUNCTION_2P(td_mod)
DECLARE_FUNCTION_2P(td_min)
DECLARE_FUNCTION_2P(td_max)
DECLARE_FUNCTION_2P(td_atan2)

namespace {
GiNaC::ex zero_deriv1(const GiNaC::ex&, unsigned) { return 0; }
GiNaC::ex zero_deriv2(const GiNaC::ex&, const GiNaC::ex&, unsigned) { return 0; }
GiNaC::ex if_deriv(const GiNaC::ex& c, const GiNaC::ex&, const GiNaC::ex&, unsigned k) {
  if (k == 0) return 0;
  return k == 1 ? td_if(c, 1, 0) : td_if(c, 0, 1);
}
GiNaC::ex abs_deriv(const GiNaC::ex& u, unsigned) { return td_sign(u); }
GiNaC::ex mod_deriv(const GiNaC::ex& u, const GiNaC::ex& p, unsigned k) {
  // mod(u, P) = u − P·floor(u/P): ∂/∂u = 1, ∂/∂P = −floor(u/P) (off the jumps).
  return k == 0 ? GiNaC::ex(1) : -td_floor(u / p);
}
GiNaC::ex min_deriv(const GiNaC::ex& a, const GiNaC::ex& b, unsigned k) {
  // min(a, b) = b < a ? b : a
  return k == 0 ? td_if(td_cmp_lt(b, a), 0, 1) : td_if(td_cmp_lt(b, a), 1, 0);
}
GiNaC::ex max_deriv(const GiNaC::ex& a, const GiNaC::ex& b, unsigned k) {
  // max(a, b) = a < b ? b : a
  return k == 0 ? td_if(td_cmp_lt(a, b), 0, 1) : td_if(td_cmp_lt(a, b), 1, 0);
}
GiNaC::ex atan2_deriv(const GiNaC::ex& y, const GiNaC::ex& x, unsigned k) {
  const GiNaC::ex r2 = x * x + y * y;
  return k == 0 ? x / r2 : -y / r2;
}
}  // namespace

REGISTER_FUNCTION(td_if, derivative_func(if_deriv))
REGISTER_FUNCTION(td_cmp_lt, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_cmp_le, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_cmp_gt, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_cmp_ge, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_cmp_eq, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_cmp_ne, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_and, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_or, derivative_func(zero_deriv2))
REGISTER_FUNCTION(td_not, derivative_func(zero_deriv1))
REGISTER_FUNCTION(td_abs, derivative_func(abs_deriv))
REGISTER_FUNCTION(td_sign, derivative_func(zero_deriv1))
REGISTER_FUNCTION(td_heav, derivative_func(zero_deriv1))
REGISTER_FUNCTION(td_floor, derivative_func(zero_deriv1))
REGISTER_FUNCTION(td_ceil, derivative_func(zero_deriv1))
REGISTER_FUNCTION(td_mod, derivative_func(mod_deriv))
REGISTER_FUNCTION(td_min, derivative_func(min_deriv))
REGISTER_FUNCTION(td_max, derivative_func(max_deriv))
REGISTER_FUNCTION(td_atan2, derivative_func(atan2_deriv))
}  // namespace tapdyn::usersys::detail

namespace tapdyn::usersys {

namespace {

using GiNaC::ex;
namespace gd = detail;

struct Symbols {
  std::vector<GiNaC::realsymbol> x, p;
  GiNaC::realsymbol t{"t"};
};

ex to_ginac(const NodePtr& e, const Symbols& s, const std::vector<ex>& aux) {
  const auto a = [&](std::size_t k) { return to_ginac(e->args[k], s, aux); };
  switch (e->op) {
    case Op::number: {
      const double v = e->value;
      // Small integers stay exact (so x^2 differentiates to 2*x); other numbers as doubles.
      if (std::abs(v) < 1e15 && v == std::floor(v)) return GiNaC::numeric(static_cast<long>(v));
      return GiNaC::numeric(v);
    }
    case Op::variable: return s.x[static_cast<std::size_t>(e->index)];
    case Op::parameter: return s.p[static_cast<std::size_t>(e->index)];
    case Op::aux: return aux[static_cast<std::size_t>(e->index)];
    case Op::time: return s.t;
    case Op::neg: return -a(0);
    case Op::add: return a(0) + a(1);
    case Op::sub: return a(0) - a(1);
    case Op::mul: return a(0) * a(1);
    case Op::div: return a(0) / a(1);
    case Op::pow: return GiNaC::pow(a(0), a(1));
    case Op::lt: return gd::td_cmp_lt(a(0), a(1));
    case Op::le: return gd::td_cmp_le(a(0), a(1));
    case Op::gt: return gd::td_cmp_gt(a(0), a(1));
    case Op::ge: return gd::td_cmp_ge(a(0), a(1));
    case Op::eq: return gd::td_cmp_eq(a(0), a(1));
    case Op::ne: return gd::td_cmp_ne(a(0), a(1));
    case Op::and_: return gd::td_and(a(0), a(1));
    case Op::or_: return gd::td_or(a(0), a(1));
    case Op::not_: return gd::td_not(a(0));
    case Op::if_: return gd::td_if(a(0), a(1), a(2));
    case Op::sin: return GiNaC::sin(a(0));
    case Op::cos: return GiNaC::cos(a(0));
    case Op::tan: return GiNaC::tan(a(0));
    case Op::asin: return GiNaC::asin(a(0));
    case Op::acos: return GiNaC::acos(a(0));
    case Op::atan: return GiNaC::atan(a(0));
    case Op::sinh: return GiNaC::sinh(a(0));
    case Op::cosh: return GiNaC::cosh(a(0));
    case Op::tanh: return GiNaC::tanh(a(0));
    case Op::exp: return GiNaC::exp(a(0));
    case Op::log: return GiNaC::log(a(0));
    case Op::log10: return GiNaC::log(a(0)) / GiNaC::log(GiNaC::numeric(10));
    case Op::sqrt: return GiNaC::sqrt(a(0));
    case Op::abs: return gd::td_abs(a(0));
    case Op::floor: return gd::td_floor(a(0));
    case Op::ceil: return gd::td_ceil(a(0));
    case Op::sign: return gd::td_sign(a(0));
    case Op::heav: return gd::td_heav(a(0));
    case Op::atan2: return gd::td_atan2(a(0), a(1));
    case Op::mod: return gd::td_mod(a(0), a(1));
    case Op::min: return gd::td_min(a(0), a(1));
    case Op::max: return gd::td_max(a(0), a(1));
    case Op::ident: break;
  }
  throw InvalidArgument("internal: unresolved symbol '" + e->name + "' in derivative");
}

class FromGinac {
 public:
  FromGinac(const Symbols& s, const SystemSpec& spec) : s_(s), spec_(spec) {
    const std::pair<unsigned, Op> table[] = {
        {gd::td_if_SERIAL::serial, Op::if_},        {gd::td_cmp_lt_SERIAL::serial, Op::lt},
        {gd::td_cmp_le_SERIAL::serial, Op::le},     {gd::td_cmp_gt_SERIAL::serial, Op::gt},
        {gd::td_cmp_ge_SERIAL::serial, Op::ge},     {gd::td_cmp_eq_SERIAL::serial, Op::eq},
        {gd::td_cmp_ne_SERIAL::serial, Op::ne},     {gd::td_and_SERIAL::serial, Op::and_},
        {gd::td_or_SERIAL::serial, Op::or_},        {gd::td_not_SERIAL::serial, Op::not_},
        {gd::td_abs_SERIAL::serial, Op::abs},       {gd::td_sign_SERIAL::serial, Op::sign},
        {gd::td_heav_SERIAL::serial, Op::heav},     {gd::td_floor_SERIAL::serial, Op::floor},
        {gd::td_ceil_SERIAL::serial, Op::ceil},     {gd::td_mod_SERIAL::serial, Op::mod},
        {gd::td_min_SERIAL::serial, Op::min},       {gd::td_max_SERIAL::serial, Op::max},
        {gd::td_atan2_SERIAL::serial, Op::atan2}};
    for (const auto& [k, v] : table) ops_[k] = v;
    const std::pair<std::string, Op> builtin[] = {
        {"sin", Op::sin},   {"cos", Op::cos},   {"tan", Op::tan},   {"asin", Op::asin}, {"acos", Op::acos},
        {"atan", Op::atan}, {"sinh", Op::sinh}, {"cosh", Op::cosh}, {"tanh", Op::tanh}, {"exp", Op::exp},
        {"log", Op::log}};
    for (const auto& [k, v] : builtin) named_[k] = v;
  }

  NodePtr operator()(const ex& e) const {
    using namespace GiNaC;
    if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      if (!n.is_real()) throw InvalidArgument(spec_.file + ": a derivative is complex (internal)");
      return make_number(n.to_double());
    }
    if (is_a<symbol>(e)) {
      auto n = std::make_shared<Node>();
      for (std::size_t i = 0; i < s_.x.size(); ++i)
        if (e.is_equal(s_.x[i])) {
          n->op = Op::variable;
          n->index = static_cast<int>(i);
          n->name = spec_.variables[i].name;
          return n;
        }
      for (std::size_t i = 0; i < s_.p.size(); ++i)
        if (e.is_equal(s_.p[i])) {
          n->op = Op::parameter;
          n->index = static_cast<int>(i);
          n->name = spec_.parameters[i].name;
          return n;
        }
      if (e.is_equal(s_.t)) {
        n->op = Op::time;
        n->name = "t";
        return n;
      }
      throw InvalidArgument("internal: unknown symbol in a derivative");
    }
    if (is_a<constant>(e)) return make_number(ex_to<numeric>(e.evalf()).to_double());
    if (is_a<add>(e)) {
      NodePtr acc = (*this)(e.op(0));
      for (std::size_t i = 1; i < e.nops(); ++i) {
        // a + (−1)·b is written a − b.
        const ex term = e.op(i);
        if (is_a<mul>(term) && is_a<numeric>(term.op(term.nops() - 1)) &&
            ex_to<numeric>(term.op(term.nops() - 1)).is_equal(numeric(-1))) {
          acc = make_node(Op::sub, {acc, (*this)(-term)});
        } else {
          acc = make_node(Op::add, {acc, (*this)(term)});
        }
      }
      return acc;
    }
    if (is_a<mul>(e)) {
      // Numerator factors, then divide by the factors with negative integer exponents.
      NodePtr num, den;
      bool negate = false;
      for (std::size_t i = 0; i < e.nops(); ++i) {
        const ex f = e.op(i);
        if (is_a<numeric>(f) && ex_to<numeric>(f).is_equal(numeric(-1))) {
          negate = !negate;
          continue;
        }
        if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer() &&
            ex_to<numeric>(f.op(1)).is_negative()) {
          const NodePtr d = (*this)(GiNaC::pow(f.op(0), -f.op(1)));
          den = den ? make_node(Op::mul, {den, d}) : d;
          continue;
        }
        const NodePtr n = (*this)(f);
        num = num ? make_node(Op::mul, {num, n}) : n;
      }
      if (!num) num = make_number(1.0);
      NodePtr r = den ? make_node(Op::div, {num, den}) : num;
      return negate ? make_node(Op::neg, {r}) : r;
    }
    if (is_a<power>(e)) {
      const ex b = e.op(0), x = e.op(1);
      if (is_a<numeric>(x)) {
        const numeric& k = ex_to<numeric>(x);
        if (k.is_equal(numeric(1, 2))) return make_node(Op::sqrt, {(*this)(b)});
        if (k.is_equal(numeric(2))) {
          const NodePtr nb = (*this)(b);
          return make_node(Op::mul, {nb, nb});
        }
        if (k.is_integer() && k.is_negative()) return make_node(Op::div, {make_number(1.0), (*this)(GiNaC::pow(b, -x))});
      }
      return make_node(Op::pow, {(*this)(b), (*this)(x)});
    }
    if (is_a<function>(e)) {
      const function& f = ex_to<function>(e);
      std::vector<NodePtr> args;
      for (std::size_t i = 0; i < e.nops(); ++i) args.push_back((*this)(e.op(i)));
      if (auto it = ops_.find(f.get_serial()); it != ops_.end()) return make_node(it->second, std::move(args));
      if (auto it = named_.find(f.get_name()); it != named_.end()) return make_node(it->second, std::move(args));
      throw InvalidArgument(spec_.file + ": the derivative uses " + f.get_name() + ", which tapdyn cannot evaluate");
    }
    throw InvalidArgument(spec_.file + ": a derivative has a form tapdyn cannot evaluate (internal)");
  }

 private:
  const Symbols& s_;
  const SystemSpec& spec_;
  std::map<unsigned, Op> ops_;
  std::map<std::string, Op> named_;
};

}  // namespace

Derivatives derive(const SystemSpec& spec) {
  Symbols s;
  for (const auto& v : spec.variables) s.x.emplace_back("x_" + v.name);
  for (const auto& p : spec.parameters) s.p.emplace_back("p_" + p.name);
  std::vector<ex> aux;
  for (const auto& a : spec.aux) aux.push_back(to_ginac(a, s, aux));
  std::vector<ex> f;
  for (const auto& e : spec.equations) f.push_back(to_ginac(e, s, aux));
  Derivatives d;
  d.n = static_cast<int>(spec.variables.size());
  d.m = static_cast<int>(spec.parameters.size());
  const FromGinac back(s, spec);
  for (const auto& fi : f) {
    for (const auto& xj : s.x) d.jx.push_back(back(fi.diff(xj)));
    for (const auto& pk : s.p) d.jp.push_back(back(fi.diff(pk)));
    d.jt.push_back(back(fi.diff(s.t)));
  }
  return d;
}

}  // namespace tapdyn::usersys
