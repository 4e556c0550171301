"""Running a campaign: one case (run_case, what a Dask task runs), the results store and the Dask execution."""

import json
import math
import os
import sys
import time
from pathlib import Path

import numpy as np

from .. import _moorsim
from ..errors import Error, InputError
from ..progress import ProgressBar, _is_terminal
from .spec import DOFS, case_system, motion_offsets
from .stats import fatigue_damage, record_statistics

STATISTICS = ("mean", "std", "min", "max", "mpm")
STATUS_NOT_RUN, STATUS_DONE, STATUS_FAILED = 0, 1, 2
SCHEDULER_TIMEOUT = 10.0  # s to reach a --scheduler before the campaign gives up (a cluster answers in well under 1 s)

# Tasks in flight at most: the scheduler holds these, the rest wait in the driver as parameters only; a batch of
# half of them is submitted whenever half have finished.
IN_FLIGHT_MIN = 64
IN_FLIGHT_PER_WORKER = 8

# A worker's base systems, by campaign fingerprint: read once per worker process, not once per case.
_BASES = {}


def _base(payload):
    key = payload["fingerprint"]
    if key not in _BASES:
        s = payload["settings"]
        _BASES.clear()
        _BASES[key] = _moorsim.System.from_file(payload["deck_path"], depth=s["depth"], gravity=s["gravity"],
                                                water_density=s["water_density"])
    return _BASES[key]


def case_inputs(payload, case):
    """(system, times, offsets) of one case: what run_case analyses (also for running a case alone)."""
    settings = {**payload["fixed"], **case}
    system = case_system(_base(payload), payload["base_text"], payload["deck_path"], settings)
    motion = dict(payload["motion"])
    for k, v in settings.items():
        if k.startswith("motion."):
            motion[k.split(".", 1)[1]] = v
    s = payload["settings"]
    n = int(round(s["duration"] / s["time_step"]))
    times = np.arange(n + 1) * s["time_step"]
    if s["analysis"] == "static":
        times = times[:1]
    offsets = motion_offsets(motion, {"offset": s["offset"], **settings}, times, payload["folder"])
    return system, times, offsets


def simulate_case(system, times, offsets, relax=True):
    """System.simulate() through the vessel offsets (n, 6): a SimulationOutput."""
    if np.any(offsets[:, 3:] != 0.0):
        positions = np.array([system.coupled_positions(o).ravel() for o in offsets])
        orientations = np.array([system.coupled_orientations(o) for o in offsets])
        return system.simulate(times, positions, relax=relax, orientations=orientations)
    p0 = system.coupled_positions().ravel()
    positions = p0[None, :] + np.tile(offsets[:, :3], (1, system.num_coupled))
    return system.simulate(times, positions, relax=relax)


def run_case(payload, case):
    """Runs one case; never raises for the case's own errors: a failed case is a record with its error.

    Returns a dict: key, case, status ("done" or "failed"), error, stats {channel: [mean, std, min, max, mpm]},
    damage {line id: damage over the fatigue duration}, safety_factor {line id: MBL / mpm of the line's largest end
    tension}, seconds and cpu_seconds (the case's wall-clock and processor time on its worker).
    """
    start, cpu = time.perf_counter(), time.process_time()
    record = {"key": json.dumps(case, sort_keys=True), "case": case, "status": "done", "error": "", "stats": {},
              "damage": {}, "safety_factor": {}}
    try:
        s = payload["settings"]
        system, times, offsets = case_inputs(payload, case)
        if s["analysis"] == "static":
            res = system.statics(offsets[0])
            if not res.converged:
                raise Error(f"statics did not converge: {res.message}")
            records = {}
            for k, line_id in enumerate(system.line_ids):
                records[f"FAIRTEN{line_id}"] = np.array([res.fairlead_tension[k]])
                records[f"ANCHTEN{line_id}"] = np.array([res.anchor_tension[k]])
        else:
            out = simulate_case(system, times, offsets, relax=bool(s["relax"]))
            keep = out.time >= s["transient"]
            records = {name: np.asarray(out.channels[name])[keep] for name in out.names}
        dt = s["time_step"]
        for name, x in records.items():
            if x.size > 1:
                record["stats"][name] = list(record_statistics(x, dt, s["extreme_duration"], s["extreme"]))
            else:  # a static case
                record["stats"][name] = [float(x[0]), 0.0, float(x[0]), float(x[0]), float(x[0])]
        for line_id, type_name in payload["line_types"].items():
            data = payload["line_data"].get(type_name, {})
            ends = [record["stats"][c][4] for c in (f"FAIRTEN{line_id}", f"ANCHTEN{line_id}") if c in record["stats"]]
            if "mbl" in data and ends:
                record["safety_factor"][line_id] = data["mbl"] / max(ends)
            fair = records.get(f"FAIRTEN{line_id}")
            if "curve" in data and fair is not None and fair.size > 1:
                window = dt * (fair.size - 1)
                record["damage"][line_id] = fatigue_damage(fair, data["curve"], data["mbl"]) * \
                    s["fatigue_duration"] / window
    except (Error, ValueError, OSError) as e:
        record["status"], record["error"] = "failed", f"{type(e).__name__}: {e}"
    record["seconds"] = time.perf_counter() - start
    record["cpu_seconds"] = time.process_time() - cpu
    return record


