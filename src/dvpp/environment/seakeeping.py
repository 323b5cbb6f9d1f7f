"""Seakeeping figures of a boat at speed V_b in a regular wave (thesis §II.2.3, §II.3, §II.4.5).

* Wave number k (eq. 30, or finite depth), wavelength lambda = 2 pi / k, phase speed c_w.
* Encounter (eq. 38-40): omega_e = omega - k V_b cos mu (deep water: omega - omega^2 V_b cos mu
  / g), T_e = 2 pi / |omega_e|; omega_e < 0 when the boat overtakes following waves
  (the encounter period is then reported positive, and omega_e keeps its sign).
* delta = zeta_0 |omega_e| / V_b (§II.4.5, the thesis's wave velocity amplitude to boat speed
  ratio that scales the angle-of-attack changes of eq. 63-66; the orbital velocity of linear
  theory is zeta_0 omega e^{kz}, with the wave frequency: docs/models.md §11.4).
* Wave-form parameter gamma = |omega_e| V_b / g (eq. 43) and omega_lim = g / (4 V_b), the
  oscillation frequency at gamma = 1/4 (§II.3.3: 0.159 rad/s at 30 kn).
* Radiated-wave numbers of an oscillating source at omega_e (eq. 48-49):
  k_{1,2} = g / (2 V_b^2) (1 - 2 gamma -+ sqrt(1 - 4 gamma)) (real for gamma <= 1/4 only),
  k_{3,4} = g / (2 V_b^2) (1 + 2 gamma -+ sqrt(1 + 4 gamma)), with their deep-water group
  velocities c_g = 1/2 sqrt(g / k) (eq. 50).
* Admissible domain of eq. 51-52: the wave frequencies omega > 0 at heading mu for which
  |omega - omega^2 V_b cos mu / g| > g / (4 V_b) (gamma > 1/4), as intervals, and the plot of
  Figures 17-18 (gamma against omega at this heading; the admissible (mu, omega) domain).

The radiated-wave relations (eq. 44-52) are deep-water relations of the thesis; with a finite
``depth`` only k, lambda, c_w and omega_e use the finite-depth dispersion.
"""

import math

import numpy as np

from .dispersion import wave_number


def _admissible_intervals(speed, mu, g, w_max=20.0):
    """Intervals [lo, hi] (hi None = unbounded) of omega > 0 where gamma_e > 1/4."""
    a = speed * math.cos(mu) / g
    lim = g / (4.0 * speed)
    roots = []
    for c in (lim, -lim):  # a w^2 - w + c = 0 and a w^2 - w - c = 0
        if abs(a) < 1e-15:
            r = [c]
        else:
            disc = 1.0 - 4.0 * a * c
            r = [] if disc < 0.0 else [(1.0 - math.sqrt(disc)) / (2 * a),
                                       (1.0 + math.sqrt(disc)) / (2 * a)]
        roots += [x for x in r if x > 0.0]
    edges = [0.0] + sorted(set(roots)) + [math.inf]

    def ok(w):
        return abs(w - a * w * w) > lim

    out = []
    for lo, hi in zip(edges, edges[1:]):
        mid = 2.0 * lo + 1.0 if math.isinf(hi) else 0.5 * (lo + hi)
        if ok(mid):
            if out and out[-1][1] == lo:
                out[-1][1] = hi
            else:
                out.append([lo, hi])
    return [[lo, None if math.isinf(hi) else hi] for lo, hi in out]


