// SPDX-License-Identifier: MIT
#pragma once
/// A loaded user system: its description, exact derivatives and an evaluator, either native
/// code generated from the expressions, compiled by the system compiler into a cached shared
/// object and loaded with dlopen, or the interpreter (the same operations, in the same order).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tapdyn/core/runtime_system.hpp"
#include "tapdyn/usersys/derivatives.hpp"
#include "tapdyn/usersys/equation_file.hpp"

namespace tapdyn::usersys {

/// How the expressions are evaluated.
enum class Backend {
  automatic,    ///< compiled if a compiler works, else interpreted (with a note)
  compiled,     ///< compiled; throws InvalidArgument if no compiler works
  interpreted,  ///< the bytecode interpreter (no compiler needed)
};
std::string_view to_string(Backend b);
/// Parses "auto", "compiled", "interpreted"; throws InvalidArgument naming `what`.
Backend parse_backend(std::string_view text, std::string_view what);

/// Where and how generated code is compiled.
struct BuildOptions {
  Backend backend = Backend::automatic;  ///< TAPDYN_USERSYS_BACKEND overrides `automatic`
  /// Cache directory; empty: $TAPDYN_CACHE_DIR, else $XDG_CACHE_HOME/tapdyn, else ~/.cache/tapdyn.
  std::filesystem::path cache_dir;
  /// Compiler; empty: $TAPDYN_CXX, else $CXX, else "c++" (one program name, found in PATH).
  std::string compiler;
};

/// The default cache directory (see BuildOptions::cache_dir).
std::filesystem::path default_cache_dir();

/// Version of the code generator; part of the cache key.
inline constexpr int generator_version = 1;
/// Compiler flags used for generated code (part of the cache key). -ffp-contract=off keeps
/// the operations as written (no FMA contraction), like tapdyn's own ISO C++ build.
inline constexpr const char* generated_code_flags = "-std=c++17 -O2 -fPIC -shared -ffp-contract=off -fno-math-errno";

/// How the evaluator was obtained (for reports and provenance).
struct BuildInfo {
  Backend backend = Backend::interpreted;  ///< compiled or interpreted
  bool cache_hit = false;                  ///< compiled: the shared object was already cached
  double compile_seconds = 0.0;            ///< compiled, cache miss: wall time of the compiler
  std::string object_path;                 ///< compiled: the shared object loaded
  std::string key;                         ///< cache key (hex)
  std::string note;                        ///< why the interpreter was used, if it was
};

/// Generated C++ source of a system (the text that is compiled), keyed by `key` (hex).
std::string generate_source(const SystemSpec& s, const Derivatives& d, const std::string& key);

class Model;
/// Reads `path`, derives, and builds an evaluator (see Backend). Throws InvalidArgument for
/// bad files (one line), IoError for an unusable cache directory.
std::shared_ptr<const Model> load_model(const std::filesystem::path& path, const BuildOptions& = {});
/// The same from a spec already read.
std::shared_ptr<const Model> make_model(SystemSpec spec, const BuildOptions& = {});

/// An immutable, thread-safe loaded system. Raw-array evaluation: x has dimension() values,
/// p has parameter_count() values; matrices are row-major.
class Model final : public RuntimeSystem {
 public:
  struct Impl;
  explicit Model(std::unique_ptr<Impl> impl);
  ~Model() override;
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  const SystemSpec& spec() const;
  const Derivatives& derivatives() const;
  const BuildInfo& build() const;
  int dimension() const override;
  int parameter_count() const override;

  /// f(x): the image (map) or the derivative (flow), before circle reduction.
  void f(const double* x, const double* p, double t, double* out) const override;
  /// ∂f/∂x, n×n row-major.
  void jacobian(const double* x, const double* p, double t, double* out) const override;
  /// ∂f/∂p, n×m row-major.
  void parameter_jacobian(const double* x, const double* p, double t, double* out) const;
  /// ∂f/∂t, n values (zeros for autonomous systems).
  void time_derivative(const double* x, const double* p, double t, double* out) const;
  /// Label of the smooth piece at x: a hash of every comparison and floor/mod/abs branch
  /// evaluated at x (0 if the system is smooth); a change along a branch is a border collision.
  long long piece(const double* x, const double* p, double t) const override;
  /// Periods and offsets of the circle variables at p (period 0 for an unwrapped variable).
  void domains(const double* p, double* periods, double* offsets) const override;
  /// Forcing period at p (NaN if autonomous).
  double forcing_period(const double* p) const override;
  bool domains_depend_on_parameters() const override;
  Kernel f_kernel() const override;
  Kernel jacobian_kernel() const override;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tapdyn::usersys
