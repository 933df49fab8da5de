/* pixel_pack.c - how Mesa (llvmpipe) packs pixels into client memory
 * (GL 1.5 §4.3.2) and unpacks index data (§3.6.4):
 *  J. glReadPixels of an RGBA8 framebuffer holding every byte value, in each
 *     type, against candidate formulas;
 *  E. GL_LUMINANCE readback (glReadPixels and glGetTexImage);
 *  K. depth readback types;
 *  G. stencil indices drawn with glDrawPixels from each type (FLOAT,
 *     signed, GL_BITMAP with and without LSB_FIRST) and read back in each type;
 *  L. glDrawPixels of packed 5-bit data (which rounding reaches the framebuffer).
 * Build: gcc -O1 pixel_pack.c -o /tmp/pixel_pack -lOSMesa -lm */
#include "probe.h"

static uint8_t img[256 * 4];

/* 64x4 pixels at the window origin; pixel i has R=i, G=255-i, B=7i, A=13i+5. */
static void fill(void)
{
    for (int i = 0; i < 256; i++) {
        img[4 * i] = (uint8_t)i;
        img[4 * i + 1] = (uint8_t)(255 - i);
        img[4 * i + 2] = (uint8_t)(7 * i);
        img[4 * i + 3] = (uint8_t)(13 * i + 5);
    }
    glRasterPos2i(0, 0);
    glDrawPixels(64, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    uint8_t back[256 * 4];
    glReadPixels(0, 0, 64, 4, GL_RGBA, GL_UNSIGNED_BYTE, back);
    printf("# framebuffer fill exact: %s (%s)\n", memcmp(back, img, sizeof back) ? "NO" : "yes", probe_err());
}

typedef long long (*model)(unsigned c);
static long long m_us(unsigned c) { return c * 257; }
static long long m_ui(unsigned c) { return (long long)c * 0x01010101; }
static long long m_b_mesa(unsigned c) { return (c * 127 + 127) / 255; }
static long long m_b_rne(unsigned c) { return (long long)rintf(c * (1.0f / 255) * 127.0f); }
static long long m_b_old(unsigned c) { return ((int)(255.0f * (c / 255.0f)) - 1) / 2; }
static long long m_s_mesa(unsigned c) { return (c * 32767 + 127) / 255; }
static long long m_s_old(unsigned c) { return ((int)(65535.0f * (c / 255.0f)) - 1) / 2; }
static long long m_i_mesa(unsigned c) { return (long long)c * 8421504 + (c >> 1); }
static long long m_i_f64(unsigned c) { return (long long)(2147483647.0 * (double)(c / 255.0f)); }

static long long elem(const uint8_t *p, GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_SHORT: return *(const uint16_t *)p;
    case GL_SHORT: return *(const int16_t *)p;
    case GL_UNSIGNED_INT: return *(const uint32_t *)p;
    case GL_INT: return *(const int32_t *)p;
    case GL_BYTE: return *(const int8_t *)p;
    default: return *p;
    }
}

static void read_type(GLenum type, const char *name, int size, model m, const char *mname)
{
    static uint8_t out[256 * 4 * 4];
    glReadPixels(0, 0, 64, 4, GL_RGBA, type, out);
    int miss = 0, shown = 0;
    for (int i = 0; i < 1024; i++) {
        long long got = elem(out + i * size, type), want = m(img[i]);
        if (got != want) {
            miss++;
            if (shown++ < 3) printf("    c=%u: got %lld, %s %lld\n", img[i], got, mname, want);
        }
    }
    printf("  RGBA %-14s %-34s misses %d/1024\n", name, mname, miss);
}

