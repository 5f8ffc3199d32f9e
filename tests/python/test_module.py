# The Python module mrsc against the command: .to_dict() equals `mrsc analyze/check/simulate --json`
# on the examples, Fractions equal --solver rational, errors carry file:line, edits act as edited files.
import glob
import os
import signal
import subprocess
import sys
import threading
import time
from fractions import Fraction

import pytest

import mrsc
from conftest import SOURCE_DIR, run_cli

TIMINGS = ("build_seconds", "solve_seconds")


def without_timings(d):
    return {k: v for k, v in d.items() if k not in TIMINGS}


def model_examples():
    out = []
    for path in sorted(glob.glob(os.path.join(SOURCE_DIR, "examples", "**", "*.yaml"), recursive=True)):
        with open(path, encoding="utf-8") as f:
            if "format: mrsc/1" in f.read(4000):
                out.append(path)
    return out


def quick_analyzable():
    """The examples analyze accepts (a controller) and solves within a few seconds: timed with the command."""
    out = []
    for path in model_examples():
        start = time.monotonic()
        p = subprocess.run([os.environ.get("MRSC_BINARY", "mrsc"), "analyze", path, "--json", "--time-limit", "4"],
                           capture_output=True, text=True)
        if p.returncode == 0 and time.monotonic() - start < 4:
            out.append(path)
    return out


QUICK = quick_analyzable()


def test_some_examples_are_quick():
    assert len(QUICK) >= 10


@pytest.mark.parametrize("path", QUICK, ids=lambda p: os.path.relpath(p, SOURCE_DIR))
def test_analyze_equals_cli_json(path):
    # The module on one thread, the command on every hardware thread (--threads 0): the numbers must
    # not depend on it (docs/exact-analysis.md; the multi-foraging example's `reach` once did,
    # docs/testing.md).
    _, want = run_cli("analyze", path)
    got = mrsc.analyze(mrsc.load(path), threads=1).to_dict()
    assert without_timings(got) == without_timings(want)


@pytest.mark.parametrize("path", QUICK[:8], ids=lambda p: os.path.relpath(p, SOURCE_DIR))
def test_rational_fractions_equal_cli(path):
    _, want = run_cli("analyze", path, "--solver", "rational")
    r = mrsc.analyze(mrsc.load(path), solver="rational")
    assert without_timings(r.to_dict()) == without_timings(want)
    assert isinstance(r.p_success, Fraction)
    assert r.p_success == Fraction(want["p_success_exact"])
    assert r.p_failure == Fraction(want["p_failure_exact"])
    assert r.reach == {k: Fraction(v) for k, v in want["reach_exact"].items()}
    assert float(r.p_success) == pytest.approx(want["p_success"], abs=1e-12)


def test_horizon_explain_and_properties_equal_cli():
    path = QUICK[0]
    _, want = run_cli("analyze", path, "--horizon", "7", "--explain", "--property", "P=? [ F<=3 \"success\" ]")
    r = mrsc.analyze(mrsc.load(path), horizon=7, explain=True, properties=["P=? [ F<=3 \"success\" ]"])
    assert without_timings(r.to_dict()) == without_timings(want)
    assert r.horizon["rounds"] == 7


@pytest.mark.parametrize("path", model_examples()[:12], ids=lambda p: os.path.relpath(p, SOURCE_DIR))
def test_check_equals_cli_json(path):
    _, want = run_cli("check", path, "--max-states", "200000")
    got = mrsc.check(mrsc.load(path), max_states=200000).to_dict()
    assert got == want


def test_simulate_equals_cli_json():
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "internal-state.yaml")
    _, want = run_cli("simulate", path, "--trials", "3000", "--seed", "11", "--threads", "3")
    got = mrsc.simulate(mrsc.load(path), trials=3000, seed=11, threads=3)
    assert got.to_dict() == want
    assert got.p_success["low"] <= got.p_success["estimate"] <= got.p_success["high"]


def test_load_from_text_names_the_model():
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "stateless.yaml")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    from_text = mrsc.analyze(mrsc.load(text, name="inline.yaml")).to_dict()
    from_file = mrsc.analyze(mrsc.load(path)).to_dict()
    assert from_text["model"] == "inline.yaml"
    assert without_timings({**from_text, "model": path}) == without_timings(from_file)


def test_bad_model_raises_with_file_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: mrsc/1\nname: x\nrobots: many\n")
    with pytest.raises(mrsc.ModelError) as e:
        mrsc.load(str(bad))
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(bad) and e.value.line == 3
    assert str(e.value).startswith(f"{bad}:3:")
    code, err = run_cli("check", str(bad), check_code=False)
    assert code == 2 and err["error"]["line"] == e.value.line and err["error"]["message"] == e.value.message


