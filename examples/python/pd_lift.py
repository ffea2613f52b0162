#!/usr/bin/python3
"""The pd-lift outer loop (examples/custom_controller, CalcPdLift) in Python
with numpy, flown on sec5 as a slung.OuterLoop.

A PD on the payload pose followed by the Eq. (18) lift allocation, with no
disturbance estimate:
  a_d = sat(v_d_dot - k_p e_p - k_d e_v)               (F_I, |a_d| <= a_max),
  tau_d = -J_p (k_R e_r + k_W w_p)                     (F_P),
  Eq. (18) with Delta_T = -m_p a_d, Delta_R = -tau_d, Delta_perp = 0:
    f_d,j = -a_j (m_p g_I + Delta_T + R_IP E_j Delta_R),  r_j,d = l_j (f_d,j)_xy / |f_d,j|,
  f_v,j = m_j (a_d - g_I) + f_d,j - m_j [k_tip (r_j - r_j,d) + k_tip,v v_j; 0].
The keys and defaults are those of the C++ PdLiftGains ([controller.pd-lift]).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pd_lift.py [--t-final S] [--plant kane]
        [--out FILE.h5] [--compare CPP_RUN.h5 [--tolerance M]] [--set key=value ...]

--compare reads a run of the C++ pd-lift on the same config and prints the
largest payload position difference over the common samples (m); with
--tolerance, a larger difference exits 1.
"""
import argparse
import math
import sys

import numpy as np

import slung

# PdLiftGains (examples/custom_controller/pd_lift_controller.h): per unit mass
# or inertia, so they do not depend on the payload.
GAINS = {
    "k_p_per_s2": 1.0,             # payload position stiffness, 1/s^2
    "k_d_per_s": 1.6,              # payload velocity damping, 1/s
    "max_acceleration_mps2": 3.0,  # limit on |a_d|, m/s^2
    "k_R_per_s2": 4.0,             # payload attitude stiffness, 1/s^2
    "k_W_per_s": 4.0,              # payload rate damping, 1/s
    "k_tip_per_s2": 4.0,           # cable tip stiffness, 1/s^2
    "k_tip_rate_per_s": 4.0,       # cable tip damping, 1/s
}


def attitude_error(R, R_d):
    """e_r = 1/2 vee(R_d^T R - R^T R_d), F_P."""
    S = R_d.T @ R - R.T @ R_d
    return 0.5 * np.array([S[2, 1], S[0, 2], S[1, 0]])


def pd_lift(model, gains, m):
    """One sample of the law: (f_v (N, 3) N F_I, a_d (3,) m/s^2 F_I, e_r (3,),
    f_d (N, 3) N F_I, r_d (N, 2) m F_I x, y)."""
    g_I = model.g_I_mps2
    a_d = m.v_d_dot - gains["k_p_per_s2"] * m.e_p - gains["k_d_per_s"] * m.e_v
    a_norm = math.sqrt(a_d @ a_d)
    if a_norm > gains["max_acceleration_mps2"]:
        a_d = a_d * (gains["max_acceleration_mps2"] / a_norm)
    R = m.payload_rotation
    e_r = attitude_error(R, m.R_d)
    tau_d_P = -model.payload_inertia_P_kgm2 @ (gains["k_R_per_s2"] * e_r + gains["k_W_per_s"] * m.payload_angular_velocity)
    delta_T, delta_R = -model.payload_mass_kg * a_d, -tau_d_P
    n = model.num_quads
    f_v, f_d, r_d = np.empty((n, 3)), np.empty((n, 3)), np.zeros((n, 2))
    for j in range(n):
        f_d[j] = -model.weights[j] * (model.payload_mass_kg * g_I + delta_T + R @ model.E_per_m[j] @ delta_R)
        norm = math.sqrt(f_d[j] @ f_d[j])
        if norm > 0.0:
            r_d[j] = model.cable_length_m[j] * f_d[j, :2] / norm
        m_j = model.quad_mass_kg[j]
        f_v[j] = m_j * (a_d - g_I) + f_d[j]
        f_v[j, :2] -= m_j * (gains["k_tip_per_s2"] * (m.cable_tip[j] - r_d[j])
                             + gains["k_tip_rate_per_s"] * m.cable_tip_velocity[j])
    return f_v, a_d, e_r, f_d, r_d


class PdLift(slung.OuterLoop):
    """pd-lift as a slung.OuterLoop: PdLift(k_p_per_s2=2.0, ...) overrides
    gains by their C++ keys; it flies at the experiment's controller.period_s
    unless period_s is given. Quad yaw commands are 0."""

    def __init__(self, period_s=None, **gains):
        unknown = sorted(set(gains) - set(GAINS))
        if unknown:
            raise TypeError(f"PdLift: unknown gain(s) {', '.join(unknown)}; the keys are {', '.join(GAINS)}")
        for key, value in gains.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
                    or value < 0:
                raise ValueError(f"PdLift: {key} = {value!r}; give a finite number >= 0")
        self.gains = {**GAINS, **{k: float(v) for k, v in gains.items()}}
        self.period_s = period_s

    def update(self, t, m):
        return pd_lift(self.model, self.gains, m)[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-final", type=float, default=None, help="simulated time, s (default: sec5's 100)")
    parser.add_argument("--plant", default="kane", help="simbody or kane (default kane)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a config key, as slung run --set takes it (TOML value)")
    parser.add_argument("--out", help="also write the run to this file")
    parser.add_argument("--force", action="store_true", help="overwrite --out")
    parser.add_argument("--compare", help="a run file of the C++ pd-lift on the same config")
    parser.add_argument("--tolerance", type=float, default=None, metavar="M",
                        help="with --compare: exit 1 when the payload positions differ by more (m)")
    args = parser.parse_args()
    sets = {"plant": args.plant}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--set {item!r}: give KEY=VALUE")
        sets[key] = _toml_value(value)
    run = slung.run("sec5", set=sets, t_final=args.t_final, out=args.out, force=args.force, controller=PdLift())
    e_p = np.linalg.norm(run["controller/position_error"], axis=1)
    print(f"status: {run.status}; |e_p| mean {e_p.mean():.4f} m, max {e_p.max():.4f} m "
          f"over {run.time('controller')[-1]:g} s")
    if args.compare:
        other = slung.load(args.compare)
        x, y = run["plant/payload_position"], other["plant/payload_position"]
        rows = min(len(x), len(y))
        if rows == 0 or not np.array_equal(run.time("plant")[:rows], other.time("plant")[:rows]):
            sys.exit(f"pd_lift.py: {args.compare} has no samples at the times of this run")
        deviation_m = np.abs(x[:rows] - y[:rows]).max()
        print(f"max |x_p - x_p(C++)| over {rows} samples: {deviation_m:.3g} m")
        if args.tolerance is not None and not deviation_m <= args.tolerance:
            print(f"pd_lift.py: the deviation {deviation_m:.3g} m exceeds --tolerance {args.tolerance:g} m",
                  file=sys.stderr)
            return 1
    return 0 if run.status == "ok" else 3


def _toml_value(text):
    """A --set value: a number, a boolean or else the text itself."""
    for convert in (int, float):
        try:
            return convert(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text, text.strip('"'))


if __name__ == "__main__":
    sys.exit(main())
