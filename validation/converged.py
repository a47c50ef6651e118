#!/usr/bin/python3
"""Convergence through remeshes and impacts (issue 19): runs every study of the shipped valve
cases and writes their figures into validation/README.md, between the lines
'<!-- converged.py: begin -->' and '<!-- converged.py: end -->' (nothing else is touched).

    /usr/bin/python3 validation/converged.py [--report-only]

Runs, each resumed where it stopped and skipped when complete (two processes at a time on
the machine's two cores; the longest, the bileaflet's cycles on two meshes, about 2 h):
  TU/e      validation/tue/run.sh (both readings, three cycles) and report.py against
            validation/tue/study_events.toml (3 meshes x 3 BDF2 steps, three cycles each);
            validation/tue/study_first_cycle.toml (the first cycle, 3 + 3 x 4 BDF2 steps);
            validation/tue/study_graded.toml (the first cycle on a coarse mesh, 3 x 4 BDF2 steps);
            the shipped case to periodicity (time.until_periodic = 0.05 deg, at most 10 cycles)
  flexible  validation/flexible/study.toml (3 meshes x 3 steps, to 0.45 s)
  bileaflet validation/bileaflet/periodicity.py (3 cycles at mesh.size_scale 1.5, 5 at 2.25)
--report-only writes the section from the output folders as they are.
Environment: VALVEFSI (default <repo>/build/apps/valvefsi).
"""
import csv
import json
import os
import subprocess
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
repo = here.parent
exe = os.environ.get("VALVEFSI", str(repo / "build/apps/valvefsi"))
py = "/usr/bin/python3"
BEGIN, END = "<!-- converged.py: begin -->", "<!-- converged.py: end -->"
TUE_OUT = here / "tue/out"
STUDIES = {  # name: (study file, output folder)
    "tue_events": (here / "tue/study_events.toml", TUE_OUT / "study_events"),
    "tue_first_cycle": (here / "tue/study_first_cycle.toml", TUE_OUT / "study_first_cycle"),
    "tue_graded": (here / "tue/study_graded.toml", TUE_OUT / "study_graded"),
    "flexible": (here / "flexible/study.toml", here / "flexible/out/study"),
}
PERIODIC = TUE_OUT / "periodic"
BILEAFLET_OUT = here / "bileaflet/out_periodic"


def rel(p):
    return str(Path(p).relative_to(repo))


def completed(d):
    s = d / "summary.json"
    return s.exists() and json.load(open(s)).get("status") == "completed"


def run_everything():
    """The runs, two processes at a time: the bileaflet pair holds both cores, so it goes last."""
    steps = [[exe, "study", str(f), "--out", str(o)] for f, o in STUDIES.values()]
    if not completed(PERIODIC):
        cmd = [exe, "run", str(repo / "cases/tue_validation.toml"), "--out", str(PERIODIC), "--quiet",
               "--set", "time.end=24.5", "--set", "time.until_periodic=0.05"]
        steps.append(cmd + (["--restart"] if (PERIODIC / "checkpoint.bin").exists() else []))
    steps.append([str(here / "tue/run.sh"), str(TUE_OUT)])
    steps.append([py, str(here / "tue/report.py"), str(TUE_OUT), "--study", str(STUDIES["tue_events"][1])])
    steps.append([py, str(here / "bileaflet/periodicity.py"), str(BILEAFLET_OUT)])
    failed = 0
    for cmd in steps:
        print("converged.py:", " ".join(cmd), flush=True)
        failed += subprocess.call(cmd) != 0
    return failed


def rows(path):
    return list(csv.DictReader(open(path))) if path.exists() else []


def num(x, f="{:.4g}"):
    try:
        v = float(x)
    except (TypeError, ValueError):
        return str(x)
    return "nan" if v != v else f.format(v)


