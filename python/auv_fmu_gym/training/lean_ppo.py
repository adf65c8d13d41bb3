"""PPO with a lean rollout path: the same algorithm as Stable-Baselines3's PPO, less Python and torch per step.

`LeanPPO` is SB3's `PPO` with one method replaced, `collect_rollouts`. Each vector step evaluates a float32 numpy
copy of the actor and critic (`NumpyActorCritic`, refreshed from the torch policy at the start of every rollout,
so after every update) once for all the environments, actor and critic side by side in one batched product per
layer, and draws the Gaussian's action and log-probability directly:

    eps ~ N(0, 1)   drawn by torch's default generator into an (n_envs, action_dim) tensor, as SB3's
                    `Normal.rsample` draws it (same generator, same shape, same order)
    action   = mean + std * eps
    log_prob = sum over the action dims of -(action - mean)^2 / (2 std^2) - log std - log sqrt(2 pi)

instead of building `Normal` distributions (the log-probabilities in torch's order of operations, for the whole
rollout at its end, from the actions and the means kept per step). The rollout buffer is written in place; the
callbacks' `locals` hold what SB3's do except `log_probs` (`actions` is the buffer's row, `values` a numpy
array). The terminal-value bootstrap of truncated episodes, GAE (`RolloutBuffer.compute_returns_and_advantage`),
`train()` (clipping, losses, normalization of advantages), saving and loading are SB3's, untouched.
A saved `LeanPPO` is an ordinary PPO zip: `PPO.load` reads it.

The optimizer is SB3's (Adam, eps 1e-5) in torch's fused CPU implementation (`fused=True`: one kernel for all the
parameters instead of a Python loop over the 13 tensors), unless the policy_kwargs name an optimizer or its
arguments: the same Adam update, 4x cheaper per minibatch step (0.24 against 0.95 ms measured), 10% of a `paper`
update. Torch's distributions skip their argument validation (a check that never changes a number) during
`train()`.

Anything the lean path does not cover (state-dependent exploration, other distributions or feature extractors,
actor and critic of different depths or activations, squashed outputs, another rollout buffer class, a policy
off the CPU) falls back to SB3's own `collect_rollouts`.

The numbers differ from SB3's only by float32 rounding (numpy's BLAS and tanh against torch's), about 1e-7:
python/tests/test_fast_ppo.py compares a rollout and an update of both.

`LeanVecEnv` is SB3's `DummyVecEnv` without the per-step deep copy of the infos and the dict-of-buffers
round trip (each step returns a new observation array and shallow copies of the infos); it returns what
DummyVecEnv returns. SB3's `VecMonitor` (monitor.csv) and `VecNormalize` wrap it unchanged.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.buffers import RolloutBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.distributions import DiagGaussianDistribution
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.preprocessing import is_image_space
from stable_baselines3.common.torch_layers import FlattenExtractor
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

IMPLS = ("jax", "lean", "sb3")
IMPL_ENV = "AUV_PPO_IMPL"
LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))
_ACTIVATIONS = {th.nn.Tanh: "tanh", th.nn.ReLU: "relu"}


def jax_available() -> bool:
    """Whether the jax extra (jax, jaxlib, optax) is installed: the compiled update's packages."""
    from auv_fmu_gym.basics.packages import installed

    return installed("jax", "jaxlib", "optax")


def resolve_impl(choice: str | None = None) -> str:
    """`choice` if given (a preset's `ppo_impl`, `train --ppo-impl`), else $AUV_PPO_IMPL, else the fastest proven
    equal to SB3's PPO that is installed: "jax" (`jax_ppo.JaxPPO`, the jax extra) or "lean"; one of IMPLS."""
    impl = choice if choice is not None else os.environ.get(IMPL_ENV) or ("jax" if jax_available() else "lean")
    if impl not in IMPLS:
        raise ValueError(f"ppo_impl must be one of {', '.join(IMPLS)}, not {impl!r}")
    if impl == "jax" and not jax_available():
        raise ValueError(
            "ppo_impl jax needs the jax extra (jax, jaxlib, optax): pip install 'auv-fmu-gym[jax]', or choose lean"
        )
    return impl


