// The reader of the execution-model format (plan/execution_model.hpp, docs/execution-model.md).
// Line based: every line is a keyword and its fields; the lines after `operator` belong to
// that rule, the lines between `table` and `end` are rows of that table.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "plan/execution_model.hpp"
#include "plan/operator_name.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

struct Token {
  std::string_view text;
  size_t offset;
};

// The tokens of each non-blank line: whitespace separates, '[', ']' and ',' are tokens of
// their own, '#' starts a comment.
std::vector<std::vector<Token>> tokenize(std::string_view text) {
  std::vector<std::vector<Token>> lines;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = std::min(text.find('\n', start), text.size());
    size_t content_end = std::min(text.find('#', start), end);
    std::vector<Token> tokens;
    size_t i = start;
    while (i < content_end) {
      char c = text[i];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else if (c == '[' || c == ']' || c == ',') {
        tokens.push_back(Token{text.substr(i, 1), i});
        ++i;
      } else {
        size_t s = i;
        while (i < content_end && std::string_view(" \t\r[],").find(text[i]) == std::string_view::npos) ++i;
        tokens.push_back(Token{text.substr(s, i - s), s});
      }
    }
    if (!tokens.empty()) lines.push_back(std::move(tokens));
    start = end + 1;
  }
  return lines;
}

}  // namespace

// Reads one file into an ExecutionModel (a friend of it).
class ModelReader {
 public:
  explicit ModelReader(uint32_t file) : file_(file) {}

  ExecutionModel read() {
    auto lines = tokenize(SourceManager::global().file(file_).text);
    for (size_t n = 0; n < lines.size(); ++n) {
      line_ = &lines[n];
      const std::string_view keyword = word(0);
      if (keyword == "unit") unit();
      else if (keyword == "resource") resource();
      else if (keyword == "bookkeeping" || keyword == "causal") predicates(keyword == "causal" ? model_.causal_ : model_.bookkeeping_);
      else if (keyword == "table") n = table(lines, n);
      else if (keyword == "operator") rule();
      else if (keyword == "duration" || keyword == "uses") rule_line(keyword);
      else if (keyword == "end") fail(0, "'end' without a 'table' before it");
      else fail(0, fmt::format("expected unit, resource, bookkeeping, causal, table, operator, duration or uses, found '{}'", keyword));
    }
    check_rules();
    return std::move(model_);
  }

 private:
  // --- tokens of the current line
  [[nodiscard]] std::string_view word(size_t i) const { return (*line_)[i].text; }
  [[nodiscard]] size_t size() const { return line_->size(); }
  [[nodiscard]] SourceLoc at(size_t i) const { return SourceManager::global().locate(file_, (*line_)[std::min(i, size() - 1)].offset); }
  // Location just after the last token: where a missing field was expected.
  [[nodiscard]] SourceLoc after_line() const {
    const Token& last = line_->back();
    return SourceManager::global().locate(file_, last.offset + last.text.size());
  }
  [[noreturn]] void fail(size_t i, const std::string& message) const { throw Error(message, at(i)); }
  void need(size_t count, std::string_view what) const {
    if (size() < count) throw Error(fmt::format("expected {} after '{}'", what, word(size() - 1)), after_line());
  }
  void no_more(size_t count, std::string_view form) const {
    if (size() > count) fail(count, fmt::format("expected the end of the line after {}, found '{}'", form, word(count)));
  }
  [[nodiscard]] std::string name_at(size_t i, std::string_view what) const {
    std::string_view w = word(i);
    if (w == "[" || w == "]" || w == ",") fail(i, fmt::format("expected {}, found '{}'", what, w));
    return std::string(w);
  }

  // A non-negative integer up to kMaxModelValue.
  [[nodiscard]] int64_t number_at(size_t i, std::string_view what) const {
    std::string_view w = word(i);
    int64_t value = 0;
    auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (ec == std::errc::result_out_of_range || (ec == std::errc{} && ptr == w.data() + w.size() && value > kMaxModelValue))
      fail(i, fmt::format("{} '{}' is too large (at most {})", what, w, kMaxModelValue));
    if (ec != std::errc{} || ptr != w.data() + w.size() || value < 0)
      fail(i, fmt::format("expected {} (a non-negative integer), found '{}'", what, w));
    return value;
  }

