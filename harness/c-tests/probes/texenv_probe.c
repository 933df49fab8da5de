/* texenv_probe.c - measures the texture environment arithmetic of the system
 * libOSMesa (llvmpipe) for softgl's src/texture/env.rs.
 *
 * Build and run (not part of any test run; it needs the system OSMesa):
 *   gcc -O1 -Wall texenv_probe.c -o /tmp/texenv_probe -lOSMesa -lm
 *   /tmp/texenv_probe [N] > out.txt       (N vectors per setup, default 4096)
 *
 * Every setup draws a 64x64 grid of one-pixel GL_QUADS. Pixel i has its own
 * primary colour (glColor4ub) and samples texel i of a 64x64 GL_NEAREST
 * texture on each enabled unit (texture coordinates at the texel centre), so
 * each pixel is one independent "1x1 texture, one fragment" experiment. The
 * texture images are uploaded as GL_RGBA/GL_UNSIGNED_BYTE with the base
 * format as internalformat. Output, one item per line:
 *
 *   cfg <name>
 *   unit <u> <base internalformat, hex; 0 = unit disabled>
 *   env <u> <target hex> <pname hex> <v0> [<v1> <v2> <v3>]  (glTexEnvfv values)
 *   v <colour> <texel unit 0> <texel unit 1> <result>   (RGBA bytes, 8 hex digits)
 *   end
 *
 * followed by a few "note" lines on state queries and errors. softgl's unit
 * tests read a cut-down copy of this output (src/texture/testdata/). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64
#define N (W * H)

static unsigned char fb[W * H * 4], rb[W * H * 4];
static unsigned char col[N][4], tex[2][N][4];
static int nprint = N;

static unsigned lcg_state = 12345;
static unsigned lcg(void)
{
    lcg_state = lcg_state * 1103515245u + 12345u;
    return lcg_state >> 8;
}
/* A byte: a quarter of them from the usual edge values. */
static unsigned char rbyte(void)
{
    static const unsigned char special[] = {0, 1, 127, 128, 254, 255};
    unsigned r = lcg();
    if ((r & 3) == 0) return special[(r >> 2) % 6];
    return (r >> 4) & 255;
}

/* ---- setup description ---- */
typedef struct { GLenum target, pname; int n; float v[4]; } Param;
typedef struct { GLenum base; int nparam; Param p[24]; } Unit;
static Unit units[2];
static const char *cfg_name;

static void cfg(const char *name)
{
    cfg_name = name;
    memset(units, 0, sizeof units);
}
static void unit(int u, GLenum base) { units[u].base = base; }
static void envf(int u, GLenum pname, float v)
{
    Param *p = &units[u].p[units[u].nparam++];
    p->target = GL_TEXTURE_ENV; p->pname = pname; p->n = 1; p->v[0] = v;
}
static void enve(int u, GLenum pname, GLenum v) { envf(u, pname, (float)v); }
static void envc(int u, float r, float g, float b, float a)
{
    Param *p = &units[u].p[units[u].nparam++];
    p->target = GL_TEXTURE_ENV; p->pname = GL_TEXTURE_ENV_COLOR; p->n = 4;
    p->v[0] = r; p->v[1] = g; p->v[2] = b; p->v[3] = a;
}

static GLuint texname[2];

