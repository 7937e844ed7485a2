"""One run of the section FMU (optionally driven by the WindSource FMU), in whatever process.

Each process extracts an FMU once (keyed by the SHA-256 of its bytes) and each thread keeps one
instantiated ``fmpy.fmi2.FMU2Slave`` per FMU, which it resets (``fmi2Reset``) between runs. The
data files a run names (coefficient tables, wind records) are copied once per process, also keyed
by their SHA-256, and the FMU reads the copy: a run uses exactly the bytes its id was made from,
on any worker. A run is a pure function of its parameters: the same values give bit-identical
samples and metrics in a fresh instance, a reset one, serially or on any Dask worker.
"""
from __future__ import annotations

import atexit
import ctypes
import dataclasses
import hashlib
import math
import pathlib
import shutil
import tempfile
import threading
import time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2Real,
                       fmi2True, fmi2ValueReference)

from . import metrics as M

WIND_DRIVEN = ("U", "psi")   # WindSource outputs -> the section inputs of the same names

_extracted: dict[str, str] = {}       # FMU digest -> unzip directory (per process)
_copied: dict[str, str] = {}          # data file digest -> its copy (per process)
_extract_lock = threading.Lock()
_local = threading.local()            # per thread: digest -> _Instance
instantiations = 0                    # fmi2Instantiate calls in this process (tests, diagnostics)


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@dataclasses.dataclass(frozen=True)
class FileRef:
    """An FMU or a data file as the workers see it: its digest and the client's path to fall back
    on when no plugin has delivered its bytes to this process (serial runs, a shared file
    system)."""
    digest: str
    path: str


@dataclasses.dataclass(frozen=True)
class RunConfig:
    """Everything a worker needs besides the run's parameters (small, picklable)."""
    section: FileRef
    wind: FileRef | None
    stop_time: float
    output_interval: float
    tolerance: float | None
    metrics: M.MetricSettings
    # per parameter: (study name, fmu "section"/"wind", value reference, type, Enumeration items
    # as (name, value) pairs)
    columns: tuple
    files: tuple = ()   # FileRef of every data file a run may name (by its client path)


def install(data: bytes, root: str | None = None) -> str:
    """Extract FMU bytes once in this process, under ``root`` (default: the temporary
    directory); returns its digest."""
    d = digest(data)
    with _extract_lock:
        if d not in _extracted:
            tmp = tempfile.mkdtemp(prefix="gallop-fmu-", dir=root)
            path = f"{tmp}/model.fmu"
            with open(path, "wb") as f:
                f.write(data)
            _extracted[d] = str(extract(path, unzipdir=f"{tmp}/unzipped"))
    return d


def install_file(data: bytes, name: str, root: str | None = None) -> str:
    """Copy a data file's bytes once in this process, under ``root`` and its own file name (which
    the FMU's messages then show); returns its digest."""
    d = digest(data)
    with _extract_lock:
        if d not in _copied:
            path = pathlib.Path(tempfile.mkdtemp(prefix="gallop-data-", dir=root)) / name
            path.write_bytes(data)
            _copied[d] = str(path)
    return d


def uninstall_all():
    with _extract_lock:
        for d in list(_extracted):
            shutil.rmtree(_extracted.pop(d).rsplit("/", 1)[0], ignore_errors=True)
        for d in list(_copied):
            shutil.rmtree(pathlib.Path(_copied.pop(d)).parent, ignore_errors=True)


atexit.register(uninstall_all)


def read_unchanged(ref: FileRef) -> bytes:
    """The bytes of ``ref.path``; RuntimeError if they are no longer those of ``ref.digest``."""
    with open(ref.path, "rb") as f:
        data = f.read()
    if digest(data) != ref.digest:
        raise RuntimeError(f"{ref.path} changed since the study was expanded")
    return data


def _unzipdir(ref: FileRef) -> str:
    if ref.digest not in _extracted:
        install(read_unchanged(ref))
    return _extracted[ref.digest]


