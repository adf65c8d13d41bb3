"""The policy file: a versioned JSON document of a trained policy for the Rust policy runtime and the agent FMUs,
its numpy evaluation and its atomic save. It knows no training library: each backend turns its model into
`policy_document`'s arguments (`training.sb3.export_policy`, `training.rllib.export_module`).

The file holds everything needed to act without Python: the FMU variables to read (names from the model
description), the observation normalization (SB3's `VecNormalize`: float64, `(obs - mean) / sqrt(var + eps)`,
clipped to +-clip), the dense layers with their activations, and the action post-processing (PPO's deterministic
action is the Gaussian mean, clipped to the action bounds, then scaled to the FMU's input units).

Version 3 adds a history (`observation.history.length` k > 1, crates/auv-policy documents it): the network reads
`[o_t, o_t-1, .., o_t-k+1, a_t-1, .., a_t-k]`, the present observation, the k - 1 before it and the policy's k last
actions (clipped, before scaling), a flight starting with the past observations equal to the first and the past
actions zero. `History` is that rule, for one flight or a batch of environments (training's `VecHistory`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.basics.agents import AGENTS, action_scales
from auv_fmu_gym.basics.files import save_text
from auv_fmu_gym.export import law

FORMAT = "auv-fmu-policy"
FORMAT_VERSION = 2  # 2: action.offset (every action box is [-1, 1]; thrust n = 0.5 a + 0.5)
HISTORY_VERSION = 3  # 3: observation.history (written only for a policy with one)
READABLE_VERSIONS = (1, 2, 3)


class History:
    """The past of `n` flights (environments) for a policy with a history of `length`: the network input of each
    is `stack(obs)`; `commit(obs, actions)` takes a step in; `reset(i)` starts flight i anew."""

    def __init__(self, length: int, n_obs: int, n_act: int, n: int = 1):
        if length < 2:
            raise ValueError(f"a history is at least 2 steps long, not {length}")
        self.length, self.n_obs, self.n_act = length, n_obs, n_act
        self.observations = np.zeros((n, length - 1, n_obs))
        self.actions = np.zeros((n, length, n_act))
        self.started = np.zeros(n, bool)

    @property
    def width(self) -> int:
        return self.length * (self.n_obs + self.n_act)

    def reset(self, i: int | None = None) -> None:
        if i is None:
            self.started[:] = False
        else:
            self.started[i] = False

    def _start(self, obs: np.ndarray) -> None:
        fresh = ~self.started
        if fresh.any():
            self.observations[fresh] = obs[fresh, None, :]
            self.actions[fresh] = 0.0

    def stack(self, obs: np.ndarray) -> np.ndarray:
        """The network inputs (n, width) for the present observations (n, n_obs)."""
        obs = np.asarray(obs, np.float64).reshape(len(self.started), self.n_obs)
        self._start(obs)
        n = len(obs)
        return np.concatenate([obs, self.observations.reshape(n, -1), self.actions.reshape(n, -1)], axis=1)

    def commit(self, obs: np.ndarray, actions: np.ndarray) -> None:
        """The step from `obs` with `actions` becomes the most recent; the oldest drops out."""
        obs = np.asarray(obs, np.float64).reshape(len(self.started), self.n_obs)
        actions = np.asarray(actions, np.float64).reshape(len(self.started), self.n_act)
        self._start(obs)
        self.started[:] = True
        self.observations = np.concatenate([obs[:, None, :], self.observations[:, :-1]], axis=1)
        self.actions = np.concatenate([actions[:, None, :], self.actions[:, :-1]], axis=1)


def observation_variables(agent: str, model_description, n_obs: int) -> list[str]:
    """The FMU variables an agent reads, in order (its observation vector, then a residual agent's autopilot
    command); their number must be the policy's input size."""
    spec = AGENTS[agent]
    variables = {v.name for v in model_description.modelVariables}
    names = sorted(
        (n for n in variables if n.startswith(spec["observation"] + "[")),
        key=lambda n: int(n[len(spec["observation"]) + 1 : -1]),
    )
    missing = [n for n in spec["extra"] if n not in variables]
    if missing:
        raise ValueError(f"the FMU has no {', '.join(missing)}, which the {agent} agent reads")
    names += list(spec["extra"])
    if len(names) != n_obs:
        raise ValueError(f"the FMU has {len(names)} {agent} observation variables, the policy {n_obs} inputs")
    return names


