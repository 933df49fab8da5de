/* tnlfuzz.c - differential fuzzing of the vertex pipeline through numbers:
 * random transform, lighting, material, texgen, texture-matrix, clip-plane,
 * shading, polygon-mode and culling state; primitives drawn in GL_FEEDBACK
 * (and GL_SELECT) mode by immediate mode, vertex arrays, display lists,
 * glRect and evaluators; then glRasterPos under the same state and every
 * raster-position query. Prints text; tools/tnlfuzz/cmp.py compares two
 * outputs with a float tolerance.
 *
 * Usage: tnlfuzz SEED [NCASES [FIRST]]   (each case seeds its own generator
 * from SEED and its index, so `tnlfuzz SEED 1 K` reruns case K alone;
 * TNLFUZZ_LOG=1 prints the calls made).
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

static uint64_t rs;
static int logcalls;
#define LOG(...)                                                                                    \
    do {                                                                                            \
        if (logcalls)                                                                               \
            printf("  # " __VA_ARGS__);                                                             \
    } while (0)

static uint32_t rnd(void)
{
    rs ^= rs << 13;
    rs ^= rs >> 7;
    rs ^= rs << 17;
    return (uint32_t)(rs >> 16);
}
static int ri(int n) { return (int)(rnd() % (uint32_t)n); }
static float rf(float lo, float hi) { return lo + (hi - lo) * (float)(rnd() & 0xffff) / 65535.0f; }
static int chance(int pct) { return ri(100) < pct; }
/* A "nice" value sometimes (0, 1, -1, 0.5), else uniform. */
static float rv(float lo, float hi)
{
    static const float nice[] = {0.0f, 1.0f, -1.0f, 0.5f, 0.25f};
    if (chance(15))
        return nice[ri(5)];
    return rf(lo, hi);
}

static void pf(const char *name, const float *v, int n)
{
    int i;
    printf("%s", name);
    for (i = 0; i < n; i++)
        printf(" %.9g", v[i]);
    printf("\n");
}

static const char *prim_name(GLenum m)
{
    static const char *n[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLES",
                              "TRIANGLE_STRIP", "TRIANGLE_FAN", "QUADS", "QUAD_STRIP", "POLYGON"};
    return m <= 9 ? n[m] : "?";
}

/* ------------------------------------------------------------ vertices */

#define MAXV 12
struct vtx {
    float pos[4], col[4], sec[3], nrm[3], tc0[4], tc1[4], fog;
    int edge;
};
static struct vtx vs[MAXV];
static int nv;
static GLenum mode;
static int wneg; /* allow w < 0 and near-plane crossings */

static void rand_vert(struct vtx *v)
{
    int k;
    for (k = 0; k < 3; k++)
        v->pos[k] = rv(-1.6f, 1.6f);
    v->pos[3] = 1.0f;
    if (chance(20))
        v->pos[3] = rf(wneg ? -1.0f : 0.3f, 2.0f);
    for (k = 0; k < 4; k++)
        v->col[k] = chance(10) ? rf(-0.5f, 1.5f) : rf(0, 1);
    for (k = 0; k < 3; k++)
        v->sec[k] = rf(0, 1);
    for (k = 0; k < 3; k++)
        v->nrm[k] = rv(-1, 1);
    for (k = 0; k < 4; k++) {
        v->tc0[k] = rv(-2, 2);
        v->tc1[k] = rv(-2, 2);
    }
    if (chance(50))
        v->tc0[3] = 1.0f;
    v->fog = rf(0, 5);
    v->edge = chance(80);
}

static void rand_prim(void)
{
    static const int counts[] = {1, 2, 3, 2, 3, 3, 3, 4, 4, 3};
    int i, base;
    mode = (GLenum)ri(10);
    base = counts[mode];
    nv = base + ri(MAXV - base + 1);
    if (mode == GL_TRIANGLES && chance(60))
        nv = 3 * (1 + ri(3));
    if (mode == GL_QUADS && chance(60))
        nv = 4 * (1 + ri(2));
    for (i = 0; i < nv; i++) {
        rand_vert(&vs[i]);
        LOG("v%d pos %g %g %g %g col %g %g %g %g nrm %g %g %g edge %d\n", i, vs[i].pos[0], vs[i].pos[1],
            vs[i].pos[2], vs[i].pos[3], vs[i].col[0], vs[i].col[1], vs[i].col[2], vs[i].col[3],
            vs[i].nrm[0], vs[i].nrm[1], vs[i].nrm[2], vs[i].edge);
    }
}

/* Which attributes the vertices carry (the rest stay current). */
static int use_col, use_sec, use_nrm, use_tc0, use_tc1, use_fog, use_edge;
static int flat, unfilled;

static void emit_attribs(const struct vtx *v)
{
    if (use_edge)
        glEdgeFlag((GLboolean)v->edge);
    if (use_col)
        glColor4fv(v->col);
    if (use_sec)
        glSecondaryColor3fv(v->sec);
    if (use_nrm)
        glNormal3fv(v->nrm);
    if (use_tc0)
        glMultiTexCoord4fv(GL_TEXTURE0, v->tc0);
    if (use_tc1)
        glMultiTexCoord4fv(GL_TEXTURE1, v->tc1);
    if (use_fog)
        glFogCoordf(v->fog);
}

