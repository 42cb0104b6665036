"""The ``roughdisks`` command line.

    roughdisks run [SCENE.toml] [--out DIR] [--no-cache]
    roughdisks derive [--out DIR] [--check] [--no-cache] [--lang python|c|fortran]
    roughdisks evaluate [--model paper] [--epsilon 0.8] [--concentration 0.5] [--Co 0.906] [--mu inf] [--json]
    roughdisks coefficients [--model paper] [--json | --markdown]
    roughdisks errata [--out docs/errata.md]
    roughdisks report [--out report/] [--quick] [--no-cache]
    roughdisks simulate [--epsilon 0.8] [--concentration 0.5] [--mu inf] [--disks 480] [--strain 60]
                        [--seeds 2] [--ranks 1] [--json]       (needs the dem extra: LAMMPS)
    roughdisks validate --out DIR [--figures | --quick | --install-data] [--workers N | --scheduler ADDRESS]
    roughdisks validate --out DIR --pure-shear    (planar pure shear against the rheology)

Errors -- bad input, a file-system fault, Ctrl-C -- print one line to stderr
and exit with status 2 (a closed output pipe, as in ``| head``, exits 2
silently).  Warnings (a refused derivation cache) print one line each.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
import warnings
from pathlib import Path

from . import files


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, no usage dump
        _fail(f"{message} (see {self.prog} --help)")


MAX_ERROR = 500  # characters of an error line (a path can be long)


def _fail(message: str):
    if len(message) > MAX_ERROR:
        message = message[:MAX_ERROR - 5] + " ..."
    print(f"roughdisks: error: {message}", file=sys.stderr)
    raise SystemExit(2)


def default_generated_dir() -> Path:
    """The checkout's ``generated/`` when run inside one, else the installed package's."""
    for folder in [Path.cwd(), *Path.cwd().parents]:
        pyproject = folder / "pyproject.toml"
        if (folder / "generated").is_dir() and (folder / "derivation").is_dir() and pyproject.is_file():
            if 'name = "roughdisks"' in pyproject.read_text(encoding="utf-8", errors="replace"):
                return folder / "generated"
    import roughdisks.generated

    return Path(roughdisks.generated.__file__).parent


def _finite(text: str) -> float:
    """argparse type: a finite real number (NaN and infinities are refused)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"invalid float value: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def _nonnegative_or_inf(text: str) -> float:
    """A number or 'inf' (the range itself is checked by evaluate, which names it)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number or inf; got {text!r}") from None
    if value != value:
        raise argparse.ArgumentTypeError(f"must be a number or inf; got {text!r}")
    return value


def cmd_derive(args) -> int:
    from .derivation import diff_files, render_all, write_files

    out = Path(args.out) if args.out else default_generated_dir()
    if args.lang != "python" and not args.out:
        out = out / args.lang  # generated/c, generated/fortran
    if not args.check:
        from .files import check_folder

        check_folder(out)  # before any deriving
    t0 = time.perf_counter()
    files = render_all(lang=args.lang)
    elapsed = time.perf_counter() - t0
    if args.check:
        diff = diff_files(files, out)
        if diff:
            sys.stdout.write(diff)
            print(f"roughdisks: {out} is stale; run `roughdisks derive`", file=sys.stderr)
            return 1
        print(f"{out}: up to date ({len(files)} files, derived in {elapsed:.2f} s)")
        return 0
    written, kept = write_files(files, out)
    for path in written:
        print(f"wrote {path}")
    if kept:
        print(f"kept, unchanged, what was already in {out}: {', '.join(kept)}")
    print(f"derived in {elapsed:.2f} s")
    return 0


def _contact_value(text: str):
    """--g0: a name of kinetic.G0 as given, or a number (the contact value itself)."""
    try:
        return float(text)
    except ValueError:
        return text


def cmd_evaluate(args) -> int:
    from .api import _preset, current_name, evaluate

    model = current_name(args.model)
    given = {k: getattr(args, k) for k in ("weighting", "spins", "distribution", "rate") if getattr(args, k)}
    res = evaluate(args.epsilon, args.concentration, model=model, Co=args.Co,
                   mu=args.mu, B=args.B, K=args.K, closure=args.closure, g0=_contact_value(args.g0),
                   dissipation_factor=args.dissipation_factor,
                   spin_velocity_correlation=args.spin_velocity_correlation,
                   spin_pair_correlation=args.spin_pair_correlation, **given).as_dict()
    # the closure choices used (checked by evaluate)
    choices = ({"closure": args.closure, "g0": _contact_value(args.g0), "dissipation_factor": args.dissipation_factor,
                "spin_velocity_correlation": args.spin_velocity_correlation,
                "spin_pair_correlation": args.spin_pair_correlation}
               if model == "kinetic" else _preset(model, given)[1])
    values = {k: float(v) for k, v in res.items()}
    contact = {"mu": args.mu, "B": args.B, "K": args.K}
    if args.json:
        print(files.json_text({"model": model, "epsilon": args.epsilon, "concentration": args.concentration,
                               "Co": args.Co, **{k: files.json_input(v) for k, v in contact.items()},
                               **choices, **values}, indent=2))
    else:
        print(f"model {model}, epsilon {args.epsilon}, concentration {args.concentration}, Co {args.Co}, "
              f"mu {args.mu:g}, B {args.B:g}, K {args.K:g}, " + ", ".join(f"{k} {v}" for k, v in choices.items()))
        for k, v in values.items():
            print(f"  {k:<14} {v:.10g}")
    return 0


def cmd_coefficients(args) -> int:
    from .coefficients import markdown, table

    rows = table(args.model)
    if args.json:
        print(json.dumps(rows, indent=2))
    elif args.markdown:
        sys.stdout.write(markdown(rows))
    else:
        print(f"{'key':<26} {'printed':>8} {'derived':>11} {'off':>6}  status")
        for r in rows:
            print(f"{r['key']:<26} {r['printed']:>8} {r['derived']:>11.6g} {r['units_off']:>6.2f}  {r['status']}")
        n = sum(r["status"] == "reproduced" for r in rows)
        print(f"{n} of {len(rows)} printed coefficients reproduced by model '{args.model}'")
    return 0


def cmd_errata(args) -> int:
    from . import errata

    if args.out:
        errata.write(Path(args.out))
        print(f"wrote {args.out}")
    else:
        sys.stdout.write(errata.markdown())
    return 0


def cmd_report(args) -> int:
    from . import report

    settings = report.QUICK if args.quick else report.Settings()
    for path in report.run(Path(args.out), settings, progress=_progress):
        print(f"wrote {path}")
    return 0


def cmd_run(args) -> int:
    from dataclasses import replace

    from .scene import load_scene, run

    scene = load_scene(args.scene)
    if args.out:
        scene = replace(scene, out_dir=Path(args.out))
    run(scene, progress_bar=not args.no_progress)
    return 0


def cmd_simulate(args) -> int:
    from . import dem

    if args.B != 0:
        raise ValueError("B must be 0: the simulated contact law is the report's (slip destroyed, measured "
                         "B ~ 0.002); other slip ratios are not built yet")
    settings = dem.Settings(args.epsilon, args.concentration, mu=args.mu, disks=args.disks, strain=args.strain)
    if args.seeds < 1:
        raise ValueError(f"seeds must be a positive integer; got {args.seeds}")
    if args.ranks < 1:
        raise ValueError(f"ranks must be a positive integer; got {args.ranks}")
    res = dem.simulate(settings, seeds=args.seeds, progress_bar=not args.no_progress, ranks=args.ranks)
    row = {k: res[k] for k in dem.COLUMNS}
    # infinite friction as the user wrote it and `evaluate` prints it (inf; "inf" in JSON), not the 1e6
    # that stands for it in the simulation and in dem.csv
    row["mu"] = math.inf if row["mu"] >= dem.INFINITE_MU else row["mu"]
    row["ranks"] = res.get("ranks", args.ranks)
    if args.json:
        print(files.json_text({**row, "mu": row["mu"] if math.isfinite(row["mu"]) or row["mu"] != row["mu"]
                               else "inf"}, indent=2))
    else:
        for k, v in row.items():
            print(f"  {k:<15} {v:.6g}" if isinstance(v, float) else f"  {k:<15} {v}")
        print(f"  (mean spin / shear rate {res['Omega_over_gamma']:.4g}; collision rate, theory v'/s: "
              f"{res['collision_rate_theory']:.4g}; speed moment ratio {res['speed_moment_ratio']:.3g}; "
              f"{res['wall_time_s']:.0f} s of LAMMPS)")
    return 0


def cmd_validate(args) -> int:
    from . import validation

    out = Path(args.out)
    if args.figures:
        written = validation.redraw(out)
    elif args.install_data:
        written = [validation.install_data(out)]
    elif args.pure_shear:
        from . import pure_shear

        if args.workers != 1 or args.scheduler:
            raise ValueError("--pure-shear runs in this process (about 15 min); --workers and --scheduler are "
                             "for the simple-shear dataset")
        written = pure_shear.run(out, progress=_progress)
    else:
        if args.workers < 1:
            raise ValueError(f"workers must be a positive integer; got {args.workers}")
        written = validation.run(out, progress=_progress, quick=args.quick, workers=args.workers,
                                 scheduler=args.scheduler)
    for path in written:
        print(f"wrote {path}")
    return 0


#: how the JSON output writes what JSON has no number for (evaluate --json, run's results.json)
JSON_RULES = 'strict JSON: an output that is NaN or infinite is null; an infinite input, mu = inf, is the string "inf"'


def build_parser() -> argparse.ArgumentParser:
    from .models import all_models, models_with

    models = ", ".join(models_with("coefficients"))
    p = _Parser(prog="roughdisks", description="Derive, audit and evaluate the Shen & Hopkins constitutive "
                                                "relations of rapid granular flow of rough disks.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"roughdisks {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    ru = sub.add_parser("run", help="run a scene (TOML); without one, the built-in report comparison",
                        description="Run a scene: results.csv, results.json and stresses.png in one folder, "
                                    "written all at once. Where: --out, else the scene's output.dir, relative to "
                                    "the current folder, else ./roughdisks-<scene file name without .toml>/ in the "
                                    "current folder (the built-in scene: ./roughdisks-scene/); never beside the "
                                    f"scene file unless you run it there. results.json: {JSON_RULES}.")
    ru.add_argument("scene", nargs="?", help="scene file (default: the built-in scene)")
    ru.add_argument("--out", help="output folder (default: the scene's output.dir, else ./roughdisks-<scene file name>/)")
    ru.add_argument("--no-progress", action="store_true", help="no progress bar")
    ru.add_argument("--no-cache", action="store_true", help="ignore the on-disk derivation cache")
    ru.set_defaults(func=cmd_run)

    d = sub.add_parser("derive", help="rerun the SymPy derivation and regenerate generated/")
    d.add_argument("--out", help="write into this folder instead of generated/")
    d.add_argument("--check", action="store_true", help="exit 1 and print a diff if the folder is stale")
    d.add_argument("--no-cache", action="store_true", help="ignore the on-disk derivation cache")
    d.add_argument("--lang", choices=("python", "c", "fortran"), default="python",
                   help="python (generated/), c (C99 .h/.c: generated/c) or fortran (Fortran 2008: generated/fortran)")
    d.set_defaults(func=cmd_derive)

    e = sub.add_parser("evaluate", help="evaluate a model at one (epsilon, concentration)")
    e.add_argument("--model", default="paper", help=f"one of {', '.join(all_models())} (default paper)")
    e.add_argument("--epsilon", type=_finite, default=0.8, help="restitution, in [0, 1] (default 0.8)")
    e.add_argument("--concentration", type=_finite, default=0.5, help="area concentration, in (0, Co) (default 0.5)")
    e.add_argument("--Co", type=_finite, default=0.906, help="densest concentration (default 0.906)")
    e.add_argument("--mu", type=_nonnegative_or_inf, default=math.inf,
                   help="friction coefficient, 0 or in [1e-6, inf] (default inf; other values need --model exact, exact_flux_maxwellian or kinetic)")
    e.add_argument("--B", type=_finite, default=0.0,
                   help="slip after / before a sticking contact, in [-1, 0.999] or 1 (default 0)")
    e.add_argument("--K", type=_finite, default=0.5,
                   help="(radius of gyration / radius)^2, in [1e-100, 1] (default 0.5)")
    # the closure choices: None is the model's own (the report's, or what exact_flux_maxwellian fixes)
    e.add_argument("--weighting", help="uniform (default) or flux")
    e.add_argument("--spins", help="mean (default) or fluctuating")
    e.add_argument("--distribution", help="constant (default) or maxwellian")
    e.add_argument("--rate", help="free_path (default) or enskog (with --weighting flux)")
    e.add_argument("--closure", default="gaussian", help="the kinetic model's closure: gaussian (default)")
    e.add_argument("--g0", default="henderson",
                   help="the kinetic model's pair distribution at contact: henderson (default), shy, or the "
                        "contact value itself (a number in [1, 1e6], e.g. measured)")
    e.add_argument("--dissipation-factor", type=_finite, default=1.0,
                   help="the kinetic model's collisional energy loss over Enskog's uncorrelated rate, a measured "
                        "correlation, in (0, 10] (default 1: Enskog)")
    e.add_argument("--spin-velocity-correlation", type=_finite, default=0.0,
                   help="the kinetic model's correlation of a colliding pair's spins with its tangential velocity, "
                        "a measured input, in (-1, 1) (default 0: independent)")
    e.add_argument("--spin-pair-correlation", type=_finite, default=0.0,
                   help="the kinetic model's correlation of the two partners' spins at contact, a measured input, "
                        "in (-1, 1] (default 0: independent)")
    e.add_argument("--json", action="store_true", help=f"print the inputs and outputs as one JSON object ({JSON_RULES})")
    e.set_defaults(func=cmd_evaluate)

    c = sub.add_parser("coefficients", help="derived coefficients beside the report's printed ones")
    c.add_argument("--model", default="paper", help=f"one of {models} (default paper)")
    fmt = c.add_mutually_exclusive_group()
    fmt.add_argument("--json", action="store_true", help="print the table as a JSON list")
    fmt.add_argument("--markdown", action="store_true")
    c.set_defaults(func=cmd_coefficients)

    er = sub.add_parser("errata", help="errata of the report: printed vs paper vs exact, with verdicts")
    er.add_argument("--out", help="write the Markdown document here (e.g. docs/errata.md)")
    er.set_defaults(func=cmd_errata)

    si = sub.add_parser("simulate", help="LAMMPS simulation of one sheared state point (needs the dem extra)")
    si.add_argument("--epsilon", type=_finite, default=0.8, help="restitution, in (0, 1) (default 0.8)")
    si.add_argument("--concentration", type=_finite, default=0.5, help="area concentration, in [0.01, 0.85)")
    si.add_argument("--mu", type=float, default=math.inf, help="friction coefficient, > 0 (default inf)")
    si.add_argument("--B", type=_finite, default=0.0, help="slip ratio of a sticking contact (only 0)")
    si.add_argument("--disks", type=int, default=480, help="number of disks (default 480)")
    si.add_argument("--strain", type=_finite, default=60.0, help="total shear strain (default 60)")
    si.add_argument("--seeds", type=int, default=2, help="independent runs (default 2)")
    si.add_argument("--ranks", type=int, default=1,
                    help="MPI ranks of each LAMMPS run (mpirun -np; LAMMPS' domain decomposition; default 1)")
    si.add_argument("--json", action="store_true", help="print the result as one JSON object")
    si.add_argument("--no-progress", action="store_true", help="no progress bar")
    si.set_defaults(func=cmd_simulate)

    va = sub.add_parser("validate", help="regenerate the simulation dataset and figures into --out "
                                         "(the committed one: docs/validation)")
    va.add_argument("--out", required=True, help="output folder, the only place written (the committed "
                                                  "dataset: docs/validation)")
    mode = va.add_mutually_exclusive_group()
    mode.add_argument("--figures", action="store_true", help="only redraw the figures from the folder's dem.csv")
    mode.add_argument("--quick", action="store_true", help="two short points (smoke test); refuses a folder "
                                                            "holding a full dataset")
    mode.add_argument("--install-data", action="store_true",
                      help="only copy the folder's dem.csv into the installed package (roughdisks/data/dem.csv)")
    mode.add_argument("--pure-shear", action="store_true",
                      help="the planar pure-shear runs against the rheology: pure_shear.csv and pure_shear.json "
                           "(the committed ones: docs/validation)")
    va.add_argument("--workers", type=int, default=1,
                    help="state points run at once on a Dask LocalCluster of this many processes (default 1: "
                         "in this process)")
    va.add_argument("--scheduler", help="run the state points on the Dask cluster at this address (tcp://host:port)")
    va.set_defaults(func=cmd_validate)

    rp = sub.add_parser("report", help="speed against error of every model (Markdown table and PNG plot)")
    rp.add_argument("--out", default="report", help="output folder (default: report/)")
    rp.add_argument("--quick", action="store_true", help="small sizes, no derivation timing (smoke test)")
    rp.add_argument("--no-cache", action="store_true", help="ignore the on-disk derivation cache")
    rp.set_defaults(func=cmd_report)
    return p


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    return f"roughdisks: warning: {message}\n"


def _first_line(exc: BaseException) -> str:
    lines = [ln for ln in str(exc).splitlines() if ln.strip()]
    return lines[0] if lines else type(exc).__name__


def _progress(message: str) -> None:
    """A long command's progress line on stderr; a Ctrl-C swallowed since the last one
    (:mod:`roughdisks.files`) stops the command here."""
    files.check_interrupt()
    print(message, file=sys.stderr)


def _interrupted():
    """Ctrl-C: one line, then exit 2 at once.  What the interrupt unwound has been
    cleaned up (staging folders removed); the interpreter's teardown is skipped, since
    an interrupt inside numba's compiler can leave LLVM in a state whose teardown
    crashes (seen: exit -11 after the message, in 1 of 30 interrupted `report --quick`
    runs under load)."""
    try:
        print("roughdisks: error: interrupted", file=sys.stderr)
        sys.stdout.flush()
        sys.stderr.flush()
    finally:
        os._exit(2)


def main(argv: list[str] | None = None) -> int:
    warnings.formatwarning = _one_line_warning
    if sys.stdout is None:  # started with its standard output closed (>&-)
        _fail("standard output is closed")
    with files.interrupts_remembered():
        try:
            args = build_parser().parse_args(argv)
            if getattr(args, "no_cache", False):
                os.environ["ROUGHDISKS_CACHE_DIR"] = "off"
            status = args.func(args)
            files.check_interrupt()
            sys.stdout.flush()  # a closed pipe shows here, not at interpreter exit
            return status
        except KeyboardInterrupt:
            _interrupted()
        except Exception as exc:
            if files.interrupted():  # a failure the interrupt caused: numba's compiler cut short
                _interrupted()
            _fault(exc)


def _fault(exc: Exception):
    """One line and exit 2 for bad input (ValueError), a file-system fault (OSError: the
    path and the reason) and a failed simulation (RuntimeError: LAMMPS missing or
    failed); anything else is a bug, and raised with its traceback."""
    if isinstance(exc, ValueError):
        _fail(_first_line(exc))
    if isinstance(exc, OSError):
        if isinstance(exc, BrokenPipeError):
            _quiet_broken_pipe()
        if exc.strerror:
            _fail(f"{exc.filename}: {exc.strerror}" if exc.filename else exc.strerror)
        _fail(_first_line(exc))
    if isinstance(exc, RuntimeError):
        _fail(_first_line(exc))
    raise exc


def _quiet_broken_pipe():
    """The reader of stdout went away (``| head``): exit 2 without a message or a traceback."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except OSError:
        pass
    raise SystemExit(2)


if __name__ == "__main__":
    raise SystemExit(main())
