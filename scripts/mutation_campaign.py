#!/usr/bin/python3
"""Mutation campaign of ValveFSI's input readers (issue 18): mutated case files, URDF files and
meshes, each labelled by construction, run through `valvefsi check` and classified.

What it does
  1. Generates mutants of three kinds, deterministically (fixed seed, no clock, no network):
     - case: from every cases/*.toml and tests/bad_meshes/square_channel.toml, per key (the
       keys and their documented types and ranges read from cases/KEYS.md) wrong types, NaN and
       infinities, 0, negative, 1e300 and 1e-300, values just outside and just inside the
       documented range, units as text, typos in key names, duplicated and deleted keys,
       unknown keys and tables, bad paths (missing file, a folder, /dev/null); per file
       malformed TOML (truncated, unclosed string or bracket, garbage); and valid variants
       (a value moved 1 % inside its range, comments, blank lines, CRLF, key order, inline and
       dotted tables, integers for floats);
     - urdf: from every cases/urdf/*.urdf, used through the shipped case that reads it (with
       `--set body.urdf=MUTANT`): broken XML, missing or duplicated links and joints, two
       parents, masses and inertias that are negative, zero, NaN, inf, "abc" or 1e300, an
       indefinite inertia, other joint types, missing or bad axes and limits, reversed limits,
       NaN in origins, limits and initial angles; and valid variants (equivalent frames, an
       axis along -z with converted limits, unused joints, visuals, formatting);
     - mesh: from a 5 x 5 unit-square channel (MSH 2.2, written here) and a Gmsh-made channel
       around a cylinder (`gmsh -2`, MSH 2.2 and 4.1), read through a steady case with
       `--set mesh.file=MUTANT`: a tangled node, a hole, a duplicated cell, a tetrahedron, a
       quad, an overlapping cell, a missing or unnamed physical group, out-of-plane and
       unknown nodes, zero-area cells, truncated files, garbage, a wrong version, huge declared
       counts; and valid variants (renumbered nodes, shuffled or clockwise cells, an unused
       node, a comment section, a moved interior node, order 2, MSH 4.1 binary).
     Each mutant is labelled `invalid` (must be refused) or `valid` (must be accepted), with
     the rule that makes it so (column `why` of the CSV). A number is invalid when it is
     outside the key's documented range (cases/KEYS.md) or not finite, and, whatever the
     range says, when it is +-1e300: no quantity of a case is meant to be that large (issue 18:
     "physically absurd values refused at check"). Cross-key rules of KEYS.md that a single
     change trips are in cross_rule(), each with the KEYS.md text it follows.
  2. Runs each mutant with `valvefsi check` (which reads the case, the URDF and builds or
     reads the mesh), under nice 10, one at a time, with a 30 s timeout and a 4 GiB address
     space cap, and classifies it:
       refused         exit 2, stderr exactly one line `valvefsi: error: ...` that names the
                       mutated file or key (an invalid mutant);
       accepted valid  exit 0, valid mutant;       accepted invalid  exit 0, invalid mutant;
       refused valid   exit 2 for a valid mutant (a false refusal);
       crash           a signal, exit 3 or 4 or any other code, or an exit 2 whose stderr is
                       not one clear line naming the file or key;
       hang            the timeout, or the memory cap (std::bad_alloc).
     Accepted mutants that change a value (all URDF and mesh mutants) are then run for
     two time steps (`run --set time.end=2dt`; steady cases once), so a defect that shows
     only when solving is seen (timeout 120 s: a failing run tries every step cut first):
     a crash or hang there counts as one; a failed run (exit 3)
     or a summary.json holding nan/inf is reported in the run table.
  3. Prints a per-kind table, writes every mutant (label, rule, command, exit code, first
     stderr line, class) to BUILD/mutation/mutants.csv and the table, the command and the
     commit to validation/robustness/mutation.md.

How to run it (from the repository root; about 15 minutes on two busy cores)
    /usr/bin/python3 scripts/mutation_campaign.py --binary build/apps/valvefsi
  Options: --build DIR (default build/; mutants go to DIR/mutation/), --kinds case,urdf,mesh,
  --no-run (skip the two-step runs), --only SUBSTRING (mutants whose id contains it; no
  report file is written then), --report FILE (default validation/robustness/mutation.md),
  --keys FILE (the KEYS.md the case labels follow, default cases/KEYS.md; another commit's,
  `git show COMMIT:cases/KEYS.md`, to hold that commit's binary to its own documentation),
  --binary-commit COMMIT (recorded in the report: --version gives the commit CMake was
  configured at, which can be older than the one built).

What it prints
  One line per mutant that is not refused or accepted as labelled (its id, class, exit code
  and first stderr line), then the tables. Exit code 0 when there are no accepted-invalid,
  refused-valid, crash or hang mutants, 1 otherwise.
"""

import argparse
import csv
import dataclasses
import hashlib
import math
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

SEED = 18  # issue 18
TARGETS = {"case": 676, "urdf": 248, "mesh": 47}  # the original campaign's numbers (07197e6)
TIMEOUT_S = 30       # a check
RUN_TIMEOUT_S = 120  # a two-step run: a failing one takes every step cut (the bileaflet's: 6 x 20 iterations)
MEMORY_BYTES = 4 << 30
REPO = Path(__file__).resolve().parent.parent
HUGE, TINY = 1e300, 1e-300
SPECS = {}  # the KEYS.md in use (case_mutants)


@dataclasses.dataclass
class Mutant:
    kind: str                # "case", "urdf", "mesh"
    ident: str               # unique id: kind/base/target/op
    label: str               # "valid" or "invalid"
    why: str                 # the rule that gives the label
    files: dict              # path relative to the kind's folder -> str or bytes
    case: str = ""           # case file to check (relative to the kind's folder, or absolute)
    sets: list = dataclasses.field(default_factory=list)   # --set overrides, {dir} = kind folder
    names: list = dataclasses.field(default_factory=list)  # a refusal must name one of these
    run: bool = False        # also run two steps when accepted
    op: str = ""


# ---------------------------------------------------------------------------------------
# cases/KEYS.md: every key's type, default and documented range.

@dataclasses.dataclass
class KeySpec:
    table: str          # "fluid", "mesh.valve_channel", "boundary.NAME", ...
    key: str
    type: str           # "number", "integer", "string", "boolean", "[x, y]", ...
    unit: str
    default: str
    allowed: str
    lo: float = -math.inf
    lo_closed: bool = False
    hi: float = math.inf
    hi_closed: bool = False
    choices: tuple = ()  # the allowed strings, or integers for "1 or 2"

    @property
    def required(self):
        return self.default.startswith("**req**")

    def in_range(self, v):
        if self.choices and self.type == "integer":
            return v in self.choices
        lo_ok = v >= self.lo if self.lo_closed else v > self.lo
        hi_ok = v <= self.hi if self.hi_closed else v < self.hi
        return math.isfinite(v) and lo_ok and hi_ok


NUM = r"-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?"


def parse_range(spec):
    first = spec.allowed.split(";")[0]
    m = re.search(rf"([\[(])\s*({NUM}),\s*({NUM})\s*([\])])", first)
    if m and not first.startswith("`"):
        spec.lo, spec.hi = float(m[2]), float(m[3])
        spec.lo_closed, spec.hi_closed = m[1] == "[", m[4] == "]"
    elif m := re.match(rf"(>=|>)\s*({NUM})", first):
        spec.lo, spec.lo_closed = float(m[2]), m[1] == ">="
    elif m := re.match(r"(\d+) or (\d+)", first):
        spec.choices = (int(m[1]), int(m[2]))
    if spec.type == "string":
        spec.choices = tuple(re.findall(r'`"([^"`]*)"`', first))


def read_keys(keys_md):
    """{(table pattern, key): KeySpec} from the tables of cases/KEYS.md."""
    specs, table = {}, None
    for line in keys_md.read_text().splitlines():
        if m := re.match(r"#{2,3} \[([^\]]+)\]", line):
            table = m[1]
        elif table and (m := re.match(r"\| `([a-z_]+)` \|", line)):
            cols = [c.strip() for c in line.strip().strip("|").split(" | ")]
            spec = KeySpec(table, m[1], cols[1], cols[2], cols[3], cols[4])
            parse_range(spec)
            specs[(table, spec.key)] = spec
    return specs


def spec_for(specs, table, key):
    parts = table.split(".")
    candidates = [table]
    if parts[0] == "boundary" and len(parts) >= 2:
        candidates.append(".".join(["boundary", "NAME"] + parts[2:]))
    for t in candidates:
        if (t, key) in specs:
            return specs[(t, key)]
    return None


# ---------------------------------------------------------------------------------------
# A case file as lines: each key = value line with its table, so a mutation edits one line
# and leaves the rest of the file (comments, order) as it was.

@dataclasses.dataclass
class Entry:
    line: int
    table: str
    key: str
    value: str      # the value's TOML text
    comment: str    # the rest of the line ("  # ...") or ""
    indent: str


def split_value(text):
    """(value, comment) of the text after '=': a '#' inside a string is not a comment."""
    in_str = False
    for i, ch in enumerate(text):
        if ch == '"':
            in_str = not in_str
        elif ch == "#" and not in_str:
            return text[:i].rstrip(), text[len(text[:i].rstrip()):]
    return text.rstrip(), ""


def entries_of(text):
    out, table = [], ""
    for n, line in enumerate(text.splitlines()):
        if m := re.match(r"\s*\[([^\[\]]+)\]", line):
            table = m[1].strip()
        elif m := re.match(r"(\s*)([A-Za-z0-9_]+)\s*=\s*(.*)$", line):
            value, comment = split_value(m[3])
            out.append(Entry(n, table, m[2], value, comment, m[1]))
    return out


def replace_line(text, n, new):
    lines = text.split("\n")
    lines[n] = new
    return "\n".join(lines)


def with_value(text, e, value):
    return replace_line(text, e.line, f"{e.indent}{e.key} = {value}{e.comment}")


def fmt(v):
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    return str(v)


# ---------------------------------------------------------------------------------------
# Case files: the value mutations of one key, by its documented type.
# Each is (op, TOML text, label, why).