static void draw_immediate(void)
{
    int i;
    glBegin(mode);
    for (i = 0; i < nv; i++) {
        emit_attribs(&vs[i]);
        if (vs[i].pos[3] == 1.0f && chance(50))
            glVertex3fv(vs[i].pos);
        else
            glVertex4fv(vs[i].pos);
    }
    glEnd();
}

/* ------------------------------------------------------------ vertex arrays */

static unsigned char abuf[8][4096];

/* Store component k of vertex i, given type and stride, into buf. */
static void put(unsigned char *buf, GLenum type, int stride, int size, int i, int k, float v, int norm)
{
    unsigned char *p = buf + (size_t)i * stride;
    switch (type) {
    case GL_FLOAT:
        ((float *)p)[k] = v;
        break;
    case GL_DOUBLE:
        ((double *)p)[k] = v;
        break;
    case GL_SHORT:
        ((short *)p)[k] = (short)(norm ? lrintf(v * 32767.0f) : lrintf(v * 4.0f));
        break;
    case GL_INT:
        ((int *)p)[k] = norm ? (int)lrint(v * 2147483647.0) : (int)lrintf(v * 4.0f);
        break;
    case GL_BYTE:
        ((signed char *)p)[k] = (signed char)lrintf(fmaxf(-1, fminf(1, v)) * 127.0f);
        break;
    case GL_UNSIGNED_BYTE:
        p[k] = (unsigned char)lrintf(fmaxf(0, fminf(1, v)) * 255.0f);
        break;
    case GL_UNSIGNED_SHORT:
        ((unsigned short *)p)[k] = (unsigned short)lrintf(fmaxf(0, fminf(1, v)) * 65535.0f);
        break;
    case GL_UNSIGNED_INT:
        ((unsigned *)p)[k] = (unsigned)lrint(fmax(0, fmin(1, v)) * 4294967295.0);
        break;
    }
    (void)size;
}
static int tsize(GLenum t)
{
    switch (t) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
        return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
        return 2;
    case GL_DOUBLE:
        return 8;
    default:
        return 4;
    }
}
static int rstride(int size, GLenum type)
{
    int tight = size * tsize(type);
    if (chance(40))
        return tight; /* and pass 0 */
    return tight + tsize(type) * ri(3) + (chance(30) ? 0 : 0);
}

static void setup_arrays(void)
{
    static const GLenum vtypes[] = {GL_FLOAT, GL_DOUBLE, GL_SHORT, GL_INT};
    static const GLenum ctypes[] = {GL_FLOAT, GL_DOUBLE, GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT,
                                    GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT};
    static const GLenum ntypes[] = {GL_FLOAT, GL_DOUBLE, GL_BYTE, GL_SHORT, GL_INT};
    int i, k, st, sz;
    GLenum t;

    memset(abuf, 0, sizeof abuf);
    /* position */
    t = vtypes[ri(4)];
    sz = 2 + ri(3);
    if (t != GL_FLOAT && t != GL_DOUBLE)
        sz = 2 + ri(2); /* integer w would be scaled by 4 too */
    st = rstride(sz, t);
    for (i = 0; i < nv; i++)
        for (k = 0; k < sz; k++) {
            float v = k == 3 ? vs[i].pos[3] : vs[i].pos[k];
            put(abuf[0], t, st, sz, i, k, v, 0);
        }
    /* integers were stored as v*4: scale back with the modelview below */
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(sz, t, st == sz * tsize(t) && chance(50) ? 0 : st, abuf[0]);
    LOG("vertex array size %d type %#x stride %d\n", sz, t, st);
    if (t != GL_FLOAT && t != GL_DOUBLE) {
        glMatrixMode(GL_MODELVIEW);
        glScalef(0.25f, 0.25f, sz == 3 ? 0.25f : 1.0f);
    }
    if (use_col) {
        t = ctypes[ri(8)];
        sz = 3 + ri(2);
        st = rstride(sz, t);
        for (i = 0; i < nv; i++)
            for (k = 0; k < sz; k++)
                put(abuf[1], t, st, sz, i, k, vs[i].col[k], 1);
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(sz, t, st, abuf[1]);
        LOG("color array size %d type %#x stride %d\n", sz, t, st);
    }
    if (use_nrm) {
        t = ntypes[ri(5)];
        st = rstride(3, t);
        for (i = 0; i < nv; i++)
            for (k = 0; k < 3; k++)
                put(abuf[2], t, st, 3, i, k, vs[i].nrm[k], 1);
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(t, st, abuf[2]);
        LOG("normal array type %#x stride %d\n", t, st);
    }
    if (use_sec) {
        t = ctypes[ri(8)];
        st = rstride(3, t);
        for (i = 0; i < nv; i++)
            for (k = 0; k < 3; k++)
                put(abuf[3], t, st, 3, i, k, vs[i].sec[k], 1);
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
        glSecondaryColorPointer(3, t, st, abuf[3]);
    }
    if (use_tc0 || use_tc1) {
        int u;
        for (u = 0; u < 2; u++) {
            if (!(u ? use_tc1 : use_tc0))
                continue;
            t = chance(60) ? GL_FLOAT : (chance(50) ? GL_DOUBLE : GL_SHORT);
            sz = 1 + ri(4);
            st = rstride(sz, t);
            for (i = 0; i < nv; i++)
                for (k = 0; k < sz; k++) {
                    float v = u ? vs[i].tc1[k] : vs[i].tc0[k];
                    if (t == GL_SHORT)
                        v = v * 0.25f; /* stored as v (scaled by 4 in put) */
                    put(abuf[4 + u], t, st, sz, i, k, v, 0);
                }
            glClientActiveTexture(GL_TEXTURE0 + u);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(sz, t, st, abuf[4 + u]);
            LOG("texcoord%d array size %d type %#x stride %d\n", u, sz, t, st);
        }
        glClientActiveTexture(GL_TEXTURE0);
    }
    if (use_fog) {
        t = chance(50) ? GL_FLOAT : GL_DOUBLE;
        st = rstride(1, t);
        for (i = 0; i < nv; i++)
            put(abuf[6], t, st, 1, i, 0, vs[i].fog, 0);
        glEnableClientState(GL_FOG_COORD_ARRAY);
        glFogCoordPointer(t, st, abuf[6]);
    }
    if (use_edge) {
        for (i = 0; i < nv; i++)
            abuf[7][i * 2] = (unsigned char)vs[i].edge;
        glEnableClientState(GL_EDGE_FLAG_ARRAY);
        glEdgeFlagPointer(2, abuf[7]);
    }
}