def _local_file(ref: FileRef) -> str:
    if ref.digest not in _copied:
        install_file(read_unchanged(ref), pathlib.PurePath(ref.path).name)
    return _copied[ref.digest]


class _Instance:
    """An instantiated co-simulation slave that collects its log messages."""

    def __init__(self, ref: FileRef):
        global instantiations
        instantiations += 1
        unzip = _unzipdir(ref)
        md = read_model_description(unzip)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.messages: list[str] = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName="gallop-study")
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=False)
        self._pydll = ctypes.PyDLL(self.slave.dll._name)
        self._fast = {}
        self.fresh = True

    def fast(self, name):
        """The FMI function ``name`` called without releasing the GIL (ctypes.PyDLL on the same,
        already loaded library). fmpy's wrappers go through ctypes.CDLL, which releases and
        re-takes the GIL on every call: inside a Dask worker, whose event-loop thread competes
        for it, a run of thousands of doStep/getReal calls then takes up to twice as long."""
        if name not in self._fast:
            f = getattr(self._pydll, name)
            f.argtypes = self.slave._functions[name].argtypes
            f.restype = ctypes.c_int
            self._fast[name] = f
        return self._fast[name]

    def _log(self, env, name, status, category, message):
        self.messages.append(message.decode(errors="replace"))

    def prepare(self):
        """A clean instance for the next run: reset unless just instantiated."""
        self.messages.clear()
        if not self.fresh:
            self.slave.reset()
        self.fresh = False


def _instance(ref: FileRef) -> _Instance:
    cache = getattr(_local, "instances", None)
    if cache is None:
        cache = _local.instances = {}
    if ref.digest not in cache:
        cache[ref.digest] = _Instance(ref)
    return cache[ref.digest]


def _drop(ref: FileRef):
    """Forget an instance that failed to reset (a new one is instantiated for the next run)."""
    inst = _local.instances.pop(ref.digest, None)
    if inst is not None:
        try:
            inst.slave.freeInstance()
        except Exception:  # noqa: BLE001 - the instance is discarded either way
            pass


def _set(inst: _Instance, vr, kind: str, value):
    """Sets one value reference, or every one of a tuple (a name pattern's matches)."""
    s = inst.slave
    vrs = list(vr) if isinstance(vr, tuple) else [vr]
    {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean,
     "String": s.setString}[kind](vrs, [value] * len(vrs))


def _fmu_value(cfg: RunConfig, kind: str, items: tuple, value):
    """A run's parameter value as the FMU takes it: an Enumeration item's number, this process's
    copy of a data file."""
    if kind == "Enumeration":
        return "Integer", dict(items)[value]
    if kind == "String":
        for ref in cfg.files:
            if ref.path == value:
                return kind, _local_file(ref)
    return kind, value


