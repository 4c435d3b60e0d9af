# SPDX-License-Identifier: Apache-2.0
"""cocotb tests of polardot_shader (rtl/polardot_shader.v), the Blinn shader.

The bus models are cocotbext-axi's: an AxiLiteMaster on s_axil (14-bit byte
addresses, 32-bit data), an AxiStreamSource on s_axis and an AxiStreamSink
on m_axis (tuser[0] start of frame, tlast end of line), every one of them
pausing at random.  Every pixel out is checked against the Python golden
model, polardot.shade() (python/, docs/formats.md "The shader"), with the
registers and the specular table its frame gets.

Which frame gets a write is the contract's rule (docs/formats.md, "When a
write takes effect"): a frame gets every write whose response came before
its start-of-frame pixel was transferred on s_axis.  A monitor (ShaderMonitor)
records, at every falling clock edge, the clock edge of every transfer on
s_axis and m_axis, of every AW, W and AR, and the edge each write
commits on (bvalid rises); the Scoreboard replays those events in edge
order through a register model written from the contract (RegisterModel):
each write's response (OKAY, SLVERR for INFO, STATUS and the active
bank's table, DECERR elsewhere), each read's data, and the register set
and table each frame latches.  The monitor also checks the handshake rules
(valid and payload hold until ready, nothing offered or accepted in reset,
no X on a valid output).

test_runner.py's sibling test_shader_runner.py builds and runs this module;
it passes the shader's parameters and table files in POLARDOT_SHADER_CONFIG
(JSON) and the base seed in POLARDOT_SEED (each test's seed is derived from
it and logged).
"""
import collections
import json
import logging
import os
import random
import warnings
import zlib
from dataclasses import dataclass

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, RisingEdge, Timer
from cocotbext.axi import (AxiLiteBus, AxiLiteMaster, AxiStreamBus, AxiStreamFrame,
                           AxiStreamSink, AxiStreamSource)

import polardot

# cocotbext-axi 0.1.28 uses calls cocotb 2.x deprecates; their warnings are noise here.
warnings.filterwarnings("ignore", category=DeprecationWarning, module=r"cocotbext\.")

CLOCK_NS = 10
DEFAULT_SEED = 20240611
RESET_CLOCKS = 4
PAUSE_SEGMENT_MAX = 40
UNIT_NAMES = ("paper7", "ikedo", "cartesian")

# Byte addresses (docs/formats.md, "The registers").
INFO, LIGHT, HALF, COLOUR, WEIGHTS, BACKGROUND, SPEC_BANK, STATUS = range(0, 0x20, 4)
SPEC_BASE = 0x2000
OKAY, SLVERR, DECERR = 0, 2, 3
RESP_NAMES = {OKAY: "OKAY", 1: "EXOKAY", SLVERR: "SLVERR", DECERR: "DECERR"}
# The registers a host writes, with their reset values.
RESET_IMAGES = {LIGHT: 0, HALF: 0, COLOUR: 0xC0C0C0, WEIGHTS: (128 << 16) | (102 << 8) | 26,
                BACKGROUND: 0, SPEC_BANK: 0}


# ---------------------------------------------------------------- configuration
@dataclass(frozen=True)
class Config:
    """The shader's parameters (rtl/polardot_shader.v), its tables and the test sizes."""

    angle_w: int
    cos_w: int
    unit: int
    pixel_lh: bool
    bump_log2: int
    pert_w: int
    spec_a: int
    bump_file: str
    spec_file: str
    frames: int       # frames of test_frames
    line: int         # pixels a line
    lines: int        # lines a frame of test_frames
    race_frames: int  # frames of test_write_race

    @property
    def in_w(self):
        """Bits of s_axis_tdata: 56, or 120 with PIXEL_LH."""
        return 120 if self.pixel_lh else 56

    @property
    def angle_mask(self):
        return (1 << self.angle_w) - 1

    @property
    def unit_name(self):
        return UNIT_NAMES[self.unit]

    @property
    def reload_clocks(self):
        """Clocks the unit reloads at a latch: UNIT 1 2^(A-2) + 7, UNIT 2 5 (0 with PIXEL_LH)."""
        if self.unit == 1:
            return (1 << (self.angle_w - 2)) + 7
        if self.unit == 2 and not self.pixel_lh:
            return 5
        return 0

    @property
    def info(self):
        """INFO: [7:0] A, [15:8] C, [17:16] UNIT, [18] PIXEL_LH, [23:20] S, [27:24] B."""
        return (self.angle_w | self.cos_w << 8 | self.unit << 16 | int(self.pixel_lh) << 18
                | self.spec_a << 20 | self.bump_log2 << 24)


def load_config():
    """The Config the runner put into POLARDOT_SHADER_CONFIG."""
    raw = json.loads(os.environ.get("POLARDOT_SHADER_CONFIG", "{}"))
    return Config(angle_w=int(raw.get("ANGLE_W", 12)), cos_w=int(raw.get("COS_W", 12)),
                  unit=int(raw.get("UNIT", 0)), pixel_lh=bool(raw.get("PIXEL_LH", 0)),
                  bump_log2=int(raw.get("BUMP_LOG2", 5)), pert_w=int(raw.get("PERT_W", 8)),
                  spec_a=int(raw.get("SPEC_A", 10)), bump_file=raw["bump_file"],
                  spec_file=raw["spec_file"], frames=int(raw.get("frames", 4)),
                  line=int(raw.get("line", 16)), lines=int(raw.get("lines", 12)),
                  race_frames=int(raw.get("race_frames", 10)))


def seed_for(dut, name):
    """This test's seed: POLARDOT_SEED (or the default) mixed with its name; logged."""
    base = int(os.environ.get("POLARDOT_SEED", DEFAULT_SEED))
    seed = (base + zlib.crc32(name.encode())) & 0xFFFFFFFF
    dut._log.info("%s: seed %d (POLARDOT_SEED=%d)", name, seed, base)
    return seed


def read_hex(path):
    """The words of a $readmemh file (no @ addresses, // comments allowed)."""
    words = []
    with open(path, encoding="ascii") as f:
        for line in f:
            line = line.split("//")[0].strip()
            words += [int(tok, 16) for tok in line.split()]
    return words


def signed(value, width):
    """value as a width-bit two's complement integer."""
    value &= (1 << width) - 1
    return value - (1 << width) if value >> (width - 1) else value


