/* dlist_fuzz.c - the same pseudo-random sequence of GL calls executed
 * directly, compiled into a display list (GL_COMPILE, then glCallList) and
 * compiled with GL_COMPILE_AND_EXECUTE must give the same image, the same
 * depth and stencil buffers, the same state and the same first error
 * (GL 1.5 §5.4: a list executes its commands as if they were called
 * directly; errors of compiled commands arise when the list executes).
 *
 * Usage: dlist_fuzz [SEEDS [CALLS [FIRST]]]  (default 24 seeds of 400
 * calls, from seed 1)
 *
 * Only commands that are compiled appear in the sequences (§5.4 lists
 * those executed immediately: glGen*, glGet*, glIs*, glPixelStore,
 * glReadPixels, glRenderMode, glFeedbackBuffer, glSelectBuffer, client
 * state, glFlush/glFinish...). Every pointer argument comes from a scratch
 * buffer that is overwritten after glEndList, so a list that kept the
 * pointer instead of a copy draws differently. The sequence is valid and
 * invalid calls alike (bad enums, negative sizes, calls inside
 * glBegin/glEnd that are not allowed there, stack overflows...).
 * Prints "ok"/"FAIL" lines and "checks: N failed: M". */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define W 32
#define H 32
#define LIST 100
#define SUB 7     /* a list called from the sequence */
#define SUB_ERR 8 /* a list whose command errors */

/* A small deterministic generator (xorshift32). */
static uint32_t rng;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}
static int pick(int n) { return (int)(next() % (uint32_t)n); }
static float unit(void) { return (float)(next() % 2001) / 1000.0f - 1.0f; }
static float pos(void) { return (float)(next() % 1001) / 1000.0f; }
/* One of `n` values, or (1 time in 12) a bad enum. */
static GLenum choose(const GLenum *v, int n)
{
    return pick(12) == 0 ? (GLenum)(0x1234 + pick(3)) : v[pick(n)];
}
#define CHOOSE(a) choose(a, (int)(sizeof(a) / sizeof(a[0])))

/* Client data of the sequence's pointer arguments; refilled from the seed
 * before each run and scrambled after compiling. */
static unsigned char scratch[16][256];
static int scratch_used;
static unsigned char *data(void)
{
    return scratch[scratch_used++ % 16];
}
static void fill_scratch(uint32_t seed)
{
    uint32_t s = rng;
    int i, j;
    rng = seed * 2654435761u + 17;
    for (i = 0; i < 16; i++)
        for (j = 0; j < 256; j++)
            scratch[i][j] = (unsigned char)next();
    rng = s;
    scratch_used = 0;
}

static const GLenum caps[] = {
    GL_ALPHA_TEST, GL_BLEND, GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG,
    GL_LIGHTING, GL_LIGHT0, GL_LIGHT1, GL_COLOR_MATERIAL, GL_NORMALIZE,
    GL_TEXTURE_2D, GL_TEXTURE_1D, GL_STENCIL_TEST, GL_SCISSOR_TEST,
    GL_LINE_STIPPLE, GL_LINE_SMOOTH, GL_POINT_SMOOTH, GL_POLYGON_STIPPLE,
    GL_POLYGON_OFFSET_FILL, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_COLOR_LOGIC_OP,
    GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP2_VERTEX_3, GL_AUTO_NORMAL,
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_RESCALE_NORMAL, GL_COLOR_SUM,
};
static const GLenum prims[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                               GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                               GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                               GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
static const GLenum factors[] = {GL_ZERO, GL_ONE, GL_SRC_ALPHA,
                                 GL_ONE_MINUS_SRC_ALPHA, GL_DST_COLOR,
                                 GL_SRC_COLOR, GL_CONSTANT_COLOR};
static const GLenum sops[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                              GL_DECR, GL_INVERT};
static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
static const GLenum pmodes[] = {GL_POINT, GL_LINE, GL_FILL};
static const GLenum lparams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_POSITION, GL_SPOT_DIRECTION};
static const GLenum mparams[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
static const GLenum fogmodes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
static const GLenum envmodes[] = {GL_MODULATE, GL_DECAL, GL_BLEND,
                                  GL_REPLACE, GL_ADD};
static const GLenum filters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                 GL_LINEAR_MIPMAP_LINEAR};
static const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                               GL_MIRRORED_REPEAT};
static const GLenum matmodes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
static const GLenum logicops[] = {GL_XOR, GL_COPY, GL_INVERT, GL_AND, GL_OR};
static const GLenum attribs[] = {GL_ALL_ATTRIB_BITS, GL_CURRENT_BIT,
                                 GL_ENABLE_BIT, GL_LIGHTING_BIT,
                                 GL_TEXTURE_BIT, GL_COLOR_BUFFER_BIT,
                                 GL_LINE_BIT | GL_POINT_BIT,
                                 GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT,
                                 GL_TRANSFORM_BIT | GL_VIEWPORT_BIT,
                                 GL_EVAL_BIT | GL_FOG_BIT, GL_PIXEL_MODE_BIT};
