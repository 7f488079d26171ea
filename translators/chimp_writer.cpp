#include "translators/chimp_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <string_view>

#include "translators/plan_mapping.hpp"

namespace sc::translators {

namespace {

constexpr size_t kMaxFilterCombinations = 512;

// The resource a usage line "(ResourceUsage (Usage NAME AMOUNT) ...)" uses.
std::string_view usage_resource(std::string_view line) {
  constexpr std::string_view kUsage = "(Usage ";
  size_t from = line.find(kUsage);
  if (from == std::string_view::npos) return {};
  from += kUsage.size();
  return line.substr(from, line.find(' ', from) - from);
}

// Variables and constants of one schema: constants become restricted variables.
class SchemaTerms {
 public:
  explicit SchemaTerms(const Clause& clause) : clause_(clause) {}
  std::string fluent(const Pattern& p) {
    std::string out = p.predicate + "(";
    for (size_t i = 0; i < p.args.size(); ++i) out += (i ? " " : "") + term(p.args[i]);
    return out + ")";
  }
  std::string term(const Arg& a) {
    if (a.variable) return a.text;
    auto [it, added] = constant_vars_.try_emplace(a.text, fmt::format("?c{}", constant_vars_.size() + 1));
    if (added) order_.push_back(a.text);
    return it->second;
  }
  std::string restrictions() const {
    std::string out;
    for (const std::string& c : order_) out += fmt::format("  (Values {} {})\n", constant_vars_.at(c), c);
    for (const auto& [v, set] : clause_.values) {
      out += fmt::format("  (Values {}", v);
      for (const auto& x : set) out += " " + x;
      out += ")\n";
    }
    for (const auto& [v, set] : clause_.not_values) {
      if (set.empty()) continue;
      out += fmt::format("  (NotValues {}", v);
      for (const auto& x : set) out += " " + x;
      out += ")\n";
    }
    return out;
  }