@dataclass
class Tables:
    """The bump table (d_alpha, d_beta per texel) and both specular banks."""

    bump: np.ndarray  # (2^(2B), 2) int32
    spec: list        # [bank0, bank1], each a list of 2^S ints

    @classmethod
    def load(cls, cfg):
        """The files the shader was configured with (BUMP_FILE, SPEC_FILE)."""
        bump_words = read_hex(cfg.bump_file)
        spec_words = read_hex(cfg.spec_file)
        texels, entries = 1 << (2 * cfg.bump_log2), 1 << cfg.spec_a
        assert len(bump_words) == texels, f"{cfg.bump_file}: {len(bump_words)} words, not {texels}"
        assert len(spec_words) == 2 * entries, f"{cfg.spec_file}: not {2 * entries} words"
        p = cfg.pert_w
        bump = np.array([(signed(w, p), signed(w >> p, p)) for w in bump_words], dtype=np.int32)
        return cls(bump, [spec_words[:entries], spec_words[entries:]])


# ---------------------------------------------------------------- the registers
class RegisterModel:
    """The register port as docs/formats.md gives it: the pending images, the
    active bank, both specular banks, the responses.  A read returns the
    pending image, what was last written (the contract does not say which
    copy a read returns; the RTL and tb/shade's tests read back the written
    value), and ignores address bits [1:0]."""

    def __init__(self, cfg, tables):
        self.cfg = cfg
        self.images = dict(RESET_IMAGES)
        self.spec = [list(tables.spec[0]), list(tables.spec[1])]
        self.active_bank = 0
        a = cfg.angle_mask
        self.masks = {LIGHT: a | a << 16, HALF: a | a << 16, COLOUR: 0xFFFFFF,
                      WEIGHTS: 0xFFFFFF, BACKGROUND: 0xFFFFFF, SPEC_BANK: 1}

    def table_slot(self, address):
        """(bank, index) of a table address, or None outside the table."""
        if not address & 0x2000:
            return None
        word = (address & 0x1FFF) >> 2
        if word >= 2 << self.cfg.spec_a:
            return None
        return word >> self.cfg.spec_a, word & ((1 << self.cfg.spec_a) - 1)

    def write(self, address, data, strb):
        """Commit one write; its response."""
        slot = self.table_slot(address)
        if slot is not None:
            bank, index = slot
            if bank == self.active_bank:
                return SLVERR
            if strb & 1:
                self.spec[bank][index] = data & 0xFF
            return OKAY
        if address & 0x2000:
            return DECERR
        word = address & ~3
        if word in (INFO, STATUS):
            return SLVERR
        if word not in self.masks:
            return DECERR
        bytes_mask = sum(0xFF << (8 * k) for k in range(4) if strb >> k & 1)
        merged = (self.images[word] & ~bytes_mask) | (data & bytes_mask)
        self.images[word] = merged & self.masks[word]
        return OKAY

    def read(self, address):
        """(data, resp) of a read of anything but STATUS."""
        if address & 0x2000:
            return 0, SLVERR if self.table_slot(address) is not None else DECERR
        word = address & ~3
        if word == INFO:
            return self.cfg.info, OKAY
        if word in self.images:
            return self.images[word], OKAY
        assert word != STATUS, "the model does not predict STATUS"
        return 0, DECERR

    def config(self):
        """The register set as polardot.shade() takes it."""
        a, img = self.cfg.angle_mask, self.images
        light, half, colour = img[LIGHT], img[HALF], img[COLOUR]
        weights, bg = img[WEIGHTS], img[BACKGROUND]
        return {"alpha_l": light & a, "beta_l": light >> 16 & a,
                "alpha_h": half & a, "beta_h": half >> 16 & a,
                "base_r": colour & 0xFF, "base_g": colour >> 8 & 0xFF,
                "base_b": colour >> 16 & 0xFF,
                "ka": weights & 0xFF, "kd": weights >> 8 & 0xFF, "ks": weights >> 16 & 0xFF,
                "bg_r": bg & 0xFF, "bg_g": bg >> 8 & 0xFF, "bg_b": bg >> 16 & 0xFF,
                "spec_bank": img[SPEC_BANK] & 1}

    def latch(self):
        """A start of frame: the pending set becomes the active one; the frame's
        register set and a copy of the bank it reads."""
        config = self.config()
        self.active_bank = config["spec_bank"]
        return config, list(self.spec[self.active_bank])


def register_writes(config):
    """The six register words (address, word) of a shade() config."""
    return [(LIGHT, config["alpha_l"] | config["beta_l"] << 16),
            (HALF, config["alpha_h"] | config["beta_h"] << 16),
            (COLOUR, config["base_r"] | config["base_g"] << 8 | config["base_b"] << 16),
            (WEIGHTS, config["ka"] | config["kd"] << 8 | config["ks"] << 16),
            (BACKGROUND, config["bg_r"] | config["bg_g"] << 8 | config["bg_b"] << 16),
            (SPEC_BANK, config["spec_bank"])]


def random_config(rng, cfg, spec_bank=None):
    """A random register set: half of them a plausible material, half anything."""
    m = cfg.angle_mask
    c = {k: rng.randint(0, m) for k in ("alpha_l", "beta_l", "alpha_h", "beta_h")}
    plausible = rng.random() < 0.5
    for k in ("base_r", "base_g", "base_b"):
        c[k] = rng.randint(64, 255) if plausible else rng.getrandbits(8)
    c["ka"], c["kd"], c["ks"] = ((rng.randint(0, 40), rng.randint(40, 128), rng.randint(0, 128))
                                 if plausible else tuple(rng.getrandbits(8) for _ in range(3)))
    for k in ("bg_r", "bg_g", "bg_b"):
        c[k] = rng.getrandbits(8)
    c["spec_bank"] = rng.getrandbits(1) if spec_bank is None else spec_bank
    return c


def junk_above(rng, word, address, cfg):
    """A register word with random bits outside its fields."""
    a = cfg.angle_mask
    fields = {LIGHT: a | a << 16, HALF: a | a << 16, SPEC_BANK: 1}.get(address, 0xFFFFFF)
    return word | (rng.getrandbits(32) & ~fields & 0xFFFFFFFF)


