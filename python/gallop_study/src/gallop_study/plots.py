"""Figures of a study's results: a metric over the two most important varied parameters (a heat
map with the galloping boundary for grids, a scatter plot for sampled parameters) and the
distribution of the steady-state amplitude."""
from __future__ import annotations

import numpy as np
from scipy.stats import binned_statistic_2d

MAX_LEVELS = 40   # a varied parameter with at most this many distinct values is plotted per value


def display(study, name, values):
    """FMU values -> the unit the study file gives them in (e.g. rad -> deg)."""
    var = study.variables[name]
    unit = study.units.get(name)
    if unit and unit != var.unit and unit in var.display:
        factor, offset = var.display[unit]
        return np.asarray(values, float) * factor + offset
    return np.asarray(values, float)


def label(study, name):
    unit = study.units.get(name)
    return f"{name} [{unit}]" if unit else name


def _groups(x):
    """Group labels of x: its distinct values when few, else deciles."""
    u = np.unique(x)
    if len(u) <= MAX_LEVELS // 2:
        return np.searchsorted(u, x)
    edges = np.quantile(x, np.linspace(0, 1, 11)[1:-1])
    return np.searchsorted(edges, x)


def importance(x, m) -> float:
    """Correlation ratio eta^2 of metric m on parameter x: the share of m's variance explained
    by x's levels (0: irrelevant, 1: m is a function of x alone)."""
    total = np.var(m)
    if total == 0 or len(np.unique(x)) < 2:
        return 0.0
    g = _groups(x)
    means = np.array([m[g == k].mean() for k in np.unique(g)])
    counts = np.array([(g == k).sum() for k in np.unique(g)])
    return float(np.sum(counts * (means - m.mean()) ** 2) / (len(m) * total))


def _ok(table, metric):
    rows = [r for r in table.to_pylist() if r["status"] == "ok" and np.isfinite(r[metric])]
    return rows


def ranked(study, table, metric) -> list:
    """Varied (numeric) parameters, most important first, with their eta^2."""
    rows = _ok(table, metric)
    m = np.array([r[metric] for r in rows])
    out = []
    for name in study.varied:
        if study.variables[name].type in ("Real", "Integer"):
            out.append((name, importance(np.array([r[name] for r in rows], float), m)))
    return sorted(out, key=lambda p: -p[1])


def heat_map(study, table, metric, path, x=None, y=None):
    """The metric's mean over (x, y) cells; galloping runs' share drawn as its 0.5 contour."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if x is None or y is None:
        order = [n for n, _ in ranked(study, table, metric) if n not in (x, y)]
        x = x or order.pop(0)
        y = y or order.pop(0)
    rows = _ok(table, metric)
    xs = display(study, x, [r[x] for r in rows])
    ys = display(study, y, [r[y] for r in rows])
    ms = np.array([r[metric] for r in rows])
    gs = np.array([float(r["galloping"]) for r in rows])

    def edges(v):
        u = np.unique(v)
        if len(u) == 1:
            return np.array([u[0] - 0.5, u[0] + 0.5])
        mid = 0.5 * (u[1:] + u[:-1])
        return np.concatenate([[2 * u[0] - mid[0]], mid, [2 * u[-1] - mid[-1]]])

    fig, ax = plt.subplots(figsize=(7, 4.8))
    ok = [r for r in table.to_pylist() if r["status"] == "ok"]
    n_g = sum(r["galloping"] for r in ok)
    notes = []
    if max(len(np.unique(xs)), len(np.unique(ys))) > MAX_LEVELS:
        # sampled parameters: one marker per run, galloping runs ringed
        sc = ax.scatter(xs, ys, c=ms, cmap="viridis", s=22)
        ax.scatter(xs[gs > 0], ys[gs > 0], facecolors="none", edgecolors="r", s=70,
                   linewidths=1.2, label="galloping")
        if n_g:
            ax.legend(loc="best", fontsize=8)
        fig.colorbar(sc, ax=ax, label=metric)
        notes.append("red rings: galloping")
    else:
        # grid parameters: one cell per grid point, the galloping boundary in white
        ex, ey = edges(xs), edges(ys)
        mean = binned_statistic_2d(xs, ys, ms, "mean", bins=[ex, ey]).statistic
        frac = binned_statistic_2d(xs, ys, gs, "mean", bins=[ex, ey]).statistic
        mesh = ax.pcolormesh(ex, ey, mean.T, cmap="viridis", shading="flat")
        fig.colorbar(mesh, ax=ax, label=metric)
        cx, cy = 0.5 * (ex[1:] + ex[:-1]), 0.5 * (ey[1:] + ey[:-1])
        if np.nanmax(frac) > 0 and np.nanmin(frac) < 1 and len(cx) > 1 and len(cy) > 1:
            ax.contour(cx, cy, np.nan_to_num(frac.T), levels=[0.5], colors="w", linewidths=1.5)
            notes.append("white: boundary")
    if len(rows) < len(ok):
        notes.append(f"{len(ok) - len(rows)} runs without a value")
    ax.set_xlabel(label(study, x))
    ax.set_ylabel(label(study, y))
    ax.set_title(f"{study.name}: {metric} ({n_g} of {len(ok)} runs gallop"
                 + "".join(f"; {n}" for n in notes) + ")", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return x, y


def amplitude_histogram(study, table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    metric = f"amplitude_{study.metrics.gallop_variable}"
    rows = _ok(table, metric)
    a = np.array([r[metric] for r in rows])
    g = np.array([r["galloping"] for r in rows], bool)
    fig, ax = plt.subplots(figsize=(7, 4))
    bins = np.histogram_bin_edges(a, bins=30)
    ax.hist([a[~g], a[g]], bins=bins, stacked=True, label=["no galloping", "galloping"],
            color=["tab:blue", "tab:red"])
    ax.axvline(study.metrics.gallop_amplitude, color="k", ls="--", lw=1,
               label=f"gallop_amplitude = {study.metrics.gallop_amplitude:g}")
    ax.set_xlabel(f"steady-state amplitude of {study.metrics.gallop_variable}")
    ax.set_ylabel("runs")
    ax.legend()
    ax.set_title(f"{study.name}: distribution of the amplitude ({len(rows)} runs)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
