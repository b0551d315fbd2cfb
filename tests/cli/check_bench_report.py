#!/usr/bin/env python3
"""Validates `vinesim bench --json` reports against docs/bench_report.schema.json (python3-jsonschema) and
checks that docs/outputs.md documents every top-level key of the schema.
usage: check_bench_report.py SCHEMA OUTPUTS_MD REPORT.json..."""
import json
import sys

import jsonschema


def main():
    schema_path, outputs_md, reports = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(schema_path) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failed = False
    for path in reports:
        with open(path) as f:
            report = json.load(f)
        errors = sorted(validator.iter_errors(report), key=lambda e: list(e.absolute_path))
        for e in errors:
            print(f"{path}: /{'/'.join(str(p) for p in e.absolute_path)}: {e.message}")
        failed = failed or bool(errors)
        print(f"{path}: {'invalid' if errors else 'valid'}")
    with open(outputs_md) as f:
        text = f.read()
    section = text[text.find("## `vinesim bench --json FILE`"):]
    for key in schema["properties"]:
        if f"`{key}`" not in section:
            print(f"{outputs_md}: the key `{key}` of the schema is not documented")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
