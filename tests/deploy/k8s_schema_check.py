#!/usr/bin/python3
"""Checks Kubernetes objects against the API schema, offline.

    k8s_schema_check.py [--json] FILE      (FILE = - reads stdin)

FILE is a multi-document YAML stream, e.g. the output of `kubectl kustomize
deploy/k8s`. The schema is the one built into Debian's python3-kubernetes
models (the Kubernetes API of that client's release, 1.22 in Debian 12): every
field name, every value's type and every required field of every object and
nested object. Fields added to the API after that release that the manifests
use are declared in NEWER_FIELDS below, with the release that added them.

Exit 0 when every object is valid (with --json the objects are printed as one
JSON array on stdout), 1 with one line per problem on stderr
("Kind/name: path: problem"), 2 on bad usage or unreadable input.
"""
import json
import re
import sys

import yaml
from kubernetes import client

# Fields newer than the python client's API, as (model, field) -> type, and the
# models they need, with their required fields.
NEWER_FIELDS = {
    # Kubernetes 1.24 (beta, GA in 1.27): probes on the gRPC health service.
    ("V1Probe", "grpc"): "V1GRPCAction",
}
NEWER_MODELS = {
    "V1GRPCAction": {"types": {"port": "int", "service": "str"}, "required": {"port"}},
}

DNS_SUBDOMAIN = re.compile(r"^[a-z0-9]([-a-z0-9]*[a-z0-9])?(\.[a-z0-9]([-a-z0-9]*[a-z0-9])?)*$")


def model_fields(name):
    """(json field -> type string, required json fields, model class or None)."""
    if name in NEWER_MODELS:
        model = NEWER_MODELS[name]
        return dict(model["types"]), set(model["required"]), None
    cls = getattr(client, name)
    types = {cls.attribute_map[attr]: kind for attr, kind in cls.openapi_types.items()}
    for (owner, field), kind in NEWER_FIELDS.items():
        if owner == name:
            types[field] = kind
    return types, None, cls


def check_value(value, kind, path, errors):
    if kind.startswith("list["):
        if not isinstance(value, list):
            errors.append(f"{path}: expected a list, got {type(value).__name__}")
            return
        for i, item in enumerate(value):
            check_value(item, kind[5:-1], f"{path}[{i}]", errors)
    elif kind.startswith("dict("):
        if not isinstance(value, dict):
            errors.append(f"{path}: expected a map, got {type(value).__name__}")
            return
        inner = kind[5:-1].split(",", 1)[1].strip()
        for key, item in value.items():
            check_value(item, inner, f"{path}.{key}", errors)
    elif kind == "str" or kind in ("datetime", "date"):
        if not isinstance(value, str):
            errors.append(f"{path}: expected a string, got {type(value).__name__} {value!r}")
    elif kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            errors.append(f"{path}: expected an integer, got {type(value).__name__} {value!r}")
    elif kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            errors.append(f"{path}: expected a number, got {type(value).__name__} {value!r}")
    elif kind == "bool":
        if not isinstance(value, bool):
            errors.append(f"{path}: expected true or false, got {type(value).__name__} {value!r}")
    elif kind == "object":
        pass  # int-or-string, raw extensions: any value
    else:
        check_object(value, kind, path, errors)


def check_object(value, model, path, errors):
    if not isinstance(value, dict):
        errors.append(f"{path}: expected an object ({model}), got {type(value).__name__}")
        return
    types, required, cls = model_fields(model)
    for field, item in value.items():
        if field not in types:
            errors.append(f"{path}: unknown field '{field}' in {model}")
            continue
        check_value(item, types[field], f"{path}.{field}", errors)
    if cls is None:
        for field in sorted(required - set(value)):
            errors.append(f"{path}: required field '{field}' of {model} is missing")
        return
    # The generated constructor enforces the required fields (and enums).
    json_to_attr = {json_name: attr for attr, json_name in cls.attribute_map.items()}
    kwargs = {json_to_attr[f]: v for f, v in value.items() if f in json_to_attr}
    try:
        cls(**kwargs)
    except ValueError as error:
        message = str(error)
        missing = re.match(r"Invalid value for `(\w+)`, must not be `None`", message)
        if missing:
            field = cls.attribute_map.get(missing.group(1), missing.group(1))
            errors.append(f"{path}: required field '{field}' of {model} is missing")
        else:
            errors.append(f"{path}: {message}")


def check_document(doc, errors):
    if not isinstance(doc, dict):
        errors.append(f"document: expected an object, got {type(doc).__name__}")
        return
    kind = doc.get("kind")
    api_version = doc.get("apiVersion")
    name = (doc.get("metadata") or {}).get("name")
    where = f"{kind}/{name}"
    if not isinstance(kind, str) or not isinstance(api_version, str):
        errors.append(f"{where}: apiVersion and kind are required")
        return
    version = api_version.split("/")[-1]
    model = version[0].upper() + version[1:] + kind
    if not hasattr(client, model):
        errors.append(f"{where}: unknown apiVersion/kind {api_version}/{kind}")
        return
    if not isinstance(name, str) or len(name) > 253 or not DNS_SUBDOMAIN.match(name):
        errors.append(f"{where}: metadata.name {name!r} is not a DNS subdomain (lower-case letters, digits, '-', '.')")
    local_errors = []
    check_object(doc, model, kind, local_errors)
    errors.extend(f"{where}: {e}" for e in local_errors)


def main(argv):
    args = argv[1:]
    as_json = "--json" in args
    args = [a for a in args if a != "--json"]
    if len(args) != 1:
        print("usage: k8s_schema_check.py [--json] FILE|-", file=sys.stderr)
        return 2
    try:
        text = sys.stdin.read() if args[0] == "-" else open(args[0], encoding="utf-8").read()
        docs = [d for d in yaml.safe_load_all(text) if d is not None]
    except (OSError, yaml.YAMLError) as error:
        print(f"k8s_schema_check: cannot read {args[0]}: {error}", file=sys.stderr)
        return 2
    if not docs:
        print(f"k8s_schema_check: {args[0]} holds no objects", file=sys.stderr)
        return 1
    errors = []
    for doc in docs:
        check_document(doc, errors)
    for error in errors:
        print(error, file=sys.stderr)
    if errors:
        return 1
    if as_json:
        json.dump(docs, sys.stdout)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
