/*
 * fdlibm 5.3 sin, cos, tan for tbsim.jmath._cfdlibm: __ieee754_rem_pio2 and __kernel_rem_pio2
 * (argument reduction), __kernel_sin, __kernel_cos and __kernel_tan (the polynomials), in the
 * same operation order as fdlibm, which the bit-exactness needs. Included by _cfdlibm.c (one
 * translation unit), which states the build requirements; the pure-Python forms are
 * tbsim/jmath/_trig.py and _rem_pio2_large.py.
 *
 * Algorithms and coefficients: Sun fdlibm 5.3, Copyright (C) 1993 by Sun Microsystems, Inc.
 * "Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify, and
 * distribute this software is freely granted, provided that this notice is preserved."
 */

#ifndef TBSIM_CFDLIBM_UNIT
#error "_cfdlibm_trig.c is part of _cfdlibm.c; compile that file"
#endif

/* ---- __kernel_sin / __kernel_cos (k_sin.c, k_cos.c): |x| <= pi/4, y the tail of x ---- */

static const double
    S1 = -0x1.5555555555549p-3,  /* 0xBFC55555 0x55555549 */
    S2 = 0x1.111111110f8a6p-7,   /* 0x3F811111 0x1110F8A6 */
    S3 = -0x1.a01a019c161d5p-13, /* 0xBF2A01A0 0x19C161D5 */
    S4 = 0x1.71de357b1fe7dp-19,  /* 0x3EC71DE3 0x57B1FE7D */
    S5 = -0x1.ae5e68a2b9cebp-26, /* 0xBE5AE5E6 0x8A2B9CEB */
    S6 = 0x1.5d93a5acfd57cp-33;  /* 0x3DE5D93A 0x5ACFD57C */

static const double
    C1 = 0x1.555555555554cp-5,   /* 0x3FA55555 0x5555554C */
    C2 = -0x1.6c16c16c15177p-10, /* 0xBF56C16C 0x16C15177 */
    C3 = 0x1.a01a019cb1590p-16,  /* 0x3EFA01A0 0x19CB1590 */
    C4 = -0x1.27e4f809c52adp-22, /* 0xBE927E4F 0x809C52AD */
    C5 = 0x1.1ee9ebdb4b1c4p-29,  /* 0x3E21EE9E 0xBDB4B1C4 */
    C6 = -0x1.8fae9be8838d4p-37; /* 0xBDA8FAE9 0xBE8838D4 */

static double kernel_sin(double x, double y, int y_is_tail)
{
    int32_t ix = high_word(x) & 0x7fffffff;
    double z, v, r;
    if (ix < 0x3e400000) /* |x| < 2^-27: sin x = x (fdlibm tests (int)x == 0, always true here) */
        return x;
    z = x * x;
    v = z * x;
    r = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
    if (!y_is_tail)
        return x + v * (S1 + z * r);
    return x - ((z * (half * y - v * r) - y) - v * S1);
}

static double kernel_cos(double x, double y)
{
    int32_t ix = high_word(x) & 0x7fffffff;
    double z, r, qx, hz, a;
    if (ix < 0x3e400000) /* |x| < 2^-27 */
        return one;
    z = x * x;
    r = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    if (ix < 0x3FD33333) /* |x| < 0.3 */
        return one - (half * z - (z * r - x * y));
    if (ix > 0x3fe90000) /* |x| > 0.78125 */
        qx = 0.28125;
    else
        qx = from_words((uint32_t)(ix - 0x00200000), 0); /* |x|/4, low word cleared */
    hz = half * z - qx;
    a = one - qx;
    return a - (hz - (z * r - x * y));
}

/* ---- __kernel_tan (k_tan.c, with the |x| < 2^-28 branch of the JDK's copy) ---- */

