# SPDX-License-Identifier: Apache-2.0
"""polardot: the bit-exact golden model of the polar-coordinate dot product.

The C++ golden model of the polardot project (golden/), bound with pybind11,
computes what the RTL blocks compute bit for bit; the arithmetic contract is
docs/formats.md of the project.  An angle code ``k`` of ``angle_w`` bits means
``2*pi*k / 2**angle_w`` radians; every result is a signed integer ``dot_code``
meaning ``dot_code / 2**cos_w``.

  dot(alpha_n, beta_n, alpha_l, beta_l)  eq. (7) on angle codes (NumPy arrays)
  table(angle_w, cos_w)                  PROM1's quarter-wave table
  Fig2CycleModel                         the registers of polardot_fig2, clock by clock
  StudyCycleModel                        ... of polardot_pipe and the cost study's blocks
  shade(pixels, config, ...)             the shader's pixels (Blinn per pixel), (N, 3) uint8
  shade_steps(pixels, config, ...)       ... with every intermediate of docs/formats.md
  shader_dot(alpha_p, beta_p, alpha_x, beta_x, unit=...)   one of its three dot products
  blinn_spec_bank, dimple_bump_table     the shader's specular and bump tables

Widths: ``angle_w`` in MIN_ANGLE_W..MAX_ANGLE_W, ``cos_w`` in
MIN_COS_W..MAX_COS_W (the range of golden/include/polardot/widths.hpp); the
project builds and tests 12/12 (the paper's), 8/8 and 10/14.  The shader
(docs/formats.md, "The shader") has its own, narrower ranges (angle_w 4..16,
cos_w 8..16).  Bad arguments raise ValueError.
"""
import functools
import operator

import numpy as np

from . import _core
from ._core import (FORMULAS, MAX_ANGLE_W, MAX_COS_W, MIN_ANGLE_W, MIN_COS_W, SHADER_UNITS,
                    __version__)

__all__ = ["dot", "table", "Fig2CycleModel", "StudyCycleModel", "shade", "shade_steps",
           "shader_dot", "blinn_spec_bank", "dimple_bump_table", "FORMULAS", "SHADER_UNITS",
           "MIN_ANGLE_W", "MAX_ANGLE_W", "MIN_COS_W", "MAX_COS_W", "__version__"]

_CODE_NAMES = ("alpha_n", "beta_n", "alpha_l", "beta_l")


# ---------------------------------------------------------------- argument checks

def _int_argument(name, value):
    """value as an int; ValueError for anything that is not an integer (bool too)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError("%s must be an integer, got %r" % (name, value))
    try:
        return operator.index(value)
    except TypeError:
        raise ValueError("%s must be an integer, got %r" % (name, value)) from None


def _check_widths(angle_w, cos_w):
    """(angle_w, cos_w) as ints within the golden model's range (docs/formats.md)."""
    angle_w = _int_argument("angle_w", angle_w)
    cos_w = _int_argument("cos_w", cos_w)
    if not MIN_ANGLE_W <= angle_w <= MAX_ANGLE_W:
        raise ValueError("angle_w = %d is outside the golden model's range %d..%d (ANGLE_W, "
                         "docs/formats.md)" % (angle_w, MIN_ANGLE_W, MAX_ANGLE_W))
    if not MIN_COS_W <= cos_w <= MAX_COS_W:
        raise ValueError("cos_w = %d is outside the golden model's range %d..%d (COS_W, "
                         "docs/formats.md)" % (cos_w, MIN_COS_W, MAX_COS_W))
    return angle_w, cos_w


def _check_formula(formula, product_keep):
    """The formula's name and product_keep (None or an int) checked."""
    if formula not in FORMULAS:
        raise ValueError("formula must be one of %s, got %r" % (", ".join(FORMULAS), formula))
    if product_keep is not None:
        product_keep = _int_argument("product_keep", product_keep)
    return formula, product_keep


def _integer_array(name, value):
    """value as an integer ndarray; ValueError for floats, bools and other kinds."""
    if isinstance(value, int) and not isinstance(value, bool):
        if not -2**63 <= value < 2**63:
            raise ValueError("%s = %d is not an angle code (far out of range)" % (name, value))
    array = np.asarray(value)
    if array.dtype.kind not in "iu":
        raise ValueError("%s must hold integer angle codes, got an array of dtype %s "
                         "(floats are refused, not truncated)" % (name, array.dtype))
    return array


def _code_error(where, value, angle_w):
    return ValueError("%s = %d is not an angle code of angle_w = %d bits (0..%d, "
                      "docs/formats.md)" % (where, value, angle_w, (1 << angle_w) - 1))


