"""Batch work: many inputs, a real Dask LocalCluster, a killed worker, resume."""

from __future__ import annotations

import json
import os
import shutil
import signal
import threading
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import motioncurves as mc
from motioncurves import batch
from motioncurves.cli import main

EXAMPLES = Path(mc.__file__).parent / "examples"
BVH = Path(__file__).parent / "data" / "bvh" / "npybvh_example_cmu.bvh"


def make_inputs(folder: Path, n: int) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(n):
        p = folder / f"take_{i:03d}.bvh"
        shutil.copyfile(BVH, p)
        paths.append(p)
    return paths


def test_expand_inputs_globs_dirs_and_lists(tmp_path: Path) -> None:
    ins = make_inputs(tmp_path / "in", 3)
    (tmp_path / "in" / "notes.txt").write_text("not a motion file")
    lst = tmp_path / "list.txt"
    lst.write_text(f"# takes\n{ins[0]}\n\n{ins[2]}\n")
    assert batch.expand_inputs([str(tmp_path / "in")]) == ins
    assert batch.expand_inputs([str(tmp_path / "in" / "take_00[01].bvh")]) == ins[:2]
    assert batch.expand_inputs([f"@{lst}"]) == [ins[0], ins[2]]
    assert batch.expand_inputs([str(ins[0]), str(tmp_path / "in")]) == ins  # duplicates dropped
    with pytest.raises(batch.BatchError, match="no file matches"):
        batch.expand_inputs([str(tmp_path / "*.nothing")])


def test_output_names(tmp_path: Path) -> None:
    src = Path("shots/sh010/anim.bvh")
    assert batch.output_path(src, tmp_path, "{stem}{ext}", ".json") == tmp_path / "anim.json"
    assert batch.output_path(src, tmp_path, "{parent}_{stem}.fit{ext}", ".json") == tmp_path / "sh010_anim.fit.json"
    with pytest.raises(batch.BatchError, match="pattern"):
        batch.output_path(src, tmp_path, "{nope}", ".json")


def test_many_inputs_continue_past_a_bad_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    ins = make_inputs(tmp_path / "in", 2)
    bad = tmp_path / "in" / "broken.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    out = tmp_path / "out"
    code = main(["convert", str(tmp_path / "in"), "--out-dir", str(out), "--workers", "2"])
    assert code == 1
    summary = json.loads((out / "summary.json").read_text())
    assert summary["counts"] == {"ok": 2, "error": 1, "skipped": 0}
    failed = [f for f in summary["files"] if f["status"] == "error"]
    assert failed[0]["input"] == str(bad) and "broken.bvh" in failed[0]["message"]
    assert not (out / "broken.json").exists()
    for p in ins:
        clip = mc.load(out / f"{p.stem}.json")
        ref = mc.io.read_bvh(p)
        np.testing.assert_array_equal(clip.sample([0.0, 10.0]), ref.sample([0.0, 10.0]))
    assert (out / "summary.txt").read_text().startswith("motioncurves convert: 3 inputs, 2 ok, 1 failed")
    # resume: everything complete and newer is skipped
    code = main(["convert", str(ins[0]), str(ins[1]), "--out-dir", str(out), "--resume"])
    assert code == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["counts"]["skipped"] == 2


