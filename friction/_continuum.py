"""The ``fast`` shear solver: the continuum limit of the F.A.S.T. 3.2b listing.

The D.2 listing integrates the melt-layer thickness h with explicit Euler on a grid of
dz = 1e-6 m along the contact and dy = 1e-7 m across it (~3e8 cell updates per
runner). This module solves the same equations to convergence with a few hundred
operations per runner.

Method
------
Let s = l/2 - z be the distance from the leading edge of the contact, and s0(y) the
distance at which the contact edge y_e(s) = sqrt(2 rc d(s) - d(s)^2) reaches a strip
at lateral position y. Along each strip the listing's update (eq. 4.29 with the floor
at the quasi-liquid layer, pp. 88-93) is, in the limit dz -> 0,

    dh/ds = a / h - b + c / sqrt(s - s0(y)),   h >= qll,   h(s0) = qll,

with a = mu_w v / (rho_w l_f) (shear heating), b = k_i (T_i - T_b) / (h_ice v rho_w
l_f) (slow conduction to the ice base) and c = [dT_s sqrt(rho_s c_s k_s) - (T_m - T_i)
sqrt(rho_i c_i k_i)] / (rho_w l_f sqrt(pi v)) (conduction from the runner and fast
conduction into the ice). None of a, b, c depends on y, so h(y, s) = H(s - s0(y)) for
ONE universal function H of the time since first contact tau. The solver

1. integrates H in u = sqrt(tau), where the ODE dh/du = 2u (a/h - b) + 2c is smooth,
   with implicit Euler (L-stable: the cold case is stiff) and Richardson extrapolation
   (second order) on a geometrically graded grid. Implicit Euler is exact for the
   similarity solution h = A u, A = c + sqrt(c^2 + 2a), which H follows while b is
   negligible. Where c < 0 the layer is pinned at qll until sqrt(tau*) =
   -c / (a/qll - b) (closed form);
2. gets G(tau) = int_0^tau dtau'/H exactly from the ODE itself: 1/h = (dh/dtau + b -
   c/sqrt(tau)) / a, so G = (H - qll + b tau - 2c sqrt(tau) - Lambda*) / a, Lambda* the
   part lost to the floor while pinned (G = tau/qll there);
3. sums the shear visc v int int sc / h dy ds by Gauss-Legendre quadrature:
   Phi(s) = int_0^{y_e(s)} G(s - s0(y)) dy is computed with the substitution
   s0 = s sin^2(theta), which removes the square-root end-point singularities
   (y_e' ~ s0^-1/2 at the leading edge, G ~ tau^1/2 at the edge of the contact).

The listing's anomalies that survive the continuum limit are reproduced by default:

- (a) the shear covers one half-width (``full_width_shear`` doubles it);
- (b) every strip at a given s carries the arc-length factor of the OUTERMOST strip,
  1/sqrt(1 - y_e(s)^2/rc^2) = rc/(rc - d(s)): shear = visc v [w_e(l) Phi(l) -
  int_0^l w_e'(s) Phi(s) ds] (integration by parts). ``strip_arc_length`` gives each
  strip its own factor rc/(rc - d(s0(y))) inside Phi(l).

The other anomalies are grid artefacts whose effect vanishes as dz, dy -> 0; their
corrections are no-ops here (:data:`GRID_ARTEFACT_CORRECTIONS`, docs/fast_solver.md):

- (c) ``first_contact_z0`` and (d) ``narrow_contact``: both act on one strip of width
  dy, or on steps where the contact is narrower than dy;
- squeeze flow (eq. 4.41) and its corrections (e) ``squeeze_floor`` and
  (f) ``exact_squeeze``: the listing drives it with the thickness of the outermost strip,
  which in the continuum limit is the strip that has just entered the contact, h = qll.
  The resulting thinning, P qll^3 / (8 mu_w v rc d), changes h by less than 1e-6
  relative over the domain; it is neglected;
- (g) ``drop_initial_shear``: the one-off term visc v dy dz / h[0] is O(dy dz).

References
----------
Poirier, L. (2011). *Ice friction in the sport of bobsleigh*. PhD thesis, University
of Calgary. Eqs. 4.4-4.9 (contact), 4.21-4.29 (melt layer), 4.41 (squeeze),
pp. 83-96; listing D.2, pp. 198-207.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from friction import ice

#: Version of this solver's numerics; part of every cache key built on it (friction.table).
SOLVER_VERSION = "continuum-1"

#: Corrections of listing anomalies that are grid artefacts: their effect vanishes in the
#: continuum limit, so they do not change this solver's result (see module docstring).
GRID_ARTEFACT_CORRECTIONS = frozenset(
    {"first_contact_z0", "narrow_contact", "squeeze_floor", "exact_squeeze", "drop_initial_shear"}
)
#: Corrections that change this solver's result.
ACTIVE_CORRECTIONS = frozenset({"full_width_shear", "strip_arc_length"})


@dataclass(frozen=True)
class Resolution:
    """Numerical resolution of the continuum solver.

    Attributes
    ----------
    n_theta : int
        Gauss-Legendre nodes of the quadrature across the contact for Phi(l).
    n_s : int
        Gauss-Legendre nodes along the contact for the arc-length term of anomaly (b).
    n_theta_s : int
        Nodes across the contact for each Phi(s) of that term.
    n_uniform : int
        Number of steps of the melt-layer ODE once its step reaches (u_end - u0)/n_uniform.
    ratio : float
        Growth factor of consecutive ODE steps in the graded part of the grid.
    first_step : float
        First ODE step as a fraction of the transition scale qll / A.
    """

    n_theta: int = 24
    n_s: int = 8
    n_theta_s: int = 12
    n_uniform: int = 48
    ratio: float = 1.25
    first_step: float = 0.125

    def scaled(self, factor: float) -> Resolution:
        """This resolution refined by ``factor`` (> 1 refines) in every direction."""
        return Resolution(
            n_theta=round(self.n_theta * factor),
            n_s=round(self.n_s * factor),
            n_theta_s=round(self.n_theta_s * factor),
            n_uniform=round(self.n_uniform * factor),
            ratio=self.ratio ** (1.0 / factor),
            first_step=self.first_step / factor,
        )


#: Default resolution: converged to better than 1e-4 in the shear force over the
#: acceptance domain (tests/test_fast_solver.py, docs/fast_solver.md).
DEFAULT_RESOLUTION = Resolution()


def _gauss_half_pi(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [0, pi/2]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) * (math.pi / 4.0), w * (math.pi / 4.0)


def _gauss_unit(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [0, 1]."""
    x, w = np.polynomial.legendre.leggauss(n)
    return (x + 1.0) / 2.0, w / 2.0


