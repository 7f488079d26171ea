#include "translators/shop_to_chimp.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "lisp/printer.hpp"
#include "support/diagnostic.hpp"
#include "translators/shop_forms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

// CHIMP names are [A-Za-z0-9!_][A-Za-z0-9!_-]*; other characters become '_'.
std::string chimp_name(std::string_view text) {
  std::string out;
  for (char c : text) {
    bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '!' || c == '_' || (c == '-' && !out.empty());
    out.push_back(ok ? c : '_');
  }
  return out.empty() ? "_" : out;
}

std::string term_text(Value v) {
  return chimp_name(v.is_symbol() ? lisp::symbol_name(v) : lisp::print(v, lisp::PrintStyle::Princ));
}

bool is_variable(Value v) { return v.is_symbol() && lisp::symbol_info(v).variable; }

// An add/delete item CHIMP can express: an atom, not a (forall ...) or (:protection ...).
bool is_plain_atom(Value item) {
  return item.is_cons() && lisp::car(item).is_symbol() && !lisp::symbol_info(lisp::car(item)).keyword &&
         lisp::symbol_name(lisp::car(item)) != "FORALL";
}

// One schema (operator or method) being written: its variables and value restrictions.
class SchemaWriter {
 public:
  SchemaWriter(std::set<std::string>& constants, std::string& out) : constants_(constants), out_(out) {}

  // `name(arg ...)` with constants replaced by restricted variables.
  std::string atom(Value form) {
    std::string text = term_text(lisp::car(form)) + "(";
    bool first = true;
    for (Value arg : ListRange(lisp::cdr(form))) {
      if (!first) text += ' ';
      first = false;
      text += argument(arg);
    }
    return text + ")";
  }

  void finish() {
    for (const auto& [variable, constant] : restrictions_) out_ += fmt::format("  (Values {} {})\n", variable, constant);
  }

 private:
  std::string argument(Value arg) {
    if (is_variable(arg)) return "?" + chimp_name(lisp::symbol_name(arg).substr(1));
    std::string constant = term_text(arg);
    constants_.insert(constant);
    std::string variable = fmt::format("?const{}", restrictions_.size() + 1);
    restrictions_.emplace_back(variable, constant);
    return variable;
  }

  std::set<std::string>& constants_;
  std::string& out_;
  std::vector<std::pair<std::string, std::string>> restrictions_;
};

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
  if (!map.knows(probe)) return out;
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

class Translator {
 public:
  Translator(const shop::Domain& domain, const shop::Problem& problem, const TranslationOptions& options)
      : domain_(domain), problem_(problem), options_(options) {}

  ChimpTranslation run() {
    collect_problem_constants();
    std::string body;
    for (const shop::Operator& op : domain_.operators)
      if (!lisp::symbol_info(lisp::car(op.head)).internal) write_operator(op, body);
    for (const shop::Method& m : domain_.methods) write_method(m, body);
    if (!domain_.axioms.empty())
      warn(fmt::format("{} axiom(s) are not translated: CHIMP has no derived predicates", domain_.axioms.size()));

    ChimpTranslation result;
    result.domain_text = domain_header() + body;
    result.problem_text = problem_text();
    result.warnings = std::move(warnings_);
    return result;
  }

 private:
  void warn(std::string message) { warnings_.push_back(std::move(message)); }

  void note_predicate(Value atom, size_t arity) {
    std::string name = term_text(lisp::car(atom));
    if (predicate_set_.insert(name).second) predicates_.push_back(name);
    max_args_ = std::max(max_args_, arity);
  }

  void collect_problem_constants() {
    for (Value atom : problem_.state)
      for (Value arg : ListRange(lisp::cdr(atom))) constants_.insert(term_text(arg));
  }

