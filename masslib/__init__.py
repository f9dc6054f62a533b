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
``handcalc``     hand calculations: eqs 5-1, 6-1, 6-2
``examples``     the report's broadside case (Tables 5-5 … 5-10)
``devices``      emulators of the MASS hardware
"""
__version__ = "0.1.0"