@njit(cache=True, error_model="numpy")
def _implicit_euler(h0, u1, du, a, b, c):
    """One implicit Euler step of dh/du = 2u (a/h - b) + 2c from h0 to u1 = u0 + du.

    h1 = h0 + du (2 u1 a / h1 - 2 b u1 + 2c) is a quadratic in h1; its positive root.
    """
    bb = h0 + 2.0 * du * (c - b * u1)
    return 0.5 * (bb + math.sqrt(bb * bb + 8.0 * du * u1 * a))


@njit(cache=True, error_model="numpy")
def melt_profile(a, b, c, qll, u_end, n_uniform, ratio, first_step):
    """Universal melt-layer thickness H as a function of u = sqrt(time since first contact).

    Parameters
    ----------
    a : float
        Shear-heating coefficient mu_w v / (rho_w l_f) [m].
    b : float
        Slow-conduction coefficient k_i (T_i - T_b) / (h_ice v rho_w l_f) [-].
    c : float
        Fast-conduction coefficient (runner minus ice) [m^1/2].
    qll : float
        Quasi-liquid layer thickness, the floor and initial value of h [m].
    u_end : float
        Largest u needed, sqrt(contact length) [m^1/2].
    n_uniform : int
        Number of steps at the largest step size.
    ratio, first_step : float
        Growth of the graded steps, and first step over the transition scale qll/A.

    Returns
    -------
    u : ndarray
        Nodes [m^1/2], u[0] = u0 (end of the pinned start), u[-1] >= u_end.
    h : ndarray
        H at the nodes [m].
    slope : ndarray
        dH/du at the nodes [m^1/2].
    u0 : float
        End of the initial interval where h is pinned at qll [m^1/2] (0 if none).
    lam : float
        Lambda*, the integral of the floor's reaction over the pinned interval [m].

    Notes
    -----
    The ODE is eq. 4.29 of Poirier (2011), p. 91, without its squeeze term, in the
    limit dz -> 0 and in the variable u = sqrt(s - s0).
    """
    slack = a / qll - b  # dh/dtau at h = qll, apart from the fast conduction c/sqrt(tau)
    u0 = 0.0
    lam = 0.0
    if c < 0.0:
        u0 = -c / slack if slack > 0.0 else 2.0 * u_end  # pinned for ever if slack <= 0
        u0 = min(u0, 2.0 * u_end)
        lam = -slack * u0 * u0 - 2.0 * c * u0
    big_a = c + math.sqrt(c * c + 2.0 * a)  # similarity slope h = A u
    span = max(u_end - u0, 0.0)
    du_max = max(span / n_uniform, 1e-300)
    du0 = min(first_step * qll / big_a, du_max)
    n_graded = 0
    if du0 < du_max:
        n_graded = math.ceil(math.log(du_max / du0) / math.log(ratio))
    n_max = n_graded + n_uniform + 3
    u = np.empty(n_max)
    h = np.empty(n_max)
    slope = np.empty(n_max)
    u[0] = u0
    h[0] = qll
    slope[0] = max(2.0 * u0 * slack + 2.0 * c, 0.0)
    n = 1
    du = du0
    while u[n - 1] < u_end and n < n_max:
        um = u[n - 1]
        hm = h[n - 1]
        u1 = um + du
        full = _implicit_euler(hm, u1, du, a, b, c)
        half = _implicit_euler(hm, um + 0.5 * du, 0.5 * du, a, b, c)
        half = _implicit_euler(half, u1, 0.5 * du, a, b, c)
        h1 = max(2.0 * half - full, qll)
        u[n] = u1
        h[n] = h1
        slope[n] = 2.0 * u1 * (a / h1 - b) + 2.0 * c
        n += 1
        du = min(du * ratio, du_max)
    return u[:n], h[:n], slope[:n], u0, lam


