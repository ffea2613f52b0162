"""Read Slung run files and campaigns.

    import slung
    run = slung.load("out/sec5.h5")          # also a .partial or a `slung compare` file
    run.status, run.config["t_final_s"], run.attrs["git_sha"]
    x_p = run["plant/payload_position"]      # numpy array, (n, 3), m, F_I
    t = run.time("plant")                    # s
    df = run.frame("plant")                  # pandas DataFrame indexed by t, units in df.attrs
    run.summary["max_path_error_arc_m"]      # /summary metrics: a dict of floats, .units, .description

    summary = slung.load_campaign("campaign/")   # summary.csv as a DataFrame
    run7 = summary.slung.run(7)                  # opens campaign/runs/00007.h5

Errors: a path that does not exist raises FileNotFoundError; a file that is
not a readable Slung run or campaign (not HDF5, truncated, damaged, a
directory or FIFO, a /config that is not TOML, a malformed summary.csv)
raises slung.NotASlungFile (a ValueError) naming the path and the reason; a
group, dataset or campaign run that does not exist raises KeyError.

Pure Python on h5py and numpy; pandas is needed only for frame() and
load_campaign(). Built with Slung (PYTHONPATH=build/python, or installed),
the package also runs experiments in this process:

    run = slung.run("sec5", set={"plant": "kane"}, t_final=5)   # in memory; out="x.h5" writes a file
    slung.experiments(), slung.config("sec5", set={"plant": "kane"})
    r = slung.rollout("sec5", [{"plant": "kane", "payload.mass_kg": m} for m in (1.2, 1.4)],
                      keep=["plant/payload_position"])
    run = slung.run("sec5", controller=MyLoop())   # MyLoop: a slung.OuterLoop subclass
"""
from ._files import NotASlungFile, exit_on_bad_input
from ._run import Metrics, Run, load
from ._campaign import load_campaign, run_path

__all__ = ["load", "load_campaign", "run_path", "Run", "Metrics", "NotASlungFile",
           "exit_on_bad_input"]

# run, rollout, config, experiments: the C++ core, when the package comes from
# build/python or an install (python/ alone holds the loader only).
try:
    from . import _core  # noqa: F401
except ImportError:
    pass
else:
    from ._memory import MemoryRun
    from ._native import ConfigError, Rollout, config, experiments, rollout, run
    from . import env  # slung.env.SlungEnv, slung.env.VectorSlungEnv
    from ._outer_loop import Measurement, Model, OuterLoop

    __all__ += ["run", "rollout", "config", "experiments", "ConfigError", "MemoryRun", "Rollout",
                "OuterLoop", "Measurement", "Model"]
