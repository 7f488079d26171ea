# shopchimp's CHIMP model of the RACE restaurant waiter (Stock 2016, sections 5.1.6 and 6.2).
# A PR2 fetches objects from counters and tables and puts them on a guest's placing area.
# Written for this project from the thesis' description; docs/chimp-input.md explains the
# file format, README.md in this folder the modelling decisions.
#
# Conventions
#  - Times in ms. Every action lasts at least a few seconds.
#  - Areas: a robot drives (!move_base) between pre-manipulation areas and the floor area,
#    moves blindly (!move_base_blind) from a pre-manipulation area into the manipulation area
#    in front of a table or counter, and there reaches the placing areas of that furniture.
#    Connected(placingArea manipulationArea preManipulationArea) links the three.
#  - Route(from to near|far): the drives the robot can make. The kitchen counter2 lies down a
#    corridor: a far drive takes at least 20 minutes, so a 20 minute deadline rules it out
#    (the thesis gets this from its move-duration meta-constraint; here the domain says it).
#  - Robot-wide fluents carry the robot as first argument (RobotAt(pr2 area),
#    HasTorsoPosture(pr2 posture)) so that they form state variables without padding.
#  - An empty hand holds `nothing`.

(HybridHTNDomain RestaurantWaiter)
(MaxArgs 3)

(PredicateSymbols
  # state
  RobotAt Route Connected On Holding HasArmPosture HasTorsoPosture Type
  # actions
  !move_base !move_base_blind !tuck_arms !move_arm_to_side !move_arms_to_carryposture
  !move_torso !pick_up_object !place_object
  # tasks
  serve_coffee_to_guest move_object get_object put_object drive_robot
  assume_driving_pose assume_manipulation_pose leave_manipulation_area
  set_torso arms_for_driving arms_to_side arm_to_side
)

(Resource navigation 1)        # one base
(Resource arms 1)              # arm motions are not run in parallel
(Resource objectManipulation 1) # one grasp or placement at a time
(Resource leftArm 1)           # grasping or placing with a particular arm
(Resource rightArm 1)
(Resource carrying 2)          # two hands: at most two move_object at a time

(StateVariable RobotAt 1 pr2)
(StateVariable HasTorsoPosture 1 pr2)
(StateVariable HasArmPosture 1 leftArm1 rightArm1)
(StateVariable Holding 1 leftArm1 rightArm1)
(StateVariable On 1 coffeeJug1 milkPot1 sugarPot1 sugarPot2)

######################################################################## operators

# Drive inside the restaurant.
(:operator
  (Head !move_base(?to))
  (Pre p1 RobotAt(?robot ?from))
  (Pre p2 Route(?from ?to ?near))
  (Values ?robot pr2)
  (Values ?near near)
  (Del p1)
  (Add e1 RobotAt(?robot ?to))
  (Constraint OverlappedBy(task,p1))
  (Constraint During(task,p2))
  (Constraint Meets(p1,e1))
  (Constraint Duration[8000,INF](task))
  (ResourceUsage navigation 1)
)

# Drive through the corridor to the kitchen and back.
(:operator
  (Head !move_base(?to))
  (Pre p1 RobotAt(?robot ?from))
  (Pre p2 Route(?from ?to ?far))
  (Values ?robot pr2)
  (Values ?far far)
  (Del p1)
  (Add e1 RobotAt(?robot ?to))
  (Constraint OverlappedBy(task,p1))
  (Constraint During(task,p2))
  (Constraint Meets(p1,e1))
  (Constraint Duration[1200000,INF](task))
  (ResourceUsage navigation 1)
)

# Approach a table: pre-manipulation area -> manipulation area.
(:operator
  (Head !move_base_blind(?manArea))
  (Pre p1 RobotAt(?robot ?preArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Values ?robot pr2)
  (Del p1)
  (Add e1 RobotAt(?robot ?manArea))
  (Constraint Meets(p1,task))
  (Constraint Meets(task,e1))
  (Constraint During(task,p2))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage navigation 1)
)