def _check_range(name, array, angle_w):
    """ValueError naming the first code of array outside 0 .. 2**angle_w - 1."""
    bad = (array < 0) | (array >= (1 << angle_w))
    if not bad.any():
        return
    flat = int(np.argmax(bad.reshape(-1)))
    value = int(array.reshape(-1)[flat])
    if array.ndim == 0:
        raise _code_error(name, value, angle_w)
    index = ", ".join(str(int(i)) for i in np.unravel_index(flat, array.shape))
    raise _code_error("%s[%s]" % (name, index), value, angle_w)


def _common_shape(arrays, names=_CODE_NAMES):
    """The shape every non-scalar argument has; ValueError naming them when they differ."""
    shapes = {a.shape for a in arrays if a.ndim > 0}
    if len(shapes) > 1:
        listed = ", ".join("%s %s" % (n, a.shape) for n, a in zip(names, arrays))
        raise ValueError("%s must have one shape (or be scalars), got %s"
                         % (", ".join(names[:-1]) + " and " + names[-1], listed))
    return shapes.pop() if shapes else ()


def _check_vector(vector, angle_w):
    """A cycle model's input vector: four angle codes, as a tuple of ints."""
    try:
        codes = tuple(vector)
    except TypeError:
        raise ValueError("vector must be four angle codes (alpha_n, beta_n, alpha_l, beta_l), "
                         "got %r" % (vector,)) from None
    if len(codes) != 4:
        raise ValueError("vector must be four angle codes (alpha_n, beta_n, alpha_l, beta_l), "
                         "got %d values" % len(codes))
    checked = []
    for name, code in zip(_CODE_NAMES, codes):
        code = _int_argument("vector " + name, code)
        if not 0 <= code < (1 << angle_w):
            raise _code_error("vector " + name, code, angle_w)
        checked.append(code)
    return tuple(checked)


@functools.lru_cache(maxsize=16)
def _evaluator(angle_w, cos_w, formula="paper", product_keep=None):
    """One C++ model per widths and formula (its PROM1 table built once)."""
    return _core.Evaluator(angle_w, cos_w, formula, product_keep)


# ---------------------------------------------------------------- results and table

def dot(alpha_n, beta_n, alpha_l, beta_l, angle_w=12, cos_w=12, *, formula="paper",
        product_keep=None):
    """The bit-exact result code of eq. (7) for angle codes (docs/formats.md).

    N = (alpha_n, beta_n) and L = (alpha_l, beta_l) are (elevation, azimuth)
    pairs of angle codes, each an integer 0 <= code < 2**angle_w meaning
    2*pi*code / 2**angle_w radians.  The result is ``dot_code`` of
    docs/formats.md (the column dot_code of polardot-sim's CSV): the signed
    integer that means N.L = dot_code / 2**cos_w, exactly what the RTL blocks
    polardot_fig2 and polardot_pipe give.  At 12/12 N = L = (0, 0) gives
    4094, not 4096: PROM1 saturates cos 0 to 4095 (docs/formats.md).

    Parameters
    ----------
    alpha_n, beta_n, alpha_l, beta_l : int or array_like of int
        Angle codes: Python ints, NumPy integer scalars or integer arrays.
        The arrays must all have one shape; scalars (and 0-d arrays) are
        broadcast to it.  Float or bool arrays are refused, not truncated.
    angle_w, cos_w : int
        ANGLE_W and COS_W (default 12/12, the paper's).
    formula : str, keyword only
        ``"paper"`` (eq. (7), the golden model, default) or another formula
        of the cost study as its block computes it: ``"pts"`` (5),
        ``"ikedo"`` (3, corrected), ``"kim"`` (2), ``"cart"`` (1, from the
        quantized Cartesian components of the angles).  See FORMULAS.
    product_keep : int or None, keyword only
        For ``"kim"`` and ``"ikedo"`` only: the product cos aN cos aL
        rounded to cos_w + product_keep fraction bits (2 - cos_w .. cos_w)
        before its second multiplication; None keeps it exact.

    Returns
    -------
    numpy.ndarray of int64 with the arguments' shape, or a Python int when
    every argument is a scalar (Python int, NumPy scalar or 0-d array).

    Raises
    ------
    ValueError
        widths out of range, a code outside 0 .. 2**angle_w - 1 (the message
        names the argument, the first bad index and its value), shapes that
        differ, non-integer arrays, an unknown formula or product_keep.
    """
    angle_w, cos_w = _check_widths(angle_w, cos_w)
    formula, product_keep = _check_formula(formula, product_keep)
    arrays = [_integer_array(n, v) for n, v in zip(_CODE_NAMES, (alpha_n, beta_n, alpha_l,
                                                                 beta_l))]
    shape = _common_shape(arrays)
    for name, array in zip(_CODE_NAMES, arrays):
        _check_range(name, array, angle_w)
    flat = [np.ascontiguousarray(np.broadcast_to(a, shape), dtype=np.int64).reshape(-1)
            for a in arrays]
    result = _evaluator(angle_w, cos_w, formula, product_keep).dot(*flat)
    if shape == ():
        return int(result[0])
    return result.reshape(shape)


