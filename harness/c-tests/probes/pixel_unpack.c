/* pixel_unpack.c - how Mesa (llvmpipe) unpacks client pixel data
 * (GL 1.5 §3.6.4): each client type uploaded with glTexImage2D into an
 * RGBA32F texture (read back as GL_FLOAT: the unpacked float exactly), an
 * RGBA8 texture (read back as GL_UNSIGNED_BYTE: the stored byte exactly) and
 * an RGBA16 texture (GL_UNSIGNED_SHORT), compared with candidate formulas.
 * Prints, per case, how many values each formula misses, and a few samples.
 * Build: gcc -O1 pixel_unpack.c -o /tmp/pixel_unpack -lOSMesa -lm */
#include "probe.h"

#define MAXN 65536
static float fl[MAXN];
static uint8_t u8[MAXN];
static uint16_t u16[MAXN];
static double val[MAXN]; /* the integer value of element i */

/* Uploads n elements (n/4 RGBA texels) into three textures, reads back. */
static int upload3(GLenum type, const void *data, int n)
{
    int texels = n / 4, w = texels > 256 ? 256 : texels, h = texels / w;
    memset(fl, 0, sizeof fl);
    if (!tex(GL_RGBA32F_ARB, w, h, GL_RGBA, type, data)) return 0;
    get(GL_RGBA, GL_FLOAT, fl);
    if (!tex(GL_RGBA8, w, h, GL_RGBA, type, data)) return 0;
    get(GL_RGBA, GL_UNSIGNED_BYTE, u8);
    if (!tex(GL_RGBA16, w, h, GL_RGBA, type, data)) return 0;
    get(GL_RGBA, GL_UNSIGNED_SHORT, u16);
    return 1;
}

typedef float (*model)(double c);
static int bits_;
static float m_u_div(double c) { return (float)c / (float)(pow(2, bits_) - 1); }
static float m_u_mul(double c) { return (float)c * (1.0f / (float)(pow(2, bits_) - 1)); }
static float m_u_dbl(double c) { return (float)(c / (pow(2, bits_) - 1)); }
static float m_s_old(double c) { return (float)((2 * c + 1) / (pow(2, bits_) - 1)); }
static float m_s_mul(double c)
{
    double m = pow(2, bits_ - 1) - 1;
    return c <= -m ? -1.0f : (float)c * (1.0f / (float)m);
}
static float m_s_div(double c)
{
    float f = (float)c / (float)(pow(2, bits_ - 1) - 1);
    return f < -1.0f ? -1.0f : f;
}
static float m_s_dbl(double c)
{
    double f = c / (pow(2, bits_ - 1) - 1);
    return f < -1.0 ? -1.0f : (float)f;
}

static void check_float(const char *name, int n, model m, const char *mname)
{
    int miss = 0, shown = 0;
    for (int i = 0; i < n; i++) {
        float want = m(val[i]);
        if (memcmp(&want, &fl[i], 4)) {
            miss++;
            if (shown++ < 3) printf("    c=%.0f: got %a, %s %a\n", val[i], fl[i], mname, want);
        }
    }
    printf("  %s -> float: %-28s misses %d/%d\n", name, mname, miss, n);
}

/* The stored bytes against unorm8(measured float) and unorm16(measured float). */
static void check_ints(const char *name, int n)
{
    int m8 = 0, m16 = 0, s8 = 0, s16 = 0;
    for (int i = 0; i < n; i++) {
        if (u8[i] != unorm8(fl[i])) {
            m8++;
            if (s8++ < 4) printf("    c=%.0f: RGBA8 %u, unorm8(float %a) %u\n", val[i], u8[i], fl[i], unorm8(fl[i]));
        }
        if (u16[i] != unorm16(fl[i])) {
            m16++;
            if (s16++ < 4) printf("    c=%.0f: RGBA16 %u, unorm16(float %a) %u\n", val[i], u16[i], fl[i], unorm16(fl[i]));
        }
    }
    printf("  %s -> RGBA8:  unorm8(float path)  misses %d/%d\n", name, m8, n);
    printf("  %s -> RGBA16: unorm16(float path) misses %d/%d\n", name, m16, n);
}

/* The stored bytes against Mesa's integer conversion (_mesa_unorm_to_unorm /
 * _mesa_snorm_to_unorm of format_utils.h). */