# Back off: manipulation area -> pre-manipulation area.
(:operator
  (Head !move_base_blind(?preArea))
  (Pre p1 RobotAt(?robot ?manArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Values ?robot pr2)
  (Del p1)
  (Add e1 RobotAt(?robot ?preArea))
  (Constraint Meets(p1,task))
  (Constraint Meets(task,e1))
  (Constraint During(task,p2))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage navigation 1)
)

(:operator
  (Head !tuck_arms(?leftGoal ?rightGoal))
  (Pre p1 HasArmPosture(?left ?oldLeft))
  (Pre p2 HasArmPosture(?right ?oldRight))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?leftGoal ArmTuckedPosture ArmUnTuckedPosture)
  (Values ?rightGoal ArmTuckedPosture ArmUnTuckedPosture)
  (Del p1)
  (Del p2)
  (Add e1 HasArmPosture(?left ?leftGoal))
  (Add e2 HasArmPosture(?right ?rightGoal))
  (Constraint OverlappedBy(task,p1))
  (Constraint OverlappedBy(task,p2))
  (Constraint Overlaps(task,e1))
  (Constraint Overlaps(task,e2))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
)

# An arm goes to the side from any posture but tucked ...
(:operator
  (Head !move_arm_to_side(?arm))
  (Pre p1 HasArmPosture(?arm ?old))
  (NotValues ?old ArmTuckedPosture ArmToSidePosture)
  (Del p1)
  (Add e1 HasArmPosture(?arm ?side))
  (Values ?side ArmToSidePosture)
  (Constraint OverlappedBy(task,p1))
  (Constraint Overlaps(task,e1))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
)

# ... and from tucked only while the other arm is already untucked (else they collide).
(:operator
  (Head !move_arm_to_side(?arm))
  (Pre p1 HasArmPosture(?arm ?old))
  (Pre p2 HasArmPosture(?other ?otherPosture))
  (VarDifferent ?arm ?other)
  (Values ?arm leftArm1 rightArm1)
  (Values ?other leftArm1 rightArm1)
  (Values ?old ArmTuckedPosture)
  (NotValues ?otherPosture ArmTuckedPosture)
  (Del p1)
  (Add e1 HasArmPosture(?arm ?side))
  (Values ?side ArmToSidePosture)
  (Constraint OverlappedBy(task,p1))
  (Constraint During(task,p2))
  (Constraint Overlaps(task,e1))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
)

(:operator
  (Head !move_arms_to_carryposture())
  (Pre p1 HasArmPosture(?left ?oldLeft))
  (Pre p2 HasArmPosture(?right ?oldRight))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Del p1)
  (Del p2)
  (Add e1 HasArmPosture(?left ?carry))
  (Add e2 HasArmPosture(?right ?carry))
  (Values ?carry ArmCarryPosture)
  (Constraint OverlappedBy(task,p1))
  (Constraint OverlappedBy(task,p2))
  (Constraint Overlaps(task,e1))
  (Constraint Overlaps(task,e2))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
)

(:operator
  (Head !move_torso(?posture))
  (Pre p1 HasTorsoPosture(?robot ?old))
  (Values ?robot pr2)
  (Values ?posture TorsoDownPosture TorsoMiddlePosture TorsoUpPosture)
  (VarDifferent ?old ?posture)
  (Del p1)
  (Add e1 HasTorsoPosture(?robot ?posture))
  (Constraint OverlappedBy(task,p1))
  (Constraint Overlaps(task,e1))
  (Constraint Duration[4000,INF](task))
)