def table(angle_w=12, cos_w=12):
    """PROM1's quarter-wave cosine table (docs/formats.md, "PROM1").

    Word r, 0 <= r < 2**(angle_w - 2), is
    ``min(round(2**cos_w * cos(2*pi*r / 2**angle_w)), 2**cos_w - 1)``, from
    the golden model's table_word(): the words of the $readmemh file
    rtl/prom/polardot_cos_a<angle_w>_c<cos_w>.hex, in order.

    Returns a new uint32 numpy.ndarray of 2**(angle_w - 2) words.
    Raises ValueError for widths out of the golden model's range.
    """
    angle_w, cos_w = _check_widths(angle_w, cos_w)
    return _evaluator(angle_w, cos_w).table()


# ---------------------------------------------------------------- cycle models

class _CycleModel:
    """What both cycle models share: step(), in_ready(), the output and registers."""

    _REGISTERS = ()

    def __init__(self, core, angle_w):
        self._core = core
        self._angle_w = angle_w

    def step(self, in_valid=False, vector=(0, 0, 0, 0), out_ready=False, rst_n=True):
        """Apply one rising clock edge with these input pins during the clock.

        in_valid, out_ready : bool -- the handshake inputs (in_valid_i, out_ready_i)
        vector : four angle codes (alpha_n, beta_n, alpha_l, beta_l), the data pins
        rst_n : bool -- low: the reset instead of an edge (a vector offered is not taken)

        The defaults are the C++ BlockInputs': idle, not ready, out of reset.
        A vector is taken on this edge when in_valid and in_ready() are both
        high during the clock; a result is handed on when out_valid and
        out_ready are.  Raises ValueError for codes out of range.
        """
        vector = _check_vector(vector, self._angle_w)
        self._core.step(bool(in_valid), vector, bool(out_ready), bool(rst_n))

    def in_ready(self, out_ready=False, rst_n=True):
        """in_ready_o during the current clock (low while rst_n is low).

        out_ready does not reach it in either block; it is an argument to
        keep the C++ interface.
        """
        return self._core.in_ready(bool(out_ready), bool(rst_n))

    @property
    def out_valid(self):
        """out_valid_o, the output port's valid, during the current clock (bool)."""
        return self._core.out_valid()

    @property
    def dot(self):
        """dot_o, the output port, during the current clock: a result code
        (docs/formats.md) while out_valid is high."""
        return self._core.dot()

    def registers(self):
        """Every register of the model as a dict, by the C++ names (also attributes)."""
        return self._core.registers()

    @classmethod
    def _add_register_properties(cls):
        for name, doc in cls._REGISTERS:
            if not hasattr(cls, name):
                setattr(cls, name, property(lambda self, n=name: self._core.registers()[n],
                                            doc=doc))


class Fig2CycleModel(_CycleModel):
    """Cycle model of polardot_fig2, the paper's Fig. 2 (Fig2CycleModel in C++).

    The registers of rtl/polardot_fig2.v and their next-state logic, one
    step() per rising clock edge: given the same inputs it predicts RG1..RG7,
    the handshake and the output on every clock.  A vector taken in clock 0
    is on the output (out_valid) in clock ``latency`` = 6; one result every
    ``clocks_per_result`` = 3 clocks without stalls.

    Registers (registers() and attributes of the same names): rg1..rg4
    (alpha_n, beta_n, alpha_l, beta_l), busy, phase (MX1's select: 0 SUM1,
    1 SUM2, 2 SUM3), rd_valid, rd_sel, rg5..rg7 (G2, G1, C), rg567_valid,
    out_valid, dot.

    Raises ValueError for widths out of range.
    """

    latency = _core.Fig2.latency
    clocks_per_result = _core.Fig2.clocks_per_result
    _REGISTERS = (
        ("rg1", "RG1: alpha_n of the vector being read"),
        ("rg2", "RG2: beta_n"),
        ("rg3", "RG3: alpha_l"),
        ("rg4", "RG4: beta_l"),
        ("busy", "RG1..RG4 still being read through MX1"),
        ("phase", "MX1's select: 0 SUM1, 1 SUM2, 2 SUM3"),
        ("rd_valid", "PROM1's output holds a read"),
        ("rd_sel", "... of this sum (0 SUM1, 1 SUM2, 2 SUM3)"),
        ("rg5", "RG5: G2 = cos(SUM1), x 2^-cos_w"),
        ("rg6", "RG6: G1 = cos(SUM2), x 2^-cos_w"),
        ("rg7", "RG7: C = cos(SUM3), x 2^-cos_w"),
        ("rg567_valid", "RG5..RG7 hold a complete set"),
    )

    def __init__(self, angle_w=12, cos_w=12):
        """The block at ANGLE_W = angle_w, COS_W = cos_w, its registers as after reset."""
        angle_w, cos_w = _check_widths(angle_w, cos_w)
        super().__init__(_core.Fig2(angle_w, cos_w), angle_w)


