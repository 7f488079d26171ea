#include "translators/resource_lines.hpp"

#include <fmt/format.h>

#include "translators/shop_terms.hpp"

namespace sc::translators {

namespace {

struct ResourceTemplate {
  std::string prefix, suffix;  // resource = prefix + argument + suffix when param > 0
  size_t param = 0;            // 1-based argument index; 0 = a fixed resource
};

// The map's resources of an operator as templates over its arguments: probe it with
// placeholder arguments and see where they come out.
std::vector<ResourceTemplate> resource_templates(const plan::ResourceMap& map, const std::string& op, size_t arity) {
  plan::Action probe;
  probe.name = op;
  for (size_t i = 0; i < arity; ++i) probe.args.push_back(fmt::format("\x01{}\x02", i + 1));
  std::vector<ResourceTemplate> out;
  for (const std::string& r : map.resources_of(probe)) {
    ResourceTemplate t;
    auto open = r.find('\x01');
    if (open == std::string::npos) {
      t.prefix = r;
    } else {
      auto close = r.find('\x02', open);
      t.prefix = r.substr(0, open);
      t.param = std::stoul(r.substr(open + 1, close - open - 1));
      t.suffix = r.substr(close + 1);
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

std::vector<std::string> resource_lines(const plan::ResourceMap& map, const std::string& op_name, size_t arity,
                                        const std::set<std::string>& objects, int64_t milliseconds_per_unit,
                                        const std::function<void(const std::string&)>& declare) {
  plan::Action probe;
  probe.name = op_name;
  probe.args.assign(arity, "");
  std::vector<std::string> out;
  if (!map.knows(probe)) return out;
  int64_t duration = map.duration_of(probe) * milliseconds_per_unit;
  if (duration > 0) out.push_back(fmt::format("  (Constraint Duration[{},INF](task))", duration));
  for (const ResourceTemplate& t : resource_templates(map, op_name, arity)) {
    if (t.param == 0) {
      declare(chimp_name(t.prefix));
      out.push_back(fmt::format("  (ResourceUsage (Usage {} 1))", chimp_name(t.prefix)));
      continue;
    }
    // A resource named by an argument: one conditional usage per object it can be.
    for (const std::string& object : objects) {
      std::string resource = chimp_name(t.prefix + object + t.suffix);
      declare(resource);
      out.push_back(fmt::format("  (ResourceUsage (Usage {} 1) (Param {} {}))", resource, t.param, object));
    }
  }
  return out;
}

}  // namespace sc::translators
