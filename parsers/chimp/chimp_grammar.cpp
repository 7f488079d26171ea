// Spirit X3 grammar of CHIMP .ddl / .pdl files. The whole grammar lives in this one file
// because X3 instantiations are expensive to compile; the rest of the project sees only the
// plain structs of chimp_syntax.hpp.
//
// Lexical rules: s-expressions; `#` starts a comment up to the end of the line (anywhere);
// names are [A-Za-z0-9!_][A-Za-z0-9!_-]* (problems use numerals such as `1` as constants);
// variables are ?name; numbers are decimal integers.
// Keywords are matched as whole words, so `(Fluent` and `(FluentResourceUsage` differ, and
// the element keyword `(Type ?v T)` is told from the predicate `Type(...)` by position.
#include <boost/spirit/home/x3.hpp>

#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "parsers/chimp/chimp_syntax.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers::chimp {
namespace {
struct keyword_parser;
}
}  // namespace sc::parsers::chimp

// Error messages name what was expected: a semantic action is described by the parser it
// wraps (X3 would print its mangled type), a keyword by its spelling.
namespace boost::spirit::x3 {
template <typename Subject, typename Action>
struct get_info<action<Subject, Action>> {
  using result_type = std::string;
  std::string operator()(const action<Subject, Action>& p) const { return what(p.subject); }
};
}  // namespace boost::spirit::x3

namespace sc::parsers::chimp {
namespace {

namespace x3 = boost::spirit::x3;
using Iterator = const char*;

// Turns parser positions into SourceLocs of the file being read. Every rule asks for the
// location of its first token, mostly at or just after the previous one, so the line of the
// last answer is tried before a binary search.
class Locator {
 public:
  Locator(uint32_t file, std::string_view text) : file_(file), begin_(text.data()) {
    starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(static_cast<uint32_t>(i + 1));
  }

  [[nodiscard]] SourceLoc at(Iterator where) const {
    auto offset = static_cast<uint32_t>(where - begin_);
    bool in_hint = starts_[hint_] <= offset &&
                   (hint_ + 1 == starts_.size() || offset < starts_[hint_ + 1]);
    if (!in_hint)
      hint_ = static_cast<size_t>(std::upper_bound(starts_.begin(), starts_.end(), offset) -
                                  starts_.begin()) - 1;
    return SourceLoc{file_, static_cast<uint32_t>(hint_ + 1), offset - starts_[hint_] + 1};
  }

 private:
  uint32_t file_;
  Iterator begin_;
  std::vector<uint32_t> starts_;  // offset of the first byte of each line
  mutable size_t hint_ = 0;
};
struct locator_tag;

// `here` records the position of the next token (in Boost 1.74 _where(ctx) is [current,
// end of input)) as the location of the rule's attribute.
// (Rules with semantic actions hand no attribute to on_success handlers, so locations are
// set from inside the rule.)
const auto here = x3::eps[([](auto& ctx) {
  x3::_val(ctx).loc = x3::get<locator_tag>(ctx).at(x3::_where(ctx).begin());
})];

// ---- semantic-action helpers: assign or append the parsed value to a member of the rule's
// attribute. Rules with actions do not synthesise their attribute automatically.
template <auto Member>
struct set_f {
  template <typename Context>
  void operator()(const Context& ctx) const {
    x3::_val(ctx).*Member = x3::_attr(ctx);
  }
};
template <auto Member>
struct push_f {
  template <typename Context>
  void operator()(const Context& ctx) const {
    (x3::_val(ctx).*Member).push_back(x3::_attr(ctx));
  }
};
template <auto Member>
inline constexpr set_f<Member> store{};
template <auto Member>
inline constexpr push_f<Member> append{};

template <auto Member, auto Value>
struct assign_constant_f {
  template <typename Context>
  void operator()(const Context& ctx) const {
    x3::_val(ctx).*Member = Value;
  }
};
template <auto Member, auto Value>
inline constexpr assign_constant_f<Member, Value> mark{};

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '!' || c == '_' || c == '-';
}

// A keyword as a whole word: "Fluent" must not match the start of "FluentResourceUsage".
struct keyword_parser : x3::parser<keyword_parser> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;
  const char* word;
  explicit constexpr keyword_parser(const char* w) : word(w) {}

  template <typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, const Iterator& last, const Context& context, RContext&,
             Attribute&) const {
    x3::skip_over(first, last, context);
    Iterator at = first;
    for (const char* w = word; *w != '\0'; ++w, ++at)
      if (at == last || *at != *w) return false;
    if (at != last && is_name_char(*at)) return false;
    first = at;
    return true;
  }
};
keyword_parser kw(const char* word) { return keyword_parser(word); }

