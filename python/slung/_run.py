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

from ._files import NotASlungFile, check_global_heaps, check_regular_file, reading, short  # noqa: E402

# Root attributes Slung writes as text (slung_version always, the others when known).
_TEXT_ATTRS = ("slung_version", "git_sha", "experiment", "status", "command_line", "plant_formulation")
# A dataset may declare at most this many times its stored bytes, plus this many.
_MAX_INFLATION = 1100
_UNSTORED_BYTES = 256 << 20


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

    A group or dataset that does not exist raises KeyError; one that exists but
    cannot be read (damaged or crafted) raises NotASlungFile naming it.
    """

    def __init__(self, path):
        self.path = os.fsdecode(path)
        check_regular_file(self.path, "a Slung run file")
        try:
            self._file = h5py.File(self.path, "r")
        except Exception as e:  # noqa: BLE001 - OSError mostly; any error means not HDF5
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: "
                                f"it cannot be opened as HDF5 ({e})") from None
        self._rows = {}
        try:
            check_global_heaps(self.path)  # before the first string is read
            self._read_header()
        except BaseException:
            self._file.close()
            raise

    def _read_header(self):
        with self._reading("the root attributes"):
            self.attrs = {k: _text(v) for k, v in self._file.attrs.items()}
        config = self._node("config")
        if "slung_version" not in self.attrs or not isinstance(config, h5py.Dataset):
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: it has no slung_version "
                                "attribute or no /config dataset (Slung writes both)")
        for name in _TEXT_ATTRS:
            if name in self.attrs and not isinstance(self.attrs[name], str):
                raise NotASlungFile(f"'{self.path}' is not a Slung run file: its {name} attribute "
                                    f"is {short(self.attrs[name])}, not text (Slung writes a string)")
        self.complete = "status" in self.attrs and not self.path.endswith(".partial")
        self.status = self.attrs.get("status", "incomplete") if self.complete else "incomplete"
        self._check_size(config)
        with self._reading("dataset /config"):
            self.config_text = _text(config[()])
        if not isinstance(self.config_text, str):
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: /config is "
                                f"{short(self.config_text)}, not TOML text")
        self._config = None
        if tomllib is not None:
            self._config = self._parse_config()

    def _parse_config(self):
        try:
            return tomllib.loads(self.config_text)
        except tomllib.TOMLDecodeError as e:
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: /config is not valid "
                                f"TOML ({e})") from None

    def _reading(self, what):
        return reading(self.path, what)

    def _node(self, name):
        """The object at /name, or None when a link on its path does not exist.
        (h5py reports a damaged object header as KeyError, and `in` says True
        for it: links are looked up one by one, then the object is opened.)"""
        node = self._file
        for part in filter(None, name.split("/")):
            with self._reading(f"/{name}"):
                exists = isinstance(node, h5py.Group) and node.id.links.exists(part.encode())
            if not exists:
                return None
            node = self._child(node, part)
        return node

    def _child(self, group, key):
        """Opens the member `key` of `group`: a hard link, as Slung writes only
        those (a soft or external link could lead anywhere, a FIFO included)."""
        where = f"{group.name.rstrip('/')}/{key}"
        with self._reading(where):
            link = group.id.links.get_info(key.encode()).type
        if link != h5py.h5l.TYPE_HARD:
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: {where} is a soft or "
                                "external link (Slung writes none)")
        with self._reading(where):
            return group[key]

    def _children(self, group):
        """(name, object) of each member of `group`. (h5py's items() and values()
        give None for a member whose header is damaged: each is opened here.)"""
        with self._reading(f"group {group.name}"):
            keys = list(group.keys())
        return [(key, self._child(group, key)) for key in keys]

    @property
    def config(self):
        """The effective configuration (/config) as a dict."""
        if self._config is None:
            if tomllib is None:
                raise RuntimeError("run.config needs Python >= 3.11 (tomllib); "
                                   "run.config_text has the TOML text")
            self._config = self._parse_config()
        return self._config

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __contains__(self, path):
        return self._node(path.strip("/")) is not None

    def __repr__(self):
        return f"<slung.Run '{self.path}' status={self.status!r}>"

    @property
    def groups(self):
        """Groups with a time axis `t`: "plant", "controller", … ("simbody/plant" … in a compare file)."""
        found, pending, seen = [], [self._file], set()
        while pending:  # a walk of our own, to name a damaged member (h5py's visit does not)
            group = pending.pop()
            for key, obj in self._children(group):
                if isinstance(obj, h5py.Group):
                    with self._reading(f"group {obj.name}"):
                        address = h5py.h5o.get_info(obj.id).addr
                    if address not in seen:  # a group hard-linked into itself is walked once
                        seen.add(address)
                        pending.append(obj)
                elif key == "t" and isinstance(obj, h5py.Dataset) and group.name != "/":
                    found.append(group.name.strip("/"))
        return sorted(found)

    def datasets(self, group):
        """Names of the datasets of `group` other than its time axis."""
        return [k for k, v in self._children(self._group(group))
                if isinstance(v, h5py.Dataset) and k != "t"]

    def _group(self, group):
        name = group.strip("/")
        node = self._node(name)
        if not isinstance(node, h5py.Group):
            raise KeyError(f"'{self.path}' has no group /{name}; groups with a time axis: "
                           f"{', '.join(self.groups)}")
        return node

    def _dataset(self, path):
        name = path.strip("/")
        node = self._node(name)
        if not isinstance(node, h5py.Dataset):
            raise KeyError(f"'{self.path}' has no dataset /{name}")
        return node

    def rows(self, group):
        """Complete rows of `group`: the minimum length over its datasets."""
        name = group.strip("/")
        if name not in self._rows:
            lengths = [v.shape[0] for _, v in self._children(self._group(name))
                       if isinstance(v, h5py.Dataset) and v.shape]
            self._rows[name] = min(lengths) if lengths else 0
        return self._rows[name]

    @property
    def summary(self):
        """The run's `/summary` metrics (written when a sec5 or sec6-* run ends)."""
        node = self._node("summary")
        if node is None:
            raise KeyError(f"'{self.path}' has no /summary (written when a sec5 or sec6-* run "
                           f"ends; status: {self.status})")
        if not isinstance(node, h5py.Group):
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: /summary is not a group "
                                "(Slung writes a group of scalar metrics)")
        return self.metrics("summary")

    def metrics(self, group):
        """The scalar datasets of a group without a time axis, as `Metrics`."""
        name = group.strip("/")
        g = self._node(name)
        if not isinstance(g, h5py.Group):
            raise KeyError(f"'{self.path}' has no group /{name}")
        values, units, description = {}, {}, {}
        for key, dataset in self._children(g):
            with self._reading(f"dataset /{name}/{key}".replace("//", "/")):
                if not isinstance(dataset, h5py.Dataset) or dataset.shape != ():
                    continue
                value = _text(dataset[()])
                values[key] = value if isinstance(value, str) else float(value)
                units[key] = _text(dataset.attrs.get("units", ""))
                description[key] = _text(dataset.attrs.get("description", ""))
        return Metrics(values, units, description)

    def __getitem__(self, path):
        name = path.strip("/")
        node = self._node(name)
        if isinstance(node, h5py.Group):
            with self._reading(f"group /{name}"):
                series = node.id.links.exists(b"t")
            if not series:
                return self.metrics(name)
            raise KeyError(f"'{self.path}': /{name} is a time-series group; read "
                           f"run['{name}/<dataset>'] or run.frame('{name}')")
        dataset = self._dataset(name)
        self._check_size(dataset)
        with self._reading(f"dataset /{name}"):
            values = dataset[()]
            if isinstance(values, bytes):
                return values.decode()
        parent = name.rpartition("/")[0]
        if dataset.shape and parent:
            values = values[: self.rows(parent)]
        return np.asarray(values)

    def _check_size(self, dataset):
        """A dataset's shape is only declared: a tiny file can claim terabytes,
        which reading would allocate. Deflate inflates by at most 1032:1, and
        chunks not yet written (a .partial) read as zeros: past that, refused."""
        with self._reading(f"dataset {dataset.name}"):
            declared, stored = dataset.size * dataset.dtype.itemsize, dataset.id.get_storage_size()
        if declared > _MAX_INFLATION * stored + _UNSTORED_BYTES:
            raise NotASlungFile(f"'{self.path}' is damaged or was not written by Slung: dataset "
                                f"{dataset.name} declares {dataset.shape} {dataset.dtype} "
                                f"({declared} bytes) but stores {stored} bytes")

    def units(self, path):
        """The `units` attribute of a dataset ("" when absent)."""
        dataset = self._dataset(path)
        with self._reading(f"the units of /{path.strip('/')}"):
            return _text(dataset.attrs.get("units", ""))

    def time(self, group):
        """Time axis of `group`, s."""
        name = group.strip("/")
        self._group(name)
        t = self[f"{name}/t"]
        if isinstance(t, str) or t.ndim != 1 or t.dtype.kind not in "fiu":
            what = "text" if isinstance(t, str) else f"{t.dtype} {t.shape}"
            raise NotASlungFile(f"'{self.path}' is not a Slung run file: /{name}/t is {what}; "
                                "a time axis is one column of numbers (s)")
        return t

    def frame(self, group):
        """The group as a pandas DataFrame indexed by t (s): one column per
        component (payload_position_x, quad_quaternion_1_w, cable_tension_1, …).
        df.attrs holds "units", "frame" and "description" dicts by column,
        plus "group" and "path"."""
        name = group.strip("/")
        t = self.time(name)

        def entries():
            for key in self.datasets(name):
                dataset = self._dataset(f"{name}/{key}")
                values = self[f"{name}/{key}"]
                with self._reading(f"the attributes of /{name}/{key}"):
                    attrs = [_text(dataset.attrs.get(a, "")) for a in ("units", "frame", "description")]
                yield key, values, attrs

        items = list(entries())
        with self._reading(f"group /{name} as a table"):
            return build_frame(name, t, items, self.path)


def build_frame(name, t, entries, path):
    """A DataFrame indexed by t from (key, values, [units, frame, description])
    entries; values that are not a time series of t are left out."""
    import pandas as pd

    columns, units, frames, descriptions = {}, {}, {}, {}
    for key, values, attrs in entries:
        if isinstance(values, str) or values.ndim == 0 or values.shape[0] != t.shape[0]:
            continue  # not a time series of this group's axis
        flat = values.reshape(values.shape[0], int(np.prod(values.shape[1:])))  # also 0 rows
        for k, column in enumerate(_component_names(key, values.shape)):
            columns[column] = flat[:, k]
            units[column], frames[column], descriptions[column] = attrs
    df = pd.DataFrame(columns, index=pd.Index(t, name="t"))
    df.attrs.update({"units": units, "frame": frames, "description": descriptions,
                     "group": name, "path": path})
    return df

def load(path):
    """Opens a Slung run file (also a .partial or a `slung compare` file).
    Raises FileNotFoundError when `path` does not exist and NotASlungFile
    (a ValueError) when it is not a readable Slung run file."""
    return Run(path)
