"""gallop-study on the packaged FMUs: validation before anything runs, expansion, failing runs,
and bit-identical rows serially, on a 2-worker LocalCluster, resumed, and with a killed worker."""
import math
import os
import pathlib
import shutil
import signal
import time
import zipfile

import pyarrow.parquet as pq
import pytest
from conftest import ROOT, write_table

from gallop_study import cli, execute, runner, store
from gallop_study.study import DATA_FILES, StudyError, load

TIMEOUT = 120  # s: bound on every Dask study (each takes a few seconds)


def write_study(tmp_path, fmu, body, name="tiny"):
    path = tmp_path / f"{name}.toml"
    path.write_text(f'name = "{name}"\nfmu = "{fmu}"\nresults = "{tmp_path / "res" / name}"\n'
                    + body)
    return path


# 12 runs of 6 s, the 6 with m = 0 failing (fmi2SetReal rejects it: recorded, not fatal)
TINY = """
stop_time = 6.0
output_interval = 0.01
batch_size = 2
[fixed]
y0 = 0.01
[vary]
U = { values = [8.0, 15.0] }
psi = { grid = [30.0, 50.0, 3], unit = "deg" }
m = { values = [1.8, 0.0] }
[metrics]
extract = ["amplitude(y)", "amplitude(theta)", "peak(R_y)", "rms(R_y)"]
window = 1.0
"""


def exact(table):
    """Rows with every float as its hex form: equal lists mean bit-identical values (NaN too)."""
    return [{k: (v.hex() if isinstance(v, float) else v) for k, v in r.items()}
            for r in table.to_pylist()]


@pytest.fixture(scope="module")
def cluster():
    from distributed import Client, LocalCluster

    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    client = Client(c)
    yield client
    client.close()
    c.close()


@pytest.fixture(scope="module")
def reference(fmu_path, tmp_path_factory):
    """The tiny study run serially: the rows every other schedule must reproduce."""
    tmp = tmp_path_factory.mktemp("reference")
    s = load(write_study(tmp, fmu_path, TINY))
    summary = execute.execute(s, serial=True, progress=False)
    assert (summary.total, summary.ran, summary.failed) == (12, 12, 6)
    return exact(store.read(s.results))


def test_study_expands_grid_units_and_fixed_values(fmu_path, tmp_path):
    s = load(write_study(tmp_path, fmu_path, TINY))
    assert len(s.runs) == 12
    assert [r.index for r in s.runs] == list(range(12))
    psis = sorted({r.params["psi"] for r in s.runs})
    assert psis == pytest.approx([math.radians(a) for a in (30, 40, 50)], rel=1e-15)
    assert all(r.params["y0"] == 0.01 for r in s.runs)
    # run ids are stable across loads and change with anything that changes the result
    again = load(write_study(tmp_path, fmu_path, TINY))
    assert [r.run_id for r in again.runs] == [r.run_id for r in s.runs]
    longer = load(write_study(tmp_path, fmu_path, TINY.replace("stop_time = 6.0",
                                                               "stop_time = 8.0")))
    assert not {r.run_id for r in longer.runs} & {r.run_id for r in s.runs}
    # ... and with the model: a copy of the FMU keeps the ids, an FMU with other bytes does not
    copy = tmp_path / "copy.fmu"
    shutil.copy(fmu_path, copy)
    same = load(write_study(tmp_path, copy, TINY))
    assert [r.run_id for r in same.runs] == [r.run_id for r in s.runs]
    with zipfile.ZipFile(copy, "a") as z:
        z.writestr("documentation/note.txt", "changed")
    other = load(write_study(tmp_path, copy, TINY))
    assert not {r.run_id for r in other.runs} & {r.run_id for r in s.runs}


def test_batches_keep_the_run_order_and_default_to_about_eight_tasks_per_worker(fmu_path,
                                                                                tmp_path):
    s = load(write_study(tmp_path, fmu_path, TINY))
    work = execute.batches(s.runs, 5)
    assert [len(b) for b in work] == [5, 5, 2]
    assert [index for b in work for index, _, _ in b] == list(range(12))
    assert execute.auto_batch_size(336, 2) == 21
    assert execute.auto_batch_size(5, 2) == 1
    assert execute.auto_batch_size(100_000, 4) == 64


