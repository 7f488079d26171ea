// api_symbol_growth LOADS [--forget-sources] [--same-domain] [--contexts]: what loading input costs a process
// that keeps running. Each of LOADS rounds makes a session of its own (sc::api::ShopSession in a
// Lisp heap of its own, as the library's ShopSession does), loads a generated SHOP domain and
// problem, plans the problem, checks the plan and drops the session. Every name of round R's
// domain is new (operators, predicates, the task, the object, the domain and the problem carry
// R); with --same-domain every round loads round 0's text again. With --forget-sources every
// round runs inside a SourceScope, so the loaded text is forgotten as well, and what stays is
// what the process-wide symbol table keeps. With --contexts every round's session lives in a
// lisp::Context of its own (as the library's ShopSession does): its names and texts go with it.
//
// It prints, after the first round, at the middle and at the end: the resident set, the
// symbol table's size and the sources' count, then the growth per round over the second half
// (resident bytes, malloc's bytes in use, symbols, source bytes). Exit 0 when every plan was
// right, every round after the first added exactly the expected names to the symbol table
// (a new domain's 34 names and the 2 the loader generates for its unnamed method, or those 2
// alone for the same domain) and, with --forget-sources, malloc's bytes in use grew by at most
// kBytesPerSymbol a new name over the second half (nothing but the symbol table stays); 1 when
// not, 2 for bad arguments. With --contexts: no round adds a name to the default table, and
// malloc's bytes in use grow by at most kBytesPerContextLoad a round. docs/library.md has the numbers.
#include <malloc.h>

#include <cstdio>
#include <fstream>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "api/shop_session.hpp"
#include "lisp/context.hpp"
#include "lisp/printer.hpp"
#include "lisp/value.hpp"
#include "shop/engine/planner.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"
#include "tests/shop_engine/suite_files.hpp"

namespace {

using namespace sc;

constexpr int kSteps = 10;  // operators (each with its own two predicates) per generated domain
// The names the loader generates for the domain's one unnamed method, its name and its branch's,
// from a process-wide counter (lisp::SymbolTable::gensym): new at every load.
constexpr size_t kGeneratedNames = 2;
// The names a new generated domain adds: the domain, the problem, the task, the object, per step
// the operator and its two predicates, and the generated ones.
constexpr size_t kNamesPerDomain = 4 + 3 * kSteps + kGeneratedNames;
// What the symbol table may keep for a name: its entry in a chunk (the name's std::string and
// flags, 40 bytes), the index's node (a second std::string, the id, the cached hash and the
// link, 64 bytes from malloc) and its share of the index's buckets. Measured: 106 to 114.
constexpr double kBytesPerSymbol = 160;
// What a round in a context of its own may leave (nothing should; this is malloc's noise).
constexpr double kBytesPerContextLoad = 64;

std::string generated(long round) { return shop::testing::generated_domain(round, kSteps); }

// Loads and plans round `round`; the plan's length, or nullopt when it was not the expected one.
std::optional<size_t> load_and_plan(long round, bool in_context) {
  std::optional<lisp::Context> context;
  std::optional<lisp::ContextScope> context_scope;
  lisp::Heap heap;
  const lisp::HeapScope scope(heap);
  if (in_context) context_scope.emplace(context.emplace());
  const WarningCollector warnings;
  api::ShopSession session;
  session.load_text(fmt::format("gen-{}.lisp", round), generated(round));
  const auto problems = session.select("");
  if (problems.size() != 1) return std::nullopt;
  shop::Planner planner(session.domain_for(*problems.front(), ""), session.interpreter);
  const shop::PlanResult result = planner.plan(*problems.front(), {});
  if (result.plans.size() != 1 || result.plans[0].steps.size() != static_cast<size_t>(kSteps)) return std::nullopt;
  const std::string last = lisp::print(result.plans[0].steps.back().action);
  if (last != fmt::format("(!STEP-{}-{} OBJ-{})", round, kSteps - 1, round)) return std::nullopt;
  return result.plans[0].steps.size();
}

// VmRSS from /proc/self/status, in KiB.
uint64_t resident_kibibytes() {
  std::ifstream status("/proc/self/status");
  for (std::string key; status >> key;) {
    if (key == "VmRSS:") {
      uint64_t kib = 0;
      status >> kib;
      return kib;
    }
  }
  return 0;
}

struct Sample {
  uint64_t resident_kib;
  size_t malloc_bytes;  // malloc's bytes in use (mallinfo2)
  size_t symbols;
  uint32_t sources;
  size_t source_bytes;
};

}  // namespace

