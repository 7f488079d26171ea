;;; Serve coffee with milk and sugar (the scenario of thesis 6.2.1).  mug1 (coffee) and
;;; milkPot1 stand on the restaurant counter.  Three sugar pots: sugarPot1 on the
;;; counter (35 s from the guest's table), sugarPot2 on table1 (20 s), sugarPot3 in the
;;; kitchen (150 s, too far: excluded by the (call <= ?seconds 120) test).  The
;;; :sort-by in serve_coffee_with_milk_and_sugar orders the candidates by driving time,
;;; so sugarPot2 is used although sugarPot1 comes first in the state.
;;;
;;; Expected first plan (41 steps, expected/serve-coffee-milk-sugar.plan):
;;;   drive to the counter, manipulation pose, observe + pick mug1 (right arm: see
;;;   clear-table-1), observe + pick milkPot1 (left arm) -> carry both
;;;   to table2 south, manipulation pose, place mug1, place milkPot1 -> back out, tuck
;;;   arms and lower the torso (hands empty), drive to table1 south, manipulation pose,
;;;   observe + pick sugarPot2 (left arm, :first) -> carry it to table2, place it -> look at
;;;   the guest.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'serve-coffee-milk-sugar 'restaurant
  (append *restaurant-world*
          '(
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
            ))
  '((serve_coffee_with_milk_and_sugar guest1)))
