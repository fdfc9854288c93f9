"""``sled radar analyze`` and ``sled validate``: radar logs and the validation register.

``sled radar analyze``: friction coefficient and drag from radar logs (Poirier 2011,
ch. 5). ``sled validate``: the register of the thesis' measured results against the
simulator (:mod:`sled.validation`, docs/validation.md).
"""

from __future__ import annotations

import argparse
import math


def register(subparsers) -> None:
    """Add the ``radar`` group (``sled radar analyze``) to the ``sled`` parser."""
    radar = subparsers.add_parser(
        "radar",
        help="analyse radar speed logs (mu and drag, ch. 5)",
        description="Radar speed logs of sleds on straight, constant-slope ice (Poirier 2011, "
        "ch. 5). Log format: docs/radar_format.md.",
    )
    commands = radar.add_subparsers(dest="radar_command", metavar="COMMAND")
    radar.set_defaults(func=lambda args: (radar.print_help(), 2)[1])

    analyze = commands.add_parser(
        "analyze",
        help="mu and alpha from a radar manifest",
        description="Per run: linear fit of speed over the window (mean acceleration), mean "
        "squared speed (eq. 5.2), lossy acceleration a - g sin(theta) (eq. 5.4). Across runs: "
        "least squares of lossy acceleration against <v^2>/m, slope -alpha, intercept -mu g "
        "(g = 9.81 m/s^2, p. 124); station means with a weighted fit (fig. 5.10); the "
        "regression of eq. 5.9 (table 5.1).",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter,
    )
    analyze.add_argument("manifest", help="manifest CSV (one row per run)")
    analyze.add_argument("--json", action="store_true", help="print the full result as JSON")
    analyze.add_argument("--plot", metavar="PATH", help="write a figure (png, pdf, svg) to PATH")
    analyze.add_argument(
        "--exact-slope",
        action="store_true",
        help="use the exact cos(theta) normal load instead of the thesis' small-angle form",
    )
    analyze.set_defaults(func=_analyze)

    validate = subparsers.add_parser(
        "validate",
        help="the validation register: thesis measurements vs the simulator",
        description="Simulate campaigns shaped like the thesis' radar experiments (Oval and "
        "Ice House at low speed, World Cup on four straights), write synthetic radar logs, "
        "analyse them like ch. 5 and compare every published result (eq. 5.5, tables E.1-E.3, "
        "p. 128, eq. 5.7, fig. 5.10, table 5.1, the F.A.S.T. gap of p. 134) with its "
        "simulated value. Exit status 0 when every row is as the thesis leads one to expect, "
        "1 otherwise. Assumptions: docs/validation.md.",
    )
    validate.add_argument(
        "--report",
        metavar="DIR",
        help="write validation.md, validation.json, figures and "
        "the synthetic campaigns to DIR (atomically)",
    )
    validate.add_argument("--json", action="store_true", help="print the register as JSON")
    validate.add_argument(
        "--quick",
        action="store_true",
        help="fewer runs (1 heat of 3 sleds; 3 low-speed "
        "entry speeds): a smoke test, not the thesis' design",
    )
    validate.add_argument("--no-progress", action="store_true", help="no progress bar")
    validate.set_defaults(func=_validate)


def _analyze(args) -> int:
    from sled.cli_common import print_json
    from sled.radar import analyze_manifest, plot_analysis

    analysis = analyze_manifest(args.manifest, exact_slope=args.exact_slope)
    if args.plot:
        plot_analysis(analysis, args.plot)
    result = analysis.to_dict()
    if args.json:
        print_json(result)
        return 0
    print(_summary(result))
    return 0


def _validate(args) -> int:
    from sled import validation
    from sled.cli_common import print_json, progress_bar

    design = validation.QUICK if args.quick else validation.FULL
    with progress_bar("sled validate", enabled=not args.no_progress) as progress:
        if args.report:
            result = validation.write_report(args.report, design, progress=progress)
        else:
            result = validation.run_validation(design, progress=progress)
    if args.json:
        print_json(result.to_dict())
    else:
        print(_register_text(result.rows))
        if args.report:
            print(f"report written to {args.report}")
    return 0 if all(row.as_expected for row in result.rows) else 1


def _register_text(rows) -> str:
    """The register as aligned text: one line per row."""
    lines = [
        f"{'id':<26} {'kind':<11} {'measured':>10} {'+-':>9} {'simulated':>10} "
        f"{'se':>9} {'within':>6}  source"
    ]
    for r in rows:
        mark = "" if r.as_expected else "  << not as expected"
        lines.append(
            f"{r.id:<26} {r.kind:<11} {r.measured:>10.4g} {r.uncertainty:>9.2g} "
            f"{r.simulated:>10.4g} {r.simulated_stderr:>9.2g} {'yes' if r.within else 'no':>6}"
            f"  {r.source}{mark}"
        )
    n_ok = sum(r.as_expected for r in rows)
    lines.append(f"{n_ok} of {len(rows)} rows as expected")
    return "\n".join(lines)


def _summary(r: dict) -> str:
    """Human-readable report of :meth:`sled.radar.RadarAnalysis.to_dict`."""
    lo, hi = r["mu_ci95"]
    alo, ahi = r["alpha_ci95"]
    lines = [
        f"runs: {r['n_runs']}   slope form: {r['slope_form']}   g = {r['g_m_s2']} m/s^2",
        f"mu    = {r['mu']:.3e} +/- {r['mu_stderr']:.1e}   (95 % CI {lo:.3e} .. {hi:.3e})",
        f"alpha = {r['alpha_kg_m']:.4f} +/- {r['alpha_stderr']:.4f} kg/m"
        f"   (95 % CI {alo:.4f} .. {ahi:.4f})",
    ]
    if "cda_m2" in r:
        lines.append(
            f"CdA   = {r['cda_m2']:.4f} +/- {r['cda_stderr']:.4f} m^2"
            f"   (rho = {r['air_density_kg_m3']:.3f} kg/m^3, eq. 5.3)"
        )
    q = r["quadratic"]
    lines.append(
        f"eq. 5.9: mu0 = {q['mu0']:.3e} +/- {q['mu0_stderr']:.1e}, "
        f"mu1 = {q['mu1_s_m']:.2e} +/- {q['mu1_stderr']:.1e} s/m, "
        f"alpha = {q['alpha_kg_m']:.4f} +/- {q['alpha_stderr']:.4f} kg/m"
    )
    s = r["station_fit"]
    if s is not None:
        chi2 = s["reduced_chi2"]
        chi2_text = "n/a (no degree of freedom)" if math.isnan(chi2) else f"{chi2:.2f}"
        lines.append(
            f"station means (weighted, {s['n_stations']} stations): mu = {s['mu']:.3e} +/- "
            f"{s['mu_stderr']:.1e}, alpha = {s['alpha_kg_m']:.4f} +/- {s['alpha_stderr']:.4f} "
            f"kg/m, chi2/dof = {chi2_text}"
        )
    lines.append("")
    lines.append(
        f"{'run':<12} {'station':<10} {'a [m/s2]':>10} {'se':>8} {'<v2> [m2/s2]':>13} "
        f"{'a_l [m/s2]':>11}"
    )
    for run in r["runs"]:
        lines.append(
            f"{run['run_id']:<12} {run['station']:<10} {run['accel_m_s2']:>10.4f} "
            f"{run['accel_stderr']:>8.4f} {run['mean_sq_speed_m2_s2']:>13.2f} "
            f"{run['lossy_accel_m_s2']:>11.4f}"
        )
    return "\n".join(lines)
