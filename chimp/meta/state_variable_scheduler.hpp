#pragma once
// State-variable scheduling (thesis §5.2.2): the state fluents P(...) whose argument at the
// declared position is the declared value form one state variable, which has one value at a
// time. Two of them conflict when their earliest-start intervals overlap and their arguments
// cannot be unified (they would be two different values at once); the resolvers order them
// either way. As in the original, an argument position beyond the predicate's arity reads as
// the padding constant `n`, so `(StateVariable RobotAt 2 n)` makes all RobotAt fluents one
// variable.
#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class StateVariableScheduler : public search::MetaConstraint {
 public:
  StateVariableScheduler(std::string name, SymbolId predicate, uint32_t position, SymbolId value,
                         bool value_is_padding)
      : name_(std::move(name)), predicate_(predicate), position_(position), value_(value),
        value_is_padding_(value_is_padding) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;

 private:
  [[nodiscard]] bool member(const network::Network& net, const network::Fluent& f) const;

  std::string name_;
  SymbolId predicate_;
  uint32_t position_;  // 1-based
  SymbolId value_;
  bool value_is_padding_;
};

}  // namespace sc::chimp::meta
