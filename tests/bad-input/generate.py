#!/usr/bin/env python3
"""Writes the bad-input catalogue: every NAME.json here and the YAML/PGM files in maps/.

The files are committed; this script documents how they were made (some hold bytes an editor mangles: a NUL, a
BOM, 100000 nested brackets, binary PGM rasters) and rewrites them all when run (`python3 generate.py`).
What each case must do is in expected.tsv (written by hand from the CLI's behaviour, not by this script).
Every scenario is the 6 m x 4 m test map of tests/cli/common.bash with one thing broken.
"""
import copy
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MAPS = os.path.join(HERE, "maps")

BASE = {
    "map": {"width": 6, "height": 4, "resolution": 0.1,
            "obstacles": [{"type": "rect", "x": 2.8, "y": 0, "w": 0.4, "h": 1.2}]},
    "start": {"x": 1, "y": 2, "theta": 0},
    "goal": {"x": 4.6, "y": 1.2, "theta": 0},
}
BASE_TEXT = json.dumps(BASE)


def raw(text):
    """A value written verbatim into the JSON text (1e999, 5e-324, … which json.dumps would not keep)."""
    return "@@RAW@@" + text + "@@"


def dump(doc):
    text = json.dumps(doc)
    while "\"@@RAW@@" in text:
        start = text.index("\"@@RAW@@")
        end = text.index("@@\"", start + 8)
        text = text[:start] + text[start + 8:end] + text[end + 3:]
    return text


def variant(change):
    doc = copy.deepcopy(BASE)
    change(doc)
    return dump(doc) + "\n"


def setter(path, value):
    """variant() with doc[p0][p1]… = value; a missing section ("robot", "planner") is created."""
    def change(doc):
        node = doc
        for key in path[:-1]:
            node = node.setdefault(key, {})
        node[path[-1]] = value
    return variant(change)


def image_map(yaml_name):
    """A scenario on a map_server image: map = {"image": "maps/NAME"}."""
    return variant(lambda d: d.__setitem__("map", {"image": "maps/" + yaml_name}))


CASES = {}
BINARY = {}


def case(name, text):
    assert name not in CASES, name
    CASES[name] = text


