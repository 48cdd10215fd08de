"""Sweeps and ensembles of MpsTank runs on Dask, from a laptop to a cluster.

    scripts/sweep SWEEP.toml [--scheduler ADDRESS] [--output DIR] [--workers N]

With no --scheduler it starts a `LocalCluster` of one single-threaded worker per core (each run
sets `solver.threads = 1`); with one it runs on an existing Dask cluster, whose workers need no
shared file system: the FMU goes to every worker as bytes, the study code as uploaded modules.

Each run is a task. Its result row (parameters, statistics, wall time, status, message) goes to
DIR/runs.csv, its time series to DIR/series/<key>.csv, where the key is a hash of the run's
parameters and of the FMU: a second invocation runs only what is not finished (a failed run is
finished too: it is recorded with the FMU's message and the sweep goes on), an extended sweep
only the new points. A worker that dies is replaced by its nanny and its runs are retried.
Ensemble members (inputs perturbed at a negligible level) are aggregated into DIR/points.csv:
mean, sd and standard error of every statistic per point.

The study scripts use the same runner from Python: `Runner.map(function, jobs)` runs any
module-level function of one JSON-able job on the cluster, with the same caching, progress and
failure handling (`simulate_tank` is the function behind a sweep file).

The sweep file (TOML), see examples/sweep_fill_and_period.toml:

    [base]            start values of every run ("particle.spacing" = 0.02, ...)
    [vary]            parameters to vary: lists, or {from, to, count} ranges; every combination
                      (start values, or "motion.amplitude" / "motion.period")
    [motion]          dof ("x", "z" or "theta"), amplitude, period, ramp: a harmonic input
    [run]             stop, step, window (statistics over t >= window)
    [outputs]         names: the FMU outputs to keep; statistics: of max, min, mean, sd,
                      amplitude (half the range), last
    [ensemble]        members (default 1), perturbation (relative, on motion.amplitude; 1e-6)
"""
import argparse
import csv
import hashlib
import itertools
import json
import math
import os
import sys
import tempfile
import time
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, ".."))
DEFAULT_FMU = os.path.join(ROOT, "target", "fmu", "MpsTank.fmu")
SHIP_FMU = os.path.join(ROOT, "target", "fmu", "ShipRoll.fmu")
STATISTICS = ("max", "min", "mean", "sd", "amplitude", "last")
# Study modules a remote worker needs besides this one.
STUDY_MODULES = ("fmu_log.py", "motions.py", "linear_tank.py", "fidelity.py", "../examples/ship_roll.py",
                 "step_convergence.py", "anti_roll.py", "stability.py", "shallow_rung.py",
                 "anti_roll_shallow.py")


# ---------------------------------------------------------------------------------------------
# One run: the FMU under a harmonic input, on a worker.

def _fmu_path(files, digest):
    """The FMUs on this machine, written once per worker into one folder from the bytes the
    job carries (name, bytes); returns the path of the first."""
    folder = os.path.join(tempfile.gettempdir(), f"mpstank-{digest[:16]}")
    os.makedirs(folder, exist_ok=True)
    for name, data in files:
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            part = f"{path}.{os.getpid()}.part"
            with open(part, "wb") as f:
                f.write(data)
            os.replace(part, path)
    return os.path.join(folder, files[0][0])


