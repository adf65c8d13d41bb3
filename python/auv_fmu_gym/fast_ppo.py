"""PPO with a lean rollout path: the same algorithm as Stable-Baselines3's PPO, less Python and torch per step.

`LeanPPO` is SB3's `PPO` with one method replaced, `collect_rollouts`. Each vector step evaluates a float32 numpy
copy of the actor and critic (`NumpyActorCritic`, refreshed from the torch policy at the start of every rollout,
so after every update) once for all the environments, with the two first layers fused into one product, and
draws the Gaussian's action and log-probability directly:

    eps ~ N(0, 1)   drawn by torch's default generator into an (n_envs, action_dim) tensor, as SB3's
                    `Normal.rsample` draws it (same generator, same shape, same order)
    action   = mean + std * eps
    log_prob = sum over the action dims of (-eps^2 / 2 - log std - log sqrt(2 pi))

instead of building `Normal` distributions. The rollout buffer is written in place; the terminal-value bootstrap
of truncated episodes, GAE (`RolloutBuffer.compute_returns_and_advantage`), `train()` (clipping, losses,
normalization of advantages, the optimizer), saving and loading are SB3's, untouched. A saved `LeanPPO` is an
ordinary PPO zip: `PPO.load` reads it.

Anything the lean path does not cover (state-dependent exploration, other distributions or feature extractors,
actor and critic of different depths or activations, squashed outputs, another rollout buffer class) falls back
to SB3's own `collect_rollouts`.

The numbers differ from SB3's only by float32 rounding (numpy's BLAS and tanh against torch's), about 1e-7:
python/tests/test_fast_ppo.py compares a rollout and an update of both.

`LeanVecEnv` is SB3's `DummyVecEnv` without the per-step deep copy of the infos and the dict-of-buffers
round trip (each step returns a new observation array and shallow copies of the infos), and `LeanVecMonitor` is
`VecMonitor` visiting only the environments that are done; both return what the stock classes return.
"""

from __future__ import annotations

import math
import os
import time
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
from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecMonitor

IMPLS = ("lean", "sb3")
IMPL_ENV = "AUV_PPO_IMPL"
LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))
_ACTIVATIONS = {th.nn.Tanh: "tanh", th.nn.ReLU: "relu"}


def resolve_impl(choice: str | None = None) -> str:
    """`choice` if given, else $AUV_PPO_IMPL, else "lean"; one of IMPLS."""
    impl = choice if choice is not None else os.environ.get(IMPL_ENV) or "lean"
    if impl not in IMPLS:
        raise ValueError(f"ppo_impl must be one of {', '.join(IMPLS)}, not {impl!r}")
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
    if not isinstance(policy.action_dist, DiagGaussianDistribution) or policy.squash_output:
        return "not an unsquashed diagonal Gaussian"
    if not isinstance(policy.action_space, spaces.Box):
        return "action space is not a Box"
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
    """A float32 numpy copy of an `ActorCriticPolicy`'s actor and critic, evaluated as one network.

    Layer 0 is the actor's and the critic's first layers stacked (one product of the observations); the hidden
    layers after it are two products into the halves of one array (one bias add and one activation for both);
    the head is the action and value layers as one block matrix, so that `forward` returns [mean | value].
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
        # Each layer: list of (input slice, output slice, W^T block), bias over the whole output, activation.
        self.layers: list[tuple[list[tuple[slice, slice, np.ndarray]], np.ndarray, str | None]] = []
        width_pi = width_vf = self.obs_dim
        shared_input = True
        for (lin_pi, act), (lin_vf, _) in zip(pi, vf, strict=True):
            out_pi, out_vf = lin_pi.out_features, lin_vf.out_features
            w_pi, w_vf = _numpy(lin_pi.weight).T, _numpy(lin_vf.weight).T
            bias = np.concatenate([_numpy(lin_pi.bias), _numpy(lin_vf.bias)])
            if shared_input:
                blocks = [(slice(None), slice(None), np.ascontiguousarray(np.concatenate([w_pi, w_vf], axis=1)))]
            else:
                blocks = [
                    (slice(0, width_pi), slice(0, out_pi), np.ascontiguousarray(w_pi)),
                    (slice(width_pi, width_pi + width_vf), slice(out_pi, None), np.ascontiguousarray(w_vf)),
                ]
            self.layers.append((blocks, bias, act))
            width_pi, width_vf, shared_input = out_pi, out_vf, False
        # Head: [latent_pi | latent_vf] -> [mean | value] through one (block) matrix.
        head = np.zeros((width_pi + width_vf, self.action_dim + 1), np.float32)
        w_a, w_v = _numpy(policy.action_net.weight).T, _numpy(policy.value_net.weight).T
        if shared_input:  # no hidden layers: both heads read the features
            head = np.ascontiguousarray(np.concatenate([w_a, w_v], axis=1))
        else:
            head[:width_pi, : self.action_dim] = w_a
            head[width_pi:, self.action_dim :] = w_v
        bias = np.concatenate([_numpy(policy.action_net.bias), _numpy(policy.value_net.bias)])
        self.layers.append(([(slice(None), slice(None), head)], bias, None))
        # The Gaussian's std, 2 var and log std as torch's Normal computes them (scale = 1 * exp(log_std)).
        with th.no_grad():
            scale = th.ones(self.action_dim) * policy.log_std.detach().cpu().float().exp()
            self.std = scale.numpy().reshape(1, -1).copy()
            self.two_var = (2 * scale**2).numpy().reshape(1, -1).copy()
            self.log_std = scale.log().numpy().reshape(1, -1).copy()
        self._buffers = [np.empty((n_envs, bias.shape[0]), np.float32) for _, bias, _ in self.layers]

    def forward(self, obs: np.ndarray) -> np.ndarray:
        """[mean | value] (n, action_dim + 1) of float32 observations (n, obs_dim); a reused buffer when n ==
        n_envs (copy what must outlive the next call)."""
        n = obs.shape[0]
        x = obs
        for (blocks, bias, act), buf in zip(self.layers, self._buffers, strict=True):
            out = buf if n == self.n_envs else np.empty((n, bias.shape[0]), np.float32)
            for inp, outp, w in blocks:
                np.matmul(x[:, inp], w, out=out[:, outp])
            out += bias
            if act == "tanh":
                np.tanh(out, out=out)
            elif act == "relu":
                np.maximum(out, 0.0, out=out)
            x = out
        return x

    def values(self, obs: np.ndarray) -> np.ndarray:
        """The critic's values (n,) of observations (n, obs_dim), in a new array."""
        return self.forward(obs)[:, self.action_dim].copy()