# ---------------------------------------------------------------- pixels
@dataclass(frozen=True)
class Pixel:
    """One s_axis transfer: the G-buffer fields and the ignored bits."""

    fields: tuple   # alpha_n, beta_n, u, v, fg (+ alpha_l, beta_l, alpha_h, beta_h)
    junk: int       # random bits for everything the shader ignores

    def word(self, cfg):
        """s_axis_tdata (docs/formats.md, "A pixel in")."""
        a = cfg.angle_w
        f, junk = self.fields, self.junk
        jmask = (1 << (16 - a)) - 1  # bits of an angle field above the code

        def angle(k):
            return f[k] | ((junk >> (7 + 9 * k)) & jmask) << a

        w = angle(0) | angle(1) << 16 | f[2] << 32 | f[3] << 40 | f[4] << 48
        w |= (junk & 0x7F) << 49
        if cfg.pixel_lh:
            for k in range(4):
                w |= angle(5 + k) << (56 + 16 * k)
        return w


def random_pixels(rng, cfg, count, corners=0.1):
    """count random pixels: codes (a tenth next to the quadrant boundaries),
    any texel, fg in nine of ten."""
    m = cfg.angle_mask
    quarter = 1 << (cfg.angle_w - 2)
    near = [(q * quarter + d) & m for q in range(4) for d in (-1, 0, 1)]

    def code():
        return rng.choice(near) if rng.random() < corners else rng.randint(0, m)

    pixels = []
    for _ in range(count):
        f = [code(), code(), rng.getrandbits(8), rng.getrandbits(8), int(rng.random() < 0.9)]
        if cfg.pixel_lh:
            f += [code() for _ in range(4)]
        pixels.append(Pixel(tuple(f), rng.getrandbits(128)))
    return pixels


def shade(cfg, tables, config, spec_bank_words, pixels):
    """polardot.shade() of these pixels with this register set and bank:
    the m_axis_tdata words {red, blue, green}."""
    if not pixels:
        return []
    bank = config["spec_bank"]
    spec = [tables.spec[0], tables.spec[1]]
    spec[bank] = spec_bank_words
    rgb = polardot.shade(np.array([p.fields for p in pixels], dtype=np.int64), config,
                         cfg.unit_name, cfg.angle_w, cfg.cos_w, bump=tables.bump,
                         spec=(np.array(spec[0]), np.array(spec[1])), bump_log2=cfg.bump_log2,
                         pert_w=cfg.pert_w, spec_a=cfg.spec_a, pixel_lh=cfg.pixel_lh)
    rgb = np.atleast_2d(rgb).astype(np.int64)
    return [int(r) << 16 | int(b) << 8 | int(g) for r, g, b in rgb]


def spec_indices(cfg, tables, config, pixels):
    """The specular entries these pixels read (with nl > 0), most used first."""
    steps = polardot.shade_steps(np.array([p.fields for p in pixels], dtype=np.int64), config,
                                 cfg.unit_name, cfg.angle_w, cfg.cos_w, bump=tables.bump,
                                 spec=(np.array(tables.spec[0]), np.array(tables.spec[1])),
                                 bump_log2=cfg.bump_log2, pert_w=cfg.pert_w,
                                 spec_a=cfg.spec_a, pixel_lh=cfg.pixel_lh)
    used = np.atleast_1d(steps["spec_index"])[np.atleast_1d(steps["nl"]) > 0]
    counts = collections.Counter(int(i) for i in used)
    return [i for i, _ in counts.most_common()]


def lines_of(pixels, cfg, sof=True):
    """AxiStreamFrames for the source, one a line (tlast on its last pixel),
    tuser[0] on the frame's first pixel."""
    frames = []
    for start in range(0, len(pixels), cfg.line):
        line = pixels[start:start + cfg.line]
        frames.append(AxiStreamFrame(tdata=[p.word(cfg) for p in line],
                                     tuser=[int(sof and start == 0 and k == 0)
                                            for k in range(len(line))]))
    return frames


# ---------------------------------------------------------------- the monitor
def value(handle):
    """A signal's value as an int, or None if any bit is X or Z."""
    text = str(handle.value)
    return int(text, 2) if text and all(c in "01" for c in text) else None


@dataclass(frozen=True)
class Beat:
    edge: int
    tdata: int
    tuser: int
    tlast: int


@dataclass(frozen=True)
class Commit:
    edge: int       # the rising edge that raised bvalid
    issued: int     # the edge that had taken both its address and its data
    address: int
    data: int
    strb: int
    resp: int


@dataclass(frozen=True)
class ReadBack:
    edge: int       # the rising edge that took the address (the data is sampled there)
    address: int
    data: int
    resp: int


