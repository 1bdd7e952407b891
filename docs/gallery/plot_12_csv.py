"""
CSV: a table of samples
=======================

A CSV file is a table: a time (or frame) column and one column per channel.
:func:`motioncurves.io.csv.write_csv` samples a clip at given frames;
:func:`motioncurves.io.csv.read_csv` reads the columns back as keys of one interpolation
(``linear`` by default). What the table cannot hold is the curve between its rows: the
difference is measured here on the dense grid.
"""

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import motioncurves as mc
from motioncurves import measure
from motioncurves.io.csv import read_csv, write_csv

ball = mc.load(Path(mc.__file__).parent / "examples" / "bouncing_ball.json")
with tempfile.TemporaryDirectory() as tmp:
    path = Path(tmp) / "ball.csv"
    write_csv(ball, path, frames=np.arange(0, 25, 2))
    print(path.read_text().splitlines()[:4])
    table = read_csv(path)

# %%
# Measured on the dense grid of both curves: within the rows, the error of drawing straight lines
# between samples taken every other frame; beyond them, what CSV cannot hold at all (the clip's
# extrapolation: the table holds its end values).
for name in ball.names:
    grid = measure.dense_times(ball[name], table[name])
    inside = grid[(grid >= 0) & (grid <= 24)]
    d_in = measure.deviation(ball[name], table[name], inside)
    d_all = measure.deviation(ball[name], table[name], grid)
    print(f"{name}: within the rows {d_in.value:.3g} (frame {d_in.at:.2f}); "
          f"with the extrapolation {d_all.value:.3g} (frame {d_all.at:.2f})")

t = np.linspace(0, 24, 481)
fig, ax = plt.subplots(figsize=(8, 3.4))
ax.plot(t, ball["ball.ty"](t), label="ball.ty, the keyed curve")
ax.plot(t, table["ball.ty"](t), "--", label="read back from the CSV (linear)")
ax.plot(table["ball.ty"].times, table["ball.ty"].values, "k.")
ax.legend(fontsize="small")
ax.set_xlabel("frame")
fig.tight_layout()
