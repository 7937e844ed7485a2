"""Study files: reading, validation against the FMUs' modelDescription, expansion into runs.

Everything here runs on the client before any simulation: a bad study file raises one
``StudyError`` whose message names the file, the entry and what is wrong. Monte Carlo / Latin
hypercube samples are drawn here, once, from the study's seed (never on the workers), so the list
of runs — and every run's id — is a pure function of the study file.
"""
from __future__ import annotations

import dataclasses
import difflib
import fnmatch
import hashlib
import itertools
import json
import math
import pathlib
import tomllib
import urllib.parse
import urllib.request
import zipfile

import numpy as np
from fmpy import read_model_description
from scipy import stats
from scipy.stats import qmc

from . import runner
from .metrics import MetricSettings

WIND_PREFIX = "wind."
# Section inputs the wind source drives when [wind] source = "fmu".
WIND_DRIVEN = runner.WIND_DRIVEN
_TOP_KEYS = {"name", "fmu", "results", "stop_time", "output_interval", "tolerance", "batch_size",
             "wind", "fixed", "vary", "sampling", "metrics", "plot"}
_DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"),
                  "lognormal": ("median", "sigma")}
# String parameters that name a data file (absolute path, file: URI or a path in the FMU's
# resources folder, as the FMUs accept them). The study resolves a relative one against the study
# file's folder, and a run's id includes the file's SHA-256: a changed table is a new run.
DATA_FILES = ("coefficient_table", "geometry_file", "wind_file")


CODE_DIGEST = runner.digest(b"".join(
    (pathlib.Path(__file__).parent / f).read_bytes() for f in ("runner.py", "metrics.py")))


class StudyError(Exception):
    """A study file that cannot run; the message is the one line the CLI prints."""


@dataclasses.dataclass(frozen=True)
class Variable:
    """What the study needs to know about one FMU variable."""
    name: str
    fmu: str          # "section" or "wind"
    vr: int | tuple   # a tuple: a pattern's every match, set to the same value
    type: str         # Real, Integer, Boolean, String
    causality: str
    min: float | None
    max: float | None
    unit: str | None
    display: dict     # display unit name -> (factor, offset), value_display = factor*v + offset
    description: str = ""
    items: dict = dataclasses.field(default_factory=dict)   # Enumeration: item name -> value

    @property
    def is_data_file(self) -> bool:
        # by its own name: a composed model's `span1.coefficient_table` names a file too
        return self.type == "String" and self.name.rsplit(".", 1)[-1] in DATA_FILES


@dataclasses.dataclass(frozen=True)
class Run:
    index: int
    run_id: str
    params: dict      # study name ("m", "wind.U_mean", ...) -> value in the FMU's units


@dataclasses.dataclass
class Study:
    path: pathlib.Path
    name: str
    fmu: pathlib.Path
    wind_fmu: pathlib.Path | None
    results: pathlib.Path
    stop_time: float
    output_interval: float
    tolerance: float | None
    batch_size: int | None   # None: chosen from the number of runs and workers
    metrics: MetricSettings
    variables: dict          # study name -> Variable (every name used in fixed/vary)
    fixed: dict              # name -> value (FMU units)
    varied: list             # names, in file order
    units: dict              # name -> unit the file gives values in (for labels)
    runs: list
    plot: dict
    data_files: dict = dataclasses.field(default_factory=dict)  # resolved path -> SHA-256
    outputs: dict = dataclasses.field(default_factory=dict)     # the metrics' FMU outputs

    @property
    def steps(self) -> int:
        return int(round(self.stop_time / self.output_interval))

    def in_file_units(self, name, values) -> np.ndarray:
        """FMU values of a numeric parameter -> the unit the study file gives it in (rad -> deg)."""
        var = self.variables[name]
        unit = self.units.get(name)
        values = np.asarray(values, float)
        if unit and unit != var.unit and unit in var.display:
            factor, offset = var.display[unit]
            return values * factor + offset
        return values

    def format_value(self, name, value) -> str:
        """A parameter value as the study file gives it, with its unit: "30 deg", "0.002 m"."""
        if self.variables[name].type not in ("Real", "Integer"):
            return str(value)
        unit = self.units.get(name)
        text = f"{self.in_file_units(name, [value])[0]:g}"
        return f"{text} {unit}" if unit and unit != "1" else text