@njit(cache=True, error_model="numpy")
def _shear_integral(tau, u, h, slope, u0, lam, a, b, c, qll):
    """G(tau) = int_0^tau dtau' / H(tau') [-], from the ODE itself (no quadrature).

    G = tau / qll while pinned (u <= u0), else (H - qll + b tau - 2 c sqrt(tau) - Lambda*)
    / a, with H interpolated by cubic Hermite in u. The shear of one strip of width dy
    that has been in contact for tau is visc v G dy [N].
    """
    uq = math.sqrt(tau)
    if uq <= u0:
        return tau / qll
    # Binary search for the interval u[k] <= uq < u[k+1]; beyond the end, extrapolate.
    lo = 0
    hi = u.shape[0] - 1
    if uq >= u[hi]:
        lo = hi - 1
    else:
        while hi - lo > 1:
            mid = (lo + hi) >> 1
            if u[mid] <= uq:
                lo = mid
            else:
                hi = mid
    k = lo
    du = u[k + 1] - u[k]
    t = (uq - u[k]) / du
    t2 = t * t
    t3 = t2 * t
    hh = (
        (2.0 * t3 - 3.0 * t2 + 1.0) * h[k]
        + (t3 - 2.0 * t2 + t) * du * slope[k]
        + (-2.0 * t3 + 3.0 * t2) * h[k + 1]
        + (t3 - t2) * du * slope[k + 1]
    )
    return (hh - qll + b * tau - 2.0 * c * uq - lam) / a


