#!/usr/bin/env python3
"""Generates the bad-input corpus of the `restitution` CLI.

Run from anywhere (Python 3, standard library only):

    python3 tests/bad_inputs/gen.py

It deletes and rewrites `tests/bad_inputs/scenes/*.json` (mutated scene files) and
`tests/bad_inputs/cases.json` (the manifest). The output is deterministic: there is no
randomness, and running it twice gives byte-identical files.

Manifest (`cases.json`): a pretty-printed JSON array sorted by "id"; each case has
  id          unique name, e.g. "model_a.dt.neg"
  args        argv after the program name; "{dir}" = absolute path of tests/bad_inputs,
              "{tmp}" = a fresh empty temporary directory for the case
  stdin       (optional) path relative to tests/bad_inputs fed on standard input
  stdout      (optional) "closed" (reader end closed before the program writes) or
              "full" (stdout is /dev/full); default: captured
  status      expected exit status: 0 success, 1 program error, 2 clap parse error
  stderr      fragments that must all appear in stderr (case-sensitive)
  stdout_has  fragments that must all appear in stdout
  why         one sentence: what the case checks
The runner also requires, for every case: no "panicked" in stderr, no death by signal,
status not 101/134, at most 60 s, and stderr beginning with "error" when status != 0.

Expectations are derived from the scene schema (src/scene/spec.rs: which fields are
required, their types, what `validate` checks) and from the intended behaviour of the
CLI, never from what some binary prints. See README.md beside this file.

Scene files are named after their case id in upper case (scenes/MODEL_A.DT.NEG.json is
case "model_a.dt.neg", extension ".json"): error messages quote the file's path, and an
upper-case name cannot supply a (lower-case, case-sensitive) field-name fragment.

Base scenes: `model_a` and `oblique` are the output of
`restitution preset model-a --radius-over-d0 5` and
`restitution preset oblique --n-disk 100 --n-wall 100` (embedded below so that this
script needs no binary); `square` (triangular disk on a square_rect wall) and `mixed`
(mixed_disk on a potential wall plus an idle random_band body) are written by hand.
"""

import copy
import json
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")

# ---------------------------------------------------------------------------------------
# Base scenes
# ---------------------------------------------------------------------------------------

MODEL_A = {
    "bodies": [
        {
            "name": "disk",
            "lattice": {"kind": "triangular_disk", "radius_over_d0": 5.0, "theta": 0.0},
            "springs": {
                "nearest": {"ka": 1.0, "kb": 0.0, "eta": 0.0},
                "next_nearest": None,
                "unit": "bond_length",
                "unit_body": None,
            },
            "point_mass": 1.0,
            "position": [0.0, 1.13],
            "velocity": [0.0, -0.1],
            "omega": 0.0,
            "temperature": 0.0,
            "fixed": [],
        }
    ],
    "interactions": [
        {"kind": "potential_wall", "body": "disk", "a0": 500.0, "v0": 50.0, "y_wall": 0.0, "points": "all"}
    ],
    "integrator": "rk4",
    "dt": 0.00032,
    "stop": {"t_max": 61.3, "at_separation": True, "after": 0.0},
    "seed": 0,
    "checks": {"finite_every": 10, "energy_every": 200, "energy_bound": 0.01, "inversion_every": 0},
    "dashpot": "full",
}

OBLIQUE = {
    "bodies": [
        {
            "name": "disk",
            "lattice": {
                "kind": "random_disk",
                "n": 100,
                "radius": 1.0,
                "sampling": "uniform",
                "roughness": 0.03,
                "roughness_mode": "isotropic",
                "options": {"ring": True, "sliver_factor": 3.0},
            },
            "springs": {
                "nearest": {"ka": 1.0, "kb": 0.001, "eta": 0.0},
                "next_nearest": None,
                "unit": "bond_length",
                "unit_body": None,
            },
            "point_mass": 1.0,
            "position": [0.0, 1.27],
            "velocity": [0.057735026918962574, -0.1],
            "omega": 0.0,
            "temperature": 0.0,
            "fixed": [],
        },
        {
            "name": "wall",
            "lattice": {"kind": "random_rect", "n": 100, "width": 8.0, "height": 2.0, "roughness": 0.03},
            "springs": {
                "nearest": {"ka": 10.0, "kb": 0.001, "eta": 0.0},
                "next_nearest": None,
                "unit": "bond_length",
                "unit_body": "disk",
            },
            "point_mass": 1.0,
            "position": [0.0, 0.0],
            "velocity": [0.0, 0.0],
            "omega": 0.0,
            "temperature": 0.0,
            "fixed": ["left", "right"],
        },
    ],
    "interactions": [
        {"kind": "surface_contact", "disk": "disk", "wall": "wall", "a0": 300.0, "v0": 150.0, "l_th": None}
    ],
    "integrator": "forest_ruth",
    "dt": 0.001,
    "stop": {"t_max": 42.7, "at_separation": True, "after": 0.0},
    "seed": 1,
    "checks": {"finite_every": 10, "energy_every": 200, "energy_bound": 0.01, "inversion_every": 0},
    "dashpot": "full",
}

# Hand-written: the model-A disk dropped on a 41 x 6 square_rect wall (NN + NNN springs,
# bottom row fixed) through a surface contact. Optional fields are left at their defaults.
SQUARE = {
    "bodies": [
        {
            "name": "disk",
            "lattice": {"kind": "triangular_disk", "radius_over_d0": 5.0, "theta": 0.0},
            "springs": {"nearest": {"ka": 1.0, "kb": 0.0, "eta": 0.0}, "unit": "bond_length"},
            "point_mass": 1.0,
            "position": [0.0, 1.27],
            "velocity": [0.0, -0.1],
        },
        {
            "name": "wall",
            "lattice": {"kind": "square_rect", "nx": 41, "ny": 6, "spacing": 0.2},
            "springs": {
                "nearest": {"ka": 10.0, "kb": 0.0, "eta": 0.0},
                "next_nearest": {"ka": 5.0, "kb": 0.0, "eta": 0.0},
                "unit": "bond_length",
                "unit_body": "disk",
            },
            "point_mass": 1.0,
            "position": [0.0, 0.0],
            "velocity": [0.0, 0.0],
            "fixed": ["bottom"],
        },
    ],
    "interactions": [{"kind": "surface_contact", "disk": "disk", "wall": "wall", "a0": 300.0, "v0": 150.0}],
    "integrator": "forest_ruth",
    "dt": 0.0005,
    "stop": {"t_max": 42.7},
}

# Hand-written: a 100-point mixed disk (triangular interior) on model A's potential wall,
# plus an idle random_band body far away (no interaction acts on it).
MIXED = {
    "bodies": [
        {
            "name": "disk",
            "lattice": {
                "kind": "mixed_disk",
                "interior": "triangular",
                "n": 100,
                "exterior_width": None,
                "theta": 0.0,
                "roughness": 0.0,
            },
            "springs": {"nearest": {"ka": 1.0}, "unit": "bond_length"},
            "position": [0.0, 1.13],
            "velocity": [0.0, -0.1],
        },
        {
            "name": "band",
            "lattice": {"kind": "random_band", "n": 40, "length": 2.0, "width": 0.4},
            "springs": {"nearest": {"ka": 1.0}, "unit": "bond_length"},
            "position": [10.0, 10.0],
        },
    ],
    "interactions": [
        {"kind": "potential_wall", "body": "disk", "a0": 500.0, "v0": 50.0, "y_wall": 0.0, "points": "all"}
    ],
    "integrator": "rk4",
    "dt": 0.00032,
    "stop": {"t_max": 61.3},
    "seed": 3,
}

BASES = [("model_a", MODEL_A), ("oblique", OBLIQUE), ("square", SQUARE), ("mixed", MIXED)]
# Bases on which the first numeric leaf of every object also gets the null and 1e400
# mutations (every leaf gets the string one, once per schema key over all bases).
FULL_TYPE_BASES = {"model_a"}

# ---------------------------------------------------------------------------------------
# Schema of the numeric leaves (from src/scene/spec.rs and the intended validation rules)
#   t:    "f64" or "u64" (u64/usize: negative or fractional numbers do not parse)
#   req:  required (no serde default): dropping it is a "missing field" error
#   neg/zero: "bad" = parses but validation rejects it; "ok" = valid; None = no case
#             (for u64, "neg" is always a parse error)
# Keys: body fields "bodies[].f", lattice fields "lattice:<kind>.f", interaction fields
# "interaction:<kind>.f", other fields their path; array elements "[]".
# ---------------------------------------------------------------------------------------

