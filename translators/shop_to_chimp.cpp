#include "translators/shop_to_chimp.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "lisp/printer.hpp"
#include "support/diagnostic.hpp"
#include "translators/atom_arguments.hpp"
#include "translators/chimp_writer.hpp"
#include "translators/condition_compiler.hpp"
#include "translators/domain_analysis.hpp"
#include "translators/immediate_tasks.hpp"
#include "translators/pddl_actions.hpp"
#include "translators/plan_mapping.hpp"
#include "translators/resource_lines.hpp"
#include "translators/shop_forms.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

std::set<std::string> head_variables(Value head) {
  std::set<std::string> out;
  for (Value a : ListRange(lisp::cdr(head)))
    if (is_variable(a)) out.insert(term_text(a));
  return out;
}

void collect_task_variables(Value form, std::vector<std::string>& out) {
  if (is_variable(form)) out.push_back(term_text(form));
  else if (form.is_cons())
    for (Value x : ListRange(form)) collect_task_variables(x, out);
}

std::string describe(SourceLoc loc) { return SourceManager::global().describe(loc); }

// A forall effect: (forall (vars) condition effects).
struct ForallEffect {
  Value condition;
  std::vector<Value> atoms;
  SourceLoc loc;
  bool quantified = true;  // false for (forall () cond effects), PDDL's (when cond effects)
  std::vector<std::string> variables;  // the quantified variables (symbol names, renamed apart)
};

// (forall (?v ...) cond effects) with its variables renamed apart from the operator's
// (SHOP binds them anew), deterministically: ?V becomes ?V_ALL.
Value rename_forall(Value item) {
  std::map<std::string, std::string> names;
  for (Value v : ListRange(lisp::car(lisp::cdr(item))))
    if (is_variable(v)) names[term_text(v)] = lisp::symbol_name(v) + "_ALL";
  std::function<Value(Value)> walk = [&](Value f) -> Value {
    if (is_variable(f)) {
      auto it = names.find(term_text(f));
      return it == names.end() ? f : lisp::sym(it->second);
    }
    if (!f.is_cons()) return f;
    std::vector<Value> items;
    for (Value x : ListRange(f)) items.push_back(walk(x));
    return lisp::list_from(items);
  };
  return walk(item);
}

// The atoms of an effect list, and its forall effects paired by (variables, condition):
// (delete part, add part).
// Fluents that stand for SHOP2 protections of another fluent: PROTECTED_<fluent>(args).
constexpr std::string_view kProtectedPrefix = "PROTECTED_";

// (:protection a) in an effect list: the atom and where it is written.
struct ProtectionItem {
  Value atom;
  SourceLoc loc;
};

void read_effects(Value list, bool add, std::vector<Value>& atoms,
                  std::map<std::string, std::pair<ForallEffect, ForallEffect>>& foralls,
                  std::vector<ProtectionItem>& protections) {
  if (!list.is_cons()) return;
  ListRange range(list);
  for (auto it = range.begin(); it != range.end(); ++it) {
    Value item = *it;
    if (head_is(item, "FORALL") && lisp::length(item) == 4) {
      item = rename_forall(item);
      Value vars = lisp::car(lisp::cdr(item));
      Value cond = lisp::car(lisp::cdr(lisp::cdr(item)));
      std::string key = lisp::print(vars) + " " + lisp::print(cond);
      auto& group = foralls[key];
      ForallEffect& f = add ? group.second : group.first;
      f.condition = cond;
      f.loc = lisp::loc_of(it.cell());
      f.quantified = !vars.is_nil();
      f.variables.clear();
      collect_variables(vars, f.variables);
      for (Value a : ListRange(lisp::car(lisp::cdr(lisp::cdr(lisp::cdr(item)))))) f.atoms.push_back(a);
      ForallEffect& other = add ? group.first : group.second;
      other.condition = cond;
      other.quantified = f.quantified;
      other.variables = f.variables;
    } else if (item.is_cons() && lisp::car(item).is_symbol() && !lisp::symbol_info(lisp::car(item)).keyword) {
      atoms.push_back(item);
    } else if (head_is(item, ":PROTECTION") && lisp::length(item) == 2) {
      protections.push_back({lisp::car(lisp::cdr(item)), lisp::loc_of(it.cell())});
    }
  }
}

// A forall effect is split per solution of its static generators up to this many
// instances; beyond, it stays one forall (and is reported as such).
constexpr size_t kMaxForallInstances = 16;

// A forall that several bindings may satisfy at once gets one alternative per number of
// matches up to this many (apply_to_several).
constexpr size_t kMaxForallMatches = 3;

// An operator's alternatives split by deletes its precondition does not read
// (split_unread_deletes) up to this many; beyond, such deletes are read (stricter).
constexpr size_t kMaxDeleteSplits = 64;

// One CHIMP operator of a SHOP operator: a precondition alternative with its effects.
struct Variant {
  Clause clause;
  std::vector<Value> deletes, adds;
};

class Translator {
 public:
  Translator(const shop::Domain& domain, const shop::Problem& problem, const TranslationOptions& options,
             TranslationReport& report)
      : domain_(domain),
        problem_(problem),
        options_(options),
        report_(report),
        guard_(options.limits),
        analysis_(domain, problem, report),
        argument_values_(domain, problem, analysis_, [this] { guard_.poll(); }),
        lisp_tests_(domain, problem),
        compiler_(analysis_, report),
        writer_(
            [this](const std::string& f, size_t p, size_t arity) {
              // A protection fluent takes the values of the fluent it protects.
              return fluent_values(f.starts_with(kProtectedPrefix) ? f.substr(kProtectedPrefix.size()) : f, p, arity);
            },
            report) {
    writer_.set_parallel(options_.parallel);
    ticker_.set_hook([this] { guard_.poll(); });
    compiler_.set_ticker(&ticker_);
    compiler_.set_argument_values(&argument_values_, [this] { return new_object_pool(); });
    compiler_.set_lisp_tests(&lisp_tests_);
    writer_.set_ticker(&ticker_);
  }

  [[nodiscard]] const std::vector<std::string>& timing_notes() const { return timing_notes_; }