# The results: a journal of finished cases and the netCDF data set rewritten from it.


class ResultStore:
    """Finished cases of a campaign, kept in ``OUT.journal`` (one JSON line per case, flushed and fsync'd as it
    finishes) and in the netCDF data set ``OUT`` (rewritten to ``OUT.tmp`` and renamed over ``OUT``, so a crash
    leaves the previous complete file). A rerun reads both and skips the cases they hold.

    Only the cases' statistics are kept in memory (a few hundred bytes a case); no time series.
    """

    def __init__(self, path, campaign, channels, line_ids):
        self.path = Path(path)
        self.journal = Path(str(path) + ".journal")
        self.campaign = campaign
        self.channels, self.line_ids = list(channels), [str(i) for i in line_ids]
        self.records = {}
        self._load()
        self._journal_file = None

    def _load(self):
        if self.path.exists():
            import xarray as xr

            with xr.open_dataset(self.path, engine="netcdf4") as ds:
                if ds.attrs.get("fingerprint") != self.campaign.fingerprint:
                    raise InputError(
                        f"{self.path}: holds the results of another campaign (or of this one before its settings "
                        "changed); give another --out or remove the file", str(self.path), None)
                self.records.update(records_of(ds, self.campaign))
        if self.journal.exists():
            with open(self.journal, encoding="utf-8") as f:
                for line in f:
                    try:
                        rec = json.loads(line)
                    except json.JSONDecodeError:
                        continue  # a line torn by a crash: that case runs again
                    if rec.get("fingerprint") == self.campaign.fingerprint:
                        self.records[rec["key"]] = rec

    def add(self, record):
        record = dict(record, fingerprint=self.campaign.fingerprint)
        self.records[record["key"]] = record
        if self._journal_file is None:
            self._journal_file = open(self.journal, "a", encoding="utf-8")
        self._journal_file.write(json.dumps(record) + "\n")
        self._journal_file.flush()
        os.fsync(self._journal_file.fileno())

    def close(self):
        if self._journal_file is not None:
            self._journal_file.close()
            self._journal_file = None

    def dataset(self):
        return build_dataset(self.campaign, self.records.values(), self.channels, self.line_ids)

    def flush(self, final=False):
        """Writes the data set (atomically); at the end, removes the journal it now holds."""
        import dask

        ds = self.dataset()
        tmp = Path(str(self.path) + ".tmp")
        # The data set is in memory (numpy, no dask arrays): with a distributed client as dask's default,
        # xarray would guard each variable's write with a distributed lock, two round trips to the scheduler
        # per variable (140 a rewrite here, 0.9 s of the driver's wall time under load). A local lock serves.
        with dask.config.set(scheduler="synchronous"):
            ds.to_netcdf(tmp, engine="netcdf4")
        os.replace(tmp, self.path)
        if final:
            self.close()
            self.journal.unlink(missing_ok=True)
        return ds