def seakeeping(speed, period, heading, amplitude, depth=math.inf, g=9.81):
    """The figures of the module doc as a dict (JSON keys of ``dvpp seakeeping --json``).

    ``speed`` V_b [m/s] > 0, ``period`` T [s] > 0, ``heading`` mu [rad] (0 following, pi head
    seas), ``amplitude`` zeta_0 [m], ``depth`` [m] (inf: deep water). ``encounter_period_s``
    is None where omega_e = 0 (the boat rides with the wave: no finite period).
    """
    if not speed > 0.0:
        raise ValueError("speed must be > 0")
    if not period > 0.0:
        raise ValueError("period must be > 0")
    omega = 2.0 * math.pi / period
    k = wave_number(omega, depth, g)
    omega_e = omega - k * speed * math.cos(heading)
    abs_we = abs(omega_e)
    gamma = abs_we * speed / g
    base = g / (2.0 * speed * speed)
    roots = []
    if gamma <= 0.25:
        sq = math.sqrt(1.0 - 4.0 * gamma)
        roots += [base * (1.0 - 2.0 * gamma - sq), base * (1.0 - 2.0 * gamma + sq)]
    sq = math.sqrt(1.0 + 4.0 * gamma)
    roots += [base * (1.0 + 2.0 * gamma - sq), base * (1.0 + 2.0 * gamma + sq)]
    cg = [0.5 * math.sqrt(g / r) if r > 0.0 else None for r in roots]
    return {
        "speed_m_s": speed,
        "period_s": period,
        "heading_rad": heading,
        "amplitude_m": amplitude,
        "depth_m": None if math.isinf(depth) else depth,
        "omega_rad_s": omega,
        "wave_number_rad_m": k,
        "wavelength_m": 2.0 * math.pi / k,
        "phase_speed_m_s": omega / k,
        "omega_e_rad_s": omega_e,
        "encounter_period_s": None if abs_we == 0.0 else 2.0 * math.pi / abs_we,
        "delta": amplitude * abs_we / speed,
        "gamma": gamma,
        "omega_lim_rad_s": g / (4.0 * speed),
        "k_rad_m": roots,
        "group_velocity_m_s": cg,
        "admissible_omega_rad_s": _admissible_intervals(speed, heading, g),
        "wave_slope": amplitude * k,
    }


def plot_domains(speed, heading, path, omega=None, g=9.81):
    """PNG of the eq. 51-52 domains at ``speed`` [m/s] (Figures 17-18): left, gamma_e against
    the wave frequency at ``heading`` [rad] with the 1/4 line; right, the admissible
    (mu, omega) domain, gamma_e > 1/4 shaded. ``omega`` [rad/s] marks the current wave."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    w = np.linspace(1e-3, 1.5, 600)
    mus = np.radians(np.linspace(0.0, 180.0, 361))
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    ge = np.abs(w - w * w * speed * math.cos(heading) / g) * speed / g
    ax1.plot(w, ge, label=f"mu = {math.degrees(heading):.0f} deg")
    ax1.axhline(0.25, color="k", ls="--", lw=0.8, label="gamma = 1/4")
    ax1.fill_between(w, 0, ge.max() * 1.05, where=ge > 0.25, color="tab:green", alpha=0.2,
                     label="admissible (gamma > 1/4)")
    if omega is not None:
        ax1.axvline(omega, color="tab:red", lw=0.8, label="this wave")
    ax1.set_xlabel("wave circular frequency omega [rad/s]")
    ax1.set_ylabel("wave-form parameter gamma_e = |omega_e| V_b / g [-]")
    ax1.set_ylim(0, min(ge.max() * 1.05, 3.0))
    ax1.legend(fontsize=8)
    ax1.set_title("eq. 51 at this heading (cf. thesis Fig. 17)")
    mm, ww = np.meshgrid(mus, w)
    gg = np.abs(ww - ww * ww * speed * np.cos(mm) / g) * speed / g
    ax2.contourf(np.degrees(mm), ww, (gg > 0.25).astype(float), levels=[-0.5, 0.5, 1.5],
                 colors=["white", "tab:green"], alpha=0.4)
    ax2.contour(np.degrees(mm), ww, gg, levels=[0.25], colors="k", linewidths=0.8)
    if omega is not None:
        ax2.plot([math.degrees(heading)], [omega], "o", color="tab:red")
    ax2.set_xlabel("wave angle mu [deg] (0 following, 180 head seas)")
    ax2.set_ylabel("omega [rad/s]")
    ax2.set_title(f"gamma > 1/4 (green) at {speed * 3600 / 1852:.1f} kn (cf. thesis Fig. 18)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
