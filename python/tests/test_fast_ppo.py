"""LeanPPO (training/lean_ppo.py) against stock SB3 PPO: the same rollout, the same update, loadable by PPO.load.

Both models are built with the same seed on identical environment stacks (stock: DummyVecEnv + VecMonitor; lean:
LeanVecEnv + VecMonitor; optionally VecNormalize over either) and run `learn` for one rollout, which ends
with one update. The lean path evaluates the networks in numpy float32 (OpenBLAS, numpy's tanh) where SB3 uses
torch float32, so the two agree to float32 rounding (about 1 ulp), not bitwise: arrays are compared with
`atol = rtol = 1e-6` (returns of magnitude 10 have an ulp of 1e-6) and the maximum differences are printed
(`pytest -s`). The random draws are the same: the actions' noise comes from torch's generator in SB3's order.
"""

import numpy as np
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize

from auv_fmu_gym.envs import ENVS
from auv_fmu_gym.training.lean_ppo import LeanPPO, LeanVecEnv, NumpyActorCritic, jax_available, resolve_impl
from auv_fmu_gym.training.sb3 import build_model, make_vec_env, silent_logger

N_ENVS, N_STEPS = 3, 64
# Short episodes so that the rollout holds truncations (terminal-value bootstrap) and automatic resets.
ENV = {"path": "random", "current": "training", "n_waypoints": 3, "max_steps": 40}
ARRAYS = ("observations", "actions", "rewards", "episode_starts", "values", "log_probs", "advantages", "returns")


def _stack(agent, fmu_path, lean, normalize, n_envs=N_ENVS):
    venv = (LeanVecEnv if lean else DummyVecEnv)([lambda: ENVS[agent](fmu=fmu_path, **ENV) for _ in range(n_envs)])
    venv.seed(0)
    venv = VecMonitor(venv, info_keywords=("is_success",))
    return VecNormalize(venv, gamma=0.99, clip_obs=10.0) if normalize else venv


def _run(agent, fmu_path, lean, normalize=False, net_arch=None, n_envs=N_ENVS):
    torch.set_num_threads(1)
    venv = _stack(agent, fmu_path, lean, normalize, n_envs)
    algorithm = LeanPPO if lean else PPO
    model = algorithm(
        "MlpPolicy",
        venv,
        seed=0,
        device="cpu",
        n_steps=N_STEPS,
        batch_size=64,
        n_epochs=2,
        gamma=0.99,
        learning_rate=3e-4,
        policy_kwargs={"net_arch": net_arch or {"pi": [64, 64], "vf": [64, 64]}, "log_std_init": -0.5},
        verbose=0,
    )
    model.set_logger(silent_logger())  # built here, not by build_model: its logger too
    model.learn(n_envs * N_STEPS)  # one rollout, then one update (n_epochs passes)
    buffer = model.rollout_buffer
    result = {k: np.asarray(getattr(buffer, k), np.float64).copy() for k in ARRAYS}
    result["parameters"] = torch.nn.utils.parameters_to_vector(model.policy.parameters()).detach().numpy().copy()
    result["episodes"] = [(float(e["r"]), int(e["l"])) for e in model.ep_info_buffer]
    result["lean_path"] = getattr(model, "_lean_net", None) is not None
    venv.close()
    return result


def _compare(stock, lean, tol=1e-6):
    report = {}
    for k in (*ARRAYS, "parameters"):
        diff = np.abs(stock[k] - lean[k])
        report[k] = float(diff.max())
        np.testing.assert_allclose(lean[k], stock[k], rtol=tol, atol=tol, err_msg=k)
    return report


@pytest.mark.parametrize(
    ("agent", "normalize", "n_envs"),
    [
        ("CrossTrack", False, N_ENVS),
        ("PathFollowing", False, N_ENVS),
        ("CrossTrack", True, N_ENVS),
        ("CrossTrack", False, 1),
    ],
)
def test_first_rollout_and_update_equal_stock_ppo(fmu_path, agent, normalize, n_envs):
    stock = _run(agent, fmu_path, lean=False, normalize=normalize, n_envs=n_envs)
    lean = _run(agent, fmu_path, lean=True, normalize=normalize, n_envs=n_envs)
    assert lean["lean_path"] and not stock["lean_path"]
    # The same episodes ended in the rollout (several truncations at 40 steps: the bootstrap is exercised).
    assert len(stock["episodes"]) >= n_envs and any(n == ENV["max_steps"] for _, n in stock["episodes"])
    assert [n for _, n in lean["episodes"]] == [n for _, n in stock["episodes"]]
    np.testing.assert_allclose([r for r, _ in lean["episodes"]], [r for r, _ in stock["episodes"]], atol=1e-5)
    report = _compare(stock, lean)
    figures = ", ".join(f"{k} {v:.2g}" for k, v in report.items())
    print(f"\n{agent} normalize={normalize} n_envs={n_envs}: max |lean - stock| {figures}")
    # After one update the parameters agree to 1e-5 (measured: a few 1e-8).
    np.testing.assert_allclose(lean["parameters"], stock["parameters"], rtol=0, atol=1e-5)