def test_bad_options_raise_model_error():
    m = mrsc.load(QUICK[0])
    with pytest.raises(mrsc.ModelError):
        mrsc.analyze(m, solver="nonsense")
    with pytest.raises(mrsc.ModelError):
        m.with_robots(0)
    with pytest.raises(mrsc.ModelError):
        m.with_parameter("act[999]", 0.5)
    with pytest.raises(mrsc.ModelError):
        m.with_parameter("O(no-such-state, <x>)", 0.5)
    with pytest.raises(mrsc.ModelError):
        mrsc.analyze(mrsc.load(os.path.join(SOURCE_DIR, "examples", "construction", "task1-world.yaml")))


def test_analyze_threads_give_the_same_numbers():
    m = mrsc.load(os.path.join(SOURCE_DIR, "examples", "foraging", "dact-nois-nocomm.yaml"))
    one = mrsc.analyze(m, threads=1).to_dict()
    assert without_timings(mrsc.analyze(m, threads=2).to_dict()) == without_timings(one)
    with pytest.raises(mrsc.ModelError):
        mrsc.analyze(m, threads=-1)


def test_sweep_equals_cli_json():
    path = os.path.join(SOURCE_DIR, "examples", "construction", "task1-dact-is-nocomm.yaml")
    grid = "misread_flush=0.092:0.138:3"
    _, want = run_cli("sweep", path, "--param", grid, "--robots", "2,3", "--bounds")
    got = mrsc.sweep(mrsc.load(path), grid, robots=[2, 3], bounds=True, threads=1)
    assert want.pop("files") == []  # what the command wrote (--csv, --svg): nothing here
    assert got == want
    assert len(got["points"]) == 8
    # A held parameter: the model edited by with_parameter, as --param NAME=VALUE.
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "internal-state.yaml")
    _, want = run_cli("sweep", path, "--param", "O(S0, <y>)=0.1:0.5:4", "--param", "act[1]=1/2")
    got = mrsc.sweep(mrsc.load(path).with_parameter("act[1]", "1/2"), "O(S0, <y>)=0.1:0.5:4")
    want.pop("files")
    assert got == want
    with pytest.raises(mrsc.ModelError):
        mrsc.sweep(mrsc.load(path), "O(S0, <y>)=0.1:0.5")  # no STEPS
    with pytest.raises(mrsc.ModelError):
        mrsc.sweep(mrsc.load(path), "O(S0, <y>)=0.1:0.5:4", bound_gap=0)


def test_with_robots_equals_cli_robots():
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "internal-state.yaml")
    m = mrsc.load(path)
    for n in (1, 2, 5):
        _, want = run_cli("analyze", path, "--robots", str(n), "--solver", "rational")
        got = mrsc.analyze(m.with_robots(n), solver="rational")
        assert got.robots == n
        assert without_timings(got.to_dict()) == without_timings(want)
    assert m.robots == mrsc.load(path).robots  # with_robots returns a copy


def edited_copy(tmp_path, path, old, new):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    assert text.count(old) == 1, old
    out = tmp_path / os.path.basename(path)
    out.write_text(text.replace(old, new))
    return str(out)


def test_with_parameter_rule_equals_edited_file(tmp_path):
    path = os.path.join(SOURCE_DIR, "examples", "construction", "task1-pact-nois-nocomm.yaml")
    m = mrsc.load(path)
    rule = "Act(<FLUSH B R>, *, {}, <R LEFT FLUSH B R>)"
    assert rule in m.parameters()
    edited = edited_copy(tmp_path, path, rule + " = 0.4937", rule + " = 0.7")
    _, want = run_cli("analyze", edited, "--robots", "2")
    for name in (rule, "act[3]"):
        got = mrsc.analyze(m.with_parameter(name, 0.7), robots=2).to_dict()
        assert without_timings({**got, "model": edited}) == without_timings(want)
    assert mrsc.analyze(m, robots=2).p_success != want["p_success"]


def test_with_parameter_observation_equals_edited_file(tmp_path):
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "stateless.yaml")
    m = mrsc.load(path)
    assert "O(S0, <y>)" in m.parameters()
    edited = edited_copy(tmp_path, path, 'observe: {"<y>": 0.5, "<x>": 0.5}', 'observe: {"<y>": 1/7, "<x>": 0.5}')
    _, want = run_cli("analyze", edited, "--solver", "rational")
    got = mrsc.analyze(m.with_parameter("O(S0, <y>)", Fraction(1, 7)), solver="rational")
    assert without_timings({**got.to_dict(), "model": edited}) == without_timings(want)
    assert got.p_success != mrsc.analyze(m, solver="rational").p_success