int main(int argc, char** argv) {
  bool forget = false;
  bool same = false;
  bool contexts = false;
  long loads = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--forget-sources") == 0) forget = true;
    else if (std::strcmp(argv[i], "--same-domain") == 0) same = true;
    else if (std::strcmp(argv[i], "--contexts") == 0) contexts = true;
    else if (loads == 0) loads = std::atol(argv[i]);
    else loads = -1;
  }
  if (loads < 2) {
    std::fprintf(stderr, "usage: %s LOADS [--forget-sources] [--same-domain] [--contexts]\n", argv[0]);
    return 2;
  }
  const size_t expected_names = contexts ? 0 : same ? kGeneratedNames : kNamesPerDomain;
  const lisp::SymbolTable& symbols = lisp::SymbolTable::global();
  size_t source_bytes = 0;
  bool right = true;
  Sample first{};
  Sample middle{};
  Sample end{};
  try {
    for (long round = 0; round < loads; ++round) {
      const size_t before = symbols.size();
      {
        std::optional<SourceScope> scope;
        if (forget) scope.emplace();
        if (!load_and_plan(same ? 0 : round, contexts)) {
          std::fprintf(stderr, "round %ld: not the expected plan\n", round);
          right = false;
        }
      }
      if (!forget && !contexts) source_bytes += generated(same ? 0 : round).size();
      if (round > 0 && right && symbols.size() - before != expected_names) {
        std::fprintf(stderr, "round %ld: %zu new symbols, not %zu\n", round, symbols.size() - before, expected_names);
        right = false;
      }
      const Sample now{resident_kibibytes(), mallinfo2().uordblks, symbols.size(), SourceManager::global().size(), source_bytes};
      if (round == 0) first = now;
      if (round == loads / 2 - 1) middle = now;
      if (round == loads - 1) end = now;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const double half = static_cast<double>(loads - loads / 2);
  std::printf("%ld loads%s%s%s; resident %llu -> %llu -> %llu KiB; symbols %zu -> %zu -> %zu; sources %u -> %u -> %u; "
              "per load over the second half: %.0f resident bytes, %.0f malloc bytes, %.1f symbols, %.0f source bytes\n",
              loads, same ? " of the same domain" : " of new domains", forget ? " (sources forgotten)" : "", contexts ? " (a context each)" : "", static_cast<unsigned long long>(first.resident_kib), static_cast<unsigned long long>(middle.resident_kib),
              static_cast<unsigned long long>(end.resident_kib),
              first.symbols, middle.symbols, end.symbols, first.sources, middle.sources, end.sources,
              1024.0 * (static_cast<double>(end.resident_kib) - static_cast<double>(middle.resident_kib)) / half,
              (static_cast<double>(end.malloc_bytes) - static_cast<double>(middle.malloc_bytes)) / half,
              static_cast<double>(end.symbols - middle.symbols) / half,
              static_cast<double>(end.source_bytes - middle.source_bytes) / half);
  const double malloc_per_load = (static_cast<double>(end.malloc_bytes) - static_cast<double>(middle.malloc_bytes)) / half;
#if defined(__SANITIZE_ADDRESS__)
  const bool measured = false;  // AddressSanitizer's allocator keeps freed memory in quarantine
#else
  const bool measured = true;
#endif
  if (measured && contexts && malloc_per_load > kBytesPerContextLoad) {
    std::fprintf(stderr, "malloc's bytes in use grew by %.0f a load in contexts of their own, more than %.0f\n",
                 malloc_per_load, kBytesPerContextLoad);
    right = false;
  }
  if (!contexts && forget && malloc_per_load > kBytesPerSymbol * static_cast<double>(expected_names)) {
    std::fprintf(stderr, "malloc's bytes in use grew by %.0f a load, more than %.0f for %zu names\n", malloc_per_load,
                 kBytesPerSymbol * static_cast<double>(expected_names), expected_names);
    right = false;
  }
  return right ? 0 : 1;
}
