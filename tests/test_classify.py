"""The motion classifier on maps and flows whose motion is known."""

import numpy as np
import pytest

from gearpipe import classify as C


def logistic(r: float, n: int, x0: float = 0.3, burn: int = 2000) -> np.ndarray:
    x = x0
    for _ in range(burn):
        x = r * x * (1 - x)
    out = np.empty(n)
    for i in range(n):
        x = r * x * (1 - x)
        out[i] = x
    return out


@pytest.mark.parametrize(("r", "period"), [(3.2, 2), (3.5, 4), (3.55, 8), (2.8, 1)])
def test_periodic_logistic_map(r, period):
    m = C.classify(logistic(r, 100))
    assert (m.kind, m.period) == ("periodic", period)
    assert m.label() == f"period {period}"


def test_chaotic_logistic_map_and_noise():
    """r = 4: the logistic map is chaotic (Lyapunov exponent ln 2), a broadband spectrum."""
    for x in (logistic(4.0, 200), logistic(4.0, 100, x0=0.1)):
        m = C.classify(x)
        assert m.kind == "chaotic", m
        assert m.line_share <= C.settings()["chaotic_max"]


def test_quasi_periodic_circle_and_a_sampled_two_frequency_flow():
    """Points on a closed curve: an irrational rotation, and a two-frequency signal sampled
    once per period of one of them (the section of a 2-torus)."""
    k = np.arange(120)
    a = (np.sqrt(5) - 1) / 2
    circle = np.c_[np.cos(2 * np.pi * a * k) + 0.3 * np.cos(4 * np.pi * a * k),
                   np.sin(2 * np.pi * a * k)]
    m = C.classify(circle)
    assert m.kind == "quasi-periodic" and m.line_share > 0.99
    T = 1.0  # sampled at t_k = k T of a signal with frequencies 1/T and sqrt(2)/T
    t = k * T
    flow = np.c_[np.cos(2 * np.pi * t) + 0.5 * np.cos(2 * np.pi * np.sqrt(2) * t)]
    assert C.classify(flow).kind == "quasi-periodic"


def test_period_two_in_a_flow_with_scale_and_a_tolerance_that_can_fail():
    """A period-2 section of a flow: its two points differ by 0.2 of the vibration; with a
    tolerance above that the classifier must call it period 1."""
    x = np.tile([[0.1, 1.0], [0.3, 1.0]], (50, 1))
    scale = np.array([1.0, 1.0])
    assert C.classify(x, scale).period == 2
    assert C.classify(x, scale, {"tol": 0.25}).period == 1


def test_too_few_sections_is_unresolved():
    m = C.classify(logistic(4.0, 30))
    assert m.kind == "unresolved" and m.n == 30
    # a period-2 orbit is still recognised with few sections (seen twice)
    assert C.classify(logistic(3.2, 6)).period == 2


def test_bad_settings_name_the_setting():
    with pytest.raises(ValueError, match=r"classify\.tol"):
        C.settings({"tol": 0.0})
    with pytest.raises(ValueError, match=r"classify\.nope"):
        C.settings({"nope": 1})
    with pytest.raises(ValueError, match="non-finite"):
        C.classify(np.array([0.0, np.nan, 1.0]))
