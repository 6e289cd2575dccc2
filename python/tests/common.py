"""Paths and small tasks shared by the Python test suites (run by ctest; see python/CMakeLists.txt).

Everything here lives in the repository, so the suites pass on a clone alone.
"""

import os
import pathlib
import shutil

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = REPO / "data"
DOMAIN = DATA / "domains" / "mazenamo.pddl"
PROBLEM_10 = DATA / "examples" / "mazenamo_10x10.pddl"
PLAN_10 = DATA / "examples" / "mazenamo_10x10.plan"
PROBLEM_15 = DATA / "examples" / "mazenamo_15x15.pddl"
MAP_10 = DATA / "examples" / "mazenamo_10x10.map"


def flax_binary():
    """The `flax` command of the same build (ctest sets FLAX_BINARY), or None."""
    path = os.environ.get("FLAX_BINARY")
    if path and os.access(path, os.X_OK):
        return path
    return shutil.which("flax")


# A three-room courier: small enough to plan in milliseconds, with no shipped model, so the
# default method is pure.
COURIER_DOMAIN = """
; a robot carries one parcel between rooms
(define (domain courier)
  (:requirements :strips :typing)
  (:types room parcel)
  (:predicates (at-robot ?r - room) (at ?p - parcel ?r - room) (holding ?p - parcel)
               (free) (door ?a - room ?b - room))
  (:action move
    :parameters (?a - room ?b - room)
    :precondition (and (at-robot ?a) (door ?a ?b))
    :effect (and (at-robot ?b) (not (at-robot ?a))))
  (:action pick
    :parameters (?p - parcel ?r - room)
    :precondition (and (at-robot ?r) (at ?p ?r) (free))
    :effect (and (holding ?p) (not (at ?p ?r)) (not (free))))
  (:action drop
    :parameters (?p - parcel ?r - room)
    :precondition (and (at-robot ?r) (holding ?p))
    :effect (and (at ?p ?r) (free) (not (holding ?p)))))
"""

COURIER_PROBLEM = """
(define (problem deliver)
  (:domain courier)
  (:objects kitchen hall office - room box - parcel)
  (:init (at-robot kitchen) (at box kitchen) (free)
         (door kitchen hall) (door hall kitchen) (door hall office) (door office hall))
  (:goal (and (at box office))))
"""

# The office is behind a one-way door that leads nowhere back: the goal is unreachable.
COURIER_UNSOLVABLE = """
(define (problem stranded)
  (:domain courier)
  (:objects kitchen hall office - room box - parcel)
  (:init (at-robot kitchen) (at box kitchen) (free) (door kitchen hall) (door hall kitchen))
  (:goal (and (at box office))))
"""
