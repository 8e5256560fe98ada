"""The PSM variant study of docs/validation_findings.md: permeability error of each solid operator / weighting at
d = 8 and 12 and tau 0.6 / 0.8 / 1.0, on two probes.

  simple cubic arrays (build/bin/lbm-sphere-array-drag, one sphere in a periodic box, seconds per run) against
  Zick & Homsy 1982 (J. Fluid Mech. 115, 13, Table 2: K = 15.4 at phi 0.343, 28.1 at phi 0.45); k / k_ref =
  K_ref / K;
  the LIGGGHTS-poured bed of case.py (eps0.36 and eps0.40: lattice porosity 0.398 and 0.446) against
  Kozeny-Carman, with --bed (a minute per run at d = 8; --d12: at d = 12, ten minutes per run on 2 shared cores).

    python3 -m validation.packed_bed.psm_variants [--bed] [--d12] [--tau T] [variant ...]

variants: noble_B2 (the default), noble_B1, bounce_back_step, bounce_back_B3, mem. Work folders in
/tmp/psm_variants. Prints one line per probe and variant: the error at tau 0.6 / 0.8 / 1.0 (--tau T: at T only).
"""
import argparse
import os
import re
import subprocess
import sys

from validation.couplings import couplings
from validation.harness.run import run_one
from validation.packed_bed import case

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "build", "bin")
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
TAUS = (0.6, 0.8, 1.0)
VARIANTS = {"noble_B2": {}, **couplings("noble_B1", "bounce_back_step", "bounce_back_B3", "mem")}
# (cells per diameter, box in cells, Zick & Homsy's K): phi 0.343 and 0.45 at d ~ 8 and ~ 12
ARRAYS = [(0.343, 7.817, 9, 15.4), (0.45, 8.554, 9, 28.1), (0.343, 12.160, 14, 15.4), (0.45, 12.357, 13, 28.1)]


def array_args(v):
    s = VARIANTS[v]
    args = ["--method", s.get("method", "psm")]
    if "weighting" in s:
        args += ["--weighting", s["weighting"]]
    if "solid_operator" in s:
        args += ["--operator", s["solid_operator"]]
    return args


def array_error(v, d, L, K_ref, tau):
    out = subprocess.run(MPIRUN + ["-np", "1", os.path.join(BIN, "lbm-sphere-array-drag"), "--d", str(d), "--box",
                                   str(L / d), "--tau", str(tau), "--steps", "3000"] + array_args(v),
                         capture_output=True, text=True, check=True).stdout
    K = float(re.search(r"^sphere_array_drag:.* K ([0-9.eE+-]+) ", out, re.M).group(1))
    return K_ref / K - 1


def bed_error(v, bed, n, tau):
    case.VARIANTS["study"] = dict(VARIANTS[v], tau=tau)
    run = case._run(bed, n, "study")
    run["name"] = f"{bed}_d{n}_{v}_tau{tau}"
    exes = {"liggghts-lbm": os.path.join(BIN, "liggghts-lbm"), "lbm-run": os.path.join(BIN, "lbm-run")}
    return run_one("packed_bed", case, run, "medium", "/tmp/psm_variants", exes, MPIRUN)[0]["error"]


def line(label, errors):
    return f"{label:44s}" + " ".join(f"{100 * e:+6.1f} %" for e in errors)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bed", action="store_true", help="the poured beds as well (a minute per run at d = 8)")
    ap.add_argument("--d12", action="store_true", help="the beds at d = 12 instead of 8")
    ap.add_argument("--tau", type=float, help="this tau only (default: 0.6, 0.8 and 1.0)")
    ap.add_argument("variants", nargs="*", help="of " + ", ".join(VARIANTS) + " (default: all)")
    a = ap.parse_args(argv)
    unknown = [v for v in a.variants if v not in VARIANTS]
    if unknown:
        ap.error("unknown variant(s) " + ", ".join(unknown))
    size = 12 if a.d12 else 8
    taus = (a.tau,) if a.tau else TAUS
    print(line("variant, probe (tau " + " / ".join(map(str, taus)) + ")", []))
    for v in a.variants or list(VARIANTS):
        for phi, d, L, K in ARRAYS:
            print(line(f"{v} SC phi {phi} d {d}", [array_error(v, d, L, K, t) for t in taus]), flush=True)
        if a.bed:
            for b in ("eps0.36", "eps0.40"):
                print(line(f"{v} bed {b} d {size}", [bed_error(v, b, size, t) for t in taus]), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