static void draw_arrays_path(int how)
{
    unsigned short idx16[MAXV * 2];
    unsigned idx32[MAXV * 2];
    unsigned char idx8[MAXV * 2];
    int i, n = nv, first = 0;
    setup_arrays();
    for (i = 0; i < nv; i++)
        idx8[i] = (unsigned char)i;
    if (chance(40)) /* a permutation, with repeats */
        for (i = 0; i < nv; i++)
            idx8[i] = (unsigned char)ri(nv);
    for (i = 0; i < nv; i++) {
        idx16[i] = idx8[i];
        idx32[i] = idx8[i];
    }
    switch (how) {
    case 0:
        if (chance(30) && nv > 2) {
            first = 1;
            n = nv - 1;
        }
        LOG("glDrawArrays %s %d %d\n", prim_name(mode), first, n);
        glDrawArrays(mode, first, n);
        break;
    case 1: {
        int t = ri(3);
        LOG("glDrawElements %s %d type %d\n", prim_name(mode), n, t);
        if (t == 0)
            glDrawElements(mode, n, GL_UNSIGNED_BYTE, idx8);
        else if (t == 1)
            glDrawElements(mode, n, GL_UNSIGNED_SHORT, idx16);
        else
            glDrawElements(mode, n, GL_UNSIGNED_INT, idx32);
        break;
    }
    case 2:
        LOG("glDrawRangeElements %s %d\n", prim_name(mode), n);
        glDrawRangeElements(mode, 0, nv - 1, n, GL_UNSIGNED_SHORT, idx16);
        break;
    default:
        LOG("glArrayElement %s %d\n", prim_name(mode), n);
        glBegin(mode);
        for (i = 0; i < n; i++)
            glArrayElement(idx8[i]);
        glEnd();
        break;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    for (i = 0; i < 2; i++) {
        glClientActiveTexture(GL_TEXTURE0 + i);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    glClientActiveTexture(GL_TEXTURE0);
}

static void draw_interleaved(void)
{
    static const GLenum fmts[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F,
                                  GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
                                  GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
                                  GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};
    GLenum f = fmts[ri(14)];
    float data[MAXV * 20];
    unsigned char *b = (unsigned char *)data;
    int i, k, off, extra = chance(50) ? 4 * ri(3) : 0, stride, tc = 0, cc = 0, cub = 0, nn = 0, vc = 3;
    switch (f) {
    case GL_V2F: vc = 2; break;
    case GL_V3F: break;
    case GL_C4UB_V2F: cub = 1; vc = 2; break;
    case GL_C4UB_V3F: cub = 1; break;
    case GL_C3F_V3F: cc = 3; break;
    case GL_N3F_V3F: nn = 1; break;
    case GL_C4F_N3F_V3F: cc = 4; nn = 1; break;
    case GL_T2F_V3F: tc = 2; break;
    case GL_T4F_V4F: tc = 4; vc = 4; break;
    case GL_T2F_C4UB_V3F: tc = 2; cub = 1; break;
    case GL_T2F_C3F_V3F: tc = 2; cc = 3; break;
    case GL_T2F_N3F_V3F: tc = 2; nn = 1; break;
    case GL_T2F_C4F_N3F_V3F: tc = 2; cc = 4; nn = 1; break;
    case GL_T4F_C4F_N3F_V4F: tc = 4; cc = 4; nn = 1; vc = 4; break;
    }
    stride = 4 * (tc + cc + 3 * nn + vc) + 4 * cub + extra;
    for (i = 0; i < nv; i++) {
        unsigned char *p = b + i * stride;
        off = 0;
        for (k = 0; k < tc; k++, off += 4)
            memcpy(p + off, &vs[i].tc0[k], 4);
        if (cub) {
            for (k = 0; k < 4; k++)
                p[off + k] = (unsigned char)lrintf(fmaxf(0, fminf(1, vs[i].col[k])) * 255);
            off += 4;
        }
        for (k = 0; k < cc; k++, off += 4)
            memcpy(p + off, &vs[i].col[k], 4);
        for (k = 0; k < 3 * nn; k++, off += 4)
            memcpy(p + off, &vs[i].nrm[k], 4);
        for (k = 0; k < vc; k++, off += 4)
            memcpy(p + off, &vs[i].pos[k], 4);
    }
    LOG("glInterleavedArrays %#x stride %d\n", f, extra ? stride : 0);
    glInterleavedArrays(f, extra ? stride : 0, data);
    glDrawArrays(mode, 0, nv);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

/* ------------------------------------------------------------ evaluators */

static void draw_eval(void)
{
    static const GLenum t1[] = {GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP1_COLOR_4, GL_MAP1_NORMAL,
                                GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
                                GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_INDEX};
    static const int d[] = {3, 4, 4, 3, 1, 2, 3, 4, 1};
    float pts[64 * 4];
    int two = chance(50), i, k, how, autonormal = two && chance(50);
    float u1 = rv(-1, 1), u2 = rv(-1, 2), v1 = rv(-1, 1), v2 = rv(-1, 2);
    for (i = 0; i < 64 * 4; i++)
        pts[i] = rf(-1.2f, 1.2f);
    for (i = 3; i < 64 * 4; i += 4) /* keep vertex-4 w positive mostly */
        pts[i] = rf(wneg ? -0.3f : 0.5f, 1.5f);
    if (chance(50))
        u1 = 0, u2 = 1;
    if (u1 == u2)
        u2 = u1 + 1;
    if (v1 == v2)
        v2 = v1 + 1;
    for (k = 0; k < 9; k++) {
        if (k > 1 && !chance(40))
            continue;
        if (k == 1 && !chance(40))
            continue;
        if (k == 0 && chance(30))
            continue;
        if (two) {
            /* Mesa 22.3 evaluates a map of order 1 in u or v wrongly (the
             * position too) under GL_AUTO_NORMAL: orders >= 2 there */
            int uo = 1 + ri(4), vo = 1 + ri(4);
            if (autonormal && uo < 2)
                uo = 2;
            if (autonormal && vo < 2)
                vo = 2;
            glMap2f(t1[k] + (GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4), u1, u2, d[k] * vo, uo, v1, v2, d[k],
                    vo, pts);
            glEnable(t1[k] + (GL_MAP2_COLOR_4 - GL_MAP1_COLOR_4));
            LOG("glMap2 %#x %g %g %d %g %g %d\n", t1[k], u1, u2, uo, v1, v2, vo);
        } else {
            int o = 1 + ri(6);
            glMap1f(t1[k], u1, u2, d[k], o, pts);
            glEnable(t1[k]);
            LOG("glMap1 %#x %g %g %d\n", t1[k], u1, u2, o);
        }
    }
    if (autonormal) {
        glEnable(GL_AUTO_NORMAL);
        LOG("GL_AUTO_NORMAL\n");
    }
    how = ri(3);
    if (two) {
        int nu = 1 + ri(4), nvv = 1 + ri(4);
        float g1 = rv(-1, 1), g2 = rv(0, 2), g3 = rv(-1, 1), g4 = rv(0, 2);
        glMapGrid2f(nu, g1, g2, nvv, g3, g4);
        LOG("glMapGrid2f %d %g %g %d %g %g\n", nu, g1, g2, nvv, g3, g4);
        if (how == 0) {
            static const GLenum mm[] = {GL_POINT, GL_LINE, GL_FILL};
            GLenum m = mm[ri(3)];
            int j1 = ri(2);
            LOG("glEvalMesh2 %#x 0 %d %d %d\n", m, nu, j1, nvv);
            glEvalMesh2(m, 0, nu, j1, nvv);
        } else if (how == 1) {
            LOG("glEvalPoint2\n");
            glBegin(mode);
            for (i = 0; i < nv; i++)
                glEvalPoint2(ri(nu + 1), ri(nvv + 1));
            glEnd();
        } else {
            LOG("glEvalCoord2\n");
            glBegin(mode);
            for (i = 0; i < nv; i++) {
                emit_attribs(&vs[i]);
                if (chance(80))
                    glEvalCoord2f(rv(u1, u2), rv(v1, v2));
                else
                    glVertex3fv(vs[i].pos);
            }
            glEnd();
        }
    } else {
        int n = 1 + ri(6);
        float g1 = rv(-1, 1), g2 = rv(0, 2);
        glMapGrid1f(n, g1, g2);
        LOG("glMapGrid1f %d %g %g\n", n, g1, g2);
        if (how == 0) {
            GLenum m = chance(50) ? GL_POINT : GL_LINE;
            if (getenv("TNLFUZZ_MESH_POINT"))
                m = GL_POINT;
            int i1 = ri(2);
            LOG("glEvalMesh1 %#x %d %d\n", m, i1, n);
            glEvalMesh1(m, i1, n);
        } else if (how == 1) {
            LOG("glEvalPoint1\n");
            glBegin(mode);
            for (i = 0; i < nv; i++)
                glEvalPoint1(ri(n + 1));
            glEnd();
        } else {
            LOG("glEvalCoord1\n");
            glBegin(mode);
            for (i = 0; i < nv; i++) {
                emit_attribs(&vs[i]);
                glEvalCoord1f(rv(u1, u2));
            }
            glEnd();
        }
    }
}

/* ------------------------------------------------------------ state */

static void rand_matrix(GLenum which)
{
    int n = ri(4), i;
    glMatrixMode(which);
    glLoadIdentity();
    if (which == GL_PROJECTION && chance(50)) {
        if (chance(50))
            glFrustum(rf(-1.5f, -0.2f), rf(0.2f, 1.5f), rf(-1.5f, -0.2f), rf(0.2f, 1.5f), rf(0.2f, 1.5f),
                      rf(2.0f, 8.0f));
        else
            glOrtho(rf(-2, -0.5f), rf(0.5f, 2), rf(-2, -0.5f), rf(0.5f, 2), rf(-3, 0), rf(0.5f, 3));
        LOG("projection frustum/ortho\n");
    }
    if (which == GL_MODELVIEW && chance(30)) {
        glTranslatef(0, 0, rf(-4, -1.5f));
        LOG("modelview translate back\n");
    }
    for (i = 0; i < n; i++) {
        switch (ri(4)) {
        case 0:
            glTranslatef(rv(-0.5f, 0.5f), rv(-0.5f, 0.5f), rv(-0.5f, 0.5f));
            break;
        case 1:
            glRotatef(rf(-180, 180), rv(-1, 1), rv(-1, 1), rv(-1, 1) + 0.01f);
            break;
        case 2:
            if (chance(50)) {
                float s = rf(0.3f, 2);
                glScalef(s, s, s); /* uniform: GL_RESCALE_NORMAL applies */
            } else
                glScalef(rf(-2, 2) + 0.01f, rf(0.3f, 2), rf(0.3f, 2));
            break;
        default: {
            float m[16];
            int k;
            for (k = 0; k < 16; k++)
                m[k] = (k % 5 == 0) ? 1 + rf(-0.3f, 0.3f) : (chance(40) ? rf(-0.3f, 0.3f) : 0);
            if (which != GL_PROJECTION && which != GL_TEXTURE && chance(70))
                m[3] = m[7] = m[11] = 0, m[15] = 1;
            glMultMatrixf(m);
        }
        }
    }
}

static void rand_color(float *c, float lo, float hi)
{
    int k;
    for (k = 0; k < 4; k++)
        c[k] = rf(lo, hi);
}

static void rand_lighting(void)
{
    static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLenum cms[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_AMBIENT_AND_DIFFUSE};
    int nl = ri(9), i;
    float c[4];
    glEnable(GL_LIGHTING);
    LOG("lighting, %d lights\n", nl);
    for (i = 0; i < nl; i++) {
        GLenum L = GL_LIGHT0 + (GLenum)ri(8);
        float p[4];
        glEnable(L);
        rand_color(c, 0, 0.6f);
        glLightfv(L, GL_AMBIENT, c);
        rand_color(c, 0, 1);
        glLightfv(L, GL_DIFFUSE, c);
        rand_color(c, 0, 1);
        glLightfv(L, GL_SPECULAR, c);
        /* the position is transformed by the modelview at this time */
        rand_matrix(GL_MODELVIEW);
        p[0] = rv(-3, 3);
        p[1] = rv(-3, 3);
        p[2] = rv(-3, 3);
        p[3] = chance(50) ? 0.0f : (chance(80) ? 1.0f : rf(0.3f, 2));
        glLightfv(L, GL_POSITION, p);
        if (chance(50)) {
            float sd[3] = {rv(-1, 1), rv(-1, 1), rv(-1, 1)};
            static const float cut[] = {180, 90, 45, 10, 0};
            float co = chance(50) ? cut[ri(5)] : rf(0, 90);
            glLightfv(L, GL_SPOT_DIRECTION, sd);
            glLightf(L, GL_SPOT_CUTOFF, co);
            glLightf(L, GL_SPOT_EXPONENT, chance(30) ? 0 : rf(0, 128));
            LOG("light %d pos %g %g %g %g spot %g %g %g cut %g\n", L - GL_LIGHT0, p[0], p[1], p[2],
                p[3], sd[0], sd[1], sd[2], co);
        } else
            LOG("light %d pos %g %g %g %g\n", L - GL_LIGHT0, p[0], p[1], p[2], p[3]);
        if (chance(50)) {
            glLightf(L, GL_CONSTANT_ATTENUATION, rf(0.2f, 2));
            glLightf(L, GL_LINEAR_ATTENUATION, chance(50) ? 0 : rf(0, 1));
            glLightf(L, GL_QUADRATIC_ATTENUATION, chance(50) ? 0 : rf(0, 1));
        }
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 0; i < 2; i++) {
        GLenum f = i ? GL_BACK : GL_FRONT;
        if (chance(20))
            continue;
        rand_color(c, 0, 0.5f);
        glMaterialfv(f, GL_EMISSION, c);
        rand_color(c, 0, 1);
        glMaterialfv(f, GL_AMBIENT, c);
        rand_color(c, 0, 1);
        glMaterialfv(f, GL_DIFFUSE, c);
        rand_color(c, 0, 1);
        glMaterialfv(f, GL_SPECULAR, c);
        glMaterialf(f, GL_SHININESS, chance(20) ? 0 : rf(0, 128));
    }
    if (chance(40)) {
        GLenum f = faces[ri(3)], m = cms[ri(5)];
        glColorMaterial(f, m);
        glEnable(GL_COLOR_MATERIAL);
        LOG("color material %#x %#x\n", f, m);
    }
    if (chance(50)) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        LOG("two side\n");
    }
    if (chance(40)) {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
        LOG("local viewer\n");
    }
    if (chance(40)) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        LOG("separate specular\n");
    }
    if (chance(40)) {
        rand_color(c, 0, 0.5f);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, c);
    }
}