class LeanPPO(PPO):
    """SB3 PPO whose rollouts run on `NumpyActorCritic` (see the module docstring); everything else is PPO's."""

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "_lean_net", "_lean_eps"]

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
        self._lean_eps = eps_t
        eps = eps_t.numpy()
        std, two_var, log_std, log_sqrt_2pi = net.std, net.two_var, net.log_std, np.float32(LOG_SQRT_2PI)
        low, high = self.action_space.low, self.action_space.high
        gamma32 = np.float32(self.gamma)
        buf = rollout_buffer

        n_steps = 0
        rollout_buffer.reset()
        callback.on_rollout_start()

        while n_steps < n_rollout_steps:
            obs = np.ascontiguousarray(self._last_obs, dtype=np.float32).reshape(n_envs, obs_dim)
            out = net.forward(obs)
            eps_t.normal_()
            mean = out[:, :act_dim]
            actions = eps * std
            actions += mean
            values = out[:, act_dim]
            # -(a - mean)^2 / (2 var) - log std - log sqrt(2 pi), summed over the action dims, in torch's order
            log_probs = actions - mean
            log_probs *= log_probs
            log_probs /= two_var
            np.negative(log_probs, out=log_probs)
            log_probs -= log_std
            log_probs -= log_sqrt_2pi
            log_probs = log_probs.sum(axis=1)
            clipped_actions = np.clip(actions, low, high)

            new_obs, rewards, dones, infos = env.step(clipped_actions)

            self.num_timesteps += n_envs

            # Give access to local variables
            callback.update_locals(locals())
            if not callback.on_step():
                return False

            self._update_info_buffer(infos, dones)
            n_steps += 1

            # Handle timeout by bootstrapping with value function (SB3's GitHub issue #633)
            for idx in np.flatnonzero(dones):
                info = infos[idx]
                if info.get("terminal_observation") is not None and info.get("TimeLimit.truncated", False):
                    terminal = np.asarray(info["terminal_observation"], dtype=np.float32).reshape(1, obs_dim)
                    rewards[idx] += gamma32 * net.values(terminal)[0]

            pos = buf.pos
            buf.observations[pos] = self._last_obs
            buf.actions[pos] = actions
            buf.rewards[pos] = rewards
            buf.episode_starts[pos] = self._last_episode_starts
            buf.values[pos] = values
            buf.log_probs[pos] = log_probs
            buf.pos = pos + 1
            if buf.pos == buf.buffer_size:
                buf.full = True
            self._last_obs = new_obs  # type: ignore[assignment]
            self._last_episode_starts = dones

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


class LeanVecMonitor(VecMonitor):
    """`VecMonitor` (same episode infos, same monitor.csv) visiting only the environments that are done."""

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        self.episode_returns += rewards
        self.episode_lengths += 1
        done = np.flatnonzero(dones)
        if done.size:
            infos = list(infos)
            for i in done:
                info = infos[i].copy()
                episode_info = {
                    "r": self.episode_returns[i],
                    "l": self.episode_lengths[i],
                    "t": round(time.time() - self.t_start, 6),
                }
                for key in self.info_keywords:
                    episode_info[key] = info[key]
                info["episode"] = episode_info
                self.episode_count += 1
                self.episode_returns[i] = 0
                self.episode_lengths[i] = 0
                if self.results_writer:
                    self.results_writer.write_row(episode_info)
                infos[i] = info
        return obs, rewards, dones, infos