def _fail(path, where, what):
    raise StudyError(f"{path.name}: {where}: {what}")


def _variables(fmu_path: pathlib.Path, which: str) -> dict:
    md = read_model_description(str(fmu_path))
    units = {u.name: {d.name: (d.factor, d.offset) for d in u.displayUnits}
             for u in md.unitDefinitions}
    out = {}
    for v in md.modelVariables:
        declared = v.declaredType

        def attr(name):
            # a variable's own attribute, else its declared type's (FMI 2.0: the variable's
            # min, max and unit default to those of its type)
            own = getattr(v, name, None)
            return own if own is not None or declared is None else getattr(declared, name, None)

        lo, hi, unit = attr("min"), attr("max"), attr("unit")
        items = {i.name: int(i.value) for i in declared.items} if declared is not None else {}
        out[v.name] = Variable(
            name=v.name, fmu=which, vr=v.valueReference, type=v.type, causality=v.causality,
            min=None if lo is None else float(lo), max=None if hi is None else float(hi),
            unit=unit, display=units.get(unit, {}), description=v.description or "",
            items=items if v.type == "Enumeration" else {})
    return out, md


def _check_value(path, where, var: Variable, value, bounds=True):
    """``value`` checked against ``var``'s type and, with ``bounds``, its min and max (in the
    FMU's unit: a value in a display unit is checked again once converted)."""
    t = var.type
    if t == "Enumeration":
        # an item's name (kept as the run's value: readable in the results) or its number
        by_value = {v: k for k, v in var.items.items()}
        if isinstance(value, int) and not isinstance(value, bool) and value in by_value:
            value = by_value[value]
        if value not in var.items:
            _fail(path, where, f"{value!r} is not one of {', '.join(var.items)} for {var.name}")
        number = var.items[value]
        for bound, word, limit in ((var.min, "below the minimum", lambda b: number < b),
                                   (var.max, "above the maximum", lambda b: number > b)):
            if bound is not None and limit(bound):
                _fail(path, where, f"{value} ({number}) is {word} {bound:g} of {var.name}")
        return value
    ok = {"Real": isinstance(value, (int, float)) and not isinstance(value, bool),
          "Integer": isinstance(value, int) and not isinstance(value, bool),
          "Boolean": isinstance(value, bool),
          "String": isinstance(value, str)}.get(t, False)
    if not ok:
        article = "an" if t == "Integer" else "a"
        _fail(path, where, f"{value!r} is not {article} {t} value for {var.name}")
    if t == "Real":
        value = float(value)
        if not math.isfinite(value):
            _fail(path, where, f"{value} is not finite")
    if t in ("Real", "Integer") and bounds:
        if var.min is not None and value < var.min:
            _fail(path, where, f"value {value:g} is below the minimum {var.min:g} of {var.name}")
        if var.max is not None and value > var.max:
            _fail(path, where, f"value {value:g} is above the maximum {var.max:g} of {var.name}")
    return value


def _resources(fmu_path: pathlib.Path) -> set:
    """The paths inside the FMU's resources folder (what a relative data-file value may name)."""
    with zipfile.ZipFile(fmu_path) as z:
        return {n[len("resources/"):] for n in z.namelist()
                if n.startswith("resources/") and not n.endswith("/")}


def _data_file(path, where, var: Variable, value: str, base: pathlib.Path, resources: set,
               found: dict) -> str:
    """A data-file parameter's value as the runs get it: a relative path resolved against the
    study file's folder (else a path in the FMU's resources folder, kept as it is), a file: URI
    as its path; ``found`` gets the SHA-256 of every local file named."""
    if value == "":
        return value   # the FMU's bundled default
    if value.startswith("file:"):
        local = pathlib.Path(urllib.request.url2pathname(urllib.parse.urlparse(value).path))
    else:
        local = pathlib.Path(value).expanduser()
    if not local.is_absolute():
        if not (base / local).is_file() and local.as_posix() in resources:
            return value   # the FMU's own resource: its bytes are part of the FMU's digest
        local = base / local
    local = local.resolve()
    if not local.is_file():
        _fail(path, where, f"{local} not found" + (
            "" if pathlib.Path(value).is_absolute() or value.startswith("file:") else
            " (a relative path is taken from the study file's folder, else the FMU's resources "
            "folder)"))
    key = str(local)
    if key not in found:
        found[key] = runner.digest(local.read_bytes())
    return key


