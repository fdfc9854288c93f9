"""Runner-ice contact geometry (friction/contact.py): eqs. 4.4, 4.5, 4.9, 4.17 and d(z).

Published values cite the thesis page; cross-checks compare the closed forms with each
other and with numerical integration.
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy import integrate

from friction import contact, fast, ice

R, RC = 34.0, 4.75e-3


def _front_standard(temp_c=-2.0, mass_kg=86.0):
    load = fast.standard_load_n(mass_kg)
    p = ice.ice_hardness_pa(temp_c)
    dmax = contact.max_penetration_m(load, p, R, RC)
    return load, p, dmax


def test_standard_case_magnitudes():
    # Issue/thesis magnitudes at -2 C, 86 kg: P = 15.9 MPa, dmax = 42 um, l = 53.5 mm,
    # y_max = 0.63 mm (quoted to 2-3 figures -> rel 1e-2).
    _, _, dmax = _front_standard()
    assert dmax == pytest.approx(42e-6, rel=1e-2)
    assert contact.contact_length_m(dmax, R) == pytest.approx(53.5e-3, rel=1e-2)
    assert contact.contact_half_width_m(dmax, RC) == pytest.approx(0.63e-3, rel=1e-2)


def test_contact_length_about_5_cm_p44():
    # p. 44 (and p. 77): the contact length "is dependent on the ice surface temperature
    # and approximately 5 cm". Over the standard temperatures -2..-14 C and both runners
    # (86, 109 kg) it spans 4.4..6.0 cm: each within 22 % and their mean within 5 % of 5 cm.
    lengths = [
        contact.contact_length_m(_front_standard(t, m)[2], R)
        for t in (-2.0, -6.0, -10.0, -14.0)
        for m in (86.0, 109.0)
    ]
    assert all(l == pytest.approx(0.05, rel=0.22) for l in lengths)
    assert np.mean(lengths) == pytest.approx(0.05, rel=0.05)


def test_front_track_width_about_1_2_mm_p100():
    # p. 100: "the front runners of a competition sled with athletes leaves a track of
    # approximately 1.2 mm" (2 y_max, eq. 4.5). 1.26 mm at -2 C, 1.18 mm at -6 C,
    # 1.04 mm at -14 C: within 15 % of 1.2 mm over -2..-10 C.
    for t in (-2.0, -6.0, -10.0):
        _, _, dmax = _front_standard(t)
        assert 2 * contact.contact_half_width_m(dmax, RC) == pytest.approx(1.2e-3, rel=0.15)


def test_eq_4_9_is_the_area_balance_of_eq_4_3():
    # Cross-check: (pi/2) y_max l_s with the small-depth forms 4.6, 4.7 equals F/P
    # (eq. 4.2-4.3) exactly; with the exact forms 4.4, 4.5 to O(d/rc) ~ 1e-2.
    load, p, dmax = _front_standard()
    approx_area = math.pi / 2 * math.sqrt(2 * RC * dmax) * math.sqrt(2 * R * dmax)
    assert approx_area == pytest.approx(load / p, rel=1e-12)
    exact_area = (
        math.pi / 2 * contact.contact_half_width_m(dmax, RC) * contact.contact_length_m(dmax, R)
    )
    assert exact_area == pytest.approx(load / p, rel=1e-2)


def test_ploughed_area_eq_4_17_matches_integral_4_16():
    # eq. 4.16 integrated numerically vs the closed form 4.17 (quad tolerance 1e-10).
    for d in (1e-6, 42e-6, 1e-3, RC):
        numeric, _ = integrate.quad(
            lambda x, d=d: math.sqrt(RC**2 - x**2) - (RC - d),
            -math.sqrt(2 * RC * d - d * d),
            math.sqrt(2 * RC * d - d * d),
            epsabs=1e-16,
            epsrel=1e-10,
        )
        assert contact.ploughed_area_m2(d, RC) == pytest.approx(numeric, rel=1e-8)


def test_penetration_along_contact_ends():
    # Listing d(z) (p. 203): 0 at the leading edge z = l/2, d_max at z = -l/2.
    _, _, dmax = _front_standard()
    length = contact.contact_length_m(dmax, R)
    assert contact.penetration_along_contact_m(length / 2, length, R) == pytest.approx(0, abs=1e-15)
    assert contact.penetration_along_contact_m(-length / 2, length, R) == pytest.approx(
        dmax, rel=1e-9
    )
    z = np.linspace(length / 2, -length / 2, 101)
    assert np.all(np.diff(contact.penetration_along_contact_m(z, length, R)) > 0)


@given(
    st.floats(min_value=100.0, max_value=3000.0),
    st.floats(min_value=-25.0, max_value=-1.0),
    st.floats(min_value=15.0, max_value=100.0),
    st.floats(min_value=3e-3, max_value=8e-3),
)
def test_contact_grows_with_load(load, temp, rocker, rc):
    # Property: a heavier runner penetrates deeper, longer, wider and ploughs more.
    p = ice.ice_hardness_pa(temp)
    d1 = contact.max_penetration_m(load, p, rocker, rc)
    d2 = contact.max_penetration_m(load * 1.1, p, rocker, rc)
    assert d2 > d1 > 0
    assert contact.contact_length_m(d2, rocker) > contact.contact_length_m(d1, rocker)
    assert contact.contact_half_width_m(d2, rc) > contact.contact_half_width_m(d1, rc)
    assert contact.ploughed_area_m2(d2, rc) > contact.ploughed_area_m2(d1, rc) > 0
