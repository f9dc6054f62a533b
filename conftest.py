"""Project-wide pytest set-up: notebooks run by nbmake, and the slow tier.

* nbmake is switched on here rather than by ``--nbmake`` in ``addopts``, so
  that ``pytest -p no:nbmake tests`` works (an option in ``addopts`` for a
  plugin that is switched off is an "unrecognized arguments" error).
* Every lesson notebook is marked ``slow``: ``pytest -m "not slow"`` is
  the inner loop, plain ``pytest`` runs them all.
"""

import pytest

NOTEBOOK_CELL_TIMEOUT_S = 600


def pytest_configure(config):
    if config.pluginmanager.hasplugin("nbmake"):
        config.option.nbmake = True
        if config.option.nbmake_timeout == 300:  # nbmake's default: ours is longer
            config.option.nbmake_timeout = NOTEBOOK_CELL_TIMEOUT_S


def pytest_collection_modifyitems(config, items):
    for item in items:
        if str(item.path).endswith(".ipynb"):
            item.add_marker(pytest.mark.slow)
