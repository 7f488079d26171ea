#include "tests/shop3_diff/problem_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace sc::test {
namespace {

// splitmix64: small, fast, and the same sequence everywhere (std distributions are not).
class Random {
 public:
  // One problem in four is big: the counts drawn with count() then range up to big_hi.
  explicit Random(uint64_t seed) : state_(seed) { big_ = chance(25); }
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [lo, hi].
  int between(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
  bool chance(int percent) { return between(1, 100) <= percent; }
  int count(int lo, int hi, int big_hi) { return between(lo, big_ ? big_hi : hi); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[static_cast<size_t>(between(0, static_cast<int>(v.size()) - 1))];
  }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[next() % i]);
  }

 private:
  uint64_t state_;
  bool big_ = false;
};

std::vector<int> permutation(Random& rng, int n) {
  std::vector<int> p(static_cast<size_t>(n));
  std::iota(p.begin(), p.end(), 1);
  rng.shuffle(p);
  return p;
}

// Splits a sequence into consecutive runs (towers, stacks) at random cut points.
std::vector<std::vector<int>> random_runs(Random& rng, const std::vector<int>& items, int cut_percent) {
  std::vector<std::vector<int>> runs;
  for (size_t i = 0; i < items.size(); ++i) {
    if (runs.empty() || rng.chance(cut_percent)) runs.emplace_back();
    runs.back().push_back(items[i]);
  }
  return runs;
}

std::string atoms(const std::vector<std::string>& list, const std::string& indent) {
  std::string out;
  for (const auto& a : list) out += indent + a + "\n";
  return out;
}

// --- blocks world (blocks/block2.lisp, domain BLOCKS-NORMAL) -------------------------------

std::vector<std::string> tower_atoms(const std::vector<std::vector<int>>& towers) {
  std::vector<std::string> out;
  for (const auto& t : towers) {
    out.push_back(fmt::format("(on-table b{})", t.front()));
    for (size_t i = 1; i < t.size(); ++i) out.push_back(fmt::format("(on b{} b{})", t[i], t[i - 1]));
    out.push_back(fmt::format("(clear b{})", t.back()));
  }
  return out;
}

GeneratedProblem blocks(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int n = rng.count(3, 40, 120);
  std::vector<std::string> state{"(arm-empty)"};
  for (int b = 1; b <= n; ++b) state.push_back(fmt::format("(block b{})", b));
  for (const auto& a : tower_atoms(random_runs(rng, permutation(rng, n), rng.between(10, 50)))) state.push_back(a);
  std::vector<std::string> goals = tower_atoms(random_runs(rng, permutation(rng, n), rng.between(10, 50)));
  if (rng.chance(30)) {  // a partial goal: some blocks' places do not matter
    rng.shuffle(goals);
    goals.resize(static_cast<size_t>(rng.between(1, static_cast<int>(goals.size()))));
  }
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(make-problem '{} 'blocks-normal\n  '(\n{}  )\n  '((achieve-goals (\n{}  ))))\n",
                            seed, name, atoms(state, "    "), atoms(goals, "    "))};
}

// --- logistics (logistic/logistic.lisp, domain LOGISTICS) ----------------------------------