static const double T[] = {
    0x1.5555555555563p-2,  /* 0x3FD55555 0x55555563 */
    0x1.111111110fe7ap-3,  /* 0x3FC11111 0x1110FE7A */
    0x1.ba1ba1bb341fep-5,  /* 0x3FABA1BA 0x1BB341FE */
    0x1.664f48406d637p-6,  /* 0x3F9664F4 0x8406D637 */
    0x1.226e3e96e8493p-7,  /* 0x3F8226E3 0xE96E8493 */
    0x1.d6d22c9560328p-9,  /* 0x3F6D6D22 0xC9560328 */
    0x1.7dbc8fee08315p-10, /* 0x3F57DBC8 0xFEE08315 */
    0x1.344d8f2f26501p-11, /* 0x3F4344D8 0xF2F26501 */
    0x1.026f71a8d1068p-12, /* 0x3F3026F7 0x1A8D1068 */
    0x1.47e88a03792a6p-14, /* 0x3F147E88 0xA03792A6 */
    0x1.2b80f32f0a7e9p-14, /* 0x3F12B80F 0x32F0A7E9 */
    -0x1.375cbdb605373p-16, /* 0xBEF375CB 0xDB605373 */
    0x1.b2a7074bf7ad4p-16, /* 0x3EFB2A70 0x74BF7AD4 */
};
static const double pio4 = 0x1.921fb54442d18p-1,  /* 0x3FE921FB 0x54442D18 */
    pio4lo = 0x1.1a62633145c07p-55;                /* 0x3C81A626 0x33145C07 */

/* tan(x + y) if k == 1, -1/tan(x + y) if k == -1; |x| <= pi/4. */
static double kernel_tan(double x, double y, int k)
{
    double z, r, v, w, s, a, t;
    int32_t hx = high_word(x), ix = hx & 0x7fffffff;
    if (ix < 0x3e300000) { /* |x| < 2^-28 */
        if (((uint32_t)ix | low_word(x) | (uint32_t)(k + 1)) == 0)
            return one / fabs(x);
        if (k == 1)
            return x;
        /* -1/(x + y), computed carefully */
        w = x + y;
        z = low_word_cleared(w);
        v = y - (z - x);
        t = a = -one / w;
        t = low_word_cleared(t);
        s = one + t * z;
        return t + a * (s + t * v);
    }
    if (ix >= 0x3FE59428) { /* |x| >= 0.6744: tan(x) = tan(pi/4 - x') */
        if (hx < 0) {
            x = -x;
            y = -y;
        }
        z = pio4 - x;
        w = pio4lo - y;
        x = z + w;
        y = 0.0;
    }
    z = x * x;
    w = z * z;
    /* odd and even terms, split for parallel evaluation as fdlibm writes it */
    r = T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * (T[9] + w * T[11]))));
    v = z * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * (T[10] + w * T[12])))));
    s = z * x;
    r = y + z * (s * (r + v) + y);
    r += T[0] * s;
    w = x + r;
    if (ix >= 0x3FE59428) {
        v = (double)k;
        return (double)(1 - ((hx >> 30) & 2)) * (v - 2.0 * (x - (w * w / (w + v) - r)));
    }
    if (k == 1)
        return w;
    /* -1/(x + r), computed carefully */
    z = low_word_cleared(w);
    v = r - (z - x);
    t = a = -1.0 / w;
    t = low_word_cleared(t);
    s = 1.0 + t * z;
    return t + a * (s + t * v);
}

/* ---- __kernel_rem_pio2 (k_rem_pio2.c), double precision only (prec = 2, jk = 4) ---- */

static const int32_t two_over_pi[] = {
    0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62, 0x95993C, 0x439041, 0xFE5163,
    0xABDEBB, 0xC561B7, 0x246E3A, 0x424DD2, 0xE00649, 0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129,
    0xA73EE8, 0x8235F5, 0x2EBB44, 0x84E99C, 0x7026B4, 0x5F7E41, 0x3991D6, 0x398353, 0x39F49C,
    0x845F8B, 0xBDF928, 0x3B1FF8, 0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D, 0x367ECF,
    0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D, 0x7527BA, 0xC7EBE5, 0xF17B3D, 0x0739F7, 0x8A5292,
    0xEA6BFB, 0x5FB11F, 0x8D5D08, 0x560330, 0x46FC7B, 0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3,
    0x91615E, 0xE61B08, 0x659985, 0x5F14A0, 0x68408D, 0xFFD880, 0x4D7327, 0x310606, 0x1556CA,
    0x73A8C9, 0x60E27B, 0xC08C6B,
};

