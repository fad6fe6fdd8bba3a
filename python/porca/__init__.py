"""porca: autonomous driving among many pedestrians, from Python (docs/PYTHON.md).

The compiled half (porca._porca) binds the C++ libraries: scenarios, the stepwise world, the
planner registry and the benchmark engine. This file adds what is better said in Python: the
base class of Python planners, a trial loop, and ``bench`` across processes (shards of one plan,
merged as ``porca merge`` merges them).
"""
from __future__ import annotations

import concurrent.futures
import math
import multiprocessing
import os
import re
import shutil
from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

from . import _porca
from ._porca import __version__  # noqa: F401  (the build's git describe, as `porca --version`)
from ._porca import (  # noqa: F401  (the public names)
    Command,
    InputError,
    Observation,
    RegisteredPlanner,
    Rng,
    Scenario,
    SpeedAction,
    World,
    load_scenario,
    make_planner,
    metrics,
    models,
    planners,
    register_metric,
    shipped_scenarios,
    source_version,
    write_file,
)

__all__ = [
    "Command", "InputError", "Observation", "Param", "Planner", "RegisteredPlanner", "Rng", "Scenario",
    "SpeedAction", "World", "bench", "load_scenario", "make_planner", "merge", "metrics", "models", "planners",
    "register_metric", "register_planner", "run_trial", "shipped_scenarios", "source_version", "write_file",
]


@dataclass(frozen=True)
class Param:
    """A parameter of a Python planner, as C++ planners declare theirs: settable with
    ``params={"my-planner": {"gain": 2}}`` (or ``--param my-planner.gain=2`` style strings),
    checked against its range, recorded in the manifest."""

    default: float
    lo: float = -math.inf
    hi: float = math.inf
    unit: str = ""
    meaning: str = ""
    integer: bool = False


class Planner:
    """Base class of a planner written in Python.

    Subclasses define ``decide(self, obs, rng) -> porca.Command``; ``obs`` is a porca.Observation
    (numpy arrays, SI units), ``rng`` the trial's planner stream (porca.Rng: draw from it, not from
    the random module, and a benchmark stays reproducible). Optional class attributes: ``name``
    (default: the class name in kebab case), ``summary`` and ``params`` ({name: porca.Param}; the
    values reach ``__init__`` as keyword arguments, stored as attributes by this base class).
    After a decision, ``last_stats`` (a dict of name -> number) goes into the trial record's
    planner_stats and ``decision_info`` (JSON-able, or None) into traces.
    """

    name: str | None = None
    summary: str = ""
    params: Mapping[str, Param] = {}
    last_stats: Mapping[str, float] | None = None
    decision_info = None

    def __init__(self, **params):
        for key, value in params.items():
            setattr(self, key, value)

    def decide(self, obs: Observation, rng: Rng) -> Command:  # pragma: no cover - abstract
        raise NotImplementedError(f"{type(self).__name__}.decide")


def _kebab(name: str) -> str:
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "-", name).replace("_", "-").lower()


def planner_name(cls) -> str:
    """The registry name of a planner class (its ``name``, or its class name in kebab case)."""
    return getattr(cls, "name", None) or _kebab(cls.__name__)


def register_planner(cls) -> str:
    """Enters a Python planner class into the planner registry (as a C++ planner's spec is), so
    that porca.bench, porca.make_planner and porca.planners() know it. Returns its name. The same
    class again is a no-op; another class under a taken name is an InputError."""
    if not isinstance(cls, type) or not callable(getattr(cls, "decide", None)):
        raise InputError(f"register_planner: {cls!r} is not a class with decide(obs, rng)")
    name = planner_name(cls)
    table = []
    for key, p in dict(getattr(cls, "params", {}) or {}).items():
        if not isinstance(p, Param):
            raise InputError(f"planner '{name}': params['{key}'] must be a porca.Param, not {type(p).__name__}")
        if not (p.lo <= p.default <= p.hi):
            raise InputError(f"planner '{name}': params['{key}'] default {p.default} outside [{p.lo}, {p.hi}]")
        table.append({"name": key, "default": float(p.default), "lo": float(p.lo), "hi": float(p.hi),
                      "unit": p.unit, "meaning": p.meaning, "integer": bool(p.integer)})
    summary = getattr(cls, "summary", "") or (cls.__doc__ or "").strip().split("\n")[0]
    _porca._register_planner(name, summary, cls, table)
    return name


def _planner_arg(planner) -> str:
    if isinstance(planner, str):
        return planner
    if isinstance(planner, type):
        return register_planner(planner)
    raise InputError(f"planners: expected a name or a planner class, got {planner!r}")


def run_trial(scenario, planner, seed: int, params: Mapping | None = None, trace: bool = False) -> World:
    """One trial to its end, decided from Python: ``planner`` is a name (any registered
    planner, made with ``params``), a planner class (built with its defaults and ``params``) or
    an object with ``decide``. Returns the World: ``.result()``, ``.trace()``."""
    if isinstance(scenario, (str, os.PathLike)):
        scenario = load_scenario(os.fspath(scenario))
    if isinstance(planner, str):
        planner = make_planner(planner, params, scenario)
    elif isinstance(planner, type):
        defaults = {k: p.default for k, p in dict(getattr(planner, "params", {}) or {}).items()}
        defaults.update(params or {})
        planner = planner(**defaults)
    world = World(scenario, seed, planner=planner, trace=trace)
    rng = world.planner_rng
    while not world.done:
        command = planner.decide(world.observe(), rng)
        if not isinstance(command, Command):
            raise InputError(f"planner '{getattr(planner, 'name', planner)}': decide returned "
                             f"{type(command).__name__}, expected a porca.Command")
        world.step(command, planner)
    return world


