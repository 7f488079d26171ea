#include "chimp/model/build_domain.hpp"

#include <fmt/format.h>

#include <map>
#include <set>
#include <string>

#include "chimp/model/build_support.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {

namespace syntax = sc::parsers::chimp;
using detail::spelled;

// Checks shared by every schema of one domain; collects warnings.
class DomainChecks {
 public:
  explicit DomainChecks(Domain& domain) : domain_(domain) {}

  SymbolId predicate(const syntax::Name& name) {
    SymbolId id = domain_.symbols->intern(name.text);
    if (!declared_.contains(id) && warned_.insert(id).second)
      warn(name.loc, fmt::format("predicate '{}' is not declared in PredicateSymbols (reported "
                                 "at its first use only)",
                                 name.text));
    return id;
  }

  void arity(const syntax::Atom& atom) {
    if (atom.args.size() > domain_.max_args) {
      throw Error(fmt::format("{} has {} arguments but MaxArgs is {}", atom.predicate.text,
                              atom.args.size(), domain_.max_args),
                  atom.loc);
    }
    size_t integers = atom.integer_args ? atom.integer_args->size() : 0;
    if (integers > domain_.max_integer_args) {
      throw Error(fmt::format("{} has {} integer arguments but MaxIntegerArgs is {}",
                              atom.predicate.text, integers, domain_.max_integer_args),
                  atom.loc);
    }
  }

  // Argument positions are 1-based and must exist in a MaxArgs-wide fluent.
  uint32_t position(const syntax::Number& number, const char* what) const {
    if (number.value < 1 || number.value > static_cast<int64_t>(domain_.max_args)) {
      throw Error(fmt::format("{}: expected an argument position from 1 to MaxArgs ({}) but "
                              "found {}",
                              what, domain_.max_args, number.value),
                  number.loc);
    }
    return static_cast<uint32_t>(number.value);
  }

  int64_t amount(const syntax::Number& number, const char* what) const {
    if (number.value < 0)
      throw Error(fmt::format("{}: expected a non-negative amount but found {}", what,
                              number.value),
                  number.loc);
    return number.value;
  }

  std::vector<ParamFilter> params(const std::vector<syntax::Param>& params) {
    std::vector<ParamFilter> filters;
    for (const auto& p : params)
      filters.push_back({position(p.position, "Param"), domain_.symbols->intern(p.value.text),
                         p.loc});
    return filters;
  }

  void declare(SymbolId id) { declared_.insert(id); }
  void warn(SourceLoc loc, std::string message) {
    domain_.warnings.push_back({loc, std::move(message)});
  }
  Domain& domain() { return domain_; }

 private:
  Domain& domain_;
  std::set<SymbolId> declared_;
  std::set<SymbolId> warned_;
};

// Builds one operator or method.
class SchemaBuilder {
 public:
  SchemaBuilder(DomainChecks& checks, const syntax::Schema& source)
      : checks_(checks), source_(source) {}

  Schema build() {
    schema_.is_operator = source_.is_operator;
    schema_.loc = source_.loc;
    if (source_.weight) {
      schema_.weight = source_.weight->value;
      schema_.weight_given = true;
    }
    build_head();
    for (const auto& pre : source_.preconditions)
      schema_.preconditions.push_back(local(pre, ElementRef::Kind::Precondition));
    for (const auto& add : source_.effects)
      schema_.effects.push_back(local(add, ElementRef::Kind::Effect));
    for (const auto& sub : source_.subtasks)
      schema_.subtasks.push_back(local(sub, ElementRef::Kind::Subtask));
    build_deletions();
    build_orderings();
    for (const auto& constraint : source_.constraints) build_constraint(constraint);
    build_restrictions();
    build_resource_usages();
    build_integer_constraints();
    return std::move(schema_);
  }

 private:
  const char* kind() const { return source_.is_operator ? "operator" : "method"; }

