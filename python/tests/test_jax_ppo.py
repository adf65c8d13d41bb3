"""JaxPPO (training/jax_ppo.py), the compiled update, against stock SB3's `PPO.train`.

From identical parameters, an identical Adam state and an identical rollout buffer (one real rollout of the
preset's environments), with numpy's generator in the same state (it draws the minibatches), one update of each
gives the same parameters, Adam moments and `train/*` records to float32 rounding: held to 1e-5 (the maximum
differences are printed, `pytest -s`). Two updates in a row, so that the second starts from an Adam state with a
step count, as every update of a run but the first does. The presets' own PPO settings (value clipping, the entropy
term, advantage normalization, gradient clipping, their minibatch sizes and epochs), on a shorter rollout.
"""

import copy

import numpy as np
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.logger import Logger

pytest.importorskip("jax")

from auv_fmu_gym.training.jax_ppo import JaxPPO, jax_unsupported
from auv_fmu_gym.training.presets import load_preset
from auv_fmu_gym.training.sb3 import build_model, make_vec_env

RECORDS = ("entropy_loss", "policy_gradient_loss", "value_loss", "approx_kl", "clip_fraction", "loss", "std")


class Records(Logger):
    def __init__(self):
        super().__init__(folder=None, output_formats=[])
        self.seen = {}

    def record(self, key, value, exclude=None):
        self.seen[key] = value


def _vector(model) -> np.ndarray:
    return torch.nn.utils.parameters_to_vector(model.policy.parameters()).detach().numpy().copy()


def _moments(model) -> np.ndarray:
    state = model.policy.optimizer.state
    return np.concatenate(
        [
            np.concatenate([state[p]["exp_avg"].numpy().ravel(), state[p]["exp_avg_sq"].numpy().ravel()])
            for p in model.policy.parameters()
        ]
    )


def _pair(fmu_path, preset_name, agent, n_steps, target_kl=None):
    """A stock PPO that ran one rollout (its update not yet), and a JaxPPO with its parameters and buffer."""
    torch.set_num_threads(1)
    preset = load_preset(preset_name)
    ppo = dict(preset["ppo"], n_steps=n_steps, target_kl=target_kl)
    preset = dict(preset, ppo=ppo, ppo_impl="lean")
    env = dict(preset["env"], fmu=fmu_path)
    if "curriculum" in preset:
        env["level"] = "advanced"
    venv = make_vec_env(agent, preset["n_envs"], 0, env)
    stock = build_model(agent, preset, venv, 0)
    stock.train = lambda: None  # the rollout only
    stock.learn(preset["n_envs"] * n_steps)
    del stock.train
    assert type(stock).__name__ == "LeanPPO"
    compiled = JaxPPO("MlpPolicy", venv, seed=0, device="cpu", policy_kwargs=stock.policy_kwargs, **ppo)
    compiled.policy.load_state_dict(stock.policy.state_dict())
    compiled.policy.optimizer.load_state_dict(stock.policy.optimizer.state_dict())
    compiled.rollout_buffer = copy.deepcopy(stock.rollout_buffer)
    compiled._current_progress_remaining = stock._current_progress_remaining
    assert jax_unsupported(compiled) is None
    return stock, compiled, venv