def policy_document(
    agent: str,
    model_description,
    layers: list[dict[str, Any]],
    normalization: dict[str, Any] | None,
    action_space,
    metadata: dict[str, Any] | None = None,
    residual_scale: float | None = None,
    history: int = 1,
) -> dict[str, Any]:
    """The JSON document of a Gaussian MLP policy of `agent`, whichever library trained it: `layers` from
    `dense_layers`, `normalization` {mean, var, epsilon, clip} or None, `action_space` the agent's action Box;
    `residual_scale` a residual agent's rad per unit of action (its preset's, else the table's); `history` the
    steps the network sees (its preset's `policy.history`; 1: the present observation alone)."""
    if agent not in AGENTS:
        raise ValueError(f"unknown agent {agent!r}; one of {', '.join(AGENTS)}")
    spec = AGENTS[agent]
    n_input = len(layers[0]["weights"][0])
    n_act = len(spec["actions"])
    if history > 1 and (n_input % history or n_input // history <= n_act):
        raise ValueError(f"a network of {n_input} inputs cannot read a history of {history} with {n_act} actions")
    n_obs = n_input // history - n_act if history > 1 else n_input
    obs_names = observation_variables(agent, model_description, n_obs)
    if len(layers[-1]["bias"]) != len(spec["actions"]):
        raise ValueError(f"the policy has {len(layers[-1]['bias'])} outputs, {agent} drives {len(spec['actions'])}")
    if normalization is not None:
        normalization = dict(normalization, formula="clip((obs - mean) / sqrt(var + epsilon), -clip, clip), in float64")
    descriptions = {v.name: v.description for v in model_description.modelVariables}
    observation = {
        "variables": obs_names,
        "descriptions": [descriptions[n] for n in obs_names],
        "normalization": normalization,
    }
    if history > 1:
        observation["history"] = {
            "length": history,
            "formula": "network input = [o_t, o_t-1, .., o_t-k+1, a_t-1, .., a_t-k] (k = length; a: the clipped "
            "actions before scaling); before the first step the past observations are the first, the actions 0",
        }
    return {
        "format": FORMAT,
        "version": HISTORY_VERSION if history > 1 else FORMAT_VERSION,
        "agent": agent,
        "fmu": {
            "modelName": model_description.modelName,
            "guid": model_description.guid,
            "fmiVersion": model_description.fmiVersion,
        },
        "observation": observation,
        "layers": layers,
        "action": {
            "variables": [name for name, _, _, _ in spec["actions"]],
            "low": np.asarray(action_space.low, np.float64).tolist(),
            "high": np.asarray(action_space.high, np.float64).tolist(),
            "scale": action_scales(agent, residual_scale),
            "offset": [offset for _, _, offset, _ in spec["actions"]],
            "units": [unit for _, _, _, unit in spec["actions"]],
            "formula": "input = clip(network(obs), low, high) * scale + offset (network: the Gaussian mean)",
        },
        "autopilots": spec["autopilots"],
        "metadata": metadata or {},
    }


def policy_text(document: dict[str, Any]) -> str:
    """The text `save` writes: compact JSON, the layers and the action on lines of their own."""
    text = json.dumps(document, separators=(",", ":"))
    return text.replace(',"layers":', ',\n"layers":').replace(',"action":', ',\n"action":') + "\n"


def save(document: dict[str, Any], path: str | Path) -> None:
    """Write `document` to `path`, complete or not at all."""
    save_text(path, policy_text(document))


def restamp(document: dict[str, Any], description, evidence: str) -> dict[str, Any]:
    """The policy `document` for the FMU of model description `description`, whose GUID has changed (an
    interface change that leaves what the policy reads and drives in place): same model name, every observation
    and every switch it sets still present. `evidence` says how the behaviour was shown to be unchanged (for
    example the evaluation rows compared); it is recorded in `metadata.restamped` beside the old GUID."""
    if not evidence.strip():
        raise ValueError("restamp needs the evidence that the FMU's behaviour is unchanged")
    fmu = document["fmu"]
    if fmu.get("modelName") != description.modelName:
        raise ValueError(f"the policy is for the model {fmu.get('modelName')!r}, not {description.modelName!r}")
    names = {v.name for v in description.modelVariables}
    missing = [n for n in [*document["observation"]["variables"], *document.get("autopilots", {})] if n not in names]
    if missing:
        raise ValueError(f"the FMU {description.guid} lacks the variables {', '.join(missing)} that the policy uses")
    if fmu["guid"] == description.guid:
        return document
    out = json.loads(json.dumps(document))
    history = out["metadata"].setdefault("restamped", [])
    history.append({"from": fmu["guid"], "to": description.guid, "evidence": evidence.strip()})
    out["fmu"]["guid"] = description.guid
    return out


_ACT = {
    "tanh": np.tanh,
    "relu": lambda x: np.maximum(x, 0.0),
    "identity": lambda x: x,
    "elu": lambda x: np.where(x > 0, x, np.expm1(x)),
    "leaky_relu": lambda x: np.where(x > 0, x, 0.01 * x),
}


class NumpyPolicy:
    """An exported policy, or a control law (`laws` holds its trees), evaluated in float64 numpy as the Rust
    runtime does."""

    def __init__(self, document: dict[str, Any]):
        # A control law (export.law) flies as a policy does: its formulas in the network's place.
        self.laws = law.read(document) if document.get("format") == law.FORMAT else None
        if self.laws is not None:
            self._take(document, history=None)
            self.norm, self.layers = None, []
            return
        if document.get("format") != FORMAT:
            raise ValueError(f"not an {FORMAT} or {law.FORMAT} file (format {document.get('format')!r})")
        if document.get("version") not in READABLE_VERSIONS:
            raise ValueError(
                f"unsupported {FORMAT} version {document.get('version')!r}, expected one of {READABLE_VERSIONS}"
            )
        history = document["observation"].get("history")
        if (history is not None) != (document["version"] >= HISTORY_VERSION):
            raise ValueError(f"observation.history belongs to {FORMAT} version {HISTORY_VERSION}, and it needs one")
        self._take(document, history)
        norm = document["observation"]["normalization"]
        self.norm = (
            None
            if norm is None
            else (np.array(norm["mean"]), np.sqrt(np.array(norm["var"]) + norm["epsilon"]), norm["clip"])
        )
        self.layers = []
        for layer in document["layers"]:
            if layer["activation"] not in _ACT:
                raise ValueError(f"unknown activation {layer['activation']!r}")
            self.layers.append((np.array(layer["weights"]), np.array(layer["bias"]), _ACT[layer["activation"]]))

    def _take(self, document: dict[str, Any], history: dict[str, Any] | None) -> None:
        """What a policy and a control law share: the variables, the action's bounds and scaling, the past."""
        self.document = document
        self.agent = document["agent"]
        self.observation_variables = document["observation"]["variables"]
        action = document["action"]
        self.action_variables = action["variables"]
        self.low, self.high, self.scale = np.array(action["low"]), np.array(action["high"]), np.array(action["scale"])
        self.offset = np.array(action.get("offset", [0.0] * len(self.action_variables)))
        self.history = int(history["length"]) if history is not None else 1
        # This policy's own past (one flight): `action` reads it, `commit` takes a step in, `reset` forgets.
        self.past = (
            History(self.history, len(self.observation_variables), len(self.action_variables))
            if self.history > 1
            else None
        )

    @classmethod
    def load(cls, path: str | Path) -> NumpyPolicy:
        try:
            document = json.loads(Path(path).read_text())
        except json.JSONDecodeError as err:
            raise ValueError(f"{path}: not valid JSON ({err})") from None
        return cls(document)

    def action(self, obs: np.ndarray) -> np.ndarray:
        """The clipped normalized action (as SB3's deterministic predict) for one or a batch of observations; with a
        history, for one observation of the flight whose past this policy holds."""
        if self.past is not None:
            return self.network(self.past.stack(obs))[0]
        return self.network(obs)

    def commit(self, obs: np.ndarray, action: np.ndarray) -> None:
        """The step from `obs` with `action` into this policy's past (nothing without a history)."""
        if self.past is not None:
            self.past.commit(obs, action)

    def reset(self) -> None:
        """A new flight: no past."""
        if self.past is not None:
            self.past.reset()

    def network(self, x: np.ndarray) -> np.ndarray:
        """The clipped normalized action for network inputs `x` (with a history, the stacked ones)."""
        x = np.asarray(x, np.float64)
        if self.laws is not None:
            return np.clip(np.stack([law.evaluate(f, x) for f in self.laws], axis=-1), self.low, self.high)
        if self.norm is not None:
            mean, std, clip = self.norm
            x = np.clip((x - mean) / std, -clip, clip)
        for weights, bias, act in self.layers:
            x = act(x @ weights.T + bias)
        return np.clip(x, self.low, self.high)

    def inputs(self, obs: np.ndarray) -> np.ndarray:
        """The FMU inputs (`action_variables`, in their units) for an observation."""
        return self.action(obs) * self.scale + self.offset
