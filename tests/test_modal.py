"""The mode solver (gearpipe.linear, gearpipe.modal): closed forms, the free vibration of the
full nonlinear model, the cage-angle bands, tracking, naming and the settings."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from gearpipe import kernel as K
from gearpipe import modal
from gearpipe.equilibrium import static_equilibrium
from gearpipe.integrate import Grid, rk4
from gearpipe.linear import (
    CAGE_TIME,
    LinearSystem,
    at_cage_angles,
    damped_modes,
    elastic_modes,
    linear_system,
    modes,
    undamped,
)
from gearpipe.modal import track
from gearpipe.params import ConfigError, with_values

SETTINGS = modal.ModeSettings(cage_angles=6, name_energy_fraction=0.6, name_max_parts=2)


@pytest.fixture(scope="module")
def small(base_model):
    """Modes of the base model on a 6 x 6 cage-angle grid (about a second)."""
    return modal.compute(base_model, SETTINGS)


# --- closed forms -------------------------------------------------------------------------


def test_two_mass_chain_grounded_closed_form():
    """m1 on k1 to ground, k2 between m1 and m2: w^2 = (b -+ sqrt(b^2 - 4 k1 k2/(m1 m2)))/2,
    b = (k1 + k2)/m1 + k2/m2."""
    m1, m2, k1, k2 = 3.0, 0.7, 2.0e6, 5.0e5
    M = np.diag([m1, m2])
    Kmat = np.array([[k1 + k2, -k2], [-k2, k2]])
    sys_ = LinearSystem(M=M, C=np.zeros((2, 2)), K=Kmat, asymmetry=0.0)
    f, V = elastic_modes(sys_, None)
    b = (k1 + k2) / m1 + k2 / m2
    d = math.sqrt(b * b - 4 * k1 * k2 / (m1 * m2))
    exact = np.sqrt([(b - d) / 2, (b + d) / 2]) / (2 * np.pi)
    assert np.allclose(f, exact, rtol=1e-12)
    assert np.allclose(V.T @ M @ V, np.eye(2), atol=1e-12)  # unit modal mass


@pytest.mark.parametrize("scale", [1.0, 10.0])
def test_free_two_mass_chain_rigid_mode_and_damping_closed_form(scale: float):
    """Free-free pair k, c between m1 and m2: the rigid mode at 0 exactly, the elastic one at
    w_n^2 = k/mu (mu = m1 m2/(m1 + m2)), zeta = c/(2 sqrt(k mu)), w_d = w_n sqrt(1 - zeta^2);
    every shape of unit modal mass. Masses, stiffness and damping times ``scale`` keep the
    frequencies and the damping ratio (tens of kilograms, as the gears: the pairing of the
    state-space eigenvectors with the modes must not depend on the mass scale)."""
    m1, m2, k, c = 2.0 * scale, 5.0 * scale, 1.0e6 * scale, 300.0 * scale
    M = np.diag([m1, m2])
    E = np.array([[1.0, -1.0], [-1.0, 1.0]])
    sys_ = LinearSystem(M=M, C=c * E, K=k * E, asymmetry=0.0)
    f, V = elastic_modes(sys_, np.array([1.0, 1.0]))
    assert np.allclose(V.T @ M @ V, np.eye(2), atol=1e-12)  # the rigid mode's too
    mu = m1 * m2 / (m1 + m2)
    wn = math.sqrt(k / mu)
    assert f[0] == 0.0
    assert f[1] == pytest.approx(wn / (2 * np.pi), rel=1e-12)
    fd, zeta = damped_modes(sys_, V)
    z = c / (2 * math.sqrt(k * mu))
    assert math.isnan(fd[0]) and math.isnan(zeta[0])  # the free rigid body does not oscillate
    assert zeta[1] == pytest.approx(z, rel=1e-9)
    assert fd[1] == pytest.approx(wn * math.sqrt(1 - z * z) / (2 * np.pi), rel=1e-9)


def _chain_frequencies(inertias, springs) -> np.ndarray:
    """Free chain of inertias joined by springs: the roots of det(K - w^2 J) = 0 from the
    continuant recurrence of the tridiagonal determinant (a polynomial in w^2)."""
    P = np.polynomial.Polynomial
    n = len(inertias)
    diag = [P([(springs[i - 1] if i > 0 else 0) + (springs[i] if i < n - 1 else 0),
               -inertias[i]]) for i in range(n)]  # fmt: skip
    f_prev, f = P([1.0]), diag[0]
    for i in range(1, n):
        f_prev, f = f, diag[i] * f - springs[i - 1] ** 2 * f_prev
    lam = np.sort(f.roots().real)
    return np.sqrt(np.clip(lam, 0, None)) / (2 * np.pi)


def test_torsional_chain_alone_against_its_characteristic_polynomial(base_model):
    """With the shafts' bending and the bearings made rigid (ks x 1e9, kb x 1e12), the torsional
    modes of the compiled model are those of the chain Jd -kt1- J1 -mesh- J2 -kt2- Jl,
    referred to shaft I (angles of shaft II times rb2/rb1): inertias Jd, J1, J2 (rb1/rb2)^2,
    Jl (rb1/rb2)^2, springs kt1, km rb1^2, kt2 (rb1/rb2)^2."""
    from gearpipe.params import derive, pack

    p = pack(base_model)
    p = with_values(p, ks1=p[K.P_KS1] * 1e9, ks2=p[K.P_KS2] * 1e9,
                    kb1=p[K.P_KB1] * 1e12, kb2=p[K.P_KB2] * 1e12)  # fmt: skip
    q = static_equilibrium(p)
    pm = modal.point_modes(p, 0.0, 0.0, q)
    d = derive(base_model)
    r = d.rb1 / d.rb2
    m = base_model
    exact = _chain_frequencies(
        [m["Jd"], m["gear1"]["J"], m["gear2"]["J"] * r * r, m["Jl"] * r * r],
        [m["shaft1"]["kt"], m["mesh"]["km"] * d.rb1**2, m["shaft2"]["kt"] * r * r])
    # the torsional modes: those with most of their kinetic energy in the four angles
    tors = [K.I_THD, K.I_TH1, K.I_TH2, K.I_THL]
    share = [(pm.shapes[tors, j] ** 2 * np.diag(pm.system.M)[tors]).sum()
             / (pm.shapes[:, j] ** 2 * np.diag(pm.system.M)).sum() for j in range(K.NDOF)]
    found = np.sort(pm.frequency[np.array(share) > 0.99])
    assert len(found) == 4
    assert found[0] == 0.0
    assert np.allclose(found[1:], exact[1:], rtol=1e-6)  # 5e-5 off with ks, kb x 1e7
    assert exact[0] < 1e-6 * exact[1]


def test_reference_point_agrees_with_the_existing_linearisation(base_model, base_p, q_eq):
    """Cage angles 0 reproduce linear.modes (the t = 0 linearisation) and its equilibrium:
    the elastic modes to 1e-7; the rigid-body mode is zero in both up to rounding (linear.modes
    takes the root of an eigenvalue of about 1e-16 of the largest, clipped at 0 if negative)."""
    pm = modal.point_modes(base_p, 0.0, 0.0, q_eq)
    assert np.allclose(pm.q_eq, q_eq, rtol=0, atol=1e-15)
    lin = modes(q_eq, base_p).frequencies
    assert np.allclose(pm.frequency[1:], lin[1:], rtol=1e-7, atol=1e-6)
    assert abs(pm.frequency[0]) < 1e-4 and abs(lin[0]) < 1e-4 < lin[1]


# --- against the full nonlinear model ---------------------------------------------------


def _fft_peak(x: np.ndarray, dt: float) -> float:
    """Frequency (Hz) of the largest line: Hann window, zero padding x 16, parabolic
    interpolation of the log magnitude."""
    x = (x - x.mean()) * np.hanning(len(x))
    n = 16 * len(x)
    a = np.abs(np.fft.rfft(x, n))
    i = int(np.argmax(a[1:])) + 1
    la, lb, lc = np.log(a[i - 1 : i + 2])
    return (i + 0.5 * (la - lc) / (la - 2 * lb + lc)) / (n * dt)


def test_free_vibration_of_the_full_model_matches_every_mode(base_p, q_eq):
    """Start the compiled nonlinear model (undamped, no eccentricity or TE fluctuation,
    cages held at angle 0) at the equilibrium plus a small displacement along one mode
    (1e-3 of the static length scale); the FFT of the coordinate that moves most gives that
    mode's natural frequency within 0.5 %, for every elastic mode (30 Hz to 2 kHz)."""
    pm = modal.point_modes(base_p, 0.0, 0.0, q_eq)
    p = with_values(undamped(at_cage_angles(base_p, 0.0, 0.0)), wc1=0.0, wc2=0.0)
    radii = np.where([n.startswith("theta") for n in K.COORDS], base_p[K.P_RB1], 1.0)
    errors = []
    for m in range(1, K.NDOF):
        f, shape = pm.frequency[m], pm.shapes[:, m]
        amp = 1e-3 * 7.4e-5 / np.abs(shape * radii).max()
        dt = min(2e-5, 1 / (f * 100))
        s0 = np.concatenate([q_eq + amp * shape, np.zeros(K.NDOF)])
        t_end = round(60 / (f * dt)) * dt
        _, states = rk4(s0, p, Grid.from_solver(dt, t_end, 0.0, 1), guard=1.0, progress=False)
        j = int(np.argmax(np.abs(shape * radii)))
        errors.append(_fft_peak(states[:, j], dt) / f - 1)
    assert np.max(np.abs(errors)) < 5e-3, errors
    print("largest relative error", np.max(np.abs(errors)))