class ShaderMonitor:
    """Watches every channel at every falling clock edge (between the edges,
    where everything has settled).  A transfer seen at falling edge k happens
    on rising edge k (the next one); a bvalid first seen high at falling
    edge k rose on rising edge k - 1, the write's commit.  Checks the rules:
    in reset no ready and no valid is high; a valid output stays high with
    its payload until taken; no valid output has X or Z bits."""

    OUT_READY = ("s_axis_tready", "m_axis_tvalid", "s_axil_awready", "s_axil_wready",
                 "s_axil_bvalid", "s_axil_arready", "s_axil_rvalid")

    def __init__(self, dut):
        self.dut = dut
        self.clock = 0
        self.inputs, self.outputs, self.commits, self.reads = [], [], [], []
        self.errors = []
        self._clear()
        self.task = cocotb.start_soon(self._run())

    def _clear(self):
        self._aw, self._w, self._ar = collections.deque(), collections.deque(), collections.deque()
        self._held = {}

    def _error(self, text):
        if len(self.errors) < 20:
            self.dut._log.error("monitor, clock %d: %s", self.clock, text)
        self.errors.append(f"clock {self.clock}: {text}")

    def _hold(self, name, valid, ready, payload):
        """valid and payload hold until ready; True if a transfer happens."""
        held = self._held.get(name)
        if held is not None:
            if not valid:
                self._error(f"{name}: valid fell before the transfer")
            elif payload != held:
                self._error(f"{name}: payload changed while valid and not ready: "
                            f"{held} -> {payload}")
        if valid and None in payload:
            self._error(f"{name}: X or Z while valid: {payload}")
        self._held[name] = payload if valid and not ready else None
        return valid and ready

    def _sample(self):
        """One falling edge out of reset.  Payloads are read only where a valid
        is high (or one was held): a VPI read is most of the monitor's cost."""
        d, k, held = self.dut, self.clock, self._held
        if value(d.s_axis_tvalid) and value(d.s_axis_tready):
            self.inputs.append(Beat(k, value(d.s_axis_tdata), value(d.s_axis_tuser),
                                    value(d.s_axis_tlast)))
        m_valid = value(d.m_axis_tvalid)
        if m_valid or held.get("m_axis") is not None:
            payload = (value(d.m_axis_tdata), value(d.m_axis_tuser),
                       value(d.m_axis_tlast)) if m_valid else ()
            if self._hold("m_axis", m_valid, value(d.m_axis_tready), payload):
                self.outputs.append(Beat(k, *payload))
        if value(d.s_axil_awvalid) and value(d.s_axil_awready):
            self._aw.append((k, value(d.s_axil_awaddr)))
        if value(d.s_axil_wvalid) and value(d.s_axil_wready):
            self._w.append((k, value(d.s_axil_wdata), value(d.s_axil_wstrb)))
        b_valid = value(d.s_axil_bvalid)
        if b_valid or held.get("b") is not None:
            b_ready = value(d.s_axil_bready)
            resp = value(d.s_axil_bresp) if b_valid else None
            if b_valid and held.get("b") is None:  # a new response: the write committed
                if not self._aw or not self._w:
                    self._error("bvalid without a write address and data taken")
                else:
                    (aw_edge, addr), (w_edge, data, strb) = self._aw.popleft(), self._w.popleft()
                    self.commits.append(Commit(k - 1, max(aw_edge, w_edge), addr, data, strb,
                                               resp))
            self._hold("b", b_valid, b_ready, (resp,) if b_valid else ())
        if value(d.s_axil_arvalid) and value(d.s_axil_arready):
            self._ar.append((k, value(d.s_axil_araddr)))
        r_valid = value(d.s_axil_rvalid)
        if r_valid or held.get("r") is not None:
            r_ready = value(d.s_axil_rready)
            r_payload = (value(d.s_axil_rdata), value(d.s_axil_rresp)) if r_valid else ()
            if r_valid and held.get("r") is None:
                if not self._ar:
                    self._error("rvalid without a read address taken")
                else:
                    edge, addr = self._ar.popleft()
                    self.reads.append(ReadBack(edge, addr, *r_payload))
            self._hold("r", r_valid, r_ready, r_payload)

    async def _run(self):
        while True:
            await FallingEdge(self.dut.clk_i)
            self.clock += 1
            if value(self.dut.rst_ni) != 1:
                for name in self.OUT_READY:
                    if value(getattr(self.dut, name)) != 0:
                        self._error(f"{name} is {getattr(self.dut, name).value} in reset")
                self._clear()
                continue
            self._sample()

    def assert_clean(self):
        assert not self.errors, f"{len(self.errors)} protocol errors, first: {self.errors[0]}"

    def forget(self):
        """Drop everything recorded (after a reset: the scoreboard starts afresh)."""
        self.inputs, self.outputs, self.commits, self.reads = [], [], [], []


# ---------------------------------------------------------------- the scoreboard
@dataclass
class Frame:
    first: int        # index of its first pixel in the monitor's inputs
    edge: int         # the edge its start-of-frame pixel was transferred on
    config: dict
    spec: list        # the bank it reads


class Scoreboard:
    """The contract replayed over what the monitor saw: the writes in commit
    order, each frame latching the writes committed before its start of
    frame was transferred; every response, read and pixel compared."""

    def __init__(self, cfg, tables, monitor, log):
        self.cfg, self.tables, self.monitor, self.log = cfg, tables, monitor, log

    def replay(self, check_reads=True):
        """The events in edge order through a RegisterModel: (the model after
        them, the frames, the responses and reads that differ)."""
        cfg, mon = self.cfg, self.monitor
        model = RegisterModel(cfg, self.tables)
        errors = []
        # Events in edge order: reads see the edge's old value, commits come
        # next, a start of frame latches last (the two never share an edge).
        events = [(r.edge, 0, r) for r in mon.reads]
        events += [(c.edge, 1, c) for c in mon.commits]
        events += [(b.edge, 2, k) for k, b in enumerate(mon.inputs) if b.tuser & 1]
        commit_edges = {c.edge for c in mon.commits}
        for b in mon.inputs:
            if b.tuser & 1 and b.edge in commit_edges:
                errors.append(f"a write committed on edge {b.edge}, the edge its start-of-frame "
                              "pixel was transferred on")
        frames = [Frame(0, 0, *model.latch())]  # pixels before any start: the reset set
        for _, kind, ev in sorted(events, key=lambda e: (e[0], e[1])):
            if kind == 0:
                if not check_reads or ev.address & ~3 == STATUS:
                    continue
                want = model.read(ev.address)
                if (ev.data, ev.resp) != want:
                    errors.append(f"read 0x{ev.address:04x} on edge {ev.edge}: 0x{ev.data:08x} "
                                  f"{RESP_NAMES[ev.resp]}, expected 0x{want[0]:08x} "
                                  f"{RESP_NAMES[want[1]]}")
            elif kind == 1:
                want = model.write(ev.address, ev.data, ev.strb)
                if ev.resp != want:
                    errors.append(f"write 0x{ev.address:04x} = 0x{ev.data:08x} strb 0x{ev.strb:x} "
                                  f"on edge {ev.edge}: {RESP_NAMES[ev.resp]}, expected "
                                  f"{RESP_NAMES[want]} (active bank {model.active_bank})")
            else:
                frames.append(Frame(ev, mon.inputs[ev].edge, *model.latch()))
        if frames[1:] and frames[1].first == 0:
            frames = frames[1:]
        return model, frames, errors

    def check(self, pixels_by_word, check_reads=True):
        """Every pixel out against polardot.shade() with its frame's set; every
        response and read.  Returns the frames (their configs)."""
        mon = self.monitor
        _, frames, errors = self.replay(check_reads)
        self.frames = frames
        # The pixels, frame by frame.
        inputs = mon.inputs
        words = [b.tdata for b in inputs]
        expected = []
        for k, f in enumerate(frames):
            end = frames[k + 1].first if k + 1 < len(frames) else len(inputs)
            px = [pixels_by_word[w] for w in words[f.first:end]]
            expected += shade(self.cfg, self.tables, f.config, f.spec, px)
        outputs = mon.outputs
        if len(outputs) != len(inputs):
            errors.append(f"{len(outputs)} pixels out for {len(inputs)} in")
        bad = 0
        for k, (o, i, e) in enumerate(zip(outputs, inputs, expected)):
            if (o.tdata, o.tuser, o.tlast) != (e, i.tuser, i.tlast):
                bad += 1
                if bad <= 3:
                    frame = max(n for n, f in enumerate(frames) if f.first <= k)
                    p = pixels_by_word[i.tdata]
                    errors.append(f"pixel {k} (frame {frame}, {p.fields}): got tdata 0x{o.tdata:06x}"
                                  f" tuser {o.tuser} tlast {o.tlast}, expected 0x{e:06x} tuser "
                                  f"{i.tuser} tlast {i.tlast}; frame config {frames[frame].config}")
        if bad:
            errors.append(f"{bad} of {len(outputs)} pixels differ")
        assert not errors, "\n".join(errors[:12])
        self.log.info("scoreboard: %d pixels in %d frames, %d writes, %d reads: all as expected",
                      len(outputs), len(frames), len(mon.commits), len(mon.reads))
        return frames