static const GLenum texfmts[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA};

static int in_begin; /* the generator's model of glBegin/glEnd */

/* A vertex-ish call, valid inside glBegin/glEnd. */
static void vertex_call(void)
{
    switch (pick(9)) {
    case 0: glColor4f(pos(), pos(), pos(), pos()); break;
    case 1: glColor3ubv(data()); break;
    case 2: glNormal3f(unit(), unit(), unit()); break;
    case 3: glTexCoord2f(unit() * 2, unit() * 2); break;
    case 4: glEdgeFlag(pick(2)); break;
    case 5: glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, (const GLfloat *)data()); break;
    case 6: glEvalCoord1f(pos()); break;
    case 7: glVertex3fv((const GLfloat *)data()); break;
    default: glVertex3f(unit(), unit(), unit() * 0.5f); break;
    }
}


static const GLenum hints[] = {GL_FOG_HINT, GL_LINE_SMOOTH_HINT,
                               GL_PERSPECTIVE_CORRECTION_HINT,
                               GL_GENERATE_MIPMAP_HINT};
static const GLenum hintmodes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
static const GLenum genmodes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP};
static const GLenum buffers[] = {GL_FRONT, GL_FRONT_LEFT, GL_FRONT_AND_BACK,
                                 GL_NONE, GL_BACK, GL_AUX0};
static const GLenum transfer[] = {GL_RED_SCALE, GL_GREEN_BIAS, GL_ALPHA_SCALE,
                                  GL_DEPTH_SCALE, GL_INDEX_SHIFT, GL_MAP_COLOR};
static const GLenum equations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_MIN, GL_MAX,
                                   GL_FUNC_REVERSE_SUBTRACT};

