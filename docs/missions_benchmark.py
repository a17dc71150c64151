#!/usr/bin/env python3
"""Coverage by time under one set of vehicle limits (docs/missions.md section 8).

Every pattern is made drivable by `ldc drive` (turn radius R, vmax = 1 m/s,
amax = 0.5 m/s^2, alat = 0.5 m/s^2) and measured by `ldc coverage --time`
with a sensor of radius r: the golden billiard, the lawnmower
(boustrophedon) and the square spiral in a 20 m x 20 m field, and the
billiard and the boustrophedon of the floor plans in docs/maps (1 m cells).
The lawnmower is planned for the vehicle (`ldc baseline --turn-radius R`:
its passes in an order whose neighbours are at least 2R apart, docs/missions.md
section 10). A pattern whose turns stop fitting ends at the corner before
(`ldc drive --truncate`).

    cargo build --release --bin ldc
    python3 docs/missions_benchmark.py [path/to/ldc]   # prints the README's table

Only the Python standard library is used.
"""

import json
import os
import subprocess
import sys
import tempfile

LDC = sys.argv[1] if len(sys.argv) > 1 else "target/release/ldc"
LIMITS = ["--vmax", "1", "--amax", "0.5", "--alat", "0.5"]
TIMES = [100, 200, 400, 800, 1600]


def ldc(*args):
    r = subprocess.run([LDC, "--quiet", *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr.strip()


def scaled_spiral(radius, side, out):
    """The unit-square spiral planned for radius / side, scaled to the field."""
    code, text, err = ldc("baseline", "--pattern", "spiral", "--radius", str(radius / side))
    assert code == 0, err
    lines = text.splitlines()
    rows = ["s,x1,x2"]
    for l in lines[1:]:
        s, _, _, x1, x2 = (float(v) for v in l.split(","))
        rows.append(f"{s * side!r},{x1 * side!r},{x2 * side!r}")
    with open(out, "w") as f:
        f.write("\n".join(rows) + "\n")


def timed_row(label, pattern, poly, domain, r, turn, work):
    timed = os.path.join(work, "timed.csv")
    code, text, err = ldc("drive", "--input", poly, "--turn-radius", str(turn), *LIMITS, "--domain", domain, "--truncate")
    if code != 0:
        why = err.split("; ")[-1] if "largest" in err else err
        return f"| {label} | {pattern} | {turn} | turns do not fit ({why}) | | | | | | |"
    with open(timed, "w") as f:
        f.write(text)
    notes = dict(l[2:].split(" = ", 1) for l in text.splitlines() if l.startswith("# "))
    code, rep, err = ldc("coverage", "--input", timed, "--radius", str(r), "--domain", domain,
                         "--time", ",".join(str(t) for t in TIMES))
    assert code == 0, err
    rep = json.loads(rep)
    p = [c["fraction"] for c in rep["coverage_by_time"]]
    total = float(notes["time"])
    length = float(notes["length"])
    cells = " | ".join(f"{x:.3f}" for x in p)
    return f"| {label} | {pattern} | {turn} | {cells} | {total:.0f} | {length:.0f} |"


def main():
    work = tempfile.mkdtemp()
    field = os.path.join(work, "field.txt")
    with open(field, "w") as f:
        f.write(("." * 20 + "\n") * 20)
    head = "| field | pattern | R | " + " | ".join(f"P({t} s)" for t in TIMES) + " | time (s) | length (m) |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    r = 0.5
    grid = f"grid:{field}"
    bil = os.path.join(work, "billiard.csv")
    lm = os.path.join(work, "lawnmower.csv")
    sp = os.path.join(work, "spiral.csv")
    code, text, err = ldc("curve", "--space", grid, "--length", "1600", "--polyline")
    assert code == 0, err
    open(bil, "w").write(text)
    scaled_spiral(r, 20.0, sp)
    for turn in [0.4, 1.0]:
        code, text, err = ldc("baseline", "--pattern", "boustrophedon", "--domain", grid, "--radius", str(r),
                              "--turn-radius", str(turn))
        assert code == 0, err
        open(lm, "w").write(text)
        for name, poly in [("golden billiard", bil), ("lawnmower", lm), ("spiral", sp)]:
            print(timed_row("20 m field, r = 0.5", name, poly, grid, r, turn, work))
    for plan in ["pillars", "office"]:
        m = f"grid:docs/maps/{plan}.txt"
        pb = os.path.join(work, f"{plan}-billiard.csv")
        pp = os.path.join(work, f"{plan}-plan.csv")
        code, text, err = ldc("curve", "--space", m, "--length", "4000", "--polyline")
        assert code == 0, err
        open(pb, "w").write(text)
        code, text, err = ldc("baseline", "--pattern", "boustrophedon", "--domain", m, "--radius", "1")
        assert code == 0, err
        open(pp, "w").write(text)
        for name, poly in [("billiard", pb), ("boustrophedon", pp)]:
            print(timed_row(f"{plan}, r = 1", name, poly, m, 1.0, 0.4, work))


if __name__ == "__main__":
    main()
