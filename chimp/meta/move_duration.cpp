#include "chimp/meta/move_duration.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "support/diagnostic.hpp"

namespace sc::chimp::meta {
namespace {

class DurationResolver : public search::Resolver {
 public:
  DurationResolver(network::FluentId action, Bounds bounds) : action_(action), bounds_(bounds) {}
  bool apply(network::Network& net) const override {
    net.add_move_duration(action_);
    if (bounds_.lo > net.horizon()) return false;  // cannot fit: the branch fails
    Bounds b{bounds_.lo, std::min(bounds_.hi, net.horizon())};
    return net.unary(Relation::Duration, {&b, 1}, action_);
  }
  std::string describe(const network::Network& net) const override {
    return fmt::format("{}#{} duration [{},{}]", net.show(action_), action_, bounds_.lo, bounds_.hi);
  }

 private:
  network::FluentId action_;
  Bounds bounds_;
};

int64_t parse_time(const std::string& text, const std::string& where) {
  if (text == "INF") return kInf;
  int64_t value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || ptr != text.data() + text.size() || value < 0) {
    throw Error(fmt::format("{}: expected a duration in ms or INF, found '{}'", where, text));
  }
  return value;
}

}  // namespace

MoveDurationTable MoveDurationTable::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open move-duration table", path));
  MoveDurationTable table;
  std::string line;
  int number = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string from, to, lo, hi;
    if (!(fields >> from)) continue;
    std::string where = fmt::format("{}:{}", path, number);
    if (!(fields >> to >> lo >> hi)) {
      throw Error(fmt::format("{}: expected 'from_area to_area min_ms max_ms', found '{}'", where, line));
    }
    if (header) {
      header = false;
      if (lo.empty() || !std::isdigit(static_cast<unsigned char>(lo[0]))) continue;  // column names
    }
    table.add(from, to, {parse_time(lo, where), parse_time(hi, where)});
  }
  return table;
}

std::optional<Bounds> MoveDurationTable::find(const std::string& from, const std::string& to) const {
  auto it = entries_.find({from, to});
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

std::optional<search::Resolvers> MoveDurationMetaConstraint::conflict(network::Network& net) {
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<network::FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (f.predicate != move_base_ || f.kind != network::FluentKind::Primitive) continue;
    if (f.planned_by != network::PlannedBy::Schema || f.move_duration || f.args.empty()) continue;
    search::Resolvers out;
    std::optional<SymbolId> to = net.value(f.args[0]);
    std::optional<SymbolId> from;
    for (network::FluentId p : f.preconditions) {
      const network::Fluent& pre = net.fluent(p);
      if (pre.predicate == robot_at_ && !pre.args.empty()) from = net.value(pre.args[0]);
    }
    if (from && to) {
      if (auto bounds = table_.find(net.symbols().name(*from), net.symbols().name(*to))) {
        out.push_back(std::make_unique<DurationResolver>(id, *bounds));
      }
    }
    return out;
  }
  return std::nullopt;
}

}  // namespace sc::chimp::meta
