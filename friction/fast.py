"""F.A.S.T. 3.2b: the runner-ice friction model of Poirier (2011), public API.

One runner (the 3.0b building block, section 4.2): the resistance is the ploughing
force P a (eqs. 4.15-4.19) plus the Couette shear mu_w v / h summed over the contact
(eq. 4.21), where the melt-layer thickness h grows from the quasi-liquid layer
(eq. 4.22) by shear heating and conduction from the runner, and shrinks by slow and
fast conduction into the ice (eq. 4.29) and by squeeze flow (eq. 4.41), floored at the
quasi-liquid layer. A 3.2b sled is one front and one rear runner on parallel tracks:
mu = (sum of resistances) / (sum of normal loads), as the listing does (D.2, p. 208).

Two solvers compute the shear force:

- ``"reference"``: a faithful, numba-compiled port of the D.2 listing on the
  thesis grid (dz = 1e-6 m, dy = 1e-7 m), quirks included (:mod:`friction._reference`).
  Seconds per point; it exists to reproduce the thesis.
- ``"fast"``: the same physics solved to convergence by a better method
  (:mod:`friction._continuum`); use it everywhere else.

Anomalies of the listing are reproduced by default and can be corrected one by one
with the names in :data:`CORRECTIONS` (docs/fast_anomalies.md quantifies each).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from friction import contact, ice

SOLVERS = ("fast", "reference")

#: Named, opt-in corrections of anomalies of the D.2 listing. Default: none (the
#: listing's published behaviour). Each is available in both solvers.
CORRECTIONS: dict[str, str] = {
    "full_width_shear": (
        "(a) the listing sums the Couette shear over one half of the contact width only, "
        "while ploughing and loads cover the whole runner; sum over both halves"
    ),
    "strip_arc_length": (
        "(b) in the second y-loop the strip arc length `sc` keeps the outermost strip's "
        "value; use each strip's own arc length"
    ),
    "first_contact_z0": (
        "(c) `z0[jlast]` is reset at every z step while the contact width does not grow; "
        "set z0 only when a strip first enters the contact"
    ),
    "narrow_contact": (
        "(d) `h[jlast]` is read with jlast = -1 when the contact is narrower than dy; "
        "skip the squeeze term (and the shear of that step) when no strip is in contact"
    ),
    "squeeze_floor": (
        "(e) the squeeze term uses the outermost strip's h before the quasi-liquid floor; "
        "where that h is negative the squeeze thickens the layer. Floor it at qll first"
    ),
    "exact_squeeze": (
        "(f) the listing uses the small-angle form sin(t)/(4 t^3) of eq. 4.41; use the "
        "exact sin(t)/(12 (sin t - (1 - d/rc) t))"
    ),
    "drop_initial_shear": (
        "(g) the listing adds a one-off shear term visc v dy dz / h[0] before the z loop; drop it"
    ),
}

#: The thesis' standard case (listing D.2, pp. 195-197).
STANDARD_FRONT_MASS_KG = 86.0  #: per front runner, 2-man sled (p. 197)
STANDARD_REAR_MASS_KG = 109.0  #: per rear runner, 2-man sled (p. 197)
STANDARD_ROCKER_M = 34.0  #: rocker [m] (p. 197)
STANDARD_CROSS_RADIUS_M = 4.75e-3  #: cross-sectional radius [m] (p. 195)


@dataclass(frozen=True)
class IceConditions:
    """Thermal boundary conditions of the melt layer (listing D.2 defaults).

    Attributes
    ----------
    base_offset_c : float
        T_i - T_b, how much colder the ice base is than its surface [K] (p. 89).
    runner_superheat_c : float
        T_s - T_m, runner temperature above the pressure melting point [K] (p. 90).
    ice_thickness_m : float
        Ice thickness h_ice [m] (p. 89).
    """

    base_offset_c: float = ice.ICE_BASE_OFFSET_C
    runner_superheat_c: float = ice.RUNNER_SUPERHEAT_C
    ice_thickness_m: float = ice.ICE_THICKNESS_M


@dataclass(frozen=True)
class ShearProblem:
    """Everything a shear solver needs, in SI units (temperatures in C).

    Built by :func:`shear_problem`; the solvers in :mod:`friction._reference` and
    :mod:`friction._continuum` take it and a frozenset of correction names, and return
    the Couette shear force of one runner [N].
    """

    speed_m_s: float
    ice_temp_c: float
    hardness_pa: float
    qll_m: float
    melt_temp_c: float
    max_penetration_m: float
    contact_length_m: float
    contact_half_width_m: float
    rocker_m: float
    cross_radius_m: float
    base_temp_c: float
    runner_superheat_c: float
    ice_thickness_m: float


@dataclass(frozen=True)
class RunnerResult:
    """Resistance of one runner (F.A.S.T. 3.0b). Forces in [N], lengths in [m]."""

    normal_load_n: float
    speed_m_s: float
    ice_temp_c: float
    rocker_m: float
    cross_radius_m: float
    plough_force_n: float
    shear_force_n: float
    contact_length_m: float
    contact_half_width_m: float
    max_penetration_m: float
    hardness_pa: float
    solver: str
    corrections: tuple[str, ...] = field(default=())

    @property
    def resistance_n(self) -> float:
        """Total resistance, ploughing plus shear [N]."""
        return self.plough_force_n + self.shear_force_n

    @property
    def mu(self) -> float:
        """Resistance over normal load of this runner alone [-]."""
        return self.resistance_n / self.normal_load_n


@dataclass(frozen=True)
class SledResult:
    """F.A.S.T. 3.2b result for a sled: one front and one rear runner on parallel tracks."""

    front: RunnerResult
    rear: RunnerResult

    @property
    def mu(self) -> float:
        """Coefficient of friction: total resistance / total normal load [-] (p. 96)."""
        return (self.front.resistance_n + self.rear.resistance_n) / (
            self.front.normal_load_n + self.rear.normal_load_n
        )

    @property
    def plough_force_n(self) -> float:
        """Ploughing force of both runners, P (a_f + a_r) [N] (eq. 4.19)."""
        return self.front.plough_force_n + self.rear.plough_force_n

    @property
    def shear_force_front_n(self) -> float:
        """Couette shear force of the front runner [N] (eq. 4.21)."""
        return self.front.shear_force_n

    @property
    def shear_force_rear_n(self) -> float:
        """Couette shear force of the rear runner [N] (eq. 4.21)."""
        return self.rear.shear_force_n

    @property
    def resistance_n(self) -> float:
        """Total resistance of both runners [N]."""
        return self.front.resistance_n + self.rear.resistance_n

    @property
    def contact_length_front_m(self) -> float:
        """Contact length of the front runner [m] (eq. 4.4)."""
        return self.front.contact_length_m

    @property
    def contact_length_rear_m(self) -> float:
        """Contact length of the rear runner [m] (eq. 4.4)."""
        return self.rear.contact_length_m

    @property
    def contact_half_width_front_m(self) -> float:
        """Contact half width of the front runner [m] (eq. 4.5)."""
        return self.front.contact_half_width_m

    @property
    def contact_half_width_rear_m(self) -> float:
        """Contact half width of the rear runner [m] (eq. 4.5)."""
        return self.rear.contact_half_width_m

    def summary(self) -> dict[str, float]:
        """The sled's results under the keys of ``sled friction mu --json`` (SI units)."""
        return {
            "mu": self.mu,
            "plough_force_N": self.plough_force_n,
            "shear_force_front_N": self.shear_force_front_n,
            "shear_force_rear_N": self.shear_force_rear_n,
            "contact_length_front_m": self.contact_length_front_m,
            "contact_length_rear_m": self.contact_length_rear_m,
            "contact_half_width_front_m": self.contact_half_width_front_m,
            "contact_half_width_rear_m": self.contact_half_width_rear_m,
        }


