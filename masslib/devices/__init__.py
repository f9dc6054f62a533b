"""Emulators of the MASS hardware (specification: shared/notes/devices.md).

Workstation (chapter V):

``tablet``             digitizing tablet surface and its report formats
``tablet_controller``  the controller that turns stylus picks into Table 5-1 packets
``gdu``                graphics display unit: modes and keys of Tables 5-3, 5-4
``gdu_screen``         its 256 × 192 one-bit framebuffer, lines, text and PNG output
``tek4006``            the Tektronix 4006-1 stand-in display of Table 5-8

Skid-test instrument (chapter VI):

``accelerometer``      the 8085 logger unit: keypad routines, display, RAM
``accel_physics``      beam accelerometer, test sites, skid, fifth wheel, ADC (synthetic)
``accel_ram``          the Fig. 6-12 RAM layout and ``SkidTestRecord``
``accel_chips``        the 8253 timer and 8279 keypad/display chips
``tape``               Kansas City Standard cassette dump: encoder and lab reader
``kcs_decode``         the self-clocking KCS decoder
``tape_errors``        one exception per tape or RAM-image fault
"""
