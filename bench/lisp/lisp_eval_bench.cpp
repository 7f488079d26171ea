// Times compiled SHOP expressions (the forms precondition `eval`, `call` and `assign` use)
// against the generic path (substitute the bindings into the form, then EVAL it) that a
// naive port would take; and a helper-style numeric loop (all-pairs shortest paths) against
// SBCL running the same Lisp file in the same run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <string>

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

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

// SBCL's checksum and CPU ms per call for (all-pairs (GRAPH-graph n) n), or false when SBCL
// is not installed.
bool sbcl_reference(const std::string& graph, int n, int64_t& checksum, double& ms) {
  const std::string command = "sbcl --script " SHOPCHIMP_BENCH_DIR "/all-pairs-sbcl.lisp " + graph + " " +
                              std::to_string(n) + " 50 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return false;
  long long sum = 0;
  const bool ok = std::fscanf(pipe, "%lld %lf", &sum, &ms) == 2;
  checksum = sum;
  return pclose(pipe) == 0 && ok;
}

// Floyd-Warshall on 40 waypoints with MOST-POSITIVE-FIXNUM for "no edge"
// (bench/lisp/all-pairs.lisp), on the sparse ring and on the dense graph. Counters: ours_ms
// per call, and with SBCL on PATH its sbcl_ms for the same file and ratio = sbcl_ms / ours_ms
// (above 1: we are faster). SBCL's time depends on the state of its heap (the sums that
// overflow allocate): a fresh --script process is not its best case. Inside a SHOP3 image
// planning IPC-2002 Rovers pfile14, the helper's Floyd-Warshall on 40 waypoints took 0.5 ms
// per call, 3-4 times less than here.
void all_pairs(benchmark::State& s, const std::string& graph) {
  constexpr int kWaypoints = 40;
  Interpreter& in = interpreter();
  for (const auto& f : sc::parsers::read_lisp_file(SHOPCHIMP_BENCH_DIR "/all-pairs.lisp")) in.eval(f.value, f.loc);
  const std::string call = "(all-pairs (" + graph + "-graph 40) 40)";
  CompiledForm form = in.compile(read(call.c_str()), slots_of);
  Value checksum = NIL;
  const double start = cpu_ms();
  for (auto _ : s) checksum = in.run(form, nullptr);
  const double ours = (cpu_ms() - start) / static_cast<double>(s.iterations());
  s.counters["ours_ms"] = ours;
  int64_t sbcl_checksum = 0;
  double sbcl_ms = 0;
  if (sbcl_reference(graph, kWaypoints, sbcl_checksum, sbcl_ms)) {
    if (checksum != Value::fixnum(sbcl_checksum)) s.SkipWithError("checksum differs from SBCL's");
    s.counters["sbcl_ms"] = sbcl_ms;
    s.counters["ratio"] = sbcl_ms / ours;
  }
}
void BM_AllPairsSparseRing(benchmark::State& s) { all_pairs(s, "chord"); }
void BM_AllPairsDense(benchmark::State& s) { all_pairs(s, "dense"); }

}  // namespace

BENCHMARK(BM_AllPairsSparseRing)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AllPairsDense)->Unit(benchmark::kMillisecond);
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
