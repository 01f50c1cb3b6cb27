#!/usr/bin/env python3
"""Writes tests/design/bad/: one defect per file, and bad/expected.tsv (file, where, fragment).

`where` is the JSON pointer of the defect, or `line:column` for a file that is not JSON. Run it
again after changing a case; the test checks every file is listed and each gives exactly one
message, at that place, containing that fragment."""
import copy, json, os

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bad")
BASE = {"schema": "fracopt.design/1", "name": "bad-case",
        "fluid": {"viscosity_mPa_s": 20},
        "injection": {"velocity_m_s": 0.27, "concentration": 0.08, "schedule": {"duration_s": 5}}}
STAGE = {"well": "X", "measured_depth_m": 5230, "horizontal_length_m": 1500, "casing_od_mm": 139.7,
         "clusters": 3, "fracture_height_m": 25.8, "fracture_half_length_m": 150,
         "fracture_width_mm": 2, "stage_fluid_m3": 1800, "stage_proppant_t": 90}
rows = []

def case(name, mutate, where, fragment):
    d = copy.deepcopy(BASE)
    mutate(d)
    write(name, json.dumps(d, indent=2) + "\n", where, fragment)

def write(name, text, where, fragment, binary=None):
    path = os.path.join(here, name + ".json")
    with open(path, "wb") as f:
        f.write(binary if binary is not None else text.encode())
    rows.append((name + ".json", where, fragment))

def setp(d, pointer, value):
    parts = pointer.strip("/").split("/")
    for p in parts[:-1]:
        d = d.setdefault(p, {})
    d[parts[-1]] = value

def delp(d, pointer):
    parts = pointer.strip("/").split("/")
    for p in parts[:-1]:
        d = d[p]
    del d[parts[-1]]

def linecol(text, needle, after=0):
    """line:column of `needle` in `text`, or of the character `after` characters past it."""
    i = text.index(needle) + after
    return f"{text.count(chr(10), 0, i) + 1}:{i - (text.rfind(chr(10), 0, i) + 1) + 1}"

os.makedirs(here, exist_ok=True)
for f in os.listdir(here):
    os.remove(os.path.join(here, f))