class StudyCycleModel(_CycleModel):
    """Cycle model of the blocks on the shared shell (StudyCycleModel in C++).

    rtl/polardot_shell.v with its two skid buffers and ``stages`` arithmetic
    stages: polardot_pipe (the default: formula (7), one PROM1 copy per
    lookup, no stage, one result a clock), the cost study's polardot_polar
    at each polar formula and polardot_paper_fast.  One step() per rising
    clock edge.

    Parameters
    ----------
    formula : str -- a polar formula of FORMULAS: "paper", "pts", "ikedo", "kim"
    one_prom : bool -- one PROM read in turn (ONE_PROM = 1) instead of a copy per lookup
    stages : int -- arithmetic register stages, 0..3 (STAGES)
    angle_w, cos_w : int -- the widths; angle_w <= 16 here (held packs four codes in 64 bits)
    product_keep : int or None -- as for dot(), "kim" and "ikedo" only

    Registers (registers() and attributes of the same names): in_spare_valid,
    in_spare, held ({aN, bN, aL, bL}, angle_w bits each, aN on top), valid1..3,
    busy, phase, rd_valid, rd_idx, set_valid, cos (a tuple of 5, in the
    order of the lookups; the pipe's RG5..RG7 first), stage_valid, out_valid
    and dot (dot_q), out_spare_valid, out_spare.  The attributes out_valid
    and dot are the port's, out_valid_o and dot_o: the output skid buffer's
    spare while it is full, else dot_q (rtl/polardot_skid.v).

    Raises ValueError for bad widths, formula, stages or product_keep.
    """

    _REGISTERS = (
        ("in_spare_valid", "the input skid buffer holds a word"),
        ("in_spare", "... this one, packed as held"),
        ("held", "held_q (RG1..RG4): {aN, bN, aL, bL}, angle_w bits each, aN on top"),
        ("valid1", "ONE_PROM = 0: held_q valid"),
        ("valid2", "ONE_PROM = 0: the PROM reads valid"),
        ("valid3", "ONE_PROM = 0: cos_q valid"),
        ("busy", "ONE_PROM = 1: the read sequencer is busy"),
        ("phase", "ONE_PROM = 1: the lookup being issued"),
        ("rd_valid", "ONE_PROM = 1: PROM1's output holds a read"),
        ("rd_idx", "ONE_PROM = 1: ... of this lookup"),
        ("set_valid", "ONE_PROM = 1: cos_q holds a complete set"),
        ("cos", "cos_q: the cosines read, in the order of the lookups (a tuple of 5)"),
        ("stage_valid", "bit j-1: arithmetic stage j holds a result"),
        ("out_spare_valid", "the output skid buffer holds a result"),
        ("out_spare", "... this one, shown on dot_o first"),
    )

    def __init__(self, formula="paper", one_prom=False, stages=0, angle_w=12, cos_w=12,
                 product_keep=None):
        """The block of this formula, PROM arrangement, stages and widths, as after reset."""
        angle_w, cos_w = _check_widths(angle_w, cos_w)
        formula, product_keep = _check_formula(formula, product_keep)
        if formula == "cart":
            raise ValueError("StudyCycleModel models the polar blocks; formula 'cart' has no "
                             "PROM lookups (use one of %s)" % ", ".join(
                                 f for f in FORMULAS if f != "cart"))
        stages = _int_argument("stages", stages)
        if not 0 <= stages <= 3:
            raise ValueError("stages = %d is outside 0..3 (STAGES)" % stages)
        if 4 * angle_w > 64:
            raise ValueError("angle_w = %d: the study cycle model holds four codes in 64 bits, "
                             "angle_w <= 16" % angle_w)
        super().__init__(_core.Study(angle_w, cos_w, formula, bool(one_prom), stages,
                                     product_keep), angle_w)

    @property
    def latency(self):
        """Clocks from a vector taken (clock 0) to its result on dot_o."""
        return self._core.latency()

    @property
    def clocks_per_result(self):
        """Clocks per result without stalls: 1, or the lookups with one_prom."""
        return self._core.clocks_per_result()


