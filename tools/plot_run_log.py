"""tools/plot-run's reading side: a run's resolved configuration (through `teleopd
--check-config`), what the papers give for it, and its log read row by row into a decimated copy
plus the running sums of the fits the daemon scores, so memory does not grow with the log."""
import csv
import math
import os
import shutil
import subprocess
import sys

import mcap_log

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOLLOWING, FAULT = 2, 3  # the daemon's state values (app::State::kFollowing, kFault)
KEEP = 6000  # rows kept per run, at most twice this: ample for a figure ~900 pixels wide
RECOVERY_WINDOW_S = 5.0  # the joint scorer's p2p_after starts this long after the change


# What the papers give, per experiment. Dental paper (Fig. 6-7, Table II); cable-conduit paper
# (Sec. 3, Fig. 6-7, Table 1). None where the paper gives a figure but no number.
PAPER = {
    "tracking-5mm": dict(fig="dental Fig. 6(a)", peak_error_m=4.18e-3, dead_input_m=2.0449e-3),
    "tracking-5mm-comp": dict(fig="dental Fig. 6(c)", peak_error_m=1.0e-3,
                              dead_input_m=0.2655e-3, phase2_slope=1.9302),
    "tracking-6mm-comp": dict(fig="dental Fig. 6(e)", note="the paper gives no number"),
    "tracking-5mm-slow-comp": dict(fig="dental Fig. 6(f)", note="the paper gives no number"),
    "impedance-d1-k1": dict(fig="dental Fig. 7(a)", phase2_slope=1.5233),
    "impedance-d01-k1": dict(fig="dental Fig. 7(b)", phase2_slope=1.4319),
    "impedance-d005-k05": dict(fig="dental Fig. 7(c)", phase2_slope=0.7865),
    "impedance-d01-k01": dict(fig="dental Fig. 7(d)", unstable=True),
    "adaptive-1dof-none": dict(fig="cable-conduit Fig. 6 (upper)", p2p_rad=0.2669),
    "adaptive-1dof": dict(fig="cable-conduit Fig. 6 (lower)", p2p_rad=0.08743,
                          mse_rad2=(1.96e-4, 2.86e-4)),
    "adaptive-1dof-reconfig": dict(fig="cable-conduit Fig. 7", p2p_after_rad=0.09743),
}


# ---- the run's configuration, as teleopd resolved it ------------------------------------------

def find_teleopd(given=None, tool="teleopd"):
    """The given teleopd, else the one on PATH, else the build's; another tool beside it."""
    if tool != "teleopd":
        given = os.path.join(os.path.dirname(find_teleopd(given)), tool)
    for path in ([given] if given else []) + [shutil.which(tool),
                                              os.path.join(ROOT, "build/release/bin", tool)]:
        if path and os.access(path, os.X_OK):
            return path
    sys.exit(f"plot-run: {tool} not found; build it or pass --teleopd PATH (beside it)")


def parse_resolved(text):
    """`teleopd --check-config`'s YAML (two-space maps, scalars, flow lists) as nested dicts."""
    root, stack = {}, [(-1, None)]
    stack[0] = (-1, root)
    for line in text.splitlines():
        body = line.split(" #", 1)[0].rstrip()
        if not body.strip() or body.lstrip().startswith("#"):
            continue
        indent = len(body) - len(body.lstrip())
        key, _, value = body.strip().partition(":")
        while indent <= stack[-1][0]:
            stack.pop()
        if not value.strip():
            stack[-1][1][key] = {}
            stack.append((indent, stack[-1][1][key]))
        else:
            stack[-1][1][key] = scalar(value.strip())
    return root


def scalar(text):
    if text.startswith("["):
        return [scalar(v.strip()) for v in text.strip("[]").split(",") if v.strip()]
    if text.startswith('"'):
        return text.strip('"')
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


class Config(dict):
    """The resolved configuration; get("a.b.c") reads a nested key (None when absent)."""

    def get(self, dotted, default=None):
        node = self
        for part in dotted.split("."):
            if not isinstance(node, dict) or part not in node:
                return default
            node = node[part]
        return node


def load_config(path, teleopd):
    out = subprocess.run([teleopd, "--config", path, "--check-config"], capture_output=True,
                         text=True)
    if out.returncode != 0:
        sys.exit(f"plot-run: {path}: {out.stderr.strip()}")
    return Config(parse_resolved(out.stdout))