GeneratedProblem logistic(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int cities = rng.count(1, 5, 10), planes = rng.count(1, 3, 5), packages = rng.count(1, 8, 25);
  std::vector<std::string> state, locations, airports;
  std::vector<int> per_city;
  for (int c = 1; c <= cities; ++c) per_city.push_back(rng.between(1, 3));
  for (int c = 1; c <= cities; ++c) airports.push_back(fmt::format("LOC{}-1", c));
  for (int p = 1; p <= planes; ++p) {
    state.push_back(fmt::format("(AIRPLANE plane{})", p));
    state.push_back(fmt::format("(airplane-at plane{} {})", p, rng.pick(airports)));
  }
  for (int c = 1; c <= cities; ++c) {
    const int locs = per_city[static_cast<size_t>(c - 1)];
    state.push_back(fmt::format("(CITY city{})", c));
    state.push_back(fmt::format("(AIRPORT LOC{}-1)", c));
    const int trucks = rng.between(1, 2);
    for (int t = 1; t <= trucks; ++t) {
      state.push_back(fmt::format("(TRUCK truck{}-{} city{})", c, t, c));
      state.push_back(fmt::format("(truck-at truck{}-{} LOC{}-{})", c, t, c, rng.between(1, locs)));
    }
    for (int l = 1; l <= locs; ++l) {
      locations.push_back(fmt::format("loc{}-{}", c, l));
      state.push_back(fmt::format("(LOCATION LOC{}-{})", c, l));
      state.push_back(fmt::format("(IN-CITY LOC{}-{} city{})", c, l, c));
    }
  }
  std::vector<std::string> tasks;
  for (int p = 1; p <= packages; ++p) {
    state.push_back(fmt::format("(obj-at package{} {})", p, rng.pick(locations)));
    tasks.push_back(fmt::format("(:task obj-at package{} {})", p, rng.pick(locations)));
  }
  const std::string order = rng.chance(75) ? ":unordered" : ":ordered";
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(defproblem {} logistics\n  (\n{}  )\n  ({}\n{}  ))\n", seed,
                            name, atoms(state, "    "), order, atoms(tasks, "    "))};
}

// --- depots (depots/depots.lisp, domain DEPOT) ---------------------------------------------

GeneratedProblem depots(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int depot_count = rng.count(1, 3, 5), distributor_count = rng.count(1, 3, 5), trucks = rng.count(1, 3, 5);
  const int crates = rng.count(1, 8, 20);
  std::vector<std::string> places;
  for (int i = 0; i < depot_count; ++i) places.push_back(fmt::format("DEPOT{}", i));
  for (int i = 0; i < distributor_count; ++i) places.push_back(fmt::format("DISTRIBUTOR{}", i));
  // One pallet and one hoist at every place, a few more at random places.
  std::vector<std::string> pallet_place = places, hoist_place = places;
  for (int i = rng.between(0, 3); i > 0; --i) pallet_place.push_back(rng.pick(places));
  for (int i = rng.between(0, 2); i > 0; --i) hoist_place.push_back(rng.pick(places));

  std::vector<std::string> state;
  for (int i = 0; i < depot_count; ++i) state.push_back(fmt::format("(DEPOT DEPOT{})", i));
  for (int i = 0; i < distributor_count; ++i) state.push_back(fmt::format("(DISTRIBUTOR DISTRIBUTOR{})", i));
  for (int i = 0; i < trucks; ++i) state.push_back(fmt::format("(TRUCK TRUCK{})", i));
  for (size_t i = 0; i < pallet_place.size(); ++i) state.push_back(fmt::format("(PALLET PALLET{})", i));
  for (int i = 0; i < crates; ++i) state.push_back(fmt::format("(CRATE CRATE{})", i));
  for (size_t i = 0; i < hoist_place.size(); ++i) state.push_back(fmt::format("(HOIST HOIST{})", i));

  // Initial stacks: every crate goes on top of a random pallet's stack.
  std::vector<std::string> top;
  for (size_t i = 0; i < pallet_place.size(); ++i) top.push_back(fmt::format("PALLET{}", i));
  std::vector<std::string> placement;
  for (int c = 0; c < crates; ++c) {
    const size_t p = static_cast<size_t>(rng.between(0, static_cast<int>(pallet_place.size()) - 1));
    placement.push_back(fmt::format("(AT CRATE{} {})", c, pallet_place[p]));
    placement.push_back(fmt::format("(ON CRATE{} {})", c, top[p]));
    top[p] = fmt::format("CRATE{}", c);
  }
  for (size_t i = 0; i < pallet_place.size(); ++i) {
    state.push_back(fmt::format("(AT PALLET{} {})", i, pallet_place[i]));
    state.push_back(fmt::format("(CLEAR {})", top[i]));
  }
  for (int i = 0; i < trucks; ++i) state.push_back(fmt::format("(AT TRUCK{} {})", i, rng.pick(places)));
  for (size_t i = 0; i < hoist_place.size(); ++i) {
    state.push_back(fmt::format("(AT HOIST{} {})", i, hoist_place[i]));
    state.push_back(fmt::format("(AVAILABLE HOIST{})", i));
  }
  state.insert(state.end(), placement.begin(), placement.end());

  // Goal stacks over a random subset of the crates.
  std::vector<int> order(static_cast<size_t>(crates));
  std::iota(order.begin(), order.end(), 0);
  rng.shuffle(order);
  order.resize(static_cast<size_t>(rng.between(1, crates)));
  std::vector<std::string> goal_top(pallet_place.size());
  std::vector<std::string> goals;
  for (int c : order) {
    const size_t p = static_cast<size_t>(rng.between(0, static_cast<int>(pallet_place.size()) - 1));
    goals.push_back(fmt::format("(ON CRATE{} {})", c, goal_top[p].empty() ? fmt::format("PALLET{}", p) : goal_top[p]));
    goal_top[p] = fmt::format("CRATE{}", c);
  }
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(defproblem {} DEPOT\n  (\n{}  )\n  ((achieve-goals\n    (\n{}    ))))\n",
                            seed, name, atoms(state, "    "), atoms(goals, "     "))};
}