case("unknown-key-typo", lambda d: setp(d, "/slot/lenght_mm", 300), "/slot/lenght_mm", 'did you mean "length_mm"')
case("negative-viscosity", lambda d: setp(d, "/fluid/viscosity_mPa_s", -3), "/fluid/viscosity_mPa_s", "must be > 0, got -3")
case("concentration-too-high", lambda d: setp(d, "/injection/concentration", 0.7), "/injection/concentration", "must be in [0, 0.5), got 0.7")
case("missing-velocity", lambda d: delp(d, "/injection/velocity_m_s"), "/injection/velocity_m_s", "required key missing")
case("velocity-as-string", lambda d: setp(d, "/injection/velocity_m_s", "0.27"), "/injection/velocity_m_s", 'must be a number, got "0.27"')
case("bad-rolling-model", lambda d: setp(d, "/contact/rolling_model", "cdx"), "/contact/rolling_model", 'must be one of "cdt", "epsd2", "none", got "cdx"')
case("schema-version-2", lambda d: setp(d, "/schema", "fracopt.design/2"), "/schema", "this file is fracopt.design/2; this fracopt reads fracopt.design/1")
case("missing-schema", lambda d: delp(d, "/schema"), "/schema", "required key missing")
case("diameter-not-below-width", lambda d: setp(d, "/proppant/diameter_mm", 2.5), "/proppant/diameter_mm", "must be < /slot/width_mm (2), got 2.5")
case("inlet-above-slot", lambda d: setp(d, "/injection/inlet", {"y_min_mm": 0, "y_max_mm": 70}), "/injection/inlet/y_max_mm", "must be <= /slot/height_mm (60), got 70")
case("inlet-inverted", lambda d: setp(d, "/injection/inlet", {"y_min_mm": 40, "y_max_mm": 20}), "/injection/inlet/y_max_mm", "must be > /injection/inlet/y_min_mm (40), got 20")
case("optimization-bounds-inverted", lambda d: setp(d, "/optimization/variables/gap_s", [1.0, 0.5]), "/optimization/variables/gap_s", "lo < hi, got [1, 0.5]")
case("gap-with-continuous", lambda d: setp(d, "/injection/schedule", {"mode": "continuous", "gap_s": 0.5, "duration_s": 5}), "/injection/schedule/gap_s", 'applies only to /injection/schedule/mode "pulsed"')
case("fill-outside-slot", lambda d: setp(d, "/initial/fill", {"count": 100, "x_mm": [0, 400], "y_mm": [30, 60]}), "/initial/fill/x_mm", "must lie inside [0, /slot/length_mm] = [0, 300], got [0, 400]")
case("fill-count-fraction", lambda d: setp(d, "/initial/fill/count", 2.5), "/initial/fill/count", "must be an integer, got 2.5")
case("poisson-half", lambda d: setp(d, "/proppant/poisson_ratio", 0.5), "/proppant/poisson_ratio", "must be in [0, 0.5), got 0.5")
case("stage-width-differs", lambda d: setp(d, "/stage", dict(STAGE, fracture_width_mm=3)), "/stage/fracture_width_mm", "must equal /slot/width_mm (2)")
case("stage-missing-depth", lambda d: setp(d, "/stage", {k: v for k, v in STAGE.items() if k != "measured_depth_m"}), "/stage/measured_depth_m", "required key missing")
case("name-with-space", lambda d: setp(d, "/name", "my design"), "/name", 'must match [A-Za-z0-9._-]+, got "my design"')
case("slot-not-object", lambda d: setp(d, "/slot", 300), "/slot", "must be an object, got 300")
case("unknown-variable", lambda d: setp(d, "/optimization/variables", {"gap_s": [0.1, 1], "pump_rate": [3, 14]}), "/optimization/variables/pump_rate", "unknown key")
case("sweep-value-out-of-range", lambda d: setp(d, "/sweep/vary/concentration", [0.04, 0.6]), "/sweep/vary/concentration/1", "must be in [0, 0.5), got 0.6")
case("key-at-wrong-level", lambda d: setp(d, "/density_kg_m3", 1000), "/density_kg_m3", "belongs at /fluid/density_kg_m3")
case("bad-ladder-entry", lambda d: setp(d, "/optimization", {"variables": {"gap_s": [0.1, 1]}, "ladder": ["screening", "fast"]}), "/optimization/ladder/1", 'must be one of "screening", "standard", "reference", got "fast"')
case("pulse-fills-duration", lambda d: setp(d, "/injection/schedule/pulse_s", 5), "/injection/schedule/pulse_s", "must be < /injection/schedule/duration_s (5)")
case("cell-size-two-values", lambda d: setp(d, "/numerics/cell_mm", [3, 2]), "/numerics/cell_mm", "must be an array of 3 numbers, got [3,2]")
MF = {"variables": {"gap_s": [0.1, 1]}, "algorithm": "multi_fidelity"}
case("multi-fidelity-one-level", lambda d: setp(d, "/optimization", dict(MF, ladder=["standard"])), "/optimization/ladder", "must have at least 2 levels (low, high)")
case("multi-fidelity-constrained", lambda d: setp(d, "/optimization", dict(MF, constraints={"min_placed_fraction": 0.5})), "/optimization/constraints/min_placed_fraction", "no constraint model")
case("stop-ei-noise-with-nlopt", lambda d: setp(d, "/optimization", {"variables": {"gap_s": [0.1, 1]}, "algorithm": "LN_BOBYQA", "stop_ei_noise": 0.5}), "/optimization/stop_ei_noise", 'applies only to /optimization/algorithm "surrogate" or "multi_fidelity", got "LN_BOBYQA"')
case("fidelity-costs-count", lambda d: setp(d, "/optimization", dict(MF, fidelity_costs=[0.1])), "/optimization/fidelity_costs", "one cost per /optimization/ladder level (2), got 1")
case("fidelity-cost-zero", lambda d: setp(d, "/optimization", dict(MF, fidelity_costs=[0, 1])), "/optimization/fidelity_costs/0", "must be > 0, got 0")
case("no-optimization-variable", lambda d: setp(d, "/optimization", {"max_evaluations": 10}), "/optimization/variables", "at least one of")
case("overlap-not-below-diameter", lambda d: setp(d, "/proppant/coating/reference_overlap_um", 500), "/proppant/coating/reference_overlap_um", "must be < /proppant/diameter_mm (400 um)")
case("similarity-clock-without-stage", lambda d: setp(d, "/proppant/coating/softening/time_scale", "similarity"), "/proppant/coating/softening/time_scale", "but the design has no /stage")
case("overlap-rule-misspelt", lambda d: setp(d, "/proppant/coating/reference_overlap_um", "restng"), "/proppant/coating/reference_overlap_um", 'must be a number > 0 or one of "resting", got "restng" (did you mean "resting"?)')
case("restitution-zero", lambda d: setp(d, "/contact/particle_wall/restitution", 0), "/contact/particle_wall/restitution", "must be in (0, 1], got 0")
case("boolean-as-string", lambda d: setp(d, "/output/fluid_snapshots", "yes"), "/output/fluid_snapshots", 'must be true or false, got "yes"')
case("packing-above-spheres", lambda d: setp(d, "/bank/packed_solid_fraction", 0.8), "/bank/packed_solid_fraction", "must be in (0, 0.7405], got 0.8")
case("horizontal-longer-than-depth", lambda d: setp(d, "/stage", dict(STAGE, horizontal_length_m=6000)), "/stage/horizontal_length_m", "must be <= /stage/measured_depth_m (5230)")
case("null-duration", lambda d: setp(d, "/injection/schedule/duration_s", None), "/injection/schedule/duration_s", "must be a number, got null")
case("gap-sweep-continuous", lambda d: (setp(d, "/injection/schedule/mode", "continuous"), setp(d, "/sweep/vary/gap_s", [0.1, 0.5])), "/sweep/vary/gap_s", 'needs /injection/schedule/mode "pulsed"')