/* The rest of the compiled commands. */
static void more_calls(void)
{
    GLfloat v[4];
    v[0] = unit(), v[1] = unit(), v[2] = unit(), v[3] = pos();
    switch (pick(30)) {
    case 0: glHint(CHOOSE(hints), CHOOSE(hintmodes)); break;
    case 1: glTexGeni(pick(2) ? GL_S : GL_T, GL_TEXTURE_GEN_MODE, (GLint)CHOOSE(genmodes)); break;
    case 2: glTexGenfv(GL_S, pick(2) ? GL_OBJECT_PLANE : GL_EYE_PLANE, v); break;
    case 3: glActiveTexture(GL_TEXTURE0 + pick(pick(8) ? 2 : 40)); break;
    case 4: glMultiTexCoord2f(GL_TEXTURE0 + pick(2), unit(), unit()); break;
    case 5: glClearStencil(pick(256)); glStencilMask((GLuint)next()); break;
    case 6: glDepthMask(pick(2)); glDepthRange(pos(), pos()); break;
    case 7: glViewport(pick(8), pick(8), pick(12) ? W - pick(8) : -1, H - pick(8)); break;
    case 8: glPixelZoom(unit() * 2, unit() * 2); break;
    case 9: glPixelTransferf(CHOOSE(transfer), pos() * 2); break;
    case 10: {
        GLfloat m[4] = {pos(), pos(), pos(), pos()};
        glPixelMapfv(pick(2) ? GL_PIXEL_MAP_R_TO_R : GL_PIXEL_MAP_A_TO_A, pick(8) ? 4 : 3, m);
        break;
    }
    case 11: glBlendEquation(CHOOSE(equations)); glBlendColor(pos(), pos(), pos(), pos()); break;
    case 12: glCopyPixels(pick(W), pick(H), pick(12) ? pick(9) : -1, pick(9),
                          pick(3) ? GL_COLOR : (pick(2) ? GL_DEPTH : GL_STENCIL)); break;
    case 13: glAccum(GL_ACCUM, 0.5f); break; /* no accumulation buffer */
    case 14: glLoadMatrixf((const GLfloat *)data()); glLoadIdentity(); break;
    case 15: if (pick(2)) glOrtho(-1, 1, -1, 1, -1, pick(8) ? 1 : -1);
             else glFrustum(-1, 1, -1, 1, pick(8) ? 1 : -1, 3);
             glLoadIdentity(); break;
    case 16: glDrawBuffer(CHOOSE(buffers)); glReadBuffer(CHOOSE(buffers)); break;
    case 17: glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v);
             glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, pos()); break;
    case 18: glBindTexture(pick(4) ? GL_TEXTURE_2D : GL_TEXTURE_1D, 1 + pick(3)); break;
    case 19: glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 1 << pick(4), 0, GL_RGB,
                          GL_UNSIGNED_BYTE, data()); break;
    case 20: glTexSubImage2D(GL_TEXTURE_2D, 0, pick(3), pick(3), 1 + pick(2), 1 + pick(2),
                             GL_RGBA, GL_UNSIGNED_BYTE, data()); break;
    case 21: glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, pick(W), pick(H), 1 << pick(4),
                              1 << pick(4), 0); break;
    case 22: glEvalPoint1(pick(6)); glEvalCoord2f(pos(), pos()); break;
    case 23: glRectiv((const GLint *)data(), (const GLint *)data()); break;
    case 24: glLighti(GL_LIGHT0 + pick(2), GL_SPOT_CUTOFF, pick(6) ? pick(90) : 120);
             glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, pick(8) ? pos() * 2 : -1); break;
    case 25: glSampleCoverage(pos(), pick(2)); glEdgeFlag(pick(2)); break;
    case 26: glInitNames(); glPushName(pick(5)); glLoadName(3); glPopName(); break;
    case 27: glBeginQuery(GL_SAMPLES_PASSED, 1 + pick(pick(4) ? 2 : 1)); break;
    case 28: glEndQuery(GL_SAMPLES_PASSED); break;
    default: glMultMatrixd((const GLdouble *)data()); glLoadIdentity(); break;
    }
}

