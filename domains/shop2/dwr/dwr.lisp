;;; Dock-worker robots (DWR) as a SHOP2 domain, written for shopchimp after the description of
;;; the thesis's DWR evaluation (Stock 2016, 6.1.4): robots carry containers between docks,
;;; and the crane of each dock stacks, unstacks, loads and unloads them. The state uses the
;;; names of the CHIMP domain (dwr_resources2.ddl): (r_loc ROBOT PLACE), (d_occupant DOCK
;;; ROBOT-or-free), (k_grip CRANE CONTAINER-or-empty), (c_in CONTAINER PILE-CRANE-or-ROBOT),
;;; (c_on CONTAINER BELOW-or-empty), (p_top PILE CONTAINER-or-empty), (r_freight ROBOT
;;; CONTAINER-or-empty); static: (adjacent DOCK WAYPOINT), (connected WAYPOINT WAYPOINT),
;;; (k_attached CRANE DOCK), (p_ondock PILE DOCK). The task is (robot_bring ROBOT CONTAINER
;;; PILE), as in CHIMP's comp_problems; docs/dwr-domain.md explains the choices.

(defdomain dwr
  (
   ;; --- operators: a robot drives, a crane moves containers ---

   ;; The robot drives out of a dock onto the waypoint in front of it; the dock is free.
   (:operator (!leave ?r ?d ?w)
              ((adjacent ?d ?w) (r_loc ?r ?d) (d_occupant ?d ?r))
              ((r_loc ?r ?d) (d_occupant ?d ?r))
              ((r_loc ?r ?w) (d_occupant ?d free)))

   ;; The robot drives from the waypoint in front of a free dock into it.
   (:operator (!enter ?r ?d ?w)
              ((adjacent ?d ?w) (r_loc ?r ?w) (d_occupant ?d free))
              ((r_loc ?r ?w) (d_occupant ?d free))
              ((r_loc ?r ?d) (d_occupant ?d ?r)))

   ;; The robot drives along one road between two waypoints.
   (:operator (!move ?r ?from ?to)
              ((connected ?from ?to) (r_loc ?r ?from))
              ((r_loc ?r ?from))
              ((r_loc ?r ?to)))

   ;; The dock's empty crane lifts the top container ?c off ?p (?below becomes the top).
   (:operator (!unstack ?k ?c ?p)
              ((k_attached ?k ?d) (p_ondock ?p ?d) (k_grip ?k empty)
               (p_top ?p ?c) (c_in ?c ?p) (c_on ?c ?below))
              ((k_grip ?k empty) (p_top ?p ?c) (c_in ?c ?p) (c_on ?c ?below))
              ((k_grip ?k ?c) (p_top ?p ?below) (c_in ?c ?k) (c_on ?c empty)))

   ;; The crane puts the container it holds on top of a pile of its dock.
   (:operator (!stack ?k ?c ?p)
              ((k_attached ?k ?d) (p_ondock ?p ?d) (k_grip ?k ?c) (c_in ?c ?k) (p_top ?p ?top))
              ((k_grip ?k ?c) (c_in ?c ?k) (c_on ?c empty) (p_top ?p ?top))
              ((k_grip ?k empty) (c_in ?c ?p) (c_on ?c ?top) (p_top ?p ?c)))

   ;; The crane puts the container it holds onto the empty robot standing in its dock.
   (:operator (!put ?k ?c ?r)
              ((k_attached ?k ?d) (r_loc ?r ?d) (k_grip ?k ?c) (c_in ?c ?k) (r_freight ?r empty))
              ((k_grip ?k ?c) (c_in ?c ?k) (r_freight ?r empty))
              ((k_grip ?k empty) (c_in ?c ?r) (r_freight ?r ?c)))

   ;; The empty crane takes the container off the robot standing in its dock.
   (:operator (!take ?k ?c ?r)
              ((k_attached ?k ?d) (r_loc ?r ?d) (k_grip ?k empty) (r_freight ?r ?c) (c_in ?c ?r))
              ((k_grip ?k empty) (r_freight ?r ?c) (c_in ?c ?r))
              ((k_grip ?k ?c) (c_in ?c ?k) (r_freight ?r empty)))

   ;; --- axioms ---

   ;; Two names are the same place: the one equality the methods need (SHOP2 has no built-in
   ;; equality predicate outside PDDL domains).
   (:- (same ?x ?x) ())

   ;; --- methods ---

   ;; Bring ?c to pile ?p with robot ?r. The branches are SHOP2's if-then-else: the first
   ;; whose precondition holds is taken.
   (:method (robot_bring ?r ?c ?p)
            already-there
            ((c_in ?c ?p))
            ()
            same-dock
            ((p_ondock ?p ?d) (p_ondock ?from ?d) (c_in ?c ?from) (k_attached ?k ?d))
            (:ordered (uncover ?c ?from) (!unstack ?k ?c ?from) (!stack ?k ?c ?p))
            other-dock
            ((p_ondock ?p ?to) (p_ondock ?from ?fromdock) (c_in ?c ?from))
            (:ordered (goto ?r ?fromdock) (uncover ?c ?from) (load ?c ?r ?from)
                      (goto ?r ?to) (unload ?c ?r ?p)))

   ;; Make ?c the top of its pile ?p: move what lies on it, one container at a time, onto
   ;; another pile of the same dock.
   (:method (uncover ?c ?p)
            on-top
            ((p_top ?p ?c))
            ()
            dig
            ((p_top ?p ?top) (k_attached ?k ?d) (p_ondock ?p ?d) (p_ondock ?other ?d)
             (not (same ?other ?p)))
            (:ordered (!unstack ?k ?top ?p) (!stack ?k ?top ?other) (uncover ?c ?p)))

   ;; The dock's crane lifts ?c (the top of ?p) onto the robot standing there.
   (:method (load ?c ?r ?p)
            ((p_ondock ?p ?d) (k_attached ?k ?d) (r_loc ?r ?d))
            (:ordered (!unstack ?k ?c ?p) (!put ?k ?c ?r)))

   ;; The dock's crane takes ?c off the robot and stacks it on ?p.
   (:method (unload ?c ?r ?p)
            ((p_ondock ?p ?d) (k_attached ?k ?d) (r_loc ?r ?d))
            (:ordered (!take ?k ?c ?r) (!stack ?k ?c ?p)))

   ;; Drive ?r into dock ?d: out of its dock, along the roads, into ?d.
   (:method (goto ?r ?d)
            here
            ((r_loc ?r ?d))
            ()
            drive
            ((r_loc ?r ?from) (adjacent ?from ?out) (adjacent ?d ?in))
            (:ordered (!leave ?r ?from ?out) (navigate ?r ?out ?in) (!enter ?r ?d ?in)))

   ;; Drive from waypoint ?from to ?to by a shortest route of at most three roads (the
   ;; diameter of the comp_problems map; tests/domains/dwr_domain_test.cpp checks that every
   ;; pair of its waypoints has one). The branches try one, two, then three roads.
   (:method (navigate ?r ?from ?to)
            same
            ((same ?from ?to))
            ()
            one-road
            ((connected ?from ?to))
            ((!move ?r ?from ?to))
            two-roads
            ((connected ?from ?a) (connected ?a ?to))
            (:ordered (!move ?r ?from ?a) (!move ?r ?a ?to))
            three-roads
            ((connected ?from ?a) (connected ?a ?b) (connected ?b ?to))
            (:ordered (!move ?r ?from ?a) (!move ?r ?a ?b) (!move ?r ?b ?to)))
   ))
