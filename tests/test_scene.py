"""Scenes: derive only what the outputs need, cache, rung choice, validation, dask."""

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from roughdisks import evaluate
from roughdisks.scene import Scene, SceneError, choose_model, derive_for, load_scene, parse_scene, run

BASE = {"scene": {"outputs": ["T21_star"], "model": "paper"}, "material": {"epsilon": 0.8},
        "flow": {"concentration": {"start": 0.2, "stop": 0.6, "count": 5}}}


def scene(**changes):
    data = json.loads(json.dumps(BASE))
    for dotted, value in changes.items():
        table, key = dotted.split(".")
        if value is None:
            data[table].pop(key, None)
        else:
            data.setdefault(table, {})[key] = value
    return parse_scene(data, "test.toml")


@pytest.mark.parametrize("outputs,steps", [
    (["T21_star"], {"collision", "mean_spin", "state", "dM1", "dE"}),
    (["v_prime", "R"], {"collision", "mean_spin", "state", "dM1", "dE"}),
    (["T22_star"], {"collision", "mean_spin", "state", "dM1", "dE", "dM2"}),
    (["w_prime"], {"collision", "mean_spin", "state", "state_spin", "dM1", "dE", "w2"}),
    (["Tr_over_Tt", "T22_star"], {"collision", "mean_spin", "state", "state_spin", "dM1", "dE", "dM2", "w2"}),
])
def test_only_the_steps_the_outputs_need_are_derived(cold_cache, outputs, steps):
    derived = derive_for("paper", outputs)
    assert set(derived.executed) == steps
    assert len(derived.executed) == len(steps)  # each step once
    assert {n for n in derived.module.OUTPUTS} >= set(outputs)
    assert "T22_star" in derived.module.OUTPUTS or "T22_star" not in outputs


def test_rerun_derives_nothing_and_a_changed_configuration_only_what_it_touches(cold_cache):
    first = derive_for("paper", ["T22_star"])
    again = derive_for("paper", ["T22_star"])
    assert again.executed == [] and set(again.cached) == set(first.executed)
    other = derive_for("maclaurin5", ["T22_star"])  # only the Maclaurin terms differ
    assert set(other.executed) == {"dM1", "dM2", "dE"}  # collision, spin and state are reused


def test_scene_values_match_the_public_api(tmp_path, cold_cache):
    sc = replace(scene(**{"scene.outputs": ["T21_star", "T22_star", "w_prime"]}), out_dir=tmp_path / "out")
    res = run(sc, progress_bar=False, echo=lambda *a: None)
    values = res["results"][0][1]["values"]
    ref = evaluate(0.8, sc.concentration, model="paper")
    np.testing.assert_array_equal(values["T21_star"][0], ref.T21_star)
    np.testing.assert_array_equal(values["w_prime"][0], np.full(5, ref.w_prime[0]))
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [".roughdisks-output", "results.csv", "results.json", "stresses.png"]
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert doc["models"]["paper"]["values"]["T21_star"][0] == list(ref.T21_star)
    rows = (tmp_path / "out" / "results.csv").read_text().splitlines()
    assert rows[0] == "model,epsilon,concentration,T21_star,T22_star,w_prime,T21_star_err,T22_star_err"
    assert len(rows) == 1 + 5 + 5  # the model's rows, then the LAMMPS points the figure draws (eps 0.8, C 0.2-0.6)
    assert rows[1].startswith("paper,0.8,0.2,") and rows[2].startswith("paper,0.8,0.3,") and rows[-1].startswith("LAMMPS,")


def test_dimensional_outputs_are_scaled_stresses(tmp_path):
    sc = parse_scene({"scene": {"outputs": ["T21", "T22"], "model": "exact"}, "material": {"epsilon": 0.5},
                      "geometry": {"D": 5.0, "d": 0.5, "rho_s": 917.0},
                      "flow": {"concentration": [0.3, 0.8], "shear_rate": 1e-3}}, "t")
    res = run(replace(sc, out_dir=tmp_path), progress_bar=False, echo=lambda *a: None)
    import roughdisks

    ref = roughdisks.stresses(5.0, 0.5, 917.0, 1e-3, 0.5, np.array([0.3, 0.8]), model="exact")
    np.testing.assert_allclose(res["results"][0][1]["values"]["T21"][0], ref.T21, rtol=1e-15)  # measured 0


