# SPDX-License-Identifier: Apache-2.0
"""polardot.shade(), shade_steps() and shader_dot(): the worked examples of
tb/golden/test_shader.cpp (every step computed by hand from docs/formats.md,
"The shader", not from the model), the tables, and the argument errors."""
import math

import numpy as np
import pytest

import polardot

# SPEC[i] = i >> 2 in bank 0 and 255 - (i >> 2) in bank 1, as in the C++ test.
RAMP = ([i >> 2 for i in range(1024)], [255 - (i >> 2) for i in range(1024)])
CONFIG = {"base_r": 120, "base_g": 100, "base_b": 50, "ka": 26, "kd": 102, "ks": 40,
          "bg_r": 1, "bg_g": 2, "bg_b": 3}
STEP_NAMES = ("alpha_p", "beta_p", "nl", "nh", "d", "h", "spec_index", "s", "lum", "r", "g", "b")


def steps_tuple(steps):
    return tuple(steps[n] for n in STEP_NAMES)


@pytest.mark.parametrize("unit,expected", [
    # N = L = H = (0, 0): UNIT 0 and 1 give 4094, UNIT 2 4092 (z = 4094 each,
    # (4094 * 4094 + 2048) >> 12); lum = 26 * 4096 + 102 * d; t_r = 120 lum +
    # 40 * 255 * 4096 -> 200, 180, 130.
    ("paper7", (0, 0, 4094, 4094, 4094, 4094, 1023, 255, 524084, 200, 180, 130)),
    ("ikedo", (0, 0, 4094, 4094, 4094, 4094, 1023, 255, 524084, 200, 180, 130)),
    ("cartesian", (0, 0, 4092, 4092, 4092, 4092, 1023, 255, 523880, 200, 180, 130)),
])
def test_worked_example_on_axis(unit, expected):
    steps = polardot.shade_steps((0, 0, 0, 0, 1), CONFIG, unit, spec=RAMP)
    assert steps_tuple(steps) == expected
    assert polardot.shade((0, 0, 0, 0, 1), CONFIG, unit, spec=RAMP).tolist() == [200, 180, 130]
    assert polardot.shader_dot(0, 0, 0, 0, unit) == expected[2]


@pytest.mark.parametrize("unit,expected", [
    # alpha_n = 4094, beta_n = 1 at texel (35 mod 32, 66 mod 32) = (3, 2), entry 67 =
    # (+5, -3): N = (3, 4094); L = (100, 3900), H = (400, 50).  The hand
    # arithmetic of each unit is in tb/golden/test_shader.cpp.
    ("paper7", (3, 4094, 3873, 3349, 3873, 3349, 837, 209, 501542, 180, 161, 113)),
    ("ikedo", (3, 4094, 3873, 3349, 3873, 3349, 837, 209, 501542, 180, 161, 113)),
    ("cartesian", (3, 4094, 3871, 3347, 3871, 3347, 836, 209, 501338, 180, 161, 113)),
])
def test_worked_example_off_axis(unit, expected):
    bump = np.zeros((1024, 2), dtype=np.int64)
    bump[67] = (5, -3)
    config = dict(CONFIG, alpha_l=100, beta_l=3900, alpha_h=400, beta_h=50)
    pixels = np.array([[4094, 1, 35, 66, 1], [4094, 1, 35, 66, 0]])
    steps = polardot.shade_steps(pixels, config, unit, bump=bump, spec=RAMP)
    assert steps_tuple({n: int(v[0]) for n, v in steps.items()}) == expected
    # fg = 0: the same steps, the background out.
    assert steps_tuple({n: int(v[1]) for n, v in steps.items()}) == expected[:9] + (1, 2, 3)
    rgb = polardot.shade(pixels, config, unit, bump=bump.reshape(32, 32, 2), spec=RAMP)
    assert rgb.dtype == np.uint8 and rgb.shape == (2, 3)
    assert rgb.tolist() == [list(expected[9:]), [1, 2, 3]]
    # A dict of columns gives the same.
    columns = {"alpha_n": [4094, 4094], "beta_n": 1, "u": 35, "v": 66, "fg": [1, 0]}
    assert polardot.shade(columns, config, unit, bump=bump, spec=RAMP).tolist() == rgb.tolist()


def test_ties_round_half_up():
    """The ties of tb/golden/test_shader.cpp: J[901] = 767 for cX = 4088 (766.5 up),
    negated after the rounding; NX = 2045 (2044.5 up); a component and a sum of UNIT 2."""
    assert polardot.shader_dot(0, 901, 40, 0, "ikedo") == 768
    assert polardot.shader_dot(0, 2949, 40, 0, "ikedo") == -766
    assert polardot.shader_dot(0, 683, 28, 0, "ikedo") == 2045
    assert polardot.shader_dot(40, 123, 0, 1024, "cartesian") == 767
    assert polardot.shader_dot(0, 471, 0, 0, "cartesian") == 3071


