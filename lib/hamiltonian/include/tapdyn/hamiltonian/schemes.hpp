// SPDX-License-Identifier: MIT
#pragma once
/// The scheme registry: every integrator that `tapdyn hamiltonian`, `tapdyn invariants`, their
/// --help and the conformance tests know, with its order, structure and source. A new scheme is
/// its coefficients (or stepper) plus one `register_scheme` call in src/schemes.cpp (or at run
/// time); which systems it accepts follows from the stepper's type.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "tapdyn/core/error.hpp"
#include "tapdyn/hamiltonian/integrators/composition.hpp"
#include "tapdyn/hamiltonian/integrators/stepper_base.hpp"
#include "tapdyn/hamiltonian/systems.hpp"

namespace tapdyn::hamiltonian {

/// The Hamiltonian systems, as a value (dispatch with std::visit once, outside the step loop).
using System = std::variant<PointVortices, PointMagnets, BecVortices>;

/// The systems' names, in the order of System's alternatives: "vortices", "magnets", "bec".
std::string_view system_name(const System& s);
std::string_view system_name(std::size_t index);
/// Index of the alternative named `name` in System; throws InvalidArgument naming the known ones.
std::size_t system_index(std::string_view name);

/// A stepper of any registered scheme, bound to no system: do_step works on every system the
/// scheme accepts (a virtual call per step, negligible next to a step's O(N²) work). Models
/// odeint's Stepper like the concrete steppers, so `integrate` drives it unchanged.
class AnyStepper : public StepperTypes {
 public:
  template <class S>
  explicit AnyStepper(S stepper) : impl_(std::make_unique<Model<S>>(std::move(stepper))) {}
  AnyStepper(const AnyStepper& o) : StepperTypes(o), impl_(o.impl_->clone()) {}
  AnyStepper& operator=(const AnyStepper& o) {
    impl_ = o.impl_->clone();
    return *this;
  }
  AnyStepper(AnyStepper&&) noexcept = default;
  AnyStepper& operator=(AnyStepper&&) noexcept = default;

  order_type order() const { return impl_->order(); }
  void do_step(const PointVortices& s, state_type& x, time_type t, time_type dt) { impl_->step(s, x, t, dt); }
  void do_step(const PointMagnets& s, state_type& x, time_type t, time_type dt) { impl_->step(s, x, t, dt); }
  void do_step(const BecVortices& s, state_type& x, time_type t, time_type dt) { impl_->step(s, x, t, dt); }
  /// False if an implicit stage iteration failed in the last do_step (explicit schemes: true).
  bool converged() const { return impl_->converged(); }

  /// Whether a stepper of type S can step system Sys (Composition<B> as B can).
  template <class S, class Sys>
  static constexpr bool accepts() {
    if constexpr (requires { typename S::composed_type; }) return accepts<typename S::composed_type, Sys>();
    else return requires(S& st, const Sys& s, state_type& x) { st.do_step(s, x, 0.0, 0.0); };
  }

 private:
  struct Concept {
    virtual ~Concept() = default;
    virtual std::unique_ptr<Concept> clone() const = 0;
    virtual order_type order() const = 0;
    virtual void step(const PointVortices&, state_type&, time_type, time_type) = 0;
    virtual void step(const PointMagnets&, state_type&, time_type, time_type) = 0;
    virtual void step(const BecVortices&, state_type&, time_type, time_type) = 0;
    virtual bool converged() const = 0;
  };
  template <class S>
  struct Model final : Concept {
    S s;
    explicit Model(S st) : s(std::move(st)) {}
    std::unique_ptr<Concept> clone() const override { return std::make_unique<Model>(s); }
    order_type order() const override { return s.order(); }
    template <class Sys>
    void go(const Sys& sys, state_type& x, time_type t, time_type dt) {
      if constexpr (accepts<S, Sys>()) s.do_step(sys, x, t, dt);
      else throw InvalidArgument("this scheme does not apply to this system");  // find_scheme checks first
    }
    void step(const PointVortices& y, state_type& x, time_type t, time_type dt) override { go(y, x, t, dt); }
    void step(const PointMagnets& y, state_type& x, time_type t, time_type dt) override { go(y, x, t, dt); }
    void step(const BecVortices& y, state_type& x, time_type t, time_type dt) override { go(y, x, t, dt); }
    bool converged() const override {
      if constexpr (requires { s.converged(); }) return s.converged();
      else return true;
    }
  };
  std::unique_ptr<Concept> impl_;
};

/// One registered scheme.
struct Scheme {
  std::string name;        ///< as given to --scheme
  int order = 0;           ///< global order p: error ∝ h^p (checked by the conformance suite)
  bool symplectic = false; ///< the step map M satisfies MᵀΩM = Ω (checked)
  bool symmetric = false;  ///< Φ_{−h} ∘ Φ_h = id (time-reversible; checked)
  bool adaptive = false;   ///< error-controlled inside a step: `order` is the embedded method's, not h's
  std::string reference;   ///< source of the method and its coefficients
  std::string summary;     ///< one line for --help
  std::function<AnyStepper()> make;  ///< a fresh stepper
  std::vector<bool> accepts;         ///< per System alternative (system_index order)
  bool applies_to(std::size_t system) const { return system < accepts.size() && accepts[system]; }
};

/// Builds a Scheme whose `make` returns `prototype` and whose `accepts` follows from S's type.
template <class S>
Scheme make_scheme(std::string name, int order, bool symplectic, bool symmetric, std::string reference,
                   std::string summary, S prototype, bool adaptive = false) {
  Scheme s{std::move(name), order, symplectic, symmetric, adaptive, std::move(reference), std::move(summary),
           [p = std::move(prototype)] { return AnyStepper(p); }, {}};
  s.accepts = {AnyStepper::accepts<S, PointVortices>(), AnyStepper::accepts<S, PointMagnets>(),
               AnyStepper::accepts<S, BecVortices>()};
  return s;
}

/// Every registered scheme, in registration order (the built-in ones first).
const std::vector<Scheme>& schemes();
/// Adds a scheme (e.g. at run time); throws InvalidArgument if the name is taken or `make` is empty.
void register_scheme(Scheme s);
/// The names a system accepts, in registration order (the first is its default).
std::vector<std::string> scheme_names(std::string_view system);
/// The scheme `name` for `system`; throws InvalidArgument naming the known ones for that system.
const Scheme& find_scheme(std::string_view name, std::string_view system);

}  // namespace tapdyn::hamiltonian
