#!/usr/bin/python3
"""quarter_wave_coefficients.py — the polynomial coefficients of math/quarter_wave.hpp (a development tool).

  quarter_wave_coefficients.py [--terms-float 5] [--terms-double 9]

With z = w², w in [0, π/2], sin w = w S(z) and cos w = C(z), S and C polynomials of `terms` coefficients
each. S and C are the Chebyshev interpolants of sin(√z)/√z and cos(√z) on [0, (π/2)²] (mpmath.chebyfit,
40 digits): within a small factor of the best (minimax) polynomials of their degree, far closer than
the Taylor polynomials of the same degree. Prints, per scalar, the coefficients as C++ double literals
(17 significant digits) and the interpolants' largest error on the interval; the header's test
(tests/firmware/math/quarter_wave_test.cpp) checks the evaluated polynomials against the C library.
Needs python3-mpmath (Debian); the build does not run this file.
"""
import argparse

import mpmath as mp


def fit(function, terms):
    """Coefficients c_0 .. c_{terms-1} (lowest power first) and the largest error on [0, (π/2)²]."""
    poly, err = mp.chebyfit(function, [0, (mp.pi / 2) ** 2], terms, error=True)
    return list(reversed(poly)), err


def sin_over_w(z):
    return mp.sin(mp.sqrt(z)) / mp.sqrt(z) if z > 0 else mp.mpf(1)


def cos_of_root(z):
    return mp.cos(mp.sqrt(z))


def literal(x):
    return repr(float(x))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--terms-float", type=int, default=5, help="coefficients per series for a 4-byte scalar")
    ap.add_argument("--terms-double", type=int, default=9, help="coefficients per series otherwise")
    a = ap.parse_args()
    mp.mp.dps = 40
    for scalar, terms in (("float", a.terms_float), ("double", a.terms_double)):
        s, s_err = fit(sin_over_w, terms)
        c, c_err = fit(cos_of_root, terms)
        print(f"// {scalar}: {terms} terms; |sin w/w − S| <= {mp.nstr(s_err, 2)}, |cos w − C| <= {mp.nstr(c_err, 2)}")
        print(f"sin: {{{', '.join(literal(x) for x in s)}}}")
        print(f"cos: {{{', '.join(literal(x) for x in c)}}}")


if __name__ == "__main__":
    main()