def test_shader_dot_paper7_is_dot_and_broadcasts():
    rng = np.random.default_rng(2)
    an, bn, al, bl = rng.integers(0, 256, size=(4, 500))
    assert np.array_equal(polardot.shader_dot(an, bn, al, bl, "paper7", 8, 8),
                          polardot.dot(an, bn, al, bl, 8, 8))
    got = polardot.shader_dot(np.arange(6).reshape(2, 3), 0, 0, 0, "ikedo")
    assert got.shape == (2, 3) and got.dtype == np.int64


def test_pixel_lh_takes_the_pixels_light():
    config = dict(CONFIG, alpha_l=700, beta_l=100)  # ignored with pixel_lh
    own = polardot.shade((10, 20, 0, 0, 1, 30, 40, 50, 60), config, "cartesian", spec=RAMP,
                         pixel_lh=True)
    same = polardot.shade((10, 20, 0, 0, 1), dict(CONFIG, alpha_l=30, beta_l=40, alpha_h=50,
                                                  beta_h=60), "cartesian", spec=RAMP)
    assert own.tolist() == same.tolist()


def test_saturation_and_no_highlight_behind():
    # ka = kd = 255, base 255, NL = 4094: 255 (255 + 255 * 4094 / 4096) / 128 = 1015.6 -> 255.
    full = {"base_r": 255, "base_g": 255, "base_b": 255, "ka": 255, "kd": 255, "ks": 0}
    assert polardot.shade((0, 0, 0, 0, 1), full, spec=RAMP).tolist() == [255, 255, 255]
    # L behind N (beta_l = 180 degrees): NL = -4094, no highlight although NH = 4094;
    # t_r = 120 * 26 * 4096 = 12 779 520 -> (t + 2^18) >> 19 = 24.
    behind = polardot.shade_steps((0, 0, 0, 0, 1), dict(CONFIG, beta_l=2048), spec=RAMP)
    assert (behind["nl"], behind["nh"], behind["d"], behind["s"]) == (-4094, 4094, 0, 0)
    assert (behind["r"], behind["g"], behind["b"]) == (24, 20, 10)


def test_tables():
    # floor(255 (i + 1/2) / 16 + 1/2) for n = 1.
    assert polardot.blinn_spec_bank(4, 1).tolist() == [8, 24, 40, 56, 72, 88, 104, 120, 135, 151,
                                                       167, 183, 199, 215, 231, 247]
    bank = polardot.blinn_spec_bank(10, 16.0)
    assert bank.dtype == np.uint8 and bank[1023] == math.floor(255 * (1023.5 / 1024) ** 16 + 0.5)
    # B = 3, strength 10: every slope is +-pi, round(10 pi) = 31 (the C++ test's values).
    t = polardot.dimple_bump_table(10.0, bump_log2=3)
    assert t.shape == (64, 2)
    assert t[0].tolist() == [31, 31] and t[1].tolist() == [31, -31] and t[8].tolist() == [-31, 31]
    # The default is the committed BUMP_FILE: its first word 0x1313 is (19, 19).
    assert polardot.dimple_bump_table()[0].tolist() == [19, 19]
    # spec=None is the default SPEC_FILE: n = 32 in bank 0, n = 8 in bank 1.
    a = polardot.shade((0, 0, 0, 0, 1), {"spec_bank": 1})
    b = polardot.shade((0, 0, 0, 0, 1), {"spec_bank": 1},
                       spec=(polardot.blinn_spec_bank(10, 32), polardot.blinn_spec_bank(10, 8)))
    assert a.tolist() == b.tolist()