(:operator
  (Head !pick_up_object(?object ?arm))
  (Pre p1 On(?object ?plArea))
  (Pre p2 RobotAt(?robot ?manArea))
  (Pre p3 Connected(?plArea ?manArea ?preArea))
  (Pre p4 Holding(?arm ?empty))
  (Pre p5 HasArmPosture(?arm ?side))
  (Values ?empty nothing)
  (Values ?side ArmToSidePosture)
  (Del p1)
  (Del p4)
  (Add e1 Holding(?arm ?object))
  (Constraint OverlappedBy(task,p1))
  (Constraint During(task,p2))
  (Constraint During(task,p3))
  (Constraint OverlappedBy(task,p4))
  (Constraint During(task,p5))
  (Constraint Meets(p4,e1))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
  (ResourceUsage objectManipulation 1)
  (ResourceUsage (Usage leftArm 1) (Param 2 leftArm1))
  (ResourceUsage (Usage rightArm 1) (Param 2 rightArm1))
)

(:operator
  (Head !place_object(?object ?arm ?plArea))
  (Pre p1 Holding(?arm ?object))
  (Pre p2 RobotAt(?robot ?manArea))
  (Pre p3 Connected(?plArea ?manArea ?preArea))
  (Pre p4 HasArmPosture(?arm ?side))
  (Values ?side ArmToSidePosture)
  (NotValues ?object nothing)
  (Del p1)
  (Add e1 Holding(?arm ?empty))
  (Values ?empty nothing)
  (Add e2 On(?object ?plArea))
  (Constraint OverlappedBy(task,p1))
  (Constraint During(task,p2))
  (Constraint During(task,p3))
  (Constraint During(task,p4))
  (Constraint Meets(p1,e1))
  (Constraint Meets(p1,e2))
  (Constraint Duration[4000,INF](task))
  (ResourceUsage arms 1)
  (ResourceUsage objectManipulation 1)
  (ResourceUsage (Usage leftArm 1) (Param 2 leftArm1))
  (ResourceUsage (Usage rightArm 1) (Param 2 rightArm1))
)

######################################################################## methods

### set_torso: bring the torso into a posture
(:method
  (Head set_torso(?posture))
  (Pre p1 HasTorsoPosture(?robot ?posture))
  (Constraint During(task,p1))
  (Constraint Duration[10,INF](task))
)

(:method
  (Head set_torso(?posture))
  (Pre p1 HasTorsoPosture(?robot ?old))
  (VarDifferent ?old ?posture)
  (Sub s1 !move_torso(?posture))
  (Constraint Equals(s1,task))
)

### arms_for_driving: tucked with empty hands, carry posture when holding something
(:method
  (Head arms_for_driving())
  (Pre p1 Holding(?left ?leftObject))
  (Pre p2 Holding(?right ?rightObject))
  (Pre p3 HasArmPosture(?left ?tucked))
  (Pre p4 HasArmPosture(?right ?tucked))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?leftObject nothing)
  (Values ?rightObject nothing)
  (Values ?tucked ArmTuckedPosture)
  (Constraint During(task,p1))
  (Constraint During(task,p2))
  (Constraint During(task,p3))
  (Constraint During(task,p4))
  (Constraint Duration[10,INF](task))
)

(:method
  (Head arms_for_driving())
  (Pre p1 Holding(?left ?leftObject))
  (Pre p2 Holding(?right ?rightObject))
  (Pre p3 HasArmPosture(?arm ?posture))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?leftObject nothing)
  (Values ?rightObject nothing)
  (NotValues ?posture ArmTuckedPosture)
  (Sub s1 !tuck_arms(?tucked ?tucked))
  (Values ?tucked ArmTuckedPosture)
  (Constraint Equals(s1,task))
)

(:method
  (Head arms_for_driving())
  (Pre p1 Holding(?arm ?object))
  (Pre p2 HasArmPosture(?arm ?posture))
  (NotValues ?object nothing)
  (NotValues ?posture ArmCarryPosture)
  (Sub s1 !move_arms_to_carryposture())
  (Constraint Equals(s1,task))
)