def check_corrections(corrections: Iterable[str]) -> tuple[str, ...]:
    """Return the corrections as a sorted tuple, or raise ``ValueError`` for unknown names."""
    names = tuple(sorted(set(corrections)))
    unknown = [c for c in names if c not in CORRECTIONS]
    if unknown:
        raise ValueError(
            f"unknown correction(s) {', '.join(unknown)}; valid: {', '.join(CORRECTIONS)}"
        )
    return names


def shear_problem(
    normal_load_n: float,
    speed_m_s: float,
    ice_temp_c: float,
    rocker_m: float = STANDARD_ROCKER_M,
    cross_radius_m: float = STANDARD_CROSS_RADIUS_M,
    conditions: IceConditions = IceConditions(),
) -> ShearProblem:
    """Validate the inputs of one runner and derive its contact and thermal quantities.

    Parameters
    ----------
    normal_load_n : float
        Normal force of the runner on the ice [N], > 0.
    speed_m_s : float
        Sliding speed [m/s], > 0.
    ice_temp_c : float
        Ice surface temperature [C], in [-25, -1].
    rocker_m, cross_radius_m : float
        Rocker R and cross-sectional radius rc [m], > 0.
    conditions : IceConditions
        Ice base, runner temperature and ice thickness.

    Raises
    ------
    ValueError
        For any input outside its valid range, or a load so large that the runner
        would sink deeper than its cross-sectional radius.
    """
    load = ice.positive("normal load", normal_load_n, "N")
    v = ice.positive("speed", speed_m_s, "m/s")
    t_i = ice.ICE_TEMP_RANGE.check(ice_temp_c)
    rocker = ice.positive("rocker", rocker_m, "m")
    rc = ice.positive("cross-sectional radius", cross_radius_m, "m")
    hardness = ice.ice_hardness_pa(t_i)
    dmax = contact.max_penetration_m(load, hardness, rocker, rc)
    if dmax >= rc or dmax >= rocker:
        raise ValueError(
            f"normal load {load:g} N sinks the runner {dmax * 1e3:.3g} mm deep, beyond its "
            f"cross-sectional radius {rc * 1e3:g} mm: the contact model (eqs. 4.4-4.9) needs "
            "d_max < rc"
        )
    length = contact.contact_length_m(dmax, rocker)
    return ShearProblem(
        speed_m_s=v,
        ice_temp_c=t_i,
        hardness_pa=hardness,
        qll_m=ice.quasi_liquid_layer_m(t_i),
        melt_temp_c=ice.pressure_melting_point_c(hardness),
        max_penetration_m=dmax,
        contact_length_m=length,
        contact_half_width_m=float(contact.contact_half_width_m(dmax, rc)),
        rocker_m=rocker,
        cross_radius_m=rc,
        base_temp_c=t_i - conditions.base_offset_c,
        runner_superheat_c=conditions.runner_superheat_c,
        ice_thickness_m=conditions.ice_thickness_m,
    )