def _layers(net: th.nn.Sequential) -> list[tuple[th.nn.Linear, str]] | None:
    """(Linear, activation name) pairs of an MlpExtractor branch, or None if it is not Linear/activation pairs."""
    modules = list(net)
    if len(modules) % 2:
        return None
    pairs = []
    for linear, act in zip(modules[::2], modules[1::2], strict=True):
        if type(linear) is not th.nn.Linear or type(act) not in _ACTIVATIONS:
            return None
        pairs.append((linear, _ACTIVATIONS[type(act)]))
    return pairs


def unsupported(policy: Any) -> str | None:
    """Why `policy` cannot run on the lean path, or None if it can."""
    if type(policy) is not ActorCriticPolicy:
        return f"policy class {type(policy).__name__} (only MlpPolicy's ActorCriticPolicy)"
    if policy.device.type != "cpu":
        return f"policy on {policy.device} (the noise must come from the CPU generator SB3 would use)"
    if not isinstance(policy.action_dist, DiagGaussianDistribution) or policy.squash_output:
        return "not an unsquashed diagonal Gaussian"
    if not isinstance(policy.action_space, spaces.Box) or policy.action_space.dtype != np.float32:
        return "action space is not a float32 Box"
    space = policy.observation_space
    if not isinstance(space, spaces.Box) or is_image_space(space, check_channels=False):
        return "observation space is not a non-image Box"
    extractors = [policy.features_extractor, getattr(policy, "pi_features_extractor", None)]
    extractors.append(getattr(policy, "vf_features_extractor", None))
    if any(e is not None and type(e) is not FlattenExtractor for e in extractors):
        return "features extractor is not FlattenExtractor"
    pi, vf = _layers(policy.mlp_extractor.policy_net), _layers(policy.mlp_extractor.value_net)
    if pi is None or vf is None:
        return "mlp_extractor is not Linear/activation pairs"
    if len(pi) != len(vf) or any(a != b for (_, a), (_, b) in zip(pi, vf, strict=True)):
        return "actor and critic differ in depth or activations"
    return None


def _numpy(t: th.Tensor) -> np.ndarray:
    return t.detach().cpu().numpy().astype(np.float32, copy=True)


