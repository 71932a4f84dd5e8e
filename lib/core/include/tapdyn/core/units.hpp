// SPDX-License-Identifier: MIT
#pragma once
/// Physical units of command-line and case-file values: a number may carry an explicit unit
/// ("0.15cm", "1.5 mm", "10 Hz"), which is converted to the unit the quantity is declared in
/// (a ParameterSpec's `units`, a case key's documented unit); a unit of another dimension is
/// refused. A bare number is taken in the declared unit, which `--help`, `tapdyn systems` and the
/// case-file docs state. So the com-map's amplitude (m) and the DEM's (cm) can both be given as
/// `0.15cm`, and `--set amplitude=3s` is an error rather than a 3 cm tap.
///
/// The table is the small set of units tapdyn's quantities use (SI and CGS for length, time,
/// frequency, velocity, acceleration, mass, density, stiffness); see docs/cli.md "Units".
/// Angular frequency (rad/s) and frequency (Hz, 1/s) are different dimensions here, so that
/// ω = 2πf cannot be dropped silently. Units of a system's own scaled variables ("rad/time",
/// "time") are not physical: such a value takes a bare number or exactly that unit.
#include <string>
#include <string_view>

namespace tapdyn {

/// A number with the unit written after it ("" when bare).
struct Quantity {
  double value = 0.0;
  std::string unit;
};

/// Parses "NUMBER" or "NUMBER UNIT" (space optional): the number as parse_double (finite), the
/// unit the word after it (checked by convert_unit). Throws InvalidArgument naming `what`.
Quantity parse_quantity(std::string_view text, std::string_view what);

/// `value`, given in unit `from` ("" or equal to `to`: already in `to`), expressed in unit `to`.
/// Throws InvalidArgument naming `what` when `from` is unknown, or is not of the dimension of `to`,
/// or `to` is not a physical unit and `from` differs from it.
double convert_unit(double value, std::string_view from, std::string_view to, std::string_view what);

/// parse_quantity then convert_unit to `to`.
double parse_in_unit(std::string_view text, std::string_view to, std::string_view what);

/// True if `unit` is in the table (a physical unit or "1").
bool is_known_unit(std::string_view unit);

/// The first parenthesised unit in a description, e.g. "sphere diameter d (cm)" → "cm",
/// "time step (s); 0: chosen by the rule" → "s"; "" when there is none (a pure number).
std::string_view unit_in_text(std::string_view text);

/// The known units of the dimension of `like` (all of them if `like` is empty or unknown),
/// comma-separated, for messages and docs.
std::string known_units(std::string_view like = {});

}  // namespace tapdyn
