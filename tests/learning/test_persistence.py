"""Saving and loading agents (spec §5.5 last item, §6.5; issue 5 item 4)."""

import os
import zipfile

import numpy as np
import pytest

from tbsim.learning import (
    GridTileCoder,
    LearningFileError,
    MountainCar,
    SarsaLambda,
    TrueOnlineSarsaLambda,
    WatkinsQLambda,
    load_agent,
    make_agent,
    mountain_car_coder,
    read_agent_metadata,
    run_episode,
    save_agent,
)
from tbsim.learning import persistence


def grid():
    return GridTileCoder([-1.2, -0.07], [0.5, 0.07], [8, 8], 8, seed=9)


def mc_agent(name="sarsa", coder=None, **kw):
    coder = coder if coder is not None else grid()
    kw = {"alpha_total": 0.5, "gamma": 0.99, "lam": 0.9, "epsilon": 0.1, "seed": 3, **kw}
    return make_agent(name, 3, None, coder, **kw)


def play(agent, env, episodes):
    return [run_episode(env, agent, max_steps=300).steps for _ in range(episodes)]


@pytest.mark.parametrize("name", ["sarsa", "watkins", "naive", "peng", "true_online"])
@pytest.mark.parametrize("coder_kind", ["grid", "tiles3"])
def test_save_load_continue_is_bit_identical(tmp_path, name, coder_kind):
    make_coder = grid if coder_kind == "grid" else mountain_car_coder
    uninterrupted = mc_agent(name, make_coder())
    env_a = MountainCar(seed=5)
    play(uninterrupted, env_a, 3)
    steps_a = play(uninterrupted, env_a, 2)

    first = mc_agent(name, make_coder())
    env_b = MountainCar(seed=5)
    play(first, env_b, 3)
    path = tmp_path / "agent.npz"
    save_agent(first, path, metadata={"scenario": "mountain-car"})
    resumed = load_agent(path)  # coder rebuilt from the file
    steps_b = play(resumed, env_b, 2)
    assert steps_a == steps_b
    assert np.array_equal(uninterrupted.weights, resumed.weights)
    assert uninterrupted.rng.random() == resumed.rng.random()
    assert resumed.episodes == uninterrupted.episodes


def test_save_in_mid_episode_and_continue(tmp_path):
    env = MountainCar(seed=1)
    a = mc_agent()
    obs, _ = env.reset(seed=2)
    act = a.start(obs)
    for _ in range(40):
        obs, r, *_ = env.step(act)
        act = a.step(r, obs)
    a.save(str(tmp_path / "mid.npz"))
    b = mc_agent()
    b.load(str(tmp_path / "mid.npz"))
    assert b.in_episode and b.n_traces == a.n_traces
    for _ in range(60):
        obs, r, *_ = env.step(act)
        act_a = a.step(r, obs)
        act_b = b.step(r, obs)
        assert act_a == act_b
        act = act_a
    a.end(-1.0)
    b.end(-1.0)
    assert np.array_equal(a.weights, b.weights)


def test_tiles3_contents_are_restored_into_a_fresh_coder(tmp_path):
    a = mc_agent(coder=mountain_car_coder())
    play(a, MountainCar(seed=0), 2)
    a.save(str(tmp_path / "a.npz"))
    fresh = mountain_car_coder()
    b = load_agent(tmp_path / "a.npz", features=fresh)
    assert fresh.iht.dictionary == a.features.iht.dictionary
    obs = (-0.3, 0.01)
    assert np.array_equal(a.q(obs), b.q(obs))


def test_metadata_and_requirements(tmp_path):
    a = mc_agent()
    path = tmp_path / "a.npz"
    save_agent(a, path, metadata={"actions": [-1, 0, 1], "tbsim_version": "0.1.0"})
    meta = read_agent_metadata(path)
    assert meta["algorithm"] == "sarsa_lambda" and meta["metadata"]["actions"] == [-1, 0, 1]
    load_agent(path, require={"actions": [-1, 0, 1]})
    with pytest.raises(LearningFileError, match="actions"):
        load_agent(path, require={"actions": [-1, 1]})


def test_mismatched_coder_and_agent_are_refused(tmp_path):
    a = mc_agent()
    path = tmp_path / "a.npz"
    a.save(str(path))
    other = GridTileCoder([-1.2, -0.07], [0.5, 0.07], [8, 8], 8, seed=10)
    with pytest.raises(LearningFileError, match="offsets"):
        load_agent(path, features=other)
    with pytest.raises(LearningFileError, match="watkins"):
        mc_agent("watkins").load(str(path))
    with pytest.raises(LearningFileError, match="hyperparameters"):
        mc_agent(gamma=0.9).load(str(path))
    with pytest.raises(LearningFileError, match="coder"):
        mc_agent(coder=mountain_car_coder()).load(str(path))