class NumpyActorCritic:
    """A float32 numpy copy of an `ActorCriticPolicy`'s actor and critic, evaluated side by side.

    Each layer is one batched product: the actor's and the critic's weights stacked into a (2, in + 1, out)
    array whose last row is the bias (the inputs carry a trailing column of ones), the narrower of the two padded
    with zero rows and columns (which adds exact zeros); their activations a (2, n, out + 1) array; layer 0
    broadcasts the observations to both. The head is the action layer beside the value layer (padded to the
    action's width), so `forward` returns the mean (n, action_dim) and the value (n,). The activations are
    torch's own (`tanh_`, `relu_` in place on the shared buffers).
    """

    def __init__(self, policy: ActorCriticPolicy, n_envs: int):
        reason = unsupported(policy)
        if reason is not None:
            raise ValueError(f"the lean rollout path does not support this policy: {reason}")
        pi = _layers(policy.mlp_extractor.policy_net)
        vf = _layers(policy.mlp_extractor.value_net)
        self.n_envs = n_envs
        self.obs_dim = int(np.prod(policy.observation_space.shape))
        self.action_dim = int(np.prod(policy.action_space.shape))
        linears = [(lin_pi, lin_vf, act) for (lin_pi, act), (lin_vf, _) in zip(pi, vf, strict=True)]
        linears.append((policy.action_net, policy.value_net, None))
        # Each layer: [W^T; bias] (2, in + 1, out) and its activation (None for the head).
        self.layers: list[tuple[np.ndarray, str | None]] = []
        width_in = self.obs_dim
        for lin_pi, lin_vf, act in linears:
            width = max(lin_pi.out_features, lin_vf.out_features)
            weights = np.zeros((2, width_in + 1, width), np.float32)
            for k, lin in enumerate((lin_pi, lin_vf)):
                weights[k, : lin.in_features, : lin.out_features] = _numpy(lin.weight).T
                weights[k, width_in, : lin.out_features] = _numpy(lin.bias)
            self.layers.append((weights, act))
            width_in = width
        # The Gaussian's std, 2 var and log std as torch's Normal computes them (scale = 1 * exp(log_std)).
        with th.no_grad():
            scale = th.ones(self.action_dim) * policy.log_std.detach().cpu().float().exp()
            self.std = scale.numpy().reshape(1, -1).copy()
            self.two_var = (2 * scale**2).numpy().reshape(1, -1).copy()
            self.log_std = scale.log().numpy().reshape(1, -1).copy()
        self._buffers = self._allocate(n_envs)

    def _allocate(self, n: int) -> tuple[np.ndarray, list[tuple[np.ndarray, np.ndarray, np.ndarray, Any]]]:
        """The input buffer (n, obs_dim + 1) and, per layer: weights, the output (the next layer's input, with its
        column of ones; the head's has none), the view the product writes, and its in-place activation."""
        inputs = np.ones((n, self.obs_dim + 1), np.float32)
        plan = []
        for weights, act in self.layers:
            width = weights.shape[2]
            if act is None:
                out = np.empty((2, n, width), np.float32)
                plan.append((weights, out, out, None))
            else:
                out = np.ones((2, n, width + 1), np.float32)
                view = th.from_numpy(out)[..., :width]
                plan.append((weights, out, out[..., :width], {"tanh": view.tanh_, "relu": view.relu_}[act]))
        return inputs, plan

    def forward(self, obs: np.ndarray, fresh: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """(mean (n, action_dim), value (n,)) of float32 observations (n, obs_dim): views of buffers that the
        next call with n == n_envs overwrites, unless `fresh` (or n != n_envs)."""
        x, plan = self._buffers if obs.shape[0] == self.n_envs and not fresh else self._allocate(len(obs))
        x[:, : self.obs_dim] = obs
        for weights, out, product, activation in plan:
            np.matmul(x, weights, out=product)
            if activation is not None:
                activation()
            x = out
        return x[0, :, : self.action_dim], x[1, :, 0]

    def log_probs(self, actions: np.ndarray, mean: np.ndarray, out: np.ndarray) -> None:
        """out[...] = the log-density of `actions` (..., action_dim) under N(mean, std), summed over the action
        dims: -(a - mean)^2 / (2 var) - log std - log sqrt(2 pi), in torch's `Normal.log_prob` order."""
        lp = actions - mean
        lp *= lp
        lp /= self.two_var
        np.negative(lp, out=lp)
        lp -= self.log_std
        lp -= np.float32(LOG_SQRT_2PI)
        out[...] = lp.sum(axis=-1)

    def values(self, obs: np.ndarray) -> np.ndarray:
        """The critic's values (n,) of observations (n, obs_dim), in a new array (the buffers are untouched)."""
        return self.forward(obs, fresh=True)[1]


class LeanPPO(PPO):
    """SB3 PPO whose rollouts run on `NumpyActorCritic`, with a fused Adam (see the module docstring); everything
    else is PPO's."""

    def __init__(self, policy, env, *args, **kwargs):
        policy_kwargs = dict(kwargs.pop("policy_kwargs", None) or {})
        if "optimizer_class" not in policy_kwargs and "optimizer_kwargs" not in policy_kwargs:
            device = str(kwargs.get("device", "auto"))
            if device == "cpu" or (device == "auto" and not th.cuda.is_available()):
                # SB3's own default for PPO's Adam (eps 1e-5), plus the fused kernel.
                policy_kwargs["optimizer_kwargs"] = {"eps": 1e-5, "fused": True}
        super().__init__(policy, env, *args, policy_kwargs=policy_kwargs, **kwargs)

    def train(self) -> None:
        validate = th.distributions.Distribution._validate_args
        th.distributions.Distribution.set_default_validate_args(False)
        try:
            super().train()
        finally:
            th.distributions.Distribution.set_default_validate_args(validate)

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "_lean_net"]

    def collect_rollouts(
        self,
        env: VecEnv,
        callback: BaseCallback,
        rollout_buffer: RolloutBuffer,
        n_rollout_steps: int,
    ) -> bool:
        if self.use_sde or type(rollout_buffer) is not RolloutBuffer or unsupported(self.policy) is not None:
            return super().collect_rollouts(env, callback, rollout_buffer, n_rollout_steps)
        assert self._last_obs is not None, "No previous observation was provided"
        self.policy.set_training_mode(False)
        n_envs = env.num_envs
        net = NumpyActorCritic(self.policy, n_envs)
        self._lean_net = net
        act_dim, obs_dim = net.action_dim, net.obs_dim
        eps_t = th.empty((n_envs, act_dim), dtype=th.float32)  # the shape of SB3's Normal(mean, std).rsample()
        eps = eps_t.numpy()
        std = net.std
        low, high = self.action_space.low, self.action_space.high
        gamma32 = np.float32(self.gamma)
        buf = rollout_buffer
        means = np.empty((n_rollout_steps, n_envs, act_dim), np.float32)  # for the log-probabilities

        n_steps = 0
        rollout_buffer.reset()
        callback.on_rollout_start()

        while n_steps < n_rollout_steps:
            obs = self._last_obs
            if obs.dtype != np.float32 or obs.shape != (n_envs, obs_dim) or not obs.flags.c_contiguous:
                obs = np.ascontiguousarray(obs, dtype=np.float32).reshape(n_envs, obs_dim)
            mean, values = net.forward(obs)
            eps_t.normal_()
            pos = buf.pos
            actions = buf.actions[pos]  # mean + eps * std, written in the buffer
            np.multiply(eps, std, out=actions)
            actions += mean
            clipped_actions = np.maximum(actions, low)  # np.clip(actions, low, high), as SB3 clips
            np.minimum(clipped_actions, high, out=clipped_actions)

            new_obs, rewards, dones, infos = env.step(clipped_actions)

            self.num_timesteps += n_envs

            # Give access to local variables
            callback.update_locals(locals())
            if not callback.on_step():
                net.log_probs(buf.actions[:n_steps], means[:n_steps], out=buf.log_probs[:n_steps])
                return False

            self._update_info_buffer(infos, dones)
            n_steps += 1

            # Handle timeout by bootstrapping with value function (SB3's GitHub issue #633)
            for idx, info in enumerate(infos):
                if (
                    info.get("TimeLimit.truncated", False)
                    and dones[idx]
                    and info.get("terminal_observation") is not None
                ):
                    terminal = np.asarray(info["terminal_observation"], dtype=np.float32).reshape(1, obs_dim)
                    rewards[idx] += gamma32 * net.values(terminal)[0]

            means[pos] = mean
            buf.observations[pos] = self._last_obs
            buf.rewards[pos] = rewards
            buf.episode_starts[pos] = self._last_episode_starts
            buf.values[pos] = values
            buf.pos = pos + 1
            if buf.pos == buf.buffer_size:
                buf.full = True
            self._last_obs = new_obs  # type: ignore[assignment]
            self._last_episode_starts = dones

        net.log_probs(buf.actions[:n_steps], means[:n_steps], out=buf.log_probs[:n_steps])
        # Value of the last observation
        last = np.ascontiguousarray(new_obs, dtype=np.float32).reshape(n_envs, obs_dim)
        values = th.from_numpy(net.values(last))
        rollout_buffer.compute_returns_and_advantage(last_values=values, dones=dones)

        callback.update_locals(locals())
        callback.on_rollout_end()
        return True