ABSURD = "+-1e300: no quantity of a case is that large (issue 18: absurd values refused at check)"
# The generated meshes' tables: their [1e-6, 100] m ranges are sanity bounds, and the
# geometry rules between the keys (KEYS.md, [mesh]) refuse most values at the bounds, so a
# value at a bound is not generated there.
GEOMETRY_TABLES = ("mesh.channel_cylinder", "mesh.valve_channel", "mesh.block_channel", "mesh.bileaflet_channel")


def by_range(spec, v, what):
    if spec.in_range(v):
        return "valid", f"{what} inside the documented range ({spec.allowed.split(';')[0]})"
    return "invalid", f"{what} outside the documented range ({spec.allowed.split(';')[0]})"


def step_outside(bound, up):
    d = 0.01 * abs(bound) if bound != 0 else 1e-3
    return bound + d if up else bound - d


def range_mutations(spec, v, table):
    out = []
    integer = spec.type == "integer"
    cast = (lambda x: int(round(x))) if integer else float
    if math.isfinite(spec.lo):
        low = cast(spec.lo if not spec.lo_closed else (spec.lo - 1 if integer else step_outside(spec.lo, up=False)))
        out.append(("below_range", fmt(low), *by_range(spec, low, "just below the range")))
        if spec.lo_closed and table not in GEOMETRY_TABLES:
            out.append(("at_lower_bound", fmt(cast(spec.lo)), *by_range(spec, cast(spec.lo), "the lower bound")))
    if math.isfinite(spec.hi):
        high = cast(spec.hi if not spec.hi_closed else (spec.hi + 1 if integer else step_outside(spec.hi, up=True)))
        out.append(("above_range", fmt(high), *by_range(spec, high, "just above the range")))
        if spec.hi_closed and table not in GEOMETRY_TABLES:
            out.append(("at_upper_bound", fmt(cast(spec.hi)), *by_range(spec, cast(spec.hi), "the upper bound")))
    return out


def inside_change(spec, v):
    """v moved 1 % (an integer by one) and still inside the range, or None."""
    steps = (v + 1, v - 1) if spec.type == "integer" else ((v * 1.01, v * 0.99) if v != 0 else (1e-3, -1e-3))
    for w in steps:
        if spec.in_range(w):
            return w
    return None


def number_mutations(spec, v, table):
    wrong_type = "a wrong type where a number belongs"
    out = [("type_string", '"abc"', "invalid", wrong_type),
           ("type_array", "[1.0, 2.0]", "invalid", wrong_type),
           ("type_table", "{ a = 1.0 }", "invalid", wrong_type),
           ("type_bool", "true", "invalid", wrong_type),
           ("nan", "nan", "invalid", "not a finite number"),
           ("inf", "inf", "invalid", "not a finite number"),
           ("neg_inf", "-inf", "invalid", "not a finite number"),
           ("zero", "0.0", *by_range(spec, 0.0, "0")),
           ("negative", fmt(-abs(v) if v else -1.0), *by_range(spec, -abs(v) if v else -1.0, "negative")),
           ("huge", "1e300", "invalid", ABSURD),
           ("tiny", "1e-300", *by_range(spec, TINY, "1e-300"))]
    if spec.unit not in ("—", ""):
        out.append(("units_text", f'"{fmt(v)} {spec.unit}"', "invalid", "units as text (KEYS.md: values carry no unit)"))
    out += range_mutations(spec, v, table)
    if (w := inside_change(spec, v)) is not None:
        out.append(("inside_range", fmt(w), "valid", "moved 1 % inside the documented range"))
    if float(v).is_integer() and spec.in_range(float(v)) and abs(v) < 1e15:
        out.append(("integer_form", str(int(v)), "valid", "an integer where a number belongs (KEYS.md: accepted)"))
    return out


def integer_mutations(spec, v, table):
    wrong_type = "a wrong type where an integer belongs"
    out = [("type_float", "2.5", "invalid", "a floating-point number where an integer belongs"),
           ("type_string", f'"{v}"', "invalid", wrong_type),
           ("type_array", "[1]", "invalid", wrong_type),
           ("type_bool", "true", "invalid", wrong_type),
           ("nan", "nan", "invalid", "not a number"),
           ("zero", "0", *by_range(spec, 0, "0")),
           ("negative", "-1", *by_range(spec, -1, "negative")),
           ("huge", "99999999999", "invalid", "an integer beyond any count a run can take (absurd)")]
    out += range_mutations(spec, v, table)
    if (w := inside_change(spec, v)) is not None:
        out.append(("inside_range", str(int(w)), "valid", "changed by one inside the documented range"))
    return out


def string_mutations(spec, v, table):
    wrong_type = "a wrong type where a string belongs"
    out = [("type_number", "1.0", "invalid", wrong_type),
           ("type_array", '["x"]', "invalid", wrong_type),
           ("type_bool", "false", "invalid", wrong_type)]
    if spec.choices:
        out.append(("unknown_value", '"frobnicate"', "invalid", "not one of the documented values"))
        if v.upper() != v and v.upper() not in spec.choices:
            out.append(("upper_case", f'"{v.upper()}"', "invalid", "not one of the documented values (case matters)"))
        if len(v) > 3:
            typo = v[:1] + v[2] + v[1] + v[3:]
            if typo not in spec.choices:
                out.append(("misspelt_value", f'"{typo}"', "invalid", "a misspelt value"))
        if "" not in spec.choices:
            out.append(("empty", '""', "invalid", "empty: not one of the documented values"))
    return out


def path_mutations(spec, v, table):
    bad = "a path that is not a readable file (KEYS.md: the file must exist)"
    return [("missing_file", '"no_such_file.xyz"', "invalid", bad),
            ("folder", '"."', "invalid", bad + ": a folder"),
            ("dev_null", '"/dev/null"', "invalid", bad + ": /dev/null"),
            ("empty", '""', "invalid", bad + ": empty"),
            ("type_number", "1.0", "invalid", "a wrong type where a path belongs"),
            ("dot_slash", f'"./{v}"', "valid", "the same file, written ./PATH"),
            ("absolute", '"{ABS:' + v + '}"', "valid", "the same file, absolute")]


def name_mutations(spec, v, table):
    if spec.key == "name":
        return [("slash", '"a/b"', "invalid", "KEYS.md: no / in the name"),
                ("empty", '""', "invalid", "KEYS.md: non-empty"),
                ("type_number", "1.0", "invalid", "a wrong type where a string belongs"),
                ("renamed", '"renamed_case"', "valid", "another name")]
    if spec.key == "joint":
        return [("unknown_joint", '"no_such_joint"', "invalid", "not a joint of the URDF"),
                ("type_number", "1.0", "invalid", "a wrong type where a string belongs"),
                ("empty", '""', "invalid", "not a joint of the URDF")]
    return string_mutations(spec, v, table)


def boolean_mutations(spec, v, table):
    return [("type_string", f'"{str(v).lower()}"', "invalid", "a string where a boolean belongs"),
            ("type_integer", "1", "invalid", "an integer where a boolean belongs"),
            ("flipped", str(not v).lower(), "valid", "the other boolean")]


def point_mutations(spec, v, table):
    bad = "not two finite numbers"
    out = [("one_element", "[1.0]", "invalid", bad),
           ("three_elements", "[1.0, 2.0, 3.0]", "invalid", bad),
           ("strings", '["a", "b"]', "invalid", bad),
           ("nan_element", f"[nan, {fmt(float(v[1]))}]", "invalid", bad + ": NaN"),
           ("scalar", "1.0", "invalid", bad + ": a scalar"),
           ("huge", "[1e300, 1e300]", *(("valid", "a direction's length has no meaning (KEYS.md: normalised on reading)")
                                         if spec.key == "direction" else ("invalid", ABSURD)))]
    if spec.key == "direction":
        out.append(("scaled_direction", f"[{fmt(2.0 * v[0])}, {fmt(2.0 * v[1])}]", "valid",
                    "the same direction, longer (KEYS.md: normalised on reading)"))
    return out


def points_mutations(spec, v, table):
    bad = "not a list of points in the fluid"
    return [("flat", "[1.0, 2.0]", "invalid", bad),
            ("short_point", "[[0.0]]", "invalid", bad),
            ("nan_point", "[[nan, 0.0]]", "invalid", bad + ": NaN"),
            ("huge_point", "[[1e300, 0.0]]", "invalid", ABSURD),
            ("outside", "[[-1.0, -1.0]]", "invalid", "a probe outside every channel (KEYS.md: in the fluid)"),
            ("strings", '[["a", "b"]]', "invalid", bad)]


def times_mutations(spec, v, table):
    bad = "KEYS.md: >= 0, increasing"
    return [("negative_time", "[-1.0]", "invalid", bad),
            ("decreasing", "[0.2, 0.1]", "invalid", bad),
            ("nan_time", "[nan]", "invalid", bad + ": NaN"),
            ("strings", '["a"]', "invalid", "a string where a time belongs"),
            ("scalar", "0.1", "invalid", "a scalar where a list belongs")]


def joints_mutations(spec, v, table):
    bad = "KEYS.md: two revolute joints of the file, the upper and the lower pivot"
    return [("one_joint", f'["{v[0]}"]', "invalid", bad),
            ("same_joint", f'["{v[0]}", "{v[0]}"]', "invalid", bad + ": the same one twice"),
            ("swapped", f'["{v[1]}", "{v[0]}"]', "invalid", bad + ": the upper one above (KEYS.md)"),
            ("unknown_joint", f'["{v[0]}", "no_such_joint"]', "invalid", bad),
            ("scalar", f'"{v[0]}"', "invalid", "a string where a list belongs")]


def value_mutations(spec, v, table):
    if spec.key in ("urdf", "file"):
        return path_mutations(spec, v, table)
    if spec.key in ("name", "joint"):
        return name_mutations(spec, v, table)
    kind = {"number": number_mutations, "integer": integer_mutations, "string": string_mutations,
            "boolean": boolean_mutations, "[x, y]": point_mutations, "[dx, dy]": point_mutations,
            "[[x, y], ...]": points_mutations, "[t, ...]": times_mutations,
            "[string, string]": joints_mutations}.get(spec.type)
    if kind is number_mutations and isinstance(v, int) and not isinstance(v, bool):
        v = float(v)
    return kind(spec, v, table) if kind else []


