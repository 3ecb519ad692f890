"""The run context: per-run state, seeded streams independent across seeds and keys."""

from tbsim.kernel.context import RunContext


def test_random_seed_is_stable_and_mixes_nearby_seeds():
    a = RunContext(seed=1)
    assert a.random_seed("ball", 4) == RunContext(seed=1).random_seed("ball", 4)
    firsts = [RunContext(seed=s).java_random("ball", 4).next_double() for s in range(1, 21)]
    # java.util.Random(1..20) all start near 0.73; mixed seeds must be spread over [0, 1)
    assert max(firsts) - min(firsts) > 0.5
    assert a.random_seed("ball", 4) != a.random_seed("ball", 5)


def test_shared_state_belongs_to_one_context():
    a, b = RunContext(), RunContext()
    a.shared_state("Team")["x"] = 1
    assert a.shared_state("Team") == {"x": 1}
    assert b.shared_state("Team") == {}
    assert b.shared_state("Other", lambda: {"n": 0}) == {"n": 0}