  void run(ChimpTranslation& result) {
    if (!analysis_.kinds().empty())
      report_.note(fmt::format("{} reified record kind(s) become fluents; record names only join atoms and are dropped",
                               analysis_.kinds().size()));
    for (const auto& sv : analysis_.state_variables())
      writer_.add_state_variable(analysis_.kinds()[sv.kind].name, sv.position, sv.values);
    for (const shop::Operator& op : domain_.operators) {
      guard_.poll();
      translate_operator(op);
    }
    exclude_protected_deletes();
    for (const shop::Method& m : domain_.methods) {
      guard_.poll();
      translate_method(m);
    }
    guard_.poll();
    finish_operator_heads();
    guard_.poll();
    collect_constants();
    guard_.poll();
    std::vector<GroundFluentText> fluents;
    for (const InitialRecord& r : analysis_.initial_records()) {
      fluents.push_back({analysis_.kinds()[r.kind].name, r.args});
      writer_.declare(fluents.back().predicate, r.args.size());
    }
    for (const GroundAtom& g : analysis_.plain_facts()) {
      fluents.push_back({g.predicate, g.args});
      writer_.declare(g.predicate, g.args.size());
    }
    for (const std::string& c : pool_) {
      fluents.push_back({std::string(kUnusedObjectFluent), {c}});
      writer_.declare(fluents.back().predicate, 1);
    }
    FlatTasks tasks = flatten(read_task_list(problem_.tasks, problem_.loc));
    std::vector<Pattern> goal;
    for (Value t : tasks.tasks) {
      Pattern p{predicate_text(t), {}, false, problem_.loc};
      for (Value a : ListRange(lisp::cdr(t))) {
        if (is_variable(a))
          throw Error(fmt::format("problem task {} has a variable argument", lisp::print(t)), problem_.loc);
        p.args.push_back({false, term_text(a)});
      }
      extend_call(p);
      goal.push_back(std::move(p));
    }
    for (auto& [op, drafts] : operator_drafts_)
      for (SchemaDraft& d : drafts) {
        ticker_.tick();
        writer_.add(std::move(d));
      }
    for (SchemaDraft& d : method_drafts_) {
      ticker_.tick();
      writer_.add(std::move(d));
    }
    std::string name = chimp_name(lisp::symbol_name(Value::symbol(domain_.name)));
    std::vector<std::string> comments{
        fmt::format("Translated from the SHOP2 domain {} by shopchimp translate ({}).", name,
                    options_.parallel ? "--parallel" : "default order"),
        fmt::format("Translation: {}.", report_.exact() ? "exact" : "not exact, see the summary")};
    result.domain_text = writer_.domain_text(name, comments);
    result.problem_text = writer_.problem_text(lisp::symbol_name(Value::symbol(problem_.name)), fluents, goal,
                                               tasks.precedences, !options_.parallel);
  }

 private:
  // ------------------------------------------------------------------ operators

  void translate_operator(const shop::Operator& op) {
    std::string name = predicate_text(op.head);
    arity_[name] = lisp::length(op.head) - 1;
    operator_order_.push_back(name);
    auto& drafts = operator_drafts_[name];
    std::set<std::string> bound = head_variables(op.head);
    compiler_.set_head(op.head);
    std::vector<Value> deletes, adds;
    std::map<std::string, std::pair<ForallEffect, ForallEffect>> foralls;  // (delete, add) per condition
    std::vector<ProtectionItem> protect, revoke;
    read_effects(op.delete_list, false, deletes, foralls, revoke);
    read_effects(op.add_list, true, adds, foralls, protect);

    std::vector<std::string> effect_vars;
    collect_variables(op.delete_list, effect_vars);
    collect_variables(op.add_list, effect_vars);
    std::set<std::string> read_by_effects;
    for (const std::string& v : effect_vars) read_by_effects.insert(term_text(lisp::sym(v)));
    compiler_.set_outside_variables(std::move(read_by_effects));
    std::vector<Clause> clauses = compiler_.compile(op.precondition, op.loc, bound);
    // Each forall over fluents doubles the variants: it applies or it does not.
    std::vector<Variant> variants;
    for (Clause& c : clauses) variants.push_back({std::move(c), deletes, adds});
    std::vector<std::pair<ForallEffect, ForallEffect>> instances;
    for (const auto& [key, group] : foralls)
      for (auto& instance : generator_instances(group.first, group.second, bound)) instances.push_back(std::move(instance));
    for (const auto& [del, add] : instances) {
      SourceLoc loc = del.loc.known() ? del.loc : add.loc;
      if (expand_static_forall(del, add, bound, loc, variants)) continue;
      std::vector<Variant> next;
      for (const Variant& v : variants) {
        std::set<std::string> known = bound_by(v.clause, bound);
        std::vector<Clause> whens = compiler_.compile(del.condition, loc, known);
        std::optional<size_t> most = del.quantified ? most_matches(whens, del, known) : 1;
        if (most && *most <= 1) {
          for (const Clause& when : whens) {
            Variant applies = v;
            applies.clause.merge(when);
            applies.deletes.insert(applies.deletes.end(), del.atoms.begin(), del.atoms.end());
            applies.adds.insert(applies.adds.end(), add.atoms.begin(), add.atoms.end());
            next.push_back(std::move(applies));
          }
        } else {
          for (Variant& a : apply_to_several(v, del, add, known, loc, most)) next.push_back(std::move(a));
        }
        // "No fluent satisfies the condition".
        std::vector<Clause> skips = compiler_.compile_negation(del.condition, loc, known, v.clause);
        report_.exact(Construct::Forall, loc);
        for (const Clause& unless : skips) {
          Variant skip = v;
          skip.clause.merge(unless);
          next.push_back(std::move(skip));
        }
      }
      variants = std::move(next);
    }
    std::set<std::string> fresh_shop = analysis_.name_variables(op.precondition);
    std::set<std::string> fixed_shop;
    for (Value a : ListRange(lisp::cdr(op.head)))
      if (is_variable(a)) fixed_shop.insert(lisp::symbol_name(a));
    variants = split_unread_deletes(std::move(variants), op, bound, fixed_shop, fresh_shop);
    bool counted = false;
    for (Variant& v : variants) {
      if (never_met(v.clause)) continue;
      SchemaDraft d;
      d.is_operator = true;
      d.loc = op.loc;
      d.comment = fmt::format("# {} at {}\n", lisp::print(op.head), describe(op.loc));
      d.head = head_pattern(op.head, v.clause);
      d.clause = std::move(v.clause);
      auto del = analysis_.split_effects(v.deletes, fixed_shop, fresh_shop);
      auto add = analysis_.split_effects(v.adds, fixed_shop, fresh_shop);
      if (!counted && (!del.counters.empty() || !add.counters.empty())) {
        report_.note("step counters (CNT and its increment) are dropped: CHIMP fluents need no step numbers");
        report_.exact(Construct::Counter, op.loc);
      }
      if (!counted && !fresh_shop.empty()) {
        report_.note("fresh individual names (intern/format) are dropped: a CHIMP fluent has identity of its own");
        report_.exact(Construct::FreshName, op.loc);
      }
      counted = true;
      for (const auto& r : del.records) delete_record(d, r, op.loc);
      for (Value atom : del.plain) delete_plain(d, atom, op.loc);
      for (const auto& r : add.records) add_record(d, r, op.loc);
      for (Value atom : add.plain) d.adds.push_back(pattern_of(atom, d.clause));
      if (options_.model != nullptr) {
        ModelLines timing = model_lines(*options_.model, lisp::print(lisp::car(op.head), lisp::PrintStyle::Princ),
                                        arity_[name], [&](const std::string& r, int64_t c) { writer_.add_resource(r, c); });
        d.lines.insert(d.lines.end(), timing.lines.begin(), timing.lines.end());
        for (auto& a : timing.approximations) {
          if (std::find(timing_notes_.begin(), timing_notes_.end(), a) == timing_notes_.end()) timing_notes_.push_back(a);
          report_.note(std::move(a));
        }
      }
      for (SchemaDraft& x : with_protections(std::move(d), protect, revoke)) {
        extend_head_by_exclusions(x);
        drafts.push_back(std::move(x));
      }
    }
    if (variants.empty())
      report_.exact(Construct::Effect, op.loc);  // the precondition can never hold
  }

