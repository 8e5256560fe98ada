"""The command line of scripts/validate: which mode, which cases and runs, where the programs are; runs them case
by case with one progress line per record, writes each case's JSON and the report."""
import argparse
import os
import time

from .cases import CASE_ORDER, ROOT, load_case, results_dir, work_dir
from .report import fmt_err, fmt_ref, fmt_tol, write_report
from .results import json_path, recorded_seconds, retolerance, with_kept_runs, write_case
from .run import program_of, run_one

DESCRIPTION = """Runs the validation cases (validation/<case>/case.py) at the settings of a mode, compares each run
with its reference, and writes the results and REPORT.md (validation/README.md).

  --quick   small resolutions (a few minutes on 2 cores; part of scripts/test), results in validation/results/quick/
  --medium  about an hour for all cases on 2 shared cores, results in validation/results/ (committed)
  --full    the whole resolution ladder (hours; a workstation or cluster), results in validation/results/

Exit code 1 when a run or a derived run leaves its tolerance, 2 when a program fails or its output cannot be
evaluated."""


def parse(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/validate", description=DESCRIPTION,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--quick", dest="mode", action="store_const", const="quick", help="the default")
    g.add_argument("--medium", dest="mode", action="store_const", const="medium", help="see above")
    g.add_argument("--full", dest="mode", action="store_const", const="full", help="see above")
    ap.add_argument("--lbm-run", default=os.path.join(ROOT, "build", "bin", "lbm-run"), help="default: %(default)s")
    ap.add_argument("--liggghts-lbm", default=os.path.join(ROOT, "build", "bin", "liggghts-lbm"),
                    help="default: %(default)s")
    ap.add_argument("--mpirun", default="mpirun --allow-run-as-root --oversubscribe", help="default: %(default)s")
    ap.add_argument("--precision", choices=("double", "float"), default="double",
                    help="storage of the fluid's populations (float: results in <results>/float/, the runs with "
                    "method mem left out; the double report then compares the two); default: %(default)s")
    ap.add_argument("--report-only", action="store_true", help="rebuild REPORT.md and the PNGs from the JSON files")
    ap.add_argument("--evaluate-only", action="store_true", help="run no program: evaluate the runs' folders of "
                    "an earlier run of this mode again (after a change of a case's analysis or tolerances); the "
                    "records keep the wall time recorded in the case's JSON")
    ap.add_argument("--runs", default="", help="comma-separated run names: run only these; their records replace "
                    "the ones of the same name in the case's JSON, the others are kept")
    ap.add_argument("cases", nargs="*", help="case names (default: all): " + " ".join(CASE_ORDER))
    return ap, ap.parse_args(argv)


def status(rec):
    return "recorded" if rec["tolerance"] is None else ("ok" if rec["passed"] else "FAIL")


def result_text(rec):
    return (f"{rec['quantity']} {rec['value']:.5g} (reference {fmt_ref(rec['reference'])}) error "
            f"{fmt_err(rec['error'])}, tolerance {fmt_tol(rec['tolerance'])} {status(rec)}")


def progress_line(k, total, name, rec):
    return (f"[{k}/{total}] {name} {rec['name']}: {result_text(rec)}; {rec['cells']} cells x {rec['steps']} steps "
            f"on {rec['ranks']} rank(s), {rec['wall_seconds']:.1f} s")


def derived_line(name, rec):
    return f"{name} {rec['name']} (derived from {', '.join(rec['from_runs'])}): {result_text(rec)}"


def main(argv=None):
    ap, args = parse(argv)
    mode = args.mode or "quick"
    out_dir = results_dir(mode, args.precision)
    if args.report_only:
        failures = retolerance(out_dir)
        write_report(mode, args.precision)
        print(f"validate: rebuilt {os.path.join(out_dir, 'REPORT.md')}")
        if failures:
            print("outside tolerance: " + ", ".join(failures))
            return 1
        return 0
    names = args.cases or CASE_ORDER
    for n in names:
        if n not in CASE_ORDER:
            ap.error(f"unknown case '{n}' (cases: {' '.join(CASE_ORDER)})")
    os.makedirs(out_dir, exist_ok=True)
    mpirun = args.mpirun.split()
    command = "scripts/validate --" + mode + ("" if args.precision == "double" else f" --precision {args.precision}") + \
        ("" if not args.cases else " " + " ".join(args.cases))
    plan = [(n, load_case(n)) for n in names]
    only = set(filter(None, args.runs.split(",")))
    exes = {"lbm-run": args.lbm_run, "liggghts-lbm": args.liggghts_lbm}
    for program in sorted({program_of(r) for _, c in plan for r in c.runs(mode)}):
        if not args.evaluate_only and not os.access(exes[program], os.X_OK):
            ap.error(f"{exes[program]} not found: build it first (ninja -C build {program})")

    def selected(case):
        return [r for r in case.runs(mode) if not only or r["name"] in only]

    total = sum(len(selected(c)) for _, c in plan)
    if only and total != len(only):
        known = [r["name"] for _, c in plan for r in c.runs(mode)]
        ap.error(f"--runs: unknown run name(s) {sorted(only - set(known))}; runs of --{mode}: {' '.join(known)}")
    failures, crashed, k = [], False, 0
    t_start = time.time()
    for name, case in plan:
        records = []
        recorded = recorded_seconds(json_path(out_dir, name)) if args.evaluate_only else {}
        for run in selected(case):
            k += 1
            if args.evaluate_only and run["name"] not in recorded:
                print(f"{name} {run['name']}: not in {json_path(out_dir, name)}, not evaluated")
                crashed = True
                continue
            recs = run_one(name, case, run, mode, work_dir(mode, args.precision), exes, mpirun, args.precision,
                           recorded.get(run["name"]))
            if recs is None:
                crashed = True
                continue
            records += recs
            for rec in recs:
                print(progress_line(k, total, name, rec), flush=True)
                if not rec["passed"]:
                    failures.append(f"{name} {rec['name']} {rec['quantity']}")
        path = json_path(out_dir, name)
        doc = write_case(path, name, case, mode, command, with_kept_runs(path, case, mode, records, only))
        for rec in doc.get("derived_runs", []):  # judged like runs: an extrapolation can fail too
            print(derived_line(name, rec), flush=True)
            if not rec["passed"]:
                failures.append(f"{name} {rec['name']} {rec['quantity']}")
    write_report(mode, args.precision)
    if args.precision != "double" and os.path.exists(os.path.join(results_dir(mode), "REPORT.md")):
        write_report(mode)  # its comparison of the precisions
    print(f"validate --{mode}: {k} runs in {time.time() - t_start:.0f} s; report {os.path.join(out_dir, 'REPORT.md')}")
    if crashed:
        return 2
    if failures:
        print("outside tolerance: " + ", ".join(failures))
        return 1
    return 0
