"""Every museum exhibit builds, passes through its keys, and shows its advertised pathology."""

from __future__ import annotations

import numpy as np
import pytest

from motioncurves import museum
from motioncurves.analysis import overshoots


@pytest.mark.parametrize("name", sorted(museum.exhibits()))
def test_exhibit_passes_through_keys_and_samples_finitely(name: str) -> None:
    c = museum.get(name)
    np.testing.assert_allclose(c(c.times), c.values, atol=1e-9 * max(1.0, float(np.max(np.abs(c.values)))))
    lo, hi = c.times[0], c.times[-1]
    t = np.linspace(lo - (hi - lo), hi + (hi - lo), 999)
    assert np.all(np.isfinite(np.asarray(c(t))))


def test_pathologies_show() -> None:
    assert overshoots(museum.get("overshoot").piecewise)
    assert not overshoots(museum.get("auto_clamped_wave").piecewise)
    assert -1 in museum.get("steps").piecewise.continuity().tolist()
    assert museum.get("cusp").piecewise.continuity().tolist() == [0]
    assert np.all(museum.get("natural_spline").piecewise.continuity() >= 2)
    assert museum.get("dual_valued_jump").piecewise.continuity().tolist() == [-1]
    with pytest.raises(KeyError, match="museum holds"):
        museum.get("nope")


def test_museum_clip() -> None:
    clip = museum.clip()
    assert len(clip.names) == len(museum.exhibits())
    assert clip.sample(np.arange(0, 48.0)).shape == (len(clip.names), 48)