def dim_name(axis):
    """The data set's dimension of an axis: its setting, with the "/" that netCDF names cannot hold as "_"
    (line_type.main.Mass/m -> line_type.main.Mass_m)."""
    return axis.replace("/", "_")


def _label(value):
    """A coordinate value's spelling for matching a file's coordinates with the campaign's axis values."""
    if isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool):
        return repr(float(value))
    return "none" if value is None else str(value)


def records_of(ds, campaign):
    """The records of the cases of `campaign` that the data set `ds` holds as done or failed."""
    dims = json.loads(ds.attrs.get("axes", "[]"))
    if [dim_name(a.name) for a in campaign.axes] != dims:
        return {}
    where = [{_label(v): k for k, v in enumerate(ds[d].values.tolist())} for d in dims]
    channels = [str(c) for c in ds["channel"].values]
    lines = [str(int(i)) for i in ds["line"].values]
    stats = np.stack([ds[name].values for name in STATISTICS], axis=-2)
    records = {}
    for case in campaign.cases():
        try:
            at = tuple(where[k][_label(case[a.name])] for k, a in enumerate(campaign.axes))
        except KeyError:
            continue
        status = int(ds["status"].values[at])
        if status == STATUS_NOT_RUN:
            continue
        s = stats[at]
        records[campaign.key(case)] = {
            "key": campaign.key(case), "case": case, "status": "done" if status == STATUS_DONE else "failed",
            "error": str(ds["error"].values[at]), "seconds": float(ds["seconds"].values[at]),
            "cpu_seconds": float(ds["cpu_seconds"].values[at]),
            "stats": {c: s[:, j].tolist() for j, c in enumerate(channels) if not np.isnan(s[0, j])},
            "damage": {l: float(ds["damage"].values[at + (j,)]) for j, l in enumerate(lines)
                       if not np.isnan(ds["damage"].values[at + (j,)])},
            "safety_factor": {l: float(ds["safety_factor"].values[at + (j,)]) for j, l in enumerate(lines)
                              if not np.isnan(ds["safety_factor"].values[at + (j,)])}}
    return records


def _coordinate(values):
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=float if any(isinstance(v, float) for v in values) else np.int64)
    return np.array(["none" if v is None else str(v) for v in values], dtype=object)


