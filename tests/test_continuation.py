"""Up and down sweeps by natural continuation: the Duffing oscillator's jump frequencies
against the harmonic balance, through the same sweep and jump code as the gear model."""

import numpy as np
import pytest

from gearpipe import continuation as C


def test_harmonic_balance_jumps_against_a_direct_root_count():
    """The discriminant's roots bound the band where the HB cubic has three real roots."""
    z, a, f = 0.05, 1.0, 0.1
    lo, hi = C.duffing_jumps(z, a, f)

    def n_real(w):
        k = 0.75 * a
        r = np.roots([k * k, 2 * k * (1 - w * w), (1 - w * w) ** 2 + 4 * z * z * w * w, -f * f])
        return int(np.sum((np.abs(r.imag) < 1e-9) & (r.real > 0)))

    assert n_real(lo - 1e-4) == 1 and n_real(lo + 1e-4) == 3
    assert n_real(hi - 1e-4) == 3 and n_real(hi + 1e-4) == 1
    assert C.duffing_jumps(z, a, 0.03) is None  # below the critical force: single-valued
    assert C.duffing_jumps(z, -0.2, 0.1)[1] < 1.0  # softening: bends to the left


def test_duffing_up_down_sweep_jumps_where_the_harmonic_balance_says():
    z, a, f = 0.05, 1.0, 0.1
    lo, hi = C.duffing_jumps(z, a, f)  # 1.1577, 1.2271
    step = 0.005
    v = np.arange(1.10, 1.30 + step / 2, step)
    up, down = C.up_down(C.DuffingStepper(z, a, f), v)
    assert [s.value for s in down] == list(v[::-1])
    amp_up = np.array([s.amplitude["x"] for s in up])
    amp_dn = np.array([s.amplitude["x"] for s in down])[::-1]
    j = C.jumps(v, amp_up, amp_dn, tol=0.05)
    assert len(j.intervals) == 1 and len(j.up) == 1 and len(j.down) == 1
    (w_up, before, after), (w_dn, b_dn, a_dn) = j.up[0], j.down[0]
    # within half a step plus the first-order HB error (weakly nonlinear: 0.3 %)
    assert abs(w_up - hi) <= step / 2 + 0.003 * hi
    assert abs(w_dn - lo) <= step / 2 + 0.003 * lo
    assert before > 2 * after and a_dn > 1.5 * b_dn  # down from the resonant branch, up to it
    ds = C.dataset(v, up, down, "omega", {"x": "1"}, 0.05, {"axis_units": "1"})
    assert ds["jump_up_x"].values == pytest.approx([w_up])
    assert ds["multivalued_x"].sum() > 5


def test_a_linear_oscillator_has_no_hysteresis():
    v = np.arange(0.8, 1.2, 0.02)
    up, down = C.up_down(C.DuffingStepper(0.05, 0.0, 0.1, periods=60), v)
    a_up = np.array([s.amplitude["x"] for s in up])
    a_dn = np.array([s.amplitude["x"] for s in down])[::-1]
    j = C.jumps(v, a_up, a_dn, 0.05)
    assert j.intervals == [] and j.up == [] and j.down == []
    w = v
    exact = 2 * 0.1 / np.sqrt((1 - w**2) ** 2 + (2 * 0.05 * w) ** 2)  # peak to peak
    assert np.allclose(a_up, exact, rtol=2e-3)


def test_forcing_period_of_rational_excitations():
    assert C.forcing_period(10.0, [40.0, 10.0 * 56 / 9, 10.0 * 160 / 9, 1000.0]) == \
        pytest.approx(0.9)
    with pytest.raises(ValueError, match="rational"):
        C.forcing_period(1.0, [np.pi], max_denominator=50)


def test_bad_sweep_values():
    with pytest.raises(ValueError, match="3 distinct"):
        C.up_down(C.DuffingStepper(0.05, 1.0, 0.1), [1.0, 1.0, 1.1])


def _base(*overrides):
    from gearpipe import experiments

    return experiments.config(experiments.points("fig04", list(overrides))[0])