class LeanVecEnv(DummyVecEnv):
    """`DummyVecEnv` stepping its environments without the per-step deep copy of the infos.

    Returns what DummyVecEnv returns: a new observation array, new reward (float32) and done (bool) arrays, and
    a list of new info dicts (shallow copies of the environments' infos) with "TimeLimit.truncated" and, when
    done, "terminal_observation" (a copy of the last observation) before the automatic reset. Only Box
    observation spaces; `buf_obs`, `buf_rews`, `buf_dones` and `buf_infos` are not updated by `step_wait`.
    """

    def __init__(self, env_fns):
        super().__init__(env_fns)
        if not isinstance(self.observation_space, spaces.Box):
            raise ValueError("LeanVecEnv needs a Box observation space; use DummyVecEnv")
        self._obs_shape = (self.num_envs, *self.observation_space.shape)
        self._obs_dtype = self.observation_space.dtype

    def step_wait(self):
        n = self.num_envs
        obs_buf = np.empty(self._obs_shape, self._obs_dtype)
        rews = np.empty(n, np.float32)
        dones = np.empty(n, bool)
        infos: list[dict[str, Any]] = [None] * n  # type: ignore[list-item]
        actions = self.actions
        for i, env in enumerate(self.envs):
            obs, rew, terminated, truncated, info = env.step(actions[i])
            info = {**info, "TimeLimit.truncated": truncated and not terminated}
            done = terminated or truncated
            if done:
                info["terminal_observation"] = np.array(obs)
                obs, self.reset_infos[i] = env.reset()
            obs_buf[i] = obs
            rews[i] = rew
            dones[i] = done
            infos[i] = info
        return obs_buf, rews, dones, infos