def _to_fmu_units(path, where, var: Variable, unit, values):
    """Values given in ``unit`` (the variable's unit or one of its display units) -> FMU units."""
    if unit is None or unit == var.unit:
        return values
    if unit not in var.display:
        known = ", ".join([var.unit or "-"] + list(var.display))
        _fail(path, where, f"unit '{unit}' is not one of {known} for {var.name}")
    factor, offset = var.display[unit]
    return [(float(v) - offset) / factor for v in values]


def _matches(path, where, pattern, section_vars, fmu_name):
    """The one Variable a name pattern (``span*.L_e``) stands for: every matching variable of the
    main FMU, of one type and unit, set to the same value; its range is the intersection."""
    names = fnmatch.filter(list(section_vars), pattern)
    if not names:
        _fail(path, where, f"the pattern '{pattern}' matches no variable of {fmu_name}")
    found = [section_vars[n] for n in names]
    for v in found[1:]:
        if (v.type, v.unit, v.causality, v.items) != (found[0].type, found[0].unit,
                                                      found[0].causality, found[0].items):
            _fail(path, where, f"the pattern '{pattern}' matches {found[0].name} and {v.name}, "
                               "which differ in type, unit, causality or items")
    lows = [v.min for v in found if v.min is not None]
    highs = [v.max for v in found if v.max is not None]
    return dataclasses.replace(found[0], name=pattern, vr=tuple(v.vr for v in found),
                               min=max(lows) if lows else None, max=min(highs) if highs else None,
                               description=f"every one of {', '.join(names)}")


def _lookup(path, where, name, section_vars, wind_vars, wind_source):
    # a name of the main FMU itself comes first: a model with an inner wind field has its own
    # `wind.*` parameters (LineSection's wind.U_mean)
    if name.startswith(WIND_PREFIX) and name not in section_vars \
            and not any(c in name for c in "*?["):
        if wind_vars is None:
            _fail(path, where, f"'{name}' names a wind-source parameter but [wind] source is "
                               "not \"fmu\"")
        table, short, fmu_name = wind_vars, name[len(WIND_PREFIX):], "WindSource"
    else:
        table, short, fmu_name = section_vars, name, "the section FMU"
    if any(c in short for c in "*?[") and table is section_vars:
        var = _matches(path, where, short, table, fmu_name)
    elif short not in table:
        close = difflib.get_close_matches(short, list(table), n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        _fail(path, where, f"no variable '{short}' in {fmu_name}{hint}")
    else:
        var = table[short]
    allowed = {"parameter"} | ({"input"} if var.fmu == "section" else set())
    if var.causality not in allowed:
        _fail(path, where, f"{short} is an {var.causality} of {fmu_name}: only parameters"
                           + (" and inputs" if var.fmu == "section" else "") + " can be set")
    if var.fmu == "section" and wind_source == "fmu" and short in WIND_DRIVEN:
        _fail(path, where, f"{short} is driven by the wind-source FMU ([wind] source = \"fmu\"): "
                           f"set wind.* parameters instead")
    return var


def _resolve(base: pathlib.Path, p: str) -> pathlib.Path:
    q = pathlib.Path(p).expanduser()
    return q if q.is_absolute() else (base / q).resolve()


def _number(path, where, x, positive=True):
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) \
            or (positive and x <= 0):
        _fail(path, where, f"{x!r} must be a finite number" + (" > 0" if positive else ""))
    return float(x)


