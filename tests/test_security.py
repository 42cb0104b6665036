"""Security and data safety (issue 27): what a user who can write the cache folder, or
who names an existing path as an output, can and cannot make the engine do.

Every test plants real files (checksum recomputed as the cache computes it), FIFOs,
symlinks and folders; no mocks.
"""

import json
import os
import subprocess
import sys

import pytest

import roughdisks
from roughdisks.derivation import cache
from roughdisks.derivation.inputs import inputs_hash
from roughdisks.scene import derive_for

from tests.helpers import cli, copy_of_generated, one_line_error

PAPER_T21 = float(roughdisks.evaluate(0.8, 0.5, model="paper").T21_star)


def entry_of(root, step):
    return next(p for p in sorted(root.iterdir()) if f"-{step}-" in p.name)


def replant(path, value_json):
    """Rewrite ``path`` with ``value_json`` as its value, the checksum recomputed."""
    entry = json.loads(path.read_text())
    entry["value"] = value_json
    entry["sha256"] = cache._digest(value_json)
    path.write_text(json.dumps(entry))


def t21(module):
    return float(module.T21_star(0.8, 0.5, 0.906))


# --------------------------------------------------------------------------- item 1, 8: what the reader builds

def test_a_planted_symbol_name_does_not_run_code(cold_cache, tmp_path):
    derive_for("paper", ["T21_star"])
    marker = tmp_path / "pwned"
    dM1 = entry_of(cold_cache, "dM1")
    expr = json.loads(dM1.read_text())["value"]["expr"]
    evil = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    replant(dM1, {"expr": f"Add({expr}, Symbol({evil!r}))"})
    again = derive_for("paper", ["T21_star"])
    try:
        value = t21(again.module)
    finally:
        assert not marker.exists(), "the planted code ran"
    assert value == PAPER_T21 and "dM1" in again.executed


@pytest.mark.parametrize("text", [
    "Symbol('os')",  # a valid identifier, but not one of the engine's symbols
    "Symbol('epsilon', negative=True)",  # the engine's name with other assumptions
    "Symbol('x y')",
    "Pow(Integer(10), Integer(10000000000))",
    "Pow(Pow(Integer(2), Integer(200)), Integer(200))",
    "Pow(Symbol('epsilon', nonnegative=True), Integer(10000000000))",
    "Integer(" + "9" * 4000 + ")",
    "Float('1.0', precision=100000000)",
    "Rational(1, " + "7" * 200 + ")",
    "Add(" + "Integer(1), " * 200000 + "Integer(1))",
])
def test_the_reader_refuses_what_the_engine_never_writes(text):
    with pytest.raises(ValueError):
        cache.parse_srepr(text)


def test_the_reader_still_reads_every_engine_symbol():
    import sympy as sp

    from roughdisks.derivation import symbols
    from roughdisks.derivation.steps import r

    engine = [s for s in vars(symbols).values() if isinstance(s, sp.Symbol)] + [r]
    expr = sp.Add(*engine) ** 3 / 7
    assert cache.parse_srepr(sp.srepr(expr)) == expr


def _fifo(path):
    os.mkfifo(path)


def _dev_zero(path):
    path.symlink_to("/dev/zero")


def _huge(path):
    with open(path, "wb") as fh:
        fh.truncate(64 << 20)  # sparse: 64 MiB of NULs


def _folder(path):
    path.mkdir()