def test_accuracy_picks_the_cheapest_rung_that_meets_it():
    from roughdisks.models import load_model

    loose = scene(**{"scene.model": None, "scene.accuracy": 0.1, "scene.outputs": ["T22_star"]})
    name = choose_model(loose)[0][0]  # every rung meets 10 %: the cheapest wins, not exact's Clenshaw
    assert name != "exact"
    assert load_model(name).OPERATION_COUNT["T22_star"] < load_model("exact").OPERATION_COUNT["T22_star"]
    tight = scene(**{"scene.model": None, "scene.accuracy": 1e-12, "scene.outputs": ["T22_star"]})
    assert choose_model(tight)[0][0] == "exact"
    mid = scene(**{"scene.model": None, "scene.accuracy": 1e-5, "scene.outputs": ["v_prime"]})
    name, why = choose_model(mid)[0]
    assert name in {"series_r2", "series_r4", "series_r4_linear_asin", "series_r6", "series_r8", "maclaurin8"}
    assert "within 1e-05" in why


def test_unreachable_accuracy_is_a_clear_error_and_writes_nothing(tmp_path):
    with pytest.raises(SceneError, match=r"scene.accuracy: expected a number in \[1e-13, 1\]"):
        scene(**{"scene.model": None, "scene.accuracy": 1e-17})
    # past the parser (a Scene built directly), the rung choice refuses it too, before writing
    sc = replace(scene(**{"scene.model": None, "scene.accuracy": 1e-3, "scene.outputs": ["T22_star"]}),
                 accuracy=1e-17, out_dir=tmp_path / "never")
    with pytest.raises(SceneError, match=r"scene.accuracy: no model reaches 1e-17 .* the most accurate, exact"):
        run(sc, progress_bar=False, echo=lambda *a: None)
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("change,match", [
    ({"scene.outputs": None}, r"scene.outputs: expected a non-empty list"),
    ({"scene.outputs": ["T33"]}, r"scene.outputs: expected output names .*; got 'T33'"),
    ({"scene.accuracy": 1e-3}, r"scene: expected exactly one of the keys accuracy, model, models"),
    ({"scene.model": "nope"}, r"scene.model: expected model names from paper"),
    ({"material.epsilon": 1.5}, r"material.epsilon: expected a number in \[0, 1\]; got 1.5"),
    ({"material.epsilon": "high"}, r"material.epsilon: expected a number, a list of numbers, or a table"),
    ({"material.epsilon": [0.5, -1]}, r"material.epsilon\[1\]: expected a number in \[0, 1\]"),
    ({"material.epsilon": None}, r"material.epsilon: expected restitution values in \[0, 1\]; got 'missing'"),
    ({"flow.concentration": {"start": 0.1, "stop": 0.5}}, r"flow.concentration: expected a table with exactly"),
    ({"flow.concentration": {"start": 0.1, "stop": 0.5, "count": 0}}, r"flow.concentration.count: expected an integer in \[1, 1e\+07\]"),
    ({"flow.concentration": 0.95}, r"flow.concentration: expected a number in \(0, 0.906\)"),
    ({"flow.Co": 2.0}, r"flow.Co: expected a number in \(0, 0.9068996821171089\]"),
    ({"scene.outputs": ["T21"]}, r"geometry.D: expected a positive number \(the outputs T21, T22 need it\)"),
    ({"geometry.D": -5.0}, r"geometry.D: expected a number in \(0, inf\)"),
    ({"output.formats": ["pdf"]}, r"output.formats: expected a non-empty list from csv, json, png"),
    ({"output.chunks": 0}, r"output.chunks: expected a positive integer"),
    ({"flow.speed": 1.0}, r"flow.speed: expected one of the keys Co, concentration, shear_rate"),
])
def test_validation_names_the_key_and_what_was_expected(change, match):
    with pytest.raises(SceneError, match=match):
        scene(**change)


