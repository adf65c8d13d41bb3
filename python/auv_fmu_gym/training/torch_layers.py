"""A torch MLP as the policy file's dense layers: what both training backends (SB3 and RLlib, both on torch) hand
to `export.policy.policy_document`."""

from __future__ import annotations

from typing import Any

import numpy as np

# torch's activation modules by class name, as the policy file names them
ACTIVATIONS = {"Tanh": "tanh", "ReLU": "relu", "Identity": "identity", "ELU": "elu", "LeakyReLU": "leaky_relu"}


def float32_list(tensor) -> list:
    """A float32 tensor as nested lists of the shortest decimals that read back to the same float32 values."""
    values = tensor.detach().cpu().numpy().astype(np.float32)
    return np.vectorize(lambda x: float(f"{x:.9g}"), otypes=[object])(values).tolist()


def dense_layers(modules) -> list[dict[str, Any]]:
    """The dense layers of an MLP given as its modules in order (Linear, activation, ..., Linear): SB3's policy net
    and action head, RLlib's actor encoder and pi head."""
    import torch.nn as nn

    layers: list[dict[str, Any]] = []
    for module in modules:
        if isinstance(module, nn.Linear):
            layers.append(
                {
                    "weights": float32_list(module.weight),
                    "bias": float32_list(module.bias),
                    "activation": "identity",
                }
            )
        else:
            name = ACTIVATIONS.get(type(module).__name__)
            if name is None or not layers or layers[-1]["activation"] != "identity":
                raise ValueError(f"cannot export policy layer {type(module).__name__}")
            layers[-1]["activation"] = name
    if not layers or layers[-1]["activation"] != "identity":
        raise ValueError("the policy network must end with a Linear layer (the Gaussian mean)")
    return layers
