"""What :func:`motioncurves.io.fbx.read_fbx` needs from ufbx, as plain data: run as a script in a
child process (``python -S -P _ufbx_extract.py FILE FOLDER`` writes the JSON to stdout). It imports
ufbx alone, from FOLDER (the site-packages folder the parent imported it from) without the ``site``
module, so the child starts in the time Python and ufbx take: no motioncurves or numpy, and none of
the ``.pth`` files of the environment (which can cost more than all the rest)."""

from __future__ import annotations

import json
import sys
from typing import Any


def items(seq: Any) -> list[Any]:
    """The elements of a ufbx list (indexed access: iterating the binding's lists is unsafe)."""
    return [seq[i] for i in range(len(seq))]


def extract(file: str) -> dict[str, Any]:
    """Everything read_fbx needs from ufbx, as plain data (stacks, layers, properties, curves, keys)."""
    import ufbx

    scene = ufbx.load_file(file)
    out: dict[str, Any] = {"fps": float(scene.settings.frames_per_second), "stacks": []}
    try:  # the scene's length unit (FBX's UnitScaleFactor: centimetres by default)
        out["unit_meters"] = float(scene.settings.unit_meters)
    except Exception:  # noqa: BLE001 - an older binding: the unit stays unknown
        pass
    try:  # whether the file records its frame rate (GlobalSettings' TimeMode: ufbx assumes 24 fps without)
        pl = scene.settings.props.props
        out["time_mode_recorded"] = any(str(pl[i].name) == "TimeMode" for i in range(len(pl)))
    except Exception:  # noqa: BLE001 - an older binding: not known
        pass
    for st in items(scene.anim_stacks):
        layers = []
        for ly in items(st.layers):
            props = []
            for ap in items(ly.anim_props):
                av = ap.anim_value
                if av is None:
                    continue
                try:
                    pl = av.props.props
                    labels = [str(pl[i].name) for i in range(len(pl))]
                except Exception:
                    labels = []
                curves: list[dict[str, object] | None] = []
                cs = av.curves
                for ci in range(3):
                    c = cs[ci]
                    if c is None:
                        curves.append(None)
                        continue
                    kf = c.keyframes
                    keys = []
                    for i in range(len(kf)):
                        k = kf[i]
                        keys.append([float(k.time), float(k.value), int(k.interpolation), float(k.left.dx),
                                     float(k.left.dy), float(k.right.dx), float(k.right.dy)])
                    curves.append({"keys": keys,
                                   "pre": [int(c.pre_extrapolation.mode), int(c.pre_extrapolation.repeat_count)],
                                   "post": [int(c.post_extrapolation.mode),
                                            int(c.post_extrapolation.repeat_count)]})
                element = ap.element
                prop: dict[str, Any] = {"node": str(element.name) if element is not None else "",
                                        "prop": str(ap.prop_name),
                                        "labels": labels, "curves": curves}
                try:  # a node's Euler order (ufbx's UFBX_ROTATION_ORDER_*: 0 XYZ ... 5 ZYX, 6 spheric)
                    prop["rotation_order"] = int(element.rotation_order)
                except Exception:  # noqa: BLE001 - not a node (a material, a camera attribute, ...)
                    pass
                props.append(prop)
            layers.append({"name": str(ly.name), "props": props})
        out["stacks"].append({"name": str(st.name), "time_begin": float(st.time_begin),
                              "time_end": float(st.time_end), "layers": layers})
    return out



#: the exit status of a child that cannot import ufbx from the folder it was given (the parent then
#: runs it again with the site packages)
NO_UFBX = 75


def main(argv: list[str]) -> int:
    if len(argv) > 2:  # run without site (python -S): ufbx from the folder the parent found it in
        sys.path.insert(0, argv[2])
        try:
            import ufbx  # noqa: F401
        except ImportError:
            return NO_UFBX
    try:
        data = extract(argv[1])
    except Exception as e:  # noqa: BLE001 - any failure of the binding is the file's: one line to the parent
        msg = " ".join(str(e).split()) or type(e).__name__
        sys.stderr.write(msg[:400] + "\n")
        return 1
    sys.stdout.write(json.dumps(data))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
