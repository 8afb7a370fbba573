#!/usr/bin/env python3
"""How well `inertc-sim --errors thesis` reproduces the findings of Challstrom (1982).

For each seed: simulate the Arizona course with the ALL96 study, adjust it with inertc, and
compare the 96 test adjustments with the thesis' Appendix 1 (tests/data/appendix1.txt) and
Appendix 2, table 1, and Table 3. Prints one line per seed and exits non-zero when a target
of data/README.md ("The thesis error model") is missed:

  - correlation of log(variance of unit weight) over the 96 schemes with Appendix 1 >= 0.95;
  - all 96 schemes rejected by the chi-square test;
  - the group-1 signature of Appendix 2 in the -AA column: A:B and A:D rejected (probability
    of rejection >= 0.9), A:C and B:D not (< 0.5) -- a scale that differs by direction;
  - every scheme's minimum length relative accuracy from shifts within the thesis' range,
    1:10,070 to 1:28,258, widened by the factor --ratio-slack (default 1.5) each way;
  - the shifts of the 15 best schemes beyond 3 sigma (Table 3: "all shifts exceed the
    3-sigma level"): at least 13 of 15.

Usage: thesis_calibration.py BUILD_DIR [--seeds 1981 1 2 3 4] [--error KEY=VALUE ...]
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
APPENDIX1 = os.path.join(HERE, "..", "data", "appendix1.txt")
THESIS_RATIO_RANGE = (10070.0, 28258.0)


def appendix1():
    table = {}
    with open(APPENDIX1) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            _, code, _, variance = line.split()
            table[code] = float(variance)
    return table


def pearson(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    return sxy / math.sqrt(sxx * syy)


ROW = re.compile(
    r"^\s+\d+ (\w{3})\s+\d+\s+\d+\s+[\d.]+\s+([\d.]+)\s+(ACCEPTED|REJECTED)\s+1:([\d,]+)\s+(-?[\d.]+)\s+([\d.]+)\s")


def study(build, seed, errors, workdir):
    deck = os.path.join(workdir, f"deck{seed}.dat")
    sim = [os.path.join(build, "inertc-sim"), "--course", "arizona", "--errors", "thesis",
           "--truth-scheme", "DDD", "--seed", str(seed), "--study", "ALL96"]
    for e in errors:
        sim += ["--error", e]
    with open(deck, "w") as out:
        subprocess.run(sim, stdout=out, check=True)
    js = os.path.join(workdir, f"deck{seed}.json")
    env = dict(os.environ, SOURCE_DATE_EPOCH="0")
    listing = subprocess.run([os.path.join(build, "inertc"), deck, "--json", js],
                             capture_output=True, text=True, env=env).stdout
    rows = {}
    in_table = False
    for line in listing.splitlines():
        if line.startswith("11. ALLOCATION STUDY"):
            in_table = True
        elif in_table and line.startswith(" F-TEST"):
            break
        elif in_table:
            m = ROW.match(line)
            if m:
                rows[m.group(1)] = dict(variance=float(m.group(2)), rejected=m.group(3) == "REJECTED",
                                        ratio=float(m.group(4).replace(",", "")),
                                        shift=abs(float(m.group(5))), three_sigma=float(m.group(6)))
    with open(js) as f:
        tests = {(t["fine"], t["coarse"]): t["probability"] for t in json.load(f)["study"]["f_tests"]}
    return rows, tests


def evaluate(rows, tests, slack):
    thesis = appendix1()
    codes = sorted(thesis)
    corr = pearson([math.log(rows[c]["variance"]) for c in codes], [math.log(thesis[c]) for c in codes])
    rejected = sum(rows[c]["rejected"] for c in codes)
    signature = {k: tests.get((f, c)) for k, (f, c) in
                 {"A:B": ("AAA", "BAA"), "A:C": ("AAA", "CAA"), "A:D": ("AAA", "DAA"),
                  "B:D": ("BAA", "DAA")}.items()}
    ratios = [rows[c]["ratio"] for c in codes]
    best = sorted(codes, key=lambda c: -rows[c]["ratio"])[:15]
    beyond = sum(rows[c]["shift"] > rows[c]["three_sigma"] for c in best)
    lo, hi = THESIS_RATIO_RANGE
    checks = {
        "correlation": corr >= 0.95,
        "chi_square": rejected == 96,
        "signature": all(v is not None for v in signature.values())
        and signature["A:B"] >= 0.9 and signature["A:D"] >= 0.9
        and signature["A:C"] < 0.5 and signature["B:D"] < 0.5,
        "ratios": min(ratios) >= lo / slack and max(ratios) <= hi * slack,
        "shifts": beyond >= 13,
    }
    return dict(correlation=corr, rejected=rejected, signature=signature,
                ratio_min=min(ratios), ratio_max=max(ratios), beyond_3sigma=beyond,
                checks=checks)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1981, 1, 2, 3, 4])
    parser.add_argument("--error", action="append", default=[])
    parser.add_argument("--ratio-slack", type=float, default=1.5)
    args = parser.parse_args()
    ok = True
    with tempfile.TemporaryDirectory() as work:
        for seed in args.seeds:
            rows, tests = study(args.build, seed, args.error, work)
            r = evaluate(rows, tests, args.ratio_slack)
            sig = " ".join(f"{k} {v:.3f}" for k, v in r["signature"].items())
            failed = [k for k, v in r["checks"].items() if not v]
            print(f"seed {seed}: corr(log var) {r['correlation']:.3f}, chi-square rejected "
                  f"{r['rejected']}/96, {sig}, min ratios 1:{r['ratio_min']:,.0f}-1:{r['ratio_max']:,.0f}, "
                  f"best 15 beyond 3 sigma {r['beyond_3sigma']}: "
                  + ("all targets met" if not failed else "MISSED " + " ".join(failed)))
            ok = ok and not failed
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