def study_table(out, outputs=None):
    """study.csv as a table: the three levels, order, extrapolated value, GCI and verdict."""
    lines = ["| family | output | levels (fine, mid, coarse) | values | p | extrapolated | GCI (fine) | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows(out / "study.csv"):
        if outputs and r["output"] not in outputs:
            continue
        gci = "—" if r["gci_fine"] in ("nan", "") else num(100 * float(r["gci_fine"]), "{:.3g}") + " %"
        lines.append(f"| {r['family']} | {r['output']} | {num(r['h1'])}, {num(r['h2'])}, {num(r['h3'])} | "
                     f"{num(r['f1'], '{:.6g}')}, {num(r['f2'], '{:.6g}')}, {num(r['f3'], '{:.6g}')} | "
                     f"{num(r['order'], '{:.2f}')} | {num(r['extrapolated'], '{:.6g}')} | {gci} | {r['verdict']} |")
    return lines if len(lines) > 2 else ["(study not run: " + rel(out) + ")"]


def curve_table(out, scale=1.0, unit=""):
    lines = [f"| family | column | window [s] | levels h (coarse, mid, fine) | coarse − mid{unit} | mid − fine{unit} | p |",
             "|---|---|---|---|---|---|---|"]
    for r in rows(out / "curve_orders.csv"):
        lines.append(f"| {r['family']} | {r['column']} | [{r['t0']}, {r['t1']}] | {r['h_coarse']}, {r['h_mid']}, "
                     f"{r['h_fine']} | {num(scale * float(r['difference_coarse_mid']), '{:.3g}')} | "
                     f"{num(scale * float(r['difference_mid_fine']), '{:.3g}')} | {num(r['order'], '{:.2f}')} |")
    return lines if len(lines) > 2 else ["(no curve orders: " + rel(out) + ")"]


def periodic_lines():
    s = PERIODIC / "summary.json"
    if not s.exists():
        return ["(the run to periodicity has not been made: " + rel(PERIODIC) + ")"]
    j = json.load(open(s))
    return [f"`valvefsi run cases/tue_validation.toml --set time.end=24.5 --set time.until_periodic=0.05`: "
            f"{j.get('stopped_early', 'ran to time.end')}; θ_max {num(j.get('theta_max_deg'), '{:.3f}')}° at "
            f"t' = {num(j.get('t_theta_max'), '{:.4f}')} s in the last cycle, cycle difference "
            f"{num(j.get('cycle_difference_deg'), '{:.3f}')}°, {j.get('steps')} steps, {j.get('remeshes')} remeshes."]


def section():
    ev, fc, gr, fl = (STUDIES[k][1] for k in ("tue_events", "tue_first_cycle", "tue_graded", "flexible"))
    lines = [BEGIN, "", "### Convergence through remeshes and impacts (issue 19; generated)", "",
             "Written by `/usr/bin/python3 validation/converged.py` from the run folders it makes; every figure "
             "below is what the shipped cases give with the code as it is when the command is run.", "",
             "**TU/e, three meshes and three BDF2 steps, three cycles each** (`validation/tue/study_events.toml`; "
             "mesh h = mesh.size_scale, steps h = Δt [s]):", ""]
    lines += study_table(ev) + ["", "Whole-curve differences of θ(t) [deg] between successive levels:", ""]
    lines += curve_table(ev)
    lines += ["", "**TU/e, the first cycle** (`validation/tue/study_first_cycle.toml`, the shipped mesh; the "
              "orders of the three finest levels of each family):", ""] + curve_table(fc)
    lines += ["", "**TU/e, the first cycle on a coarse mesh, window by window** (`validation/tue/study_graded.toml`, "
              "mesh.size_scale 3, remeshes at shared times; the options added one at a time):", ""] + curve_table(gr)
    lines += ["", "**TU/e to periodicity:** " + " ".join(periodic_lines())]
    lines += ["", "**Flexible leaflet of chapter XI to 0.45 s** (`validation/flexible/study.toml`; opening "
              "0–0.12 s, open 0.12–0.25 s, closing 0.25–0.45 s; tip positions in m):", ""]
    lines += study_table(fl) + [""] + curve_table(fl)
    lines += ["", "**Bileaflet straight conduit, 3 and 5 cycles on two meshes** (`validation/bileaflet/periodicity.py`; "
              "its `out_periodic/periodicity.md` has every cycle's indices):", ""]
    md = BILEAFLET_OUT / "periodicity.md"
    if md.exists():
        text = md.read_text().splitlines()
        start = next((i for i, l in enumerate(text) if l.startswith("## Two meshes")), None)
        lines += text[start + 1 :] if start is not None else ["(one mesh only so far)"]
    else:
        lines.append("(not run: " + rel(md) + ")")
    return lines + ["", END]


def main():
    failed = 0 if "--report-only" in sys.argv[1:] else run_everything()
    if "--report-only" in sys.argv[1:]:
        subprocess.call([py, str(here / "bileaflet/periodicity.py"), str(BILEAFLET_OUT), "--report-only"],
                        stdout=subprocess.DEVNULL)
    readme = here / "README.md"
    text = readme.read_text()
    new = "\n".join(section())
    if BEGIN in text and END in text:
        text = text[: text.index(BEGIN)] + new + text[text.index(END) + len(END) :]
    else:
        text = text.rstrip("\n") + "\n\n" + new + "\n"
    readme.write_text(text)
    print(new)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
