/*
 * fdlibm 5.3 atan, atan2, acos and log for tbsim.jmath._cfdlibm (s_atan.c, e_atan2.c, e_acos.c,
 * e_log.c), in fdlibm's operation order. Included by _cfdlibm.c (one translation unit), which
 * states the build requirements; the pure-Python forms are tbsim/jmath/_inverse.py and _log.py.
 *
 * Algorithms and coefficients: Sun fdlibm 5.3, Copyright (C) 1993 by Sun Microsystems, Inc.
 * "Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify, and
 * distribute this software is freely granted, provided that this notice is preserved."
 */

#ifndef TBSIM_CFDLIBM_UNIT
#error "_cfdlibm_inverse.c is part of _cfdlibm.c; compile that file"
#endif

/* ---- atan (s_atan.c) ---- */

static const double atanhi[] = {
    0x1.dac670561bb4fp-2, /* atan(0.5)  0x3FDDAC67 0x0561BB4F */
    0x1.921fb54442d18p-1, /* atan(1.0)  0x3FE921FB 0x54442D18 */
    0x1.f730bd281f69bp-1, /* atan(1.5)  0x3FEF730B 0xD281F69B */
    0x1.921fb54442d18p+0, /* atan(inf)  0x3FF921FB 0x54442D18 */
};
static const double atanlo[] = {
    0x1.a2b7f222f65e2p-56, /* 0x3C7A2B7F 0x222F65E2 */
    0x1.1a62633145c07p-55, /* 0x3C81A626 0x33145C07 */
    0x1.007887af0cbbdp-56, /* 0x3C700788 0x7AF0CBBD */
    0x1.1a62633145c07p-54, /* 0x3C91A626 0x33145C07 */
};
static const double aT[] = {
    0x1.555555555550dp-2,  /* 0x3FD55555 0x5555550D */
    -0x1.999999998ebc4p-3, /* 0xBFC99999 0x9998EBC4 */
    0x1.24924920083ffp-3,  /* 0x3FC24924 0x920083FF */
    -0x1.c71c6fe231671p-4, /* 0xBFBC71C6 0xFE231671 */
    0x1.745cdc54c206ep-4,  /* 0x3FB745CD 0xC54C206E */
    -0x1.3b0f2af749a6dp-4, /* 0xBFB3B0F2 0xAF749A6D */
    0x1.10d66a0d03d51p-4,  /* 0x3FB10D66 0xA0D03D51 */
    -0x1.dde2d52defd9ap-5, /* 0xBFADDE2D 0x52DEFD9A */
    0x1.97b4b24760debp-5,  /* 0x3FA97B4B 0x24760DEB */
    -0x1.2b4442c6a6c2fp-5, /* 0xBFA2B444 0x2C6A6C2F */
    0x1.0ad3ae322da11p-6,  /* 0x3F90AD3A 0xE322DA11 */
};

static double fd_atan(double x)
{
    double w, s1, s2, z;
    int32_t ix, hx, id;

    hx = high_word(x);
    ix = hx & 0x7fffffff;
    if (ix >= 0x44100000) { /* |x| >= 2^66 */
        if (ix > 0x7ff00000 || (ix == 0x7ff00000 && low_word(x) != 0))
            return x + x; /* NaN */
        return (hx > 0) ? atanhi[3] + atanlo[3] : -atanhi[3] - atanlo[3];
    }
    if (ix < 0x3fdc0000) {     /* |x| < 0.4375 */
        if (ix < 0x3e200000) /* |x| < 2^-29: atan x = x (fdlibm: huge + x > one, always true) */
            return x;
        id = -1;
    } else {
        x = fabs(x);
        if (ix < 0x3ff30000) {     /* |x| < 1.1875 */
            if (ix < 0x3fe60000) { /* 7/16 <= |x| < 11/16 */
                id = 0;
                x = (2.0 * x - one) / (2.0 + x);
            } else { /* 11/16 <= |x| < 19/16 */
                id = 1;
                x = (x - one) / (x + one);
            }
        } else if (ix < 0x40038000) { /* |x| < 2.4375 */
            id = 2;
            x = (x - 1.5) / (one + 1.5 * x);
        } else { /* 2.4375 <= |x| < 2^66 */
            id = 3;
            x = -1.0 / x;
        }
    }
    /* odd and even terms, split as fdlibm writes them */
    z = x * x;
    w = z * z;
    s1 = z * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
    s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
    if (id < 0)
        return x - x * (s1 + s2);
    z = atanhi[id] - ((x * (s1 + s2) - atanlo[id]) - x);
    return (hx < 0) ? -z : z;
}

/* ---- atan2 (e_atan2.c) ---- */

static const double tiny = 1.0e-300,
    pi_o_4 = 0x1.921fb54442d18p-1, /* 0x3FE921FB 0x54442D18 */
    pi_o_2 = 0x1.921fb54442d18p+0, /* 0x3FF921FB 0x54442D18 */
    pi = 0x1.921fb54442d18p+1,     /* 0x400921FB 0x54442D18 */
    pi_lo = 0x1.1a62633145c07p-53; /* 0x3CA1A626 0x33145C07 */