static void one_call(void)
{
    GLfloat v[4];
    v[0] = unit(), v[1] = unit(), v[2] = unit(), v[3] = pos();
    if (in_begin && pick(4) != 0) {
        if (pick(12) == 0) {
            glEnd();
            in_begin = 0;
        } else {
            vertex_call();
        }
        return;
    }
    switch (pick(72)) {
    case 0: case 1: case 2: {
        GLenum m = CHOOSE(prims);
        /* Mesa draws smooth GL_QUADS of glBegin/glEnd as triangles split
         * 0-2 but replays a list's as quads split 1-3, and softgl does the
         * same (tests/polygon.rs): the images differ along the diagonal
         * by design. Flat quads are split 1-3 both ways. */
        if (m == GL_QUADS)
            glShadeModel(GL_FLAT);
        glBegin(m);
        if (m <= GL_POLYGON) /* a bad mode or a nested glBegin changes nothing */
            in_begin = 1;
        break;
    }
    case 3: glEnd(); in_begin = 0; break;
    case 4: if (pick(2)) glEnable(CHOOSE(caps)); else glDisable(CHOOSE(caps)); break;
    case 5: glColor4f(pos(), pos(), pos(), pos()); break;
    case 6: glMatrixMode(CHOOSE(matmodes)); break;
    case 7: glPushMatrix(); break;
    case 8: glPopMatrix(); break;
    case 9: glRotatef(unit() * 180, unit(), unit(), 1); break;
    case 10: glTranslatef(unit() * 0.3f, unit() * 0.3f, 0); break;
    case 11: glScalef(1 + unit() * 0.5f, 1 + unit() * 0.5f, 1); break;
    case 12: glLoadIdentity(); break;
    case 13: glMultMatrixf((const GLfloat *)data()); glLoadIdentity(); break;
    case 14: glLightfv(GL_LIGHT0 + pick(3) * (pick(9) ? 1 : 9), CHOOSE(lparams), v); break;
    case 15: glMaterialfv(CHOOSE(faces), CHOOSE(mparams), v); break;
    case 16: glMaterialf(GL_FRONT, GL_SHININESS, pick(9) ? pos() * 128 : 200); break;
    case 17: glFogi(GL_FOG_MODE, (GLint)CHOOSE(fogmodes)); glFogfv(GL_FOG_COLOR, v); break;
    case 18: glFogf(pick(2) ? GL_FOG_DENSITY : GL_FOG_END, unit() * 3); break;
    case 19: {
        int w = 1 << pick(4), h = 1 << pick(4);
        if (pick(10) == 0) w = -1;
        glBindTexture(GL_TEXTURE_2D, 1 + pick(3));
        glTexImage2D(GL_TEXTURE_2D, pick(8) ? 0 : 1, GL_RGBA, w, h, 0,
                     CHOOSE(texfmts), GL_UNSIGNED_BYTE, data());
        break;
    }
    case 20: glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)CHOOSE(filters));
             glTexParameteri(GL_TEXTURE_2D, pick(2) ? GL_TEXTURE_WRAP_S : GL_TEXTURE_WRAP_T,
                             (GLint)CHOOSE(wraps)); break;
    case 21: glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)CHOOSE(envmodes)); break;
    case 22: glBlendFunc(CHOOSE(factors), CHOOSE(factors)); break;
    case 23: glStencilFunc(CHOOSE(funcs), pick(256), (GLuint)next());
             glStencilOp(CHOOSE(sops), CHOOSE(sops), CHOOSE(sops)); break;
    case 24: glDepthFunc(CHOOSE(funcs)); glAlphaFunc(CHOOSE(funcs), pos()); break;
    case 25: glPolygonMode(CHOOSE(faces), CHOOSE(pmodes)); break;
    case 26: glRectf(unit(), unit(), unit(), unit()); break;
    case 27: {
        int w = pick(6), h = pick(6);
        glRasterPos2f(unit(), unit());
        glDrawPixels(pick(12) ? w : -1, h, pick(2) ? GL_RGBA : GL_LUMINANCE,
                     GL_UNSIGNED_BYTE, data());
        break;
    }
    case 28: glRasterPos3f(unit(), unit(), unit());
             glBitmap(8, 8, 0, 0, (float)pick(5), 1, data()); break;
    case 29: {
        GLdouble eq[4] = {unit(), unit(), 0, pos()};
        glClipPlane(GL_CLIP_PLANE0 + pick(7), eq);
        break;
    }
    case 30: glPointSize(pick(10) ? 1 + pos() * 4 : -1); glLineWidth(1 + pos() * 3); break;
    case 31: glLineStipple(1 + pick(3), (GLushort)next()); break;
    case 32: {
        /* Up to order 3 with stride 4 of 4 components: 12 values read. */
        GLfloat pts[12];
        int i;
        for (i = 0; i < 12; i++) pts[i] = unit();
        glMap1f(pick(2) ? GL_MAP1_VERTEX_3 : GL_MAP1_COLOR_4, 0, 1, pick(2) ? 3 : 4,
                pick(10) ? 2 + pick(2) : 0, pts);
        break;
    }
    case 33: glMapGrid1f(pick(10) ? 2 + pick(6) : -2, 0, 1);
             glEvalMesh1(pick(2) ? GL_LINE : GL_POINT, 0, pick(8)); break;
    case 34: {
        GLfloat pts[18];
        int i;
        for (i = 0; i < 18; i++) pts[i] = unit();
        glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 3, pts);
        glMapGrid2f(3, 0, 1, 2, 0, 1);
        glEvalMesh2(GL_FILL, 0, 3, 0, 2);
        break;
    }
    case 35: glPushAttrib(CHOOSE(attribs)); break;
    case 36: glPopAttrib(); break;
    case 37: glCallList(pick(3) ? SUB : (pick(2) ? SUB_ERR : 555)); break;
    case 38: {
        const unsigned char *ids = data();
        unsigned char l[3];
        l[0] = (unsigned char)(SUB - 3), l[1] = (unsigned char)(ids[0] % 4), l[2] = 3;
        glListBase(pick(2) ? 4 : 0);
        glCallLists(pick(10) ? 3 : -1, GL_UNSIGNED_BYTE, l);
        glListBase(0);
        break;
    }
    case 39: glShadeModel(pick(2) ? GL_FLAT : GL_SMOOTH); glFrontFace(pick(2) ? GL_CW : GL_CCW); break;
    case 40: glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, pick(2));
             glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v); break;
    case 41: glColorMaterial(CHOOSE(faces), CHOOSE(mparams)); break;
    case 42: glLogicOp(CHOOSE(logicops)); glColorMask(pick(2), 1, pick(2), 1); break;
    case 43: glScissor(pick(W), pick(H), pick(10) ? W : -1, H); break;
    case 44: glPolygonStipple(data()); glPolygonOffset(unit(), unit()); break;
    case 45: glClear(pick(8) ? GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT : 0x80000000u); break;
    default: more_calls(); break;
    }
}