  // A duration from token i: "D" or "[MIN, MAX]" (MAX may be INF). Returns the range and
  // sets `next` to the token after it.
  DurationRange range_at(size_t i, size_t& next) const {
    need(i + 1, "a duration (D or [MIN, MAX])");
    DurationRange range;
    if (word(i) != "[") {
      range.min = number_at(i, "a duration");
      range.max = range.min;
      next = i + 1;
      return range;
    }
    need(i + 2, "the minimum duration");
    range.min = number_at(i + 1, "a minimum duration");
    need(i + 3, "','");
    if (word(i + 2) != ",") fail(i + 2, fmt::format("expected ',' between the minimum and the maximum, found '{}'", word(i + 2)));
    need(i + 4, "the maximum duration (or INF)");
    if (word(i + 3) != "INF" && word(i + 3) != "inf") {
      range.max = number_at(i + 3, "a maximum duration (or INF)");
      if (*range.max < range.min)
        fail(i + 3, fmt::format("the maximum {} is below the minimum {}", *range.max, range.min));
    }
    need(i + 5, "']'");
    if (word(i + 4) != "]") fail(i + 4, fmt::format("expected ']' after the maximum, found '{}'", word(i + 4)));
    next = i + 5;
    return range;
  }

  // --- top-level lines
  void unit() {
    if (unit_seen_) fail(0, "the time unit is already given");
    unit_seen_ = true;
    need(2, "the name of the time unit (e.g. ms or s)");
    model_.unit_ = name_at(1, "the name of the time unit");
    if (size() > 2) {
      model_.ms_per_unit_ = number_at(2, "the number of ms per unit");
      if (model_.ms_per_unit_ == 0) fail(2, "expected a positive number of ms per unit, found 0");
    } else if (model_.unit_ == "ms") {
      model_.ms_per_unit_ = 1;
    } else if (model_.unit_ == "s") {
      model_.ms_per_unit_ = 1000;
    } else if (model_.unit_ == "min") {
      model_.ms_per_unit_ = 60000;
    }
    no_more(3, "'unit NAME [MS_PER_UNIT]'");
  }

  void resource() {
    need(2, "a resource name");
    Resource r{name_at(1, "a resource name"), 1, at(1)};
    if (const Resource* old = model_.resource(r.name))
      fail(1, fmt::format("resource '{}' is already declared at {}", r.name, SourceManager::global().describe(old->loc)));
    if (size() > 2) {
      r.capacity = number_at(2, "a capacity");
      if (r.capacity == 0) fail(2, "expected a positive capacity, found 0");
    }
    no_more(3, "'resource NAME [CAPACITY]'");
    model_.resources_.push_back(std::move(r));
  }

  void predicates(std::vector<std::string>& into) {
    need(2, "one or more predicate names");
    for (size_t i = 1; i < size(); ++i) into.push_back(operator_key(name_at(i, "a predicate name")));
  }

  size_t table(const std::vector<std::vector<Token>>& lines, size_t n) {
    need(3, "a table name and its number of keys");
    LookupTable t;
    t.name = name_at(1, "a table name");
    t.loc = at(1);
    if (const LookupTable* old = model_.table(t.name))
      fail(1, fmt::format("table '{}' is already defined at {}", t.name, SourceManager::global().describe(old->loc)));
    t.arity = static_cast<size_t>(number_at(2, "the number of keys"));
    if (t.arity == 0 || t.arity > 16) fail(2, "expected between 1 and 16 keys");
    no_more(3, "'table NAME KEYS'");
    const std::vector<Token>* header = line_;
    for (++n; n < lines.size(); ++n) {
      line_ = &lines[n];
      if (word(0) == "end") {
        no_more(1, "'end'");
        model_.tables_.push_back(std::move(t));
        return n;
      }
      LookupRow row;
      row.loc = at(0);
      for (size_t k = 0; k < t.arity; ++k) {
        need(k + 1, fmt::format("{} keys and a duration", t.arity));
        row.keys.push_back(name_at(k, "a key"));
      }
      size_t next = 0;
      row.range = range_at(t.arity, next);
      no_more(next, "a table row");
      t.rows.push_back(std::move(row));
    }
    line_ = header;
    fail(0, fmt::format("table '{}' has no 'end'", t.name));
  }

  void rule() {
    need(2, "an operator name");
    OperatorRule r;
    r.name = name_at(1, "an operator name");
    r.loc = at(1);
    if (operator_key(r.name).empty()) fail(1, fmt::format("expected an operator name, found '{}'", r.name));
    for (size_t i = 2; i < size(); ++i) {
      std::string arg = name_at(i, "an argument pattern (?variable or constant)");
      r.args.push_back(PatternArg{arg.front() == '?', arg});
    }
    model_.rules_.push_back(std::move(r));
  }