def open_fmu(path, start, messages):
    """An initialised FMU2Slave; the FMU's log lines are appended to `messages` as (status,
    category, text)."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    import fmu_log

    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    # Integer and Enumeration start values go by setInteger, String ones by setString, as the
    # model description types them.
    integers = {v.name for v in md.modelVariables if v.type in ("Integer", "Enumeration")}
    strings = {v.name for v in md.modelVariables if v.type == "String"}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="tank")
    slave._callbacks = fmu_log.callbacks(messages)  # the FMU calls them until freed
    slave.instantiate(callbacks=slave._callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    for name, value in start.items():
        if name not in vr:
            raise KeyError(f"no variable {name!r} in the FMU")
        if name in integers:
            slave.setInteger([vr[name]], [int(value)])
        elif name in strings:
            slave.setString([vr[name]], [str(value)])
        else:
            slave.setReal([vr[name]], [float(value)])
    slave.exitInitializationMode()
    return slave, vr


def harmonic(amplitude, period, ramp):
    """amplitude r(t) sin(2 pi t / period) with r rising as sin^2 over `ramp`; value, rate and
    acceleration."""
    from motions import ramped_harmonic

    return ramped_harmonic(amplitude, 2 * math.pi / period, ramp)


def statistics(values, which):
    n = len(values)
    mean = sum(values) / n
    out = {}
    for s in which:
        if s == "max":
            out[s] = max(values)
        elif s == "min":
            out[s] = min(values)
        elif s == "mean":
            out[s] = mean
        elif s == "sd":
            out[s] = math.sqrt(sum((v - mean) ** 2 for v in values) / max(n - 1, 1))
        elif s == "amplitude":
            out[s] = 0.5 * (max(values) - min(values))
        elif s == "last":
            out[s] = values[-1]
    return out


def simulate_tank(job, fmu=None):
    """One run of a sweep file's job: the FMU under the job's harmonic motion, stepped with
    exact input derivatives. Returns {statistic columns..., "series": rows}."""
    start = dict(job["start"])
    m = job["motion"]
    motion = harmonic(m["amplitude"], m["period"], m.get("ramp", 0.0))
    messages = []
    try:
        slave, vr = open_fmu(fmu, start, messages)
    except Exception as e:
        e.fmu_messages = messages  # the FMU's own words on why it refused
        raise
    names = job["outputs"]
    refs = [vr[n] for n in names]
    dof = vr[f"motion.{m['dof']}"]
    h, stop = job["step"], job["stop"]
    series = []
    try:
        for k in range(int(round(stop / h))):
            t1 = (k + 1) * h
            x, v, a = motion(t1)
            slave.setReal([dof], [x])
            slave.setRealInputDerivatives([dof, dof], [1, 2], [v, a])
            slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            series.append([t1] + list(slave.getReal(refs)))
    except Exception as e:
        e.fmu_messages = messages
        raise
    finally:
        slave.terminate()
        slave.freeInstance()
        import fmu_log
        fmu_log.release(slave._callbacks)
    window = [r for r in series if r[0] >= job.get("window", 0.0)] or series
    out = {}
    for j, name in enumerate(names):
        for s, v in statistics([r[j + 1] for r in window], job["statistics"]).items():
            out[f"{name}.{s}"] = v
    out["series"] = {"columns": ["time"] + names, "rows": series}
    return out


# ---------------------------------------------------------------------------------------------
# The runner.

def job_key(function_name, job, fmu_digest):
    text = json.dumps({"function": function_name, "job": job, "fmu": fmu_digest}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def _run_task(function, job, files, digest):
    """What a worker runs: the job, timed, its failure caught and recorded with its message."""
    t0 = time.perf_counter()
    try:
        fmu = _fmu_path(files, digest)
        result = function(job, fmu=fmu)
        status, message = "ok", ""
    except Exception as e:  # a failed run is a result: its message tells why
        result, status = {}, "error"
        message = f"{type(e).__name__}: {e}"
        log = getattr(e, "fmu_messages", None)
        if log:
            message += " | " + " | ".join(text for _, _, text in log)
    return {**result, "wall_s": time.perf_counter() - t0, "status": status, "message": message,
            "worker_pid": os.getpid()}


def _add_study_paths():
    for folder in (HERE, os.path.join(ROOT, "examples")):
        if folder not in sys.path:
            sys.path.insert(0, folder)


def _by_reference(function):
    """The function as its module exports it: a job function defined in a script run as
    __main__ would otherwise be pickled by value with everything it refers to, and workers
    import the script as a module."""
    if function.__module__ != "__main__":
        return function
    import importlib
    main = sys.modules["__main__"]
    module = importlib.import_module(os.path.splitext(os.path.basename(main.__file__))[0])
    return getattr(module, function.__name__)


class Runner:
    """Runs jobs as Dask tasks with a result cache in `output` (see the module's text)."""

    def __init__(self, output, scheduler=None, workers=None, fmu=DEFAULT_FMU, extra_fmus=(),
                 progress=True):
        from distributed import Client, LocalCluster

        self.output = output
        os.makedirs(os.path.join(output, "series"), exist_ok=True)
        if scheduler:
            self.cluster = None
            self.client = Client(scheduler)
            for module in STUDY_MODULES + ("sweep.py",):
                self.client.upload_file(os.path.join(HERE, module))
        else:
            n = workers or os.cpu_count() or 1
            self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                        dashboard_address=None)
            self.client = Client(self.cluster)
            # Workers import the study modules from here (the cluster runs on this machine).
            self.client.run(_add_study_paths)
        self.progress = progress
        # The FMUs travel with the jobs (the first is the one a job function gets; the others,
        # a ship to couple to say, lie beside it): no shared file system needed.
        files = []
        for path in (fmu, *extra_fmus):
            with open(path, "rb") as f:
                files.append((os.path.basename(path), f.read()))
        self.fmu_digest = hashlib.sha256(b"".join(n.encode() + d for n, d in files)).hexdigest()
        self.fmu_bytes = self.client.scatter(files, broadcast=True)

    def close(self):
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _table(self):
        path = os.path.join(self.output, "runs.csv")
        if not os.path.exists(path):
            return {}
        with open(path) as f:
            return {r["key"]: r for r in csv.DictReader(f)}

    def _write_table(self, rows):
        columns = ["key"]
        for r in rows.values():
            columns += [c for c in r if c not in columns]
        path = os.path.join(self.output, "runs.csv")
        with open(path + ".part", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=columns)
            w.writeheader()
            w.writerows(rows[k] for k in sorted(rows))
        os.replace(path + ".part", path)

    def map(self, function, jobs, retries=2):
        """Runs `function(job, fmu=path)` for every job not yet in the table; returns the rows of
        all jobs, in the order given. Each row: the job's flattened parameters, the statistics the
        function returned, wall_s, status and message."""
        from distributed import as_completed

        function = _by_reference(function)
        table = self._table()
        keys = [job_key(function.__name__, j, self.fmu_digest) for j in jobs]
        todo = [(k, j) for k, j in zip(keys, jobs) if k not in table]
        futures = {}
        self.submitted = len(dict(todo))
        for k, j in dict(todo).items():
            f = self.client.submit(_run_task, function, j, self.fmu_bytes, self.fmu_digest,
                                   key=f"run-{k}", retries=retries, pure=False)
            futures[f] = (k, j)
        bar = None
        if self.progress and futures:
            from tqdm import tqdm
            bar = tqdm(total=len(futures), unit="run", desc="sweep", dynamic_ncols=True)
        done = failed = 0
        for future in as_completed(futures):
            k, j = futures[future]
            result = future.result()
            series = result.pop("series", None)
            if series is not None:
                with open(os.path.join(self.output, "series", f"{k}.csv"), "w", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(series["columns"])
                    w.writerows(series["rows"])
            row = {"key": k, **flatten(j), **{c: v for c, v in result.items() if c != "worker_pid"}}
            table[k] = {c: str(v) for c, v in row.items()}
            self._write_table(table)  # after every run: an interruption loses nothing finished
            done += 1
            failed += result["status"] != "ok"
            if bar is not None:
                bar.set_postfix(done=done, failed=failed, left=len(futures) - done)
                bar.update(1)
        if bar is not None:
            bar.close()
        return [table[k] for k in keys]


def flatten(job, prefix=""):
    """Job parameters as flat columns: start values by name, the rest by path."""
    out = {}
    for k, v in job.items():
        if k in ("outputs", "statistics"):
            continue
        if k == "start":
            out.update({name: v2 for name, v2 in v.items()})
        elif isinstance(v, dict):
            out.update(flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


# ---------------------------------------------------------------------------------------------
# Sweep files.

def values_of(spec):
    if isinstance(spec, dict):
        a, b, n = float(spec["from"]), float(spec["to"]), int(spec["count"])
        return [a + (b - a) * i / (n - 1) for i in range(n)] if n > 1 else [a]
    return list(spec) if isinstance(spec, list) else [spec]


def jobs_of(sweep):
    """Every run of a sweep description (dict from TOML): the grid times the ensemble members."""
    base = dict(sweep.get("base", {}))
    base.setdefault("solver.threads", 1)
    motion = dict(sweep.get("motion", {"dof": "x", "amplitude": 0.0, "period": 1.0}))
    run = sweep.get("run", {})
    outs = sweep.get("outputs", {})
    names = outs.get("names", ["force.x", "force.z", "moment.y"])
    stats = outs.get("statistics", ["max", "mean", "amplitude"])
    unknown = [s for s in stats if s not in STATISTICS]
    if unknown:
        raise ValueError(f"unknown statistics {unknown}: choose from {STATISTICS}")
    ens = sweep.get("ensemble", {})
    members, perturbation = int(ens.get("members", 1)), float(ens.get("perturbation", 1e-6))
    vary = sweep.get("vary", {})
    axes = [(name, values_of(spec)) for name, spec in vary.items()]
    jobs = []
    for point in itertools.product(*[v for _, v in axes]):
        start, mo = dict(base), dict(motion)
        for (name, _), value in zip(axes, point):
            if name.startswith("motion."):
                mo[name.split(".", 1)[1]] = value
            else:
                start[name] = value
        for member in range(members):
            m = dict(mo)
            m["amplitude"] = mo["amplitude"] * (1 + perturbation * member)
            jobs.append({"start": start, "motion": m, "member": member,
                         "stop": float(run.get("stop", 5.0)), "step": float(run.get("step", 0.01)),
                         "window": float(run.get("window", 0.0)), "outputs": names,
                         "statistics": stats})
    return jobs, [name for name, _ in axes]


def aggregate(rows, point_columns):
    """Mean, sd and standard error of every statistic over the members of each point."""
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r.get(c, "") for c in point_columns), []).append(r)
    out = []
    for point, members in groups.items():
        ok = [m for m in members if m["status"] == "ok"]
        row = dict(zip(point_columns, point))
        row["members"], row["failed"] = len(members), len(members) - len(ok)
        stat_cols = [c for c in (ok[0] if ok else {}) if "." in c and c.rsplit(".", 1)[1] in STATISTICS
                     and c not in point_columns and not c.startswith("motion.")]
        for c in stat_cols:
            v = [float(m[c]) for m in ok]
            mean = sum(v) / len(v)
            sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else 0.0
            row[f"{c}.mean"], row[f"{c}.sd"], row[f"{c}.se"] = mean, sd, sd / math.sqrt(len(v))
        out.append(row)
    return out


