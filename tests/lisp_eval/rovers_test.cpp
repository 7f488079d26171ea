// Loads SHOP3's procedural Rovers helpers (examples/rovers/mm-graph.lisp and
// shortest-path.lisp) when they have been fetched next to the project; they are never part
// of the repository, so the test skips without them.
#include <gtest/gtest.h>

#include <filesystem>

#include "eval_helpers.hpp"

using namespace sc::lisp;
using sc::lisp::testing::eval_text;
using sc::lisp::testing::read_one;

namespace {

std::filesystem::path helpers_dir() {
  if (const char* env = std::getenv("SHOPCHIMP_FETCHED_DIR")) return std::filesystem::path(env) / "rovers";
  return std::filesystem::path(SHOPCHIMP_FETCHED_DIR) / "rovers";
}

bool load_helpers(Interpreter& in) {
  auto dir = helpers_dir();
  for (const char* name : {"mm-graph.lisp", "shortest-path.lisp"}) {
    auto path = dir / name;
    if (!std::filesystem::exists(path)) return false;
    for (const auto& f : sc::parsers::read_lisp_file(path.string())) in.load_toplevel(f.value, f.loc);
  }
  return true;
}

}  // namespace

TEST(LispRoversHelpers, FloydWarshallOnTheFileSelfTestGraph) {
  Interpreter in;
  if (!load_helpers(in)) GTEST_SKIP() << "Rovers helper files not fetched into " << helpers_dir();
  // The graph of mm-graph.lisp's commented self-test (CLRS's Floyd-Warshall example);
  // expected shortest paths computed independently by hand / a separate script.
  eval_text(in,
            "(defparameter *s* (find-all-pair-shortest-path (build-weighted-graph '(v0 v1 v2 v3 v4)"
            " '((v1 v0 3 e1) (v2 v0 8 e2) (v4 v0 -4 e3) (v3 v1 1 e4) (v4 v1 7 e5) (v1 v2 4 e6)"
            "   (v0 v3 2 e7) (v2 v3 -5 e8) (v3 v4 6 e9)))))");
  EXPECT_EQ(eval_text(in, "(extract-shortest-path *s* 'v2 'v4)"), "(E8 E9)");
  EXPECT_EQ(eval_text(in, "(extract-shortest-path-cost *s* 'v2 'v4)"), "1");
  EXPECT_EQ(eval_text(in, "(extract-shortest-path *s* 'v0 'v4)"), "(E7 E9)");
  EXPECT_EQ(eval_text(in, "(extract-shortest-path-cost *s* 'v0 'v4)"), "8");
  EXPECT_EQ(eval_text(in, "(extract-shortest-path *s* 'v3 'v3)"), "NIL");
}

TEST(LispRoversHelpers, OnDemandShortestPath) {
  Interpreter in;
  if (!load_helpers(in)) GTEST_SKIP() << "Rovers helper files not fetched into " << helpers_dir();
  eval_text(in,
            "(defparameter *s* (find-on-demand-shortest-path (build-weighted-graph '(v1 v2 v3 v4 v5)"
            " '((v1 v2 3 (v1 v2)) (v1 v3 8 (v1 v3)) (v2 v4 1 (v2 v4)) (v4 v5 2 (v4 v5)) (v3 v5 1 (v3 v5))))))");
  EXPECT_EQ(eval_text(in, "(extract-on-demand-shortest-path *s* 'v1 'v5)"), "((V1 V2) (V2 V4) (V4 V5))");
  EXPECT_EQ(eval_text(in, "(extract-on-demand-shortest-path-cost *s* 'v1 'v5)"), "6");
}

TEST(LispRoversHelpers, MakeAllPairShortestPathFromTheState) {
  Interpreter in;
  if (!load_helpers(in)) GTEST_SKIP() << "Rovers helper files not fetched into " << helpers_dir();
  // A stand-in for the SHOP engine's QUERY-CURRENT-STATE: the atoms with the given head.
  Value state = read_one(
      "((waypoint w0) (waypoint w1) (waypoint w2) (waypoint w3)"
      " (can_traverse rover0 w0 w1) (can_traverse rover0 w1 w2) (can_traverse rover0 w2 w3)"
      " (can_traverse rover0 w0 w3) (can_traverse rover1 w0 w2))");
  in.define_function(intern("QUERY-CURRENT-STATE"), [state](std::span<const Value> args, sc::SourceLoc) {
    std::vector<Value> out;
    for (Value atom : ListRange(state))
      if (car(atom) == args[0]) out.push_back(atom);
    return list_from(out);
  });
  // As STRover.lisp uses them: (assign ?g (make-all-pair-shortest-path '?r)), then
  // (assign ?path (extract-shortest-path '?g '?from '?to)) with SHOP variables in slots.
  auto resolver = [](SymbolId id) -> std::optional<uint32_t> {
    const std::string& n = SymbolTable::global().name(id);
    if (n == "?R") return 0;
    if (n == "?G") return 1;
    if (n == "?FROM") return 2;
    if (n == "?TO") return 3;
    return std::nullopt;
  };
  CompiledForm make = in.compile(read_one("(make-all-pair-shortest-path '?r)"), resolver);
  CompiledForm path = in.compile(read_one("(extract-shortest-path '?g '?from '?to)"), resolver);
  CompiledForm cost = in.compile(read_one("(* (length '?g) 5)"), resolver);
  Value slots[4] = {sym("ROVER0"), NIL, sym("W0"), sym("W2")};
  slots[1] = in.run(make, slots);
  EXPECT_EQ(print(in.run(path, slots)), "((W0 W1) (W1 W2))");
  slots[3] = sym("W3");
  EXPECT_EQ(print(in.run(path, slots)), "((W0 W3))");
  slots[2] = sym("W3");
  slots[3] = sym("W0");
  EXPECT_EQ(print(in.run(path, slots)), "NIL");
  EXPECT_EQ(print(in.run(cost, slots)), "15");
}