/* The sequence of `n` calls of `seed`, ending outside glBegin/glEnd. */
static void sequence(uint32_t seed, int n)
{
    int i;
    rng = seed * 747796405u + 2891336453u;
    if (!rng) rng = 1;
    in_begin = 0;
    scratch_used = 0;
    for (i = 0; i < n; i++)
        one_call();
    if (in_begin)
        glEnd();
}

struct result {
    unsigned char color[W * H * 4];
    GLuint depth[W * H];
    unsigned char stencil[W * H];
    GLdouble state[64];
    GLenum err;
    GLenum compile_err;
};

static const GLenum state_pnames[] = {
    GL_CURRENT_COLOR, GL_MODELVIEW_STACK_DEPTH, GL_ATTRIB_STACK_DEPTH,
    GL_MATRIX_MODE, GL_CURRENT_RASTER_POSITION, GL_LINE_WIDTH, GL_POINT_SIZE,
    GL_BLEND_SRC, GL_TEXTURE_BINDING_2D, GL_LIST_BASE, GL_MODELVIEW_MATRIX,
};

enum how { DIRECT, COMPILE, COMPILE_AND_EXECUTE };

static void run(enum how how, uint32_t seed, int n, struct result *r)
{
    unsigned char *buf = calloc(W * H, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    unsigned i, k = 0;
    if (!buf || !c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL creating a context\n");
        exit(2);
    }
    glMatrixMode(GL_PROJECTION);
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.2f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glNewList(SUB, GL_COMPILE);
    glColor3f(1, 0.5f, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.4f);
    glVertex2f(0, 0.6f);
    glEnd();
    glTranslatef(0.05f, 0, 0);
    glEndList();
    glNewList(SUB_ERR, GL_COMPILE);
    glEnable(0x1234);
    glColor3f(0, 1, 1);
    glEndList();
    fill_scratch(seed);
    r->compile_err = GL_NO_ERROR;
    if (how == DIRECT) {
        sequence(seed, n);
        r->err = glGetError();
    } else if (how == COMPILE) {
        glNewList(LIST, GL_COMPILE);
        sequence(seed, n);
        glEndList();
        r->compile_err = glGetError();
        memset(scratch, 0xa5, sizeof scratch); /* the list has its copies */
        glCallList(LIST);
        r->err = glGetError();
    } else {
        glNewList(LIST, GL_COMPILE_AND_EXECUTE);
        sequence(seed, n);
        glEndList();
        r->err = glGetError();
    }
    while (glGetError() != GL_NO_ERROR)
        ;
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, r->color);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, r->depth);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, r->stencil);
    memset(r->state, 0, sizeof r->state);
    for (i = 0; i < sizeof state_pnames / sizeof state_pnames[0]; i++) {
        GLdouble d[16] = {0};
        GLint cnt = state_pnames[i] == GL_MODELVIEW_MATRIX ? 16
                  : state_pnames[i] == GL_CURRENT_COLOR ||
                    state_pnames[i] == GL_CURRENT_RASTER_POSITION ? 4 : 1;
        GLint j;
        glGetDoublev(state_pnames[i], d);
        for (j = 0; j < cnt && k < 64; j++)
            r->state[k++] = d[j];
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    free(buf);
}

