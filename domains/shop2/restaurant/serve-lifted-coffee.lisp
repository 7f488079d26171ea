;;; Serve a coffee from the counter without committing to a mug (lifting, thesis 3.4.6).
;;; Two mugs stand on the counter; which one the robot will find there is unknown at
;;; planning time.  Both are replaced by the placeholder LIFTEDMUG0 (named after the
;;; step counter, 0 when the method is applied), which is then served; at execution the
;;; observation in the grasp binds it to a mug actually seen.
;;;
;;; Expected first plan (21 steps, expected/serve-lifted-coffee.plan):
;;;   create the placeholder on the counter area, lift mug2, lift mug1 (object_at is
;;;   an axiom with several conjuncts: against state order, see clear-table-1) -> then
;;;   the 18 steps of serve-coffee-1 with LIFTEDMUG0 in place of mug1.
;;;
;;; Needs world.lisp loaded first: the state is the shared world followed by the
;;; atoms below, in this order.
(make-problem 'serve-lifted-coffee 'restaurant
  (append *restaurant-world*
          '(
            ;; --- robot state: the fluent individuals of the start (names end in Init)
            (Instance RobotAt robotAtInit) (hasRobot robotAtInit trixi1) (hasArea robotAtInit floorAreaTamsRestaurant1)
            (hasArmPosture leftArm1 armPostureLeftInit) (Instance ArmTuckedPosture armPostureLeftInit)
            (hasArmPosture rightArm1 armPostureRightInit) (Instance ArmTuckedPosture armPostureRightInit)
            (hasTorsoPosture torso1 torsoPostureInit) (Instance TorsoDownPosture torsoPostureInit)
            (CNT 0)
            (Instance Mug mug1) (Instance On onMug1Init) (hasPhysicalEntity onMug1Init mug1) (hasArea onMug1Init placingAreaEastRightCounter1)
            (Instance Mug mug2) (Instance On onMug2Init) (hasPhysicalEntity onMug2Init mug2) (hasArea onMug2Init placingAreaEastRightCounter1)
            (Instance Guest guest1) (Instance At atGuest1Init) (hasPhysicalEntity atGuest1Init guest1) (hasArea atGuest1Init sittingAreaWestTable2)
            ))
  '((serve_coffee_from_counter guest1 counter1)))
