#pragma once
// A solver's own parameter check, run by an example before its costly setup, with the refusal renamed to
// the command-line flag the user typed: the library knows what its composition cannot take (e.g. alpha_DS
// without DS, mps::Fluid::validate), the example knows which flag set it.
#include <demps/core/errors.hpp>

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

namespace demps::examples {

/// Solver::validate(params); an InvalidParameter naming a parameter in `flags` ({parameter, flag} pairs) is
/// rethrown under the flag's name, with the library's value and allowed range.
template <class Solver, class Params>
void validate_as_flags(const Params& params, std::initializer_list<std::pair<std::string_view, std::string_view>> flags) {
  try {
    Solver::validate(params);
  } catch (const InvalidParameter& e) {
    for (const auto& [name, flag] : flags)
      if (e.name() == name) throw InvalidParameter(std::string(flag), e.value(), e.allowed());
    throw;
  }
}

}  // namespace demps::examples