// --- satellite, STRIPS (satellite-strips-*/adlSat-*.lisp, domain ADLSAT) ------------------

GeneratedProblem satellite(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int satellites = rng.count(1, 3, 5), modes = rng.count(1, 3, 5), stars = rng.count(1, 3, 5);
  const int phenomena = rng.count(1, 5, 12);
  std::vector<std::string> directions, mode_names;
  for (int i = 0; i < stars; ++i) directions.push_back(fmt::format("STAR{}", i));
  for (int i = 0; i < phenomena; ++i) directions.push_back(fmt::format("PHENOMENON{}", stars + i));
  for (int i = 0; i < modes; ++i) mode_names.push_back(fmt::format("MODE{}", i));

  std::vector<std::string> state, supported;
  for (int s = 0; s < satellites; ++s) state.push_back(fmt::format("(SATELLITE SATELLITE{})", s));
  for (const auto& m : mode_names) state.push_back(fmt::format("(MODE {})", m));
  for (const auto& d : directions) state.push_back(fmt::format("(DIRECTION {})", d));
  int instrument = 0;
  for (int s = 0; s < satellites; ++s) {
    for (int k = rng.between(1, 2); k > 0; --k, ++instrument) {
      state.push_back(fmt::format("(INSTRUMENT INSTRUMENT{})", instrument));
      std::vector<std::string> own = mode_names;
      rng.shuffle(own);
      own.resize(static_cast<size_t>(rng.between(1, modes)));
      std::sort(own.begin(), own.end());
      for (const auto& m : own) {
        state.push_back(fmt::format("(SUPPORTS INSTRUMENT{} {})", instrument, m));
        if (std::find(supported.begin(), supported.end(), m) == supported.end()) supported.push_back(m);
      }
      state.push_back(fmt::format("(CALIBRATION_TARGET INSTRUMENT{} STAR{})", instrument, rng.between(0, stars - 1)));
      state.push_back(fmt::format("(ON_BOARD INSTRUMENT{} SATELLITE{})", instrument, s));
    }
    state.push_back(fmt::format("(POWER_AVAIL SATELLITE{})", s));
    state.push_back(fmt::format("(POINTING SATELLITE{} {})", s, rng.pick(directions)));
  }
  // Goals: images in modes some instrument supports (so most problems are solvable), and
  // now and then where a satellite must point at the end.
  std::vector<std::string> wanted, goal_facts;
  for (int g = rng.count(1, 5, 15); g > 0; --g) {
    const std::string image = fmt::format("{} {}", rng.pick(directions), rng.pick(supported));
    if (std::find(wanted.begin(), wanted.end(), "(HAVE_IMAGE " + image + ")") != wanted.end()) continue;
    wanted.push_back("(HAVE_IMAGE " + image + ")");
    goal_facts.push_back("(GOAL-HAVE-IMAGE " + image + ")");
  }
  for (int s = 0; s < satellites; ++s) {
    if (!rng.chance(25)) continue;
    const std::string where = fmt::format("SATELLITE{} {}", s, rng.pick(directions));
    wanted.push_back("(POINTING " + where + ")");
    goal_facts.push_back("(GOAL-POINTING " + where + ")");
  }
  std::string conjunction = "(AND";
  for (const auto& w : wanted) conjunction += " " + w;
  state.push_back("(ORIGINAL-GOAL " + conjunction + "))");
  state.insert(state.end(), goal_facts.begin(), goal_facts.end());
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(defproblem {}\n  (\n{}  )\n  (main))\n", seed, name,
                            atoms(state, "    "))};
}