  void build_head() {
    if (source_.heads.empty())
      throw Error(fmt::format("{} has no (Head ...); expected exactly one", kind()), source_.loc);
    if (source_.heads.size() > 1)
      throw Error(fmt::format("{} has a second (Head ...); expected exactly one", kind()),
                  source_.heads[1].loc);
    labels_.emplace("task", ElementRef{ElementRef::Kind::Task, 0});
    schema_.head = fluent(source_.heads.front().atom);
  }

  SchemaFluent fluent(const syntax::Atom& atom) {
    checks_.arity(atom);
    SchemaFluent result;
    result.predicate = checks_.predicate(atom.predicate);
    result.loc = atom.loc;
    for (const auto& arg : atom.args) result.args.push_back(term(arg));
    if (atom.integer_args)
      for (const auto& arg : *atom.integer_args) result.integer_args.push_back(term(arg));
    return result;
  }

  Term term(const syntax::Term& source) {
    switch (source.kind) {
      case syntax::Term::Kind::Variable: return {Term::Kind::Variable, variable(source.text), 0};
      case syntax::Term::Kind::Constant:
        return {Term::Kind::Constant, checks_.domain().symbols->intern(source.text), 0};
      case syntax::Term::Kind::Integer: return {Term::Kind::Integer, 0, source.value};
    }
    return {};
  }

  uint32_t variable(const std::string& name) {
    auto [it, added] = variables_.emplace(name, static_cast<uint32_t>(schema_.variables.size()));
    if (added) schema_.variables.push_back(name);
    return it->second;
  }

  // A variable named only by a restriction: legal, but it constrains nothing.
  uint32_t restricted_variable(const syntax::Term& var, const char* element) {
    if (!variables_.contains(var.text))
      checks_.warn(var.loc, fmt::format("{} restricts ?{}, which occurs in no fluent of this {}",
                                        element, var.text, kind()));
    return variable(var.text);
  }

  LocalFluent local(const syntax::Labeled& element, ElementRef::Kind ref_kind) {
    if (element.label.text == "task")
      throw Error("'task' names the head; expected another label", element.label.loc);
    std::vector<LocalFluent>& list = ref_kind == ElementRef::Kind::Precondition ? schema_.preconditions
                                     : ref_kind == ElementRef::Kind::Effect     ? schema_.effects
                                                                                : schema_.subtasks;
    ElementRef ref{ref_kind, static_cast<uint32_t>(list.size())};
    if (!labels_.emplace(element.label.text, ref).second)
      throw Error(fmt::format("label '{}' is used twice in this {}", element.label.text, kind()),
                  element.label.loc);
    return {checks_.domain().symbols->intern(element.label.text), fluent(element.atom),
            element.loc};
  }

  ElementRef label(const syntax::Name& name, const char* expected) const {
    auto it = labels_.find(name.text);
    if (it == labels_.end())
      throw Error(fmt::format("expected {} but found unknown label '{}'", expected, name.text),
                  name.loc);
    return it->second;
  }

  void build_deletions() {
    for (const auto& del : source_.deletions) {
      ElementRef ref = label(del.label, "the label of a Pre of this operator");
      if (ref.kind != ElementRef::Kind::Precondition)
        throw Error(fmt::format("(Del {}): negative effects must be preconditions; expected "
                                "the label of a Pre",
                                del.label.text),
                    del.label.loc);
      bool repeated = false;
      for (uint32_t index : schema_.negative_effects) repeated = repeated || index == ref.index;
      if (repeated)
        checks_.warn(del.loc, fmt::format("(Del {}) is given twice", del.label.text));
      else
        schema_.negative_effects.push_back(ref.index);
    }
  }

  void build_orderings() {
    for (const auto& ordering : source_.orderings) {
      uint32_t ends[2];
      const syntax::Name* names[2] = {&ordering.first, &ordering.second};
      for (int i = 0; i < 2; ++i) {
        ElementRef ref = label(*names[i], "the label of a Sub of this method");
        if (ref.kind != ElementRef::Kind::Subtask)
          throw Error(fmt::format("(Ordering ...) orders subtasks; expected the label of a "
                                  "Sub but found '{}'",
                                  names[i]->text),
                      names[i]->loc);
        ends[i] = ref.index;
      }
      schema_.orderings.push_back({ends[0], ends[1], ordering.loc});
    }
  }