  // Variables the exclusions compare that are not arguments extend the head.
  static void extend_head_by_exclusions(SchemaDraft& d) {
    for (const Exclusion& e : d.clause.exclusions) {
      for (const Arg& a : e.pattern.args)
        if (a.variable && !e.free.count(a.text)) extend_head(d.head, a.text);
      for (const auto& [var, value] : e.when) extend_head(d.head, var);
    }
  }

  // SHOP2 protections (docs/translation.md, "Protections"): (:protection a) added starts a
  // protection, a PROTECTED_ fluent over the fluent that holds a; (:protection a) deleted
  // revokes one if there is one, so the operator splits into "it closes one" and "none
  // holds". The operators that delete a protected fluent get their exclusion afterwards.
  std::vector<SchemaDraft> with_protections(SchemaDraft d, const std::vector<ProtectionItem>& protect,
                                            const std::vector<ProtectionItem>& revoke) {
    for (const ProtectionItem& p : protect)
      if (auto f = protected_fluent(d.clause, p)) {
        require_protected_atom(d, *f);
        d.adds.push_back(std::move(*f));
      }
    std::vector<SchemaDraft> out{std::move(d)};
    for (const ProtectionItem& p : revoke) {
      std::vector<SchemaDraft> next;
      for (SchemaDraft& x : out) {
        auto f = protected_fluent(x.clause, p);
        if (!f) {
          next.push_back(std::move(x));
          continue;
        }
        SchemaDraft none = x;
        none.clause.exclusions.push_back({*f, {}, {}, p.loc});
        x.deleted.push_back(x.clause.pre.size());
        x.clause.pre.push_back(std::move(*f));
        next.push_back(std::move(x));
        next.push_back(std::move(none));
      }
      out = std::move(next);
    }
    return out;
  }

  // SHOP2 stops with an error when it adds a protection of an atom that is false after the
  // operator's effects (docs/shop3-semantics.md §4.2): a plain atom the operator neither
  // adds nor reads (logistic's !add-protection) is read, so that no CHIMP plan runs into it.
  static void require_protected_atom(SchemaDraft& d, const Pattern& protection) {
    Pattern atom = protection;
    atom.predicate = protection.predicate.substr(kProtectedPrefix.size());
    auto same = [&](const Pattern& q) { return q.predicate == atom.predicate && q.args == atom.args; };
    if (std::any_of(d.adds.begin(), d.adds.end(), same) || std::any_of(d.clause.pre.begin(), d.clause.pre.end(), same))
      return;
    d.clause.pre.push_back(std::move(atom));
  }

  // The PROTECTED_ fluent of a protected atom: over the record that holds a record property,
  // over the atom itself when it is a plain fluent; nullopt when nothing can change it.
  std::optional<Pattern> protected_fluent(const Clause& clause, const ProtectionItem& p) {
    if (!p.atom.is_cons() || !lisp::car(p.atom).is_symbol()) {  // (:protection ?g): any atom, known only when run
      report_.dropped(Construct::Effect, p.loc,
                      fmt::format("protection of {}, an atom chosen at run time, is left out (more permissive)",
                                  lisp::print(p.atom)));
      return std::nullopt;
    }
    const std::string predicate = predicate_text(p.atom);
    const size_t arity = lisp::length(p.atom) - 1;
    size_t position = 0;
    for (Value a : ListRange(lisp::cdr(p.atom))) {
      ++position;
      if (!is_variable(a) || !analysis_.is_record_slot(Slot{predicate, position, arity})) continue;
      auto record = clause.individual_pre.find(clause.resolve(term_text(a)).text);
      if (record == clause.individual_pre.end()) continue;
      const Pattern& held = clause.pre[record->second];
      report_.exact(Construct::Effect, p.loc);
      return Pattern{std::string(kProtectedPrefix) + held.predicate, held.args, false, p.loc};
    }
    bool property = false;
    for (size_t k = 1; k <= arity; ++k) property |= analysis_.is_record_slot(Slot{predicate, k, arity});
    if (property) {
      report_.approximated(Construct::Effect, p.loc,
                           fmt::format("protection of {}: the record it belongs to is not read by the precondition, "
                                       "so the protection is left out (more permissive)",
                                       lisp::print(p.atom)));
      return std::nullopt;
    }
    report_.exact(Construct::Effect, p.loc);
    if (!analysis_.may_change(p.atom)) return std::nullopt;  // no operator can violate it
    Pattern f = pattern_of(p.atom, clause);
    f.predicate = std::string(kProtectedPrefix) + f.predicate;
    f.loc = p.loc;
    return f;
  }

  // An operator that deletes a protected fluent may not run while a protection of it holds.
  void exclude_protected_deletes() {
    std::set<std::string> protected_fluents;
    for (auto& [name, drafts] : operator_drafts_)
      for (const SchemaDraft& d : drafts)
        for (const Pattern& a : d.adds)
          if (a.predicate.starts_with(kProtectedPrefix)) protected_fluents.insert(a.predicate.substr(kProtectedPrefix.size()));
    for (auto& [name, drafts] : operator_drafts_)
      for (SchemaDraft& d : drafts) {
        for (size_t i : d.deleted) {
          const Pattern& q = d.clause.pre[i];
          if (!protected_fluents.count(q.predicate)) continue;
          d.clause.exclusions.push_back({Pattern{std::string(kProtectedPrefix) + q.predicate, q.args, false, d.loc}, {}, {}, d.loc});
        }
        extend_head_by_exclusions(d);
      }
  }
  // The variables a precondition alternative binds, besides `bound`: its records, the
  // arguments of the fluents and facts it reads, those its static facts restrict to values.
  // A forall's condition reads them as known, not as variables of its own.
  static std::set<std::string> bound_by(const Clause& c, const std::set<std::string>& bound) {
    std::set<std::string> known = bound;
    for (const auto& [var, i] : c.individual_pre) known.insert(var);
    for (const Pattern& p : c.pre)
      for (const Arg& a : p.args)
        if (a.variable) known.insert(a.text);
    for (const auto& [var, values] : c.values) known.insert(var);
    for (const auto& [var, term] : c.binding) known.insert(var);
    return known;
  }