def test_unknown_table_and_bad_toml(tmp_path):
    with pytest.raises(SceneError, match=r"test.toml: extra: expected one of the tables"):
        parse_scene({**BASE, "extra": {}}, "test.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[scene\noutputs = 1\n")
    with pytest.raises(SceneError, match=r"bad.toml: not valid TOML"):
        load_scene(bad)
    with pytest.raises(SceneError, match=r"cannot read the scene file"):
        load_scene(tmp_path / "missing.toml")


def test_dask_chunked_scene_equals_numpy_element_by_element(tmp_path):
    import dask.array  # noqa: F401  (a test dependency: the chunked path must be exercised)
    data = {"scene": {"outputs": ["T21_star", "T22_star", "v_prime"], "model": "exact"},
            "material": {"epsilon": {"start": 0.0, "stop": 1.0, "count": 37}},
            "flow": {"concentration": {"start": 0.05, "stop": 0.9, "count": 53}}}
    plain = replace(parse_scene(data, "t"), out_dir=tmp_path / "np")
    chunked = replace(plain, chunks=100, out_dir=tmp_path / "dask")
    a = run(plain, progress_bar=False, echo=lambda *x: None)["results"][0][1]["values"]
    b = run(chunked, progress_bar=False, echo=lambda *x: None)["results"][0][1]["values"]
    for name in a:
        np.testing.assert_array_equal(a[name], b[name])
    assert (tmp_path / "np" / "results.csv").read_text() == (tmp_path / "dask" / "results.csv").read_text()


def test_default_scene_runs_from_an_empty_folder(tmp_path):
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "run", "--no-progress"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    out = tmp_path / "roughdisks-scene"
    assert sorted(p.name for p in out.iterdir()) == [".roughdisks-output", "results.csv", "results.json", "stresses.png"]
    assert "paper" in done.stdout and "exact" in done.stdout
    assert [p.name for p in tmp_path.iterdir()] == ["roughdisks-scene"]  # no temporary left


