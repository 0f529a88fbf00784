// properties/support/quiet_check.hpp — run a RapidCheck property and report whether it passed, without
// RapidCheck's global failure record: for mutants, whose counterexample is expected (printed here) and
// must not trigger the "Some of your RapidCheck properties had failures" footer.
#pragma once

#include <rapidcheck.h>
#include <rapidcheck/detail/TestListenerAdapter.h>

#include <iostream>
#include <string>
#include <utility>

namespace wsan::props {

/// True when the property held on every case.
template <class Testable>
bool quiet_check(const std::string& name, Testable&& t) {
  struct silent : rc::detail::TestListenerAdapter {} listener;
  rc::detail::TestMetadata meta;
  meta.id = meta.description = name;
  const auto result = rc::detail::checkTestable(std::forward<Testable>(t), meta, rc::detail::configuration().testParams, listener);
  std::cerr << "- " << name << ": ";
  rc::detail::printResultMessage(result, std::cerr);
  std::cerr << "\n";
  return result.template is<rc::detail::SuccessResult>();
}

}  // namespace wsan::props
