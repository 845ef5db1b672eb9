"""The netlist JSON Schema (hydromech schema) against every netlist of the repository.

usage: schema_test.py HYDROMECH SOURCE_DIR   (ctest: NetlistSchema.*; Debian's python3-jsonschema)

Which files: every *.json the repository tracks (git ls-files; without git, a walk that skips
.git, build folders and out/), except under fuzz/: the fuzz corpora and findings are
deliberately malformed inputs of the loader, not netlists; and examples/sweeps/: sweep specs
(docs/sweeps.md), which name netlists and are checked by `hydromech sweep` and its tests, and
examples/fitting/: fit specs (docs/fitting.md), checked by `hydromech fit` and its tests. A file that some netlist names
as a subcircuit file ("subcircuits": {"T": "path"}), or any file in netlists/library/, is a
subcircuit file and is validated against `hydromech schema --subcircuit`; every other one
against `hydromech schema`. Comments are stripped as the loader's parser skips them (// to the end of the line,
/* */, outside strings), then the text must be plain JSON.

Then the negative cases: edits of a small netlist that the schema must reject, each also
run through `hydromech run` to show that the loader rejects it too (exit code 2): the schema
is no stricter than the loader there, and the case is a real error. And every key the schema
describes (from the loader's tables) must be named in docs/netlist-format.md or docs/report.md.
"""
import copy
import json
import os
import subprocess
import sys
import tempfile

import jsonschema