  // How many bindings of a forall's variables can satisfy its condition at once, when that
  // is known: each alternative reads one fluent, every variable of the forall it mentions is
  // an argument of that fluent (static facts only filter), and the fluent's other arguments
  // are fixed by the schema. At most one when the fluent is a state variable keyed by a
  // fixed argument; else at most the product of the free arguments' values.
  std::optional<size_t> most_matches(const std::vector<Clause>& whens, const ForallEffect& del,
                                     const std::set<std::string>& known) {
    size_t most = 0;
    for (const Clause& when : whens) {
      std::set<std::string> quantified;
      for (const std::string& name : del.variables) {
        Arg a = when.resolve(term_text(lisp::sym(name)));
        if (a.variable && !when.individual_pre.count(a.text)) quantified.insert(a.text);
      }
      const Pattern* fluent = nullptr;
      for (const Pattern& p : when.pre) {
        if (p.is_static) continue;
        if (fluent != nullptr) return std::nullopt;
        fluent = &p;
      }
      if (fluent == nullptr) return std::nullopt;
      std::set<std::string> in_fluent;
      for (const Arg& a : fluent->args)
        if (a.variable) in_fluent.insert(a.text);
      for (const Pattern& p : when.pre)
        for (const Arg& a : p.args)
          if (a.variable && quantified.count(a.text) && !in_fluent.count(a.text)) return std::nullopt;
      bool keyed = false;
      for (size_t k = 0; k < analysis_.kinds().size() && !keyed; ++k) {
        if (analysis_.kinds()[k].name != fluent->predicate) continue;
        for (const auto& sv : analysis_.state_variables())
          if (sv.kind == k && sv.position <= fluent->args.size()) {
            const Arg& key = fluent->args[sv.position - 1];
            keyed |= !key.variable || !quantified.count(key.text);
          }
      }
      if (keyed) {
        most = std::max<size_t>(most, 1);
        continue;
      }
      if (auto initial = initial_matches(*fluent, known)) {
        most = std::max(most, *initial);
        continue;
      }
      size_t product = 1;
      std::set<std::string> counted;
      for (size_t i = 0; i < fluent->args.size(); ++i) {
        const Arg& a = fluent->args[i];
        if (!a.variable || !quantified.count(a.text) || !counted.insert(a.text).second) continue;
        auto values = fluent_values(fluent->predicate, i + 1, fluent->args.size());
        if (!values) return std::nullopt;
        product = std::min<size_t>(product * values->size(), kMaxForallMatches + 1);
      }
      most = std::max(most, product);
    }
    return most;
  }

  // For a record kind no operator creates, the fluents that can hold are initial records:
  // at most as many match the pattern at once as initial records agree with its constants
  // and, for each value of the variables the schema binds (`known`), with that value (the
  // largest such group); any other variable matches anything. nullopt for other fluents.
  std::optional<size_t> initial_matches(const Pattern& fluent, const std::set<std::string>& known) const {
    std::optional<size_t> kind;
    for (size_t k = 0; k < analysis_.kinds().size(); ++k)
      if (analysis_.kinds()[k].name == fluent.predicate) kind = k;
    if (!kind || analysis_.is_created(*kind)) return std::nullopt;
    std::map<std::vector<std::string>, size_t> groups;  // the schema's values -> matching records
    size_t most = 0;
    for (const InitialRecord& r : analysis_.initial_records()) {
      if (r.kind != *kind || r.args.size() != fluent.args.size()) continue;
      std::vector<std::string> key;
      bool matches = true;
      for (size_t i = 0; i < r.args.size() && matches; ++i) {
        const Arg& a = fluent.args[i];
        if (!a.variable) matches = a.text == r.args[i];
        else if (known.count(a.text)) key.push_back(r.args[i]);
      }
      if (matches) most = std::max(most, ++groups[key]);
    }
    return most;
  }

  // A forall whose condition several bindings may satisfy at once: SHOP changes the fluents
  // of all of them. One alternative per count k of matches (1 .. the most that can match,
  // up to kMaxForallMatches): k copies of the condition, renamed apart, read and changed,
  // and no further binding satisfies the condition while the operator runs (the fluents
  // it deletes end where it starts). Exact when the count is known and within the cap;
  // beyond it, more matches than the cap make the operator inapplicable (stricter).
  std::vector<Variant> apply_to_several(const Variant& v, const ForallEffect& del, const ForallEffect& add,
                                        const std::set<std::string>& known, SourceLoc loc,
                                        std::optional<size_t> most) {
    size_t cap = std::min<size_t>(most.value_or(kMaxForallMatches), kMaxForallMatches);
    if (most && *most <= kMaxForallMatches)
      report_.exact(Construct::Forall, loc);
    else
      report_.approximated(Construct::Forall, loc,
                           fmt::format("forall over fluents: at most {} bindings of its condition are changed at "
                                       "once; with more the operator does not apply (stricter than SHOP's)",
                                       cap));
    std::vector<Variant> out;
    std::vector<Variant> partial{v};
    for (size_t k = 1; k <= cap && !partial.empty(); ++k) {
      std::map<std::string, Value> names;
      for (const std::string& name : del.variables)
        names[name] = k == 1 ? lisp::sym(name) : lisp::sym(fmt::format("{}_OTHER{}", name, k));
      Value condition = rename_variables(del.condition, names);
      std::vector<Variant> grown;
      for (const Variant& p : partial)
        for (const Clause& when : compiler_.compile(condition, loc, known)) {
          Variant g = p;
          g.clause.merge(when);
          for (Value a : del.atoms) g.deletes.push_back(rename_variables(a, names));
          for (Value a : add.atoms) {
            Value renamed = rename_variables(a, names);
            if (std::none_of(g.adds.begin(), g.adds.end(), [&](Value x) { return lisp::equal(x, renamed); }))
              g.adds.push_back(renamed);
          }
          grown.push_back(std::move(g));
          if (grown.size() > kMaxForallInstances) break;
        }
      for (const Variant& g : grown)
        for (const Clause& none : compiler_.compile_negation(del.condition, loc, known, g.clause)) {
          Variant done = g;
          done.clause.merge(none);
          out.push_back(std::move(done));
        }
      partial = std::move(grown);
    }
    return out;
  }