def test_single_input_runs_in_process_and_keeps_in_out_form(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def no_cluster(*a: object, **k: object) -> None:
        raise AssertionError("a single input must not start a cluster")

    monkeypatch.setattr(batch, "_run_dask", no_cluster)
    out = tmp_path / "walk.json"
    assert main(["convert", str(EXAMPLES / "walk_cycle.json"), str(out)]) == 0
    assert mc.load(out).names == mc.load(EXAMPLES / "walk_cycle.json").names
    assert main(["convert", str(EXAMPLES / "walk_cycle.json"), "--out-dir", str(tmp_path / "o")]) == 0
    assert (tmp_path / "o" / "walk_cycle.json").exists()


def test_transform_needs_in_out_without_out_dir(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as e:  # a usage error, as argparse's own
        main(["convert", "a.json", "b.json", "c.json"])
    assert e.value.code == 2
    assert "--out-dir" in capsys.readouterr().err


def test_killed_worker_leaves_complete_or_absent_outputs_and_resume_finishes(tmp_path: Path) -> None:
    from dask.distributed import Client, LocalCluster

    ins = make_inputs(tmp_path / "in", 16)
    out = tmp_path / "out"
    out.mkdir()
    jobs = batch.jobs_for(ins, out)
    options = {"from_format": None, "to_format": None, "clip": None, "fps": None, "time_unit": None, "interp": None,
               "length_unit": None, "base": None, "tolerance": None, "report": False}
    from motioncurves.io.cli import cmd_convert

    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address="127.0.0.1:0")
    try:
        with Client(cluster) as client:
            pids = list(client.run(os.getpid).values())
            killed = threading.Event()

            def kill_one(res: batch.Result) -> None:
                if not killed.is_set():
                    killed.set()
                    os.kill(pids[0], signal.SIGKILL)

            summary = batch.run_batch("convert", cmd_convert, options, jobs, scheduler=cluster.scheduler_address,
                                      on_result=kill_one)
    finally:
        cluster.close()
    assert killed.is_set()
    assert len(summary.results) == len(jobs)
    done = [Path(j.output) for j in jobs if Path(j.output).exists()]  # type: ignore[arg-type]
    for p in done:  # every output that exists is complete
        assert mc.load(p).names
    assert not list(out.glob(".*.tmp"))  # no partial temporary files left behind
    # a rerun with --resume finishes whatever is missing and skips the rest
    code = main(["convert", str(tmp_path / "in"), "--out-dir", str(out), "--resume", "--workers", "2"])
    assert code == 0
    summary2 = json.loads((out / "summary.json").read_text())
    assert summary2["counts"]["skipped"] == len(done)
    assert summary2["counts"]["ok"] == len(jobs) - len(done)
    for j in jobs:
        assert mc.load(j.output).names  # type: ignore[arg-type]


def test_a_killed_writers_temporary_files_are_removed_by_the_next_run(tmp_path: Path) -> None:
    """SIGKILL between mkstemp and rename leaves a hidden temporary; the next run over that output removes it."""
    from motioncurves.format import stale_temporaries, temporary_for

    ins = make_inputs(tmp_path / "in", 2)
    out = tmp_path / "out"
    out.mkdir()
    fd, name = temporary_for(out / "take_000.json")  # what a killed worker leaves
    os.write(fd, b'{"partial')
    os.close(fd)
    fd, usd_name = temporary_for(out / "take_001.json", ".usdc")
    os.close(fd)
    keep = [out / ".take_000.json.notes", out / ".other.json.abcdefgh.tmp", out / ".take_000.json.abc.tmp"]
    for p in keep:  # a user's own dot files, and temporaries of files this run does not write
        p.write_text("mine")
    assert stale_temporaries(out / "take_000.json") == [Path(name)]
    assert stale_temporaries(out / "take_001.json") == [Path(usd_name)]
    assert main(["convert", str(tmp_path / "in"), "--out-dir", str(out), "--workers", "2"]) == 0
    assert not Path(name).exists() and not Path(usd_name).exists()
    assert all(p.read_text() == "mine" for p in keep)
    for p in ins:
        assert mc.load(out / f"{p.stem}.json").names


@pytest.mark.parametrize("argv, message, expected", [
    (["check", "@missing-list.txt"], "cannot read the list file", 1),
    (["convert", "nothing-here-*.bvh", "--out-dir", "OUT"], "no file matches", 1),
    (["convert", str(EXAMPLES / "walk_cycle.json"), "--out-dir", "AFILE"], "--out-dir names a file, not a folder", 1),
    # usage errors: exit 2 with the verb's usage, as argparse's own
    (["convert", str(EXAMPLES / "walk_cycle.json"), "--out-dir", "OUT", "--name", "{nope}"], "bad --name pattern", 2),
    (["convert", str(EXAMPLES / "walk_cycle.json"), "--out-dir", "OUT", "--name", "{nope}.json"],
     "bad --name pattern '{nope}.json'", 2),
    (["convert", str(EXAMPLES / "walk_cycle.json"), "--out-dir", "OUT", "--workers", "0"], "--workers must be >= 1", 2),
    (["convert", str(EXAMPLES / "walk_cycle.json"), "x.json", "--workers", "0"], "--workers must be >= 1", 2),
])
def test_batch_mistakes_are_one_line_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str],
                                            message: str, expected: int) -> None:
    (tmp_path / "afile").write_text("mine")
    argv = [a.replace("OUT", str(tmp_path / "out")).replace("AFILE", str(tmp_path / "afile")) for a in argv]
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        if expected == 2:
            with pytest.raises(SystemExit) as e:
                main(argv)
            code = e.value.code
        else:
            code = main(argv)
    finally:
        os.chdir(cwd)
    err = capsys.readouterr().err
    assert code == expected and message in err and "Traceback" not in err
    if expected == 1:
        assert err.count("\n") == 1
    else:  # the usage, then the one line
        assert err.startswith("usage: motioncurves convert") and message in err.strip().splitlines()[-1]
    assert sorted(os.listdir(tmp_path)) == ["afile"] and (tmp_path / "afile").read_text() == "mine"  # nothing made


