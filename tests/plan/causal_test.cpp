// The causal post-pass against SHOP replay: hand-checked orders on small domains, and brute
// force over all linearisations (and all permutations) of plans of up to 8 steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <numeric>

#include "lisp/interpreter.hpp"
#include "plan/causal_order.hpp"
#include "plan/execution_model.hpp"
#include "plan/partial_order.hpp"
#include "plan/plan_reader.hpp"
#include "plan/postpass.hpp"
#include "shop/causal/bookkeeping.hpp"
#include "shop/causal/order_check.hpp"
#include "shop/causal/plan_replayer.hpp"
#include "shop/loader/loader.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

struct Shop {
  lisp::Interpreter interpreter;
  shop::Loader loader{&interpreter};
  const shop::Problem& problem() const { return loader.problems().front(); }
  const shop::Domain& domain() const { return loader.domain_for(problem()); }
};

std::unique_ptr<Shop> shop_of(const std::string& name, const std::string& text) {
  auto s = std::make_unique<Shop>();
  s->loader.load_text(name, text);
  return s;
}

Plan plan_of(const std::string& name, const std::string& text) { return read_shop_plan(test::add_source(name, text)); }

ExecutionModel model_of(const std::string& text) { return ExecutionModel::parse(test::add_source("c.model", text)); }

// A lamp domain without bookkeeping. Plan: (!on a) (!on b) (!off a) (!cut).
//   (!on a) adds (on a), which (!off a) reads and deletes: 0 -> 2;
//   (!on a) and (!on b) read (power), which (!cut) deletes: 0 -> 3, 1 -> 3.
//   (!on b) and (!off a) touch different atoms: unordered.
const char* const kLamps = R"(
(defdomain lamps (
  (:operator (!on ?x) ((power) (not (on ?x))) () ((on ?x)))
  (:operator (!off ?x) ((on ?x)) ((on ?x)) ())
  (:operator (!cut) ((power)) ((power)) ())))
(defproblem lamps-1 lamps ((power)) ((!on a)))
)";

TEST(CausalOrder, LampsByHand) {
  auto shop = shop_of("lamps.lisp", kLamps);
  Plan plan = plan_of("lamps.plan", "(!ON A)\n(!ON B)\n(!OFF A)\n(!CUT)\n");
  shop::PlanReplayer replayer(shop->domain(), shop->problem(), shop->interpreter, plan);
  CausalOrder order = causal_order(replayer.trace(), {});
  EXPECT_EQ(order.edges, (Edges{{0, 2}, {0, 3}, {1, 3}}));
  EXPECT_TRUE(order.pinned.empty());
  EXPECT_TRUE(shop::bookkeeping_predicates(shop->domain()).empty());
  size_t n = for_each_linearisation(4, order.edges, [&](const std::vector<int>& o) {
    EXPECT_TRUE(replayer.replays(o));
    return true;
  });
  EXPECT_EQ(n, 5U);  // by hand: 0123 0213 0132 1023 1032
}

// A plan whose actions start at the same time (zero durations) but are listed against a
// precedence: (!off a) first, then the (!on a) it needs. The earliest-start order is the
// dispatcher's, so it starts (!on a) first and replays; by list order alone it would not.
TEST(OrderCheck, EarliestStartOrderKeepsPrecedencesAmongEqualStarts) {
  auto shop = shop_of("lamps.lisp", kLamps);
  Plan plan = plan_of("lamps2.plan", "(!OFF A)\n(!ON A)\n");
  for (Action& a : plan.actions) a.time = TimeWindow{0, 100, 0, 100};
  plan.precedences = {{1, 0}};
  shop::PlanReplayer replayer(shop->domain(), shop->problem(), shop->interpreter, plan);
  EXPECT_FALSE(replayer.replays({0, 1}));
  shop::OrderCheck check = shop::check_order(replayer, plan, 20, 1);
  EXPECT_TRUE(check.earliest_start_replays) << check.earliest_start_failure;
  EXPECT_EQ(check.failing, 0U) << check.example_failure;
}