static int differing_pixels(const struct result *a, const struct result *b)
{
    int i, n = 0;
    for (i = 0; i < W * H; i++)
        n += memcmp(a->color + 4 * i, b->color + 4 * i, 4) != 0 ||
             a->depth[i] != b->depth[i] || a->stencil[i] != b->stencil[i];
    return n;
}

int main(int argc, char **argv)
{
    int seeds = argc > 1 ? atoi(argv[1]) : 24;
    int calls = argc > 2 ? atoi(argv[2]) : 400;
    static struct result direct, compiled, both;
    char what[160];
    int s, errors_seen = 0, drawn = 0, i;
    GLenum first_kind = GL_NO_ERROR;
    int kinds = 0;
    int first = argc > 3 ? atoi(argv[3]) : 1; /* to rerun one seed */
    for (s = first; s < first + seeds; s++) {
        run(DIRECT, (uint32_t)s, calls, &direct);
        run(COMPILE, (uint32_t)s, calls, &compiled);
        run(COMPILE_AND_EXECUTE, (uint32_t)s, calls, &both);
        errors_seen += direct.err != GL_NO_ERROR;
        if (direct.err != GL_NO_ERROR && direct.err != first_kind) {
            kinds += first_kind == GL_NO_ERROR || kinds == 1;
            first_kind = direct.err;
        }
        for (i = 0; i < W * H; i++)
            if (memcmp(direct.color + 4 * i, direct.color, 4) != 0) {
                drawn++;
                break;
            }
        snprintf(what, sizeof what, "seed %d: compiling raises no error", s);
        CHECK(compiled.compile_err == GL_NO_ERROR, what);
        snprintf(what, sizeof what, "seed %d: glCallList's first error is the direct run's (%s)",
                 s, err_name(direct.err));
        if (compiled.err != direct.err)
            printf("  direct %s, glCallList %s\n", err_name(direct.err), err_name(compiled.err));
        CHECK(compiled.err == direct.err, what);
        snprintf(what, sizeof what, "seed %d: GL_COMPILE_AND_EXECUTE's first error is the direct run's", s);
        if (both.err != direct.err)
            printf("  direct %s, compile-and-execute %s\n", err_name(direct.err), err_name(both.err));
        CHECK(both.err == direct.err, what);
        snprintf(what, sizeof what, "seed %d: the called list draws the direct image (%d pixels differ)",
                 s, differing_pixels(&direct, &compiled));
        CHECK(differing_pixels(&direct, &compiled) == 0, what);
        snprintf(what, sizeof what, "seed %d: GL_COMPILE_AND_EXECUTE draws the direct image (%d pixels differ)",
                 s, differing_pixels(&direct, &both));
        CHECK(differing_pixels(&direct, &both) == 0, what);
        snprintf(what, sizeof what, "seed %d: the state after the list is the direct run's", s);
        CHECK(memcmp(direct.state, compiled.state, sizeof direct.state) == 0 &&
                  memcmp(direct.state, both.state, sizeof direct.state) == 0,
              what);
    }
    /* The sequences must exercise the error paths and draw something. */
    snprintf(what, sizeof what, "%d of %d seeds raised an error, of several kinds", errors_seen, seeds);
    CHECK(seeds < 8 || (errors_seen > 0 && kinds >= 2), what);
    snprintf(what, sizeof what, "%d of %d seeds drew a non-uniform image", drawn, seeds);
    CHECK(seeds < 8 || drawn * 2 > seeds, what);
    return check_summary();
}