case("softening-never-positive", lambda d: setp(d, "/proppant/coating/softening", {"a": -10, "b": 1}), "/proppant/coating/softening/saturation_min", "P_max = a ln(saturation_min) + b must be > 0")
case("parcel-not-below-width", lambda d: setp(d, "/numerics/coarse_grain", 5), "/numerics/coarse_grain", "must make the largest parcel narrower than /slot/width_mm (2): k x the largest grain is 2 mm, got k = 5")
case("cell-wider-than-slot", lambda d: setp(d, "/numerics/cell_mm", [3, 2, 3]), "/numerics/cell_mm/2", "must be <= /slot/width_mm (2), got 3")
case("sweep-without-variable", lambda d: setp(d, "/sweep", {"seeds": [1]}), "/sweep/vary", "at least one of")
case("pump-limits-inverted", lambda d: setp(d, "/stage", dict(STAGE, pump_rate_limits_m3_min=[14, 3])), "/stage/pump_rate_limits_m3_min", "lo < hi, got [14, 3]")
case("size-spread-one", lambda d: setp(d, "/proppant/size_spread", 1.0), "/proppant/size_spread", "must be in [0, 1), got 1.0")
case("one-wing-too-many", lambda d: setp(d, "/stage", dict(STAGE, wings=3)), "/stage/wings", "must be in [1, 2], got 3")

good = json.dumps(BASE, indent=2) + "\n"
t = good.replace('"velocity_m_s": 0.27', '"velocity_m_s": NaN')
write("nan-velocity", t, linecol(t, "NaN"), "JSON has no NaN or Infinity")
t = good.replace('"concentration": 0.08', '"concentration": Infinity')
write("infinite-concentration", t, linecol(t, "Infinity"), "JSON has no NaN or Infinity")
t = good.replace('"fluid": {', '"fluid": {\n    // thin gel\n', 1)
write("comment", t, linecol(t, "//"), "comments are not JSON")
t = good.replace('"duration_s": 5\n', '"duration_s": 5,\n')
write("trailing-comma", t, linecol(t, "}\n  }\n}"), "syntax error")
t = good.replace('"viscosity_mPa_s": 20', '"viscosity_mPa_s": 20,\n    "viscosity_mPa_s": 40')
write("duplicate-key", t, "/fluid/viscosity_mPa_s", "duplicate key")
write("empty", "", "", "the file is empty")
write("array-not-object", "[1, 2, 3]\n", "/", "a design must be a JSON object, got array")
raw = good.replace('"name": "bad-case"', '"name": "bad-case", "description": "Longmaxi \xff"').encode("latin-1")
t = raw.decode("latin-1")
write("invalid-utf8", None, linecol(t, "\xff"), "invalid UTF-8 (byte 0xFF)", binary=raw)
# Text the JSON library reads badly on its own: overflow without a position, unbounded depth.
t = good.replace('"viscosity_mPa_s": 20', '"viscosity_mPa_s": 1e400')
write("number-overflow", t, linecol(t, "1e400"), "number 1e400 overflows a double")
t = good.replace('"velocity_m_s": 0.27', '"velocity_m_s": -' + "9" * 400)
write("long-integer-overflow", t, linecol(t, "-999"), "overflows a double")
t = good.replace('"name": "bad-case"', '"name": "bad-case", "notes": ' + "[" * 100 + "]" * 100)
# The root object is level 1: the 64th "[" opens level 65.
write("nested-too-deep", t, linecol(t, "[", after=63), "nested deeper than 64")
# Cut after an opening brace: the parser meets the end one past the last character.
t = good[: good.index('"injection"') + len('"injection": {')]
write("truncated", t, linecol(t + " ", '"injection": {', after=len('"injection": {')), "unexpected end of input")
t = good.replace('"name": "bad-case"', '"name": "bad\tcase"')
write("control-character", t, linecol(t, "\t"), "control character U+0009")
t = good.replace('"name": "bad-case"', '"name": "bad-case", "description": "\\ud800"')
# The parser stops at the quote after the escape: it needs the low half first.
write("lone-surrogate", t, linecol(t, '\\ud800"', after=6), "surrogate U+D800..U+DBFF must be followed by")

with open(os.path.join(here, "expected.tsv"), "w") as f:
    f.write("# file\twhere (JSON pointer, line:column, or empty)\tfragment of the one message\n")
    for r in rows:
        f.write("\t".join(r) + "\n")
print(len(rows), "cases")
