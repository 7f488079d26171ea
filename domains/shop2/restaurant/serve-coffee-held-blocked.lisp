;;; Serve a coffee the robot already holds, to a table whose approach is blocked.
;;; The robot stands at the counter's pre-manipulation area holding mug1 in its left
;;; hand (arms in carry posture, torso middle); a waiter stands in the pre-manipulation
;;; area south of table2.
;;;
;;; Expected first plan (8 steps, expected/serve-coffee-held-blocked.plan):
;;;   the held-object method of move_object skips fetching; the driving pose is
;;;   already right -> wait until the target area is free, drive there -> torso up,
;;;   both arms to the side, blind approach -> place mug1 with the left arm -> look at
;;;   the guest.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'serve-coffee-held-blocked 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit preManipulationAreaEastCounter1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmCarryPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmCarryPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoMiddlePosture torsoPostureInit)
            (CNT 0)
            (Instance Mug mug1)
            (Instance Holding holdingInit) (hasArm holdingInit leftArm1) (hasPassiveObject holdingInit mug1)
            (Instance Guest guest1) (Instance At atGuest1Init) (hasPhysicalEntity atGuest1Init guest1) (hasArea atGuest1Init sittingAreaWestTable2)
            (Instance Person waiter1) (Instance At atWaiter1Init) (hasPhysicalEntity atWaiter1Init waiter1) (hasArea atWaiter1Init preManipulationAreaSouthTable2)
            ))
  '((serve_coffee_to_guest guest1)))
