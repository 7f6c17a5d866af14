"""The run-up: the ramped reference rotation in the kernel, its physics and the analysis.

Oracles: a sympy Lagrangian of an eccentric gear on an accelerating reference (the
inertial terms), the kernel at constant speed at the instantaneous speed of the ramp (a
separate code path, itself checked against sympy and tests/reference.py), a closed form
of the quasi-static mesh force under constant acceleration, convergence under step
refinement, a zero-rate ramp against the constant-speed run, and synthetic chirps for the
order tracking.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from gearpipe import kernel as K
from gearpipe import runup
from gearpipe.config import job_config, load
from gearpipe.params import ConfigError, derive, pack, with_values
from gearpipe.simulate import run

RAMP = ["model/driver=speed_ramp", "model.n1=200", "solver.progress=false"]


def _states(ds) -> np.ndarray:
    return np.column_stack([ds[c].values for c in K.COORDS]
                           + [ds[f"{c}_dot"].values for c in K.COORDS])  # fmt: skip


def test_inertial_terms_of_an_accelerating_reference_sympy() -> None:
    """Lagrange for one eccentric gear, phi = Phi(t) + theta with any Phi: the
    accelerations differ from those with Phi'' = 0 by exactly (0, 0, -Phi'') in
    (x, y, theta) -- what the kernel does (acc[theta] -= alpha, x'' and y'' unchanged)."""
    t = sp.symbols("t")
    m, J, rho, c = sp.symbols("m J rho c", positive=True)
    Phi = sp.Function("Phi")(t)
    x, y, th = (sp.Function(n)(t) for n in ("x", "y", "theta"))
    phi = Phi + th
    G = sp.Matrix([x + rho * sp.cos(phi), y - rho * sp.sin(phi)])  # gear 1 (eq 2)
    T = J * sp.diff(phi, t) ** 2 / 2 + m * (G.diff(t).T * G.diff(t))[0] / 2
    V = c * (x**2 + y**2 + th**2) / 2  # any restoring potential
    L = T - V
    q = [x, y, th]
    eqs = [sp.diff(sp.diff(L, sp.diff(qi, t)), t) - sp.diff(L, qi) for qi in q]
    acc = sp.symbols("ax ay ath")
    a_phi = sp.symbols("alpha")
    subs = {sp.diff(qi, t, 2): a for qi, a in zip(q, acc)}
    subs[sp.diff(Phi, t, 2)] = a_phi
    sol = sp.solve([e.subs(subs) for e in eqs], acc, dict=True)[0]
    diff = [sp.simplify(sol[a] - sol[a].subs(a_phi, 0)) for a in acc]
    assert diff == [0, 0, -a_phi]


def test_ramp_rhs_is_the_constant_speed_rhs_at_the_instantaneous_speed() -> None:
    """During the ramp the kernel equals the constant-speed kernel at n1 tau' (phases
    w_k tau = w_k' t' at t' = tau/tau'), with the feed-forward torque added to Td and the
    reference accelerations w_k tau'' taken off the angles."""
    cfg = job_config(load(RAMP + ["model.driver.n1_end=900", "model.driver.ramp_duration=2",
                                  "model.gear1.rho=1e-3", "model.gear2.rho=3e-3"]))  # fmt: skip
    p = pack(cfg["model"])
    rng = np.random.default_rng(3)
    out, ref = np.empty(K.NSTATE), np.empty(K.NSTATE)
    for t in (0.7, 1.3, 2.4):  # before the ramp end (t0 = 0.5 s, T = 2 s) and after it
        tau, dtau, ddtau = K.reference_time(t, p)
        model = dict(cfg["model"], n1=cfg["model"]["n1"] * dtau)
        pc = pack(model)
        pc = with_values(pc, Td=pc[K.P_TD] + p[K.P_JR] * p[K.P_W1] * ddtau, rgain=0.0)
        s = np.concatenate([rng.normal(scale=1e-6, size=K.NDOF),
                            rng.normal(scale=1e-3, size=K.NDOF)])  # fmt: skip
        K.rhs(t, s, p, out)
        K.rhs(tau / dtau, s, pc, ref)
        for i, w in ((K.I_THD, p[K.P_W1]), (K.I_TH1, p[K.P_W1]), (K.I_TH2, p[K.P_W2]),
                     (K.I_THL, p[K.P_W2])):  # fmt: skip
            ref[K.NDOF + i] -= w * ddtau
        np.testing.assert_allclose(out, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
        assert (ddtau > 0) == (t < 2.5)
        # the stored forces too (mesh force and deflection rate use the reference speeds)
        f = K.forces(np.array([t]), s[None, :], p)[0]
        fc = K.forces(np.array([tau / dtau]), s[None, :], pc)[0]
        np.testing.assert_allclose(f, fc, rtol=1e-9, atol=1e-15)


def test_reference_time_is_the_integral_of_the_speed() -> None:
    """tau' and tau'' are the derivatives of tau (central differences), tau is continuous
    at the ramp's ends, and tau' goes from 1 to n1_end/n1."""
    p = pack(job_config(load(RAMP + ["model.driver.ramp_duration=2"]))["model"])
    h = 1e-6
    for t in (0.3, 0.5 + 1e-3, 1.0, 2.49, 2.51, 4.0):
        _tau, dtau, ddtau = K.reference_time(t, p)
        tp, dp, _ = K.reference_time(t + h, p)
        tm, dm, _ = K.reference_time(t - h, p)
        assert abs((tp - tm) / (2 * h) - dtau) < 1e-8
        assert abs((dp - dm) / (2 * h) - ddtau) < 1e-6
    for edge in (0.5, 2.5):  # continuous: the jump over 2e-12 s is the slope times it
        jump = K.reference_time(edge + 1e-12, p)[0] - K.reference_time(edge - 1e-12, p)[0]
        assert abs(jump) < 1e-10
    assert K.reference_time(0.1, p)[1] == 1.0
    for t in (2.51, 4.0, 9.0):  # after the ramp: the final speed, no acceleration
        _, dtau, ddtau = K.reference_time(t, p)
        assert dtau == pytest.approx(1000 / 200) and ddtau == 0.0


@pytest.mark.parametrize(
    "over",
    [
        ["model.driver.n1_end=200"],  # zero rate: gain 0
        ["model.driver.ramp_start=5"],
    ],
)  # ramp after the run
def test_zero_rate_ramp_is_the_constant_speed_run(over: list[str]) -> None:
    short = ["solver.t_end=0.05", "solver.t_keep=0.0", "solver.save_every=1"]
    ramp = run(load(RAMP + short + over))
    const = run(
        load(["model/driver=speed_control", "model.n1=200", "solver.progress=false"] + short)
    )
    a, b = _states(ramp), _states(const)
    assert np.max(np.abs(a - b) / np.abs(b).max(axis=0)) <= 1e-12


def test_constant_speed_path_untouched(base_model) -> None:
    """The paper's model packs no ramp (tau = t exactly)."""
    p = pack(base_model)
    assert p[K.P_RGAIN] == 0.0
    assert K.reference_time(1.234, p) == (1.234, 1.0, 0.0)


