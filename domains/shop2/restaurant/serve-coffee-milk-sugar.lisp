;;; Serve coffee with milk and sugar (the scenario of thesis 6.2.1).  mug1 (coffee) and
;;; milkPot1 stand on the restaurant counter.  Three sugar pots: sugarPot1 on the
;;; counter (35 s from the guest's table), sugarPot2 on table1 (20 s), sugarPot3 in the
;;; kitchen (150 s, too far: excluded by the (call <= ?seconds 120) test).  The
;;; :sort-by in serve_coffee_with_milk_and_sugar orders the candidates by driving time,
;;; so sugarPot2 is used although sugarPot1 comes first in the state.
;;;
;;; Expected first plan (41 steps, expected/serve-coffee-milk-sugar.plan):
;;;   drive to the counter, manipulation pose, observe + pick mug1 (left arm, the
;;;   first free arm in state order), observe + pick milkPot1 (right arm) -> carry both
;;;   to table2 south, manipulation pose, place mug1, place milkPot1 -> back out, tuck
;;;   arms and lower the torso (hands empty), drive to table1 south, manipulation pose,
;;;   observe + pick sugarPot2 (right arm) -> carry it to table2, place it -> look at
;;;   the guest.
(defproblem serve-coffee-milk-sugar restaurant
  (
   ;; --- the robot: two arms, torso, a tray mounted on the base
   (Instance Robot trixi1)
   (Instance Arm leftArm1) (hasGripper leftArm1 leftGripper1)
   (Instance Arm rightArm1) (hasGripper rightArm1 rightGripper1)
   (Instance Torso torso1)
   (Instance TrayArea trayArea1) (hasTrayArea trixi1 trayArea1)
   ;; --- open floor where the robot parks
   (Instance FloorArea floorAreaTamsRestaurant1)
   ;; --- counter1: the restaurant counter, reached from its east side
   (Instance Counter counter1)
   (hasPlacingArea counter1 placingAreaEastRightCounter1)
   (Instance PlacingArea placingAreaEastRightCounter1)
   (hasManipulationArea placingAreaEastRightCounter1 manipulationAreaEastCounter1)
   (Instance ManipulationArea manipulationAreaEastCounter1)
   (hasPreManipulationArea manipulationAreaEastCounter1 preManipulationAreaEastCounter1)
   (Instance PreManipulationArea preManipulationAreaEastCounter1)
   ;; --- counter2: the kitchen counter down the corridor
   (Instance Counter counter2)
   (hasPlacingArea counter2 placingAreaWestCounter2)
   (Instance PlacingArea placingAreaWestCounter2)
   (hasManipulationArea placingAreaWestCounter2 manipulationAreaWestCounter2)
   (Instance ManipulationArea manipulationAreaWestCounter2)
   (hasPreManipulationArea manipulationAreaWestCounter2 preManipulationAreaWestCounter2)
   (Instance PreManipulationArea preManipulationAreaWestCounter2)
   ;; --- table1: the north side reaches the WestLeft and EastRight placing areas,
   ;;     the south side WestRight and EastLeft; guests sit west and east
   (Instance Table table1)
   (hasPlacingArea table1 placingAreaWestLeftTable1) (Instance PlacingArea placingAreaWestLeftTable1)
   (hasManipulationArea placingAreaWestLeftTable1 manipulationAreaNorthTable1)
   (hasPlacingArea table1 placingAreaEastRightTable1) (Instance PlacingArea placingAreaEastRightTable1)
   (hasManipulationArea placingAreaEastRightTable1 manipulationAreaNorthTable1)
   (Instance ManipulationArea manipulationAreaNorthTable1)
   (hasPreManipulationArea manipulationAreaNorthTable1 preManipulationAreaNorthTable1)
   (Instance PreManipulationArea preManipulationAreaNorthTable1)
   (hasPlacingArea table1 placingAreaWestRightTable1) (Instance PlacingArea placingAreaWestRightTable1)
   (hasManipulationArea placingAreaWestRightTable1 manipulationAreaSouthTable1)
   (hasPlacingArea table1 placingAreaEastLeftTable1) (Instance PlacingArea placingAreaEastLeftTable1)
   (hasManipulationArea placingAreaEastLeftTable1 manipulationAreaSouthTable1)
   (Instance ManipulationArea manipulationAreaSouthTable1)
   (hasPreManipulationArea manipulationAreaSouthTable1 preManipulationAreaSouthTable1)
   (Instance PreManipulationArea preManipulationAreaSouthTable1)
   (Instance SittingArea sittingAreaWestTable1) (hasServingArea sittingAreaWestTable1 placingAreaWestRightTable1)
   (Instance SittingArea sittingAreaEastTable1) (hasServingArea sittingAreaEastTable1 placingAreaEastRightTable1)
   ;; --- table2: the north side reaches the WestLeft and EastRight placing areas,
   ;;     the south side WestRight and EastLeft; guests sit west and east
   (Instance Table table2)
   (hasPlacingArea table2 placingAreaWestLeftTable2) (Instance PlacingArea placingAreaWestLeftTable2)
   (hasManipulationArea placingAreaWestLeftTable2 manipulationAreaNorthTable2)
   (hasPlacingArea table2 placingAreaEastRightTable2) (Instance PlacingArea placingAreaEastRightTable2)
   (hasManipulationArea placingAreaEastRightTable2 manipulationAreaNorthTable2)
   (Instance ManipulationArea manipulationAreaNorthTable2)
   (hasPreManipulationArea manipulationAreaNorthTable2 preManipulationAreaNorthTable2)
   (Instance PreManipulationArea preManipulationAreaNorthTable2)
   (hasPlacingArea table2 placingAreaWestRightTable2) (Instance PlacingArea placingAreaWestRightTable2)
   (hasManipulationArea placingAreaWestRightTable2 manipulationAreaSouthTable2)
   (hasPlacingArea table2 placingAreaEastLeftTable2) (Instance PlacingArea placingAreaEastLeftTable2)
   (hasManipulationArea placingAreaEastLeftTable2 manipulationAreaSouthTable2)
   (Instance ManipulationArea manipulationAreaSouthTable2)
   (hasPreManipulationArea manipulationAreaSouthTable2 preManipulationAreaSouthTable2)
   (Instance PreManipulationArea preManipulationAreaSouthTable2)
   (Instance SittingArea sittingAreaWestTable2) (hasServingArea sittingAreaWestTable2 placingAreaWestRightTable2)
   (Instance SittingArea sittingAreaEastTable2) (hasServingArea sittingAreaEastTable2 placingAreaEastRightTable2)
   ;; --- robot state: the fluent individuals of the start (names end in Init)
   (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit floorAreaTamsRestaurant1)
   (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
   (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
   (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
   (CNT 0)
   (Instance Mug mug1) (Instance On onMug1Init) (hasPhysicalEntity onMug1Init mug1) (hasArea onMug1Init placingAreaEastRightCounter1)
   (Instance MilkPot milkPot1) (Instance On onMilkPot1Init) (hasPhysicalEntity onMilkPot1Init milkPot1) (hasArea onMilkPot1Init placingAreaEastRightCounter1)
   (Instance SugarPot sugarPot1) (Instance On onSugarPot1Init) (hasPhysicalEntity onSugarPot1Init sugarPot1) (hasArea onSugarPot1Init placingAreaEastRightCounter1)
   (Instance SugarPot sugarPot2) (Instance On onSugarPot2Init) (hasPhysicalEntity onSugarPot2Init sugarPot2) (hasArea onSugarPot2Init placingAreaEastLeftTable1)
   (Instance SugarPot sugarPot3) (Instance On onSugarPot3Init) (hasPhysicalEntity onSugarPot3Init sugarPot3) (hasArea onSugarPot3Init placingAreaWestCounter2)
   (Instance Guest guest1) (Instance At atGuest1Init) (hasPhysicalEntity atGuest1Init guest1) (hasArea atGuest1Init sittingAreaWestTable2)
   ;; --- driving times between pre-manipulation areas in seconds (lookup table)
   (travelTime preManipulationAreaSouthTable2 preManipulationAreaEastCounter1 35) (travelTime preManipulationAreaEastCounter1 preManipulationAreaSouthTable2 35)
   (travelTime preManipulationAreaSouthTable2 preManipulationAreaSouthTable1 20) (travelTime preManipulationAreaSouthTable1 preManipulationAreaSouthTable2 20)
   (travelTime preManipulationAreaSouthTable2 preManipulationAreaNorthTable1 25) (travelTime preManipulationAreaNorthTable1 preManipulationAreaSouthTable2 25)
   (travelTime preManipulationAreaSouthTable2 preManipulationAreaWestCounter2 150) (travelTime preManipulationAreaWestCounter2 preManipulationAreaSouthTable2 150)
   (travelTime preManipulationAreaSouthTable2 preManipulationAreaNorthTable2 15) (travelTime preManipulationAreaNorthTable2 preManipulationAreaSouthTable2 15)
  )
  ((serve_coffee_with_milk_and_sugar guest1)))
