;;; restaurant.lisp -- shopchimp's own SHOP2 domain for a PR2 waiter robot.
;;;
;;; Written for shopchimp from the description of the RACE restaurant scenario in
;;; Stock (2016), chapter 3.4: a PR2 ("trixi1") serves coffee to guests, fetches milk and
;;; sugar, clears tables and carries objects on a tray.  The modelling follows the
;;; thesis' conventions, the domain text, names of methods and axioms and all comments
;;; are our own.  docs/restaurant-domain.md explains the model in prose.
;;;
;;; State vocabulary (mirrors an OWL ontology, thesis 3.4.2): only two kinds of atoms,
;;;   (Instance <Class> <individual>)      e.g. (Instance Mug mug1)
;;;   (<property> <individual> <value>)    e.g. (hasArea onMug1Init placingAreaEastRightCounter1)
;;; Every changing fact is a *fluent individual* (RobotAt, On, Holding, arm and torso
;;; postures).  An action ends the old individual (delete list) and creates a new one
;;; whose name is built from the step counter (CNT i) by the axiom new_constant, so the
;;; executive can tell the fluents of different plan steps apart (thesis 3.4.3).
;;; Every operator reads (CNT ?cnt), deletes it and adds (CNT ?cnt+1): after a plan of
;;; n steps the state holds (CNT n).
;;;
;;; Geography: PreManipulationArea --(blind straight move)--> ManipulationArea, from
;;; which the arms reach the PlacingAreas of a table or counter.  A SittingArea (guest
;;; seat) is served on one PlacingArea (hasServingArea).  Only PreManipulationAreas are
;;; targets of ordinary navigation.
;;;
;;; Platform rules enforced by operator preconditions (so that a wrong method cannot
;;; produce an unsafe plan) and achieved by the pose methods:
;;;   - driving: arms tucked, or in carry posture while holding something;
;;;     torso down, or middle while holding something;
;;;   - grasping: robot in the ManipulationArea, torso up, both arms to the side;
;;;   - in a ManipulationArea the robot only grasps, places and looks: arm and torso
;;;     motions happen in the PreManipulationArea;
;;;   - the arms are never tucked while a gripper holds an object.
;;;
;;; Counter-based names never collide with the names of the initial fluents as long as
;;; problems name their initial fluents with a non-numeric suffix (robotAtInit, ...).

