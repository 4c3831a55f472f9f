#!/usr/bin/env python3
"""Extract the WHRAILA1 contact-geometry table (thesis Appendix C) from the OCR'd thesis text.

Usage: tools/extract_contact_table.py THESIS.txt OUTPUT.txt

Writes the resource file (comment header + 241 rows, columns as printed) and prints a report of
every check to stdout. Exits non-zero when a structural check fails (row count, row numbering, the
XW grid), because then the OCR text is not the table the resource describes. Mirror-symmetry
departures are data, not OCR damage: they are reported and kept as printed (see the header this
script writes for the reasoning).

python3 standard library only.
"""

import re
import sys

COLUMNS = ["I", "XW", "RR", "YR", "RL", "YL", "MR", "ML", "WR"]
HEADER_WORDS = ["I", "XW (IN)", "RR (IN)", "YR (IN)", "RL (IN)", "YL (IN)",
                "MR (RAD)", "ML (RAD)", "WR (RAD)"]
EXPECTED_ROWS = 241
XW_FIRST, XW_STEP = -1.2, 0.01
# Print resolution of each column (half a unit of the last printed digit, for each of the two
# values compared, gives the tolerance of a symmetry check).
DECIMALS = {"XW": 3, "RR": 5, "YR": 5, "RL": 5, "YL": 5, "MR": 5, "ML": 5, "WR": 6}

ROW_RE = re.compile(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$")


def table_lines(text):
    """Lines of Appendix C up to the legend that follows the table."""
    lines = text.splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.strip() == "Appendix C")
    except StopIteration:
        sys.exit("no 'Appendix C' heading in the thesis text")
    out = []
    for number, line in enumerate(lines[start + 1:], start=start + 2):
        if line.strip().startswith("XW = lateral displacement"):
            break
        out.append((number, line))
    return out


def parse(lines, report, mislabels, headers):
    rows, texts = [], []
    for number, line in lines:
        cells = [c.strip() for c in line.split("\t")] if "\t" in line else None
        if cells and cells[0] == "I":
            headers.append(len(rows))
            if cells != HEADER_WORDS:
                wrong = [f"column {k + 1} '{got}' (should be '{want}')"
                         for k, (got, want) in enumerate(zip(cells, HEADER_WORDS)) if got != want]
                mislabels.append((number, len(rows), ", ".join(wrong)))
            continue
        m = ROW_RE.match(line)
        if not m:
            if line.strip():
                report.append(f"thesis line {number}: ignored non-table text {line.strip()!r}")
            continue
        values = [int(m.group(1))] + [float(g) for g in m.groups()[1:]]
        rows.append(values)
        texts.append(list(m.groups()))
    return rows, texts


def check_mislabels(mislabels, headers, rows, failures, report):
    """A mislabelled header is a typo when the rows under it pass the check of the column it
    should name: here the last column must be WR, odd in XW against its mirror row."""
    n = len(rows)
    for number, first, wrong in mislabels:
        last = next((h for h in headers if h > first), n)
        under = range(rows[first][0], rows[last - 1][0] + 1)
        bad_wr = [f for f in failures if f[2] == "WR" and (f[0] in under or f[1] in under)]
        verdict = ("they pass the WR mirror check (WR(i) = -WR(%d-i)), so the label is a typo and "
                   "the column is read as WR" % (n + 1)) if not bad_wr else \
            "they FAIL the WR mirror check: inspect by hand"
        report.append(f"thesis line {number}: the repeated column header above rows "
                      f"{under.start}-{under.stop - 1} mislabels {wrong}; {verdict}")


def check_grid(rows, report):
    ok = True
    if len(rows) != EXPECTED_ROWS:
        report.append(f"FAIL: {len(rows)} rows, expected {EXPECTED_ROWS}")
        ok = False
    for k, row in enumerate(rows):
        if row[0] != k + 1:
            report.append(f"FAIL: row {k + 1} is numbered {row[0]}")
            ok = False
        want = round(XW_FIRST + XW_STEP * k, 3)
        if abs(row[1] - want) > 1e-9:
            report.append(f"FAIL: row {row[0]} XW = {row[1]}, expected {want:.3f}")
            ok = False
    for a, b in zip(rows, rows[1:]):
        if not b[1] > a[1]:
            report.append(f"FAIL: XW not strictly increasing at row {b[0]}")
            ok = False
    if ok:
        report.append(f"grid: {len(rows)} rows, I = 1..{len(rows)}, XW = -1.200..1.200 in steps "
                      "of 0.010 in, strictly increasing")
    return ok


def find_jumps(rows):
    """Where the contact point jumps (a two-point contact in WHRAILA1's terms): the features an
    interpolation must not smooth over, reported so a reader of the resource knows where they are."""
    idx = {name: k for k, name in enumerate(COLUMNS)}
    out = []
    for a, b in zip(rows, rows[1:]):
        for angle, radius in (("MR", "RR"), ("ML", "RL")):
            d_angle = b[idx[angle]] - a[idx[angle]]
            d_radius = b[idx[radius]] - a[idx[radius]]
            if abs(d_angle) > 0.3:  # tread angles are ~0.05 rad, flange angles > 0.3 rad
                out.append(f"jump between XW = {a[1]:.3f} and {b[1]:.3f} in: {angle} "
                           f"{a[idx[angle]]:.5f} -> {b[idx[angle]]:.5f} rad, {radius} "
                           f"{a[idx[radius]]:.5f} -> {b[idx[radius]]:.5f} in")
    for angle in ("MR", "ML"):
        k = max(range(len(rows)), key=lambda r: rows[r][idx[angle]])
        out.append(f"largest {angle} = {rows[k][idx[angle]]:.5f} rad at XW = {rows[k][1]:.3f} in "
                   "(beyond it the contact angle falls again as the flange climbs)")
    return out


