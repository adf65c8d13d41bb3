"""PPO whose whole update is one compiled call: `JaxPPO` is `LeanPPO` (its numpy rollout) with `train()` in JAX.

SB3's `PPO.train` runs `n_epochs` passes over the rollout in minibatches, each an eager torch step of a few hundred
small operator calls: on this project's networks (64 x 64) and minibatches (128 to 1024 samples) their cost is
dispatch, not arithmetic. Here the same update is one `jax.jit` function of the whole rollout: a `lax.scan` over
every epoch's minibatches, each the loss, its gradient, the gradient's clipping and Adam's step, compiled once per
model by XLA.

What stays as it was: the policy is an ordinary SB3 `ActorCriticPolicy` whose torch tensors hold the parameters and
the Adam state. The update reads them at its start and writes them back at its end, so saving, loading, resuming,
the policy file, ONNX and the agent FMUs see a PPO like any other (a saved `JaxPPO` is an ordinary PPO zip). The
rollout is LeanPPO's, the buffer and GAE SB3's, the learning-rate and clip-range schedules are read per update as
SB3 reads them, and the logger gets SB3's `train/*` records.

The update is SB3's, step for step:
- the minibatches: one `np.random.permutation` of the rollout per epoch, drawn from numpy's global generator as
  `RolloutBuffer.get` draws it (so the same seed gives the same minibatches), over the buffer flattened env-major;
- per minibatch: advantages normalized with the unbiased std (+1e-8), the clipped surrogate, the value loss with
  `clip_range_vf` if set, the entropy of the diagonal Gaussian, `loss = pg + ent_coef * entropy + vf_coef * value`;
- the early stop: a minibatch whose approximate KL exceeds 1.5 `target_kl` is evaluated and logged but not applied,
  and nothing after it runs (a flag in the scan's carry);
- the gradient clipped as torch's `clip_grad_norm_` clips it (coefficient max_norm / (norm + 1e-6), at most 1:
  optax's `clip_by_global_norm` omits the 1e-6), then optax's Adam (`scale_by_adam`, eps 1e-5 outside the root,
  torch's form) times the learning rate.
From the same parameters and rollout buffer one update gives SB3's parameters to float32 rounding
(python/tests/test_jax_ppo.py holds it to 1e-5 on the paper and colav-paper presets).

Anything this path does not cover falls back to SB3's `train()` (and LeanPPO's rollout where that applies): what
LeanPPO's rollout does not cover, an optimizer other than torch's Adam without weight decay or amsgrad, and a
rollout that is not a whole number of minibatches (SB3's last minibatch is then shorter).

XLA's CPU backend runs on one thread (`_start_on_one_core`), as `train` runs torch on one, so that `train --jobs N`
gives each job its cores through its processes; make bench measures the update's CPU time against its wall time.
"""

from __future__ import annotations

import math
import os
import warnings
from functools import partial
from typing import Any, NamedTuple

import numpy as np
import torch as th

from auv_fmu_gym.training.lean_ppo import LeanPPO, unsupported

os.environ.setdefault("XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1")
os.environ.setdefault("JAX_PLATFORMS", "cpu")

import jax
import jax.numpy as jnp
import optax


def _start_on_one_core() -> None:
    """Starts JAX's CPU backend with a pool of one thread, as `train` runs torch on one: XLA sizes its pool by the
    cores the process may run on (the flags above do not hold it to one), so the process is held to one core while
    the backend starts, then every thread of it is given back the cores it had. Measured: an update's CPU time
    equals its wall time after this, 1.5 to 1.7 times it without."""
    tasks = "/proc/self/task"
    if not hasattr(os, "sched_setaffinity") or not os.path.isdir(tasks):
        jax.devices()
        return
    before = {int(t): os.sched_getaffinity(int(t)) for t in os.listdir(tasks)}
    main = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(main)})
    try:
        jax.devices()
    finally:
        for t in os.listdir(tasks):
            try:
                os.sched_setaffinity(int(t), before.get(int(t), main))
            except OSError:  # a thread that ended meanwhile
                pass


_start_on_one_core()

LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))
ENTROPY_CONST = 0.5 + 0.5 * math.log(2 * math.pi)


