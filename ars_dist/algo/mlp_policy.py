"""Policies trained by other RL libraries (PPO, DDPG, …) as a small numpy MLP file: no pickle, no torch.

File format (`.npz`, key `format` = "ars-dist-mlp-v1"):
  W0 … W{L-1}       weights, shape (out, in), float64; the last layer has one output (ã)
  b0 … b{L-1}       biases, shape (out,)
  activation        between layers ("tanh" or "relu"); the last layer is linear
  obs_mean, obs_std the normalisation the policy was trained with: z = (x − mean) / std …
  obs_clip          … then z clipped to ±obs_clip (0: no clipping), as SB3's VecNormalize does
  observation_names the state layout it expects, checked against the env before evaluation
  label             the controller's name in evaluation tables (e.g. "ppo")
  output            optional: "linear" (default; PPO's Gaussian mean) or "tanh": the last layer's value z
                    becomes output_low + (tanh(z) + 1)/2 · (output_high − output_low), as SB3's
                    DDPG/TD3 actors squash and rescale their action
  output_low/high   the bounds of a "tanh" output
The env clips the output to [a_min, a_max], as it does for ARS's.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from ars_dist.algo import fixed_order

FORMAT = "ars-dist-mlp-v1"
ACTIVATIONS = ("tanh", "relu")
OUTPUTS = ("linear", "tanh")
LABEL_PATTERN = re.compile(r"^[a-z][a-z0-9_-]{0,31}$")


class MLPFileError(ValueError):
    """An MLP policy file is unreadable or inconsistent."""


@dataclass(frozen=True)
class MLPSpec:
    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    activation: str
    obs_mean: np.ndarray
    obs_std: np.ndarray
    obs_clip: float
    observation_names: tuple[str, ...]
    label: str
    output: str = "linear"
    output_low: float = 0.0
    output_high: float = 0.0

    def to_arrays(self) -> dict[str, np.ndarray]:
        arrays = {
            "format": np.array(FORMAT), "activation": np.array(self.activation), "label": np.array(self.label),
            "obs_mean": self.obs_mean, "obs_std": self.obs_std, "obs_clip": np.array(self.obs_clip),
            "observation_names": np.array(self.observation_names),
        }
        if self.output != "linear":
            arrays.update(output=np.array(self.output), output_low=np.array(self.output_low),
                          output_high=np.array(self.output_high))
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            arrays[f"W{i}"], arrays[f"b{i}"] = w, b
        return arrays

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], source: str = "MLP policy") -> MLPSpec:
        """Checks every shape and value, so a bad file fails here, not in a worker mid-evaluation."""
        def get(key: str) -> np.ndarray:
            if key not in arrays:
                raise MLPFileError(f"{source}: missing '{key}' (not an {FORMAT} file)")
            return np.asarray(arrays[key])

        if str(get("format")) != FORMAT:
            raise MLPFileError(f"{source}: format is '{get('format')}', expected '{FORMAT}'")
        layers = sum(1 for k in arrays if re.fullmatch(r"W\d+", k))
        if layers == 0:
            raise MLPFileError(f"{source}: no layers (W0 is missing)")
        weights = tuple(np.asarray(get(f"W{i}"), dtype=np.float64) for i in range(layers))
        biases = tuple(np.asarray(get(f"b{i}"), dtype=np.float64) for i in range(layers))
        names = tuple(str(x) for x in get("observation_names"))
        output = str(arrays["output"]) if "output" in arrays else "linear"
        low, high = (float(get("output_low")), float(get("output_high"))) if output != "linear" else (0.0, 0.0)
        spec = cls(weights, biases, str(get("activation")), np.asarray(get("obs_mean"), dtype=np.float64),
                   np.asarray(get("obs_std"), dtype=np.float64), float(get("obs_clip")), names, str(get("label")),
                   output, low, high)
        spec._check(source)
        return spec

    def _check(self, source: str) -> None:
        if self.activation not in ACTIVATIONS:
            raise MLPFileError(f"{source}: activation '{self.activation}' (choose from {', '.join(ACTIVATIONS)})")
        if self.output not in OUTPUTS:
            raise MLPFileError(f"{source}: output '{self.output}' (choose from {', '.join(OUTPUTS)})")
        if self.output == "tanh" and not (math.isfinite(self.output_low) and math.isfinite(self.output_high)
                                          and self.output_low < self.output_high):
            raise MLPFileError(f"{source}: a tanh output needs finite output_low < output_high")
        if not LABEL_PATTERN.match(self.label):
            raise MLPFileError(f"{source}: label '{self.label}' must match {LABEL_PATTERN.pattern}")
        width = len(self.observation_names)
        if self.obs_mean.shape != (width,) or self.obs_std.shape != (width,):
            raise MLPFileError(f"{source}: obs_mean/obs_std must have shape ({width},) like observation_names")
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            if w.ndim != 2 or w.shape[1] != width or b.shape != (w.shape[0],):
                raise MLPFileError(
                    f"{source}: layer {i} has W{w.shape} and b{b.shape}; expected W(out, {width}), b(out,)")
            width = w.shape[0]
        if width != 1:
            raise MLPFileError(f"{source}: the last layer has {width} outputs; the action is one number")
        values = (*self.weights, *self.biases, self.obs_mean, self.obs_std)
        if not all(np.all(np.isfinite(v)) for v in values) or np.any(self.obs_std <= 0) or self.obs_clip < 0:
            raise MLPFileError(f"{source}: weights and statistics must be finite, obs_std > 0, obs_clip ≥ 0")


class MLPPolicy:
    """The spec's forward pass on one state; returns a scalar action."""

    def __init__(self, spec: MLPSpec):
        self.spec = spec
        self._act = fixed_order.tanh if spec.activation == "tanh" else (lambda z: np.maximum(z, 0.0))

    def __call__(self, x: np.ndarray) -> float:
        s = self.spec
        z = (np.asarray(x, dtype=np.float64) - s.obs_mean) / s.obs_std
        if s.obs_clip > 0:
            z = np.clip(z, -s.obs_clip, s.obs_clip)
        last = len(s.weights) - 1
        for i, (w, b) in enumerate(zip(s.weights, s.biases, strict=True)):
            z = fixed_order.dot(w, z) + b
            if i < last:
                z = self._act(z)
        a = float(z[0])
        if s.output == "tanh":
            a = s.output_low + 0.5 * (math.tanh(a) + 1.0) * (s.output_high - s.output_low)
        return a if math.isfinite(a) else -math.inf