def _simulate(cfg: RunConfig, params: dict):
    """Time and output arrays of one run; raises FMICallException (with the slave's messages
    collected) on fmi2Error / fmi2Discard."""
    sec = _instance(cfg.section)
    sec.prepare()
    wind = None
    if cfg.wind is not None:
        wind = _instance(cfg.wind)
        wind.prepare()
    n = int(round(cfg.stop_time / cfg.output_interval))
    h = cfg.output_interval
    for inst in (sec, wind):
        if inst is not None:
            inst.slave.setupExperiment(tolerance=cfg.tolerance, startTime=0.0,
                                       stopTime=cfg.stop_time)
    for name, which, vr, kind, items in cfg.columns:
        _set(wind if which == "wind" else sec, vr, *_fmu_value(cfg, kind, items, params[name]))
    for inst in (sec, wind):
        if inst is not None:
            inst.slave.enterInitializationMode()
    if wind is not None:
        wind.slave.exitInitializationMode()
        # the section starts with the wind source's values at t = 0
        sec.slave.setReal([sec.vr[v] for v in WIND_DRIVEN],
                          wind.slave.getReal([wind.vr[v] for v in WIND_DRIVEN]))
    sec.slave.exitInitializationMode()

    names = cfg.metrics.variables()
    nv = len(names)
    vrs = (fmi2ValueReference * nv)(*[sec.vr[v] for v in names])
    buf = (fmi2Real * nv)()
    view = np.ctypeslib.as_array(buf)
    out = np.empty((n + 1, nv))
    get, step, sset = sec.fast("fmi2GetReal"), sec.fast("fmi2DoStep"), sec.fast("fmi2SetReal")
    comp = sec.slave.component
    if wind is not None:
        wvr = (fmi2ValueReference * 2)(*[wind.vr[v] for v in WIND_DRIVEN])
        svr = (fmi2ValueReference * 2)(*[sec.vr[v] for v in WIND_DRIVEN])
        wbuf = (fmi2Real * 2)()
        wget, wstep, wcomp = wind.fast("fmi2GetReal"), wind.fast("fmi2DoStep"), wind.slave.component
    t = np.arange(n + 1) * h
    for k in range(n + 1):
        if get(comp, vrs, nv, buf) > 1:
            raise FMICallException("fmi2GetReal", 3)
        out[k] = view
        if k == n:
            break
        tk = float(t[k])
        if wind is not None:
            if wget(wcomp, wvr, 2, wbuf) > 1 or sset(comp, svr, 2, wbuf) > 1 \
                    or wstep(wcomp, tk, h, fmi2True) > 1:
                raise FMICallException("wind source", 3)
        status = step(comp, tk, h, fmi2True)
        if status > 1:
            raise FMICallException("fmi2DoStep", status)
    return t, {v: out[:, j] for j, v in enumerate(names)}


def run_one(cfg: RunConfig, params: dict) -> dict:
    """Status, message, end time and metrics of one run (never raises for an FMU failure)."""
    row = {"status": "ok", "message": "", "t_end": cfg.stop_time}
    try:
        t, signals = _simulate(cfg, params)
    except FMICallException as e:
        inst = _local.instances.get(cfg.section.digest)
        msgs = list(inst.messages) if inst else []
        if cfg.wind is not None and cfg.wind.digest in _local.instances:
            msgs += _local.instances[cfg.wind.digest].messages
        row["status"] = {2: "discard"}.get(e.status, "error")
        row["message"] = "; ".join(msgs) or str(e)
        row["t_end"] = math.nan
        if inst is not None and e.status == 2:
            lst = ctypes.c_double()
            try:
                inst.slave.fmi2GetRealStatus(inst.slave.component, 2, ctypes.byref(lst))
                row["t_end"] = lst.value  # fmi2LastSuccessfulTime
            except FMICallException:
                pass
        for ref in (cfg.section, cfg.wind):
            if ref is not None and ref.digest in _local.instances:
                try:
                    _local.instances[ref.digest].slave.reset()
                    _local.instances[ref.digest].fresh = True
                except FMICallException:
                    _drop(ref)
        row.update({c: math.nan for c in cfg.metrics.columns()})
        row["galloping"] = False
        return row
    if not all(np.all(np.isfinite(v)) for v in signals.values()):
        row["status"] = "error"
        row["message"] = "non-finite output"
    row.update(M.extract(t, signals, cfg.metrics))
    return row


def run_batch(cfg: RunConfig, batch: list) -> list:
    """Rows of a batch of runs [(index, run_id, params)], in order."""
    rows = []
    for index, rid, params in batch:
        rows.append({"run_id": rid, "index": index, **params, **run_one(cfg, params)})
    return rows


def bare_run_seconds(cfg: RunConfig, params: dict, repeat: int = 5) -> tuple[float, float]:
    """Minimum and median wall time of one run in this process, instance already warm (for the
    benchmark; the minimum is the least disturbed by other load on the machine)."""
    run_one(cfg, params)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        run_one(cfg, params)
        times.append(time.perf_counter() - t0)
    return float(np.min(times)), float(np.median(times))