def test_latin_hypercube_is_drawn_once_from_the_seed(fmu_path, tmp_path):
    body = """
stop_time = 2.0
[vary]
U = { distribution = "uniform", low = 5.0, high = 25.0 }
zeta_y = { distribution = "lognormal", median = 0.005, sigma = 0.5 }
[sampling]
method = "lhs"
samples = 20
seed = 7
"""
    a = load(write_study(tmp_path, fmu_path, body))
    b = load(write_study(tmp_path, fmu_path, body))
    c = load(write_study(tmp_path, fmu_path, body.replace("seed = 7", "seed = 8")))
    us = [r.params["U"] for r in a.runs]
    assert us == [r.params["U"] for r in b.runs]
    assert us != [r.params["U"] for r in c.runs]
    # Latin hypercube: exactly one sample in each of the 20 equal strata of [5, 25]
    assert sorted(int((u - 5.0) // 1.0) for u in us) == list(range(20))
    assert all(z > 0 for z in (r.params["zeta_y"] for r in a.runs))


def test_the_study_file_of_the_docs_is_valid(fmu_path, wind_fmu, tmp_path):
    doc = (pathlib.Path(__file__).resolve().parents[2] / "docs" / "studies.md").read_text()
    block = doc.split("```toml\n", 1)[1].split("```", 1)[0]
    block = block.replace("../../out/IcedSection.fmu", fmu_path) \
        .replace("../../out/WindSource.fmu", wind_fmu)
    path = tmp_path / "doc.toml"
    path.write_text(block)
    s = load(path)
    assert len(s.runs) == 11 * 3 * 64
    assert s.fixed["wind.psi_mean"] == pytest.approx(math.radians(42), rel=1e-15)
    assert s.wind_fmu is not None and s.batch_size == 8
    assert {r.params["zeta_y"] for r in s.runs} == {0.002, 0.005, 0.01}


@pytest.mark.parametrize("body, message", [
    ("[vary]\nUu = { values = [1.0] }\n", "vary.Uu: no variable 'Uu' in the section FMU "
                                          "(did you mean 'U'?)"),
    ("[vary]\nU = { grid = [-5.0, 10.0, 4] }\n", "vary.U: value -5 is below the minimum 0 of U"),
    ("[fixed]\nmax_steps = 0\n", "fixed.max_steps: value 0 is below the minimum 1 of max_steps"),
    ("[fixed]\ny = 0.1\n", "fixed.y: y is an output of the section FMU"),
    ("[fixed]\nlock_y = 1\n", "fixed.lock_y: 1 is not a Boolean value for lock_y"),
    ("[fixed]\npsi = { value = 30, unit = \"grad\" }\n", "unit 'grad' is not one of rad, deg"),
    ("[fixed]\n\"wind.U_mean\" = 10.0\n", "names a wind-source parameter but [wind] source"),
    ("[metrics]\nextract = [\"amplitude(m)\"]\n", "metrics: 'm' is not a Real output"),
    ("stop_time = 1.0\noutput_interval = 0.3\n", "output_interval: 0.3 s does not divide"),
    ("[vary]\nU = { distribution = \"uniform\", low = 1.0, high = 2.0 }\n",
     "sampling.samples: None must be an integer"),
    ("speed = 3\n", "speed: unknown key"),
    ("[wind]\nsource = \"constant\"\nstop_time = 3.0\n", "wind.stop_time: unknown key"),
    ("[fixed]\nzeta_y = -0.005\n", "fixed.zeta_y: value -0.005 is below the minimum 0 of zeta_y"),
    # bounds apply in the FMU's unit: 400 deg is beyond psi's 2 pi
    ("[fixed]\npsi = { value = 400, unit = \"deg\" }\n",
     "fixed.psi: value 6.98132 is above the maximum 6.28319 of psi"),
    ("[vary]\npsi = { values = [0, 400], unit = \"deg\" }\n",
     "vary.psi: value 6.98132 is above the maximum 6.28319 of psi"),
    ("[vary]\nload_formulation = { values = [0, 2] }\n",
     "vary.load_formulation: value 2 is above the maximum 1 of load_formulation"),
    ("[fixed]\ncoefficient_table = \"tables/none.csv\"\n",
     "none.csv not found (a relative path is taken from the study file's folder"),
])
def test_bad_study_file_is_one_clear_error_before_anything_runs(fmu_path, tmp_path, capsys,
                                                                 body, message):
    path = write_study(tmp_path, fmu_path, body)
    assert cli.main(["run", str(path), "--serial", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"gallop-study: error: {path.name}: ")
    assert message in err
    assert len(err.splitlines()) == 1
    assert not (tmp_path / "res").exists()


def test_missing_fmu_is_reported_before_anything_runs(tmp_path, capsys):
    path = write_study(tmp_path, tmp_path / "nowhere.fmu", "[vary]\nU = { values = [1.0] }\n")
    assert cli.main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"fmu: {tmp_path / 'nowhere.fmu'} not found" in err


def test_failing_runs_are_recorded_with_the_fmu_message(fmu_path, tmp_path):
    body = """
stop_time = 2.0
[vary]
m = { values = [0.0, 1.8] }
max_steps = { values = [1, 100000] }
"""
    s = load(write_study(tmp_path, fmu_path, body))
    execute.execute(s, serial=True, progress=False)
    rows = {(r["m"], r["max_steps"]): r for r in store.read(s.results).to_pylist()}
    bad = rows[(0.0, 100000)]
    assert bad["status"] == "error"
    assert "m = 0 is invalid" in bad["message"]
    assert math.isnan(bad["amplitude_y"]) and bad["galloping"] is False
    discard = rows[(1.8, 1)]
    assert discard["status"] == "discard"
    assert "more than 1 internal steps" in discard["message"]
    assert discard["t_end"] == 0.0     # fmi2LastSuccessfulTime: the first step failed
    ok = rows[(1.8, 100000)]
    assert ok["status"] == "ok" and ok["message"] == "" and ok["t_end"] == 2.0
    # the run after the failures, on the reset instance, equals a fresh process's run
    fresh = runner.run_one(execute.config(s), s.runs[3].params)
    assert fresh["amplitude_y"].hex() == ok["amplitude_y"].hex()


def test_a_changed_study_reruns_into_the_same_directory_and_reads_only_its_own_rows(fmu_path,
                                                                                    tmp_path):
    old = load(write_study(tmp_path, fmu_path, TINY.replace(
        'extract = ["amplitude(y)", "amplitude(theta)", "peak(R_y)", "rms(R_y)"]',
        'extract = ["amplitude(y)"]')))
    execute.execute(old, serial=True, progress=False)
    new = load(write_study(tmp_path, fmu_path, TINY))
    assert execute.execute(new, serial=True, progress=False).skipped == 0  # other metrics: new ids
    table = store.read(new.results, {r.run_id for r in new.runs})
    assert table.column("run_id").to_pylist() == [r.run_id for r in new.runs]
    assert "peak_R_y" in table.column_names
    assert len(store.read(new.results)) == 24   # without ids: both versions, old ones null-padded


def test_two_workers_reproduce_the_serial_rows_bit_for_bit(fmu_path, tmp_path, cluster,
                                                           reference):
    s = load(write_study(tmp_path, fmu_path, TINY))
    summary = execute.execute(s, client=cluster, progress=False, timeout=TIMEOUT)
    assert (summary.ran, summary.failed) == (12, 6)
    assert exact(store.read(s.results)) == reference
    # every worker extracted the FMU exactly once (the plugin), whatever number of runs it did,
    # and instantiated it at most once (one thread per worker; reset between runs, also after
    # the fmi2Error of the m = 0 runs)
    assert set(cluster.run(lambda: len(runner._extracted)).values()) == {1}
    made = cluster.run(lambda: runner.instantiations)
    assert set(made.values()) <= {0, 1} and sum(made.values()) >= 1


def test_a_resumed_study_skips_what_is_done_and_gives_the_same_rows(fmu_path, tmp_path, cluster,
                                                                    reference):
    s = load(write_study(tmp_path, fmu_path, TINY))

    def interrupt(st, n):
        if n >= 6:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        execute.execute(s, serial=True, progress=False, on_batch=interrupt)
    assert len(store.read(s.results)) == 6
    summary = execute.execute(s, client=cluster, progress=False, timeout=TIMEOUT)
    assert (summary.skipped, summary.ran) == (6, 6)
    assert exact(store.read(s.results)) == reference
    # nothing left to do: a third run runs nothing
    assert execute.execute(s, serial=True, progress=False).ran == 0


def test_a_killed_worker_does_not_lose_or_duplicate_runs(fmu_path, tmp_path):
    from distributed import Client, LocalCluster

    # 12 runs of ~0.2 s each, one per task, so that the killed worker is busy with one
    body = TINY.replace("output_interval = 0.01", "output_interval = 0.0005") \
        .replace("batch_size = 2", "batch_size = 1")
    s = load(write_study(tmp_path, fmu_path, body))
    killed = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as c, Client(c) as client:
        pids = client.run(os.getpid)

        def kill_one(st, n):
            if killed:
                return
            busy = [w for w, keys in client.processing().items() if keys] or list(pids)
            victim = pids[busy[0]]
            os.kill(victim, signal.SIGKILL)
            killed.append((victim, n))

        summary = execute.execute(s, client=client, progress=False, on_batch=kill_one,
                                  timeout=TIMEOUT)
        # the nanny replaced the worker: two workers again, none of them the killed process
        deadline = time.monotonic() + 30
        while len(client.scheduler_info()["workers"]) < 2 and time.monotonic() < deadline:
            time.sleep(0.2)
        assert killed and killed[0][0] not in client.run(os.getpid).values()
    assert killed[0][1] < 12                                  # killed mid-study
    assert summary.ran == 12
    ids = [i for f in sorted((s.results / "runs").glob("part-*.parquet"))
           for i in pq.read_table(f, columns=["run_id"]).column(0).to_pylist()]
    assert sorted(ids) == sorted(r.run_id for r in s.runs)   # every run, once
    serial_dir = tmp_path / "serial"
    ref = load(write_study(tmp_path, fmu_path, body), results=serial_dir)
    execute.execute(ref, serial=True, progress=False)
    assert exact(store.read(s.results)) == exact(store.read(serial_dir))


def test_wind_source_fmu_in_constant_mode_equals_constant_inputs(fmu_path, wind_fmu, tmp_path):
    common = "stop_time = 5.0\n"
    wind_table = f'[wind]\nsource = "fmu"\nfmu = "{wind_fmu}"\n'
    const = load(write_study(tmp_path, fmu_path, common + "[fixed]\ny0 = 0.01\nU = 15.0\n"
                             "psi = 0.7\n", "const"))
    wind = load(write_study(tmp_path, fmu_path, common + wind_table + '[fixed]\ny0 = 0.01\n'
                            '"wind.U_mean" = 15.0\n"wind.psi_mean" = 0.7\n'
                            '"wind.mode" = 0\n', "wind"))
    a = runner.run_one(execute.config(const), const.runs[0].params)
    b = runner.run_one(execute.config(wind), wind.runs[0].params)
    assert a["status"] == b["status"] == "ok"
    assert a["amplitude_y"] > 0
    assert {k: repr(v) for k, v in a.items()} == {k: repr(v) for k, v in b.items()}
    with pytest.raises(StudyError, match="U is driven by the wind-source FMU"):
        load(write_study(tmp_path, fmu_path, wind_table + "[fixed]\nU = 3.0\n", "both"))


def test_cli_runs_on_the_configured_scheduler_and_writes_results_and_figures(
        fmu_path, tmp_path, cluster, reference, capsys, monkeypatch):
    import dask
    import distributed

    def no_local_cluster(*a, **k):
        raise AssertionError("a LocalCluster was started although a scheduler is configured")

    monkeypatch.setattr(distributed, "LocalCluster", no_local_cluster)
    path = write_study(tmp_path, fmu_path, TINY)
    monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", cluster.scheduler.address)
    dask.config.refresh()          # Dask reads DASK_* variables into its configuration
    try:
        assert dask.config.get("scheduler-address") == cluster.scheduler.address
        assert cli.main(["run", str(path), "--no-progress"]) == 0
    finally:
        monkeypatch.delenv("DASK_SCHEDULER_ADDRESS")
        dask.config.refresh()
    out = capsys.readouterr().out
    gallop = sum(r["galloping"] for r in reference)
    assert gallop > 0
    assert f"tiny: 12 runs (0 already done, 12 run now, 6 failed); {gallop} gallop" in out
    res = tmp_path / "res" / "tiny"
    assert (res / "amplitude_y.png").stat().st_size > 10_000
    assert (res / "amplitude_histogram.png").stat().st_size > 10_000
    assert cli.main(["run", str(path), "--serial", "--no-progress", "--no-plot"]) == 0
    assert "12 already done, 0 run now" in capsys.readouterr().out
    assert cli.main(["plot", str(path), "--metric", "peak_R_x"]) == 2
    assert capsys.readouterr().err == "gallop-study: error: --metric: no column 'peak_R_x' in " \
                                      "the results\n"


def test_a_study_that_cannot_run_stops_with_one_line_and_keeps_what_is_saved(
        fmu_path, tmp_path, capsys, monkeypatch):
    path = write_study(tmp_path, fmu_path, TINY)
    calls = []
    real = execute.batch_table

    def fail_third(cfg, batch, arrow_schema):
        calls.append(1)
        if len(calls) == 3:
            raise RuntimeError("instantiation failed")
        return real(cfg, batch, arrow_schema)

    monkeypatch.setattr(execute, "batch_table", fail_third)
    assert cli.main(["run", str(path), "--serial", "--no-progress"]) == 1
    err = capsys.readouterr().err
    assert err == (f"gallop-study: stopped: RuntimeError: instantiation failed: 4 of 12 runs "
                   f"saved in {tmp_path / 'res' / 'tiny'}; run again to resume\n")


# Two short runs in constant wind at 40 deg (in the illustrative table's unstable range) with the
# coefficient table named relative to the study file.
WITH_TABLE = """
stop_time = 4.0
[fixed]
y0 = 0.01
psi = { value = 40, unit = "deg" }
coefficient_table = "tables/ice.csv"
[vary]
U = { values = [10.0, 14.0] }
"""


def bundled_table(fmu_path, folder):
    """The FMU's own illustrative table, copied to folder/ice.csv."""
    folder.mkdir(exist_ok=True)
    with zipfile.ZipFile(fmu_path) as z:
        (folder / "ice.csv").write_bytes(z.read("resources/iced_conductor_illustrative.csv"))
    return folder / "ice.csv"


def test_data_files_are_relative_to_the_study_file_and_a_changed_one_is_run_again(
        fmu_path, tmp_path, monkeypatch, capsys):
    import pandas as pd

    table = bundled_table(fmu_path, tmp_path / "tables")
    path = write_study(tmp_path, fmu_path, WITH_TABLE)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)   # relative to the study file, not to the working directory
    assert cli.main(["run", str(path), "--serial", "--no-progress", "--no-plot"]) == 0
    assert "(0 already done, 2 run now, 0 failed)" in capsys.readouterr().out
    s = load(path)
    rows = store.read(s.results).to_pylist()
    assert [r["status"] for r in rows] == ["ok", "ok"]
    assert {r["coefficient_table"] for r in rows} == {str(table)}
    # the copy of the bundled table gives the bundled table's results, bit for bit
    bundled = load(write_study(tmp_path, fmu_path, WITH_TABLE.replace(
        'coefficient_table = "tables/ice.csv"', 'coefficient_table = ""'), "bundled"))
    execute.execute(bundled, serial=True, progress=False)
    assert [r["amplitude_y"].hex() for r in rows] == \
        [r["amplitude_y"].hex() for r in store.read(bundled.results).to_pylist()]
    # the results read with pandas (pinned in requirements-study.txt)
    frame = pd.read_parquet(s.results / "runs")
    assert sorted(frame["run_id"]) == sorted(r.run_id for r in s.runs)
    assert frame["amplitude_y"].gt(0).all()

    # the same table again: nothing to do; a changed table (here: no lift at all): both runs again
    assert cli.main(["run", str(path), "--serial", "--no-progress", "--no-plot"]) == 0
    assert "(2 already done, 0 run now, 0 failed)" in capsys.readouterr().out
    write_table(table, cd=lambda a: 1.2, cl=lambda a: 0.0)
    assert cli.main(["run", str(path), "--serial", "--no-progress", "--no-plot"]) == 0
    assert "(0 already done, 2 run now, 0 failed)" in capsys.readouterr().out
    changed = store.read(s.results, {r.run_id for r in load(path).runs}).to_pylist()
    assert all(a["amplitude_y"] != b["amplitude_y"] for a, b in zip(changed, rows))


def test_a_data_file_in_the_fmus_resources_is_named_as_it_is(fmu_path, tmp_path):
    s = load(write_study(tmp_path, fmu_path, WITH_TABLE.replace(
        'coefficient_table = "tables/ice.csv"', 'geometry_file = "crescent_illustrative.toml"')))
    assert s.fixed["geometry_file"] == "crescent_illustrative.toml" and not s.data_files
    row = runner.run_one(execute.config(s), s.runs[0].params)
    assert row["status"] == "ok", row["message"]


def test_a_wind_record_is_a_data_file_of_the_wind_source(fmu_path, wind_fmu, tmp_path, capsys):
    # a record of a steady 15 m/s at 40 deg: the same run as the constant mode at those values
    (tmp_path / "records").mkdir()
    (tmp_path / "records" / "steady.csv").write_text("time,U,psi_deg\n0,15,40\n600,15,40\n")
    wind = f'stop_time = 5.0\n[wind]\nsource = "fmu"\nfmu = "{wind_fmu}"\n[fixed]\ny0 = 0.01\n'
    path = write_study(tmp_path, fmu_path, wind + '"wind.mode" = 3\n'
                       '"wind.wind_file" = "records/steady.csv"\n')
    assert cli.main(["check", str(path)]) == 0
    assert f"  data file {tmp_path / 'records' / 'steady.csv'} (SHA-256 " in \
        capsys.readouterr().out
    table = load(path)
    steady = load(write_study(tmp_path, fmu_path, wind + '"wind.mode" = 0\n'
                              '"wind.U_mean" = 15.0\n"wind.psi_mean" = { value = 40, '
                              'unit = "deg" }\n', "steady"))
    a = runner.run_one(execute.config(table), table.runs[0].params)
    b = runner.run_one(execute.config(steady), steady.runs[0].params)
    assert a["status"] == "ok" and a["amplitude_y"] > 0
    assert a["amplitude_y"] == pytest.approx(b["amplitude_y"], rel=1e-9)


def test_every_string_parameter_that_names_a_file_is_a_data_file():
    from fmpy import read_model_description

    fmus = [f for f in sorted((ROOT / "out").glob("*.fmu")) if not f.stem.endswith("-fmi3")]
    assert fmus
    # by their own names: a composed model's `span1.coefficient_table` is CableSpan's
    named = {v.name.rsplit(".", 1)[-1] for f in fmus
             for v in read_model_description(str(f)).modelVariables
             if v.type == "String" and v.causality == "parameter" and "path" in v.description}
    assert named == set(DATA_FILES)


def test_retry_failed_runs_again_the_runs_that_failed(fmu_path, tmp_path, monkeypatch, capsys):
    bundled_table(fmu_path, tmp_path / "tables")
    path = write_study(tmp_path, fmu_path, WITH_TABLE)
    run = ["run", str(path), "--serial", "--no-progress"]
    # the first time, the file is missing where the runs look for it (as on a worker without it)
    real = runner._local_file
    monkeypatch.setattr(runner, "_local_file", lambda ref: str(tmp_path / "lost" / "ice.csv"))
    assert cli.main(run) == 1      # every run failed: no figures, no crash
    out, err = capsys.readouterr()
    assert "(0 already done, 2 run now, 2 failed)" in out
    assert "2 failed runs, 1 distinct message:\n  2 x error: fmi2ExitInitializationMode: " \
           f"coefficient_table: cannot read '{tmp_path / 'lost' / 'ice.csv'}'" in out
    assert "(first: run 0, U = 10 m/s)" in out
    assert err == "gallop-study: none of the 2 runs succeeded (no figures)\n"
    assert cli.main(["plot", str(path)]) == 2
    assert capsys.readouterr().err == \
        f"gallop-study: error: no run of {path.name} has succeeded: nothing to plot\n"

    monkeypatch.setattr(runner, "_local_file", real)
    assert cli.main(run) == 1      # a plain resume keeps the failures, and says so
    assert "(2 already done, 0 run now, 0 failed; 2 failed in an earlier run: --retry-failed " \
           "runs them again)" in capsys.readouterr().out
    assert cli.main(run + ["--retry-failed"]) == 0
    out = capsys.readouterr().out
    assert "(0 already done, 2 run now (2 of them retried), 0 failed)" in out
    assert "failed runs" not in out
    s = load(path)
    ids = [i for f in sorted((s.results / "runs").glob("part-*.parquet"))
           for i in pq.read_table(f, columns=["run_id"]).column(0).to_pylist()]
    assert sorted(ids) == sorted(r.run_id for r in s.runs)   # each run once, the failures gone
    assert {r["status"] for r in store.read(s.results).to_pylist()} == {"ok"}
    assert (s.results / "amplitude_y.png").is_file()


def test_a_study_whose_runs_all_fail_ends_with_their_messages_not_a_crash(fmu_path, tmp_path,
                                                                         capsys):
    path = write_study(tmp_path, fmu_path, TINY.replace("m = { values = [1.8, 0.0] }",
                                                        "m = { values = [0.0] }"))
    assert cli.main(["run", str(path), "--serial", "--no-progress"]) == 1
    out, err = capsys.readouterr()
    assert "tiny: 6 runs (0 already done, 6 run now, 6 failed); 0 gallop" in out
    assert "6 failed runs, 1 distinct message:\n  6 x error: fmi2SetReal: m = 0 is invalid: " \
           "must be finite and > 0 (first: run 0, U = 8 m/s, psi = 30 deg, m = 0 kg/m)" in out
    assert err == "gallop-study: none of the 6 runs succeeded (no figures)\n"
    assert not list((tmp_path / "res" / "tiny").glob("*.png"))


def with_model_description(src, dst, edit):
    """A copy of the FMU src whose modelDescription.xml is edit(its text)."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = edit(data.decode()).encode()
            zout.writestr(item, data)
    return dst


TYPES = """<TypeDefinitions>
    <SimpleType name="DampingRatio"><Real unit="1" min="0.0" max="1.0"/></SimpleType>
    <SimpleType name="LoadFormulation"><Enumeration>
      <Item name="seed" value="0"/><Item name="macdonald_larose" value="1"/>
    </Enumeration></SimpleType>
  </TypeDefinitions>"""


def declared_types(xml):
    """zeta_y's limits from a declared type, load_formulation as an Enumeration."""
    import re

    xml = xml.replace("</UnitDefinitions>", "</UnitDefinitions>\n  " + TYPES, 1)
    for name, new in (("zeta_y", '<Real declaredType="DampingRatio" start="0.005"/>'),
                      ("load_formulation",
                       '<Enumeration declaredType="LoadFormulation" start="0"/>')):
        xml, n = re.subn(rf'(<ScalarVariable name="{name}"[^>]*>\s*)<(Real|Integer) [^>]*/>',
                         lambda m: m.group(1) + new, xml)
        assert n == 1
    return xml


def test_limits_of_declared_types_and_enumeration_items_are_checked(fmu_path, tmp_path):
    typed = with_model_description(fmu_path, tmp_path / "typed.fmu", declared_types)
    for body, message in (
            ("zeta_y = -0.005", "fixed.zeta_y: value -0.005 is below the minimum 0 of zeta_y"),
            ("zeta_y = 1.5", "fixed.zeta_y: value 1.5 is above the maximum 1 of zeta_y"),
            ('load_formulation = "ml"', "fixed.load_formulation: 'ml' is not one of seed, "
                                        "macdonald_larose for load_formulation")):
        with pytest.raises(StudyError, match=message):
            load(write_study(tmp_path, typed, f"[fixed]\n{body}\n"))
    # an Enumeration given by item name or number sets that item's value; the results hold its
    # name. At phi = 60 deg the two load formulations differ.
    case = 'stop_time = 3.0\n[fixed]\ny0 = 0.01\nU = 12.0\nphi = { value = 60, unit = "deg" }\n'
    by_name = load(write_study(tmp_path, typed, case + "[vary]\nload_formulation = "
                               '{ values = ["macdonald_larose", 0] }\n', "named"))
    assert [r.params["load_formulation"] for r in by_name.runs] == ["macdonald_larose", "seed"]
    execute.execute(by_name, serial=True, progress=False)
    rows = store.read(by_name.results).to_pylist()
    assert [r["load_formulation"] for r in rows] == ["macdonald_larose", "seed"]
    as_integer = load(write_study(tmp_path, fmu_path, case + "[vary]\nload_formulation = "
                                  "{ values = [1, 0] }\n", "integer"))
    plain = [runner.run_one(execute.config(as_integer), r.params) for r in as_integer.runs]
    assert [r["amplitude_y"].hex() for r in rows] == [r["amplitude_y"].hex() for r in plain]
    assert plain[0]["amplitude_y"] != plain[1]["amplitude_y"]


def test_a_name_pattern_sets_every_matching_parameter_to_the_same_value(fmu_path, tmp_path):
    """`zeta_*` stands for zeta_x, zeta_y and zeta_theta (how a line study varies the ice of
    every span, `span*.L_e`): its runs are bit for bit those that set each one."""
    case = "stop_time = 3.0\n[fixed]\ny0 = 0.01\nU = 12.0\n"
    pattern = load(write_study(tmp_path, fmu_path, case + "[vary]\n'zeta_*' = "
                               "{ values = [0.002, 0.05] }\n", "pattern"))
    assert len(pattern.variables["zeta_*"].vr) == 3   # every match
    each = [load(write_study(tmp_path, fmu_path, case + "".join(
        f"zeta_{a} = {z}\n" for a in ("x", "y", "theta")), f"each{i}"))
        for i, z in enumerate((0.002, 0.05))]
    cfg = execute.config(pattern)
    by_pattern = [runner.run_one(cfg, r.params)["amplitude_y"] for r in pattern.runs]
    one_by_one = [runner.run_one(execute.config(s), s.runs[0].params)["amplitude_y"] for s in each]
    assert [a.hex() for a in by_pattern] == [a.hex() for a in one_by_one]
    assert by_pattern[0] != by_pattern[1]
    for body, message in (
            ("'zz*' = 1.0", "fixed.zz\\*: the pattern 'zz\\*' matches no variable"),
            ("'*0' = 0.0", "fixed.\\*0: the pattern '\\*0' matches .* which differ in type, unit"),
            ("'zeta_*' = -0.5", "fixed.zeta_\\*: value -0.5 is below the minimum 0 of zeta_\\*")):
        with pytest.raises(StudyError, match=message):
            load(write_study(tmp_path, fmu_path, f"[fixed]\n{body}\n"))


def test_the_line_section_study_varies_every_span_and_its_inner_wind(tmp_path):
    """examples/studies/line_wind.toml on LineSection.fmu: `wind.*` are the FMU's own wind-field
    parameters and 'span*.L_e' sets the ice of all three spans (the outer spans answer to it)."""
    from conftest import fmu_from_env

    line = fmu_from_env("LINESECTION_FMU", "LineSection.fmu")
    example = ROOT / "examples" / "studies" / "line_wind.toml"
    s = load(example, fmu=line, results=tmp_path / "res")
    assert len(s.runs) == 7 * 2 * 2 * 2
    assert len(s.variables["span*.L_e"].vr) == 6   # span1.L_e ... span6.L_e
    assert s.variables["wind.U_mean"].fmu == "section"
    short = example.read_text().replace("stop_time = 200.0", "stop_time = 4.0").replace(
        '"wind.U_mean" = { values = [1.0, 2.0, 4.0, 6.0, 10.0, 14.0, 18.0] }',
        '"wind.U_mean" = { values = [14.0] }')
    short = short.replace('"wind.psi_mean" = { values = [0.0, 20.0], unit = "deg" }', "")
    short = short.replace('"wind.turbulence_intensity" = { values = [0.0, 0.1] }', "")
    short = short.replace('amplitude(span2.out_of_plane_2)', 'amplitude(span1.in_plane_2)')
    path = tmp_path / "line_short.toml"
    path.write_text(short)
    s = load(path, fmu=line, results=tmp_path / "short")
    assert [r.params["span*.L_e"] for r in s.runs] == [0.0, 0.008]
    cfg = execute.config(s)
    rows = [runner.run_one(cfg, r.params) for r in s.runs]
    for metric in ("amplitude_span1.in_plane_2", "amplitude_span2.in_plane_2"):
        a, b = (r[metric] for r in rows)
        assert math.isfinite(a) and math.isfinite(b) and a != b, (metric, a, b)
