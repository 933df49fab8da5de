/* eval_query.c - the errors and queries of evaluators (GL 1.5 §5.1,
 * refpages glMap1, glMap2, glGetMap, glMapGrid, glEvalMesh, glEvalCoord,
 * glEvalPoint) and occlusion queries (§4.1.7, §6.1.12, refpages
 * glBeginQuery, glGenQueries, glDeleteQueries, glIsQuery, glGetQueryiv,
 * glGetQueryObject), through the C ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa, so every expected
 * value here holds on the reference too; the few where softgl differs from
 * Mesa are skipped there (argv[1] == "mesa"). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/osmesa.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64

static int on_mesa;
static unsigned char *pixels;

static const unsigned char *px(int x, int y)
{
    return pixels + 4 * (y * W + x);
}

static int near(int a, int b)
{
    return a - b <= 1 && b - a <= 1;
}

static void eval_state(void)
{
    GLint iv[8] = {0};
    GLfloat fv[16] = {0};
    GLdouble dv[4] = {0};
    GLboolean bv = GL_TRUE;
    glGetIntegerv(GL_MAX_EVAL_ORDER, iv);
    CHECK(iv[0] == 30, "GL_MAX_EVAL_ORDER is 30 (Mesa's)");
    glGetMapiv(GL_MAP1_VERTEX_4, GL_ORDER, iv);
    CHECK(iv[0] == 1, "initial map order 1");
    glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, iv);
    CHECK(iv[0] == 1 && iv[1] == 1, "initial 2-D orders 1, 1");
    glGetMapfv(GL_MAP2_COLOR_4, GL_DOMAIN, fv);
    CHECK(fv[0] == 0 && fv[1] == 1 && fv[2] == 0 && fv[3] == 1, "initial 2-D domain");
    glGetMapfv(GL_MAP1_VERTEX_4, GL_COEFF, fv);
    CHECK(fv[0] == 0 && fv[1] == 0 && fv[2] == 0 && fv[3] == 1, "initial vertex map (0,0,0,1)");
    glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, fv);
    CHECK(fv[0] == 0 && fv[1] == 0 && fv[2] == 1, "initial normal map (0,0,1)");
    glGetMapfv(GL_MAP2_COLOR_4, GL_COEFF, fv);
    CHECK(fv[0] == 1 && fv[1] == 1 && fv[2] == 1 && fv[3] == 1, "initial colour map (1,1,1,1)");
    glGetMapfv(GL_MAP1_INDEX, GL_COEFF, fv);
    CHECK(fv[0] == 1, "initial index map 1");
    glGetMapfv(GL_MAP2_TEXTURE_COORD_4, GL_COEFF, fv);
    CHECK(fv[0] == 0 && fv[1] == 0 && fv[2] == 0 && fv[3] == 1, "initial texture map (0,0,0,1)");
    glGetFloatv(GL_MAP1_GRID_DOMAIN, fv);
    CHECK(fv[0] == 0 && fv[1] == 1, "initial GL_MAP1_GRID_DOMAIN");
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
    CHECK(iv[0] == 1 && iv[1] == 1, "initial GL_MAP2_GRID_SEGMENTS");
    CHECK(!glIsEnabled(GL_MAP1_VERTEX_3) && !glIsEnabled(GL_MAP2_TEXTURE_COORD_1), "maps start disabled");
    glGetBooleanv(GL_AUTO_NORMAL, &bv);
    CHECK(bv == GL_FALSE, "GL_AUTO_NORMAL starts off");
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_MAP2_INDEX);
    EXPECT_ERR(GL_NO_ERROR, "the evaluator enables are capabilities");
    CHECK(glIsEnabled(GL_AUTO_NORMAL) && glIsEnabled(GL_MAP2_INDEX), "glIsEnabled sees them");
    glGetBooleanv(GL_MAP2_INDEX, &bv);
    CHECK(bv == GL_TRUE, "glGetBooleanv(GL_MAP2_INDEX)");
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_INDEX);
    CHECK(!glIsEnabled(GL_AUTO_NORMAL) && !glIsEnabled(GL_MAP2_INDEX), "and disabled again");

    /* glMapGrid */
    glMapGrid1d(7, 0.25, -2.0);
    EXPECT_ERR(GL_NO_ERROR, "glMapGrid1d, u2 < u1 is fine");
    glGetDoublev(GL_MAP1_GRID_DOMAIN, dv);
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, iv);
    CHECK(dv[0] == 0.25 && dv[1] == -2.0 && iv[0] == 7, "grid 1 domain and segments");
    glMapGrid1f(0, 0.0f, 1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glMapGrid1f(n = 0)");
    glMapGrid2f(3, 0.0f, 1.0f, -1, 0.0f, 1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glMapGrid2f(vn < 0)");
    glMapGrid2f(-3, 0.0f, 1.0f, 2, 0.0f, 1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glMapGrid2f(un < 0)");
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, iv);
    CHECK(iv[0] == 7, "a failed glMapGrid changes nothing");
    glBegin(GL_POINTS);
    glMapGrid2d(2, 0, 1, 2, 0, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMapGrid2d inside begin/end");
    glMapGrid2f(4, 1.0f, 1.0f, 5, -1.0f, 3.0f);
    glGetFloatv(GL_MAP2_GRID_DOMAIN, fv);
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
    CHECK(fv[0] == 1 && fv[1] == 1 && fv[2] == -1 && fv[3] == 3 && iv[0] == 4 && iv[1] == 5,
          "grid 2 domain and segments (u1 = u2 allowed)");
    EXPECT_ERR(GL_NO_ERROR, "grids: no stray error");
}

static void map_errors(void)
{
    static const GLfloat pts[4 * 5] = {1, 2, 3, 4, 99, 5, 6, 7, 8, 99, 9, 10, 11, 12, 99, 13, 14, 15, 16, 99};
    static const GLdouble dpts[3] = {0.1, 0.2, 0.3};
    GLfloat fv[32] = {0};
    GLdouble dv[4] = {0};
    GLint iv[4] = {0};
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 2.0f, 5, 4, pts);
    EXPECT_ERR(GL_NO_ERROR, "glMap1f with a stride of 5");
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, fv);
    CHECK(fv[0] == 1 && fv[3] == 4 && fv[4] == 5 && fv[15] == 16, "the points are packed, padding dropped");
    glGetMapiv(GL_MAP1_COLOR_4, GL_ORDER, iv);
    CHECK(iv[0] == 4, "GL_ORDER");
    glGetMapdv(GL_MAP1_COLOR_4, GL_DOMAIN, dv);
    CHECK(dv[0] == 0.0 && dv[1] == 2.0, "GL_DOMAIN");
    glMap1f(GL_MAP1_COLOR_4, 1.0f, 1.0f, 4, 2, pts);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(u1 = u2)");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 3, 2, pts);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(stride < k)");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 0, pts);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(order 0)");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 31, pts);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(order > GL_MAX_EVAL_ORDER)");
    glMap1f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, pts);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap1f(a GL_MAP2 target)");
    glMap1f(GL_TEXTURE_2D, 0.0f, 1.0f, 4, 2, pts);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap1f(GL_TEXTURE_2D)");
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, NULL);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1f(NULL points), as Mesa");
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, pts);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap1f inside begin/end");
    glActiveTexture(GL_TEXTURE1);
    glMap1f(GL_MAP1_TEXTURE_COORD_1, 0.0f, 1.0f, 1, 2, pts);
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap1f with GL_ACTIVE_TEXTURE not GL_TEXTURE0");
    glMap2f(GL_MAP2_TEXTURE_COORD_1, 0.0f, 1.0f, 1, 2, 0.0f, 1.0f, 2, 2, pts);
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap2f with GL_ACTIVE_TEXTURE not GL_TEXTURE0");
    glActiveTexture(GL_TEXTURE0);
    glGetMapiv(GL_MAP1_COLOR_4, GL_ORDER, iv);
    glGetMapfv(GL_MAP1_COLOR_4, GL_DOMAIN, fv);
    CHECK(iv[0] == 4 && fv[1] == 2.0f, "failed glMap1f calls changed nothing");

    glMap1d(GL_MAP1_VERTEX_3, -1.0, 1.0, 1, 1, dpts);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap1d(stride 1 < 3)");
    glMap1d(GL_MAP1_TEXTURE_COORD_3, -1.0, 1.0, 3, 1, dpts);
    glGetMapdv(GL_MAP1_TEXTURE_COORD_3, GL_COEFF, dv);
    CHECK(dv[0] == (double)(float)0.1 && dv[2] == (double)(float)0.3, "glMap1d keeps floats, as Mesa");

    /* glMap2: R_ij at i*ustride + j*vstride, returned u-major. */
    static const GLfloat m2[2 * 2 * 3] = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 1};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, m2);
    EXPECT_ERR(GL_NO_ERROR, "glMap2f");
    glGetMapfv(GL_MAP2_VERTEX_3, GL_COEFF, fv);
    CHECK(fv[3] == 1 && fv[4] == 0 && fv[6] == 0 && fv[7] == 1 && fv[11] == 1,
          "glMap2 points in u-major order");
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, iv);
    CHECK(iv[0] == 2 && iv[1] == 2, "glMap2 orders");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 1, 1, 6, 2, m2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(v1 = v2)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 6, 2, m2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(ustride < k)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, m2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(vstride < k)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 31, m2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(vorder > GL_MAX_EVAL_ORDER)");
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, -2, 0, 1, 6, 2, m2);
    EXPECT_ERR(GL_INVALID_VALUE, "glMap2f(uorder < 1)");
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, m2);
    EXPECT_ERR(GL_INVALID_ENUM, "glMap2f(a GL_MAP1 target)");
    glBegin(GL_POINTS);
    glMap2d(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, (const GLdouble *)NULL);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glMap2d inside begin/end");

    /* glGetMap */
    static const GLfloat idx[2] = {1.6f, -2.5f};
    glMap1f(GL_MAP1_INDEX, -0.5f, 2.5f, 1, 2, idx);
    glGetMapiv(GL_MAP1_INDEX, GL_COEFF, iv);
    CHECK(iv[0] == 2 && iv[1] == -3, "glGetMapiv rounds to nearest, halves away from 0");
    glGetMapiv(GL_MAP1_INDEX, GL_DOMAIN, iv);
    CHECK(iv[0] == -1 && iv[1] == 3, "glGetMapiv rounds the domain");
    glGetMapfv(GL_MAP1_INDEX, GL_COEFF + 3, fv);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetMapfv(bad query)");
    glGetMapfv(GL_TEXTURE_2D, GL_ORDER, fv);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetMapfv(bad target)");
    glBegin(GL_POINTS);
    glGetMapdv(GL_MAP1_INDEX, GL_ORDER, dv);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetMapdv inside begin/end");

    /* glEvalMesh */
    glEvalMesh1(GL_FILL, 0, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glEvalMesh1(GL_FILL)");
    glEvalMesh2(GL_POLYGON, 0, 1, 0, 1);
    EXPECT_ERR(GL_INVALID_ENUM, "glEvalMesh2(bad mode)");
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glEvalMesh1 inside begin/end");
    glBegin(GL_POINTS);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glEvalMesh2 inside begin/end");
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEvalCoord2d(0.5, 0.5);
    glEvalPoint1(1);
    glEvalPoint2(1, 1);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glEvalCoord and glEvalPoint are legal inside begin/end");
}