static void check_u8_int(const char *name, int n, unsigned (*m)(double c), const char *mname)
{
    int miss = 0;
    for (int i = 0; i < n; i++) miss += u8[i] != m(val[i]);
    printf("  %s -> RGBA8:  %-32s misses %d/%d\n", name, mname, miss, n);
}
static unsigned i_ui(double c) { return (unsigned)(((uint64_t)c * 255 + 0x7fffffffu) / 0xffffffffu); }
static unsigned i_i(double c) { return c < 0 ? 0 : (unsigned)(((uint64_t)c * 255 + 0x3fffffffu) / 0x7fffffffu); }
static unsigned i_us(double c) { return (unsigned)(((unsigned)c * 255 + 32767) / 65535); }
static unsigned i_s(double c) { return c < 0 ? 0 : (unsigned)(((unsigned)c * 255 + 16383) / 32767); }
static unsigned i_b(double c) { return c < 0 ? 0 : ((unsigned)c << 1) | ((unsigned)c >> 6); }

static void samples(const char *name, const double *cs, int k, int n)
{
    for (int j = 0; j < k; j++)
        for (int i = 0; i < n; i++)
            if (val[i] == cs[j]) {
                printf("  %s c=%.0f: float %.9g (%a)  RGBA8 %u  RGBA16 %u\n", name, cs[j], fl[i], fl[i], u8[i], u16[i]);
                break;
            }
}

static void plain_types(void)
{
    static uint8_t b[MAXN * 4];
    printf("== A. non-packed types, GL_RGBA ==\n");
    /* UNSIGNED_BYTE / BYTE: all 256 values */
    for (int i = 0; i < 256; i++) { b[i] = (uint8_t)i; val[i] = i; }
    bits_ = 8;
    if (upload3(GL_UNSIGNED_BYTE, b, 256)) {
        check_float("UNSIGNED_BYTE", 256, m_u_div, "c/255.0f");
        check_float("UNSIGNED_BYTE", 256, m_u_mul, "c*(1.0f/255)");
        check_ints("UNSIGNED_BYTE", 256);
    }
    for (int i = 0; i < 256; i++) { ((int8_t *)b)[i] = (int8_t)(i - 128); val[i] = i - 128; }
    if (upload3(GL_BYTE, b, 256)) {
        check_float("BYTE", 256, m_s_old, "(2c+1)/255");
        check_float("BYTE", 256, m_s_mul, "c<=-127?-1:c*(1.0f/127)");
        check_float("BYTE", 256, m_s_div, "max(c/127.0f,-1)");
        check_ints("BYTE", 256);
        check_u8_int("BYTE", 256, i_b, "c<0?0:(c<<1)|(c>>6)");
        double cs[] = {-128, -127, -1, 0, 1, 63, 64, 100, 127};
        samples("BYTE", cs, 9, 256);
    }
    /* UNSIGNED_SHORT / SHORT: all 65536 values */
    bits_ = 16;
    for (int i = 0; i < 65536; i++) { ((uint16_t *)b)[i] = (uint16_t)i; val[i] = i; }
    if (upload3(GL_UNSIGNED_SHORT, b, 65536)) {
        check_float("UNSIGNED_SHORT", 65536, m_u_div, "c/65535.0f");
        check_float("UNSIGNED_SHORT", 65536, m_u_mul, "c*(1.0f/65535)");
        check_ints("UNSIGNED_SHORT", 65536);
        check_u8_int("UNSIGNED_SHORT", 65536, i_us, "(255c+32767)/65535");
    }
    for (int i = 0; i < 65536; i++) { ((int16_t *)b)[i] = (int16_t)(i - 32768); val[i] = i - 32768; }
    if (upload3(GL_SHORT, b, 65536)) {
        check_float("SHORT", 65536, m_s_old, "(2c+1)/65535");
        check_float("SHORT", 65536, m_s_mul, "c<=-32767?-1:c*(1.0f/32767)");
        check_float("SHORT", 65536, m_s_div, "max(c/32767.0f,-1)");
        check_ints("SHORT", 65536);
        check_u8_int("SHORT", 65536, i_s, "c<0?0:(255c+16383)/32767");
        double cs[] = {-32768, -32767, -1, 0, 1, 16384, 32767};
        samples("SHORT", cs, 7, 65536);
    }
    /* UNSIGNED_INT / INT: boundaries, near-ties of the 8-bit result, random */
    bits_ = 32;
    int n = 0;
    uint32_t us[] = {0, 1, 255, 256, 0x00808080, 0x7fffffff, 0x80000000, 0x80808080, 0xfefefefe, 0xffffff00, 0xfffffffe, 0xffffffff};
    for (unsigned j = 0; j < sizeof us / 4; j++) { ((uint32_t *)b)[n] = us[j]; val[n++] = us[j]; }
    for (uint32_t k = 0; k < 255; k += 17)
        for (int d = -300; d <= 300; d += 60) {
            /* 255c/(2^32-1) = c/16843009: ties at 16843009(k + 1/2) */
            uint32_t c = (uint32_t)(16843009.0 * (k + 0.5) + d);
            ((uint32_t *)b)[n] = c; val[n++] = c;
        }
    while (n < 4096) { uint32_t c = rnd(); ((uint32_t *)b)[n] = c; val[n++] = c; }
    if (upload3(GL_UNSIGNED_INT, b, n)) {
        check_float("UNSIGNED_INT", n, m_u_dbl, "(float)(c/(2^32-1) in double)");
        check_float("UNSIGNED_INT", n, m_u_mul, "(float)c*(1.0f/4294967295.0f)");
        check_ints("UNSIGNED_INT", n);
        check_u8_int("UNSIGNED_INT", n, i_ui, "(255c+2^31-1)/(2^32-1)");
        double cs[] = {1, 0x7fffffff, 0x80000000, 0xffffff00, 0xfffffffe, 0xffffffff};
        samples("UNSIGNED_INT", cs, 6, n);
    }
    n = 0;
    int32_t is[] = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, 0x40000000, 0x3fffffff, INT32_MAX, INT32_MAX - 64, 12345678};
    for (unsigned j = 0; j < sizeof is / 4; j++) { ((int32_t *)b)[n] = is[j]; val[n++] = is[j]; }
    while (n < 4096) { int32_t c = (int32_t)rnd(); ((int32_t *)b)[n] = c; val[n++] = c; }
    if (upload3(GL_INT, b, n)) {
        check_float("INT", n, m_s_old, "(2c+1)/(2^32-1)");
        check_float("INT", n, m_s_dbl, "max(c/(2^31-1),-1) in double");
        check_float("INT", n, m_s_mul, "c<=-max?-1:(float)c*(1.0f/2147483647.0f)");
        check_ints("INT", n);
        check_u8_int("INT", n, i_i, "c<0?0:(255c+2^30-1)/(2^31-1)");
        double cs[] = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, 0x40000000, INT32_MAX};
        samples("INT", cs, 7, n);
    }
    /* FLOAT: out of range values */
    float fs[] = {-1.5f, -0.0f, 0.25f, 0.5f, 1.0f / 3.0f, 1.5f, 0.001960784f, 0.5f / 255.0f};
    n = 8;
    memcpy(b, fs, sizeof fs);
    for (int i = 0; i < n; i++) val[i] = i;
    if (upload3(GL_FLOAT, b, n))
        for (int i = 0; i < n; i++)
            printf("  FLOAT %a: RGBA32F %a  RGBA8 %u  RGBA16 %u\n", fs[i], fl[i], u8[i], u16[i]);
}