@pytest.mark.parametrize(
    ("preset", "agent", "n_steps"),
    [("paper", "CrossTrack", 512), ("colav-paper", "PathColav", 256), ("fast", "CrossTrack", 256)],
)
def test_one_update_equals_sb3s(fmu_path, preset, agent, n_steps):
    stock, compiled, venv = _pair(fmu_path, preset, agent, n_steps)
    assert np.array_equal(_vector(stock), _vector(compiled))
    start = _vector(stock)
    rollout = copy.deepcopy(stock.rollout_buffer)  # SB3's update flattens its buffer in place
    for update in range(2):
        stock.set_logger(Records())
        compiled.set_logger(Records())
        stock.rollout_buffer, compiled.rollout_buffer = copy.deepcopy(rollout), copy.deepcopy(rollout)
        np.random.seed(update)  # noqa: NPY002 (the generator SB3 draws its minibatches from)
        PPO.train(stock)  # SB3's own update (LeanPPO's is PPO's, with validation off)
        np.random.seed(update)  # noqa: NPY002 (the generator SB3 draws its minibatches from)
        compiled.train()
        got, want = _vector(compiled), _vector(stock)
        moved = np.abs(want - start).max()
        diff = np.abs(got - want).max()
        mdiff = np.abs(_moments(compiled) - _moments(stock)).max()
        records = {k: (compiled.logger.seen[f"train/{k}"], stock.logger.seen[f"train/{k}"]) for k in RECORDS}
        print(
            f"\n{preset} update {update}: parameters moved {moved:.3g}, max |jax - sb3| {diff:.2g}, moments {mdiff:.2g}"
        )
        assert moved > 1e-4  # the update did something the comparison can see
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-5)
        np.testing.assert_allclose(_moments(compiled), _moments(stock), rtol=1e-4, atol=1e-7)
        for k, (a, b) in records.items():
            np.testing.assert_allclose(a, b, rtol=1e-4, atol=1e-6, err_msg=k)
        assert compiled.logger.seen["train/n_updates"] == stock.logger.seen["train/n_updates"]
        step = [stock.policy.optimizer.state[p]["step"] for p in stock.policy.parameters()]
        assert [float(s) for s in step] == [
            float(compiled.policy.optimizer.state[p]["step"]) for p in compiled.policy.parameters()
        ]
    venv.close()


def test_the_kl_early_stop_stops_where_sb3s_does(fmu_path):
    """A target KL small enough to stop inside the first epoch: the same minibatches applied, the same count."""
    stock, compiled, venv = _pair(fmu_path, "fast", "CrossTrack", 256, target_kl=1e-5)
    stock.set_logger(Records())
    compiled.set_logger(Records())
    np.random.seed(3)  # noqa: NPY002 (the generator SB3 draws its minibatches from)
    PPO.train(stock)
    np.random.seed(3)  # noqa: NPY002 (the generator SB3 draws its minibatches from)
    compiled.train()
    assert stock.logger.seen["train/n_updates"] == compiled.logger.seen["train/n_updates"] < stock.n_epochs
    np.testing.assert_allclose(_vector(compiled), _vector(stock), rtol=0, atol=1e-5)
    np.testing.assert_allclose(compiled.logger.seen["train/approx_kl"], stock.logger.seen["train/approx_kl"], rtol=1e-4)
    venv.close()


def test_what_the_compiled_path_does_not_cover_is_sb3s_update_and_said(fmu_path):
    """A rollout that is not a whole number of minibatches (SB3's last minibatch is shorter): JaxPPO says so once
    and runs SB3's own update, bitwise."""
    torch.set_num_threads(1)
    preset = dict(load_preset("fast"), ppo_impl="jax")
    venv = make_vec_env("CrossTrack", 1, 0, dict(preset["env"], fmu=fmu_path))
    policy = {"net_arch": {"pi": [8], "vf": [8]}, "optimizer_kwargs": {"eps": 1e-5, "fused": True}}  # the same Adam
    kwargs = {"n_steps": 48, "batch_size": 32, "n_epochs": 2, "policy_kwargs": policy}
    compiled, stock = (cls("MlpPolicy", venv, seed=0, device="cpu", **kwargs) for cls in (JaxPPO, PPO))
    assert "whole number of minibatches" in jax_unsupported(compiled)
    stock.policy.load_state_dict(compiled.policy.state_dict())
    stock.policy.optimizer.load_state_dict(compiled.policy.optimizer.state_dict())
    for m in (compiled, stock):
        m.set_logger(Records())
    compiled.train = lambda: None  # the rollout only
    compiled.learn(48)
    del compiled.train
    rollout = compiled.rollout_buffer
    stock.rollout_buffer, compiled.rollout_buffer = copy.deepcopy(rollout), copy.deepcopy(rollout)
    stock._current_progress_remaining = compiled._current_progress_remaining
    np.random.seed(5)  # noqa: NPY002 (the generator SB3 draws its minibatches from)
    with pytest.warns(UserWarning, match="whole number of minibatches.*SB3's own"):
        compiled.train()
    np.random.seed(5)  # noqa: NPY002
    PPO.train(stock)
    assert np.array_equal(_vector(compiled), _vector(stock))
    venv.close()