static void draw_and_print(void)
{
    printf("cfg %s\n", cfg_name);
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_2D);
        /* Defaults again, then the setup's parameters. */
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
        const GLenum srcdef[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
        for (int i = 0; i < 3; i++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + i, srcdef[i]);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + i, srcdef[i]);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, i < 2 ? GL_SRC_COLOR : GL_SRC_ALPHA);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, GL_SRC_ALPHA);
        }
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
        const float zero[4] = {0, 0, 0, 0};
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, zero);

        printf("unit %d %x\n", u, units[u].base);
        for (int k = 0; k < units[u].nparam; k++) {
            Param *p = &units[u].p[k];
            glTexEnvfv(p->target, p->pname, p->v);
            printf("env %d %x %x", u, p->target, p->pname);
            for (int j = 0; j < p->n; j++) printf(" %.9g", p->v[j]);
            printf("\n");
        }
        /* The texture is bound even when the unit is disabled. */
        glBindTexture(GL_TEXTURE_2D, texname[u]);
        GLenum base = units[u].base ? units[u].base : GL_RGBA;
        glTexImage2D(GL_TEXTURE_2D, 0, base, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex[u]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        if (units[u].base) glEnable(GL_TEXTURE_2D);
    }
    if (glGetError() != GL_NO_ERROR) printf("note GL error in setup %s\n", cfg_name);

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int i = 0; i < N; i++) {
        int x = i % W, y = i / W;
        float s = (x + 0.5f) / W, t = (y + 0.5f) / H;
        glColor4ub(col[i][0], col[i][1], col[i][2], col[i][3]);
        glMultiTexCoord2f(GL_TEXTURE0, s, t);
        glMultiTexCoord2f(GL_TEXTURE1, s, t);
        glVertex2f(x, y);
        glVertex2f(x + 1, y);
        glVertex2f(x + 1, y + 1);
        glVertex2f(x, y + 1);
    }
    glEnd();
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rb);
    for (int i = 0; i < nprint; i++) {
        const unsigned char *c = col[i], *t0 = tex[0][i], *t1 = tex[1][i], *o = &rb[i * 4];
        printf("v %02x%02x%02x%02x %02x%02x%02x%02x %02x%02x%02x%02x %02x%02x%02x%02x\n",
               c[0], c[1], c[2], c[3], t0[0], t0[1], t0[2], t0[3], t1[0], t1[1], t1[2], t1[3],
               o[0], o[1], o[2], o[3]);
    }
    printf("end\n");
}