  void build_constraint(const syntax::Constraint& constraint) {
    auto checked = detail::check_relation(constraint);
    const char* expected = source_.is_operator ? "task or the label of a Pre or Add"
                                               : "task or the label of a Pre or Sub";
    ElementRef from = label(constraint.args.front(), expected);
    ElementRef to = label(constraint.args.back(), expected);
    schema_.temporal.push_back(
        {checked.relation, std::move(checked.bounds), from, to, constraint.loc});
  }

  void build_restrictions() {
    for (const auto& r : source_.restrictions) {
      static constexpr const char* kNames[] = {"Values", "NotValues", "Type", "NotType"};
      ValueRestriction restriction;
      restriction.kind = static_cast<ValueRestriction::Kind>(r.kind);
      restriction.variable =
          restricted_variable(r.variable, kNames[static_cast<int>(r.kind)]);
      for (const auto& symbol : r.symbols)
        restriction.symbols.push_back(checks_.domain().symbols->intern(symbol.text));
      restriction.loc = r.loc;
      schema_.restrictions.push_back(std::move(restriction));
    }
    for (const auto& d : source_.differences) {
      uint32_t first = restricted_variable(d.first, "VarDifferent");
      uint32_t second = restricted_variable(d.second, "VarDifferent");
      schema_.differences.push_back({first, second, d.loc});
    }
  }

  void build_resource_usages() {
    for (const auto& usage : source_.resource_usages) {
      SymbolId name = checks_.domain().symbols->intern(usage.resource.text);
      auto resource = checks_.domain().find_resource(name);
      int64_t amount = checks_.amount(usage.amount, "ResourceUsage");
      auto params = checks_.params(usage.params);
      for (const auto& p : params) {
        if (p.position > schema_.head.args.size())
          throw Error(fmt::format("Param {}: the task {} has only {} argument(s)", p.position,
                                  checks_.domain().text(schema_.head.predicate),
                                  schema_.head.args.size()),
                      p.loc);
      }
      if (!resource) {
        checks_.warn(usage.resource.loc,
                     fmt::format("resource '{}' is not declared with (Resource ...); this usage "
                                 "is ignored",
                                 usage.resource.text));
        continue;
      }
      schema_.resource_usages.push_back({*resource, amount, std::move(params), usage.loc});
    }
  }

  void build_integer_constraints() {
    for (const auto& ic : source_.integer_constraints) {
      IntegerConstraint result;
      result.left = term(ic.left);
      result.relation = ic.relation;
      if (ic.middle) result.middle = term(*ic.middle);
      result.arithmetic = ic.arithmetic;
      result.right = term(ic.right);
      result.loc = ic.loc;
      schema_.integer_constraints.push_back(std::move(result));
    }
  }

  DomainChecks& checks_;
  const syntax::Schema& source_;
  Schema schema_;
  std::map<std::string, uint32_t> variables_;
  std::map<std::string, ElementRef> labels_;
};

template <typename T>
const T* single(const std::vector<T>& items, const char* keyword) {
  if (items.size() > 1)
    throw Error(fmt::format("second ({} ...); expected it once per domain", keyword),
                items[1].loc);
  return items.empty() ? nullptr : &items.front();
}

uint32_t count(const syntax::Number& number, const char* keyword) {
  if (number.value < 0 || number.value > 1000)
    throw Error(fmt::format("({} k): expected a count from 0 to 1000 but found {}", keyword,
                            number.value),
                number.loc);
  return static_cast<uint32_t>(number.value);
}