def test_summary_counts_the_keys_of_every_format(tmp_path: Path) -> None:
    # keys_in was null for every input but motioncurves JSON; now each readable file is counted
    # through its reader (a BVH frame is a key of each channel), output too
    ins = make_inputs(tmp_path / "in", 1)
    ball = tmp_path / "in" / "ball.json"
    shutil.copyfile(EXAMPLES / "bouncing_ball.json", ball)
    out = tmp_path / "out"
    code = main(["convert", str(tmp_path / "in"), "--out-dir", str(out), "--to", "bvh", "--workers", "1"])
    summary = json.loads((out / batch.SUMMARY_NAME).read_text())
    files = {Path(f["input"]).name: f for f in summary["files"]}
    clip = mc.io.read_any(ins[0])
    want = sum(len(ch.keys) for ch in clip.channels.values())
    assert want > 0 and files["take_000.bvh"]["keys_in"] == want
    assert files["take_000.bvh"]["status"] == "ok" and files["take_000.bvh"]["keys_out"] == want
    ball_keys = sum(len(ch.keys) for ch in mc.load(str(ball)).channels.values())
    assert files["ball.json"]["keys_in"] == ball_keys  # counted whether its conversion worked or not
    assert code in (0, 1)


DATA = Path(__file__).parent / "data"


@pytest.mark.parametrize(("argv", "source", "reread"), [
    (["convert"], "bvh/npybvh_example_cmu.bvh", set()),  # BVH -> motioncurves JSON
    (["convert", "--to", "csv"], "examples/walk_cycle.json", {"out"}),  # a CSV output is not read back
    (["convert", "--to", "bvh"], "bvh/bvh-python_test_freebvh.bvh", {"out"}),
    (["convert"], "gltf/InterpolationTest/glTF-Binary/InterpolationTest.glb", set()),  # several clips
    (["convert"], "fbx/maya_interpolation_modes_7500_ascii.fbx", set()),
    (["convert"], "lottie/lottie-docs_bouncy_ball.json", set()),
    (["fit", "--max-error", "0.5%"], "bvh/npybvh_example_cmu.bvh", set()),
    (["simplify", "--max-error", "0.01"], "examples/camera_move.json", set()),
    (["bake"], "examples/bouncing_ball.json", set()),
    (["report", "--format", "json"], "examples/walk_cycle.json", {"out"}),  # a report, not a clip: null
    (["check"], "examples/rotating_prop.json", set()),
    (["convert"], "bad", set()),  # the verb fails reading it: counted from its JSON, as before
], ids=lambda x: " ".join(x) if isinstance(x, list) else str(x))
def test_job_counts_keys_from_what_its_verb_read_and_wrote(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                             argv: list[str], source: str, reread: set[str]) -> None:
    # summary.json's keys_in / keys_out read every input and output once more to count their keys;
    # the job now counts the clips its verb read and wrote: the same numbers, the files read once
    if source == "bad":
        src = tmp_path / "in" / "bad.json"
        src.parent.mkdir()
        doc = json.loads((EXAMPLES / "bouncing_ball.json").read_text())
        doc["channels"]["ball.ty"]["keys"][2]["interp"] = "wobbly"
        src.write_text(json.dumps(doc))
    else:
        origin = EXAMPLES.parent / source if source.startswith("examples/") else DATA / source
        src = tmp_path / "in" / origin.name
        src.parent.mkdir()
        shutil.copyfile(origin, src)
    out = tmp_path / "out"
    counted: list[str] = []
    count_keys = batch._count_keys

    def spy(path: str | None) -> int | None:
        counted.append("in" if path == str(src) else "out")
        return count_keys(path)

    monkeypatch.setattr(batch, "_count_keys", spy)
    main([argv[0], str(src), *argv[1:], "--out-dir", str(out)])  # one input: the job runs in this process
    (entry,) = json.loads((out / batch.SUMMARY_NAME).read_text())["files"]
    assert entry["status"] == ("error" if source == "bad" else "ok"), entry
    assert entry["keys_in"] == count_keys(str(src)) and entry["keys_in"] is not None
    assert entry["keys_out"] == (count_keys(entry["output"]) if entry["status"] == "ok" else None)
    if argv[0] not in ("report", "check") and source != "bad":
        assert entry["keys_out"] is not None
    assert set(counted) == reread | ({"in"} if source == "bad" else set())