static void rand_texgen(int unit)
{
    static const GLenum modes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP,
                                   GL_REFLECTION_MAP, GL_NORMAL_MAP};
    int k;
    glActiveTexture(GL_TEXTURE0 + unit);
    for (k = 0; k < 4; k++) {
        GLenum m;
        float pl[4];
        if (!chance(50))
            continue;
        m = modes[ri(k < 2 ? 5 : (k == 2 ? 5 : 2))];
        if (k == 2 && m == GL_SPHERE_MAP)
            m = GL_EYE_LINEAR;
        pl[0] = rv(-1, 1), pl[1] = rv(-1, 1), pl[2] = rv(-1, 1), pl[3] = rv(-1, 1);
        glTexGeni(GL_S + k, GL_TEXTURE_GEN_MODE, m);
        glTexGenfv(GL_S + k, GL_OBJECT_PLANE, pl);
        rand_matrix(GL_MODELVIEW);
        glTexGenfv(GL_S + k, GL_EYE_PLANE, pl);
        glEnable(GL_TEXTURE_GEN_S + k);
        LOG("texgen unit %d coord %d mode %#x plane %g %g %g %g\n", unit, k, m, pl[0], pl[1], pl[2],
            pl[3]);
    }
    if (chance(40)) {
        rand_matrix(GL_TEXTURE);
        LOG("texture matrix unit %d\n", unit);
    }
    if (chance(30)) {
        glEnable(GL_TEXTURE_2D);
        LOG("texture 2d enabled unit %d\n", unit);
    }
    glActiveTexture(GL_TEXTURE0);
}

