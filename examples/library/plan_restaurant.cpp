// plan_restaurant DOMAIN PROBLEM MODEL [REPEAT]: plans the problem with SHOP through the
// shopchimp library, prints the plan, plans it REPEAT more times in the same process (as a
// robot replanning does) and says how many of those plans equal the first and how the
// resident set changed, then post-passes the plan under the execution model.
#include <shopchimp/shopchimp.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s DOMAIN PROBLEM MODEL [REPEAT]\n", argv[0]);
    return 2;
  }
  const long repeat = argc > 4 ? std::atol(argv[4]) : 0;
  try {
    shopchimp::ShopSession session;
    session.load_file(argv[1]);
    session.load_file(argv[2]);
    const shopchimp::ShopPlans first = session.plan();
    if (first.plans.empty()) {
      std::printf("no plan\n");
      return 1;
    }
    const shopchimp::Plan& plan = first.plans.front();
    std::printf("%s", shopchimp::plan_to_text(plan).c_str());

    const std::string expected = shopchimp::plan_to_json(plan);
    const long start_kib = shopchimp::resident_kib();
    long same = 0;
    for (long i = 0; i < repeat; ++i) {
      const shopchimp::ShopPlans again = session.plan();
      if (!again.plans.empty() && shopchimp::plan_to_json(again.plans.front()) == expected) ++same;
    }
    std::printf("repeated: %ld plans, %ld the same as the first\n", repeat, same);
    std::printf("resident set: start %ld KiB, end %ld KiB\n", start_kib, shopchimp::resident_kib());

    const shopchimp::ExecutionModel model = shopchimp::ExecutionModel::load_file(argv[3]);
    const shopchimp::Postpass parallel = shopchimp::parallelize(plan, model);
    std::printf("makespan: serial %lld %s, post-pass %lld %s\n", static_cast<long long>(parallel.serial_makespan),
                model.time_unit().c_str(), static_cast<long long>(parallel.makespan), model.time_unit().c_str());
  } catch (const shopchimp::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const shopchimp::LimitReached& e) {
    std::fprintf(stderr, "search stopped: %s\n", e.what());
    return 3;
  }
  return 0;
}