# Key-, table- and file-level mutations of a case file: (op, target, new text, label, why).

def misspelt(key):
    """The key with two letters swapped (or one doubled), never another key's name."""
    i = max(1, len(key) // 2)
    swapped = key[:i - 1] + key[i] + key[i - 1] + key[i + 1:]
    return swapped if swapped != key else key[:i] + key[i] + key[i:]


def key_mutations(text, e, spec):
    lines = text.split("\n")
    line = lines[e.line]
    out = [("typo", replace_line(text, e.line, line.replace(e.key, misspelt(e.key), 1)), "invalid",
            "a misspelt key (KEYS.md: anything else is rejected)")]
    out.append(("duplicate", "\n".join(lines[:e.line + 1] + [line] + lines[e.line + 1:]), "invalid",
                "a key defined twice (TOML)"))
    deleted = "\n".join(lines[:e.line] + lines[e.line + 1:])
    if spec.required:
        out.append(("delete", deleted, "invalid", "a required key deleted (KEYS.md: req)"))
    else:
        out.append(("delete", deleted, "valid", f"an optional key deleted: its default {spec.default}"))
    return out


def table_headers(text):
    return [(n, m[1].strip()) for n, line in enumerate(text.split("\n")) if (m := re.match(r"\s*\[([^\[\]]+)\]", line))]


def table_mutations(text, headers):
    """An unknown key in every table."""
    out = []
    lines = text.split("\n")
    for n, table in headers:
        new = "\n".join(lines[:n + 1] + ["frobnicate = 1.0"] + lines[n + 1:])
        out.append(("unknown_key", table, new, "invalid", "an unknown key (KEYS.md: rejected with its dotted name)"))
    return out


def first_string_line(entries):
    return next(e for e in entries if e.value.startswith('"') and len(e.value) > 3)


def first_array_line(entries):
    return next((e for e in entries if e.value.startswith("[")), None)


def malformed_mutations(text, entries, headers):
    syntax = "malformed TOML"
    s = first_string_line(entries)
    lines = text.split("\n")
    hn, hname = headers[len(headers) // 2]
    cut_header = "\n".join(lines[:hn] + [lines[hn][:1 + len(hname) // 2]])
    cut_string = "\n".join(lines[:s.line] + [lines[s.line][:lines[s.line].index('"') + 3]])
    out = [("truncated_in_header", cut_header, "invalid", syntax + ": the file cut inside a table header"),
           ("truncated_in_string", cut_string, "invalid", syntax + ": the file cut inside a string"),
           ("unclosed_string", with_value(text, s, s.value[:-1]), "invalid", syntax + ": an unclosed string"),
           ("unclosed_header", replace_line(text, hn, f"[{hname}"), "invalid", syntax + ": an unclosed table header"),
           ("missing_value", with_value(text, entries[-1], ""), "invalid", syntax + ": a key without a value"),
           ("bare_units", with_value(text, entries[-1], entries[-1].value + " s"), "invalid", syntax + ": a unit after a value"),
           ("empty_file", "", "invalid", "an empty case (KEYS.md: [fluid] and [time] are required)"),
           ("comments_only", "# nothing here\n", "invalid", "a case without tables ([fluid], [time] required)"),
           ("garbage", b"\x00\xff\xfe garbage \x01\x02\n", "invalid", syntax + ": binary garbage"),
           ("invalid_utf8", b"# \xff\xfe\n" + text.encode(), "invalid", "TOML must be UTF-8"),
           ("duplicate_table", text + f"\n[{hname}]\n", "invalid", syntax + ": a table defined twice"),
           ("unknown_table", text + "\n[frobnicate]\nx = 1.0\n", "invalid", "an unknown table"),
           ("unknown_boundary", text + '\n[boundary.nowhere]\ntype = "no_slip"\n', "invalid",
            "a boundary the mesh does not have (KEYS.md: NAME is a physical group of the mesh)")]
    if (a := first_array_line(entries)) is not None:
        out.append(("unclosed_array", with_value(text, a, a.value[:-1]), "invalid", syntax + ": an unclosed array"))
    return out


# Valid rewritings of a whole case file: the same case in other TOML.

def table_blocks(text):
    """[(header line or None, [lines])]: the file split at its table headers."""
    blocks, current = [], (None, [])
    for line in text.split("\n"):
        if re.match(r"\s*\[[^\[\]]+\]", line):
            blocks.append(current)
            current = (line, [])
        else:
            current[1].append(line)
    blocks.append(current)
    return blocks


def join_blocks(blocks):
    out = []
    for header, lines in blocks:
        out += ([header] if header is not None else []) + lines
    return "\n".join(out)


def keys_reversed(text):
    blocks = []
    for header, lines in table_blocks(text):
        keys = [l for l in lines if re.match(r"\s*[A-Za-z0-9_]+\s*=", l)]
        rest = [l for l in lines if l not in keys]
        blocks.append((header, keys[::-1] + rest))
    return join_blocks(blocks)


def table_moved_first(text, name):
    blocks = table_blocks(text)
    i = next(k for k, (h, _) in enumerate(blocks) if h and h.strip().startswith(f"[{name}]"))
    moved = blocks.pop(i)
    blocks.insert(1, moved)
    return join_blocks(blocks)


def inline_form(text, entries, table, dotted):
    """The simple table `table` written as one inline table or as dotted keys at the top."""
    keep, pairs, drop = [], [], False
    for line in text.split("\n"):
        if m := re.match(r"\s*\[([^\[\]]+)\]", line):
            drop = m[1].strip() == table
            if drop:
                continue
        if drop and (m := re.match(r"\s*([A-Za-z0-9_]+)\s*=\s*(.*)$", line)):
            pairs.append((m[1], split_value(m[2])[0]))
            continue
        keep.append(line)
    if dotted:
        top = [f"{table}.{k} = {v}" for k, v in pairs]
    else:
        top = [f"{table} = {{ " + ", ".join(f"{k} = {v}" for k, v in pairs) + " }"]
    return "\n".join(top + keep)


def valid_rewrites(text, entries):
    same = "the same case in other TOML"
    comment_free = "\n".join(l for l in text.split("\n") if not l.lstrip().startswith("#"))
    commented = "\n".join(l + ("  # a comment" if re.match(r"\s*[A-Za-z0-9_]+\s*=", l) and "#" not in l else "")
                          for l in text.split("\n"))
    quoted = re.sub(r"(?m)^(\s*)([A-Za-z0-9_]+)(\s*=)", r'\1"\2"\3', text)
    out = [("comments_removed", comment_free, "valid", same + ": comment lines removed"),
           ("comments_added", "# a header comment\n" + commented, "valid", same + ": comments after every key"),
           ("blank_lines", re.sub(r"\n", "\n\n", text), "valid", same + ": blank lines between all lines"),
           ("crlf", text.replace("\n", "\r\n"), "valid", same + ": CRLF line ends"),
           ("indented", re.sub(r"(?m)^(?=[A-Za-z0-9_\"]+\s*=)", "\t  ", text), "valid", same + ": keys indented with tabs"),
           ("keys_reversed", keys_reversed(text), "valid", same + ": keys in reverse order in each table"),
           ("time_table_first", table_moved_first(text, "time"), "valid", same + ": [time] moved to the top"),
           ("quoted_keys", quoted, "valid", same + ": keys quoted"),
           ("fluid_inline", inline_form(text, entries, "fluid", False), "valid", same + ": [fluid] as an inline table"),
           ("fluid_dotted", inline_form(text, entries, "fluid", True), "valid", same + ": [fluid] as dotted keys")]
    return out


# ---------------------------------------------------------------------------------------
# Case mutants: every candidate of every base case, then a deterministic sample.

CASE_LINKS = {"urdf": REPO / "cases" / "urdf", "square.msh": REPO / "tests" / "bad_meshes" / "square.msh"}


def case_bases():
    return sorted((REPO / "cases").glob("*.toml")) + [REPO / "tests" / "bad_meshes" / "square_channel.toml"]


def case_mutant(base, op, target, text, label, why, names, run=False):
    stem = base.stem
    ident = f"case/{stem}/{target}/{op}"
    fname = re.sub(r"[^A-Za-z0-9_.-]", "_", f"{stem}__{target}__{op}") + ".toml"
    return Mutant("case", ident, label, why, {fname: text}, case=fname, names=names + [fname], run=run, op=op)


WAVEFORM_END = ("systole_duration", "backflow_duration", "a_start", "a_duration")


def waveform_end(inlet):
    """When the inlet's systolic or mitral velocity waveform ends in its period (KEYS.md)."""
    if inlet.get("time_function") == "mitral_pulse":
        return inlet.get("a_start", 0.45) + inlet.get("a_duration", 0.15) + inlet.get("backflow_duration", 0.0)
    return inlet.get("systole_duration", 0.3) + inlet.get("backflow_duration", 0.05)


def profile_misses_mesh(target, op, case, specs):
    """A parabolic profile left with a default end ([0, 0] or [0, 0.41], the Schaefer-Turek
    inlet's) on another mesh, where the KEYS.md in use asks the segment to lie in the mesh and
    the boundary on it (80add05's did not: there this is valid, and ran with a wrong inflow)."""
    parts = target.split(".")
    if len(parts) != 3 or parts[0] != "boundary" or op != "delete":
        return False
    b = dict(case["boundary"][parts[1]])
    b.pop(parts[2], None)
    rule = spec_for(specs, "boundary.NAME", "profile_from")
    on_default = "profile_from" not in b or "profile_to" not in b
    other_mesh = case.get("mesh", {}).get("source", "channel_cylinder") != "channel_cylinder"
    return (b.get("type") == "velocity" and b.get("profile", "parabolic") == "parabolic" and on_default and other_mesh
            and "mesh's extent" in rule.allowed)


def cross_rule(target, op, new, case):
    """(label, why, keys a refusal may name) when a rule of KEYS.md between keys decides the
    label of changing `target` to the TOML value `new` in the parsed base `case`, else None.
    These are the rules the first run of the campaign showed a single change can trip; each
    cites the KEYS.md text it follows."""
    if profile_misses_mesh(target, op, case, SPECS):
        return "invalid", "KEYS.md profile_from/to: both ends in the mesh's extent (the default segment is 0 to 0.41 m)", ["profile"]
    inlet = case.get("boundary", {}).get("inlet", {})
    value = tomllib.loads(f"v = {new}")["v"] if op not in ("delete", "typo", "duplicate") else None
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if target == "boundary.inlet.a_start" and number and value < inlet.get("e_duration", 0.2):
        return "invalid", "KEYS.md a_start: >= e_duration", ["a_start"]
    if target == "boundary.inlet.period" and number and inlet.get("time_function") in ("systolic_pulse", "mitral_pulse") \
            and 0 < value < inlet.get("systole_duration", 0.3):
        return "invalid", "KEYS.md backflow_duration: systole_duration + backflow_duration <= period", ["boundary.inlet"]
    if (closed := inlet.get("closed_phase")) and number and target.startswith("boundary.inlet."):
        key = target.removeprefix("boundary.inlet.")
        changed = dict(inlet, **({key: value} if key in WAVEFORM_END else {}))
        start = value if key == "closed_phase.start" else closed["start"]
        if waveform_end(changed) > start + 1e-12:
            return "invalid", "KEYS.md closed_phase.start: >= the end of the velocity waveform", ["boundary.inlet"]
    if target == "forces.pressure_points" and op == "delete" and "indices" in case:
        return "invalid", "KEYS.md [indices]: both forces.pressure_points are required", ["indices", "pressure_points"]
    if target == "boundary.inlet.time_function" and op == "delete" and inlet.get("time_function", "constant") != "constant":
        return "invalid", "KEYS.md: the waveform's keys (period, ...) are only allowed with their time_function", ["boundary.inlet"]
    if target == "mesh.source" and op == "delete" and case["mesh"]["source"] != "channel_cylinder":
        return "invalid", "KEYS.md: [mesh.X] only allowed when mesh.source = X (the default is channel_cylinder)", ["mesh."]
    if target == "mesh.size_scale" and number and 0 < value < 1e-3:
        return "invalid", "KEYS.md mesh.max_cells: the cells estimated from h_* x size_scale <= max_cells", ["size_scale"]
    if target == "mesh.channel_cylinder.radius" and number:
        g = case["mesh"]["channel_cylinder"]
        if any(math.dist(p, g.get("center", [0.2, 0.2])) < value for p in case.get("forces", {}).get("pressure_points", [])):
            return "invalid", "KEYS.md pressure_points: in the fluid, not inside the cylinder", ["pressure_points"]
    return None


def key_candidates(base, text, specs):
    out, case = [], tomllib.loads(text)
    for e in entries_of(text):
        spec = spec_for(specs, e.table, e.key)
        if spec is None:
            raise SystemExit(f"{base}: key {e.table}.{e.key} is not in cases/KEYS.md")
        value = tomllib.loads(f"v = {e.value}")["v"]
        names = [f"{e.table}.{e.key}", e.key]
        for op, new, label, why in value_mutations(spec, value, e.table):
            run = True  # every accepted value change is run for two steps
            if new.startswith('"{ABS:'):
                new = '"' + str((base.parent / new[6:-2]).resolve()) + '"'
            label, why, more = cross_rule(f"{e.table}.{e.key}", op, new, case) or (label, why, [])
            out.append(case_mutant(base, op, f"{e.table}.{e.key}", with_value(text, e, new), label, why, names + more, run))
        for op, new, label, why in key_mutations(text, e, spec):
            extra = [misspelt(e.key)] if op == "typo" else []
            label, why, more = cross_rule(f"{e.table}.{e.key}", op, None, case) or (label, why, [])
            out.append(case_mutant(base, op, f"{e.table}.{e.key}", new, label, why, names + extra + [e.table] + more))
    return out


def file_candidates(base, text):
    entries, headers = entries_of(text), table_headers(text)
    out = [case_mutant(base, op, table, new, label, why, [table, "frobnicate"])
           for op, table, new, label, why in table_mutations(text, headers)]
    for op, new, label, why in malformed_mutations(text, entries, headers) + valid_rewrites(text, entries):
        out.append(case_mutant(base, op, "file", new, label, why, ["frobnicate", "nowhere"]))
    return out


def quotas(counts, target):
    """Candidates to take of each op: about target * sqrt(n) / sum sqrt(n), so common ops (a
    typo: every key of every case) get more than rare ones (an unclosed array: one per file)
    without crowding them out; at least 2 (or all) of each."""
    total = sum(math.sqrt(n) for n in counts.values())
    q = {op: min(n, max(2, round(target * math.sqrt(n) / total))) for op, n in counts.items()}
    while sum(q.values()) > target:
        q[max(q, key=lambda op: (q[op], op))] -= 1
    while sum(q.values()) < target and any(q[op] < counts[op] for op in q):
        q[max((op for op in q if q[op] < counts[op]), key=lambda op: (counts[op] - q[op], op))] += 1
    return q


def score(m):
    """A fixed pseudo-random rank of a mutant from its id alone, so that a mutant is drawn or
    not whatever other candidates there are (a new key or range adds candidates without
    reshuffling the rest)."""
    return hashlib.sha256(f"{SEED}/{m.ident}".encode()).hexdigest()


def sample(candidates, target):
    """`target` candidates, deterministic: each op's quota, taken in score order with a
    (key, op) pair not yet taken from another base file first."""
    by_op = {}
    for c in candidates:
        by_op.setdefault(c.op, []).append(c)
    q = quotas({op: len(cs) for op, cs in by_op.items()}, target)
    chosen = []
    for op in sorted(by_op):
        seen, first, later = set(), [], []
        for c in sorted(by_op[op], key=score):
            pair = c.ident.split("/", 2)[2]
            (later if pair in seen else first).append(c)
            seen.add(pair)
        chosen += (first + later)[:q[op]]
    return sorted(chosen, key=lambda m: m.ident)


def case_mutants(specs):
    global SPECS  # cross_rule() reads rules that exist in one KEYS.md and not in another
    SPECS = specs
    candidates = []
    for base in case_bases():
        text = base.read_text()
        candidates += key_candidates(base, text, specs) + file_candidates(base, text)
    return sample(candidates, TARGETS["case"])


# ---------------------------------------------------------------------------------------
# Running a mutant: nice 10, a timeout and an address-space cap, its own process group.

def limits():
    os.nice(10)
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BYTES, MEMORY_BYTES))
    os.setsid()


def execute(argv, cwd, timeout=TIMEOUT_S):
    """(exit code or None on timeout, stdout, stderr); a negative code is a signal."""
    proc = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=limits)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        return None, out.decode(errors="replace"), err.decode(errors="replace")
    return proc.returncode, out.decode(errors="replace"), err.decode(errors="replace")


def first_line(text):
    return next((l for l in text.splitlines() if l.strip()), "")


def classify(m, rc, err):
    """(class, note) of a `check` of mutant m."""
    lines = [l for l in err.splitlines() if l.strip()]
    if rc is None:
        return "hang", "timeout"
    if "bad_alloc" in err or "Cannot allocate memory" in err:
        return "hang", "memory cap"
    if rc == 0:
        return ("accepted valid", "") if m.label == "valid" else ("accepted invalid", "")
    if rc == 2:
        if m.label == "valid":
            return "refused valid", ""
        if len(lines) != 1 or not lines[0].startswith("valvefsi: error: "):
            return "crash", f"a refusal of {len(lines)} stderr lines"
        if not any(n in lines[0] for n in m.names):
            return "crash", "a refusal that names neither the file nor the key"
        return "refused", ""
    return "crash", f"signal {-rc}" if rc < 0 else f"exit {rc}"


def short_run_sets(case_text, sets):
    """--set overrides that make a run two time steps (none for a steady case), or None when
    the case cannot be read here."""
    try:
        case = tomllib.loads(case_text)
    except (tomllib.TOMLDecodeError, UnicodeDecodeError):
        return None
    t = case.get("time", {}) if isinstance(case.get("time"), dict) else {}
    for s in sets:  # an override of the time table wins
        k, _, v = s.partition("=")
        if k.startswith("time."):
            t[k[5:]] = tomllib.loads(f"v = {v}")["v"]
    if t.get("scheme") == "steady":
        return []
    dt = t.get("dt", 0.01)
    if not isinstance(dt, (int, float)) or isinstance(dt, bool) or not dt > 0 or not math.isfinite(dt):
        return None
    return [f"time.end={fmt(2.0 * float(dt))}", "output.checkpoint_every=1000"]


def summary_has_nonfinite(out_dir):
    p = out_dir / "summary.json"
    return p.exists() and re.search(r"\b(nan|-?inf)\b", p.read_text(), re.I) is not None


def short_run(binary, m, folder, case_text):
    """('completed' | 'completed, summary has nan/inf' | 'failed' | 'refused' | 'crash' |
    'hang', first stderr line) of a two-step run, or None when it is not run."""
    extra = short_run_sets(case_text, m.sets)
    if extra is None:
        return None
    out_dir = folder / "run_out"
    shutil.rmtree(out_dir, ignore_errors=True)
    argv = [str(binary), "run", m.case, "--out", str(out_dir), "-q"]
    for s in m.sets + extra:
        argv += ["--set", s]
    rc, _, err = execute(argv, folder, RUN_TIMEOUT_S)
    line = first_line(err)
    if rc is None or "bad_alloc" in err:
        result = "hang"
    elif rc == 0:
        result = "completed, summary has nan/inf" if summary_has_nonfinite(out_dir) else "completed"
    else:
        result = {2: "refused", 3: "failed"}.get(rc, "crash")
    shutil.rmtree(out_dir, ignore_errors=True)
    return result, line, argv


def write_mutant(m, folder):
    for name, content in m.files.items():
        p = folder / name
        if isinstance(content, bytes):
            p.write_bytes(content)
        else:
            p.write_text(content)


def check_argv(binary, m):
    argv = [str(binary), "check", m.case]
    for s in m.sets:
        argv += ["--set", s]
    return argv


def case_text_of(m, folder):
    p = Path(m.case) if Path(m.case).is_absolute() else folder / m.case
    try:
        return p.read_bytes().decode()
    except (OSError, UnicodeDecodeError):
        return None


def run_mutant(binary, m, folder, do_run):
    """The CSV row of mutant m (its files already written in folder)."""
    m.sets = [s.replace("{dir}", str(folder)) for s in m.sets]
    argv = check_argv(binary, m)
    rc, _, err = execute(argv, folder)
    cls, note = classify(m, rc, err)
    row = {"kind": m.kind, "id": m.ident, "op": m.op, "label": m.label, "why": m.why, "class": cls, "note": note,
           "exit": "timeout" if rc is None else rc, "stderr": first_line(err),
           "command": " ".join(argv), "run": "", "run_stderr": ""}
    if do_run and rc == 0 and (m.run or m.kind in ("urdf", "mesh")):
        text = case_text_of(m, folder)
        res = short_run(binary, m, folder, text) if text is not None else None
        if res is not None:
            row["run"], row["run_stderr"], _ = res
            if res[0] in ("crash", "hang"):
                row["class"], row["note"] = res[0], "in the two-step run"
            elif res[0] == "refused" and m.label == "valid":
                row["class"], row["note"] = "refused valid", "refused by run after check accepted it"
    return row


# ---------------------------------------------------------------------------------------
# Tables and the report.

CLASSES = ["refused", "accepted valid", "accepted invalid", "refused valid", "crash", "hang"]
RUNS = ["completed", "completed, summary has nan/inf", "failed", "refused", "crash", "hang"]


def table(rows, kinds):
    head = "| kind | tried | valid / invalid | refused | accepted valid | accepted invalid | refused valid | crashes | hangs |"
    out = [head, "|" + "---|" * 9]
    for kind in kinds + ["all"]:
        rs = [r for r in rows if kind in ("all", r["kind"])]
        n = {c: sum(r["class"] == c for r in rs) for c in CLASSES}
        valid = sum(r["label"] == "valid" for r in rs)
        out.append(f"| {kind} | {len(rs)} | {valid} / {len(rs) - valid} | " + " | ".join(str(n[c]) for c in CLASSES) + " |")
    return "\n".join(out)


def run_table(rows, kinds):
    out = ["| kind | two-step runs | " + " | ".join(RUNS) + " |", "|" + "---|" * (len(RUNS) + 2)]
    for kind in kinds + ["all"]:
        rs = [r for r in rows if r["run"] and kind in ("all", r["kind"])]
        out.append(f"| {kind} | {len(rs)} | " + " | ".join(str(sum(r["run"] == c for r in rs)) for c in RUNS) + " |")
    return "\n".join(out)


def findings(rows):
    bad = [r for r in rows if r["class"] not in ("refused", "accepted valid")
           or r["run"] not in ("", "completed")]
    return "\n".join(f"- `{r['id']}` ({r['label']}: {r['why']}): **{r['class']}**"
                     f"{' (' + r['note'] + ')' if r['note'] else ''}, exit {r['exit']}: `{r['stderr'][:200]}`"
                     + (f"; two-step run: {r['run']} `{r['run_stderr'][:160]}`" if r["run"] not in ("", "completed") else "")
                     for r in bad) or "none"


def git_commit():
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO,
                               capture_output=True, text=True).stdout.strip()
        return head + (" (with uncommitted changes)" if dirty else "")
    except OSError:
        return "unknown"


def write_report(path, rows, kinds, command, binary, binary_commit):
    version = subprocess.run([str(binary), "--version"], capture_output=True, text=True).stdout.strip()
    version += f"; built from {binary_commit}" if binary_commit else ""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"""# Mutation campaign (issue 18)

Mutated case files, URDF files and meshes, each labelled by construction `valid` (must be
accepted) or `invalid` (must be refused: exit 2 and one line `valvefsi: error: ...` naming the
file or key), run through `valvefsi check` and classified (`scripts/mutation_campaign.py`, its
header gives the rules). Accepted value-changing, URDF and mesh mutants were also run for two
time steps.

Labels and script: source tree {git_commit()}. Binary: `{binary}` (`{version}`).

    {command}

{table(rows, kinds)}

Two-step runs of accepted mutants:

{run_table(rows, kinds)}

Every mutant, its label and rule, command, exit code and first stderr line:
`build/mutation/mutants.csv` (written by the command).

Mutants not refused or accepted as labelled, and runs that did not complete:

{findings(rows)}
""")