@pytest.mark.parametrize("plant", [_fifo, _dev_zero, _huge, _folder])
def test_an_entry_that_is_not_a_small_regular_file_is_a_miss(cold_cache, plant):
    derive_for("paper", ["T21_star"])
    path = entry_of(cold_cache, "dE")
    path.unlink()
    plant(path)
    code = ("from roughdisks.scene import derive_for\n"
            "d = derive_for('paper', ['T21_star'])\n"
            "print(d.module.T21_star(0.8, 0.5, 0.906), 'dE' in d.executed)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "ROUGHDISKS_CACHE_DIR": str(cold_cache)})
    assert done.returncode == 0, done.stderr
    value, executed = done.stdout.split()
    assert float(value) == PAPER_T21 and executed == "True"


# --------------------------------------------------------------------------- item 3: generated text

def test_a_forged_runtime_module_entry_does_not_reach_generated(tmp_path, warm_cache, repo):
    """The run-time modules' text is not taken from the cache: a forged entry (a valid
    entry, checksum and all) under the key of their text (as the derivation used to
    cache them) is ignored, and one of their expressions holding text is a miss (the
    cache otherwise warm: the forged entries replace real ones)."""
    import hashlib

    from roughdisks.derivation.config import CONTACT

    out = tmp_path / "gen"
    clean = {p.name: p.read_text() for p in (repo / "generated").glob("*.py")}  # (== a derive: the drift test)
    marker = tmp_path / "pwned"
    evil = f"__import__('pathlib').Path({str(marker)!r}).touch() or 1"
    for config in CONTACT.values():
        key = hashlib.sha256(f"{inputs_hash(config)}\nruntime module".encode()).hexdigest()
        cache.store("runtime_module", key, clean[f"{config.name}.py"] + "\nimport os; os.system('touch PWNED')\n")
        key = hashlib.sha256(f"{inputs_hash(config)}\nrun-time module expressions".encode()).hexdigest()
        cache.store("runtime_expressions", key, {"mean": {"norm": evil}})  # text would reach sympify (eval)
    assert cli("derive", "--out", str(out)).returncode == 0
    assert {p.name: p.read_text() for p in out.glob("*.py")} == clean
    assert not marker.exists()


# --------------------------------------------------------------------------- items 4, 5: --out

def user_folder(tmp_path):
    """A folder of the user's: a file hard-linked from elsewhere and a subfolder."""
    mine = tmp_path / "mine"
    (mine / "sub").mkdir(parents=True)
    (tmp_path / "original.txt").write_text("keep me")
    os.link(tmp_path / "original.txt", mine / "notes.txt")
    (mine / "sub" / "data.txt").write_text("mine too")
    return mine


def snapshot(folder):
    return {str(p.relative_to(folder)): (p.lstat().st_ino, p.lstat().st_nlink) for p in [folder, *folder.rglob("*")]}


@pytest.mark.parametrize("args", [["run", "--no-progress"], ["report", "--quick"], ["derive"],
                                  ["derive", "--lang", "c"], ["validate", "--quick"]])
def test_out_refuses_a_folder_of_the_users(tmp_path, args):
    mine = user_folder(tmp_path)
    before = snapshot(mine)
    one_line_error(cli(*args, "--out", str(mine), cwd=tmp_path), "not a roughdisks output folder")
    assert snapshot(mine) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine", "original.txt"]


@pytest.mark.parametrize("out", [".", "..", "/"])
def test_out_refuses_dot_dotdot_and_root(tmp_path, out):
    inside = tmp_path / "here"
    inside.mkdir()
    (inside / "file.txt").write_text("x")
    before = snapshot(tmp_path)
    for args in (["run", "--no-progress"], ["derive"], ["report", "--quick"]):
        one_line_error(cli(*args, "--out", out, cwd=inside), "not . .. or /")
    assert snapshot(tmp_path) == before


def test_an_output_folder_of_the_projects_is_replaced_and_keeps_added_files_as_they_are(tmp_path):
    out = tmp_path / "out"
    assert cli("run", "--no-progress", "--out", str(out), cwd=tmp_path).returncode == 0
    assert json.loads((out / ".roughdisks-output").read_text())["written_by"] == "roughdisks"
    (tmp_path / "original.txt").write_text("keep me")
    os.link(tmp_path / "original.txt", out / "notes.txt")
    inode = (out / "notes.txt").stat().st_ino
    done = cli("run", "--no-progress", "--out", str(out), cwd=tmp_path)
    assert done.returncode == 0 and "notes.txt" in done.stdout + done.stderr
    assert (out / "notes.txt").stat().st_ino == inode and (out / "notes.txt").stat().st_nlink == 2


def test_an_empty_folder_is_used(tmp_path):
    out = tmp_path / "empty"
    out.mkdir()
    assert cli("run", "--no-progress", "--out", str(out), cwd=tmp_path).returncode == 0
    assert (out / "results.csv").is_file()


def test_errata_writes_through_a_symlink_to_a_regular_file(tmp_path):
    (tmp_path / "real.md").write_text("old")
    (tmp_path / "link.md").symlink_to(tmp_path / "real.md")
    assert cli("errata", "--out", str(tmp_path / "link.md"), cwd=tmp_path).returncode == 0
    assert (tmp_path / "link.md").is_symlink() and "Errata" in (tmp_path / "real.md").read_text()


def test_errata_never_replaces_a_fifo_a_device_or_a_symlink_to_one(tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    (tmp_path / "to-null").symlink_to("/dev/null")
    for target in (fifo, tmp_path / "to-null", "/dev/full"):  # (the FIFO first: code that replaces it
        # fails here, before it could replace /dev/full, when run as root)
        one_line_error(cli("errata", "--out", str(target), cwd=tmp_path), "not replaced")
    assert stat_kind(fifo) == "fifo" and (tmp_path / "to-null").is_symlink()
    assert stat_kind("/dev/full") == "char"


def stat_kind(path):
    import stat as st

    mode = os.lstat(path).st_mode
    return "fifo" if st.S_ISFIFO(mode) else "char" if st.S_ISCHR(mode) else "other"


def test_a_symlinked_out_folder_is_refused_not_replaced(tmp_path):
    real = tmp_path / "real"
    real.mkdir()
    (tmp_path / "link").symlink_to(real)
    for args in (["derive", "--lang", "c"], ["run", "--no-progress"]):
        one_line_error(cli(*args, "--out", str(tmp_path / "link"), cwd=tmp_path), "a symlink")
    assert (tmp_path / "link").is_symlink() and list(real.iterdir()) == []


# --------------------------------------------------------------------------- item 7: pruning

def test_pruning_deletes_only_the_caches_own_entries(cold_cache):
    import time

    derive_for("paper", ["v_prime"])
    old = time.time() - 40 * 86400
    entry = f"step-{'f' * 12}-dM1-{'0' * 32}.json"
    users = {"step-2-model.pkl": b"a pickle of the user's", "step-count-results.json": b'{"count": 3}',
             "notes.txt": b"mine", ".entry-notes.tmp": b"mine too",
             entry: b'{"mine": true}'}  # a name of the cache's, an envelope of the user's
    for name, data in users.items():
        (cold_cache / name).write_bytes(data)
        os.utime(cold_cache / name, (old, old))
    ours = cold_cache / f"step-{'e' * 12}-dM1-{'1' * 32}.json"
    ours.write_text(json.dumps({"format": cache.FORMAT, "step": "dM1", "key": "1" * 64}))
    os.utime(ours, (old, old))
    cache._pruned.discard(str(cold_cache))
    derive_for("maclaurin5", ["v_prime"])  # writes an entry: the folder is pruned first
    assert {name: (cold_cache / name).read_bytes() for name in users if (cold_cache / name).exists()} == users
    assert not ours.exists()


@pytest.mark.parametrize("body", ["not JSON {", '[{"lo": 0.0}]', '[{"coef": {"R": ["1.0"]}}]', '{"coef": 1}', "[]"])
def test_a_forged_run_time_table_is_rebuilt(cold_cache, body):
    """A table entry with a valid checksum but a body that is not a table is a miss:
    built again (here by a stand-in builder), not a JSONDecodeError or KeyError on every call."""
    import importlib

    from roughdisks import friction

    gen = importlib.import_module("roughdisks.generated.walton")
    choices = friction.Choices()
    key = friction.tables._table_key("epsilon", gen.INPUTS_SHA256, 0.25, 0.5, choices)
    cache.store("run_time_table", key, body)
    assert cache.load("run_time_table", key) == body  # (the planted entry is a valid one)
    friction.tables._TABLES.pop(key, None)
    assert friction.tables._stored("epsilon", gen, 0.25, 0.5, choices, False, None) is None
    table = friction.tables._stored("epsilon", gen, 0.25, 0.5, choices, True, lambda: [{"coef": {"R": [1.0, 0.5]}}])
    assert table[0]["coef"]["R"].tolist() == [1.0, 0.5]
    friction.tables._TABLES.pop(key, None)


@pytest.mark.parametrize("value", [{}, {"a": "b"}, "text"])
def test_a_forged_chebyshev_entry_is_recomputed(cold_cache, value):
    """A valid entry (checksum recomputed) that is not the tables asked for: recomputed."""
    derive_for("exact", ["T22_star"])  # (a table of one block, dM2_R)
    path = entry_of(cold_cache, "chebyshev")
    replant(path, cache._encode(value))
    assert float(derive_for("exact", ["T22_star"]).module.T22_star(0.8, 0.5, 0.906)) == \
        float(roughdisks.evaluate(0.8, 0.5, model="exact").T22_star)


# --------------------------------------------------------------------------- items 6, 9, 10

def test_check_names_a_generated_file_that_is_not_utf8(tmp_path, warm_cache):
    out = copy_of_generated(tmp_path / "gen")
    (out / "paper.py").write_bytes(b"# caf\xe9\n")
    done = cli("derive", "--check", "--out", str(out))
    assert done.returncode == 1, done.stderr
    assert f"{out / 'paper.py'}: not UTF-8 text" in done.stdout and "is stale" in done.stderr


def test_numba_with_the_cache_off_leaves_no_temporary_folder(tmp_path):
    pytest.importorskip("numba")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    code = ("import roughdisks\n"
            "print(float(roughdisks.evaluate([0.8, 0.9], 0.5, backend='numba', outputs=['v_prime']).v_prime[0]))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "ROUGHDISKS_CACHE_DIR": "off", "TMPDIR": str(tmp)})
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) == float(roughdisks.evaluate(0.8, 0.5).v_prime)
    assert list(tmp.iterdir()) == []


def test_sigterm_while_writing_leaves_no_staging_files(tmp_path):
    """SIGTERM is handled as Ctrl-C: one line, exit 2, the staging folder and its partial
    files removed (today they stay, 9-25 MB each), nothing published."""
    import signal
    import time

    scene = tmp_path / "big.toml"
    scene.write_text('[scene]\noutputs = ["T21_star"]\nmodel = "paper"\n'
                     '[material]\nepsilon = { start = 0.0, stop = 1.0, count = 3000 }\n'
                     '[flow]\nconcentration = { start = 0.1, stop = 0.8, count = 1000 }\n'
                     '[output]\nformats = ["csv"]\n')
    out = tmp_path / "o"
    proc = subprocess.Popen([sys.executable, "-m", "roughdisks.cli", "run", str(scene), "--no-progress",
                             "--out", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=tmp_path)
    deadline = time.time() + 120
    while not any(p.name.startswith(".o.new-") and any(p.iterdir()) for p in tmp_path.iterdir()):
        assert proc.poll() is None and time.time() < deadline, proc.communicate()
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 2 and "Traceback" not in err, err
    assert err.strip().splitlines()[-1] == "roughdisks: error: interrupted"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["big.toml"]


def test_a_killed_runs_staging_folder_is_pruned_at_the_next_run(tmp_path):
    import time

    old = time.time() - 7200
    stale, backup, recent = (tmp_path / ".o.new-abcd1234"), (tmp_path / ".o.old-abcd1234"), (tmp_path / ".o.new-efgh5678")
    for folder in (stale, backup, recent):
        folder.mkdir()
        (folder / "results.csv").write_text("partial")
    for folder in (stale, backup):
        os.utime(folder, (old, old))
    assert cli("run", "--no-progress", "--out", str(tmp_path / "o"), cwd=tmp_path).returncode == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [".o.new-efgh5678", ".o.old-abcd1234", "o"]


# --------------------------------------------------------------------------- item 2: numba's cache

NUMBA_CALL = ("import roughdisks\n"
              "print(float(roughdisks.evaluate([0.8, 0.9], 0.5, backend='numba', outputs=['v_prime']).v_prime[0]))")


def numba_run(root):
    done = subprocess.run([sys.executable, "-c", NUMBA_CALL], capture_output=True, text=True, timeout=300,
                          env={**os.environ, "ROUGHDISKS_CACHE_DIR": str(root)})
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) == float(roughdisks.evaluate(0.8, 0.5).v_prime)
    return done


class Planted:
    """A pickle that, when loaded, creates a marker file."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (open, (self.marker, "w"))


def test_numba_never_loads_a_pickle_from_a_folder_others_can_write(tmp_path):
    import pickle

    pytest.importorskip("numba")
    root = tmp_path / "cache"
    numba_run(root)
    pycache = root / "numba" / "__pycache__"
    marker = tmp_path / "pwned"
    for index in pycache.glob("*.nbi"):
        index.write_bytes(pickle.dumps(Planted(marker)))
    os.chmod(pycache, 0o777)
    done = numba_run(root)
    assert not marker.exists(), "numba loaded the planted pickle"
    assert "not a private folder" in done.stderr


@pytest.mark.parametrize("fault", ["truncated", "garbage", "folder"])
def test_a_corrupt_numba_cache_is_compiled_again(tmp_path, fault):
    pytest.importorskip("numba")
    root = tmp_path / "cache"
    numba_run(root)
    pycache = root / "numba" / "__pycache__"
    for path in [*pycache.glob("*.nbi"), *pycache.glob("*.nbc")]:
        data = path.read_bytes()
        path.unlink()
        if fault == "folder":
            path.mkdir()
        else:
            path.write_bytes(data[:20] if fault == "truncated" else b"\x00garbage" * 10)
    numba_run(root)
    numba_run(root)  # (and the cache written afresh serves the next run)


@pytest.mark.parametrize("step", ["mean_spin", "dM1", "state"])
def test_a_step_entry_holding_text_does_not_run_code(cold_cache, tmp_path, step):
    """A step's value is SymPy objects only: text where an expression belongs would reach
    SymPy's sympify (eval) in the next step."""
    derive_for("paper", ["T21_star"])
    marker = tmp_path / "pwned"
    evil = f"__import__('pathlib').Path({str(marker)!r}).touch() or 1"
    value = {"str": evil} if step != "state" else {"dict": [[{"str": "V_AN_star"}, {"str": evil}]]}
    replant(entry_of(cold_cache, step), value)
    try:
        again = derive_for("paper", ["T21_star"])
        value = t21(again.module)
    finally:
        assert not marker.exists(), "the planted code ran"
    assert value == PAPER_T21 and step in again.executed


def test_run_time_modules_print_the_same_from_cached_expressions(cold_cache):
    from roughdisks.derivation import writer
    from roughdisks.derivation.config import CONTACT

    for config in CONTACT.values():
        cold = writer.runtime_module(config)
        assert writer.runtime_module(config) == cold
    assert len([p for p in cold_cache.iterdir() if "-runtime_expressions-" in p.name]) == len(CONTACT)


def test_validate_figures_is_all_or_nothing(tmp_path, repo):
    """Redrawing the figures is one swap: a write that fails half way (here: a file size
    limit that the largest figure exceeds, EFBIG) leaves every file as it was."""
    import resource
    import shutil
    import signal

    folder = tmp_path / "validation"
    shutil.copytree(repo / "docs" / "validation", folder)
    before = {p.name: (p.stat().st_ino, p.read_bytes()) for p in folder.iterdir()}
    sizes = sorted(p.stat().st_size for p in folder.glob("*.png"))
    limit = (sizes[-2] + sizes[-1]) // 2  # every figure but the largest fits

    def small_files():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "validate", "--figures", "--out", str(folder)],
                          capture_output=True, text=True, preexec_fn=small_files, timeout=900)
    one_line_error(done, str(folder))
    assert {p.name: (p.stat().st_ino, p.read_bytes()) for p in folder.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["validation"]


def test_a_run_time_table_missing_a_series_is_built_again(cold_cache):
    """A table entry of the right shape (checksum recomputed) with a series taken out:
    distrusted on its first use, built afresh, the numbers right (was: KeyError on
    every call)."""
    import numpy as np

    from roughdisks import friction

    eps = np.linspace(0.0, 1.0, 70)
    def call():
        return roughdisks.evaluate(eps, 0.5, model="exact", B=0.3, K=0.4, outputs=("v_prime",)).v_prime

    right = call()
    path = entry_of(cold_cache, "run_time_table")
    table = json.loads(json.loads(path.read_text())["value"]["str"])
    for piece in table:
        piece["coef"].pop("R")
    replant(path, {"str": json.dumps(table)})
    friction.forget()
    np.testing.assert_array_equal(call(), right)
    friction.forget()
    np.testing.assert_array_equal(call(), right)  # (and the entry on disk is a good one again)
    friction.forget()