// Blanks and `#` comments, consumed as one run per call (X3 calls the skipper before every
// token, so this is the innermost loop of the reader).
struct blank_parser : x3::parser<blank_parser> {
  using attribute_type = x3::unused_type;
  static const bool has_attribute = false;

  template <typename Context, typename RContext, typename Attribute>
  bool parse(Iterator& first, const Iterator& last, const Context&, RContext&,
             Attribute&) const {
    Iterator at = first;
    while (at != last) {
      char c = *at;
      if (c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++at;
      } else if (c == '#') {
        while (at != last && *at != '\n') ++at;
      } else {
        break;
      }
    }
    bool consumed = at != first;
    first = at;
    return consumed;
  }
};
const blank_parser skipper{};

// ---- rule declarations ------------------------------------------------------------------
#define SC_RULE(name, type, description) \
  struct name##_id;                      \
  const x3::rule<name##_id, type> name = description;

SC_RULE(name, Name, "name")
SC_RULE(number, Number, "integer")
SC_RULE(variable, Term, "variable (?name)")
SC_RULE(term, Term, "argument (?variable or constant)")
SC_RULE(integer_term, Term, "integer argument (?variable or integer)")
SC_RULE(atom, Atom, "fluent Name(args...)")
SC_RULE(integer_args, std::vector<Term>, "integer arguments (...)")
SC_RULE(bound, Bound, "bound (integer or INF)")
SC_RULE(bound_pair, BoundPair, "bounds [lo,hi]")
SC_RULE(constraint, Constraint, "(Constraint ...)")
SC_RULE(relation_args, Constraint, "relation arguments (a) or (a,b)")
SC_RULE(pre, Labeled, "(Pre ...)")
SC_RULE(add, Labeled, "(Add ...)")
SC_RULE(sub, Labeled, "(Sub ...)")
SC_RULE(del, Del, "(Del ...)")
SC_RULE(ordering, Ordering, "(Ordering ...)")
SC_RULE(restriction, Restriction, "(Values/NotValues/Type/NotType ...)")
SC_RULE(var_different, VarDifferent, "(VarDifferent ...)")
SC_RULE(param, Param, "(Param position constant)")
SC_RULE(usage, ResourceUsage, "(Usage resource amount)")
SC_RULE(resource_usage, ResourceUsage, "(ResourceUsage ...)")
SC_RULE(fluent_resource_usage, FluentResourceUsage, "(FluentResourceUsage ...)")
SC_RULE(integer_constraint, IntegerConstraint, "(IC ...)")
SC_RULE(relation_operator, std::string, "integer relation (= != < > <= >=)")
SC_RULE(arithmetic_operator, std::string, "integer operator (= != < > <= >= + - * /)")
SC_RULE(head, Head, "(Head ...)")
SC_RULE(schema, Schema, "(:operator ...) or (:method ...)")
SC_RULE(resource, Resource, "(Resource ...)")
SC_RULE(state_variable, StateVariable, "(StateVariable ...)")
SC_RULE(domain, DomainFile, "domain")
SC_RULE(instances, Instances, "(Instances ...)")
SC_RULE(problem, ProblemFile, "(Problem ...)")
#undef SC_RULE

// Rules that never match: used after an opening parenthesis whose keyword no alternative
// accepted, so the error names what was allowed there.
struct operator_element_id;
struct method_element_id;
struct domain_element_id;
struct problem_element_id;
struct top_level_end_id;
struct problem_end_id;
const x3::rule<operator_element_id> operator_element =
    "operator element (Head, Pre, Add, Del, Values, NotValues, Type, NotType, VarDifferent, "
    "Constraint, ResourceUsage, IC)";
const x3::rule<method_element_id> method_element =
    "method element (Head, Pre, Sub, Ordering, Values, NotValues, Type, NotType, "
    "VarDifferent, Constraint, ResourceUsage, IC)";
const x3::rule<domain_element_id> domain_element =
    "domain element (HybridHTNDomain, MaxArgs, MaxIntegerArgs, PredicateSymbols, Resource, "
    "StateVariable, FluentResourceUsage, :operator, :method)";
const x3::rule<problem_element_id> problem_element =
    "problem element (ArgumentSymbols, Instances, Fluent, Task, Constraint, Ordering)";
const x3::rule<top_level_end_id> top_level_end = "'(' or end of file";
const x3::rule<problem_end_id> problem_end = "end of file after (Problem ...)";
const auto never = x3::eps(false);
const auto operator_element_def = never;
const auto method_element_def = never;
const auto domain_element_def = never;
const auto problem_element_def = never;
const auto top_level_end_def = x3::eoi;
const auto problem_end_def = x3::eoi;