def test_quasi_static_mesh_force_under_the_ramp_acceleration() -> None:
    """No eccentricity, no transmission-error ripple: under a slowly varying reference
    acceleration (2 s ramp, 0.5 Hz against the 29.6 Hz first mode) the mesh force is
    quasi-static, the load's torque plus the torque that accelerates gear 2 and the load,
    F = (Tl + (J2 + Jl) alpha2)/rb2, alpha2 = w2 tau'' (closed form of the torsional
    balance of gear 2 and load; F is linear in alpha2, so window means compare); and the
    feed-forward leaves the driver on its set point (theta_d ~ 0 instead of the lag
    Jr alpha1/ki without it)."""
    over = RAMP + ["model.gear1.rho=0", "model.gear2.rho=0", "model.mesh.e_r=0",
                   "model.driver.n1_end=300", "model.driver.ramp_start=0.1",
                   "model.driver.ramp_duration=2.0", "solver.t_end=1.3", "solver.t_keep=0.9",
                   "solver.save_every=1"]  # fmt: skip
    cfg = load(over)
    ds = run(cfg)
    model = job_config(cfg)["model"]
    d = derive(model)
    p = pack(model)
    ddtau = np.mean([K.reference_time(float(t), p)[2] for t in ds.time.values])
    a1, a2 = d.w1 * ddtau, d.w2 * ddtau
    expected = (d.Tl + (model["gear2"]["J"] + model["Jl"]) * a2) / d.rb2
    static = d.Tl / d.rb2
    fm = float(ds.Fm.mean())
    assert expected - static > 0.5 * static  # the inertial torque counts
    assert abs(fm - expected) <= 2e-3 * (expected - static), (fm, expected, static)
    lag = p[K.P_JR] * a1 / d.ki
    assert abs(float(ds.theta_d.mean())) < 1e-2 * lag