def jax_unsupported(model: Any) -> str | None:
    """Why `model`'s update cannot run on the compiled path, or None if it can."""
    reason = unsupported(model.policy)
    if reason is not None:
        return reason
    if model.use_sde:
        return "state-dependent exploration"
    opt = model.policy.optimizer
    if type(opt) is not th.optim.Adam or len(opt.param_groups) != 1:
        return f"optimizer {type(opt).__name__} (only torch's Adam with one parameter group)"
    group = opt.param_groups[0]
    if group.get("weight_decay", 0) or group.get("amsgrad") or group.get("maximize"):
        return "Adam with weight decay, amsgrad or maximize"
    if len(group["params"]) != len(list(model.policy.parameters())):
        return "the optimizer does not hold every parameter of the policy"
    size = model.n_steps * model.n_envs
    if size % model.batch_size:
        return f"the rollout ({size} samples) is not a whole number of minibatches of {model.batch_size}"
    return None


def _linears(net: th.nn.Sequential) -> list[th.nn.Linear]:
    return [m for m in net if isinstance(m, th.nn.Linear)]


def _activation(policy) -> str:
    return "tanh" if isinstance(policy.mlp_extractor.policy_net[1], th.nn.Tanh) else "relu"


class Hyper(NamedTuple):
    """The update's numbers that may change from one update to the next (schedules): traced, not compiled in."""

    lr: Any
    clip: Any
    clip_vf: Any
    ent_coef: Any
    vf_coef: Any
    max_grad_norm: Any
    target_kl: Any


def _forward(params, obs, activation: str):
    act = jnp.tanh if activation == "tanh" else jax.nn.relu
    x = obs
    for w, b in params["pi"]:
        x = act(x @ w.T + b)
    mean = x @ params["action"][0].T + params["action"][1]
    y = obs
    for w, b in params["vf"]:
        y = act(y @ w.T + b)
    value = (y @ params["value"][0].T + params["value"][1])[:, 0]
    return mean, value


def _loss(params, batch, hyper: Hyper, activation: str, normalize: bool, clip_values: bool):
    obs, actions, old_values, old_log_prob, advantages, returns = batch
    mean, values = _forward(params, obs, activation)
    scale = jnp.exp(params["log_std"])  # torch's Normal: scale = ones * exp(log_std), log_scale = log(scale)
    log_scale = jnp.log(scale)
    log_prob = jnp.sum(-((actions - mean) ** 2) / (2 * scale**2) - log_scale - LOG_SQRT_2PI, axis=-1)
    entropy = jnp.sum(jnp.broadcast_to(ENTROPY_CONST + log_scale, mean.shape), axis=-1)
    if normalize:
        advantages = (advantages - advantages.mean()) / (jnp.std(advantages, ddof=1) + 1e-8)
    ratio = jnp.exp(log_prob - old_log_prob)
    surrogate = jnp.minimum(advantages * ratio, advantages * jnp.clip(ratio, 1 - hyper.clip, 1 + hyper.clip))
    policy_loss = -surrogate.mean()
    if clip_values:
        values = old_values + jnp.clip(values - old_values, -hyper.clip_vf, hyper.clip_vf)
    value_loss = jnp.mean((returns - values) ** 2)
    entropy_loss = -jnp.mean(entropy)
    loss = policy_loss + hyper.ent_coef * entropy_loss + hyper.vf_coef * value_loss
    log_ratio = jax.lax.stop_gradient(log_prob - old_log_prob)
    approx_kl = jnp.mean(jnp.exp(log_ratio) - 1 - log_ratio)
    clip_fraction = jnp.mean((jnp.abs(jax.lax.stop_gradient(ratio) - 1) > hyper.clip).astype(jnp.float32))
    return loss, (policy_loss, value_loss, entropy_loss, clip_fraction, approx_kl)


def _clip_like_torch(grads, max_norm):
    """torch.nn.utils.clip_grad_norm_: the global 2-norm, times min(1, max_norm / (norm + 1e-6))."""
    leaves = jax.tree_util.tree_leaves(grads)
    norm = jnp.linalg.norm(jnp.stack([jnp.linalg.norm(g.ravel()) for g in leaves]))
    coef = jnp.minimum(max_norm / (norm + 1e-6), 1.0)
    return jax.tree_util.tree_map(lambda g: g * coef, grads)


