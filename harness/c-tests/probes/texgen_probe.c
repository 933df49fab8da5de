/* texgen_probe.c - measures texture coordinate generation (GL 1.5 §2.11.4)
 * of the system libOSMesa (llvmpipe) for softgl's src/texture/texgen.rs.
 *
 * Build and run (needs the system OSMesa; not part of any test run):
 *   gcc -O1 -Wall texgen_probe.c -o /tmp/texgen_probe -lOSMesa -lm
 *   /tmp/texgen_probe > out.txt
 *
 * Generated coordinates are read directly with glRenderMode(GL_FEEDBACK)
 * and GL_3D_COLOR_TEXTURE (the texture matrix stays the identity; unit 0
 * has a complete 1x1 texture enabled, without which Mesa passes the current
 * texture coordinates through untouched). Floats are
 * printed as their IEEE bit patterns (8 hex digits). Output lines:
 *
 *   cfg <name>
 *   mv <16 floats>             modelview when drawing (column-major, read back)
 *   normalize <0|1>            GL_NORMALIZE
 *   gen <coord 0..3> <enabled 0|1> <mode hex> <object plane 4> <eye plane 4 as read back>
 *   v <object xyzw 4> <normal 3> <current texcoord 4> <generated texcoord 4>
 *     <eye-space normal 3: the s, t, r of a second pass with NORMAL_MAP>
 *   end
 *   plane <mv at glTexGen 16> <plane given 4> <eye plane read back 4>
 *   note ...                   errors and initial values
 *
 * softgl's unit tests read this output (src/texture/testdata/texgen_mesa.txt). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char fb[16 * 16 * 4];

static unsigned bits(float f)
{
    unsigned u;
    memcpy(&u, &f, 4);
    return u;
}
static void pf(const float *v, int n)
{
    for (int i = 0; i < n; i++) printf(" %08x", bits(v[i]));
}

static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
static const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};

typedef struct { float obj[4], n[3], tc[4]; } Vtx;

static unsigned lcg_state = 777;
static float frand(float lo, float hi)
{
    lcg_state = lcg_state * 1103515245u + 12345u;
    return lo + (hi - lo) * ((lcg_state >> 8) & 0xffff) / 65535.0f;
}

static Vtx vtx[64];
static int nvtx;

static void random_vertices(int n, int unit_normals)
{
    nvtx = n;
    for (int i = 0; i < n; i++) {
        Vtx *v = &vtx[i];
        v->obj[0] = frand(-3, 3); v->obj[1] = frand(-3, 3); v->obj[2] = frand(-6, -1);
        v->obj[3] = (i % 5 == 4) ? frand(0.5f, 2) : 1.0f;
        float nx = frand(-1, 1), ny = frand(-1, 1), nz = frand(-1, 1);
        if (unit_normals) {
            float l = sqrtf(nx * nx + ny * ny + nz * nz);
            nx /= l; ny /= l; nz /= l;
        }
        v->n[0] = nx; v->n[1] = ny; v->n[2] = nz;
        v->tc[0] = frand(-1, 1); v->tc[1] = frand(-1, 1); v->tc[2] = frand(-1, 1); v->tc[3] = frand(0.5f, 1.5f);
    }
}

static GLfloat fbuf[64 * 16];

/* Draws the vertices as points in feedback mode; their texture
 * coordinates to tc. */
static void feedback(float tc[][4])
{
    glFeedbackBuffer(64 * 16, GL_3D_COLOR_TEXTURE, fbuf);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i < nvtx; i++) {
        glNormal3fv(vtx[i].n);
        glTexCoord4fv(vtx[i].tc);
        glVertex4fv(vtx[i].obj);
    }
    glEnd();
    int n = glRenderMode(GL_RENDER);
    /* GL_POINT_TOKEN x y z r g b a s t r q */
    int k = 0, i = 0;
    while (k < n && i < nvtx) {
        if (fbuf[k] != GL_POINT_TOKEN) { printf("note unexpected token %g\n", fbuf[k]); break; }
        memcpy(tc[i], &fbuf[k + 8], sizeof tc[i]);
        k += 12; i++;
    }
    if (i != nvtx) printf("note only %d of %d points came back (clipped?)\n", i, nvtx);
}