(defdomain restaurant
  (
   ;; ------------------------------------------------------------------------------
   ;; Counter and fresh names (thesis Listing 3.4, written in valid SHOP syntax)
   ;; ------------------------------------------------------------------------------

   ;; ?next is the step counter after this step.
   (:- (inc_cnt ?next ?cnt)
       ((assign ?next (+ '?cnt 1))))

   ;; A fresh individual name: prefix (usually the class) followed by the counter,
   ;; e.g. ROBOTAT4; the postfix variant distinguishes several fluents of one class
   ;; created by the same step, e.g. ARMCARRYPOSTURE7LEFTARM1.
   (:- (new_constant ?name ?prefix ?cnt)
       ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
   (:- (new_constant ?name ?prefix ?cnt ?postfix)
       ((assign ?name (intern (format nil "~A~A~A" '?prefix '?cnt '?postfix)))))

   ;; ------------------------------------------------------------------------------
   ;; Derived relations over the fluent individuals
   ;; ------------------------------------------------------------------------------

   (:- (same ?x ?x) ())
   (:- (different ?x ?y) ((not (same ?x ?y))))

   (:- (robot_at ?area)
       ((Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?area)))

   (:- (robot_in_manipulation_area)
       ((robot_at ?area) (Instance ManipulationArea ?area)))

   ;; The robot is in front of a table side: in its manipulation area or in the
   ;; pre-manipulation area just behind it.
   (:- (robot_near ?manArea ?preArea)
       ((robot_at ?manArea))
       ((robot_at ?preArea)))

   (:- (arm_posture ?arm ?postureClass)
       ((hasArmPosture ?arm ?posture) (Instance ?postureClass ?posture)))

   (:- (torso_posture ?postureClass)
       ((Instance Torso ?torso) (hasTorsoPosture ?torso ?posture)
        (Instance ?postureClass ?posture)))

   (:- (holding ?arm ?object)
       ((Instance Holding ?holding) (hasArm ?holding ?arm) (hasPassiveObject ?holding ?object)))

   (:- (hand_free ?arm)
       ((Instance Arm ?arm) (not (holding ?arm ?object))))

   (:- (object_at ?object ?area)
       ((Instance On ?on) (hasPhysicalEntity ?on ?object) (hasArea ?on ?area)))

   (:- (object_on_table ?object ?table)
       ((hasPlacingArea ?table ?placingArea) (object_at ?object ?placingArea)))

   ;; Where the robot has to stand to reach a placing area.
   (:- (reachable_from ?placingArea ?manArea ?preArea)
       ((hasManipulationArea ?placingArea ?manArea)
        (hasPreManipulationArea ?manArea ?preArea)))

   (:- (guest_seat ?guest ?sittingArea ?servingArea)
       ((Instance At ?at) (hasPhysicalEntity ?at ?guest) (hasArea ?at ?sittingArea)
        (Instance SittingArea ?sittingArea) (hasServingArea ?sittingArea ?servingArea)))

   ;; Somebody or something stands in the area (a guest waiting, a chair moved away).
   (:- (area_blocked ?area)
       ((Instance At ?at) (hasArea ?at ?area) (hasPhysicalEntity ?at ?obstacle)
        (Instance PreManipulationArea ?area)))

   ;; A coffee mug the waiter may bring: standing on a counter, or already in a hand.
   (:- (coffee_available ?mug)
       ((object_at ?mug ?area) (Instance Counter ?counter) (hasPlacingArea ?counter ?area))
       ((holding ?arm ?mug)))

   (:- (mugs_on_area ?area)
       ((object_at ?mug ?area) (Instance Mug ?mug)))

   ;; Axiom bodies are tried in order and the first satisfiable one wins.
   (:- (arm_safe_for_driving ?arm)
       ((arm_posture ?arm ArmTuckedPosture))
       ((arm_posture ?arm ArmCarryPosture)))

   (:- (torso_safe_for_driving)
       ((Instance Holding ?holding) (torso_posture TorsoMiddlePosture))
       ((not (Instance Holding ?holding)) (torso_posture TorsoDownPosture)))

   (:- (lookable ?point)
       ((Instance SittingArea ?point))
       ((Instance PlacingArea ?point)))

   ;; ------------------------------------------------------------------------------
   ;; Physical operators (one per ROS action of the PR2, thesis 3.4.3)
   ;; ------------------------------------------------------------------------------

   ;; Tuck or untuck each arm independently.  Never with an object in a gripper: the
   ;; tuck motion ignores held objects and would hit the base.
   (:operator (!tuck_arms ?leftGoal ?rightGoal)
     ((eval (member '?leftGoal '(ArmTuckedPosture ArmUnTuckedPosture)))
      (eval (member '?rightGoal '(ArmTuckedPosture ArmUnTuckedPosture)))
      (not (Instance Holding ?holding))
      (not (robot_in_manipulation_area))
      (hasArmPosture leftArm1 ?oldLeft) (Instance ?oldLeftClass ?oldLeft)
      (hasArmPosture rightArm1 ?oldRight) (Instance ?oldRightClass ?oldRight)
      (CNT ?cnt)
      (new_constant ?newLeft ?leftGoal ?cnt leftArm1)
      (new_constant ?newRight ?rightGoal ?cnt rightArm1)
      (inc_cnt ?next ?cnt))
     ((hasArmPosture leftArm1 ?oldLeft) (Instance ?oldLeftClass ?oldLeft)
      (hasArmPosture rightArm1 ?oldRight) (Instance ?oldRightClass ?oldRight)
      (CNT ?cnt))
     ((hasArmPosture leftArm1 ?newLeft) (Instance ?leftGoal ?newLeft)
      (hasArmPosture rightArm1 ?newRight) (Instance ?rightGoal ?newRight)
      (CNT ?next)))

   ;; One arm to the side of the body (the pose for grasping and placing).  The
   ;; controller cannot start from two tucked arms; untuck first.
   (:operator (!move_arm_to_side ?arm)
     ((Instance Arm ?arm)
      (not (robot_in_manipulation_area))
      (not ((arm_posture leftArm1 ArmTuckedPosture) (arm_posture rightArm1 ArmTuckedPosture)))
      (hasArmPosture ?arm ?old) (Instance ?oldClass ?old)
      (CNT ?cnt)
      (new_constant ?new ArmToSidePosture ?cnt ?arm)
      (inc_cnt ?next ?cnt))
     ((hasArmPosture ?arm ?old) (Instance ?oldClass ?old) (CNT ?cnt))
     ((hasArmPosture ?arm ?new) (Instance ArmToSidePosture ?new) (CNT ?next)))

   ;; Both arms into the raised carry posture used instead of tucking while holding
   ;; objects.  Needs the torso off its lowest position, or the held objects would
   ;; touch the base.  Every arm posture is replaced, whatever it was.
   (:operator (!move_arms_to_carryposture)
     ((not (robot_in_manipulation_area))
      (not (torso_posture TorsoDownPosture))
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((forall (?arm ?old ?oldClass)
              ((Instance Arm ?arm) (hasArmPosture ?arm ?old) (Instance ?oldClass ?old))
              ((hasArmPosture ?arm ?old) (Instance ?oldClass ?old)))
      (CNT ?cnt))
     ((forall (?arm ?new)
              ((Instance Arm ?arm) (new_constant ?new ArmCarryPosture ?cnt ?arm))
              ((hasArmPosture ?arm ?new) (Instance ArmCarryPosture ?new)))
      (CNT ?next)))

   ;; Ordinary navigation with obstacle avoidance; only PreManipulationAreas are
   ;; targets.  The navigation footprint assumes a compact robot, hence the driving
   ;; pose checks.
   (:operator (!move_base ?to)
     ((Instance PreManipulationArea ?to)
      (Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?from)
      (not (Instance ManipulationArea ?from))
      (not (area_blocked ?to))
      (forall (?arm) ((Instance Arm ?arm)) ((arm_safe_for_driving ?arm)))
      (torso_safe_for_driving)
      (CNT ?cnt)
      (new_constant ?newRobotAt RobotAt ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?from)
      (CNT ?cnt))
     ((Instance RobotAt ?newRobotAt) (hasRobot ?newRobotAt trixi1) (hasArea ?newRobotAt ?to)
      (CNT ?next)))

   ;; Straight move without obstacle avoidance between a PreManipulationArea and its
   ;; ManipulationArea, in either direction (close enough to the table to reach it).
   (:operator (!move_base_blind ?to)
     ((Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?from)
      (or ((Instance ManipulationArea ?to) (hasPreManipulationArea ?to ?from))
          ((Instance ManipulationArea ?from) (hasPreManipulationArea ?from ?to)))
      (CNT ?cnt)
      (new_constant ?newRobotAt RobotAt ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?from)
      (CNT ?cnt))
     ((Instance RobotAt ?newRobotAt) (hasRobot ?newRobotAt trixi1) (hasArea ?newRobotAt ?to)
      (CNT ?next)))

   ;; Torso low, middle or high.  Lowering it fully with arms in carry posture would
   ;; press the held objects onto the base.
   (:operator (!move_torso ?postureClass)
     ((eval (member '?postureClass '(TorsoDownPosture TorsoMiddlePosture TorsoUpPosture)))
      (not (robot_in_manipulation_area))
      (imply (same ?postureClass TorsoDownPosture)
             (not (arm_posture ?someArm ArmCarryPosture)))
      (Instance Torso ?torso) (hasTorsoPosture ?torso ?old) (Instance ?oldClass ?old)
      (CNT ?cnt)
      (new_constant ?new ?postureClass ?cnt)
      (inc_cnt ?next ?cnt))
     ((hasTorsoPosture ?torso ?old) (Instance ?oldClass ?old) (CNT ?cnt))
     ((hasTorsoPosture ?torso ?new) (Instance ?postureClass ?new) (CNT ?next)))

   ;; Grasp an object from a placing area in reach.  The robot must have looked at the
   ;; area from here (see !observe_objects_on_area): the grasp ends that protection.
   (:operator (!pick_up_object ?object ?arm)
     ((Instance On ?on) (hasPhysicalEntity ?on ?object) (hasArea ?on ?placingArea)
      (Instance PlacingArea ?placingArea)
      (Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?manArea)
      (hasManipulationArea ?placingArea ?manArea)
      (hand_free ?arm)
      (arm_posture leftArm1 ArmToSidePosture)
      (arm_posture rightArm1 ArmToSidePosture)
      (torso_posture TorsoUpPosture)
      (CNT ?cnt)
      (new_constant ?newHolding Holding ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance On ?on) (hasPhysicalEntity ?on ?object) (hasArea ?on ?placingArea)
      (:protection (hasArea ?robotAt ?manArea))
      (CNT ?cnt))
     ((Instance Holding ?newHolding) (hasArm ?newHolding ?arm)
      (hasPassiveObject ?newHolding ?object)
      (CNT ?next)))

   ;; Put a held object down on a placing area in reach.  Areas are regions, several
   ;; objects may stand on one.
   (:operator (!place_object ?object ?arm ?placingArea)
     ((Instance PlacingArea ?placingArea)
      (Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?manArea)
      (hasManipulationArea ?placingArea ?manArea)
      (Instance Holding ?holding) (hasArm ?holding ?arm) (hasPassiveObject ?holding ?object)
      (arm_posture ?arm ArmToSidePosture)
      (torso_posture TorsoUpPosture)
      (CNT ?cnt)
      (new_constant ?newOn On ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance Holding ?holding) (hasArm ?holding ?arm) (hasPassiveObject ?holding ?object)
      (CNT ?cnt))
     ((Instance On ?newOn) (hasPhysicalEntity ?newOn ?object) (hasArea ?newOn ?placingArea)
      (CNT ?next)))

   ;; The tray is mounted on the base.  It takes one object; the robot uses it away
   ;; from tables (arm motions are not allowed in a ManipulationArea).
   ;; (The thesis prints this operator as !place_place_on_tray; SHOP name kept.)
   (:operator (!place_on_tray ?object ?arm ?trayArea)
     ((Instance TrayArea ?trayArea)
      (not (robot_in_manipulation_area))
      (not (object_at ?other ?trayArea))
      (Instance Holding ?holding) (hasArm ?holding ?arm) (hasPassiveObject ?holding ?object)
      (arm_posture ?arm ArmToSidePosture)
      (torso_posture TorsoUpPosture)
      (CNT ?cnt)
      (new_constant ?newOn On ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance Holding ?holding) (hasArm ?holding ?arm) (hasPassiveObject ?holding ?object)
      (CNT ?cnt))
     ((Instance On ?newOn) (hasPhysicalEntity ?newOn ?object) (hasArea ?newOn ?trayArea)
      (CNT ?next)))

   (:operator (!pick_from_tray ?object ?arm ?trayArea)
     ((Instance TrayArea ?trayArea)
      (Instance On ?on) (hasPhysicalEntity ?on ?object) (hasArea ?on ?trayArea)
      (not (robot_in_manipulation_area))
      (hand_free ?arm)
      (arm_posture ?arm ArmToSidePosture)
      (torso_posture TorsoUpPosture)
      (CNT ?cnt)
      (new_constant ?newHolding Holding ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance On ?on) (hasPhysicalEntity ?on ?object) (hasArea ?on ?trayArea)
      (CNT ?cnt))
     ((Instance Holding ?newHolding) (hasArm ?newHolding ?arm)
      (hasPassiveObject ?newHolding ?object)
      (CNT ?next)))

   ;; Point the head at one placing area and run object detection.  What is seen is
   ;; only valid from this viewpoint, so the robot's position is protected until the
   ;; grasp that uses the observation (!pick_up_object revokes the protection).
   (:operator (!observe_objects_on_area ?placingArea)
     ((Instance PlacingArea ?placingArea)
      (Instance RobotAt ?robotAt) (hasRobot ?robotAt trixi1) (hasArea ?robotAt ?manArea)
      (hasManipulationArea ?placingArea ?manArea)
      (torso_posture TorsoUpPosture)
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((CNT ?cnt))
     ((:protection (hasArea ?robotAt ?manArea))
      (CNT ?next)))

   ;; Wait until the area is free again: afterwards nothing stands there.
   (:operator (!wait_until_unblocked ?area)
     ((area_blocked ?area)
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((forall (?at ?obstacle)
              ((Instance At ?at) (hasArea ?at ?area) (hasPhysicalEntity ?at ?obstacle))
              ((Instance At ?at) (hasArea ?at ?area) (hasPhysicalEntity ?at ?obstacle)))
      (CNT ?cnt))
     ((CNT ?next)))

   ;; Look at a place (e.g. at the guest after serving).
   (:operator (!point_head ?point)
     ((lookable ?point)
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((CNT ?cnt))
     ((CNT ?next)))

   ;; ------------------------------------------------------------------------------
   ;; Operators for the executive and the planner itself
   ;; ------------------------------------------------------------------------------

   ;; Tell the executive to plan ?task (with its two arguments) again once the plan so
   ;; far has run: used where the planner lacks information.
   (:operator (!replan ?task ?arg1 ?arg2)
     ((eval (symbolp '?task))
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((CNT ?cnt))
     ((CNT ?next)))

   ;; Ask the executive to simulate ?task with arguments ?arg1 ?arg2 before running it
   ;; for real.  Only for tasks with exactly two arguments.
   (:operator (!imagine ?task ?arg1 ?arg2)
     ((eval (symbolp '?task))
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((CNT ?cnt))
     ((CNT ?next)))

   ;; Lifting (thesis 3.4.6): a placeholder mug standing on ?area, bound to a real mug
   ;; only when the robot observes the area during execution.
   (:operator (!create_lifted_mug ?liftedName ?area)
     ((not (Instance Mug ?liftedName))
      (Instance PlacingArea ?area)
      (CNT ?cnt)
      (new_constant ?newOn On ?cnt)
      (inc_cnt ?next ?cnt))
     ((CNT ?cnt))
     ((Instance Mug ?liftedName) (Lifted ?liftedName)
      (Instance On ?newOn) (hasPhysicalEntity ?newOn ?liftedName) (hasArea ?newOn ?area)
      (CNT ?next)))

   ;; A concrete mug stops being a planning object; the placeholder stands for it.
   (:operator (!lift_mug ?mug ?liftedName)
     ((Instance Mug ?mug) (not (Lifted ?mug)) (Lifted ?liftedName)
      (CNT ?cnt)
      (inc_cnt ?next ?cnt))
     ((Instance Mug ?mug) (CNT ?cnt))
     ((IsLiftedAs ?mug ?liftedName) (CNT ?next)))

   ;; ------------------------------------------------------------------------------
   ;; Top-level tasks
   ;; ------------------------------------------------------------------------------

   ;; Bring a coffee to the guest's serving area, then look at the guest.  Without a
   ;; known coffee the robot goes to a counter (where its perception can update the
   ;; world model) and asks for replanning.
   (:method (serve_coffee_to_guest ?guest)
     serve-known-coffee
     ((guest_seat ?guest ?sittingArea ?servingArea)
      (Instance Mug ?mug) (coffee_available ?mug))
     ((move_object ?mug ?servingArea) (!point_head ?sittingArea))
     serve-look-for-coffee
     ((guest_seat ?guest ?sittingArea ?servingArea)
      (Instance Counter ?counter) (hasPlacingArea ?counter ?counterArea)
      (reachable_from ?counterArea ?counterManArea ?counterPreArea))
     ((drive_robot ?counterPreArea) (!replan serve_coffee_to_guest ?guest none)))

   ;; Coffee and milk come together (one per hand), then the sugar.  Of the sugar
   ;; pots, the one closest to the guest's table is used; pots more than two minutes
   ;; away are not worth the wait.
   (:method (serve_coffee_with_milk_and_sugar ?guest)
     (:sort-by ?seconds #'<
               ((guest_seat ?guest ?sittingArea ?servingArea)
                (reachable_from ?servingArea ?guestManArea ?guestPreArea)
                (Instance Mug ?coffee) (coffee_available ?coffee)
                (Instance MilkPot ?milk) (object_at ?milk ?milkArea)
                (Instance SugarPot ?sugar) (object_at ?sugar ?sugarArea)
                (reachable_from ?sugarArea ?sugarManArea ?sugarPreArea)
                (travelTime ?guestPreArea ?sugarPreArea ?seconds)
                (call <= ?seconds 120)))
     ((move_two_objects ?coffee ?milk ?servingArea)
      (move_object ?sugar ?servingArea)
      (!point_head ?sittingArea)))

   ;; Serve "a coffee from the counter" without committing to a mug: all mugs on the
   ;; counter's placing area are replaced by one placeholder, named after the step
   ;; counter, which the robot then fetches.
   (:method (serve_coffee_from_counter ?guest ?counter)
     ((guest_seat ?guest ?sittingArea ?servingArea)
      (hasPlacingArea ?counter ?counterArea) (mugs_on_area ?counterArea)
      (CNT ?cnt) (new_constant ?lifted LiftedMug ?cnt))
     ((lift_mugs_on_area ?lifted ?counterArea)
      (move_object ?lifted ?servingArea)
      (!point_head ?sittingArea)))

   ;; Carry everything on the table to the counter, two objects per trip while
   ;; possible.  The last branch ends the recursion.
   (:method (clear_table ?table ?counter)
     clear-two-objects
     ((hasPlacingArea ?counter ?counterArea)
      (object_on_table ?first ?table) (object_on_table ?second ?table)
      (different ?first ?second))
     ((move_two_objects ?first ?second ?counterArea) (clear_table ?table ?counter))
     clear-one-object
     ((hasPlacingArea ?counter ?counterArea) (object_on_table ?object ?table))
     ((move_object ?object ?counterArea) (clear_table ?table ?counter))
     clear-nothing-left
     ()
     ())

   ;; ------------------------------------------------------------------------------
   ;; Transport
   ;; ------------------------------------------------------------------------------

   (:method (move_object ?object ?toArea)
     move-already-there
     ((object_at ?object ?toArea))
     ())

   ;; The object is already in a hand: only put it down.
   (:method (move_object ?object ?toArea)
     move-held-object
     ((holding ?arm ?object))
     ((put_object ?object ?arm ?toArea)))

   ;; Fetch with the first free hand, then put down.
   (:method (move_object ?object ?toArea)
     move-fetch-and-put
     (:first (object_at ?object ?fromArea) (hand_free ?arm))
     ((get_object ?object ?arm) (put_object ?object ?arm ?toArea)))

   ;; One object in each hand: fetch both, then put both down.
   (:method (move_two_objects ?first ?second ?toArea)
     ((hand_free ?firstArm) (hand_free ?secondArm) (different ?firstArm ?secondArm))
     ((get_object ?first ?firstArm) (get_object ?second ?secondArm)
      (put_object ?first ?firstArm ?toArea) (put_object ?second ?secondArm ?toArea)))

   ;; Transport on the tray; the drive to the destination is simulated first with a
   ;; slow and a fast speed so the executive can pick the safer one (imagination,
   ;; thesis 3.4.6).
   (:method (move_object_on_tray ?object ?toArea)
     ((Instance TrayArea ?tray) (not (object_at ?other ?tray))
      (object_at ?object ?fromArea)
      (reachable_from ?fromArea ?fromManArea ?fromPreArea)
      (reachable_from ?toArea ?toManArea ?toPreArea)
      (hand_free ?arm))
     ((!imagine !move_base ?toPreArea slow_and_fast)
      (get_object ?object ?arm)
      (drive_robot ?fromPreArea)
      (!place_on_tray ?object ?arm ?tray)
      (drive_robot ?toPreArea)
      (unload_tray ?object ?arm ?tray)
      (put_object ?object ?arm ?toArea)))

   (:method (unload_tray ?object ?arm ?tray)
     ()
     ((:unordered (adapt_torso TorsoUpPosture) (arms_to_side))
      (!pick_from_tray ?object ?arm ?tray)))

   (:method (get_object ?object ?arm)
     get-in-hand
     ((holding ?arm ?object))
     ()
     get-nearby
     ((object_at ?object ?placingArea)
      (reachable_from ?placingArea ?manArea ?preArea)
      (robot_near ?manArea ?preArea))
     ((grasp_object ?object ?arm))
     get-far
     ((object_at ?object ?placingArea)
      (reachable_from ?placingArea ?manArea ?preArea))
     ((drive_robot ?preArea) (grasp_object ?object ?arm)))

   ;; Grasping includes an observation of the area, so that at execution time a
   ;; lifted placeholder can be bound to a mug actually seen there.  The grasp must
   ;; follow the observation directly.
   (:method (grasp_object ?object ?arm)
     ((object_at ?object ?placingArea) (hasManipulationArea ?placingArea ?manArea))
     ((assume_manipulation_pose ?manArea)
      (!observe_objects_on_area ?placingArea)
      (:immediate !pick_up_object ?object ?arm)))

   (:method (put_object ?object ?arm ?placingArea)
     put-nearby
     ((reachable_from ?placingArea ?manArea ?preArea) (robot_near ?manArea ?preArea))
     ((assume_manipulation_pose ?manArea) (!place_object ?object ?arm ?placingArea))
     put-far
     ((reachable_from ?placingArea ?manArea ?preArea))
     ((drive_robot ?preArea)
      (assume_manipulation_pose ?manArea)
      (!place_object ?object ?arm ?placingArea)))

   ;; ------------------------------------------------------------------------------
   ;; Driving
   ;; ------------------------------------------------------------------------------

   (:method (drive_robot ?to)
     drive-already-there
     ((robot_at ?to))
     ()
     ;; From a ManipulationArea the robot first backs out blindly.
     drive-back-out-first
     ((robot_at ?here) (Instance ManipulationArea ?here) (hasPreManipulationArea ?here ?preArea))
     ((!move_base_blind ?preArea) (drive_robot ?to))
     drive-wait-for-free-target
     ((area_blocked ?to))
     ((assume_driving_pose) (!wait_until_unblocked ?to) (!move_base ?to))
     drive-navigate
     ()
     ((assume_driving_pose) (!move_base ?to)))

   ;; Arms and torso are independent joints: their adjustments are unordered.
   (:method (assume_driving_pose)
     ()
     ((:unordered (arms_driving_pose) (torso_driving_pose))))

   (:method (arms_driving_pose)
     arms-drive-carrying
     ((Instance Holding ?holding))
     ((arms_in_carry_posture))
     arms-drive-empty-handed
     ()
     ((arms_tucked)))

   (:method (arms_in_carry_posture)
     carry-already
     ((forall (?arm) ((Instance Arm ?arm)) ((arm_posture ?arm ArmCarryPosture))))
     ()
     carry-move
     ()
     ((!move_arms_to_carryposture)))

   (:method (arms_tucked)
     tucked-already
     ((forall (?arm) ((Instance Arm ?arm)) ((arm_posture ?arm ArmTuckedPosture))))
     ()
     tucked-tuck
     ()
     ((!tuck_arms ArmTuckedPosture ArmTuckedPosture)))

   (:method (torso_driving_pose)
     torso-drive-carrying
     ((Instance Holding ?holding))
     ((adapt_torso TorsoMiddlePosture))
     torso-drive-empty-handed
     ()
     ((adapt_torso TorsoDownPosture)))

   (:method (adapt_torso ?postureClass)
     torso-already
     ((torso_posture ?postureClass))
     ()
     torso-move
     ()
     ((!move_torso ?postureClass)))

   ;; ------------------------------------------------------------------------------
   ;; Manipulation pose: in the ManipulationArea, torso up, both arms to the side
   ;; ------------------------------------------------------------------------------

   (:method (assume_manipulation_pose ?manArea)
     manip-ready
     ((robot_at ?manArea) (torso_posture TorsoUpPosture)
      (arm_posture leftArm1 ArmToSidePosture) (arm_posture rightArm1 ArmToSidePosture))
     ()
     ;; Torso and arms are adjusted in the PreManipulationArea, then the robot moves in.
     manip-from-pre-area
     ((hasPreManipulationArea ?manArea ?preArea) (robot_at ?preArea))
     ((:unordered (adapt_torso TorsoUpPosture) (arms_to_side))
      (!move_base_blind ?manArea))
     ;; In the ManipulationArea with the wrong pose: back out and adjust there.
     manip-back-out
     ((robot_at ?manArea) (hasPreManipulationArea ?manArea ?preArea))
     ((!move_base_blind ?preArea) (assume_manipulation_pose ?manArea))
     manip-drive-there
     ((hasPreManipulationArea ?manArea ?preArea))
     ((drive_robot ?preArea) (assume_manipulation_pose ?manArea)))

   (:method (arms_to_side)
     side-from-tucked
     ((arm_posture leftArm1 ArmTuckedPosture) (arm_posture rightArm1 ArmTuckedPosture))
     ((!tuck_arms ArmUnTuckedPosture ArmUnTuckedPosture)
      (arm_to_side leftArm1) (arm_to_side rightArm1))
     side-each-arm
     ()
     ((arm_to_side leftArm1) (arm_to_side rightArm1)))

   (:method (arm_to_side ?arm)
     arm-side-already
     ((arm_posture ?arm ArmToSidePosture))
     ()
     arm-side-move
     ()
     ((!move_arm_to_side ?arm)))

   ;; ------------------------------------------------------------------------------
   ;; Lifting (thesis 3.4.6)
   ;; ------------------------------------------------------------------------------

   ;; Replace every concrete mug on ?area by the placeholder ?lifted, one per step;
   ;; the empty else-branch ends the recursion.
   (:method (lift_mugs_on_area ?lifted ?area)
     lift-one-more
     ((object_at ?mug ?area) (Instance Mug ?mug) (not (Lifted ?mug)))
     ((ensure_lifted_mug ?lifted ?area)
      (!lift_mug ?mug ?lifted)
      (lift_mugs_on_area ?lifted ?area))
     lift-done
     ()
     ())

   (:method (ensure_lifted_mug ?lifted ?area)
     placeholder-missing
     ((not (Instance Mug ?lifted)))
     ((!create_lifted_mug ?lifted ?area))
     placeholder-exists
     ()
     ())
   ))