@partial(jax.jit, static_argnames=("activation", "normalize", "clip_values", "betas"))
def _update(params, adam, data, indices, hyper: Hyper, activation, normalize, clip_values, betas):
    """Every minibatch of every epoch (`indices`: (steps, batch_size)) in one scan; returns the new parameters and
    Adam state and, per minibatch, its loss, its records and whether it ran."""
    adam_step = optax.scale_by_adam(b1=betas[0], b2=betas[1], eps=1e-5)
    grad_fn = jax.value_and_grad(_loss, has_aux=True)

    def step(carry, idx):
        params, adam, go = carry
        batch = tuple(d[idx] for d in data)
        (loss, records), grads = grad_fn(params, batch, hyper, activation, normalize, clip_values)
        ran = go
        go = go & ~(records[4] > 1.5 * hyper.target_kl)
        grads = _clip_like_torch(grads, hyper.max_grad_norm)
        updates, new_adam = adam_step.update(grads, adam)
        new_params = jax.tree_util.tree_map(lambda p, u: p - hyper.lr * u, params, updates)
        keep = partial(jax.tree_util.tree_map, lambda new, old: jnp.where(go, new, old))
        return (keep(new_params, params), keep(new_adam, adam), go), (loss, *records, ran)

    (params, adam, _), per_step = jax.lax.scan(step, (params, adam, jnp.bool_(True)), indices)
    return params, adam, per_step