(:method
  (Head arms_for_driving())
  (Pre p1 Holding(?arm ?object))
  (Pre p2 HasArmPosture(?left ?carry))
  (Pre p3 HasArmPosture(?right ?carry))
  (NotValues ?object nothing)
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?carry ArmCarryPosture)
  (Constraint During(task,p2))
  (Constraint During(task,p3))
  (Constraint Duration[10,INF](task))
)

### assume_driving_pose: torso down with empty hands, middle when carrying; arms as above
(:method
  (Head assume_driving_pose())
  (Pre p1 Holding(?left ?leftObject))
  (Pre p2 Holding(?right ?rightObject))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?leftObject nothing)
  (Values ?rightObject nothing)
  (Sub s1 set_torso(?down))
  (Values ?down TorsoDownPosture)
  (Sub s2 arms_for_driving())
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint During(s2,task))
)

(:method
  (Head assume_driving_pose())
  (Pre p1 Holding(?arm ?object))
  (NotValues ?object nothing)
  (Sub s1 set_torso(?middle))
  (Values ?middle TorsoMiddlePosture)
  (Sub s2 arms_for_driving())
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint During(s2,task))
)

### drive_robot: reach a pre-manipulation area (or the floor area)
(:method
  (Head drive_robot(?to))
  (Pre p1 RobotAt(?robot ?to))
  (Constraint During(task,p1))
  (Constraint Duration[10,INF](task))
)

(:method
  (Head drive_robot(?to))
  (Pre p1 RobotAt(?robot ?from))
  (Pre p2 Route(?from ?to ?kind))
  (Sub s1 assume_driving_pose())
  (Sub s2 !move_base(?to))
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Finishes(s2,task))
)

# Standing in a manipulation area: back off first.
(:method
  (Head drive_robot(?to))
  (Pre p1 RobotAt(?robot ?manArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (VarDifferent ?to ?preArea)
  (Sub s1 leave_manipulation_area(?manArea))
  (Sub s2 assume_driving_pose())
  (Sub s3 !move_base(?to))
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Before(s2,s3))
  (Constraint Finishes(s3,task))
)

(:method
  (Head leave_manipulation_area(?manArea))
  (Pre p1 RobotAt(?robot ?manArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Sub s1 !move_base_blind(?preArea))
  (Constraint Equals(s1,task))
)

### arms_to_side: both arms to the side, the untucked one first
(:method
  (Head arm_to_side(?arm))
  (Pre p1 HasArmPosture(?arm ?side))
  (Values ?side ArmToSidePosture)
  (Constraint During(task,p1))
  (Constraint Duration[10,INF](task))
)

(:method
  (Head arm_to_side(?arm))
  (Pre p1 HasArmPosture(?arm ?posture))
  (NotValues ?posture ArmToSidePosture)
  (Sub s1 !move_arm_to_side(?arm))
  (Constraint Equals(s1,task))
)

# Both arms tucked: untuck them together, then move each to the side.
(:method 2
  (Head arms_to_side())
  (Pre p1 HasArmPosture(?left ?tucked))
  (Pre p2 HasArmPosture(?right ?tucked))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?tucked ArmTuckedPosture)
  (Sub s1 !tuck_arms(?untucked ?untucked))
  (Values ?untucked ArmUnTuckedPosture)
  (Sub s2 !move_arm_to_side(?left))
  (Sub s3 !move_arm_to_side(?right))
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Before(s1,s3))
)

(:method 1
  (Head arms_to_side())
  (Pre p1 HasArmPosture(?arm ?posture))
  (NotValues ?posture ArmTuckedPosture)
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Sub s1 arm_to_side(?left))
  (Sub s2 arm_to_side(?right))
  (Ordering s1 s2)
  (Constraint Before(s1,s2))
)