def describe(cfg):
    """The experiment's parameters, as short facets (a comparison names only those that differ)."""
    if cfg is None:
        return []
    mode = cfg.get("compensation.mode")
    if cfg.get("master.space") == "joint":
        j = int(cfg.get("master.joint", 1))
        a, t = cfg.get("compensation.adaptive"), cfg.get("hardware.plant.tendon")
        facets = [f"joint {j}", f"{cfg.get('reference.waveform')} "
                                f"±{cfg.get('reference.amplitude_rad'):g} rad"]
        facets += ([f"adaptive law k = {a['k']:g}, α = {a['alpha']:g}, δ1 = {a['delta1']:g}, "
                    f"δ2 = {a['delta2']:g}, ε = {a['switching_width_rad']:g} rad, "
                    f"Dmax = {a['disturbance_max_rad']:g} rad"] if mode in ("adaptive", "both")
                   else ["no compensation"])
        facets += [f"backlash {t['backlash_rad'][j - 1]:g} rad, slope c = {t['slope'][j - 1]:g}",
                   f"motor lag {cfg.get('hardware.motors.sim.time_constant_s'):g} s"]
        change = cfg.get("hardware.plant.configuration_change")
        if change and change.get("enabled"):
            facets.append(f"bend {t['bend_angle_rad'][j - 1]:.3g} → "
                          f"{change['bend_angle_rad'][j - 1]:.3g} rad at {change['time_s']:g} s"
                          + (f" over {change['duration_s']:g} s" if change.get("duration_s") else ""))
        return facets
    facets = [f"{1e3 * cfg.get('reference.amplitude_m'):g} mm {cfg.get('reference.waveform')}",
              f"{cfg.get('reference.angular_frequency_rad_s'):g} rad/s"]
    if mode in ("static", "both"):
        amp = cfg.get("compensation.amplitude_m")
        axes = cfg.get("compensation.axes") or {}
        on = [a for a in ("x", "y", "z") if axes.get(a, {}).get("enabled")]
        for a in on:  # Eq. 8 per base axis, each with its own table (compensation.axes)
            table = axes[a]["table"]
            rows = table["amplitude_m"]
            row = min(range(len(rows)), key=lambda i: abs(rows[i] - amp))
            sign = "-" if axes[a].get("sign", 1) < 0 else "+"
            facets += [f"Eq. 8 on {sign}{a}, the {1e3 * rows[row]:g} mm row",
                       "k1-k4 " + "/".join(f"{table[k][row]:g}" for k in ("k1", "k2", "k3", "k4"))]
        if cfg.get("compensation.reversal_boost.enabled"):
            facets.append("reversal boost")
    else:
        facets.append("no compensation")
    if cfg.get("impedance.enabled"):
        axis = cfg.get("impedance.axes").index(1.0) if 1.0 in cfg.get("impedance.axes") else 0
        facets += [f"impedance D = {cfg.get('impedance.damping')[axis] / 1e3:g}, "
                   f"K = {cfg.get('impedance.stiffness')[axis] / 1e3:g}",
                   f"M = {cfg.get('impedance.mass')[axis] / 1e3:g} (N, mm, s)"]
    elif mode in ("static", "both"):
        facets.append("no impedance")
    return facets


# ---- reading a log: row by row, a decimated copy kept --------------------------------------

class Decimated:
    """At most 2·KEEP rows at a uniform stride: when full, every other row goes and the stride
    doubles."""

    def __init__(self):
        self.rows, self.stride, self.seen = [], 1, 0

    def add(self, row):
        if self.seen % self.stride == 0:
            self.rows.append(row)
            if len(self.rows) >= 2 * KEEP:
                self.rows, self.stride = self.rows[::2], 2 * self.stride
        self.seen += 1

    def column(self, i):
        return [r[i] for r in self.rows]


class Fit:
    """Least-squares line y = slope·x + intercept from running sums."""

    def __init__(self):
        self.n = self.sx = self.sy = self.sxx = self.sxy = 0.0

    def add(self, x, y, n=1.0, sxx=None, sxy=None):
        self.n += n
        self.sx += x
        self.sy += y
        self.sxx += x * x if sxx is None else sxx
        self.sxy += x * y if sxy is None else sxy

    @property
    def slope(self):
        den = self.n * self.sxx - self.sx * self.sx
        if self.n < 2 or den <= 0:
            return math.nan
        return (self.n * self.sxy - self.sx * self.sy) / den

    @property
    def intercept(self):
        return (self.sy - self.slope * self.sx) / self.n if self.n else math.nan


