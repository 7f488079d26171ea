;;; Clear a table with two mugs.  mug1 and mug2 stand on the two placing areas of the
;;; north side of table1; the robot parks on the open floor.  Everything goes to the
;;; restaurant counter.
;;;
;;; Expected first plan (20 steps, expected/clear-table-1.plan):
;;;   drive to table1 north, manipulation pose, observe + pick mug2 with the right arm,
;;;   observe + pick mug1 with the left arm -> back out, carry posture, torso middle,
;;;   drive to the counter, manipulation pose, place mug2, place mug1 -> nothing is left
;;;   on the table, the recursion ends.  Objects and arms are bound in method
;;;   preconditions through axioms with several conjuncts (object_on_table, hand_free):
;;;   SHOP3 solves such a body as an AND and prepends the answers of each solution, so
;;;   the enumeration runs against state order: mug2 before mug1, rightArm1 first.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'clear-table-1 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit floorAreaTamsRestaurant1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
            (CNT 0)
            (Instance Mug mug1) (Instance On onMug1Init) (hasPhysicalEntity onMug1Init mug1) (hasArea onMug1Init placingAreaWestLeftTable1)
            (Instance Mug mug2) (Instance On onMug2Init) (hasPhysicalEntity onMug2Init mug2) (hasArea onMug2Init placingAreaEastRightTable1)
            ))
  '((clear_table table1 counter1)))
