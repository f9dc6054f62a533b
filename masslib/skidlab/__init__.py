"""The skid-test laboratory: from the logger's data to μ(V) (chapter VI).

Never imports :mod:`masslib.devices`: the lab reads the logger's data
format (:mod:`masslib.skidlab.record`), whoever made the data.

``record``    the logger's data format: RAM layout, sample interval, ft per pulse
``signal``    filters (the eq 6-12 first-order filter, moving average)
``analysis``  one skid test: μ(t), integration, one-g recalibration, energy check
``site``      a test site's μ(V) curve, the Fig. 6-33 estimate, Table 6-2
"""