def rows_of(path):
    """The log's header (name -> index) and its rows, read one at a time: a CSV log, or an MCAP
    recording's /teleop/telemetry rows (mcap_log.py)."""
    if mcap_log.is_mcap(path):
        try:
            names, rows = mcap_log.header_and_rows(path)
        except mcap_log.McapError as e:
            sys.exit(str(e))
        return {name: i for i, name in enumerate(names)}, rows, open(path, "rb")
    f = open(path, newline="")
    reader = csv.reader(f)
    try:
        header = {name: i for i, name in enumerate(next(reader))}
    except StopIteration:
        sys.exit(f"{path}: empty log")
    return header, reader, f


def columns(header, path, names):
    try:
        return [header[n] for n in names]
    except KeyError as e:
        sys.exit(f"{path}: missing column {e}")


class Run:
    """What the figures need from one log, its configuration and its summary."""

    def __init__(self, path, cfg=None, summary=None, name=None):
        self.path, self.cfg, self.summary = path, cfg, summary or {}
        self.name = name or os.path.splitext(os.path.basename(path))[0]
        self.paper = PAPER.get(self.name, {})
        self.facets = describe(cfg)
        self.params = ", ".join(self.facets + ([] if summary else [
            "(no --summary: the daemon's scores not shown)"]))
        self.t_follow = self.t_end = self.t_fault = None
        self.fault = (self.summary.get("faults") or [""])[0].split(" at ")[0]
        self.kept = Decimated()

    def section(self, key, field):
        value = self.summary.get(key, {}).get(field) if self.summary else None
        return value if isinstance(value, (int, float)) else None

    def headline(self, kind="tracking"):
        """The figure's first line: the experiment and the paper's figure it reproduces."""
        fig = self.paper.get("fig")
        if kind == "hysteresis":
            fig = "as dental Fig. 7(e)" if self.cfg and self.cfg.get("impedance.enabled") \
                else "as dental Fig. 6(d)"
        elif kind == "compliance":
            fig = "as dental Fig. 7(f)"
        return f"{self.name}" + (f" — {fig}" if fig else "")


class CartesianRun(Run):
    """Displacements along the reference axis [mm], zeroed where following begins, and the push."""

    def __init__(self, path, cfg=None, summary=None, axis=None, name=None):
        super().__init__(path, cfg, summary, name)
        header, reader, f = rows_of(path)
        names = (["time_s", "state", "reference_m"] + mcap_log.measured_columns(header) +
                 [p + c for p in ("actuated_", "env_f") for c in "xyz"])
        cols = columns(header, path, names)
        axis = axis or (self.summary.get("tracking") or {}).get("axis") or estimate_axis(path)
        n = math.sqrt(sum(c * c for c in axis)) or 1.0
        axis = [c / n for c in axis]
        omega = cfg.get("reference.angular_frequency_rad_s") if cfg else None
        period = 2 * math.pi / omega if omega else 0.0
        self.compliance, bins = Fit(), {}
        self.top_desired = self.top_measured = top_ref = -math.inf
        ref0 = true0 = act0 = None
        previous = None
        with f:
            for row in reader:
                v = [float(row[i]) for i in cols]
                t, state, ref = v[0], int(v[1]), v[2]
                if ref0 is None:
                    if state != FOLLOWING:
                        continue
                    ref0, true0, act0, self.t_follow = ref, v[3:6], v[6:9], t
                    self.steady_from = t + period
                if state == FAULT and self.t_fault is None:
                    self.t_fault = t
                desired = ref - ref0
                along = lambda p, p0: sum(axis[i] * (p[i] - p0[i]) for i in range(3))
                measured = along(v[3:6], true0)
                push = -sum(axis[i] * v[9 + i] for i in range(3))
                steady = state == FOLLOWING and t >= self.steady_from
                self.kept.add((t, 1e3 * desired, 1e3 * along(v[6:9], act0), 1e3 * measured, push,
                               steady))
                if steady and math.isfinite(measured) and math.isfinite(push):
                    # Fig. 7(f)'s compliance and Fig. 7(e)'s phase II as the daemon scores them
                    # (app::ComplianceStatistics): the raw reference, the rising half's samples
                    # binned by 1 µm of desired, so that 0.2·A ≤ desired ≤ 0.8·A can be taken
                    # once A, the largest desired, is known.
                    self.compliance.add(push, ref - measured)
                    if previous is not None and ref > previous:
                        b = bins.setdefault(round(ref * 1e6), [0, 0.0, 0.0, 0.0, 0.0])
                        b[0] += 1
                        b[1] += ref
                        b[2] += measured
                        b[3] += ref * ref
                        b[4] += ref * measured
                    top_ref = max(top_ref, ref)
                    self.top_desired = max(self.top_desired, 1e3 * desired)
                    self.top_measured = max(self.top_measured, 1e3 * measured)
                previous = ref
                self.t_end = t
        if ref0 is None:
            sys.exit(f"{path}: no sample while following")
        self.ref0, amplitude = ref0, top_ref
        self.phase2 = Fit()
        for key, b in bins.items():
            if 0.2 * amplitude <= key * 1e-6 <= 0.8 * amplitude:
                self.phase2.add(b[1], b[2], n=b[0], sxx=b[3], sxy=b[4])
        # phase II's range in the plots' coordinates (desired zeroed where following began) [mm]
        self.phase2_mm = (1e3 * (0.2 * amplitude - ref0), 1e3 * (0.8 * amplitude - ref0))
        self.has_truth = any(math.isfinite(r[3]) for r in self.kept.rows)


