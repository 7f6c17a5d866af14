"""The Poincare sampler: Hermite interpolation and once-per-period sections."""

import numpy as np
import xarray as xr

from gearpipe import poincare


def test_hermite_is_exact_for_cubics_and_fourth_order():
    t = np.linspace(0.0, 1.0, 11)
    at = np.linspace(0.0, 1.0, 97)
    y = 2 * t**3 - t**2 + 3 * t - 1
    dy = 6 * t**2 - 2 * t + 3
    assert np.allclose(poincare.hermite(t, y, dy, at), 2 * at**3 - at**2 + 3 * at - 1,
                       atol=1e-13)
    errs = []
    for n in (21, 41):
        t = np.linspace(0.0, 1.0, n)
        errs.append(np.abs(poincare.hermite(t, np.sin(5 * t), 5 * np.cos(5 * t), at)
                           - np.sin(5 * at)).max())
    assert 12 < errs[0] / errs[1] < 20  # O(h^4): 16 for a halved step


def test_a_forced_linear_oscillator_gives_one_point_per_period():
    """x'' + 2 z w x' + w^2 x = cos(W t): in steady state the section is one point."""
    w, z, W = 2 * np.pi * 7.0, 0.05, 2 * np.pi * 3.0
    H = 1 / (w**2 - W**2 + 2j * z * w * W)
    t = np.arange(0.0, 4.0, 1e-3)
    x = np.real(H * np.exp(1j * W * t))
    v = np.real(1j * W * H * np.exp(1j * W * t))
    ds = xr.Dataset({"x": ("time", x, {"units": "m", "long_name": "x"}),
                     "x_dot": ("time", v, {"units": "m/s", "long_name": "rate of x"})},
                    coords={"time": t}, attrs={"f2_Hz": 3.0})
    sec = poincare.sample(ds, names=["x"])
    assert sec.sizes["section"] == 12  # t = 0, 1/3, ..., 11/3 s
    assert np.ptp(sec["x"].values) < 1e-9 * np.abs(H)
    assert np.isclose(sec["x"].values[0], np.real(H), rtol=1e-9)


def test_hermite_rate_is_exact_for_cubics():
    t = np.linspace(0.0, 1.0, 11)
    at = np.linspace(0.0, 1.0, 97)
    y, dy = 2 * t**3 - t**2 + 3 * t - 1, 6 * t**2 - 2 * t + 3
    assert np.allclose(poincare.hermite_rate(t, y, dy, at), 6 * at**2 - 2 * at + 3, atol=1e-12)


def test_a_two_frequency_signal_gives_a_closed_curve():
    """x = cos(W t) + a cos(W2 t), W2/W irrational, sampled once per 2 pi/W: the section
    (x, x') lies on the ellipse ((x - 1)/a)^2 + (x'/(a W2))^2 = 1, and fills it."""
    W, W2, a = 2 * np.pi * 3.0, 2 * np.pi * 3.0 * np.sqrt(2), 0.4
    t = np.arange(0.0, 40.0, 2e-4)
    x = np.cos(W * t) + a * np.cos(W2 * t)
    v = -W * np.sin(W * t) - a * W2 * np.sin(W2 * t)
    acc = -(W**2) * np.cos(W * t) - a * W2**2 * np.cos(W2 * t)
    ds = xr.Dataset({"x": ("time", x, {"units": "m", "long_name": "x"}),
                     "x_dot": ("time", v, {"units": "m/s", "long_name": "rate of x"}),
                     "v": ("time", v, {"units": "m/s", "long_name": "rate of x"}),
                     "v_dot": ("time", acc, {"units": "m/s2", "long_name": "acceleration"})},
                    coords={"time": t}, attrs={"f2_Hz": 3.0})
    sec = poincare.sample(ds, names=["x", "v", "x_dot"])
    assert sec.sizes["section"] == 120
    r = ((sec["x"].values - 1) / a) ** 2 + (sec["v"].values / (a * W2)) ** 2
    assert np.allclose(r, 1.0, atol=1e-6)
    # the rate from the derivative of q's interpolant agrees with the stored rate's
    assert np.allclose(sec["x_dot"].values, sec["v"].values, atol=1e-4 * a * W2)
    angle = np.angle((sec["x"].values - 1) + 1j * sec["v"].values / W2)
    assert np.histogram(angle, bins=8, range=(-np.pi, np.pi))[0].min() > 0  # a whole curve


def test_section_times_stay_inside_the_window_at_rounding_boundaries():
    """A section time that rounding puts a hair past the last stored sample is left out
    (it used to make the interpolation refuse the whole run)."""
    T = 60 / (4 * 358.0)
    for t_stop in (81 * T * (1 + 1e-12), 81 * T * (1 - 1e-12), 81 * T):
        at = poincare.section_times(0.0, t_stop, T)
        assert at.max() <= t_stop and at.size in (81, 82)