static void pack_types(void)
{
    printf("== J. glReadPixels(GL_RGBA, type) of every byte value ==\n");
    static float f[1024];
    glReadPixels(0, 0, 64, 4, GL_RGBA, GL_FLOAT, f);
    int m1 = 0, m2 = 0;
    for (int i = 0; i < 1024; i++) {
        float a = img[i] / 255.0f, b = img[i] * (1.0f / 255.0f);
        m1 += memcmp(&a, &f[i], 4) != 0;
        m2 += memcmp(&b, &f[i], 4) != 0;
    }
    printf("  RGBA FLOAT          c/255.0f misses %d/1024, c*(1.0f/255) misses %d/1024\n", m1, m2);
    read_type(GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2, m_us, "257c");
    read_type(GL_UNSIGNED_INT, "UNSIGNED_INT", 4, m_ui, "0x01010101c");
    read_type(GL_BYTE, "BYTE", 1, m_b_mesa, "(127c+127)/255");
    read_type(GL_BYTE, "BYTE", 1, m_b_rne, "rne(127c/255)");
    read_type(GL_BYTE, "BYTE", 1, m_b_old, "((255f)-1)/2");
    read_type(GL_SHORT, "SHORT", 2, m_s_mesa, "(32767c+127)/255");
    read_type(GL_SHORT, "SHORT", 2, m_s_old, "((65535f)-1)/2");
    read_type(GL_INT, "INT", 4, m_i_mesa, "8421504c+(c>>1)");
    read_type(GL_INT, "INT", 4, m_i_f64, "(int)(2147483647.0*f)");

    /* packed: per field, the 8-bit value c to n bits */
    struct { GLenum t; GLenum f; const char *n; int sz; int rev; int bits[4]; int nc; } P[] = {
        {GL_UNSIGNED_BYTE_3_3_2, GL_RGB, "3_3_2", 1, 0, {3, 3, 2}, 3},
        {GL_UNSIGNED_BYTE_2_3_3_REV, GL_RGB, "2_3_3_REV", 1, 1, {3, 3, 2}, 3},
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, "5_6_5", 2, 0, {5, 6, 5}, 3},
        {GL_UNSIGNED_SHORT_5_6_5_REV, GL_RGB, "5_6_5_REV", 2, 1, {5, 6, 5}, 3},
        {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, "4_4_4_4", 2, 0, {4, 4, 4, 4}, 4},
        {GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_BGRA, "4_4_4_4_REV BGRA", 2, 1, {4, 4, 4, 4}, 4},
        {GL_UNSIGNED_SHORT_5_5_5_1, GL_RGBA, "5_5_5_1", 2, 0, {5, 5, 5, 1}, 4},
        {GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_BGRA, "1_5_5_5_REV BGRA", 2, 1, {5, 5, 5, 1}, 4},
        {GL_UNSIGNED_INT_8_8_8_8, GL_RGBA, "8_8_8_8", 4, 0, {8, 8, 8, 8}, 4},
        {GL_UNSIGNED_INT_8_8_8_8_REV, GL_BGRA, "8_8_8_8_REV BGRA", 4, 1, {8, 8, 8, 8}, 4},
        {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, "10_10_10_2", 4, 0, {10, 10, 10, 2}, 4},
        {GL_UNSIGNED_INT_2_10_10_10_REV, GL_BGRA, "2_10_10_10_REV BGRA", 4, 1, {10, 10, 10, 2}, 4},
    };
    for (unsigned t = 0; t < sizeof P / sizeof P[0]; t++) {
        static uint8_t out[256 * 4];
        glReadPixels(0, 0, 64, 4, P[t].f, P[t].t, out);
        int mr = 0, mm = 0, mt = 0, shown = 0;
        for (int i = 0; i < 256; i++) {
            uint32_t v = P[t].sz == 1 ? out[i] : P[t].sz == 2 ? ((uint16_t *)out)[i] : ((uint32_t *)out)[i];
            for (int k = 0; k < P[t].nc; k++) {
                int shift = 0;
                if (P[t].rev) for (int j = 0; j < k; j++) shift += P[t].bits[j];
                else for (int j = k + 1; j < P[t].nc; j++) shift += P[t].bits[j];
                int n = P[t].bits[k];
                unsigned got = (v >> shift) & ((1u << n) - 1);
                int ch = (P[t].f == GL_BGRA && k < 3) ? 2 - k : k;
                unsigned c = img[4 * i + ch], max = (1u << n) - 1;
                unsigned rne = (unsigned)rintf(c * (1.0f / 255) * (float)max);
                unsigned mesa = n >= 8 ? (n == 8 ? c : c * (max / 255) + (c >> (8 - n % 8))) : (c * max + 127) / 255;
                unsigned trunc = n <= 8 ? c >> (8 - n) : mesa;
                mr += got != rne;
                mm += got != mesa;
                mt += got != trunc;
                if (got != rne && shown++ < 3) printf("    c=%u -> %d bits: got %u, rne %u, (c*max+127)/255 %u\n", c, n, got, rne, mesa);
            }
        }
        printf("  %-20s rne(c/255*max) misses %d, Mesa unorm_to_unorm misses %d, c>>(8-n) misses %d\n", P[t].n, mr, mm, mt);
    }
}

