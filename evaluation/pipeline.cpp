#include "evaluation/pipeline.hpp"

namespace sc::evaluation {

std::string outcome_word(Outcome outcome) {
  switch (outcome) {
    case Outcome::Plan: return "ok";
    case Outcome::NoPlan: return "no-plan";
    case Outcome::Limit: return "limit";
    case Outcome::Error: return "error";
    case Outcome::Unavailable: return "unavailable";
  }
  return "error";
}

std::string validity_word(Validity validity) {
  switch (validity) {
    case Validity::Yes: return "yes";
    case Validity::No: return "no";
    case Validity::Unchecked: return "-";
  }
  return "-";
}

std::string PipelineResult::status() const {
  std::string word = outcome_word(outcome);
  if (outcome == Outcome::Plan || detail.empty()) return word;
  return word + ": " + detail;
}

}  // namespace sc::evaluation
