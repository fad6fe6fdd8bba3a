"""The Gymnasium-style environment."""
import os

import numpy as np
import pytest

import porca
from porca.env import CrowdDrivingEnv


def rollout(env, seed, policy):
    obs, info = env.reset(seed=seed)
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += reward
        steps += 1
        assert env.observation_space.contains(obs)
        if terminated or truncated:
            return total, steps, info


def test_reset_and_step_follow_gymnasiums_api():
    env = CrowdDrivingEnv("oncoming_crowd", max_pedestrians=5)
    obs, info = env.reset(seed=3)
    assert obs.shape == env.observation_space.shape == (8 + 6 * 5,)
    assert obs.dtype == np.float64 and "trial_seed" in info
    out = env.step(0)
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert env.action_space.contains(1) and not env.action_space.contains(3)


def test_an_episode_ends_with_the_clis_record_and_is_reproducible():
    env = CrowdDrivingEnv("oncoming_crowd", max_pedestrians=10)
    a = rollout(env, 5, lambda obs: 0)
    b = rollout(env, 5, lambda obs: 0)
    assert a[0] == b[0] and a[1] == b[1]
    record = a[2]["record"]
    assert record["decisions"] == a[1]
    assert record["seed"] == env.trial_seed


def test_the_reward_is_the_papers_terms():
    env = CrowdDrivingEnv("oncoming_crowd")
    env.reset(seed=1)
    vmax = env.scenario.max_speed
    _, r, _, _, info = env.step(1)  # MAINTAIN from standstill, nobody hit
    assert info["collisions"] == 0
    v = env.world.observe().vehicle_speed
    assert r == pytest.approx((v - vmax) / vmax)  # the speed term only
    _, r, _, _, _ = env.step(0)  # ACCELERATE: the action penalty too
    v = env.world.observe().vehicle_speed
    assert r == pytest.approx((v - vmax) / vmax - 0.1)


def test_bad_actions_are_exceptions():
    env = CrowdDrivingEnv("oncoming_crowd")
    with pytest.raises(RuntimeError):
        env.step(0)
    env.reset(seed=0)
    for bad in [3, -1, 1.5, "go", None, True]:
        with pytest.raises(porca.InputError):
            env.step(bad)


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


@pytest.mark.skipif(os.environ.get("PORCA_SANITIZED") == "1",
                    reason="ASan holds freed memory in quarantine: RSS measures it, not us (Release runs this)")
def test_memory_stays_flat_over_a_thousand_resets():
    env = CrowdDrivingEnv("plaza_150")
    for seed in range(100):  # warm up allocators and caches
        env.reset(seed=seed)
        env.step(0)
    before = rss_kib()
    for seed in range(1000):
        env.reset(seed=seed)
        env.step(0)
    grown = rss_kib() - before
    assert grown < 8 * 1024, f"RSS grew by {grown} KiB over 1000 resets"


def test_gymnasiums_own_checker_passes_where_gymnasium_is_installed():
    gymnasium = pytest.importorskip("gymnasium")  # not packaged for Debian 12: skipped here
    from gymnasium.utils.env_checker import check_env
    env = CrowdDrivingEnv("oncoming_crowd", max_pedestrians=5)
    assert isinstance(env, gymnasium.Env)
    check_env(env, skip_render_check=True)