/* Evaluation through the pipeline: pixels and current values. */
static void evaluation(void)
{
    GLfloat fv[4];
    static const GLfloat line[2][3] = {{-1, -1, 0}, {1, 1, 0}};
    static const GLfloat col[2][4] = {{1, 0, 0, 1}, {0, 0, 1, 1}};
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 2, &col[0][0]);
    glEnable(GL_MAP1_COLOR_4);
    glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glFinish();
    CHECK(px(32, 32)[0] == 0, "no vertex map enabled: nothing drawn");
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);   /* (0, 0): pixel (32, 32) */
    glEvalCoord1f(0.25f);  /* (-0.5, -0.5): pixel (16, 16) */
    glEnd();
    glFinish();
    CHECK(near(px(32, 32)[0], 128) && px(32, 32)[1] == 0 && near(px(32, 32)[2], 128),
          "evaluated position and colour");
    CHECK(near(px(16, 16)[0], 191) && near(px(16, 16)[2], 64), "a second evaluated point");
    glGetFloatv(GL_CURRENT_COLOR, fv);
    CHECK(fv[0] == 0.1f && fv[1] == 0.2f && fv[2] == 0.3f && fv[3] == 0.4f,
          "evaluation leaves the current colour");
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    /* Lit, colour material: the evaluated colour feeds the lighting as
     * glColor would (§5.1): u = 0.25 gives (0.75, 0, 0.25). */
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.25f);
    glEnd();
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fv);
    CHECK(fv[0] == 1.0f && fv[1] == 1.0f && fv[2] == 1.0f, "nor the colour-tracked material");
    glColor4f(0.75f, 0.0f, 0.25f, 1.0f);
    glBegin(GL_POINTS);
    glVertex3f(0.5f, 0.5f, 0.0f);
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glFinish();
    CHECK(px(16, 16)[0] > 100 && memcmp(px(16, 16), px(48, 48), 4) == 0,
          "an evaluated colour is lit as a glColor under GL_COLOR_MATERIAL");
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_3);

    /* Normals and texture coordinates: evaluated with the vertex only. */
    static const GLfloat nrm[3] = {0.0f, 1.0f, 0.0f};
    static const GLfloat tex[2] = {0.75f, 0.5f};
    glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 1, 0, 1, 3, 1, nrm);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 1, 0, 1, 2, 1, tex);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_MAP2_VERTEX_3);
    glNormal3f(1.0f, 0.0f, 0.0f);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
    glBegin(GL_POINTS);
    glEvalCoord2f(0.5f, 0.5f);
    glEnd();
    glGetFloatv(GL_CURRENT_NORMAL, fv);
    CHECK(fv[0] == 1.0f && fv[1] == 0.0f, "evaluation leaves the current normal");
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, fv);
    CHECK(fv[0] == 0.1f && fv[3] == 0.4f, "and the current texture coordinates");
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_MAP2_TEXTURE_COORD_2);

    /* A bilinear patch over the whole viewport, filled: every pixel. */
    static const GLfloat quad[2][2][3] = {{{-1, -1, 0}, {-1, 1, 0}}, {{1, -1, 0}, {1, 1, 0}}};
    GLuint q = 0, n = 0;
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &quad[0][0][0]);
    glMapGrid2f(5, 0.0f, 1.0f, 3, 0.0f, 1.0f);
    glGenQueries(1, &q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEvalMesh2(GL_FILL, 0, 5, 0, 3);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    CHECK(n == W * H, "glEvalMesh2(GL_FILL) of the grid covers each pixel once");
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEvalMesh2(GL_FILL, 0, 5, 0, 0);
    glEvalMesh2(GL_FILL, 2, 1, 0, 3);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    CHECK(n == 0, "empty ranges draw nothing");
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEvalMesh2(GL_POINT, 1, 4, 1, 2);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    CHECK(n == 4 * 2 * 9, "glEvalMesh2(GL_POINT): one 3x3 point per grid point");
    glDisable(GL_MAP2_VERTEX_3);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEvalMesh2(GL_FILL, 0, 5, 0, 3);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    CHECK(n == 0, "glEvalMesh2 without a vertex map draws nothing");
    glDeleteQueries(1, &q);
    glPointSize(1.0f);
    EXPECT_ERR(GL_NO_ERROR, "evaluation: no stray error");
}