// A small PR2 with a RACE-style step counter (CNT) and fresh posture names.
const char* const kMiniPr2 = R"(
(defdomain mini-pr2 (
  (:- (inc ?n ?c) ((assign ?n (1+ '?c))))
  (:- (fresh ?name ?prefix ?c) ((assign ?name (intern (format nil "~A~A" '?prefix '?c)))))
  (:operator (!arm ?a ?kind)
     ((arm ?a) (posture ?a ?old) (CNT ?c) (fresh ?new ?kind ?c) (inc ?n ?c))
     ((posture ?a ?old) (CNT ?c))
     ((posture ?a ?new) (kind ?new ?kind) (CNT ?n)))
  (:operator (!torso ?h)
     ((torso ?old) (CNT ?c) (inc ?n ?c))
     ((torso ?old) (CNT ?c))
     ((torso ?h) (CNT ?n)))
  (:operator (!drive ?to)
     ((at ?from) (torso low) (CNT ?c) (inc ?n ?c))
     ((at ?from) (CNT ?c))
     ((at ?to) (CNT ?n)))
  (:operator (!grasp ?o ?a)
     ((at ?l) (on ?o ?l) (torso high) (posture ?a ?p) (kind ?p side) (not (holding ?a ?any))
      (CNT ?c) (inc ?n ?c))
     ((on ?o ?l) (CNT ?c))
     ((holding ?a ?o) (CNT ?n)))))
(defproblem mini-1 mini-pr2
  ((CNT 0) (at home) (torso low) (arm left) (arm right) (posture left p0) (posture right p1)
   (kind p0 tucked) (kind p1 tucked) (on cup table) (on plate table))
  ((!drive table)))
)";

const char* const kMiniPlan =
    "(!DRIVE TABLE)\n(!TORSO HIGH)\n(!ARM LEFT SIDE)\n(!ARM RIGHT SIDE)\n(!GRASP CUP LEFT)\n(!GRASP PLATE RIGHT)\n"
    "(!TORSO LOW)\n(!DRIVE HOME)\n";

// The thesis-style resource map: the torso does not share a resource with the drive.
const char* const kMiniModel =
    "unit s\nresource base\nresource torso\nresource left\nresource right\n"
    "operator !drive ?to\n duration 5\n uses base\n"
    "operator !torso ?h\n duration 3\n uses torso\n"
    "operator !arm ?a ?k\n duration 2\noperator !arm left ?k\n uses left\noperator !arm right ?k\n uses right\n"
    "operator !grasp ?o ?a\n duration 4\n uses base\noperator !grasp ?o left\n uses left\n"
    "operator !grasp ?o right\n uses right\n";

std::vector<std::vector<int>> all_permutations(size_t n) {
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  std::vector<std::vector<int>> out;
  do out.push_back(p);
  while (std::next_permutation(p.begin(), p.end()));
  return out;
}

struct BruteForce {
  size_t causal_linearisations = 0, causal_failing = 0;
  size_t resource_linearisations = 0, resource_failing = 0;
  size_t permutations_replaying = 0;
};

// Every permutation is replayed once; the linearisations of each order are those that
// respect it (checked independently of the enumerator).
BruteForce brute_force(shop::PlanReplayer& replayer, size_t n, const Edges& causal, const Edges& resource) {
  BruteForce b;
  auto respects = [](const std::vector<int>& order, const Edges& edges) {
    std::vector<size_t> at(order.size());
    for (size_t i = 0; i < order.size(); ++i) at[static_cast<size_t>(order[i])] = i;
    return std::all_of(edges.begin(), edges.end(), [&](auto e) { return at[static_cast<size_t>(e.first)] < at[static_cast<size_t>(e.second)]; });
  };
  for (const auto& order : all_permutations(n)) {
    bool ok = replayer.replays(order);
    b.permutations_replaying += ok ? 1 : 0;
    if (respects(order, causal)) {
      ++b.causal_linearisations;
      b.causal_failing += ok ? 0 : 1;
    }
    if (respects(order, resource)) {
      ++b.resource_linearisations;
      b.resource_failing += ok ? 0 : 1;
    }
  }
  return b;
}

TEST(CausalOrder, MiniPr2CounterIsBookkeepingAndArmsStayParallel) {
  auto shop = shop_of("mini.lisp", kMiniPr2);
  EXPECT_EQ(shop::bookkeeping_predicates(shop->domain()), (std::set<std::string>{"CNT"}));
  Plan plan = plan_of("mini.plan", kMiniPlan);
  ExecutionModel model = model_of(kMiniModel);
  shop::PlanReplayer replayer(shop->domain(), shop->problem(), shop->interpreter, plan);
  shop::CausalPostpass causal = shop::causal_postpass(replayer, shop->domain(), plan, model);
  // By hand: the torso goes up after the drive (it needs the torso low) and down after both
  // grasps; each grasp needs the drive, the torso up and its own arm to the side; the drive
  // home needs the torso down and leaves the table only after both grasps.
  EXPECT_EQ(causal.order.edges, (Edges{{0, 1}, {1, 4}, {1, 5}, {2, 4}, {3, 5}, {4, 6}, {5, 6}, {6, 7}}));
  PostpassResult resource = parallelize(plan, model);
  BruteForce b = brute_force(replayer, plan.actions.size(), causal.result.plan.precedences, resource.plan.precedences);
  EXPECT_GT(b.causal_linearisations, 1U);
  EXPECT_EQ(b.causal_failing, 0U);
  EXPECT_GT(b.resource_failing, 0U);
  std::cout << "mini-pr2 8 steps: " << b.permutations_replaying << " of 40320 permutations replay; causal order "
            << b.causal_linearisations << " linearisations, all replay; resource-only order " << b.resource_linearisations
            << " linearisations, " << b.resource_failing << " fail\n";
  // Makespans by hand: serial 5+3+2+2+4+4+3+5 = 28. Causal: the arms move during the drive,
  // the grasps share the base, so drive 5, torso 3, grasps 4 + 4, torso 3, drive 5 = 24.
  EXPECT_EQ(causal.result.serial_makespan, 28);
  EXPECT_EQ(causal.result.makespan, 24);
  EXPECT_LE(resource.makespan, causal.result.makespan);
}

// A fresh name that a later action names keeps its step in place on the counter.
TEST(CausalOrder, FreshNamesInThePlanPinTheirCreator) {
  const char* domain = R"(
(defdomain names (
  (:- (inc ?n ?c) ((assign ?n (1+ '?c))))
  (:- (fresh ?name ?c) ((assign ?name (intern (format nil "BOX~A" '?c)))))
  (:operator (!make) ((CNT ?c) (fresh ?b ?c) (inc ?n ?c)) ((CNT ?c)) ((box ?b) (CNT ?n)))
  (:operator (!beep) ((CNT ?c) (inc ?n ?c)) ((CNT ?c)) ((CNT ?n)))
  (:operator (!use ?b) ((box ?b) (CNT ?c) (inc ?n ?c)) ((CNT ?c)) ((used ?b) (CNT ?n)))))
(defproblem names-1 names ((CNT 0)) ((!beep)))
)";
  auto shop = shop_of("names.lisp", domain);
  Plan plan = plan_of("names.plan", "(!BEEP)\n(!MAKE)\n(!USE BOX1)\n(!BEEP)\n");
  shop::PlanReplayer replayer(shop->domain(), shop->problem(), shop->interpreter, plan);
  CausalOrder order = causal_order(replayer.trace(), {"CNT"});
  EXPECT_EQ(order.pinned, (std::vector<int>{1}));
  // (!make) stays after the first beep and before the second; (!use BOX1) after (!make).
  EXPECT_EQ(order.edges, (Edges{{0, 1}, {1, 2}, {1, 3}}));
  for_each_linearisation(4, order.edges, [&](const std::vector<int>& o) {
    EXPECT_TRUE(replayer.replays(o));
    return true;
  });
  // Without the pin, swapping the first beep and (!make) would name the box BOX0.
  EXPECT_FALSE(replayer.replays({1, 0, 2, 3}));
}

// The bundled restaurant plans of up to 8 steps, brute force.
TEST(CausalOrder, RestaurantSmallPlansBruteForce) {
  const std::filesystem::path dir = std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  ExecutionModel model = ExecutionModel::load((dir / "restaurant.model").string());
  for (const char* name : {"serve-coffee-unknown", "serve-coffee-held-blocked"}) {
    Shop shop;
    shop.loader.load_file((dir / "restaurant.lisp").string());
    shop.loader.load_file((dir / "world.lisp").string());
    shop.loader.load_file((dir / (std::string(name) + ".lisp")).string());
    Plan plan = load_shop_plan((dir / "expected" / (std::string(name) + ".plan")).string());
    ASSERT_LE(plan.actions.size(), 8U);
    shop::PlanReplayer replayer(shop.domain(), shop.problem(), shop.interpreter, plan);
    shop::CausalPostpass causal = shop::causal_postpass(replayer, shop.domain(), plan, model);
    EXPECT_EQ(causal.bookkeeping, (std::set<std::string>{"CNT"}));
    PostpassResult resource = parallelize(plan, model);
    BruteForce b = brute_force(replayer, plan.actions.size(), causal.result.plan.precedences, resource.plan.precedences);
    EXPECT_EQ(b.causal_failing, 0U) << name;
    EXPECT_GE(b.causal_linearisations, 1U) << name;
    EXPECT_LE(causal.result.makespan, causal.result.serial_makespan) << name;
    EXPECT_GE(causal.result.makespan, resource.makespan) << name;
    std::cout << name << " (" << plan.actions.size() << " steps): causal " << b.causal_linearisations
              << " linearisations, all replay; resource-only " << b.resource_linearisations << ", " << b.resource_failing
              << " fail; " << b.permutations_replaying << " permutations replay\n";
  }
}

TEST(CausalOrder, RaceDomainCounterIsBookkeeping) {
  const std::filesystem::path race = std::filesystem::path(test::shared_dir()) / "oracle/shop3/race";
  if (!std::filesystem::exists(race)) GTEST_SKIP() << "no " << race;
  Shop shop;
  shop.loader.load_file((race / "shop2_domain.lisp").string());
  shop.loader.load_file((race / "race_problems_expanded.lisp").string());
  // Over the whole domain CNT fails the rule: !create_lifted_mug adds (CNTN ?cntn).
  EXPECT_TRUE(shop::bookkeeping_predicates(shop.domain()).empty());
  EXPECT_EQ(shop::bookkeeping_predicates(shop.domain(), {"!move_base", "!MOVE_TORSO", "!tuck_arms"}),
            (std::set<std::string>{"CNT"}));
  EXPECT_TRUE(shop::bookkeeping_predicates(shop.domain(), {"!move_base", "!create_lifted_mug"}).empty());
}

// The measurement of docs/postpass.md: on every bundled restaurant problem and the six RACE
// problems, the causal post-pass is never longer than serial and never shorter than the
// resource-only one, and 1000 random linearisations of its order all replay in SHOP; the
// resource-only order's failures are counted (and printed as the table of the docs).
struct Measured {
  std::string problem;
  size_t actions = 0;
  int64_t serial = 0, resource = 0, causal = 0;
  size_t resource_failing = 0, causal_failing = 0, dropped = 0, causal_edges = 0;
  bool resource_earliest_replays = false, causal_earliest_replays = false;
};

Measured measure(Shop& shop, const std::string& problem_name, const Plan& plan, const ExecutionModel& model) {
  const shop::Problem* problem = shop.loader.find_problem(shop::Loader::read_symbol(problem_name));
  EXPECT_NE(problem, nullptr) << problem_name;
  const shop::Domain& domain = shop.loader.domain_for(*problem);
  shop::PlanReplayer replayer(domain, *problem, shop.interpreter, plan);
  shop::CausalPostpass causal = shop::causal_postpass(replayer, domain, plan, model);
  PostpassResult resource = parallelize(plan, model);
  shop::OrderCheck rc = shop::check_order(replayer, resource.plan, 1000, 1);
  shop::OrderCheck cc = shop::check_order(replayer, causal.result.plan, 1000, 1);
  Measured m{problem_name, plan.actions.size(), causal.result.serial_makespan, resource.makespan, causal.result.makespan,
             rc.failing, cc.failing, count_not_implied(causal.order.edges, Reachability(plan.actions.size(), resource.plan.precedences)),
             causal.order.edges.size(), rc.earliest_start_replays, cc.earliest_start_replays};
  EXPECT_EQ(cc.failing, 0U) << problem_name << ": " << cc.example_failure;
  EXPECT_TRUE(cc.earliest_start_replays) << problem_name << ": " << cc.earliest_start_failure;
  EXPECT_LE(m.causal, m.serial) << problem_name;
  EXPECT_GE(m.causal, m.resource) << problem_name;
  return m;
}

void print_table(const std::string& title, const std::string& unit, const std::vector<Measured>& rows) {
  std::cout << "\n" << title << " (makespans in " << unit << ", 1000 random linearisations each)\n\n"
            << "| problem | actions | serial | resource-only | causal | resource-only failing | resource-only "
               "earliest-start replays | causal failing | causal deps dropped by resource-only |\n"
            << "| --- | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: |\n";
  for (const auto& m : rows)
    std::cout << "| " << m.problem << " | " << m.actions << " | " << m.serial << " | " << m.resource << " | " << m.causal
              << " | " << m.resource_failing << " | " << (m.resource_earliest_replays ? "yes" : "no") << " | "
              << m.causal_failing << " | " << m.dropped << " of " << m.causal_edges << " |\n";
}

TEST(CausalPostpassMeasured, BundledRestaurantProblems) {
  const std::filesystem::path dir = std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  ExecutionModel model = ExecutionModel::load((dir / "restaurant.model").string());
  std::vector<Measured> rows;
  std::vector<std::filesystem::path> plans;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "expected"))
    if (entry.path().extension() == ".plan") plans.push_back(entry.path());
  std::sort(plans.begin(), plans.end());
  for (const auto& path : plans) {
    const std::string name = path.stem().string();
    Shop shop;
    shop.loader.load_file((dir / "restaurant.lisp").string());
    if (name != "serve-coffee-1") shop.loader.load_file((dir / "world.lisp").string());
    shop.loader.load_file((dir / (name + ".lisp")).string());
    Plan plan = load_shop_plan(path.string());
    rows.push_back(measure(shop, lisp::SymbolTable::global().name(shop.loader.problems().back().name), plan, model));
  }
  EXPECT_EQ(rows.size(), 8U);
  print_table("Restaurant, domains/shop2/restaurant/restaurant.model", model.time_unit(), rows);
}

TEST(CausalPostpassMeasured, SixRaceProblems) {
  const std::filesystem::path race = std::filesystem::path(test::shared_dir()) / "oracle/shop3/race";
  if (!std::filesystem::exists(race)) GTEST_SKIP() << "no " << race;
  ExecutionModel model =
      ExecutionModel::load((std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "examples/race/pr2.model").string());
  Shop shop;
  shop.loader.load_file((race / "shop2_domain.lisp").string());
  shop.loader.load_file((race / "race_problems_expanded.lisp").string());
  std::vector<Measured> rows;
  std::vector<std::filesystem::path> plans;
  for (const auto& entry : std::filesystem::directory_iterator(race / "plans")) plans.push_back(entry.path());
  std::sort(plans.begin(), plans.end());
  for (const auto& path : plans) rows.push_back(measure(shop, path.stem().string(), load_shop_plan(path.string()), model));
  EXPECT_EQ(rows.size(), 6U);
  print_table("RACE, examples/race/pr2.model", model.time_unit(), rows);
}

}  // namespace
}  // namespace sc::plan
