"""Ball-bearing force (eq 6-13): clearance, Hertz 3/2 law, restoring direction, and the
variable-compliance frequency Nb w_cage / (2 pi) of a rigid, loaded bearing."""

from __future__ import annotations

import math

import numpy as np
import pytest
import reference as R

from gearpipe import kernel as K

KB, GAMMA0, NB = 13e9, 2e-7, 14


def kernel_force(xb: float, yb: float, phase: float, nb: int = NB, gamma0: float = GAMMA0):
    return K.bearing_force(xb, yb, math.cos(phase), math.sin(phase), nb, KB, gamma0)


@pytest.mark.parametrize("angle", np.linspace(0, 2 * np.pi, 7))
def test_zero_inside_clearance(angle: float) -> None:
    r = 0.999 * GAMMA0
    for phase in (0.0, 0.1, 1.3):
        assert kernel_force(r * np.cos(angle), r * np.sin(angle), phase) == (0.0, 0.0)


def test_hertz_power_law_on_a_ball() -> None:
    """Displacement along ball 1 (phase 0): only that ball is loaded when the
    displacement is below gamma0 / cos(pitch); F = kb (x - gamma0)^1.5."""
    pitch = 2 * np.pi / NB
    for x in GAMMA0 + np.array([1e-9, 1e-8, 2e-8]):
        assert x * np.cos(pitch) < GAMMA0
        fx, fy = kernel_force(x, 0.0, 0.0)
        assert fx == pytest.approx(-KB * (x - GAMMA0) ** 1.5, rel=1e-12)
        assert abs(fy) < 1e-12 * abs(fx)
    # doubling the penetration multiplies the force by 2^1.5
    f1 = kernel_force(GAMMA0 + 1e-8, 0.0, 0.0)[0]
    f2 = kernel_force(GAMMA0 + 2e-8, 0.0, 0.0)[0]
    assert f2 / f1 == pytest.approx(2**1.5, rel=1e-12)


def test_restoring_and_matches_reference() -> None:
    rng = np.random.default_rng(1)
    for _ in range(200):
        xb, yb = rng.normal(scale=3e-5, size=2)
        phase = rng.uniform(0, 2 * np.pi)
        fx, fy = kernel_force(xb, yb, phase)
        ref = R.bearing_force(xb, yb, R.ball_angles(phase, NB, 1.0), KB, GAMMA0)
        np.testing.assert_allclose([fx, fy], ref, rtol=1e-10, atol=1e-9)
        if np.hypot(xb, yb) > GAMMA0 / np.cos(np.pi / NB):
            assert fx * xb + fy * yb < 0  # the force opposes the displacement


def test_variable_compliance_frequency_of_a_rigid_loaded_bearing() -> None:
    """Inner ring held at its loaded position, cage turning at w r/(R + r): the strongest
    line of the ball force is at Nb w_cage / (2 pi) (51.85 Hz for set I at 500 r/min)."""
    w1 = 2 * np.pi * 500 / 60
    wc = w1 * 0.2 / (0.25 + 0.2)
    f_vc = NB * wc / (2 * np.pi)
    assert f_vc == pytest.approx(51.85, abs=0.005)
    # rigid ring at a 25 um sag plus a little x offset: loaded zone of a few balls
    xb, yb = 2e-6, -2.5e-5
    fs = 2000.0  # Hz
    n = 4000  # 2 s: resolution 0.5 Hz
    t = np.arange(n) / fs
    force = np.array([kernel_force(xb, yb, wc * ti) for ti in t])
    for comp in range(2):
        sig = force[:, comp] - force[:, comp].mean()
        amp = np.abs(np.fft.rfft(sig * np.hanning(n)))
        freq = np.fft.rfftfreq(n, 1 / fs)
        assert freq[np.argmax(amp)] == pytest.approx(f_vc, abs=0.5)


@pytest.mark.parametrize("nb", [3, 8, 47, 48])
def test_every_ball_count_matches_the_reference(nb: int) -> None:
    """The tabulated pitch angles hold for every count the checks allow, up to the table's
    last row (``NB_MAX`` = 48): the kernel's ball forces equal the per-ball trigonometry
    of the reference at random displacements and cage angles."""
    rng = np.random.default_rng(nb)
    for _ in range(50):
        xb, yb = rng.normal(scale=3e-5, size=2)
        phase = rng.uniform(0, 2 * np.pi)
        got = K.bearing_force(xb, yb, math.cos(phase), math.sin(phase), nb, KB, GAMMA0)
        ref = R.bearing_force(xb, yb, R.ball_angles(phase, nb, 1.0), KB, GAMMA0)
        np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-9)