// ---- lexical rules -----------------------------------------------------------------------
const auto name_chars = x3::raw[(x3::alnum | x3::char_("!_")) >> *(x3::alnum | x3::char_("!_-"))];
const auto set_text = [](auto& ctx) {
  const auto& range = x3::_attr(ctx);
  x3::_val(ctx).text.assign(range.begin(), range.end());
};
const auto name_def = here >> x3::lexeme[name_chars][set_text];
const auto number_def = here >> x3::long_long[store<&Number::value>];
const auto variable_def =
    here >> x3::lexeme['?' >> name_chars][set_text] >> x3::eps[mark<&Term::kind, Term::Kind::Variable>];
const auto term_def = here >> (variable[([](auto& ctx) { x3::_val(ctx) = x3::_attr(ctx); })] |
                      x3::lexeme[name_chars][set_text]);
const auto integer_term_def = here >> (variable[([](auto& ctx) { x3::_val(ctx) = x3::_attr(ctx); })] |
                              (x3::long_long[store<&Term::value>] >>
                               x3::eps[mark<&Term::kind, Term::Kind::Integer>]));
// The integer argument list is optional and does not commit: `P(?a)` followed by another
// element's '(' backtracks, so the error names the missing ')' of the enclosing element.
const auto integer_args_def =
    x3::lit('(') >> *integer_term[([](auto& ctx) { x3::_val(ctx).push_back(x3::_attr(ctx)); })] >>
    ')';
const auto atom_def = here >> name[store<&Atom::predicate>] >> '(' > *term[append<&Atom::args>] >
                      ')' > -integer_args[store<&Atom::integer_args>];

// ---- temporal constraints ----------------------------------------------------------------
const auto bound_def = here >> (x3::long_long[store<&Bound::value>] |
                       kw("INF")[mark<&Bound::infinite, true>]);
const auto bound_pair_def = here >> x3::lit('[') > bound[store<&BoundPair::lo>] > ',' >
                            bound[store<&BoundPair::hi>] > ']';
const auto relation_args_def = here >> x3::lit('(') > name[append<&Constraint::args>] >
                               -(x3::lit(',') > name[append<&Constraint::args>]) > ')';
const auto constraint_def =
    here >> x3::lit('(') >> kw("Constraint") > name[store<&Constraint::relation>] >
    *bound_pair[append<&Constraint::bounds>] >
    relation_args[([](auto& ctx) { x3::_val(ctx).args = x3::_attr(ctx).args; })] > ')';

// ---- schema elements ---------------------------------------------------------------------
const auto labeled_tail = [](const char* keyword) {
  return here >> x3::lit('(') >> kw(keyword) > name[store<&Labeled::label>] > atom[store<&Labeled::atom>] >
         ')';
};
const auto pre_def = labeled_tail("Pre");
const auto add_def = labeled_tail("Add");
const auto sub_def = labeled_tail("Sub");
const auto del_def = here >> x3::lit('(') >> kw("Del") > name[store<&Del::label>] > ')';
const auto ordering_def = here >> x3::lit('(') >> kw("Ordering") > name[store<&Ordering::first>] >
                          name[store<&Ordering::second>] > ')';
const auto restriction_kind =
    kw("Values")[mark<&Restriction::kind, Restriction::Kind::Values>] |
    kw("NotValues")[mark<&Restriction::kind, Restriction::Kind::NotValues>] |
    kw("Type")[mark<&Restriction::kind, Restriction::Kind::Type>] |
    kw("NotType")[mark<&Restriction::kind, Restriction::Kind::NotType>];
// Type must be followed by a variable here; `Type(` is a predicate and never an element.
const auto restriction_def = here >> x3::lit('(') >> restriction_kind >
                             variable[store<&Restriction::variable>] >
                             name[append<&Restriction::symbols>] > *name[append<&Restriction::symbols>] > ')';
const auto var_different_def = here >> x3::lit('(') >> kw("VarDifferent") >
                               variable[store<&VarDifferent::first>] >
                               variable[store<&VarDifferent::second>] > ')';
const auto param_def = here >> x3::lit('(') >> kw("Param") > number[store<&Param::position>] >
                       name[store<&Param::value>] > ')';
const auto usage_def = here >> x3::lit('(') >> kw("Usage") > name[store<&ResourceUsage::resource>] >
                       number[store<&ResourceUsage::amount>] > ')';