// --- rovers, STRIPS (rovers-strips/domain.lisp, domain ROVER) ------------------------------

// A connected undirected graph on n vertices: a random spanning tree plus a few extra edges.
std::vector<std::pair<int, int>> connected_edges(Random& rng, int n, int extra_percent) {
  std::vector<std::pair<int, int>> edges;
  for (int v = 1; v < n; ++v) edges.emplace_back(rng.between(0, v - 1), v);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (std::find(edges.begin(), edges.end(), std::make_pair(a, b)) == edges.end() && rng.chance(extra_percent))
        edges.emplace_back(a, b);
  return edges;
}

GeneratedProblem rovers(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int waypoints = rng.count(3, 7, 14), rover_count = rng.count(1, 2, 4), objectives = rng.count(1, 3, 6);
  const std::vector<std::string> modes{"COLOUR", "HIGH_RES", "LOW_RES"};
  std::vector<std::string> state;
  for (int o = 0; o < objectives; ++o) state.push_back(fmt::format("(OBJECTIVE OBJECTIVE{})", o));
  for (int w = 0; w < waypoints; ++w) state.push_back(fmt::format("(WAYPOINT WAYPOINT{})", w));
  for (const auto& m : modes) state.push_back(fmt::format("(MODE {})", m));
  state.push_back("(LANDER GENERAL)");
  const auto visible = connected_edges(rng, waypoints, 40);
  for (const auto& [a, b] : visible) {
    state.push_back(fmt::format("(VISIBLE WAYPOINT{} WAYPOINT{})", a, b));
    state.push_back(fmt::format("(VISIBLE WAYPOINT{} WAYPOINT{})", b, a));
  }
  std::vector<int> soil, rock;
  for (int w = 0; w < waypoints; ++w) {
    if (rng.chance(50)) soil.push_back(w), state.push_back(fmt::format("(AT_SOIL_SAMPLE WAYPOINT{})", w));
    if (rng.chance(50)) rock.push_back(w), state.push_back(fmt::format("(AT_ROCK_SAMPLE WAYPOINT{})", w));
  }
  state.push_back(fmt::format("(AT_LANDER GENERAL WAYPOINT{})", rng.between(0, waypoints - 1)));
  state.push_back("(CHANNEL_FREE GENERAL)");
  bool any_soil = false, any_rock = false;
  std::vector<std::string> image_modes;
  int camera = 0;
  for (int r = 0; r < rover_count; ++r) {
    state.push_back(fmt::format("(ROVER ROVER{})", r));
    state.push_back(fmt::format("(STORE ROVER{}STORE)", r));
    state.push_back(fmt::format("(AT ROVER{} WAYPOINT{})", r, rng.between(0, waypoints - 1)));
    state.push_back(fmt::format("(AVAILABLE ROVER{})", r));
    state.push_back(fmt::format("(STORE_OF ROVER{}STORE ROVER{})", r, r));
    state.push_back(fmt::format("(EMPTY ROVER{}STORE)", r));
    // The last rover has every piece of equipment, so every kind of goal can be met.
    const bool last = r == rover_count - 1;
    if (last || rng.chance(50)) any_soil = true, state.push_back(fmt::format("(EQUIPPED_FOR_SOIL_ANALYSIS ROVER{})", r));
    if (last || rng.chance(50)) any_rock = true, state.push_back(fmt::format("(EQUIPPED_FOR_ROCK_ANALYSIS ROVER{})", r));
    if (last || rng.chance(50)) {
      state.push_back(fmt::format("(EQUIPPED_FOR_IMAGING ROVER{})", r));
      state.push_back(fmt::format("(CAMERA CAMERA{})", camera));
      state.push_back(fmt::format("(ON_BOARD CAMERA{} ROVER{})", camera, r));
      state.push_back(fmt::format("(CALIBRATION_TARGET CAMERA{} OBJECTIVE{})", camera, rng.between(0, objectives - 1)));
      for (const auto& m : modes)
        if (rng.chance(60) || (m == modes.back() && image_modes.empty())) {
          state.push_back(fmt::format("(SUPPORTS CAMERA{} {})", camera, m));
          if (std::find(image_modes.begin(), image_modes.end(), m) == image_modes.end()) image_modes.push_back(m);
        }
      ++camera;
    }
    // Each rover drives over a connected part of the visibility graph: its spanning tree
    // (the first waypoints-1 edges) and some of the other edges.
    for (size_t e = 0; e < visible.size(); ++e)
      if (e + 1 < static_cast<size_t>(waypoints) || rng.chance(60)) {
        const auto [a, b] = visible[e];
        state.push_back(fmt::format("(CAN_TRAVERSE ROVER{} WAYPOINT{} WAYPOINT{})", r, a, b));
        state.push_back(fmt::format("(CAN_TRAVERSE ROVER{} WAYPOINT{} WAYPOINT{})", r, b, a));
      }
  }
  for (int o = 0; o < objectives; ++o)
    for (int w = 0; w < waypoints; ++w)
      if (rng.chance(50) || w == o % waypoints) state.push_back(fmt::format("(VISIBLE_FROM OBJECTIVE{} WAYPOINT{})", o, w));
  std::vector<std::string> wanted, rewritten;
  if (any_soil)
    for (int w : soil)
      if (rng.chance(60)) wanted.push_back(fmt::format("SOIL_DATA WAYPOINT{}", w));
  if (any_rock)
    for (int w : rock)
      if (rng.chance(60)) wanted.push_back(fmt::format("ROCK_DATA WAYPOINT{}", w));
  for (int o = 0; o < objectives && !image_modes.empty(); ++o)
    if (rng.chance(60)) wanted.push_back(fmt::format("IMAGE_DATA OBJECTIVE{} {}", o, rng.pick(image_modes)));
  if (wanted.empty()) wanted.push_back(fmt::format("IMAGE_DATA OBJECTIVE0 {}", image_modes.front()));
  std::string conjunction = "(AND";
  for (const auto& w : wanted) conjunction += " (COMMUNICATED_" + w + ")";
  state.push_back("(:ORIGINAL-GOAL " + conjunction + "))");
  for (const auto& w : wanted) state.push_back("(COMMUNICATE_" + w + ")");
  return {name, fmt::format("(in-package :shop2-rovers)\n;; seed {}\n(defproblem {} ROVER\n  (\n{}  )\n  (:task achieve-goals))\n",
                            seed, name, atoms(state, "    "))};
}

