"""Emulators of the skid-test instrument (chapter VI).

``accelerometer``      the 8085 logger unit: keypad routines, display, RAM
``accel_physics``      beam accelerometer, test sites, skid, fifth wheel, ADC (synthetic)
``accel_ram``          writes the Fig. 6-12 RAM image (the format is :mod:`masslib.skidlab.record`)
``accel_chips``        the 8253 timer and 8279 keypad/display chips
``tape``               Kansas City Standard cassette dump: encoder and lab reader
``kcs_decode``         the self-clocking KCS decoder
``tape_errors``        one exception per tape fault
"""
