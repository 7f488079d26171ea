#pragma once
// One fuzz input through a reader, shared by the libFuzzer targets (fuzz/*_fuzz.cpp) and by
// the test that replays every saved finding in every build (tests/fuzz_regression). Each
// returns when the input is read, refused with an sc::Error or stopped by a search limit;
// anything else escaping (fuzz/invariant.hpp), a crash or a sanitizer report is a finding.
// Each releases what the input registered and consed (fuzz/input_scope.hpp).
#include <string_view>

namespace sc::fuzz {

// The Lisp reader, the SHOP loader (top-level forms run in the interpreter), the domain
// checks and a short search of every problem the input defines.
void shop_loader_input(std::string_view text);

// The CHIMP .ddl reader and model builder; the text after a line "%%" is read as a .pdl
// problem of that domain.
void chimp_reader_input(std::string_view text);

// Every plan reader (SHOP text and Lisp layouts, JSON of SHOP and CHIMP plans, IPC), each
// on the whole input and through the CLI's format detection; a plan read must be consistent
// and its JSON must read back (fuzz/plan_checks.hpp).
void plan_reader_input(std::string_view text);

// The execution model reader; the text after a line "%%" is a SHOP plan, scheduled
// serially and parallelised under the model as `shopchimp parallelize` does.
void execution_model_input(std::string_view text);

// The Lisp reader and evaluator on a small program, every top-level form run in a fresh
// interpreter with 50 ms for all of them.
void lisp_eval_input(std::string_view text);

}  // namespace sc::fuzz