/* pi/2 in 24-bit pieces */
static const double pio2_pieces[] = {
    0x1.921fb40000000p+0, 0x1.4442d00000000p-24, 0x1.8469880000000p-48, 0x1.8cc5160000000p-72,
    0x1.01b8380000000p-96, 0x1.a252040000000p-120, 0x1.3822280000000p-145, 0x1.9f31d00000000p-169,
};

/* x[0..nx-1]: 24-bit pieces of |arg| (x[i] * 2^(e0 - 24 i)). Returns n mod 8; y[0] + y[1] is the
 * remainder. */
static int kernel_rem_pio2(const double *x, double *y, int e0, int nx)
{
    enum { jk = 4, jp = 4 };
    int32_t jz, jx, jv, jk_, carry, n, iq[20], i, j, k, m, q0, ih;
    double z, fw, f[20], fq[20], q[20];

    jk_ = jk;
    jx = nx - 1;
    jv = (e0 - 3) / 24;
    if (jv < 0)
        jv = 0;
    q0 = e0 - 24 * (jv + 1);

    /* f[0..jx+jk] = two_over_pi[jv-jx .. jv+jk] */
    j = jv - jx;
    m = jx + jk_;
    for (i = 0; i <= m; i++, j++)
        f[i] = (j < 0) ? 0.0 : (double)two_over_pi[j];

    for (i = 0; i <= jk_; i++) {
        for (j = 0, fw = 0.0; j <= jx; j++)
            fw += x[j] * f[jx + i - j];
        q[i] = fw;
    }

    jz = jk_;
recompute:
    /* distill q[] into iq[] reversingly */
    for (i = 0, j = jz, z = q[jz]; j > 0; i++, j--) {
        fw = (double)((int32_t)(twon24 * z));
        iq[i] = (int32_t)(z - two24 * fw);
        z = q[j - 1] + fw;
    }

    /* compute n */
    z = ldexp(z, q0);
    z -= 8.0 * floor(z * 0.125);
    n = (int32_t)z;
    z -= (double)n;
    ih = 0;
    if (q0 > 0) { /* need iq[jz-1] to determine n */
        i = iq[jz - 1] >> (24 - q0);
        n += i;
        iq[jz - 1] -= i << (24 - q0);
        ih = iq[jz - 1] >> (23 - q0);
    } else if (q0 == 0) {
        ih = iq[jz - 1] >> 23;
    } else if (z >= 0.5) {
        ih = 2;
    }

    if (ih > 0) { /* q > 0.5 */
        n += 1;
        carry = 0;
        for (i = 0; i < jz; i++) { /* compute 1 - q */
            j = iq[i];
            if (carry == 0) {
                if (j != 0) {
                    carry = 1;
                    iq[i] = 0x1000000 - j;
                }
            } else {
                iq[i] = 0xffffff - j;
            }
        }
        if (q0 == 1)
            iq[jz - 1] &= 0x7fffff;
        else if (q0 == 2)
            iq[jz - 1] &= 0x3fffff;
        if (ih == 2) {
            z = one - z;
            if (carry != 0)
                z -= ldexp(one, q0);
        }
    }

    /* check if recomputation is needed */
    if (z == 0.0) {
        j = 0;
        for (i = jz - 1; i >= jk_; i--)
            j |= iq[i];
        if (j == 0) { /* need recomputation */
            for (k = 1; iq[jk_ - k] == 0; k++)
                ;
            for (i = jz + 1; i <= jz + k; i++) { /* add q[jz+1] to q[jz+k] */
                f[jx + i] = (double)two_over_pi[jv + i];
                for (j = 0, fw = 0.0; j <= jx; j++)
                    fw += x[j] * f[jx + i - j];
                q[i] = fw;
            }
            jz += k;
            goto recompute;
        }
    }

    /* chop off zero terms */
    if (z == 0.0) {
        jz -= 1;
        q0 -= 24;
        while (iq[jz] == 0) {
            jz--;
            q0 -= 24;
        }
    } else { /* break z into 24-bit if necessary */
        z = ldexp(z, -q0);
        if (z >= two24) {
            fw = (double)((int32_t)(twon24 * z));
            iq[jz] = (int32_t)(z - two24 * fw);
            jz += 1;
            q0 += 24;
            iq[jz] = (int32_t)fw;
        } else {
            iq[jz] = (int32_t)z;
        }
    }

    /* convert integer "bit" chunk to floating-point value */
    fw = ldexp(one, q0);
    for (i = jz; i >= 0; i--) {
        q[i] = fw * (double)iq[i];
        fw *= twon24;
    }

    /* compute pio2_pieces[0..jp] * q[jz..0] */
    for (i = jz; i >= 0; i--) {
        for (fw = 0.0, k = 0; k <= jp && k <= jz - i; k++)
            fw += pio2_pieces[k] * q[i + k];
        fq[jz - i] = fw;
    }

    /* compress fq[] into y[] */
    fw = 0.0;
    for (i = jz; i >= 0; i--)
        fw += fq[i];
    y[0] = (ih == 0) ? fw : -fw;
    fw = fq[0] - fw;
    for (i = 1; i <= jz; i++)
        fw += fq[i];
    y[1] = (ih == 0) ? fw : -fw;
    return n & 7;
}