static void rand_clip_planes(void)
{
    int n = ri(4), i;
    for (i = 0; i < n; i++) {
        double eq[4] = {rv(-1, 1), rv(-1, 1), rv(-1, 1), rv(-0.5f, 1)};
        GLenum p = GL_CLIP_PLANE0 + (GLenum)ri(6);
        rand_matrix(GL_MODELVIEW);
        glClipPlane(p, eq);
        glEnable(p);
        LOG("clip plane %d %g %g %g %g\n", p - GL_CLIP_PLANE0, eq[0], eq[1], eq[2], eq[3]);
    }
}

/* The current values the case starts with, set again after the draws:
 * Mesa 22.3's evaluators leave the evaluated colour, normal and texture
 * coordinates current, which §5.1 forbids ("Use of evaluators has no
 * effect on the current color, normal, or texture coordinates"). */
static struct vtx cur;
static void set_current(void)
{
    glColor4fv(cur.col);
    glSecondaryColor3fv(cur.sec);
    glNormal3fv(cur.nrm);
    glMultiTexCoord4fv(GL_TEXTURE0, cur.tc0);
    glMultiTexCoord4fv(GL_TEXTURE1, cur.tc1);
    glFogCoordf(cur.fog);
}

static void rand_state(void)
{
    static const GLenum pm[] = {GL_POINT, GL_LINE, GL_FILL};
    float c[4];
    int i;
    wneg = chance(30);
    if (chance(30)) {
        int x = ri(20) - 5, y = ri(20) - 5;
        glViewport(x, y, 10 + ri(80), 10 + ri(60));
        LOG("viewport %d %d\n", x, y);
    }
    if (chance(30)) {
        float n = rf(0, 1), f = rf(0, 1);
        glDepthRange(n, f);
        LOG("depth range %g %g\n", n, f);
    }
    rand_matrix(GL_PROJECTION);
    if (chance(60))
        rand_lighting();
    if (chance(40))
        rand_texgen(0);
    if (chance(25))
        rand_texgen(1);
    if (chance(30))
        rand_clip_planes();
    rand_matrix(GL_MODELVIEW);
    if (chance(30)) {
        glEnable(GL_NORMALIZE);
        LOG("normalize\n");
    }
    if (chance(30)) {
        glEnable(GL_RESCALE_NORMAL);
        LOG("rescale normal\n");
    }
    flat = 0;
    if (chance(40)) {
        glShadeModel(GL_FLAT);
        flat = 1;
        LOG("flat\n");
    }
    if (chance(40)) {
        GLenum f = pm[ri(3)], b = pm[ri(3)];
        glPolygonMode(GL_FRONT, f);
        glPolygonMode(GL_BACK, b);
        unfilled = f != GL_FILL || b != GL_FILL;
        LOG("polygon mode %#x %#x\n", f, b);
    }
    if (chance(30)) {
        static const GLenum cf[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
        GLenum f = cf[ri(3)];
        glCullFace(f);
        glEnable(GL_CULL_FACE);
        LOG("cull %#x\n", f);
    }
    if (chance(30)) {
        glFrontFace(GL_CW);
        LOG("front face CW\n");
    }
    if (chance(20)) {
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
        LOG("fog coord src\n");
    }
    if (chance(15))
        glEnable(GL_FOG);
    /* current values */
    rand_color(cur.col, -0.2f, 1.2f);
    rand_color(cur.sec, 0, 1);
    cur.nrm[0] = rv(-1, 1), cur.nrm[1] = rv(-1, 1), cur.nrm[2] = rv(-1, 1);
    rand_color(cur.tc0, -1, 1);
    rand_color(cur.tc1, -1, 1);
    cur.fog = rf(0, 3);
    set_current();
    (void)c;
    (void)i;
    use_col = chance(60);
    use_sec = chance(30);
    use_nrm = chance(60);
    use_tc0 = chance(50);
    use_tc1 = chance(30);
    use_fog = chance(20);
    use_edge = chance(40);
    /* Mesa 22.3 feeds back nothing for LINE/POINT polygons once an edge
     * flag was given; TNLFUZZ_EDGES=1 keeps them anyway. */
    if (unfilled && !getenv("TNLFUZZ_EDGES"))
        use_edge = 0;
    LOG("per-vertex col %d sec %d nrm %d tc0 %d tc1 %d fog %d edge %d\n", use_col, use_sec, use_nrm,
        use_tc0, use_tc1, use_fog, use_edge);
}

/* ------------------------------------------------------------ output */

static GLfloat fbuf[8192];
static GLuint sbuf[1024];

static void print_feedback(GLint n, GLenum type)
{
    int i = 0, per;
    per = type == GL_2D ? 2 : type == GL_3D ? 3 : type == GL_3D_COLOR ? 7 : type == GL_3D_COLOR_TEXTURE ? 11 : 12;
    printf("feedback n %d\n", n);
    if (n < 0)
        n = 0; /* overflow: contents unspecified beyond */
    while (i < n) {
        int tok = (int)fbuf[i++], nvx = 0, k;
        switch (tok) {
        case GL_POINT_TOKEN: printf("POINT"); nvx = 1; break;
        case GL_LINE_TOKEN: printf("LINE"); nvx = 2; break;
        case GL_LINE_RESET_TOKEN: printf("LINE_RESET"); nvx = 2; break;
        case GL_POLYGON_TOKEN: nvx = (int)fbuf[i++]; printf("POLYGON %d", nvx); break;
        case GL_BITMAP_TOKEN: printf("BITMAP"); nvx = 1; break;
        case GL_DRAW_PIXEL_TOKEN: printf("DRAW_PIXEL"); nvx = 1; break;
        case GL_COPY_PIXEL_TOKEN: printf("COPY_PIXEL"); nvx = 1; break;
        case GL_PASS_THROUGH_TOKEN: printf("PASS %g\n", fbuf[i++]); continue;
        default: printf("BADTOKEN %g\n", fbuf[i - 1]); return;
        }
        printf("\n");
        for (k = 0; k < nvx && i + per <= n; k++) {
            pf(" v", &fbuf[i], per);
            i += per;
        }
    }
}

static void print_select(GLint n)
{
    int i = 0, h;
    printf("select hits %d\n", n);
    for (h = 0; h < n && i < 1024; h++) {
        int names = (int)sbuf[i], k;
        printf(" hit names %d z %.6f %.6f :", names, sbuf[i + 1] / 4294967295.0, sbuf[i + 2] / 4294967295.0);
        for (k = 0; k < names; k++)
            printf(" %u", sbuf[i + 3 + k]);
        printf("\n");
        i += 3 + names;
    }
}

static void print_raster(void)
{
    float v[4];
    GLboolean b;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
    printf("raster valid %d\n", b);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, v);
    pf(" pos", v, 4);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, v);
    pf(" color", v, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    pf(" dist", v, 1);
    glActiveTexture(GL_TEXTURE0);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    pf(" tex0", v, 4);
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
    pf(" tex1", v, 4);
    glActiveTexture(GL_TEXTURE0);
}