  void write_operator(const shop::Operator& op, std::string& out) {
    std::string name = term_text(lisp::car(op.head));
    out += fmt::format("# {}\n(:operator\n", lisp::print(op.head));
    SchemaWriter schema(constants_, out);
    note_predicate(op.head, lisp::length(op.head) - 1);
    out += fmt::format("  (Head {})\n", schema.atom(op.head));

    Conjunction pre = read_conjunction(op.precondition);
    for (const auto& d : pre.dropped) warn(fmt::format("{}: precondition {} dropped", name, d));
    std::vector<Value> pre_atoms = pre.atoms;
    std::vector<size_t> deleted;
    for (Value item : ListRange(op.delete_list)) {
      if (!is_plain_atom(item)) {
        warn(fmt::format("{}: delete {} dropped", name, lisp::print(item)));
        continue;
      }
      size_t i = 0;
      while (i < pre_atoms.size() && !lisp::equal(pre_atoms[i], item)) ++i;
      if (i == pre_atoms.size()) {
        warn(fmt::format("{}: deleted atom {} becomes a precondition (CHIMP closes only preconditions)", name,
                         lisp::print(item)));
        pre_atoms.push_back(item);
      }
      deleted.push_back(i);
    }
    for (size_t i = 0; i < pre_atoms.size(); ++i) {
      note_predicate(pre_atoms[i], lisp::length(pre_atoms[i]) - 1);
      out += fmt::format("  (Pre p{} {})\n", i + 1, schema.atom(pre_atoms[i]));
    }
    for (size_t i : deleted) out += fmt::format("  (Del p{})\n", i + 1);
    size_t effects = 0;
    for (Value item : ListRange(op.add_list)) {
      if (!is_plain_atom(item)) {
        warn(fmt::format("{}: add {} dropped", name, lisp::print(item)));
        continue;
      }
      note_predicate(item, lisp::length(item) - 1);
      out += fmt::format("  (Add e{} {})\n", ++effects, schema.atom(item));
    }
    if (options_.resources != nullptr) write_resources(op, out);
    schema.finish();
    out += ")\n\n";
  }

  void write_resources(const shop::Operator& op, std::string& out) {
    const plan::ResourceMap& map = *options_.resources;
    std::string op_name = lisp::print(lisp::car(op.head), lisp::PrintStyle::Princ);
    size_t arity = lisp::length(op.head) - 1;
    plan::Action probe;
    probe.name = op_name;
    probe.args.assign(arity, "");
    if (!map.knows(probe)) return;
    int64_t duration = map.duration_of(probe) * options_.milliseconds_per_duration_unit;
    if (duration > 0) out += fmt::format("  (Constraint Duration[{},INF](task))\n", duration);
    for (const ResourceTemplate& t : resource_templates(map, op_name, arity)) {
      if (t.param == 0) {
        declare_resource(t.prefix);
        out += fmt::format("  (ResourceUsage (Usage {} 1))\n", chimp_name(t.prefix));
        continue;
      }
      // A resource named by an argument: one conditional usage per object it can be.
      for (const std::string& object : constants_) {
        std::string resource = t.prefix + object + t.suffix;
        declare_resource(resource);
        out += fmt::format("  (ResourceUsage (Usage {} 1) (Param {} {}))\n", chimp_name(resource), t.param, object);
      }
    }
  }

  void declare_resource(const std::string& name) {
    if (resource_set_.insert(chimp_name(name)).second) resources_.push_back(chimp_name(name));
  }

  void write_method(const shop::Method& method, std::string& out) {
    std::string name = term_text(lisp::car(method.head));
    note_predicate(method.head, lisp::length(method.head) - 1);
    if (method.branches.size() > 1)
      warn(fmt::format("{}: {} if-then-else branches become alternative methods", name, method.branches.size()));
    for (const shop::Branch& branch : method.branches) {
      out += fmt::format("# {} branch {}\n(:method\n", lisp::print(method.head), lisp::print(branch.name));
      SchemaWriter schema(constants_, out);
      out += fmt::format("  (Head {})\n", schema.atom(method.head));
      Conjunction pre = read_conjunction(branch.precondition);
      for (const auto& d : pre.dropped) warn(fmt::format("{}: precondition {} dropped", name, d));
      for (size_t i = 0; i < pre.atoms.size(); ++i) {
        note_predicate(pre.atoms[i], lisp::length(pre.atoms[i]) - 1);
        out += fmt::format("  (Pre p{} {})\n", i + 1, schema.atom(pre.atoms[i]));
      }
      FlatTasks tasks = flatten(read_task_list(branch.task_list, branch.loc));
      for (size_t i = 0; i < tasks.tasks.size(); ++i) {
        note_predicate(tasks.tasks[i], lisp::length(tasks.tasks[i]) - 1);
        out += fmt::format("  (Sub s{} {})\n", i + 1, schema.atom(tasks.tasks[i]));
      }
      for (auto [a, b] : tasks.precedences) {
        out += fmt::format("  (Ordering s{} s{})\n", a + 1, b + 1);
        out += fmt::format("  (Constraint Before(s{},s{}))\n", a + 1, b + 1);
      }
      schema.finish();
      out += ")\n\n";
    }
  }