# --- JSON syntax -------------------------------------------------------------------------------------------------
case("truncated-json", BASE_TEXT[:len(BASE_TEXT) // 2])
case("trailing-garbage", BASE_TEXT + " garbage\n")
case("trailing-second-object", BASE_TEXT + " {}\n")
case("double-comma", BASE_TEXT.replace('"width": 6,', '"width": 6,,'))
case("single-quoted-strings", BASE_TEXT.replace('"', "'"))
case("json-comment", "// a comment\n" + BASE_TEXT)
case("nan-literal", BASE_TEXT.replace('"theta": 0}', '"theta": NaN}', 1))
case("infinity-literal", BASE_TEXT.replace('"width": 6', '"width": Infinity'))
case("hex-number", BASE_TEXT.replace('"width": 6', '"width": 0x6'))
case("leading-zero-number", BASE_TEXT.replace('"width": 6', '"width": 06'))
case("empty-file", "")
case("whitespace-only", " \n\t\r\n   \n")
case("not-object-array", "[" + BASE_TEXT + "]\n")
case("not-object-number", "42\n")
case("not-object-string", '"scenario"\n')
case("not-object-null", "null\n")
BINARY["utf8-bom"] = b"\xef\xbb\xbf" + BASE_TEXT.encode() + b"\n"
# The garbage after the NUL is control characters and valid UTF-8, so that a JS string can carry the same bytes
# (invalid-utf8-in-string.json is the one file that is not UTF-8).
BINARY["nul-byte"] = BASE_TEXT[:40].encode() + b"\x00\x01\x1b[0m\x7f" + "garbage \u00e9\u2603}}]]".encode() + b"\n"
BINARY["invalid-utf8-in-string"] = BASE_TEXT.replace('"map"', '"name": "bad\xff", "map"', 1) \
    .encode("latin-1") + b"\n"
case("control-char-in-string", BASE_TEXT.replace('"map"', '"name": "tab\there", "map"', 1))
case("lone-surrogate-escape", BASE_TEXT.replace('"map"', '"name": "\\ud800", "map"', 1))
DEPTH = 100000
case("deep-nesting-arrays", "[" * DEPTH + "]" * DEPTH + "\n")
case("deep-nesting-in-map", BASE_TEXT.replace('"obstacles": [', '"obstacles": [' + "[" * 20000 + "]" * 20000 + ", ", 1))
case("unknown-keys-only", '{"foo": 1, "bar": {"baz": []}}\n')
case("unknown-key-typo", setter(["planner", "theta_bin"], 36))
case("duplicate-keys", BASE_TEXT.replace('"height": 4,', '"height": 4, "height": 5,'))

# --- wrong types --------------------------------------------------------------------------------------------------
case("width-string", setter(["map", "width"], "6"))
case("obstacles-object", setter(["map", "obstacles"], {"type": "rect", "x": 1, "y": 1, "w": 1, "h": 1}))
case("start-number", setter(["start"], 5))
case("map-array", setter(["map"], [6, 4]))
case("theta-boolean", setter(["start", "theta"], True))
case("modes-string", setter(["planner", "modes"], "ackermann"))
case("theta-bins-fraction", setter(["planner", "theta_bins"], 72.5))
case("missing-map", variant(lambda d: d.pop("map")))
case("missing-goal-x", variant(lambda d: d["goal"].pop("x")))
case("obstacle-unknown-type", setter(["map", "obstacles"], [{"type": "triangle", "x": 1, "y": 1}]))
case("circle-missing-r", setter(["map", "obstacles"], [{"type": "circle", "x": 1, "y": 1}]))
case("origin-three-values", setter(["map", "origin"], [0, 0, 0]))
case("name-empty", setter(["name"], ""))

# --- non-finite and extreme numbers ---------------------------------------------------------------------------------
case("nan-string", setter(["start", "x"], "NaN"))
case("infinity-string", setter(["goal", "y"], "Infinity"))
case("minus-infinity-string", setter(["goal", "theta"], "-Infinity"))
case("width-1e308", setter(["map", "width"], raw("1e308")))
case("width-1e999", setter(["map", "width"], raw("1e999")))
case("resolution-1e-400", setter(["map", "resolution"], raw("1e-400")))
case("start-theta-1e308", setter(["start", "theta"], raw("1e308")))
case("width-minus-zero", setter(["map", "width"], raw("-0")))
case("width-1e-320", setter(["map", "width"], raw("1e-320")))
case("theta-bins-1e400", setter(["planner", "theta_bins"], raw("1e400")))
case("max-expansions-2-pow-64", setter(["planner", "max_expansions"], raw("18446744073709551616")))
case("trace-limit-minus-2-pow-63-minus-1", setter(["planner", "trace_limit"], raw("-9223372036854775809")))
case("origin-1e15", variant(lambda d: (d["map"].update(origin=[raw("1e15"), raw("1e15")]),
                                       d["start"].update(x=raw("1000000000000001"), y=raw("1000000000000002")),
                                       d["goal"].update(x=raw("1000000000000004.5"), y=raw("1000000000000001.25")))))
case("goal-theta-1e15", setter(["goal", "theta"], raw("1e15")))

# --- map ------------------------------------------------------------------------------------------------------------
case("width-negative", setter(["map", "width"], -6))
case("height-negative", setter(["map", "height"], -4))
case("resolution-zero", setter(["map", "resolution"], 0))
case("resolution-negative", setter(["map", "resolution"], -0.1))
case("map-too-large", variant(lambda d: d["map"].update(width=500, height=500, resolution=0.05)))
case("start-outside", setter(["start", "x"], 7))
case("goal-outside", setter(["goal", "y"], -0.5))
case("raster-runs-wrong-sum", setter(["map", "raster"], {"cols": 60, "rows": 40, "runs": [100]}))

# --- obstacles ------------------------------------------------------------------------------------------------------
def polygon(points):
    return setter(["map", "obstacles"], [{"type": "polygon", "points": points}])


case("polygon-0-points", polygon([]))
case("polygon-1-point", polygon([[1, 1]]))
case("polygon-2-points", polygon([[1, 1], [2, 2]]))
case("polygon-repeated-points", polygon([[3, 3], [3, 3], [3, 3], [3, 3]]))
case("polygon-collinear-points", polygon([[2, 3], [3, 3.25], [4, 3.5]]))
case("polygon-collinear-inexact", polygon([[2, 3], [3, 3.2], [4, 3.4]]))
case("polygon-bow-tie", polygon([[2, 2.8], [3, 3.6], [3, 2.8], [2, 3.6]]))
case("polygon-point-three-coords", polygon([[1, 1, 0], [2, 1, 0], [2, 2, 0]]))
case("circle-radius-negative", setter(["map", "obstacles"], [{"type": "circle", "x": 3, "y": 3, "r": -0.5}]))
case("circle-radius-zero", setter(["map", "obstacles"], [{"type": "circle", "x": 3, "y": 3, "r": 0}]))
case("rect-w-negative", setter(["map", "obstacles"], [{"type": "rect", "x": 2.8, "y": 0, "w": -0.4, "h": 1.2}]))

# --- start and goal -------------------------------------------------------------------------------------------------
case("start-equals-goal", variant(lambda d: d.__setitem__("goal", dict(d["start"]))))
case("start-theta-null", setter(["start", "theta"], None))
case("goal-tolerance-theta-200", setter(["goal", "tolerance"], {"theta_deg": 200}))
case("start-in-obstacle", variant(lambda d: d["start"].update(x=3, y=0.5)))
case("robot-larger-than-map", variant(lambda d: d.__setitem__("robot", {"length": 50, "width": 50})))
case("goal-tolerance-negative", setter(["goal", "tolerance"], {"xy": -1}))

# --- modes ----------------------------------------------------------------------------------------------------------
case("mode-unknown", setter(["planner", "modes"], ["ackermann", "hover"]))
case("mode-duplicated", setter(["planner", "modes"], ["ackermann", "lateral", "ackermann"]))
case("modes-empty", setter(["planner", "modes"], []))
case("goal-mode-not-enabled", variant(lambda d: (d["goal"].update(mode="spin"),
                                                 d.__setitem__("planner", {"modes": ["ackermann", "lateral"]}))))
case("start-mode-not-enabled", variant(lambda d: (d["start"].update(mode="lateral"),
                                                  d.__setitem__("planner", {"modes": ["ackermann"]}))))
case("start-mode-default-not-enabled", setter(["planner", "modes"], ["lateral", "parallel"]))

# --- robot ----------------------------------------------------------------------------------------------------------
case("wheelbase-zero", setter(["robot", "wheelbase"], 0))
case("wheelbase-1e-320", setter(["robot", "wheelbase"], raw("1e-320")))
case("wheelbase-1e20", setter(["robot", "wheelbase"], raw("1e20")))
case("track-1e20", setter(["robot", "track"], raw("1e20")))
case("track-1e12", setter(["robot", "track"], raw("1e12")))
case("max-steer-90", setter(["robot", "max_steer_deg"], 90))
case("max-steer-1e-12", setter(["robot", "max_steer_deg"], raw("1e-12")))
case("max-steer-89.99999999", setter(["robot", "max_steer_deg"], raw("89.99999999")))
case("a-max-1e-320", setter(["robot", "a_max"], raw("1e-320")))
case("robot-length-1e6", setter(["robot", "length"], raw("1e6")))
case("step-shorter-than-cell", variant(lambda d: d.update(robot={"v_ref": 0.01}, planner={"xy_resolution": 0.1})))
case("robot-length-1e7", setter(["robot", "length"], raw("1e7")))
case("robot-width-zero", setter(["robot", "width"], 0))
case("dt-negative", setter(["robot", "dt"], -0.2))

# --- planner --------------------------------------------------------------------------------------------------------
case("spin-step-5e-324", setter(["planner", "spin_step_deg"], raw("5e-324")))
case("time-limit-0", setter(["planner", "time_limit_ms"], 0))
case("max-expansions-0", setter(["planner", "max_expansions"], 0))
case("max-expansions-1e10", setter(["planner", "max_expansions"], raw("1e10")))
case("theta-bins-3", setter(["planner", "theta_bins"], 3))
case("xy-resolution-0.001", setter(["planner", "xy_resolution"], 0.001))
# Valid, but every search size at its limit on a 20 m map; the goal is walled in, so the answer is no_path.
case("max-everything-walled", dump({
    "map": {"width": 20, "height": 20, "resolution": 0.05, "obstacles": [
        {"type": "rect", "x": 13.4, "y": 11.0, "w": 2.2, "h": 0.2},
        {"type": "rect", "x": 13.4, "y": 12.8, "w": 2.2, "h": 0.2},
        {"type": "rect", "x": 13.4, "y": 11.0, "w": 0.2, "h": 2.0},
        {"type": "rect", "x": 15.4, "y": 11.0, "w": 0.2, "h": 2.0}]},
    "start": {"x": 1, "y": 2, "theta": 0}, "goal": {"x": 14.5, "y": 12, "theta": 0},
    "planner": {"xy_resolution": 0.005, "theta_bins": 3600, "steer_samples": 101, "parallel_directions": 360,
                "max_expansions": 10000000, "time_limit_ms": 10000,
                "modes": ["ackermann", "lateral", "parallel", "spin"], "spin_step_deg": 0.5,
                "connection_curves": 4, "analytic_expansion_distance": 1000}}) + "\n")
case("heuristic-unknown", setter(["planner", "heuristic"], "dijkstra"))
case("heuristic-weight-below-1", setter(["planner", "heuristic_weight"], 0.5))
case("steer-samples-0", setter(["planner", "steer_samples"], 0))
case("connection-curves-5", setter(["planner", "connection_curves"], 5))
case("trace-limit-negative", setter(["planner", "trace_limit"], -1))

# --- trajectory -----------------------------------------------------------------------------------------------------
case("trajectory-not-object", setter(["trajectory"], [1, 2]))
case("trajectory-v-max-100", setter(["trajectory", "v_max"], 100))
case("trajectory-v-max-nan-string", setter(["trajectory", "v_max"], "fast"))
case("trajectory-sample-period-0", setter(["trajectory", "sample_period"], 0))
case("trajectory-sample-period-1e999", setter(["trajectory", "sample_period"], raw("1e999")))
case("trajectory-smooth-string", setter(["trajectory", "smooth"], "yes"))
case("trajectory-knot-spacing-5e-324", setter(["trajectory", "knot_spacing"], raw("5e-324")))
case("trajectory-smoothing-length-negative", setter(["trajectory", "smoothing_length"], -1))

# --- map_server images ----------------------------------------------------------------------------------------------
case("image-yaml-missing", image_map("no-such-map.yaml"))
case("image-directory", variant(lambda d: d.__setitem__("map", {"image": "."})))
case("image-is-pgm", image_map("ok.pgm"))
case("image-with-width", variant(lambda d: d.__setitem__("map", {"image": "maps/ok.yaml", "width": 6})))
case("image-dev-zero", variant(lambda d: d.__setitem__("map", {"image": "/dev/zero"})))
case("image-dev-null", variant(lambda d: d.__setitem__("map", {"image": "/dev/null"})))
case("image-empty-string", variant(lambda d: d.__setitem__("map", {"image": ""})))
case("raster-cols-zero", setter(["map", "raster"], {"cols": 0, "rows": 40, "runs": [0]}))
case("image-not-string", variant(lambda d: d.__setitem__("map", {"image": 7})))

YAML_REST = "resolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
YAMLS = {
    # A good map (60 x 40 free pixels = 6 m x 4 m); the cases below break one thing each.
    "ok": "image: ok.pgm\n" + YAML_REST,
    "missing-pgm": "image: no-such-image.pgm\n" + YAML_REST,
    "dev-zero": "image: /dev/zero\n" + YAML_REST,
    "dev-urandom": "image: /dev/urandom\n" + YAML_REST,
    "negative-resolution": "image: ok.pgm\nresolution: -0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
    "nested-keys": "image: ok.pgm\n" + YAML_REST + "extra:\n  nested: 1\n",
    "flow-mapping": "image: ok.pgm\n" + YAML_REST.replace("origin: [0.0, 0.0, 0.0]", "origin: {x: 0, y: 0}"),
    "duplicate-key": "image: ok.pgm\n" + YAML_REST + "resolution: 0.2\n",
    "rotated": "image: ok.pgm\n" + YAML_REST.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0, 0.5]"),
    "thresholds-swapped": "image: ok.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                          "occupied_thresh: 0.2\nfree_thresh: 0.6\n",
    "missing-origin": "image: ok.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    "empty": "",
    "image-empty": "image: \"\"\n" + YAML_REST,
    "image-directory": "image: .\n" + YAML_REST,
    "image-is-yaml": "image: ok.yaml\n" + YAML_REST,
    "block-scalar": "image: |\n  ok.pgm\n" + YAML_REST,
}
YAML_BINARY = {
    "nul-byte": b"image: ok.pgm\x00\xff garbage\n" + YAML_REST.encode(),
    "bom": b"\xef\xbb\xbfimage: ok.pgm\n" + YAML_REST.encode(),
}

PGM_HEADER = b"P5\n60 40\n255\n"
PGMS = {
    "ok": PGM_HEADER + b"\xfe" * (60 * 40),
    "bad-magic": b"P7\n60 40\n255\n" + b"\xfe" * (60 * 40),
    "truncated-header": b"P5\n60 ",
    "width-0": b"P5\n0 40\n255\n",
    "maxval-0": b"P5\n60 40\n0\n" + b"\x00" * (60 * 40),
    "maxval-70000": b"P5\n60 40\n70000\n" + b"\xfe\xfe" * (60 * 40),
    "truncated-pixels": PGM_HEADER + b"\xfe" * (60 * 40 // 2),
    "ascii-above-maxval": b"P2\n60 40\n255\n" + (b" ".join([b"254"] * 60) + b"\n") * 39
                          + b" ".join([b"254"] * 59 + [b"300"]) + b"\n",
    "png-data": b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00<\x00\x00\x00(\x08\x00\x00\x00\x00" + bytes(range(256)),
    "huge-dimensions": b"P5\n100000 100000\n255\n" + b"\xfe" * 64,
    "width-2-pow-64": b"P5\n18446744073709551616 1\n255\n" + b"\xfe" * 64,
    # 65536 x 65536 bytes = 2^32: zero in 32-bit arithmetic (WebAssembly's size_t).
    "65536x65536": b"P5\n65536 65536\n255\n" + b"\xfe" * 64,
    "too-wide": b"P5\n4001 1\n255\n" + b"\xfe" * 4001,
    "negative-width": b"P5\n-60 40\n255\n" + b"\xfe" * (60 * 40),
    "ascii-not-a-number": b"P2\n2 2\n255\n254 254\n254 abc\n",
    "16bit-truncated": b"P5\n60 40\n65535\n" + b"\xff\xfe" * (60 * 40 - 1),
}
for pgm in PGMS:
    if pgm != "ok":
        YAMLS["pgm-" + pgm] = "image: " + pgm + ".pgm\n" + YAML_REST

for yaml_name in list(YAMLS) + list(YAML_BINARY):
    if yaml_name != "ok":
        case(yaml_name if yaml_name.startswith("pgm-") else "yaml-" + yaml_name, image_map(yaml_name + ".yaml"))


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def main():
    os.makedirs(MAPS, exist_ok=True)
    for name, text in CASES.items():
        write(os.path.join(HERE, name + ".json"), text.encode())
    for name, data in BINARY.items():
        write(os.path.join(HERE, name + ".json"), data)
    for name, text in YAMLS.items():
        write(os.path.join(MAPS, name + ".yaml"), text.encode())
    for name, data in YAML_BINARY.items():
        write(os.path.join(MAPS, name + ".yaml"), data)
    for name, data in PGMS.items():
        write(os.path.join(MAPS, name + ".pgm"), data)
    print(f"{len(CASES) + len(BINARY)} cases, {len(YAMLS) + len(YAML_BINARY)} YAML and {len(PGMS)} PGM files")


if __name__ == "__main__":
    main()