# ---------------------------------------------------------------------------------------
# URDF mutants: each URDF of cases/urdf, read through the shipped case that uses it.

def urdf_users():
    """{urdf file: (case file, [joint names])} from the shipped cases."""
    users = {}
    for case in sorted((REPO / "cases").glob("*.toml")):
        body = tomllib.loads(case.read_text()).get("body")
        if body and "urdf" in body:
            joints = body.get("joints") or [body["joint"]]
            users.setdefault((case.parent / body["urdf"]).resolve(), (case, joints))
    return users


class Urdf:
    """An editable copy of a URDF: its tree, the first joint the case uses and its links."""

    def __init__(self, text, joint):
        parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
        self.root = ET.fromstring(text, parser)
        self.joint = next(j for j in self.root.iter("joint") if j.get("name") == joint)
        self.child = self.link(self.joint.find("child").get("link"))
        self.parent = self.link(self.joint.find("parent").get("link"))

    def link(self, name):
        return next(l for l in self.root.iter("link") if l.get("name") == name)

    def text(self):
        return '<?xml version="1.0"?>\n' + ET.tostring(self.root, encoding="unicode") + "\n"

    def revolute(self):
        return self.joint.get("type") == "revolute"


def edit(text, joint, change):
    """The URDF text after change(Urdf) edits its tree."""
    u = Urdf(text, joint)
    change(u)
    return u.text()


