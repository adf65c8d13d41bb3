"""The policy file: a versioned JSON document of a trained policy for the Rust policy runtime and the agent FMUs,
its numpy evaluation and its atomic save. It knows no training library: each backend turns its model into
`policy_document`'s arguments (`training.sb3.export_policy`, `training.rllib.export_module`).

The file holds everything needed to act without Python: the FMU variables to read (names from the model
description), the observation normalization (SB3's `VecNormalize`: float64, `(obs - mean) / sqrt(var + eps)`,
clipped to +-clip), the dense layers with their activations, and the action post-processing (PPO's deterministic
action is the Gaussian mean, clipped to the action bounds, then scaled to the FMU's input units).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from auv_fmu_gym.basics.agents import AGENTS, action_scales
from auv_fmu_gym.basics.files import save_text

FORMAT = "auv-fmu-policy"
FORMAT_VERSION = 2  # 2: action.offset (every action box is [-1, 1]; thrust n = 0.5 a + 0.5)
READABLE_VERSIONS = (1, 2)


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
) -> dict[str, Any]:
    """The JSON document of a Gaussian MLP policy of `agent`, whichever library trained it: `layers` from
    `dense_layers`, `normalization` {mean, var, epsilon, clip} or None, `action_space` the agent's action Box;
    `residual_scale` a residual agent's rad per unit of action (its preset's, else the table's)."""
    if agent not in AGENTS:
        raise ValueError(f"unknown agent {agent!r}; one of {', '.join(AGENTS)}")
    spec = AGENTS[agent]
    n_obs = len(layers[0]["weights"][0])
    obs_names = observation_variables(agent, model_description, n_obs)
    if len(layers[-1]["bias"]) != len(spec["actions"]):
        raise ValueError(f"the policy has {len(layers[-1]['bias'])} outputs, {agent} drives {len(spec['actions'])}")
    if normalization is not None:
        normalization = dict(normalization, formula="clip((obs - mean) / sqrt(var + epsilon), -clip, clip), in float64")
    descriptions = {v.name: v.description for v in model_description.modelVariables}
    return {
        "format": FORMAT,
        "version": FORMAT_VERSION,
        "agent": agent,
        "fmu": {
            "modelName": model_description.modelName,
            "guid": model_description.guid,
            "fmiVersion": model_description.fmiVersion,
        },
        "observation": {
            "variables": obs_names,
            "descriptions": [descriptions[n] for n in obs_names],
            "normalization": normalization,
        },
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
    """An exported policy evaluated in float64 numpy, as the Rust runtime does."""

    def __init__(self, document: dict[str, Any]):
        if document.get("format") != FORMAT:
            raise ValueError(f"not an {FORMAT} file (format {document.get('format')!r})")
        if document.get("version") not in READABLE_VERSIONS:
            raise ValueError(
                f"unsupported {FORMAT} version {document.get('version')!r}, expected one of {READABLE_VERSIONS}"
            )
        self.document = document
        self.agent = document["agent"]
        self.observation_variables = document["observation"]["variables"]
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
        action = document["action"]
        self.action_variables = action["variables"]
        self.low, self.high, self.scale = np.array(action["low"]), np.array(action["high"]), np.array(action["scale"])
        self.offset = np.array(action.get("offset", [0.0] * len(self.action_variables)))

    @classmethod
    def load(cls, path: str | Path) -> NumpyPolicy:
        try:
            document = json.loads(Path(path).read_text())
        except json.JSONDecodeError as err:
            raise ValueError(f"{path}: not valid JSON ({err})") from None
        return cls(document)

    def action(self, obs: np.ndarray) -> np.ndarray:
        """The clipped normalized action (as SB3's deterministic predict) for one or a batch of observations."""
        x = np.asarray(obs, np.float64)
        if self.norm is not None:
            mean, std, clip = self.norm
            x = np.clip((x - mean) / std, -clip, clip)
        for weights, bias, act in self.layers:
            x = act(x @ weights.T + bias)
        return np.clip(x, self.low, self.high)

    def inputs(self, obs: np.ndarray) -> np.ndarray:
        """The FMU inputs (`action_variables`, in their units) for an observation."""
        return self.action(obs) * self.scale + self.offset