// --- openstacks, ADL (openstacks-adl/domain.lisp, domain ...-ADL-INCLUDED) -----------------

GeneratedProblem openstacks(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const int orders = rng.count(2, 7, 10), products = rng.count(2, 7, 10);
  std::vector<std::string> state;
  for (int c = 0; c < orders; ++c) state.push_back(fmt::format("(NEXT-COUNT N{} N{})", c, c + 1));
  state.push_back("(STACKS-AVAIL N0)");
  std::vector<bool> used(static_cast<size_t>(products + 1), false);
  for (int o = 1; o <= orders; ++o) {
    state.push_back(fmt::format("(WAITING O{})", o));
    std::vector<int> own = permutation(rng, products);
    own.resize(static_cast<size_t>(rng.between(1, std::min(products, 3))));
    // The last order takes every product no order has taken yet, so each one is wanted.
    if (o == orders)
      for (int p = 1; p <= products; ++p)
        if (!used[static_cast<size_t>(p)] && std::find(own.begin(), own.end(), p) == own.end()) own.push_back(p);
    std::sort(own.begin(), own.end());
    for (int p : own) {
      used[static_cast<size_t>(p)] = true;
      state.push_back(fmt::format("(INCLUDES O{} P{})", o, p));
    }
  }
  state.push_back("(= (TOTAL-COST) 0)");
  for (int c = 0; c <= orders; ++c) state.push_back(fmt::format("(COUNT N{})", c));
  for (int o = 1; o <= orders; ++o) state.push_back(fmt::format("(ORDER O{})", o));
  for (int p = 1; p <= products; ++p) state.push_back(fmt::format("(PRODUCT P{})", p));
  std::string goal = "(:GOAL (AND";
  for (int o = 1; o <= orders; ++o) goal += fmt::format(" (SHIPPED O{})", o);
  state.push_back(goal + "))");
  return {name, fmt::format("(in-package :shop-openstacks)\n;; seed {}\n(make-problem '{} 'OPENSTACKS-SEQUENCEDSTRIPS-ADL-INCLUDED\n  '(\n{}  )\n  '(:task plan))\n",
                            seed, name, atoms(state, "    "))};
}