const auto resource_usage_def =
    here >> x3::lit('(') >> kw("ResourceUsage") >
    ((name[store<&ResourceUsage::resource>] > number[store<&ResourceUsage::amount>]) |
     (usage[([](auto& ctx) {
        x3::_val(ctx).resource = x3::_attr(ctx).resource;
        x3::_val(ctx).amount = x3::_attr(ctx).amount;
      })] > *param[append<&ResourceUsage::params>])) > ')';
const auto fluent_resource_usage_def =
    here >> x3::lit('(') >> kw("FluentResourceUsage") >
    usage[([](auto& ctx) {
      x3::_val(ctx).resource = x3::_attr(ctx).resource;
      x3::_val(ctx).amount = x3::_attr(ctx).amount;
    })] > x3::lit('(') > kw("Fluent") > name[store<&FluentResourceUsage::predicate>] > ')' >
    *param[append<&FluentResourceUsage::params>] > ')';
const auto relation_operator_def =
    x3::string("!=") | x3::string("<=") | x3::string(">=") | x3::string("=") |
    x3::string("<") | x3::string(">");
const auto arithmetic_operator_def =
    relation_operator | x3::string("+") | x3::string("-") | x3::string("*") | x3::string("/");
// The optional second operator turns `?x op a` into `?x op ?a arith b`.
const auto integer_constraint_def =
    here >> x3::lit('(') >> kw("IC") > variable[store<&IntegerConstraint::left>] >
    relation_operator[store<&IntegerConstraint::relation>] >
    integer_term[store<&IntegerConstraint::right>] >
    -(arithmetic_operator[([](auto& ctx) {
        auto& ic = x3::_val(ctx);
        ic.middle = ic.right;
        ic.arithmetic = x3::_attr(ctx);
      })] > integer_term[store<&IntegerConstraint::right>]) > ')';
const auto head_def = here >> x3::lit('(') >> kw("Head") > atom[store<&Head::atom>] > ')';

const auto common_element = head[append<&Schema::heads>] | pre[append<&Schema::preconditions>] |
                            constraint[append<&Schema::constraints>] |
                            restriction[append<&Schema::restrictions>] |
                            var_different[append<&Schema::differences>] |
                            resource_usage[append<&Schema::resource_usages>] |
                            integer_constraint[append<&Schema::integer_constraints>];
const auto operator_elements =
    *(common_element | add[append<&Schema::effects>] | del[append<&Schema::deletions>] |
      (x3::lit('(') > operator_element));
const auto method_elements =
    *(common_element | sub[append<&Schema::subtasks>] | ordering[append<&Schema::orderings>] |
      (x3::lit('(') > method_element));
const auto schema_def =
    here >> x3::lit('(') >>
    ((kw(":operator")[mark<&Schema::is_operator, true>] > -number[store<&Schema::weight>] >
      operator_elements) |
     (kw(":method")[mark<&Schema::is_operator, false>] > -number[store<&Schema::weight>] >
      method_elements)) > ')';

// ---- domain file -------------------------------------------------------------------------
const auto resource_def = here >> x3::lit('(') >> kw("Resource") > name[store<&Resource::name>] >
                          number[store<&Resource::capacity>] > ')';
const auto state_variable_def = here >> x3::lit('(') >> kw("StateVariable") >
                                name[store<&StateVariable::predicate>] >
                                number[store<&StateVariable::position>] >
                                +name[append<&StateVariable::values>] > ')';
const auto domain_item =
    schema[append<&DomainFile::schemas>] | resource[append<&DomainFile::resources>] |
    state_variable[append<&DomainFile::state_variables>] |
    fluent_resource_usage[append<&DomainFile::fluent_resource_usages>] |
    (x3::lit('(') >> kw("HybridHTNDomain") > name[append<&DomainFile::names>] > ')') |
    (x3::lit('(') >> kw("MaxArgs") > number[append<&DomainFile::max_args>] > ')') |
    (x3::lit('(') >> kw("MaxIntegerArgs") > number[append<&DomainFile::max_integer_args>] > ')') |
    (x3::lit('(') >> kw("PredicateSymbols") > *name[append<&DomainFile::predicate_symbols>] >
     ')') |
    (x3::lit('(') > domain_element);
const auto domain_def = here >> x3::eps > *domain_item > top_level_end;

// ---- problem file ------------------------------------------------------------------------
const auto instances_def = here >> x3::lit('(') >> kw("Instances") > name[store<&Instances::type>] >
                           *name[append<&Instances::objects>] > ')';
