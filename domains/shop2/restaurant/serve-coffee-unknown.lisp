;;; Serve a coffee when no coffee mug is known.  The robot parks on the open floor; the
;;; world model holds no mug.  The method drives to the first counter in state order
;;; (counter1), where the robot's perception can update the world model, and asks the
;;; executive to plan the task again.
;;;
;;; Expected first plan (2 steps, expected/serve-coffee-unknown.plan):
;;;   drive to the counter's pre-manipulation area -> !replan of the same task.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'serve-coffee-unknown 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit floorAreaTamsRestaurant1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
            (CNT 0)
            (Instance Guest guest1) (Instance At atGuest1Init) (hasPhysicalEntity atGuest1Init guest1) (hasArea atGuest1Init sittingAreaWestTable2)
            ))
  '((serve_coffee_to_guest guest1)))
