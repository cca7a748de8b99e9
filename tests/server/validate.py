#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""validate.py — the same checks as validate.mjs with Debian's
python3-jsonschema (Draft 2020-12, the dialect of OpenAPI 3.1), for machines
where the npm registry cannot be reached (validate.sh picks one).

    validate.py OPENAPI_YAML RESPONSES_DIR     every recorded body vs its schema
    validate.py --lint OPENAPI_YAML            structural checks of the document:
        every $ref resolves, every schema passes the 2020-12 meta-schema,
        every operation has operationId (unique), summary, responses; every
        parameter has name, in, schema and a description.
"""
import json
import os
import sys

import yaml
from jsonschema import Draft202012Validator


def esc(s):
    return s.replace("~", "~0").replace("/", "~1")


def get(spec, ptr):
    o = spec
    for k in ptr.split("/")[1:]:
        k = k.replace("~1", "/").replace("~0", "~")
        if isinstance(o, list):
            o = o[int(k)]
        elif isinstance(o, dict) and k in o:
            o = o[k]
        else:
            return None
    return o


def schema_pointer(spec, path, status, mt, method="get"):
    if path not in spec["paths"]:
        return None, f"path {path} is not in openapi.yaml"
    if method not in spec["paths"][path]:
        return None, f"{method.upper()} {path} is not documented"
    ptr = f"/paths/{esc(path)}/{method}/responses/{status}"
    r = get(spec, ptr)
    if r is None:
        return None, f"{method.upper()} {path} does not document status {status}"
    while "$ref" in r:
        ptr = r["$ref"][1:]
        r = get(spec, ptr)
    if "content" not in r:
        return None, f"GET {path} {status} documents no body"
    if mt not in r["content"]:
        return None, f"GET {path} {status} does not document {mt}"
    return f"{ptr}/content/{esc(mt)}/schema", None


def validate(spec_path, rdir):
    with open(spec_path, encoding="utf-8") as f:
        spec = yaml.safe_load(f)
    validators = {}
    passed = failed = 0
    for g in sorted(os.listdir(rdir)) if os.path.isdir(rdir) else []:
        mpath = os.path.join(rdir, g, "manifest.tsv")
        if not os.path.isfile(mpath):
            continue
        with open(mpath, encoding="utf-8") as f:
            rows = [l.rstrip("\n").split("\t") for l in f if l.strip()]
        for row in rows:
            path, status, mt, fname = row[:4]
            method = (row[4] if len(row) > 4 else "GET").lower()
            with open(os.path.join(rdir, g, fname), "rb") as f:
                body = f.read()
            where = f"{g}/{fname} {method.upper()} {path} -> {status} {mt}"
            ptr, err = schema_pointer(spec, path, status, mt, method)
            if err and path in spec["paths"] and method not in spec["paths"][path]:
                if status == "405" and mt == "application/problem+json":
                    ptr, err = "/components/schemas/Problem", None
                else:
                    err = f"{method.upper()} {path} answered {status} {mt}, not a 405 problem"
            if err and path not in spec["paths"] and "/v1" + path in spec["paths"]:
                # a path of before v1: a 308 problem pointing at /v1 + path
                if status == "308" and mt == "application/problem+json":
                    ptr, err = "/components/schemas/Problem", None
                else:
                    err = f"old path {path} answered {status} {mt}, not a 308 problem"
            if err and path not in spec["paths"]:
                if status == "404" and mt == "application/problem+json":
                    ptr, err = "/components/schemas/Problem", None
                else:
                    err = f"unknown path {path} answered {status} {mt}, not a 404 problem"
            if err:
                failed += 1
                print(f"FAIL: {where}: {err}")
                continue
            if mt in ("application/json", "application/problem+json"):
                try:
                    doc = json.loads(body.decode("utf-8"))
                except ValueError as e:
                    failed += 1
                    print(f"FAIL: {where}: not JSON: {e}")
                    continue
                if ptr not in validators:
                    root = dict(spec)
                    root["$ref"] = "#" + ptr
                    validators[ptr] = Draft202012Validator(root)
                errors = list(validators[ptr].iter_errors(doc))
                if errors:
                    failed += 1
                    print(f"FAIL: {where}: {errors[0].message} at {list(errors[0].absolute_path)}")
                else:
                    passed += 1
            else:
                sch = get(spec, ptr)
                while "$ref" in sch:
                    sch = get(spec, sch["$ref"][1:])
                if sch.get("type") == "string" and body:
                    passed += 1
                else:
                    failed += 1
                    print(f"FAIL: {where}: empty body or non-string schema")
    print(f"validate.py: {passed} passed, {failed} failed")
    return 1 if failed or passed == 0 else 0


def lint(spec_path):
    with open(spec_path, encoding="utf-8") as f:
        spec = yaml.safe_load(f)
    problems = []
    checked = 0
    if not str(spec.get("openapi", "")).startswith("3.1"):
        problems.append("openapi must be 3.1.x")
    for k in ("title", "version"):
        if k not in spec.get("info", {}):
            problems.append(f"info.{k} missing")

    def walk(o, ptr):
        nonlocal checked
        if isinstance(o, dict):
            if "$ref" in o and isinstance(o["$ref"], str):
                if not o["$ref"].startswith("#/") or get(spec, o["$ref"][1:]) is None:
                    problems.append(f"{ptr}: unresolved $ref {o['$ref']}")
                checked += 1
            for k, v in o.items():
                walk(v, f"{ptr}/{esc(str(k))}")
        elif isinstance(o, list):
            for i, v in enumerate(o):
                walk(v, f"{ptr}/{i}")

    walk(spec, "")
    for name, s in spec.get("components", {}).get("schemas", {}).items():
        try:
            Draft202012Validator.check_schema(s)
            checked += 1
        except Exception as e:  # jsonschema.SchemaError
            problems.append(f"schema {name}: {e}")
    ids = set()
    for path, item in spec.get("paths", {}).items():
        if not path.startswith("/"):
            problems.append(f"path {path} does not start with /")
        for method, op in item.items():
            if method not in ("get", "put", "post", "delete", "options", "head", "patch", "trace"):
                continue
            checked += 1
            for k in ("operationId", "summary", "responses"):
                if k not in op:
                    problems.append(f"{method} {path}: no {k}")
            oid = op.get("operationId")
            if oid in ids:
                problems.append(f"duplicate operationId {oid}")
            ids.add(oid)
            if not any(str(c).startswith("2") for c in op.get("responses", {})):
                problems.append(f"{method} {path}: no 2xx response")
            if not any(str(c).startswith("4") for c in op.get("responses", {})):
                problems.append(f"{method} {path}: no 4xx response")
            for p in op.get("parameters", []):
                if "$ref" in p:
                    p = get(spec, p["$ref"][1:]) or {}
                for k in ("name", "in", "schema", "description"):
                    if k not in p:
                        problems.append(f"{method} {path}: parameter {p.get('name')} has no {k}")
                if "schema" in p:
                    try:
                        Draft202012Validator.check_schema(p["schema"])
                    except Exception as e:
                        problems.append(f"{method} {path}: parameter {p.get('name')}: {e}")
    for p in problems:
        print("FAIL: " + p)
    print(f"validate.py --lint: {checked} passed, {len(problems)} failed")
    return 1 if problems else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--lint":
        sys.exit(lint(sys.argv[2]))
    if len(sys.argv) == 3:
        sys.exit(validate(sys.argv[1], sys.argv[2]))
    print(__doc__)
    sys.exit(2)
