"""
The museum of canonical and pathological curves
===============================================

:mod:`motioncurves.museum` holds named curves that every test, plot and benchmark meets: the
classic slow-in/slow-out, a bouncing ball, Blender's clamped handles, steps, a walk cycle, a
natural spline, an elastic settle, and the pathologies: a cusp, near-vertical handles, an
overshoot, handles that reach past their neighbours, keys a hair apart, huge times, a
dual-valued jump, a jumping cycle and a quintic B-spline. Each panel shades the keyed range;
outside it the curve extrapolates.
"""

from motioncurves import museum, plot

for name, make in museum.exhibits().items():
    print(f"{name:22s} {type(make()).__name__}")
fig = plot.plot_gallery({name: make() for name, make in museum.exhibits().items()}, title="motioncurves museum")
