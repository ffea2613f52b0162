"""MemoryRun: a run made by slung.run without `out`, with the interface of slung.load."""
import numpy as np

from ._run import Metrics, build_frame

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover
    tomllib = None


class MemoryRun:
    """A run kept in memory, read like a run file (see slung.Run): `.status`,
    `.config`, `.attrs`, `run["plant/payload_position"]`, `.time(group)`,
    `.frame(group)`, `.summary`, `.groups`, `.datasets(group)`. `.path` is None."""

    path = None
    complete = True

    def __init__(self, record):
        self.attrs = dict(record["attrs"])
        self._datasets = record["datasets"]
        self.status = self.attrs.get("status", "incomplete")
        self.config_text = self._datasets["config"]["value"]
        self._config = None

    @property
    def config(self):
        """The effective configuration (/config) as a dict."""
        if self._config is None:
            self._config = tomllib.loads(self.config_text)
        return self._config

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"<slung.MemoryRun {self.attrs.get('experiment', '')!r} status={self.status!r}>"

    def __contains__(self, path):
        name = path.strip("/")
        return name in self._datasets or any(k.startswith(name + "/") for k in self._datasets)

    @property
    def groups(self):
        """Groups with a time axis `t`: "plant", "controller", …"""
        return sorted(k.rpartition("/")[0] for k in self._datasets if k.endswith("/t")
                      and self._datasets[k]["series"])

    def _members(self, group):
        prefix = group.strip("/") + "/"
        return {k[len(prefix):]: v for k, v in self._datasets.items()
                if k.startswith(prefix) and "/" not in k[len(prefix):]}

    def datasets(self, group):
        """Names of the datasets of `group` other than its time axis."""
        members = self._members(group)
        if not members:
            raise KeyError(f"this run has no group /{group.strip('/')}; groups with a time "
                           f"axis: {', '.join(self.groups)}")
        return sorted(k for k in members if k != "t")

    def rows(self, group):
        """Rows of `group` (every dataset of a finished run has them all)."""
        return len(self.time(group))

    @property
    def summary(self):
        """The run's `/summary` metrics (written when a sec5 or sec6-* run ends)."""
        if not self._members("summary"):
            raise KeyError(f"this run has no /summary (written when a sec5 or sec6-* run ends; "
                           f"status: {self.status})")
        return self.metrics("summary")

    def metrics(self, group):
        """The scalar datasets of a group without a time axis, as `Metrics`."""
        members = self._members(group)
        if not members:
            raise KeyError(f"this run has no group /{group.strip('/')}")
        values, units, description = {}, {}, {}
        for key, d in sorted(members.items()):
            value = d["value"]
            if isinstance(value, str) or value.shape == ():
                values[key] = value if isinstance(value, str) else float(value)
                units[key], description[key] = d["units"], d["description"]
        return Metrics(values, units, description)

    def __getitem__(self, path):
        name = path.strip("/")
        if name not in self._datasets:
            members = self._members(name)
            if members and "t" not in members:
                return self.metrics(name)
            if members:
                raise KeyError(f"/{name} is a time-series group; read run['{name}/<dataset>'] "
                               f"or run.frame('{name}')")
            raise KeyError(f"this run has no dataset /{name}")
        value = self._datasets[name]["value"]
        return value if isinstance(value, str) else np.array(value)

    def units(self, path):
        """The `units` attribute of a dataset ("" when absent)."""
        self[path]
        return self._datasets[path.strip("/")]["units"]

    def time(self, group):
        """Time axis of `group`, s."""
        name = group.strip("/")
        if f"{name}/t" not in self._datasets:
            raise KeyError(f"this run has no group /{name} with a time axis; groups with a time "
                           f"axis: {', '.join(self.groups)}")
        return self[f"{name}/t"]

    def frame(self, group):
        """The group as a pandas DataFrame indexed by t (s), as Run.frame."""
        name = group.strip("/")
        t = self.time(name)
        entries = []
        for key in self.datasets(name):
            d = self._datasets[f"{name}/{key}"]
            entries.append((key, self[f"{name}/{key}"], [d["units"], d["frame"], d["description"]]))
        return build_frame(name, t, entries, None)
