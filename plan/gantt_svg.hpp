#pragma once
// Gantt charts of the earliest-start schedule as standalone SVG. One lane per resource, in
// order of first use; an action is drawn in every lane it occupies, and actions without
// resources share the lane "unassigned" at the bottom. Actions that overlap within one lane
// get stacked rows, so nothing hides anything. Colours follow the operator name, with a
// colour key below the charts. Plans without time windows are drawn with their serial
// unit-duration schedule. Every action rectangle has class="action" and a <title> tooltip.
// Plans with state-variable timelines (CHIMP) get a section "state variables" below the
// resource lanes, on the same axis: one lane (class="state-lane") per variable, whose
// values are labelled rectangles (class="segment", dashed class="segment-open" past their
// earliest end while they still hold at the end of the plan) under a thin strip of the
// actions that set or end them (class="change"). Same input, same bytes.
#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan {

// Text for XML/HTML: '&', '<', '>', '"' and '\'' as entities (also used by the campaign report).
std::string xml_escape(std::string_view text);

// One plan; `title` (may be empty) is printed above the chart.
std::string gantt_svg(const Plan& plan, const std::string& title = "");
// Several plans (e.g. serial SHOP, post-passed SHOP, CHIMP) stacked top to bottom on one
// common time axis, so their makespans compare at a glance.
std::string gantt_comparison_svg(const std::vector<const Plan*>& plans,
                                 const std::string& title = "");

}  // namespace sc::plan