def write_csv(path, rows):
    columns = []
    for r in rows:
        columns += [c for c in r if c not in columns]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(rows)


def run_sweep(path, output=None, scheduler=None, workers=None, fmu=DEFAULT_FMU, progress=True):
    with open(path, "rb") as f:
        sweep = tomllib.load(f)
    jobs, axes = jobs_of(sweep)
    name = os.path.splitext(os.path.basename(path))[0]
    output = output or os.path.join(ROOT, "out", "sweep", name)
    with Runner(output, scheduler=scheduler, workers=workers, fmu=fmu, progress=progress) as runner:
        rows = runner.map(simulate_tank, jobs)
    point_columns = [a if not a.startswith("motion.") else a for a in axes]
    write_csv(os.path.join(output, "points.csv"), aggregate(rows, point_columns))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep", help="sweep description (TOML)")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    ap.add_argument("--output", help="result directory (default out/sweep/<name>)")
    ap.add_argument("--workers", type=int, help="LocalCluster workers (default: one per core)")
    ap.add_argument("--fmu", default=DEFAULT_FMU)
    a = ap.parse_args()
    rows = run_sweep(a.sweep, a.output, a.scheduler, a.workers, a.fmu)
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"{len(rows)} runs, {len(failed)} failed; results in "
          f"{a.output or os.path.join('out', 'sweep', os.path.splitext(os.path.basename(a.sweep))[0])}")
    for r in failed:
        print(f"  failed {r['key']}: {r['message'][:300]}")


if __name__ == "__main__":
    main()
