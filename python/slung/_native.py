"""slung.run, slung.rollout, slung.config, slung.experiments: Slung's C++ core
in this process (the slung._core extension, built by scripts/build into
build/python and installed by cmake --install)."""
import json
import math
import os

import numpy as np

from . import _core, _outer_loop
from ._memory import MemoryRun

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover
    tomllib = None


class ConfigError(ValueError):
    """A bad configuration (`slung run` exit 65). `.problems` lists every
    problem, each naming the key, the value and the fix."""

    def __init__(self, message, problems):
        super().__init__(message)
        self.problems = list(problems)


def _toml_value(value, key):
    """`value` as TOML text, as `--set key=value` takes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return repr(v) if math.isfinite(v) else ("nan" if math.isnan(v) else ("inf" if v > 0 else "-inf"))
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string (non-ASCII as \\u escapes)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v, key) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k} = {_toml_value(v, key)}" for k, v in value.items()) + "}"
    raise TypeError(f"set[{key!r}] = {value!r} is a {type(value).__name__}; give a bool, int, "
                    "float, str, list or dict (TOML values)")


def _assignments(set):
    if set is None:
        return []
    if not isinstance(set, dict):
        raise TypeError(f"set must be a dict of config keys, e.g. {{'plant': 'kane'}}; got {set!r}")
    return [f"{key}={_toml_value(value, key)}" for key, value in set.items()]


def _number(value, what):
    if value is None:
        return ""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise TypeError(f"{what} = {value!r}: give a number")
    return _toml_value(value, what)


def _raise_for(result, what):
    """Raises the exception of a non-zero exit code other than 3 (failed runs return)."""
    code, messages = result["code"], result.get("messages", "").strip()
    message = (messages.replace("slung: ", "") or result.get("status")
               or f"{what} ended with exit code {code}")
    if code == 65:
        raise ConfigError(message, result.get("problems", []))
    if code == 64:
        raise ValueError(message)
    if code == 66:
        raise FileNotFoundError(message)
    if code == 73:
        raise FileExistsError(message)
    if code == 74:
        raise OSError(message + (f" (status: {result['status']})" if result.get("status") else ""))
    if code == 71:
        raise MemoryError(message)
    if code in (129, 130, 143):
        raise KeyboardInterrupt(message)
    raise RuntimeError(f"internal error (please report it): {message} {result.get('status', '')}")


def experiments():
    """{name: one-line description} of every experiment, as `slung list`."""
    return dict(_core.experiments())


def config(name, set=None, t_final=None, seed=None, config_file=None):
    """The effective configuration of experiment `name` as a dict, as
    `slung config NAME --set key=value ...` prints it."""
    result = _core.config(name, os.fspath(config_file or ""), _assignments(set),
                          _number(t_final, "t_final"), _number(seed, "seed"))
    if result["code"] != 0:
        _raise_for(result, "config")
    return tomllib.loads(result["text"])


def _call(function, name, **kwargs):
    """The call, recorded as the run's command_line attribute."""
    parts = [repr(name)] + [f"{k}={v!r}" for k, v in kwargs.items() if v is not None and v is not False]
    return f"python: slung.{function}({', '.join(parts)})"


def run(experiment, set=None, t_final=None, seed=None, out=None, force=False, config_file=None,
        controller=None):
    """Runs `experiment` in this process, the GIL released, and returns the run.

    Keys as `slung run` takes them: `set` is a dict of config keys
    ({"plant": "kane", "payload.mass_kg": 1.4}), `t_final` and `seed` are
    --t-final and --seed, `config_file` is --config. With `out`, the run is
    written to that file, as `slung run --out` writes it (`force` overwrites),
    and returned as slung.load(out); without it, it stays in memory (a
    MemoryRun with the same interface).

    A numerical failure returns the run with status "failed: …". A bad
    configuration raises ConfigError (every problem), a missing config_file
    FileNotFoundError, an existing `out` FileExistsError, an I/O error OSError,
    and Ctrl-C KeyboardInterrupt (a file is kept with status "interrupted").

    `controller` (a slung.OuterLoop) flies in place of the experiment's outer
    loop (controller.type), at its period_s; what its update raises ends the
    run and is raised here (slung.OuterLoop tells how).
    """
    command = _call("run", experiment, set=set, t_final=t_final, seed=seed, out=out, force=force,
                    config_file=config_file,
                    controller=None if controller is None else _Name(type(controller).__qualname__))
    assignments, registration = _assignments(set), None
    if controller is not None:
        _check_closed_loop(experiment)
        assignments = _outer_loop.controller_assignments(controller, assignments, "")
        registration = _core.register_outer_loop(controller)
        assignments[-1] = f'controller.type="{registration.name}"'
    try:
        result = _core.run(experiment, os.fspath(config_file or ""), assignments,
                           _number(t_final, "t_final"), _number(seed, "seed"),
                           os.fspath(out or ""), bool(force), command, registration)
    finally:
        if registration is not None:
            registration.unregister()
    if result["code"] not in (0, 3):
        _raise_for(result, f"slung.run({experiment!r})")
    if out:
        from ._run import load
        loaded = load(out)
    else:
        loaded = MemoryRun(result["record"])
    if registration is not None and registration.exception is not None:
        _outer_loop.raise_from_loop(registration, loaded, result["status"], out)
    return loaded


