"""Emulators of the MASS workstation hardware (chapter V).

``tablet``             digitizing tablet surface and its report formats
``tablet_controller``  the controller that turns stylus picks into Table 5-1 packets
``gdu``                graphics display unit: modes and keys of Tables 5-3, 5-4
``gdu_screen``         its 256 × 192 one-bit framebuffer, lines, text and PNG output
``tek4006``            the Tektronix 4006-1 stand-in display of Table 5-8
"""