@njit(cache=True, error_model="numpy")
def _contact_point(s, length, rocker, cross_radius):
    """Penetration d, its slope dd/ds and the contact half width y_e at distance s.

    d(s) = sqrt(R^2 - (l - s)^2) - sqrt(R^2 - l^2) (listing D.2, p. 203, with s = l/2 - z),
    written without cancellation; y_e = sqrt(2 rc d - d^2) (eq. 4.5).
    """
    p = length - s
    q = math.sqrt(rocker * rocker - p * p)
    d = s * (length + p) / (q + math.sqrt(rocker * rocker - length * length))
    dd = p / q
    ye = math.sqrt(d * (2.0 * cross_radius - d))
    return d, dd, ye


@njit(cache=True, error_model="numpy")
def _phi(s, own_arc, xt, wt, u, h, slope, u0, lam, a, b, c, qll, length, rocker, rc):
    """Phi(s) = int_0^{y_e(s)} G(s - s0(y)) [rc/(rc - d(s0)) if own_arc] dy [m].

    With y = y_e(s0) and s0 = s sin^2(theta): dy = y_e'(s0) 2 s sin(theta) cos(theta) dtheta.
    """
    total = 0.0
    for i in range(xt.shape[0]):
        sn = math.sin(xt[i])
        cs = math.cos(xt[i])
        s0 = s * sn * sn
        d, dd, ye = _contact_point(s0, length, rocker, rc)
        dye = (rc - d) * dd / ye  # y_e'(s0)
        g = _shear_integral(s * cs * cs, u, h, slope, u0, lam, a, b, c, qll)
        f = g * dye * 2.0 * s * sn * cs
        if own_arc:
            f *= rc / (rc - d)
        total += wt[i] * f
    return total


@njit(cache=True, error_model="numpy")
def runner_shear_kernel(
    v,
    t_i,
    t_b,
    t_m,
    qll,
    length,
    rocker,
    cross_radius,
    superheat,
    ice_thickness,
    full_width,
    own_arc,
    xt,
    wt,
    xs,
    ws,
    xts,
    wts,
    n_uniform,
    ratio,
    first_step,
):
    """Couette shear force of one runner in the continuum limit of listing D.2 [N].

    Parameters
    ----------
    v : float
        Sliding speed [m/s].
    t_i, t_b, t_m : float
        Ice surface, ice base and pressure-melting temperatures [C].
    qll : float
        Quasi-liquid layer thickness [m] (eq. 4.22).
    length : float
        Contact length l [m] (eq. 4.4).
    rocker, cross_radius : float
        Rocker R and cross-sectional radius rc [m].
    superheat : float
        T_s - T_m [K].
    ice_thickness : float
        Ice thickness [m].
    full_width, own_arc : bool
        Corrections (a) ``full_width_shear`` and (b) ``strip_arc_length``.
    xt, wt : ndarray
        Gauss nodes and weights on [0, pi/2] for Phi(l).
    xs, ws : ndarray
        Gauss nodes and weights on [0, 1] along the contact (anomaly b term).
    xts, wts : ndarray
        Gauss nodes and weights on [0, pi/2] for each Phi(s) of that term.
    n_uniform : int
        ODE steps at the largest step size.
    ratio, first_step : float
        ODE grid grading (see :class:`Resolution`).

    Returns
    -------
    float
        Shear force [N].

    Notes
    -----
    Poirier (2011), eqs. 4.21 and 4.29, pp. 87-91; listing D.2, pp. 202-207.
    """
    rho_w = ice.RHO_WATER
    l_f = ice.L_FUSION
    visc = ice.VISCOSITY_WATER
    a = visc * v / (rho_w * l_f)
    b = ice.K_ICE * (t_i - t_b) / (ice_thickness * v * l_f * rho_w)
    c = (
        superheat * math.sqrt(ice.RHO_STEEL * ice.C_STEEL * ice.K_STEEL)
        - (t_m - t_i) * math.sqrt(ice.K_ICE * ice.RHO_ICE * ice.C_ICE)
    ) / (rho_w * l_f * math.sqrt(v * math.pi))
    u, h, slope, u0, lam = melt_profile(
        a, b, c, qll, math.sqrt(length), n_uniform, ratio, first_step
    )
    rc = cross_radius
    phi_l = _phi(length, own_arc, xt, wt, u, h, slope, u0, lam, a, b, c, qll, length, rocker, rc)
    if own_arc:
        total = phi_l
    else:
        # Anomaly (b): weight w_e(s) = rc / (rc - d(s)) of the outermost strip at each s.
        # int_0^l w_e dPhi = w_e(l) Phi(l) - int_0^l w_e'(s) Phi(s) ds.
        d_l, _, _ = _contact_point(length, length, rocker, rc)
        total = rc / (rc - d_l) * phi_l
        for i in range(xs.shape[0]):
            s = xs[i] * length
            d, dd, _ = _contact_point(s, length, rocker, rc)
            dw = rc * dd / ((rc - d) * (rc - d))
            total -= (
                ws[i]
                * length
                * dw
                * _phi(s, False, xts, wts, u, h, slope, u0, lam, a, b, c, qll, length, rocker, rc)
            )
    shear = visc * v * total
    if full_width:
        shear *= 2.0
    return shear


