#include "translators/translation_report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace sc::translators {

const char* TranslationReport::construct_name(Construct c) {
  switch (c) {
    case Construct::ReifiedFluent: return "reified fluents";
    case Construct::Counter: return "step counters";
    case Construct::FreshName: return "fresh names";
    case Construct::StaticFact: return "static facts";
    case Construct::Axiom: return "axiom calls";
    case Construct::Negation: return "negations";
    case Construct::IfThenElse: return "if-then-else branches";
    case Construct::Disjunction: return "disjunctions";
    case Construct::Forall: return "forall";
    case Construct::LispCall: return "Lisp calls";
    case Construct::Effect: return "effects";
    case Construct::TaskList: return "task lists";
    case Construct::kCount: break;
  }
  return "?";
}

void TranslationReport::add(Finding f) {
  // A form translated into several schemas is reported once.
  if (f.outcome != Outcome::Exact &&
      !reported_.emplace(static_cast<int>(f.outcome), f.loc.file, f.loc.line, f.loc.column, f.message).second)
    return;
  findings_.push_back(std::move(f));
}

void TranslationReport::erase(size_t from, size_t to) {
  to = std::min(to, findings_.size());
  if (from >= to) return;
  for (size_t i = from; i < to; ++i) {
    const Finding& f = findings_[i];
    if (f.outcome != Outcome::Exact)
      reported_.erase({static_cast<int>(f.outcome), f.loc.file, f.loc.line, f.loc.column, f.message});
  }
  findings_.erase(findings_.begin() + static_cast<std::ptrdiff_t>(from), findings_.begin() + static_cast<std::ptrdiff_t>(to));
}

bool TranslationReport::exact_since(size_t mark) const {
  for (size_t i = mark; i < findings_.size(); ++i)
    if (findings_[i].outcome != Outcome::Exact) return false;
  return true;
}

void TranslationReport::note(std::string message) {
  if (std::find(notes_.begin(), notes_.end(), message) == notes_.end()) notes_.push_back(std::move(message));
}

bool TranslationReport::exact() const {
  return std::none_of(findings_.begin(), findings_.end(), [](const Finding& f) { return f.outcome != Outcome::Exact; });
}

std::vector<std::string> TranslationReport::warning_lines() const {
  std::vector<std::string> out;
  for (const Finding& f : findings_) {
    if (f.outcome == Outcome::Exact) continue;
    std::string where = SourceManager::global().describe(f.loc);
    out.push_back(fmt::format("{}{}warning: {}: {}", where, where.empty() ? "" : ": ",
                              f.outcome == Outcome::Dropped ? "dropped" : "approximated", f.message));
  }
  return out;
}

std::string TranslationReport::summary(bool parallel) const {
  constexpr size_t n = static_cast<size_t>(Construct::kCount);
  std::array<std::array<size_t, 3>, n> counts{};
  for (const Finding& f : findings_) ++counts[static_cast<size_t>(f.construct)][static_cast<size_t>(f.outcome)];
  std::string out = "translation summary\n";
  for (const std::string& note : notes_) out += fmt::format("  note: {}\n", note);
  out += fmt::format("  {:<24} {:>6} {:>13} {:>8}\n", "construct", "exact", "approximated", "dropped");
  for (size_t c = 0; c < n; ++c) {
    const auto& row = counts[c];
    if (row[0] + row[1] + row[2] == 0) continue;
    out += fmt::format("  {:<24} {:>6} {:>13} {:>8}\n", construct_name(static_cast<Construct>(c)), row[0], row[1],
                       row[2]);
  }
  out += fmt::format("  order: {}\n", parallel ? "--parallel (Ordering only: plans need not be decompositions)"
                                               : "default (Ordering + Before: every plan is a decomposition)");
  out += fmt::format("  translation: {}\n",
                     exact() ? "EXACT (every CHIMP plan is a SHOP2 plan)" : "NOT EXACT (see the warnings above)");
  return out;
}

}  // namespace sc::translators