def test_free_decay_of_the_damped_full_model_gives_damped_frequency_and_ratio(base_p, q_eq):
    """The damped compiled model (no eccentricity or TE fluctuation, cages at 0) started
    along each undamped mode: its modal coordinate phi^T M (q - q_eq) is fitted by
    A exp(-zeta w_n t) cos(w_d t + phase) over 8 periods; w_d and zeta agree with the
    state-space eigenvalues within 0.5 % and 2 % (damping is not proportional, so the
    start excites the other modes a little: this bounds that as well)."""
    from scipy.optimize import curve_fit

    pm = modal.point_modes(base_p, 0.0, 0.0, q_eq)
    p = with_values(at_cage_angles(base_p, 0.0, 0.0), wc1=0.0, wc2=0.0)
    M = pm.system.M
    for m in range(1, K.NDOF):
        f, shape = pm.frequency[m], pm.shapes[:, m]
        dt = min(2e-5, 1 / (f * 100))
        t_end = round(8 / (f * dt)) * dt
        s0 = np.concatenate([q_eq + 1e-9 / np.abs(shape).max() * shape, np.zeros(K.NDOF)])
        t, states = rk4(s0, p, Grid.from_solver(dt, t_end, 0.0, 1), guard=1.0, progress=False)
        eta = (states[:, : K.NDOF] - q_eq) @ M @ shape

        def decay(t, a, z, fd, ph, f=f):
            return a * np.exp(-z * 2 * np.pi * f * t) * np.cos(2 * np.pi * fd * t + ph)

        (_, z, fd, _), _ = curve_fit(decay, t, eta, p0=[eta[0], pm.damping_ratio[m],
                                                          pm.damped_frequency[m], 0.0])  # fmt: skip
        sigma, wd = z * 2 * np.pi * f, 2 * np.pi * fd
        assert fd == pytest.approx(pm.damped_frequency[m], rel=5e-3), m
        assert sigma / np.hypot(sigma, wd) == pytest.approx(pm.damping_ratio[m], rel=2e-2), m


