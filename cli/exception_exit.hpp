#pragma once
// How an exception that leaves a subcommand becomes an exit code and a message (README's
// table): bad input or output 2, a limit 3, anything else is a bug in shopchimp, 5.
#include <cstdio>
#include <exception>

namespace sc::cli {

// Prints the message for `error` to `out` and returns the exit code.
int report_exception(const std::exception_ptr& error, std::FILE* out);

}  // namespace sc::cli