static double fd_atan2(double y, double x)
{
    double z;
    int32_t k, m, hx, hy, ix, iy;
    uint32_t lx, ly;

    hx = high_word(x);
    ix = hx & 0x7fffffff;
    lx = low_word(x);
    hy = high_word(y);
    iy = hy & 0x7fffffff;
    ly = low_word(y);
    /* NaN: fdlibm returns x + y. On x86 that is x's NaN (quieted) if x is one, else y's; written
     * out, because the compiler may swap the operands of a commutative addition. */
    if (isnan(x))
        return x + x;
    if (isnan(y))
        return y + y;
    if (hx == 0x3ff00000 && lx == 0) /* x = 1.0 */
        return fd_atan(y);
    m = (hy < 0 ? 1 : 0) | (hx < 0 ? 2 : 0); /* 2 * sign(x) + sign(y) */

    if (((uint32_t)iy | ly) == 0) { /* y = +-0 */
        switch (m) {
        case 0:
        case 1: return y;          /* atan(+-0, +anything) = +-0 */
        case 2: return pi + tiny;  /* atan(+0, -anything) = pi */
        default: return -pi - tiny; /* atan(-0, -anything) = -pi */
        }
    }
    if (((uint32_t)ix | lx) == 0) /* x = +-0 */
        return (hy < 0) ? -pi_o_2 - tiny : pi_o_2 + tiny;
    if (ix == 0x7ff00000) { /* x = +-inf */
        if (iy == 0x7ff00000) {
            switch (m) {
            case 0: return pi_o_4 + tiny;
            case 1: return -pi_o_4 - tiny;
            case 2: return 3.0 * pi_o_4 + tiny;
            default: return -3.0 * pi_o_4 - tiny;
            }
        }
        switch (m) {
        case 0: return 0.0;
        case 1: return -0.0;
        case 2: return pi + tiny;
        default: return -pi - tiny;
        }
    }
    if (iy == 0x7ff00000) /* y = +-inf */
        return (hy < 0) ? -pi_o_2 - tiny : pi_o_2 + tiny;

    k = (iy - ix) >> 20;
    if (k > 60) /* |y/x| > 2^60 */
        z = pi_o_2 + 0.5 * pi_lo;
    else if (hx < 0 && k < -60) /* |y|/x < -2^60 */
        z = 0.0;
    else
        z = fd_atan(fabs(y / x));
    switch (m) {
    case 0: return z;                    /* atan(+, +) */
    case 1: return -z;                   /* atan(-, +): fdlibm flips the sign bit */
    case 2: return pi - (z - pi_lo);     /* atan(+, -) */
    default: return (z - pi_lo) - pi;    /* atan(-, -) */
    }
}

/* ---- acos (e_acos.c) ---- */

static const double
    pio2_hi = 0x1.921fb54442d18p+0, /* 0x3FF921FB 0x54442D18 */
    pio2_lo = 0x1.1a62633145c07p-54, /* 0x3C91A626 0x33145C07 */
    pS0 = 0x1.5555555555555p-3,     /* 0x3FC55555 0x55555555 */
    pS1 = -0x1.4d61203eb6f7dp-2,    /* 0xBFD4D612 0x03EB6F7D */
    pS2 = 0x1.9c1550e884455p-3,     /* 0x3FC9C155 0x0E884455 */
    pS3 = -0x1.48228b5688f3bp-5,    /* 0xBFA48228 0xB5688F3B */
    pS4 = 0x1.9efe07501b288p-11,    /* 0x3F49EFE0 0x7501B288 */
    pS5 = 0x1.23de10dfdf709p-15,    /* 0x3F023DE1 0x0DFDF709 */
    qS1 = -0x1.33a271c8a2d4bp+1,    /* 0xC0033A27 0x1C8A2D4B */
    qS2 = 0x1.02ae59c598ac8p+1,     /* 0x40002AE5 0x9C598AC8 */
    qS3 = -0x1.6066c1b8d0159p-1,    /* 0xBFE6066C 0x1B8D0159 */
    qS4 = 0x1.3b8c5b12e9282p-4;     /* 0x3FB3B8C5 0xB12E9282 */

