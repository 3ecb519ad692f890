"""rgb_array frames through tbsim's own renderer (the Pillow canvas)."""

from __future__ import annotations

import builtins

import numpy as np
import pytest

pytest.importorskip("gymnasium")

from tbsim.errors import TbsimError


def test_rgb_array_frames():
    pytest.importorskip("PIL")
    from tbsim.envs import ShootingEnv, SoccerRobotEnv

    env = ShootingEnv(render_mode="rgb_array", render_width=240)
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.shape == (141, 240, 3)
    assert (frame == (0, 0x90, 0)).all(axis=2).mean() > 0.5  # the green field (background)
    env.step(9)
    assert not np.array_equal(env.render(), frame)  # something moved
    robot = SoccerRobotEnv(render_mode="rgb_array", render_width=200)
    robot.reset(seed=1)
    assert robot.render().shape[1] == 200


def test_render_without_mode_warns_and_returns_none():
    from tbsim.envs import ShootingEnv

    env = ShootingEnv()
    env.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode"):
        assert env.render() is None


def test_missing_pillow_is_a_clear_error(monkeypatch):
    from tbsim.envs import InterceptionEnv

    real_import = builtins.__import__

    def no_pil(name, *args, **kwargs):
        if name == "PIL" or name.startswith("PIL."):
            raise ImportError("No module named 'PIL'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pil)
    with pytest.raises(TbsimError, match=r"needs Pillow.*tbsim\[images\]"):
        InterceptionEnv(render_mode="rgb_array")
    with pytest.raises(ValueError, match="human"):
        InterceptionEnv(render_mode="human")
