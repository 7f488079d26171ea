#pragma once
// One fuzz input through a reader, shared by the libFuzzer targets (fuzz/*_fuzz.cpp) and by
// the test that replays every saved finding in every build (tests/fuzz_regression). Each
// returns when the input is read, refused with an sc::Error or stopped by a search limit;
// anything else escaping, a crash or a sanitizer report is a finding.
#include <string_view>

namespace sc::fuzz {

// The Lisp reader, the SHOP loader (top-level forms run in the interpreter), the domain
// checks and a short search of every problem the input defines.
void shop_loader_input(std::string_view text);

// The CHIMP .ddl reader and model builder; the text after a line "%%" is read as a .pdl
// problem of that domain.
void chimp_reader_input(std::string_view text);

}  // namespace sc::fuzz
