"""The JSON results of a case, <results>/<case>.json: the case's texts, the mode, command, date, machine and commit,
every run's records (settings, value, reference, error, tolerance, cost) and the derived runs."""
import datetime
import json
import os
import platform
import subprocess

from .cases import CASE_ORDER, ROOT, load_case
from .derived import add_derived_runs
from .run import passes


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def git_commit():
    try:
        rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True).stdout
        return rev.strip() + (" (with uncommitted changes)" if dirty.strip() else "")
    except OSError:
        return "unknown"


def json_path(out_dir, name):
    return os.path.join(out_dir, f"{name}.json")


def recorded_seconds(path):
    """{run name: wall seconds} of the runs stored in a case's JSON ({} when there is none)."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {r["name"]: r["wall_seconds"] for r in json.load(f)["runs"]}


def with_kept_runs(path, case, mode, records, only):
    """After --runs: the new records and the stored runs that were not re-run, in the order of the case's plan."""
    if not (only and os.path.exists(path)):
        return records
    with open(path) as f:
        kept = [r for r in json.load(f)["runs"] if r["name"] not in only]
    order = {r["name"]: i for i, r in enumerate(case.runs(mode))}
    return sorted(kept + records, key=lambda r: order.get(r["name"], len(order)))


def write_case(path, name, case, mode, command, records):
    doc = {"case": name, "title": case.TITLE, "description": case.DESCRIPTION, "reference": case.REFERENCE,
           "thesis": case.THESIS, "mode": mode, "command": command,
           "date": datetime.date.today().isoformat(), "machine": machine(), "commit": git_commit(),
           "runs": records}
    add_derived_runs(case, doc)
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
    return doc


def read_all(out_dir):
    """The JSON documents of the cases that have one in out_dir, in the report's order."""
    docs = []
    for name in CASE_ORDER:
        path = json_path(out_dir, name)
        if os.path.exists(path):
            with open(path) as f:
                docs.append(json.load(f))
    return docs


def retolerance(out_dir):
    """Re-applies each case's current tolerance() to the stored runs (after a tolerance was revised) and
    recomputes its derived runs. Returns the runs and derived runs outside their tolerance ("case run quantity")."""
    failures = []
    for name in CASE_ORDER:
        path = json_path(out_dir, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            doc = json.load(f)
        case = load_case(name)
        for r in doc["runs"]:
            run = {"settings": r["settings"], "series": r["series"], "name": r["name"]}
            r["tolerance"], r["tolerance_reason"] = case.tolerance(run, doc["mode"], r["quantity"])
            if r["error"] is None and r["tolerance"] is not None:  # stored before its quantity had a reference
                r["tolerance"], r["tolerance_reason"] = None, "recorded: stored without a reference (re-run to " \
                                                              "assert it)"
            r["passed"] = passes(r["error"], r["tolerance"])
        add_derived_runs(case, doc)
        failures += [f"{name} {r['name']} {r['quantity']}" for r in doc["runs"] + doc.get("derived_runs", [])
                     if not r["passed"]]
        with open(path, "w") as f:
            json.dump(doc, f, indent=1)
    return failures
