"""Failures become flax exceptions that carry the `flax` command's exit code and message."""

import os
import tempfile
import unittest

import flax
from common import COURIER_DOMAIN, COURIER_PROBLEM, DOMAIN, PROBLEM_10

# Line 3, column 12: `:parameterz` is not a keyword of an action.
BAD_DOMAIN = """(define (domain broken)
  (:action a
    :parameterz (?x)
    :precondition (and)
    :effect (and)))
"""

UNSUPPORTED_DOMAIN = """(define (domain conditional)
  (:requirements :strips :conditional-effects)
  (:predicates (p) (q))
  (:action a
    :parameters ()
    :precondition (p)
    :effect (when (p) (q))))
"""


class Errors(unittest.TestCase):
    def test_bad_pddl_file_names_file_line_column(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "broken.pddl")
            with open(path, "w") as out:
                out.write(BAD_DOMAIN)
            with self.assertRaises(flax.ParseError) as caught:
                flax.parse(path, COURIER_PROBLEM)
        error = caught.exception
        self.assertIsInstance(error, flax.BadInputError)
        self.assertIsInstance(error, flax.FlaxError)
        self.assertEqual(error.exit_code, 33)
        self.assertEqual(error.file, path)
        self.assertEqual((error.line, error.column), (3, 5))
        self.assertTrue(str(error).startswith(f"{path}:3:5: "), str(error))
        self.assertEqual(error.message, str(error))

    def test_bad_pddl_text_is_labelled(self):
        broken = COURIER_PROBLEM.replace("(at box office)", "(at box nowhere)")
        with self.assertRaises(flax.ParseError) as caught:
            flax.plan(COURIER_DOMAIN, broken)
        error = caught.exception
        self.assertEqual(error.exit_code, 33)
        self.assertEqual(error.file, "<problem>")
        self.assertRegex(str(error), r"^<problem>:\d+:\d+: .*nowhere")

    def test_unsupported_feature(self):
        with self.assertRaises(flax.UnsupportedError) as caught:
            flax.parse(UNSUPPORTED_DOMAIN, "(define (problem x) (:domain conditional) "
                                           "(:init (p)) (:goal (q)))")
        self.assertEqual(caught.exception.exit_code, 34)
        self.assertIn("<domain>:7:", str(caught.exception))
        self.assertIn("unsupported", str(caught.exception))

    def test_missing_file(self):
        with self.assertRaises(flax.BadInputError) as caught:
            flax.plan("no/such/domain.pddl", PROBLEM_10)
        self.assertEqual(caught.exception.exit_code, 33)
        self.assertIn("no/such/domain.pddl", str(caught.exception))

    def test_usage_errors_are_value_errors(self):
        cases = [dict(method="fastest"), dict(engine="dijkstra"), dict(seed=7),
                 dict(node_limit=-1)]
        for kwargs in cases:
            with self.subTest(**kwargs), self.assertRaises(flax.UsageError) as caught:
                flax.plan(DOMAIN, PROBLEM_10, **kwargs)
            self.assertIsInstance(caught.exception, ValueError)
            self.assertEqual(caught.exception.exit_code, 2)
        with self.assertRaises(flax.UsageError) as caught:
            flax.plan(COURIER_DOMAIN, COURIER_PROBLEM, method="ploi")
        self.assertIn("needs an importance model", str(caught.exception))
        self.assertIn("model=", str(caught.exception))

    def test_bad_model_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "model.json")
            with open(path, "w") as out:
                out.write('{"format": "not a model"')
            with self.assertRaises(flax.BadInputError) as caught:
                flax.plan(DOMAIN, PROBLEM_10, method="ploi", model=path)
            self.assertEqual(caught.exception.exit_code, 33)
            self.assertIn(path, str(caught.exception))
            with self.assertRaises(flax.BadInputError):
                flax.score(DOMAIN, PROBLEM_10, model=path)

    def test_no_model_to_score_with(self):
        with self.assertRaises(flax.BadInputError) as caught:
            flax.score(COURIER_DOMAIN, COURIER_PROBLEM)
        self.assertIn("no shipped importance model for domain 'courier'", str(caught.exception))

    def test_wrong_argument_types(self):
        with self.assertRaises(TypeError):
            flax.parse(42, COURIER_PROBLEM)
        with self.assertRaises(TypeError):
            flax.validate(COURIER_DOMAIN, COURIER_PROBLEM, plan=3.5)


if __name__ == "__main__":
    unittest.main()