  // A forall whose condition joins static facts over some of its variables with fluents
  // (for every arm, the arm's posture record) is one forall per solution of the static
  // facts, over the remaining variables renamed apart (SHOP binds them per solution): each
  // instance then applies or not on its own, where the unsplit forall could only change
  // one matching fluent.
  std::vector<std::pair<ForallEffect, ForallEffect>> generator_instances(const ForallEffect& del,
                                                                         const ForallEffect& add,
                                                                         const std::set<std::string>& bound) {
    std::vector<std::pair<ForallEffect, ForallEffect>> unsplit{{del, add}};
    Value cond = del.condition;
    if (!cond.is_cons() || !lisp::car(cond).is_cons()) return unsplit;
    // The forall's own variables (CHIMP spelling); the operator's stay as they are.
    std::set<std::string> own;
    for (const std::string& name : del.variables) own.insert(term_text(lisp::sym(name)));
    // A generator reads only the forall's own variables: a static fact that also reads an
    // operator variable, (Fast ?arm ?fast), is a test of each instance, not a generator.
    auto own_only = [&](Value g) {
      std::vector<std::string> vars;
      collect_variables(g, vars);
      return std::all_of(vars.begin(), vars.end(), [&](const std::string& n) { return own.count(term_text(lisp::sym(n))) != 0; });
    };
    std::vector<Value> generators, rest;
    for (Value g : ListRange(cond)) {
      bool generator = g.is_cons() && lisp::car(g).is_symbol() && analysis_.axioms_named(predicate_text(g)).empty() &&
                       !analysis_.may_change(g) && !analysis_.facts_matching(g).empty() && own_only(g);
      (generator ? generators : rest).push_back(g);
    }
    if (generators.empty() || rest.empty()) return unsplit;
    // The generators' joint solutions over the initial facts (they never change), over the
    // variables the forall binds; the bound ones vary per task and stay variables.
    std::vector<Pattern> patterns;
    for (Value g : generators) {
      Pattern p{predicate_text(g), {}, true, del.loc};
      for (Value x : ListRange(lisp::cdr(g))) p.args.push_back({is_variable(x), term_text(x)});
      patterns.push_back(std::move(p));
    }
    auto joined = compiler_.solve_statics(patterns, {});
    if (!joined) return unsplit;
    ConditionCompiler::Solutions solutions;
    for (auto& sol : *joined) {
      std::erase_if(sol, [&](const auto& entry) { return bound.count(entry.first) != 0; });
      if (std::find(solutions.begin(), solutions.end(), sol) == solutions.end()) solutions.push_back(std::move(sol));
      if (solutions.size() > kMaxForallInstances) return unsplit;
    }
    if (solutions.empty()) return unsplit;
    std::vector<std::string> variables;
    collect_variables(cond, variables);
    for (Value a : del.atoms) collect_variables(a, variables);
    for (Value a : add.atoms) collect_variables(a, variables);
    std::vector<std::pair<ForallEffect, ForallEffect>> out;
    for (size_t k = 0; k < solutions.size(); ++k) {
      std::map<std::string, std::string> rename = solutions[k];
      for (const std::string& name : variables) {
        std::string v = term_text(lisp::sym(name));  // the spelling `bound` and `substitute` use
        if (own.count(v) && !rename.count(v)) rename[v] = fmt::format("{}_{}", v, k + 1);
      }
      auto instance = [&](const ForallEffect& f) {
        ForallEffect g{substitute(lisp::list_from(rest), rename), {}, f.loc, f.quantified, {}};
        for (Value a : f.atoms) g.atoms.push_back(substitute(a, rename));
        for (const std::string& name : f.variables) {
          Value renamed = substitute(lisp::sym(name), rename);
          if (is_variable(renamed)) g.variables.push_back(lisp::symbol_name(renamed));
        }
        return g;
      };
      out.emplace_back(instance(del), instance(add));
    }
    return out;
  }

  // An alternative that excludes a state variable's fluent for a key that holds one at
  // every moment, whatever its value, can never apply: it is left out (exactly).
  [[nodiscard]] bool never_met(const Clause& c) const {
    // A variable restricted to no value (the restrictions of two alternatives intersected).
    for (const auto& [v, allowed] : c.values)
      if (allowed.empty()) return true;
    for (const Exclusion& e : c.exclusions) {
      if (!e.when.empty() || e.tolerated != 0) continue;
      for (const auto& sv : analysis_.state_variables()) {
        if (analysis_.kinds()[sv.kind].name != e.pattern.predicate || sv.position > e.pattern.args.size()) continue;
        const Arg& key = e.pattern.args[sv.position - 1];
        if (key.variable || !sv.always_present.count(key.text)) continue;
        bool values_free = true;
        for (size_t q = 0; q < e.pattern.args.size(); ++q)
          if (q + 1 != sv.position) values_free &= e.pattern.args[q].variable && e.free.count(e.pattern.args[q].text) != 0;
        if (values_free) return true;
      }
    }
    return false;
  }

  // A forall whose condition only reads static facts over its own variables is expanded:
  // its effects for every solution join every variant.
  bool expand_static_forall(const ForallEffect& del, const ForallEffect& add, const std::set<std::string>& bound,
                            SourceLoc loc, std::vector<Variant>& variants) {
    auto solutions = compiler_.static_solutions(del.condition, bound);
    if (!solutions) return false;
    for (Variant& v : variants)
      for (const auto& sol : *solutions) {
        for (Value a : del.atoms) v.deletes.push_back(substitute(a, sol));
        for (Value a : add.atoms) v.adds.push_back(substitute(a, sol));
      }
    report_.exact(Construct::Forall, loc);
    return true;
  }

  static void extend_head(Pattern& head, const std::string& var) {
    for (const Arg& a : head.args)
      if (a.variable && a.text == var) return;
    head.args.push_back({true, var});
  }

  Pattern head_pattern(Value head, const Clause& clause) {
    Pattern p{predicate_text(head), {}, false, {}};
    for (Value a : ListRange(lisp::cdr(head))) p.args.push_back(is_variable(a) ? clause.resolve(term_text(a)) : Arg{false, term_text(a)});
    return p;
  }

  static Pattern pattern_of(Value atom, const Clause& clause) {
    Pattern p{predicate_text(atom), {}, false, {}};
    for (Value a : ListRange(lisp::cdr(atom))) p.args.push_back(is_variable(a) ? clause.resolve(term_text(a)) : Arg{false, term_text(a)});
    return p;
  }

  void delete_record(SchemaDraft& d, const DomainAnalysis::EffectRecord& r, SourceLoc loc) {
    Arg who = d.clause.resolve(term_text(r.individual));
    auto it = d.clause.individual_pre.find(who.text);
    if (it == d.clause.individual_pre.end()) {
      report_.approximated(Construct::Effect, loc,
                           fmt::format("the deleted record {} is not read by the precondition: the delete is left out",
                                       lisp::print(r.individual)));
      return;
    }
    if (std::find(d.deleted.begin(), d.deleted.end(), it->second) == d.deleted.end()) d.deleted.push_back(it->second);
    report_.exact(Construct::Effect, loc);
  }

  // The precondition fluent that is `atom` under the clause's bindings.
  static std::optional<size_t> read_as(const Clause& clause, Value atom) {
    Pattern p = pattern_of(atom, clause);
    for (size_t i = 0; i < clause.pre.size(); ++i)
      if (clause.pre[i].predicate == p.predicate && clause.pre[i].args == p.args) return i;
    return std::nullopt;
  }

