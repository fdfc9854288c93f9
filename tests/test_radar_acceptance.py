"""Issue 6 acceptance: the analysis recovers known mu and alpha, with honest standard errors.

Synthetic World Cup campaigns (four straights of p. 119 / app. E.5, 2-men sleds of
330-390 kg, 18-34 m/s; truth mu = 5.0e-3, alpha = 0.110 kg/m as in p. 128) are written
with radar noise only (Stalker 31.25 Hz, 0.03 m/s, p. 118), read back and analysed.
The generator integrates eq. 5.1 with its cos(theta) normal load, so the analysis runs
in its exact form (``exact_slope=True``); the small-angle default adds a known bias of
about ``mu (1 - cos theta)`` (0.6-0.7 %, 0.17 standard errors here; tested in
test_radar.py).

Statistics of the criteria. With calibrated standard errors, (estimate - truth) / se is
Student t with n - 2 = 78 degrees of freedom: P(|t| < 2) = 0.951. "At least 95 % of 200
seeds" is therefore met with only about even odds by a perfect estimator; the slow test
checks it literally for the fixed seeds 0-199 (result: 96.5 % for both mu and alpha, and
SD / RMS(se) = 0.98 and 0.99). The default test uses 30 seeds with tolerances sized so a
calibrated estimator passes with > 99 % probability: at least 25 of 30 inside 2 se
(binomial(30, 0.951): P(X <= 24) = 0.3 %), and SD / RMS(se) within 40 % (the relative
sampling error of an SD from 30 values is 1/sqrt(58) = 13 %; 3 sigma = 39 %).
"""

from __future__ import annotations

import numpy as np
import pytest

from sled import radar

STATIONS = {"c1-2": 6.64, "c3-4": 4.59, "c5-6": 8.61, "c8-9": 6.79}
MASSES = [330.0, 350.0, 370.0, 390.0]
SPEEDS = [18.0, 22.0, 26.0, 30.0, 34.0]
MU, ALPHA = 5.0e-3, 0.110


def estimates(tmp_path, seeds) -> np.ndarray:
    """(mu, mu_se, alpha, alpha_se) per seed, through the files (write, read, analyse)."""
    rows = []
    for seed in seeds:
        folder = tmp_path / f"seed{seed}"
        manifest = radar.make_synthetic_campaign(
            folder, mu=MU, alpha_kg_m=ALPHA, stations=STATIONS, masses_kg=MASSES,
            entry_speeds_m_s=SPEEDS, seed=seed,
        )  # fmt: skip
        a = radar.analyze_manifest(manifest, exact_slope=True)
        rows.append((a.mu, a.mu_stderr, a.alpha_kg_m, a.alpha_stderr))
        for path in folder.iterdir():  # keep tmp small
            path.unlink()
    return np.array(rows)


def check(e: np.ndarray, min_inside: float, se_tolerance: float) -> None:
    for k, truth, name in ((0, MU, "mu"), (2, ALPHA, "alpha")):
        est, se = e[:, k], e[:, k + 1]
        inside = np.mean(np.abs(est - truth) < 2 * se)
        ratio = np.std(est, ddof=1) / np.sqrt(np.mean(se**2))
        assert inside >= min_inside, f"{name}: {inside:.1%} of seeds within 2 se"
        assert abs(ratio - 1) <= se_tolerance, f"{name}: SD/RMS(se) = {ratio:.3f}"


def test_recovery_30_seeds(tmp_path):
    check(estimates(tmp_path, range(30)), min_inside=25 / 30, se_tolerance=0.40)


@pytest.mark.slow
def test_recovery_200_seeds(tmp_path):
    # The criterion, literally: >= 95 % within 2 se, SE vs scatter within 20 %.
    check(estimates(tmp_path, range(200)), min_inside=0.95, se_tolerance=0.20)
