"""lbm-plan end to end on the demo scene, and its errors on bad input."""
import os
import re
import subprocess
import sys

PLAN = os.path.join(os.path.dirname(__file__), "..", "..", "lbm-plan")
DEMO = ["--diameter", "2e-3", "--particle-density", "2500", "--nu", "5e-5", "--domain", "0.01", "0.01", "0.03",
        "--particles", "60", "--time", "1.25", "--dem-dt", "1.25e-5", "--ranks", "2"]


def plan(*args):
    return subprocess.run([sys.executable, PLAN, *args], capture_output=True, text=True)


def test_demo_scene_table():
    p = plan(*DEMO, "--cells", "8", "12")
    assert p.returncode == 0, p.stderr
    rows = [l.split() for l in p.stdout.splitlines() if re.match(r"\s+(8|12)\s", l)]
    assert [r[0] for r in rows] == ["8", "12"]
    d8 = rows[0]  # d dx tau dt_LB Ma every N (dt_DEM x) lattice ...
    assert d8[1] == "0.00025" and d8[9] == "40x40x120"  # dx = d / 8; the box in cells
    # every N with N dt_DEM = dt_LB, dt_DEM within the stable 1.25e-5
    assert d8[5] == "every"
    every, dt_dem = int(d8[6]), float(d8[8].rstrip(")"))
    assert abs(every * dt_dem - float(d8[3])) < 1e-3 * float(d8[3]) and dt_dem <= 1.25e-5


def test_warns_when_tau_is_near_one_half():
    p = plan("--diameter", "4e-3", "--domain", "0.02", "0.02", "0.06", "--cells", "8")  # glass bead in water
    assert p.returncode == 0, p.stderr
    assert "near 1/2" in p.stdout and "cell Reynolds" in p.stdout


def test_bad_input_names_the_option():
    p = plan("--diameter", "-1", "--domain", "1", "1", "1")
    assert p.returncode == 2 and "--diameter" in p.stderr and "positive" in p.stderr
    p = plan("--diameter", "1e-3", "--domain", "1", "1", "1", "--velocity", "1", "--re", "5")
    assert p.returncode == 2 and "not both" in p.stderr
    p = plan("--diameter", "1e-3", "--domain", "1", "1", "1", "--throughput", "/nonexistent.json")
    assert p.returncode == 2 and "nonexistent" in p.stderr


def test_bed_choice_of_tau_and_warning_with_a_given_tau():
    bed = ["--diameter", "2e-3", "--nu", "1e-5", "--domain", "0.01", "0.01", "0.03", "--particles", "200",
           "--cells", "8", "--ranks", "2"]
    p = plan(*bed, "--bed")
    assert p.returncode == 0, p.stderr
    assert "bed: the particles' buoyant weight" in p.stdout and "bed pressure drop" not in p.stdout
    assert "solid_operator bounce_back weighting B3" in p.stdout  # the coupling that does not leak in beds
    assert "method mem: covered cells" in p.stdout  # a bed of free particles is costed as mem
    assert "'balance z auto'" in p.stdout  # 2 ranks: the cut along the column
    assert "method psm: covered cells" in plan(*bed, "--bed", "--method", "psm").stdout
    p = plan(*bed, "--bed", "--tau", "0.8")
    assert "fix lbm_couple refuses above 0.1" in p.stdout


def test_float_precision_uses_the_float_sweep_and_halves_the_populations():
    double, single = plan(*DEMO, "--cells", "8"), plan(*DEMO, "--cells", "8", "--precision", "float")
    assert double.returncode == 0 and single.returncode == 0, single.stderr
    assert "wall time: trt kernel" in double.stdout and "wall time: trt+float kernel" in single.stdout
    memory = [re.search(r"(\d+\.\d) MiB", p.stdout) for p in (double, single)]
    assert all(memory), (double.stdout, single.stdout)
    # populations 152 -> 76 B of 157 per cell, the covered cells' entries unchanged: below 0.75 of double's
    assert float(memory[1].group(1)) < 0.75 * float(memory[0].group(1))
    p = plan(*DEMO, "--precision", "float", "--method", "mem")
    assert p.returncode == 2 and "--precision float needs --method psm" in p.stderr
