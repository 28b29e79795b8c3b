"""Shared fixtures, the numba cache of the test run, the ``slow`` tier and the grouping of tests for pytest-xdist.

How the suite is kept under five minutes without changing an assertion (README, "Run the tests"):

* numba's cache lives outside the checkout (``NUMBA_CACHE_DIR``, below), so a fresh clone in CI reuses it;
* the paper's reproduction is computed once per session (`report`) and read by every test that needs a part of it;
* pyproject.toml runs two pytest-xdist workers; every test of a file runs on one worker (its module fixtures are
  computed once), the tests reading `report` run on one worker together, and the longest groups start first.
"""
import json
import os
import subprocess
import sys
from pathlib import Path

# numba's on-disk cache outside the checkout, so that it survives a fresh clone between CI runs (set before numba is
# imported: numba reads NUMBA_CACHE_DIR once). Correctness never depends on it: every compiled entry is keyed on the
# code it runs, and the tests that need an empty cache give their subprocesses one of their own
# (tests/test_numba_cache.py checks that a warm and an empty cache give the same numbers, bitwise).
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(os.environ.get("CAFAXC_CACHE") or Path.home() / ".cache" / "cafaxc")
                                              / "numba"))

import pytest  # noqa: E402

import cafaxc  # noqa: E402
from cafaxc.data import default_data_dir  # noqa: E402

SLOW_TESTS = {
    # file: test functions (every parametrisation) of the slow tier, `pytest -m "not slow"` leaves them out. Each took
    # more than ~3 s on a quiet machine, or reads the session's reproduction. tests/test_markers.py checks every name.
    "test_batch.py": {"test_members_with_their_own_inputs_equal_serial_simulate",
                      "test_batch_geometry_on_a_ramp_and_a_moving_segment"},
    "test_class_rest.py": {"test_excitation_start_is_the_equilibrium_at_the_first_excitation"},
    "test_control.py": {"test_full_model_collocation_converges_and_matches_forward_simulation",
                        "test_full_model_collocation_at_2_5_hz_reaches_the_deactivation_limit",
                        "test_unexpanded_collocation_reaches_the_same_optimum",
                        "test_staged_method_tracks_the_cyclic_target"},
    "test_docs.py": {"test_model_equations_are_typeset_offline_in_chromium"},
    "test_flatten.py": {"test_first_call_compiles_few_functions"},
    "test_generated_kernels.py": {"test_committed_kernels_are_what_the_generator_writes",
                                  "test_generated_entries_equal_the_flattened_entries_bitwise",
                                  "test_an_edited_equation_without_regenerated_kernels_is_one_sentence"},
    "test_numba_cache.py": {"test_edit_of_an_equation_invalidates_every_cached_entry",
                            "test_first_call_compiles_one_cached_entry",
                            "test_edit_between_import_and_first_simulation_is_not_cached",
                            "test_damaged_or_foreign_cache_entries_are_compiled_again"},
    "test_opensim_acceptance.py": {"test_every_muscle_of_the_3d_model_runs_with_every_model",
                                   "test_the_default_node_spacing_makes_the_forward_check_agree"},
    "test_opensim_classes.py": {"test_each_class_reproduces_opensims_forward_simulation_of_the_walk",
                                "test_forward_simulation_with_non_default_properties_is_opensims"},
    "test_opensim_compare.py": {"test_opensim_forward_child_reproduces_the_pipeline_forces",
                                "test_gait_page_on_two_muscles", "test_cli_track_writes_excitations_and_refuses_bad_input",
                                "test_an_unreachable_target_is_a_least_squares_answer_with_its_residual"},
    "test_opensim_solve.py": {"test_the_right_leg_in_early_stance_converges_with_the_state_floors",
                              "test_a_short_resting_fibre_is_a_warning_and_the_joint_solve_runs",
                              "test_one_ankle_jointly_with_cafaxc_balances_every_node"},
    "test_own_curves.py": {"test_walk_on_own_curves", "test_run_on_own_curves_of_thelen_and_degroote_muscles",
                           "test_tetanus_runs_and_engines_agree", "test_rhs_numba_casadi_python_agree",
                           "test_analytic_rhs_numba_casadi_python_agree_and_tetanus"},
    "test_properties_bridges.py": {"test_every_sweep_row_is_recomputed_bitwise_by_simulate"},
    "test_redundancy.py": {"test_round_trip_of_opensim_classes_solves_back_the_excitations",
                           "test_round_trip_without_redundancy_solves_back_the_excitations",
                           "test_cafaxc_needs_earlier_and_larger_excitation_than_first_order_activation",
                           "test_emg_tracking_fits_the_scale_of_an_envelope_proportional_to_the_optimum"},
    "test_reproduce.py": {"test_cli_reproduce"},
    "test_sampled_boundaries.py": {
        "test_a_length_paths_knots_are_no_boundaries_and_a_short_stretch_converges_to_scipy"},
    "test_scale.py": {"test_ctrl_c_in_a_sweep_is_a_sentence_and_leaves_no_worker", "test_killed_worker_loses_nothing",
                      "test_rerun_of_a_finished_sweep_skips_every_chunk_without_a_cluster",
                      "test_sensitivity_names_outputs_without_indices"},
    "test_scale_fits.py": {"test_posterior_covers_the_truth", "test_batch_fit_recovers_each_recording",
                           "test_a_params_files_settings_reach_batch_fits_and_posteriors"},
    "test_scale_workers.py": {
        "test_a_sweep_whose_workers_keep_dying_stops_with_a_sentence_and_resume_finishes_it",
        "test_a_chunk_whose_retries_are_exhausted_stops_the_sweep_with_a_sentence",
        "test_ctrl_c_of_the_terminal_prints_no_worker_traceback",
        "test_a_worker_killed_while_the_local_cluster_starts_is_one_sentence"},
    "test_signals.py": {"test_a_signal_mid_write_is_one_line_and_leaves_the_old_file",
                        "test_temporary_files_of_a_killed_writer_are_cleared_by_the_next_write",
                        "test_reproduce_stops_at_once"},
    "test_user_models.py": {"test_two_same_named_user_models_in_two_processes_sharing_one_cache",
                            "test_a_model_reusing_a_builtin_name_runs_its_own_code"},
}