Fig2CycleModel._add_register_properties()
StudyCycleModel._add_register_properties()


# ---------------------------------------------------------------- the shader

_SHADER_DOT_NAMES = ("alpha_p", "beta_p", "alpha_x", "beta_x")
_PIXEL_NAMES = ("alpha_n", "beta_n", "u", "v", "fg", "alpha_l", "beta_l", "alpha_h", "beta_h")
_CONFIG_NAMES = ("alpha_l", "beta_l", "alpha_h", "beta_h", "base_r", "base_g", "base_b", "ka",
                 "kd", "ks", "bg_r", "bg_g", "bg_b", "spec_bank")
_STEP_NAMES = ("alpha_p", "beta_p", "nl", "nh", "d", "h", "spec_index", "s", "lum", "r", "g",
               "b")
# The tables polardot-shader-tables writes by default (rtl/prom/polardot_shader_spec_s10.hex).
_DEFAULT_EXPONENTS = (32.0, 8.0)


def _check_shader_params(angle_w, cos_w, unit, bump_log2, pert_w, spec_a, pixel_lh):
    """The shader's parameters checked as docs/formats.md ("The shader") gives their ranges."""
    values = {}
    for name, value in (("angle_w", angle_w), ("cos_w", cos_w), ("bump_log2", bump_log2),
                        ("pert_w", pert_w), ("spec_a", spec_a)):
        values[name] = _int_argument(name, value)
    angle_w, cos_w = values["angle_w"], values["cos_w"]
    ranges = (("angle_w", "ANGLE_W", 4, 16), ("cos_w", "COS_W", 8, 16),
              ("bump_log2", "BUMP_LOG2", 1, 8), ("pert_w", "PERT_W", 2, angle_w),
              ("spec_a", "SPEC_A", 4, min(10, cos_w)))
    for name, rtl, lo, hi in ranges:
        if not lo <= values[name] <= hi:
            raise ValueError("%s = %d is outside the shader's range %d..%d (%s, docs/formats.md)"
                             % (name, values[name], lo, hi, rtl))
    if unit not in SHADER_UNITS:
        raise ValueError("unit must be one of %s, got %r" % (", ".join(SHADER_UNITS), unit))
    if not isinstance(pixel_lh, (bool, np.bool_)):
        raise ValueError("pixel_lh must be True or False, got %r" % (pixel_lh,))
    if pixel_lh and unit == "ikedo":
        raise ValueError("pixel_lh = True is not available with unit 'ikedo' (PIXEL_LH = 1 with "
                         "UNIT 1: its RAMs hold a factor of L and H, loaded at the latch)")
    return angle_w, cos_w, unit, values["bump_log2"], values["pert_w"], values["spec_a"], \
        bool(pixel_lh)


def _check_config(config, angle_w):
    """The register set as a dict of checked ints (ShaderConfig's fields)."""
    if config is None:
        return {}
    if not isinstance(config, dict):
        raise ValueError("config must be a dict of register fields (%s), got %r"
                         % (", ".join(_CONFIG_NAMES), config))
    checked = {}
    for name, value in config.items():
        if name not in _CONFIG_NAMES:
            raise ValueError("unknown config field %r (the fields: %s)"
                             % (name, ", ".join(_CONFIG_NAMES)))
        value = _int_argument("config %s" % name, value)
        hi = (1 << angle_w) - 1 if name in _CONFIG_NAMES[:4] else 1 if name == "spec_bank" else 255
        if not 0 <= value <= hi:
            raise ValueError("config %s = %d is outside 0..%d" % (name, value, hi))
        checked[name] = value
    return checked