# ---------------------------------------------------------------- the bench
def pause_pattern(rng, rates=(0.0, 0.0, 0.2, 0.5, 0.8, 0.95)):
    """Endless pause flags in segments of 1..PAUSE_SEGMENT_MAX clocks, each
    with its own pause rate: bursts, trickles and long stalls."""
    while True:
        rate = rng.choice(rates)
        for _ in range(rng.randint(1, PAUSE_SEGMENT_MAX)):
            yield rng.random() < rate


def contiguous(strb):
    """A strobe AxiLiteMaster can give: its set bits are adjacent (and not 0)."""
    if strb == 0:
        return False
    low = (strb & -strb).bit_length() - 1
    run = strb >> low
    return run & (run + 1) == 0


# The bench of the test before, whose records give the specular table the
# DUT holds now: the tests share one simulation, and neither a test's end nor
# a reset reloads the table (SPEC_FILE is its contents at configuration).
_LAST_BENCH = []


class Bench:
    """The DUT with its clock, cocotbext-axi's source, sink and AXI4-Lite
    master, the monitor and the expected-value machinery."""

    def __init__(self, dut, cfg, seed):
        self.dut, self.cfg = dut, cfg
        self.rng = random.Random(seed)
        self.tables = Tables.load(cfg)
        if _LAST_BENCH:
            self.tables.spec = _LAST_BENCH[0].spec_now()
        _LAST_BENCH[:] = [self]
        assert len(dut.s_axis_tdata) == cfg.in_w, "s_axis_tdata width"
        assert len(dut.m_axis_tdata) == 24 and len(dut.s_axil_awaddr) == 14
        self.clock = None
        reset = {"reset": dut.rst_ni, "reset_active_level": False}
        self.source = AxiStreamSource(AxiStreamBus.from_prefix(dut, "s_axis"), dut.clk_i,
                                      byte_lanes=1, **reset)
        self.sink = AxiStreamSink(AxiStreamBus.from_prefix(dut, "m_axis"), dut.clk_i,
                                  byte_lanes=1, **reset)
        self.axil = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk_i, **reset)
        for model in (self.source, self.sink, self.axil.write_if, self.axil.read_if):
            model.log.setLevel(logging.WARNING)
        self.monitor = ShaderMonitor(dut)
        self.pixels_by_word = {}

    def channels(self):
        """The five AXI4-Lite channel models and the two streams."""
        w, r = self.axil.write_if, self.axil.read_if
        return [self.source, self.sink, w.aw_channel, w.w_channel, w.b_channel, r.ar_channel,
                r.r_channel]

    def random_pauses(self):
        """Every channel model pauses at random, each from its own seeded generator."""
        for ch in self.channels():
            ch.set_pause_generator(pause_pattern(random.Random(self.rng.getrandbits(32))))

    def no_pauses(self):
        for ch in self.channels():
            ch.clear_pause_generator()
            ch.pause = False

    async def reset(self, clocks=RESET_CLOCKS):
        """rst_ni falls (the models see it and reset with the DUT), the clock
        starts; rst_ni rises at a falling edge after `clocks` rising edges."""
        self.dut.rst_ni.value = 1
        await Timer(1, unit="ns")
        self.dut.rst_ni.value = 0
        await Timer(1, unit="ns")
        if self.clock is None:
            self.clock = Clock(self.dut.clk_i, CLOCK_NS, unit="ns").start()
        await ClockCycles(self.dut.clk_i, clocks)
        await FallingEdge(self.dut.clk_i)
        self.dut.rst_ni.value = 1

    # --- the register port
    async def write(self, address, data, strb=0xF):
        """One write with this strobe; its response.  A strobe AxiLiteMaster can
        express goes through it (address offset, length); any other through
        its channels directly (only while it is idle)."""
        data &= 0xFFFFFFFF
        if contiguous(strb):
            low = (strb & -strb).bit_length() - 1
            length = bin(strb).count("1")
            payload = (data >> (8 * low)).to_bytes(4, "little")[:length]
            resp = await self.axil.write(address + low, payload)
            return int(resp.resp)
        w = self.axil.write_if
        assert w.idle(), "a write with a gapped strobe needs the master idle"
        aw = w.aw_channel._transaction_obj()
        aw.awaddr, aw.awprot = address, 0
        wd = w.w_channel._transaction_obj()
        wd.wdata, wd.wstrb = data, strb
        await w.aw_channel.send(aw)
        await w.w_channel.send(wd)
        b = await w.b_channel.recv()
        return int(b.bresp)

    async def read(self, address):
        """(data, resp) of one read."""
        r = await self.axil.read(address, 4)
        return int.from_bytes(r.data, "little"), int(r.resp)

    async def write_config(self, config, junk=True):
        """The six registers of a config, with junk outside the fields."""
        for address, word in register_writes(config):
            if junk:
                word = junk_above(self.rng, word, address, self.cfg)
            assert await self.write(address, word) == OKAY, f"write 0x{address:02x} refused"

    async def status(self):
        data, resp = await self.read(STATUS)
        assert resp == OKAY
        return data

    async def wait_idle(self, limit=100000):
        """Until STATUS.busy is 0."""
        for _ in range(limit):
            if not await self.status() & 2:
                return
        raise AssertionError("the shader stayed busy")

    # --- the stream
    def send(self, pixels, sof=True):
        """Queue a frame's pixels on the source (the first with tuser)."""
        for p in pixels:
            self.pixels_by_word[p.word(self.cfg)] = p
        for line in lines_of(pixels, self.cfg, sof):
            self.source.send_nowait(line)

    async def wait_inputs(self, count, max_clocks=400000):
        """Until `count` pixels have been taken on s_axis."""
        for _ in range(max_clocks):
            if len(self.monitor.inputs) >= count:
                return
            await RisingEdge(self.dut.clk_i)
        raise AssertionError(f"timeout: {len(self.monitor.inputs)} of {count} pixels taken")

    async def wait_outputs(self, count, max_clocks=400000):
        """Until `count` pixels have left on m_axis, then 30 clocks more (an
        extra one would show)."""
        for _ in range(max_clocks):
            if len(self.monitor.outputs) >= count:
                break
            await RisingEdge(self.dut.clk_i)
        else:
            raise AssertionError(f"timeout: {len(self.monitor.outputs)} of {count} pixels out "
                                 f"({len(self.monitor.inputs)} taken)")
        await ClockCycles(self.dut.clk_i, 30)

    def drain_sink(self):
        while not self.sink.empty():
            self.sink.recv_nowait(compact=False)

    def scoreboard(self):
        return Scoreboard(self.cfg, self.tables, self.monitor, self.dut._log)

    def spec_now(self):
        """Both specular banks as the writes the monitor saw have left them."""
        model, _, _ = self.scoreboard().replay(check_reads=False)
        return [list(model.spec[0]), list(model.spec[1])]

    def rebase(self):
        """Forget the records so far (a reset), keeping the table they leave."""
        self.tables.spec = self.spec_now()
        self.monitor.forget()


