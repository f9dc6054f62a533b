"""Studies built on the physics: many runs, fits, ranges and explanations.

No vehicle or case names live here: a study takes the case's runs and data
as arguments (the broadside's own studies are in :mod:`masslib.cases`).

``batch``        N TRAJECT variants at once
``fit``          least-squares fit of separation states to rest positions
``uncertainty``  Monte Carlo ranges, tornado ranking, convergence
``audit``        ``.explain()``: formula, inputs with units and sources, constants
``plots``        figures of the studies (matplotlib)
"""