def test_keys_are_counted_as_the_verb_read_them(tmp_path: Path) -> None:
    """An input read with --from (an extension no reader claims) is counted (it was null)."""
    src = tmp_path / "in" / "take.txt"
    src.parent.mkdir()
    shutil.copyfile(BVH, src)
    out = tmp_path / "out"
    assert main(["convert", str(src), "--from", "bvh", "--out-dir", str(out)]) == 0
    (entry,) = json.loads((out / batch.SUMMARY_NAME).read_text())["files"]
    want = sum(ch.n_keys for ch in mc.io.read_any(BVH).channels.values())
    assert batch._count_keys(str(src)) is None  # (what the re-read gave)
    assert entry["keys_in"] == want and entry["keys_out"] == want


GLTF = Path(__file__).parent / "data" / "gltf" / "InterpolationTest" / "glTF" / "InterpolationTest.gltf"

# every verb that runs through motioncurves.batch, with options it needs and an input it has something to say of
BATCH_VERBS = [
    ("fit", ["--max-error", "1"], BVH),
    ("simplify", ["--max-error", "0.5"], BVH),
    ("insert", ["--frames", "10"], BVH),
    ("delete", ["--frames", "10"], BVH),
    ("retime", ["--offset", "1"], BVH),
    ("bake", [], BVH),
    ("smooth", [], BVH),
    ("euler-filter", [], BVH),
    ("convert", [], GLTF),
    ("to-euler", [], GLTF),
    ("report", [], BVH),
    ("check", [], BVH),
]


