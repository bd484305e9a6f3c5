#!/usr/bin/python3
"""Writes the seed corpus of c_api_fuzzer (tests/fuzz/corpus/c_api/), in the input layout its file
comment documents. Run from anywhere: /usr/bin/python3 tests/fuzz/make_c_api_seeds.py"""
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "c_api")

# Field indices of c_api_fuzzer.cpp's table: the scalars of firmware/include/attsim/sim/param_list.h in
# list order, two repeats, then the switches. A parameter added to the list shifts the indices after it:
# update these and rerun this script.
INERTIA, RADIUS, INCL, MU, FIELD_EQ, REF_RADIUS = 0, 3, 4, 6, 7, 8
MAGNET, SHELL_K, SHELL_AXIS, DRAG, COP, Q, W, DT, T0 = 9, 12, 13, 16, 17, 20, 24, 27, 28
GG_FLAG, MAGNET_FLAG, SHELL_FLAG, AERO_FLAG = 31, 32, 33, 34
NAN, INF, ZERO, DENORM, MAX, ONE, BIG = 0, 3, 5, 7, 11, 14, 17   # FuzzInput::special indices


def head(double, pre):
    return bytes([(1 if double else 0) | (pre << 1)])


def special(field, i):
    return bytes([field, 0, i])


def raw(field, value, double):
    return bytes([field, 1]) + struct.pack("<d" if double else "<f", value)


def small(field, sixteenths):
    return bytes([field, 3, sixteenths & 0xFF])


def flag(field, value):
    return bytes([field, value & 0xFF])


def step(n):
    return bytes([0, n])


def absurd(largest=False):
    return bytes([0x86 if largest else 6, 0])


def reinit(edit):
    return bytes([7]) + edit


def seed(double, pre, edits, ops):
    return head(double, pre) + bytes([len(edits)]) + b"".join(edits) + b"".join(ops)


def seeds(d):
    return {
        "default_steps": seed(d, 0, [], [step(63), step(0), step(40), absurd(), absurd(True), step(1)]),
        "nan_inertia": seed(d, 0, [special(INERTIA, NAN)], [step(5)]),
        "inf_radius": seed(d, 2, [special(RADIUS, INF)], [step(5)]),
        "huge_rate_faults": seed(d, 0, [special(W, BIG)], [step(3), step(3), reinit(small(W, 0)), step(3)]),
        "denormal_dt": seed(d, 0, [special(DT, DENORM)], [step(10)]),
        "flat_body": seed(d, 0, [raw(INERTIA + 2, 0.06, d)], [step(30)]),
        "zero_quaternion": seed(d, 1, [special(Q + i, ZERO) for i in range(4)], [step(2)]),
        "huge_quaternion": seed(d, 0, [special(Q, MAX), special(Q + 1, MAX)], [step(20)]),
        "inclined_magnetic": seed(d, 0, [small(INCL, 16)], [step(63), step(63)]),
        "zero_shell_axis": seed(d, 2, [special(SHELL_AXIS + 2, ZERO)], [step(1)]),
        "negative_drag": seed(d, 0, [small(DRAG, -1)], [step(1)]),
        "torques_off": seed(d, 0, [flag(GG_FLAG, 0), flag(MAGNET_FLAG, 0), flag(SHELL_FLAG, 0),
                                   flag(AERO_FLAG, 0)], [step(50)]),
        "odd_flags": seed(d, 0, [flag(MAGNET_FLAG, -1), flag(SHELL_FLAG, 7)], [step(20)]),
        "huge_mu": seed(d, 0, [special(MU, MAX)], [step(2)]),
        "huge_field": seed(d, 0, [special(FIELD_EQ, MAX), special(REF_RADIUS, MAX)], [step(2)]),
        "big_t0": seed(d, 0, [special(T0, BIG)], [step(20)]),
        "reinit_rejected": seed(d, 2, [], [step(4), reinit(special(DT, ZERO)), step(4)]),
    }


def main():
    os.makedirs(OUT, exist_ok=True)
    for d in (False, True):
        for name, data in seeds(d).items():
            with open(os.path.join(OUT, "%s_%s" % ("d" if d else "f", name)), "wb") as f:
                f.write(data)


if __name__ == "__main__":
    main()
