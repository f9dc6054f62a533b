"""Interactive parts of the lessons: ipywidgets panels built on masslib.

Each builder returns a small object that holds its widgets and its
matplotlib figure, so a lesson displays it and a test can set widget values
from Python and check that the picture changed.
"""