/* ---- __ieee754_rem_pio2 (e_rem_pio2.c) ---- */

static const double
    invpio2 = 0x1.45f306dc9c883p-1, /* 0x3FE45F30 0x6DC9C883 */
    pio2_1 = 0x1.921fb54400000p+0,  /* 0x3FF921FB 0x54400000: first 33 bits of pi/2 */
    pio2_1t = 0x1.0b4611a626331p-34, /* 0x3DD0B461 0x1A626331: pi/2 - pio2_1 */
    pio2_2 = 0x1.0b4611a600000p-34,  /* 0x3DD0B461 0x1A600000: second 33 bits */
    pio2_2t = 0x1.3198a2e037073p-69, /* 0x3BA3198A 0x2E037073 */
    pio2_3 = 0x1.3198a2e000000p-69,  /* 0x3BA3198A 0x2E000000: third 33 bits */
    pio2_3t = 0x1.b839a252049c1p-104; /* 0x397B839A 0x252049C1 */

static const int32_t npio2_hw[] = {
    0x3FF921FB, 0x400921FB, 0x4012D97C, 0x401921FB, 0x401F6A7A, 0x4022D97C, 0x4025FDBB, 0x402921FB,
    0x402C463A, 0x402F6A7A, 0x4031475C, 0x4032D97C, 0x40346B9C, 0x4035FDBB, 0x40378FDB, 0x403921FB,
    0x403AB41B, 0x403C463A, 0x403DD85A, 0x403F6A7A, 0x40407E4C, 0x4041475C, 0x4042106C, 0x4042D97C,
    0x4043A28C, 0x40446B9C, 0x404534AC, 0x4045FDBB, 0x4046C6CB, 0x40478FDB, 0x404858EB, 0x404921FB,
};

