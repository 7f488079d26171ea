#pragma once
// A fuzz input that breaks a property the code promises (a plan a reader returns is
// consistent, what a writer writes reads back) is a finding like a crash: it leaves the
// entry as an exception that is not an sc::Error, which libFuzzer reports and the
// regression test fails on.
#include <stdexcept>
#include <string>

namespace sc::fuzz {

class InvariantBroken : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace sc::fuzz
