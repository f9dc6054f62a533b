"""Emulators of the MASS hardware (specification: shared/notes/devices.md).

``tablet``         digitizing tablet and its controller (chapter V, Table 5-1)
``gdu``            graphics display unit (chapter V, Tables 5-3, 5-4)
``accelerometer``  the 8085 skid-test logger with its fifth wheel (chapter VI)
``tape``           Kansas City Standard cassette dump of the logger's RAM
"""
