"""Distillation: the agents written as short formulas (control laws, `export.law`) by symbolic regression on
their own flights, refit on the states the formulas themselves visit (DAgger), with the number of nodes as the
knob. `data` flies and labels, `regress` fits (Operon, gplearn for comparison), `dagger` runs the loop.
"""