# ---------------------------------------------------------------- the tests
@cocotb.test()
async def test_frames(dut):
    """Frames of random pixels, every channel pausing at random; each frame's
    registers (with junk outside the fields) written through AXI4-Lite once
    the frame before it has had its start of frame transferred, so they apply
    to it; specular entries the next frame reads written into the bank it
    will read, the bank flipped, a write to the active bank refused.  Every
    pixel (tdata, tuser, tlast) is polardot.shade()'s with the intended set."""
    cfg = load_config()
    bench = Bench(dut, cfg, seed_for(dut, "test_frames"))
    await bench.reset()
    bench.random_pauses()
    rng = bench.rng
    frames = [random_pixels(rng, cfg, cfg.line * cfg.lines) for _ in range(cfg.frames)]
    intended = [RegisterModel(cfg, bench.tables).config()]  # frame 0: the reset values
    spec = [list(bench.tables.spec[0]), list(bench.tables.spec[1])]
    intended_spec = [list(spec[0])]
    active = 0
    taken = 0
    bench.send(frames[0])
    for f in range(cfg.frames):
        await bench.wait_inputs(taken + 1)  # this frame's start of frame is in
        sof = bench.monitor.inputs[taken]
        assert sof.tuser == 1, f"frame {f}: its first pixel has no tuser"
        taken += len(frames[f])
        if f + 1 == cfg.frames:
            break
        # The next frame's set: the bank flips every other frame.
        nxt = random_config(rng, cfg, spec_bank=active ^ 1 if f % 2 == 0 else active)
        if nxt["spec_bank"] != active:
            # The entries the next frame will read, rewritten in the bank it reads.
            for i in spec_indices(cfg, bench.tables, nxt, frames[f + 1])[:48]:
                word = rng.getrandbits(8)
                strb = rng.choice((0xF, 0x1, 0x3, 0x2))  # 0x2: no byte 0, nothing written
                resp = await bench.write(SPEC_BASE + 4 * ((nxt["spec_bank"] << cfg.spec_a) + i),
                                         word | rng.getrandbits(24) << 8, strb)
                assert resp == OKAY, f"table write to the inactive bank: {RESP_NAMES[resp]}"
                if strb & 1:
                    spec[nxt["spec_bank"]][i] = word
        # A write to the bank this frame reads is refused.
        i = rng.randrange(1 << cfg.spec_a)
        resp = await bench.write(SPEC_BASE + 4 * ((active << cfg.spec_a) + i), 0x55)
        assert resp == SLVERR, f"table write to the active bank: {RESP_NAMES[resp]}"
        await bench.write_config(nxt)
        intended.append(nxt)
        intended_spec.append(list(spec[nxt["spec_bank"]]))
        active = nxt["spec_bank"]
        bench.send(frames[f + 1])
    await bench.wait_outputs(taken)
    bench.monitor.assert_clean()
    got = bench.scoreboard().check(bench.pixels_by_word)
    assert len(got) == cfg.frames, f"{len(got)} frames seen, {cfg.frames} sent"
    for f, (g, want, bank) in enumerate(zip(got, intended, intended_spec)):
        assert g.config == want, f"frame {f} latched {g.config}, intended {want}"
        assert g.spec == bank, f"frame {f}: its specular bank"
    bench.drain_sink()


@cocotb.test()
async def test_write_race(dut):
    """Short frames queued back to back while a stream of writes (registers
    with random strobes and junk, table words of both banks, INFO and STATUS,
    undecoded addresses) and reads runs at random moments, many of them while
    a start of frame waits to latch.  Which frame gets which write follows
    from the edges the monitor saw (the contract's rule); no write may commit
    on the edge a start of frame is transferred; every response, read and
    pixel is the model's."""
    cfg = load_config()
    bench = Bench(dut, cfg, seed_for(dut, "test_write_race"))
    await bench.reset()
    bench.random_pauses()
    rng = bench.rng
    count = 0
    for _ in range(cfg.race_frames):
        pixels = random_pixels(rng, cfg, rng.randint(1, 6) * cfg.line)
        bench.send(pixels)
        count += len(pixels)
    done = False
    table_words = 2 << cfg.spec_a

    def random_write():
        kind = rng.random()
        if kind < 0.55:
            address = rng.choice((LIGHT, HALF, COLOUR, WEIGHTS, BACKGROUND, SPEC_BANK))
            strb = rng.choice((0xF, 0xF, 0xF, 0x1, 0x2, 0x4, 0x8, 0x3, 0xC, 0x6, 0xE, 0x7))
            return address, rng.getrandbits(32), strb
        if kind < 0.8:
            return SPEC_BASE + 4 * rng.randrange(table_words), rng.getrandbits(32), \
                rng.choice((0xF, 0xF, 0x1, 0xE))
        if kind < 0.9:
            return rng.choice((INFO, STATUS)), rng.getrandbits(32), 0xF
        undecoded = [rng.randrange(0x20, 0x2000) & ~3]
        if table_words * 4 < 0x2000:
            undecoded.append(SPEC_BASE + rng.randrange(table_words * 4, 0x2000) & ~3)
        return rng.choice(undecoded), rng.getrandbits(32), 0xF

    async def writer():
        while not done:
            await ClockCycles(dut.clk_i, rng.choice((0, 0, 1, 2, 5, 20)))
            await bench.write(*random_write())

    async def reader():
        while not done:
            await ClockCycles(dut.clk_i, rng.choice((1, 3, 10, 40)))
            await bench.read(rng.choice((INFO, LIGHT, HALF, COLOUR, WEIGHTS, BACKGROUND,
                                         SPEC_BANK, 0x20, SPEC_BASE, 0x1FFC)))

    tasks = [cocotb.start_soon(writer()), cocotb.start_soon(reader())]
    await bench.wait_inputs(count)
    done = True
    for t in tasks:
        await t
    await bench.wait_outputs(count)
    bench.monitor.assert_clean()
    frames = bench.scoreboard().check(bench.pixels_by_word)
    assert len(frames) == cfg.race_frames
    # A write whose address and data are in commits on the next edge, unless a
    # start of frame waits inside the shader: those held show the rule at work.
    held = sum(c.edge > c.issued + 1 for c in bench.monitor.commits)
    dut._log.info("%d writes (%d refused, %d held by a waiting start of frame), %d reads over "
                  "%d frames", len(bench.monitor.commits),
                  sum(c.resp != OKAY for c in bench.monitor.commits), held,
                  len(bench.monitor.reads), len(frames))
    assert held > 0, "no write was held by a start of frame: the race was not run"
    bench.drain_sink()


