"""masslib: the physics behind MASS Workbook.

An executable, teachable version of MASS, the Modular Accident Simulation
System (Reed, University of Texas at Austin, Research Report 302-1F, 1983).

Modules, one per idea of the report:

``units``        conversion constants (the only place they live)
``validate``     input checks with clear errors
``tire``         friction-circle tire model, eqs 3-12 … 3-22
``vehicle``      vehicle geometry and loads, eqs 3-1 … 3-4, 3-10, 3-11
``trajectory``   TRAJECT, the 3-DOF integrator, eqs 3-5 … 3-9
``impact``       CRASH, impulse-momentum impact analysis, eqs 4-1 … 4-13
``classification``  CRASH for any known/unknown classification, Tables 4-1 … 4-3
``handcalc``     hand calculations: eqs 5-1, 6-1, 6-2
``skid``         skid-test analysis, chapter VI (with ``skid_site``)
``workstation``  the MASS O.S.: file library, commands, execution (chapter V)
``grading``      graded exercises: self-check and the instructor's grader
``examples``     the report's broadside case (Tables 5-5 … 5-10), skid tests, sessions
``devices``      emulators of the MASS hardware
``interactive``  widget panels for the lessons
"""
__version__ = "0.1.0"