static void luminance(void)
{
    printf("== E. GL_LUMINANCE readback ==\n");
    glClearColor(10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 40 / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 0, 1, 1);
    glClearColor(200 / 255.0f, 100 / 255.0f, 50 / 255.0f, 250 / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    uint8_t b[8];
    float f[4];
    uint16_t s[4];
    glReadPixels(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
    printf("  glReadPixels L  UB of (10,20,30,40),(200,100,50,250): %u %u\n", b[0], b[1]);
    glReadPixels(0, 0, 2, 1, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, b);
    printf("  glReadPixels LA UB: %u %u  %u %u\n", b[0], b[1], b[2], b[3]);
    glReadPixels(0, 0, 2, 1, GL_LUMINANCE, GL_FLOAT, f);
    printf("  glReadPixels L  FLOAT: %.9g (60/255 = %.9g) %.9g\n", f[0], 60 / 255.0f, f[1]);
    glReadPixels(0, 0, 2, 1, GL_LUMINANCE, GL_UNSIGNED_SHORT, s);
    printf("  glReadPixels L  US: %u %u\n", s[0], s[1]);
    const uint8_t t[8] = {10, 20, 30, 40, 200, 100, 50, 250};
    tex(GL_RGBA8, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, t);
    get(GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
    printf("  glGetTexImage(RGBA8 texture) L UB: %u %u\n", b[0], b[1]);
    get(GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, b);
    printf("  glGetTexImage(RGBA8 texture) LA UB: %u %u %u %u\n", b[0], b[1], b[2], b[3]);
    get(GL_LUMINANCE, GL_FLOAT, f);
    printf("  glGetTexImage(RGBA8 texture) L FLOAT: %.9g %.9g\n", f[0], f[1]);
    const uint8_t l[2] = {100, 250};
    tex(GL_LUMINANCE8, 2, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
    get(GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
    printf("  glGetTexImage(LUMINANCE8 texture) L UB: %u %u\n", b[0], b[1]);
    get(GL_RGBA, GL_UNSIGNED_BYTE, b);
    printf("  glGetTexImage(LUMINANCE8 texture) RGBA UB: %u %u %u %u\n", b[0], b[1], b[2], b[3]);
}

static void depth_read(void)
{
    printf("== K. depth readback types ==\n");
    double zs[5] = {0.25, 0.5, 1.0 / 3.0, 0.75, 1.0};
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < 5; i++) {
        glScissor(i, 0, 1, 1);
        glClearDepth(zs[i]);
        glClear(GL_DEPTH_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    GLenum ts[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
    const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "UNSIGNED_INT", "INT", "FLOAT"};
    int sz[] = {1, 1, 2, 2, 4, 4, 4};
    for (int t = 0; t < 7; t++) {
        uint8_t out[5 * 4];
        glReadPixels(0, 0, 5, 1, GL_DEPTH_COMPONENT, ts[t], out);
        printf("  %-14s:", tn[t]);
        for (int i = 0; i < 5; i++) {
            if (ts[t] == GL_FLOAT) printf(" %a", ((float *)out)[i]);
            else printf(" 0x%llx", (unsigned long long)elem(out + i * sz[t], ts[t]) & (sz[t] == 4 ? 0xffffffffull : sz[t] == 2 ? 0xffff : 0xff));
        }
        printf("  (%s)\n", probe_err());
    }
}

static void stencil(void)
{
    printf("== G. stencil indices: glDrawPixels(GL_STENCIL_INDEX, type) then read as UNSIGNED_BYTE ==\n");
    glRasterPos2i(0, 0);
    float fs[8] = {0.0f, 1.4f, 1.5f, 1.6f, 2.5f, -1.0f, 255.9f, 300.0f};
    int8_t bs[8] = {-1, -128, 5, 127, -2, 0, 1, 2};
    int16_t ss[8] = {-1, 263, 0x1234, -32768, 255, 256, 0, 1};
    int32_t is[8] = {-1, 0x12345678, 0x100, 0x1ff, INT32_MIN, 0, 1, 2};
    uint32_t us[8] = {0xffffffffu, 0x12345678u, 0x100, 0x1ff, 0x80000000u, 0, 1, 2};
    struct { GLenum t; const void *d; const char *n; } T[] = {
        {GL_FLOAT, fs, "FLOAT 0 1.4 1.5 1.6 2.5 -1 255.9 300"},
        {GL_BYTE, bs, "BYTE -1 -128 5 127 -2 0 1 2"},
        {GL_SHORT, ss, "SHORT -1 263 0x1234 -32768 255 256 0 1"},
        {GL_INT, is, "INT -1 0x12345678 0x100 0x1ff INT_MIN 0 1 2"},
        {GL_UNSIGNED_INT, us, "UINT 0xffffffff 0x12345678 0x100 0x1ff 0x80000000 0 1 2"},
    };
    uint8_t out[16];
    for (unsigned i = 0; i < sizeof T / sizeof T[0]; i++) {
        glClearStencil(0x77);
        glClear(GL_STENCIL_BUFFER_BIT);
        glDrawPixels(8, 1, GL_STENCIL_INDEX, T[i].t, T[i].d);
        const char *e = probe_err();
        glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, out);
        printf("  %-50s -> %u %u %u %u %u %u %u %u (%s)\n", T[i].n, out[0], out[1], out[2], out[3], out[4], out[5], out[6], out[7], e);
    }
    /* GL_BITMAP data: glDrawPixels(GL_STENCIL_INDEX, GL_BITMAP) hangs this
     * Mesa (an endless "Unsupported format/type" loop), so the bit order is
     * measured with glBitmap, unpacked by the same rules (GL 1.5 §3.7).
     * Bytes 0xA5 = 10100101, 0x0F. */
    const uint8_t bm[2] = {0xA5, 0x0F};
    glColor4f(1, 1, 1, 1);
    for (int lsb = 0; lsb < 2; lsb++)
        for (int skip = 0; skip < 4; skip += 3) {
            glPixelStorei(GL_UNPACK_LSB_FIRST, lsb);
            glPixelStorei(GL_UNPACK_SKIP_PIXELS, skip);
            glClearColor(0, 0, 0, 0);
            glClear(GL_COLOR_BUFFER_BIT);
            glRasterPos2i(0, 0);
            glBitmap(12, 1, 0, 0, 0, 0, bm);
            const char *e = probe_err();
            uint8_t px[12 * 4];
            glReadPixels(0, 0, 12, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            printf("  glBitmap 0xA5 0x0F lsb_first=%d skip_pixels=%d -> ", lsb, skip);
            for (int k = 0; k < 12; k++) printf("%u", px[4 * k] ? 1 : 0);
            printf(" (%s)\n", e);
        }
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

    printf("== G2. stencil 200 and 5 read back in each type ==\n");
    glClearStencil(200);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(1, 0, 1, 1);
    glClearStencil(5);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    /* (GL_BITMAP readback is not tried: see above) */
    GLenum ts[] = {GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT};
    const char *tn[] = {"BYTE", "SHORT", "UNSIGNED_SHORT", "INT", "UNSIGNED_INT", "FLOAT"};
    int sz[] = {1, 2, 2, 4, 4, 4};
    for (int t = 0; t < 6; t++) {
        uint8_t o[8] = {0xee, 0xee, 0xee, 0xee, 0xee, 0xee, 0xee, 0xee};
        glReadPixels(0, 0, 2, 1, GL_STENCIL_INDEX, ts[t], o);
        const char *e = probe_err();
        if (ts[t] == GL_FLOAT) printf("  %-14s: %g %g (%s)\n", tn[t], ((float *)o)[0], ((float *)o)[1], e);
        else printf("  %-14s: %lld %lld (%s) bytes %02x %02x\n", tn[t], elem(o, ts[t]), elem(o + sz[t], ts[t]), e, o[0], o[1]);
    }
}

static void draw_packed(void)
{
    printf("== L. glDrawPixels(GL_RGB, 5_6_5) of every 5-bit red value, read back UB ==\n");
    uint16_t px[64];
    for (int i = 0; i < 64; i++) px[i] = (uint16_t)(((i & 31) << 11) | (i << 5) | (31 - (i & 31)));
    glRasterPos2i(0, 0);
    glDrawPixels(64, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, px);
    uint8_t out[64 * 4];
    glReadPixels(0, 0, 64, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    int rep = 0, rnd_ = 0;
    for (int i = 0; i < 64; i++) {
        unsigned r = i & 31, g = i;
        unsigned rr = (r << 3) | (r >> 2), gr = (g << 2) | (g >> 4);
        unsigned rn = unorm8(r * (1.0f / 31)), gn = unorm8(g * (1.0f / 63));
        rep += out[4 * i] == rr && out[4 * i + 1] == gr;
        rnd_ += out[4 * i] == rn && out[4 * i + 1] == gn;
    }
    printf("  bit replication matches %d/64 pixels, unorm8(c/max) %d/64 (r=3: %u)\n", rep, rnd_, out[12]);
    printf("  glDrawPixels(BYTE) c=64 -> ");
    int8_t sb[4] = {64, 1, -5, 127};
    glDrawPixels(1, 1, GL_RGBA, GL_BYTE, sb);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    printf("%u %u %u %u\n", out[0], out[1], out[2], out[3]);
    uint32_t ui[4] = {2147483647u, 294752657u, 581083870u, 0xffffffffu};
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_INT, ui);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    printf("  glDrawPixels(UNSIGNED_INT) 2147483647 294752657 581083870 0xffffffff -> %u %u %u %u\n", out[0], out[1], out[2], out[3]);
}


/* Luminance readback of every fill pixel, against L = min((R+G)+B, 1) in
 * float with R = r*(1/255), then the float conversion of each type. */
static void luminance_sweep(void)
{
    printf("== E2. glReadPixels(GL_LUMINANCE) of 256 pixels, per type ==\n");
    /* R + G + B from 0 to 317: some sums clamp to 1 */
    for (int i = 0; i < 256; i++) {
        img[4 * i] = (uint8_t)(i / 2);
        img[4 * i + 1] = (uint8_t)((i * 37) & 127);
        img[4 * i + 2] = (uint8_t)((i * 11) & 63);
        img[4 * i + 3] = (uint8_t)i;
    }
    glRasterPos2i(0, 0);
    glDrawPixels(64, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    static uint8_t out[256 * 4];
    float lum[256];
    for (int i = 0; i < 256; i++) {
        float r = img[4 * i] * (1.0f / 255), g = img[4 * i + 1] * (1.0f / 255), b = img[4 * i + 2] * (1.0f / 255);
        float l = (r + g) + b;
        lum[i] = l > 1.0f ? 1.0f : l;
    }
    glReadPixels(0, 0, 64, 4, GL_LUMINANCE, GL_FLOAT, out);
    int m = 0;
    for (int i = 0; i < 256; i++) m += memcmp(&((float *)out)[i], &lum[i], 4) != 0;
    printf("  FLOAT: min((R+G)+B,1) misses %d/256\n", m);
    struct { GLenum t; const char *n; int sz; double max; int sgn; } T[] = {
        {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 1, 255, 0}, {GL_BYTE, "BYTE", 1, 127, 1},
        {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2, 65535, 0}, {GL_SHORT, "SHORT", 2, 32767, 1},
        {GL_UNSIGNED_INT, "UNSIGNED_INT", 4, 4294967295.0, 0}, {GL_INT, "INT", 4, 2147483647.0, 1},
    };
    for (unsigned t = 0; t < sizeof T / sizeof T[0]; t++) {
        glReadPixels(0, 0, 64, 4, GL_LUMINANCE, T[t].t, out);
        int mf = 0, md = 0, shown = 0;
        for (int i = 0; i < 256; i++) {
            long long got = elem(out + i * T[t].sz, T[t].t);
            if (T[t].t == GL_UNSIGNED_INT) got &= 0xffffffffll;
            long long wf = (long long)rintf(lum[i] * (float)T[t].max);  /* f32 product */
            long long wd = (long long)rint(lum[i] * T[t].max);          /* f64 product */
            mf += got != wf;
            md += got != wd;
            if (got != wf && shown++ < 2) printf("    L=%a: got %lld, rne(f32 L*max) %lld, rne(f64) %lld\n", lum[i], got, wf, wd);
        }
        printf("  %-14s rne(L*max in f32) misses %d/256, in f64 misses %d/256\n", T[t].n, mf, md);
    }
}

/* Depth readback of 256 cleared depths in each type against Mesa's macros. */
static void depth_sweep(void)
{
    /* models: UNSIGNED_BYTE (GLint)(f*255.0f) (alternative z24>>16); BYTE
     * ((GLint)(255.0f*f)-1)/2; UNSIGNED_SHORT rne(f*65535.0f) (alternative
     * (65535 z24 + 2^23-1) / (2^24-1)); SHORT ((GLint)(65535.0f*f)-1)/2;
     * INT (GLint)(2147483647.0*f); FLOAT f = (float)(z24/16777215.0). */
    printf("== K2. depth readback of 256 depths ==\n");
    glEnable(GL_SCISSOR_TEST);
    for (int i = 0; i < 256; i++) {
        glScissor(i % 64, i / 64, 1, 1);
        glClearDepth(i < 4 ? (double[]){0.0, 1.0, 0.5, 0.25}[i] : (rnd() & 0xffffff) / 16777216.0);
        glClear(GL_DEPTH_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    static uint32_t ui[256];
    static uint8_t out[256 * 4];
    glReadPixels(0, 0, 64, 4, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    int bad = 0;
    for (int i = 0; i < 256; i++) bad += (ui[i] & 0xff) != (ui[i] >> 24);
    printf("  UNSIGNED_INT = (z24 << 8) | (z24 >> 16): misses %d/256\n", bad);
    GLenum ts[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_INT, GL_FLOAT};
    const char *tn[] = {"UNSIGNED_BYTE", "BYTE", "UNSIGNED_SHORT", "SHORT", "INT", "FLOAT"};
    int sz[] = {1, 1, 2, 2, 4, 4};
    for (int t = 0; t < 6; t++) {
        glReadPixels(0, 0, 64, 4, GL_DEPTH_COMPONENT, ts[t], out);
        int m1 = 0, m2 = 0, shown = 0;
        for (int i = 0; i < 256; i++) {
            uint32_t z = ui[i] >> 8;
            float f = (float)(z / 16777215.0);
            long long got = elem(out + i * sz[t], ts[t]), a = 0, b = 0;
            switch (ts[t]) {
            case GL_UNSIGNED_BYTE: a = (uint8_t)(int)(f * 255.0f); b = z >> 16; break;
            case GL_BYTE: a = ((int)(255.0f * f) - 1) / 2; b = a; break;
            case GL_UNSIGNED_SHORT: a = (long long)rintf(f * 65535.0f); b = ((uint64_t)z * 65535 + 8388607) / 16777215; break;
            case GL_SHORT: a = ((int)(65535.0f * f) - 1) / 2; b = a; break;
            case GL_INT: a = (int)(2147483647.0 * f); b = a; break;
            default: {
                float g = ((float *)out)[i];
                got = memcmp(&g, &f, 4) != 0;
                a = b = 0;
            }
            }
            m1 += got != a;
            m2 += got != b;
            if (got != a && shown++ < 2) printf("    z24=0x%06x: got %lld, model %lld\n", z, got, a);
        }
        printf("  %-14s Mesa macro model misses %d/256, alternative misses %d/256\n", tn[t], m1, m2);
    }
}

/* Float source: an RGBA32F texture holding floats in [0,1] read back in each
 * type (glGetTexImage): Mesa's float -> integer conversions. */
static void float_source(void)
{
    printf("== M. glGetTexImage of an RGBA32F texture (values in [0,1]) per type ==\n");
    static float v[4096];
    for (int i = 0; i < 4096; i++) {
        if (i < 1024) v[i] = (i % 256 + ((i / 256) - 1.5f) * 0.5f) / 255.0f; /* near k/255 ties */
        else v[i] = (rnd() & 0xffffff) / 16777215.0f;
        if (v[i] < 0) v[i] = 0;
        if (v[i] > 1) v[i] = 1;
    }
    tex(GL_RGBA32F_ARB, 64, 16, GL_RGBA, GL_FLOAT, v);
    static uint8_t out[4096 * 4];
    struct { GLenum t; const char *n; int sz; double max; } T[] = {
        {GL_UNSIGNED_BYTE, "UNSIGNED_BYTE", 1, 255}, {GL_BYTE, "BYTE", 1, 127},
        {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2, 65535}, {GL_SHORT, "SHORT", 2, 32767},
        {GL_UNSIGNED_INT, "UNSIGNED_INT", 4, 4294967295.0}, {GL_INT, "INT", 4, 2147483647.0},
    };
    for (unsigned t = 0; t < sizeof T / sizeof T[0]; t++) {
        get(GL_RGBA, T[t].t, out);
        int mf = 0, md = 0, mt = 0, shown = 0;
        for (int i = 0; i < 4096; i++) {
            long long got = elem(out + i * T[t].sz, T[t].t);
            if (T[t].t == GL_UNSIGNED_INT) got &= 0xffffffffll;
            long long wf = (long long)rintf(v[i] * (float)T[t].max);
            long long wd = (long long)rint(v[i] * T[t].max);
            long long wt = (long long)(v[i] * T[t].max);
            mf += got != wf;
            md += got != wd;
            mt += got != wt;
            if (got != wf && shown++ < 2) printf("    f=%a: got %lld, rne(f32 f*max) %lld, rne(f64) %lld\n", v[i], got, wf, wd);
        }
        printf("  %-14s rne(f*max in f32) misses %d, in f64 misses %d, trunc(f64) misses %d (of 4096)\n", T[t].n, mf, md, mt);
    }
    /* packed types from float */
    struct { GLenum t; GLenum f; const char *n; int sz; int rev; int bits[4]; } P[] = {
        {GL_UNSIGNED_SHORT_5_6_5, GL_RGB, "5_6_5", 2, 0, {5, 6, 5, 0}},
        {GL_UNSIGNED_INT_10_10_10_2, GL_RGBA, "10_10_10_2", 4, 0, {10, 10, 10, 2}},
        {GL_UNSIGNED_SHORT_4_4_4_4, GL_RGBA, "4_4_4_4", 2, 0, {4, 4, 4, 4}},
    };
    for (int p = 0; p < 3; p++) {
        glGetTexImage(GL_TEXTURE_2D, 0, P[p].f, P[p].t, out);
        int nc = P[p].f == GL_RGB ? 3 : 4, m = 0;
        for (int i = 0; i < 1024; i++) {
            uint32_t w = P[p].sz == 2 ? ((uint16_t *)out)[i] : ((uint32_t *)out)[i];
            int shift = 0;
            for (int k = nc - 1; k >= 0; k--) {
                unsigned max = (1u << P[p].bits[k]) - 1;
                unsigned got = (w >> shift) & max;
                shift += P[p].bits[k];
                unsigned want = (unsigned)rintf(v[4 * i + k] * (float)max);
                m += got != want;
            }
        }
        printf("  %-14s rne(f*max in f32) misses %d/%d\n", P[p].n, m, 1024 * nc);
    }
}

/* GL_LUMINANCE_ALPHA readback: is A converted like RGBA (integer) or through
 * float like L? And glGetTexImage(GL_LUMINANCE) of an RGBA8 texture (L = R):
 * integer or float path? Every byte value, each type. */
static void luminance_alpha(void)
{
    printf("== E3. LUMINANCE_ALPHA alpha (glReadPixels) and L of glGetTexImage, every byte ==\n");
    for (int i = 0; i < 256; i++) {
        img[4 * i] = (uint8_t)i; img[4 * i + 1] = 0; img[4 * i + 2] = 0; img[4 * i + 3] = (uint8_t)i;
    }
    glRasterPos2i(0, 0);
    glDrawPixels(64, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    tex(GL_RGBA8, 64, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
    struct { GLenum t; const char *n; int sz; model integer; double max; } T[] = {
        {GL_BYTE, "BYTE", 1, m_b_mesa, 127}, {GL_SHORT, "SHORT", 2, m_s_mesa, 32767},
        {GL_UNSIGNED_SHORT, "UNSIGNED_SHORT", 2, m_us, 65535},
        {GL_UNSIGNED_INT, "UNSIGNED_INT", 4, m_ui, 4294967295.0}, {GL_INT, "INT", 4, m_i_mesa, 2147483647.0},
    };
    static uint8_t out[256 * 2 * 4];
    for (unsigned t = 0; t < sizeof T / sizeof T[0]; t++) {
        for (int which = 0; which < 3; which++) {
            if (which == 0) glReadPixels(0, 0, 64, 4, GL_LUMINANCE_ALPHA, T[t].t, out);
            else get(which == 1 ? GL_LUMINANCE : GL_LUMINANCE_ALPHA, T[t].t, out);
            int stride = which == 1 ? 1 : 2, off = which == 0 ? 1 : 0;
            int mi = 0, mf = 0;
            for (int i = 0; i < 256; i++) {
                long long got = elem(out + (i * stride + off) * T[t].sz, T[t].t);
                if (T[t].t == GL_UNSIGNED_INT) got &= 0xffffffffll;
                float f = i * (1.0f / 255);
                long long wf = (long long)rintf(f * (float)T[t].max);
                if (wf > (long long)T[t].max) wf = 0; /* Mesa's overflow at 1.0 for 32-bit types */
                if (T[t].t == GL_INT && i == 255) wf = -2147483648ll;
                mi += got != T[t].integer(i);
                mf += got != wf;
            }
            printf("  %-38s %-14s integer path misses %d/256, float path misses %d/256\n",
                   which == 0 ? "glReadPixels LUMINANCE_ALPHA, A" : which == 1 ? "glGetTexImage LUMINANCE, L" : "glGetTexImage LUMINANCE_ALPHA, L",
                   T[t].n, mi, mf);
        }
    }
}

int main(void)
{
    setvbuf(stdout, NULL, _IONBF, 0);
    probe_init();
    fill();
    pack_types();
    luminance();
    depth_read();
    stencil();
    draw_packed();
    luminance_sweep();
    depth_sweep();
    float_source();
    luminance_alpha();
    return 0;
}