  void rule_line(std::string_view keyword) {
    if (model_.rules_.empty()) fail(0, fmt::format("'{}' outside an operator rule: expected 'operator NAME ARG...' before it", keyword));
    OperatorRule& r = model_.rules_.back();
    if (keyword == "uses") {
      need(2, "one or more resources (NAME or NAME:AMOUNT)");
      for (size_t i = 1; i < size(); ++i) r.uses.push_back(use_at(i));
      return;
    }
    if (r.duration) fail(0, fmt::format("the rule at {} already has a duration", SourceManager::global().describe(r.loc)));
    DurationSpec spec;
    spec.loc = at(0);
    need(2, "a duration (D, [MIN, MAX] or lookup TABLE KEY...)");
    if (word(1) != "lookup") {
      size_t next = 0;
      spec.range = range_at(1, next);
      no_more(next, "the duration");
    } else {
      spec.kind = DurationSpec::Kind::Lookup;
      need(3, "a table name");
      spec.table = name_at(2, "a table name");
      const LookupTable* t = model_.table(spec.table);
      if (t == nullptr) fail(2, fmt::format("no table '{}' is defined before this line", spec.table));
      for (size_t i = 3; i < size(); ++i) spec.keys.push_back(key_at(i, r));
      if (spec.keys.size() != t->arity)
        fail(size() > 3 ? 3 : 2, fmt::format("table '{}' has {} keys, the lookup gives {}", spec.table, t->arity, spec.keys.size()));
    }
    r.duration = std::move(spec);
  }

  [[nodiscard]] ResourceUse use_at(size_t i) const {
    std::string_view w = word(i);
    size_t colon = w.find(':');
    ResourceUse use{std::string(w.substr(0, colon)), 1};
    const Resource* res = model_.resource(use.resource);
    if (res == nullptr) fail(i, fmt::format("resource '{}' is not declared (expected 'resource {} [CAPACITY]' before)", use.resource, use.resource));
    if (colon != std::string_view::npos) {
      std::string_view amount = w.substr(colon + 1);
      auto [ptr, ec] = std::from_chars(amount.data(), amount.data() + amount.size(), use.amount);
      if (ec != std::errc{} || ptr != amount.data() + amount.size() || use.amount <= 0)
        throw Error(fmt::format("expected a positive amount after ':', found '{}'", amount),
                    SourceManager::global().locate(file_, (*line_)[i].offset + colon + 1));
    }
    if (use.amount > res->capacity)
      fail(i, fmt::format("amount {} of '{}' exceeds its capacity {}", use.amount, use.resource, res->capacity));
    return use;
  }

  [[nodiscard]] LookupKey key_at(size_t i, const OperatorRule& r) const {
    std::string_view w = word(i);
    LookupKey key;
    bool previous = w.size() > 1 && w.front() == '^';
    std::string_view rest = previous ? w.substr(1) : w;
    if (rest.size() > 1 && rest.front() == '$') {
      std::string_view digits = rest.substr(1);
      auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), key.argument);
      if (ec != std::errc{} || ptr != digits.data() + digits.size() || key.argument == 0 || key.argument > r.args.size())
        fail(i, fmt::format("expected $N with N between 1 and the rule's {} argument(s), found '{}'", r.args.size(), w));
      key.kind = previous ? LookupKey::Kind::PreviousArgument : LookupKey::Kind::Argument;
    } else if (previous) {
      fail(i, fmt::format("expected ^$N (argument N of the previous lookup), found '{}'", w));
    } else {
      key.constant = name_at(i, "a lookup key ($N, ^$N or a constant)");
    }
    return key;
  }

  // Two rules of one operator whose patterns can match the same action must not both give
  // a duration, and one operator's rules must agree on its arity.
  void check_rules() const {
    const auto& rules = model_.rules_;
    for (size_t a = 0; a < rules.size(); ++a) {
      for (size_t b = 0; b < a; ++b) {
        if (operator_key(rules[a].name) != operator_key(rules[b].name)) continue;
        if (rules[a].args.size() != rules[b].args.size())
          throw Error(fmt::format("{} has {} argument(s) here but {} at {}", rules[a].name, rules[a].args.size(),
                                  rules[b].args.size(), SourceManager::global().describe(rules[b].loc)),
                      rules[a].loc);
        if (!rules[a].duration || !rules[b].duration || !overlap(rules[a], rules[b])) continue;
        throw Error(fmt::format("this rule and the one at {} can match the same action and both give a duration",
                                SourceManager::global().describe(rules[b].loc)),
                    rules[a].duration->loc);
      }
    }
  }
  static bool overlap(const OperatorRule& a, const OperatorRule& b) {
    for (size_t i = 0; i < a.args.size(); ++i)
      if (!a.args[i].variable && !b.args[i].variable && !same_symbol(a.args[i].text, b.args[i].text)) return false;
    return true;
  }

  uint32_t file_;
  const std::vector<Token>* line_ = nullptr;
  bool unit_seen_ = false;
  ExecutionModel model_;
};

ExecutionModel ExecutionModel::parse(uint32_t file) { return ModelReader(file).read(); }

ExecutionModel ExecutionModel::load(const std::string& path) { return parse(SourceManager::global().load(path)); }

}  // namespace sc::plan
