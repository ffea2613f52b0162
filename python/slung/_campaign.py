"""Campaign directories: DIR/spec.toml, DIR/runs/NNNNN.{toml,h5}, DIR/summary.csv."""
import csv
import os
import stat

from ._files import NotASlungFile, check_regular_file, kind, short
from ._run import Run

_COLUMNS = ("run", "status")  # summary.csv always starts with them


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
        """summary.slung.run(n) opens run n; .runs() iterates over every run.
        A run number that is not a row of the frame raises KeyError."""

        def __init__(self, df):
            if "campaign_dir" not in df.attrs or "run" not in df.columns:
                raise AttributeError("not a campaign summary with a 'run' column "
                                     "(use slung.load_campaign)")
            self._df = df

        @property
        def directory(self):
            return self._df.attrs["campaign_dir"]

        def _row(self, run):
            """The frame's row of run number `run`."""
            try:
                found = int(run) == run and (self._df["run"] == int(run)).to_numpy()
            except (TypeError, ValueError, OverflowError):
                found = False
            if found is False or not found.any():
                runs = self._df["run"]
                span = f"{runs.min()} to {runs.max()}, {len(runs)} rows" if len(runs) else "none"
                raise KeyError(f"campaign '{self.directory}' has no run {short(run)} in this "
                               f"summary (its runs: {span})")
            return self._df[found].iloc[0]

        def path(self, run):
            self._row(run)
            return run_path(self.directory, run)

        def run(self, run):
            row = self._row(run)
            path = run_path(self.directory, run)
            if not os.path.lexists(path):
                raise FileNotFoundError(f"run {int(run)} of campaign '{self.directory}' has no "
                                        f"file: '{path}' does not exist (status in "
                                        f"summary.csv: {row['status']})")
            return Run(path)

        def runs(self):
            for n in self._df["run"]:
                yield int(n), self.run(n)


def _check_directory(directory):
    try:
        mode = os.stat(directory).st_mode
    except FileNotFoundError:
        raise FileNotFoundError(f"'{directory}' does not exist") from None
    except OSError as e:
        raise NotASlungFile(f"'{directory}' is not a campaign directory: it cannot be examined "
                            f"({e.strerror})") from e
    if not stat.S_ISDIR(mode):
        kind_text = "a regular file" if stat.S_ISREG(mode) else kind(mode)
        raise NotASlungFile(f"'{directory}' is not a campaign directory: it is {kind_text}")


def _check_fields(summary):
    """Every row has the header's number of fields. (pandas takes a row with
    one field too many for an index, and pads a short row with NaN.)"""
    with open(summary, newline="", encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            raise NotASlungFile(f"'{summary}' is not a campaign summary: it has no header line")
        for column in _COLUMNS:
            if column not in header:
                columns = ", ".join(header)
                columns = columns if len(columns) <= 200 else columns[:197] + "..."
                raise NotASlungFile(f"'{summary}' is not a campaign summary: it has no "
                                    f"'{column}' column; its columns: {columns}")
        for row in reader:
            if row and len(row) != len(header):
                raise NotASlungFile(f"'{summary}' is not a campaign summary: line "
                                    f"{reader.line_num} has {len(row)} fields; its header has "
                                    f"{len(header)}")


def _read_summary(pd, summary):
    check_regular_file(summary, "a campaign summary")
    try:
        _check_fields(summary)
        df = pd.read_csv(summary)
    except NotASlungFile:
        raise
    except Exception as e:  # noqa: BLE001 - csv.Error, UnicodeDecodeError, pandas' ParserError…
        raise NotASlungFile(f"'{summary}' is not a campaign summary: it cannot be read as CSV "
                            f"({type(e).__name__}: {e})") from e
    runs = pd.to_numeric(df["run"], errors="coerce")
    bad = runs.isna() | (runs < 0) | (runs > 2**53) | (runs != runs.round())
    if bad.any():
        k = int(bad.to_numpy().argmax())
        raise NotASlungFile(f"'{summary}' is not a campaign summary: line {k + 2} has run "
                            f"{short(df['run'].iloc[k])}; a run is a whole number 0, 1, 2, ...")
    twice = runs.duplicated()
    if twice.any():
        k = int(twice.to_numpy().argmax())
        raise NotASlungFile(f"'{summary}' is not a campaign summary: run {int(runs.iloc[k])} "
                            f"appears twice (line {k + 2} repeats it)")
    df["run"] = runs.astype("int64")
    return df


def load_campaign(directory):
    """summary.csv of a campaign directory as a pandas DataFrame, one row per
    run (columns run, status, message, seed, the varied keys, the metrics,
    wall_time_s). `df.slung.run(n)` opens run n; df.attrs["campaign_dir"] and
    df.attrs["spec"] (the text of spec.toml, when present) describe it.
    Raises FileNotFoundError when the directory or its summary.csv does not
    exist and NotASlungFile when either is not what Slung writes."""
    import pandas as pd

    directory = os.fspath(directory)
    _check_directory(directory)
    summary = os.path.join(directory, "summary.csv")
    if not os.path.lexists(summary):
        raise FileNotFoundError(f"'{directory}' is not a campaign directory: '{summary}' "
                                "does not exist")
    _register_accessor(pd)
    df = _read_summary(pd, summary)
    df.attrs["campaign_dir"] = directory
    spec = os.path.join(directory, "spec.toml")
    if os.path.lexists(spec):
        check_regular_file(spec, "a campaign spec")
        try:
            with open(spec, encoding="utf-8") as f:
                df.attrs["spec"] = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise NotASlungFile(f"'{spec}' is not a campaign spec: it cannot be read as text "
                                f"({type(e).__name__}: {e})") from e
    return df