def build_dataset(campaign, records, channels, line_ids):
    """The xarray Dataset of a campaign's records: the axes as dimensions and coordinates."""
    import xarray as xr

    axes = campaign.axes
    dims = [dim_name(a.name) for a in axes]
    shape = [len(a.values) for a in axes]
    index = [{json.dumps(v, sort_keys=True): k for k, v in enumerate(a.values)} for a in axes]
    stats = np.full(shape + [len(STATISTICS), len(channels)], np.nan)
    damage = np.full(shape + [len(line_ids)], np.nan)
    safety = np.full(shape + [len(line_ids)], np.nan)
    status = np.zeros(shape, dtype=np.int8)
    seconds = np.full(shape, np.nan)
    cpu_seconds = np.full(shape, np.nan)
    error = np.full(shape, "", dtype=object)
    for rec in records:
        try:
            at = tuple(index[k][json.dumps(rec["case"][a.name], sort_keys=True)] for k, a in enumerate(axes))
        except KeyError:
            continue  # a case of an axis value since removed from the file
        if len(rec["case"]) != len(axes):
            continue
        status[at] = STATUS_DONE if rec["status"] == "done" else STATUS_FAILED
        error[at] = rec["error"]
        seconds[at] = rec["seconds"]
        cpu_seconds[at] = rec.get("cpu_seconds", np.nan)
        for c, name in enumerate(channels):
            if name in rec["stats"]:
                stats[at + (slice(None), c)] = rec["stats"][name]
        for j, line in enumerate(line_ids):
            damage[at + (j,)] = rec["damage"].get(line, np.nan)
            safety[at + (j,)] = rec["safety_factor"].get(line, np.nan)
    coords = {dim_name(a.name): _coordinate(a.values) for a in axes}
    coords["channel"] = np.array(channels, dtype=object)
    coords["line"] = np.array([int(i) for i in line_ids])
    s = campaign.settings
    data = {}
    descriptions = {
        "mean": "mean", "std": "standard deviation (population)", "min": "minimum", "max": "maximum",
        "mpm": f"most probable maximum over {s['extreme_duration']:g} s ({s['extreme'].capitalize()} fit to the "
               "peaks between mean up-crossings)"}
    for k, name in enumerate(STATISTICS):
        data[name] = xr.Variable(dims + ["channel"], stats[..., k, :],
                                 {"units": "N", "long_name": descriptions[name]})
    data["damage"] = xr.Variable(dims + ["line"], damage, {
        "units": "1", "long_name": f"fatigue damage over {s['fatigue_duration']:g} s of the fairlead tension "
        "(ASTM E1049-85 rainflow, Miner's sum, API RP 2SK 3rd ed. T-N curve)"})
    data["safety_factor"] = xr.Variable(dims + ["line"], safety, {
        "units": "1", "long_name": "MBL over the most probable maximum of the line's larger end tension"})
    data["status"] = xr.Variable(dims, status, {"long_name": "0 not run, 1 done, 2 failed"})
    data["error"] = xr.Variable(dims, error, {"long_name": "the error of a failed case"})
    data["seconds"] = xr.Variable(dims, seconds, {"units": "s", "long_name": "the case's time on its worker"})
    data["cpu_seconds"] = xr.Variable(dims, cpu_seconds, {"units": "s",
                                                          "long_name": "the case's processor time on its worker"})
    attrs = {"title": f"moorsim campaign {campaign.path.name}", "campaign": str(campaign.path),
             "deck": str(campaign.deck_path), "analysis": s["analysis"], "duration": s["duration"],
             "time_step": s["time_step"], "transient": s["transient"], "extreme_duration": s["extreme_duration"],
             "extreme": s["extreme"], "fatigue_duration": s["fatigue_duration"], "fingerprint": campaign.fingerprint,
             "axes": json.dumps(dims), "axis_settings": json.dumps([a.name for a in axes])}
    return xr.Dataset(data, coords=coords, attrs=attrs)


# Execution on Dask.


def _connect(campaign, scheduler, workers):
    """(client, cluster or None): the scheduler's client, or a local cluster of `workers` processes."""
    from distributed import Client, LocalCluster

    if scheduler is None and campaign.settings.get("scheduler"):
        scheduler = campaign.settings["scheduler"]
        where = f"{campaign.path}:{campaign._line('scheduler')}"
    else:
        where = "--scheduler"
    if scheduler is not None:
        try:
            return Client(scheduler, timeout=SCHEDULER_TIMEOUT), None
        except (OSError, TimeoutError, ValueError) as e:
            line = campaign._line("scheduler") if where != "--scheduler" else None
            message = f"scheduler {scheduler} ({where}) is unreachable: {e}"
            raise InputError(f"{where}: {message}" if line else message, str(campaign.path), line, message) from None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",
                           silence_logs=40)
    return Client(cluster), cluster


def channels_and_lines(campaign):
    base = campaign.base
    if campaign.settings["analysis"] == "static":
        channels = [f"{p}{i}" for i in base.line_ids for p in ("FAIRTEN", "ANCHTEN")]
    else:
        channels = list(base.output_channels)
    return channels, [str(i) for i in base.line_ids]


def _line_types(campaign):
    from .deck import Deck

    if not isinstance(campaign.base_text, str):
        return {}
    d = Deck(campaign.base_text)
    header, rows = d._table("LINES")
    col = header.index("LineType")
    return {d.lines[k].split()[0]: d.lines[k].split()[col] for k in rows}