/* x = n*pi/2 + y[0] + y[1] for finite x with |x| > pi/4 (callers handle the rest). */
static int rem_pio2(double x, double *y)
{
    double z, w, t, r, fn, tx[3];
    int32_t e0, i, j, nx, n, ix, hx;

    hx = high_word(x);
    ix = hx & 0x7fffffff;
    if (ix < 0x4002d97c) { /* |x| < 3pi/4: n = +-1 */
        if (hx > 0) {
            z = x - pio2_1;
            if (ix != 0x3ff921fb) { /* 33 + 53 bits of pi/2 are enough */
                y[0] = z - pio2_1t;
                y[1] = (z - y[0]) - pio2_1t;
            } else { /* near pi/2: 33 + 33 + 53 bits */
                z -= pio2_2;
                y[0] = z - pio2_2t;
                y[1] = (z - y[0]) - pio2_2t;
            }
            return 1;
        }
        z = x + pio2_1;
        if (ix != 0x3ff921fb) {
            y[0] = z + pio2_1t;
            y[1] = (z - y[0]) + pio2_1t;
        } else {
            z += pio2_2;
            y[0] = z + pio2_2t;
            y[1] = (z - y[0]) + pio2_2t;
        }
        return -1;
    }
    if (ix <= 0x413921fb) { /* |x| ~<= 2^19 * (pi/2): medium size */
        t = fabs(x);
        n = (int32_t)(t * invpio2 + half);
        fn = (double)n;
        r = t - fn * pio2_1;
        w = fn * pio2_1t; /* first round, good to 85 bits */
        if (n < 32 && ix != npio2_hw[n - 1]) {
            y[0] = r - w; /* quick check: no cancellation */
        } else {
            j = ix >> 20;
            y[0] = r - w;
            i = j - ((high_word(y[0]) >> 20) & 0x7ff);
            if (i > 16) { /* second iteration, good to 118 bits */
                t = r;
                w = fn * pio2_2;
                r = t - w;
                w = fn * pio2_2t - ((t - r) - w);
                y[0] = r - w;
                i = j - ((high_word(y[0]) >> 20) & 0x7ff);
                if (i > 49) { /* third iteration, 151 bits */
                    t = r;
                    w = fn * pio2_3;
                    r = t - w;
                    w = fn * pio2_3t - ((t - r) - w);
                    y[0] = r - w;
                }
            }
        }
        y[1] = (r - y[0]) - w;
        if (hx < 0) {
            y[0] = -y[0];
            y[1] = -y[1];
            return -n;
        }
        return n;
    }
    /* large: split |x| into three 24-bit pieces */
    e0 = (ix >> 20) - 1046; /* e0 = ilogb(|x|) - 23 */
    z = from_words((uint32_t)(ix - (e0 << 20)), low_word(x));
    for (i = 0; i < 2; i++) {
        tx[i] = (double)((int32_t)z);
        z = (z - tx[i]) * two24;
    }
    tx[2] = z;
    nx = 3;
    while (tx[nx - 1] == 0.0)
        nx--;
    n = kernel_rem_pio2(tx, y, e0, nx);
    if (hx < 0) {
        y[0] = -y[0];
        y[1] = -y[1];
        return -n;
    }
    return n;
}

/* ---- sin, cos, tan (s_sin.c, s_cos.c, s_tan.c) ---- */

static double fd_sin(double x)
{
    double y[2];
    int32_t ix = high_word(x) & 0x7fffffff;
    int n;
    if (ix <= 0x3fe921fb)
        return kernel_sin(x, 0.0, 0);
    if (ix >= 0x7ff00000)
        return x - x; /* NaN */
    n = rem_pio2(x, y);
    switch (n & 3) {
    case 0: return kernel_sin(y[0], y[1], 1);
    case 1: return kernel_cos(y[0], y[1]);
    case 2: return -kernel_sin(y[0], y[1], 1);
    default: return -kernel_cos(y[0], y[1]);
    }
}

static double fd_cos(double x)
{
    double y[2];
    int32_t ix = high_word(x) & 0x7fffffff;
    int n;
    if (ix <= 0x3fe921fb)
        return kernel_cos(x, 0.0);
    if (ix >= 0x7ff00000)
        return x - x;
    n = rem_pio2(x, y);
    switch (n & 3) {
    case 0: return kernel_cos(y[0], y[1]);
    case 1: return -kernel_sin(y[0], y[1], 1);
    case 2: return -kernel_cos(y[0], y[1]);
    default: return kernel_sin(y[0], y[1], 1);
    }
}

static double fd_tan(double x)
{
    double y[2];
    int32_t ix = high_word(x) & 0x7fffffff;
    int n;
    if (ix <= 0x3fe921fb)
        return kernel_tan(x, 0.0, 1);
    if (ix >= 0x7ff00000)
        return x - x;
    n = rem_pio2(x, y);
    return kernel_tan(y[0], y[1], 1 - ((n & 1) << 1)); /* 1 for n even, -1 for n odd */
}
