"""tools/plot-run's drawing side: the figures of one run or of several, from plot_run_log's
runs. Every figure: a title with the experiment, its parameters and the paper's figure, the
run's values against the paper's, legends beside or below the axes (never over the data)."""
import json
import math
import os

from plot_run_log import RECOVERY_WINDOW_S

def pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def legend_outside(ax, below=False):
    """Beside the axes (or below them), never over the data."""
    if below:
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.12), borderaxespad=0.0,
                  fontsize="small")
    else:
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                  fontsize="small")


def mark_events(ax, run, label=True):
    """The scoring window's start, the bend change and the fault, as vertical lines."""
    start = getattr(run, "steady_from", None) or getattr(run, "scored_from", None)
    if start is not None and start > run.t_follow:
        ax.axvspan(run.t_follow, start, color="0.85", zorder=0,
                   label="not scored (start-up)" if label else None)
    if getattr(run, "change_s", None) is not None:
        ax.axvline(run.change_s, color="tab:purple", ls="--", lw=1.2,
                   label=f"bend change, t = {run.change_s:g} s" if label else None)
        ax.axvspan(run.change_s, run.change_s + RECOVERY_WINDOW_S, color="tab:purple",
                   alpha=0.08, zorder=0, label="not scored after the change" if label else None)
    if run.t_fault is not None:
        ax.axvline(run.t_fault, color="k", ls=":", lw=1.5,
                   label=f"fault{': ' + run.fault if run.fault else ''}, t = {run.t_fault:.2f} s"
                   if label else None)


def mm(value_m):
    return "—" if value_m is None else f"{1e3 * value_m:.3f} mm"


def vs_paper(label, ours, paper, fmt):
    text = f"{label} {fmt(ours) if ours is not None else 'not scored'}"
    return text + (f" (paper {fmt(paper)})" if paper is not None else "")


def title(fig, head, *lines):
    """The experiment and the paper's figure, its parameters, its values against the paper's.
    The axes keep their place (no tight_layout: it would shrink them to fit the legends); the
    saved image grows to hold the title and the legends (bbox_inches="tight")."""
    text = [head] + [ln for ln in lines if ln]
    fig.subplots_adjust(top=1.0 - 0.1 / fig.get_figheight())
    fig.text(0.0, 1.0 - 0.05 / fig.get_figheight() + 0.22 * len(text) / fig.get_figheight(),
             "\n".join(text), fontsize=9.5, ha="left", va="top", transform=fig.transFigure)


def plot_tracking(plt, run):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 5.6), sharex=True,
                                      gridspec_kw=dict(height_ratios=[3, 2]))
    k = run.kept
    t = k.column(0)
    top.plot(t, k.column(1), "k", lw=1.2, label="desired X_s")
    top.plot(t, k.column(2), "b", lw=0.9, label="actuated X_a")
    if run.has_truth:
        top.plot(t, k.column(3), "r", lw=1.0, label="measured: the linear encoder (simulated)")
        bottom.plot(t, [d - m for d, m in zip(k.column(1), k.column(3))], "r", lw=0.9,
                    label="error X_s − truth")
    ours, paper = run.section("tracking", "peak_error_m"), run.paper.get("peak_error_m")
    if ours is not None and run.has_truth:
        # The peak error is the mean |error| where the desired turns (app::TrackingStatistics).
        rows = k.rows
        turns = [r for a, r, b in zip(rows, rows[1:], rows[2:]) if r[5]
                 and (a[1] < r[1] >= b[1] or a[1] > r[1] <= b[1])]
        bottom.plot([r[0] for r in turns], [r[1] - r[3] for r in turns], "o", color="r", ms=4,
                    label="error where the desired turns")
        for sign in (1, -1):
            bottom.axhline(sign * 1e3 * ours, color="r", ls="--", lw=0.8,
                           label=f"± their mean |error|, this run: {mm(ours)}"
                           if sign > 0 else None)
    if paper is not None:
        for sign in (1, -1):
            bottom.axhline(sign * 1e3 * paper, color="tab:green", ls="-.", lw=1.2,
                           label=f"± paper's peak error: {mm(paper)}" if sign > 0 else None)
    mark_events(top, run)
    mark_events(bottom, run, label=False)
    top.set(ylabel="displacement [mm]")
    bottom.set(xlabel="time [s]", ylabel="error [mm]")
    for ax in (top, bottom):
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    state = run.summary.get("state")
    dead = run.section("tracking", "reversal_dead_input_m")
    values = [vs_paper("peak error", ours, paper, mm),
              vs_paper("reversal dead input", dead, run.paper.get("dead_input_m"), mm)]
    if "note" in run.paper:
        values.append(run.paper["note"])
    if state and state != "following":
        values.append(f"ends in {state}" + (": the paper's run went unstable too"
                                            if run.paper.get("unstable") else ""))
    title(fig, run.headline(), run.params, "; ".join(values))
    return fig


