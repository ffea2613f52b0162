"""Finished run files, as the campaign statistics scripts read them
(scripts/fleet_stats.py, scripts/switch_guard_stats.py)."""
import os
import tomllib

import h5py


def read_finished(path):
    """(status, config as a dict, {/summary metric: value}) of a finished run, or None when the
    file is missing or unreadable, was never closed, or was interrupted (not a result)."""
    if not path or not os.path.exists(path):
        return None
    try:
        with h5py.File(path, "r") as f:
            status = f.attrs.get("status")
            if status is None:
                return None
            status = status.decode() if isinstance(status, bytes) else str(status)
            if status == "interrupted":
                return None
            config = tomllib.loads(f["config"][()].decode())
            summary = {k: float(f["summary"][k][()]) for k in f["summary"]} if "summary" in f else {}
            return status, config, summary
    except OSError:
        return None
