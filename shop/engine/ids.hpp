#pragma once
// Typed indices of the search's arenas: an index into one arena cannot be passed where an
// index into another is expected (Search::instantiate took five uint32_t meaning five things).
// A default-constructed id is the one "none" sentinel.
#include <cstdint>

namespace sc::shop::engine {

template <class Tag>
struct Id {
  uint32_t value = ~0u;
  constexpr Id() = default;
  constexpr explicit Id(uint32_t v) : value(v) {}
  [[nodiscard]] constexpr bool is_none() const { return value == ~0u; }
  friend constexpr bool operator==(Id, Id) = default;
};

using TemplateId = Id<struct TemplateTag>;  // into CompiledDomain::task_templates
using TaskId = Id<struct TaskTag>;          // into TaskNetwork::tasks
using TaskNodeId = Id<struct TaskNodeTag>;  // into TaskNetwork::nodes
using FrameBase = Id<struct FrameTag>;      // the first cell of a binding frame

}  // namespace sc::shop::engine