F = "f64"
U = "u64"
RULES = {
    "dt": dict(t=F, req=True, neg="bad", zero="bad"),
    "seed": dict(t=U, req=False),
    "stop.t_max": dict(t=F, req=True, neg="bad", zero="bad"),
    "stop.after": dict(t=F, req=False, neg="bad", zero="ok"),
    "checks.finite_every": dict(t=U, req=False, zero=None),  # 0: "never" or invalid? ambiguous
    "checks.energy_every": dict(t=U, req=False, zero="ok"),
    "checks.energy_bound": dict(t=F, req=False, neg="bad", zero="bad"),
    "checks.inversion_every": dict(t=U, req=False, zero="ok"),
    "bodies[].point_mass": dict(t=F, req=False, neg="bad", zero="bad"),
    "bodies[].position[0]": dict(t=F, req=False, neg=None, zero=None),
    "bodies[].position[1]": dict(t=F, req=False, neg=None, zero=None),  # below the wall: see specials
    "bodies[].velocity[0]": dict(t=F, req=False, neg=None, zero=None),
    "bodies[].velocity[1]": dict(t=F, req=False, neg=None, zero=None),  # 0 or up: "never reach", specials
    "bodies[].omega": dict(t=F, req=False, neg="ok", zero="ok"),
    "bodies[].temperature": dict(t=F, req=False, neg="bad", zero="ok"),
    "bodies[].springs.nearest.ka": dict(t=F, req=True, neg="bad", zero="bad"),
    "bodies[].springs.nearest.kb": dict(t=F, req=False, neg="bad", zero="ok"),
    "bodies[].springs.nearest.eta": dict(t=F, req=False, neg="bad", zero="ok"),
    "bodies[].springs.next_nearest.ka": dict(t=F, req=True, neg="bad", zero="bad"),
    "bodies[].springs.next_nearest.kb": dict(t=F, req=False, neg="bad", zero="ok"),
    "bodies[].springs.next_nearest.eta": dict(t=F, req=False, neg="bad", zero="ok"),
    "lattice:triangular_disk.radius_over_d0": dict(t=F, req=True, neg="bad", zero="bad"),
    "lattice:triangular_disk.theta": dict(t=F, req=False, neg="ok", zero="ok"),
    "lattice:square_rect.nx": dict(t=U, req=True, zero="bad"),
    "lattice:square_rect.ny": dict(t=U, req=True, zero="bad"),
    "lattice:square_rect.spacing": dict(t=F, req=True, neg="bad", zero="bad"),
    "lattice:random_disk.n": dict(t=U, req=True, zero="bad"),
    "lattice:random_disk.radius": dict(t=F, req=False, neg="bad", zero="bad"),
    "lattice:random_disk.roughness": dict(t=F, req=False, neg="bad", zero="ok"),
    "lattice:random_disk.options.sliver_factor": dict(t=F, req=False, neg=None, zero=None),
    "lattice:random_rect.n": dict(t=U, req=True, zero="bad"),
    "lattice:random_rect.width": dict(t=F, req=True, neg="bad", zero="bad"),
    "lattice:random_rect.height": dict(t=F, req=True, neg="bad", zero="bad"),
    "lattice:random_rect.roughness": dict(t=F, req=False, neg="bad", zero="ok"),
    "lattice:mixed_disk.n": dict(t=U, req=True, zero="bad"),
    "lattice:mixed_disk.theta": dict(t=F, req=False, neg="ok", zero="ok"),
    "lattice:mixed_disk.roughness": dict(t=F, req=False, neg="bad", zero="ok"),
    "lattice:random_band.n": dict(t=U, req=True, zero="bad"),
    "lattice:random_band.length": dict(t=F, req=True, neg="bad", zero="bad"),
    "lattice:random_band.width": dict(t=F, req=True, neg="bad", zero="bad"),
    "interaction:potential_wall.a0": dict(t=F, req=True, neg="bad", zero="bad"),
    "interaction:potential_wall.v0": dict(t=F, req=True, neg="bad", zero="bad"),
    "interaction:potential_wall.y_wall": dict(t=F, req=False, neg=None, zero=None),
    "interaction:surface_contact.a0": dict(t=F, req=True, neg="bad", zero="bad"),
    "interaction:surface_contact.v0": dict(t=F, req=True, neg="bad", zero="bad"),
}

# Fields whose value is a string/enum/null and that are required (dropping them is an error).
REQUIRED_NON_NUMERIC = {
    "bodies", "integrator", "stop", "bodies[].name", "bodies[].lattice", "bodies[].springs",
    "bodies[].springs.nearest", "lattice:mixed_disk.interior",
    "interaction:potential_wall.body", "interaction:surface_contact.disk",
    "interaction:surface_contact.wall",
}

# ---------------------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------------------

RAW = "__RAW__"  # raw(x) values are written verbatim into the JSON text


def raw(text):
    return RAW + text + RAW


def dumps(scene):
    text = json.dumps(scene, indent=1, ensure_ascii=False)
    return re.sub('"' + RAW + "(.*?)" + RAW + '"', lambda m: m.group(1), text) + "\n"


def path_str(path):
    out = ""
    for p in path:
        if isinstance(p, int):
            out += "[%d]" % p
        else:
            out += ("." if out else "") + p
    return out


def generic_key(scene, path):
    """Schema key of a leaf: indices wildcarded, lattice/interaction kinds spelt out."""
    if len(path) >= 3 and path[0] == "bodies" and path[2] == "lattice" and len(path) > 3:
        kind = scene["bodies"][path[1]]["lattice"]["kind"]
        return "lattice:%s.%s" % (kind, re.sub(r"\[\d+\]", "[]", path_str(path[3:])))
    if len(path) >= 2 and path[0] == "interactions" and len(path) > 2:
        kind = scene["interactions"][path[1]]["kind"]
        return "interaction:%s.%s" % (kind, re.sub(r"\[\d+\]", "[]", path_str(path[2:])))
    return re.sub(r"^bodies\[\d+\]", "bodies[]", path_str(path))


def parse_frag(path):
    """The JSON path a parse error names. Inside the internally tagged `lattice` and
    `interactions[k]` enums serde buffers the content, so the path may stop there."""
    if len(path) >= 3 and path[0] == "bodies" and path[2] == "lattice":
        return path_str(path[:3])
    if len(path) >= 2 and path[0] == "interactions":
        return path_str(path[:2])
    return path_str(path)


def missing_frag(name):
    """A missing field is named by its name; a one-letter name (`n`, `g`) would match any
    message, so it is taken with the backticks serde puts around it."""
    return name if len(name) > 1 else "`%s`" % name


def val_frag(path):
    return "`%s`" % path_str(path)


def get(obj, path):
    for p in path:
        obj = obj[p]
    return obj


def put(scene, path, value):
    s = copy.deepcopy(scene)
    get(s, path[:-1])[path[-1]] = value
    return s


def drop(scene, path):
    s = copy.deepcopy(scene)
    del get(s, path[:-1])[path[-1]]
    return s


