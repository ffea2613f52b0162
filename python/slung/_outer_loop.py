"""slung.OuterLoop: an outer loop written in Python, flown by slung.run in
place of the paper's path-following controller (bindings/py_outer_loop.cc is
the C++ side)."""
import math

import numpy as np

_MEASUREMENT_DOC = """
    Plant outputs (through the motion-capture model when lab.mocap is on):
      payload_position (3,) x_p, m, F_I (NED)      payload_velocity (3,) v_p, m/s, F_I
      payload_rotation (3, 3) R_IP (F_P -> F_I)     payload_angular_velocity (3,) w_p, rad/s, F_P
      cable_tip (N, 2) r_j, m, F_I x, y            cable_tip_velocity (N, 2) dr_j/dt, m/s, F_I x, y
      quad_position (N, 3) m, F_I                  quad_velocity (N, 3) m/s, F_I
      quad_quaternion (N, 4) R_Ij as (w, x, y, z)  quad_angular_velocity (N, 3) w_j, rad/s, F_j (FRD)
    UDE estimates (the estimator's last update, one period old):
      delta_T_hat (3,) N, F_I    delta_R_hat (3,) N m, F_P    delta_perp_hat (N, 3) N, F_I
    The path reference (control::Path, on the active segment; it never switches back):
      segment_index (int, 0-based)   e_p (3,) m, F_I    e_v (3,) = v_p - v_d, m/s, F_I
      e_p_dot (3,) m/s, F_I          v_d (3,) m/s, F_I  v_d_dot (3,) m/s^2, F_I
      psi_d (float) payload yaw command, rad    R_d (3, 3) Rz(psi_d)
      e_r (3,) payload attitude error 1/2 vee(R_d^T R - R^T R_d), F_P
"""


class Measurement:
    """What OuterLoop.update receives at each outer sample: numpy arrays
    (copies, yours to keep) named as the datasets of /plant, /estimator and
    /controller.
    """
    __doc__ += _MEASUREMENT_DOC
    __slots__ = ("payload_position", "payload_velocity", "payload_rotation", "payload_angular_velocity",
                 "cable_tip", "cable_tip_velocity", "quad_position", "quad_velocity", "quad_quaternion",
                 "quad_angular_velocity", "delta_T_hat", "delta_R_hat", "delta_perp_hat", "segment_index",
                 "e_p", "e_v", "e_p_dot", "v_d", "v_d_dot", "psi_d", "R_d", "e_r")

    def __repr__(self):
        return (f"<slung.Measurement segment {self.segment_index}, x_p = {self.payload_position}, "
                f"e_p = {self.e_p}>")


class Model:
    """The controller's model of the plant (the config's, as the paper's
    controller sees it), given to OuterLoop.start once before the first update:

      num_quads, period_s (the outer period, s), gravity_mps2, g_I_mps2 (3,) [0, 0, g] F_I (NED)
      payload_mass_kg, payload_inertia_P_kgm2 (3, 3)
      quad_mass_kg (N,), quad_inertia_B_kgm2 (N, 3, 3), cable_length_m (N,), anchor_P_m (N, 3) t_j
      weights (N,) a_j of Eq. (11), E_per_m (N, 3, 3) E_j = t_j^x D^-1 of Eq. (12)
      hover_force_I_N (N, 3) the hover trim -(m_j + a_j m_p) g_I, the command before the first update
    """

    def __init__(self, fields):
        self.__dict__.update(fields)

    def __repr__(self):
        return f"<slung.Model {self.num_quads} quadrotors, payload {self.payload_mass_kg} kg>"


class OuterLoop:
    """An outer loop in Python: subclass it and define update(t, measurement).

        class Hover(slung.OuterLoop):
            def update(self, t, m):
                return self.model.hover_force_I_N      # N x 3, N, F_I

        run = slung.run("sec5", set={"plant": "kane"}, t_final=2, controller=Hover())

    slung.run calls update(t, measurement) at every outer sample t_k = offset +
    k period_s (s) with a Measurement, and the command it returns drives the
    inner loops until the next sample: an (N, 3) array of virtual forces f_v,j
    (N, F_I, NED: what each quad's thrust must produce with gravity's share),
    or a tuple (forces, yaw) with the N quad yaw commands psi_j (rad; 0
    without). Before the first sample the command is the hover trim.

    period_s: None (the default) flies at the experiment's controller.period_s;
    a number sets controller.period_s to it (slung.run raises ConfigError when
    `set` gives controller.period_s another value).

    start(model) is called once, before the first update, with the
    controller's Model; the default keeps it as self.model.

    The rest of the closed loop stays: the UDE (its estimates are in the
    measurement), the attitude trackers, the lab models, the monitors, the
    logs (/controller holds the command and the path report, computed in C++
    from the path) and /summary. An exception in update or start ends the run
    with status "failed: <ExceptionType>: <message> (...)", keeps the file
    written with out=, and is raised to the caller of slung.run with the run
    as its `slung_run` attribute.
    """
    period_s = None

    def start(self, model):
        self.model = model

    def update(self, t, measurement):
        raise NotImplementedError(f"{type(self).__name__}.update(t, measurement) is not defined; "
                                  "subclass slung.OuterLoop and return the (N, 3) force command")

    def _slung_start(self, fields):
        self.start(Model(fields))


def _number_or_none(text):
    try:
        return float(text)
    except ValueError:
        return None


def controller_assignments(controller, assignments, type_name):
    """The `set` assignments of a run of `controller` under `type_name`."""
    if not isinstance(controller, OuterLoop):
        raise TypeError(f"controller = {controller!r}: give an instance of a slung.OuterLoop subclass")
    out = [a for a in assignments]
    period = controller.period_s
    if period is not None:
        if isinstance(period, bool) or not isinstance(period, (int, float, np.integer, np.floating)) \
                or not math.isfinite(period) or period <= 0:
            raise ValueError(f"{type(controller).__name__}.period_s = {period!r}: give a period > 0 in "
                             "seconds, or None for the experiment's controller.period_s")
        for a in assignments:
            key, _, value = a.partition("=")
            if key.strip() == "controller.period_s" and _number_or_none(value) != float(period):
                from ._native import ConfigError
                problem = (f"controller.period_s = {value} (set) but {type(controller).__name__}.period_s = "
                           f"{period!r}: give one of them, or the same value")
                raise ConfigError(problem, [problem])
        out.append(f"controller.period_s={float(period)!r}")
    out.append(f'controller.type="{type_name}"')
    return out


def raise_from_loop(registration, run, status, out):
    """Re-raises what the loop raised, with the run attached."""
    exception = registration.exception
    exception.slung_run = run
    where = f"; the file {out} is kept" if out else ""
    exception.add_note(f"slung.run: the outer loop ended the run, status {status!r}{where}")
    raise exception
