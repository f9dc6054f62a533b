"""The import paths of masslib 0.1, kept working for one release.

masslib 0.2 moved its modules into packages that show the architecture
(``physics``, ``studies``, ``skidlab``, ``devices/…``, ``cases``, ``cli``).
Code written against 0.1 (``from masslib.tire import tire_forces``,
``from masslib.examples import broadside``) still runs: an import finder
answers each old name with the module at its new home, the very same
module object, and warns once with a :class:`DeprecationWarning` naming
the new path.  Nothing in masslib, its tests or its lessons uses the old
names; ``tests/test_layout.py`` checks that they keep working.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import types
import warnings

#: old dotted name -> new dotted name
MOVED = {
    "masslib.tire": "masslib.physics.tire",
    "masslib.vehicle": "masslib.physics.vehicle",
    "masslib.trajectory": "masslib.physics.trajectory",
    "masslib.impact": "masslib.physics.impact",
    "masslib.classification": "masslib.physics.classification",
    "masslib.handcalc": "masslib.physics.handcalc",
    "masslib.batch": "masslib.studies.batch",
    "masslib.fit": "masslib.studies.fit",
    "masslib.uncertainty": "masslib.studies.uncertainty",
    "masslib.audit": "masslib.studies.audit",
    "masslib.skid": "masslib.skidlab.analysis",
    "masslib.skid_site": "masslib.skidlab.site",
    "masslib.skid_cli": "masslib.cli.skidtest",
    "masslib.workstation_cli": "masslib.cli.workstation",
    "masslib.examples": "masslib.cases",
    "masslib.examples.broadside": "masslib.cases.broadside",
    "masslib.examples.session": "masslib.cases.session",
    "masslib.examples.skidtest": "masslib.cases.skidtest",
    "masslib.examples.broadside_cli": "masslib.cli.broadside",
}
for _name in ("tablet", "tablet_controller", "gdu", "gdu_screen", "tek4006"):
    MOVED[f"masslib.devices.{_name}"] = f"masslib.devices.workstation.{_name}"
for _name in (
    "accelerometer",
    "accel_physics",
    "accel_chips",
    "accel_ram",
    "tape",
    "tape_errors",
    "kcs_decode",
):
    MOVED[f"masslib.devices.{_name}"] = f"masslib.devices.skid_logger.{_name}"


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers an old module name with the already-importable new module."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname in MOVED:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        new = MOVED[spec.name]
        warnings.warn(
            f"{spec.name} has moved to {new}; the old name will be removed in the next release",
            DeprecationWarning,
            stacklevel=2,
        )
        module = importlib.import_module(new)
        if not hasattr(module, "__path__"):
            return module
        # An old *package* name gets a proxy of its own: the import system
        # sets each submodule imported through it as an attribute of its
        # parent, which must not overwrite names of the new package (such as
        # masslib.cases.broadside, the function, by the module of that name).
        proxy = types.ModuleType(spec.name, module.__doc__)
        proxy.__path__ = []
        proxy.__getattr__ = lambda name: getattr(module, name)
        proxy.__all__ = list(getattr(module, "__all__", ()))
        return proxy

    def exec_module(self, module):
        """Nothing to run: the new module is imported already."""


def install() -> None:
    """Put the finder first on ``sys.meta_path`` (once)."""
    if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
        sys.meta_path.insert(0, _MovedModuleFinder())