def strip_comments(text):
    """// and /* */ comments outside strings, as nlohmann::json's ignore_comments skips them."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        elif text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ValueError("unterminated /* comment")
            out.append(" ")
            i = j + 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.loads(strip_comments(f.read()))


def json_files(src):
    try:
        listed = subprocess.run(["git", "-C", src, "ls-files", "-z", "*.json"], capture_output=True, check=True)
        files = [f for f in listed.stdout.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for root, dirs, names in os.walk(src):
            dirs[:] = [d for d in dirs if d not in (".git", "out") and
                       not os.path.exists(os.path.join(root, d, "CMakeCache.txt"))]
            files += [os.path.relpath(os.path.join(root, n), src) for n in names if n.endswith(".json")]
    return sorted(f for f in files if not f.startswith(("fuzz/", "examples/sweeps/", "examples/fitting/")))


def subcircuit_files(src, files, docs):
    subs = {f for f in files if f.startswith("netlists/library/")}
    for f in files:
        defs = docs[f].get("subcircuits", {}) if isinstance(docs[f], dict) else {}
        for target in defs.values():
            if isinstance(target, str):
                subs.add(os.path.relpath(os.path.normpath(os.path.join(src, os.path.dirname(f), target)), src))
    return subs


def errors_of(validator, doc):
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def describe(error):
    path = ".".join(str(p) for p in error.absolute_path) or "(top level)"
    return f"{path}: {error.message[:300]}"


# Each: (what, edit of the base netlist, a word the loader's message must contain).
BASE = {
    "name": "schema_negative",
    "parameters": {"P": "100 bar"},
    "components": {
        "src": {"type": "hydraulic.PressureSource", "params": {"p": "P"}},
        "r": {"type": "hydraulic.LaminarRestriction", "params": {"G": 1e-11}},
        "vol": {"type": "hydraulic.Volume", "params": {"V": "1 L"}},
        "u": {"type": "signal.Table", "params": {"interpolation": "hold", "points": [[0, 0], [1, 1]]}},
    },
    "connections": [["src.a", "r.a"], ["r.b", "vol.a"]],
    "simulation": {"t_end": "10 ms", "init": "given"},
}


def edit(path, value):
    def apply(doc):
        target = doc
        for key in path[:-1]:
            target = target[key]
        if value is DELETE:
            del target[path[-1]]
        else:
            target[path[-1]] = value
    return apply


DELETE = object()

NEGATIVE = [
    ("a misspelt component parameter", edit(["components", "vol", "params", "Vo"], "1 L"), "Vo"),
    ("a misspelt top-level key", edit(["simulaton"], {"t_end": 1}), "simulaton"),
    ("a wrong type for a simulation key", edit(["simulation", "reduce"], "yes"), "reduce"),
    ("a misspelt simulation key", edit(["simulation", "t_stop"], 1), "t_stop"),
    ("a negative tolerance", edit(["simulation", "rtol"], -1e-6), "rtol"),
    ("an init that is neither steady nor given", edit(["simulation", "init"], "rest"), "init"),
    ("an unknown component type", edit(["components", "src", "type"], "hydraulic.PressureSorce"), "PressureSorce"),
    ("a parameter below its bound", edit(["components", "vol", "params", "V"], -0.001), "V"),
    ("a text parameter outside its allowed values", edit(["components", "u", "params", "interpolation"], "cubic"),
     "interpolation"),
    ("a table that is not an array", edit(["components", "u", "params", "points"], 3), "points"),
    ("an unknown key of a component", edit(["components", "r", "parmas"], {}), "parmas"),
    ("a connection without a port", edit(["connections", 0, 1], "r"), "connections"),
    ("a port no type declares", edit(["connections", 1, 0], "r.c"), "port"),
    ("a misspelt fluid key", edit(["fluids"], {"oil": {"rho": 876, "beta": "1.8 GPa"}}), "beta"),
    ("a liquid model that does not exist", edit(["fluids"], {"oil": {"liquid": "linear"}}), "liquid"),
    ("an output object without var", edit(["outputs"], [{"name": "p"}]), "outputs"),
    ("an empty output list", edit(["outputs"], []), "outputs"),
    ("a metric of an unknown kind", edit(["metrics"], {"p_end": {"kind": "last", "of": "vol.a.p"}}), "kind"),
    ("a resonance with a misspelt key", edit(["metrics"], {"f": {"kind": "resonance", "max_zetta": 0.5}}), "max_zetta"),
    ("a crossing without its column", edit(["metrics"], {"t": {"kind": "crossing", "level": 1}}), "missing \"of\""),
    ("no components", edit(["components"], DELETE), "components"),
]


def undocumented_keys(schema, src):
    """Keys the schema describes (the loader's tables) that the format's docs do not name as `key`."""
    text = ""
    for doc in ("docs/netlist-format.md", "docs/report.md"):
        with open(os.path.join(src, doc), encoding="utf-8") as f:
            text += f.read()
    defs = schema["$defs"]
    objects = {"(top level)": schema, "components.*": defs["component"], "fluids.*": defs["fluid"],
               "simulation": defs["simulation"], "metrics.*": defs["metric"], "report": defs["report"],
               "report.plots[*]": defs["report"]["properties"]["plots"]["items"], "subcircuits.*": defs["subcircuit"],
               "outputs[*]": schema["properties"]["outputs"]["anyOf"][1]["items"]["anyOf"][1]}
    return [f"{where}.{key}" for where, obj in objects.items() for key in obj["properties"]
            if f"`{key}`" not in text and f'"{key}"' not in text]


def loader_rejects(cli, doc, tmp):
    path = os.path.join(tmp, "negative.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f)
    r = subprocess.run([cli, "run", path, "-o", os.path.join(tmp, "negative.csv"), "--quiet"],
                       capture_output=True, text=True, timeout=60)
    return r.returncode, r.stderr.strip()


def main():
    cli, src = sys.argv[1], sys.argv[2]
    schemas = [json.loads(subprocess.run([cli, "schema"] + flag, capture_output=True, check=True, text=True).stdout)
               for flag in ([], ["--subcircuit"])]
    for s in schemas:
        jsonschema.Draft202012Validator.check_schema(s)
    netlist, subcircuit = (jsonschema.Draft202012Validator(s) for s in schemas)
    failures = []

    files = json_files(src)
    docs = {f: load(os.path.join(src, f)) for f in files}
    subs = subcircuit_files(src, files, docs)
    for f in files:
        validator = subcircuit if f in subs else netlist
        errs = errors_of(validator, docs[f])
        print(f"{'subcircuit' if f in subs else 'netlist   '} {f}: {'ok' if not errs else f'{len(errs)} errors'}")
        failures += [f"{f}: {describe(e)}" for e in errs]
    for needed in ("netlists/reduced_brake_system.json", "netlists/library/caliper_half.json",
                   "netlists/plant/mine_hoist.json", "netlists/plant/channel.json", "examples/charge_volume.json"):
        if needed not in docs:
            failures.append(f"{needed}: not among the files checked")
    if "netlists/plant/channel.json" not in subs or "netlists/plant/mine_hoist.json" in subs:
        failures.append("the plant's subcircuit files were not told from its netlists")

    failures += [f"{k}: not explained in docs/netlist-format.md or docs/report.md" for k in undocumented_keys(netlist.schema, src)]

    # A misspelt parameter where subcircuits loosen the types: still rejected.
    reduced = copy.deepcopy(docs["netlists/reduced_brake_system.json"])
    name, comp = next((n, c) for n, c in reduced["components"].items() if c.get("params"))
    comp["params"]["zz_" + next(iter(comp["params"]))] = 1
    if not errors_of(netlist, reduced):
        failures.append(f"a misspelt parameter of {name} in the reduced brake system is not rejected")
    caliper = copy.deepcopy(docs["netlists/library/caliper_half.json"])
    caliper["components"]["shoe"]["params"]["mass"] = "43 kg"
    if not errors_of(subcircuit, caliper):
        failures.append("a misspelt parameter inside the caliper subcircuit is not rejected")

    if errors_of(netlist, BASE):
        failures.append("the negative cases' base netlist: " + "; ".join(describe(e) for e in errors_of(netlist, BASE)))
    with_schema_key = dict(BASE, **{"$schema": "./netlist.schema.json"})
    if errors_of(netlist, with_schema_key):
        failures.append("a \"$schema\" key is rejected")
    with tempfile.TemporaryDirectory() as tmp:
        code, message = loader_rejects(cli, with_schema_key, tmp)
        if code != 0:
            failures.append(f"the loader does not accept the base netlist with \"$schema\": exit {code}: {message}")
        for what, change, word in NEGATIVE:
            doc = copy.deepcopy(BASE)
            change(doc)
            errs = errors_of(netlist, doc)
            code, message = loader_rejects(cli, doc, tmp)
            print(f"negative: {what}: schema {len(errs)} errors ({describe(errs[0]) if errs else 'none'}); "
                  f"loader exit {code}: {message[:160]}")
            if not errs:
                failures.append(f"negative case not rejected by the schema: {what}")
            if code != 2 or word not in message:
                failures.append(f"negative case {what}: the loader should reject it naming '{word}' "
                                f"(exit {code}: {message})")

    for f in failures:
        print("FAIL " + f)
    print(f"{len(files)} files, {len(subs)} subcircuit files, {len(NEGATIVE)} negative cases, "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