def plough_force_n(problem: ShearProblem) -> float:
    """Ploughing force of one runner, P a [N].

    Notes
    -----
    Poirier (2011), eqs. 4.15-4.19, p. 86; listing D.2 ``plough_force = HI*A``.
    """
    return problem.hardness_pa * contact.ploughed_area_m2(
        problem.max_penetration_m, problem.cross_radius_m
    )


def _shear_solver(solver: str):
    if solver == "fast":
        from friction._continuum import shear_force_n
    elif solver == "reference":
        from friction._reference import shear_force_n
    else:
        raise ValueError(f"unknown solver {solver!r}; valid: {', '.join(SOLVERS)}")
    return shear_force_n


def runner_resistance(
    normal_load_n: float,
    speed_m_s: float,
    ice_temp_c: float,
    rocker_m: float = STANDARD_ROCKER_M,
    cross_radius_m: float = STANDARD_CROSS_RADIUS_M,
    *,
    solver: str = "fast",
    corrections: Iterable[str] = (),
    conditions: IceConditions = IceConditions(),
) -> RunnerResult:
    """Resistance of one runner sliding on flat ice (F.A.S.T. 3.0b).

    Parameters
    ----------
    normal_load_n : float
        Normal force of the runner on the ice [N], > 0.
    speed_m_s : float
        Sliding speed [m/s], > 0.
    ice_temp_c : float
        Ice surface temperature [C], in [-25, -1].
    rocker_m : float
        Rocker R [m] (default 34 m, p. 197).
    cross_radius_m : float
        Cross-sectional radius rc [m] (default 4.75 mm, p. 195).
    solver : {"fast", "reference"}
        Shear solver (see module docstring).
    corrections : iterable of str
        Names from :data:`CORRECTIONS`; default none (the listing as published).
    conditions : IceConditions
        Thermal boundary conditions (listing defaults).

    Returns
    -------
    RunnerResult

    Notes
    -----
    Poirier (2011), section 4.2, eqs. 4.2-4.41; listing D.2, pp. 188-208.
    """
    names = check_corrections(corrections)
    problem = shear_problem(
        normal_load_n, speed_m_s, ice_temp_c, rocker_m, cross_radius_m, conditions
    )
    shear = _shear_solver(solver)(problem, frozenset(names))
    plough = plough_force_n(problem)
    return RunnerResult(
        normal_load_n=float(normal_load_n),
        speed_m_s=problem.speed_m_s,
        ice_temp_c=problem.ice_temp_c,
        rocker_m=problem.rocker_m,
        cross_radius_m=problem.cross_radius_m,
        plough_force_n=plough,
        shear_force_n=float(shear),
        contact_length_m=problem.contact_length_m,
        contact_half_width_m=problem.contact_half_width_m,
        max_penetration_m=problem.max_penetration_m,
        hardness_pa=problem.hardness_pa,
        solver=solver,
        corrections=names,
    )


