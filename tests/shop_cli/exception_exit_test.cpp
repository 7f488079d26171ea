// The exit code and message of each kind of exception that can leave a subcommand; internal
// errors (exit code 5) cannot be provoked through the binary without a bug, so the mapping
// main() uses is tested directly.
#include <gtest/gtest.h>

#include <cstdio>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/exception_exit.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

namespace {

struct Reported {
  int code;
  std::string message;
};

template <class E>
Reported report(const E& error) {
  std::FILE* out = std::tmpfile();
  const int code = sc::cli::report_exception(std::make_exception_ptr(error), out);
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(out);
  return {code, text};
}

TEST(ExceptionExit, InternalErrorsHaveTheirOwnCode) {
  // What the STN throws on a rollback to a checkpoint outside its history.
  const Reported r = report(std::logic_error("STN rollback to a checkpoint that is not in the current history"));
  EXPECT_EQ(r.code, sc::cli::kInternalError);
  EXPECT_EQ(r.code, 5);
  EXPECT_EQ(r.message,
            "internal error: STN rollback to a checkpoint that is not in the current history (please report this "
            "with the input that caused it)\n");
  EXPECT_EQ(report(std::out_of_range("vector::_M_range_check")).code, 5);
  EXPECT_EQ(report(42).code, 5);
  EXPECT_EQ(report(42).message.rfind("internal error: an exception of unknown type", 0), 0u);
}

TEST(ExceptionExit, InputLimitsAndOutputKeepTheirCodes) {
  EXPECT_EQ(report(sc::Error("expected a list")).code, 2);
  EXPECT_EQ(report(sc::Error("expected a list")).message, "error: expected a list\n");
  const Reported limit = report(sc::LimitReached("time limit of 1 s reached"));
  EXPECT_EQ(limit.code, 3);
  EXPECT_EQ(limit.message, "search stopped: time limit of 1 s reached\n");
  EXPECT_EQ(report(std::bad_alloc()).code, 3);
  const Reported write = report(std::system_error(std::make_error_code(std::errc::no_space_on_device)));
  EXPECT_EQ(write.code, 2);
  EXPECT_EQ(write.message.rfind("error: cannot write output: ", 0), 0u) << write.message;
}

}  // namespace
