#pragma once
// The restaurant the RACE problems are set in: one counter and two tables with their
// placing areas, the manipulation area the robot reaches each placing area from, and the
// pre-manipulation area in front of it. The names are those of the CHIMP RACE problems
// (thesis domain D.1), and the SHOP2 problems use the same names, so plans of both
// planners speak of the same places.
#include <string>
#include <vector>

namespace sc::generators {

struct PlacingArea {
  std::string name;
  std::string furniture;       // counter1, table1, table2
  std::string furniture_kind;  // Counter or Table
  std::string side;            // the manipulation area's side: East, North, South, West
  std::string manipulation;
  std::string pre_manipulation;
};

// The nine placing areas of the campaign world, in a fixed order.
const std::vector<PlacingArea>& race_placing_areas();

// Distinct pre-manipulation areas in first-use order (where the robot may start).
std::vector<std::string> race_pre_manipulation_areas();

}  // namespace sc::generators