def test_cli_scene_error_is_one_line(tmp_path):
    bad = tmp_path / "s.toml"
    bad.write_text('[scene]\noutputs = ["T21_star"]\nmodel = "paper"\n[material]\nepsilon = 3\n'
                   '[flow]\nconcentration = 0.5\n')
    done = subprocess.run([sys.executable, "-m", "roughdisks.cli", "run", str(bad)], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().count("\n") == 0 and "material.epsilon" in done.stderr


def test_example_scenes_parse(repo):
    for path in sorted((repo / "scenes").glob("*.toml")):
        sc = load_scene(path)
        # output goes to the current folder, never beside the scene file
        assert isinstance(sc, Scene) and sc.out_dir == Path(f"roughdisks-{path.stem}")


def test_dask_grid_too_large_for_memory_is_written_band_by_band(tmp_path, monkeypatch):
    import roughdisks.scene as scene_module

    data = {"scene": {"outputs": ["T22_star"], "model": "paper"},
            "material": {"epsilon": {"start": 0.0, "stop": 1.0, "count": 29}},
            "flow": {"concentration": {"start": 0.05, "stop": 0.9, "count": 31}}}
    plain = replace(parse_scene(data, "t"), out_dir=tmp_path / "np")
    run(plain, progress_bar=False, echo=lambda *x: None)
    monkeypatch.setattr(scene_module, "IN_MEMORY_POINTS", 0)
    banded = run(replace(plain, chunks=64, out_dir=tmp_path / "dask"), progress_bar=False, echo=lambda *x: None)
    assert banded["results"][0][1]["values"] is None
    assert (tmp_path / "np" / "results.csv").read_text() == (tmp_path / "dask" / "results.csv").read_text()
    assert sorted(p.name for p in (tmp_path / "dask").iterdir()) == [".roughdisks-output", "results.csv", "results.json"]


def test_results_json_is_strict(tmp_path):
    """w' at mu = 0 (no torque) is NaN: results.json holds null, not a bare NaN."""
    sc = parse_scene({"scene": {"name": "nan", "outputs": ["w_prime", "T21_star"], "model": "exact"},
                      "material": {"epsilon": [0.8], "mu": [0.0]}, "flow": {"concentration": [0.5]},
                      "output": {"formats": ["json"]}}, base=tmp_path)
    run(sc, progress_bar=False, echo=lambda *a: None)
    text = (sc.out_dir / "results.json").read_text()
    assert "NaN" not in text
    (values,) = [m["values"] for m in json.loads(text)["models"].values()]
    assert values["w_prime"] == [[None]] and values["T21_star"][0][0] > 0


def test_exact_flux_maxwellian_refuses_a_contradicting_choice_and_takes_the_rate():
    """exact_flux_maxwellian fixes spins='fluctuating': spins = "mean" (the report's value) was
    silently dropped; the rate it leaves free (rate = "enskog": a KeyError before)."""
    data = {"scene": {"outputs": ["T21_star"], "model": "exact_flux_maxwellian", "spins": "mean"},
            "material": {"epsilon": 0.8}, "flow": {"concentration": [0.5]}}
    with pytest.raises(SceneError, match=r"scene.spins: expected 'fluctuating' with model 'exact_flux_maxwellian', which "
                                         r"fixes it; got 'mean'"):
        parse_scene(data, "test.toml")
    data["scene"] = {"outputs": ["T21_star"], "model": "exact_flux_maxwellian", "rate": "enskog"}
    assert parse_scene(data, "test.toml").choices == {"rate": "enskog"}


def test_the_memory_estimate_counts_results_json():
    """results.json holds every value as a Python float and an encoded piece (measured
    160 B a value): 1200 x 1200 points with six outputs peaked at 1.52 GB, 3.5x what the
    arrays alone were estimated at (0.43 GiB, accepted).  With CSV only they fit."""
    six = ["v_prime", "w_prime", "T21_star", "T22_star", "Tr_over_Tt", "R"]
    data = {"scene": {"outputs": six, "model": "exact"},
            "material": {"epsilon": {"start": 0, "stop": 1, "count": 1200}},
            "flow": {"concentration": {"start": 0.1, "stop": 0.8, "count": 1200}}, "output": {"formats": ["json"]}}
    with pytest.raises(SceneError, match=r"1440000 points need about 2.0 GiB in memory"):
        parse_scene(data, "test.toml")
    data["output"]["formats"] = ["csv", "png"]
    assert parse_scene(data, "test.toml").epsilon.size == 1200


# --------------------------------------------------------------------------- the figure and its data

@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """The built-in scene run once for the tests below (about 4 s)."""
    sc = replace(load_scene(None), out_dir=tmp_path_factory.mktemp("default") / "out")
    return sc, run(sc, progress_bar=False, echo=lambda *a: None)


def _dataset_at(eps):
    """The committed LAMMPS rows at mu = inf (the dataset's 1e6), read independently of the code."""
    import csv as csv_module
    from importlib import resources

    text = resources.files("roughdisks").joinpath("data/dem.csv").read_text()
    return [r for r in csv_module.DictReader(text.splitlines()) if float(r["mu"]) >= 1e6 and float(r["epsilon"]) == eps]


def test_the_simulation_points_drawn_are_in_the_csv_and_json(default_run):
    """The PNG drew the LAMMPS points; results.csv and results.json did not hold them."""
    import csv as csv_module

    sc, _ = default_run
    expected = {(float(r["concentration"]), float(r["T21_star"]), float(r["T22_star_err"])) for r in _dataset_at(0.8)}
    with open(sc.out_dir / "results.csv", encoding="utf-8") as fh:
        rows = [r for r in csv_module.DictReader(fh) if r["model"] == "LAMMPS"]
    assert {(float(r["concentration"]), float(r["T21_star"]), float(r["T22_star_err"])) for r in rows} == expected
    assert len(expected) >= 8  # (the dataset's rows at eps = 0.8 were read)
    doc = json.loads((sc.out_dir / "results.json").read_text())
    points = doc["simulation"]["points"]
    assert {(p["concentration"], p["T21_star"], p["T22_star_err"]) for p in points} == expected
    # rapid flow up to C = 0.7; the lattice at C = 0.8 never melts
    assert [p["rapid_flow"] for p in sorted(points, key=lambda p: p["concentration"])] == [
        p["concentration"] < 0.75 for p in sorted(points, key=lambda p: p["concentration"])]


def test_grid_values_print_as_the_user_wrote_them(tmp_path):
    """A range's values are the decimals it names: 0.29, not linspace's 0.29000000000000004,
    in results.csv, results.json and the terminal table."""
    data = {"scene": {"outputs": ["T21_star"], "model": "paper"}, "material": {"epsilon": 0.8},
            "flow": {"concentration": {"start": 0.12, "stop": 0.8, "count": 5}}, "output": {"formats": ["csv", "json"]}}
    sc = parse_scene(data, "t", base=tmp_path)
    assert list(np.linspace(0.12, 0.8, 5)) != [0.12, 0.29, 0.46, 0.63, 0.8]  # what linspace gives
    printed = []
    run(sc, progress_bar=False, echo=printed.append)
    assert json.loads((sc.out_dir / "results.json").read_text())["concentration"] == [0.12, 0.29, 0.46, 0.63, 0.8]
    column = [line.split(",")[2] for line in (sc.out_dir / "results.csv").read_text().splitlines()[1:6]]
    assert column == ["0.12", "0.29", "0.46", "0.63", "0.8"]
    assert "0000000" not in "\n".join(printed)
    # every value is within 4 ulps of linspace's (only the rounding differs)
    grid = np.linspace(0.05, 0.9, 1001)
    assert np.all(np.abs(sc.concentration - np.linspace(0.12, 0.8, 5)) <= 4 * np.spacing(0.8))
    from roughdisks.scene import decimal_grid

    assert np.all(np.abs(decimal_grid(0.05, 0.9, 1001) - grid) <= 4 * np.spacing(grid))


def _drawn(fig):
    """The figure drawn (Agg), and every plotted data point in display coordinates."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig).draw()
    points = []
    for ax in fig.axes:
        for line in ax.get_lines():
            xy = np.column_stack(line.get_data()).astype(float)
            xy = xy[np.all(np.isfinite(xy), axis=1)]
            if xy.size:
                points.append(line.get_transform().transform(xy))
        for coll in ax.collections:  # error bars
            for path in coll.get_paths():
                points.append(coll.get_transform().transform(path.vertices))
    return np.concatenate(points)


def _legends_hide_nothing(fig) -> list:
    """The figure's legends, each checked to cover no plotted point and no panel."""
    points = _drawn(fig)
    renderer = fig.canvas.get_renderer()
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    for legend in legends:
        box = legend.get_window_extent(renderer)
        inside = (points[:, 0] >= box.x0) & (points[:, 0] <= box.x1) & (points[:, 1] >= box.y0) & (points[:, 1] <= box.y1)
        assert not inside.any(), points[inside]
        for ax in fig.axes:  # and outside every panel
            assert not box.overlaps(ax.get_window_extent(renderer))
    return legends


def test_main_figure_legends_hide_no_points_and_labels_are_readable(default_run):
    """The old figure: the legends covered 3 of 16 ratio points and the C = 0.8 points; a %
    axis shared a panel with a log ratio axis labelled at 10 and 100 only; the unmelted
    C = 0.8 points (69-81 x) set both log scales; labels were code names (T21_star) and
    every legend entry repeated eps = 0.8."""
    from roughdisks import figure

    sc, done = default_run
    results = done["results"]
    sim = figure.simulation_points(sc, results)
    fig = figure.build(sc, results, sim)
    legends = _legends_hide_nothing(fig)
    renderer = fig.canvas.get_renderer()
    assert len(legends) == 3
    for legend in legends:
        texts = [t.get_text() for t in legend.get_texts()]
        assert not any("_star" in t or "ε" in t for t in texts), texts
    assert legends[0].get_title().get_text() == "ε = 0.8"
    # no twin axes: one y scale per panel; y labels never reach into another panel
    value, difference, ratio = fig.axes
    assert [ax.get_yscale() for ax in fig.axes] == ["log", "linear", "log"]
    labels = [ax.yaxis.label.get_window_extent(renderer) for ax in fig.axes]
    for i, ax in enumerate(fig.axes):
        own = ax.get_window_extent(renderer)
        assert own.y0 - 1 <= labels[i].y0 and labels[i].y1 <= own.y1 + 1
    assert "T21*" in value.get_ylabel() and "_star" not in value.get_ylabel()
    # the ratio axis reads 1x, 1.5x, 2x, 3x, 5x ...: at least four labelled ticks in its range
    lo, hi = ratio.get_ylim()
    ticks = [t for t in ratio.get_yticks() if lo <= t <= hi]
    shown = [t.get_text() for t in ratio.get_yticklabels() if lo <= float(t.get_position()[1]) <= hi]
    assert {1, 1.5, 2, 3, 5} <= set(ticks) and len(shown) >= 4 and all(t.endswith("×") for t in shown), shown
    # the C = 0.8 points (not rapid flow) are off both scales, their values written beside the edge
    ratios = {round(p["ratio"][o], 1) for p in sim if not p["rapid_flow"] for o in ("T21_star", "T22_star")}
    rows = {float(r["concentration"]): r for r in _dataset_at(0.8)}
    assert hi < min(ratios) and value.get_ylim()[1] < float(rows[0.8]["T21_star"])
    assert value.get_ylim()[1] > float(rows[0.7]["T22_star"])  # the rapid-flow points stay on the scale
    notes = " ".join(t.get_text() for ax in fig.axes for t in ax.texts)
    exact = evaluate(0.8, 0.8, model="exact")  # the ratio panel's reference, from the API
    for o in ("T21_star", "T22_star"):
        sim_value, label = float(rows[0.8][o]), o.replace("_star", "*")
        assert f"{label} {sim_value:.3g}" in notes and f"{label} {sim_value / getattr(exact, o):.3g}×" in notes


def test_mu_list_scene_has_mu_columns_an_aligned_table_and_every_output_drawn(tmp_path):
    """mu was inside the model string (exact(mu=0.1,B=0,K=0.5)); the terminal table's columns
    slid; w_prime and Tr_over_Tt were not drawn; the difference panel's label overlapped the
    panel above."""
    from roughdisks import figure

    data = {"scene": {"name": "friction list", "outputs": ["T21_star", "w_prime", "Tr_over_Tt"], "model": "exact"},
            "material": {"epsilon": 0.8, "mu": [0.1, float("inf")]}, "flow": {"concentration": [0.3, 0.5]}}
    sc = parse_scene(data, "t", base=tmp_path)
    printed = []
    done = run(sc, progress_bar=False, echo=printed.append)
    lines = (sc.out_dir / "results.csv").read_text().splitlines()
    assert lines[0] == "model,mu,B,K,epsilon,concentration,T21_star,w_prime,Tr_over_Tt,T21_star_err"
    assert lines[1].startswith("exact,0.1,0.0,0.5,0.8,0.3,") and lines[3].startswith("exact,inf,0.0,0.5,0.8,0.3,")
    # LAMMPS at eps = 0.8, C in [0.3, 0.5]: mu = 0.1 at 0.3 and 0.5, mu = inf (1e6) at 0.3, 0.4, 0.5
    lammps = sorted(line.split(",")[1] for line in lines if line.startswith("LAMMPS"))
    assert lammps == ["0.1", "0.1", "inf", "inf", "inf"]
    doc = json.loads((sc.out_dir / "results.json").read_text())
    assert [m["contact"]["mu"] for m in doc["models"].values()] == [0.1, "inf"]  # JSON: infinity is "inf"
    table = [line for line in "\n".join(printed).splitlines() if line.startswith(("model ", "exact ")) and ": " not in line]
    assert len(table) == 3
    for column in ("epsilon", "w_prime @ C=0.5"):  # right-aligned columns end at the header's end
        end = table[0].index(column) + len(column)
        assert all(len(row) >= end and row[end:end + 1] in ("", " ") and row[end - 1] != " " for row in table)
    fig = figure.build(sc, done["results"], figure.simulation_points(sc, done["results"]))
    assert len(_legends_hide_nothing(fig)) == 5  # T21*, w', Tr/Tt, difference, ratio (LAMMPS over mu = inf)
    renderer = fig.canvas.get_renderer()
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert any(lb.startswith("w′") for lb in ylabels) and any(lb.startswith("Tr/Tt") for lb in ylabels), ylabels
    for ax in fig.axes:
        box, own = ax.yaxis.label.get_window_extent(renderer), ax.get_window_extent(renderer)
        assert own.y0 - 1 <= box.y0 and box.y1 <= own.y1 + 1, ax.get_ylabel()
    names = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert names[:2] == ["μ = 0.1", "μ = ∞"]
