"""Project-wide pytest set-up: notebooks run by nbmake, and the slow tier.

* nbmake is switched on here rather than by ``--nbmake`` in ``addopts``, so
  that ``pytest -p no:nbmake tests`` works (an option in ``addopts`` for a
  plugin that is switched off is an "unrecognized arguments" error).
* The slow tier is marked here, in one place, rather than with decorators
  spread over test files: every lesson notebook, everything in
  :data:`SLOW_TESTS` and every test that uses a fixture in
  :data:`SLOW_FIXTURES` gets ``@pytest.mark.slow``.

  ``pytest -m "not slow"`` is the inner loop (well under a minute on a
  2-core machine); plain ``pytest`` (the README's command) runs everything.
  tests/test_dev_loop.py checks that every entry below still matches a test,
  so a rename cannot silently move a slow test into the inner loop.
"""

import pytest

NOTEBOOK_CELL_TIMEOUT_S = 600

#: Node-id prefixes of slow tests (a file, or file::test, with or without
#: parameters), each with the reason and its rough cost on 2 cores.
SLOW_TESTS = {
    # real JupyterLab server driven by headless Chromium (~11 s)
    "tests/test_browser.py": "real browser",
    # a Jupyter kernel per notebook for the kernel engine (~10 s)
    "tests/test_grading.py::test_kernel_engine_grades_like_the_default_engine": "kernels",
    # two grader runs in child processes, compared byte for byte (~2 s)
    "tests/test_grading.py::test_rerun_gives_identical_gradebook_and_feedback": "grader run x2",
    # several full least-squares fits, one per wheel-lock hypothesis (~5 s)
    "tests/test_fit.py::test_synthetic_recovery_picks_the_right_wheel_hypothesis": "big study",
    # a whole RAM image through the KCS encoder and decoder (~2 s)
    "tests/test_tape.py::test_ram_image_to_tape_to_record_full_length": "full tape",
    # ``python -m masslib skidtest`` in a fresh interpreter (numba import, ~1.5 s)
    "tests/test_skid_cli.py::test_module_entry_point": "subprocess",
    # pytest collecting the whole suite in a subprocess (~8 s)
    "tests/test_dev_loop.py::test_full_collection_marks_notebooks_slow": "subprocess collection",
    # 24 full least-squares fits, one per Monte Carlo sample, against the chain (~2-6 s)
    "tests/test_uncertainty_vs_fits.py::test_chain_agrees_with_full_fits_of_single_samples": (
        "24 full fits"
    ),
}

#: Fixtures that make every test using them slow.  ``graded`` (tests/test_grading.py)
#: grades a whole class, every solution, blank and bad-submission notebook, in
#: child processes (~25 s, once per module).
SLOW_FIXTURES = {"graded"}


def pytest_configure(config):
    if config.pluginmanager.hasplugin("nbmake"):
        config.option.nbmake = True
        if config.option.nbmake_timeout == 300:  # nbmake's default: ours is longer
            config.option.nbmake_timeout = NOTEBOOK_CELL_TIMEOUT_S


def pytest_collection_finish(session):
    """Start the subprocess of a selected test that has ``start_early`` (tests/test_lint.py).

    The check then runs beside the rest of the suite, and its test only waits for it.
    """
    if session.config.option.collectonly:
        return
    for item in session.items:
        start = getattr(getattr(item, "function", None), "start_early", None)
        if callable(start):
            start()


def is_slow(nodeid: str, path: str, fixturenames=()) -> bool:
    """Whether a collected test belongs to the slow tier (see the module docstring)."""
    if path.endswith(".ipynb"):
        return True
    if SLOW_FIXTURES.intersection(fixturenames):
        return True
    for prefix in SLOW_TESTS:
        if nodeid == prefix or nodeid.startswith((prefix + "::", prefix + "[")):
            return True
    return False


def pytest_collection_modifyitems(config, items):
    for item in items:
        if is_slow(item.nodeid, str(item.path), getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)