  // SHOP deletes an atom whether it holds or not; CHIMP closes only fluents the operator
  // reads. So a plain delete that the precondition does not read splits the alternative in
  // two: the atom holds (read, then closed) or it does not (its negation, nothing to close).
  // Exact; only atoms whose variables the operator binds, and up to kMaxDeleteSplits
  // alternatives per operator; beyond that delete_plain reads the atom (stricter, reported).
  std::vector<Variant> split_unread_deletes(std::vector<Variant> variants, const shop::Operator& op,
                                            const std::set<std::string>& bound, const std::set<std::string>& fixed,
                                            const std::set<std::string>& fresh) {
    std::vector<std::string> names;
    collect_variables(op.head, names);
    collect_variables(op.precondition, names);
    std::set<std::string> binds(names.begin(), names.end());
    std::vector<Variant> out;
    for (Variant& v : variants) {
      std::vector<Variant> parts{std::move(v)};
      for (Value atom : analysis_.split_effects(parts.front().deletes, fixed, fresh).plain) {
        std::vector<std::string> atom_vars;
        collect_variables(atom, atom_vars);
        bool ground_when_run = std::all_of(atom_vars.begin(), atom_vars.end(), [&](const std::string& x) { return binds.count(x) != 0; });
        if (!ground_when_run) continue;
        std::vector<Variant> next;
        for (const Variant& part : parts) {
          if (read_as(part.clause, atom)) {
            next.push_back(part);
            continue;
          }
          std::set<std::string> known = bound;
          for (const auto& [var, i] : part.clause.individual_pre) known.insert(var);
          Value goal = lisp::list({atom});
          for (const Clause& holds : compiler_.compile(goal, op.loc, known)) {
            Variant read = part;
            read.clause.merge(holds);
            next.push_back(std::move(read));
          }
          for (const Clause& absent : compiler_.compile_negation(goal, op.loc, known, part.clause)) {
            Variant skip = part;
            skip.clause.merge(absent);
            std::erase_if(skip.deletes, [&](Value d) { return lisp::equal(d, atom); });
            next.push_back(std::move(skip));
          }
        }
        if (out.size() + next.size() > kMaxDeleteSplits) break;
        parts = std::move(next);
      }
      for (Variant& part : parts) out.push_back(std::move(part));
    }
    return out;
  }

  void delete_plain(SchemaDraft& d, Value atom, SourceLoc loc) {
    if (auto i = read_as(d.clause, atom)) {
      if (std::find(d.deleted.begin(), d.deleted.end(), *i) == d.deleted.end()) d.deleted.push_back(*i);
      report_.exact(Construct::Effect, loc);
      return;
    }
    Pattern p = pattern_of(atom, d.clause);
    report_.approximated(Construct::Effect, loc,
                         fmt::format("deleted atom {} becomes a precondition (CHIMP closes only preconditions; SHOP "
                                     "also deletes atoms that do not hold)",
                                     lisp::print(atom)));
    d.deleted.push_back(d.clause.pre.size());
    d.clause.pre.push_back(std::move(p));
  }

  void add_record(SchemaDraft& d, const DomainAnalysis::EffectRecord& r, SourceLoc loc) {
    std::vector<Slot> slots;
    std::map<Slot, std::string> classes;
    for (const auto& [atom, pos] : r.atoms) {
      Slot s{predicate_text(atom), pos, lisp::length(atom) - 1};
      slots.push_back(s);
      Value first = lisp::car(lisp::cdr(atom));
      if (s.arity == 2 && s.position == 2) {
        Arg a = is_variable(first) ? d.clause.resolve(term_text(first)) : Arg{false, term_text(first)};
        if (!a.variable) classes[s] = a.text;
      }
    }
    auto k = analysis_.kind_of(slots, classes);
    if (!k) {
      report_.approximated(Construct::ReifiedFluent, loc,
                           fmt::format("the record {} matches no record kind: left out", lisp::print(r.individual)));
      return;
    }
    const RecordKind& kind = analysis_.kinds()[*k];
    Pattern p{kind.name, {}, false, loc};
    for (auto [s, pos] : kind.args) {
      for (const auto& [atom, at] : r.atoms) {
        if (Slot{predicate_text(atom), at, lisp::length(atom) - 1} != kind.slots[s]) continue;
        Value a = lisp::to_vector(lisp::cdr(atom))[pos - 1];
        p.args.push_back(is_variable(a) ? d.clause.resolve(term_text(a)) : Arg{false, term_text(a)});
        break;
      }
    }
    d.adds.push_back(std::move(p));
  }

  // Every CHIMP operator of one SHOP operator gets the same number of head arguments.
  void finish_operator_heads() {
    for (auto& [name, drafts] : operator_drafts_) {
      size_t width = arity_[name];
      for (const SchemaDraft& d : drafts) width = std::max(width, d.head.args.size());
      for (SchemaDraft& d : drafts)
        while (d.head.args.size() < width) d.head.args.push_back({true, fmt::format("?unused{}", d.head.args.size() + 1)});
      extension_[name] = width - arity_[name];
    }
    for (SchemaDraft& m : method_drafts_)
      for (Pattern& s : m.subtasks) extend_call(s);
  }

  void extend_call(Pattern& task) {
    auto it = extension_.find(task.predicate);
    if (it == extension_.end()) return;
    while (task.args.size() < arity_[task.predicate] + it->second)
      task.args.push_back({true, fmt::format("?x{}", ++fresh_)});
  }

  // ------------------------------------------------------------------ methods

  void translate_method(const shop::Method& m) {
    std::set<std::string> bound = head_variables(m.head);
    compiler_.set_head(m.head);
    std::vector<Value> earlier;
    for (size_t k = 0; k < m.branches.size(); ++k) {
      const shop::Branch& br = m.branches[k];
      SourceLoc loc = br.loc.known() ? br.loc : m.loc;
      if (std::any_of(earlier.begin(), earlier.end(), [](Value e) { return e.is_nil(); })) {
        report_.exact(Construct::IfThenElse, loc);  // an earlier branch always applies
        break;
      }
      std::vector<std::string> task_vars;
      collect_task_variables(br.task_list, task_vars);
      // A fresh name that subtasks receive is an object, not a record's identity: SHOP2
      // makes a new one. CHIMP cannot make constants, so the method takes one of the
      // pool's new constants, each at most once in a plan.
      std::vector<std::string> new_objects;
      for (const std::string& name : analysis_.name_variables(br.precondition)) {
        std::string v = term_text(lisp::sym(name));
        if (std::find(task_vars.begin(), task_vars.end(), v) == task_vars.end()) continue;
        new_objects.push_back(v);
        report_.exact(Construct::FreshName, loc);
      }
      compiler_.set_task_variables({task_vars.begin(), task_vars.end()});
      compiler_.set_checks_allowed(true);
      compiler_.set_outside_variables({task_vars.begin(), task_vars.end()});
      std::vector<Clause> clauses = compiler_.compile(br.precondition, loc, bound);
      compiler_.set_task_variables({});
      for (Value e : earlier) {
        clauses = conjoin(clauses, compiler_.compile_negation(e, loc, bound, Clause{}));
      }
      compiler_.set_checks_allowed(false);
      if (k > 0) report_.exact(Construct::IfThenElse, loc);
      earlier.push_back(br.precondition);
      FlatTasks tasks = flatten(read_task_list(br.task_list, loc));
      for (Clause& c : clauses)
        if (!never_met(c)) method_draft(m, br, loc, std::move(c), tasks, new_objects);
    }
  }