def _check_pixels(pixels, angle_w, pixel_lh):
    """pixels as an (N, 5) or (N, 9) int64 array, and whether it was one pixel (1-D)."""
    columns = 9 if pixel_lh else 5
    if isinstance(pixels, dict):
        unknown = [k for k in pixels if k not in _PIXEL_NAMES[:columns]]
        if unknown:
            raise ValueError("unknown pixel field %r (the fields: %s)"
                             % (unknown[0], ", ".join(_PIXEL_NAMES[:columns])))
        needed = ("alpha_n", "beta_n") + (_PIXEL_NAMES[5:] if pixel_lh else ())
        for name in needed:
            if name not in pixels:
                raise ValueError("pixels has no field %r" % name)
        defaults = {"u": 0, "v": 0, "fg": 1}
        arrays = [_integer_array(n, pixels.get(n, defaults.get(n, 0)))
                  for n in _PIXEL_NAMES[:columns]]
        shape = _common_shape(arrays, _PIXEL_NAMES[:columns])
        if len(shape) > 1:
            raise ValueError("pixel fields must be scalars or 1-D arrays, got shape %s"
                             % (shape,))
        single = shape == ()
        array = np.stack([np.broadcast_to(a, shape) for a in arrays], axis=-1)
    else:
        array = _integer_array("pixels", pixels)
        single = array.ndim == 1
        if array.ndim not in (1, 2) or array.shape[-1] != columns:
            raise ValueError("pixels must be an array of shape (N, %d) (%s), got shape %s"
                             % (columns, ", ".join(_PIXEL_NAMES[:columns]), array.shape))
    array = np.ascontiguousarray(array.reshape(-1, columns), dtype=np.int64)
    code_max = (1 << angle_w) - 1
    limits = (code_max, code_max, 255, 255, 1) + (code_max,) * 4
    for k in range(columns):
        column = array[:, k]
        bad = (column < 0) | (column > limits[k])
        if bad.any():
            i = int(np.argmax(bad))
            raise ValueError("pixel %d: %s = %d is outside 0..%d" % (i, _PIXEL_NAMES[k],
                                                                      int(column[i]), limits[k]))
    return array, single


def _check_bump(bump, bump_log2, pert_w):
    """bump as a (2^(2B), 2) int32 array of (d_alpha, d_beta), P-bit signed."""
    texels = 1 << (2 * bump_log2)
    if bump is None:
        return np.zeros((texels, 2), dtype=np.int32)
    array = _integer_array("bump", bump)
    side = 1 << bump_log2
    if array.shape == (side, side, 2):
        array = array.reshape(texels, 2)
    if array.shape != (texels, 2):
        raise ValueError("bump must have shape (%d, 2) or (%d, %d, 2) of (d_alpha, d_beta) for "
                         "bump_log2 = %d, got %s" % (texels, side, side, bump_log2, array.shape))
    lo, hi = -(1 << (pert_w - 1)), (1 << (pert_w - 1)) - 1
    bad = (array < lo) | (array > hi)
    if bad.any():
        i, k = (int(x) for x in np.unravel_index(int(np.argmax(bad)), array.shape))
        raise ValueError("bump[%d] %s = %d does not fit pert_w = %d bits signed (%d..%d)"
                         % (i, ("d_alpha", "d_beta")[k], int(array[i, k]), pert_w, lo, hi))
    return np.ascontiguousarray(array, dtype=np.int32)


def _check_bank(name, bank, spec_a):
    """One specular bank: a Blinn exponent (a real number) or 2^spec_a words 0..255."""
    if isinstance(bank, (int, float, np.integer, np.floating)) and not isinstance(
            bank, (bool, np.bool_)):
        return blinn_spec_bank(spec_a, float(bank))
    array = _integer_array(name, bank)
    if array.shape != (1 << spec_a,):
        raise ValueError("%s must be a Blinn exponent or %d words (2^spec_a), got shape %s"
                         % (name, 1 << spec_a, array.shape))
    if ((array < 0) | (array > 255)).any():
        i = int(np.argmax((array < 0) | (array > 255)))
        raise ValueError("%s[%d] = %d is not an 8-bit word" % (name, i, int(array[i])))
    return np.ascontiguousarray(array, dtype=np.uint8)


def _check_spec(spec, spec_a):
    if spec is None:
        spec = _DEFAULT_EXPONENTS
    elif isinstance(spec, (int, float, np.integer, np.floating)) and not isinstance(
            spec, (bool, np.bool_)):
        spec = (spec, spec)
    if not isinstance(spec, (tuple, list)) or len(spec) != 2:
        raise ValueError("spec must be None, a Blinn exponent or a pair (bank0, bank1), each an "
                         "exponent or 2^spec_a words")
    return _check_bank("spec bank0", spec[0], spec_a), _check_bank("spec bank1", spec[1], spec_a)


