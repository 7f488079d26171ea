#include <gtest/gtest.h>

#include "eval_helpers.hpp"

using sc::lisp::Interpreter;
using sc::lisp::testing::eval_error;
using sc::lisp::testing::eval_text;

namespace {

// Each expected string is what SBCL 2.2 prints for the form (checked by hand from the CL
// contagion rules and SBCL's float printer).
struct Case {
  const char* form;
  const char* sbcl;
};

void expect_all(std::initializer_list<Case> cases) {
  Interpreter in;
  for (const Case& c : cases) EXPECT_EQ(eval_text(in, c.form), c.sbcl) << c.form;
}

}  // namespace

TEST(LispNumbers, ContagionLikeSbcl) {
  expect_all({{"(+ 3 2.5d0 1 3 1/2 1.0)", "11.0d0"},
              {"(/ 1 3)", "1/3"},
              {"(/ 6 3)", "2"},
              {"(/ 6 4)", "3/2"},
              {"(* 1.0 3)", "3.0"},
              {"(* 1.5 2)", "3.0"},
              {"(+ 1 2.5d0)", "3.5d0"},
              {"(+ 1/2 1/3)", "5/6"},
              {"(* 2/3 3/2)", "1"},
              {"(- 1/2 1/2)", "0"},
              {"(+ 0.1 0.2)", "0.3"},
              {"(+ 0.1d0 0.2d0)", "0.30000000000000004d0"},
              {"(+ 5 0.01L0)", "5.01d0"},
              {"(/ 1.0 4)", "0.25"},
              {"(- 7)", "-7"},
              {"(/ 2)", "1/2"},
              {"(+)", "0"},
              {"(*)", "1"},
              {"(+ 2147483647 1)", "2147483648"},
              {"(1+ 1.5)", "2.5"},
              {"(1- 1/2)", "-1/2"},
              {"(abs -3/4)", "3/4"},
              {"(abs -2.5d0)", "2.5d0"}});
}

TEST(LispNumbers, FunctionsLikeSbcl) {
  expect_all({{"(sqrt 2)", "1.4142135"},
              {"(sqrt 4)", "2.0"},
              {"(sqrt 2d0)", "1.4142135623730951d0"},
              {"(sqrt 1/4)", "0.5"},
              {"(float 1/3)", "0.33333334"},
              {"(float 1 1d0)", "1.0d0"},
              {"(float 2.5d0)", "2.5d0"},
              {"(float (/ 10 4))", "2.5"},
              {"(coerce 1/4 'double-float)", "0.25d0"},
              {"(coerce 2 'float)", "2.0"},
              {"(floor 7 2)", "3"},
              {"(floor -7 2)", "-4"},
              {"(ceiling 7 2)", "4"},
              {"(truncate -7 2)", "-3"},
              {"(round 5 2)", "2"},
              {"(round 7 2)", "4"},
              {"(round 2.5)", "2"},
              {"(round 3.5)", "4"},
              {"(floor 2.5)", "2"},
              {"(floor 7/2)", "3"},
              {"(fround 2.5)", "2.0"},
              {"(ffloor 7 2)", "3.0"},
              {"(mod -7 2)", "1"},
              {"(rem -7 2)", "-1"},
              {"(mod 5.5 2)", "1.5"},
              {"(expt 2 10)", "1024"},
              {"(expt 2 -1)", "1/2"},
              {"(expt 2.0 3)", "8.0"},
              {"(expt 2 0.5)", "1.4142135"},
              {"(expt 2/3 2)", "4/9"},
              {"(expt 2 100)", "1267650600228229401496703205376"},
              {"(max 1 2.0)", "2.0"},
              {"(max 3 2.0)", "3"},
              {"(min 1/2 0.75)", "1/2"},
              {"(max 1 5 3)", "5"},
              {"most-positive-fixnum", "4611686018427387903"},
              {"(+ most-positive-fixnum most-positive-fixnum)", "9223372036854775806"},
              {"(< (+ most-positive-fixnum 1) most-positive-fixnum)", "NIL"},
              {"(gcd 12 18)", "6"},
              {"(evenp 4)", "T"},
              {"(oddp 4)", "NIL"}});
}

TEST(LispNumbers, ComparisonsAcrossTypes) {
  expect_all({{"(= 1 1.0)", "T"},
              {"(= 1/2 0.5)", "T"},
              {"(= 0.1 1/10)", "NIL"},
              {"(= 0.1 0.1d0)", "NIL"},
              {"(< 1/3 0.33333334)", "T"},
              {"(< 1 2 3)", "T"},
              {"(< 1 3 2)", "NIL"},
              {"(<= 1 1 2)", "T"},
              {"(>= 3 3.0 2)", "T"},
              {"(> 2.5d0 2)", "T"},
              {"(/= 1 2 3)", "T"},
              {"(/= 1 2 1)", "NIL"},
              {"(eql 1 1.0)", "NIL"},
              {"(eql 2.5d0 2.5d0)", "T"},
              {"(eql 1/2 1/2)", "T"},
              {"(equalp 1 1.0)", "T"},
              {"(zerop 0.0)", "T"},
              {"(plusp -1)", "NIL"},
              {"(minusp -1/2)", "T"},
              {"(numberp 'a)", "NIL"},
              {"(integerp 2.0)", "NIL"},
              {"(floatp 2.0)", "T"},
              {"(rationalp 1/2)", "T"}});
}

TEST(LispNumbers, ErrorsInsteadOfWrongValues) {
  Interpreter in;
  EXPECT_NE(eval_error(in, "(/ 1 0)").find("DIVISION-BY-ZERO"), std::string::npos);
  EXPECT_NE(eval_error(in, "(/ 1.0 0)").find("DIVISION-BY-ZERO"), std::string::npos);
  EXPECT_NE(eval_error(in, "(expt 10 40)").find("supported range"), std::string::npos);
  EXPECT_NE(eval_error(in, "(* most-positive-fixnum most-positive-fixnum most-positive-fixnum)").find("supported range"),
            std::string::npos);
  EXPECT_NE(eval_error(in, "(sqrt -1)").find("complex"), std::string::npos);
  EXPECT_NE(eval_error(in, "(expt 10.0 100)").find("FLOATING-POINT-OVERFLOW"), std::string::npos);
  EXPECT_NE(eval_error(in, "(+ 1 'a)").find("The value A is not of type NUMBER"), std::string::npos);
  EXPECT_NE(eval_error(in, "(< 1 \"x\")").find("is not of type REAL"), std::string::npos);
}
