// Every Lisp file of the SHOP3 oracle corpus loads with the evaluator (SHOP's own operators
// stubbed), and every Lisp expression inside its domains (eval / call / assign arguments,
// costs) compiles for the hot path.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval_helpers.hpp"

using namespace sc::lisp;
namespace fs = std::filesystem;

namespace {

fs::path corpus() { return fs::path(SHOPCHIMP_SHARED_DIR) / "oracle" / "shop3"; }

// Compiles the argument of each (eval x) / (call f ...) / (assign ?v x) found in a domain.
size_t compile_expressions(Interpreter& in, Value form, sc::SourceLoc loc) {
  static const Value eval_s = sym("EVAL"), call_s = sym("CALL"), assign_s = sym("ASSIGN");
  size_t n = 0;
  if (!form.is_cons()) return 0;
  auto any_slot = [](SymbolId id) -> std::optional<uint32_t> { return id % 8; };
  Value head = car(form);
  if (head == eval_s && length(form) == 2) {
    in.compile(car(cdr(form)), any_slot, loc);
    ++n;
  } else if (head == call_s) {
    in.compile(form, any_slot, loc);
    ++n;
  } else if (head == assign_s && length(form) == 3) {
    in.compile(car(cdr(cdr(form))), any_slot, loc);
    ++n;
  }
  for (Value cell = form; cell.is_cons(); cell = cdr(cell)) n += compile_expressions(in, car(cell), loc_of(cell));
  return n;
}

}  // namespace

TEST(LispCorpus, EveryOracleLispFileLoads) {
  if (!fs::exists(corpus())) GTEST_SKIP() << "no ../shared oracle data";
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(corpus()))
    if (e.path().extension() == ".lisp") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  size_t expressions = 0, domains = 0;
  for (const auto& path : files) {
    Interpreter in;
    in.set_global(intern("*LOAD-TRUENAME*"), Heap::global().string(path.string()));
    auto stub = [&](Value form, sc::SourceLoc loc) {
      expressions += compile_expressions(in, form, loc);
      ++domains;
      return NIL;
    };
    for (const char* name : {"DEFDOMAIN", "DEFPROBLEM", "DEF-PROBLEM-SET", "MAKE-PROBLEM-SET", "FIND-PLANS"})
      in.define_special(intern(name), stub);
    // Returns a self-evaluating value, as SHOP3's problem objects are: the openstacks
    // problem files are #.(make-problem ...) forms whose value is then evaluated.
    in.define_function(intern("MAKE-PROBLEM"), [](std::span<const Value>, sc::SourceLoc) { return NIL; });
    sc::parsers::LispReaderOptions options;
    options.read_eval = [&](Value form, sc::SourceLoc loc) { return in.eval(form, loc); };
    try {
      for (const auto& f : sc::parsers::read_lisp_file(path.string(), options)) in.load_toplevel(f.value, f.loc);
    } catch (const sc::Error& e) {
      ADD_FAILURE() << e.render();
    }
  }
  EXPECT_GT(domains, 400u);
  EXPECT_GT(expressions, 300u);
}