def test_simulate_run_from_a_given_state():
    """initial_state = the default start gives the default run exactly; another state is
    where the run starts."""
    from gearpipe import kernel as K
    from gearpipe import simulate

    cfg = _base("solver.t_end=0.01", "solver.t_keep=0.0")
    ref = simulate.run(cfg)
    q0 = np.array([float(ref[f"{n}_static"]) for n in K.COORDS])
    same = simulate.run(cfg, initial_state=np.concatenate([q0, np.zeros(K.NDOF)]))
    for n in K.COORDS:
        assert np.array_equal(ref[n].values, same[n].values)
    s = np.concatenate([q0, np.zeros(K.NDOF)])
    s[K.NDOF + K.I_Y1] = 1e-3  # y1' = 1 mm/s at t = 0
    moved = simulate.run(cfg, initial_state=s)
    assert moved["y1_dot"].values[0] == pytest.approx(1e-3)
    assert "given" in moved.attrs["initial_state"]


def test_the_gear_stepper_hands_over_a_state_without_rigid_body_drift():
    """Two points at the same speed: the first runs two forcing periods from the static
    equilibrium and measures the second; the next, started from its final state, is in that
    steady state from its start (amplitudes over one period within 1 %), and the state
    handed over has no torsional rigid-body component."""
    from gearpipe import kernel as K
    from gearpipe.equilibrium import static_equilibrium, static_parameters
    from gearpipe.inertia import rigid_body_projection
    from gearpipe.params import pack

    cfg = _base()
    stepper = C.GearStepper(cfg, periods=1, measure=1, names=("x1", "y1", "y2"))
    first = C.GearStepper(cfg, periods=2, measure=1, names=("x1", "y1", "y2"))(500.0, None)
    assert first.info["forcing_period_s"] == pytest.approx(36 * 60 / 2000)
    second = stepper(500.0, first.final_state)
    for n in ("x1", "y1", "y2"):
        assert second.amplitude[n] == pytest.approx(first.amplitude[n], rel=1e-2)
    p = pack(cfg["model"])
    _, w = rigid_body_projection(static_parameters(p))
    q0 = static_equilibrium(p)
    s = second.final_state
    assert abs(w @ (s[: K.NDOF] - q0)) < 1e-12 and abs(w @ s[K.NDOF :]) < 1e-12


def test_hysteresis_findings_and_figure_from_the_data(tmp_path):
    """The report's lines and the figure come from a sweep file: the Duffing sweep stored
    as a gear sweep would be (the axis named n1)."""
    from gearpipe import dataset
    from gearpipe.views import hysteresis, nonlinear

    z, a, f = 0.05, 1.0, 0.1
    v = np.arange(1.10, 1.30 + 0.0025, 0.005)
    up, down = C.up_down(C.DuffingStepper(z, a, f), v)
    for st in (*up, *down):  # the figure shows x1, y1, y2
        st.amplitude.update(x1=st.amplitude["x"], y1=st.amplitude["x"], y2=st.amplitude["x"])
    ds = C.dataset(v, up, down, "n1", dict.fromkeys(["x", "x1", "y1", "y2"], "m"), 0.05,
                   {"axis_units": "rpm", "gamma0_m": 3e-5, "backlash_m": 0.0}, 3)
    for n in ("x1", "y1", "y2"):
        a2 = ds[f"amplitude_{n}"].values
        ds[f"amplitude_{n}"].attrs["max_relative_difference"] = float(
            np.abs(a2[0] - a2[1]).max() / np.ptp(a2))
    path = dataset.write(ds, tmp_path / "hysteresis_duffing.nc")
    lines = nonlinear.hysteresis_findings(path)
    (w_up,) = ds["jump_up_x1"].values
    assert any(f"{w_up:g} r/min going up" in line for line in lines)
    hysteresis.figure_files({"duffing": path}, [tmp_path / "h.png"])
    assert (tmp_path / "h.png").stat().st_size > 1000
