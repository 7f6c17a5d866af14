"""Mesh options (``model.mesh``): contact ratio, rectangular time-varying mesh stiffness
(TVMS) and backlash; off by default (docs/model.md, "Mesh options")."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import reference as R
from numba import njit

from gearpipe import kernel as K
from gearpipe import params
from gearpipe.config import job_config, load, load_model
from gearpipe.equilibrium import static_equilibrium, static_parameters, static_residual
from gearpipe.linear import modes
from gearpipe.simulate import run

DATA = Path(__file__).parent / "data"
ALPHA20 = math.radians(20.0)


# --- contact ratio ------------------------------------------------------------------------
def path_of_contact(z1: int, z2: int, module: float, alpha: float) -> float:
    """Length (m) of the path of contact found geometrically: the line of action through
    the pitch point P, tangent to both base circles, cut by the two tip circles (the
    intersections nearest P on either side), no closed form used."""
    r1, r2 = module * z1 / 2, module * z2 / 2
    c1, c2 = np.array([0.0, 0.0]), np.array([r1 + r2, 0.0])
    pitch_point = np.array([r1, 0.0])
    direction = np.array([math.sin(alpha), math.cos(alpha)])  # normal to the common tangent

    def cut(centre: np.ndarray, ra: float) -> np.ndarray:
        """Parameters s of P + s direction on the tip circle of radius ra."""
        d = pitch_point - centre
        b, c = d @ direction, d @ d - ra * ra
        root = math.sqrt(b * b - c)
        return np.array([-b - root, -b + root])

    s1 = cut(c1, r1 + module)
    s2 = cut(c2, r2 + module)
    # contact runs from where the driven tip enters to where the driving tip leaves; each
    # tip circle contributes its crossing on its own side of P (one >0, one <0)
    start = s2[np.argmin(np.abs(s2))]
    end = s1[np.argmin(np.abs(s1))]
    return abs(end - start)


def test_contact_ratio_of_the_paper_gears(base_model: dict[str, Any]) -> None:
    """z1 = 100, z2 = 25, m = 8 mm, 20 deg: the closed form of the issue, the geometric
    path of contact over the base pitch, and Derived (1.732)."""
    m, z1, z2 = 8e-3, 100, 25
    r1, r2 = m * z1 / 2, m * z2 / 2
    ra1, ra2, rb1, rb2 = r1 + m, r2 + m, r1 * math.cos(ALPHA20), r2 * math.cos(ALPHA20)
    closed = (math.sqrt(ra1**2 - rb1**2) + math.sqrt(ra2**2 - rb2**2)
              - (r1 + r2) * math.sin(ALPHA20)) / (math.pi * m * math.cos(ALPHA20))  # fmt: skip
    eps = params.derive(base_model).contact_ratio
    assert eps == pytest.approx(closed, rel=1e-14)
    assert eps == pytest.approx(1.7321, abs=1e-4)
    geometric = path_of_contact(z1, z2, m, ALPHA20) / (math.pi * m * math.cos(ALPHA20))
    assert eps == pytest.approx(geometric, rel=1e-12)


def test_contact_ratio_of_a_textbook_pair() -> None:
    """The gear set of Budynas & Nisbett, Shigley's Mechanical Engineering Design, Example
    13-1: 16-tooth pinion, 40-tooth gear, diametral pitch 2 teeth/in (module 12.7 mm),
    20 deg full depth, addendum 1/P; path of contact 2.37 in over the base pitch 1.476 in,
    m_c = 1.61. NOTE: these printed numbers are quoted from memory (the book was not at
    hand); the independent check is the geometric construction (path_of_contact)."""
    module = 0.0254 / 2
    eps = params.contact_ratio(16, 40, module, ALPHA20)
    assert eps == pytest.approx(1.61, abs=5e-3)
    assert path_of_contact(16, 40, module, ALPHA20) / 0.0254 == pytest.approx(2.37, abs=5e-3)
    base_pitch = math.pi * module * math.cos(ALPHA20)
    assert eps == pytest.approx(path_of_contact(16, 40, module, ALPHA20) / base_pitch, rel=1e-12)
    # and a number in the model overrides the geometry
    model = load_model(["model.mesh.contact_ratio=1.45"])
    assert params.derive(model).contact_ratio == 1.45


@pytest.mark.parametrize("override, name", [
    ("model.mesh.tvms_ratio=0.9", "model.mesh.tvms_ratio"),
    ("model.mesh.tvms_ratio=inf", "model.mesh.tvms_ratio"),
    ("model.mesh.backlash=-1e-6", "model.mesh.backlash"),
    ("model.mesh.backlash=nan", "model.mesh.backlash"),
    ("model.mesh.contact_ratio=0", "model.mesh.contact_ratio"),
])  # fmt: skip
def test_invalid_mesh_options_name_the_parameter(override: str, name: str) -> None:
    with pytest.raises(params.ConfigError, match=name.replace(".", r"\.")) as err:
        params.derive(load_model([override]))
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("eps", [1.0, 2.2])
def test_rectangular_tvms_needs_a_contact_ratio_in_1_2(eps: float) -> None:
    over = ["model.mesh.tvms=rectangular", f"model.mesh.contact_ratio={eps}"]
    with pytest.raises(params.ConfigError, match=r"model\.mesh\.contact_ratio.*\(1, 2\]"):
        params.derive(load_model(over))
    params.derive(load_model(over[1:]))  # tvms = none: the contact ratio is not used


def test_a_contact_ratio_of_exactly_two_is_allowed() -> None:
    """The interval (1, 2] is closed at 2: two pairs in contact all the time."""
    model = load_model(["model.mesh.tvms=rectangular", "model.mesh.contact_ratio=2.0"])
    assert params.derive(model).contact_ratio == 2.0


# --- rectangular TVMS ---------------------------------------------------------------------
def stiffness_along(t: np.ndarray, p: np.ndarray, theta1: float = 0.0) -> np.ndarray:
    s = np.zeros((t.size, K.NSTATE))
    s[:, K.I_TH1] = theta1
    return K.forces(t, s, p)[:, K.FORCE_NAMES.index("km_t")]


def test_rectangular_wave_mean_duty_and_period() -> None:
    model = load_model(["model.mesh.tvms=rectangular", "model.mesh.tvms_ratio=1.6"])
    d, p = params.derive(model), params.pack(model)
    km, eps, z1 = model["mesh"]["km"], d.contact_ratio, model["gear1"]["z"]
    period = 2 * math.pi / (z1 * d.w1)
    n_per, n_periods = 4000, 7
    t = (np.arange(n_per * n_periods) + 0.5) * period / n_per  # midpoints: no sample on an edge
    k = stiffness_along(t, p)
    assert set(np.unique(k)) == {d.km_single, d.km_double}
    assert d.km_double / d.km_single == pytest.approx(1.6, rel=1e-14)
    duty = eps - 1
    assert d.km_single * (1 - duty) + d.km_double * duty == pytest.approx(km, rel=1e-14)
    # the time average is km (the samples resolve the edges to 1/n_per of a period)
    assert abs(k.mean() - km) <= (d.km_double - d.km_single) / n_per
    double = k == d.km_double
    assert double.mean() == pytest.approx(eps - 1, abs=1.0 / n_per)  # duty eps - 1
    rises = t[1:][double[1:] & ~double[:-1]]  # single -> double: once per mesh period
    assert rises.size == n_periods - 1
    np.testing.assert_allclose(np.diff(rises), period, rtol=1e-9)
    # double contact first: the period starts with it at phi1 = 0
    assert double[: int(0.99 * (eps - 1) * n_per)].all() and not double[int(0.75 * n_per)]


def test_mesh_position_follows_the_rotation_of_gear_1() -> None:
    """k depends on z1 (w1 t + theta1): turning gear 1 by a quarter base pitch shifts the
    wave by a quarter mesh period, whatever the time."""
    model = load_model(["model.mesh.tvms=rectangular"])
    d, p = params.derive(model), params.pack(model)
    period = 2 * math.pi / (100 * d.w1)
    t = np.linspace(0.0, 3 * period, 3001)
    shifted = stiffness_along(t, p, theta1=0.25 * 2 * math.pi / 100)
    np.testing.assert_array_equal(shifted[:-250], stiffness_along(t + 0.25 * period, p)[:-250])
    assert not np.array_equal(shifted, stiffness_along(t, p))


# --- kernel against the oracle with the options on -----------------------------------------
def with_options(p: np.ndarray, backlash: float) -> np.ndarray:
    return params.with_values(p, tvms=1.0, kms=3.4e8, kmd=6.8e8, duty=0.732, bl=backlash,
                              rho1=1e-3, rho2=3e-3)  # fmt: skip


@pytest.mark.parametrize("target, contact", [(4e-6, 1), (-1e-5, 0), (-2.5e-5, -1)])
def test_rhs_and_forces_match_reference_with_options(
    base_p: np.ndarray, q_eq: np.ndarray, target: float, contact: float
) -> None:
    """TVMS and a 20 um backlash on: in contact, separated and in back-side contact."""
    p = with_options(base_p, 2e-5)
    rng = np.random.default_rng(3)
    out = np.empty(K.NSTATE)
    levels = set()
    for _ in range(30):
        t = rng.uniform(0, 1)
        q = q_eq + rng.normal(scale=3e-6, size=K.NDOF)
        v = rng.normal(scale=1e-3, size=K.NDOF)
        q[K.I_Y1] += target - R.mesh_deflection(t, q, v, p)[0]
        s = np.concatenate([q, v])
        K.rhs(t, s, p, out)
        ref = R.rhs(t, s, p)
        np.testing.assert_allclose(out, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
        res = K.forces(np.array([t]), s[None, :], p)[0]
        assert res[K.FORCE_NAMES.index("mesh_contact")] == contact
        assert res[0] == pytest.approx(R.mesh_force(t, q, v, p), rel=1e-10, abs=1e-9)
        assert res[K.FORCE_NAMES.index("km_t")] == R.mesh_stiffness(t, q, p)
        levels.add(res[K.FORCE_NAMES.index("km_t")])
    assert levels == {3.4e8, 6.8e8}


# --- off by default ------------------------------------------------------------------------
def test_mesh_options_off_by_default(base_model: dict[str, Any]) -> None:
    opt = params.mesh_options(base_model)
    assert (opt["tvms"], opt["backlash"]) == ("none", 0.0)
    # a model written before the options existed is the same model
    old = {**base_model, "mesh": {k: base_model["mesh"][k] for k in ("km", "e_m", "e_r", "phi_e")}}
    np.testing.assert_array_equal(params.pack(old), params.pack(base_model))


def test_mesh_options_off_reproduce_the_paper_model() -> None:
    """tvms = none, backlash = 0 (and rectangular with ratio 1): the stored samples of a
    0.05 s run equal those written before the options existed (tests/data)."""
    ref = json.loads((DATA / "mesh_off_reference.json").read_text())
    rows = ref["rows"]
    runs = {
        "explicit off": ["model.mesh.tvms=none", "model.mesh.backlash=0"],
        "ratio 1": ["model.mesh.tvms=rectangular", "model.mesh.tvms_ratio=1"],
    }
    for label, over in runs.items():
        ds = run(load([*ref["overrides"], "solver.progress=false", *over]))
        np.testing.assert_array_equal(ds.time.values[rows], ref["time"])
        for name, values in ref["values"].items():
            got = ds[name].values[rows]
            scale = max(np.abs(values).max(), 1e-300)
            assert np.abs(got - values).max() <= 1e-12 * scale, (label, name)
        assert ("km_t" in ds) == (label == "ratio 1") and "mesh_contact" not in ds


# --- static problem with the options -------------------------------------------------------
def test_equilibrium_with_backlash(base_model: dict[str, Any]) -> None:
    """Drive-side static load: the equilibrium is that without backlash; a negative load
    (Td < 0) rests on the back flank, delta = Td/(rb1 km) - backlash."""
    bl = 5e-5
    p0 = params.pack(base_model)
    p = params.pack(load_model([f"model.mesh.backlash={bl}", "model.mesh.tvms=rectangular"]))
    np.testing.assert_allclose(static_equilibrium(p), static_equilibrium(p0), rtol=1e-12,
                               atol=1e-18)  # fmt: skip
    pn = params.pack(load_model([f"model.mesh.backlash={bl}", "model.Td=-800"]))
    q = static_equilibrium(pn)
    # in the static parameters (e_m - backlash): delta + backlash, the back flank's deflection
    delta = R.mesh_deflection(0.0, q, np.zeros(K.NDOF), static_parameters(pn))[0]
    # the oracle with the real dead zone (not the shifted static parameters) is at rest
    ps = params.with_values(static_parameters(pn), em=pn[K.P_EM], bl=bl)
    assert np.abs(R.generalized_forces(0.0, q, np.zeros(K.NDOF), ps)).max() < 1e-6
    assert np.abs(static_residual(q, pn)).max() < 1e-6
    d = params.derive(load_model(["model.Td=-800"]))
    delta_today = R.mesh_deflection(0.0, q, np.zeros(K.NDOF), ps)[0]
    assert delta_today == pytest.approx(-800 / (d.rb1 * 6e8) - bl, rel=1e-9)
    assert delta == pytest.approx(-800 / (d.rb1 * 6e8), rel=1e-9)


# --- dead zone: free vibration of a two-inertia pair --------------------------------------
@njit(cache=False)
def _pair_maxima(p: np.ndarray, delta0: float, dt: float, n_steps: int) -> np.ndarray:
    """Conservative torsional pair through the mesh (the kernel's ``_mesh``; rho, e, w, cm
    zero, so delta = rb1 theta1 - rb2 theta2): J1 theta1'' = -F d(delta)/d(theta1),
    J2 theta2'' = -F d(delta)/d(theta2). Starts at rest at delta = delta0; RK4; returns the
    times of the maxima of delta (sign change of delta', interpolated)."""
    q = np.zeros(K.NDOF)
    v = np.zeros(K.NDOF)
    y = np.array([delta0 / p[K.P_RB1], 0.0, 0.0, 0.0])  # theta1, theta2, rates
    k = np.empty((4, 4))
    times = np.empty(n_steps)
    n = 0
    prev = 0.0
    for i in range(n_steps):
        for stage in range(4):
            z = y.copy()
            if stage > 0:
                z += (0.5 if stage < 3 else 1.0) * dt * k[stage - 1]
            q[K.I_TH1], q[K.I_TH2], v[K.I_TH1], v[K.I_TH2] = z[0], z[1], z[2], z[3]
            f, _, d1, d2, _, _ = K._mesh(q, v, z[0], 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, p)
            k[stage, 0], k[stage, 1] = z[2], z[3]
            k[stage, 2], k[stage, 3] = -f * d1 / p[K.P_J1], -f * d2 / p[K.P_J2]
        y += dt / 6.0 * (k[0] + 2.0 * (k[1] + k[2]) + k[3])
        rate = p[K.P_RB1] * y[2] - p[K.P_RB2] * y[3]
        if prev > 0.0 and rate <= 0.0:
            times[n] = (i + prev / (prev - rate)) * dt
            n += 1
        prev = rate
    return times[:n]


@pytest.mark.parametrize("ratio", [1.2, 2.0, 5.0, 30.0])
def test_dead_zone_period_of_a_two_inertia_pair(base_p: np.ndarray, ratio: float) -> None:
    """T = 2 pi/wn + 4 b/(wn (A - b)) (docs/model.md) for amplitude A = ratio b about the
    centre of the dead zone, half-backlash b, wn^2 = km (rb1^2/J1 + rb2^2/J2)."""
    b = 1e-5
    p = params.with_values(base_p, rho1=0.0, rho2=0.0, em=0.0, er=0.0, w1=0.0, w2=0.0,
                           we=0.0, cm=0.0, tvms=0.0, bl=2 * b)  # fmt: skip
    wn = math.sqrt(p[K.P_KM] * (p[K.P_RB1] ** 2 / p[K.P_J1] + p[K.P_RB2] ** 2 / p[K.P_J2]))
    amplitude = ratio * b
    expected = 2 * math.pi / wn + 4 * b / (wn * (amplitude - b))
    dt = expected / 4000
    maxima = _pair_maxima(p, amplitude - b, dt, 6 * 4000 + 10)  # delta = A - b: dc = A
    assert maxima.size >= 5
    np.testing.assert_allclose(np.diff(maxima), expected, rtol=2e-6)
    # with no backlash it is the linear period
    p0 = params.with_values(p, bl=0.0)
    assert np.diff(_pair_maxima(p0, amplitude, dt, 4 * 4000))[0] == pytest.approx(
        2 * math.pi / wn, rel=2e-6)  # fmt: skip


# --- steady state ---------------------------------------------------------------------------
#: every step stored, 68.57 steps per mesh period (480/7): the samples are not locked to
#: the mesh, so their mean is the time average of the non-smooth force (docs/model.md)
UNLOCKED = ["solver.progress=false", "solver.dt=1.75e-5", "solver.save_every=1",
            "solver.t_end=0.84", "solver.t_keep=0.42"]  # fmt: skip


@pytest.fixture(scope="module")
def option_runs() -> dict[str, Any]:
    # TVMS without the time-driven transmission error: e(t) and a stiffness that follows the
    # rotation beat into a torque on the free rigid-body mode (docs/model.md), no steady state
    cases = {"tvms": ["model.mesh.tvms=rectangular", "model.mesh.e_r=0"],
             "backlash": ["model.mesh.backlash=1e-5"],
             "tvms_te": ["model.mesh.tvms=rectangular"]}  # fmt: skip
    return {name: run(load(UNLOCKED + over)) for name, over in cases.items()}


@pytest.mark.parametrize("case", ["tvms", "backlash"])
def test_mean_mesh_force_is_the_transmitted_load(option_runs: dict[str, Any], case: str) -> None:
    """Steady state (0.42-0.84 s): the mean mesh force carries Td, Fm = Td/rb1 (measured
    within 4e-4 for both)."""
    ds = option_runs[case]
    d = params.derive(job_config(load())["model"])
    assert float(ds.Fm.mean()) == pytest.approx(800 / d.rb1, rel=0.01)


def test_backlash_run_separates_and_stores_the_contact(option_runs: dict[str, Any]) -> None:
    ds = option_runs["backlash"]
    contact = ds.mesh_contact.values
    assert set(np.unique(contact)) <= {-1.0, 0.0, 1.0}
    sep = ds.attrs["mesh_separated_fraction"]
    assert sep == pytest.approx(np.mean(contact == 0), abs=1e-15) and 0 < sep < 1
    assert ds.attrs["mesh_back_contact_fraction"] == pytest.approx(np.mean(contact == -1))
    assert np.all(ds.Fm.values[contact == 0] == 0.0)  # no force while apart
    assert "km_t" not in ds and "km_t" in option_runs["tvms"]


def test_no_static_mesh_load_starts_at_the_drive_side_edge() -> None:
    """Td = 0 with backlash: the equilibrium has delta = 0 (edge of the dead zone), the
    modes are those with the teeth in contact, and the run goes on."""
    over = ["model.Td=0", "model.mesh.backlash=1e-5"]
    p = params.pack(load_model(over))
    q = static_equilibrium(p)
    # delta of the run's own mean mesh (e_m unshifted): the drive side's edge, not the back's
    assert abs(R.mesh_deflection(0.0, q, np.zeros(K.NDOF), _static_mesh(p))[0]) < 1e-15
    ds = run(load([*over, "solver.progress=false", "solver.t_end=0.2", "solver.t_keep=0.1"]))
    p0 = params.pack(load_model(["model.Td=0"]))
    expected = modes(static_equilibrium(p0), p0).frequencies
    np.testing.assert_allclose(ds.attrs["natural_frequencies_Hz"][1:], expected[1:], rtol=1e-9)
    assert 0 < ds.attrs["mesh_separated_fraction"] < 1


def _static_mesh(p: np.ndarray) -> np.ndarray:
    """The run's parameters without eccentricity or TE fluctuation (the static problem's),
    its mean transmission error e_m kept as configured."""
    return params.with_values(p, rho1=0.0, rho2=0.0, er=0.0)


def test_a_small_drive_load_is_carried_on_the_drive_side() -> None:
    """Td = 0.01 N m (a mesh force of 0.1 N) with backlash: the static teeth touch on the
    drive side (delta = F/km > 0), whatever the size of the load; only a negative load
    puts them on the back side (delta < -backlash)."""
    for td, side in ((0.01, 1.0), (-0.01, -1.0)):
        p = params.pack(load_model([f"model.Td={td}", "model.mesh.backlash=1e-5"]))
        q = static_equilibrium(p)
        delta = R.mesh_deflection(0.0, q, np.zeros(K.NDOF), _static_mesh(p))[0]
        if side > 0:
            assert 0.0 < delta < 1e-10
        else:
            assert -1e-5 - 1e-10 < delta < -1e-5


def _theta2(over: list[str], dt: float) -> np.ndarray:
    every = round(2e-4 / dt)
    ds = run(load([*over, "solver.progress=false", f"solver.dt={dt!r}",
                   f"solver.save_every={every}", "solver.t_end=0.12",
                   "solver.t_keep=0.02"]))  # fmt: skip
    return ds.theta2.values


@pytest.mark.parametrize("over", [["model.mesh.tvms=rectangular"], ["model.mesh.backlash=1e-5"]])
def test_step_convergence_with_non_smooth_mesh(over: list[str]) -> None:
    """theta2 over 0.02-0.12 s against dt = 3.125e-7 s: the error falls with the step
    (measured: 1.8e-3 -> 3.2e-4 with TVMS, 1.1e-3 -> 1.4e-4 with backlash, as a fraction
    of the peak-to-peak, from dt = 2e-5 to 2.5e-6 s; order about 1, docs/model.md)."""
    ref = _theta2(over, 3.125e-7)
    err = [np.abs(_theta2(over, dt) - ref).max() / np.ptp(ref) for dt in (2e-5, 2.5e-6)]
    assert err[0] < 5e-3  # the default step: within 0.5 % of the peak-to-peak
    assert err[1] < err[0] / 3 and err[1] < 5e-4
    assert err[1] > 1e-6  # not the order 4 of the smooth model (5e-7 at 2e-5 s)


def test_tvms_with_time_driven_te_beats_and_momentum_accounts(option_runs: dict[str, Any]) -> None:
    """TVMS (follows the rotation) with e(t) (follows time): the window mean of F_m drifts
    away from Td/rb1 (the beat of docs/model.md), and the angular momentum change of driver
    and gear 1 accounts for it: rb1 mean(F_m) = Td - d(Jd theta_d' + J1 theta1')/T."""
    ds = option_runs["tvms_te"]
    model = job_config(load())["model"]
    rb1, td = params.derive(model).rb1, float(model["Td"])
    t, fm = ds.time.values, ds.Fm.values
    momentum = model["Jd"] * ds.theta_d_dot.values + model["gear1"]["J"] * ds.theta1_dot.values
    means = []
    for w in np.array_split(np.arange(t.size), 4):
        span = t[w[-1]] - t[w[0]]
        mean = np.trapezoid(fm[w], t[w]) / span
        balance = td - (momentum[w[-1]] - momentum[w[0]]) / span
        assert rb1 * mean == pytest.approx(balance, abs=2e-3 * td)
        means.append(rb1 * mean / td - 1)
    assert np.ptp(means) > 0.01  # the beat: window means differ by more than 1 % of Td
