// Times compiled SHOP expressions (the forms precondition `eval`, `call` and `assign` use)
// against the generic path (substitute the bindings into the form, then EVAL it) that a
// naive port would take.
#include <benchmark/benchmark.h>

#include "lisp/interpreter.hpp"
#include "parsers/lisp_reader.hpp"

namespace {

using namespace sc::lisp;

Value read(const char* text) { return sc::parsers::read_lisp_string("bench.lisp", text).at(0).value; }

std::optional<uint32_t> slots_of(SymbolId id) {
  const std::string& n = SymbolTable::global().name(id);
  if (n == "?X" || n == "?A" || n == "?START") return 0;
  if (n == "?B" || n == "?DURATION") return 1;
  return std::nullopt;
}

Interpreter& interpreter() {
  static Interpreter in;
  return in;
}

void run_compiled(benchmark::State& state, const char* text, Value a, Value b) {
  Interpreter& in = interpreter();
  CompiledForm form = in.compile(read(text), slots_of);
  Value slots[2] = {a, b};
  for (auto _ : state) benchmark::DoNotOptimize(in.run(form, slots));
}

Value subst(Value form, const Value* slots) {
  if (form.is_symbol()) {
    auto s = slots_of(form.as_symbol());
    return s ? slots[*s] : form;
  }
  if (!form.is_cons()) return form;
  return Heap::global().cons(subst(car(form), slots), subst(cdr(form), slots));
}

void BM_EvalLessThan(benchmark::State& s) { run_compiled(s, "(< ?x 3)", Value::fixnum(2), NIL); }
void BM_CallPlus(benchmark::State& s) { run_compiled(s, "(call + ?a 1)", Value::fixnum(41), NIL); }
void BM_AssignSum(benchmark::State& s) { run_compiled(s, "(+ ?a ?b)", Value::fixnum(3), Value::fixnum(4)); }
void BM_AssignFloatTime(benchmark::State& s) {
  run_compiled(s, "(max ?start (+ ?start ?duration 0.01L0))", Value::single(3.5f), Value::fixnum(7));
}
void BM_SingleFloatCompare(benchmark::State& s) {
  run_compiled(s, "(> (+ ?start 0.01) ?duration)", Value::single(3.5f), Value::single(2.25f));
}
void BM_CallNested(benchmark::State& s) {
  run_compiled(s, "(call >= ?a (call * ?b (call + ?a 2)))", Value::fixnum(100), Value::fixnum(3));
}
void BM_MemberQuoted(benchmark::State& s) {
  run_compiled(s, "(member '?x '(a b c d e f))", sym("E"), NIL);
}
void BM_UserFunction(benchmark::State& s) {
  static bool defined = [] {
    interpreter().eval(read("(defun clamp (v lo hi) (if (< v lo) lo (if (> v hi) hi v)))"));
    return true;
  }();
  (void)defined;
  run_compiled(s, "(clamp ?a 0 ?b)", Value::fixnum(50), Value::fixnum(10));
}
// The generic path, for comparison: substitute, then compile and evaluate from scratch.
void BM_SubstituteThenEval(benchmark::State& s) {
  Interpreter& in = interpreter();
  Value form = read("(+ ?a ?b)");
  Value slots[2] = {Value::fixnum(3), Value::fixnum(4)};
  for (auto _ : s) benchmark::DoNotOptimize(in.eval(subst(form, slots)));
}

}  // namespace

BENCHMARK(BM_EvalLessThan);
BENCHMARK(BM_CallPlus);
BENCHMARK(BM_AssignSum);
BENCHMARK(BM_AssignFloatTime);
BENCHMARK(BM_SingleFloatCompare);
BENCHMARK(BM_CallNested);
BENCHMARK(BM_MemberQuoted);
BENCHMARK(BM_UserFunction);
BENCHMARK(BM_SubstituteThenEval);
BENCHMARK_MAIN();