def test_ramp_converges_at_order_four() -> None:
    """RK4 through the start of the ramp (off the step grid: the acceleration is
    continuous there): errors of y1 and theta2 against dt/8 fall by about 16 per
    halving."""
    runs = {}
    for k, dt in ((2, 2e-5), (4, 1e-5), (8, 5e-6), (16, 2.5e-6)):
        # 50 (r/min)/s, about the run-up's rate (40)
        over = RAMP + ["model.driver.n1_end=210", "model.driver.ramp_start=0.0201234",
                       "model.driver.ramp_duration=0.2",
                       "solver.t_end=0.08", "solver.t_keep=0.0", f"solver.dt={dt}",
                       f"solver.save_every={5 * k}"]  # fmt: skip
        runs[dt] = run(load(over))
    ref = runs[2.5e-6]
    for name in ("y1", "theta2"):
        err = [float(np.abs(runs[dt][name].values - ref[name].values).max())
               for dt in (2e-5, 1e-5, 5e-6)]  # fmt: skip
        assert math.log2(err[0] / err[1]) > 3.5, (name, err)
        assert math.log2(err[1] / err[2]) > 3.5, (name, err)


def test_order_tracking_reads_a_locked_sinusoid() -> None:
    """A sinusoid locked to an order of the ramp (phase r phi1(t)) reads its amplitude in
    every frame; the STFT's largest bin sits at the order's frequency."""
    p = pack(job_config(load(RAMP + ["model.driver.ramp_start=0",
                                     "model.driver.ramp_duration=4"]))["model"])  # fmt: skip
    fs = 5000.0
    t = np.arange(0, 4.0, 1 / fs)
    angle, _n = runup.reference(t, p)
    ratio, amp = 4.0, 3e-6  # f2 of the base pair
    x = amp * np.sin(ratio * angle + 0.3) + 1e-6 * t  # + a trend, removed per frame
    nwin, hop = 1250, 312
    oa = runup.order_amplitude(x, angle, ratio, nwin, hop)
    # 5e-3: the image at -f (13-27 Hz away, 3-7 bins of the Hann window) leaks about -50 dB
    np.testing.assert_allclose(oa, amp, rtol=5e-3)
    centres, freqs, spec = runup.stft(x, fs, 0.25, 0.75)
    f_order = ratio * runup.speed(centres, p) / 60
    peak = freqs[np.argmax(spec, axis=1)]
    assert np.all(np.abs(peak - f_order) <= freqs[1])


def test_passages_find_a_resonance_and_not_the_ripple() -> None:
    """A resonance peak (single-degree-of-freedom amplitude against speed) on a rippled
    background: one passage, at its speed."""
    n = np.linspace(200, 1000, 321)
    f = 6 * n / 60
    fn, zeta = 50.0, 0.03
    curve = 1 / np.sqrt((1 - (f / fn) ** 2) ** 2 + (2 * zeta * f / fn) ** 2)
    curve *= 1 + 0.3 * np.sin(np.arange(n.size) * 2.1)  # beats: narrow bumps
    found = runup.passages(curve, 6.0, 12)
    assert found.size == 1
    assert abs(n[found[0]] - 60 * fn / 6) < 5


def test_crossings_closed_form() -> None:
    got = runup.crossings(np.array([0.2, 30.0, 500.0]), {"f2": 4.0, "fm": 100.0}, 200, 1000)
    assert got == [("fm", 2, 500.0, 300.0), ("f2", 1, 30.0, 450.0)]


@pytest.mark.parametrize(("over", "key"), [
    (["model/driver=constant_torque", "model.driver.n1_end=900"], "model.driver.n1_end"),
    (["model.driver.ramp_duration=0"], "model.driver.ramp_duration"),
    (["model.driver.n1_end=-5"], "model.driver.n1_end"),
])  # fmt: skip
def test_bad_ramp_names_the_parameter(over: list[str], key: str) -> None:
    with pytest.raises(ConfigError, match=key):
        pack(job_config(load(RAMP + over))["model"])


@pytest.mark.slow
def test_runup_file_and_findings(tmp_path) -> None:
    """A short run-up through the pipeline function: a self-describing file (units and
    long names everywhere) and findings computed from it."""
    out = tmp_path / "runup.nc"
    runup.run_file(["model.driver.ramp_duration=2", "solver.t_end=2.5"], out)
    from gearpipe.dataset import read

    ds = read(out)
    for name in list(ds.data_vars) + list(ds.coords):
        assert "long_name" in ds[name].attrs, name
        if ds[name].dtype.kind == "f" and name not in ("mode",):
            assert "units" in ds[name].attrs, name
    assert float(ds.n1_ref.min()) == pytest.approx(200) and float(ds.n1_ref.max()) == pytest.approx(
        1000, rel=1e-3
    )
    lines = runup.findings(out)
    assert lines[0] == "### Run-up"
    assert "figures/runup_spectrogram.png" in "\n".join(lines)
    rows = [ln for ln in lines if ln.startswith("| y1") or ln.startswith("| yb1")]
    assert len(rows) == ds.sizes.get("passage", 0)