@pytest.mark.parametrize("call,message", [
    (lambda: polardot.shade((0, 0, 0, 0, 1), angle_w=3),
     r"angle_w = 3 is outside the shader's range 4\.\.16 \(ANGLE_W"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), cos_w=17),
     r"cos_w = 17 is outside the shader's range 8\.\.16 \(COS_W"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), bump_log2=9),
     r"bump_log2 = 9 is outside the shader's range 1\.\.8 \(BUMP_LOG2"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), angle_w=8, cos_w=8, pert_w=9),
     r"pert_w = 9 is outside the shader's range 2\.\.8 \(PERT_W"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), cos_w=8, spec_a=9),
     r"spec_a = 9 is outside the shader's range 4\.\.8 \(SPEC_A"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), unit="cart"),
     r"unit must be one of paper7, ikedo, cartesian, got 'cart'"),
    (lambda: polardot.shade((0,) * 9, unit="ikedo", pixel_lh=True),
     r"pixel_lh = True is not available with unit 'ikedo'"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), angle_w=12.0), r"angle_w must be an integer"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), {"kx": 1}), r"unknown config field 'kx'"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), {"ka": 256}), r"config ka = 256 is outside 0\.\.255"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), {"alpha_l": 4096}),
     r"config alpha_l = 4096 is outside 0\.\.4095"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), {"spec_bank": 2}),
     r"config spec_bank = 2 is outside 0\.\.1"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), [("ka", 1)]), r"config must be a dict"),
    (lambda: polardot.shade([[0, 0, 0, 0, 1], [4096, 0, 0, 0, 1]]),
     r"pixel 1: alpha_n = 4096 is outside 0\.\.4095"),
    (lambda: polardot.shade((0, 0, 256, 0, 1)), r"pixel 0: u = 256 is outside 0\.\.255"),
    (lambda: polardot.shade((0, 0, 0, 0, 2)), r"pixel 0: fg = 2 is outside 0\.\.1"),
    (lambda: polardot.shade((0, 0, 0, 0)), r"pixels must be an array of shape \(N, 5\)"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), pixel_lh=True),
     r"pixels must be an array of shape \(N, 9\)"),
    (lambda: polardot.shade((0.0, 0, 0, 0, 1)), r"pixels must hold integer angle codes"),
    (lambda: polardot.shade({"alpha_n": 0}), r"pixels has no field 'beta_n'"),
    (lambda: polardot.shade({"alpha_n": 0, "beta_n": 0, "w": 1}), r"unknown pixel field 'w'"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), bump=np.zeros((10, 2), int)),
     r"bump must have shape \(1024, 2\) or \(32, 32, 2\)"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), bump=np.full((1024, 2), 128)),
     r"bump\[0\] d_alpha = 128 does not fit pert_w = 8 bits signed \(-128\.\.127\)"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), spec=([0] * 10, 1.0)),
     r"spec bank0 must be a Blinn exponent or 1024 words"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), spec=(1.0, [300] * 1024)),
     r"spec bank1\[0\] = 300 is not an 8-bit word"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), spec=(1.0, 2.0, 3.0)), r"spec must be None"),
    (lambda: polardot.shade((0, 0, 0, 0, 1), spec=-1.0), r"exponent must be finite and >= 0"),
    (lambda: polardot.shader_dot(0, 0, 4096, 0), r"alpha_x = 4096 is not an angle code"),
    (lambda: polardot.shader_dot(0, 0, 0, 0, "x"), r"unit must be one of"),
    (lambda: polardot.shader_dot(0, 0, 0, 0, angle_w=20), r"angle_w = 20 is outside the shader"),
    (lambda: polardot.shader_dot(np.zeros(2, int), np.zeros(3, int), 0, 0),
     r"alpha_p, beta_p, alpha_x and beta_x must have one shape"),
    (lambda: polardot.blinn_spec_bank(11, 1.0), r"spec_a = 11 is outside 4\.\.10"),
    (lambda: polardot.blinn_spec_bank(10, float("nan")), r"exponent must be finite"),
    (lambda: polardot.dimple_bump_table(float("inf")), r"strength must be a finite real"),
    (lambda: polardot.dimple_bump_table(pert_w=1), r"pert_w = 1 is outside the shader's range"),
])
def test_argument_errors(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_the_binding_checks_too():
    """The C++ layer refuses what the Python layer would have."""
    from polardot import _core
    bump = np.zeros((4, 2), dtype=np.int32)
    spec = np.zeros(16, dtype=np.uint8)
    with pytest.raises(ValueError, match=r"ANGLE_W \(A\) must be in \[4, 16\], got 3"):
        _core.Shader(3, 12, "paper7", 1, 2, 4, False, bump, spec, spec)
    with pytest.raises(ValueError, match=r"PIXEL_LH = 1 is not available with UNIT 1"):
        _core.Shader(12, 12, "ikedo", 1, 2, 4, True, bump, spec, spec)
    with pytest.raises(ValueError, match=r"the bump table must have 2\^\(2 BUMP_LOG2\) = 16"):
        _core.Shader(12, 12, "paper7", 2, 2, 4, False, bump, spec, spec)
    model = _core.Shader(12, 12, "paper7", 1, 2, 4, False, bump, spec, spec)
    with pytest.raises(ValueError, match=r"u\[0\] = 300 is outside 0\.\.255"):
        model.steps({}, np.array([[0, 0, 300, 0, 1]], dtype=np.int64))
    with pytest.raises(ValueError, match=r"unknown config field 'x'"):
        model.steps({"x": 1}, np.zeros((1, 5), dtype=np.int64))
    with pytest.raises(ValueError, match=r"ka = -1 is outside 0\.\.255"):
        model.steps({"ka": -1}, np.zeros((1, 5), dtype=np.int64))
    with pytest.raises(ValueError, match=r"pixels must be an \(N, 5\) int64 array"):
        model.steps({}, np.zeros((1, 9), dtype=np.int64))