/* Prints the state and the vertices with their generated coordinates. */
static void draw(const char *name)
{
    printf("cfg %s\n", name);
    float mv[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    printf("mv"); pf(mv, 16); printf("\n");
    printf("normalize %d\n", glIsEnabled(GL_NORMALIZE) ? 1 : 0);
    for (int c = 0; c < 4; c++) {
        GLint mode;
        float op[4], ep[4];
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, &mode);
        glGetTexGenfv(coords[c], GL_OBJECT_PLANE, op);
        glGetTexGenfv(coords[c], GL_EYE_PLANE, ep);
        printf("gen %d %d %x", c, glIsEnabled(gens[c]) ? 1 : 0, mode);
        pf(op, 4); pf(ep, 4); printf("\n");
    }
    static float gen_tc[64][4], eye_n[64][4];
    feedback(gen_tc);
    /* Mesa's eye-space normals: the same vertices again with NORMAL_MAP on
     * S, T, R (the generated s, t, r are the transformed normal). */
    GLint mode[4];
    GLboolean on[4];
    for (int c = 0; c < 4; c++) {
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, &mode[c]);
        on[c] = glIsEnabled(gens[c]);
        if (c < 3) {
            glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
            glEnable(gens[c]);
        }
    }
    feedback(eye_n);
    for (int c = 0; c < 4; c++) {
        glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, mode[c]);
        if (on[c]) glEnable(gens[c]); else glDisable(gens[c]);
    }
    for (int i = 0; i < nvtx; i++) {
        printf("v"); pf(vtx[i].obj, 4); pf(vtx[i].n, 3); pf(vtx[i].tc, 4); pf(gen_tc[i], 4);
        pf(eye_n[i], 3); printf("\n");
    }
    printf("end\n");
}

static void mode_all(GLenum mode, int mask)
{
    for (int c = 0; c < 4; c++) {
        if (mask & (1 << c)) {
            glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, mode);
            glEnable(gens[c]);
        } else {
            glDisable(gens[c]);
        }
    }
}

static void reset(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_NORMALIZE);
    const float s[4] = {1, 0, 0, 0}, t[4] = {0, 1, 0, 0}, z[4] = {0, 0, 0, 0};
    for (int c = 0; c < 4; c++) {
        const float *p = c == 0 ? s : c == 1 ? t : z;
        glTexGenfv(coords[c], GL_OBJECT_PLANE, p);
        glTexGenfv(coords[c], GL_EYE_PLANE, p);
        glTexGeni(coords[c], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glDisable(gens[c]);
    }
}

/* A modelview: rotate about an arbitrary axis, translate, scale. */
static void mv_general(void)
{
    glLoadIdentity();
    glTranslatef(0.5f, -1.25f, -2.0f);
    glRotatef(33.0f, 1.0f, 2.0f, 3.0f);
    glScalef(1.5f, 0.75f, 2.0f);
}

static void planes(void)
{
    const float p[4][4] = {{0.5f, -0.25f, 0.125f, 0.75f},
                           {-0.3f, 0.7f, 0.2f, -0.1f},
                           {0.11f, 0.22f, -0.33f, 0.44f},
                           {0.0f, 0.0f, 0.5f, 1.0f}};
    for (int c = 0; c < 4; c++) {
        glTexGenfv(coords[c], GL_OBJECT_PLANE, p[c]);
        glTexGenfv(coords[c], GL_EYE_PLANE, p[c]);
    }
}

static void print_plane(const float *given, GLenum coord)
{
    float mv[16], ep[4];
    glGetFloatv(GL_MODELVIEW_MATRIX, mv);
    glTexGenfv(coord, GL_EYE_PLANE, given);
    glGetTexGenfv(coord, GL_EYE_PLANE, ep);
    printf("plane"); pf(mv, 16); pf(given, 4); pf(ep, 4); printf("\n");
}

