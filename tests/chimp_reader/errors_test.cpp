// Broken inputs, each reported as "file:line:col: error: ..." at the offending datum, plus the
// non-fatal findings that are warnings (see docs/chimp-input.md for the policy).
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/chimp_reader/test_support.hpp"

namespace sc::chimp {
namespace {

using testing::domain_error;
using testing::domain_from_text;
using testing::problem_error;
using testing::problem_from_text;

// Line 1-2 of every domain below; the element under test starts on line 3.
const std::string kHeader =
    "(HybridHTNDomain T) (MaxArgs 2)\n"
    "(PredicateSymbols At !go go r) (Resource arm 1)\n";

std::string op(const std::string& body) { return kHeader + "(:operator\n" + body + ")\n"; }

TEST(ChimpErrors, UnbalancedParentheses) {
  EXPECT_EQ(domain_error("open.ddl", kHeader + "(:operator (Head !go(?x))\n (Pre p1 At(?x))\n"),
            "open.ddl:5:1: error: expected ')' but found end of file");
  // op() closes the operator right after the body, so the fourth ')' is one too many.
  EXPECT_EQ(domain_error("close.ddl", op(" (Head !go(?x)))")),
            "close.ddl:4:17: error: expected '(' or end of file but found ')'");
  EXPECT_EQ(domain_error("atom.ddl", op(" (Head !go(?x)\n (Pre p1 At(?x))")),
            "atom.ddl:5:2: error: expected ')' but found '('");
}

// A restriction without values named Spirit's parser type ("expected N5boost6spirit...").
TEST(ChimpErrors, ARestrictionNeedsAValue) {
  EXPECT_EQ(domain_error("values.ddl", op(" (Head !go(?x))\n (Values ?x)")),
            "values.ddl:5:12: error: expected name but found ')'");
}

// Found by fuzzing: a UTF-8 name reached an assertion of Spirit's ASCII character classes.
TEST(ChimpErrors, NonAsciiBytesOutsideCommentsAreRefused) {
  EXPECT_EQ(domain_error("utf8.ddl", kHeader + "(Resource caf\xC3\xA9 1)\n"),
            "utf8.ddl:3:14: error: unexpected non-ASCII byte 0xC3: names and numbers are ASCII (other text belongs "
            "in # comments)");
  const Domain d = domain_from_text("utf8-ok.ddl", kHeader);
  EXPECT_EQ(problem_error("utf8.pdl", "(Problem\n (Fluent f0 At(\xFF)))\n", d),
            "utf8.pdl:2:16: error: unexpected non-ASCII byte 0xFF: names and numbers are ASCII (other text belongs "
            "in # comments)");
  // In a comment any byte is fine.
  EXPECT_NO_THROW(domain_from_text("comment.ddl", kHeader + "# caf\xC3\xA9 \xFF\n(Resource cafe 1) # \xE2\x82\xAC\n"));
}

TEST(ChimpErrors, UnknownKeywords) {
  EXPECT_EQ(domain_error("kw.ddl", op(" (Head !go(?x))\n (Prec p1 At(?x))")),
            "kw.ddl:5:3: error: expected operator element (Head, Pre, Add, Del, Values, "
            "NotValues, Type, NotType, VarDifferent, Constraint, ResourceUsage, IC) but found "
            "'Prec'");
  // Sub belongs to methods only.
  EXPECT_EQ(domain_error("sub.ddl", op(" (Head !go(?x))\n (Sub s1 go(?x))")),
            "sub.ddl:5:3: error: expected operator element (Head, Pre, Add, Del, Values, "
            "NotValues, Type, NotType, VarDifferent, Constraint, ResourceUsage, IC) but found "
            "'Sub'");
  EXPECT_EQ(domain_error("top.ddl", kHeader + "# comment\n  (Operator (Head !go(?x)))\n"),
            "top.ddl:4:4: error: expected domain element (HybridHTNDomain, MaxArgs, "
            "MaxIntegerArgs, PredicateSymbols, Resource, StateVariable, FluentResourceUsage, "
            ":operator, :method) but found 'Operator'");
  // Keywords are whole words: (Fluent is not the start of (FluentResourceUsage.
  EXPECT_EQ(domain_error("word.ddl", kHeader + "(ResourceUsages arm 1)\n"),
            "word.ddl:3:2: error: expected domain element (HybridHTNDomain, MaxArgs, "
            "MaxIntegerArgs, PredicateSymbols, Resource, StateVariable, FluentResourceUsage, "
            ":operator, :method) but found 'ResourceUsages'");
}

TEST(ChimpErrors, BadBounds) {
  EXPECT_EQ(domain_error("order.ddl", op(" (Head !go(?x))\n (Constraint Duration[10,5](task))")),
            "order.ddl:5:22: error: Duration: bound group 1 [10,5] has lower bound above upper "
            "bound");
  EXPECT_EQ(domain_error("inf.ddl", op(" (Head !go(?x))\n (Constraint Duration [INF,INF](task))")),
            "inf.ddl:5:23: error: Duration: bound group 1 [INF,INF] has lower bound INF; expected "
            "a number");
  EXPECT_EQ(domain_error("strict.ddl",
                         op(" (Head !go(?x))\n (Pre p1 At(?x))\n (Constraint Before[0,INF](p1,task))")),
            "strict.ddl:6:20: error: Before: bound group 1 [0,INF] needs a lower bound of at "
            "least 1");
  EXPECT_EQ(domain_error("count.ddl", op(" (Head !go(?x))\n (Constraint Duration[1,2][3,4](task))")),
            "count.ddl:5:22: error: Duration takes exactly 1 [lo,hi] bound group(s), found 2");
  EXPECT_EQ(domain_error("comma.ddl", op(" (Head !go(?x))\n (Constraint Duration[1 INF](task))")),
            "comma.ddl:5:25: error: expected ',' but found 'INF'");
  EXPECT_EQ(domain_error("word.ddl", op(" (Head !go(?x))\n (Constraint Duration[1,infinite](task))")),
            "word.ddl:5:25: error: expected bound (integer or INF) but found 'infinite'");
}

TEST(ChimpErrors, UnknownRelationAndWrongArity) {
  auto message = domain_error("rel.ddl", op(" (Head !go(?x))\n (Constraint Beforee(task,task))"));
  EXPECT_TRUE(message.starts_with("rel.ddl:5:14: error: unknown temporal relation 'Beforee'; "
                                  "expected one of: Before, Meets,"))
      << message;
  EXPECT_EQ(domain_error("unary.ddl",
                         op(" (Head !go(?x))\n (Pre p1 At(?x))\n (Constraint Duration[1,2](task,p1))")),
            "unary.ddl:6:28: error: Duration relates one interval: expected (a) but found 2 "
            "argument(s)");
  EXPECT_EQ(domain_error("binary.ddl", op(" (Head !go(?x))\n (Constraint Meets(task))")),
            "binary.ddl:5:20: error: Meets relates two intervals: expected (a,b) but found 1 "
            "argument(s)");
  EXPECT_EQ(domain_error("label.ddl", op(" (Head !go(?x))\n (Constraint Meets(task,e9))")),
            "label.ddl:5:25: error: expected task or the label of a Pre or Add but found "
            "unknown label 'e9'");
}

TEST(ChimpErrors, HeadsAndLabels) {
  EXPECT_EQ(domain_error("nohead.ddl", kHeader + "(:method 3\n (Pre p1 At(?x)))\n"),
            "nohead.ddl:3:1: error: method has no (Head ...); expected exactly one");
  EXPECT_EQ(domain_error("twohead.ddl", op(" (Head !go(?x))\n (Head !go(?y))")),
            "twohead.ddl:5:2: error: operator has a second (Head ...); expected exactly one");
  EXPECT_EQ(domain_error("del.ddl", op(" (Head !go(?x))\n (Add e1 At(?x))\n (Del e1)")),
            "del.ddl:6:7: error: (Del e1): negative effects must be preconditions; expected the "
            "label of a Pre");
  EXPECT_EQ(domain_error("dup.ddl", op(" (Head !go(?x))\n (Pre p1 At(?x))\n (Add p1 At(?x))")),
            "dup.ddl:6:7: error: label 'p1' is used twice in this operator");
  EXPECT_EQ(domain_error("ord.ddl", kHeader +
                                        "(:method (Head go(?x)) (Pre p1 At(?x)) (Sub s1 !go(?x))\n"
                                        " (Ordering p1 s1))\n"),
            "ord.ddl:4:12: error: (Ordering ...) orders subtasks; expected the label of a Sub "
            "but found 'p1'");
}

TEST(ChimpErrors, DeclarationsAndArity) {
  EXPECT_EQ(domain_error("noargs.ddl", "(HybridHTNDomain T)\n(PredicateSymbols At)\n"),
            "noargs.ddl:1:1: error: the domain has no (MaxArgs k); expected one");
  EXPECT_EQ(domain_error("arity.ddl", op(" (Head !go(?x))\n (Pre p1 At(?x ?y ?z))")),
            "arity.ddl:5:10: error: At has 3 arguments but MaxArgs is 2");
  EXPECT_EQ(domain_error("fru.ddl", kHeader + "(FluentResourceUsage (Usage hand 1) (Fluent At))\n"),
            "fru.ddl:3:29: error: FluentResourceUsage: expected a resource declared with "
            "(Resource ...) but found 'hand'");
  EXPECT_EQ(domain_error("param.ddl",
                         kHeader + "(FluentResourceUsage (Usage arm 1) (Fluent At) (Param 3 r))\n"),
            "param.ddl:3:55: error: Param: expected an argument position from 1 to MaxArgs (2) "
            "but found 3");
  EXPECT_EQ(domain_error("taskparam.ddl",
                         op(" (Head !go(?x))\n (ResourceUsage (Usage arm 1) (Param 2 r))")),
            "taskparam.ddl:5:31: error: Param 2: the task !go has only 1 argument(s)");
  EXPECT_EQ(domain_error("sv.ddl", kHeader + "(StateVariable At 0 r)\n"),
            "sv.ddl:3:19: error: StateVariable: expected an argument position from 1 to MaxArgs "
            "(2) but found 0");
  EXPECT_EQ(domain_error("res.ddl", kHeader + "(Resource arm 2)\n"),
            "res.ddl:3:11: error: resource 'arm' is declared twice");
  EXPECT_EQ(domain_error("cap.ddl", kHeader + "(Resource hand 0)\n"),
            "cap.ddl:3:16: error: resource 'hand': expected a capacity of at least 1 but found 0");
}

bool warned(const std::vector<Warning>& warnings, uint32_t line, uint32_t column,
            const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(), [&](const Warning& w) {
    return w.loc.line == line && w.loc.column == column &&
           w.message.find(part) != std::string::npos;
  });
}

TEST(ChimpErrors, WarningsKeepTheDomainUsable) {
  Domain d = domain_from_text(
      "warn.ddl", op(" (Head !go(?x))\n"
                     " (Pre p1 Near(?x))\n"
                     " (Values ?unused r)\n"
                     " (ResourceUsage hand 1)\n"
                     " (ResourceUsage arm 1)"));
  EXPECT_TRUE(warned(d.warnings, 5, 10, "predicate 'Near' is not declared"));
  EXPECT_TRUE(warned(d.warnings, 6, 10, "?unused, which occurs in no fluent"));
  EXPECT_TRUE(warned(d.warnings, 7, 17, "resource 'hand' is not declared"));
  EXPECT_EQ(d.warnings.size(), 3u);
  ASSERT_EQ(d.operators.size(), 1u);
  ASSERT_EQ(d.operators[0].resource_usages.size(), 1u);  // only the declared one
  EXPECT_EQ(d.operators[0].resource_usages[0].resource, 0u);
}

TEST(ChimpErrors, CommentsIntegerArgumentsAndIC) {
  Domain d = domain_from_text(
      "ints.ddl",
      "# leading comment\n"
      "(HybridHTNDomain T) # after code\n"
      "(MaxArgs 1) (MaxIntegerArgs 2)\n"
      "(PredicateSymbols Fuel # inside a list\n"
      "  !refuel)\n"
      "(:operator 2 (Head !refuel(?tank)(?old ?new))\n"
      "  (Pre p1 Fuel(?tank)(?old 0))  (Add e1 Fuel(?tank)(?new 0)) (Del p1)\n"
      "  (IC ?new = ?old + 10) (IC ?old < 50)\n"
      "  (Constraint Before [1, INF] ( task , e1 ))\n"
      "  (Constraint At[0,5][10,INF](task)) (Constraint Forever(e1)))\n");
  ASSERT_EQ(d.operators.size(), 1u);
  const Schema& s = d.operators[0];
  EXPECT_EQ(s.weight, 2);
  EXPECT_EQ(s.head.integer_args.size(), 2u);
  EXPECT_EQ(s.preconditions[0].fluent.integer_args[1].kind, Term::Kind::Integer);
  EXPECT_EQ(s.variables, (std::vector<std::string>{"tank", "old", "new"}));
  ASSERT_EQ(s.integer_constraints.size(), 2u);
  EXPECT_EQ(s.integer_constraints[0].relation, "=");
  ASSERT_TRUE(s.integer_constraints[0].middle.has_value());
  EXPECT_EQ(s.integer_constraints[0].middle->id, 1u);  // ?old
  EXPECT_EQ(s.integer_constraints[0].arithmetic, "+");
  EXPECT_EQ(s.integer_constraints[0].right.value, 10);
  EXPECT_FALSE(s.integer_constraints[1].middle.has_value());
  ASSERT_EQ(s.temporal.size(), 3u);
  EXPECT_EQ(s.temporal[1].relation, Relation::At);
  EXPECT_EQ(s.temporal[1].bounds, (std::vector<Bounds>{{0, 5}, {10, kInf}}));
  EXPECT_EQ(s.temporal[2].relation, Relation::Forever);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(domain_error("toomany.ddl",
                         "(MaxArgs 1) (PredicateSymbols F !a)\n(:operator (Head !a(?t)(?i)))\n"),
            "toomany.ddl:2:18: error: !a has 1 integer arguments but MaxIntegerArgs is 0");
}

const char* kSmallDomain =
    "(HybridHTNDomain T) (MaxArgs 2) (PredicateSymbols At go !go)\n"
    "(:method (Head go(?x)) (Pre p1 At(?x)) (Sub s1 !go(?x)))\n"
    "(:operator (Head !go(?x)) (Pre p1 At(?x)))\n";

TEST(ChimpErrors, ProblemErrors) {
  Domain d = domain_from_text("small.ddl", kSmallDomain);
  const std::string head = "(Problem\n(ArgumentSymbols a b)\n";
  EXPECT_EQ(problem_error("p1.pdl", head + "(Fluent f1 At(a))\n(Constraint Release[0,0](f2))\n)\n", d),
            "p1.pdl:4:26: error: expected the label of a Fluent or Task but found unknown label "
            "'f2'");
  EXPECT_EQ(problem_error("p2.pdl", head + "(Fluent f1 At(?x))\n)\n", d),
            "p2.pdl:3:15: error: (Fluent ...) must be ground: expected a constant but found ?x");
  EXPECT_EQ(problem_error("p3.pdl", head + "(Fluent f1 At(c))\n)\n", d),
            "p3.pdl:3:15: error: expected an argument symbol (ArgumentSymbols) but found 'c'");
  EXPECT_EQ(problem_error("p4.pdl",
                          head + "(Fluent f1 At(a))\n(Task t1 go(a))\n(Ordering f1 t1)\n)\n", d),
            "p4.pdl:5:11: error: (Ordering ...) orders tasks; expected the label of a Task but "
            "found Fluent 'f1'");
  EXPECT_EQ(problem_error("p5.pdl", head + "(Fluent x At(a))\n(Task x go(a))\n)\n", d),
            "p5.pdl:4:7: error: label 'x' names both a Fluent and a Task");
  EXPECT_EQ(problem_error("p6.pdl", "(Problem\n(Goal t1 go(a))\n)\n", d),
            "p6.pdl:2:2: error: expected problem element (ArgumentSymbols, Instances, Fluent, "
            "Task, Constraint, Ordering) but found 'Goal'");
  EXPECT_EQ(problem_error("p7.pdl", "(ArgumentSymbols a)\n", d),
            "p7.pdl:1:2: error: expected 'Problem' but found 'ArgumentSymbols'");
  EXPECT_EQ(problem_error("p8.pdl", head + "(Task t1 go(a))\n(Constraint Deadline[0,5](t1)\n)\n", d),
            "p8.pdl:6:1: error: expected ')' but found end of file");
  EXPECT_EQ(problem_error("p9.pdl", head + ")\n(Problem)\n", d),
            "p9.pdl:4:1: error: expected end of file after (Problem ...) but found '('");
}

TEST(ChimpErrors, ProblemWarnings) {
  Domain d = domain_from_text("small2.ddl", kSmallDomain);
  Problem p = problem_from_text("w.pdl",
                                "(Problem (ArgumentSymbols a b a)\n"
                                "(Instances Place a z)\n"
                                "(Fluent f1 Near(a)) (Task t1 fly(b))\n"
                                "(Task t2 go(?where)) (Constraint Before(t1,t2)))\n",
                                d);
  EXPECT_TRUE(warned(p.warnings, 1, 31, "'a' is listed twice"));
  EXPECT_TRUE(warned(p.warnings, 2, 20, "'z' of Place is not an argument symbol"));
  EXPECT_TRUE(warned(p.warnings, 3, 12, "predicate 'Near' is not declared"));
  EXPECT_TRUE(warned(p.warnings, 3, 30, "no operator or method of the domain has the head 'fly'"));
  EXPECT_EQ(p.warnings.size(), 4u);
  EXPECT_EQ(p.argument_symbols.size(), 2u);
  ASSERT_EQ(p.tasks.size(), 2u);
  EXPECT_EQ(p.tasks[1].variable_args, (std::vector<uint32_t>{0}));
  EXPECT_FALSE(p.tasks[1].is_ground());
  ASSERT_EQ(p.constraints.size(), 1u);
  EXPECT_EQ(p.constraints[0].from, (ProblemRef{ProblemRef::Kind::Task, 0}));
  EXPECT_EQ(p.constraints[0].to, (ProblemRef{ProblemRef::Kind::Task, 1}));
}

}  // namespace
}  // namespace sc::chimp