void build_header(const syntax::DomainFile& file, DomainChecks& checks) {
  Domain& domain = checks.domain();
  if (const auto* name = single(file.names, "HybridHTNDomain"))
    domain.name = domain.symbols->intern(name->text);
  else
    checks.warn(file.loc, "the domain has no (HybridHTNDomain name)");
  const auto* max_args = single(file.max_args, "MaxArgs");
  if (!max_args) throw Error("the domain has no (MaxArgs k); expected one", file.loc);
  domain.max_args = count(*max_args, "MaxArgs");
  if (const auto* ints = single(file.max_integer_args, "MaxIntegerArgs"))
    domain.max_integer_args = count(*ints, "MaxIntegerArgs");
  domain.padding = domain.symbols->intern("n");
  for (const auto& symbol : file.predicate_symbols) {
    SymbolId id = domain.symbols->intern(symbol.text);
    bool repeated = false;
    for (SymbolId known : domain.predicate_symbols) repeated = repeated || known == id;
    if (repeated) {
      checks.warn(symbol.loc, fmt::format("predicate '{}' is declared twice", symbol.text));
      continue;
    }
    domain.predicate_symbols.push_back(id);
    checks.declare(id);
  }
}

void build_resources(const syntax::DomainFile& file, DomainChecks& checks) {
  Domain& domain = checks.domain();
  for (const auto& r : file.resources) {
    SymbolId name = domain.symbols->intern(r.name.text);
    if (domain.find_resource(name))
      throw Error(fmt::format("resource '{}' is declared twice", r.name.text), r.name.loc);
    if (r.capacity.value < 1)
      throw Error(fmt::format("resource '{}': expected a capacity of at least 1 but found {}",
                              r.name.text, r.capacity.value),
                  r.capacity.loc);
    domain.resources.push_back({name, r.capacity.value, r.loc});
  }
  for (const auto& sv : file.state_variables) {
    StateVariable variable;
    variable.predicate = checks.predicate(sv.predicate);
    variable.position = checks.position(sv.position, "StateVariable");
    for (const auto& value : sv.values) variable.values.push_back(domain.symbols->intern(value.text));
    variable.loc = sv.loc;
    domain.state_variables.push_back(std::move(variable));
  }
  for (const auto& fru : file.fluent_resource_usages) {
    auto resource = domain.find_resource(domain.symbols->intern(fru.resource.text));
    if (!resource)
      throw Error(fmt::format("FluentResourceUsage: expected a resource declared with "
                              "(Resource ...) but found '{}'",
                              fru.resource.text),
                  fru.resource.loc);
    FluentResourceUsage usage;
    usage.resource = *resource;
    usage.amount = checks.amount(fru.amount, "FluentResourceUsage");
    usage.predicate = checks.predicate(fru.predicate);
    usage.params = checks.params(fru.params);
    usage.loc = fru.loc;
    domain.fluent_resource_usages.push_back(std::move(usage));
  }
}

// Subtasks and heads of operators and methods must agree on what is primitive.
void check_tasks(Domain& domain, DomainChecks& checks) {
  for (const Schema& method : domain.methods) {
    for (const LocalFluent& sub : method.subtasks) {
      SymbolId task = sub.fluent.predicate;
      if (domain.operators_for(task).empty() && domain.methods_for(task).empty())
        checks.warn(sub.fluent.loc, fmt::format("no operator or method has the head '{}'",
                                                domain.text(task)));
    }
  }
  for (const Schema& op : domain.operators) {
    if (!domain.methods_for(op.name()).empty())
      checks.warn(op.head.loc, fmt::format("'{}' is the head of operators and of methods; it "
                                           "is treated as primitive",
                                           domain.text(op.name())));
  }
}

}  // namespace

Domain build_domain(const syntax::DomainFile& file) {
  Domain domain;
  domain.loc = file.loc;
  DomainChecks checks(domain);
  build_header(file, checks);
  build_resources(file, checks);
  for (const auto& source : file.schemas) {
    Schema schema = SchemaBuilder(checks, source).build();
    (schema.is_operator ? domain.operators : domain.methods).push_back(std::move(schema));
  }
  domain.index();
  check_tasks(domain, checks);
  return domain;
}

}  // namespace sc::chimp
