#include "cli/exception_exit.hpp"

#include <fmt/format.h>

#include <new>
#include <system_error>

#include "cli/commands.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

namespace sc::cli {

int report_exception(const std::exception_ptr& error, std::FILE* out) {
  try {
    std::rethrow_exception(error);
  } catch (const sc::Error& e) {
    fmt::print(out, "{}\n", e.render());
    return kBadInput;
  } catch (const sc::LimitReached& e) {
    fmt::print(out, "search stopped: {}\n", e.what());
    return kLimitReached;
  } catch (const std::bad_alloc&) {
    fmt::print(out, "search stopped: out of memory\n");
    return kLimitReached;
  } catch (const std::system_error& e) {  // fmt::print's failed write to standard output
    fmt::print(out, "error: cannot write output: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(out, "internal error: {} (please report this with the input that caused it)\n", e.what());
    return kInternalError;
  } catch (...) {
    fmt::print(out, "internal error: an exception of unknown type (please report this with the input that caused it)\n");
    return kInternalError;
  }
}

}  // namespace sc::cli