/* Eye planes as stored for various modelviews at specification time. */
static void eye_planes(void)
{
    const float p[4] = {0.5f, -0.25f, 0.125f, 0.75f}, q[4] = {-0.3f, 0.7f, 0.2f, -0.1f};
    reset();
    print_plane(p, GL_S);
    glTranslatef(1.5f, -2.0f, 3.25f);
    print_plane(p, GL_S);
    glLoadIdentity(); glScalef(2.0f, 4.0f, 0.5f);
    print_plane(p, GL_S);
    glLoadIdentity(); glScalef(3.0f, 3.0f, 3.0f);
    print_plane(q, GL_T);
    glLoadIdentity(); glRotatef(90.0f, 0, 0, 1);
    print_plane(p, GL_S);
    glLoadIdentity(); glRotatef(30.0f, 0, 1, 0);
    print_plane(q, GL_T);
    glLoadIdentity(); glRotatef(30.0f, 0, 1, 0); glTranslatef(1, 2, 3);
    print_plane(q, GL_T);
    mv_general();
    print_plane(p, GL_S);
    print_plane(q, GL_T);
    const float m[16] = {1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5f, 0, 0, 1};
    glLoadMatrixf(m);
    print_plane(q, GL_T);
    glLoadIdentity(); glFrustum(-1, 1, -1, 1, 1, 10);
    print_plane(q, GL_T);
    /* Mesa keeps the bottom row of the previous inverse when it inverts a
     * matrix it classifies as 2D/3D (invert_matrix_3d* write rows 0-2
     * only): the same shear right after the frustum's inverse was formed
     * reads back (-1.7, 0.7, 0.245, 0.795) instead of (-1.7, 0.7, 0.2, 0.75). */
    glLoadMatrixf(m);
    {
        float ep[4];
        glTexGenfv(GL_T, GL_EYE_PLANE, q);
        glGetTexGenfv(GL_T, GL_EYE_PLANE, ep);
        printf("note shear after frustum (stale inverse row): %.9g %.9g %.9g %.9g\n", ep[0], ep[1], ep[2], ep[3]);
    }
    const float sing[16] = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glLoadMatrixf(sing);
    print_plane(q, GL_R);
    reset();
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
        printf("note %-66s -> %s\n", #call, errname(glGetError()));        \
    } while (0)

static void errors(void)
{
    reset();
    GLint iv[4];
    GLfloat fv[4];
    GLdouble dv[4];
    for (int c = 0; c < 4; c++) {
        glGetTexGeniv(coords[c], GL_TEXTURE_GEN_MODE, iv);
        glGetTexGenfv(coords[c], GL_OBJECT_PLANE, fv);
        printf("note initial coord %d mode 0x%x object plane %g %g %g %g", c, iv[0], fv[0], fv[1], fv[2], fv[3]);
        glGetTexGenfv(coords[c], GL_EYE_PLANE, fv);
        printf(" eye plane %g %g %g %g\n", fv[0], fv[1], fv[2], fv[3]);
    }
    ERR(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    ERR(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    ERR(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    ERR(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    ERR(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP));
    ERR(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP));
    ERR(glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    ERR(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR));
    ERR(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
    ERR(glTexGeni(GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
    ERR(glTexGeni(GL_S, GL_TEXTURE_GEN_S, GL_EYE_LINEAR));
    ERR(glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0f));
    ERR(glTexGenf(GL_S, GL_TEXTURE_GEN_MODE, 9216.9f)); /* GL_EYE_LINEAR = 0x2400 = 9216 */
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv);
    printf("note mode after 9216.9f = 0x%x\n", iv[0]);
    ERR(glGetTexGeniv(GL_S, GL_TEXTURE_GEN_S, iv));
    ERR(glGetTexGeniv(GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_MODE, iv));
    const double pd[4] = {0.1, 2.7, -3.5, 1e-3};
    glTexGendv(GL_S, GL_OBJECT_PLANE, pd);
    glGetTexGendv(GL_S, GL_OBJECT_PLANE, dv);
    printf("note object plane set double (0.1,2.7,-3.5,1e-3) reads double %.17g %.17g %.17g %.17g\n", dv[0], dv[1], dv[2], dv[3]);
    glGetTexGeniv(GL_S, GL_OBJECT_PLANE, iv);
    printf("note same plane geti %d %d %d %d\n", iv[0], iv[1], iv[2], iv[3]);
    GLboolean b;
    glGetBooleanv(GL_TEXTURE_GEN_S, &b);
    printf("note GL_TEXTURE_GEN_S initially %d\n", b);
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, 16, 16)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, 16, 16);
    /* A projection wide enough that no point is clipped away. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-100, 100, -100, 100, -100, 100);
    /* Mesa's fixed-function vertex program only generates coordinates for
     * a unit whose texturing is enabled with a complete texture. */
    const unsigned char white[4] = {255, 255, 255, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);

    random_vertices(32, 1);
    reset(); planes();
    mode_all(GL_OBJECT_LINEAR, 15);
    draw("OBJECT_LINEAR_identity");
    mv_general();
    draw("OBJECT_LINEAR_general_mv");

    reset(); planes(); /* eye planes given with the identity */
    mode_all(GL_EYE_LINEAR, 15);
    draw("EYE_LINEAR_identity");
    mv_general();
    draw("EYE_LINEAR_planes_at_identity_drawn_general");
    reset(); mv_general(); planes(); /* eye planes given with the general modelview */
    mode_all(GL_EYE_LINEAR, 15);
    glLoadIdentity(); glTranslatef(0.25f, 0.5f, -1.0f); glRotatef(-20.0f, 0, 1, 0);
    draw("EYE_LINEAR_planes_at_general_drawn_other");

    reset();
    mode_all(GL_SPHERE_MAP, 3);
    draw("SPHERE_MAP_identity");
    glTranslatef(0.0f, 0.0f, -2.0f); glRotatef(90.0f, 0, 0, 1);
    draw("SPHERE_MAP_translate_rot90");
    mv_general(); glEnable(GL_NORMALIZE);
    draw("SPHERE_MAP_general_normalize");

    reset();
    mode_all(GL_REFLECTION_MAP, 7);
    draw("REFLECTION_MAP_identity");
    glTranslatef(1.0f, -0.5f, -3.0f); glRotatef(180.0f, 1, 0, 0);
    draw("REFLECTION_MAP_translate_rot180");
    mv_general(); glEnable(GL_NORMALIZE);
    draw("REFLECTION_MAP_general_normalize");

    reset();
    mode_all(GL_NORMAL_MAP, 7);
    draw("NORMAL_MAP_identity");
    glScalef(2.0f, 2.0f, 2.0f); glEnable(GL_NORMALIZE);
    draw("NORMAL_MAP_scale2_normalize");
    mv_general(); glEnable(GL_NORMALIZE);
    draw("NORMAL_MAP_general_normalize");

    reset();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); glEnable(GL_TEXTURE_GEN_S);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); glEnable(GL_TEXTURE_GEN_T);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); glEnable(GL_TEXTURE_GEN_R);
    glTranslatef(0.0f, 0.0f, -1.0f);
    draw("SPHERE_ST_REFLECTION_R");

    reset(); planes();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); glEnable(GL_TEXTURE_GEN_S);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR); glEnable(GL_TEXTURE_GEN_T);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP); glDisable(GL_TEXTURE_GEN_R);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); glEnable(GL_TEXTURE_GEN_Q);
    glTranslatef(0.0f, 0.0f, -2.0f);
    draw("MIXED_sphere_eye_off_object");
    random_vertices(16, 0); /* non-unit normals, no GL_NORMALIZE */
    draw("MIXED_non_unit_normals");
    reset();
    mode_all(GL_SPHERE_MAP, 3);
    draw("SPHERE_MAP_non_unit_normals");

    eye_planes();
    errors();
    OSMesaDestroyContext(ctx);
    return 0;
}
