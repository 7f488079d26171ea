"""The Python module over the library API: the restaurant problems give their expected
plans (domains/shop2/restaurant/expected) and the same JSON as the shopchimp program, errors
raise with their file:line:col, plans are Python objects."""
import os
import subprocess
import sys

import pytest

import shopchimp

ROOT = os.environ.get("SHOPCHIMP_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
RESTAURANT = os.path.join(ROOT, "domains", "shop2", "restaurant")


def restaurant(*files):
    session = shopchimp.ShopSession()
    for f in files:
        session.load_file(os.path.join(RESTAURANT, f))
    return session


def expected(name):
    with open(os.path.join(RESTAURANT, "expected", name + ".plan")) as f:
        return f.read()


def test_first_plan_is_the_expected_one_with_python_objects():
    session = restaurant("restaurant.lisp", "serve-coffee-1.lisp")
    assert session.problems() == ["SERVE-COFFEE-1"]
    result = session.plan()
    assert len(result.plans) == 1
    plan = result.plans[0]
    assert shopchimp.plan_to_text(plan) == expected("serve-coffee-1")
    assert len(plan) == 18
    first = plan.actions[0]
    assert (first.name, first.args, first.cost) == ("!MOVE_BASE", ["PREMANIPULATIONAREAEASTCOUNTER1"], "1.0")
    assert repr(first) == "(!MOVE_BASE PREMANIPULATIONAREAEASTCOUNTER1)"
    roots = [n for n in plan.tree if n.parent == -1]
    assert [r.name for r in roots] == ["SERVE_COFFEE_TO_GUEST"]


# Unnamed method branches get generated names counted process-wide (as SHOP3's gensym), so
# the comparison runs in a fresh interpreter whose first session loads the files as the
# program does.
FIRST_SESSION = """
import sys, shopchimp
s = shopchimp.ShopSession()
for f in sys.argv[1:]:
    s.load_file(f)
print("\\0".join(shopchimp.plan_to_json(s.plan().plans[0]) for _ in range(3)), end="")
"""


@pytest.mark.skipif("SHOPCHIMP_CLI" not in os.environ, reason="needs the shopchimp program")
def test_same_json_as_the_program():
    files = [os.path.join(RESTAURANT, f) for f in ("restaurant.lisp", "world.lisp", "move-object-1.lisp")]
    program = subprocess.run([os.environ["SHOPCHIMP_CLI"], "shop", *files, "--format", "json"],
                             check=True, capture_output=True, text=True).stdout
    library = subprocess.run([sys.executable, "-c", FIRST_SESSION, *files],
                             check=True, capture_output=True, text=True).stdout.split("\0")
    assert library == [program] * 3


def test_options_by_keyword_and_limits():
    session = restaurant("restaurant.lisp", "serve-coffee-1.lisp")
    options = shopchimp.ShopOptions(which=shopchimp.Which.FIRST, record_tree=False,
                                    limits=shopchimp.Limits(nodes=3))
    assert options.limits.nodes == 3
    with pytest.raises(shopchimp.LimitReached):
        session.plan("serve-coffee-1", options)
    with pytest.raises(AttributeError):
        shopchimp.Limits(no_such_limit=1)
    assert session.plan("serve-coffee-1", shopchimp.ShopOptions(record_tree=False)).plans[0].tree == []


def test_errors_carry_their_place():
    session = shopchimp.ShopSession()
    with pytest.raises(shopchimp.Error) as caught:
        session.load_text("broken.lisp", "(defdomain d\n  (oops")
    error = caught.value
    assert isinstance(error, ValueError)
    assert (error.file, error.line) == ("broken.lisp", 2)
    assert error.column > 0
    assert str(error).startswith("broken.lisp:2:")
    with pytest.raises(shopchimp.Error, match="no problem named"):
        restaurant("restaurant.lisp", "serve-coffee-1.lisp").plan("nothing")


def test_postpass_and_validation():
    session = restaurant("restaurant.lisp", "serve-coffee-1.lisp")
    model = shopchimp.ExecutionModel.load_file(os.path.join(RESTAURANT, "restaurant.model"))
    serial = session.plan().plans[0]
    resources = shopchimp.parallelize(serial, model)
    assert resources.makespan < resources.serial_makespan
    causal = session.parallelize_causal("", serial, model)
    assert resources.makespan <= causal.makespan <= causal.serial_makespan
    assert all(a.time is not None for a in causal.plan.actions)
    assert max(a.time.earliest_end for a in causal.plan.actions) == causal.makespan
    checked = session.validate("", causal.plan, shopchimp.ValidateOptions(steps_only=True, orders=20))
    assert checked.valid and checked.orders_considered == 21
    wrong = shopchimp.read_plan_text("wrong.plan", "(!MOVE_TORSO TORSOUPPOSTURE)\n")
    verdict = session.validate("", wrong)
    assert not verdict.valid
    assert "first 0 of its 1 steps" in verdict.checked[0].summary


def test_translation_planned_by_chimp_validates():
    session = restaurant("restaurant.lisp", "world.lisp", "serve-coffee-held-blocked.lisp")
    translation = session.translate()
    domain = shopchimp.ChimpDomain.parse("t.ddl", translation.domain_text)
    problem = shopchimp.ChimpProblem.parse("t.pdl", translation.problem_text, domain)
    result = shopchimp.plan_chimp(problem, shopchimp.ChimpOptions(), check=True)
    assert result.found and result.check_problems == []
    assert result.plan.time_unit == "ms"
    assert session.validate("", result.plan, shopchimp.ValidateOptions(orders=10)).valid
    with pytest.raises(shopchimp.LimitReached):
        session.translate(limits=shopchimp.Limits(time_seconds=1e-9))


def test_plans_written_and_read_back(tmp_path):
    plan = restaurant("restaurant.lisp", "serve-coffee-1.lisp").plan().plans[0]
    path = str(tmp_path / "plan.json")
    shopchimp.write_text_file(path, shopchimp.plan_to_json(plan))
    back = shopchimp.read_plan_file(path)
    assert [(a.name, a.args) for a in back.actions] == [(a.name, a.args) for a in plan.actions]
    assert back.total_cost == plan.total_cost