def _shader(angle_w, cos_w, unit, bump_log2, pert_w, spec_a, pixel_lh, bump, spec):
    """A C++ ShaderModel for these checked arguments."""
    params = _check_shader_params(angle_w, cos_w, unit, bump_log2, pert_w, spec_a, pixel_lh)
    bump = _check_bump(bump, params[3], params[4])
    spec0, spec1 = _check_spec(spec, params[5])
    return _core.Shader(*params, bump, spec0, spec1), params


def shade_steps(pixels, config=None, unit="paper7", angle_w=12, cos_w=12, *, bump=None,
                spec=None, bump_log2=5, pert_w=8, spec_a=10, pixel_lh=False):
    """Every intermediate of the shader's pixels (docs/formats.md, "The arithmetic").

    Takes the arguments of shade() and returns a dict of int64 arrays of N
    values each (scalars, for a single pixel), named as C++'s ShaderSteps:
    ``alpha_p``, ``beta_p`` (the perturbed angles), ``nl``, ``nh`` (the dot
    products, x 2^-cos_w), ``d``, ``h`` (their clamps), ``spec_index``,
    ``s`` (the specular word, 0 where nl <= 0), ``lum`` (x 2^-(cos_w+7)) and
    ``r``, ``g``, ``b`` (the levels out).
    """
    model, params = _shader(angle_w, cos_w, unit, bump_log2, pert_w, spec_a, pixel_lh, bump,
                            spec)
    array, single = _check_pixels(pixels, params[0], params[6])
    result = model.steps(_check_config(config, params[0]), array)
    if single:
        return {name: int(result[name][0]) for name in _STEP_NAMES}
    return {name: result[name] for name in _STEP_NAMES}


def shade(pixels, config=None, unit="paper7", angle_w=12, cos_w=12, *, bump=None, spec=None,
          bump_log2=5, pert_w=8, spec_a=10, pixel_lh=False):
    """The shader's pixels, bit for bit as rtl/polardot_shader.v gives them (Blinn per pixel).

    docs/formats.md, "The shader": the normal (alpha_n, beta_n) perturbed by
    the bump table at texel (u, v), N.L and N.H by the dot-product unit,
    Lambert's diffuse term and the specular table, rounded half up and
    saturated to 8-bit levels; background pixels (fg = 0) get the
    BACKGROUND colour.

    Parameters
    ----------
    pixels : array_like of int, shape (N, 5) or (5,), or a dict of columns
        The s_axis_tdata fields, in the columns alpha_n, beta_n, u, v, fg;
        with pixel_lh also alpha_l, beta_l, alpha_h, beta_h (shape (N, 9)).
        Angle codes 0 .. 2**angle_w - 1, u and v 0..255 (the low bump_log2
        bits address the tile), fg 0 or 1.  A dict maps those names to
        scalars or 1-D arrays (u, v default 0, fg 1).
    config : dict or None
        The active registers, by the C++ ShaderConfig's names: alpha_l,
        beta_l (LIGHT), alpha_h, beta_h (HALF), base_r, base_g, base_b
        (COLOUR), ka, kd, ks (WEIGHTS, x 2^-7), bg_r, bg_g, bg_b
        (BACKGROUND), spec_bank (0 or 1).  A missing field has its reset
        value (0, except base 0xC0 and ka, kd, ks = 26, 102, 128).
    unit : str
        The dot-product unit (UNIT): "paper7" (0, eq. (7)), "ikedo" (1, the
        patent's form with light-dependent RAMs), "cartesian" (2).
    angle_w, cos_w : int
        ANGLE_W (4..16) and COS_W (8..16).
    bump : array_like or None, keyword only
        The bump table: 2^(2 bump_log2) (d_alpha, d_beta) pairs, entry
        v * 2^bump_log2 + u, as shape (2^(2B), 2) or (2^B, 2^B, 2) (row v),
        each a pert_w-bit signed angle code offset.  None: no perturbation.
        dimple_bump_table() makes the tools' table.
    spec : None, a number, or a pair, keyword only
        The two specular banks (SPEC[0], SPEC[1]), each a sequence of
        2^spec_a words 0..255 or a Blinn exponent n (blinn_spec_bank()).  A
        number is both banks' exponent; None the tools' default tables (n =
        32 in bank 0, n = 8 in bank 1, rtl/prom/polardot_shader_spec_s10.hex).
    bump_log2, pert_w, spec_a : int, keyword only
        BUMP_LOG2 (1..8), PERT_W (2..angle_w), SPEC_A (4..min(10, cos_w)).
    pixel_lh : bool, keyword only
        PIXEL_LH: L and H from each pixel instead of LIGHT and HALF (not with
        unit "ikedo").

    Returns
    -------
    numpy.ndarray of uint8, shape (N, 3): the (r, g, b) levels of each
    pixel (shape (3,) for a single pixel).

    Raises
    ------
    ValueError
        a parameter out of its range (the message names it), a field out of
        range, an unknown config field, tables of the wrong shape.
    """
    steps = shade_steps(pixels, config, unit, angle_w, cos_w, bump=bump, spec=spec,
                        bump_log2=bump_log2, pert_w=pert_w, spec_a=spec_a, pixel_lh=pixel_lh)
    rgb = np.stack([np.asarray(steps[c]) for c in ("r", "g", "b")], axis=-1)
    return rgb.astype(np.uint8)