### assume_manipulation_pose: torso up, arms to the side, stand in the manipulation area
(:method
  (Head assume_manipulation_pose(?manArea))
  (Pre p1 RobotAt(?robot ?manArea))
  (Pre p2 HasArmPosture(?left ?side))
  (Pre p3 HasArmPosture(?right ?side))
  (Pre p4 HasTorsoPosture(?robot ?up))
  (Values ?left leftArm1)
  (Values ?right rightArm1)
  (Values ?side ArmToSidePosture)
  (Values ?up TorsoUpPosture)
  (Constraint During(task,p1))
  (Constraint During(task,p2))
  (Constraint During(task,p3))
  (Constraint During(task,p4))
  (Constraint Duration[10,INF](task))
)

(:method
  (Head assume_manipulation_pose(?manArea))
  (Pre p1 RobotAt(?robot ?preArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Sub s1 set_torso(?up))
  (Values ?up TorsoUpPosture)
  (Sub s2 arms_to_side())
  (Sub s3 !move_base_blind(?manArea))
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s3))
  (Constraint Before(s2,s3))
  (Constraint Finishes(s3,task))
)

### get_object / put_object / move_object
(:method
  (Head get_object(?object))
  (Pre p1 On(?object ?plArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Sub s1 drive_robot(?preArea))
  (Sub s2 assume_manipulation_pose(?manArea))
  (Sub s3 !pick_up_object(?object ?arm))
  (Values ?arm leftArm1 rightArm1)
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Before(s2,s3))
  (Constraint Finishes(s3,task))
)

# Already standing at the object.
(:method 2
  (Head get_object(?object))
  (Pre p1 On(?object ?plArea))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Pre p3 RobotAt(?robot ?manArea))
  (Sub s1 assume_manipulation_pose(?manArea))
  (Sub s2 !pick_up_object(?object ?arm))
  (Values ?arm leftArm1 rightArm1)
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Finishes(s2,task))
)

(:method
  (Head put_object(?object ?plArea))
  (Pre p1 Holding(?arm ?object))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Sub s1 drive_robot(?preArea))
  (Sub s2 assume_manipulation_pose(?manArea))
  (Sub s3 !place_object(?object ?arm ?plArea))
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Before(s2,s3))
  (Constraint Finishes(s3,task))
)

(:method 2
  (Head put_object(?object ?plArea))
  (Pre p1 Holding(?arm ?object))
  (Pre p2 Connected(?plArea ?manArea ?preArea))
  (Pre p3 RobotAt(?robot ?manArea))
  (Sub s1 assume_manipulation_pose(?manArea))
  (Sub s2 !place_object(?object ?arm ?plArea))
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Finishes(s2,task))
)

(:method
  (Head move_object(?object ?toArea))
  (Pre p1 On(?object ?fromArea))
  (VarDifferent ?fromArea ?toArea)
  (Sub s1 get_object(?object))
  (Sub s2 put_object(?object ?toArea))
  (Ordering s1 s2)
  (Constraint Starts(s1,task))
  (Constraint Before(s1,s2))
  (Constraint Finishes(s2,task))
  (Constraint Duration[20000,INF](task))
  (ResourceUsage carrying 1)
)

### serve a hot coffee with milk and sugar to the guest sitting at ?placingArea
(:method
  (Head serve_coffee_to_guest(?placingArea))
  (Pre p1 Type(?coffeeType ?coffee))
  (Pre p2 Type(?milkType ?milk))
  (Values ?coffeeType Coffee)
  (Values ?milkType Milk)
  # Any sugar pot will do; it is chosen only when s3 is planned (by the On precondition of
  # move_object), after coffee and milk, so a pot that turns out too far away costs little.
  (Type ?sugar Sugar)
  (Type ?placingArea GuestPlacingArea)
  (Sub s1 move_object(?coffee ?placingArea))
  (Sub s2 move_object(?milk ?placingArea))
  (Sub s3 move_object(?sugar ?placingArea))
  (Ordering s1 s2)
  (Ordering s2 s3)
  (Constraint Before(s1,s3))
  (Constraint Before(s2,s3))
)
