;;; Move an object between tables.  The robot stands at the pre-manipulation area north
;;; of table1 (arms tucked, torso down) in front of pepperMill1; the mill has to go to
;;; placingAreaEastLeftTable2 (south side of table2).
;;;
;;; Expected first plan (16 steps, expected/move-object-1.plan):
;;;   already near: torso up, untuck, both arms to the side, blind approach -> observe,
;;;   pick with the left arm -> back out, carry posture, torso middle, drive to table2
;;;   south -> torso up, both arms to the side, blind approach -> place.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'move-object-1 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit preManipulationAreaNorthTable1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
            (CNT 0)
            (Instance PepperMill pepperMill1) (Instance On onPepperMill1Init) (hasPhysicalEntity onPepperMill1Init pepperMill1) (hasArea onPepperMill1Init placingAreaWestLeftTable1)
            ))
  '((move_object pepperMill1 placingAreaEastLeftTable2)))