def test_the_free_rigid_body_mode_is_mode_zero_and_changes_no_deflection(small, base_p):
    assert np.all(small.natural_frequency.values[0] == 0.0)
    assert str(small.mode_name.values[0]) == modal.RIGID_NAME
    assert small.attrs["rigid_body_residual"] < 1e-8
    assert np.isnan(small.damping_ratio_mean.values[0])
    assert np.all(small.natural_frequency.values[1:] > 20.0)


def test_speed_control_grounds_the_rigid_body_mode(base_model):
    """With the PI driver the lowest mode is the controller's: its bandwidth and damping
    ratio (0.2 Hz, 0.7 by default), from the same solver."""
    from gearpipe.config import load_model

    model = load_model(["model/driver=speed_control"])
    ds = modal.compute(model, modal.ModeSettings(2, 0.6, 2))
    drv = model["driver"]
    assert ds.natural_frequency.values[0].mean() == pytest.approx(drv["bandwidth_Hz"], rel=1e-3)
    assert ds.damping_ratio_mean.values[0] == pytest.approx(drv["damping_ratio"], rel=1e-2)


# --- bands over the cage angles, tracking, names -------------------------------------------


def test_bands_are_resolved_by_the_grid(base_model, small):
    """The band edges on 6 x 6 cage angles agree with those on 12 x 12 within 2 % of the
    widest band; the bands are real (the widest spans more than 1 Hz)."""
    fine = modal.compute(base_model, modal.ModeSettings(12, 0.6, 2))
    width = float((fine.frequency_max - fine.frequency_min).max())
    assert width > 1.0
    for edge in ("frequency_min", "frequency_max"):
        assert np.abs(fine[edge].values - small[edge].values).max() < 0.02 * width
    assert np.all(fine.tracking_mac_min.values > 0.9)


def test_equilibrium_at_other_cage_angles_balances_the_forces(base_p, q_eq):
    ps = at_cage_angles(base_p, 0.1, 0.25)
    q = modal.equilibrium_at(q_eq, ps)
    r = np.abs(modal.mass_matrix(CAGE_TIME, q, ps) @ modal._accelerations(q, ps, CAGE_TIME))
    assert r.max() < 1e-6
    assert np.abs(q - q_eq).max() > 1e-10  # the balls moved: so did the equilibrium


def test_track_follows_permuted_modes():
    rng = np.random.default_rng(1)
    M = np.diag(rng.uniform(1, 3, 5))
    A = np.linalg.qr(rng.normal(size=(5, 5)))[0]
    perm = np.array([3, 0, 4, 1, 2])
    order, mac = track(A, A[:, perm] * -1.0, M)
    assert np.array_equal(perm[order], np.arange(5))
    assert np.allclose(mac, 1.0)


