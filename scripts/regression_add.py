#!/usr/bin/env python3
"""Add or replace one entry of tests/data/regression.json, safely under concurrent edits.

usage: regression_add.py ID VALUE ABS_TOL REL_TOL "quantity" "source" ['{"param": 1}']
The expected VALUE must come from an independent source (paper, closed form, reference script),
never from the code under test.
"""
import fcntl, json, os, sys

path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", "regression.json")
if len(sys.argv) not in (7, 8):
    sys.exit(__doc__)
_, id_, value, abs_tol, rel_tol, quantity, source, *rest = sys.argv
entry = {
    "id": id_, "quantity": quantity, "params": json.loads(rest[0]) if rest else {},
    "value": float(value), "abs_tol": float(abs_tol), "rel_tol": float(rel_tol), "source": source,
}
with open(path + ".lock", "w") as lock:
    fcntl.flock(lock, fcntl.LOCK_EX)
    with open(path) as f:
        entries = json.load(f)
    entries = [e for e in entries if e["id"] != id_] + [entry]
    entries.sort(key=lambda e: e["id"])
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(entries, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
print(f"regression.json: {id_} = {entry['value']}")