static void queries(void)
{
    GLuint q[3] = {0, 0, 0}, u = 7;
    GLint v = -1;
    glGenQueries(-1, q);
    EXPECT_ERR(GL_INVALID_VALUE, "glGenQueries(-1)");
    glGenQueries(3, q);
    CHECK(q[0] && q[1] && q[2] && q[0] != q[1] && q[1] != q[2] && q[0] != q[2], "three distinct names");
    CHECK(!glIsQuery(q[0]), "a generated name is no query object before glBeginQuery");
    CHECK(!glIsQuery(0), "0 is no query");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectiv of a name never begun");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    CHECK(v >= 29, "GL_QUERY_COUNTER_BITS at least the §6.1.12 minimum");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK(v == 0, "no current query");
    glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetQueryiv(bad target)");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetQueryiv(bad pname)");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBeginQuery(id 0)");
    glBeginQuery(GL_TEXTURE_2D, q[0]);
    EXPECT_ERR(GL_INVALID_ENUM, "glBeginQuery(bad target)");
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_ERR(GL_INVALID_OPERATION, "glEndQuery without an active query");
    glBegin(GL_POINTS);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glBeginQuery inside begin/end");

    glClear(GL_DEPTH_BUFFER_BIT);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    EXPECT_ERR(GL_NO_ERROR, "glBeginQuery");
    CHECK(glIsQuery(q[0]), "begun: a query object");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK(v == (GLint)q[0], "GL_CURRENT_QUERY");
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBeginQuery while one is active");
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    EXPECT_ERR(GL_INVALID_OPERATION, "glBeginQuery of the active query");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectiv of the active query");
    glBegin(GL_POINTS);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glEndQuery inside begin/end");
    /* 10 x 12 pixels, colour writes off: still counted. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRectf(4, 4, 14, 16);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_ERR(GL_NO_ERROR, "glEndQuery");
    glEndQuery(GL_TEXTURE_2D);
    EXPECT_ERR(GL_INVALID_ENUM, "glEndQuery(bad target)");
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u);
    CHECK(u == 120, "the samples that passed, colour writes masked or not");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT, &v);
    CHECK(v == 120, "glGetQueryObjectiv too");
    glGetQueryObjectiv(q[0], GL_QUERY_RESULT_AVAILABLE, &v);
    CHECK(v == GL_TRUE, "available once the result was read");
    glGetQueryObjectiv(q[0], GL_CURRENT_QUERY, &v);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetQueryObjectiv(bad pname)");
    glGetQueryObjectuiv(12345, GL_QUERY_RESULT, &u);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectuiv of no query");
    glBegin(GL_POINTS);
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectuiv inside begin/end");
    glBegin(GL_POINTS);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryiv inside begin/end");
    glBegin(GL_POINTS);
    CHECK(!glIsQuery(q[0]), "glIsQuery inside begin/end is FALSE");
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glIsQuery inside begin/end");
    glBegin(GL_POINTS);
    glGenQueries(1, &u);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGenQueries inside begin/end");
    glBegin(GL_POINTS);
    glDeleteQueries(1, q);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glDeleteQueries inside begin/end");

    /* Depth: drawn again behind the first, nothing passes. */
    glEnable(GL_DEPTH_TEST);
    glRectf(4, 4, 14, 16);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, -0.5f);
    glVertex3f(W, 0, -0.5f);
    glVertex3f(W, H, -0.5f);
    glVertex3f(0, H, -0.5f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &u);
    CHECK(u == W * H - 120, "fragments failing the depth test do not count");
    glDisable(GL_DEPTH_TEST);
    /* A name never generated is used by glBeginQuery. */
    glBeginQuery(GL_SAMPLES_PASSED, 4321);
    glEndQuery(GL_SAMPLES_PASSED);
    CHECK(glIsQuery(4321), "glBeginQuery of an unused name makes it a query");
    glGetQueryObjectuiv(4321, GL_QUERY_RESULT, &u);
    CHECK(u == 0, "an empty query counts 0");
    /* Deleting the active query ends it (as in Mesa). */
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    glDeleteQueries(1, &q[2]);
    EXPECT_ERR(GL_NO_ERROR, "glDeleteQueries of the active query");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK(v == 0, "it is no longer active");
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_ERR(GL_INVALID_OPERATION, "so glEndQuery has nothing to end");
    glDeleteQueries(-1, q);
    EXPECT_ERR(GL_INVALID_VALUE, "glDeleteQueries(-1)");
    glDeleteQueries(2, q);
    CHECK(!glIsQuery(q[0]) && !glIsQuery(q[1]), "deleted");
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &u);
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetQueryObjectuiv of a deleted query");
    u = 0;
    glDeleteQueries(1, &u);
    EXPECT_ERR(GL_NO_ERROR, "deleting 0 and unused names is silent");
}

