// SPDX-License-Identifier: MIT
#pragma once
/// The interface of systems defined at run time (user equation files, lib/usersys), so the
/// catalogues can hold them beside the built-in systems (maps::RuntimeMap, flows::RuntimeFlow)
/// without depending on how they are evaluated.

namespace tapdyn {

/// A right-hand side known at run time: x has dimension() values, p parameter_count() values,
/// matrices are row-major. Implementations are immutable and thread-safe.
class RuntimeSystem {
 public:
  /// Native evaluation kernel out = g(x, p, t), or null (then call the virtual functions).
  using Kernel = void (*)(const double* x, const double* p, double t, double* out);
  virtual ~RuntimeSystem() = default;
  virtual int dimension() const = 0;
  virtual int parameter_count() const = 0;
  /// f(x): the image (map, before circle reduction) or the time derivative (flow).
  virtual void f(const double* x, const double* p, double t, double* out) const = 0;
  /// ∂f/∂x, n×n row-major.
  virtual void jacobian(const double* x, const double* p, double t, double* out) const = 0;
  /// Label of the smooth piece at x (border collisions); 0 if smooth.
  virtual long long piece(const double* x, const double* p, double t) const = 0;
  /// Circle periods (0: not a circle) and lower ends of the circles at p.
  virtual void domains(const double* p, double* periods, double* offsets) const = 0;
  /// Forcing period at p (NaN if autonomous).
  virtual double forcing_period(const double* p) const = 0;
  /// True if some circle's period or offset is an expression of the parameters.
  virtual bool domains_depend_on_parameters() const = 0;
  /// Native kernels of f and ∂f/∂x if compiled, else null.
  virtual Kernel f_kernel() const = 0;
  virtual Kernel jacobian_kernel() const = 0;
};

}  // namespace tapdyn
