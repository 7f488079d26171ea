#include "generators/race_world.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace sc::generators {

namespace {

// "table1" -> "Table1": the area names spell the furniture capitalised.
std::string capitalised(std::string word) {
  if (!word.empty()) word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
  return word;
}

// The robot reaches a placing area from the manipulation area on its furniture's side, and
// stands in the pre-manipulation area in front of that: both names follow from the side.
PlacingArea placing_area(std::string name, std::string furniture, std::string kind, std::string side) {
  std::string manipulation = "manipulationArea" + side + capitalised(furniture);
  std::string pre = "preM" + manipulation.substr(1);
  return {std::move(name), std::move(furniture), std::move(kind), std::move(side), std::move(manipulation),
          std::move(pre)};
}

}  // namespace

const std::vector<PlacingArea>& race_placing_areas() {
  // The counter's second placing area (placingAreaEastRightCounterOS1) is left out: the
  // thesis's move-duration table makes every drive there take 9000 s.
  static const std::vector<PlacingArea> areas = {
      placing_area("placingAreaEastRightCounter1", "counter1", "Counter", "East"),
      placing_area("placingAreaWestLeftTable1", "table1", "Table", "North"),
      placing_area("placingAreaEastRightTable1", "table1", "Table", "North"),
      placing_area("placingAreaEastLeftTable1", "table1", "Table", "South"),
      placing_area("placingAreaWestRightTable1", "table1", "Table", "South"),
      placing_area("placingAreaNorthLeftTable2", "table2", "Table", "East"),
      placing_area("placingAreaSouthRightTable2", "table2", "Table", "East"),
      placing_area("placingAreaNorthRightTable2", "table2", "Table", "West"),
      placing_area("placingAreaSouthLeftTable2", "table2", "Table", "West"),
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