/* ---- packed types ---- */
struct packed { GLenum type; const char *name; int bytes, ncomp, rev, bits[4]; };
static const struct packed P[] = {
    {GL_UNSIGNED_BYTE_3_3_2, "3_3_2", 1, 3, 0, {3, 3, 2}},
    {GL_UNSIGNED_BYTE_2_3_3_REV, "2_3_3_REV", 1, 3, 1, {3, 3, 2}},
    {GL_UNSIGNED_SHORT_5_6_5, "5_6_5", 2, 3, 0, {5, 6, 5}},
    {GL_UNSIGNED_SHORT_5_6_5_REV, "5_6_5_REV", 2, 3, 1, {5, 6, 5}},
    {GL_UNSIGNED_SHORT_4_4_4_4, "4_4_4_4", 2, 4, 0, {4, 4, 4, 4}},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, "4_4_4_4_REV", 2, 4, 1, {4, 4, 4, 4}},
    {GL_UNSIGNED_SHORT_5_5_5_1, "5_5_5_1", 2, 4, 0, {5, 5, 5, 1}},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, "1_5_5_5_REV", 2, 4, 1, {5, 5, 5, 1}},
    {GL_UNSIGNED_INT_8_8_8_8, "8_8_8_8", 4, 4, 0, {8, 8, 8, 8}},
    {GL_UNSIGNED_INT_8_8_8_8_REV, "8_8_8_8_REV", 4, 4, 1, {8, 8, 8, 8}},
    {GL_UNSIGNED_INT_10_10_10_2, "10_10_10_2", 4, 4, 0, {10, 10, 10, 2}},
    {GL_UNSIGNED_INT_2_10_10_10_REV, "2_10_10_10_REV", 4, 4, 1, {10, 10, 10, 2}},
};