def test_construction_noise_equals_generated_file(tmp_path):
    d = os.path.join(SOURCE_DIR, "examples", "construction")
    ctl = os.path.join(d, "controllers", "task1-dact-nois-nocomm.yaml")
    out = tmp_path / "task1.yaml"
    layout = edited_copy(tmp_path, os.path.join(d, "task1.yaml"), "flush_as_corner: 0.115", "flush_as_corner: 0.05")
    subprocess.run([os.environ.get("MRSC_BINARY", "mrsc"), "construction", layout, "--controller", ctl, "-o", str(out), "-q"], check=True)
    _, want = run_cli("analyze", str(out), "--robots", "2", "--solver", "rational")
    m = mrsc.load_construction(os.path.join(d, "task1.yaml"), controller=ctl, noise={"flush_as_corner": Fraction(1, 20)})
    got = mrsc.analyze(m, robots=2, solver="rational")
    assert got.p_success == Fraction(want["p_success_exact"])


def test_gil_is_released_during_a_run():
    # Another Python thread keeps counting while an analysis runs in this one.
    path = os.path.join(SOURCE_DIR, "examples", "construction", "task1-dact-nois-nocomm.yaml")
    m = mrsc.load(path)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.monotonic()
    mrsc.simulate(m, trials=20000, threads=1)
    elapsed = time.monotonic() - start
    done.set()
    t.join()
    assert elapsed < 0.05 or len(ticks) > 10


def test_ctrl_c_stops_a_long_run():
    # A child Python runs a long simulation and is sent SIGINT: KeyboardInterrupt, promptly, no crash.
    path = os.path.join(SOURCE_DIR, "examples", "construction", "task1-dact-nois-nocomm.yaml")
    code = (
        "import mrsc, sys, time\n"
        f"m = mrsc.load({path!r})\n"
        "print('start', flush=True)\n"
        "try:\n"
        "    mrsc.simulate(m, trials=10**9, threads=1)\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', flush=True)\n"
        "    r = mrsc.simulate(m, trials=100, threads=1)\n"  # the next run starts clean
        "    print('again', r.trials, flush=True)\n"
        "    sys.exit(0)\n"
        "sys.exit(5)\n"
    )
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert p.stdout.readline().strip() == "start"
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=30)
    assert p.returncode == 0, out
    assert "interrupted" in out and "again 100" in out


def without_synth_timings(d):
    d = {k: v for k, v in d.items() if k not in ("seconds", "evaluation_seconds")}
    if d.get("noise_floor"):
        d["noise_floor"] = {**d["noise_floor"],
                            "candidates": [{k: v for k, v in c.items() if k != "seconds"} for c in d["noise_floor"]["candidates"]]}
    return d


@pytest.mark.parametrize("method", ["dact-nois-nocomm", "dact-is-nocomm", "dact-nois-comm", "pact-nois-nocomm"])
def test_synthesize_equals_cli_json(method):
    path = os.path.join(SOURCE_DIR, "examples", "construction", "task1-world.yaml")
    _, want = run_cli("synth", path, "--method", method, "--robots", "2", "--generations", "3", "--population", "6")
    r = mrsc.synthesize(mrsc.load(path), method, robots=2, generations=3, population=6)
    assert without_synth_timings(r.to_dict()) == without_synth_timings(want)
    # The synthesized model is a Model: analysing it gives the synthesis's own analysis.
    assert r.model.robots == mrsc.load(path).robots
    assert mrsc.analyze(r.model, robots=2).p_success == want["analysis"]["p_success"]


def test_crosscheck_equals_cli_json():
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "internal-state.yaml")
    _, want = run_cli("crosscheck", path, "--trials", "4000", "--seed", "3", "--threads", "2")
    got = mrsc.crosscheck(mrsc.load(path), trials=4000, seed=3, threads=2)
    assert got.to_dict() == want
    assert got.agree == want["agree"]


def test_with_parameters_sets_several_then_validates_once_as_the_command_does():
    path = os.path.join(SOURCE_DIR, "examples", "aliasing", "internal-state.yaml")
    m = mrsc.load(path)
    # O(S0, <y>) and O(S0, <x>) sum to 1 only together: one at a time the first is refused.
    with pytest.raises(mrsc.ModelError):
        m.with_parameter("O(S0, <y>)", "0.9")
    both = m.with_parameters({"O(S0, <y>)": Fraction(9, 10), "O(S0, <x>)": "0.1", "act[1]": 0.5})
    _, want = run_cli("analyze", path, "--param", "O(S0, <y>)=0.9", "--param", "O(S0, <x>)=0.1", "--param", "act[1]=0.5")
    got = mrsc.analyze(both, threads=1).to_dict()
    assert without_timings(got) == without_timings(want)
    assert got["p_success"] != mrsc.analyze(m, threads=1).to_dict()["p_success"]
    with pytest.raises(mrsc.ModelError):
        m.with_parameters({"O(S0, <y>)": "0.9"})  # alone it still breaks the sum