@cocotb.test()
async def test_registers(dut):
    """The register port alone: INFO, the reset values, bits outside the
    fields ignored and read as 0, byte strobes (gapped ones too), SLVERR for
    INFO, STATUS, table reads and the active bank, DECERR elsewhere, a refused
    read returning 0 and a refused write changing nothing; STATUS's pending
    bit, active bank, busy bit (the reload) and frame count."""
    cfg = load_config()
    bench = Bench(dut, cfg, seed_for(dut, "test_registers"))
    await bench.reset()
    bench.random_pauses()
    rng = bench.rng
    a = cfg.angle_mask
    await bench.wait_idle()
    assert await bench.read(INFO) == (cfg.info, OKAY), "INFO"
    for address, reset in RESET_IMAGES.items():
        got = await bench.read(address)
        assert got == (reset, OKAY), f"0x{address:02x} reads {got}, reset value 0x{reset:x}"
    assert await bench.status() == 0, "STATUS after reset"
    # Bits outside the fields.
    full = {LIGHT: a | a << 16, HALF: a | a << 16, COLOUR: 0xFFFFFF, WEIGHTS: 0xFFFFFF,
            BACKGROUND: 0xFFFFFF, SPEC_BANK: 1}
    for address, mask in full.items():
        assert await bench.write(address, 0xFFFFFFFF) == OKAY
        assert await bench.read(address) == (mask, OKAY), f"0x{address:02x} after all ones"
        assert await bench.write(address, 0) == OKAY
        assert await bench.read(address) == (0, OKAY)
    assert await bench.write(SPEC_BANK, 0xFFFFFFFE) == OKAY
    assert await bench.read(SPEC_BANK) == (0, OKAY)
    # Byte strobes, every one of the 16 (0: nothing changes).
    model = RegisterModel(cfg, bench.tables)
    for address in (LIGHT, HALF, COLOUR, WEIGHTS, BACKGROUND, SPEC_BANK):
        model.write(address, 0, 0xF)
    for strb in range(16):
        for address in (LIGHT, COLOUR, WEIGHTS, SPEC_BANK):
            data = rng.getrandbits(32)
            want = model.write(address, data, strb)
            assert await bench.write(address, data, strb) == want
            assert await bench.read(address) == model.read(address), \
                f"0x{address:02x} after 0x{data:08x} strb 0x{strb:x}"
    # STATUS: pending since those writes, bank 0 active.
    assert await bench.status() & 0x7 == 1, "STATUS: pending, bank 0, not busy"
    # Refused: read-only registers, table reads, the active bank; undecoded.
    before = {adr: await bench.read(adr) for adr in (INFO, LIGHT, HALF, COLOUR)}
    assert await bench.write(INFO, 0x12345678) == SLVERR
    assert await bench.write(STATUS, 0xFFFFFFFF) == SLVERR
    assert await bench.read(INFO) == before[INFO], "a refused INFO write changed it"
    assert await bench.status() & 0xFFFF0007 == 1, "a refused STATUS write changed it"
    table_end = SPEC_BASE + (8 << cfg.spec_a)
    for address in (SPEC_BASE, SPEC_BASE + 4 * rng.randrange(2 << cfg.spec_a), table_end - 4):
        assert await bench.read(address) == (0, SLVERR), f"table read 0x{address:04x}"
    assert await bench.write(SPEC_BASE + 4 * 5, 0x11) == SLVERR, "bank 0 is active"
    assert await bench.write(SPEC_BASE + 4 * ((1 << cfg.spec_a) + 5), 0x11) == OKAY
    undecoded = [0x20, 0x24, 0x3C, 0x100, 0x1000, 0x1FFC]
    if table_end < 0x4000:
        undecoded += [table_end, 0x3FFC]
    for address in undecoded:
        assert await bench.read(address) == (0, DECERR), f"read 0x{address:04x}"
        assert await bench.write(address, 0xFFFFFFFF) == DECERR, f"write 0x{address:04x}"
    for address, got in before.items():
        assert await bench.read(address) == got, f"0x{address:02x} changed by a refused write"
    # Byte addresses within a word: the low two bits are ignored on reads.
    r = await bench.axil.read(INFO + 2, 2)
    assert (int.from_bytes(r.data, "little"), int(r.resp)) == (cfg.info >> 16, OKAY)
    # A frame latches: pending clears, the bank flips, frames counts, busy
    # while the unit reloads.
    assert await bench.write(SPEC_BANK, 1) == OKAY
    assert await bench.status() & 0x7 == 1
    bench.no_pauses()
    px = random_pixels(rng, cfg, cfg.line)
    bench.send(px)
    await bench.wait_inputs(1)
    if cfg.reload_clocks > 100:
        status = await bench.status()
        assert status & 0x6 == 0x6, f"STATUS 0x{status:08x} right after a latch: busy, bank 1"
    await bench.wait_outputs(len(px))
    await bench.wait_idle()
    assert await bench.status() == (1 << 16) | 0x4, "one frame, bank 1 active, none pending"
    # Now bank 0 is writable and bank 1 is not.
    assert await bench.write(SPEC_BASE + 4 * 7, 0x22) == OKAY
    assert await bench.write(SPEC_BASE + 4 * ((1 << cfg.spec_a) + 7), 0x22) == SLVERR
    # Two frames without a write: no latch, the count goes on.
    for _ in range(2):
        bench.send(random_pixels(rng, cfg, cfg.line))
    await bench.wait_outputs(3 * len(px))
    assert await bench.status() == (3 << 16) | 0x4
    bench.monitor.assert_clean()
    bench.scoreboard().check(bench.pixels_by_word, check_reads=False)
    bench.drain_sink()


