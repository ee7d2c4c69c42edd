#!/usr/bin/env python3
"""Writes the broken-arena corpus (broken/*.yaml) from good/two_rooms_minimal.yaml.

Each case is the good file with one deliberate defect (a few are written from
scratch). The expected error fragment of every file is in broken/expected.tsv,
checked by tests/unit/sim/test_arena_yaml_corpus.cpp. Run from this folder:
    python3 make_broken.py
"""
import pathlib

here = pathlib.Path(__file__).parent
base = (here / "good" / "two_rooms_minimal.yaml").read_text()
body = base.split("\n", 1)[1]  # without the leading comment


def edit(old, new, count=1, text=None):
    t = body if text is None else text
    assert t.count(old) >= count, old
    return t.replace(old, new, count)


def room(i):
    """Start index of room i's block in the body."""
    at = -1
    for _ in range(i + 1):
        at = body.index("  - origin:", at + 1)
    return at


def in_room(i, old, new):
    start = room(i)
    end = body.find("  - origin:", start + 1)
    end = len(body) if end < 0 else end
    block = body[start:end]
    assert old in block, old
    return body[:start] + block.replace(old, new, 1) + body[end:]


cases = {
    "empty": "",
    "only_comment": "# nothing but a comment\n",
    "not_yaml": "robocop_arena: 1\nrooms: [ {origin: [0, 0]\n",
    "top_level_list": "- robocop_arena: 1\n- rooms: []\n",
    "missing_version": edit("robocop_arena: 1\n", ""),
    "wrong_version": edit("robocop_arena: 1\n", "robocop_arena: 2\n"),
    "missing_rooms": "robocop_arena: 1\nname: \"no rooms\"\n",
    "missing_line": in_room(1, "    line:\n      - [2, 0.847]\n      - [2.3, 0.847]\n      - [3.078, 0.281]\n"
                               "      - [3.7, 0.595]\n      - [4, 0.595]\n", ""),
    "unknown_key": in_room(0, "    size: [2, 1.5]\n", "    size: [2, 1.5]\n    colour: blue\n"),
    "unknown_top_key": edit("rooms:\n", "lightning:\n  ambient: 0.1\nrooms:\n"),
    "duplicate_key": in_room(0, "    size: [2, 1.5]\n", "    size: [2, 1.5]\n    size: [2, 1.5]\n"),
    "wrong_type_size": in_room(0, "    size: [2, 1.5]\n", "    size: 2\n"),
    "point_three_numbers": in_room(0, "origin: [0, 0]", "origin: [0, 0, 0]"),
    "empty_value": in_room(0, "    size: [2, 1.5]\n", "    size:\n"),
    "quoted_number": in_room(0, "offset_m: 0.789", "offset_m: \"0.789\""),
    "nan": edit("rooms:\n", "lighting:\n  ambient: .nan\nrooms:\n"),
    "huge_number": edit("rooms:\n", "camera:\n  hfov_deg: 1e999\nrooms:\n"),
    "float_for_integer": edit("rooms:\n", "camera:\n  width_px: 320.5\nrooms:\n"),
    "wrong_enum": in_room(0, "{wall: west,", "{wall: up,"),
    "second_document": body + "---\nrobocop_arena: 1\n",
    "negative_size": in_room(0, "size: [2, 1.5]", "size: [-2, 1.5]"),
    "ambient_out_of_range": edit("rooms:\n", "lighting:\n  ambient: 1.5\nrooms:\n"),
    "hfov_180": edit("rooms:\n", "camera:\n  hfov_deg: 180\nrooms:\n"),
    "negative_time_limit": edit("rooms:\n", "rules:\n  time_limit_s: -5\nrooms:\n"),
    "line_sensor_count": edit("rooms:\n", "robot:\n  line_sensors:\n    count: 4\nrooms:\n"),
    "too_many_rooms": "robocop_arena: 1\nrooms:\n" + body[room(0):room(1)] * 9,
    "no_rooms": "robocop_arena: 1\nrooms: []\n",
    "overlapping_rooms": in_room(1, "origin: [2, 0]", "origin: [1.5, 0]"),
    "doors_not_joined": in_room(1, "entrance: {wall: west, offset_m: 0.847", "entrance: {wall: west, offset_m: 0.6"),
    "door_too_narrow": in_room(0, "exit: {wall: east, offset_m: 0.847, width_m: 0.45}",
                               "exit: {wall: east, offset_m: 0.847, width_m: 0.25}"),
    "door_outside_wall": in_room(0, "entrance: {wall: west, offset_m: 0.789", "entrance: {wall: west, offset_m: 1.4"),
    "line_misses_exit_door": in_room(0, "      - [2, 0.847]\n", "      - [1.9, 0.847]\n"),
    "line_misses_entrance_door": in_room(0, "      - [0, 0.789]\n", "      - [0, 0.6]\n"),
    "line_outside_room": in_room(0, "[1.363, 1.28]", "[1.363, 1.6]"),
    "line_along_wall": in_room(0, "      - [0.3, 0.789]\n      - [1.363, 1.28]\n      - [1.7, 0.847]\n",
                               "      - [0.3, 0.789]\n      - [0.3, 1.49]\n      - [1.7, 1.49]\n      - [1.7, 0.847]\n"),
    "no_sharp_turn": in_room(0, "      - [0.3, 0.789]\n      - [1.363, 1.28]\n      - [1.7, 0.847]\n",
                             "      - [1, 0.9]\n"),
    "fillet_does_not_fit": edit("rooms:\n", "geometry:\n  line_corner_radius_m: 0.9\nrooms:\n"),
    "target_inside_wall": in_room(0, "at: [1.677, 0.357]", "at: [1.97, 0.357]"),
    "target_on_line": in_room(0, "at: [0.389, 0.501]", "at: [0.3, 0.789]"),
    "targets_overlap": in_room(1, "at: [3.154, 0.928]", "at: [3.12, 0.72]"),
    "zero_criminals": in_room(0, "{kind: criminal, at: [1.677, 0.357]}", "{kind: hostage, at: [1.677, 0.357]}"),
    "target_kind_unknown": in_room(0, "{kind: criminal,", "{kind: robber,"),
    "patch_over_door": in_room(0, "    targets:\n",
                               "    patches:\n      - {kind: red_patch, wall: west, offset_m: 0.8}\n    targets:\n"),
}

out = here / "broken"
out.mkdir(exist_ok=True)
for name, text in cases.items():
    (out / f"{name}.yaml").write_text(text)
print(f"wrote {len(cases)} files")