def set_attr(path, attr, value):
    def change(u):
        owner = u.child if path.startswith("link/") else u.joint
        owner.find(path.removeprefix("link/")).set(attr, value)
    return change


def remove(path):
    def change(u):
        owner = u.child if path.startswith("link/") else u.joint
        parent_path, _, leaf = path.removeprefix("link/").rpartition("/")
        holder = owner.find(parent_path) if parent_path else owner
        holder.remove(holder.find(leaf))
    return change


def numbers(s):
    return [float(x) for x in s.split()]


def limits_of(u):
    lim = u.joint.find("limit")
    return float(lim.get("lower")), float(lim.get("upper")), float(u.joint.get("valvefsi_initial", "0"))


def set_limits(u, lo, hi, q0):
    lim = u.joint.find("limit")
    lim.set("lower", repr(lo)), lim.set("upper", repr(hi))
    u.joint.set("valvefsi_initial", repr(q0))


def xml_mutations(text):
    bad = "not well-formed XML"
    half = text[:len(text) // 2]
    return [("xml_truncated", half, "invalid", bad + ": the file cut in half"),
            ("xml_unclosed_robot", text.replace("</robot>", ""), "invalid", bad + ": no </robot>"),
            ("xml_mismatched_tag", text.replace("</link>", "</lnk>", 1), "invalid", bad + ": a mismatched end tag"),
            ("xml_garbage_prefix", "garbage<<\n" + text, "invalid", bad + ": garbage before the root"),
            ("xml_empty", "", "invalid", "an empty file"),
            ("xml_binary", b"\x00\xff\xfe\x01 <robot", "invalid", bad + ": binary garbage"),
            ("xml_not_urdf", "<?xml version=\"1.0\"?>\n<html><body/></html>\n", "invalid", "no <robot> element")]


def structure_mutations(text, joint, rev):
    def dup_joint(u):
        u.root.append(ET.fromstring(ET.tostring(u.joint)))

    def dup_link(u):
        u.root.insert(0, ET.fromstring(ET.tostring(u.child)))

    def two_parents(u):
        extra = ET.fromstring(ET.tostring(u.joint))
        extra.set("name", "second_parent")
        u.root.append(extra)

    def parent_not_root(u):
        root_name = u.parent.get("name")
        u.root.append(ET.fromstring('<link name="mid"/>'))
        u.root.append(ET.fromstring(f'<joint name="to_mid" type="fixed"><parent link="{root_name}"/>'
                                    '<child link="mid"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>'))
        u.joint.find("parent").set("link", "mid")

    e = lambda f: edit(text, joint, f)
    return [("joint_missing", e(lambda u: u.root.remove(u.joint)), "invalid", "the case's joint deleted"),
            ("joint_duplicated", e(dup_joint), "invalid", "two joints of the same name (URDF)"),
            ("joint_renamed", e(lambda u: u.joint.set("name", "renamed")), "invalid", "the case's joint is not in the file"),
            ("link_duplicated", e(dup_link), "invalid", "two links of the same name (URDF)"),
            ("link_missing", e(lambda u: u.root.remove(u.child)), "invalid", "the joint's child link deleted"),
            ("root_missing", e(lambda u: u.root.remove(u.parent)), "invalid", "the joint's parent link deleted"),
            ("two_parents", e(two_parents), "invalid", "a link that is the child of two joints (issue 18)"),
            ("parent_not_root", e(parent_not_root), "invalid", "the joint's parent is not the root link (rigid_joint.hpp)")]


def inertial_mutations(text, joint, rev):
    e = lambda f: edit(text, joint, f)
    mass = lambda v: e(set_attr("link/inertial/mass", "value", v))
    inertia = lambda a, v: e(set_attr("link/inertial/inertia", a, v))
    izz = float(Urdf(text, joint).child.find("inertial/inertia").get("izz"))
    m0 = float(Urdf(text, joint).child.find("inertial/mass").get("value"))
    out = [(f"mass_{n}", mass(v), "invalid", f"mass = {v} (rigid_joint.hpp: finite, > 0)")
           for n, v in [("negative", "-1"), ("zero", "0"), ("nan", "nan"), ("inf", "inf"), ("abc", "abc"), ("empty", "")]]
    out.append(("mass_huge", mass("1e300"), "invalid", ABSURD))
    out.append(("mass_changed", mass(repr(m0 * 1.01)), "valid", "mass 1 % larger"))
    out.append(("mass_exponent", mass(f"{m0:.10e}"), "valid", "the same mass in exponent notation"))
    izz_bad = [("negative", "-1"), ("nan", "nan"), ("inf", "inf"), ("abc", "abc")]
    out += [(f"izz_{n}", inertia("izz", v), "invalid", f"izz = {v} (rigid_joint.hpp: finite, > 0)") for n, v in izz_bad]
    out.append(("izz_zero", inertia("izz", "0"), "invalid" if rev else "valid",
                "izz = 0: " + ("a revolute body needs izz > 0" if rev else "a prismatic body does not rotate (izz >= 0)")))
    out.append(("izz_huge", inertia("izz", "1e300"), "invalid", ABSURD))
    out.append(("izz_changed", inertia("izz", repr(izz * 1.01 if izz > 0 else 1e-7)), "valid", "izz changed, > 0"))
    out.append(("ixx_negative", inertia("ixx", "-1"), "invalid", "ixx = -1 (issue 18: accepted on 07197e6)"))
    out.append(("ixy_nan", inertia("ixy", "nan"), "invalid", "ixy = nan (not finite)"))
    out.append(("inertia_indefinite", inertia("ixy", repr(10 * izz if izz > 0 else 1e-6)), "invalid",
                "an indefinite inertia tensor (ixy much larger than ixx = iyy; issue 18: positive-definite)"))

    def consistent(u):
        i = u.child.find("inertial/inertia")
        i.set("ixx", repr(izz)), i.set("iyy", repr(izz))
    out.append(("inertia_full_tensor", e(consistent), "valid", "ixx = iyy = izz: a positive-definite tensor"))
    out.append(("inertial_missing", e(remove("link/inertial")), "invalid", "no <inertial>"))
    out.append(("inertia_missing", e(remove("link/inertial/inertia")), "invalid", "no <inertia>"))
    return out


def joint_mutations(text, joint, rev):
    e = lambda f: edit(text, joint, f)
    other = ["continuous", "fixed", "floating", "planar"] + (["prismatic"] if rev else ["revolute"])
    out = [(f"type_{t}", e(lambda u, t=t: u.joint.set("type", t)), "invalid",
            f"a {t} joint (rigid_joint.hpp: the case needs a {'revolute' if rev else 'prismatic'} one)") for t in other]
    along, across = ("0 0 1", "1 0 0") if rev else ("1 0 0", "0 0 1")
    out += [("axis_missing", e(remove("axis")), "invalid" if rev else "valid",
             "no <axis>: URDF's default is 1 0 0, " + ("not along z" if rev else "the block's slide along x")),
            ("axis_zero", e(set_attr("axis", "xyz", "0 0 0")), "invalid", "a zero axis"),
            ("axis_other", e(set_attr("axis", "xyz", across)), "invalid", f"axis {across}: 2D needs {along}"),
            ("axis_nan", e(set_attr("axis", "xyz", "nan 0 1" if rev else "1 nan 0")), "invalid", "a NaN in the axis"),
            ("axis_scaled", e(set_attr("axis", "xyz", " ".join(str(2 * x) for x in numbers(along)))), "valid",
             "the same axis, longer (rigid_joint.hpp: normalised)")]

    def flipped(u):
        lo, hi, q0 = limits_of(u)
        u.joint.find("axis").set("xyz", " ".join(str(-x) for x in numbers(along)))
        set_limits(u, -hi, -lo, -q0)
    out.append(("axis_flipped", e(flipped), "valid", "axis reversed with limits and initial converted (rigid_joint.hpp)"))

    def limit(lo=None, hi=None, q0=None):
        def change(u):
            l, h, q = limits_of(u)
            lim = u.joint.find("limit")
            lim.set("lower", lo(l, h) if lo else repr(l)), lim.set("upper", hi(l, h) if hi else repr(h))
            u.joint.set("valvefsi_initial", q0(l, h, q) if q0 else repr(q))
        return e(change)
    out += [("limit_missing", e(remove("limit")), "invalid", "no <limit> (URDF: required for revolute and prismatic)"),
            ("limits_reversed", limit(lo=lambda l, h: repr(h), hi=lambda l, h: repr(l)), "invalid", "lower > upper"),
            ("limit_lower_nan", limit(lo=lambda l, h: "nan"), "invalid", "a NaN lower limit"),
            ("limit_upper_inf", limit(hi=lambda l, h: "inf"), "invalid", "an infinite upper limit"),
            ("limit_upper_huge", limit(hi=lambda l, h: "1e300"), "invalid", ABSURD),
            ("limit_upper_abc", limit(hi=lambda l, h: "abc"), "invalid", "a limit that is not a number"),
            ("initial_nan", limit(q0=lambda l, h, q: "nan"), "invalid", "a NaN initial value"),
            ("initial_abc", limit(q0=lambda l, h, q: "abc"), "invalid", "an initial value that is not a number"),
            ("initial_outside", limit(q0=lambda l, h, q: repr(h + 0.1 * (h - l))), "invalid", "initial above the upper limit"),
            ("upper_limit_lowered", limit(hi=lambda l, h: repr(h - 0.01 * (h - l))), "valid", "upper stop 1 % closer"),
            ("effort_velocity", e(lambda u: (u.joint.find("limit").set("effort", "5"), u.joint.find("limit").set("velocity", "3"))),
             "valid", "effort and velocity changed (not used)")]
    return out + origin_mutations(e, rev)


def origin_mutations(e, rev):
    def xyz(f):
        def change(u):
            o = u.joint.find("origin")
            o.set("xyz", f(numbers(o.get("xyz"))))
        return e(change)
    out = [("origin_z", xyz(lambda p: f"{p[0]!r} {p[1]!r} 0.01"), "invalid", "an origin out of the x-y plane"),
           ("origin_nan", xyz(lambda p: f"nan {p[1]!r} 0"), "invalid", "a NaN origin"),
           ("origin_huge", xyz(lambda p: f"1e300 {p[1]!r} 0"), "invalid", ABSURD),
           ("origin_roll", e(set_attr("origin", "rpy", "0.1 0 0")), "invalid", "an origin rotated out of the plane")]
    if rev:
        def yawed(u):
            lo, hi, q0 = limits_of(u)
            u.joint.find("origin").set("rpy", "0 0 0.1")
            set_limits(u, lo - 0.1, hi - 0.1, q0 - 0.1)
        out.append(("origin_yaw_compensated", e(yawed), "valid",
                    "rpy 0 0 0.1 with the limits and initial 0.1 smaller: the same angles (rigid_joint.hpp)"))
    return out


def collision_mutations(text, joint, rev):
    e = lambda f: edit(text, joint, f)
    box = lambda v: e(set_attr("link/collision/geometry/box", "size", v))

    def cylinder(u):
        g = u.child.find("collision/geometry")
        g.remove(g.find("box"))
        g.append(ET.fromstring('<cylinder radius="0.001" length="0.02"/>'))

    def two_collisions(u):
        u.child.append(ET.fromstring(ET.tostring(u.child.find("collision"))))

    def off_axis(u):
        o = u.child.find("collision/origin")
        p = numbers(o.get("xyz"))
        o.set("xyz", f"0.005 {p[1]!r} 0")
    size = Urdf(text, joint).child.find("collision/geometry/box").get("size").split()
    return [("collision_missing", e(remove("link/collision")), "invalid", "no collision box (the box gives the shape)"),
            ("collision_cylinder", e(cylinder), "invalid", "a cylinder, not a box"),
            ("collision_two", e(two_collisions), "invalid", "two <collision> elements"),
            ("box_off_axis", e(off_axis), "invalid", "a box off the link's y axis"),
            ("box_negative", box(f"-{size[0]} {size[1]} 1"), "invalid", "a negative thickness"),
            ("box_zero_length", box(f"{size[0]} 0 1"), "invalid", "a zero length"),
            ("box_abc", box("abc"), "invalid", "a box size that is not numbers"),
            ("box_two_numbers", box(f"{size[0]} {size[1]}"), "invalid", "a box size of two numbers"),
            ("box_nan", box(f"nan {size[1]} 1"), "invalid", "a NaN box size"),
            ("box_huge", box(f"{size[0]} 1e300 1"), "invalid", ABSURD),
            ("box_depth_changed", box(f"{size[0]} {size[1]} 0.5"), "valid", "the box's depth (ignored in 2D)")]


def format_mutations(text, joint, rev):
    e = lambda f: edit(text, joint, f)

    def spare_joint(u):
        u.root.append(ET.fromstring(ET.tostring(u.child)))
        u.root[-1].set("name", "spare_link")
        spare = ET.fromstring(ET.tostring(u.joint))
        spare.set("name", "spare_joint")
        spare.find("child").set("link", "spare_link")
        u.root.append(spare)

    def visual(u):
        u.child.append(ET.fromstring('<visual><geometry><box size="0.001 0.01 1"/></geometry></visual>'))

    def no_comments(u):
        for el in list(u.root.iter()):
            for c in [c for c in el if c.tag is ET.Comment]:
                el.remove(c)
    return [("comments_removed", e(no_comments), "valid", "the same URDF without comments"),
            ("comment_added", text.replace("<robot", "<!-- a comment -->\n<robot", 1), "valid", "a comment added"),
            ("no_xml_declaration", re.sub(r"<\?xml[^>]*\?>\s*", "", text), "valid", "no <?xml?> declaration"),
            ("reindented", re.sub(r"\n\s+", "\n", text), "valid", "indentation removed"),
            ("robot_renamed", e(lambda u: u.root.set("name", "renamed_robot")), "valid", "another robot name"),
            ("visual_added", e(visual), "valid", "a <visual> element (not used)"),
            ("dynamics_added", e(lambda u: u.joint.append(ET.fromstring('<dynamics damping="0" friction="0"/>'))),
             "valid", "zero <dynamics> (not used)"),
            ("spare_joint", e(spare_joint), "valid", "an unused second joint on its own link (read_joint: not checked)"),
            ("reserialised", e(lambda u: None), "valid", "the same tree written by ElementTree")]


def urdf_mutants():
    candidates = []
    folder_names = []
    for urdf, (case, joints) in sorted(urdf_users().items()):
        text = urdf.read_text()
        rev = Urdf(text, joints[0]).revolute()
        ops = (xml_mutations(text) + structure_mutations(text, joints[0], rev) + inertial_mutations(text, joints[0], rev)
               + joint_mutations(text, joints[0], rev) + collision_mutations(text, joints[0], rev)
               + format_mutations(text, joints[0], rev))
        for op, content, label, why in ops:
            fname = f"{urdf.stem}__{op}.urdf"
            folder_names.append(fname)
            candidates.append(Mutant("urdf", f"urdf/{urdf.stem}/{op}", label, why, {fname: content}, case=str(case),
                                     sets=[f'body.urdf="{{dir}}/{fname}"'], names=[fname], op=op))
    return sample(candidates, TARGETS["urdf"])


# ---------------------------------------------------------------------------------------
# Mesh mutants: MSH 2.2 ASCII meshes as data (names, nodes, elements), edited and written.

@dataclasses.dataclass
class Msh:
    names: list      # [(dim, tag, name)]
    nodes: list      # [(tag, x, y, z)]
    elements: list   # [(type, physical tag, [node tags])]

    def copy(self):
        return Msh(list(self.names), list(self.nodes), [(t, g, list(n)) for t, g, n in self.elements])

    def text(self, header="2.2 0 8", node_count=None, element_count=None, extra=""):
        out = [f"$MeshFormat\n{header}\n$EndMeshFormat", "$PhysicalNames", str(len(self.names))]
        out += [f'{d} {t} "{n}"' for d, t, n in self.names] + ["$EndPhysicalNames", "$Nodes"]
        out += [str(node_count or len(self.nodes))] + [f"{k} {x!r} {y!r} {z!r}" for k, x, y, z in self.nodes]
        out += ["$EndNodes", "$Elements", str(element_count or len(self.elements))]
        out += [f"{i + 1} {t} 2 {g} {g} " + " ".join(map(str, n)) for i, (t, g, n) in enumerate(self.elements)]
        return "\n".join(out + ["$EndElements"]) + "\n" + extra

    def triangles(self):
        return [n for t, g, n in self.elements if t == 2]

    def coords(self):
        return {k: (x, y) for k, x, y, z in self.nodes}


def parse_msh22(text):
    lines = text.split("\n")
    sec = {l: i for i, l in enumerate(lines) if l.startswith("$")}
    names = []
    for l in lines[sec["$PhysicalNames"] + 2:sec["$EndPhysicalNames"]]:
        d, t, n = l.split(maxsplit=2)
        names.append((int(d), int(t), n.strip('"')))
    nodes = []
    for l in lines[sec["$Nodes"] + 2:sec["$EndNodes"]]:
        k, x, y, z = l.split()
        nodes.append((int(k), float(x), float(y), float(z)))
    elements = []
    for l in lines[sec["$Elements"] + 2:sec["$EndElements"]]:
        f = [int(v) for v in l.split()]
        elements.append((f[1], f[3], f[3 + f[2]:]))
    return Msh(names, nodes, elements)


def square_msh(n=5):
    """The unit-square channel of tests/bad_meshes/make_meshes.py on an n x n node grid."""
    nodes = [(j * n + i + 1, i / (n - 1), j / (n - 1), 0.0) for j in range(n) for i in range(n)]
    tris, lines = [], []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i + 1, j * n + i + 2, (j + 1) * n + i + 2, (j + 1) * n + i + 1
            tris += [(2, 10, [a, b, c]), (2, 10, [a, c, d])]
    for k in range(n - 1):
        lines += [(1, 1, [k * n + 1, (k + 1) * n + 1]), (1, 2, [k * n + n, (k + 1) * n + n]),
                  (1, 3, [k + 1, k + 2]), (1, 3, [(n - 1) * n + k + 1, (n - 1) * n + k + 2])]
    names = [(1, 1, "inlet"), (1, 2, "outlet"), (1, 3, "walls"), (2, 10, "fluid")]
    return Msh(names, nodes, lines + tris)


CYLINDER_GEO = """// A coarse Schaefer-Turek channel, for the mutation campaign (scripts/mutation_campaign.py).
Point(1) = {0, 0, 0, 0.08}; Point(2) = {2.2, 0, 0, 0.08}; Point(3) = {2.2, 0.41, 0, 0.08}; Point(4) = {0, 0.41, 0, 0.08};
Point(5) = {0.2, 0.2, 0, 0.02}; Point(6) = {0.25, 0.2, 0, 0.02}; Point(7) = {0.2, 0.25, 0, 0.02};
Point(8) = {0.15, 0.2, 0, 0.02}; Point(9) = {0.2, 0.15, 0, 0.02};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Physical Curve("inlet", 1) = {4}; Physical Curve("outlet", 2) = {2}; Physical Curve("walls", 3) = {1, 3};
Physical Curve("cylinder", 4) = {5, 6, 7, 8}; Physical Surface("fluid", 10) = {1};
"""

SQUARE_CASE = """# The unit-square channel of the mesh mutants (tests/bad_meshes/square_channel.toml).
[mesh]
source = "file"
file = "square.msh"
[fluid]
density = 1.0
viscosity = 0.01
[boundary.inlet]
type = "velocity"
peak_velocity = 0.1
profile_from = [0.0, 0.0]
profile_to = [0.0, 1.0]
[boundary.walls]
type = "no_slip"
[boundary.outlet]
type = "do_nothing"
[time]
scheme = "steady"
"""

CYLINDER_CASE = """# cases/cylinder_2d1.toml's flow on the coarse Gmsh mesh of the mesh mutants.
[mesh]
source = "file"
file = "cylinder.msh"
order = 1
[fluid]
density = 1.0
viscosity = 0.001
[boundary.inlet]
type = "velocity"
peak_velocity = 0.3
profile_from = [0.0, 0.0]
profile_to = [0.0, 0.41]
[boundary.walls]
type = "no_slip"
[boundary.cylinder]
type = "no_slip"
[boundary.outlet]
type = "do_nothing"
[time]
scheme = "steady"
[forces]
boundary = "cylinder"
reference_velocity = 0.2
reference_length = 0.1
"""


def gmsh_meshes(folder):
    """{name: bytes} of the Gmsh-made cylinder channel: MSH 2.2 (order 1 and 2), 4.1 ASCII
    and binary."""
    folder.mkdir(parents=True, exist_ok=True)
    geo = folder / "cylinder.geo"
    geo.write_text(CYLINDER_GEO)
    out = {}
    for name, opts in [("cylinder.msh", ["-format", "msh22"]), ("cylinder_o2.msh", ["-format", "msh22", "-order", "2"]),
                       ("cylinder_41.msh", ["-format", "msh41"]), ("cylinder_41_bin.msh", ["-format", "msh41", "-bin"])]:
        subprocess.run(["gmsh", "-2", str(geo), "-o", str(folder / name), "-v", "0"] + opts, check=True,
                       stdout=subprocess.DEVNULL, preexec_fn=lambda: os.nice(10))
        out[name] = (folder / name).read_bytes()
    return out


def edge_counts(tris):
    counts = {}
    for t in tris:
        for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            counts[frozenset((a, b))] = counts.get(frozenset((a, b)), 0) + 1
    return counts


def interior(m):
    """Interior node tags (on no line element) and interior triangles (no boundary edge)."""
    on_lines = {k for t, g, n in m.elements if t == 1 for k in n}
    used = {k for n in m.triangles() for k in n}
    counts = edge_counts(m.triangles())
    tris = [i for i, (t, g, n) in enumerate(m.elements)
            if t == 2 and all(counts[frozenset(e)] == 2 for e in ((n[0], n[1]), (n[1], n[2]), (n[2], n[0])))]
    return sorted(used - on_lines), tris


def area2(c, n):
    (ax, ay), (bx, by), (cx, cy) = (c[k] for k in n)
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def moved_node(m, k, f):
    out = m.copy()
    out.nodes = [(t, *f(x, y, z)) if t == k else (t, x, y, z) for t, x, y, z in out.nodes]
    return out


def small_move(m, k):
    """Node k moved a tenth of the way to its nearest neighbour: every cell keeps its sign."""
    c = m.coords()
    star = [n for n in m.triangles() if k in n]
    nbrs = {j for n in star for j in n if j != k}
    j = min(nbrs, key=lambda j: (c[j][0] - c[k][0]) ** 2 + (c[j][1] - c[k][1]) ** 2)
    out = moved_node(m, k, lambda x, y, z: (x + 0.1 * (c[j][0] - x), y + 0.1 * (c[j][1] - y), z))
    c2 = out.coords()
    assert all(area2(c, n) * area2(c2, n) > 0 for n in star)
    return out


def element_edit(m, f):
    out = m.copy()
    f(out)
    return out


def group_tag(m, name):
    return next(t for d, t, n in m.names if n == name)


def invalid_mesh_edits(m, rng):
    """(op, Msh or text, why) of meshes a 2D fluid domain cannot be."""
    inner, inner_tris = interior(m)
    k, cell = rng.choice(inner), rng.choice(inner_tris)
    tri = m.elements[cell][2]
    c = m.coords()
    walls = group_tag(m, "walls")
    far = [j for j in inner if j != k][-1]
    wall_lines = [i for i, (t, g, n) in enumerate(m.elements) if t == 1 and g == walls]
    e = lambda f: element_edit(m, f)
    return [
        ("tangled", moved_node(m, k, lambda x, y, z: (x + 5.0, y + 5.0, z)), "a node moved far outside: its cells fold over the domain"),
        ("hole", e(lambda o: o.elements.pop(cell)), "an interior cell removed: a hole with unnamed edges"),
        ("duplicate_cell", e(lambda o: o.elements.append(o.elements[cell])), "a cell given twice"),
        ("tetrahedron", e(lambda o: (o.nodes.append((99001, c[k][0], c[k][1], 1.0)), o.elements.append((4, 11, tri + [99001])))),
         "a tetrahedron in a 2D mesh"),
        ("quad", e(lambda o: o.elements.append((3, 10, tri + [far]))), "a quadrangle (triangles only)"),
        ("overlapping_cell", e(lambda o: o.elements.append((2, 10, [tri[0], tri[1], far]))), "a cell over other cells"),
        ("group_missing", e(lambda o: o.elements.__setitem__(slice(None), [x for x in o.elements if not (x[0] == 1 and x[1] == walls)])),
         "the walls' edges removed: a boundary in no physical group"),
        ("group_unnamed", e(lambda o: o.names.remove(next(x for x in o.names if x[2] == "walls"))),
         "the walls group's name removed: the case's boundary.walls is not in the mesh"),
        ("group_renamed", e(lambda o: o.names.__setitem__(o.names.index(next(x for x in o.names if x[2] == "walls")), (1, walls, "wall"))),
         "the walls group renamed: the case's boundary.walls is not in the mesh"),
        ("edge_removed", e(lambda o: o.elements.pop(wall_lines[0])), "one boundary edge in no physical group"),
        ("two_groups_one_name", e(lambda o: o.names.__setitem__(0, (o.names[0][0], o.names[0][1], "walls"))),
         "two boundary groups of one name"),
        ("out_of_plane", moved_node(m, k, lambda x, y, z: (x, y, 0.5)), "a node off the plane z = 0"),
        ("unknown_node", e(lambda o: o.elements.__setitem__(cell, (2, 10, [tri[0], tri[1], 987654]))), "a cell on a node that does not exist"),
        ("zero_area", e(lambda o: o.elements.__setitem__(cell, (2, 10, [tri[0], tri[1], tri[1]]))), "a cell with a repeated node: zero area"),
        ("line_off_mesh", e(lambda o: o.elements.insert(0, (1, walls, [k, far]))), "a boundary line that is no cell's edge"),
        ("node_nan", moved_node(m, k, lambda x, y, z: (math.nan, y, z)), "a NaN coordinate"),
        ("no_triangles", e(lambda o: o.elements.__setitem__(slice(None), [x for x in o.elements if x[0] != 2])), "no cells at all"),
    ]


def text_mesh_mutations(text):
    bad = "not a readable MSH file"
    nodes_at, elements_at = text.index("$Nodes"), text.index("$Elements")
    return [("truncated_nodes", text[:nodes_at + (elements_at - nodes_at) // 2], bad + ": cut inside $Nodes"),
            ("truncated_elements", text[:elements_at + (len(text) - elements_at) // 2], bad + ": cut inside $Elements"),
            ("garbage", b"\x00\xff\xfe\x13\x37 not a mesh \x01\n" * 20, bad + ": binary garbage"),
            ("empty", "", bad + ": empty"),
            ("wrong_version", text.replace("2.2 0 8", "9.9 0 8", 1), bad + ": MSH version 9.9"),
            ("huge_node_count", re.sub(r"\$Nodes\n\d+", "$Nodes\n2000000000", text), bad + ": 2e9 nodes declared"),
            ("huge_element_count", re.sub(r"\$Elements\n\d+", "$Elements\n2000000000", text), bad + ": 2e9 elements declared")]


def valid_mesh_edits(m, rng):
    """(op, Msh or text, why) of the same domain in another file."""
    inner, _ = interior(m)
    k = rng.choice(inner)
    tags = [t for t, *_ in m.nodes]
    perm = dict(zip(tags, rng.sample(range(1001, 1001 + len(tags)), len(tags))))

    def renumber(o):
        o.nodes = sorted(((perm[t], x, y, z) for t, x, y, z in o.nodes))
        o.elements = [(t, g, [perm[v] for v in n]) for t, g, n in o.elements]

    def clockwise(o, which):
        o.elements = [(t, g, [n[0], n[2], n[1]]) if t == 2 and which(i) else (t, g, n) for i, (t, g, n) in enumerate(o.elements)]
    first_tri = next(i for i, x in enumerate(m.elements) if x[0] == 2)
    e = lambda f: element_edit(m, f)
    return [("renumbered", e(renumber), "node tags permuted"),
            ("shuffled", e(lambda o: rng.shuffle(o.elements)), "elements in another order"),
            ("all_clockwise", e(lambda o: clockwise(o, lambda i: True)), "every cell clockwise (msh_reader.cpp re-orients each cell)"),
            ("one_clockwise", e(lambda o: clockwise(o, lambda i: i == first_tri)), "one cell clockwise (re-oriented)"),
            ("unused_node", e(lambda o: o.nodes.append((99001, 0.5, 0.5, 0.0))), "a node on no element (dropped)"),
            ("node_moved", small_move(m, k), "an interior node moved a tenth of the way to a neighbour"),
            ("fluid_unnamed", e(lambda o: o.names.remove(next(x for x in o.names if x[0] == 2))), "the 2D group's name removed (not used)")]


def mesh_mutants(folder, rng):
    base_files = gmsh_meshes(folder)
    bases = {"square": (square_msh(), "square_case.toml"), "cylinder": (parse_msh22(base_files["cylinder.msh"].decode()), "cylinder_case.toml")}
    fixed = {"square_case.toml": SQUARE_CASE, "cylinder_case.toml": CYLINDER_CASE, "square.msh": bases["square"][0].text(),
             "cylinder.msh": base_files["cylinder.msh"]}
    candidates = []

    def add(base, op, content, label, why, case):
        fname = f"{base}__{op}.msh"
        files = {fname: content.text() if isinstance(content, Msh) else content}
        candidates.append(Mutant("mesh", f"mesh/{base}/{op}", label, why, files, case=case,
                                 sets=[f'mesh.file="{{dir}}/{fname}"'], names=[fname, "'mesh.file'", "'boundary."], op=op))
    for base, (m, case) in bases.items():
        for op, content, why in invalid_mesh_edits(m, rng) + text_mesh_mutations(m.text()):
            add(base, op, content, "invalid", why, case)
        for op, content, why in valid_mesh_edits(m, rng):
            add(base, op, content, "valid", why, case)
        add(base, "comments_section", m.text(extra="$Comments\nan unknown section is ignored (MSH format)\n$EndComments\n"),
            "valid", "an unknown section (the MSH format: ignored)", case)
    v41 = base_files["cylinder_41.msh"].decode()
    for op, content, label, why in [
            ("msh41", v41, "valid", "the same mesh, MSH 4.1"), ("msh41_binary", base_files["cylinder_41_bin.msh"], "valid", "MSH 4.1 binary"),
            ("order2", base_files["cylinder_o2.msh"], "valid", "the same mesh, second order (curved)"),
            ("msh41_truncated", v41[:len(v41) * 2 // 3], "invalid", "MSH 4.1 cut inside $Elements"),
            ("msh41_binary_truncated", base_files["cylinder_41_bin.msh"][:len(base_files["cylinder_41_bin.msh"]) // 2], "invalid",
             "MSH 4.1 binary cut in half"),
            ("msh41_huge_nodes", re.sub(r"\$Nodes\n\d+ \d+", "$Nodes\n1 2000000000", v41), "invalid", "MSH 4.1 declaring 2e9 nodes")]:
        add("cylinder", op, content, label, why, "cylinder_case.toml")
    return sample(candidates, TARGETS["mesh"]), fixed


# ---------------------------------------------------------------------------------------

def prepare(kind, folder, rng, keys_md):
    """The mutants of one kind, with their folder made and its fixed files written."""
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    if kind == "case":
        for name, target in CASE_LINKS.items():
            (folder / name).symlink_to(target)
        return case_mutants(read_keys(keys_md))
    if kind == "urdf":
        return urdf_mutants()
    mutants, fixed = mesh_mutants(folder, rng)
    for name, content in fixed.items():
        (folder / name).write_bytes(content if isinstance(content, bytes) else content.encode())
    return mutants


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--binary", default=str(REPO / "build" / "apps" / "valvefsi"))
    ap.add_argument("--build", default=str(REPO / "build"))
    ap.add_argument("--kinds", default="case,urdf,mesh")
    ap.add_argument("--only", default="")
    ap.add_argument("--no-run", action="store_true")
    ap.add_argument("--report", default=str(REPO / "validation" / "robustness" / "mutation.md"))
    ap.add_argument("--binary-commit", default="",
                    help="the commit the binary was built from, for the report (its --version is the configure time's)")
    ap.add_argument("--keys", default=str(REPO / "cases" / "KEYS.md"),
                    help="the KEYS.md the case labels follow (another commit's, to run its binary by its own contract)")
    args = ap.parse_args()
    binary = Path(args.binary).resolve()
    kinds = args.kinds.split(",")
    out = Path(args.build).resolve() / "mutation"
    rows = []
    for kind in kinds:
        folder = out / kind
        mutants = [m for m in prepare(kind, folder, random.Random(f"{SEED}/{kind}"), Path(args.keys)) if args.only in m.ident]
        for i, m in enumerate(mutants):
            write_mutant(m, folder)
            row = run_mutant(binary, m, folder, not args.no_run)
            rows.append(row)
            if row["class"] not in ("refused", "accepted valid") or row["run"] not in ("", "completed"):
                print(f"{row['id']}: {row['class']} {row['note']} (exit {row['exit']}) {row['stderr'][:160]}"
                      + (f" | run: {row['run']} {row['run_stderr'][:120]}" if row["run"] not in ("", "completed") else ""),
                      flush=True)
            if (i + 1) % 100 == 0:
                print(f"  [{kind} {i + 1}/{len(mutants)}]", file=sys.stderr, flush=True)
    with open(out / "mutants.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(table(rows, kinds))
    print()
    print(run_table(rows, kinds))
    if not args.only:
        command = "/usr/bin/python3 scripts/mutation_campaign.py " + " ".join(
            a if not a.startswith(str(REPO)) else os.path.relpath(a, REPO) for a in sys.argv[1:])
        write_report(Path(args.report), rows, kinds, command.strip(), binary, args.binary_commit)
    bad = [r for r in rows if r["class"] not in ("refused", "accepted valid")]
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