@cocotb.test()
async def test_reset_mid_stream(dut):
    """A reset while pixels are inside, the output stalled and a write
    outstanding: nothing is offered or taken in reset (the monitor), the
    registers and STATUS are back at their reset values, and the frames after
    it come out exactly, alone: one with the reset set, one reading bank 1,
    whose entries written before the reset are still there (SPEC_FILE is the
    table at configuration; a reset does not reload it)."""
    cfg = load_config()
    bench = Bench(dut, cfg, seed_for(dut, "test_reset_mid_stream"))
    await bench.reset()
    rng = bench.rng
    await bench.wait_idle()
    reset_config = RegisterModel(cfg, bench.tables).config()
    after = [random_pixels(rng, cfg, 4 * cfg.line) for _ in range(2)]
    # Before the reset: the entries of bank 1 the second frame after it reads.
    bank1 = dict(reset_config, spec_bank=1)
    kept = {}
    for i in spec_indices(cfg, bench.tables, bank1, after[1])[:32]:
        kept[i] = rng.getrandbits(8)
        assert await bench.write(SPEC_BASE + 4 * ((1 << cfg.spec_a) + i), kept[i]) == OKAY
    await bench.write_config(random_config(rng, cfg, spec_bank=0))
    bench.sink.pause = True
    bench.send(random_pixels(rng, cfg, 8 * cfg.line))
    # The output stalled: the pipeline fills, then s_axis_tready falls.
    for _ in range(5000):
        await RisingEdge(dut.clk_i)
        if len(bench.monitor.inputs) >= 12 and value(dut.s_axis_tready) == 0:
            break
    else:
        raise AssertionError("s_axis_tready never fell with m_axis stalled")
    bench.axil.init_write(LIGHT, (0x123).to_bytes(4, "little"))
    await ClockCycles(dut.clk_i, 1)
    await Timer(3, unit="ns")
    dut.rst_ni.value = 0
    await Timer(1, unit="ns")
    for name in ("s_axis_tready", "m_axis_tvalid", "s_axil_awready", "s_axil_arready"):
        assert value(getattr(dut, name)) == 0, f"{name} did not fall with rst_ni"
    await ClockCycles(dut.clk_i, RESET_CLOCKS)
    bench.source.clear()
    bench.drain_sink()
    await FallingEdge(dut.clk_i)
    bench.monitor.assert_clean()
    bench.rebase()
    assert all(bench.tables.spec[1][i] == w for i, w in kept.items())
    dut.rst_ni.value = 1
    bench.sink.pause = False
    bench.random_pauses()
    await bench.wait_idle()
    for address, reset in RESET_IMAGES.items():
        assert await bench.read(address) == (reset, OKAY), f"0x{address:02x} after the reset"
    assert await bench.status() == 0, "STATUS after the reset"
    bench.send(after[0])
    await bench.wait_inputs(1)
    assert await bench.write(SPEC_BANK, 1) == OKAY
    bench.send(after[1])
    await bench.wait_outputs(len(after[0]) + len(after[1]))
    bench.monitor.assert_clean()
    frames = bench.scoreboard().check(bench.pixels_by_word)
    assert [f.config for f in frames] == [reset_config, bank1]
    bench.drain_sink()


@cocotb.test()
async def test_throughput(dut):
    """No pauses: without a pending write the shader takes a pixel every
    clock across starts of frame; with one, the start of frame waits for the
    pipeline to drain and the unit to reload (logged with the latency)."""
    cfg = load_config()
    bench = Bench(dut, cfg, seed_for(dut, "test_throughput"))
    await bench.reset()
    bench.no_pauses()
    rng = bench.rng
    await bench.wait_idle()
    n = 4 * cfg.line
    for _ in range(3):
        bench.send(random_pixels(rng, cfg, n))
    await bench.wait_outputs(3 * n)
    mon = bench.monitor
    edges = [b.edge for b in mon.inputs]
    assert edges[-1] - edges[0] + 1 == 3 * n, \
        f"{3 * n} pixels over three frames took {edges[-1] - edges[0] + 1} clocks to go in"
    latency = mon.outputs[0].edge - mon.inputs[0].edge
    dut._log.info("latency %d clocks, %d pixels in %d clocks", latency, 3 * n,
                  mon.outputs[-1].edge - edges[0] + 1)
    assert latency <= 20, f"latency {latency}"
    # A write pending at a start of frame: it waits for the pixels before it
    # to drain and for the reload; the next start of frame does not.
    bench.send(random_pixels(rng, cfg, n))
    await bench.wait_inputs(3 * n + 1)
    assert await bench.write(WEIGHTS, 0x405060) == OKAY
    bench.send(random_pixels(rng, cfg, n))
    bench.send(random_pixels(rng, cfg, n))
    await bench.wait_outputs(6 * n)
    edges = [b.edge for b in mon.inputs]
    # The start of frame is transferred into the input skid buffer at once;
    # the wait shows as the gap before the pixel after it.
    drain = edges[4 * n + 1] - edges[4 * n - 1] - 2
    gap = edges[5 * n + 1] - edges[5 * n - 1] - 2
    dut._log.info("a start of frame with a pending write waited %d clocks (reload %d)",
                  drain, cfg.reload_clocks)
    assert latency - 2 <= drain <= latency + cfg.reload_clocks + 4, \
        f"a start of frame with a pending write waited {drain} clocks"
    assert gap == 0, f"a start of frame without a pending write waited {gap} clocks"
    mon.assert_clean()
    bench.scoreboard().check(bench.pixels_by_word)
    bench.drain_sink()
