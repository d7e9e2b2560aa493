#!/usr/bin/python3
"""coverage.py -- 70-coverage's report: line and branch coverage per file from gcovr's JSON, every line not
covered with the reason it cannot be reached here, and the verdict against the floors.

Usage: coverage.py GCOVR_JSON REASONS_FILE MIN_LINES MIN_BRANCHES [NOTE...]
REASONS_FILE holds one reason a line: "path | regex | reason"; the regex is matched (re.search)
against the source line, so a reason follows its line when code moves. NOTEs (files left out, and
why) are printed with the report. Exits 1 when lines or branches fall below the floors, or a line
that is not covered has no reason.
"""
import json
import re
import sys


def load_reasons(path):
    reasons = []
    with open(path, encoding="utf-8") as f:
        for n, raw in enumerate(f, 1):
            line = raw.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = [p.strip() for p in line.split(" | ", 2)]
            if len(parts) != 3:
                sys.exit(f"{path}:{n}: want 'path | regex | reason'")
            reasons.append((parts[0], re.compile(parts[1]), parts[2]))
    return reasons


def reason_for(reasons, path, text):
    for p, rx, why in reasons:
        if p == path and rx.search(text):
            return why
    return None


def pct(a, b):
    return 100.0 * a / b if b else 100.0


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    report, reasons_path = sys.argv[1], sys.argv[2]
    min_lines, min_branches = float(sys.argv[3]), float(sys.argv[4])
    notes = sys.argv[5:]
    with open(report, encoding="utf-8") as f:
        data = json.load(f)
    reasons = load_reasons(reasons_path)
    rows, missed, partial = [], [], []
    tl = cl = tb = cb = 0
    for f in sorted(data["files"], key=lambda f: f["file"]):
        path = f["file"]
        with open(path, encoding="utf-8") as src:
            text = src.read().split("\n")
        nl = ncl = nb = ncb = 0
        for ln in f["lines"]:
            if ln["gcovr/noncode"] or ln["gcovr/excluded"]:
                continue
            no = ln["line_number"]
            code = text[no - 1].strip() if no <= len(text) else ""
            nl += 1
            if ln["count"] > 0:
                ncl += 1
            else:
                why = reason_for(reasons, path, code)
                missed.append((path, no, code, why))
            br = ln["branches"]
            taken = sum(1 for b in br if b["count"] > 0)
            nb += len(br)
            ncb += taken
            if taken < len(br) and ln["count"] > 0:
                partial.append((path, no, taken, len(br), code, reason_for(reasons, path, code)))
        rows.append((path, ncl, nl, ncb, nb))
        tl, cl, tb, cb = tl + nl, cl + ncl, tb + nb, cb + ncb

    print(f"{'file':<26} {'lines':>15} {'branches':>16}")
    for path, ncl, nl, ncb, nb in rows:
        print(f"{path:<26} {ncl:>5}/{nl:<5} {pct(ncl, nl):5.1f}% {ncb:>5}/{nb:<5} {pct(ncb, nb):5.1f}%")
    print(f"{'total':<26} {cl:>5}/{tl:<5} {pct(cl, tl):5.1f}% {cb:>5}/{tb:<5} {pct(cb, tb):5.1f}%")
    for n in notes:
        print(f"left out: {n}")

    unexplained = [m for m in missed if m[3] is None]
    print(f"\nlines not covered: {len(missed)}")
    for path, no, code, why in missed:
        print(f"  {path}:{no}: {code}")
        print(f"      {why if why else 'NO REASON: cover it with a test, or give the reason in ' + reasons_path}")
    print(f"\nlines with a branch never taken: {len(partial)} ({tb - cb} branches)")
    for path, no, taken, nbr, code, why in partial:
        print(f"  {path}:{no}: {taken}/{nbr}: {code}")
        if why:
            print(f"      {why}")

    ok = True
    if pct(cl, tl) < min_lines:
        print(f"FAIL: {pct(cl, tl):.1f}% of lines covered, the floor is {min_lines:g}%")
        ok = False
    if pct(cb, tb) < min_branches:
        print(f"FAIL: {pct(cb, tb):.1f}% of branches taken, the floor is {min_branches:g}%")
        ok = False
    if unexplained:
        print(f"FAIL: {len(unexplained)} lines not covered and no reason known")
        ok = False
    print(f"coverage: lines {pct(cl, tl):.1f}% (floor {min_lines:g}%), branches {pct(cb, tb):.1f}% "
          f"(floor {min_branches:g}%): {'ok' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