def estimate_axis(path):
    """The reference's axis from a first pass: the direction the target moved with the reference."""
    header, reader, f = rows_of(path)
    cols = columns(header, path, ["state", "reference_m"] + ["tool_target_" + c for c in "xyz"])
    acc, zero = [0.0, 0.0, 0.0], None
    with f:
        for row in reader:
            v = [float(row[i]) for i in cols]
            if int(v[0]) != FOLLOWING:
                continue
            zero = zero or v
            for i in range(3):
                acc[i] += (v[1] - zero[1]) * (v[2 + i] - zero[2 + i])
    return acc if any(acc) else [1.0, 0.0, 0.0]


class JointRun(Run):
    """Joint J's reference, command, output and the law's estimates [rad], and the error's extremes
    over the scored windows."""

    def __init__(self, path, joint, cfg=None, summary=None, name=None):
        super().__init__(path, cfg, summary, name)
        self.joint = joint
        header, reader, f = rows_of(path)
        j = str(joint)
        cols = columns(header, path, ["time_s", "state"] + [p + j for p in (
            "q_reference_", "q_target_", "q_true_", "chi_", "d_hat_")])
        settle = cfg.get("hardware.plant.tracking.settle_s", 10.0) if cfg else 0.0
        change = cfg.get("hardware.plant.configuration_change") if cfg else None
        # Scored as the summary scores it: from the end of the bend's move.
        self.change_s = (change["time_s"] + change.get("duration_s", 0.0)
                         if change and change.get("enabled") else None)
        self.law = cfg.get("compensation.mode") in ("adaptive", "both") if cfg else True
        # [min, max] of the error over: the scored window, before the change, after it (+5 s).
        self.windows = {k: [math.inf, -math.inf] for k in ("scored", "before", "after")}
        with f:
            for row in reader:
                v = [float(row[i]) for i in cols]
                t, state = v[0], int(v[1])
                if self.t_follow is None:
                    if state != FOLLOWING:
                        continue
                    self.t_follow = t
                    self.scored_from = t + settle
                if state == FAULT and self.t_fault is None:
                    self.t_fault = t
                error = v[4] - v[2]
                self.kept.add((t, v[2], v[3], v[4], error, v[5], v[6]))
                if state == FOLLOWING and t >= self.scored_from:
                    self.widen("scored", error)
                    if self.change_s is not None:
                        if t < self.change_s:
                            self.widen("before", error)
                        elif t >= self.change_s + RECOVERY_WINDOW_S:
                            self.widen("after", error)
                self.t_end = t
        if self.t_follow is None:
            sys.exit(f"{path}: no sample while following")

    def widen(self, window, error):
        w = self.windows[window]
        w[0], w[1] = min(w[0], error), max(w[1], error)