static double fd_acos(double x)
{
    double z, p, q, r, w, s, c, df;
    int32_t hx = high_word(x), ix = hx & 0x7fffffff;

    if (ix >= 0x3ff00000) { /* |x| >= 1, or NaN */
        if (((uint32_t)(ix - 0x3ff00000) | low_word(x)) == 0) /* |x| == 1 */
            return (hx > 0) ? 0.0 : pi + 2.0 * pio2_lo;
        return (x - x) / (x - x); /* acos(|x| > 1) is NaN */
    }
    if (ix < 0x3fe00000) {        /* |x| < 0.5 */
        if (ix <= 0x3c600000)     /* |x| < 2^-57 */
            return pio2_hi + pio2_lo;
        z = x * x;
        p = z * (pS0 + z * (pS1 + z * (pS2 + z * (pS3 + z * (pS4 + z * pS5)))));
        q = one + z * (qS1 + z * (qS2 + z * (qS3 + z * qS4)));
        r = p / q;
        return pio2_hi - (x - (pio2_lo - x * r));
    }
    if (hx < 0) { /* x < -0.5 */
        z = (one + x) * 0.5;
        p = z * (pS0 + z * (pS1 + z * (pS2 + z * (pS3 + z * (pS4 + z * pS5)))));
        q = one + z * (qS1 + z * (qS2 + z * (qS3 + z * qS4)));
        s = sqrt(z);
        r = p / q;
        w = r * s - pio2_lo;
        return pi - 2.0 * (s + w);
    }
    /* x > 0.5 */
    z = (one - x) * 0.5;
    s = sqrt(z);
    df = low_word_cleared(s);
    c = (z - df * df) / (s + df);
    p = z * (pS0 + z * (pS1 + z * (pS2 + z * (pS3 + z * (pS4 + z * pS5)))));
    q = one + z * (qS1 + z * (qS2 + z * (qS3 + z * qS4)));
    r = p / q;
    w = r * s + c;
    return 2.0 * (df + w);
}

/* ---- log (e_log.c) ---- */

static const double
    ln2_hi = 0x1.62e42fee00000p-1, /* 0x3FE62E42 0xFEE00000 */
    ln2_lo = 0x1.a39ef35793c76p-33, /* 0x3DEA39EF 0x35793C76 */
    two54 = 0x1p54,
    Lg1 = 0x1.5555555555593p-1, /* 0x3FE55555 0x55555593 */
    Lg2 = 0x1.999999997fa04p-2, /* 0x3FD99999 0x9997FA04 */
    Lg3 = 0x1.2492494229359p-2, /* 0x3FD24924 0x94229359 */
    Lg4 = 0x1.c71c51d8e78afp-3, /* 0x3FCC71C5 0x1D8E78AF */
    Lg5 = 0x1.7466496cb03dep-3, /* 0x3FC74664 0x96CB03DE */
    Lg6 = 0x1.39a09d078c69fp-3, /* 0x3FC39A09 0xD078C69F */
    Lg7 = 0x1.2f112df3e5244p-3; /* 0x3FC2F112 0xDF3E5244 */

static volatile double log_zero = 0.0; /* a run-time zero: -two54/zero and (x-x)/zero stay run time */

static double fd_log(double x)
{
    double hfsq, f, s, z, R, w, t1, t2, dk;
    int32_t k, hx, i, j;
    uint32_t lx;

    hx = high_word(x);
    lx = low_word(x);
    k = 0;
    if (hx < 0x00100000) { /* x < 2^-1022 */
        if ((((uint32_t)hx & 0x7fffffffu) | lx) == 0)
            return -two54 / log_zero; /* log(+-0) = -inf */
        if (hx < 0)
            return (x - x) / log_zero; /* log(-#) = NaN */
        k -= 54;
        x *= two54; /* subnormal: scale up */
        hx = high_word(x);
    }
    if (hx >= 0x7ff00000)
        return x + x;
    k += (hx >> 20) - 1023;
    hx &= 0x000fffff;
    i = (hx + 0x95f64) & 0x100000;
    x = with_high_word(x, (uint32_t)(hx | (i ^ 0x3ff00000))); /* normalise x or x/2 */
    k += (i >> 20);
    f = x - 1.0;
    if ((0x000fffff & (2 + hx)) < 3) { /* |f| < 2^-20 */
        if (f == 0.0) {
            if (k == 0)
                return 0.0;
            dk = (double)k;
            return dk * ln2_hi + dk * ln2_lo;
        }
        R = f * f * (0.5 - 0.33333333333333333 * f);
        if (k == 0)
            return f - R;
        dk = (double)k;
        return dk * ln2_hi - ((R - dk * ln2_lo) - f);
    }
    s = f / (2.0 + f);
    dk = (double)k;
    z = s * s;
    i = hx - 0x6147a;
    w = z * z;
    j = 0x6b851 - hx;
    t1 = w * (Lg2 + w * (Lg4 + w * Lg6));
    t2 = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7)));
    i |= j;
    R = t2 + t1;
    if (i > 0) {
        hfsq = 0.5 * f * f;
        if (k == 0)
            return f - (hfsq - s * (hfsq + R));
        return dk * ln2_hi - ((hfsq - (s * (hfsq + R) + dk * ln2_lo)) - f);
    }
    if (k == 0)
        return f - s * (f - R);
    return dk * ln2_hi - ((s * (f - R) - dk * ln2_lo) - f);
}
