;;; Serve one coffee.  The robot parks on the open floor with tucked arms and lowered
;;; torso; mug1 stands on the restaurant counter; guest1 sits west of table2 and is
;;; served on placingAreaWestRightTable2 (reached from the south side of table2).
;;;
;;; Expected first plan (18 steps, expected/serve-coffee-1.plan):
;;;   drive to the counter (no pose change needed) -> torso up, untuck, both arms to
;;;   the side, blind approach -> observe the counter area, pick mug1 with the left
;;;   arm (move_object takes the first free arm with :first; hand_free is an axiom
;;;   with two conjuncts, which SHOP3 solves as an AND, all solutions in state order,
;;;   so leftArm1 comes first) -> back out, carry posture, torso middle, drive to
;;;   table2 south -> torso up, both arms to the side, blind approach -> place mug1 ->
;;;   look at the guest.
;;;
;;; This problem is self-contained (a plain defproblem with the whole world); the
;;; others share world.lisp and are built with make-problem.
(defproblem serve-coffee-1 restaurant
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
   (Instance Guest guest1) (Instance At atGuest1Init) (hasPhysicalEntity atGuest1Init guest1) (hasArea atGuest1Init sittingAreaWestTable2)
  )
  ((serve_coffee_to_guest guest1)))