def leaves(obj, path=()):
    """Numeric leaves (not bools), in document order."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from leaves(v, path + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from leaves(v, path + (i,))
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield path, obj


def objects(obj, path=()):
    """Every JSON object (for the unknown-field mutation), in document order."""
    if isinstance(obj, dict):
        yield path, obj
        for k, v in obj.items():
            yield from objects(v, path + (k,))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from objects(v, path + (i,))


def slug(path):
    return path_str(path).replace("[", "").replace("]", "")


# ---------------------------------------------------------------------------------------
# Case collection
# ---------------------------------------------------------------------------------------

CASES = []
FILES = {}  # file name -> text


def add(id, args, status, stderr=(), why="", stdout_has=(), stdin=None, stdout=None):
    case = {"id": id, "args": list(args), "status": status, "stderr": list(stderr)}
    if stdout_has:
        case["stdout_has"] = list(stdout_has)
    if stdin is not None:
        case["stdin"] = stdin
    if stdout is not None:
        case["stdout"] = stdout
    case["why"] = why
    assert all(c["id"] != id for c in CASES), id
    assert status == 0 or stderr, id
    CASES.append(case)


def fname(id):
    """Scene file name of a case: its id in upper case, so that the file's path (which
    error messages may quote) can never supply a lower-case field-name fragment."""
    return id.upper() + ".json"


def scene_case(id, content, status, stderr, why, extra_args=(), stdout_has=None):
    """A scene file case: content is a dict (serialised) or a str (written verbatim)."""
    name = fname(id)
    FILES[name] = content if isinstance(content, str) else dumps(content)
    if stdout_has is None:
        stdout_has = ['"e"'] if status == 0 else []
    add(id, ["scene", "{dir}/scenes/" + name] + list(extra_args), status, stderr, why, stdout_has)


E = ['"e"']
NEVER = "never reach"


def systematic():
    seen = set()
    for base, scene in BASES:
        full = base in FULL_TYPE_BASES
        for path, value in leaves(scene):
            key = generic_key(scene, path)
            if key not in RULES:
                raise SystemExit("no schema rule for numeric leaf %s (%s)" % (path_str(path), key))
            r = RULES[key]
            p, sl = path_str(path), slug(path)

            def once(mut):
                k = (key, mut)
                if k in seen:
                    return False
                seen.add(k)
                return True

            pf = parse_frag(path)
            # null and 1e400 behave alike for every f64 of one object: one leaf per object.
            holder = generic_key(scene, path[:-1] + ("x",))[:-2]
            first_in_object = ("holder", holder) not in seen
            seen.add(("holder", holder))
            first_f64 = r["t"] == F and ("holder_f64", holder) not in seen
            if r["t"] == F:
                seen.add(("holder_f64", holder))
            if once("string"):
                scene_case("%s.%s.string" % (base, sl), put(scene, path, str(value)), 1, [pf],
                           "`%s` given as a string is a type error naming its path" % p)
            if full and first_in_object and once("null"):
                scene_case("%s.%s.null" % (base, sl), put(scene, path, None), 1, [pf],
                           "`%s` given as null is a type error naming its path" % p)
            if full and first_f64 and once("1e400"):
                scene_case("%s.%s.1e400" % (base, sl), put(scene, path, raw("1e400")), 1, [pf],
                           "`%s` = 1e400 is out of f64 range: a parse error naming its path" % p)
            if r["t"] == U:
                if once("neg"):
                    scene_case("%s.%s.neg" % (base, sl), put(scene, path, -1), 1, [pf],
                               "`%s` = -1 does not parse as an unsigned integer" % p)
                if once("fraction"):
                    scene_case("%s.%s.fraction" % (base, sl), put(scene, path, 1.5), 1, [pf],
                               "`%s` = 1.5 does not parse as an unsigned integer" % p)
            elif r.get("neg") == "bad" and once("neg"):
                scene_case("%s.%s.neg" % (base, sl), put(scene, path, -1.0), 1, [val_frag(path)],
                           "`%s` = -1 parses but is rejected by validation" % p)
            if r.get("zero") == "bad" and once("zero"):
                scene_case("%s.%s.zero" % (base, sl), put(scene, path, 0), 1, [val_frag(path)],
                           "`%s` = 0 parses but is rejected by validation" % p)
            if r["req"] and once("drop"):
                scene_case("%s.%s.missing" % (base, sl), drop(scene, path), 1, [missing_frag(path[-1])],
                           "dropping the required `%s` is a missing-field error naming it" % p)
        # Required non-numeric fields.
        for path, obj in objects(scene):
            for k in obj:
                fpath = path + (k,)
                key = generic_key(scene, fpath)
                if key in REQUIRED_NON_NUMERIC and ("drop", key) not in seen:
                    seen.add(("drop", key))
                    scene_case("%s.%s.missing" % (base, slug(fpath)), drop(scene, fpath), 1, [missing_frag(k)],
                               "dropping the required `%s` is a missing-field error naming it" % path_str(fpath))
        # An unknown field in every kind of object.
        for path, obj in objects(scene):
            if path and path[-1] in ("position", "velocity"):
                continue
            key = generic_key(scene, path + ("x",))[:-2] or "<root>"
            if ("unknown", key) in seen:
                continue
            seen.add(("unknown", key))
            name = "bogus_" + (slug(path).replace(".", "_") or "root")
            s = copy.deepcopy(scene)
            get(s, path)[name] = 1.0
            scene_case("%s.%s.unknown" % (base, slug(path) or "root"), s, 1, [name],
                       "an unknown field in `%s` is rejected, naming the field" % (path_str(path) or "the scene"))


def with_interaction(scene, it):
    s = copy.deepcopy(scene)
    s["interactions"].append(it)
    return s


def specials():
    A, O, S, M = MODEL_A, OBLIQUE, SQUARE, MIXED
    a_text = dumps(A)

    # Bases and valid mutations: must succeed.
    for base, scene in BASES:
        scene_case(base + ".base", scene, 0, [], "the unmutated %s base scene runs and prints e" % base)
    scene_case("model_a.valid.v_0.2", put(A, ("bodies", 0, "velocity"), [0.0, -0.2]), 0, [],
               "model A at twice the impact speed is valid")
    scene_case("model_a.valid.theta_0.3", put(A, ("bodies", 0, "lattice", "theta"), 0.3), 0, [],
               "model A at orientation 0.3 rad is valid")
    scene_case("model_a.valid.a0_x2", put(A, ("interactions", 0, "a0"), 1000.0), 0, [],
               "a stiffer wall (a0 = 1000) is valid")
    s = put(put(A, ("interactions", 0, "a0"), 250.0), ("bodies", 0, "position"), [0.0, 1.25])
    scene_case("model_a.valid.a0_half_raised", s, 0, [],
               "a softer wall (a0 = 250) with the disk raised above its range (40/a0) is valid")
    scene_case("model_a.valid.velocity_verlet", put(A, ("integrator",), "velocity_verlet"), 0, [],
               "the velocity_verlet integrator is valid")
    minimal = {
        "bodies": [{"name": "disk", "lattice": {"kind": "triangular_disk", "radius_over_d0": 5.0},
                    "springs": {"nearest": {"ka": 1.0}}, "position": [0.0, 1.13], "velocity": [0.0, -0.1]}],
        "interactions": [{"kind": "potential_wall", "body": "disk", "a0": 500.0, "v0": 50.0}],
        "integrator": "rk4", "dt": 0.00032, "stop": {"t_max": 61.3},
    }
    scene_case("model_a.valid.defaults_dropped", minimal, 0, [],
               "model A with every optional field dropped (serde defaults) is valid")

    # Whole-file syntax errors.
    scene_case("file.empty", "", 1, ["line"], "an empty file is a JSON syntax error")
    scene_case("file.whitespace", " \n\t\n", 1, ["line"], "a file of whitespace is a JSON syntax error")
    scene_case("file.truncated", a_text[: len(a_text) // 2], 1, ["line"],
               "a scene cut in the middle is a JSON syntax error")
    scene_case("file.not_json", "this is not a scene\n", 1, ["line"], "plain text is a JSON syntax error")
    scene_case("file.trailing_garbage", a_text + "}\n", 1, ["line"],
               "text after the scene object is a JSON syntax error")
    scene_case("file.trailing_comma", a_text.rstrip().rstrip("}").rstrip() + ",\n}\n", 1, ["line"],
               "a trailing comma is a JSON syntax error")
    scene_case("file.comment", "// model A\n" + a_text, 1, ["line"], "comments are not JSON")
    scene_case("file.bom", "\ufeff" + a_text, 1, ["line"], "a UTF-8 byte-order mark is not valid JSON")
    scene_case("file.single_quotes", a_text.replace('"', "'"), 1, ["line"],
               "single-quoted strings are a JSON syntax error")
    assert '"dt": 0.00032,' in a_text
    scene_case("file.duplicate_dt", a_text.replace('"dt": 0.00032,', '"dt": 0.00032,\n "dt": 0.001,'), 1, ["dt"],
               "a key given twice (`dt`) is an error naming it")
    FILES[fname("file.bad_utf8")] = None  # written as bytes below
    add("file.bad_utf8", ["scene", "{dir}/scenes/" + fname("file.bad_utf8")], 1, [fname("file.bad_utf8")],
        "a file that is not UTF-8 is an error naming the file")

    # Type errors of whole objects / arrays.
    P = lambda *p: tuple(p)
    for id, path, value, frag, why in [
        ("model_a.bodies.object", P("bodies"), {}, "bodies", "`bodies` as an object instead of an array"),
        ("model_a.bodies.empty", P("bodies"), [], "`bodies`", "a scene without bodies is rejected by validation"),
        ("model_a.stop.number", P("stop"), 40, "stop", "`stop` as a number instead of an object"),
        ("model_a.interactions.object", P("interactions"), {}, "interactions", "`interactions` as an object"),
        ("model_a.integrator.unknown", P("integrator"), "euler", "integrator", "an unknown integrator name"),
        ("model_a.integrator.number", P("integrator"), 4, "integrator", "`integrator` as a number"),
        ("model_a.integrator.respa_unit", P("integrator"), "respa", "integrator",
         "`respa` needs its `inner` count: the bare string is a type error"),
        ("model_a.integrator.respa_missing_inner", P("integrator"), {"respa": {}}, "inner",
         "`respa` without `inner` is a missing-field error"),
        ("model_a.integrator.respa_inner_neg", P("integrator"), {"respa": {"inner": -1}}, "integrator",
         "`integrator.respa.inner` = -1 does not parse as unsigned"),
        ("model_a.integrator.respa_inner_zero", P("integrator"), {"respa": {"inner": 0}}, "`integrator.respa.inner`",
         "r-RESPA with 0 fast substeps is rejected by validation"),
        ("model_a.integrator.respa_unknown", P("integrator"), {"respa": {"inner": 2, "bogus_respa": 1}}, "bogus_respa",
         "an unknown field inside the respa variant is rejected"),
        ("model_a.dashpot.unknown", P("dashpot"), "sideways", "dashpot", "an unknown dashpot mode"),
        ("model_a.stop.at_separation.string", P("stop", "at_separation"), "yes", "stop.at_separation",
         "`stop.at_separation` as a string instead of a bool"),
        ("model_a.stop.at_separation.number", P("stop", "at_separation"), 1, "stop.at_separation",
         "`stop.at_separation` as a number instead of a bool"),
        ("model_a.seed.2pow64", P("seed"), 18446744073709551616, "seed", "`seed` = 2^64 overflows u64"),
        ("model_a.bodies0.name.number", P("bodies", 0, "name"), 7, "bodies[0].name", "a body name as a number"),
        ("model_a.bodies0.name.null", P("bodies", 0, "name"), None, "bodies[0].name", "a body name as null"),
        ("model_a.bodies0.name.empty", P("bodies", 0, "name"), "", "`bodies[0].name`",
         "an empty body name is rejected by validation"),
        ("model_a.bodies0.lattice.string", P("bodies", 0, "lattice"), "triangular_disk", "bodies[0].lattice",
         "`lattice` as a string instead of an object"),
        ("model_a.bodies0.lattice.kind_unknown", P("bodies", 0, "lattice", "kind"), "hexagonal_disk",
         "bodies[0].lattice", "an unknown lattice kind"),
        ("model_a.bodies0.lattice.kind_number", P("bodies", 0, "lattice", "kind"), 1, "bodies[0].lattice",
         "a lattice kind as a number"),
        ("model_a.bodies0.springs.unit.unknown", P("bodies", 0, "springs", "unit"), "metres",
         "bodies[0].springs.unit", "an unknown stiffness unit"),
        ("model_a.bodies0.springs.unit_body.number", P("bodies", 0, "springs", "unit_body"), 0,
         "bodies[0].springs.unit_body", "`unit_body` as a number instead of a body name"),
        ("model_a.bodies0.springs.unit_body.nobody", P("bodies", 0, "springs", "unit_body"), "nobody",
         "`bodies[0].springs.unit_body`", "`unit_body` naming no body is rejected by validation"),
        ("model_a.bodies0.springs.next_nearest.string", P("bodies", 0, "springs", "next_nearest"), "none",
         "bodies[0].springs.next_nearest", "`next_nearest` as a string"),
        ("model_a.bodies0.position.short", P("bodies", 0, "position"), [0.0], "bodies[0].position",
         "a position with one component"),
        ("model_a.bodies0.position.long", P("bodies", 0, "position"), [0.0, 1.13, 0.0], "bodies[0].position",
         "a position with three components"),
        ("model_a.bodies0.position.object", P("bodies", 0, "position"), {"x": 0.0, "y": 1.13},
         "bodies[0].position", "a position as an object instead of an array"),
        ("model_a.bodies0.position.string", P("bodies", 0, "position"), "0 1.13", "bodies[0].position",
         "a position as a string"),
        ("model_a.bodies0.velocity.empty", P("bodies", 0, "velocity"), [], "bodies[0].velocity",
         "a velocity with no components"),
        ("model_a.bodies0.velocity.nested", P("bodies", 0, "velocity"), [[0.0], [-0.1]], "bodies[0].velocity[0]",
         "a velocity component as an array"),
        ("model_a.bodies0.fixed.string", P("bodies", 0, "fixed"), "left", "bodies[0].fixed",
         "`fixed` as a string instead of an array"),
        ("model_a.bodies0.fixed.unknown_side", P("bodies", 0, "fixed"), ["middle"], "bodies[0].fixed",
         "an unknown side name in `fixed`"),
        ("model_a.bodies0.fixed.disk", P("bodies", 0, "fixed"), ["left"], "`bodies[0].fixed`",
         "fixing a side of a disk (not a rectangle) is rejected by validation"),
        ("model_a.interactions0.kind_unknown", P("interactions", 0, "kind"), "magnet", "interactions[0]",
         "an unknown interaction kind"),
        ("model_a.interactions0.body.number", P("interactions", 0, "body"), 0, "interactions[0]",
         "an interaction body as a number"),
        ("model_a.interactions0.body.nobody", P("interactions", 0, "body"), "nobody", "`interactions[0].body`",
         "an interaction naming no body is rejected by validation"),
        ("model_a.interactions0.points.unknown", P("interactions", 0, "points"), "some", "interactions[0]",
         "an unknown `points` choice of the potential wall"),
    ]:
        scene_case(id, put(A, path, value), 1, [frag], why + ".")
    scene_case("model_a.bodies0.lattice.kind_missing", drop(A, ("bodies", 0, "lattice", "kind")), 1, ["kind"],
               "a lattice without its `kind` tag is a missing-field error.")
    scene_case("model_a.interactions0.kind_missing", drop(A, ("interactions", 0, "kind")), 1, ["kind"],
               "an interaction without its `kind` tag is a missing-field error.")
    s = copy.deepcopy(A)
    s["bodies"].append(copy.deepcopy(A["bodies"][0]))
    scene_case("model_a.bodies.duplicate_name", s, 1, ["`bodies[", "].name`"],
               "two bodies named `disk` are rejected by validation (either index may be named).")

    # Numbers at the edges of f64 and the limits.
    scene_case("model_a.dt.underflow", put(A, ("dt",), raw("1e-400")), 1, ["`dt`"],
               "`dt` = 1e-400 parses as 0 and is rejected by validation.")
    scene_case("model_a.dt.negative_zero", put(A, ("dt",), raw("-0.0")), 1, ["`dt`"],
               "`dt` = -0.0 is not positive.")
    scene_case("model_a.dt.tiny_steps", put(A, ("dt",), 1e-300), 1, ["`dt`", "steps"],
               "`dt` = 1e-300 makes t_max/dt steps exceed the step limit.")
    scene_case("model_a.stop.t_max.huge_steps", put(A, ("stop", "t_max"), 1e300), 1, ["steps"],
               "`stop.t_max` = 1e300 makes t_max/dt steps exceed the step limit.")
    scene_case("model_a.stop.after.equal_t_max", put(A, ("stop", "after"), 61.3), 1, ["`stop.after`"],
               "`stop.after` must be below `stop.t_max` (equal here).")
    scene_case("model_a.stop.after.above_t_max", put(A, ("stop", "after"), 100.0), 1, ["`stop.after`"],
               "`stop.after` must be below `stop.t_max` (above here).")
    scene_case("model_a.bodies0.lattice.radius_over_d0.too_small", put(A, ("bodies", 0, "lattice", "radius_over_d0"), 0.5),
               1, ["`bodies[0].lattice.radius_over_d0`"], "R/d0 = 0.5 is too small to make a disk.")
    scene_case("model_a.bodies0.lattice.radius_over_d0.x1e5", put(A, ("bodies", 0, "lattice", "radius_over_d0"), 5e5),
               1, ["bodies[0].lattice", "points"], "R/d0 scaled by 1e5 exceeds the point limit.")
    scene_case("model_a.bodies0.lattice.radius_over_d0.1e6", put(A, ("bodies", 0, "lattice", "radius_over_d0"), 1e6),
               1, ["bodies[0].lattice", "points"], "R/d0 = 1e6 exceeds the point limit.")
    s = copy.deepcopy(A)
    s["interactions"] += [{"kind": "gravity", "body": "disk", "g": [0, 0]} for _ in range(5000)]
    compact = json.dumps(s, separators=(",", ":")).replace('},{"kind"', '},\n{"kind"') + "\n"
    scene_case("model_a.interactions.5000_gravity", compact, 1, ["`interactions`"],
               "5000 interactions exceed the interaction limit.")

    # Build-time geometry errors (spec.rs build).
    scene_case("model_a.bodies0.position.below_wall", put(A, ("bodies", 0, "position"), [0.0, -1.0]), 1,
               ["`interactions[0].y_wall`"], "a disk starting below the potential wall is rejected (bodies overlap).")
    scene_case("model_a.interactions0.y_wall.above_disk", put(A, ("interactions", 0, "y_wall"), 5.0), 1,
               ["`interactions[0].y_wall`"], "a potential wall above the disk is rejected (bodies overlap).")

    # Runtime: the disk can never reach the wall.
    for id, v, why in [
        ("at_rest", [0.0, 0.0], "a disk at rest above the wall with no force on it"),
        ("moving_up", [0.0, 0.1], "a disk moving away from the wall"),
        ("moving_parallel", [0.1, 0.0], "a disk moving parallel to the wall"),
    ]:
        scene_case("model_a.never." + id, put(A, ("bodies", 0, "velocity"), v), 1, [NEVER], why + " never reaches it.")
    scene_case("model_a.never.too_far", put(A, ("bodies", 0, "position"), [0.0, 100.0]), 1, [NEVER],
               "a disk 100 R above the wall at 0.1 c cannot reach it within t_max = 61.3.")
    s = with_interaction(put(A, ("bodies", 0, "velocity"), [0.0, 0.0]), {"kind": "gravity", "body": "disk", "g": [0.0, 0.01]})
    scene_case("model_a.never.gravity_up", s, 1, [NEVER], "a disk at rest pulled away from the wall never reaches it.")
    scene_case("oblique.never.at_rest", put(O, ("bodies", 0, "velocity"), [0.0, 0.0]), 1, [NEVER],
               "the oblique disk at rest above the elastic wall never reaches it.")

    # The options of Ch. 4-5's unstated choices: bad values name their path; good ones run.
    for id, path, value, frags, why in [
        ("options.surface_bogus", ("bodies", 1, "lattice", "surface"), "bogus", ["bodies[1].lattice", "surface"],
         "an unknown wall surface (chain | hull)"),
        ("options.roughness_draw_bogus", ("bodies", 0, "lattice", "roughness_draw"), "sometimes", ["bodies[0].lattice", "roughness_draw"],
         "an unknown roughness draw (redraw | plain)"),
        ("options.roughness_seed_negative", ("bodies", 0, "lattice", "roughness_seed"), -1, ["bodies[0].lattice", "roughness_seed"],
         "a negative roughness seed"),
        ("options.ends_number", ("interactions", 0, "ends"), 3, ["interactions[0]", "ends"],
         "a number for the contact's ends rule (vertex | normal)"),
    ]:
        scene_case("oblique." + id, put(O, path, value), 1, frags, why + " is an error naming it.")
    s = put(put(O, ("bodies", 1, "lattice", "surface"), "hull"), ("interactions", 0, "ends"), "normal")
    s = put(put(s, ("bodies", 0, "lattice", "roughness_draw"), "plain"), ("bodies", 0, "lattice", "roughness_seed"), 7)
    scene_case("oblique.valid.literal_options", s, 0, [],
               "the oblique scene with the literal readings (hull wall, normal ends, plain roughness, own roughness seed) runs")

    # The cases of the original report (commit 4a68d27e), each with the behaviour expected.
    scene_case("report.a0_tiny", put(A, ("interactions", 0, "a0"), 1e-300), 1, ["starts inside the range"],
               "a0 = 1e-300 puts the disk inside the wall's range at t = 0: the velocity before the impact cannot be measured.")
    scene_case("report.point_mass_huge", put(A, ("bodies", 0, "point_mass"), 1e300), 0, [],
               "point masses of 1e300 m: the springs are negligible, every point reflects elastically off the exponential wall, e = 1.",
               stdout_has=['"e": 0.99999999'])
    scene_case("report.velocity_tiny", put(A, ("bodies", 0, "velocity"), [0.0, -1e-12]), 1, ["never reached the wall"],
               "a disk approaching at 1e-12 c does not arrive within t_max: no separation, and no false energy blow-up.")
    s = put(A, ("checks",), {"finite_every": 0, "energy_every": 0, "inversion_every": 0, "energy_bound": 1.0})
    scene_case("report.checks_off_dt_large", put(s, ("dt",), 0.5), 1, ["blew up", "non-finite energy"],
               "all checks off and dt = 0.5: the energy goes non-finite; that is a blow-up, not a number.")
    s = put(put(s, ("dt",), 0.05), ("bodies", 0, "lattice", "radius_over_d0"), 20.0)
    scene_case("report.checks_off_dt_0.05_r20", s, 1, ["blew up", "non-finite"],
               "the report's case: R/d0 = 20, all checks off, dt = 0.05: NaN at t_max is a blow-up, not 'did not leave the wall'.")
    s = put(put(A, ("stop", "t_max"), 1e300), ("bodies", 0, "velocity"), [0.0, 0.1])
    scene_case("report.t_max_huge_moving_away", s, 1, ["`dt`", "steps"],
               "t_max = 1e300 with the disk moving away: rejected by the step limit before it starts.")
    scene_case("report.after_huge", put(A, ("stop", "after"), 1e300), 1, ["`stop.after`"],
               "stop.after = 1e300 is not silently capped at t_max.")

    # Gravity / load interactions.
    G = {"kind": "gravity", "body": "disk", "g": [0.0, -0.001]}
    L = {"kind": "load", "body": "disk", "total": [0.0, -0.01]}
    for id, it, frags, why in [
        ("gravity.g_short", dict(G, g=[0.0]), ["interactions[1]"], "gravity `g` with one component"),
        ("gravity.g_string", dict(G, g="down"), ["interactions[1]"], "gravity `g` as a string"),
        ("gravity.g_1e400", dict(G, g=[0.0, raw("-1e400")]), ["interactions[1]"], "gravity `g` = -1e400 (out of range)"),
        ("gravity.g_missing", {"kind": "gravity", "body": "disk"}, [missing_frag("g")], "gravity without `g`"),
        ("gravity.body_nobody", dict(G, body="nobody"), ["`interactions[1].body`"], "gravity on a body that does not exist"),
        ("gravity.unknown", dict(G, bogus_gravity=1), ["bogus_gravity"], "an unknown field in a gravity interaction"),
        ("load.total_missing", {"kind": "load", "body": "disk"}, ["total"], "a load without `total`"),
        ("load.total_string", dict(L, total="down"), ["interactions[1]"], "a load `total` as a string"),
        ("load.body_nobody", dict(L, body="nobody"), ["`interactions[1].body`"], "a load on a body that does not exist"),
        ("load.body_missing", {"kind": "load", "total": [0.0, -0.01]}, ["body"], "a load without `body`"),
    ]:
        scene_case("model_a.interactions1." + id, with_interaction(A, it), 1, frags, why + ".")

    # Oblique: random lattices, surface contact, second body.
    for id, path, value, frags, why in [
        ("interactions0.l_th.neg", P("interactions", 0, "l_th"), -1.0, ["`interactions[0].l_th`"],
         "a negative contact threshold is rejected by validation"),
        ("interactions0.l_th.zero", P("interactions", 0, "l_th"), 0.0, ["`interactions[0].l_th`"],
         "a zero contact threshold is rejected by validation"),
        ("interactions0.l_th.string", P("interactions", 0, "l_th"), "0.1", ["interactions[0]"],
         "`l_th` as a string is a type error"),
        ("interactions0.l_th.huge", P("interactions", 0, "l_th"), 1.0, ["interactions[0]", "l_th"],
         "l_th = 1 R puts disk points within range of the wall at t = 0 (build rejects it)"),
        ("interactions0.disk.nobody", P("interactions", 0, "disk"), "nobody", ["`interactions[0].disk`"],
         "a contact naming no disk body"),
        ("interactions0.wall.nobody", P("interactions", 0, "wall"), "nobody", ["`interactions[0].wall`"],
         "a contact naming no wall body"),
        ("interactions0.wall.same_as_disk", P("interactions", 0, "wall"), "disk", ["`interactions[0].wall`"],
         "a contact whose disk and wall are the same body"),
        ("interactions0.folds.unknown", P("interactions", 0, "folds"), "sometimes", ["interactions[0]"],
         "an unknown fold rule"),
        ("bodies0.lattice.n.two", P("bodies", 0, "lattice", "n"), 2, ["`bodies[0].lattice.n`"],
         "a random disk of 2 points is rejected (n >= 3)"),
        ("bodies0.lattice.n.float", P("bodies", 0, "lattice", "n"), 100.0, ["bodies[0].lattice"],
         "n = 100.0 (a float) does not parse as an unsigned integer"),
        ("bodies0.lattice.n.1e12", P("bodies", 0, "lattice", "n"), 10 ** 12, ["bodies[0].lattice", "points"],
         "a random disk of 1e12 points exceeds the point limit"),
        ("bodies1.lattice.n.1e12", P("bodies", 1, "lattice", "n"), 10 ** 12, ["bodies[1].lattice", "points"],
         "a random wall of 1e12 points exceeds the point limit"),
        ("bodies0.lattice.sampling.unknown", P("bodies", 0, "lattice", "sampling"), "gaussian", ["bodies[0].lattice"],
         "an unknown sampling scheme"),
        ("bodies0.lattice.roughness_mode.unknown", P("bodies", 0, "lattice", "roughness_mode"), "tangent",
         ["bodies[0].lattice"], "an unknown roughness mode"),
        ("bodies0.lattice.options.ring.string", P("bodies", 0, "lattice", "options", "ring"), "yes",
         ["bodies[0].lattice"], "`options.ring` as a string instead of a bool"),
        ("bodies0.fixed.top", P("bodies", 0, "fixed"), ["top"], ["`bodies[0].fixed`"],
         "fixing a side of the random disk is rejected by validation"),
        ("bodies1.fixed.unknown_side", P("bodies", 1, "fixed"), ["left", "middle"], ["bodies[1].fixed"],
         "an unknown side name in the wall's `fixed`"),
        ("bodies1.name.duplicate", P("bodies", 1, "name"), "disk", ["`bodies[", "].name`"],
         "the wall renamed `disk` duplicates the disk's name"),
        ("bodies1.springs.unit_body.nobody", P("bodies", 1, "springs", "unit_body"), "nobody",
         ["`bodies[1].springs.unit_body`"], "the wall's `unit_body` names no body"),
        ("bodies1.velocity0.string", P("bodies", 1, "velocity", 0), "0", ["bodies[1].velocity[0]"],
         "a component of the second body's velocity as a string names bodies[1]"),
        ("bodies1.position1.1e400", P("bodies", 1, "position", 1), raw("1e400"), ["bodies[1].position[1]"],
         "a component of the second body's position out of range names bodies[1]"),
        ("bodies1.point_mass.zero", P("bodies", 1, "point_mass"), 0.0, ["`bodies[1].point_mass`"],
         "a zero point mass on the second body"),
        ("bodies1.temperature.neg", P("bodies", 1, "temperature"), -0.01, ["`bodies[1].temperature`"],
         "a negative temperature on the second body"),
        ("bodies1.springs.nearest.ka.neg", P("bodies", 1, "springs", "nearest", "ka"), -10.0,
         ["`bodies[1].springs.nearest.ka`"], "a negative spring constant on the second body"),
        ("bodies1.springs.nearest.eta.neg", P("bodies", 1, "springs", "nearest", "eta"), -1.0,
         ["`bodies[1].springs.nearest.eta`"], "a negative dashpot on the second body"),
    ]:
        scene_case("oblique." + id, put(O, path, value), 1, frags, why + ".")

    # Square wall.
    scene_case("square.bodies1.springs.next_nearest.missing", drop(S, ("bodies", 1, "springs", "next_nearest")), 1,
               ["`bodies[1].springs.next_nearest`"], "a square_rect wall has diagonal bonds: their spring law is required.")
    scene_case("square.bodies1.springs.next_nearest.null", put(S, ("bodies", 1, "springs", "next_nearest"), None), 1,
               ["`bodies[1].springs.next_nearest`"], "next_nearest = null on a square_rect wall is rejected like a missing law.")
    for f in ("nx", "ny"):
        scene_case("square.bodies1.lattice.%s.one" % f, put(S, ("bodies", 1, "lattice", f), 1), 1,
                   ["`bodies[1].lattice.%s`" % f], "a square_rect with %s = 1 is rejected (%s >= 2)." % (f, f))
    s = put(put(S, ("bodies", 1, "lattice", "nx"), 1000000), ("bodies", 1, "lattice", "ny"), 1000000)
    scene_case("square.bodies1.lattice.1e12_points", s, 1, ["bodies[1].lattice", "points"],
               "a 1e6 x 1e6 square_rect exceeds the point limit.")
    scene_case("square.bodies1.lattice.spacing.1e400", put(S, ("bodies", 1, "lattice", "spacing"), raw("1e400")), 1,
               ["bodies[1].lattice"], "a square_rect spacing out of f64 range is a parse error.")
    scene_case("square.bodies1.fixed.unknown_side", put(S, ("bodies", 1, "fixed"), ["bottom", "under"]), 1,
               ["bodies[1].fixed"], "an unknown side name in the square wall's `fixed`.")

    # Mixed disk and random band.
    for id, path, value, frags, why in [
        ("bodies0.lattice.interior.unknown", P("bodies", 0, "lattice", "interior"), "hexagonal", ["bodies[0].lattice"],
         "an unknown interior lattice"),
        ("bodies0.lattice.exterior_width.neg", P("bodies", 0, "lattice", "exterior_width"), -0.1,
         ["`bodies[0].lattice.exterior_width`"], "a negative exterior width is rejected by validation"),
        ("bodies0.lattice.exterior_width.string", P("bodies", 0, "lattice", "exterior_width"), "0.1",
         ["bodies[0].lattice"], "`exterior_width` as a string"),
        ("bodies0.lattice.n.two", P("bodies", 0, "lattice", "n"), 2, ["`bodies[0].lattice.n`"],
         "a mixed disk of 2 points is rejected (n >= 3)"),
        ("bodies0.lattice.theta.1e400", P("bodies", 0, "lattice", "theta"), raw("1e400"), ["bodies[0].lattice"],
         "a mixed-disk orientation out of f64 range"),
        ("bodies1.lattice.n.two", P("bodies", 1, "lattice", "n"), 2, ["`bodies[1].lattice.n`"],
         "a random band of 2 points is rejected (n >= 3)"),
        ("bodies1.lattice.n.1e12", P("bodies", 1, "lattice", "n"), 10 ** 12, ["bodies[1].lattice", "points"],
         "a random band of 1e12 points exceeds the point limit"),
    ]:
        scene_case("mixed." + id, put(M, path, value), 1, frags, why + ".")


def cli():
    sc = "{dir}/scenes/" + fname("model_a.base")
    run = ["run", "fig2_05", "--cache", "{tmp}"]
    for id, args, status, frags, why in [
        # clap parse errors (status 2).
        ("run.samples_negative", run + ["--samples", "-1"], 2, ["--samples"], "a negative --samples is a parse error naming the flag"),
        ("run.seed_negative", run + ["--seed", "-5"], 2, ["--seed"], "a negative --seed is a parse error naming the flag"),
        ("run.threads_negative", run + ["--threads", "-2"], 2, ["--threads"], "a negative --threads is a parse error naming the flag"),
        ("run.samples_abc", run + ["--samples", "abc"], 2, ["--samples"], "a non-number --samples is a parse error naming the flag"),
        ("run.seed_2pow64", run + ["--seed", "18446744073709551616"], 2, ["--seed"], "--seed = 2^64 overflows u64"),
        ("run.quick_and_full", run + ["--quick", "--full"], 2, ["--full"], "--quick and --full are exclusive"),
        ("run.no_ids", ["run", "--cache", "{tmp}"], 2, ["required"], "`run` needs at least one case id"),
        ("modes.nmax_negative", ["modes", "--nu", "0.3", "--nmax", "-1", "--lmax", "3"], 2, ["--nmax"], "a negative --nmax is a parse error naming the flag"),
        ("modes.lmax_negative", ["modes", "--nu", "0.3", "--nmax", "3", "--lmax", "-1"], 2, ["--lmax"], "a negative --lmax is a parse error naming the flag"),
        ("modes.nu_abc", ["modes", "--nu", "abc", "--nmax", "3", "--lmax", "3"], 2, ["--nu"], "a non-number --nu is a parse error naming the flag"),
        ("modes.nmax_missing", ["modes", "--nu", "0.3", "--lmax", "3"], 2, ["--nmax"], "--nmax is required"),
        ("preset.oblique.n_disk_negative", ["preset", "oblique", "--n-disk", "-5"], 2, ["--n-disk"], "a negative --n-disk is a parse error naming the flag"),
        ("preset.oblique.n_wall_negative", ["preset", "oblique", "--n-wall", "-5"], 2, ["--n-wall"], "a negative --n-wall is a parse error naming the flag"),
        ("preset.oblique.seed_negative", ["preset", "oblique", "--seed", "-1"], 2, ["--seed"], "a negative --seed is a parse error naming the flag"),
        ("preset.model_a.v_abc", ["preset", "model-a", "--v", "fast"], 2, ["--v"], "a non-number --v is a parse error naming the flag"),
        ("bench.steps_abc", ["bench", "--steps", "abc"], 2, ["--steps"], "a non-number --steps is a parse error naming the flag"),
        ("bench.repeats_negative", ["bench", "--repeats", "-1"], 2, ["--repeats"], "a negative --repeats is a parse error naming the flag"),
        ("verify_cache.sample_negative", ["verify-cache", "fig2_05", "--cache", "{tmp}", "--sample", "-1"], 2, ["--sample"], "a negative --sample is a parse error naming the flag"),
        ("list.unknown_flag", ["list", "--bogus"], 2, ["--bogus"], "an unknown flag is a parse error naming it"),
        ("unknown_subcommand", ["frobnicate"], 2, ["frobnicate"], "an unknown subcommand is a parse error naming it"),
        ("theory.no_name", ["theory"], 2, ["required"], "`theory` needs a curve name unless --list"),
        # Values that parse but are out of range (status 1).
        ("run.samples_zero", run + ["--samples", "0"], 1, ["--samples"], "--samples 0 is rejected before anything runs"),
        ("run.threads_zero", run + ["--threads", "0"], 1, ["--threads"], "--threads 0 is rejected before anything runs"),
        ("run.samples_u64_max", run + ["--samples", "18446744073709551615"], 1, ["--samples"], "an absurd --samples is rejected before anything runs"),
        ("run.threads_100000", run + ["--threads", "100000"], 1, ["--threads"], "an absurd --threads is rejected before anything runs"),
        ("run.unknown_id", ["run", "bogus", "--cache", "{tmp}"], 1, ["bogus"], "an unknown case id is rejected, naming it"),
        ("run.all_and_unknown_id", ["run", "all", "bogus", "--cache", "{tmp}"], 1, ["bogus"], "an unknown id next to `all` is still rejected before anything runs"),
        ("run.known_and_unknown_id", run + ["bogus"], 1, ["bogus"], "an unknown id after a known one is rejected before anything runs"),
        ("verify_cache.unknown_id", ["verify-cache", "bogus", "--cache", "{tmp}"], 1, ["bogus"], "verify-cache rejects an unknown case id"),
        ("verify_cache.threads_zero", ["verify-cache", "fig2_05", "--cache", "{tmp}", "--threads", "0"], 1, ["--threads"], "verify-cache rejects --threads 0"),
        ("report.threads_zero", ["report", "--cache", "{tmp}", "--out", "{tmp}/REPORT.md", "--threads", "0"], 1, ["--threads"], "report rejects --threads 0 before running anything"),
        ("preset.model_a.theta_nan", ["preset", "model-a", "--theta", "nan"], 1, ["`--theta`"], "a NaN orientation is rejected"),
        ("preset.model_a.theta_inf", ["preset", "model-a", "--theta", "inf"], 1, ["`--theta`"], "an infinite orientation is rejected"),
        ("preset.model_a.v_negative", ["preset", "model-a", "--v", "-0.1"], 1, ["`--v`"], "a negative impact speed is rejected"),
        ("preset.model_a.v_nan", ["preset", "model-a", "--v", "nan"], 1, ["`--v`"], "a NaN impact speed is rejected"),
        ("preset.model_a.a0_zero", ["preset", "model-a", "--a0", "0"], 1, ["`--a0`"], "a zero wall stiffness is rejected"),
        ("preset.model_a.radius_over_d0_small", ["preset", "model-a", "--radius-over-d0", "0.5"], 1, ["`--radius-over-d0`"], "R/d0 = 0.5 is too small for a disk"),
        ("preset.model_a.radius_over_d0_huge", ["preset", "model-a", "--radius-over-d0", "1e9"], 1, ["`--radius-over-d0`"], "R/d0 = 1e9 exceeds the point limit"),
        ("preset.model_a.integrator_unknown", ["preset", "model-a", "--integrator", "foo"], 1, ["`--integrator`"], "an unknown integrator is rejected"),
        ("preset.model_a.dt_zero", ["preset", "model-a", "--dt", "0"], 1, ["`--dt`"], "a zero time step is rejected"),
        ("preset.oblique.n_disk_zero", ["preset", "oblique", "--n-disk", "0"], 1, ["`--n-disk`"], "a disk of zero points is rejected"),
        ("preset.oblique.n_wall_zero", ["preset", "oblique", "--n-wall", "0"], 1, ["`--n-wall`"], "a wall of zero points is rejected"),
        ("preset.oblique.roughness_negative", ["preset", "oblique", "--roughness=-1"], 1, ["`--roughness`"], "a negative roughness is rejected, naming --roughness"),
        ("preset.oblique.gamma_90", ["preset", "oblique", "--gamma-deg", "90"], 1, ["`--gamma-deg`"], "grazing incidence (90 degrees) is rejected"),
        ("preset.oblique.gamma_negative", ["preset", "oblique", "--gamma-deg=-10"], 1, ["`--gamma-deg`"], "a negative incidence angle is outside [0, 90)"),
        ("preset.oblique.v_n_zero", ["preset", "oblique", "--v-n", "0"], 1, ["`--v-n`"], "a zero normal speed is rejected"),
        ("theory.unknown_name", ["theory", "bogus_curve", "--grid", "0:1:5"], 1, ["bogus_curve"], "an unknown theory is rejected, naming it"),
        ("theory.grid_huge", ["theory", "walton", "--grid", "0:1:100000000000"], 1, ["--grid"], "a grid of 1e11 points is rejected"),
        ("theory.grid_reversed", ["theory", "walton", "--grid", "1:0:5"], 1, ["--grid"], "a grid with from > to is rejected"),
        ("theory.grid_two_fields", ["theory", "walton", "--grid", "0:1"], 1, ["--grid"], "a grid of two fields is rejected"),
        ("theory.grid_not_numbers", ["theory", "walton", "--grid", "a:b:c"], 1, ["--grid"], "a grid of non-numbers is rejected"),
        ("theory.grid_zero_points", ["theory", "walton", "--grid", "0:1:0"], 1, ["--grid"], "a grid of zero points is rejected"),
        ("theory.grid_missing", ["theory", "walton"], 1, ["--grid"], "a theory curve needs --grid"),
        ("theory.unknown_param", ["theory", "walton", "--grid", "0:1:5", "--bogus", "1"], 1, ["--bogus"], "an unknown curve parameter is rejected, naming it"),
        ("theory.param_not_number", ["theory", "walton", "--grid", "0:1:5", "--mu0", "abc"], 1, ["--mu0"], "a non-number curve parameter is rejected, naming it"),
        ("theory.param_no_value", ["theory", "walton", "--grid", "0:1:5", "--mu0"], 1, ["--mu0"], "a curve parameter without a value is rejected"),
        ("modes.nu_1.5", ["modes", "--nu", "1.5", "--nmax", "3", "--lmax", "3"], 1, ["--nu"], "Poisson's ratio 1.5 is outside (-1, 1)"),
        ("modes.nu_minus_1", ["modes", "--nu", "-1", "--nmax", "3", "--lmax", "3"], 1, ["--nu"], "Poisson's ratio -1 is outside the open interval (-1, 1)"),
        ("modes.nu_nan", ["modes", "--nu", "nan", "--nmax", "3", "--lmax", "3"], 1, ["--nu"], "a NaN Poisson's ratio is rejected"),
        ("modes.lmax_huge", ["modes", "--nu", "0.3", "--nmax", "3", "--lmax", "100000"], 1, ["--lmax"], "an absurd --lmax is rejected"),
        ("lattice_modes.unknown", ["lattice-modes", "--lattice", "bogus_sphere"], 1, ["--lattice", "bogus_sphere"], "an unknown lattice is rejected, naming it"),
        ("lattice_modes.radius_small", ["lattice-modes", "--lattice", "fcc_sphere", "--radius", "0.5"], 1, ["--radius", "radius_over_a"], "an FCC sphere below one cube edge is rejected"),
        ("lattice_modes.radius_nan", ["lattice-modes", "--lattice", "triangular_disk", "--radius", "nan"], 1, ["--radius"], "a NaN radius is rejected"),
        ("lattice_modes.too_big", ["lattice-modes", "--lattice", "fcc_sphere", "--radius", "20"], 1, ["--lattice", "sparse limit"], "a sphere beyond the sparse eigensolver's size is rejected before allocating"),
        ("lattice_modes.count_zero", ["lattice-modes", "--lattice", "fcc_sphere", "--count", "0"], 1, ["--count"], "zero modes asked for is rejected"),
        ("lattice_modes.random_n_small", ["lattice-modes", "--lattice", "random_sphere", "--n", "10"], 1, ["--n", "at least 50"], "a random sphere of 10 points is rejected"),
        ("lattice_modes.random_radius", ["lattice-modes", "--lattice", "random_sphere", "--radius", "2"], 1, ["--radius"], "a random sphere is sized by --n: --radius is rejected, not ignored"),
        ("lattice_modes.n_for_fcc", ["lattice-modes", "--lattice", "fcc_sphere", "--n", "500"], 1, ["--n"], "--n on a lattice sized by --radius is rejected, not ignored"),
        ("lattice_modes.random_too_big", ["lattice-modes", "--lattice", "random_sphere", "--n", "100000"], 1, ["--lattice", "sparse limit"], "a random sphere beyond the sparse eigensolver's size is rejected before measuring"),
        ("lattice_modes.no_lattice", ["lattice-modes"], 2, ["--lattice"], "lattice-modes needs --lattice"),
        ("lattice_modes.sliver_bonds_fcc", ["lattice-modes", "--lattice", "fcc_sphere", "--sliver-bonds", "0.1"], 1, ["--sliver-bonds", "random_sphere"], "sliver bonds on a lattice without Delaunay cells are rejected, not ignored"),
        ("lattice_modes.sliver_bonds_range", ["lattice-modes", "--lattice", "random_sphere", "--sliver-bonds", "2"], 1, ["--sliver-bonds", "(0, 1]"], "a sliver threshold outside the cell quality's range is rejected"),
        ("lattice_modes.sliver_bonds_nan", ["lattice-modes", "--lattice", "random_sphere", "--sliver-bonds", "nan"], 1, ["--sliver-bonds"], "a NaN sliver threshold is rejected"),
        ("bench.steps_zero", ["bench", "--steps", "0"], 1, ["--steps"], "bench --steps 0 is rejected"),
        ("bench.repeats_zero", ["bench", "--repeats", "0"], 1, ["--repeats"], "bench --repeats 0 is rejected"),
        ("bench.ensemble_one", ["bench", "--ensemble", "1"], 1, ["--ensemble"], "an ensemble of one impact has no parallel efficiency (checked before timing anything)"),
        ("bench.c_kernel_missing", ["bench", "--c-kernel", "{tmp}/none", "--c-net", "{tmp}/none.net"], 1, ["--c-kernel"], "a C kernel that is not a file is rejected before timing anything"),
        ("bench.c_kernel_without_net", ["bench", "--c-kernel", "/bin/true"], 2, ["--c-net"], "the C kernel needs its network file"),
        # scene command: files, outputs, impactor.
        ("scene.missing_file", ["scene", "{dir}/scenes/does_not_exist.json"], 1, ["does_not_exist.json"], "a missing scene file is an error naming its path"),
        ("scene.directory", ["scene", "{dir}/scenes"], 1, ["bad_inputs/scenes"], "a directory given as the scene file is an error naming its path"),
        ("scene.json_bad_dir", ["scene", sc, "--json", "/proc/nonexistent/x.json"], 1, ["--json"], "an unwritable --json path is rejected (checked before the run)"),
        ("scene.json_is_dir", ["scene", sc, "--json", "{tmp}"], 1, ["--json"], "a --json path that is a directory is rejected"),
        ("scene.impactor_unknown", ["scene", sc, "--impactor", "bogus"], 1, ["`--impactor`"], "an impactor naming no body is rejected"),
        ("scene.impactor_fixed_wall", ["scene", "{dir}/scenes/" + fname("oblique.base"), "--impactor", "wall"], 1, [NEVER], "the oblique wall is at rest: as impactor it never reaches anything"),
        ("scene.stdin_dt_negative", ["scene", "-"], 1, ["`dt`"], "a scene read from stdin is validated like a file"),
        ("scene.stdin_empty", ["scene", "-"], 1, ["line"], "an empty standard input is a JSON syntax error"),
        ("scene.no_file", ["scene"], 2, ["required"], "`scene` needs a file argument"),
    ]:
        stdin = {"scene.stdin_dt_negative": "scenes/" + fname("model_a.dt.neg"),
                 "scene.stdin_empty": "scenes/" + fname("file.empty")}.get(id)
        add("cli." + id, args, status, frags, why + ".", stdin=stdin)
    # Successes.
    add("cli.scene.stdin_valid", ["scene", "-"], 0, [], "model A read from standard input runs.", E, stdin="scenes/" + fname("model_a.base"))
    add("cli.scene.json_output", ["scene", sc, "--json", "{tmp}/out.json"], 0, [], "a writable --json path works.", E)
    add("cli.list.empty_cache", ["list", "--cache", "{tmp}"], 0, [], "list with an empty cache directory is fine.", ["fig2_05"])
    add("cli.preset.model_a.small", ["preset", "model-a", "--radius-over-d0", "5"], 0, [],
        "the preset that made the model_a base still works.", ["triangular_disk"])
    # Output pipes.
    for id, args in [
        ("theory_list", ["theory", "--list"]),
        ("theory_list_json", ["theory", "--list", "--json"]),
        ("list", ["list", "--cache", "{tmp}"]),
        ("modes", ["modes", "--nu", "0.3", "--nmax", "30", "--lmax", "20"]),
        ("preset_oblique", ["preset", "oblique"]),
    ]:
        add("cli.stdout_closed." + id, args, 0, [], "a closed stdout ends `%s` quietly with status 0." % " ".join(args),
            stdout="closed")
    for id, args in [
        ("preset_oblique", ["preset", "oblique"]),
        ("theory_list", ["theory", "--list"]),
        ("modes", ["modes", "--nu", "0.3", "--nmax", "30", "--lmax", "20"]),
        ("scene", ["scene", sc]),
    ]:
        add("cli.stdout_full." + id, args, 1, ["No space left on device"],
            "writing `%s` to /dev/full is an error, not a panic." % " ".join(args), stdout="full")


def report_cli():
    """Command lines of the original report not covered above."""
    add("cli.report.modes_nu_extreme", ["modes", "--nu", "-0.9999", "--nmax", "0", "--lmax", "3"], 0, [],
        "at nu = -0.9999 the lowest n = 0 root, kR = sqrt(8 (1+nu)/(3+nu)) = 0.0199998 to O(x^3), is listed first.",
        stdout_has=["0    0      0.0199998"])
    add("cli.report.modes_nu_beyond_limit", ["modes", "--nu", "0.99999", "--nmax", "0", "--lmax", "3"], 1, ["`--nu`"],
        "beyond |nu| = 0.9999 the root scan is not verified: a clear error.")
    add("cli.report.list_truncated", ["list", "--cache", "{dir}/caches/truncated"], 0, [],
        "a truncated case.json is listed as unreadable, not as never run.", stdout_has=["unreadable"])
    add("cli.report.seed_negative", ["run", "fig2_05", "--seed", "-5", "--cache", "{tmp}"], 2, ["--seed"],
        "a negative --seed names the flag.")


def sphere_drops():
    """The 3D sphere-drop file of `restitution scene` (harness::jobs::SphereDropJob): the FCC
    sphere of R/a = 3 at 0.05 c0 in the ext3d_normal case's units, and its mutations."""
    a = 1.0 / 3.0
    m = a ** 3 / 4.0
    k = a / 1.9099099099099100  # Hill-averaged E of C11 = 2, C12 = C44 = 1 (k/a units) is 1.90991
    base = {"kind": "sphere_drop",
            "sphere": {"lattice": "fcc", "radius_over_a": 3.0},
            "drop": {"spring": {"ka": k, "kb": 0.0, "eta": 0.0}, "mass": m, "v": 0.05,
                     "a0": 5000.0, "v0": m * 5000.0 * a / 2.0, "method": "pefrl",
                     "dt": 0.0025 * (m / k) ** 0.5, "energy_bound": 1e-3, "t_max": 200.0}}
    scene_case("sphere_drop.base", base, 0, [], "the FCC sphere drop runs and prints e")
    for id, path, value, frags, why in [
        ("sphere_drop.v_neg", ("drop", "v"), -0.05, ["`v`"], "a negative impact speed is rejected, naming v"),
        ("sphere_drop.dt_zero", ("drop", "dt"), 0.0, ["`dt`"], "a zero step is rejected, naming dt"),
        ("sphere_drop.eta", ("drop", "spring", "eta"), 0.1, ["spring.eta"], "a dashpot is rejected: the drop is elastic"),
        ("sphere_drop.kb_neg", ("drop", "spring", "kb"), -1.0, ["spring.kb"], "a negative quartic constant is rejected"),
        ("sphere_drop.radius_small", ("sphere", "radius_over_a"), 0.5, ["radius_over_a"], "an FCC sphere below one cube edge is rejected"),
        ("sphere_drop.method_unknown", ("drop", "method"), "bogus_method", ["bogus_method"], "an unknown integrator is rejected, naming it"),
        ("sphere_drop.lattice_unknown", ("sphere", "lattice"), "bogus_lattice", ["bogus_lattice"], "an unknown sphere lattice is rejected, naming it"),
        ("sphere_drop.v_string", ("drop", "v"), "fast", ["drop.v"], "a speed given as a string is rejected, naming its path"),
    ]:
        scene_case(id, put(base, path, value), 1, frags, why)
    scene_case("sphere_drop.unknown_field", put(base, ("drop", "bogus_field"), 1.0), 1, ["bogus_field"],
               "an unknown field of the drop is rejected, naming it")
    scene_case("sphere_drop.missing_v", drop(base, ("drop", "v")), 1, ["`v`"], "a drop without a speed is rejected, naming v")
    scene_case("sphere_drop.too_slow", put(put(base, ("drop", "t_max"), 1.0), ("drop", "v"), 1e-6), 1, ["t_max"],
               "a sphere that cannot reach the wall before t_max stops with an error naming t_max")


