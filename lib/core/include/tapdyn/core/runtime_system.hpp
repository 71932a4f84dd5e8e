// SPDX-License-Identifier: MIT
#pragma once
/// The interface of systems defined at run time (user equation files, lib/usersys), so the
/// catalogues can hold them beside the built-in systems (maps::RuntimeMap, flows::RuntimeFlow)
/// without depending on how they are evaluated.

#include <functional>
#include <memory>
#include <string>

namespace tapdyn {

struct SystemInfo;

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

/// Registers a run-time system: `info` (kind map or flow, origin = the file it came from)
/// joins SystemRegistry and `sys` is kept for the catalogues' factories (maps::make_map,
/// flows::make_flow build their run-time alternative from it). Throws InvalidArgument if
/// the name is taken or the dimension does not match. Returns the stored descriptor.
const SystemInfo& register_runtime_system(SystemInfo info, std::shared_ptr<const RuntimeSystem> sys);

/// The implementation behind a registry entry, or null for a built-in system.
std::shared_ptr<const RuntimeSystem> runtime_system(const SystemInfo& entry);

/// Loads an equation file and registers it, returning the registered name. Core cannot read
/// equation files itself (lib/usersys depends on core); the program that links usersys
/// installs the loader once at start-up (tools/main.cpp) and the shared flags
/// (cli::add_system_flags: --system-file FILE, --system file:FILE) call it.
using SystemFileLoader = std::function<std::string(const std::string& path)>;
void set_system_file_loader(SystemFileLoader loader);
/// Calls the installed loader; throws InvalidArgument if none is installed.
std::string load_system_file(const std::string& path);

}  // namespace tapdyn