def _param_items(params) -> list[str]:
    """--param strings from a {planner: {key: value}} dict (a planner class as key too) or a list
    of "PLANNER.KEY=VALUE" strings."""
    if params is None:
        return []
    if isinstance(params, Mapping):
        items = []
        for planner, values in params.items():
            name = _planner_arg(planner)
            if not isinstance(values, Mapping):
                raise InputError(f"params['{name}']: expected a dict {{param: value}}")
            for key, value in values.items():
                text = ("true" if value else "false") if isinstance(value, bool) else str(value)
                items.append(f"{name}.{key}={text}")
        return items
    return [str(p) for p in params]


def _settings(settings) -> list[str]:
    if settings is None:
        return []
    if isinstance(settings, Mapping):
        import json
        return [f"{k}={v if isinstance(v, str) else json.dumps(v)}" for k, v in settings.items()]
    if isinstance(settings, str):
        return [settings]
    return [str(s) for s in settings]


def _names(items, what: str) -> list[str]:
    if isinstance(items, (str, os.PathLike, Scenario)) or isinstance(items, type):
        items = [items]
    out = []
    for item in items:
        if what == "scenarios":
            if isinstance(item, Scenario):
                if item.settings:
                    raise InputError(f"scenarios: '{item.name}' was loaded with settings; pass the file and set= instead")
                out.append(item.path)
            else:
                out.append(os.fspath(item))
        else:
            out.append(_planner_arg(item))
    return out


def _shard_worker(request: dict, classes: list) -> dict:
    for cls in classes:
        register_planner(cls)
    return _porca._run_bench(**request)


def bench(scenarios: Iterable | str = "all", planners: Iterable | str = "all", trials: int = 300,
          out: str = "runs/bench", seed: int = 1, processes: int = 1, threads: int | None = None,
          resume: bool = False, params=None, set=None, shard: str | None = None,
          progress: bool = True) -> dict:
    """The benchmark ``porca bench`` runs, from Python, with Python planners beside C++ ones:
    writes out/trials.jsonl, summary.json, summary.csv and manifest.json, returns the summary.

    ``planners``: names and Python planner classes (registered on the way). ``params``:
    {planner: {param: value}} or "PLANNER.KEY=VALUE" strings; ``set``: scenario fields as
    FIELD=VALUE strings or a dict. ``processes`` > 1 runs that many shards of the plan in
    separate processes (no GIL shared) and merges them into ``out``: the same files one process
    writes. ``resume`` continues an interrupted run (either kind). ``shard="K/N"`` runs one slice,
    for porca.merge. Python planner classes must be importable by the worker processes (defined
    in a module, or in a script guarded by ``if __name__ == "__main__"``).
    """
    classes = [p for p in ([planners] if isinstance(planners, (str, type)) else list(planners))
               if isinstance(p, type)]
    names = _names(planners, "planners")
    request = dict(scenarios=_names(scenarios, "scenarios"), planners=names, trials=int(trials),
                   threads=0 if threads is None else int(threads), seed=int(seed), out=os.fspath(out),
                   resume=bool(resume), params=_param_items(params), set=_settings(set),
                   shard=shard or "", progress=bool(progress))
    if not isinstance(processes, int) or isinstance(processes, bool) or not 1 <= processes <= 1024:
        raise InputError(f"processes {processes!r}: expected an integer in [1, 1024]")
    if processes == 1:
        return _porca._run_bench(**request)
    if shard:
        raise InputError("bench: shard and processes > 1 exclude each other (processes runs the shards itself)")
    return _bench_processes(request, classes, processes)


def _manifest_status(directory: str) -> str | None:
    import json
    try:
        with open(os.path.join(directory, "manifest.json"), encoding="utf-8") as f:
            return json.load(f).get("status")
    except (OSError, ValueError):
        return None


def _bench_processes(request: dict, classes: list, processes: int) -> dict:
    out = request["out"]
    shards_dir = out.rstrip("/") + ".shards"
    resume = request["resume"]
    if resume and _manifest_status(out) == "complete" and not os.path.isdir(shards_dir):
        return _porca._run_bench(**request)  # nothing left to run: the summary again
    if not resume:
        for d in (out, shards_dir):
            if os.path.isdir(d) and os.listdir(d):
                raise InputError(f"out {d}: directory is not empty (resume=True to continue the run in it, "
                                 f"or a new directory)")
    os.makedirs(shards_dir, exist_ok=True)
    dirs = [os.path.join(shards_dir, f"{k}-of-{processes}") for k in range(1, processes + 1)]
    jobs = []
    for k, d in enumerate(dirs, 1):
        r = dict(request, out=d, shard=f"{k}/{processes}", threads=request["threads"] or 1,
                 resume=resume and os.path.isfile(os.path.join(d, "manifest.json")),
                 progress=request["progress"] and k == 1)
        jobs.append(r)
    context = multiprocessing.get_context("spawn")  # never fork a process that holds OpenMP threads
    with concurrent.futures.ProcessPoolExecutor(max_workers=processes, mp_context=context) as pool:
        futures = [pool.submit(_shard_worker, r, classes) for r in jobs]
        for f in futures:
            f.result()  # the first shard's error, as raised there
    merging = resume and os.path.isdir(out) and bool(os.listdir(out))
    summary = _porca._merge(dirs, out, request["progress"], merging)
    shutil.rmtree(shards_dir)
    return summary


def merge(dirs: Sequence[str], out: str, resume: bool = False, progress: bool = True,
          planners: Iterable[type] = ()) -> dict:
    """``porca merge`` from Python: joins the shard directories of one plan into ``out``. Python
    planner classes of the run must be given in ``planners`` (or registered before)."""
    for cls in planners:
        register_planner(cls)
    return _porca._merge([os.fspath(d) for d in dirs], os.fspath(out), bool(progress), bool(resume))