def steady(run, i):
    return [r[i] for r in run.kept.rows if r[5]]


def equal_axes(ax, xs, ys):
    lo, hi = min(min(xs), min(ys)), max(max(xs), max(ys))
    pad = 0.05 * (hi - lo)
    ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], color="0.5", ls="--", lw=1.0,
            label="ideal: y = x")
    ax.set_xlim(lo - pad, hi + pad)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_aspect("equal")


def phase2_lines(ax, run, colour, single):
    """The phase-II fit (0.2·A … 0.8·A, rising) and the paper's slope through its centre."""
    fit = run.phase2
    if not math.isfinite(fit.slope):
        return
    x0, x1 = run.phase2_mm
    # Fitted on the raw reference [m]; the plots' desired is zeroed where following began.
    line = lambda x: 1e3 * (fit.intercept + fit.slope * (1e-3 * x + run.ref0))
    ax.plot([x0, x1], [line(x0), line(x1)], color="k" if single else colour, lw=2.5,
            alpha=0.8 if single else 0.55,
            label=f"phase-II fit: slope {fit.slope:.3f}" if single else None)
    s = run.paper.get("phase2_slope")
    if s is not None:
        xc, yc = 0.5 * (x0 + x1), line(0.5 * (x0 + x1))
        ax.plot([x0, x1], [yc + s * (x0 - xc), yc + s * (x1 - xc)],
                color="tab:green" if single else colour, ls=":", lw=2.2,
                label=f"paper's phase-II slope {s:.4g} (through the fit's centre)"
                if single else None)


def shared_and_own(runs):
    """The parameters all runs share (one line) and each run's own."""
    parts = [r.facets for r in runs]
    common = [p for p in parts[0] if all(p in q for q in parts)]
    own = [", ".join(p for p in q if p not in common) for q in parts]
    return ", ".join(common), own


def proxy(ax, **style):
    ax.plot([], [], **style)


COLOURS = ["tab:red", "tab:blue", "tab:orange", "tab:green", "tab:purple"]