REPRODUCTION = "reproduction"
"""The xdist group of the tests that read `report` (one worker computes it once for all of them)."""
COLD_START = "cold start"
"""The xdist group of the tests that read `cold_start` (one empty-cache process for all of them)."""
SHARED = {"report": REPRODUCTION, "cold_start": COLD_START}
"""Session fixtures computed once for tests of several files: the tests reading one run on one worker."""

LONGEST_FIRST = ("test_generated_kernels.py", REPRODUCTION, "test_opensim_classes.py", "test_batch.py",
                 "test_numba_cache.py", COLD_START, "test_redundancy.py", "test_own_curves.py", "test_opensim_solve.py",
                 "test_scale.py", "test_signals.py", "test_scale_workers.py", "test_opensim_compare.py",
                 "test_control.py", "test_class_rest.py", "test_docs.py", "test_user_models.py", "test_scale_fits.py",
                 "test_properties_bridges.py", "test_input_checks.py", "test_sampled_boundaries.py",
                 "test_opensim_acceptance.py")
"""Groups by their time on one worker, longest first (measured with --durations): the xdist workers take groups in
this order, so the longest do not start last. Groups not named follow in collection order."""


def _group(item):
    names = getattr(item, "fixturenames", ())
    return next((group for fixture, group in SHARED.items() if fixture in names), item.path.name)


def pytest_collection_modifyitems(config, items):
    """The ``slow`` marker from `SLOW_TESTS`, one xdist group per file (plus `REPRODUCTION`), longest groups first."""
    for item in items:
        if item.originalname in SLOW_TESTS.get(item.path.name, ()) or _group(item) == REPRODUCTION:
            item.add_marker(pytest.mark.slow)
        item.add_marker(pytest.mark.xdist_group(_group(item)))
    if os.environ.get("PYTEST_XDIST_WORKER"):  # a worker's collection order is the order the scheduler hands out
        rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
        items.sort(key=lambda item: rank.get(_group(item), len(rank)))  # stable: a file keeps its own order


@pytest.fixture(scope="session")
def human():
    return cafaxc.preset("human-quadriceps")


@pytest.fixture(scope="session")
def mouse():
    return cafaxc.preset("mouse-edl")


@pytest.fixture(scope="session")
def report(tmp_path_factory):
    """``cafaxc reproduce`` on the shared data, once per session: (output folder, experiments, metrics.json)."""
    from cafaxc.experiments.reproduce import reproduce

    data = default_data_dir()
    if data is None:
        pytest.skip("../shared/data is not beside this checkout")
    out = tmp_path_factory.mktemp("report")
    experiments, out = reproduce(out, data, jobs=2, progress=False)
    metrics = json.loads((out / "metrics.json").read_text())
    return out, experiments, metrics


TWO_MODELS = """
import hashlib
import cafaxc
for model in ("cafaxc", "hill"):
    run = cafaxc.simulate(model, "human-quadriceps", cafaxc.Pulse(), duration=0.1)
    print(model, hashlib.sha256(run.F_se.tobytes()).hexdigest())
"""
"""A CaFaXC and a Hill twitch, one line each: the model and the SHA-256 of its tendon force."""

COLD_START_SCRIPT = """
import json
import sys
from numba.core import event
import cafaxc
compiled, entries = [], []
class Listener(event.Listener):
    def on_start(self, ev):
        dispatcher = ev.data["dispatcher"]
        fn = dispatcher.py_func
        compiled.append(fn.__qualname__)
        if fn.__module__.startswith("cafaxc.engines.generated.") and type(dispatcher._cache).__name__ != "NullCache":
            entries.append(fn.__module__.rsplit(".", 1)[1] + "." + fn.__qualname__)  # a cached entry, not a callee
    def on_end(self, ev):
        pass
listener = Listener()
event.register("numba:compile", listener)
cafaxc.simulate("cafaxc", "human-quadriceps", cafaxc.Step())
event.unregister("numba:compile", listener)
with open(sys.argv[1], "w") as f:
    json.dump({"first_call": compiled, "entries": entries}, f)
""" + TWO_MODELS
"""The first `simulate` of a fresh process, its compilations recorded, then `TWO_MODELS` on the same cache."""


@pytest.fixture(scope="session")
def cold_start(tmp_path_factory):
    """One fresh process with an empty numba cache, shared by the tests of what a cold start must do.

    Returns a dict: ``first_call`` (the qualified names numba compiled for the process's first `simulate`, a CaFaXC
    step tetanus), ``entries`` (those of them that are cached entries of the generated kernel modules, as
    ``module.name``), ``stdout`` (the
    `TWO_MODELS` lines, run after it on the same cache), ``stderr`` (its non-blank lines) and ``cache`` (the
    folder, to be copied, never changed).
    """
    folder = tmp_path_factory.mktemp("cold-start")
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHONWARNINGS"))}
    env.update(NUMBA_CACHE_DIR=str(folder / "cache"))
    done = subprocess.run([sys.executable, "-c", COLD_START_SCRIPT, str(folder / "first_call.json")], env=env,
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    record = json.loads((folder / "first_call.json").read_text())
    return dict(record, stdout=done.stdout, stderr=[line for line in done.stderr.splitlines() if line.strip()],
                cache=folder / "cache")
