#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz harnesses (docs/fuzzing.md) into fuzz/corpus/.

netlist_loader: the repository's netlists (netlists/*.json, netlists/library/*.json,
examples/*.json) with relative paths rewritten to resolve from examples/ (the harness's
base directory), the subcircuits inlined as objects, one netlist per component type from
docs/components.md, and the complete JSON netlists written inline in tests/.
expression, units: hand-written strings. Run again after adding netlists:
    python3 fuzz/make_corpus.py
"""
import hashlib
import json
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "fuzz" / "corpus"


def strip_comments(text):
    """Line comments outside strings (the loader accepts them; Python's json does not)."""
    out, in_string, i = [], False, 0
    while i < len(text):
        c = text[i]
        if in_string:
            out.append(c)
            if c == "\\":
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
            out.append(c)
        elif text.startswith("//", i):
            while i < len(text) and text[i] != "\n":
                i += 1
            continue
        elif text.startswith("/*", i):
            i = text.index("*/", i) + 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def write(corpus, text):
    data = text.encode() if isinstance(text, str) else text
    d = OUT / corpus
    d.mkdir(parents=True, exist_ok=True)
    (d / hashlib.sha1(data).hexdigest()[:16]).write_bytes(data)


def netlist_seeds():
    seeds = []
    for path in sorted(ROOT.glob("examples/*.json")):  # already relative to examples/
        seeds.append(path.read_text())
    for path in sorted(ROOT.glob("netlists/*.json")) + sorted(ROOT.glob("netlists/library/*.json")):
        text = path.read_text()
        rel = path.parent.relative_to(ROOT).as_posix()
        # "library/x.json" and "reduced_brake_system.json" are relative to the file's folder.
        text = re.sub(r'"(extends)"\s*:\s*"([^"]+)"', lambda m: f'"{m[1]}": "../{rel}/{m[2]}"', text)
        text = re.sub(r'(:\s*)"(library/[^"]+\.json)"', lambda m: f'{m[1]}"../netlists/{m[2]}"', text)
        seeds.append(text)
    # The reduced system with its subcircuit written inline, so mutations reach the definition.
    reduced = json.loads(strip_comments((ROOT / "netlists/reduced_brake_system.json").read_text()))
    for name, ref in list(reduced.get("subcircuits", {}).items()):
        reduced["subcircuits"][name] = json.loads(strip_comments((ROOT / "netlists" / ref).read_text()))
    seeds.append(json.dumps(reduced, indent=1))
    # Overrides as the harness reads them (leading "//--set NAME=VALUE" lines).
    seeds.append("//--set PS=150bar\n//--set u.points=[[0,0],[1,0.05]]\n" +
                 (ROOT / "examples/cyclic_sine.json").read_text())
    return seeds


def component_seeds():
    text = (ROOT / "docs/components.md").read_text()
    seeds = []
    for section in re.split(r"\n## ", text)[1:]:
        type_name = section.split("\n", 1)[0].strip()
        if " " in type_name:
            continue
        params = {}
        for table in re.split(r"\n\n", section):
            if not table.startswith("| parameter |"):
                continue
            for name, unit, default in re.findall(r"^\| `(\w+)` \| ([^|]*) \| ([^|]*) \|", table, re.M):
                unit, default = unit.strip(), default.strip()
                if default in ("optional",):
                    continue
                if default.startswith('"'):
                    params[name] = default.strip('"')
                elif default == "required":
                    params[name] = "1" if unit in ("-", "1", "") else f"1 {unit}"
                else:
                    params[name] = float(default) if re.match(r"^[-+0-9.einf]+$", default) else default
        seeds.append(json.dumps({"components": {"x": {"type": type_name, "params": params}},
                                 "simulation": {"t_end": 1, "init": "given"}}))
    return seeds


def test_seeds():
    seeds = []
    for path in sorted(ROOT.glob("tests/**/*.cpp")):
        for m in re.finditer(r'R"(\w*)\((.*?)\)\1"', path.read_text(), re.S):
            body = m[2]
            try:
                j = json.loads(strip_comments(body))
            except (ValueError, IndexError):
                continue
            if isinstance(j, dict) and "components" in j:
                seeds.append(body)
    return seeds


EXPRESSIONS = [
    "2*N", "PS*0.82", "(Do-Di)/2", "PS/2 + 3", "-PS", "+N", "N^2", "Do^2*3.14159/4", "1e5", ".5",
    "k*Do", "V/f", "w*2", "(((N)))", "PS - huge", "tiny*tiny", "2^0.5", "N^-1", "zero/zero",
    "Do+Di*N-1.5e-3", "PS*V", "1/(Do-Di)", "unknown*2", "N^N", "(Do", "Do)", "3 * 4 / 5 ^ 2",
    "max(4, ceil(Do/(2 mm)))", "min(PS, 100 bar, huge)", "round(N/3) + floor(-N/3)", "ceil(Do)", "max(1)",
    "max(Do, PS)", "sqrt(2)", "min(1, 2", "max(,)", "floor()",
]

QUANTITIES = [
    "145 bar", "145bar", "4.44 L", "-0.02", "1e-3 m^3", "46 cSt", "10 GN/m", "3 mm", "0.5 Hz",
    "30 rpm", "90 deg", "1 rev", "2 kN/mm", "0.8 Pa s", "1 N*m", "5 %", "10 L/min", "1 kg/m^3",
    "1 m^3/s", "1 kg/m s", "1e-11 m^3/(Pa s)", "1 psi", "1 cc", "2 h", "3 min", "1 uPa", "1 \u00b5m",
    "1 \u03bcm", "1 dam", "1 dPa", "1 daN", "1e400 Pa", "1e-400", "1 m^99", "1 m^-99", "1 m^+2",
    "1 Ohm", "1 V", "1 W", "1 J", "1 A", "300 K", "1 mg", " 7 ", "1.", ".5 s", "1e5|Pa",
    "145 bar|psi", "1 rad/s|Hz", "2|1", "3 mm|m", "1 L/min|m^3/s", "1 N m/rad|N m", "e", "-", "1e",
    "1e+", "1 m /", "1 (m)", "1 m^", "1 furlong",
]


def main():
    for s in netlist_seeds() + component_seeds() + test_seeds():
        write("netlist_loader", s)
    for s in EXPRESSIONS:
        write("expression", s)
    for s in QUANTITIES:
        write("units", s)
    for corpus in ("netlist_loader", "expression", "units"):
        print(corpus, len(list((OUT / corpus).iterdir())))


if __name__ == "__main__":
    main()