def test_unsupported_policy_falls_back_to_stock_bitwise(fmu_path):
    arch = {"pi": [32], "vf": [64, 64]}  # actor and critic of different depths: SB3's own collect_rollouts
    stock = _run("CrossTrack", fmu_path, lean=False, net_arch=arch)
    lean = _run("CrossTrack", fmu_path, lean=True, net_arch=arch)
    assert not lean["lean_path"]
    for k in ARRAYS:
        # LeanVecEnv returns exactly what DummyVecEnv returns.
        np.testing.assert_array_equal(lean[k], stock[k], err_msg=k)
    # The update differs by the fused Adam's rounding only (measured: 3e-8).
    np.testing.assert_allclose(lean["parameters"], stock["parameters"], rtol=0, atol=1e-6)


def test_lean_ppo_uses_fused_adam_unless_told_otherwise(fmu_path):
    venv = DummyVecEnv([lambda: ENVS["CrossTrack"](fmu=fmu_path, **ENV)])
    model = LeanPPO("MlpPolicy", venv, device="cpu", n_steps=64, batch_size=64)
    assert model.policy.optimizer.defaults["fused"] and model.policy.optimizer.defaults["eps"] == 1e-5
    mine = {"optimizer_kwargs": {"eps": 1e-7}}
    model = LeanPPO("MlpPolicy", venv, device="cpu", n_steps=64, batch_size=64, policy_kwargs=mine)
    assert not model.policy.optimizer.defaults["fused"] and model.policy.optimizer.defaults["eps"] == 1e-7
    venv.close()


