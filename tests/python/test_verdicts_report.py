# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/verdicts_report.py on a synthetic table of per-seed measures whose effects
are known: each claim's verdict and its control's, a claim whose ensemble did not run, and
the summary's numbers all from the table."""
import csv
import importlib.util
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("verdicts_report", ROOT / "tools" / "report" / "verdicts_report.py")
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)


def test_rules_applied_to_known_effects(tmp_path):
    rng = np.random.default_rng(5)
    rows = []
    for seed in range(1, 7):
        # mu = 0: 30% more cells than mu = 200 (claim reproduced, swapped control fails);
        # porosity the same at both frictions (inconclusive: no difference either way);
        # the soft cells form one group, the stiff ones are scattered
        rows.append({"ensemble": "friction-quick-mu0", "seed": seed, "living": 130 + rng.normal(0, 4),
                     "soft_living": 70, "stiff_living": 60, "porosity": 0.08 + rng.normal(0, 0.004),
                     "soft_matrix": 0.95 + rng.normal(0, 0.01), "stiff_matrix": 0.3 + rng.normal(0, 0.05),
                     "cpu_s": 10.0})
        rows.append({"ensemble": "friction-quick-mu200", "seed": seed, "living": 100 + rng.normal(0, 4),
                     "soft_living": 50, "stiff_living": 50, "porosity": 0.08 + rng.normal(0, 0.004),
                     "soft_matrix": 0.9, "stiff_matrix": 0.3, "cpu_s": 10.0})
    data = tmp_path / "quick.csv"
    with open(data, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    out = tmp_path / "quick.json"
    page = tmp_path / "VERDICTS-quick.md"
    assert report.main(["--size", "quick", "--data", str(data), "--json", str(out), "--page", str(page)]) == 0
    summary = json.loads(out.read_text())
    claims = {c["id"]: c for c in summary["claims"]}
    count = claims["friction-count"]
    assert count["verdict"] == "reproduced" and count["control"]["verdict"] == "not reproduced"
    assert count["control_ok"] and count["seeds"] == 6
    living0 = np.mean([r["living"] for r in rows if r["ensemble"].endswith("mu0")])
    living200 = np.mean([r["living"] for r in rows if r["ensemble"].endswith("mu200")])
    assert abs(count["effect"] - (living0 / living200 - 1)) < 1e-12, "the effect from the table"
    pores = claims["friction-porosity"]
    assert pores["verdict"] in ("not reproduced", "inconclusive")
    matrix = claims["mixture-soft-matrix"]
    assert matrix["verdict"] == "reproduced" and matrix["control"]["verdict"] == "not reproduced"
    assert claims["tumour-growth"]["verdict"] == "not run"
    # measures the table does not hold
    assert claims["forces-on-stiff"]["verdict"] == "not measured"
    assert summary["cpu_s"] == 120.0
    text = page.read_text()
    assert "| more cells at mu = 0 than at mu = 200" in text and "reproduced" in text