static const GLenum bases[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
static const char *base_names[6] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA"};

/* Table 3.22/3.23: every classic mode on every base format. */
static void classic_modes(void)
{
    const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    const char *mode_names[5] = {"REPLACE", "MODULATE", "DECAL", "BLEND", "ADD"};
    char name[64];
    for (int m = 0; m < 5; m++)
        for (int b = 0; b < 6; b++) {
            snprintf(name, sizeof name, "%s_%s", mode_names[m], base_names[b]);
            cfg(name);
            unit(0, bases[b]);
            enve(0, GL_TEXTURE_ENV_MODE, modes[m]);
            envc(0, 0.2f, 0.6f, 0.9f, 0.4f);
            draw_and_print();
        }
    /* BLEND with an env colour of exact k/255 values. */
    cfg("BLEND_RGBA_colour_k255");
    unit(0, GL_RGBA);
    enve(0, GL_TEXTURE_ENV_MODE, GL_BLEND);
    envc(0, 51 / 255.0f, 200 / 255.0f, 1.0f, 128 / 255.0f);
    draw_and_print();
    cfg("BLEND_INTENSITY_colour_k255");
    unit(0, GL_INTENSITY);
    enve(0, GL_TEXTURE_ENV_MODE, GL_BLEND);
    envc(0, 51 / 255.0f, 200 / 255.0f, 1.0f, 128 / 255.0f);
    draw_and_print();
}

/* One COMBINE setup on unit 0. */
static void comb(const char *name, GLenum base, GLenum frgb, GLenum falpha,
                 const GLenum src_rgb[3], const GLenum op_rgb[3],
                 const GLenum src_a[3], const GLenum op_a[3], float rgb_scale, float a_scale)
{
    cfg(name);
    unit(0, base);
    enve(0, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(0, GL_COMBINE_RGB, frgb);
    enve(0, GL_COMBINE_ALPHA, falpha);
    for (int i = 0; i < 3; i++) {
        enve(0, GL_SOURCE0_RGB + i, src_rgb[i]);
        enve(0, GL_OPERAND0_RGB + i, op_rgb[i]);
        enve(0, GL_SOURCE0_ALPHA + i, src_a[i]);
        enve(0, GL_OPERAND0_ALPHA + i, op_a[i]);
    }
    envf(0, GL_RGB_SCALE, rgb_scale);
    envf(0, GL_ALPHA_SCALE, a_scale);
    envc(0, 0.3f, 100 / 255.0f, 0.75f, 0.55f);
    draw_and_print();
}

static void combine_modes(void)
{
    const GLenum T = GL_TEXTURE, P = GL_PREVIOUS, C = GL_CONSTANT, F = GL_PRIMARY_COLOR;
    const GLenum SC = GL_SRC_COLOR, OMC = GL_ONE_MINUS_SRC_COLOR, SA = GL_SRC_ALPHA,
                 OMA = GL_ONE_MINUS_SRC_ALPHA;
    const GLenum s_tpc[3] = {T, P, C}, s_tfc[3] = {T, F, C}, s_cft[3] = {C, F, T},
                 s_ftc[3] = {F, T, C}, s_ptf[3] = {P, T, F};
    const GLenum o_cc_a[3] = {SC, SC, SA}, o_omc[3] = {OMC, SC, OMA}, o_alpha[3] = {SA, OMA, SA},
                 o_mix[3] = {SA, OMC, SC};
    const GLenum a_def[3] = {SA, SA, SA}, a_om[3] = {OMA, SA, OMA};

    comb("COMBINE_REPLACE", GL_RGBA, GL_REPLACE, GL_REPLACE, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_REPLACE_omc_x2", GL_RGBA, GL_REPLACE, GL_REPLACE, s_tpc, o_omc, s_tpc, a_om, 2, 4);
    comb("COMBINE_MODULATE", GL_RGBA, GL_MODULATE, GL_MODULATE, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_MODULATE_x2_x4", GL_RGBA, GL_MODULATE, GL_MODULATE, s_tfc, o_cc_a, s_tfc, a_def, 2, 4);
    comb("COMBINE_MODULATE_alpha_ops", GL_RGBA, GL_MODULATE, GL_MODULATE, s_cft, o_alpha, s_cft, a_om, 1, 2);
    comb("COMBINE_ADD", GL_RGBA, GL_ADD, GL_ADD, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_ADD_x2", GL_RGBA, GL_ADD, GL_ADD, s_ftc, o_omc, s_ftc, a_om, 2, 2);
    comb("COMBINE_ADD_SIGNED", GL_RGBA, GL_ADD_SIGNED, GL_ADD_SIGNED, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_ADD_SIGNED_x2", GL_RGBA, GL_ADD_SIGNED, GL_ADD_SIGNED, s_tfc, o_cc_a, s_tfc, a_def, 2, 2);
    comb("COMBINE_ADD_SIGNED_const_x4", GL_RGBA, GL_ADD_SIGNED, GL_ADD_SIGNED, s_cft, o_mix, s_cft, a_om, 4, 1);
    comb("COMBINE_INTERPOLATE", GL_RGBA, GL_INTERPOLATE, GL_INTERPOLATE, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_INTERPOLATE_tfc_mix", GL_RGBA, GL_INTERPOLATE, GL_INTERPOLATE, s_ftc, o_mix, s_ptf, a_om, 2, 1);
    comb("COMBINE_INTERPOLATE_by_primary", GL_RGBA, GL_INTERPOLATE, GL_INTERPOLATE, s_ptf, o_cc_a, s_ptf, a_def, 1, 1);
    comb("COMBINE_SUBTRACT", GL_RGBA, GL_SUBTRACT, GL_SUBTRACT, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_SUBTRACT_x4", GL_RGBA, GL_SUBTRACT, GL_SUBTRACT, s_ftc, o_omc, s_cft, a_om, 4, 4);
    comb("COMBINE_DOT3_RGB", GL_RGBA, GL_DOT3_RGB, GL_MODULATE, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_DOT3_RGB_x4_a2", GL_RGBA, GL_DOT3_RGB, GL_REPLACE, s_tfc, o_cc_a, s_tfc, a_def, 4, 2);
    comb("COMBINE_DOT3_RGBA", GL_RGBA, GL_DOT3_RGBA, GL_REPLACE, s_tpc, o_cc_a, s_tpc, a_def, 1, 1);
    comb("COMBINE_DOT3_RGBA_x2_a4", GL_RGBA, GL_DOT3_RGBA, GL_MODULATE, s_tfc, o_omc, s_tfc, a_def, 2, 4);
    comb("COMBINE_DOT3_RGBA_x1_a4", GL_RGBA, GL_DOT3_RGBA, GL_MODULATE, s_ftc, o_cc_a, s_tfc, a_def, 1, 4);
    comb("COMBINE_DOT3_RGB_const", GL_RGB, GL_DOT3_RGB, GL_ADD, s_cft, o_mix, s_cft, a_om, 2, 1);
    /* Other base formats through the combiner (table 3.21 sources). */
    for (int b = 0; b < 4; b++) {
        char name[64];
        snprintf(name, sizeof name, "COMBINE_MODULATE_%s", base_names[b]);
        comb(name, bases[b], GL_MODULATE, GL_ADD, s_tpc, o_mix, s_tpc, a_om, 1, 1);
        snprintf(name, sizeof name, "COMBINE_INTERPOLATE_%s", base_names[b]);
        comb(name, bases[b], GL_INTERPOLATE, GL_SUBTRACT, s_ftc, o_cc_a, s_cft, a_def, 2, 1);
    }
}

/* Two units: the crossbar (GL_TEXTUREn sources), stage chaining, and
 * references to disabled units. */
static void two_units(void)
{
    const GLenum SC = GL_SRC_COLOR, SA = GL_SRC_ALPHA;

    cfg("CHAIN_MODULATE_DECAL");
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    unit(1, GL_RGBA); enve(1, GL_TEXTURE_ENV_MODE, GL_DECAL);
    draw_and_print();

    cfg("CHAIN_ADD_SIGNED_then_ADD_SIGNED"); /* is the stage result kept in float? */
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(0, GL_COMBINE_RGB, GL_ADD_SIGNED); enve(0, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    unit(1, GL_RGB); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_ADD_SIGNED); enve(1, GL_COMBINE_ALPHA, GL_ADD_SIGNED);
    enve(1, GL_SOURCE1_ALPHA, GL_CONSTANT);
    envc(1, 0.5f, 0.5f, 0.5f, 0.5f);
    draw_and_print();

    cfg("CHAIN_MODULATE_then_REPLACE_x2");
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    unit(1, GL_LUMINANCE); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_REPLACE); enve(1, GL_COMBINE_ALPHA, GL_REPLACE);
    enve(1, GL_SOURCE0_RGB, GL_PREVIOUS); enve(1, GL_SOURCE0_ALPHA, GL_PREVIOUS);
    envf(1, GL_RGB_SCALE, 2); envf(1, GL_ALPHA_SCALE, 2);
    draw_and_print();

    cfg("CROSSBAR_unit1_interpolates_tex0_tex1");
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    unit(1, GL_LUMINANCE_ALPHA); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_INTERPOLATE); enve(1, GL_COMBINE_ALPHA, GL_INTERPOLATE);
    enve(1, GL_SOURCE0_RGB, GL_TEXTURE0); enve(1, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    enve(1, GL_SOURCE2_RGB, GL_TEXTURE1); enve(1, GL_OPERAND2_RGB, SA);
    enve(1, GL_SOURCE0_ALPHA, GL_TEXTURE0); enve(1, GL_SOURCE1_ALPHA, GL_PREVIOUS);
    enve(1, GL_SOURCE2_ALPHA, GL_TEXTURE1);
    draw_and_print();

    cfg("CROSSBAR_unit0_reads_tex1"); /* a later unit's texel in an earlier stage */
    unit(0, GL_RGB); enve(0, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(0, GL_COMBINE_RGB, GL_MODULATE); enve(0, GL_COMBINE_ALPHA, GL_MODULATE);
    enve(0, GL_SOURCE0_RGB, GL_TEXTURE1); enve(0, GL_SOURCE1_RGB, GL_TEXTURE);
    enve(0, GL_SOURCE0_ALPHA, GL_TEXTURE1); enve(0, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    unit(1, GL_INTENSITY); enve(1, GL_TEXTURE_ENV_MODE, GL_ADD);
    draw_and_print();

    cfg("CROSSBAR_DOT3_tex0_tex1");
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    unit(1, GL_RGB); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_DOT3_RGBA);
    enve(1, GL_SOURCE0_RGB, GL_TEXTURE0); enve(1, GL_SOURCE1_RGB, GL_TEXTURE1);
    enve(1, GL_OPERAND0_RGB, SC);
    draw_and_print();

    cfg("CROSSBAR_refers_to_disabled_unit0"); /* unit 0 has a texture but is disabled */
    unit(0, 0);
    unit(1, GL_RGBA); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_ADD); enve(1, GL_COMBINE_ALPHA, GL_ADD);
    enve(1, GL_SOURCE0_RGB, GL_TEXTURE0); enve(1, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    enve(1, GL_SOURCE0_ALPHA, GL_TEXTURE0); enve(1, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    draw_and_print();

    cfg("CROSSBAR_refers_to_disabled_unit0_one_minus");
    unit(0, 0);
    unit(1, GL_RGBA); enve(1, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(1, GL_COMBINE_RGB, GL_MODULATE); enve(1, GL_COMBINE_ALPHA, GL_MODULATE);
    enve(1, GL_SOURCE0_RGB, GL_TEXTURE0); enve(1, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    enve(1, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
    enve(1, GL_SOURCE0_ALPHA, GL_TEXTURE0); enve(1, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    enve(1, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    draw_and_print();

    cfg("CROSSBAR_refers_to_unit5_never_enabled");
    unit(0, GL_RGBA); enve(0, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    enve(0, GL_COMBINE_RGB, GL_SUBTRACT); enve(0, GL_COMBINE_ALPHA, GL_ADD);
    enve(0, GL_SOURCE0_RGB, GL_PRIMARY_COLOR); enve(0, GL_SOURCE1_RGB, GL_TEXTURE5);
    enve(0, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
    enve(0, GL_SOURCE0_ALPHA, GL_TEXTURE5); enve(0, GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    enve(0, GL_SOURCE1_ALPHA, GL_TEXTURE);
    draw_and_print();

    cfg("UNIT0_DISABLED_unit1_MODULATE"); /* previous of unit 1 = primary colour */
    unit(0, 0);
    unit(1, GL_RGBA); enve(1, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    draw_and_print();
}

static const char *errname(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "NO_ERROR";
    case GL_INVALID_ENUM: return "INVALID_ENUM";
    case GL_INVALID_VALUE: return "INVALID_VALUE";
    case GL_INVALID_OPERATION: return "INVALID_OPERATION";
    default: return "other";
    }
}

#define ERR(call)                                                          \
    do {                                                                   \
        call;                                                              \
        printf("note %-70s -> %s\n", #call, errname(glGetError()));        \
    } while (0)

static void queries(void)
{
    glActiveTexture(GL_TEXTURE2);
    GLint iv[4];
    GLfloat fv[4];
    const GLenum pn[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA,
                         GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB,
                         GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA,
                         GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB,
                         GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    for (unsigned i = 0; i < sizeof pn / sizeof pn[0]; i++) {
        glGetTexEnviv(GL_TEXTURE_ENV, pn[i], iv);
        printf("note initial 0x%x = 0x%x\n", pn[i], iv[0]);
    }
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, fv);
    printf("note initial RGB_SCALE %g\n", fv[0]);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, fv);
    printf("note initial ALPHA_SCALE %g\n", fv[0]);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, fv);
    printf("note initial LOD_BIAS %g\n", fv[0]);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, iv);
    printf("note MAX_TEXTURE_UNITS %d\n", iv[0]);

    const float over[4] = {-0.5f, 0.25f, 1.5f, 2.0f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, over);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    printf("note ENV_COLOR set (-0.5,0.25,1.5,2) reads %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    const GLint ic[4] = {0x7fffffff, 0x40000000, 0, -0x7fffffff};
    glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ic);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    printf("note ENV_COLOR seti (max,2^30,0,-max) reads %.9g %.9g %.9g %.9g\n", fv[0], fv[1], fv[2], fv[3]);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv);
    printf("note ENV_COLOR geti %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, -2.5f);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, fv);
    printf("note LOD_BIAS set -2.5 reads %g\n", fv[0]);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_RGB_SCALE, iv);
    printf("note RGB_SCALE set 4 geti %d\n", iv[0]);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glGetError();

    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGBA));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGBA));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE7));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE8));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_ZERO));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_ONE));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR));
    ERR(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_ALPHA));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.0f));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1.0f));
    ERR(glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    ERR(glTexEnvf(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f));
    ERR(glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 8448.7f)); /* GL_MODULATE = 0x2100 = 8448 */
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
    printf("note mode after 8448.7f = 0x%x\n", iv[0]);
    ERR(glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, iv));
    ERR(glGetTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, iv));
    ERR(glGetTexEnviv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, iv));
    ERR(glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv));
}

int main(int argc, char **argv)
{
    if (argc > 1) nprint = atoi(argv[1]);
    if (nprint > N) nprint = N;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGenTextures(2, texname);
    for (int i = 0; i < N; i++)
        for (int c = 0; c < 4; c++) {
            col[i][c] = rbyte();
            tex[0][i][c] = rbyte();
            tex[1][i][c] = rbyte();
        }
    printf("note renderer %s, version %s\n", glGetString(GL_RENDERER), glGetString(GL_VERSION));
    classic_modes();
    combine_modes();
    two_units();
    queries();
    OSMesaDestroyContext(ctx);
    return 0;
}