def check_symmetry(rows):
    """Row i against row n+1-i: RR<->RL, YR<->YL, MR<->ML, WR -> -WR, XW -> -XW."""
    idx = {name: k for k, name in enumerate(COLUMNS)}
    pairs = [("XW", "XW", -1), ("RR", "RL", 1), ("YR", "YL", 1), ("MR", "ML", 1), ("WR", "WR", -1)]
    n = len(rows)
    failures = []
    for i in range(n // 2 + 1):
        a, b = rows[i], rows[n - 1 - i]
        for left, right, sign in pairs:
            tol = 10.0 ** -DECIMALS[left] + 1e-12  # two values, each rounded by half a unit
            for p, q in ((left, right), (right, left)) if left != right else ((left, right),):
                d = a[idx[p]] - sign * b[idx[q]]
                if abs(d) > tol:
                    failures.append((a[0], b[0], p, q, a[idx[p]], b[idx[q]], d))
    return failures


HEADER = """\
# WHRAILA1 wheel/rail contact geometry: AAR Wide Flange wheel contour on 132 RE rail, full size.
#
# Source: thesis "Analytical and Experimental Investigation of a 1/5 Scale Rail Vehicle
# Simulator" (Virginia Tech, 1989), Appendix C "Lookup Table"; computed by the program WHRAILA1
# of Cooperrider et al. (1975). This is the file NLINMOD reads as 'LKUP'. Extracted from the OCR'd
# thesis text by tools/extract_contact_table.py; values are exactly as printed.
#
# Columns (whitespace-separated, one row per lateral position):
#   I   row number
#   XW  wheelset lateral displacement, in (positive towards the LEFT flange: RL grows)
#   RR  rolling radius of the right wheel, in
#   YR  height of the right rail at the contact point, in
#   RL  rolling radius of the left wheel, in
#   YL  height of the left rail at the contact point, in
#   MR  contact angle, right wheel on right rail, rad
#   ML  contact angle, left wheel on left rail, rad
#   WR  wheelset roll angle, rad
#
# Fixes made while extracting:
{fixes}
#
# Checks (tools/extract_contact_table.py):
{checks}
#
# Mirror symmetry (row i against row {mirror}-i with RR<->RL, YR<->YL, MR<->ML, WR negated), beyond
# print rounding (1e-5, 1e-6 for WR):
{symmetry}
#
# Every departure is a rolling radius (RR/RL), about 0.0005 in (one table step's change of
# radius), next to a row where the rail height on that side hops between 7.12190 and 7.12219 in:
# WHRAILA1's contact search on a discretised profile switches contact point there, and the radius
# takes a double step (0.001 in) in the interval beside the switch. The two sides of this
# symmetric problem put that double step in neighbouring intervals. The rail heights, contact and
# roll angles at those rows are symmetric. So the departures are WHRAILA1 discretisation noise,
# not OCR damage (a misread digit would not follow this pattern four times).
#
# What this file keeps: the printed values, departures included. They are the numbers NLINMOD ran
# on, and which side is "right" cannot be decided without WHRAILA1's profile data. Code that needs
# an exactly symmetric geometry symmetrises on load and says so (rrw::TableGeometry does in its
# corrected mode, averaging each row with its mirror: error at most half a departure, 0.00026 in
# full size, 1.3e-6 m at model scale).
#
# I  XW  RR  YR  RL  YL  MR  ML  WR
"""


def describe_symmetry(failures, texts):
    if not failures:
        return ["#   none: every row matches its mirror row within print rounding."]
    out = []
    seen = set()
    for i, j, p, q, va, vb, d in failures:
        key = (min(i, j), max(i, j), tuple(sorted((p, q))))
        if key in seen:
            continue
        seen.add(key)
        ta, tb = texts[i - 1][COLUMNS.index(p)], texts[j - 1][COLUMNS.index(q)]
        out.append(f"#   row {i} {p} = {ta} vs row {j} {q} = {tb} (difference {d:+.5f} in)")
    return out


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    with open(argv[1], encoding="utf-8") as f:
        text = f.read()
    report, mislabels, headers = [], [], []
    rows, texts = parse(table_lines(text), report, mislabels, headers)
    grid_ok = check_grid(rows, report)
    failures = check_symmetry(rows)
    check_mislabels(mislabels, headers, rows, failures, report)
    report.extend(find_jumps(rows))
    fixes = [r for r in report if r.startswith("thesis line")]
    n = len(rows)
    symmetry_lines = describe_symmetry(failures, texts)

    checks = [f"#   {r}" for r in report if not r.startswith("thesis line")]
    header = HEADER.format(
        fixes="\n".join(f"#   {f}" for f in fixes) if fixes else "#   none",
        checks="\n".join(checks),
        mirror=n + 1,
        symmetry="\n".join(symmetry_lines))
    widths = [3, 7, 9, 8, 9, 8, 8, 8, 10]
    with open(argv[2], "w", encoding="utf-8") as out:
        out.write(header)
        for t, row in zip(texts, rows):
            cells = [str(row[0])] + t[1:]
            out.write(" ".join(c.rjust(w) for c, w in zip(cells, widths)).rstrip() + "\n")

    for line in report:
        print(line)
    print(f"mirror symmetry departures beyond print rounding: {len(failures)}")
    for line in symmetry_lines:
        print(line[1:].strip())
    return 0 if grid_ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