const auto problem_labeled = [](const char* keyword) {
  return here >> x3::lit('(') >> kw(keyword) > name[store<&Labeled::label>] > atom[store<&Labeled::atom>] >
         ')';
};
struct fluent_id;
struct task_id;
const x3::rule<fluent_id, Labeled> fluent = "(Fluent ...)";
const x3::rule<task_id, Labeled> task = "(Task ...)";
const auto fluent_def = problem_labeled("Fluent");
const auto task_def = problem_labeled("Task");
const auto problem_item =
    (x3::lit('(') >> kw("ArgumentSymbols") > *name[append<&ProblemFile::argument_symbols>] >
     ')') |
    instances[append<&ProblemFile::instances>] | fluent[append<&ProblemFile::fluents>] |
    task[append<&ProblemFile::tasks>] | constraint[append<&ProblemFile::constraints>] |
    ordering[append<&ProblemFile::orderings>] | (x3::lit('(') > problem_element);
const auto problem_def = here >> x3::lit('(') > kw("Problem") > *problem_item > ')' > problem_end;

BOOST_SPIRIT_DEFINE(name, number, variable, term, integer_term, atom, integer_args, bound, bound_pair,
                    constraint, relation_args, pre, add, sub, del, ordering, restriction,
                    var_different, param, usage, resource_usage, fluent_resource_usage,
                    integer_constraint, relation_operator, arithmetic_operator, head, schema,
                    resource, state_variable, domain, instances,
                    problem, fluent, task, operator_element, method_element, domain_element,
                    problem_element, top_level_end, problem_end)

// ---- error reporting ---------------------------------------------------------------------
Iterator skip_blanks(Iterator where, Iterator end) {
  x3::unused_type unused;
  skipper.parse(where, end, unused, unused, unused);
  return where;
}

// Characters of a token for "but found ...": names, variables and keywords like :method.
bool is_word_char(char c) { return is_name_char(c) || c == '?' || c == ':'; }

// The token at `where`, for "but found ...".
std::string describe_found(Iterator where, Iterator end) {
  if (where == end) return "end of file";
  if (!is_word_char(*where)) return fmt::format("'{}'", *where);
  Iterator stop = where;
  while (stop != end && is_word_char(*stop) && stop - where < 40) ++stop;
  return fmt::format("'{}'", std::string_view(where, static_cast<size_t>(stop - where)));
}

// Names and numbers are ASCII, and Spirit's character classes assert on any other byte: a
// byte >= 0x80 outside a `#` comment is refused before parsing. (No token contains '#', so
// every '#' starts a comment.)
void refuse_non_ascii(const std::string& text, const Locator& locator) {
  bool comment = false;
  for (const char& c : text) {
    if (c == '#') comment = true;
    if (c == '\n') comment = false;
    const auto byte = static_cast<unsigned char>(c);
    if (!comment && byte >= 0x80)
      throw Error(fmt::format("unexpected non-ASCII byte 0x{:02X}: names and numbers are ASCII (other text "
                              "belongs in # comments)",
                              byte),
                  locator.at(&c));
  }
}

template <typename Grammar, typename Ast>
void run(uint32_t file, const Grammar& grammar, Ast& ast) {
  const std::string& text = SourceManager::global().file(file).text;
  Iterator first = text.data();
  Iterator last = first + text.size();
  Locator locator(file, text);
  ast.file = file;
  refuse_non_ascii(text, locator);
  try {
    bool ok = x3::phrase_parse(first, last, x3::with<locator_tag>(locator)[grammar], skipper,
                               ast);
    Iterator at = skip_blanks(first, last);
    if (!ok || at != last)
      throw Error(fmt::format("unexpected {}", describe_found(at, last)), locator.at(at));
  } catch (const x3::expectation_failure<Iterator>& failure) {
    Iterator at = skip_blanks(failure.where(), last);
    // An unnamed composite parser reports its C++ type as `which`: no use to a reader.
    std::string expected = failure.which().find("boost") == std::string::npos ? failure.which() : "another element";
    throw Error(fmt::format("expected {} but found {}", expected, describe_found(at, last)), locator.at(at));
  }
}

}  // namespace
}  // namespace sc::parsers::chimp

namespace boost::spirit::x3 {
template <>
struct get_info<sc::parsers::chimp::keyword_parser> {
  using result_type = std::string;
  std::string operator()(const sc::parsers::chimp::keyword_parser& p) const {
    return std::string("'") + p.word + "'";
  }
};
}  // namespace boost::spirit::x3

namespace sc::parsers::chimp {

DomainFile parse_domain(uint32_t file) {
  DomainFile ast;
  run(file, domain, ast);
  return ast;
}

ProblemFile parse_problem(uint32_t file) {
  ProblemFile ast;
  run(file, problem, ast);
  return ast;
}

}  // namespace sc::parsers::chimp