/* Component k (first = 0) of packed value v: non-REV types put the first
 * component in the most significant bits (GL 1.5 tables 3.9-3.11). */
static unsigned field(const struct packed *p, uint32_t v, int k)
{
    int shift = 0;
    if (p->rev)
        for (int j = 0; j < k; j++) shift += p->bits[j];
    else
        for (int j = k + 1; j < p->ncomp; j++) shift += p->bits[j];
    return (v >> shift) & ((1u << p->bits[k]) - 1);
}

/* Mesa's EXTEND_NORMALIZED_INT / _mesa_unorm_to_unorm(x, n, 8). */
static unsigned mesa_unorm_to_8(unsigned x, int n)
{
    if (n < 8) return x * (255 / ((1u << n) - 1)) + ((8 % n) ? (x >> (n - 8 % n)) : 0);
    if (n == 8) return x;
    return (x * 255u + ((1u << (n - 1)) - 1)) / ((1u << n) - 1);
}

static void packed_types(void)
{
    static uint8_t data[65536 * 4];
    static float f[65536 * 4];
    static uint8_t b[65536 * 4];
    printf("== D. packed types ==\n");
    for (unsigned t = 0; t < sizeof P / sizeof P[0]; t++) {
        const struct packed *p = &P[t];
        int n = p->bytes == 1 ? 256 : 65536;
        uint32_t vals[65536];
        for (int i = 0; i < n; i++) {
            uint32_t v = p->bytes == 4 ? (i < 1024 ? (uint32_t)i * 0x00401004u : rnd()) : (uint32_t)i;
            if (p->bytes == 4 && i < 4) v = (uint32_t[]){0, 0xffffffffu, 0x12345678u, 0x80402010u}[i];
            vals[i] = v;
            if (p->bytes == 1) data[i] = (uint8_t)v;
            else if (p->bytes == 2) ((uint16_t *)data)[i] = (uint16_t)v;
            else ((uint32_t *)data)[i] = v;
        }
        GLenum fmts[2] = {p->ncomp == 3 ? GL_RGB : GL_RGBA, GL_BGRA};
        for (int fi = 0; fi < (p->ncomp == 3 ? 1 : 2); fi++) {
            GLenum fmt = fmts[fi];
            int w = n > 256 ? 256 : n, h = n / w;
            int missf = 0, missf2 = 0, miss8 = 0, miss8m = 0, shown = 0;
            if (!tex(GL_RGBA32F_ARB, w, h, fmt, p->type, data)) continue;
            get(GL_RGBA, GL_FLOAT, f);
            if (!tex(GL_RGBA8, w, h, fmt, p->type, data)) continue;
            get(GL_RGBA, GL_UNSIGNED_BYTE, b);
            for (int i = 0; i < n; i++) {
                for (int ch = 0; ch < 4; ch++) {
                    /* channel ch of RGBA comes from component k of the type */
                    int k = ch;
                    if (fmt == GL_BGRA && ch < 3) k = 2 - ch;
                    if (p->ncomp == 3 && ch == 3) k = -1;
                    unsigned c = k < 0 ? 1 : field(p, vals[i], k);
                    int nb = k < 0 ? 1 : p->bits[k];
                    float max = (float)((1u << nb) - 1);
                    float want = (float)c / max, want2 = (float)c * (1.0f / max);
                    float got = f[i * 4 + ch];
                    if (memcmp(&got, &want, 4)) missf++;
                    if (memcmp(&got, &want2, 4)) missf2++;
                    unsigned g8 = b[i * 4 + ch];
                    if (g8 != unorm8(want)) {
                        miss8++;
                        if (shown++ < 3)
                            printf("    v=0x%x ch %d c=%u/%d bits: RGBA8 %u, unorm8(c/max) %u, mesa_extend %u\n",
                                   vals[i], ch, c, nb, g8, unorm8(want), mesa_unorm_to_8(c, nb));
                    }
                    if (g8 != mesa_unorm_to_8(c, nb)) miss8m++;
                }
            }
            printf("  %-15s %-4s -> float: c/max misses %d, c*(1/max) misses %d; RGBA8: unorm8(c/max) misses %d, "
                   "Mesa unorm_to_unorm misses %d (of %d)\n",
                   p->name, fmt == GL_BGRA ? "BGRA" : fmt == GL_RGB ? "RGB" : "RGBA", missf, missf2, miss8, miss8m, n * 4);
        }
    }
}