def _check_closed_loop(experiment):
    """ConfigError unless `experiment` has an outer loop (controller.type) to replace."""
    if experiment not in experiments() or "type" in config(experiment).get("controller", {}):
        return  # an unknown name is reported by the run
    closed = [n for n in experiments() if "type" in config(n).get("controller", {})]
    problem = (f"controller=: experiment '{experiment}' has no outer loop (controller.type) to replace; "
               f"fly a slung.OuterLoop in one of: {', '.join(closed)}")
    raise ConfigError(problem, [problem])


class _Name(str):
    """A name shown bare in the recorded call (controller=MyLoop)."""

    def __repr__(self):
        return str(self)


class Rollout:
    """The result of slung.rollout: `.status` (one per run), `.rows` ({dataset:
    rows each run logged}), `rollout[dataset]` (runs × samples × …, NaN past a
    run's end), `.keep` (the kept dataset paths), `.logged` (every dataset the
    first run recorded) and `len(rollout)`."""

    def __init__(self, statuses, rows, data, logged=()):
        self.status = statuses
        self.logged = sorted(logged)
        self.rows = rows
        self._data = data
        self.keep = list(data)

    def __len__(self):
        return len(self.status)

    def __getitem__(self, path):
        name = path.strip("/")
        if name not in self._data:
            raise KeyError(f"dataset '{name}' was not kept; kept: {', '.join(self.keep)}")
        return self._data[name]

    def __repr__(self):
        ok = sum(s == "ok" for s in self.status)
        return f"<slung.Rollout {len(self)} runs, {ok} ok, keep={self.keep}>"


def _stack(kept, path):
    arrays = [k[path] for k in kept if path in k]
    if isinstance(arrays[0], str):  # /config: one text per run
        return [k.get(path) for k in kept]
    shape = arrays[0].shape
    if not arrays[0].ndim:
        return np.array([k[path] if path in k else np.nan for k in kept], dtype=float)
    samples = max(a.shape[0] for a in arrays)
    out = np.full((len(kept), samples) + shape[1:], np.nan)
    for i, k in enumerate(kept):
        if path in k:
            out[i, : k[path].shape[0]] = k[path]
    return out


# Written by every run whatever log.keep says.
_ALWAYS_WRITTEN = ("config", "summary", "diag")


def _log_keep(keep):
    """The `log.keep` assignment that logs the kept datasets only (each run's
    thread then records nothing else), or None to log everything. "G/t", the
    time of group G, keeps the group when no other signal of G is kept."""
    if "config" in keep:
        return None  # /config must stay as slung.run writes it
    entries = []
    for k in keep:
        group, _, signal = k.partition("/")
        if group in _ALWAYS_WRITTEN:
            continue
        if signal == "t":
            if any(o.partition("/")[0] == group and o.partition("/")[2] not in ("", "t") for o in keep):
                continue
            k = group
        if k not in entries:
            entries.append(k)
    return "log.keep=[" + ", ".join(_toml_value(e, "keep") for e in entries) + "]"


def rollout(experiment, configs, threads=None, keep=("plant/t", "plant/payload_position")):
    """Runs `experiment` once per dict of config keys in `configs` (as `set`
    takes them), in C++ threads of this process, the GIL released, each run
    in memory (no file). `threads` defaults to the number of CPUs. `keep`
    names the datasets returned ("plant/payload_position", "summary/max_tension_N");
    each run logs those only (log.keep, unless its config sets log.keep).

    Each run equals slung.run of the same config bit for bit. A bad config
    raises ConfigError naming its run; Ctrl-C raises KeyboardInterrupt."""
    keep = [k.strip("/") for k in ([keep] if isinstance(keep, str) else keep)]
    selection = _log_keep(keep)
    assignments = [_assignments(c) + ([] if selection is None or "log.keep" in c else [selection])
                   for c in configs]
    threads = (os.cpu_count() or 1) if threads is None else threads
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise ValueError(f"threads = {threads!r}: give a positive number of threads")
    command = _call("rollout", experiment)
    result = _core.rollout(experiment, assignments, keep, min(threads, max(1, len(configs))), command)
    if result["code"] != 0:
        result["messages"] = f"run {result['run']} of the rollout: " + result["messages"]
        _raise_for(result, "slung.rollout")
    for code, status in zip(result["codes"], result["statuses"]):
        if code not in (0, 3):
            _raise_for({"code": code, "status": status, "messages": status}, "slung.rollout")
    kept = result["kept"]
    missing = [k for k in keep if not any(k in run for run in kept)]
    if kept and missing:
        available = result["available"]
        if selection is not None:  # the runs logged the selection only: list what a full log has
            probe = _core.rollout(experiment, [_assignments(configs[0]) + ["t_final_s=1e-3"]], [], 1, command)
            available = probe.get("available", available)
        raise KeyError(f"no run logged {', '.join(missing)}; datasets: {', '.join(sorted(available))}")
    rows = {k: np.array([run[k].shape[0] if k in run and getattr(run[k], "ndim", 0) else 0 for run in kept])
            for k in keep}
    return Rollout(result["statuses"], rows, {k: _stack(kept, k) for k in keep} if kept else {},
                   result["available"])
