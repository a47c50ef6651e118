#!/usr/bin/env python3
"""Validates the case files against cases/valvefsi-case.schema.json, as an editor would.

Every shipped case (cases/*.toml) must be valid. Every file of tests/bad_cases/ must be refused,
by the TOML parser or by the schema, unless tests/schema/program_only.txt lists it with the
reason only the program can refuse it (a rule between keys, a file that must exist, ...); a
listed file that the schema refuses fails too, so that the list stays true.

usage: /usr/bin/python3 tests/schema/check_cases.py [SOURCE_DIR]
"""
import json
import pathlib
import sys
import tomllib

import jsonschema


def read_program_only(path):
    """{file name: reason} from 'NAME  reason' lines; '#' starts a comment."""
    listed = {}
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, reason = line.partition(" ")
            listed[name] = reason.strip()
    return listed


def refusal(validator, path):
    """Why the editor flags the file: the parser's or the schema's first message, or None."""
    try:
        data = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        return f"TOML: {e}"
    error = jsonschema.exceptions.best_match(validator.iter_errors(data))
    if error is None:
        return None
    where = ".".join(str(p) for p in error.absolute_path) or "(top)"
    return f"schema: {where}: {error.message}"


def main():
    top = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    schema = json.loads((top / "cases/valvefsi-case.schema.json").read_text())
    jsonschema.Draft7Validator.check_schema(schema)
    validator = jsonschema.Draft7Validator(schema)
    program_only = read_program_only(top / "tests/schema/program_only.txt")
    failures = []

    shipped = sorted((top / "cases").glob("*.toml"))
    for path in shipped:
        if (why := refusal(validator, path)) is not None:
            failures.append(f"{path.name}: a shipped case the schema refuses: {why}")
    valid = len(shipped) - len(failures)

    bad = sorted((top / "tests/bad_cases").glob("*.toml"))
    by_schema = by_program = 0
    for path in bad:
        why = refusal(validator, path)
        if why is not None and path.name in program_only:
            failures.append(f"{path.name}: listed in program_only.txt, but the schema refuses it: {why}")
        elif why is None and path.name not in program_only:
            failures.append(f"{path.name}: the schema accepts this bad case; refuse it in the schema or list it "
                            "in tests/schema/program_only.txt with the reason")
        by_schema += why is not None
        by_program += why is None
    for name in program_only:
        if not (top / "tests/bad_cases" / name).exists():
            failures.append(f"program_only.txt lists {name}, which is not in tests/bad_cases/")

    print(f"schema: {len(shipped)} shipped cases, {valid} valid; "
          f"{len(bad)} bad cases: {by_schema} refused by the TOML parser or the schema, "
          f"{by_program} only by the program")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
