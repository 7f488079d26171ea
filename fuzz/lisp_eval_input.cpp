#include <memory>
#include <ostream>
#include <streambuf>
#include <string>

#include "fuzz/fresh_interpreter.hpp"
#include "fuzz/input_scope.hpp"
#include "fuzz/inputs.hpp"
#include "lisp/interpreter.hpp"
#include "parsers/lisp_reader.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

namespace {

// What the program prints (format t, print, ...) is formatted, then dropped.
class DiscardBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

}  // namespace

void lisp_eval_input(std::string_view text) {
  const InputScope scope;
  // A program that loops or conses without end stops at 50 ms or 1.5 GB, well inside the
  // fuzzer's timeout and memory limit.
  const SearchLimits limits{0.05, 0, 1500};
  DiscardBuffer discard;
  std::ostream out(&discard);
  try {
    const std::unique_ptr<lisp::Interpreter> fresh = fresh_interpreter();
    lisp::Interpreter& interpreter = *fresh;
    interpreter.set_output(&out);
    const LimitGuard guard(limits);
    interpreter.set_poll([&guard] { guard.check_clock_and_memory(); });
    parsers::LispReaderOptions options;
    options.read_eval = [&interpreter](lisp::Value form, SourceLoc loc) { return interpreter.eval(form, loc); };
    const uint32_t file = SourceManager::global().add("fuzz.lisp", std::string(text));
    for (const parsers::LispForm& form : parsers::read_lisp_forms(file, options)) interpreter.load_toplevel(form.value, form.loc);
  } catch (const Error&) {
  } catch (const LimitReached&) {
  }
}

}  // namespace sc::fuzz
