"""
Fitting a motion-capture take, with the error measured on the curve
===================================================================

Motion capture gives a value at every frame; an animator wants a few keys. :func:`motioncurves.fit.fit`
fits cubic keys to the samples within a tolerance (absolute, or ``"0.5%"`` of each channel's
range). The input is the continuous curve a reader makes of the samples (straight between
frames, as BVH is read), and the error is *measured* on that curve, not predicted:
:func:`motioncurves.measure.dense_times` takes every key of both curves, at least 8 points per
interval, both one-sided limits at every break, and two periods into each extrapolation, and
:func:`motioncurves.measure.deviation` takes the largest difference there. Here the error is
measured again after saving the fit and reading the file back.

The take is a CMU walk (``tests/data/bvh``, from the npybvh project).
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt

import motioncurves as mc
from motioncurves import fit, measure
from motioncurves.io.bvh import read_bvh

take = read_bvh(Path("..", "..", "tests", "data", "bvh", "npybvh_example_cmu.bvh"))
names = ["Hips.Yposition", "Hips.Yrotation", "LeftUpLeg.Xrotation", "LeftLeg.Xrotation"]
take = take.replace(channels={n: take[n] for n in names})
fitted, reports = fit.fit(take, "0.5%", full_output=True)

with tempfile.TemporaryDirectory() as tmp:
    fitted.save(Path(tmp) / "fit.json")
    again = mc.load(Path(tmp) / "fit.json")

print(f"{'channel':22s} {'samples':>7s} {'keys':>5s} {'tolerance':>10s} {'reported':>10s} {'re-measured':>11s}")
for r in reports:
    grid = measure.dense_times(take[r.name], again[r.name])
    d = measure.deviation(take[r.name], again[r.name], grid)
    print(f"{r.name:22s} {r.samples:7d} {r.keys:5d} {r.tolerance:10.4g} {r.max_error:10.4g} {d.value:11.4g}"
          f"  ({d.points} points, worst at frame {d.at:.2f})")

# %%
# The samples, the keys of the fit, and the difference on the dense grid.
fig, axes = plt.subplots(2, 2, figsize=(10, 5.5), sharex=True)
for ax, name in zip(axes.flat, names, strict=True):
    grid = measure.dense_times(take[name], again[name])
    inside = grid[(grid >= take.time_range[0]) & (grid <= take.time_range[1])]
    ax.plot(take[name].times, take[name].values, ".", ms=3, color="0.55", label="mocap samples")
    ax.plot(inside, again[name](inside), color="C0", label="fitted curve")
    ax.plot(again[name].times, again[name].values, "o", ms=4, color="C3", label="fitted keys")
    ax.set_title(name, fontsize="medium")
    err = ax.twinx()
    err.plot(inside, again[name](inside) - take[name](inside), color="C2", lw=0.8, alpha=0.7)
    err.tick_params(labelsize="x-small", colors="C2")
axes[0, 0].legend(fontsize="x-small", loc="lower left")
fig.suptitle("Fit within 0.5% of each channel's range (green: error, right axis)")
fig.tight_layout()
