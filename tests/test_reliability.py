"""Reliability: a cache that cannot run code or serve wrong results, all-or-nothing
output, one-line errors for every fault, strict input (issue 12).

Each test here reproduces a fault found by trying the engine as a hostile user
would; the cache and file-system faults are real (planted files, /proc, a file
size limit), not mocks.
"""

import json
import os
import pickle
import re
import resource
import signal
import stat
import subprocess
import sys
import time
from dataclasses import replace

import numpy as np
import pytest

import roughdisks
from roughdisks.derivation import cache
from roughdisks.scene import SceneError, derive_for, load_scene, parse_scene, run

from tests.helpers import cli, copy_of_generated, one_line_error

BASE = {"scene": {"outputs": ["T21_star"], "model": "paper"}, "material": {"epsilon": 0.8},
        "flow": {"concentration": [0.3, 0.5]}}


def entries(root):
    return sorted(p for p in root.iterdir() if p.name.startswith("step-"))


def t21(module):
    return float(module.T21_star(0.8, 0.5, 0.906))


PAPER_T21 = float(roughdisks.evaluate(0.8, 0.5, model="paper").T21_star)


class Planted:
    """A pickle that, when loaded, writes a marker file."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (open, (self.marker, "w"))


# --------------------------------------------------------------------------- the derivation cache

def test_a_planted_pickle_is_never_loaded(cold_cache, tmp_path):
    derive_for("paper", ["T21_star"])
    marker = tmp_path / "pwned"
    for path in entries(cold_cache):
        path.write_bytes(pickle.dumps(Planted(marker)))
    again = derive_for("paper", ["T21_star"])
    assert not marker.exists()
    assert again.cached == []  # every planted entry is a miss ...
    assert t21(again.module) == PAPER_T21  # ... and the result is right


def test_entry_of_another_step_or_with_edited_content_is_a_miss(cold_cache):
    derive_for("paper", ["T21_star"])
    dM1 = next(p for p in entries(cold_cache) if "-dM1-" in p.name)
    dE = next(p for p in entries(cold_cache) if "-dE-" in p.name)
    dM1.write_bytes(dE.read_bytes())  # a valid entry, of the wrong step
    swapped = derive_for("paper", ["T21_star"])
    assert "dM1" in swapped.executed and t21(swapped.module) == PAPER_T21
    entry = json.loads(dE.read_text())
    text = entry["value"]["expr"]
    entry["value"]["expr"] = re.sub(r"Integer\((\d+)\)", lambda m: f"Integer({int(m[1]) + 1})", text, count=1)
    assert entry["value"]["expr"] != text
    dE.write_text(json.dumps(entry))  # right key, content changed: the checksum catches it
    edited = derive_for("paper", ["T21_star"])
    assert "dE" in edited.executed and t21(edited.module) == PAPER_T21


def test_entry_of_the_wrong_type_is_a_miss(cold_cache):
    derive_for("paper", ["T21_star"])
    for path in entries(cold_cache):
        path.write_bytes(pickle.dumps("hello"))
    assert t21(derive_for("paper", ["T21_star"]).module) == PAPER_T21


def test_srepr_parser_builds_only_sympy_objects():
    import sympy as sp

    x = sp.Symbol("R", positive=True)  # one of the engine's symbols: the reader refuses others
    expr = sp.sin(x) ** 2 / 3 + sp.Float("0.25") * sp.pi - sp.Rational(7, 18) * sp.asin(2 * x)
    assert cache.parse_srepr(sp.srepr(expr)) == expr
    for hostile in ["__import__('os').system('true')", "sin('__import__(\"os\")')", "Symbol.__class__",
                    "Add(*[1])", "Integer(1).evalf()", "(lambda: 1)()"]:
        with pytest.raises((ValueError, SyntaxError)):
            cache.parse_srepr(hostile)


def test_cache_folder_is_created_private(cold_cache):
    derive_for("paper", ["v_prime"])
    assert stat.S_IMODE(cold_cache.stat().st_mode) == 0o700


def test_a_folder_writable_by_others_is_refused_with_one_warning(cold_cache):
    derive_for("paper", ["v_prime"])
    os.chmod(cold_cache, 0o777)
    with pytest.warns(cache.CacheWarning, match="writable by others") as record:
        first = derive_for("paper", ["v_prime"])
        second = derive_for("paper", ["v_prime"])
    assert len(record) == 1
    assert first.cached == [] and second.cached == []
    assert float(first.module.v_prime(0.8)) == float(roughdisks.evaluate(0.8, 0.5).v_prime)


@pytest.mark.parametrize("where", ["file", "proc"])
def test_an_unusable_folder_runs_uncached_with_one_warning(tmp_path, where):
    root = tmp_path / "cache-file" if where == "file" else "/proc/roughdisks-cache"
    if where == "file":
        root.write_text("not a folder")
    done = subprocess.run([sys.executable, "-c", "from roughdisks.scene import derive_for; "
                           "print(derive_for('paper', ['T21_star']).module.T21_star(0.8, 0.5, 0.906))"],
                          capture_output=True, text=True, env={**os.environ, "ROUGHDISKS_CACHE_DIR": str(root)})
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) == PAPER_T21
    assert done.stderr.count("CacheWarning") == 1


def _limit_file_size(limit):
    def set_limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes past the limit fail with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return set_limit


def test_a_full_disk_runs_uncached_and_leaves_no_temporary(tmp_path):
    root = tmp_path / "cache"
    done = subprocess.run([sys.executable, "-c", "from roughdisks.scene import derive_for; "
                           "print(derive_for('paper', ['T21_star']).module.T21_star(0.8, 0.5, 0.906))"],
                          capture_output=True, text=True, preexec_fn=_limit_file_size(1000),
                          env={**os.environ, "ROUGHDISKS_CACHE_DIR": str(root)})
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) == PAPER_T21
    assert done.stderr.count("CacheWarning") == 1 and "cannot write" in done.stderr
    assert [p.name for p in root.iterdir() if p.suffix == ".tmp"] == []


@pytest.mark.parametrize("value", ["off", "OFF", "Off", " off "])
def test_cache_off_in_any_case_creates_no_folder(tmp_path, monkeypatch, value):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", value)
    assert cache.cache_dir() is None
    derive_for("paper", ["v_prime"])
    assert list(tmp_path.iterdir()) == []


def test_no_cache_flag_on_run_and_report(tmp_path):
    scene = tmp_path / "small.toml"  # (the built-in scene's run is tested by test_scene)
    scene.write_text('[scene]\noutputs = ["T21_star"]\nmodel = "paper"\n[material]\nepsilon = 0.8\n'
                     '[flow]\nconcentration = [0.3, 0.5]\n')
    for args in (["run", str(scene), "--no-cache", "--no-progress", "--out", str(tmp_path / "o")],
                 ["report", "--no-cache", "--help"], ["derive", "--no-cache", "--help"]):
        assert cli(*args, cwd=tmp_path).returncode == 0, args


def test_old_and_unused_entries_are_pruned(cold_cache):
    derive_for("paper", ["v_prime"])
    old_time = time.time() - 40 * 86400
    stale = cold_cache / f"step-collision-{'0123456789abcdef' * 2}.pkl"
    stale.write_bytes(b"old format")
    envelope = json.dumps({"format": cache.FORMAT, "step": "dM1", "key": "0" * 64})  # (only ours are pruned)
    unused = cold_cache / f"step-{cache.source_hash()[:12]}-dM1-{'0' * 32}.json"
    unused.write_text(envelope)
    other = cold_cache / f"step-{'f' * 12}-dM1-{'0' * 32}.json"
    other.write_text(envelope)
    for p in (unused, other):
        os.utime(p, (old_time, old_time))
    recent_other = cold_cache / f"step-{'e' * 12}-dM1-{'0' * 32}.json"
    recent_other.write_text(envelope)
    cache._pruned.discard(str(cold_cache))
    derive_for("maclaurin5", ["v_prime"])  # a new entry is written: the folder is pruned first
    names = {p.name for p in cold_cache.iterdir()}
    assert stale.name not in names and unused.name not in names and other.name not in names
    assert recent_other.name in names  # another version's entry used today is kept
    assert any("-dM1-" in n and n.startswith(f"step-{cache.source_hash()[:12]}") and n != unused.name
               for n in names)


# --------------------------------------------------------------------------- files written

def test_derived_files_honour_the_umask(tmp_path, rendered):
    out = tmp_path / "gen"  # (rendered: the session's derivation cache is warm)
    done = subprocess.run([sys.executable, "-c", "import os, sys; os.umask(0o022); from roughdisks.cli import main; "
                           "sys.exit(main(['derive', '--out', sys.argv[1]]))", str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    modes = {p.name: stat.S_IMODE(p.stat().st_mode) for p in out.iterdir()}
    assert set(modes.values()) == {0o644}, modes
    assert stat.S_IMODE(out.stat().st_mode) == 0o755


def test_scene_output_is_all_or_nothing_and_says_what_was_kept(tmp_path):
    out = tmp_path / "out"
    sc = replace(parse_scene(BASE, "t"), out_dir=out)
    run(sc, progress_bar=False, echo=lambda *a: None)
    (out / "notes.txt").write_text("mine")
    old = {p.name: p.read_bytes() for p in out.iterdir()}
    (out / "results.json").unlink()
    (out / "results.json").mkdir()  # a folder where a file will be written
    (out / "results.json" / "x").write_text("user data")
    with pytest.raises(OSError, match="results.json"):
        run(replace(sc, epsilon=np.array([0.5])), progress_bar=False, echo=lambda *a: None)
    assert (out / "results.csv").read_bytes() == old["results.csv"]  # nothing new beside the old
    assert (out / "results.json" / "x").read_text() == "user data"
    (out / "results.json" / "x").unlink()
    (out / "results.json").rmdir()
    said = []
    run(replace(sc, epsilon=np.array([0.5])), progress_bar=False, echo=said.append)
    assert (out / "notes.txt").read_text() == "mine"
    assert any("kept" in line and "notes.txt" in line for line in said)
    assert b"0.5" in (out / "results.csv").read_bytes() and (out / "results.csv").read_bytes() != old["results.csv"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no staging folder left
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE((out / "results.csv").stat().st_mode) == 0o666 & ~umask


def test_derive_on_a_full_disk_leaves_the_old_folder_whole(tmp_path, rendered):
    out = tmp_path / "gen"  # (rendered: the session's derivation cache is warm, so nothing is written to it)
    copy_of_generated(out)  # what a derive writes, its output marker included
    written = [p for p in out.iterdir() if p.name != ".roughdisks-output"]  # (the marker: an output folder)
    for p in written:
        p.write_text(p.read_text() + "# old\n")
    limit = sorted(p.stat().st_size for p in written)[1] + 100  # the second-smallest file fits
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "derive", "--out", str(out)],
                          capture_output=True, text=True, preexec_fn=_limit_file_size(limit))
    one_line_error(done, str(out))
    assert all(p.read_text().endswith("# old\n") for p in written)
    assert [p.name for p in tmp_path.iterdir()] == ["gen"]


@pytest.mark.parametrize("target", ["file", "proc"])
def test_unwritable_output_folder_is_one_line_before_computing(tmp_path, target):
    out = tmp_path / "f" if target == "file" else "/proc/roughdisks/out"
    if target == "file":
        out.write_text("x")
    one_line_error(cli("run", "--no-progress", "--out", str(out), cwd=tmp_path), str(out))
    one_line_error(cli("report", "--quick", "--out", str(out), cwd=tmp_path))
    one_line_error(cli("derive", "--out", str(out), cwd=tmp_path), str(out))


def test_errata_into_a_folder_is_one_line(tmp_path):
    one_line_error(cli("errata", "--out", str(tmp_path), cwd=tmp_path), "is a folder")


def test_closed_pipe_exits_without_traceback(tmp_path):
    done = subprocess.run(f"{sys.executable} -m roughdisks.cli coefficients --json | true",
                          shell=True, capture_output=True, text=True, cwd=tmp_path)
    assert "Traceback" not in done.stderr and "BrokenPipe" not in done.stderr, done.stderr
    assert done.stderr.strip() == ""


def test_ctrl_c_is_one_line(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "roughdisks.cli", "report", "--quick", "--out",
                             str(tmp_path / "rep")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "ROUGHDISKS_CACHE_DIR": "off"})
    time.sleep(2.0)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 2 and "Traceback" not in err
    assert err.strip().splitlines()[-1] == "roughdisks: error: interrupted"
    assert not (tmp_path / "rep").exists()


@pytest.mark.parametrize("then", ["return markdown()", "raise RuntimeError('no compiled object yet')"])
def test_a_ctrl_c_that_python_swallows_still_stops_the_command(tmp_path, then):
    """Python ignores an exception raised in a ctypes callback, and numba's compiler
    runs Python in LLVM's callbacks: a Ctrl-C landing there let `report --quick` finish
    and write its folder, exit 0 (17 of at most 40 runs under load), or fail later with
    numba's own error (seen: "no compiled object yet"). Here a ctypes callback takes the
    SIGINT while the errata are rendered, which then finish or fail: either way exit 2,
    "interrupted" in one line, nothing written."""
    out = tmp_path / "errata.md"
    script = (
        "import ctypes, signal, sys\n"
        "from roughdisks import cli, errata\n"
        "markdown = errata.markdown\n"
        "hit = ctypes.CFUNCTYPE(None)(lambda: signal.raise_signal(signal.SIGINT))\n"
        "def interrupted():\n"
        "    hit()\n"
        "    print('swallowed', file=sys.stderr)\n"
        f"    {then}\n"
        "errata.markdown = interrupted\n"
        f"raise SystemExit(cli.main(['errata', '--out', {str(out)!r}]))\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path)
    assert "swallowed" in done.stderr, done.stderr  # (the interrupt did not propagate: the case in hand)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert done.stderr.strip().splitlines()[-1] == "roughdisks: error: interrupted"
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- input

def test_cli_refuses_nan(tmp_path):
    one_line_error(cli("evaluate", "--epsilon", "nan", "--json", cwd=tmp_path), "--epsilon")
    one_line_error(cli("evaluate", "--concentration", "inf", cwd=tmp_path), "--concentration")


@pytest.mark.parametrize("epsilon,needle", [
    ([0.5, True], "epsilon must be a real number"),
    ((0.5, (0.6, np.True_)), "epsilon must be a real number"),
    (10**400, "epsilon must be"),
    ([0.5, 10**400], "epsilon must be"),
    (np.ma.array([0.5, 0.6], mask=[0, 1]), "epsilon is a masked array"),
])
def test_api_refuses_booleans_overflow_and_masks(epsilon, needle):
    with pytest.raises(ValueError, match=needle):
        roughdisks.evaluate(epsilon, 0.5)


def test_stresses_shape_error_names_the_parameters():
    with pytest.raises(ValueError, match=r"D \(3,\).*epsilon x concentration \(2,\)"):
        roughdisks.stresses(np.ones(3), 0.5, 917.0, 1e-3, 0.5, np.array([0.3, 0.5]))


def test_the_printed_Co_bound_is_accepted():
    with pytest.raises(ValueError) as info:
        roughdisks.evaluate(0.5, 0.5, Co=1.0)
    bound = float(str(info.value).split("(0, ")[1].split("]")[0])
    assert bound == roughdisks.api.CO_MAX
    roughdisks.evaluate(0.5, 0.5, Co=bound)


@pytest.mark.parametrize("changes,needle", [
    ({"scene": {"outputs": ["T21_star"], "accuracy": 1e-30}}, r"scene.accuracy: expected a number in \[1e-13, 1\]"),
    ({"material": {"epsilon": {"start": 0, "stop": 1, "count": 10**8}}}, r"material.epsilon.count: expected an integer"),
    ({"material": {"epsilon": {"start": 0, "stop": 1, "count": 10**6}},
      "flow": {"concentration": {"start": 0.1, "stop": 0.8, "count": 1000}}}, r"output.chunks: .* GiB"),
])
def test_scene_limits_are_refused_up_front(changes, needle):
    with pytest.raises(SceneError, match=needle):
        parse_scene({**BASE, **changes}, "t")


def test_scene_name_is_text_not_mathtext(tmp_path):
    sc = replace(parse_scene({**BASE, "scene": {**BASE["scene"], "name": r"$\frac{1$"}}, "t"),
                 out_dir=tmp_path / "o")
    run(sc, progress_bar=False, echo=lambda *a: None)
    assert (tmp_path / "o" / "stresses.png").stat().st_size > 0


def test_many_epsilons_say_how_many_are_shown(tmp_path):
    sc = replace(parse_scene({**BASE, "material": {"epsilon": {"start": 0, "stop": 1, "count": 20001}}}, "t"),
                 out_dir=tmp_path / "o", formats=("png",))
    said = []
    run(sc, progress_bar=False, echo=said.append)
    assert any("10 of 20001 epsilon values shown" in line for line in said)


def test_a_model_named_twice_runs_once(tmp_path):
    sc = replace(parse_scene({**BASE, "scene": {"outputs": ["T21_star"], "models": ["paper", "paper"]}}, "t"),
                 out_dir=tmp_path / "o")
    run(sc, progress_bar=False, echo=lambda *a: None)
    rows = (tmp_path / "o" / "results.csv").read_text().splitlines()[1:]
    assert [r.split(",")[0] for r in rows if not r.startswith("LAMMPS,")] == ["paper"] * 2


def test_non_utf8_scene_names_the_file(tmp_path):
    bad = tmp_path / "latin1.toml"
    bad.write_bytes('[scene]\nname = "caf\u00e9"\n'.encode("latin-1"))
    with pytest.raises(SceneError, match=r"latin1.toml: not UTF-8"):
        load_scene(bad)


def test_model_help_lists_the_models(tmp_path):
    text = cli("evaluate", "--help", cwd=tmp_path).stdout
    assert all(name in text for name in roughdisks.available_models())
