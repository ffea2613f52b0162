"""Checks a `custom_slung run sec5 --set controller.type=pd-lift` file: status
ok, the outer loop's type in /config, the datasets a consumer relies on (the
loop's own and the closed loop's monitors and /summary), finite values, and a
payload that closes on the path."""
import sys

import h5py
import numpy as np

path = sys.argv[1]
f = h5py.File(path, "r")
fail = []
if f.attrs["status"] != "ok":
    fail.append(f"status is {f.attrs['status']!r}, expected 'ok'")
if f.attrs["experiment"] != "sec5":
    fail.append(f"experiment is {f.attrs['experiment']!r}")
if 'type = "pd-lift"' not in f["config"][()].decode():
    fail.append("/config does not say controller.type = \"pd-lift\"")
for name in ["config", "plant/t", "plant/payload_position", "plant/cable_tension",
             "controller/t", "controller/position_error", "controller/virtual_force",
             "controller/equilibrium_lift", "controller/desired_acceleration", "controller/thrust",
             "attitude_tracker/thrust", "attitude_tracker/torque", "estimator/delta_T_hat",
             "summary/max_tension_N"]:
    if name not in f:
        fail.append(f"/{name} is missing")
if fail:
    sys.exit("FAIL: " + "; ".join(fail))
for name in ["plant/payload_position", "controller/position_error", "controller/thrust", "plant/cable_tension"]:
    if not np.all(np.isfinite(f[name][()])):
        fail.append(f"/{name} has non-finite values")
t = f["controller/t"][()]
e = np.linalg.norm(f["controller/position_error"][()], axis=1)
# sec5 starts 7.3 m off the path: the PD closes at a_max = 3 m/s^2 without overshoot.
print(f"t_end = {t[-1]:.2f} s, |e_p| first {e[0]:.3f} m, max {e.max():.3f} m, last {e[-1]:.3f} m")
if t[-1] < 3.99:
    fail.append(f"the controller log ends at {t[-1]} s, expected 4 s")
if e.max() > e[0] + 1e-6:
    fail.append(f"|e_p| grows from {e[0]:.3f} m to {e.max():.3f} m")
if not e[-1] < 0.5 * e[0]:
    fail.append(f"|e_p| at the end {e[-1]:.3f} m is not below half the initial {e[0]:.3f} m")
tension = f["plant/cable_tension"][()]
if not tension.min() > 1.0:
    fail.append(f"a cable went slack or nearly (min tension {tension.min():.3f} N, expected > 1 N)")
if fail:
    sys.exit("FAIL: " + "; ".join(fail))
print("PASS: pd-lift output")