@pytest.mark.parametrize(
    ("pi", "vf", "activation"),
    [([64, 64], [64, 64], torch.nn.Tanh), ([32, 16], [64, 8], torch.nn.ReLU), ([], [], torch.nn.Tanh)],
)
def test_numpy_actor_critic_equals_torch(pi, vf, activation):
    from gymnasium import spaces
    from stable_baselines3.common.policies import ActorCriticPolicy

    torch.manual_seed(3)
    policy = ActorCriticPolicy(
        spaces.Box(-1, 1, (11,), np.float32),
        spaces.Box(-1, 1, (3,), np.float32),
        lambda _: 3e-4,
        net_arch={"pi": pi, "vf": vf},
        activation_fn=activation,
    )
    obs = np.random.default_rng(0).normal(0, 2, (10, 11)).astype(np.float32)
    with torch.no_grad():
        latent_pi, latent_vf = policy.mlp_extractor(torch.from_numpy(obs))
        mean, value = policy.action_net(latent_pi).numpy(), policy.value_net(latent_vf).numpy()[:, 0]
    net = NumpyActorCritic(policy, 10)
    got_mean, got_value = net.forward(obs)
    np.testing.assert_allclose(got_mean, mean, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(got_value, value, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(net.values(obs[:1]), value[:1], rtol=1e-6, atol=1e-6)  # batch of one (bootstrap)


def test_lean_vec_env_equals_dummy_vec_env(fmu_path, tmp_path):
    """Under VecMonitor: the same observations, rewards, dones, infos (terminal observations included) and
    monitor.csv rows."""
    actions = np.random.default_rng(1).uniform(-1, 1, (120, N_ENVS, 1)).astype(np.float32)
    runs = []
    for lean in (False, True):
        vec = LeanVecEnv if lean else DummyVecEnv
        venv = vec([lambda: ENVS["CrossTrack"](fmu=fmu_path, **ENV) for _ in range(N_ENVS)])
        venv.seed(5)
        csv = tmp_path / f"{lean}.monitor.csv"
        venv = VecMonitor(venv, filename=str(csv), info_keywords=("is_success",))
        steps = [venv.reset()]
        for a in actions:
            steps.append(venv.step(a))
        venv.close()
        rows = [line.split(",") for line in csv.read_text().splitlines()[2:]]
        runs.append((steps, [(r[0], r[1], r[3]) for r in rows]))  # r, l, is_success (not the wall time t)
    (stock, stock_rows), (lean, lean_rows) = runs
    np.testing.assert_array_equal(lean[0], stock[0])
    for (o1, r1, d1, i1), (o2, r2, d2, i2) in zip(stock[1:], lean[1:], strict=True):
        np.testing.assert_array_equal(o2, o1)
        assert r2.dtype == r1.dtype and d2.dtype == d1.dtype
        np.testing.assert_array_equal(r2, r1)
        np.testing.assert_array_equal(d2, d1)
        for a, b in zip(i1, i2, strict=True):
            assert a.keys() == b.keys()
            for k in a:
                if k == "terminal_observation":
                    np.testing.assert_array_equal(b[k], a[k])
                elif k == "episode":
                    assert (b[k]["r"], b[k]["l"]) == (a[k]["r"], a[k]["l"])
                else:
                    assert b[k] == a[k], k
    assert len(stock_rows) >= N_ENVS and lean_rows == stock_rows


@pytest.mark.parametrize("impl", ["lean", "jax"])
def test_saved_lean_model_loads_with_stock_ppo(fmu_path, tmp_path, impl):
    if impl == "jax" and not jax_available():
        pytest.skip("the jax extra is not installed")
    preset = {
        "ppo_impl": impl,
        "ppo": {"n_steps": 32, "batch_size": 32, "n_epochs": 1},
        "policy": {"pi": [64, 64], "vf": [64, 64], "activation": "tanh", "log_std_init": 0.0},
    }
    venv = make_vec_env("PathFollowing", 2, 0, {"fmu": fmu_path, "max_steps": 100}, vector="fmpy")
    assert isinstance(venv, LeanVecEnv)
    model = build_model("PathFollowing", preset, venv, 0)
    assert type(model).__name__ == {"lean": "LeanPPO", "jax": "JaxPPO"}[impl] and isinstance(model, LeanPPO)
    model.learn(64)
    assert model._lean_net is not None
    model.save(tmp_path / "model.zip")
    venv.close()
    loaded = PPO.load(tmp_path / "model.zip", device="cpu")
    assert type(loaded) is PPO and not hasattr(loaded, "_lean_net")
    obs = np.random.default_rng(2).uniform(-1, 1, (50, 11)).astype(np.float32)
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0])
    for a, b in zip(loaded.policy.parameters(), model.policy.parameters(), strict=True):
        assert torch.equal(a, b)


def test_impl_switch(fmu_path, monkeypatch):
    preset = {
        "ppo": {"n_steps": 16, "batch_size": 16, "n_epochs": 1},
        "policy": {"pi": [8], "vf": [8], "activation": "tanh"},
    }
    monkeypatch.delenv("AUV_PPO_IMPL", raising=False)
    # The default: the compiled update where its extra is installed (make test installs it), else LeanPPO.
    assert resolve_impl() == ("jax" if jax_available() else "lean") and resolve_impl("sb3") == "sb3"
    stock_env = make_vec_env("CrossTrack", 1, 0, {"fmu": fmu_path}, impl="sb3")
    assert type(stock_env) is DummyVecEnv
    assert type(build_model("CrossTrack", dict(preset, ppo_impl="sb3"), stock_env, 0)) is PPO
    assert type(build_model("CrossTrack", dict(preset, ppo_impl="lean"), stock_env, 0)) is LeanPPO
    if jax_available():
        from auv_fmu_gym.training.jax_ppo import JaxPPO

        assert type(build_model("CrossTrack", preset, stock_env, 0)) is JaxPPO
        assert issubclass(JaxPPO, LeanPPO)
    else:
        with pytest.raises(ValueError, match="needs the jax extra"):
            resolve_impl("jax")
    monkeypatch.setenv("AUV_PPO_IMPL", "sb3")
    assert type(build_model("CrossTrack", preset, stock_env, 0)) is PPO  # the environment variable
    assert type(build_model("CrossTrack", dict(preset, ppo_impl="lean"), stock_env, 0)) is LeanPPO  # preset wins
    stock_env.close()
    with pytest.raises(ValueError, match="ppo_impl must be one of jax, lean, sb3"):
        resolve_impl("fast")
