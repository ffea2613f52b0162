"""Campaign directories: DIR/spec.toml, DIR/runs/NNNNN.{toml,h5}, DIR/summary.csv."""
import os

from ._run import Run


def run_path(directory, run):
    """The run file of run number `run`: DIR/runs/NNNNN.h5, or its .partial
    when only that exists."""
    base = os.path.join(os.fspath(directory), "runs", f"{int(run):05d}.h5")
    if not os.path.exists(base) and os.path.exists(base + ".partial"):
        return base + ".partial"
    return base


def _register_accessor(pd):
    if hasattr(pd.DataFrame, "slung"):
        return

    @pd.api.extensions.register_dataframe_accessor("slung")
    class CampaignAccessor:
        """summary.slung.run(n) opens run n; .runs() iterates over every run."""

        def __init__(self, df):
            if "campaign_dir" not in df.attrs:
                raise AttributeError("not a campaign summary (use slung.load_campaign)")
            self._df = df

        @property
        def directory(self):
            return self._df.attrs["campaign_dir"]

        def path(self, run):
            return run_path(self.directory, run)

        def run(self, run):
            path = run_path(self.directory, run)
            if not os.path.exists(path):
                raise FileNotFoundError(f"run {int(run)} of campaign '{self.directory}' has no "
                                        f"file: '{path}' does not exist")
            return Run(path)

        def runs(self):
            for n in self._df["run"]:
                yield int(n), self.run(n)


def load_campaign(directory):
    """summary.csv of a campaign directory as a pandas DataFrame, one row per
    run (columns run, status, seed, the varied keys, the metrics,
    wall_time_s). `df.slung.run(n)` opens run n; df.attrs["campaign_dir"] and
    df.attrs["spec"] (the text of spec.toml, when present) describe it."""
    import pandas as pd

    directory = os.fspath(directory)
    summary = os.path.join(directory, "summary.csv")
    if not os.path.isfile(summary):
        raise FileNotFoundError(f"'{directory}' is not a campaign directory: '{summary}' "
                                "does not exist")
    _register_accessor(pd)
    df = pd.read_csv(summary)
    if "run" not in df.columns:
        raise ValueError(f"'{summary}' has no 'run' column; its columns: {', '.join(df.columns)}")
    df.attrs["campaign_dir"] = directory
    spec = os.path.join(directory, "spec.toml")
    if os.path.isfile(spec):
        with open(spec) as f:
            df.attrs["spec"] = f.read()
    return df