def sphere_obliques():
    """The 3D oblique file of `restitution scene` (harness::jobs::SphereObliqueJob): a rough
    400-point random sphere on a small rough slab at tan γ = 1 in the ext3d_oblique case's units,
    and its mutations."""
    base = {"kind": "sphere_oblique",
            "oblique": {"n": 400, "seed": 2, "delta": 0.03, "slab_n": 1000, "slab_size": [2.5, 0.5, 2.0],
                        "slab_modulus_ratio": 10.0, "v_n": 0.1, "tan_gamma": 1.0, "a0": 300.0,
                        "x_start": -0.8, "method": "velocity_verlet", "dt": 0.002,
                        "energy_bound": 0.01, "t_max": 100.0}}
    scene_case("sphere_oblique.base", base, 0, [], "the oblique sphere impact runs and prints e and β")
    for id, path, value, frags, why in [
        ("sphere_oblique.v_n_neg", ("oblique", "v_n"), -0.1, ["`v_n`"], "a negative normal speed is rejected, naming v_n"),
        ("sphere_oblique.dt_zero", ("oblique", "dt"), 0.0, ["`dt`"], "a zero step is rejected, naming dt"),
        ("sphere_oblique.delta_neg", ("oblique", "delta"), -0.01, ["delta"], "a negative roughness is rejected, naming delta"),
        ("sphere_oblique.slab_n_small", ("oblique", "slab_n"), 50, ["slab_n"], "a slab of too few points is rejected, naming slab_n"),
        ("sphere_oblique.slab_size_neg", ("oblique", "slab_size"), [2.5, -0.5, 2.0], ["slab_size"], "a negative slab side is rejected, naming slab_size"),
        ("sphere_oblique.ratio_zero", ("oblique", "slab_modulus_ratio"), 0.0, ["slab_modulus_ratio"], "a zero slab modulus is rejected, naming it"),
        ("sphere_oblique.tan_neg", ("oblique", "tan_gamma"), -1.0, ["tan_gamma"], "a negative tan γ is rejected, naming it"),
        ("sphere_oblique.method_unknown", ("oblique", "method"), "bogus_method", ["bogus_method"], "an unknown integrator is rejected, naming it"),
    ]:
        scene_case(id, put(base, path, value), 1, frags, why)
    scene_case("sphere_oblique.unknown_field", put(base, ("oblique", "bogus_field"), 1.0), 1, ["bogus_field"],
               "an unknown field of the oblique job is rejected, naming it")
    scene_case("sphere_oblique.missing_v_n", drop(base, ("oblique", "v_n")), 1, ["`v_n`"], "a job without a normal speed is rejected, naming v_n")