def plot_hysteresis(plt, runs, paper_fig=None, head=None, fits=True):
    single = len(runs) == 1
    fig, ax = plt.subplots(figsize=(8.6, 5.6) if single else (9.6, 6.4))
    common, own = shared_and_own(runs)
    xs_all, ys_all = [], []
    for run, colour, mine in zip(runs, COLOURS, own):
        xs, ys = steady(run, 1), steady(run, 3)
        xs_all += xs
        ys_all += ys
        dead = run.section("tracking", "reversal_dead_input_m")
        slope = run.phase2.slope if math.isfinite(run.phase2.slope) else None
        if single:
            label = "measured: the linear encoder (simulated), after the first cycle"
        elif fits:
            label = f"{run.name}{' (' + mine + ')' if mine else ''}: " + vs_paper(
                "slope", slope, run.paper.get("phase2_slope"), lambda v: f"{v:.3f}")
        else:
            label = f"{run.name}{' (' + mine + ')' if mine else ''}: " + vs_paper(
                "dead input", dead, run.paper.get("dead_input_m"), mm)
        # a comparison's later runs thinner, so that one lying on another still shows
        ax.plot(xs, ys, color=colour, lw=0.9 if single else 2.8 - 0.6 * runs.index(run),
                alpha=1.0 if single else 0.75, label=label)
        if fits:
            phase2_lines(ax, run, colour, single)
        if dead is not None and single:
            y = run.top_measured
            ax.plot([run.top_desired - 1e3 * dead, run.top_desired], [y, y], "k|-", lw=2, ms=10,
                    label=f"phase III dead input, this run: {mm(dead)}")
            paper = run.paper.get("dead_input_m")
            if paper is not None:
                y -= 0.04 * (run.top_desired - min(xs))
                ax.plot([run.top_desired - 1e3 * paper, run.top_desired], [y, y], "|-",
                        color="tab:green", lw=2, ms=10, label=f"paper's dead input: {mm(paper)}")
    if fits and not single:
        proxy(ax, color="0.3", lw=2.5, alpha=0.55, label="thick: the run's phase-II fit")
        proxy(ax, color="0.3", ls=":", lw=2.2, label="dotted: the paper's slope, through it")
    equal_axes(ax, xs_all, ys_all)
    ax.set(xlabel="desired X_s [mm]", ylabel="measured: linear encoder, simulated [mm]")
    ax.grid(True, alpha=0.3)
    legend_outside(ax, below=not single)
    if single:
        r = runs[0]
        title(fig, r.headline("hysteresis"), r.params,
              vs_paper("phase-II slope", r.phase2.slope if math.isfinite(r.phase2.slope) else None,
                       r.paper.get("phase2_slope"), lambda v: f"{v:.3f}"))
    else:
        title(fig, head + (f" — {paper_fig}" if paper_fig else ""), common,
              "phase II: the rising half between 20 % and 80 % of the amplitude" if fits else
              "dead input: the desired travelled back from the top before the tool moves back")
    return fig


def plot_compliance(plt, runs, paper_fig=None, head=None, fits=True):
    single = len(runs) == 1
    fig, ax = plt.subplots(figsize=(8.6, 5.2) if single else (9.6, 5.6))
    common, own = shared_and_own(runs)
    for run, colour, mine in zip(runs, COLOURS, own):
        fs, es = steady(run, 4), [d - m for d, m in zip(steady(run, 1), steady(run, 3))]
        fit = run.compliance
        value = f"{1e3 * fit.slope:.3f} mm/N" if math.isfinite(fit.slope) else "no fit"
        label = ("after the first cycle" if single
                 else f"{run.name}{' (' + mine + ')' if mine else ''}: {value}")
        ax.plot(fs, es, color=colour, lw=0.7, alpha=0.8, label=label)
        if math.isfinite(fit.slope) and fs:
            f0, f1 = min(fs), max(fs)
            # Fitted on the raw reference [m]; the plots' desired is zeroed where following began.
            line = [1e3 * (fit.intercept + fit.slope * f - run.ref0) for f in (f0, f1)]
            ax.plot([f0, f1], line, color="k" if single else colour, lw=2.5,
                    alpha=0.8 if single else 0.55,
                    label=f"least-squares fit: {value}" if single else None)
    if not single:
        proxy(ax, color="0.3", lw=2.5, alpha=0.55, label="thick: the run's least-squares fit")
    ax.set(xlabel="contact force (the encoder's push back) [N]",
           ylabel="desired X_s − measured (linear encoder, simulated) [mm]")
    ax.grid(True, alpha=0.3)
    legend_outside(ax, below=not single)
    if single:
        r = runs[0]
        title(fig, r.headline("compliance"), r.params,
              f"compliance (fit's slope) {1e3 * r.compliance.slope:.3f} mm/N; "
              "the paper gives no number (Fig. 7(f) orders its runs)")
    else:
        title(fig, head + (f" — {paper_fig}" if paper_fig else ""), common,
              "the paper gives no number: its softer K shows the larger displacement per force")
    return fig


