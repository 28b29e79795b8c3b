"""A rigid tendon for the paper's models (issue 17, `MuscleParameters.rigid_tendon`): the limit of a stiff compliant
tendon, the fibre on the path's geometry, numba against CasADi, a joint-solve round trip, and bad input."""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import cafaxc
from cafaxc.control.redundancy import dynamics_of, solve_joints
from cafaxc.engines.casadi_engine import symbolic_rhs
from cafaxc.engines.compiled import entries, velocity_forces_entry
from cafaxc.engines.kernel_io import KernelInputs
from cafaxc.models import get_model
from cafaxc.models.options import ModelOptions
from cafaxc.parameters import ParameterError, load_parameters, preset

sys.path.insert(0, str(Path(__file__).parent))
from test_redundancy import T, _one_muscle_per_joint  # noqa: E402

QUAD = preset("human-quadriceps")
RIGID = QUAD.replace(rigid_tendon=True)
MODELS = ("cafaxc", "dm", "hill", "cafac")


def _stiffer(params, factor):
    """The same tendon ``factor`` times stiffer: every strain divided by it (toe strain and linear stiffness scaled,
    so σ, which depends on k_lin ε_m/φ_m only, and the curve's shape stay)."""
    return params.replace(se_toe_strain=params.se_toe_strain / factor, se_stiffness=params.se_stiffness * factor)


