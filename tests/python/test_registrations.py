# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The committed registrations of examples/verdicts/ hold together: every rules and presets
file loads (an extension that changed a rule would be refused), names only measures that
measures.py writes, and rules-paper.json's seeds were set on the pilot it records (the
pilot file's SHA-256, seeds disjoint from the registered ones), with presets-paper.json's
seeds run by the defaults they are paired with. An edit of a pilot CSV or of a rule after
registration fails here."""
import hashlib
import json
from pathlib import Path

import pytest

from epicell2d import verdicts

import reporttools

ROOT = Path(__file__).resolve().parents[2]
VERDICTS = ROOT / "examples" / "verdicts"


measures = reporttools.load("measures")
registered = reporttools.load("registered")


@pytest.mark.parametrize("name", ["rules.json", "rules-v2.json", "rules-paper.json"])
def test_every_claim_names_measures_that_measures_py_writes(name):
    rules = verdicts.load_rules(VERDICTS / name)
    ids = [c["id"] for c in rules["claims"]]
    assert len(ids) == len(set(ids))
    for c in rules["claims"]:
        named = [c["measure"], c.get("precondition", {}).get("measure", c["measure"])]
        if c["control"]["kind"] == "measure":
            named.append(c["control"]["measure"])
        assert set(named) <= set(measures.MEASURES), c["id"]
        # every rule complete: a typo would otherwise make a claim 'not measured' for good
        assert c["side"] in ("above", "below") and c["effect"] in ("value", "relative", "difference")
        assert (c["effect"] == "value") == ("reference" not in c), c["id"]
        assert c["control"]["kind"] in ("swapped", "measure", "condition", "aa", "twin"), c["id"]
        assert c["control"]["why"], c["id"]
        assert c["control"]["kind"] != "swapped" or "reference" in c, c["id"]


@pytest.mark.parametrize("name", ["presets.json", "presets-v2.json", "presets-paper.json"])
def test_every_preset_margin_names_a_measure(name):
    presets = verdicts.load_rules(VERDICTS / name)
    assert all(m["measure"] in measures.MEASURES and m["margin"] > 0 for m in presets["measures"])


def test_the_paper_registration_was_set_on_the_pilot_it_records():
    raw = json.loads((VERDICTS / "rules-paper.json").read_text())
    rules = verdicts.load_rules(VERDICTS / "rules-paper.json")
    first = raw["seed_rule"]["first"]
    pilot = ROOT / raw["pilot"]["file"]
    assert hashlib.sha256(pilot.read_bytes()).hexdigest() == raw["pilot"]["sha256"]
    _, seeds = verdicts.read_measures(pilot)
    for ensemble, recorded in raw["pilot"]["seeds"].items():
        assert seeds[ensemble] == recorded and max(recorded) < first, ensemble
    # every claim has its own paper seeds, from the rule's first, within its bounds
    for c in rules["claims"]:
        lo, hi = c["seeds"]["paper"]
        assert lo == first and raw["seed_rule"]["least"] <= hi - lo + 1 <= raw["seed_rule"]["most"], c["id"]
    # the presets are paired with defaults that the claims run at every preset seed
    presets = verdicts.load_rules(VERDICTS / "presets-paper.json")
    assert presets["pairing"] == "seed"
    plan = registered.plan(rules, "paper")
    lo, hi = presets["seeds"]["paper"]
    assert registered.preset_plan(presets, "paper", plan).keys() == {
        f"{p['scene']}-mu{p['mu']}-{p['preset']}" for p in presets["pairs"]}   # no default to add
    for p in presets["pairs"]:
        first_d, last_d = plan[f"{p['scene']}-mu{p['mu']}"]
        assert first_d <= lo and hi <= last_d