  void method_draft(const shop::Method& m, const shop::Branch& br, SourceLoc loc, Clause clause, const FlatTasks& tasks,
                    const std::vector<std::string>& new_objects) {
    SchemaDraft d;
    d.loc = loc;
    d.before = !options_.parallel;
    d.comment = fmt::format("# {} branch {} at {}\n", lisp::print(m.head), lisp::print(br.name), describe(loc));
    d.head = head_pattern(m.head, clause);
    // Helper tasks run before the branch's subtasks: the negation checks, then one
    // !!NEW_OBJECT per fresh name.
    add_checks(d, clause, loc, fmt::format("{} branch {}", lisp::print(m.head), lisp::print(br.name)));
    for (const std::string& v : new_objects) {
      const Arg object = clause.resolve(v);
      if (!object.variable) continue;  // the branch bound it to a known constant: no new object
      clause.values[object.text] = new_object_pool();
      d.subtasks.push_back(Pattern{std::string(kNewObjectHelper), {object}, false, loc});
    }
    const size_t offset = d.subtasks.size();
    for (Value t : tasks.tasks) {
      Pattern p = pattern_of(t, clause);
      for (const Arg& a : p.args)
        if (a.variable && clause.individual_pre.count(a.text))
          report_.approximated(Construct::TaskList, loc,
                               fmt::format("task {} passes a record's name, which the translation drops", lisp::print(t)));
      d.subtasks.push_back(std::move(p));
    }
    for (size_t h = 0; h < offset; ++h)
      for (size_t i = offset; i < d.subtasks.size(); ++i) d.orderings.emplace_back(h, i);
    for (auto [a, b] : tasks.precedences) d.orderings.emplace_back(a + offset, b + offset);
    if (options_.parallel)  // the helpers still run before the subtasks
      for (size_t h = 0; h < offset; ++h)
        for (size_t i = offset; i < d.subtasks.size(); ++i)
          d.lines.push_back(fmt::format("  (Constraint Before(s{},s{}))", h + 1, i + 1));
    d.clause = std::move(clause);
    method_drafts_.push_back(std::move(d));
    report_.exact(Construct::TaskList, loc);
  }

  // The negations hold when the method starts. Its exclusions go to a helper operator; each
  // disjunction the clause keeps apart (Clause::checks) to a helper task with one method
  // per alternative. The helpers all take the same unit of time, as SHOP evaluates a
  // precondition in one state.
  void add_checks(SchemaDraft& d, Clause& clause, SourceLoc loc, const std::string& what) {
    const size_t first = d.subtasks.size();
    if (!clause.exclusions.empty()) {
      SchemaDraft check;
      check.is_operator = true;
      check.loc = loc;
      check.comment = fmt::format("# negated conditions of {}\n", what);
      check.head = Pattern{fmt::format("{}{}", kCheckPrefix, ++checks_), {}, false, loc};
      for (const Exclusion& e : clause.exclusions) {
        for (const Arg& a : e.pattern.args)
          if (a.variable && !e.free.count(a.text)) extend_head(check.head, a.text);
        for (const auto& [var, value] : e.when) extend_head(check.head, var);
      }
      for (const Arg& a : check.head.args) {
        auto it = clause.values.find(a.text);
        if (it != clause.values.end()) check.clause.values[a.text] = it->second;
      }
      check.clause.exclusions = std::move(clause.exclusions);
      clause.exclusions.clear();
      d.subtasks.push_back(check.head);
      method_drafts_.push_back(std::move(check));
    }
    if (!clause.checks.empty()) {
      std::set<std::string> known = clause_variables(clause);
      for (const Arg& a : d.head.args)
        if (a.variable) known.insert(a.text);
      for (std::vector<Clause>& alternatives : clause.checks) {
        Pattern task{fmt::format("{}{}", kEveryPrefix, ++checks_), {}, false, loc};
        for (Clause& a : alternatives) {
          mark_copy(a, checks_);
          for (const std::string& v : clause_variables(a))
            if (known.count(v)) extend_head(task, v);
        }
        d.subtasks.push_back(task);
        for (Clause& a : alternatives) {
          SchemaDraft way;
          way.loc = loc;
          way.comment = fmt::format("# one way the negated conditions of {} hold\n", what);
          way.head = task;
          add_checks(way, a, loc, what);
          way.clause = std::move(a);
          if (way.subtasks.empty()) way.lines.push_back("  (Constraint Duration[1,1](task))");
          else
            for (size_t i = 0; i < way.subtasks.size(); ++i)
              way.lines.push_back(fmt::format("  (Constraint Equals(s{},task))", i + 1));
          method_drafts_.push_back(std::move(way));
        }
      }
      clause.checks.clear();
    }
    for (size_t i = first + 1; i < d.subtasks.size(); ++i)
      d.lines.push_back(fmt::format("  (Constraint Equals(s{},s{}))", first + 1, i + 1));
  }

  // The exclusions of a helper task's way, its nested checks' too (each nested helper
  // marks its own again when its turn comes), use the helper's copy of their resources.
  static void mark_copy(Clause& c, size_t copy) {
    for (Exclusion& e : c.exclusions) e.copy = copy;
    for (auto& check : c.checks)
      for (Clause& alternative : check) mark_copy(alternative, copy);
  }

  // The variables a clause mentions (its patterns, restrictions, tests and exclusions).
  static std::set<std::string> clause_variables(const Clause& c) {
    std::set<std::string> out;
    auto add = [&](const Arg& a) {
      if (a.variable) out.insert(a.text);
    };
    for (const Pattern& p : c.pre)
      for (const Arg& a : p.args) add(a);
    for (const auto& [v, set] : c.values) out.insert(v);
    for (const auto& [v, set] : c.not_values) out.insert(v);
    for (const auto& [x, y] : c.different) add(x), add(y);
    for (const Exclusion& e : c.exclusions) {
      for (const Arg& a : e.pattern.args)
        if (!e.free.count(a.text)) add(a);
      for (const auto& [v, value] : e.when) out.insert(v);
    }
    for (const auto& check : c.checks)
      for (const Clause& a : check)
        for (const std::string& v : clause_variables(a)) out.insert(v);
    return out;
  }