def run(campaign, out, *, scheduler=None, workers=None, client=None, progress=None, on_result=None,
        retry_failed=False, flush_interval=2.0, in_flight=None):
    """Runs the cases of `campaign` (a Campaign) not yet in `out` and returns the xarray Dataset of all of them.

    Args:
        out: the netCDF file (resumed when it holds results of this campaign).
        scheduler: a Dask scheduler address (tcp://host:8786); None: the campaign file's, else a local cluster.
        workers: the local cluster's worker processes (None: every core).
        client: a distributed.Client to use instead (the caller owns it).
        progress: None (a bar on stderr when it is a terminal), False, True, or a callable taking the fraction.
        on_result: called with each finished case's record, in the order they finish.
        retry_failed: run again the cases that failed before (otherwise a rerun skips them too).
        flush_interval: s between rewrites of the netCDF file (every case is in the journal at once).
        in_flight: tasks submitted at a time (None: 8 per worker, at least 64); bounds the scheduler's memory.
    """
    from distributed import as_completed

    channels, line_ids = channels_and_lines(campaign)
    store = ResultStore(out, campaign, channels, line_ids)
    done_keys = {k for k, r in store.records.items() if r["status"] == "done" or not retry_failed}
    todo = [c for c in campaign.cases() if campaign.key(c) not in done_keys]
    total = len(campaign.cases())
    counts = {"done": sum(1 for c in campaign.cases() if campaign.key(c) in done_keys
                          and store.records[campaign.key(c)]["status"] == "done")}
    counts["failed"] = total - len(todo) - counts["done"]
    if not todo:
        return store.flush(final=True)
    own = client is None
    cluster = None
    if own:
        client, cluster = _connect(campaign, scheduler, workers)
    if progress is None:
        bar = ProgressBar("campaign") if _is_terminal(sys.stderr) else None
    elif progress is True:
        bar = ProgressBar("campaign")
    else:
        bar = progress or None

    def report():
        if bar is None:
            return
        remaining = total - counts["done"] - counts["failed"]
        if isinstance(bar, ProgressBar):
            bar.label = f"campaign {counts['done']} done, {counts['failed']} failed, {remaining} left"
        bar((counts["done"] + counts["failed"]) / total)

    try:
        payload = campaign.payload()
        payload["fingerprint"] = campaign.fingerprint
        payload["line_types"] = _line_types(campaign)
        nworkers = max(1, len(client.scheduler_info().get("workers", {})) or (workers or 1))
        window = in_flight or max(IN_FLIGHT_MIN, IN_FLIGHT_PER_WORKER * nworkers)
        [shared] = client.scatter([payload], broadcast=True)
        pending = iter(todo)
        futures = {}

        def submit(count):
            """Submits up to `count` more cases in one call (distributed's submit costs about 16 ms of driver time
            a call here, in reading the caller's source for its dashboard; map pays it once for the batch)."""
            cases = [c for _, c in zip(range(count), pending)]
            if not cases:
                return []
            keys = [f"case-{campaign.fingerprint}-{campaign.key(c)}" for c in cases]
            batch = client.map(run_case, [shared] * len(cases), cases, key=keys, pure=False)
            for f, c in zip(batch, cases):
                futures[f.key] = c
            return batch

        queue = as_completed(submit(window))
        last_flush = time.monotonic()
        report()
        for future in queue:
            case = futures.pop(future.key)
            try:
                record = future.result()
            except Exception as e:  # the task's worker died too often (KilledWorker), or the cluster failed
                record = {"key": campaign.key(case), "case": case, "status": "failed",
                          "error": f"{type(e).__name__}: {e}", "stats": {}, "damage": {}, "safety_factor": {},
                          "seconds": math.nan, "cpu_seconds": math.nan}
            future.release()
            store.add(record)
            counts["done" if record["status"] == "done" else "failed"] += 1
            if on_result is not None:
                on_result(record)
            if len(futures) <= window // 2:
                queue.update(submit(window - len(futures)))
            if time.monotonic() - last_flush >= flush_interval:
                store.flush()
                last_flush = time.monotonic()
            report()
        return store.flush(final=True)
    finally:
        store.close()
        if bar is not None and hasattr(bar, "close"):
            bar.close()
        if own:
            client.close()
            if cluster is not None:
                cluster.close()


__all__ = ["run", "run_case", "case_inputs", "simulate_case", "build_dataset", "ResultStore", "STATISTICS",
           "DOFS"]