def plot_joint(plt, run):
    panels = 3 if run.law else 2
    fig, axes = plt.subplots(panels, 1, figsize=(10, 2.6 * panels + 1.0), sharex=True)
    k = run.kept
    t, j = k.column(0), run.joint
    axes[0].plot(t, k.column(1), "k", lw=1.2, label="reference y_r")
    axes[0].plot(t, k.column(2), "b", lw=0.5, label="command u")
    axes[0].plot(t, k.column(3), "r", lw=0.9, label="output q, simulated truth")
    axes[0].set(ylabel=f"joint {j} [rad]")
    err = axes[1]
    err.plot(t, k.column(4), "r", lw=0.7, label="error q − y_r")
    windows = [("scored", run.scored_from, run.t_end, run.paper.get("p2p_rad"))]
    if run.change_s is not None:
        windows = [("before", run.scored_from, run.change_s, None),
                   ("after", run.change_s + RECOVERY_WINDOW_S, run.t_end,
                    run.paper.get("p2p_after_rad"))]
    for window, t0, t1, paper in windows:
        lo, hi = run.windows[window]
        if not math.isfinite(lo):
            continue
        err.hlines([lo, hi], t0, t1, colors="r", linestyles="--", lw=0.9,
                   label=f"this run's p2p{'' if window == 'scored' else ' ' + window}: "
                         f"{hi - lo:.4f} rad")
        if paper is not None:
            mid = 0.5 * (lo + hi)
            err.hlines([mid - paper / 2, mid + paper / 2], t0, t1, colors="tab:green",
                       linestyles="-.", lw=1.3, label=f"paper's p2p: {paper:.4g} rad (centred)")
    err.set(ylabel="error [rad]")
    if run.law:
        est = axes[2]
        est.plot(t, k.column(5), "g", lw=1.0, label="χ̂")
        est.plot(t, k.column(6), "m", lw=1.0, label="D̂ [rad]")
        c = run.cfg.get("hardware.plant.tendon.slope")[j - 1] if run.cfg else None
        if c:
            est.axhline(1 / c, color="g", ls=":", lw=1.2, label=f"plant's 1/c = {1 / c:.3f}")
        dmax = run.cfg.get("compensation.adaptive.disturbance_max_rad") if run.cfg else None
        if dmax:
            est.axhline(dmax, color="m", ls=":", lw=1.2, label=f"bound Dmax = {dmax:g} rad")
        est.set(ylabel="estimates")
    for i, ax in enumerate(axes):
        mark_events(ax, run, label=(i == 0))
        ax.grid(True, alpha=0.3)
        legend_outside(ax)
    axes[-1].set(xlabel="time [s]")
    p2p = run.section("joint_tracking", "p2p_error_rad")
    mse = run.section("joint_tracking", "mse_rad2")
    paper_mse = run.paper.get("mse_rad2")
    values = [vs_paper("p2p error", p2p, run.paper.get("p2p_rad"), lambda v: f"{v:.4f} rad"),
              f"MSE {mse:.2g} rad²" + (f" (paper {paper_mse[0]:.2g}–{paper_mse[1]:.2g})"
                                       if paper_mse else "") if mse is not None else ""]
    if run.change_s is not None:
        rad = lambda v: f"{v:.4f} rad"
        back = run.section("joint_tracking", "recovery_s")
        values = [vs_paper("p2p before the change",
                           run.section("joint_tracking", "p2p_before_change_rad"), None, rad),
                  vs_paper("from 5 s after it",
                           run.section("joint_tracking", "p2p_after_change_rad"),
                           run.paper.get("p2p_after_rad"), rad),
                  f"back within 20 % after {back:.1f} s" if back is not None else ""]
    title(fig, run.headline(), run.params, "; ".join(v for v in values if v))
    return fig


def save(plt, fig, path, stamp=None):
    meta = {"Software": "teleopd tools/plot-run"}
    if stamp is not None:
        meta["teleopd-figure"] = json.dumps(stamp, sort_keys=True)
    fig.savefig(path, dpi=100, bbox_inches="tight", pad_inches=0.15, metadata=meta)
    plt.close(fig)
    print(f"wrote {os.path.relpath(path)}")


def draw(plt, kind, runs, path, paper_fig=None, head=None, stamp=None):
    fits = paper_fig is None or "7(" in paper_fig  # Fig. 6(d), (g) compare the dead input
    if kind == "tracking":
        fig = plot_tracking(plt, runs[0])
    elif kind == "hysteresis":
        fig = plot_hysteresis(plt, runs, paper_fig, head, fits)
    elif kind == "compliance":
        fig = plot_compliance(plt, runs, paper_fig, head, fits)
    else:
        fig = plot_joint(plt, runs[0])
    save(plt, fig, path, stamp)
