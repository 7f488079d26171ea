#pragma once
// A small typed HDDL domain and problem for the tests, with every construct the reader knows.
#include <string>

#include "parsers/hddl/reader.hpp"
#include "support/source.hpp"

namespace sc::parsers::hddl::test {

// Transport-like: trucks move packages along roads; get-to is left-recursive (as in the IPC
// Transport domain) and would loop under plain depth-first search if tried first.
inline const char* kDomain = R"((define (domain Tiny-Transport)
  (:requirements :negative-preconditions :typing :hierarchy :universal-preconditions :conditional-effects)
  (:types package vehicle - Locatable
          locatable location - object)
  (:constants depot - location)
  (:predicates (road ?a ?b - location) (at ?x - locatable ?l - location) (in ?p - package ?v - vehicle)
               (visited ?l - location) (done))
  (:task deliver :parameters (?p - package ?l - location))
  (:task get-to :parameters (?v - vehicle ?l - location))
  (:method m-deliver
    :parameters (?p - package ?l1 ?l2 - location ?v - vehicle)
    :task (deliver ?p ?l2)
    :precondition (and (at ?p ?l1) (not (= ?l1 ?l2)))
    :subtasks (and (t1 (get-to ?v ?l1)) (t2 (pick ?v ?l1 ?p)) (t3 (get-to ?v ?l2)) (t4 (drop ?v ?l2 ?p)))
    :ordering (and (< t1 t2) (< t3 t4) (< t2 t3)))
  (:method m-there
    :parameters (?v - vehicle ?l - location)
    :task (get-to ?v ?l)
    :precondition (at ?v ?l)
    :ordered-subtasks ())
  (:method m-drive
    :parameters (?v - vehicle ?l1 ?l2 - location)
    :task (get-to ?v ?l2)
    :ordered-subtasks (and (drive ?v ?l1 ?l2)))
  (:method m-drive-via
    :parameters (?v - vehicle ?l2 ?l3 - location)
    :task (get-to ?v ?l3)
    :ordered-subtasks (and (t1 (get-to ?v ?l2)) (t2 (drive ?v ?l2 ?l3))))
  (:action drive
    :parameters (?v - vehicle ?from ?to - location)
    :precondition (and (at ?v ?from) (or (road ?from ?to) (road ?to ?from)))
    :effect (and (not (at ?v ?from)) (at ?v ?to) (visited ?to)))
  (:action pick
    :parameters (?v - vehicle ?l - location ?p - package)
    :precondition (and (at ?v ?l) (at ?p ?l) (imply (visited ?l) (at ?v ?l)) (forall (?q - package) (not (in ?q ?v))))
    :effect (and (not (at ?p ?l)) (in ?p ?v)))
  (:action drop
    :parameters (?v - vehicle ?l - location ?p - package)
    :precondition (and (at ?v ?l) (in ?p ?v) (exists (?x - location) (= ?x ?l)))
    :effect (and (not (in ?p ?v)) (at ?p ?l)
                 (forall (?q - package) (when (in ?q ?v) (done)))))
))";

inline const char* kProblem = R"(; a comment before the problem
(define (problem tiny-1) (:domain tiny-transport)
  (:objects p1 p2 - package Truck - vehicle a b c - location)
  (:htn :parameters ()
        :subtasks (and (t1 (deliver p1 c)) (t2 (deliver p2 a)))
        :ordering (and (< t1 t2)))
  (:init (road depot a) (road a b) (road b c) (at p1 a) (at p2 b) (at truck depot))
  (:goal (and (at p1 c) (not (in p2 truck)))))
)";

inline uint32_t add_text(const std::string& name, const std::string& text) { return SourceManager::global().add(name, text); }

}  // namespace sc::parsers::hddl::test
