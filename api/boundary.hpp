#pragma once
// The border between the engines and the library API: the engines' exceptions become the
// API's (sc::Error -> shopchimp::Error with its file:line:col, a limit or exhausted memory
// -> shopchimp::LimitReached), and collected warnings become Diagnostics.
#include <new>
#include <string>
#include <vector>

#include "shopchimp/diagnostics.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

namespace sc::api {

shopchimp::Diagnostic to_diagnostic(SourceLoc loc, const std::string& message, shopchimp::Severity severity);
void append_warnings(const WarningCollector& collected, std::vector<shopchimp::Diagnostic>& out);

template <typename Body>
auto at_boundary(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error& e) {
    throw shopchimp::Error(to_diagnostic(e.where(), e.what(), shopchimp::Severity::Error));
  } catch (const LimitReached& e) {
    throw shopchimp::LimitReached(e.what());
  } catch (const std::bad_alloc&) {
    throw shopchimp::LimitReached("out of memory");
  }
}

}  // namespace sc::api
