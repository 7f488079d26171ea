#include "generators/race_world.hpp"

#include <algorithm>

namespace sc::generators {

const std::vector<PlacingArea>& race_placing_areas() {
  // The counter's second placing area (placingAreaEastRightCounterOS1) is left out: the
  // thesis's move-duration table makes every drive there take 9000 s.
  static const std::vector<PlacingArea> areas = {
      {"placingAreaEastRightCounter1", "counter1", "Counter", "East", "manipulationAreaEastCounter1",
       "preManipulationAreaEastCounter1"},
      {"placingAreaWestLeftTable1", "table1", "Table", "North", "manipulationAreaNorthTable1",
       "preManipulationAreaNorthTable1"},
      {"placingAreaEastRightTable1", "table1", "Table", "North", "manipulationAreaNorthTable1",
       "preManipulationAreaNorthTable1"},
      {"placingAreaEastLeftTable1", "table1", "Table", "South", "manipulationAreaSouthTable1",
       "preManipulationAreaSouthTable1"},
      {"placingAreaWestRightTable1", "table1", "Table", "South", "manipulationAreaSouthTable1",
       "preManipulationAreaSouthTable1"},
      {"placingAreaNorthLeftTable2", "table2", "Table", "East", "manipulationAreaEastTable2",
       "preManipulationAreaEastTable2"},
      {"placingAreaSouthRightTable2", "table2", "Table", "East", "manipulationAreaEastTable2",
       "preManipulationAreaEastTable2"},
      {"placingAreaNorthRightTable2", "table2", "Table", "West", "manipulationAreaWestTable2",
       "preManipulationAreaWestTable2"},
      {"placingAreaSouthLeftTable2", "table2", "Table", "West", "manipulationAreaWestTable2",
       "preManipulationAreaWestTable2"},
  };
  return areas;
}

std::vector<std::string> race_pre_manipulation_areas() {
  std::vector<std::string> out;
  for (const PlacingArea& a : race_placing_areas()) {
    if (std::find(out.begin(), out.end(), a.pre_manipulation) == out.end()) out.push_back(a.pre_manipulation);
  }
  return out;
}

}  // namespace sc::generators
