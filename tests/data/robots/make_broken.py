#!/usr/bin/env python3
"""Writes the broken robot-file corpus (broken/*.yaml) from good/default.yaml.

Each case is the good file with one deliberate defect (a few are written from
scratch). The expected error fragment of every file is in broken/expected.tsv,
checked by tests/unit/config/test_robot_file.cpp. Run from this folder:
    python3 make_broken.py
"""
import pathlib

here = pathlib.Path(__file__).parent
body = (here / "good" / "default.yaml").read_text().split("\n", 1)[1]


def edit(old, new):
    assert body.count(old) == 1, old
    return body.replace(old, new)


cases = {
    "empty": ("", "the file is empty"),
    "not_yaml": ("robocop_robot: [1\n", "YAML syntax error"),
    "top_level_list": ("- robocop_robot: 1\n", "expected a YAML map starting with 'robocop_robot: 1'"),
    "missing_version": (edit("robocop_robot: 1\n", ""), "robocop_robot: missing key"),
    "wrong_version": (edit("robocop_robot: 1\n", "robocop_robot: 3\n"), "robocop_robot: unsupported format version 3"),
    "unknown_key": (edit("  hfov_deg: 60\n", "  hfov_degs: 60\n"), "camera.hfov_degs: unknown key"),
    "unknown_top_key": (edit("name: ", "wheels: 2\nname: "), "wheels: unknown key"),
    "duplicate_key": (edit("  tilt_deg: 15\n", "  tilt_deg: 15\n  tilt_deg: 20\n"), "camera.tilt_deg: duplicate key"),
    "quoted_number": (edit("wheel_radius_m: 0.035", 'wheel_radius_m: "0.035"'), "wheel_radius_m: expected a number, got the quoted string"),
    "nan": (edit("  range_m: 2.5", "  range_m: .nan"), "shooter.range_m: expected a finite number"),
    "float_for_integer": (edit("  width_px: 320", "  width_px: 320.5"), "camera.width_px: expected an integer"),
    "zero_width": (edit("  width_px: 320", "  width_px: 0"), "camera.width_px: got 0, expected an integer in [1, 1920]"),
    "hfov_180": (edit("  hfov_deg: 60", "  hfov_deg: 180"), "camera.hfov_deg: got 180, expected a number in (0, 180)"),
    "negative_wheel": (edit("wheel_radius_m: 0.035", "wheel_radius_m: -0.035"), "wheel_radius_m: got -0.035, expected a positive number up to 1"),
    "sensor_count": (edit("  count: 5", "  count: 4"), "line_sensors.count: got 4, expected exactly 5"),
    "white_below_dark": (edit("  white_reading: 900", "  white_reading: 100"), "line_sensors.white_reading: got 100, expected more than dark_reading"),
    "stereo_not_bool": (edit("  stereo: false", "  stereo: no"), "camera.stereo: expected true or false"),
    "course_target": (edit("  target_height_m: 0.25", "  target_height_m: 0"), "course.target_height_m: got 0, expected a positive number"),
    "lens_folds": (edit("  k1: 0\n", "  k1: -1\n"), "camera.k1: the radial distortion (k1, k2, k3) turns back at"),
    "principal_point_outside": (edit("  cx_px: 0\n", "  cx_px: 320\n"), "camera.cx_px: got 320, expected less than width_px (320)"),
    "exposure_between": (edit("  exposure: -1\n", "  exposure: -0.5\n"), "camera.exposure: got -0.5, expected -1 (leave as the camera has it) or a number >= 0"),
    "auto_exposure_not_bool": (edit("  auto_exposure: false", "  auto_exposure: off"), "camera.auto_exposure: expected true or false"),
    "camera_not_map": ("robocop_robot: 1\ncamera: 5\n", "camera: expected a map, got '5'"),
    "second_document": (body + "---\nrobocop_robot: 1\n", "a second YAML document, expected one robot per file"),
}

out = here / "broken"
out.mkdir(exist_ok=True)
for old in out.glob("*.yaml"):
    old.unlink()
lines = ["# file\texpected fragment of the error message (tests/unit/config/test_robot_file.cpp)"]
for name, (text, fragment) in sorted(cases.items()):
    (out / f"{name}.yaml").write_text(text)
    lines.append(f"{name}.yaml\t{fragment}")
(out / "expected.tsv").write_text("\n".join(lines) + "\n")
