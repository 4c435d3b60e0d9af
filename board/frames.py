# SPDX-License-Identifier: Apache-2.0
"""The UART frames of docs/formats.md ("The UART frames"), in Python: the
host's vector and query frames, the board's result and notice frames, and
their check byte.  An implementation of the contract apart from the RTL
(rtl/polardot_frame_rx.v, rtl/polardot_frame_tx.v) and from the C++ host
tool (sim/uart/frames.cpp), for the benches that check both:
board/bitstream_sim.py and tb/board/run_pty.py."""

ANGLE_W = 12
COS_W = 12


def crc7(data):
    """CRC-7/MMC: x^7 + x^3 + 1, initial 0, most significant bit first."""
    crc = 0
    for byte in data:
        for i in range(7, -1, -1):
            fb = ((crc >> 6) & 1) ^ ((byte >> i) & 1)
            crc = (crc << 1) & 0x7F
            if fb:
                crc ^= 0x09
    return crc


def seal(frame):
    return list(frame) + [crc7(frame)]


def groups7(value, nbytes):
    return [(value >> (7 * i)) & 0x7F for i in range(nbytes)]


def vector_frame(seq, codes, angle_w=ANGLE_W):
    """Header 10ssssss, the word {beta_l, alpha_l, beta_n, alpha_n} 7 bits a
    byte, least significant first, then the check byte."""
    mask = (1 << angle_w) - 1
    word = 0
    for i, c in enumerate(codes):
        word |= (c & mask) << (i * angle_w)
    nbytes = -(-4 * angle_w // 7)
    return seal([0x80 | (seq & 0x3F)] + groups7(word, nbytes))


def query_frame(seq):
    return seal([0xC0 | (seq & 0x3F)])


def result_frame(seq, dot, cos_w=COS_W):
    """Header 10ssssss, the result sign-extended to 7 bits a byte, least
    significant 7 bits first, then the check byte."""
    nbytes = -(-(cos_w + 2) // 7)
    return seal([0x80 | (seq & 0x3F)] + groups7(dot & ((1 << (7 * nbytes)) - 1), nbytes))


def notice_frame(seq, code, counters=None):
    """Header 11ssssss, the code; a status reply (code 0) carries five
    14-bit counters, each low 7 bits first."""
    body = [0xC0 | (seq & 0x3F), code]
    if code == 0:
        for c in counters:
            body += groups7(c, 2)
    return seal(body)


def corrupt(frame):
    """The same frame with a wrong check byte (still top bit clear)."""
    return frame[:-1] + [frame[-1] ^ 0x01]
