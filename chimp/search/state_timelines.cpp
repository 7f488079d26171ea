#include "chimp/search/state_timelines.hpp"

#include <algorithm>
#include <tuple>

namespace sc::chimp::search {

using network::FluentId;
using network::Network;

namespace {

bool member(const Network& net, const network::Fluent& f, const StateVariable& sv, SymbolId value, bool padding) {
  if (f.kind != network::FluentKind::State || f.predicate != sv.predicate) return false;
  if (sv.position > f.args.size()) return padding;
  return net.value(f.args[sv.position - 1]) == value;
}

// "RobotAt(pr2)", "P(* v)" for position 2, plain "P" when the value is the padding.
std::string timeline_name(const Domain& domain, const StateVariable& sv, SymbolId value, bool padding) {
  std::string name = domain.text(sv.predicate);
  if (padding) return name;
  name += '(';
  for (uint32_t p = 1; p < sv.position; ++p) name += "* ";
  return name + domain.text(value) + ')';
}

// The arguments that are not the variable's key.
std::string value_text(const Network& net, const network::Fluent& f, uint32_t position) {
  std::string text;
  for (size_t i = 0; i < f.args.size(); ++i) {
    if (i + 1 == position) continue;
    if (!text.empty()) text += ' ';
    text += net.show(f.args[i]);
  }
  return text.empty() ? "holds" : text;
}

// The plan action behind an opening or closing task fluent: itself, or the planned task it
// was unified with.
int plan_action(const Network& net, FluentId task, const std::vector<int>& action_of) {
  for (size_t steps = 0; task != network::kNoFluent && steps < net.fluent_count(); ++steps) {
    if (action_of[static_cast<size_t>(task)] >= 0) return action_of[static_cast<size_t>(task)];
    task = net.fluent(task).matched;
  }
  return -1;
}

}  // namespace

std::vector<plan::StateTimeline> export_timelines(const Network& net, const Domain& domain,
                                                  const std::vector<int>& action_of) {
  std::vector<plan::StateTimeline> timelines;
  for (const StateVariable& sv : domain.state_variables) {
    for (SymbolId value : sv.values) {
      bool padding = value == domain.padding;
      std::vector<FluentId> members;
      for (size_t i = 0; i < net.fluent_count(); ++i) {
        auto id = static_cast<FluentId>(i);
        if (member(net, net.fluent(id), sv, value, padding)) members.push_back(id);
      }
      if (members.empty()) continue;
      std::stable_sort(members.begin(), members.end(), [&](FluentId a, FluentId b) {
        return std::tuple(net.est(a), net.eet(a)) < std::tuple(net.est(b), net.eet(b));
      });
      plan::StateTimeline timeline{timeline_name(domain, sv, value, padding), {}};
      for (FluentId id : members) {
        const network::Fluent& f = net.fluent(id);
        timeline.segments.push_back(plan::StateSegment{value_text(net, f, sv.position), net.est(id), net.eet(id),
                                                       plan_action(net, f.opened_by, action_of),
                                                       plan_action(net, f.closed_by, action_of)});
      }
      timelines.push_back(std::move(timeline));
    }
  }
  return timelines;
}

}  // namespace sc::chimp::search
