"""Run: one Slung HDF5 run file (see docs/hdf5-layout.md)."""
import os

# A running writer holds its .partial file open; HDF5's file lock would refuse
# readers. Must be set before h5py loads HDF5.
os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")

import h5py  # noqa: E402
import numpy as np  # noqa: E402

try:
    import tomllib  # Python >= 3.11
except ImportError:  # pragma: no cover
    tomllib = None


class NotASlungFile(ValueError):
    """The file is not HDF5, or is HDF5 but was not written by Slung."""


def _text(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.shape == ():
        return _text(value[()])
    if isinstance(value, np.generic):
        return value.item()
    return value


_QUATERNION = ("w", "x", "y", "z")
_VECTOR = ("x", "y", "z")


def _component_names(name, shape):
    """Column names of one dataset of shape (n, ...): vector and quaternion
    components are x, y, z / w, x, y, z; other axes (quadrotors, cables,
    matrix rows) are counted from 1, as the paper counts j."""
    if len(shape) == 1 or (len(shape) == 2 and shape[1] == 1):
        return [name]
    axes = []
    matrix = "rotation" in name
    for k, size in enumerate(shape[1:]):
        last = k == len(shape) - 2
        if last and size == 4 and "quaternion" in name:
            axes.append(_QUATERNION)
        elif last and size in (2, 3) and not matrix and not (len(shape) == 2 and _per_quad(name)):
            axes.append(_VECTOR[:size])
        else:
            axes.append([str(i + 1) for i in range(size)])
    names = [name]
    for labels in axes:
        names = [f"{n}_{label}" for n in names for label in labels]
    return names


def _per_quad(name):
    """(n, N) datasets with one scalar per quadrotor or cable."""
    return name.startswith(("cable_tension", "cable_taut", "lift", "thrust", "equilibrium_lift",
                            "tilt_saturated", "thrust_saturated"))


class Metrics(dict):
    """A group of scalar metrics (`/summary`) as a dict of floats by name.

    `metrics.units[name]` and `metrics.description[name]` hold each metric's
    `units` and `description` attributes ("" when absent). Text scalars stay str.
    """

    def __init__(self, values, units, description):
        super().__init__(values)
        self.units = units
        self.description = description


class Run:
    """A Slung run file, opened read-only.

    `run[path]` returns a dataset as a numpy array ("plant/payload_position" or
    "/plant/payload_position"); for a file that was never closed (a .partial)
    it is cut to the rows every dataset of its group has, as `slung inspect`
    counts them. `run.time(group)` is the group's time axis (s). `run.summary`
    (also `run["summary"]`) holds the run's `/summary` metrics as `Metrics`.
    """

    def __init__(self, path):
        self.path = os.fspath(path)
        try:
            self._file = h5py.File(self.path, "r")
        except OSError as e:
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: "
                                f"it cannot be opened as HDF5 ({e})") from None
        if "slung_version" not in self._file.attrs or "config" not in self._file:
            self._file.close()
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: it has no slung_version "
                                "attribute or no /config dataset (Slung writes both)")
        self.attrs = {k: _text(v) for k, v in self._file.attrs.items()}
        self.complete = "status" in self.attrs and not self.path.endswith(".partial")
        self.status = self.attrs.get("status", "incomplete") if self.complete else "incomplete"
        self.config_text = _text(self._file["config"][()])
        self._config = None
        self._rows = {}

    @property
    def config(self):
        """The effective configuration (/config) as a dict."""
        if self._config is None:
            if tomllib is None:
                raise RuntimeError("run.config needs Python >= 3.11 (tomllib); "
                                   "run.config_text has the TOML text")
            self._config = tomllib.loads(self.config_text)
        return self._config

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __contains__(self, path):
        return path.strip("/") in self._file

    def __repr__(self):
        return f"<slung.Run '{self.path}' status={self.status!r}>"

    @property
    def groups(self):
        """Groups with a time axis `t`: "plant", "controller", … ("simbody/plant" … in a compare file)."""
        found = []
        self._file.visititems(lambda name, obj: found.append(name[:-2])
                              if name.endswith("/t") and isinstance(obj, h5py.Dataset) else None)
        return sorted(found)

    def datasets(self, group):
        """Names of the datasets of `group` other than its time axis."""
        g = self._group(group)
        return [k for k, v in g.items() if isinstance(v, h5py.Dataset) and k != "t"]

    def _group(self, group):
        name = group.strip("/")
        if name not in self._file or not isinstance(self._file[name], h5py.Group):
            raise KeyError(f"'{self.path}' has no group /{name}; groups with a time axis: "
                           f"{', '.join(self.groups)}")
        return self._file[name]

    def rows(self, group):
        """Complete rows of `group`: the minimum length over its datasets."""
        name = group.strip("/")
        if name not in self._rows:
            g = self._group(name)
            lengths = [v.shape[0] for v in g.values() if isinstance(v, h5py.Dataset) and v.shape]
            self._rows[name] = min(lengths) if lengths else 0
        return self._rows[name]

    @property
    def summary(self):
        """The run's `/summary` metrics (written when a sec5 or sec6-* run ends)."""
        if "summary" not in self._file:
            raise KeyError(f"'{self.path}' has no /summary (written when a sec5 or sec6-* run "
                           f"ends; status: {self.status})")
        return self.metrics("summary")

    def metrics(self, group):
        """The scalar datasets of a group without a time axis, as `Metrics`."""
        g = self._file[group.strip("/")] if group.strip("/") in self._file else None
        if not isinstance(g, h5py.Group):
            raise KeyError(f"'{self.path}' has no group /{group.strip('/')}")
        values, units, description = {}, {}, {}
        for key, dataset in g.items():
            if not isinstance(dataset, h5py.Dataset) or dataset.shape != ():
                continue
            value = _text(dataset[()])
            values[key] = value if isinstance(value, str) else float(value)
            units[key] = _text(dataset.attrs.get("units", ""))
            description[key] = _text(dataset.attrs.get("description", ""))
        return Metrics(values, units, description)

    def __getitem__(self, path):
        name = path.strip("/")
        node = self._file.get(name)
        if isinstance(node, h5py.Group) and "t" not in node:
            return self.metrics(name)
        if isinstance(node, h5py.Group):
            raise KeyError(f"'{self.path}': /{name} is a time-series group; read "
                           f"run['{name}/<dataset>'] or run.frame('{name}')")
        if not isinstance(node, h5py.Dataset):
            raise KeyError(f"'{self.path}' has no dataset /{name}")
        dataset = node
        values = dataset[()]
        if isinstance(values, bytes):
            return values.decode()
        parent = name.rpartition("/")[0]
        if dataset.shape and parent:
            values = values[: self.rows(parent)]
        return np.asarray(values)

    def units(self, path):
        """The `units` attribute of a dataset ("" when absent)."""
        return _text(self._file[path.strip("/")].attrs.get("units", ""))

    def time(self, group):
        """Time axis of `group`, s."""
        self._group(group)
        return self[f"{group.strip('/')}/t"]

    def frame(self, group):
        """The group as a pandas DataFrame indexed by t (s): one column per
        component (payload_position_x, quad_quaternion_1_w, cable_tension_1, …).
        df.attrs holds "units", "frame" and "description" dicts by column,
        plus "group" and "path"."""
        import pandas as pd

        name = group.strip("/")
        t = self.time(name)
        columns, units, frames, descriptions = {}, {}, {}, {}
        for key in self.datasets(name):
            dataset = self._file[f"{name}/{key}"]
            values = self[f"{name}/{key}"]
            if values.ndim == 0 or values.shape[0] != t.shape[0]:
                continue  # not a time series of this group's axis
            flat = values.reshape(values.shape[0], -1)
            for k, column in enumerate(_component_names(key, values.shape)):
                columns[column] = flat[:, k]
                units[column] = _text(dataset.attrs.get("units", ""))
                frames[column] = _text(dataset.attrs.get("frame", ""))
                descriptions[column] = _text(dataset.attrs.get("description", ""))
        df = pd.DataFrame(columns, index=pd.Index(t, name="t"))
        df.attrs.update({"units": units, "frame": frames, "description": descriptions,
                         "group": name, "path": self.path})
        return df


def load(path):
    """Opens a Slung run file (also a .partial or a `slung compare` file)."""
    return Run(path)
