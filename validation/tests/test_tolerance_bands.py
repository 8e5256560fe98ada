"""The harness's tolerances (validation/harness): symmetric bands, bands about a bias, recorded quantities, and
derived runs judged like runs, stored runs re-judged."""
import json
import types

from validation.harness.derived import add_derived_runs
from validation.harness.report import fmt_tol
from validation.harness.results import retolerance
from validation.harness.run import passes


def test_symmetric_and_centred_bands():
    assert passes(0.05, 0.05) and passes(-0.05, 0.05) and not passes(0.051, 0.05)
    assert passes(0.2, (-0.04, 0.21)) and not passes(-0.05, (-0.04, 0.21)) and not passes(0.22, (-0.04, 0.21))
    assert passes(-0.05, [-0.1, 0.0])  # a band read back from the JSON is a list
    assert passes(5.0, None)  # recorded
    assert passes(5.0, (0.5, None)) and not passes(0.4, [0.5, None])  # one-sided: no upper bound


def test_tolerance_text():
    assert fmt_tol(0.1925) == "19.25 %"
    assert fmt_tol((-0.0421, 0.2114)) == "-4.21 ... +21.14 %"
    assert fmt_tol(None) == "—"
    assert fmt_tol((0.52, None)) == ">= +52 %"


def test_derived_runs_are_judged_by_the_case_tolerance():
    def derived_runs(records):
        return [dict(name="x_Hinf", quantity="q (H -> infinity)", error=records[0]["error"] / 2, settings={})]

    def tolerance(run, mode, quantity):
        assert quantity == "q (H -> infinity)" and mode == "medium"
        return 0.05, "reason"
    case = types.SimpleNamespace(derived_runs=derived_runs, tolerance=tolerance)
    for error, ok in ((0.08, True), (0.12, False)):
        doc = {"mode": "medium", "runs": [{"error": error}]}
        add_derived_runs(case, doc)
        (r,) = doc["derived_runs"]
        assert (r["tolerance"], r["tolerance_reason"], r["passed"]) == (0.05, "reason", ok)


def test_report_only_names_the_stored_runs_outside_tolerance(tmp_path):
    # Two stored duct_flow runs at n = 10 (tolerance 2 %): one inside, one outside; re-applying the tolerances
    # names the one outside, so that `scripts/validate --report-only` exits 1.
    def run(name, error):
        return dict(name=name, series="periodic", settings={"n": 10, "collision": "trt", "tau": 0.8},
                    quantity="u_max", value=1 + error, reference=1.0, error=error, tolerance=None,
                    tolerance_reason="", passed=True)
    doc = {"mode": "medium", "runs": [run("inside", 0.015), run("outside", -0.025)]}
    (tmp_path / "duct_flow.json").write_text(json.dumps(doc))
    assert retolerance(str(tmp_path)) == ["duct_flow outside u_max"]
    stored = json.loads((tmp_path / "duct_flow.json").read_text())["runs"]
    assert [(r["tolerance"], r["passed"]) for r in stored] == [(0.02, True), (0.02, False)]
