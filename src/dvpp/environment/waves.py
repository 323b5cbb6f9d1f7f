"""Sea set-up: dispersion, spectra, directional spreading, seeded realisations (user layer).

Turns a validated ``waves`` scenario block (dvpp.config.scenario_schema.WavesConfig) into the
packed component array of the environment kernel (dvpp.core.waves): one row per component,
(A, omega, k, cos alpha, sin alpha, eps, e^{-2kh}).

* **Dispersion** omega^2 = g k tanh(k h) (thesis eq. 30 for h -> inf), solved by Newton from
  the Eckart / Fenton explicit start; exact to 1e-13 relative.
* **Spectra** (DNV-RP-C205 §3.5.5): Pierson-Moskowitz / Bretschneider
  S_PM(omega) = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega/omega_p)^-4) and JONSWAP
  S_J = A_gamma S_PM gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)), sigma = 0.07
  (omega <= omega_p) or 0.09, A_gamma = 1 - 0.287 ln gamma; or a user table of S(omega)
  [m^2 s/rad] interpolated linearly.
* **Frequency discretisation**: the band holding the spectrum's energy between its 0.1 % and
  99.9 % points (quadrature on a fine grid) is cut into N bins of *equal energy*; each
  component takes a frequency drawn uniformly at random within its bin (seeded) and the
  amplitude A = sqrt(2 m0 / N), m0 the whole spectrum's variance (so the sea's variance is
  exact; the 0.1 % tails are carried by the end bins). The frequencies are irregular, so the
  realisation does not repeat over any run length (a uniform spacing d omega would repeat after
  2 pi / d omega), and every component carries the same energy, so no component is wasted in the
  tails.
* **Directions**: long-crested (spreading 0) along the main direction, or each component's
  direction drawn (seeded) from the cos-2s spreading function
  D(theta) ∝ cos^{2s}((theta - theta_0) / 2) (DNV-RP-C205 §3.5.8.7, Longuet-Higgins), one
  direction per frequency (the single-summation method, which keeps the sea ergodic).
* **Phases** uniform in [0, 2 pi) from numpy's PCG64 generator seeded with ``seed``: the same
  seed gives the same sea, bit for bit.

The main direction is the thesis's mu (0 following seas, 180 deg head seas; positive towards
port, docs/conventions.md) relative to the boat's initial heading psi: the waves propagate
towards alpha = psi + mu in R0.
"""

import hashlib
import math

import numpy as np

from dvpp.core.waves import (N_WAVE_COL, N_WAVE_PAR, WC_A, WC_CX, WC_CY, WC_E2KH, WC_EPS, WC_K,
                             WC_OMEGA, WP_AMAX, WP_CURV, WP_DEPTH, WP_N, WP_RAMP, WP_RATE,
                             WP_K4, WP_K5, WP_RATE_K4, WP_RATE_K5, WP_SEA, WP_SLOPE)

from dvpp.environment.dispersion import group_velocity, wave_number  # noqa: F401 (re-exported)

ENERGY_TAIL = 1e-3  # fraction of the energy left out at each end of the discretised band [-]


def pm_spectrum(omega, hs, tp):
    """Pierson-Moskowitz / Bretschneider S(omega) [m^2 s/rad] for Hs [m], Tp [s]."""
    omega = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    out = np.zeros_like(omega)
    pos = omega > 0.0
    w = omega[pos]
    out[pos] = 5.0 / 16.0 * hs * hs * wp ** 4 * w ** -5.0 * np.exp(-1.25 * (w / wp) ** -4.0)
    return out


def jonswap_spectrum(omega, hs, tp, gamma=3.3):
    """JONSWAP S(omega) [m^2 s/rad] (DNV-RP-C205 eq. 3.5.5.2), A_gamma = 1 - 0.287 ln gamma."""
    omega = np.asarray(omega, dtype=float)
    wp = 2.0 * math.pi / tp
    sigma = np.where(omega <= wp, 0.07, 0.09)
    peak = gamma ** np.exp(-0.5 * ((omega - wp) / (sigma * wp)) ** 2)
    return (1.0 - 0.287 * math.log(gamma)) * pm_spectrum(omega, hs, tp) * peak


def spectrum_function(cfg):
    """S(omega) [m^2 s/rad] callable of a ``waves`` block of kind jonswap, pm or table."""
    if cfg.kind == "jonswap":
        return lambda w: jonswap_spectrum(w, cfg.height, cfg.period, cfg.gamma)
    if cfg.kind == "pm":
        return lambda w: pm_spectrum(w, cfg.height, cfg.period)
    if cfg.kind == "table":
        om = np.asarray(cfg.table.omega, float)
        s = np.asarray(cfg.table.density, float)
        return lambda w: np.interp(w, om, s, left=0.0, right=0.0)
    raise ValueError(f"no spectrum for waves kind {cfg.kind!r}")


def spectral_moment(spectrum, n, w_lo, w_hi, n_grid=20001):
    """m_n = integral of omega^n S(omega) d omega over [w_lo, w_hi] [rad/s] (trapezoid)."""
    w = np.linspace(w_lo, w_hi, n_grid)
    return float(np.trapezoid(w ** n * spectrum(w), w))


def _band(spectrum, w_lo, w_hi, n_grid=40001):
    """Fine grid and cumulative energy of the spectrum over [w_lo, w_hi]."""
    w = np.linspace(w_lo, w_hi, n_grid)
    s = spectrum(w)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))])
    return w, cum