def _runs(model, params, case):
    ramp = cafaxc.Ramp(velocity=-0.05, hold=0.1, duration=0.2, angle=90.0)
    u, mtu = {"twitch": (cafaxc.Pulse(), 90.0), "ramp": (1.0, ramp)}[case]
    # a tendon 1000 times stiffer is a stiff ODE for the Hill-type fibre rate: tight tolerances keep DP5 on it
    return cafaxc.simulate(model, params, u, mtu, duration=0.4, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("case", ["twitch", "ramp"])
def test_the_rigid_tendon_is_the_limit_of_a_stiffer_and_stiffer_tendon(model, case):
    rigid = _runs(model, RIGID, case)
    errors = []
    for factor in (1e2, 1e3):
        stiff = _runs(model, _stiffer(QUAD, factor), case)
        keep = np.ones(rigid.t.size, bool)
        if model in ("hill", "cafac") and case == "ramp":
            # the Hill force jumps with the velocity at the ramp's corners on a rigid tendon; a compliant one takes
            # a few ms (its stiffness over the force-velocity slope) to follow
            keep &= ~((rigid.t >= 0.1) & (rigid.t < 0.11)) & ~((rigid.t >= 0.3) & (rigid.t < 0.31))
        errors.append(np.max(np.abs(rigid.F_se - stiff.F_se)[keep]) / rigid.F_se.max())
    # measured ×1e3: 0.05–0.41 % of the peak (CaFaXC 0.08 % twitch, 0.11 % ramp; Hill 0.41 %, 0.38 %), ×1e2 ten
    # times that for every model and case: the error falls as 1/stiffness, the rigid form is the limit
    assert errors[1] < 5e-3, errors
    assert errors[1] < errors[0] / 8, errors


@pytest.mark.parametrize("model", MODELS)
def test_the_rigid_fibre_is_the_paths_geometry_and_moves_with_it(model):
    params = RIGID.replace(pennation=0.3)  # h = ℓ_opt sin 0.3
    mtu = cafaxc.Ramp(velocity=0.08, hold=0.05, duration=0.2, angle=70.0)
    run = cafaxc.simulate(model, params, 0.5, mtu, duration=0.3, dt=0.005)
    h = params.l_opt * math.sin(0.3)
    along = run.l_mt - params.se_slack
    geometry = np.hypot(along, h)
    np.testing.assert_allclose(run.states["l_ce"], geometry, rtol=0, atol=1e-9 * params.l_opt)
    cos_a = along / geometry
    v_mt = np.where((run.t >= 0.05) & (run.t < 0.25), 0.08, 0.0)  # right limits at the ramp's corners
    velocity = run.extra["velocity"]() if callable(run.extra.get("velocity")) else run.extra["velocity"]
    np.testing.assert_allclose(velocity, v_mt * cos_a, rtol=1e-12, atol=1e-15)
    # the tendon carries the fibre's force along it
    np.testing.assert_allclose(run.F_se, (run.F_ce + run.F_pe) * cos_a, rtol=1e-12)
    # and the Hill-type fibre force is the force-velocity relation's at that speed (eccentric: above isometric)
    if model in ("hill", "cafac"):
        iso = cafaxc.simulate(model, params, 0.5, 70.0, duration=0.3, dt=0.005)
        moving = (run.t > 0.1) & (run.t < 0.25)
        assert np.all(run.F_ce[moving] > iso.F_ce[0])


@pytest.mark.parametrize("model", ["cafaxc", "dm"])
def test_a_rigid_tendon_never_pushes(model):
    # a path shortening at 1 m/s (11 ℓ_opt/s, beyond v_max) drags the bridges past zero strain: F_CE + F_P < 0
    # (measured: -306 N CaFaXC, -346 N DM), where a tendon goes slack; the rigid one carries 0, not a push
    ramp = cafaxc.Ramp(velocity=-1.0, hold=0.05, duration=0.05, angle=110.0)
    run = cafaxc.simulate(model, RIGID, 0.3, ramp, duration=0.2, dt=0.001)
    fibre = run.F_ce + run.F_pe
    assert fibre.min() < -0.05 * QUAD.f_max
    np.testing.assert_allclose(run.F_se, np.maximum(fibre, 0.0), rtol=1e-12, atol=1e-9)  # unpennated: cos α = 1


@pytest.mark.parametrize("model", MODELS)
def test_numba_and_casadi_give_the_same_rigid_right_hand_side_and_forces(model):
    m = get_model(model)
    params = RIGID.replace(pennation=0.2)
    p = m.pack(params, ModelOptions(), cafaxc.NumericalSettings())
    casadi_rhs = symbolic_rhs(model, params)
    exact = dynamics_of(model, ModelOptions(), hill_rounding=(0.0, 0.0), rigid_tendon=True)
    evaluate = entries(m, False).evaluate
    rng = np.random.default_rng(3)
    typical = {"c": 0.4, "r": 0.3, "a": 0.3, "Q0": 0.25 * QUAD.q_hat[0], "Q1": 0.2 * QUAD.q_hat[1],
               "Q2": 0.22 * QUAD.q_hat[2], "l_ce": QUAD.l_opt}
    for _ in range(5):
        x = np.array([typical[n] * rng.uniform(0.7, 1.3) for n in m.state_names])
        u, l_mt, v_mt = rng.uniform(0.1, 0.9), QUAD.se_slack + QUAD.l_opt * rng.uniform(0.7, 1.2), rng.uniform(-.3, .3)
        compiled = evaluate(0.0, x, p, KernelInputs.constant(u, l_mt, v_mt))
        traced = np.array(casadi_rhs(x, u, l_mt, v_mt)).ravel()
        np.testing.assert_allclose(traced, compiled, rtol=1e-12, atol=1e-14 * np.abs(compiled).max())
        assert compiled[-1] == pytest.approx(v_mt * math.sqrt(1 - (params.pennation_height / math.hypot(
            l_mt - params.se_slack, params.pennation_height)) ** 2), rel=1e-12)
        forces = velocity_forces_entry(m)(x[None, :], p, np.array([l_mt]), np.array([v_mt]))[0] if (
            m.velocity_forces is not None) else m.forces(x, p, l_mt)
        assert float(exact.tendon_force(x, l_mt, v_mt, exact.pack(params))) == pytest.approx(forces[0], rel=1e-12)


@pytest.mark.parametrize("model", ["cafaxc", "hill"])
def test_a_joint_solve_with_a_rigid_muscle_solves_back_its_excitations(model):
    # one muscle per coordinate: the knee's rigid, the ankle's rigid (hill) or compliant (cafaxc: both kinds in one
    # solve, two dynamics groups); moments from forward simulations under known excitations
    second = QUAD.replace(f_max=3000.0, l_opt=0.07, se_slack=0.25, rigid_tendon=model == "hill")
    params = (RIGID, second)
    problem, u_true = _one_muscle_per_joint(model, ("quad", "other"), params, [p.se_slack + p.l_opt for p in params])
    sol = solve_joints(problem, model, dt=0.01, reserve_weight=1e4, ipopt_options={"max_cpu_time": 120.0})
    assert sol.converged, sol.status
    truth = np.column_stack([np.interp(sol.t, T, u_true[:, k]) for k in range(2)])
    scale = np.sqrt(np.mean(sol.moments ** 2, axis=0))
    # the last 0.1 s left out: the final excitations of a rigid Hill fibre hardly move its force before the end
    # (measured: 0.2 below the truth at the last node, reserves 9 % there); inside, 0.005 and 0.004 RMS (Hill),
    # 0.005 and 0.014 (CaFaXC), reserves below 0.08 % of the moments' RMS
    inner = sol.t <= 0.9
    rms = np.sqrt(np.mean((sol.excitation - truth)[inner] ** 2, axis=0))
    assert np.all(rms < 0.02), rms
    assert np.all(np.abs(sol.reserves[inner]) <= 2e-3 * scale)
    assert np.all(np.abs(sol.balance_residual()) <= 1e-6 * scale)


def test_dynamics_of_one_tendon_refuse_the_other():
    with pytest.raises(ParameterError, match="rigid tendon; these cafaxc dynamics were built for a compliant"):
        dynamics_of("cafaxc").pack(RIGID)
    with pytest.raises(ParameterError, match="compliant tendon; these hill dynamics were built for a rigid"):
        dynamics_of("hill", rigid_tendon=True).pack(QUAD)


def test_the_switch_is_validated_written_and_read_back(tmp_path):
    assert QUAD.rigid_tendon is False and RIGID.rigid_tendon is True
    for bad in (1, 0.0, "yes", None):
        with pytest.raises(ParameterError, match="parameter 'rigid_tendon' must be true or false"):
            QUAD.replace(rigid_tendon=bad)
    assert QUAD.replace(rigid_tendon=np.bool_(True)).rigid_tendon is True
    path = tmp_path / "rigid.toml"
    RIGID.to_toml(path)
    assert "rigid_tendon = true" in path.read_text()
    assert load_parameters(path) == RIGID
    from cafaxc.fitting.traces import _check_free  # the fit's check of its free parameters

    with pytest.raises(ParameterError, match="cannot fit unknown or non-numeric parameter 'rigid_tendon'"):
        _check_free(QUAD, ["rigid_tendon"], {})


def test_bad_rigid_tendon_runs_are_one_sentence():
    with pytest.raises(ParameterError, match="has a rigid tendon .* not on a moving Segment"):
        cafaxc.simulate("cafaxc", RIGID, 0.5, cafaxc.Segment(), duration=0.1)
    with pytest.raises(ParameterError, match="not as the Huxley distribution"):
        cafaxc.simulate("huxley", RIGID, 0.5, 90.0, duration=0.01)
    short = cafaxc.Ramp(velocity=-0.3, duration=0.5, angle=90.0)  # 0.15 m shorter: below the tendon's 0.205 m
    with pytest.raises(ParameterError, match=r"rigid tendon of slack length 0\.205 m, but the MTU path is"):
        cafaxc.simulate("cafaxc", RIGID, 0.5, short, duration=0.5)


# ---- the import: ignore_tendon_compliance honoured, with an override -----------------------------------------

FLAGGED = """\
<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="flags">
    <ForceSet><objects>
      <Millard2012EquilibriumMuscle name="short_r">
        <max_isometric_force>900</max_isometric_force>
        <optimal_fiber_length>0.068</optimal_fiber_length>
        <tendon_slack_length>0.016</tendon_slack_length>
        <ignore_tendon_compliance>true</ignore_tendon_compliance>
      </Millard2012EquilibriumMuscle>
      <DeGrooteFregly2016Muscle name="long_r">
        <max_isometric_force>500</max_isometric_force>
        <ignore_tendon_compliance>false</ignore_tendon_compliance>
      </DeGrooteFregly2016Muscle>
      <Millard2012EquilibriumMuscle name="unflagged_r">
        <max_isometric_force>700</max_isometric_force>
      </Millard2012EquilibriumMuscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
"""


def _flagged(tmp_path, text=FLAGGED):
    path = tmp_path / "flags.osim"
    path.write_text(text)
    return path


def test_the_import_honours_ignore_tendon_compliance_unless_told_otherwise(tmp_path):
    from cafaxc.opensim import import_model

    osim = _flagged(tmp_path)
    rigid = {m: p.rigid_tendon for m, p in import_model(osim).muscles.items()}
    assert rigid == {"short_r": True, "long_r": False, "unflagged_r": False}
    for tendons, expected in (("compliant", False), ("rigid", True)):
        model = import_model(osim, tendons=tendons)
        assert {p.rigid_tendon for p in model.muscles.values()} == {expected}
        # OpenSim's own classes keep the file's flag, and the file's flag is kept with the provenance
        assert model.native["short_r"].rigid_tendon and not model.native["long_r"].rigid_tendon
        assert model.info["short_r"]["ignore_tendon_compliance"] is True
        assert model.info["unflagged_r"]["ignore_tendon_compliance"] is False
    over = tmp_path / "over.toml"
    over.write_text("[muscles.short_r]\nrigid_tendon = false\n")
    assert not import_model(osim, overrides=over).muscles["short_r"].rigid_tendon  # the override file wins
    with pytest.raises(ParameterError, match="'tendons' must be one of file, compliant, rigid .* got 'stiff'"):
        import_model(osim, tendons="stiff")
    with pytest.raises(cafaxc.data.DataError,
                       match="muscle 'short_r': property <ignore_tendon_compliance> must be true or false"):
        import_model(_flagged(tmp_path, FLAGGED.replace(">true<", ">yes<")))


def test_the_cli_writes_the_tendons_it_was_told(tmp_path, capsys):
    from cafaxc.cli import main

    osim = _flagged(tmp_path)
    for tendons, expected in ((None, [True, False, False]), ("rigid", [True] * 3), ("compliant", [False] * 3)):
        out = tmp_path / f"{tendons}.toml"
        extra = [] if tendons is None else ["--tendons", tendons]
        assert main(["opensim", "import", str(osim), "--out", str(out), *extra]) == 0
        assert [p.rigid_tendon for p in cafaxc.load_muscles(out).values()] == expected
    capsys.readouterr()
    with pytest.raises(SystemExit):
        main(["opensim", "import", str(osim), "--out", str(tmp_path / "x.toml"), "--tendons", "stiff"])
    assert "invalid choice: 'stiff'" in capsys.readouterr().err


def test_runs_that_need_a_compliant_tendon_say_so(tmp_path):
    from cafaxc.opensim import run
    from cafaxc.opensim.track import track_muscles

    osim = _flagged(tmp_path)
    with pytest.raises(ParameterError, match=r"muscle 'short_r' has a rigid tendon \(ignore_tendon_compliance in "
                                             r".*which the Huxley distribution does not run: pass "
                                             r"tendons='compliant'"):
        run(osim, excitations=tmp_path / "unused.sto", model_kind="huxley")  # refused before any file is read
    params = {"short_r": cafaxc.opensim.import_model(osim).muscles["short_r"]}
    with pytest.raises(ParameterError, match="muscle 'short_r' has a rigid tendon; force tracking"):
        track_muscles(params, T, {"short_r": np.full(T.size, 0.09)}, T, {"short_r": np.full(T.size, 100.0)})


RAJAGOPAL = (cafaxc.data.default_data_dir() or Path("/nonexistent")) / "opensim" / "rajagopal2016" / "Rajagopal2016.osim"


@pytest.mark.skipif(not RAJAGOPAL.is_file(), reason="Rajagopal 2016 model not available")
def test_rajagopals_rigid_tendons_are_its_hip_muscles():
    from cafaxc.opensim import import_model

    model = import_model(RAJAGOPAL)
    rigid = sorted(m for m, p in model.muscles.items() if p.rigid_tendon)
    assert len(rigid) == 34
    right = [m for m in rigid if m.endswith("_r")]
    assert right == sorted(f"{m}_r" for m in ("addbrev", "addmagDist", "addmagMid", "addmagProx", "bfsh", "glmax1",
                                                "glmax2", "glmax3", "glmed1", "glmed2", "glmed3", "glmin1", "glmin2",
                                                "grac", "iliacus", "psoas", "sart"))
    assert sorted(m[:-2] for m in rigid if m.endswith("_l")) == sorted(m[:-2] for m in right)  # both legs alike
    glmin1 = model.muscles["glmin1_r"]
    assert (glmin1.se_slack, glmin1.l_opt) == pytest.approx((0.016, 0.068), abs=5e-4)
    assert all(model.native[m].rigid_tendon for m in rigid)