def standard_load_n(mass_kg: float) -> float:
    """Normal load of a runner carrying ``mass_kg`` with g as the listing computes it [N]."""
    return mass_kg * ice.gravity(0.0)


def sled_mu(
    ice_temp_c: float,
    speed_m_s: float,
    front_load_n: float | None = None,
    rear_load_n: float | None = None,
    rocker_m: float = STANDARD_ROCKER_M,
    cross_radius_m: float = STANDARD_CROSS_RADIUS_M,
    *,
    solver: str = "fast",
    corrections: Iterable[str] = (),
    conditions: IceConditions = IceConditions(),
    variant: str = "3.2b",
) -> SledResult:
    """Coefficient of friction of a sled: F.A.S.T. 3.2b, front and rear runner on parallel tracks.

    Parameters
    ----------
    ice_temp_c : float
        Ice surface temperature [C], in [-25, -1].
    speed_m_s : float
        Sled speed [m/s], > 0.
    front_load_n, rear_load_n : float, optional
        Normal load of the front and of the rear runner [N]. Default: the thesis'
        86 kg and 109 kg times g at elevation 0 (listing, p. 197).
    rocker_m, cross_radius_m : float
        Runner rocker and cross-sectional radius [m] (both runners).
    solver, corrections, conditions
        As for :func:`runner_resistance`.
    variant : {"3.2b"}
        Model variant.

    Returns
    -------
    SledResult
        ``.mu`` = (F_front + F_rear) / (N_front + N_rear).

    Notes
    -----
    Poirier (2011), section 4.1.4 (p. 81) and listing D.2 (p. 208):
    ``frict_coeff = force_total / down_force_tot``.
    """
    if variant != "3.2b":
        raise ValueError(f"unknown F.A.S.T. variant {variant!r}; valid: 3.2b")
    front = standard_load_n(STANDARD_FRONT_MASS_KG) if front_load_n is None else front_load_n
    rear = standard_load_n(STANDARD_REAR_MASS_KG) if rear_load_n is None else rear_load_n
    kwargs = dict(solver=solver, corrections=corrections, conditions=conditions)
    # Validate both runners before the (possibly slow) solves.
    for load in (front, rear):
        shear_problem(load, speed_m_s, ice_temp_c, rocker_m, cross_radius_m, conditions)
    _shear_solver(solver)
    check_corrections(corrections)
    return SledResult(
        front=runner_resistance(front, speed_m_s, ice_temp_c, rocker_m, cross_radius_m, **kwargs),
        rear=runner_resistance(rear, speed_m_s, ice_temp_c, rocker_m, cross_radius_m, **kwargs),
    )