class JaxPPO(LeanPPO):
    """LeanPPO whose `train()` is one compiled JAX call per rollout (see the module docstring)."""

    def _layout(self) -> list[tuple[tuple[Any, ...], th.nn.Parameter]]:
        """(place in the JAX parameter tree, torch parameter) for every parameter, in the optimizer's order."""
        policy = self.policy
        places: dict[int, tuple[Any, ...]] = {}
        for branch, net in (("pi", policy.mlp_extractor.policy_net), ("vf", policy.mlp_extractor.value_net)):
            for k, lin in enumerate(_linears(net)):
                places[id(lin.weight)], places[id(lin.bias)] = (branch, k, 0), (branch, k, 1)
        for name, lin in (("action", policy.action_net), ("value", policy.value_net)):
            places[id(lin.weight)], places[id(lin.bias)] = (name, 0), (name, 1)
        places[id(policy.log_std)] = ("log_std",)
        return [(places[id(p)], p) for p in self.policy.optimizer.param_groups[0]["params"]]

    def _to_tree(self, arrays: dict[tuple[Any, ...], Any]) -> dict[str, Any]:
        pi = len(_linears(self.policy.mlp_extractor.policy_net))
        vf = len(_linears(self.policy.mlp_extractor.value_net))
        return {
            "pi": [(arrays[("pi", k, 0)], arrays[("pi", k, 1)]) for k in range(pi)],
            "vf": [(arrays[("vf", k, 0)], arrays[("vf", k, 1)]) for k in range(vf)],
            "action": (arrays[("action", 0)], arrays[("action", 1)]),
            "value": (arrays[("value", 0)], arrays[("value", 1)]),
            "log_std": arrays[("log_std",)],
        }

    @staticmethod
    def _leaf(tree: dict[str, Any], place: tuple[Any, ...]) -> Any:
        node = tree[place[0]]
        for k in place[1:]:
            node = node[k]
        return node

    def train(self) -> None:
        reason = jax_unsupported(self)
        if reason is not None:
            if not getattr(self, "_fallback_said", False):
                self._fallback_said = True
                warnings.warn(f"JaxPPO: {reason}: its updates are SB3's own (not compiled)", stacklevel=2)
            return super().train()
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)
        progress = self._current_progress_remaining
        clip_range = float(self.clip_range(progress))
        clip_range_vf = float(self.clip_range_vf(progress)) if self.clip_range_vf is not None else None
        opt = self.policy.optimizer
        group = opt.param_groups[0]

        layout = self._layout()
        numpy = {place: p.detach().cpu().numpy() for place, p in layout}
        params = self._to_tree(numpy)
        state = [opt.state.get(p, {}) for _, p in layout]
        count = int(state[0]["step"]) if state[0] else 0

        def moments(key: str):
            return self._to_tree(
                {
                    place: s[key].cpu().numpy() if s else np.zeros_like(numpy[place])
                    for (place, _), s in zip(layout, state, strict=True)
                }
            )

        adam = optax.ScaleByAdamState(count=jnp.int32(count), mu=moments("exp_avg"), nu=moments("exp_avg_sq"))

        buf = self.rollout_buffer
        n = buf.buffer_size * buf.n_envs

        def flat(a: np.ndarray) -> np.ndarray:
            return a.swapaxes(0, 1).reshape(n, *a.shape[2:])  # RolloutBuffer.swap_and_flatten, env-major

        data = tuple(
            jnp.asarray(flat(getattr(buf, name)))
            for name in ("observations", "actions", "values", "log_probs", "advantages", "returns")
        )
        # RolloutBuffer.get's draws, one permutation per epoch, in its order.
        perms = np.stack([np.random.permutation(n) for _ in range(self.n_epochs)])  # noqa: NPY002 (SB3 draws there)
        indices = jnp.asarray(perms.reshape(-1, self.batch_size).astype(np.int32))
        hyper = Hyper(
            lr=jnp.float32(group["lr"]),
            clip=jnp.float32(clip_range),
            clip_vf=jnp.float32(clip_range_vf if clip_range_vf is not None else 0.0),
            ent_coef=jnp.float32(self.ent_coef),
            vf_coef=jnp.float32(self.vf_coef),
            max_grad_norm=jnp.float32(self.max_grad_norm),
            target_kl=jnp.float32(self.target_kl if self.target_kl is not None else np.inf),
        )
        params, adam, per_step = _update(
            params,
            adam,
            data,
            indices,
            hyper,
            activation=_activation(self.policy),
            normalize=bool(self.normalize_advantage and self.batch_size > 1),
            clip_values=clip_range_vf is not None,
            betas=tuple(float(b) for b in group["betas"]),
        )

        # Back into the torch tensors, so that everything after the update sees an ordinary PPO.
        steps_taken = int(adam.count)
        with th.no_grad():
            for (place, p), s in zip(layout, state, strict=True):
                p.copy_(th.from_numpy(np.array(self._leaf(params, place))))
                if not s:
                    s = opt.state[p] = {"step": th.tensor(0.0, dtype=th.float32)}
                    s["exp_avg"], s["exp_avg_sq"] = th.zeros_like(p), th.zeros_like(p)
                s["step"].fill_(float(steps_taken))
                s["exp_avg"].copy_(th.from_numpy(np.array(self._leaf(adam.mu, place))))
                s["exp_avg_sq"].copy_(th.from_numpy(np.array(self._leaf(adam.nu, place))))
        self._record(per_step, clip_range, clip_range_vf)

    def _record(self, per_step, clip_range: float, clip_range_vf: float | None) -> None:
        """SB3's train/* records from the per-minibatch figures: the means over the minibatches that ran, the
        approximate KL of the last epoch that ran, the last loss, one update counted per epoch entered."""
        from stable_baselines3.common.utils import explained_variance

        loss, pg, value, entropy, clip_fraction, kl, ran = (np.asarray(x) for x in per_step)
        epochs = self.n_epochs
        ran = ran.reshape(epochs, -1)
        entered = int(ran.any(axis=1).sum())
        last = entered - 1
        mask = ran.ravel()
        self._n_updates += entered
        buf = self.rollout_buffer
        explained_var = explained_variance(buf.values.flatten(), buf.returns.flatten())
        self.logger.record("train/entropy_loss", float(np.mean(entropy[mask])))
        self.logger.record("train/policy_gradient_loss", float(np.mean(pg[mask])))
        self.logger.record("train/value_loss", float(np.mean(value[mask])))
        self.logger.record("train/approx_kl", float(np.mean(kl.reshape(epochs, -1)[last][ran[last]])))
        self.logger.record("train/clip_fraction", float(np.mean(clip_fraction[mask])))
        self.logger.record("train/loss", float(loss[mask][-1]))
        self.logger.record("train/explained_variance", explained_var)
        self.logger.record("train/std", th.exp(self.policy.log_std).mean().item())
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/clip_range", clip_range)
        if clip_range_vf is not None:
            self.logger.record("train/clip_range_vf", clip_range_vf)