/* Display lists (§5.4): glMap*, glMapGrid*, glEval* and glBegin/EndQuery
 * are compiled; glGenQueries, glGetMap and glIsQuery execute at once. */
static void lists(void)
{
    static const GLfloat pts[3 * 3] = {0, 0, 0, 1, 1, 0, 2, 0, 0};
    GLint iv[2] = {0, 0};
    GLuint q = 0, n = 99, list = glGenLists(1);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 1, pts);
    glMapGrid1f(2, 0.0f, 1.0f);
    glNewList(list, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 3, pts);
    glMapGrid1f(9, 0.0f, 1.0f);
    glGenQueries(1, &q);
    glBeginQuery(GL_SAMPLES_PASSED, q);
    glEvalMesh1(GL_POINT, 0, 9);
    glEndQuery(GL_SAMPLES_PASSED);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 2, 3, pts); /* an error, when called */
    glEndList();
    EXPECT_ERR(GL_NO_ERROR, "compiling evaluator and query commands");
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, iv);
    CHECK(iv[0] == 1, "glMap1f was compiled, not executed");
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, iv);
    CHECK(iv[0] == 2, "glMapGrid1f was compiled, not executed");
    CHECK(q != 0 && !glIsQuery(q), "glGenQueries ran, glBeginQuery was compiled");
    glEnable(GL_MAP1_VERTEX_3);
    glCallList(list);
    if (!on_mesa) /* SPEC_ONLY: Mesa 22.3 compiles the points packed, with stride k, and drops the error */
        EXPECT_ERR(GL_INVALID_VALUE, "the compiled bad glMap1f errs when the list runs");
    else
        glGetError();
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, iv);
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
    CHECK(iv[0] == 3 && glIsQuery(q) && n > 0, "calling the list maps, evaluates and counts");
    glDisable(GL_MAP1_VERTEX_3);
    glDeleteQueries(1, &q);
    glDeleteLists(list, 1);
    EXPECT_ERR(GL_NO_ERROR, "lists: no stray error");
}

int main(int argc, char **argv)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    pixels = calloc(W * H, 4);
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    if (!c || !pixels || !OSMesaMakeCurrent(c, pixels, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL creating a context\n");
        return 2;
    }
    eval_state();
    map_errors();
    evaluation();
    queries();
    lists();
    EXPECT_ERR(GL_NO_ERROR, "no stray error at the end");
    OSMesaDestroyContext(c);
    free(pixels);
    return check_summary();
}