def test_failed_load_leaves_the_agent_and_its_iht_unchanged(tmp_path):
    a = mc_agent(coder=mountain_car_coder())
    play(a, MountainCar(seed=0), 1)
    path = tmp_path / "a.npz"
    a.save(str(path))
    with np.load(path) as npz:
        arrays = {k: npz[k] for k in npz.files}
    arrays["trace_idx"] = np.array([10**9])  # a well-formed file with an impossible trace
    arrays["trace_val"] = np.array([1.0])
    np.savez(path, **arrays)
    b = mc_agent(coder=mountain_car_coder(), seed=4)
    play(b, MountainCar(seed=1), 1)
    before = b.weights.copy()
    table = dict(b.features.iht.dictionary)
    draw = b.rng.bit_generator.state
    with pytest.raises(LearningFileError, match="trace index"):
        b.load(str(path))
    assert np.array_equal(before, b.weights)
    assert b.features.iht.dictionary == table and b.rng.bit_generator.state == draw


def test_custom_features_need_features_on_load(tmp_path):
    agent = SarsaLambda(2, 4, lambda o: np.array([o]), alpha=0.1, gamma=1, lam=0, epsilon=0)
    path = tmp_path / "c.npz"
    agent.save(str(path))
    with pytest.raises(LearningFileError, match="features="):
        load_agent(path)
    back = load_agent(path, features=lambda o: np.array([o]))
    assert back.n_weights == 4


@pytest.mark.parametrize("damage", ["truncate", "flip", "garbage", "empty"])
def test_corrupt_files_give_a_clear_error(tmp_path, damage):
    path = tmp_path / "a.npz"
    mc_agent().save(str(path))
    data = path.read_bytes()
    if damage == "truncate":
        path.write_bytes(data[: len(data) // 2])
    elif damage == "flip":  # inside the weights member: the CRC check catches it
        i = data.index(b"weights.npy") + 400
        path.write_bytes(data[:i] + bytes([data[i] ^ 0xFF]) + data[i + 1:])
    elif damage == "garbage":
        path.write_bytes(b"not an npz at all" * 10)
    else:
        path.write_bytes(b"")
    with pytest.raises(LearningFileError) as info:
        load_agent(path)
    assert str(path) in str(info.value)


def test_missing_file_foreign_npz_and_newer_version(tmp_path):
    with pytest.raises(LearningFileError, match="no such file"):
        load_agent(tmp_path / "nope.npz")
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, x=np.zeros(3))
    with pytest.raises(LearningFileError, match="not a saved tbsim learning agent"):
        load_agent(foreign)
    path = tmp_path / "a.npz"
    mc_agent().save(str(path))
    with np.load(path) as npz:
        arrays = {k: npz[k] for k in npz.files}
    arrays["format_version"] = np.array(persistence.FORMAT_VERSION + 1)
    np.savez(path, **arrays)
    with pytest.raises(LearningFileError, match="newer"):
        load_agent(path)
    arrays["format_version"] = np.array(persistence.FORMAT_VERSION)
    arrays["weights"] = arrays["weights"][:, :10]
    np.savez(path, **arrays)
    with pytest.raises(LearningFileError, match="weights"):
        load_agent(path)


def test_saves_are_atomic(tmp_path, monkeypatch):
    path = tmp_path / "a.npz"
    mc_agent().save(str(path))
    good = path.read_bytes()

    def exploding_savez(fh, **arrays):
        fh.write(b"partial")
        raise OSError("disk full")

    monkeypatch.setattr(persistence.np, "savez", exploding_savez)
    with pytest.raises(OSError, match="disk full"):
        mc_agent(seed=99).save(str(path))
    assert path.read_bytes() == good  # the old file is intact ...
    assert os.listdir(tmp_path) == ["a.npz"]  # ... and no temporary file is left behind
    assert zipfile.is_zipfile(path)


def test_watkins_and_true_online_extras_round_trip(tmp_path):
    c = grid()
    w = WatkinsQLambda(3, c.n_features, c, alpha=0.01, gamma=0.9, lam=0.8, epsilon=0.1,
                       cut_on="post_update", stale_q_last=True)
    w.save(str(tmp_path / "w.npz"))
    back = load_agent(tmp_path / "w.npz")
    assert back.cut_on == "post_update" and back.stale_q_last
    t = TrueOnlineSarsaLambda(3, c.n_features, c, alpha=0.01, gamma=0.9, lam=0.8, epsilon=0.1)
    t.save(str(tmp_path / "t.npz"))
    assert isinstance(load_agent(tmp_path / "t.npz"), TrueOnlineSarsaLambda)
