#pragma once
// Seeded DWR problems like the thesis's Table C.1 (CHIMP's comp_problems): K robot_bring
// tasks without ordering in the dock-worker world of those problems (two robots, four docks
// with a crane each, six waypoints, six piles). Containers start stacked on p12 (dock d1,
// named c11, c12, ... bottom first) and p22 (dock d2, c21, ...), two to five each; p11 and
// p21 stay empty for uncovering. Robot r1 starts on d3 and brings to its pile p3, r2 starts
// on d4 and brings to p4, and the robots take turns, as in the comp_problems. Written as a
// CHIMP problem for dwr_resources2.ddl (thesis D.2) and dwr.ddl, and as a SHOP2 problem for
// domains/shop2/dwr/dwr.lisp (the same atoms without p_available, which that domain does
// not need). The SHOP2 tasks are ordered: under :unordered SHOP2 interleaves the robots'
// steps, and where that reaches a dead end (a dock or a crane taken) it backtracks through
// the interleavings (4 tasks: no plan after 10 minutes); the post-passes then let the robots
// work in parallel.
#include <cstdint>
#include <string>
#include <vector>

namespace sc::generators {

struct DwrTask {
  std::string robot;
  std::string container;
  std::string pile;
};

struct DwrProblem {
  uint64_t seed = 0;
  std::string name;  // dwr-g<K>-s<seed>
  // Initial stacks, bottom first, per pile (p11 and p21 empty, p12, p22).
  std::vector<std::pair<std::string, std::vector<std::string>>> stacks;
  std::vector<DwrTask> tasks;
};

inline constexpr int kMaxDwrTasks = 10;

// Throws sc::Error unless 1 <= tasks <= kMaxDwrTasks.
DwrProblem generate_dwr(uint64_t seed, int tasks);

std::string dwr_chimp_problem(const DwrProblem& problem);
std::string dwr_shop2_problem(const DwrProblem& problem);

}  // namespace sc::generators