static void formats(void)
{
    printf("== F. conversion to RGBA, UNSIGNED_BYTE element values 51 102 153 204 ==\n");
    const uint8_t d[4] = {51, 102, 153, 204};
    struct { GLenum f; const char *n; } F[] = {
        {GL_RED, "RED"}, {GL_GREEN, "GREEN"}, {GL_BLUE, "BLUE"}, {GL_ALPHA, "ALPHA"},
        {GL_LUMINANCE, "LUMINANCE"}, {GL_LUMINANCE_ALPHA, "LUMINANCE_ALPHA"},
        {GL_RGB, "RGB"}, {GL_BGR, "BGR"}, {GL_RGBA, "RGBA"}, {GL_BGRA, "BGRA"},
    };
    for (unsigned i = 0; i < sizeof F / sizeof F[0]; i++) {
        float f[4];
        uint8_t b[4];
        if (!tex(GL_RGBA32F_ARB, 1, 1, F[i].f, GL_UNSIGNED_BYTE, d)) continue;
        get(GL_RGBA, GL_FLOAT, f);
        tex(GL_RGBA8, 1, 1, F[i].f, GL_UNSIGNED_BYTE, d);
        get(GL_RGBA, GL_UNSIGNED_BYTE, b);
        printf("  %-16s float %g %g %g %g   RGBA8 %u %u %u %u\n", F[i].n, f[0], f[1], f[2], f[3], b[0], b[1], b[2], b[3]);
    }
}