class _Nodes:
    """Quadrature nodes of one :class:`Resolution`, built once."""

    def __init__(self, res: Resolution):
        self.resolution = res
        self.xt, self.wt = _gauss_half_pi(res.n_theta)
        self.xs, self.ws = _gauss_unit(res.n_s)
        self.xts, self.wts = _gauss_half_pi(res.n_theta_s)


_DEFAULT_NODES = _Nodes(DEFAULT_RESOLUTION)


def _nodes(res: Resolution) -> _Nodes:
    return _DEFAULT_NODES if res == DEFAULT_RESOLUTION else _Nodes(res)


def shear_force_n(problem, corrections: frozenset[str], resolution: Resolution | None = None):
    """Couette shear force of one runner in the continuum limit of listing D.2 [N].

    Parameters
    ----------
    problem : friction.fast.ShearProblem
        The runner's contact and thermal quantities.
    corrections : frozenset of str
        Names from :data:`friction.fast.CORRECTIONS`; those in
        :data:`GRID_ARTEFACT_CORRECTIONS` are no-ops in the continuum limit.
    resolution : Resolution, optional
        Numerical resolution (default :data:`DEFAULT_RESOLUTION`).

    Returns
    -------
    float
        Shear force [N].

    Notes
    -----
    Poirier (2011), eqs. 4.21 and 4.29, pp. 87-91; listing D.2, pp. 202-207. See the
    module docstring for the method.
    """
    nodes = _nodes(resolution or DEFAULT_RESOLUTION)
    res = nodes.resolution
    p = problem
    return runner_shear_kernel(
        p.speed_m_s,
        p.ice_temp_c,
        p.base_temp_c,
        p.melt_temp_c,
        p.qll_m,
        p.contact_length_m,
        p.rocker_m,
        p.cross_radius_m,
        p.runner_superheat_c,
        p.ice_thickness_m,
        "full_width_shear" in corrections,
        "strip_arc_length" in corrections,
        nodes.xt,
        nodes.wt,
        nodes.xs,
        nodes.ws,
        nodes.xts,
        nodes.wts,
        res.n_uniform,
        res.ratio,
        res.first_step,
    )