// --- ZenoTravel, IPC-2002 (SimpleTime: fuel levels; Time: numeric fuel and durations) -----

struct Zeno {
  int cities, planes, persons;
  std::vector<int> plane_city, person_city, person_goal;
  std::vector<int> aircraft_goals;  // planes that must end in a given city (-1: none)
};

Zeno zeno_world(Random& rng) {
  Zeno z{rng.count(2, 5, 8), rng.count(1, 3, 5), rng.count(1, 6, 15), {}, {}, {}, {}};
  for (int p = 0; p < z.planes; ++p) z.plane_city.push_back(rng.between(0, z.cities - 1));
  for (int p = 0; p < z.persons; ++p) {
    z.person_city.push_back(rng.between(0, z.cities - 1));
    z.person_goal.push_back(rng.between(0, z.cities - 1));
  }
  for (int p = 0; p < z.planes; ++p) z.aircraft_goals.push_back(rng.chance(40) ? rng.between(0, z.cities - 1) : -1);
  return z;
}

// Types, goals and time stamps, in the order the IPC-2002 converters write them.
std::vector<std::string> zeno_header(const Zeno& z) {
  std::vector<std::string> out{"(MAXTIME 0)"};
  for (int p = 1; p <= z.planes; ++p) {
    out.push_back(fmt::format("(AIRCRAFT PLANE{})", p));
    out.push_back(fmt::format("(TIMESTAMP PLANE{} 0)", p));
    out.push_back(fmt::format("(PTIMESTAMP PLANE{} 0)", p));
  }
  for (int p = 1; p <= z.persons; ++p) {
    out.push_back(fmt::format("(PERSON PERSON{})", p));
    out.push_back(fmt::format("(GOAL PERSON{} CITY{})", p, z.person_goal[static_cast<size_t>(p - 1)]));
  }
  for (int c = 0; c < z.cities; ++c) out.push_back(fmt::format("(CITY CITY{})", c));
  return out;
}

std::string zeno_tasks(const Zeno& z, const std::string& preprocessing) {
  std::string out = "(:ordered\n" + preprocessing + "  (:unordered\n";
  for (int p = 1; p <= z.persons; ++p)
    out += fmt::format("    (:task transport-person PERSON{} CITY{})\n", p, z.person_goal[static_cast<size_t>(p - 1)]);
  out += "  )\n  (:unordered\n";
  for (int p = 1; p <= z.planes; ++p)
    if (z.aircraft_goals[static_cast<size_t>(p - 1)] >= 0)
      out += fmt::format("    (:task transport-aircraft PLANE{} CITY{})\n", p, z.aircraft_goals[static_cast<size_t>(p - 1)]);
  return out + "  ))";
}

GeneratedProblem zeno_simple_time(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const Zeno z = zeno_world(rng);
  std::vector<std::string> state = zeno_header(z);
  for (int l = 0; l <= 6; ++l) state.push_back(fmt::format("(FLEVEL FL{})", l));
  for (int p = 1; p <= z.planes; ++p) {
    state.push_back(fmt::format("(AT PLANE{} CITY{})", p, z.plane_city[static_cast<size_t>(p - 1)]));
    state.push_back(fmt::format("(FUEL-LEVEL PLANE{} FL{})", p, rng.between(0, 6)));
  }
  for (int p = 1; p <= z.persons; ++p) state.push_back(fmt::format("(AT PERSON{} CITY{})", p, z.person_city[static_cast<size_t>(p - 1)]));
  for (int l = 0; l < 6; ++l) state.push_back(fmt::format("(NEXT FL{} FL{})", l, l + 1));
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(defproblem {} ZENOTRAVEL\n  (\n{}  )\n  {})\n", seed, name,
                            atoms(state, "    "), zeno_tasks(z, ""))};
}