def test_names_say_what_moves():
    st = modal.ModeSettings(4, 0.6, 2)
    idx = {n: i for i, n in enumerate(K.COORDS)}

    def name(pairs, kin=None):
        v = np.zeros(K.NDOF)
        for c, a in pairs.items():
            v[idx[c]] = a
        e = v**2 / (v**2).sum()
        return modal.name_of(v, e, e, st)

    assert name({"y2": 1.0}) == "driven-gear lateral y"
    assert name({"theta1": 1.0, "theta2": -1.0}) == "torsional gear pair"
    assert name({"yb3": 1.0, "yb4": -1.0}) == "shaft-II bearings y, opposed"
    assert name({"xb1": 1.0, "xb2": 1.0}) == "shaft-I bearings x, in phase"
    assert name({"x1": 0.8, "theta2": 0.75}) == "driving-gear lateral x + torsional driven gear"
    assert modal.unique(["a", "b", "a"]) == ["a", "b", "a (2)"]


def test_dataset_has_units_and_long_names_everywhere(small):
    for name in [*small.data_vars, *small.coords]:
        assert "units" in small[name].attrs and "long_name" in small[name].attrs, name
    assert set(small.natural_frequency.dims) == {"mode", "cage_angle_1", "cage_angle_2"}
    assert small.sizes["coordinate"] == K.NDOF


def test_bad_settings_stop_with_one_line_and_no_file(tmp_path, base_model):
    good = modal.read_settings()
    for key, value in [("cage_angles", 1), ("cage_angles", 2.5), ("name_energy_fraction", 0.0),
                       ("name_energy_fraction", 1.5), ("name_max_parts", 0)]:  # fmt: skip
        bad = copy.deepcopy(good)
        bad["modes"][key] = value
        path = tmp_path / "modal.yaml"
        path.write_text(__import__("yaml").safe_dump(bad))
        with pytest.raises(ConfigError, match=rf"^modes\.{key}="):
            modal.modes_file(base_model, path, tmp_path / "modes.nc")
        assert not (tmp_path / "modes.nc").exists()


def test_a_slow_speed_controller_keeps_its_low_mode() -> None:
    """Speed control grounds the rigid-body mode at the controller's bandwidth (ki = J w_c^2):
    at 0.05 Hz its w^2 = 0.099 (rad/s)^2, and the full problem (no rigid mode taken out)
    returns it as is, not clipped up with the rounding of a zero eigenvalue."""
    from gearpipe import params
    from gearpipe.config import load_model
    from gearpipe.equilibrium import static_parameters

    model = load_model(["model/driver=speed_control", "model.driver.bandwidth_Hz=0.05"])
    p = params.pack(model)
    q = static_equilibrium(p)
    system = linear_system(q, undamped(static_parameters(p)))
    f, _ = elastic_modes(system, None)
    assert f[0] == pytest.approx(0.05, rel=1e-4)
    assert f[1] > 20  # the elastic modes


def test_rigid_residual_closed_form():
    """|K u| / (|K|_2 |u|): K = diag(2, 1), u = (0, 3) gives 3 / (2 x 3) = 1/2, and a mode
    that changes no deflection gives 0."""
    from gearpipe.linear import rigid_residual

    sys_ = LinearSystem(M=np.eye(2), C=np.zeros((2, 2)), K=np.diag([2.0, 1.0]), asymmetry=0.0)
    assert rigid_residual(sys_, np.array([0.0, 3.0])) == pytest.approx(0.5, rel=1e-15)
    free = LinearSystem(M=np.eye(2), C=np.zeros((2, 2)), K=np.array([[1.0, -1.0], [-1.0, 1.0]]),
                        asymmetry=0.0)  # fmt: skip
    assert rigid_residual(free, np.array([2.0, 2.0])) == 0.0


def test_the_two_routes_to_the_undamped_modes_agree(base_p, q_eq):
    """``modes`` (the full problem through the Cholesky factor of M, at t = 0) and
    ``elastic_modes`` of ``linear_system`` at its default t = 0 (the rigid-body mode
    projected out) give the same elastic frequencies: 3e-13 apart here, while the cages'
    positions at t = 1 s move them by 6 %."""
    from gearpipe.equilibrium import static_parameters
    from gearpipe.params import rigid_body_mode

    ps = undamped(static_parameters(base_p))
    full = modes(q_eq, base_p).frequencies
    projected, _ = elastic_modes(linear_system(q_eq, ps), rigid_body_mode(ps))
    assert projected[0] == 0.0
    np.testing.assert_allclose(projected[1:], full[1:], rtol=1e-9)