  // ------------------------------------------------------------------ constants

  // The new constants fresh names take (TranslationOptions::fresh_objects), and on first
  // use the helper operator that takes one: it deletes the constant's UNUSED_OBJECT fluent,
  // so no two fresh names of a plan share an object.
  const std::set<std::string>& new_object_pool() {
    if (pool_made_) return pool_;
    pool_made_ = true;
    const std::set<std::string> taken = objects();
    for (size_t i = 1; pool_.size() < options_.fresh_objects; ++i) {
      std::string c = fmt::format("NEW_OBJECT_{}", i);
      if (!taken.count(c)) pool_.insert(std::move(c));
    }
    SchemaDraft take;
    take.is_operator = true;
    take.comment = "# takes a new object for a fresh name that a method passes to its subtasks\n";
    const Arg object{true, "?OBJECT"};
    take.head = Pattern{std::string(kNewObjectHelper), {object}, false, {}};
    take.clause.pre.push_back(Pattern{std::string(kUnusedObjectFluent), {object}, false, {}});
    take.deleted.push_back(0);
    take.clause.values[object.text] = pool_;
    method_drafts_.push_back(std::move(take));
    report_.note(fmt::format("fresh names passed to subtasks take new objects ({}), each once: a plan that needs more "
                             "than {} has none in CHIMP (--fresh-objects)",
                             fmt::join(pool_, " "), pool_.size()));
    return pool_;
  }

  // Values a fluent argument can take (finite over-approximation, nullopt if open): the
  // analysis's, or where an operator writes one of its variables there, what its task
  // arguments carry (ArgumentValues; for a record kind, read through the slot predicate).
  // Exclusions enumerate these, and a value outside them is never held, so nothing is lost.
  std::optional<std::set<std::string>> fluent_values(const std::string& fluent, size_t position, size_t arity) {
    if (auto known = analysis_.values_at(fluent, position)) return known;
    std::set<std::string> out;
    auto add = [&](const std::string& predicate, size_t width, size_t at) {
      std::vector<Arg> any(width, Arg{true, "?_"});
      auto v = argument_values_.fact_values(predicate, any, at);
      if (v) out.insert(v->begin(), v->end());
      return v.has_value();
    };
    bool kind = false;
    for (const RecordKind& k : analysis_.kinds()) {
      if (k.name != fluent) continue;
      if (position == 0 || position > k.args.size()) return std::nullopt;
      kind = true;
      const auto& [slot, at] = k.args[position - 1];
      if (!add(k.slots[slot].predicate, k.slots[slot].arity, at)) return std::nullopt;
    }
    if (!kind && !add(fluent, arity, position)) return std::nullopt;  // a plain fluent
    if (out.erase(std::string(kNewObject)) != 0) {
      if (!pool_made_) return std::nullopt;
      out.insert(pool_.begin(), pool_.end());
    }
    return out;
  }

  std::set<std::string> objects() {
    std::set<std::string> out;
    for (const GroundAtom& g : analysis_.plain_facts()) out.insert(g.args.begin(), g.args.end());
    for (const InitialRecord& r : analysis_.initial_records()) out.insert(r.args.begin(), r.args.end());
    return out;
  }

  void collect_constants() {
    std::set<std::string> out = objects();
    auto from = [&](const Pattern& p) {
      for (const Arg& a : p.args)
        if (!a.variable) out.insert(a.text);
    };
    auto scan = [&](const SchemaDraft& d) {
      from(d.head);
      for (const Pattern& p : d.clause.pre) from(p);
      for (const Pattern& p : d.adds) from(p);
      for (const Pattern& p : d.subtasks) from(p);
      for (const auto& [v, s] : d.clause.values) out.insert(s.begin(), s.end());
      for (const auto& [v, s] : d.clause.not_values) out.insert(s.begin(), s.end());
      for (const auto& [x, y] : d.clause.different) {
        if (!x.variable) out.insert(x.text);
        if (!y.variable) out.insert(y.text);
      }
    };
    for (const auto& [op, drafts] : operator_drafts_)
      for (const SchemaDraft& d : drafts) scan(d);
    for (const SchemaDraft& d : method_drafts_) scan(d);
    FlatTasks tasks = flatten(read_task_list(problem_.tasks, problem_.loc));
    for (Value t : tasks.tasks)
      for (Value a : ListRange(lisp::cdr(t))) out.insert(term_text(a));
    writer_.set_constants(std::move(out));
  }

  const shop::Domain& domain_;
  const shop::Problem& problem_;
  const TranslationOptions& options_;
  TranslationReport& report_;
  LimitGuard guard_;  // before the analysis: the clock starts with the translation
  Ticker ticker_;
  DomainAnalysis analysis_;
  ArgumentValues argument_values_;
  LispTests lisp_tests_;
  ConditionCompiler compiler_;
  ChimpWriter writer_;
  std::map<std::string, size_t> arity_;
  std::map<std::string, size_t> extension_;
  std::vector<std::string> operator_order_;
  std::map<std::string, std::vector<SchemaDraft>> operator_drafts_;
  std::vector<SchemaDraft> method_drafts_;
  size_t fresh_ = 0;
  size_t checks_ = 0;
  std::set<std::string> pool_;  // new_object_pool()
  bool pool_made_ = false;
  std::vector<std::string> timing_notes_;  // ChimpTranslation::timing_notes
};

}  // namespace

ChimpTranslation translate_shop_to_chimp(const shop::Domain& domain, const shop::Problem& problem,
                                         const TranslationOptions& options) {
  ChimpTranslation result;
  // Operators called with atoms as arguments get a specialisation per predicate
  // (translators/atom_arguments.hpp), translated like any other operator.
  const AtomArgumentDomain spread = with_atom_arguments_spread(with_pddl_actions_as_operators(domain), &problem);
  for (const auto& [name, specialised] : spread.left_out)
    result.report.note(specialised ? fmt::format("{} takes an atom argument and every task calls it with an atom "
                                                 "pattern: left out, its specialisations per predicate stand for it",
                                                 name)
                                   : fmt::format("{} takes an atom argument and no task calls it: left out", name));
  if (!options.parallel)
    for (const ImmediateTask& t : interleaved_immediate_tasks(domain, problem))
      result.report.approximated(Construct::TaskList, t.loc,
                                 fmt::format("{} is :immediate but runs beside other tasks (an :unordered list): SHOP2 "
                                             "does it next, CHIMP may place their steps before it (more permissive: the "
                                             "plan need not be a decomposition)",
                                             lisp::print(t.task)));
  Translator translator(spread.domain, problem, options, result.report);
  translator.run(result);
  result.timing_notes = translator.timing_notes();
  result.warnings = result.report.warning_lines();
  result.summary = result.report.summary(options.parallel);
  return result;
}

}  // namespace sc::translators
