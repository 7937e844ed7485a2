"""Metrics extracted from one run's time series (see docs/studies.md for the physical reasoning).

Every function is a pure function of its arrays: the same samples give bit-identical results in
any process, which is what makes a study's rows independent of how the runs were scheduled.

* steady-state amplitude of a signal: half its peak-to-peak over the *tail* of the run (the last
  ``tail`` fraction of the samples), where a limit cycle has settled;
* envelope: at each sample, half the peak-to-peak of the signal over the trailing ``window``
  seconds (at least one period of the slowest mode), i.e. the local oscillation amplitude;
* tail ratio: the envelope at the end of the run over the envelope one window into the tail —
  below 1 the oscillation is still decaying, about 1 it holds a limit cycle, above 1 it grows;
* envelope variation: the standard deviation of the envelope about its straight-line trend over
  the tail, over its mean — about 0 for a limit cycle and for a smoothly growing oscillation,
  large for the randomly modulated buffeting response to turbulence;
* galloping: the steady-state amplitude is at least ``gallop_amplitude``, the tail ratio at least
  ``sustain`` AND the envelope variation at most ``steadiness`` — an
  aerodynamically unstable section (negative total damping) grows any perturbation into a
  sustained limit cycle of steady amplitude; a stable one lets it decay exponentially, or, in
  turbulence, responds with a randomly varying envelope (buffeting);
* onset time: for a galloping run, the time from which the envelope stays at or above
  ``onset_fraction`` of the steady-state amplitude (the last upward crossing of that threshold;
  the end of the first window if it never drops below); NaN for a run that does not gallop;
* peak of a signal: max |v| over the whole run; RMS: root mean square of v minus its tail mean,
  over the tail (the dynamic part of a force); mean: the tail mean.
"""
from __future__ import annotations

import dataclasses
import math
import re

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

KINDS = ("amplitude", "peak", "rms", "mean")
_SPEC = re.compile(r"^\s*(\w+)\s*\(\s*([A-Za-z_][\w.]*)\s*\)\s*$")


def parse_metric(spec: str) -> tuple[str, str]:
    """``"amplitude(y)"`` -> ``("amplitude", "y")``; ValueError for anything else."""
    m = _SPEC.match(spec)
    if not m or m.group(1) not in KINDS:
        raise ValueError(f"metric '{spec}' is not one of {', '.join(k + '(VAR)' for k in KINDS)}")
    return m.group(1), m.group(2)


def column_name(kind: str, var: str) -> str:
    return f"{kind}_{var}"


@dataclasses.dataclass(frozen=True)
class MetricSettings:
    extract: tuple[str, ...] = ("amplitude(y)", "amplitude(theta)", "peak(R_y)", "rms(R_y)")
    tail: float = 0.25
    window: float = 2.0
    gallop_variable: str = "y"
    gallop_amplitude: float = 0.005
    sustain: float = 0.8
    steadiness: float = 0.15
    onset_fraction: float = 0.5

    def parsed(self) -> list[tuple[str, str]]:
        """The (kind, variable) pairs to compute, the galloping variable's amplitude first."""
        pairs = [("amplitude", self.gallop_variable)]
        for spec in self.extract:
            p = parse_metric(spec)
            if p not in pairs:
                pairs.append(p)
        return pairs

    def variables(self) -> list[str]:
        """The FMU outputs the metrics need, in a stable order."""
        out = []
        for _, var in self.parsed():
            if var not in out:
                out.append(var)
        return out

    def columns(self) -> list[str]:
        return [column_name(k, v) for k, v in self.parsed()] + [
            f"tail_ratio_{self.gallop_variable}", f"envelope_cv_{self.gallop_variable}",
            "onset_time"]


def tail_start(n: int, tail: float) -> int:
    """Index of the first sample of the tail (the last ``tail`` fraction of n samples, >= 2)."""
    return max(0, min(n - 2, n - int(math.ceil(tail * n))))


def amplitude(v: np.ndarray, start: int) -> float:
    seg = v[start:]
    return float(0.5 * (seg.max() - seg.min()))


def envelope(v: np.ndarray, width: int) -> np.ndarray:
    """Half peak-to-peak of v over each trailing window of ``width`` samples; element i is the
    window ending at sample i + width - 1."""
    width = max(2, min(width, len(v)))
    w = sliding_window_view(v, width)
    return 0.5 * (w.max(axis=1) - w.min(axis=1))


def onset_time(t: np.ndarray, env: np.ndarray, width: int, threshold: float) -> float:
    """Time (end of the window) from which the envelope stays >= ``threshold``: one sample after
    its last sample below it, the end of the first window if none is below; NaN if it ends below."""
    below = np.flatnonzero(env < threshold)
    first = max(2, min(width, len(t))) - 1
    if below.size == 0:
        return float(t[first])
    if below[-1] == len(env) - 1:
        return math.nan
    return float(t[below[-1] + 1 + first])


def extract(t: np.ndarray, signals: dict[str, np.ndarray], s: MetricSettings) -> dict:
    """All metrics of one run: the columns of ``s.columns()`` plus ``galloping``."""
    n = len(t)
    start = tail_start(n, s.tail)
    dt = float(t[1] - t[0]) if n > 1 else 1.0
    width = int(round(s.window / dt)) + 1
    out = {}
    for kind, var in s.parsed():
        v = signals[var]
        if kind == "amplitude":
            val = amplitude(v, start)
        elif kind == "peak":
            val = float(np.max(np.abs(v)))
        elif kind == "mean":
            val = float(np.mean(v[start:]))
        else:  # rms
            seg = v[start:]
            val = float(np.sqrt(np.mean((seg - seg.mean()) ** 2)))
        out[column_name(kind, var)] = val
    g = signals[s.gallop_variable]
    a_ss = out[column_name("amplitude", s.gallop_variable)]
    env = envelope(g, width)
    first_in_tail = min(len(env) - 1, start)   # window ending one window into the tail
    ratio = float(env[-1] / env[first_in_tail]) if env[first_in_tail] > 0 else math.nan
    tail_env = env[first_in_tail:]
    mean_env = float(tail_env.mean())
    cv = math.nan
    if mean_env > 0 and len(tail_env) > 2:
        # least-squares line in closed form (elementwise numpy only: no BLAS/LAPACK, whose
        # threading could differ between the client and the workers and change the last bits)
        x = np.arange(len(tail_env), dtype=float)
        x -= x.mean()
        slope = np.sum(x * (tail_env - mean_env)) / np.sum(x * x)
        cv = float(np.std(tail_env - mean_env - slope * x) / mean_env)
    gallops = bool(np.isfinite(a_ss) and a_ss >= s.gallop_amplitude and ratio >= s.sustain
                   and cv <= s.steadiness)
    out[f"tail_ratio_{s.gallop_variable}"] = ratio
    out[f"envelope_cv_{s.gallop_variable}"] = cv
    out["onset_time"] = onset_time(t, env, width, s.onset_fraction * a_ss) if gallops else math.nan
    out["galloping"] = gallops
    return out
