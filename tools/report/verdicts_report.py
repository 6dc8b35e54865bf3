#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The paper's claims decided over seeds: the rules of examples/verdicts/rules.json applied
to the per-seed measures of a CSV of tools/report/measures.py. Writes a machine-readable
summary (per claim: the seeds, the effect with its interval, the threshold, the verdict,
the control's verdict, the data file) and a page for people:

    PYTHONPATH=tools /usr/bin/python3 tools/report/verdicts_report.py --size quick \\
        [--rules examples/verdicts/rules.json] [--data examples/verdicts/quick.csv] \\
        [--json examples/verdicts/quick.json] [--page examples/verdicts/VERDICTS-quick.md]

A rule's condition "SCENE-muMU" is the ensemble SCENE-SIZE-muMU of the CSV. Every number in
both outputs is computed here from the CSV; nothing is typed in.
"""
import json
import math
import sys
from pathlib import Path

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]


ensemble_name = verdicts.ensemble_name


def judge(claim, table, seeds, size, level, rules=None, stopped=None):
    """One claim's entry of the summary. A claim's first_seed (rules.json) restricts it to the
    seeds from that one on; a control is another measure of the same runs ("measure"), the
    conditions exchanged ("swapped") or another condition in the claim's place
    ("condition"), the claim's condition against its twin seed by seed (the same placements,
    another division stream: "twin", for a paired claim), or the claim's condition against
    itself on disjoint seeds ("aa", split at
    seed S: the noise of the placements alone, which must not pass). A claim with "pairing": "seed" compares two conditions seed by seed
    (verdicts.paired_interval) on the seeds both have; without it they are independent."""
    cond = ensemble_name(claim["condition"], size)
    ref = ensemble_name(claim["reference"], size) if claim.get("reference") else None
    control = claim["control"]
    c_cond = ensemble_name(control["condition"], size) if control["kind"] in verdicts.CONDITION_CONTROLS else None
    # the registered seeds at this size: the claim's own, else the rules file's
    first, last = verdicts.registered_seeds(claim, rules or {}, size)
    entry = {"id": claim["id"], "paper": claim["paper"], "measure": claim["measure"],
             "condition": cond, "reference": ref, "effect_kind": claim["effect"],
             "first_seed": first, **({"why_seeds": claim["why_seeds"]} if "why_seeds" in claim else {})}
    if claim["effect"] not in ("value", "relative", "difference"):
        raise SystemExit(f"verdicts_report: claim {claim['id']}: unknown effect {claim['effect']!r}")
    if (claim["effect"] == "value") != (ref is None):
        raise SystemExit(f"verdicts_report: claim {claim['id']}: effect {claim['effect']!r} "
                         f"{'needs' if ref is None else 'takes no'} reference")
    picked = {e: verdicts.seeds_from(table, seeds, e, first, last) for e in (cond, ref, c_cond) if e and e in table}
    if last is not None:
        # the seeds were registered before the runs: the claim is decided on all of them or not
        # at all (no look at a part of them, so no stopping when the interval happens to clear)
        entry["last_seed"] = int(last)
        registered = set(range(first, int(last) + 1))
        short = [f"{e} ({len(set(picked.get(e, ({}, []))[1]))} of {len(registered)})"
                 for e in (cond, ref) if e and set(picked.get(e, ({}, []))[1]) != registered]
        if short:
            why = f"not every registered seed {first}-{last} is in the data: {', '.join(short)}"
            stops = [(e, s, v) for (e, s), v in sorted((stopped or {}).items())
                     if e in (cond, ref) and s in registered]
            if stops:
                # the runs that stopped (measures.py --stopped), with the first one's error
                why += ("; stopped: " + ", ".join(f"{e} seed {s} at step {v['step']}" for e, s, v in stops)
                        + f" ({stops[0][2]['error'][:160]}...)")
            entry.update(verdict="not run", why=why)
            return entry
    short = [e for e in (cond, ref) if e and len(picked.get(e, ({}, []))[1]) < 2]
    if short:
        entry.update(verdict="not run", why=f"fewer than 2 seeds from seed {first} of "
                     f"{', '.join(short)} in the data")
        return entry
    pre = claim.get("precondition")
    if pre is not None:
        # what the claim presupposes (e.g. that stiff cells proliferate), decided as a value
        # claim on the same seeds: unless it is reproduced, the claim is not testable
        pre_cond = ensemble_name(pre.get("condition", claim["condition"]), size)
        have = picked.get(pre_cond) or (verdicts.seeds_from(table, seeds, pre_cond, first, last)
                                        if pre_cond in table else ({}, []))
        vals = have[0].get(pre["measure"])
        if not vals or len(vals) < 2 or not all(math.isfinite(v) for v in vals):
            entry.update(verdict="not testable", why=f"its precondition ({pre['measure']} of "
                         f"{pre_cond}) was not measured", precondition={"verdict": "not measured"})
            return entry
        iv = verdicts.mean_interval(vals, level)
        pv = verdicts.verdict(iv, pre["threshold"], pre["side"])
        entry["precondition"] = {"measure": pre["measure"], "condition": pre_cond, "side": pre["side"],
                                 "threshold": pre["threshold"], "effect": iv.effect, "lo": iv.lo,
                                 "hi": iv.hi, "verdict": pv, "why": pre["why"]}
        if pv != "reproduced":
            entry.update(verdict="not testable", why=f"{pre['why']}: {pre['measure']} "
                         f"{iv.effect:.3g} [{iv.lo:.3g}, {iv.hi:.3g}] is not {pre['side']} {pre['threshold']:g}")
            return entry
    m = claim["measure"]
    wanted = [(cond, m)] + ([(ref, m)] if ref else []) + \
        ([(cond, control["measure"])] if control["kind"] == "measure" else [])
    absent = [f"{mm} of {e}" for e, mm in wanted if not picked[e][0].get(mm)]
    if absent:
        entry.update(verdict="not measured", why=f"the data have no {', '.join(absent)}")
        return entry
    paired = claim.get("pairing") == "seed"
    if paired and ref:
        # the seeds both conditions have, in the same order: seed s of one against seed s of the other
        common = sorted(set(picked[cond][1]) & set(picked[ref][1]))
        for e in (cond, ref):
            pos = {sd: k for k, sd in enumerate(picked[e][1])}
            picked[e] = ({mm: [v[pos[sd]] for sd in common] for mm, v in picked[e][0].items()}, common)
    values = picked[cond][0][m]
    reference = picked[ref][0][m] if ref else None
    if any(not math.isfinite(v) for v in values + (reference or [])):
        entry.update(verdict="not measured", why="a seed has no value of the measure (no such cells)")
        return entry
    c_short = None

    def lacks_registered(have):
        """Why a control condition's seeds (`have`) are not the registered ones, or None."""
        if set(have[1]) == set(range(first, int(last) + 1)):
            return None
        return (f"not every registered seed {first}-{last} of {c_cond} is in the data "
                f"({len(set(have[1]))} of {int(last) - first + 1})")
    if control["kind"] == "swapped":
        if ref is None:
            raise SystemExit(f"verdicts_report: claim {claim['id']}: a swapped control needs a reference")
        c_values, c_ref = reference, values
    elif control["kind"] == "measure":
        c_values, c_ref = picked[cond][0][control["measure"]], reference
    elif control["kind"] == "condition":
        have = picked.get(c_cond, ({}, []))
        c_values, c_ref = (have[0].get(m) if len(have[1]) >= 2 else None), reference
        if size in claim.get("seeds", {}) and (c_short := lacks_registered(have)):
            # seeds a registration gave the claim itself (rules-paper.json): the control too is
            # run on all of them or not at all. (rules-v2.json's controls used their own
            # condition's registered seeds: pf-tail-tumour's claim names 13-48, its one-type
            # control ran 13-32 with the friction scene's conditions.)
            c_values = None
        if paired and ref and c_values is not None:
            # paired with the reference seed by seed: the control needs every one of its seeds
            pos = {sd: k for k, sd in enumerate(have[1])}
            c_values = [c_values[pos[sd]] for sd in picked[ref][1]] if all(
                sd in pos for sd in picked[ref][1]) else None
    elif control["kind"] == "twin":
        # the claim's condition against its twin (the same placements, another division
        # stream), seed by seed on the claim's seeds: the same physics on both sides, with the
        # claim's own pairing, so the paired test's noise alone must not pass
        if not (paired and ref):
            raise SystemExit(f"verdicts_report: claim {claim['id']}: a 'twin' control needs a claim "
                             "paired by seed with a reference")
        have = picked.get(c_cond, ({}, []))
        pos = {sd: k for k, sd in enumerate(have[1])}
        if last is not None and (c_short := lacks_registered(have)):
            c_values, c_ref = None, None
        elif have[0].get(m) and all(sd in pos for sd in picked[cond][1]):
            c_values, c_ref = values, [have[0][m][pos[sd]] for sd in picked[cond][1]]
        else:
            c_values, c_ref = None, None
    elif control["kind"] == "aa":
        # the same condition against itself on disjoint seeds: [first_seed, split) against
        # [split, ...), independent, with the claim's effect: the noise alone must not pass
        # "half": the first half of the registered seeds against the second
        split = (first + (int(last) - first + 1) // 2) if control["split"] == "half" else int(control["split"])
        own = verdicts.seeds_from(table, seeds, cond, first, last)
        early = [v for v, sd in zip(own[0][m], own[1]) if sd < split]
        late = [v for v, sd in zip(own[0][m], own[1]) if sd >= split]
        c_values, c_ref = (late, early) if len(early) >= 2 and len(late) >= 2 else (None, None)
        if claim["effect"] == "value":
            raise SystemExit(f"verdicts_report: claim {claim['id']}: an 'aa' control needs a two-condition claim")
    else:
        raise SystemExit(f"verdicts_report: claim {claim['id']}: unknown control kind {control['kind']!r}")
    usable = c_values is not None and all(math.isfinite(v) for v in c_values + (c_ref or []))
    aa = control["kind"] == "aa"
    out = verdicts.decide(values, claim["threshold"], claim["side"],
                          control=c_values if usable and not aa else None, reference=reference,
                          control_reference=c_ref, level=level,
                          relative=claim["effect"] == "relative", paired=paired and ref is not None)
    if usable and aa:
        iv = (verdicts.relative_interval if claim["effect"] == "relative" else verdicts.difference_interval)(
            c_values, c_ref, level)
        out["control"] = {"seeds": iv.n, "effect": iv.effect, "lo": iv.lo, "hi": iv.hi,
                          "verdict": verdicts.verdict(iv, claim["threshold"], claim["side"]),
                          "split": split}
        out["control_ok"] = verdicts.control_ok(out["control"]["verdict"])
    entry["pairing"] = ("seed" if paired else "independent") if ref else "one condition"
    entry.update(out)
    entry["seeds_of"] = {cond: picked[cond][1], **({ref: picked[ref][1]} if ref else {})}
    if not usable:
        why = (f"fewer than 2 seeds of {cond} on each side of seed {split}" if aa and c_values is None
               else c_short if c_short else f"no seeds from seed {first} of {c_cond} in the data" if c_values is None
               else "a seed of the control has no value of the measure")
        entry["control"] = {"verdict": "not run", "why_not": why}
        entry["control_ok"] = False
    else:
        if c_cond:
            entry["seeds_of"][c_cond] = picked[c_cond][1]
            entry["control"]["condition"] = c_cond
    entry["control"]["kind"] = control["kind"]
    entry["control"]["why"] = control["why"]
    if control["kind"] == "measure":
        entry["control"]["measure"] = control["measure"]
    return entry


def plain(x):
    """The summary as strict JSON: an infinite number of seeds needed is null."""
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, list):
        return [plain(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def fmt(x):
    if isinstance(x, float) and math.isinf(x):
        return "more than 1000"
    return f"{x:.3g}" if isinstance(x, float) else str(x)


def page(summary, size):
    title = summary.get("title") or f"The paper's claims over seeds ({size} size)"
    fixed = summary.get("fixed") or "fixed before the runs"
    lines = [f"# {title}", "",
             f"Written by `tools/report/verdicts_report.py --size {size}` from `{summary['data']}` "
             f"(one row per run: `tools/report/measures.py` on the ensembles of "
             f"`tools/report/ensemble.py`) under the rules of `{summary['rules']}`, {fixed}. "
             f"Each effect has its {summary['level']:.0%} interval over the seeds; a claim is reproduced "
             "when the interval lies wholly on the paper's side of the threshold. A claim counts "
             "as decided only when its control, a case where it must fail, comes out not "
             "reproduced.", "",
             "| claim: id, the paper | measure, effect | seeds | effect [95% interval] | threshold "
             "| verdict | control | control's verdict |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in summary["claims"]:
        if "lo" not in c:
            lines.append(f"| `{c['id']}`: {c['paper']} | {c['measure']} | - | - | - | {c['verdict']}: {c['why']} | - | - |")
            continue
        effect = {"relative": "relative difference", "difference": "difference"}.get(c["effect_kind"], "value")
        rel = f" of {c['condition']} against {c['reference']}" if c.get("reference") else f" in {c['condition']}"
        needed = c.get("seeds_needed")
        toward = "reproduced" if (c["effect"] > c["threshold"]) == (c["side"] == "above") else "not reproduced"
        verdict = c["verdict"] + ((f" (about {needed} seeds would decide it, as {toward} if the effect "
                                   "stays where it is)" if needed is not None
                                   and math.isfinite(needed) else " (the effect sits on the "
                                   "threshold: more than 1000 seeds would be needed)")
                                  if c["verdict"] == "inconclusive" else "")
        ctl = c["control"]
        ok = "" if c["control_ok"] else " (so the claim's test does not decide)"
        shown = (f"{ctl['verdict']} {fmt(ctl['effect'])} [{fmt(ctl['lo'])}, {fmt(ctl['hi'])}]"
                 if "lo" in ctl else f"{ctl['verdict']}: {ctl['why_not']}")
        seeds = f"{c['seeds']} (from seed {c['first_seed']})" if c["first_seed"] > 1 else f"{c['seeds']}"
        lines.append(f"| `{c['id']}`: {c['paper']} | {c['measure']}, {effect}{rel} | {seeds} | "
                     f"{fmt(c['effect'])} [{fmt(c['lo'])}, {fmt(c['hi'])}] | {c['side']} "
                     f"{fmt(c['threshold'])} | {verdict} | {ctl['why']} | {shown}{ok} |")
    decided = [c for c in summary["claims"] if c.get("control_ok") and c["verdict"] in ("reproduced", "not reproduced")]
    lines += ["", f"Decided (reproduced or not, by a test whose control came out not reproduced): "
              f"{len(decided)} of {len(summary['claims'])} claims; of those reproduced: "
              f"{sum(c['verdict'] == 'reproduced' for c in decided)}; not testable (a precondition "
              f"of the claim does not hold): {sum(c['verdict'] == 'not testable' for c in summary['claims'])}. "
              f"At the level of {summary['level']:.0%} per claim, about "
              f"{len(summary['claims']) * (1 - summary['level']) / 2:.1f} of the {len(summary['claims'])} "
              f"claims could come out reproduced with no effect at all (one-sided, each). "
              f"CPU time of the runs: "
              f"{summary['cpu_s'] / 60:.1f} min.", ""]
    weak = [c for c in summary["claims"] if c.get("why_seeds", "").endswith(verdicts.NO_TEST)]
    if weak:
        lines += [f"Registered as no test at their seeds ({len(weak)} of {len(summary['claims'])}: "
                  "the design check of the pilot, before the runs, found that at their seeds they "
                  "cannot decide or their control cannot fail with 80% power; their verdicts stand "
                  "as the rule gives them, but a referee should read them as such): "
                  + "; ".join(f"{c['id']} ({c['verdict']}; {c['why_seeds']})" for c in weak) + ".", ""]
    return "\n".join(lines)


def main(argv=None):
    io = verdicts.report_inputs(argv, __doc__, ROOT, "rules.json", "{size}.json", "VERDICTS-{size}.md")
    rules, table, seeds = io["rules"], io["table"], io["seeds"]
    summary = {"size": io["size"], "rules": io["rules_name"], "data": io["data_name"],
               "level": rules["level"], **{k: rules[k] for k in ("title", "fixed") if k in rules},
               "cpu_s": sum(sum(m["cpu_s"]) for m in table.values()),
               "claims": [judge(c, table, seeds, io["size"], rules["level"],
                                rules, io["stopped"])
                          for c in rules["claims"]]}
    out_json, out_page = io["json"], io["page"]
    out_json.write_text(json.dumps(plain(summary), indent=1, allow_nan=False) + "\n")
    out_page.write_text(page(summary, io["size"]))
    for c in summary["claims"]:
        print(f"{c['id']}: {c['verdict']}" + (f" (control: {c['control']['verdict']})" if "control" in c else ""))
    print(f"verdicts_report: wrote {out_json} and {out_page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