static void draw_something(int path)
{
    if (path < 35) {
        LOG("immediate %s %d\n", prim_name(mode), nv);
        draw_immediate();
    } else if (path < 60) {
        draw_arrays_path(ri(4));
    } else if (path < 68) {
        draw_interleaved();
    } else if (path < 78) {
        float r[4] = {rv(-1.5f, 1.5f), rv(-1.5f, 1.5f), rv(-1.5f, 1.5f), rv(-1.5f, 1.5f)};
        LOG("glRect %g %g %g %g\n", r[0], r[1], r[2], r[3]);
        if (use_nrm)
            glNormal3fv(vs[0].nrm);
        if (use_col)
            glColor4fv(vs[0].col);
        glRectf(r[0], r[1], r[2], r[3]);
    } else {
        draw_eval();
    }
}

static void run_case(uint64_t seed, int c)
{
    static const GLenum fbt[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    unsigned char *buf = calloc(W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLenum type;
    GLint n;
    int listmode, err, path;
    GLuint list = 0;
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("no context\n");
        exit(2);
    }
    rs = seed * 0x9E3779B97F4A7C15ull + (uint64_t)c * 0xD1B54A32D192ED03ull + 1;
    rnd();
    rnd();
    printf("case %d\n", c);
    unfilled = 0;
    rand_state();
    rand_prim();
    /* Mesa 22.3 feeds back each vertex's own colour under GL_FLAT
     * (softgl: the provoking vertex's, §2.14.8): cmp.py skips the colours */
    if (flat)
        printf("shade flat\n");
    type = fbt[ri(5)];
    path = ri(100);
    listmode = chance(25);
    if (listmode) {
        GLenum lm = chance(50) ? GL_COMPILE : GL_COMPILE_AND_EXECUTE;
        /* Mesa 22.3 doubles every evaluated vertex of a list compiled with
         * GL_COMPILE_AND_EXECUTE when it is called */
        if (path >= 78)
            lm = GL_COMPILE;
        list = glGenLists(1);
        glNewList(list, lm);
        LOG("display list\n");
    }
    {
        int fsize = chance(10) ? 30 + ri(40) : 8192;
        if (getenv("TNLFUZZ_FBSIZE"))
            fsize = atoi(getenv("TNLFUZZ_FBSIZE"));
        uint64_t save = rs;
        /* feedback */
        glFeedbackBuffer(fsize, type, fbuf);
        if (!listmode) {
            glRenderMode(GL_FEEDBACK);
            glPushMatrix();
            draw_something(path);
            glPopMatrix();
        } else {
            glPushMatrix();
            draw_something(path);
            glPopMatrix();
            glEndList();
            glRenderMode(GL_FEEDBACK);
            glCallList(list);
        }
        n = glRenderMode(GL_RENDER);
        printf("feedback type %#x\n", type);
        print_feedback(n, type);
        if (getenv("TNLFUZZ_CLIPDUMP")) {
            /* the same draw with everything inside: clip coordinates */
            float sc = (float)atof(getenv("TNLFUZZ_CLIPDUMP")), pm[16];
            uint64_t save2 = rs;
            glGetFloatv(GL_PROJECTION_MATRIX, pm);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glScalef(sc, sc, sc);
            glMultMatrixf(pm);
            glMatrixMode(GL_MODELVIEW);
            glFeedbackBuffer(8192, GL_4D_COLOR_TEXTURE, fbuf);
            glRenderMode(GL_FEEDBACK);
            if (list)
                glCallList(list);
            else {
                rs = save;
                glPushMatrix();
                draw_something(path);
                glPopMatrix();
            }
            n = glRenderMode(GL_RENDER);
            printf("clipdump scale %g\n", sc);
            print_feedback(n, GL_4D_COLOR_TEXTURE);
            glMatrixMode(GL_PROJECTION);
            glLoadMatrixf(pm);
            glMatrixMode(GL_MODELVIEW);
            rs = save2;
        }
        err = glGetError();
        if (err)
            printf("error %#x\n", err);
        /* the same draw in selection mode */
        if (chance(40)) {
            glSelectBuffer(1024, sbuf);
            glRenderMode(GL_SELECT);
            glInitNames();
            glPushName(7);
            if (list)
                glCallList(list);
            else {
                rs = save; /* the same draws */
                glPushMatrix();
                draw_something(path);
                glPopMatrix();
            }
            n = glRenderMode(GL_RENDER);
            print_select(n);
        }
    }
    /* raster positions */
    if (path >= 78 && !getenv("TNLFUZZ_EVAL_CURRENT"))
        set_current();
    {
        int k;
        for (k = 0; k < 2; k++) {
            float p[4] = {rv(-1.5f, 1.5f), rv(-1.5f, 1.5f), rv(-1.5f, 1.5f), 1};
            if (chance(30))
                p[3] = rf(wneg ? -1 : 0.2f, 2);
            if (use_col)
                glColor4fv(vs[k].col);
            if (use_nrm)
                glNormal3fv(vs[k].nrm);
            if (use_tc0)
                glMultiTexCoord4fv(GL_TEXTURE0, vs[k].tc0);
            if (use_tc1)
                glMultiTexCoord4fv(GL_TEXTURE1, vs[k].tc1);
            if (use_sec)
                glSecondaryColor3fv(vs[k].sec);
            if (use_fog)
                glFogCoordf(vs[k].fog);
            LOG("glRasterPos4f %g %g %g %g\n", p[0], p[1], p[2], p[3]);
            glRasterPos4fv(p);
            print_raster();
            {
                /* the same point through the vertex path: what §2.13's "just
                 * as is done for a vertex" gives (cmp.py accepts a raster
                 * colour or unit-0 coordinate that matches it) */
                GLint m;
                GLenum pm = GL_FILL;
                glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, fbuf);
                glRenderMode(GL_FEEDBACK);
                glBegin(GL_POINTS);
                glVertex4fv(p);
                glEnd();
                m = glRenderMode(GL_RENDER);
                (void)pm;
                if (m == 13)
                    pf(" asvertex", &fbuf[1], 12);
                else
                    printf(" asvertex none %d\n", m);
            }
        }
    }
    err = glGetError();
    if (err)
        printf("error %#x\n", err);
    OSMesaDestroyContext(ctx);
    free(buf);
}

int main(int argc, char **argv)
{
    uint64_t seed = argc > 1 ? strtoull(argv[1], NULL, 10) : 1;
    int n = argc > 2 ? atoi(argv[2]) : 200, first = argc > 3 ? atoi(argv[3]) : 0, c;
    logcalls = getenv("TNLFUZZ_LOG") != NULL;
    for (c = first; c < first + n; c++)
        run_case(seed, c);
    return 0;
}