  std::string domain_header() const {
    std::string out = fmt::format("# Translated from the SHOP2 domain {} by shopchimp translate.\n",
                                  lisp::symbol_name(Value::symbol(domain_.name)));
    for (const auto& w : warnings_) out += fmt::format("# warning: {}\n", w);
    out += fmt::format("(HybridHTNDomain {})\n(MaxArgs {})\n\n(PredicateSymbols\n",
                       chimp_name(lisp::symbol_name(Value::symbol(domain_.name))), std::max<size_t>(max_args_, 1));
    for (const auto& p : predicates_) out += fmt::format("  {}\n", p);
    out += ")\n\n";
    for (const auto& r : resources_) out += fmt::format("(Resource {} 1)\n", r);
    if (!resources_.empty()) out += "\n";
    return out;
  }

  std::string problem_text() {
    std::string out = fmt::format("# Translated from the SHOP2 problem {} by shopchimp translate.\n(Problem\n\n",
                                  lisp::symbol_name(Value::symbol(problem_.name)));
    FlatTasks tasks = flatten(read_task_list(problem_.tasks, problem_.loc));
    for (Value task : tasks.tasks)
      for (Value arg : ListRange(lisp::cdr(task))) {
        if (is_variable(arg))
          throw Error(fmt::format("problem task {} has a variable argument", lisp::print(task)), problem_.loc);
        constants_.insert(term_text(arg));
      }
    out += "(ArgumentSymbols\n ";
    for (const auto& c : constants_) out += " " + c;
    out += "\n  n)\n\n";
    size_t id = 0;
    for (Value atom : problem_.state) {
      ++id;
      out += fmt::format("(Fluent f{} {}({}))\n(Constraint Release[0,0](f{}))\n", id, term_text(lisp::car(atom)),
                         ground_args(atom), id);
    }
    out += "\n";
    for (size_t i = 0; i < tasks.tasks.size(); ++i)
      out += fmt::format("(Task t{} {}({}))\n", i + 1, term_text(lisp::car(tasks.tasks[i])), ground_args(tasks.tasks[i]));
    for (auto [a, b] : tasks.precedences)
      out += fmt::format("(Ordering t{} t{})\n(Constraint Before(t{},t{}))\n", a + 1, b + 1, a + 1, b + 1);
    out += ")\n";
    return out;
  }

  static std::string ground_args(Value atom) {
    std::string out;
    for (Value arg : ListRange(lisp::cdr(atom))) {
      if (!out.empty()) out += ' ';
      out += term_text(arg);
    }
    return out;
  }

  const shop::Domain& domain_;
  const shop::Problem& problem_;
  const TranslationOptions& options_;
  std::vector<std::string> warnings_;
  std::vector<std::string> predicates_;
  std::set<std::string> predicate_set_;
  std::vector<std::string> resources_;
  std::set<std::string> resource_set_;
  std::set<std::string> constants_;  // sorted: deterministic ArgumentSymbols
  size_t max_args_ = 0;
};

}  // namespace

ChimpTranslation translate_shop_to_chimp(const shop::Domain& domain, const shop::Problem& problem,
                                         const TranslationOptions& options) {
  return Translator(domain, problem, options).run();
}

}  // namespace sc::translators
