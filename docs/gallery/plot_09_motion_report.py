"""
The motion report on a jerky camera
===================================

Looking at a curve's plot "could instantly clue us in to moments where it might be too jerky or
overly smooth" (Bridson). :func:`motioncurves.report.motion_report` does the looking: it
measures speed, acceleration and jerk (the third derivative) of every channel, finds
discontinuities of a derivative at the keys, overshoots of the keys' range, and holds, and flags
what stands out of each channel's own distribution (``10sigma``: ten robust standard deviations
above the median). The bundled ``camera_move`` example has all of them.
"""

from pathlib import Path

import motioncurves as mc
from motioncurves import plot, report

clip = mc.load(Path(mc.__file__).parent / "examples" / "camera_move.json")
rep = report.motion_report(clip)
print(report.format_text(rep))

# %%
# The report drawn on the curves: each flag is shaded where it holds.
fig = plot.plot_clip(clip, report=rep, derivatives=[1])

# %%
# Clamping the focal length's handles removes its overshoot (the zoom no longer passes 50 mm and
# comes back); the report then shows what that costs: the hold at 50 mm, and the acceleration
# jumping where the flat handle starts it.
zoom = clip["camera.focal_length"]
clamped = zoom.with_keys([k.replace(tangent="auto_clamped") for k in zoom.keys])
fixed = clip.replace(channels={**{n: clip[n] for n in clip.names}, "camera.focal_length": clamped})
again = report.motion_report(fixed, channels=["camera.focal_length"])
print([f.kind for f in rep.flags if f.channel == "camera.focal_length"], "->",
      [f.kind for f in again.flags if f.channel == "camera.focal_length"])