def _grid_values(path, where, spec):
    g = spec["grid"]
    if not (isinstance(g, list) and len(g) == 3 and isinstance(g[2], int) and g[2] >= 1):
        _fail(path, where, "grid must be [start, stop, count] with an integer count >= 1")
    a, b = (_number(path, where, x, positive=False) for x in g[:2])
    return [float(v) for v in np.linspace(a, b, g[2])]


def _sample(path, sampling, dists, names):
    """Unit-cube samples (LHS, Sobol or plain Monte Carlo, from the seed) mapped through each
    distribution's inverse CDF."""
    method = sampling.get("method", "lhs")
    n = sampling.get("samples")
    seed = sampling.get("seed", 0)
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        _fail(path, "sampling.samples", f"{n!r} must be an integer >= 1 (distributions are used)")
    if not isinstance(seed, int) or isinstance(seed, bool):
        _fail(path, "sampling.seed", f"{seed!r} must be an integer")
    d = len(names)
    if method == "lhs":
        u = qmc.LatinHypercube(d=d, seed=np.random.default_rng(seed)).random(n)
    elif method == "sobol":
        u = qmc.Sobol(d=d, scramble=True, seed=np.random.default_rng(seed)).random(n)
    elif method == "random":
        u = np.random.default_rng(seed).random((n, d))
    else:
        _fail(path, "sampling.method", f"'{method}' is not one of lhs, sobol, random")
    cols = []
    for j, name in enumerate(names):
        kind, a, b = dists[name]
        if kind == "uniform":
            dist = stats.uniform(loc=a, scale=b - a)
        elif kind == "normal":
            dist = stats.norm(loc=a, scale=b)
        else:
            dist = stats.lognorm(s=b, scale=a)
        cols.append([float(x) for x in dist.ppf(u[:, j])])
    return [dict(zip(names, row)) for row in zip(*cols)]


def _canon(v):
    return v.hex() if isinstance(v, float) else v