 private:
  const Clause& clause_;
  std::map<std::string, std::string> constant_vars_;
  std::vector<std::string> order_;
};

// The 1-based position of a variable in a task head; 0 when the head lacks it.
size_t head_position(const Pattern& head, const std::string& var) {
  for (size_t i = 0; i < head.args.size(); ++i)
    if (head.args[i].variable && head.args[i].text == var) return i + 1;
  return 0;
}

// The constants a term of the clause can be: itself, a variable's Values, nullopt = any.
std::optional<std::set<std::string>> term_values(const Clause& clause, const Arg& x) {
  if (!x.variable) return std::set<std::string>{x.text};
  auto it = clause.values.find(x.text);
  if (it == clause.values.end()) return std::nullopt;
  return it->second;
}

// Whether two patterns of one clause can name the same fluent under some binding.
bool may_unify(const Clause& clause, const Pattern& a, const Pattern& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (size_t i = 0; i < a.args.size(); ++i) {
    auto x = term_values(clause, a.args[i]), y = term_values(clause, b.args[i]);
    if (!x || !y) continue;
    if (std::none_of(x->begin(), x->end(), [&](const std::string& v) { return y->count(v) > 0; })) return false;
  }
  return true;
}

}  // namespace

void ChimpWriter::add_resource(const std::string& name, int64_t capacity) {
  if (resource_set_.insert(name).second) resources_.emplace_back(name, capacity);
}

bool ChimpWriter::same_state(const Clause& clause, const Pattern& a, const Pattern& b) const {
  auto it = state_keys_.find(a.predicate);
  if (it == state_keys_.end()) return false;
  for (const auto& [position, values] : it->second) {
    const Arg& x = a.args[position - 1];
    if (x.variable != b.args[position - 1].variable || x.text != b.args[position - 1].text) continue;
    // Both read one key that the state variable covers whatever its value.
    auto key = term_values(clause, x);
    if (key && std::includes(values.begin(), values.end(), key->begin(), key->end())) return true;
  }
  return false;
}

void ChimpWriter::add_state_variable(const std::string& fluent, size_t position, const std::set<std::string>& values) {
  state_keys_[fluent].emplace_back(position, values);
  std::string line = fmt::format("(StateVariable {} {}", fluent, position);
  for (const auto& v : values) line += " " + v;
  state_variables_.push_back(line + ")");
}

void ChimpWriter::note(const std::string& predicate, size_t arity) {
  if (predicate_set_.insert(predicate).second) predicates_.push_back(predicate);
  max_args_ = std::max(max_args_, arity);
}

std::vector<std::string> ChimpWriter::exclusion_lines(const SchemaDraft& s, const Exclusion& e) {
  // Bound variables of the pattern are enumerated over their possible values.
  std::map<std::string, std::set<std::string>> domains;
  for (const Arg& a : e.pattern.args) {
    if (!a.variable || e.free.count(a.text) || domains.count(a.text)) continue;
    auto it = s.clause.values.find(a.text);
    std::optional<std::set<std::string>> known;
    if (it != s.clause.values.end()) domains[a.text] = it->second;
    else if ((known = values_at_(e.pattern.predicate, head_position(e.pattern, a.text), e.pattern.args.size()))) domains[a.text] = *known;
    else domains[a.text] = constants_;
  }
  // Too many combinations: the variable with most values is treated as free, so the fluent
  // is excluded whatever it holds there. That only forbids more (stricter, still sound).
  std::set<std::string> free = e.free;
  for (auto product = [&] {
         double n = 1;
         for (const auto& [v, d] : domains) n *= static_cast<double>(d.size());
         return n;
       };
       product() > static_cast<double>(kMaxFilterCombinations);) {
    auto widest = std::max_element(domains.begin(), domains.end(),
                                   [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    report_.approximated(Construct::Negation, e.loc,
                         fmt::format("exclusion of {}: {} has too many values ({}), so the fluent is excluded "
                                     "whatever it holds there (stricter than SHOP's)",
                                     e.pattern.predicate, widest->first, widest->second.size()));
    free.insert(widest->first);
    domains.erase(widest);
  }
  std::vector<std::vector<std::pair<size_t, std::string>>> combos{{}};  // (pattern position, value)
  for (size_t i = 0; i < e.pattern.args.size(); ++i) {
    const Arg& a = e.pattern.args[i];
    if (!a.variable || free.count(a.text)) continue;
    std::vector<std::vector<std::pair<size_t, std::string>>> next;
    for (const auto& c : combos)
      for (const std::string& v : domains.at(a.text)) {
        if (ticker_ != nullptr) ticker_->tick();
        bool consistent = true;  // a variable repeated in the pattern takes one value
        for (const auto& [pos, val] : c)
          if (e.pattern.args[pos].text == a.text && val != v) consistent = false;
        if (!consistent) continue;
        auto d = c;
        d.emplace_back(i, v);
        next.push_back(std::move(d));
      }
    combos = std::move(next);
  }
  std::vector<std::string> lines;
  for (const auto& combo : combos) {
    if (ticker_ != nullptr) ticker_->tick();
    std::string key = e.pattern.predicate;
    std::vector<std::pair<size_t, std::string>> filters;  // fluent position -> value
    for (size_t i = 0; i < e.pattern.args.size(); ++i) {
      const Arg& a = e.pattern.args[i];
      if (!a.variable) filters.emplace_back(i + 1, a.text);
      for (const auto& [pos, val] : combo)
        if (pos == i) filters.emplace_back(i + 1, val);
    }
    for (const auto& [pos, val] : filters) key += fmt::format(" {}={}", pos, val);
    if (e.copy != 0) key += fmt::format(" (check {})", e.copy);
    const std::string resource = exclusion_resource(key, {{"", e.pattern.predicate, filters}});
    std::string line = fmt::format("  (ResourceUsage (Usage {} {})", resource, kExclusionCapacity);
    std::map<size_t, std::string> head_filters;
    for (const auto& [pos, val] : combo) head_filters[head_position(s.head, e.pattern.args[pos].text)] = val;
    for (const auto& [var, val] : e.when) head_filters[head_position(s.head, var)] = val;
    bool in_head = true;
    for (const auto& [hp, val] : head_filters) {
      in_head &= hp != 0;
      line += fmt::format(" (Param {} {})", hp, val);
    }
    if (!in_head) {
      report_.approximated(Construct::Negation, e.loc, "an exclusion names a variable the task head lacks: left out");
      return {};
    }
    lines.push_back(line + ")");
  }
  return lines;
}

std::string ChimpWriter::exclusion_resource(const std::string& key, const std::vector<WatchedFluents>& fluents) {
  auto [it, added] = exclusion_resource_.try_emplace(key, fmt::format("{}{}", kExclusionResourcePrefix, exclusion_resource_.size() + 1));
  if (!added) return it->second;
  for (const WatchedFluents& f : fluents) {
    watched_by_predicate_[f.predicate].push_back(watched_.size());
    watched_.push_back({it->second, f.predicate, f.filters});
  }
  add_resource(it->second, kExclusionCapacity);
  for (const WatchedFluents& f : fluents) {
    std::string usage = fmt::format("(FluentResourceUsage (Usage {} 1) (Fluent {})", it->second, f.predicate);
    for (const auto& [pos, val] : f.filters) usage += fmt::format(" (Param {} {})", pos, val);
    fluent_usages_.push_back(usage + ")  # " + key);
  }
  return it->second;
}

std::optional<std::string> ChimpWriter::group_line(const SchemaDraft& s, const std::vector<const Exclusion*>& members) {
  // The compiler groups exclusions whose patterns hold only constants and free variables,
  // with one `when` and one tolerance: one resource for all of them.
  std::map<std::string, WatchedFluents> by_key;  // sorted: the same group, the same resource
  for (const Exclusion* e : members) {
    WatchedFluents w{"", e->pattern.predicate, {}};
    std::string key = e->pattern.predicate;
    for (size_t i = 0; i < e->pattern.args.size(); ++i)
      if (!e->pattern.args[i].variable) {
        w.filters.emplace_back(i + 1, e->pattern.args[i].text);
        key += fmt::format(" {}={}", i + 1, e->pattern.args[i].text);
      }
    by_key.emplace(std::move(key), std::move(w));
  }
  std::vector<std::string> keys;
  std::vector<WatchedFluents> fluents;
  for (auto& [k, w] : by_key) {
    keys.push_back(k);
    fluents.push_back(std::move(w));
  }
  const Exclusion& first = *members.front();
  std::string key = fmt::format("at most {} of: {}", first.tolerated, fmt::join(keys, " | "));
  if (first.copy != 0) key += fmt::format(" (check {})", first.copy);
  const std::string resource = exclusion_resource(key, fluents);
  std::string line = fmt::format("  (ResourceUsage (Usage {} {})", resource,
                                 kExclusionCapacity - static_cast<int64_t>(first.tolerated));
  for (const auto& [var, val] : first.when) {
    size_t hp = head_position(s.head, var);
    if (hp == 0) {
      report_.approximated(Construct::Negation, first.loc, "an exclusion names a variable the task head lacks: left out");
      return std::nullopt;
    }
    line += fmt::format(" (Param {} {})", hp, val);
  }
  return line + ")";
}

std::vector<std::string> ChimpWriter::exclusion_usages(const SchemaDraft& s) {
  // One usage per line: an exclusion the clause states twice (alternatives merged into one
  // schema often repeat one) would otherwise use the capacity twice and never fit.
  std::vector<std::string> usage;
  std::set<std::string> seen;
  std::map<size_t, std::vector<const Exclusion*>> groups;
  for (const Exclusion& e : s.clause.exclusions) {
    if (e.group != 0) {
      groups[e.group].push_back(&e);
      continue;
    }
    for (std::string& l : exclusion_lines(s, e))
      if (seen.insert(l).second) usage.push_back(std::move(l));
  }
  for (const auto& [group, members] : groups)
    if (auto l = group_line(s, members); l && seen.insert(*l).second) usage.push_back(std::move(*l));
  return usage;
}

std::vector<std::string> ChimpWriter::change_usages(const SchemaDraft& s, const std::vector<std::string>& own) const {
  std::vector<const Pattern*> changed;
  for (const Pattern& a : s.adds) changed.push_back(&a);
  for (size_t i : s.deleted) changed.push_back(&s.clause.pre[i]);
  // The watched fluents the task may change, in the order they were created (the output's
  // order); a domain can watch thousands, most of them on predicates the task never touches.
  std::set<size_t> candidates;
  for (const Pattern* c : changed) {
    auto it = watched_by_predicate_.find(c->predicate);
    if (it != watched_by_predicate_.end()) candidates.insert(it->second.begin(), it->second.end());
  }
  if (candidates.empty()) return {};
  // The task's own exclusion already keeps it apart from the fluents; its own changes
  // happen at its ends, where they meet no reader of its condition.
  std::set<std::string, std::less<>> own_resources;
  for (const std::string& l : own) own_resources.emplace(usage_resource(l));
  std::vector<std::string> lines;
  std::set<std::string> seen;
  for (size_t wi : candidates) {
    if (ticker_ != nullptr) ticker_->tick();
    const WatchedFluents& w = watched_[wi];
    if (own_resources.count(w.resource) != 0) continue;
    for (const Pattern* c : changed) {
      if (c->predicate != w.predicate) continue;
      // Which bindings of the task can change a watched fluent: a filter on a head argument
      // where the changed argument is a head variable; a variable the head lacks cannot be
      // filtered, so the usage then covers every binding (stricter, never more permissive).
      std::map<size_t, std::string> head_filters;
      bool may_match = true;
      for (const auto& [pos, val] : w.filters) {
        const Arg& a = c->args[pos - 1];
        auto allowed = term_values(s.clause, a);
        if (allowed && !allowed->count(val)) may_match = false;
        if (!a.variable) continue;
        if (size_t hp = head_position(s.head, a.text)) {
          auto [it, added] = head_filters.try_emplace(hp, val);
          may_match &= added || it->second == val;
        }
      }
      if (!may_match) continue;
      std::string line = fmt::format("  (ResourceUsage (Usage {} 1)", w.resource);
      for (const auto& [hp, val] : head_filters) line += fmt::format(" (Param {} {})", hp, val);
      line += ")";
      if (seen.insert(line).second) lines.push_back(std::move(line));
    }
  }
  return lines;
}

std::string ChimpWriter::schema_text(const SchemaDraft& s, const std::vector<std::string>& usage) {
  SchemaTerms terms(s.clause);
  std::string body;
  note(s.head.predicate, s.head.args.size());
  body += fmt::format("  (Head {})\n", terms.fluent(s.head));
  for (size_t i = 0; i < s.clause.pre.size(); ++i) {
    note(s.clause.pre[i].predicate, s.clause.pre[i].args.size());
    body += fmt::format("  (Pre p{} {})\n", i + 1, terms.fluent(s.clause.pre[i]));
  }
  for (size_t i : s.deleted) body += fmt::format("  (Del p{})\n", i + 1);
  for (size_t i = 0; i < s.adds.size(); ++i) {
    note(s.adds[i].predicate, s.adds[i].args.size());
    body += fmt::format("  (Add e{} {})\n", i + 1, terms.fluent(s.adds[i]));
  }
  for (size_t i = 0; i < s.subtasks.size(); ++i) {
    note(s.subtasks[i].predicate, s.subtasks[i].args.size());
    body += fmt::format("  (Sub s{} {})\n", i + 1, terms.fluent(s.subtasks[i]));
  }
  for (auto [a, b] : s.orderings) {
    body += fmt::format("  (Ordering s{} s{})\n", a + 1, b + 1);
    if (s.before) body += fmt::format("  (Constraint Before(s{},s{}))\n", a + 1, b + 1);
  }
  for (const auto& [x, y] : s.clause.different) body += fmt::format("  (VarDifferent {} {})\n", terms.term(x), terms.term(y));
  // Exclusions are overlaps in time: the task must last, or it would overlap nothing, and
  // its duration must be bounded (CHIMP's resource scheduler takes a task that may last to
  // the horizon as lasting to it, and would see it overlap every later fluent).
  std::vector<std::string> lines = s.lines;
  if (!usage.empty()) {
    bool timed = false;
    for (std::string& l : lines) {
      auto at = l.find("Duration[");
      if (at == std::string::npos) continue;
      auto comma = l.find(',', at), close = l.find(']', at);
      std::string lo = l.substr(at + 9, comma - at - 9);
      l = l.substr(0, comma + 1) + lo + l.substr(close);
      timed = true;
    }
    if (!timed) body += "  (Constraint Duration[1,1](task))\n";
    // For the same reason its latest end must stay below the horizon (CHIMP's default).
    body += fmt::format("  (Constraint Deadline[0,{}](task))\n", kExclusionDeadline);
  }
  if (s.is_operator) {
    // A SHOP2 operator is atomic, so its plan must replay in every order CHIMP leaves open.
    // Its deletions end as it starts and its additions begin as it ends, and every condition
    // it only reads holds until it ends: a reader then ends before any change of what it
    // read starts, and the exported precedences order the two (docs/translation.md, "Order").
    std::set<size_t> deleted(s.deleted.begin(), s.deleted.end());
    for (size_t i : s.deleted) body += fmt::format("  (Constraint Meets(p{},task))\n", i + 1);
    for (size_t i = 0; i < s.adds.size(); ++i) body += fmt::format("  (Constraint Meets(task,e{}))\n", i + 1);
    for (size_t i = 0; i < s.clause.pre.size(); ++i) {
      if (deleted.count(i)) continue;
      // A read condition that may be the very fluent the task deletes keeps CHIMP's default
      // (it holds as the task starts): it cannot both end there and last to the task's end.
      bool may_be_deleted = false, surely_deleted = true;
      for (size_t d : s.deleted) {
        if (!may_unify(s.clause, s.clause.pre[i], s.clause.pre[d])) continue;
        may_be_deleted = true;
        surely_deleted &= same_state(s.clause, s.clause.pre[i], s.clause.pre[d]);
      }
      if (!may_be_deleted) body += fmt::format("  (Constraint DuringOrEqualsOrStartsOrFinishes(task,p{}))\n", i + 1);
      else if (!surely_deleted && std::none_of(start_only_.begin(), start_only_.end(), [&](SourceLoc l) {
                 return l.file == s.loc.file && l.line == s.loc.line && l.column == s.loc.column;
               }))
        start_only_.push_back(s.loc);
    }
    // The same for exclusions: a task that adds or deletes a watched fluent uses the
    // exclusion's resource while it runs, so no excluding task overlaps the change.
    for (const std::string& u : change_usages(s, usage)) body += u + "\n";
  }
  for (const std::string& u : usage) body += u + "\n";
  for (const std::string& l : lines) body += l + "\n";
  body += terms.restrictions();
  return fmt::format("{}({}\n{})\n\n", s.comment, s.is_operator ? ":operator" : ":method", body);
}

std::string ChimpWriter::domain_text(const std::string& name, const std::vector<std::string>& comments) {
  // Exclusion resources first: an operator written earlier may change what a later one watches.
  std::vector<std::vector<std::string>> usages;
  for (const SchemaDraft& s : schemas_) usages.push_back(exclusion_usages(s));
  // Each schema's text apart, joined once below at its final size: a string grown by
  // appending copies itself as it doubles, which overshot a memory limit by megabytes.
  std::vector<std::string> schemas;
  size_t schema_bytes = 0;
  for (size_t i = 0; i < schemas_.size(); ++i) {
    if (ticker_ != nullptr) ticker_->tick();
    schemas.push_back(schema_text(schemas_[i], usages[i]));
    schema_bytes += schemas.back().size();
  }
  if (parallel_ && !start_only_.empty()) {
    std::string where;
    for (size_t i = 0; i < start_only_.size() && i < 3; ++i) where += (i ? ", " : "") + SourceManager::global().describe(start_only_[i]);
    report_.note(fmt::format("{} operator(s) read a condition that may be the fluent they delete, so it holds only as "
                             "they start: with --parallel such a read is not ordered before a concurrent change ({}{})",
                             start_only_.size(), where, start_only_.size() > 3 ? ", ..." : ""));
  }
  std::string out;
  for (const std::string& c : comments) out += "# " + c + "\n";
  out += fmt::format("(HybridHTNDomain {})\n(MaxArgs {})\n\n(PredicateSymbols\n", name, max_args_);
  for (const auto& p : predicates_) out += fmt::format("  {}\n", p);
  out += ")\n\n";
  for (const auto& [r, cap] : resources_) out += fmt::format("(Resource {} {})\n", r, cap);
  for (const auto& u : fluent_usages_) out += u + "\n";
  if (!resources_.empty()) out += "\n";
  for (const auto& v : state_variables_) out += v + "\n";
  if (!state_variables_.empty()) out += "\n";
  out.reserve(out.size() + schema_bytes);
  if (ticker_ != nullptr) ticker_->poll();  // the limits see the text's memory before it is filled
  for (std::string& text : schemas) {
    out += text;
    std::string().swap(text);
  }
  return out;
}

std::string ChimpWriter::problem_text(const std::string& name, const std::vector<GroundFluentText>& fluents,
                                      const std::vector<Pattern>& tasks,
                                      const std::vector<std::pair<size_t, size_t>>& orderings, bool before) const {
  std::string out = fmt::format("# Translated from the SHOP2 problem {} by shopchimp translate.\n(Problem\n\n", name);
  out += "(ArgumentSymbols\n ";
  for (const auto& c : constants_) out += " " + c;
  out += "\n  n)\n\n";
  for (size_t i = 0; i < fluents.size(); ++i) {
    std::string args;
    for (const auto& a : fluents[i].args) args += (args.empty() ? "" : " ") + a;
    out += fmt::format("(Fluent f{} {}({}))\n(Constraint Release[0,0](f{}))\n", i + 1, fluents[i].predicate, args, i + 1);
  }
  out += "\n";
  for (size_t i = 0; i < tasks.size(); ++i) {
    std::string args;
    for (const Arg& a : tasks[i].args) args += (args.empty() ? "" : " ") + a.text;
    out += fmt::format("(Task t{} {}({}))\n", i + 1, tasks[i].predicate, args);
  }
  for (auto [a, b] : orderings) {
    out += fmt::format("(Ordering t{} t{})\n", a + 1, b + 1);
    if (before) out += fmt::format("(Constraint Before(t{},t{}))\n", a + 1, b + 1);
  }
  return out + ")\n";
}

}  // namespace sc::translators