@pytest.mark.parametrize(("verb", "opts", "src"), BATCH_VERBS, ids=[v[0] for v in BATCH_VERBS])
def test_summary_keeps_what_the_single_file_command_says(verb: str, opts: list[str], src: Path, tmp_path: Path,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    inp = tmp_path / "in" / f"take{src.suffix}"
    inp.parent.mkdir()
    shutil.copyfile(src, inp)
    if src.suffix == ".gltf":
        for f in src.parent.iterdir():  # the buffers and images beside it
            if f != src:
                shutil.copyfile(f, inp.parent / f.name)
    out = tmp_path / "out"
    assert main([verb, str(inp), "--out-dir", str(out), *opts]) == 0
    capsys.readouterr()
    summary = json.loads((out / "summary.json").read_text())
    (row,) = summary["files"]
    # the same input run alone, writing the same output path (so a message naming it reads the same)
    alone = [verb, str(inp), *([row["output"]] if row["output"] and verb not in ("report", "check") else []), *opts]
    assert main(alone) == 0
    said = [ln.rstrip() for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert row["notes"] == said
    if verb not in ("report", "check"):  # (these two say nothing on stderr: their verdict is their output)
        assert said and said[0].startswith(f"motioncurves {verb}")
    text = (out / "summary.txt").read_text()
    assert all(f"    {n}\n" in text for n in said)


def _dies_once(args: Any) -> int:
    """A verb whose worker process dies outright the first time it runs (in any worker)."""
    marker = Path(args.input).parent / "died"
    if not marker.exists():
        marker.write_text("x")
        os._exit(3)
    Path(args.output).write_text("done")
    return 0


def test_a_killed_pool_worker_is_replaced_and_its_jobs_run_again(tmp_path: Path) -> None:
    """Without --scheduler many inputs run on the local process pool; a worker killed outright
    breaks that pool, and the chunks it had not finished run on a new one (as Dask retries)."""
    ins = []
    for i in range(4):
        p = tmp_path / f"in{i}.txt"
        p.write_text("x")
        ins.append(str(p))
    jobs = [batch.Job(p, p + ".out") for p in ins]
    summary = batch.run_batch("convert", _dies_once, {}, jobs, workers=2)
    assert summary.scheduler == "local process pool"
    assert sorted(r.input for r in summary.results) == sorted(ins)  # each job once
    assert [r.status for r in summary.results] == ["ok"] * 4, [r.message for r in summary.results]
    assert all(Path(p + ".out").read_text() == "done" for p in ins)


def test_a_worker_that_always_dies_fails_its_jobs_after_two_retries(tmp_path: Path) -> None:
    p = tmp_path / "in.txt"
    p.write_text("x")
    jobs = [batch.Job(str(p), str(p) + ".out"), batch.Job(str(p), str(p) + ".out2")]
    summary = batch.run_batch("convert", _always_dies, {}, jobs, workers=2)
    assert [r.status for r in summary.results] == ["error", "error"]
    assert all("task failed" in r.message for r in summary.results)


def _always_dies(args: Any) -> int:
    os._exit(3)


GLTF_CLIPS = Path(__file__).parent / "data" / "gltf" / "InterpolationTest" / "glTF-Binary" / "InterpolationTest.glb"


def test_batch_convert_says_each_inputs_notes_on_stderr(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    # the notes the single-file convert prints ("holds 9 clips ... kept the first") reached only summary.txt
    out = tmp_path / "out"
    code = main(["convert", str(GLTF_CLIPS), str(EXAMPLES / "walk_cycle.json"), "--out-dir", str(out),
                 "--workers", "2"])
    err = capsys.readouterr().err
    assert code == 0
    alone = tmp_path / "alone.json"
    assert main(["convert", str(GLTF_CLIPS), str(alone)]) == 0
    single = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert any("holds 9 clips" in ln and "kept the first" in ln for ln in single)
    lines = err.splitlines()
    head = lines.index(f"motioncurves convert: {GLTF_CLIPS}:")
    assert lines[head + 1:head + 1 + len(single)] == [f"    {ln}" for ln in single]  # as run alone
    assert lines[-1].startswith("motioncurves convert: 2 inputs, 2 ok") and "(summary: " in lines[-1]
    # many inputs with notes: the first few, then where the rest are
    monkeypatch.setattr(batch, "NOTED_FILES", 0)
    code = main(["convert", str(GLTF_CLIPS), str(EXAMPLES / "walk_cycle.json"), "--out-dir", str(out),
                 "--workers", "2"])
    err = capsys.readouterr().err
    assert code == 0 and "holds 9 clips" not in err
    assert f"motioncurves convert: 1 more input has notes: see {out / 'summary.txt'}" in err.splitlines()


def test_a_summary_that_cannot_be_written_is_one_line_after_the_results(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch) -> None:
    import errno

    from motioncurves import format as fmt

    real = fmt.write_atomic

    def read_only(path: Any, data: Any) -> None:  # the folder is read-only to the summary (EROFS)
        if Path(path).name.startswith("summary."):
            raise OSError(errno.EROFS, os.strerror(errno.EROFS), str(path))
        real(path, data)

    monkeypatch.setattr(fmt, "write_atomic", read_only)
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    out = tmp_path / "out"
    code = main(["convert", str(bad), "--out-dir", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 1 and "Traceback" not in "\n".join(err)
    assert err[0].startswith(f"motioncurves convert: failed: {bad}")  # the per-file results first
    assert err[1].startswith("motioncurves convert: 1 input, 0 ok, 1 failed")
    assert err[1].endswith("(in-process, 1 worker)")  # not "1 inputs", "1 workers"
    assert err[2] == (f"motioncurves convert: {out}: cannot write the summary summary.json there: Read-only file "
                      "system (the per-file results are above; --summary PATH writes it elsewhere)")
    assert len(err) == 3