GeneratedProblem zeno_time(uint64_t seed, const std::string& name) {
  Random rng(seed);
  const Zeno z = zeno_world(rng);
  std::vector<std::string> state{fmt::format("(TOTALTIME-COEFF {})", rng.between(1, 4)),
                                 fmt::format("(FUELUSED-COEFF 0.00{})", rng.between(1, 5))};
  for (const auto& a : zeno_header(z)) state.push_back(a);
  for (int p = 1; p <= z.planes; ++p) {
    const int capacity = rng.between(1000, 12000), slow_burn = rng.between(1, 5);
    state.push_back(fmt::format("(AT PLANE{} CITY{})", p, z.plane_city[static_cast<size_t>(p - 1)]));
    state.push_back(fmt::format("(SLOW-SPEED PLANE{} {})", p, rng.between(100, 300)));
    state.push_back(fmt::format("(FAST-SPEED PLANE{} {})", p, rng.between(300, 600)));
    state.push_back(fmt::format("(CAPACITY PLANE{} {})", p, capacity));
    state.push_back(fmt::format("(FUEL PLANE{} {})", p, rng.between(0, capacity)));
    state.push_back(fmt::format("(SLOW-BURN PLANE{} {})", p, slow_burn));
    state.push_back(fmt::format("(FAST-BURN PLANE{} {})", p, slow_burn * rng.between(2, 4)));
    state.push_back(fmt::format("(REFUEL-RATE PLANE{} {})", p, rng.between(500, 3000)));
  }
  for (int p = 1; p <= z.persons; ++p) state.push_back(fmt::format("(AT PERSON{} CITY{})", p, z.person_city[static_cast<size_t>(p - 1)]));
  std::vector<int> distance(static_cast<size_t>(z.cities * z.cities), 0);
  for (int a = 0; a < z.cities; ++a)
    for (int b = a + 1; b < z.cities; ++b)
      distance[static_cast<size_t>(a * z.cities + b)] = distance[static_cast<size_t>(b * z.cities + a)] = rng.between(100, 1000);
  for (int a = 0; a < z.cities; ++a)
    for (int b = 0; b < z.cities; ++b)
      state.push_back(fmt::format("(DISTANCE CITY{} CITY{} {})", a, b, distance[static_cast<size_t>(a * z.cities + b)]));
  state.push_back("(TOTAL-FUEL-USED 0)");
  state.push_back("(BOARDING-TIME 0.3)");
  state.push_back("(DEBARKING-TIME 0.6)");
  return {name, fmt::format("(in-package :shop-user)\n;; seed {}\n(defproblem {} ZENOTRAVEL\n  (\n{}  )\n  {})\n", seed, name,
                            atoms(state, "    "), zeno_tasks(z, fmt::format("  (:task !!preprocessing \"./{}.lisp\")\n", name)))};
}

}  // namespace

const std::vector<GeneratorDomain>& generator_domains() {
  static const std::vector<GeneratorDomain> domains{
      {"blocks", {"blocks/block2.lisp"}, blocks},
      {"logistic", {"logistic/logistic.lisp"}, logistic},
      {"depots", {"depots/depots.lisp"}, depots},
      {"satellite-cleaned", {"satellite-strips-cleaned/adlSat-cleaned.lisp"}, satellite},
      {"satellite-pure", {"satellite-strips-pure/adlSat-pure.lisp"}, satellite},
      {"rovers", {"rovers-strips/domain.lisp"}, rovers},
      {"openstacks", {"openstacks-adl/domain.lisp"}, openstacks, "shop3/examples/openstacks-adl"},
      {"zeno-simpletime", {"IPC-2002/ZenoTravel/SimpleTime/zenotravelSimpleTime.lisp"}, zeno_simple_time},
      {"zeno-time", {"IPC-2002/ZenoTravel/Time/zenotravelTime.lisp"}, zeno_time},
  };
  return domains;
}

uint64_t problem_seed(uint64_t base, const std::string& key, uint64_t index) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a of the key, mixed with base and index
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  Random mix(h ^ (base * 0x9E3779B97F4A7C15ULL) ^ (index + 1));
  return mix.next();
}

}  // namespace sc::test