def shader_dot(alpha_p, beta_p, alpha_x, beta_x, unit="paper7", angle_w=12, cos_w=12):
    """One of the shader's dot products, N = (alpha_p, beta_p), X = (alpha_x, beta_x).

    The unit's integer result (docs/formats.md, "The three dot-product
    units"), meaning N.X = result / 2**cos_w: ``"paper7"`` (UNIT 0, eq. (7):
    the same as dot()), ``"ikedo"`` (UNIT 1) or ``"cartesian"`` (UNIT 2).
    The codes are broadcast as for dot(); the result is an int64 array of
    their shape, or a Python int when all four are scalars.  Widths: the
    shader's, angle_w 4..16, cos_w 8..16.  Raises ValueError as dot() does.
    """
    # The tables do not reach a dot product: the smallest valid ones.
    model, params = _shader(angle_w, cos_w, unit, 1, 2, 4, False, None, 1.0)
    angle_w = params[0]
    arrays = [_integer_array(n, v) for n, v in zip(_SHADER_DOT_NAMES,
                                                   (alpha_p, beta_p, alpha_x, beta_x))]
    shape = _common_shape(arrays, _SHADER_DOT_NAMES)
    for name, array in zip(_SHADER_DOT_NAMES, arrays):
        _check_range(name, array, angle_w)
    flat = [np.ascontiguousarray(np.broadcast_to(a, shape), dtype=np.int64).reshape(-1)
            for a in arrays]
    result = model.dot(*flat)
    if shape == ():
        return int(result[0])
    return result.reshape(shape)


def blinn_spec_bank(spec_a, exponent):
    """One bank of the specular table for Blinn's exponent n (docs/formats.md).

    ``SPEC[i] = min(255, floor(255 * ((i + 1/2) / 2**spec_a)**n + 1/2))``
    for 0 <= i < 2**spec_a, spec_a 4..10; a new uint8 numpy.ndarray.
    Raises ValueError for spec_a out of range or an exponent that is
    negative or not finite.
    """
    spec_a = _int_argument("spec_a", spec_a)
    if not 4 <= spec_a <= 10:
        raise ValueError("spec_a = %d is outside 4..10 (SPEC_A)" % spec_a)
    if isinstance(exponent, (bool, np.bool_)) or not isinstance(
            exponent, (int, float, np.integer, np.floating)):
        raise ValueError("exponent must be a real number, got %r" % (exponent,))
    if not np.isfinite(exponent) or exponent < 0:
        raise ValueError("exponent must be finite and >= 0, got %r" % (exponent,))
    return _core.blinn_spec_bank(spec_a, float(exponent))


def dimple_bump_table(strength=16.0, bump_log2=5, pert_w=8, angle_w=12):
    """The tools' bump table: procedural dimples (shader.hpp, dimple_bump_table()).

    h = 1/2 + 1/2 sin(2 pi k u) sin(2 pi k v), k = 2, sampled at the texel
    centres of the 2^bump_log2 square tile; d_alpha = round(strength *
    dh/dv), d_beta = round(strength * dh/du) in angle codes (half away from
    zero), saturated to pert_w bits signed.  Returns an int32 array of shape
    (2^(2 bump_log2), 2): (d_alpha, d_beta) of entry v * 2^bump_log2 + u,
    ready for shade(bump=...).  The default is what polardot-shader-tables
    writes (rtl/prom/polardot_shader_bump_b5_p8.hex).
    """
    if isinstance(strength, (bool, np.bool_)) or not isinstance(
            strength, (int, float, np.integer, np.floating)) or not np.isfinite(strength):
        raise ValueError("strength must be a finite real number, got %r" % (strength,))
    params = _check_shader_params(angle_w, 12, "paper7", bump_log2, pert_w, 10, False)
    return _core.dimple_bump_table(params[0], 12, params[3], params[4], float(strength))
