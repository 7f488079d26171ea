#pragma once
// Generated RACE problems for the decomposition-check tests: the SHOP2 problem of
// `shopchimp generate race` and CHIMP's JSON plan of its strict translation.
#include <filesystem>
#include <string>
#include <vector>

#include "plan/plan.hpp"

namespace sc::test {

// The legacy SHOP2 RACE domain's folder in ../shared (tests skip when it is absent).
extern const std::string kRace;

struct RaceCase {
  std::filesystem::path dir;
  std::string problem;  // the SHOP2 problem file
  std::string plan;     // CHIMP's JSON plan of the strict translation
};

// Generates race-gGOALS-sSEED into a fresh test folder and plans its strict translation.
RaceCase race_case(int goals, int seed);

// The plan's SHOP2 steps (not the translation's !!NOT helpers) in earliest-start order.
std::vector<int> real_steps(const plan::Plan& p);

}  // namespace sc::test