def run_id(params: dict, settings: dict) -> str:
    """A stable id of one run: a hash of its parameter values (floats exactly, as hex; a data
    file as the SHA-256 of its content) and of the settings that change its result (times,
    tolerance, wind source, metric settings, the FMUs' SHA-256, the SHA-256 of runner.py and
    metrics.py)."""
    blob = json.dumps({"p": sorted((k, _canon(v)) for k, v in params.items()),
                       "s": sorted((k, _canon(v)) for k, v in settings.items())},
                      sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def load(path, fmu=None, results=None) -> Study:
    """Read, validate and expand a study file; ``fmu``/``results`` override the file's paths."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise StudyError(f"{path}: study file not found")
    try:
        doc = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path.name}: not valid TOML: {e}") from None
    base = path.resolve().parent
    unknown = set(doc) - _TOP_KEYS
    if unknown:
        _fail(path, sorted(unknown)[0], f"unknown key (known: {', '.join(sorted(_TOP_KEYS))})")

    if fmu is None and "fmu" not in doc:
        _fail(path, "fmu", "missing: the path of the section FMU")
    fmu_path = pathlib.Path(fmu).resolve() if fmu else _resolve(base, doc["fmu"])
    if not fmu_path.is_file():
        _fail(path, "fmu", f"{fmu_path} not found (build it with `make fmu`)")
    section_vars, md = _variables(fmu_path, "section")
    if md.coSimulation is None:
        _fail(path, "fmu", f"{fmu_path.name} does not support co-simulation")
    resources = {"section": _resources(fmu_path)}

    wind = doc.get("wind", {})
    for k in wind:
        if k not in ("source", "fmu"):
            _fail(path, f"wind.{k}", "unknown key (known: source, fmu)")
    source = wind.get("source", "constant")
    if source not in ("constant", "fmu"):
        _fail(path, "wind.source", f"'{source}' is not one of constant, fmu")
    wind_path = wind_vars = None
    if source == "fmu":
        if "fmu" not in wind:
            _fail(path, "wind.fmu", "missing: the path of WindSource.fmu (source = \"fmu\")")
        wind_path = _resolve(base, wind["fmu"])
        if not wind_path.is_file():
            _fail(path, "wind.fmu", f"{wind_path} not found (build it with `make fmu`)")
        wind_vars, _ = _variables(wind_path, "wind")
        resources["wind"] = _resources(wind_path)
        for out in WIND_DRIVEN:
            if out not in wind_vars or wind_vars[out].causality != "output":
                _fail(path, "wind.fmu", f"{wind_path.name} has no output '{out}'")

    stop_time = _number(path, "stop_time", doc.get("stop_time", 60.0))
    h = _number(path, "output_interval", doc.get("output_interval", 0.01))
    steps = stop_time / h
    if abs(steps - round(steps)) > 1e-9 * steps or round(steps) < 2:
        _fail(path, "output_interval", f"{h:g} s does not divide stop_time {stop_time:g} s into "
                                       "at least 2 steps")
    tol = doc.get("tolerance")
    if tol is not None:
        tol = _number(path, "tolerance", tol)
    batch = doc.get("batch_size")
    if batch is not None and (not isinstance(batch, int) or isinstance(batch, bool) or batch < 1):
        _fail(path, "batch_size", f"{batch!r} must be an integer >= 1")

    m = doc.get("metrics", {})
    fields = {f.name for f in dataclasses.fields(MetricSettings)}
    for k in m:
        if k not in fields:
            _fail(path, f"metrics.{k}", f"unknown key (known: {', '.join(sorted(fields))})")
    try:
        ms = MetricSettings(**{**m, "extract": tuple(m.get("extract", MetricSettings.extract))})
        ms.parsed()
    except ValueError as e:
        _fail(path, "metrics.extract", str(e))
    for k in ("window", "gallop_amplitude", "sustain", "steadiness"):
        _number(path, f"metrics.{k}", getattr(ms, k))
    for k in ("tail", "onset_fraction"):
        x = _number(path, f"metrics.{k}", getattr(ms, k))
        if x > 1:
            _fail(path, f"metrics.{k}", f"{x:g} must be in (0, 1]")
    for var in ms.variables():
        if var not in section_vars or section_vars[var].causality != "output" \
                or section_vars[var].type != "Real":
            _fail(path, "metrics", f"'{var}' is not a Real output of {fmu_path.name}")

    variables, fixed, units, data_files = {}, {}, {}, {}

    def data(where, var, value):
        if not var.is_data_file:
            return value
        return _data_file(path, where, var, value, base, resources[var.fmu], data_files)

    for name, spec in doc.get("fixed", {}).items():
        where = f"fixed.{name}"
        var = _lookup(path, where, name, section_vars, wind_vars, source)
        unit = None
        if isinstance(spec, dict):
            unknown = set(spec) - {"value", "unit"}
            if unknown or "value" not in spec:
                _fail(path, where, "give a value, or a table {value = ..., unit = \"...\"}")
            unit, spec = spec.get("unit"), spec["value"]
        value = _check_value(path, where, var, spec, bounds=unit is None)
        if unit is not None:
            value = _check_value(path, where, var,
                                 _to_fmu_units(path, where, var, unit, [value])[0])
        variables[name], fixed[name], units[name] = var, data(where, var, value), unit or var.unit

    grids, dists = {}, {}
    vary = doc.get("vary", {})
    for name, spec in vary.items():
        where = f"vary.{name}"
        if name in fixed:
            _fail(path, where, "is also in [fixed]")
        var = _lookup(path, where, name, section_vars, wind_vars, source)
        if not isinstance(spec, dict):
            _fail(path, where, "give a table: {values = [...]}, {grid = [start, stop, count]} or "
                               "{distribution = \"uniform\", low = .., high = ..}")
        kinds = [k for k in ("values", "grid", "distribution") if k in spec]
        if len(kinds) != 1:
            _fail(path, where, "give exactly one of values, grid, distribution")
        unit = spec.get("unit")
        if kinds[0] == "distribution":
            kind = spec["distribution"]
            if kind not in _DISTRIBUTIONS:
                _fail(path, where, f"distribution '{kind}' is not one of "
                                   f"{', '.join(_DISTRIBUTIONS)}")
            if var.type != "Real":
                _fail(path, where, f"{var.name} is {var.type}: use values = [...]")
            keys = _DISTRIBUTIONS[kind]
            extra = set(spec) - {"distribution", "unit", *keys}
            if extra or any(k not in spec for k in keys):
                _fail(path, where, f"a {kind} distribution takes {' and '.join(keys)}")
            a, b = (_number(path, where, spec[k], positive=(k in ("std", "sigma", "median")))
                    for k in keys)
            if kind == "uniform" and b <= a:
                _fail(path, where, f"high {b:g} must be > low {a:g}")
            if kind == "uniform":
                # the support is bounded: check its ends against the variable's range now
                for x in _to_fmu_units(path, where, var, unit, [a, b]):
                    _check_value(path, where, var, x)
            dists[name] = (kind, a, b)
        else:
            extra = set(spec) - {kinds[0], "unit"}
            if extra:
                _fail(path, where, f"unknown key '{sorted(extra)[0]}'")
            if kinds[0] == "values":
                vals = spec["values"]
                if not isinstance(vals, list) or not vals:
                    _fail(path, where, "values must be a non-empty list")
            else:
                vals = _grid_values(path, where, spec)
            vals = [_check_value(path, where, var, v, bounds=unit is None) for v in vals]
            vals = [data(where, var, _check_value(path, where, var, v))
                    for v in _to_fmu_units(path, where, var, unit, vals)]
            grids[name] = vals
        variables[name], units[name] = var, unit or var.unit
    if "sampling" in doc and not dists:
        _fail(path, "sampling", "given, but no [vary] entry has a distribution")
    dist_names = list(dists)

    samples = [{}]
    if dists:
        sampling = doc.get("sampling", {})
        unknown = set(sampling) - {"method", "samples", "seed"}
        if unknown:
            _fail(path, f"sampling.{sorted(unknown)[0]}", "unknown key (known: method, samples, "
                                                          "seed)")
        raw = _sample(path, sampling, dists, dist_names)
        samples = []
        for row in raw:
            conv = {}
            for name in dist_names:
                var = variables[name]
                x = _to_fmu_units(path, f"vary.{name}", var, units[name] if units[name] != var.unit
                                  else None, [row[name]])[0]
                conv[name] = _check_value(path, f"vary.{name} (sample {x:g})", var, x)
            samples.append(conv)

    settings = {"stop_time": stop_time, "output_interval": h, "tolerance": tol,
                "wind": source, "metrics": repr(ms),
                # the models themselves: a changed FMU gives new runs (fmu-pack is deterministic,
                # so rebuilding an unchanged model keeps the ids)
                "fmu": runner.digest(fmu_path.read_bytes()),
                "wind_fmu": wind_path and runner.digest(wind_path.read_bytes()),
                # and the code that makes a row from them: results of an older simulation loop
                # or metric definition are not taken for this one's
                "code": CODE_DIGEST}
    runs = []
    grid_names = list(grids)
    for combo in itertools.product(*(grids[n] for n in grid_names)):
        for sample in samples:
            params = {**fixed, **dict(zip(grid_names, combo)), **sample}
            # a data file counts by its content, not by where it lies
            identity = {k: "sha256:" + data_files[v] if variables[k].is_data_file
                        and v in data_files else v for k, v in params.items()}
            runs.append(Run(index=len(runs), run_id=run_id(identity, settings), params=params))
    ids = {r.run_id for r in runs}
    if len(ids) != len(runs):
        _fail(path, "vary", "two runs have identical parameters (repeated values?)")

    name = doc.get("name", path.stem)
    res = pathlib.Path(results).resolve() if results else _resolve(
        base, doc.get("results", f"results/{name}"))
    plot = doc.get("plot", {})
    return Study(path=path, name=name, fmu=fmu_path, wind_fmu=wind_path, results=res,
                 stop_time=stop_time, output_interval=h, tolerance=tol, batch_size=batch,
                 metrics=ms, variables=variables, fixed=fixed, varied=list(vary), units=units,
                 runs=runs, plot=plot, data_files=data_files,
                 outputs={v: section_vars[v] for v in ms.variables()})