def discretise(spectrum, n, rng, w_lo, w_hi):
    """(omega [rad/s], amplitude [m]) of ``n`` equal-energy components (module doc)."""
    w, cum = _band(spectrum, w_lo, w_hi)
    m0 = cum[-1]
    if not m0 > 0.0:
        raise ValueError("the spectrum has no energy in its frequency range")
    e_lo, e_hi = ENERGY_TAIL * m0, (1.0 - ENERGY_TAIL) * m0
    edges_e = np.linspace(e_lo, e_hi, n + 1)
    edges = np.interp(edges_e, cum, w)
    omega = edges[:-1] + rng.random(n) * np.diff(edges)
    amp = np.full(n, math.sqrt(2.0 * m0 / n))
    return omega, amp


def spreading_directions(s, n, rng, n_grid=2001):
    """``n`` direction offsets [rad] drawn from D ∝ cos^{2s}(theta / 2) on (-pi, pi)."""
    if s <= 0.0:
        return np.zeros(n)
    th = np.linspace(-math.pi, math.pi, n_grid)
    d = np.cos(0.5 * th) ** (2.0 * s)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (d[1:] + d[:-1]) * np.diff(th))])
    cdf /= cdf[-1]
    return np.interp(rng.random(n), cdf, th)


def pack_components(amp, omega, alpha, eps, depth=math.inf, g=9.81):
    """The kernel's (N_WAVE_COL, n) component array (one column per component) from
    amplitudes [m], frequencies [rad/s], propagation directions alpha [rad, R0] and phases
    [rad]."""
    n = len(amp)
    wave = np.zeros((N_WAVE_COL, n))
    for j in range(n):
        k = wave_number(omega[j], depth, g)
        wave[WC_A, j] = amp[j]
        wave[WC_OMEGA, j] = omega[j]
        wave[WC_K, j] = k
        wave[WC_CX, j] = math.cos(alpha[j])
        wave[WC_CY, j] = math.sin(alpha[j])
        wave[WC_EPS, j] = eps[j]
        wave[WC_E2KH, j] = 0.0 if math.isinf(depth) else math.exp(-2.0 * k * depth)
    return wave


def wave_parameters(wave, n, depth=math.inf, ramp=0.0):
    """The kernel's (N_WAVE_PAR,) parameter row for the first ``n`` columns of ``wave``."""
    par = np.zeros(N_WAVE_PAR)
    par[WP_DEPTH] = depth
    par[WP_RAMP] = ramp
    par[WP_N] = n
    par[WP_AMAX] = float(np.abs(wave[WC_A, :n]).sum()) if n else 0.0
    par[WP_SLOPE] = float(np.abs(wave[WC_A, :n] * wave[WC_K, :n]).sum()) if n else 0.0
    par[WP_CURV] = float(np.abs(wave[WC_A, :n] * wave[WC_K, :n] ** 2).sum()) if n else 0.0
    par[WP_RATE] = float(np.abs(wave[WC_A, :n] * wave[WC_OMEGA, :n]).sum()) if n else 0.0
    amp, k, om = np.abs(wave[WC_A, :n]), wave[WC_K, :n], wave[WC_OMEGA, :n]
    par[WP_K4] = float(np.sum(amp * k ** 4))
    par[WP_K5] = float(np.sum(amp * k ** 5))
    par[WP_RATE_K4] = float(np.sum(amp * om * k ** 4))
    par[WP_RATE_K5] = float(np.sum(amp * om * k ** 5))
    par[WP_SEA] = sea_fingerprint(wave[:, :n].T, depth)
    return par


def sea_fingerprint(rows, depth):
    """A 48-bit hash [-] (an exact float) of the component rows and the depth: the probes of
    dvpp.core.waves, kept in a scratch that outlives one sea, are read only in their own."""
    digest = hashlib.blake2b(np.ascontiguousarray(rows, dtype=float).tobytes()
                             + np.float64(depth).tobytes(), digest_size=6).digest()
    return float(int.from_bytes(digest, "little"))


def calm_sea():
    """(wave, wave_par) of calm water: no component table (None, so that the kernels compile
    the sea's code out, dvpp.core.model) and the parameters of no component."""
    return None, wave_parameters(np.zeros((N_WAVE_COL, 1)), 0)


def build_sea(cfg, heading, g=9.81):
    """(wave, wave_par) of a validated ``waves`` block (None: calm) for a boat whose initial
    heading is ``heading`` [rad]."""
    if cfg is None:
        return calm_sea()
    depth = math.inf if cfg.depth is None else cfg.depth
    alpha0 = heading + cfg.direction
    if cfg.kind == "regular":
        wave = pack_components([cfg.amplitude], [2.0 * math.pi / cfg.period], [alpha0],
                               [cfg.phase], depth, g)
        return wave, wave_parameters(wave, 1, depth, cfg.ramp)
    rng = np.random.default_rng(cfg.seed)
    spectrum = spectrum_function(cfg)
    w_lo, w_hi = frequency_range(cfg)
    omega, amp = discretise(spectrum, cfg.components, rng, w_lo, w_hi)
    alpha = alpha0 + spreading_directions(cfg.spreading, cfg.components, rng)
    eps = rng.random(cfg.components) * 2.0 * math.pi
    wave = pack_components(amp, omega, alpha, eps, depth, g)
    return wave, wave_parameters(wave, cfg.components, depth, cfg.ramp)


def frequency_range(cfg):
    """[omega_lo, omega_hi] [rad/s] searched for the spectrum's energy."""
    if cfg.kind == "table":
        return float(cfg.table.omega[0]), float(cfg.table.omega[-1])
    wp = 2.0 * math.pi / cfg.period
    return 0.2 * wp, 8.0 * wp
