;;; Carry a pepper mill on the tray (imagination scenario of thesis 3.4.6).  The robot
;;; parks on the open floor; pepperMill1 stands on the counter and has to go to
;;; placingAreaWestRightTable2.
;;;
;;; Expected first plan (21 steps, expected/move-object-on-tray.plan):
;;;   imagine the drive to table2 at slow and fast speed -> drive to the counter,
;;;   manipulation pose, observe + pick with the right arm (bound in the method
;;;   precondition, see clear-table-1) -> back out, put the mill on
;;;   the tray -> tuck arms, lower the torso, drive to table2 south -> torso up, both
;;;   arms to the side, take the mill from the tray -> blind approach, place it.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'move-object-on-tray 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit floorAreaTamsRestaurant1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
            (CNT 0)
            (Instance PepperMill pepperMill1) (Instance On onPepperMill1Init) (hasPhysicalEntity onPepperMill1Init pepperMill1) (hasArea onPepperMill1Init placingAreaEastRightCounter1)
            ))
  '((move_object_on_tray pepperMill1 placingAreaWestRightTable2)))
