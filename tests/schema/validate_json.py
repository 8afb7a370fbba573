#!/usr/bin/python3
"""Validates JSON documents against docs/inertc.schema.json (JSON Schema 2020-12) with Debian's
python3-jsonschema.

JSON Schema counts 8659.0 as an integer; the contract does not (a count is written 8659), so
"integer" here means a JSON number written without a fraction or exponent, which Python's json
module reads as int. Usage: validate_json.py SCHEMA FILE...; exit 0 when every file is valid.
With --self-test SCHEMA FILE: the file must be valid, and copies broken in the ways the contract
forbids (no format_version, a count written as a float, a parameter without its unit, a
structured unknown missing) must be refused, so that a validator that accepts everything fails.
"""
import copy
import json
import sys

import jsonschema
from jsonschema import Draft202012Validator


def strict_integer(checker, instance):
    return isinstance(instance, int) and not isinstance(instance, bool)


Strict = jsonschema.validators.extend(
    Draft202012Validator,
    type_checker=Draft202012Validator.TYPE_CHECKER.redefine("integer", strict_integer))


def validator(schema_path):
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    Draft202012Validator.check_schema(schema)
    return Strict(schema)


def errors(v, document):
    return sorted(v.iter_errors(document), key=lambda e: list(e.absolute_path))


def report(name, found):
    for e in found[:20]:
        path = "/".join(str(p) for p in e.absolute_path)
        print(f"{name}: /{path}: {e.message[:300]}", file=sys.stderr)


def self_test(v, path):
    with open(path, encoding="utf-8") as f:
        good = json.load(f)
    found = errors(v, good)
    if found:
        report(path, found)
        return 1
    broken = {}
    d = copy.deepcopy(good)
    del d["format_version"]
    broken["without format_version"] = d
    d = copy.deepcopy(good)
    d["deck"]["stations"] = float(d["deck"]["stations"])
    broken["a count written as a float"] = d
    d = copy.deepcopy(good)
    del d["adjustments"][0]["parameters"][0]["unit"]
    broken["a parameter without its unit"] = d
    d = copy.deepcopy(good)
    del d["adjustments"][0]["iteration_log"][0]["largest_unknown_id"]
    broken["an iteration without largest_unknown_id"] = d
    d = copy.deepcopy(good)
    d["adjustments"][0]["stations"][0]["ssn"] = "1001"
    broken["an SSN as text"] = d
    failures = 0
    for what, document in broken.items():
        if not errors(v, document):
            print(f"{path}: the schema accepts a document {what}", file=sys.stderr)
            failures += 1
        else:
            print(f"refused as it should be: {what}")
    return 1 if failures else 0


def main(argv):
    if len(argv) >= 2 and argv[1] == "--self-test":
        return self_test(validator(argv[2]), argv[3])
    v = validator(argv[1])
    status = 0
    for path in argv[2:]:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
        found = errors(v, document)
        if found:
            report(path, found)
            status = 1
        else:
            print(f"valid: {path}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