def main():
    systematic()
    specials()
    sphere_drops()
    sphere_obliques()
    cli()
    report_cli()
    os.makedirs(SCENES, exist_ok=True)
    for f in os.listdir(SCENES):
        if f.endswith(".json"):
            os.remove(os.path.join(SCENES, f))
    for name, text in sorted(FILES.items()):
        with open(os.path.join(SCENES, name), "wb") as fh:
            if text is None:  # file.bad_utf8.json
                fh.write(b'{"bodies": [{"name": "d\xff\xfeisk"}]}\n')
            else:
                fh.write(text.encode("utf-8"))
    for c in CASES:
        if "stdin" in c:
            assert os.path.basename(c["stdin"]) in FILES, c["id"]
    cases = sorted(CASES, key=lambda c: c["id"])
    with open(os.path.join(HERE, "cases.json"), "w", encoding="utf-8") as fh:
        json.dump(cases, fh, indent=2, ensure_ascii=False)
        fh.write("\n")
    # A result cache whose case.json is truncated: `list` says unreadable, not never run.
    trunc = os.path.join(HERE, "caches", "truncated", "fig2_02", "quick")
    os.makedirs(trunc, exist_ok=True)
    with open(os.path.join(trunc, "case.json"), "w", encoding="utf-8") as fh:
        fh.write('{"id": "fig2_02", "fidelity": "quick", "entries": [')
    n_scene = sum(1 for c in cases if c["args"][:1] == ["scene"] and not c["id"].startswith("cli."))
    print("%d cases (%d scene files, %d command lines) in %s" % (len(cases), n_scene, len(cases) - n_scene, HERE))


if __name__ == "__main__":
    main()