static void depth(void)
{
    printf("== H. DEPTH_COMPONENT unpack: DEPTH_COMPONENT32F texture read as FLOAT, DEPTH_COMPONENT24 read as UNSIGNED_INT ==\n");
    struct { GLenum t; const char *n; int sz; double v[8]; } T[] = {
        {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 1, {0, 1, 128, 255}},
        {GL_BYTE, "BYTE", 1, {-128, -127, -1, 0, 1, 64, 127}},
        {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2, {0, 1, 32768, 65535}},
        {GL_SHORT, "SHORT", 2, {-32768, -1, 0, 1, 16384, 32767}},
        {GL_UNSIGNED_INT, "UNSIGNED_INT", 4, {0, 1, 0x80000000u, 0xffffff00u, 0xffffffffu, 0x40000040u}},
        {GL_INT, "INT", 4, {-2147483648.0, -1, 0, 1, 0x40000000, 2147483647}},
        {GL_FLOAT, "FLOAT", 4, {-0.5, 0.25, 0.5, 1.5, 0.1}},
    };
    for (unsigned i = 0; i < sizeof T / sizeof T[0]; i++) {
        uint8_t d[8 * 4];
        for (int j = 0; j < 8; j++) {
            double v = T[i].v[j];
            switch (T[i].t) {
            case GL_UNSIGNED_BYTE: d[j] = (uint8_t)v; break;
            case GL_BYTE: ((int8_t *)d)[j] = (int8_t)v; break;
            case GL_UNSIGNED_SHORT: ((uint16_t *)d)[j] = (uint16_t)v; break;
            case GL_SHORT: ((int16_t *)d)[j] = (int16_t)v; break;
            case GL_UNSIGNED_INT: ((uint32_t *)d)[j] = (uint32_t)v; break;
            case GL_INT: ((int32_t *)d)[j] = (int32_t)v; break;
            default: ((float *)d)[j] = (float)v;
            }
        }
        float f[8];
        uint32_t u[8];
        tex(GL_DEPTH_COMPONENT32F, 8, 1, GL_DEPTH_COMPONENT, T[i].t, d);
        get(GL_DEPTH_COMPONENT, GL_FLOAT, f);
        tex(GL_DEPTH_COMPONENT24, 8, 1, GL_DEPTH_COMPONENT, T[i].t, d);
        get(GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
        for (int j = 0; j < 8; j++) {
            if (j > 0 && T[i].v[j] == 0 && T[i].v[j - 1] >= 0 && j >= 4) break;
            printf("  %-14s %.0f%s: 32F %.9g (%a)  24 0x%08x\n", T[i].n, T[i].t == GL_FLOAT ? T[i].v[j] * 1000 : T[i].v[j],
                   T[i].t == GL_FLOAT ? "/1000" : "", f[j], f[j], u[j]);
        }
    }
}


/* Every BYTE/UBYTE/SHORT/USHORT value and 4096 random INT/UINT values into a
 * DEPTH_COMPONENT32F texture, read back as FLOAT, against Mesa's depth
 * macros (_mesa_unpack_depth_span: BYTE_TO_FLOATZ, SHORT_TO_FLOATZ, ...),
 * clamped to [0,1]. */
static float clamp01(float f) { return f < 0 ? 0 : f > 1 ? 1 : f; }
static float z_ub(double c) { return clamp01((float)c / 255.0f); }
static float z_ub2(double c) { return clamp01((float)c * (1.0f / 255.0f)); }
static float z_b(double c) { return clamp01(c == 0 ? 0.0f : (2.0f * (float)c + 1.0f) * (1.0f / 255.0f)); }
static float z_us(double c) { return clamp01((float)c * (1.0f / 65535.0f)); }
static float z_s(double c) { return clamp01(c == 0 ? 0.0f : (2.0f * (float)c + 1.0f) * (1.0f / 65535.0f)); }
static float z_ui(double c) { return clamp01((float)((uint32_t)c * (1.0 / 4294967295.0))); }
static float z_i(double c) { return clamp01((float)((2.0f * (float)(int32_t)c + 1.0f) * (1.0 / 4294967294.0))); }
static void depth_sweep(void)
{
    printf("== H2. DEPTH_COMPONENT32F from every value, against Mesa's depth macros ==\n");
    static uint8_t d[65536 * 4];
    static float f[65536];
    struct { GLenum t; const char *n; int count; float (*m)(double); const char *mn; } T[] = {
        {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 256, z_ub, "c/255.0f"},
        {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 256, z_ub2, "c*(1.0f/255)"},
        {GL_BYTE, "BYTE", 256, z_b, "c==0?0:(2c+1)*(1.0f/255)"},
        {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 65536, z_us, "c*(1.0f/65535)"},
        {GL_SHORT, "SHORT", 65536, z_s, "c==0?0:(2c+1)*(1.0f/65535)"},
        {GL_UNSIGNED_INT, "UNSIGNED_INT", 4096, z_ui, "(float)(c*(1.0/4294967295.0))"},
        {GL_INT, "INT", 4096, z_i, "(float)((2.0f*c+1.0f)*(1.0/4294967294.0))"},
    };
    for (unsigned t = 0; t < sizeof T / sizeof T[0]; t++) {
        int n = T[t].count;
        for (int i = 0; i < n; i++) {
            switch (T[t].t) {
            case GL_UNSIGNED_BYTE: d[i] = (uint8_t)i; val[i] = i; break;
            case GL_BYTE: ((int8_t *)d)[i] = (int8_t)(i - 128); val[i] = i - 128; break;
            case GL_UNSIGNED_SHORT: ((uint16_t *)d)[i] = (uint16_t)i; val[i] = i; break;
            case GL_SHORT: ((int16_t *)d)[i] = (int16_t)(i - 32768); val[i] = i - 32768; break;
            case GL_UNSIGNED_INT: { uint32_t c = i < 3 ? (uint32_t[]){0, 1, 0xffffffffu}[i] : rnd(); ((uint32_t *)d)[i] = c; val[i] = c; break; }
            default: { int32_t c = i < 4 ? (int32_t[]){0, 1, -1, INT32_MAX}[i] : (int32_t)rnd(); ((int32_t *)d)[i] = c; val[i] = c; }
            }
        }
        int w = n > 256 ? 256 : n;
        if (!tex(GL_DEPTH_COMPONENT32F, w, n / w, GL_DEPTH_COMPONENT, T[t].t, d)) continue;
        get(GL_DEPTH_COMPONENT, GL_FLOAT, f);
        int miss = 0, shown = 0;
        for (int i = 0; i < n; i++) {
            float want = T[t].m(val[i]);
            if (memcmp(&want, &f[i], 4)) {
                miss++;
                if (shown++ < 2) printf("    c=%.0f: got %a, model %a\n", val[i], f[i], want);
            }
        }
        printf("  %-14s %-42s misses %d/%d\n", T[t].n, T[t].mn, miss, n);
    }
}

int main(void)
{
    probe_init();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    printf("# GL_ARB_texture_float %s\n", ext && strstr(ext, "GL_ARB_texture_float") ? "yes" : "no");
    plain_types();
    packed_types();
    formats();
    depth();
    depth_sweep();
    return 0;
}
