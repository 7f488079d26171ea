#pragma once
// Compiles the loader's normalised Domain into the engine's CompiledDomain.
#include "shop/engine/compiled.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::engine {

// Compiles `domain` (adds the implicit !!inop operator). Throws sc::Error at the location of
// a malformed schema.
CompiledDomain compile_domain(const Domain& domain, Evaluator& evaluator);

// A problem's task list as a template over a frame of its variables (normally none).
struct CompiledTasks {
  uint32_t root = 0;
  uint32_t nslots = 0;
};
// Into the search's own arrays: the compiled domain is not written.
CompiledTasks compile_problem_tasks(SearchArrays& arrays, Value tasks, SourceLoc loc, Evaluator& evaluator);

}  // namespace sc::shop::engine
