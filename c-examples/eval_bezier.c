/* eval_bezier.c - evaluators: Bezier patches and curves, 256x256.
 *
 * Written for the softgl project.  Everything drawn comes from glMap* and
 * the evaluation commands; no glVertex is issued by the program:
 *
 *   left:   a bicubic Bezier patch (GL_MAP2_VERTEX_3, 4x4 control points,
 *           domain [0,1] x [-1,1]) in perspective, lit by one directional
 *           light with GL_AUTO_NORMAL (one-sided: the mesh's triangles
 *           wind clockwise about the analytic normal), textured with a checker through
 *           GL_MAP2_TEXTURE_COORD_2 (a bilinear map over its own domain
 *           [0,2] x [0,1]) and GL_MODULATE; drawn with glMapGrid2f(12, 10)
 *           + glEvalMesh2(GL_FILL)
 *   top right:   a rational patch (GL_MAP2_VERTEX_4, 3x3, w = 2 at the
 *           centre), colour from GL_MAP2_COLOR_4, unlit, as
 *           glEvalMesh2(GL_LINE) over a sub-grid, and glEvalMesh2(GL_POINT)
 *           of a coarser grid on top
 *   bottom: a cubic Bezier curve (GL_MAP1_VERTEX_3) with colour from a
 *           GL_MAP1_COLOR_4 map of order 3, drawn with glMapGrid1f(40) +
 *           glEvalMesh1(GL_LINE); 4 px points on it from glEvalCoord1f
 *           inside glBegin(GL_POINTS), a GL_MAP1_VERTEX_4 curve from
 *           glEvalCoord1d/glEvalPoint1, and the current colour (unchanged
 *           by evaluation, GL 1.5 §5.1) used for a final glRectf.
 *
 * Usage: eval_bezier OUTPUT.pam */
#include "common.h"

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 0.0f}, {-0.5f, -1.5f, 1.0f}, {0.5f, -1.5f, -0.6f}, {1.5f, -1.5f, 0.4f}},
    {{-1.5f, -0.5f, 0.8f}, {-0.5f, -0.5f, 2.0f}, {0.5f, -0.5f, 0.0f}, {1.5f, -0.5f, -0.8f}},
    {{-1.5f, 0.5f, -0.4f}, {-0.5f, 0.5f, 0.2f}, {0.5f, 0.5f, 1.8f}, {1.5f, 0.5f, 0.6f}},
    {{-1.5f, 1.5f, 0.2f}, {-0.5f, 1.5f, -0.8f}, {0.5f, 1.5f, 0.6f}, {1.5f, 1.5f, -0.2f}},
};

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    /* The checker texture. */
    GLubyte tex[8][8][3];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            int on = ((x >> 1) ^ (y >> 1)) & 1;
            tex[y][x][0] = on ? 255 : 60;
            tex[y][x][1] = on ? 230 : 90;
            tex[y][x][2] = on ? 120 : 200;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* ---- left: the lit, textured bicubic patch ---- */
    glViewport(0, 64, 160, 192);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.6, 0.6, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* A directional light from the upper left, in eye coordinates. */
    GLfloat ldir[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
    GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat amb[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, ldir);
    glTranslatef(0.0f, 0.0f, -4.2f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    /* u runs along the rows' x (stride 3), v down the rows (stride 12). */
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, -1.0f, 1.0f, 12, 4, &patch[0][0][0]);
    static const GLfloat tc[2][2][2] = {{{0, 0}, {2, 0}}, {{0, 2}, {2, 2}}};
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0f, 2.0f, 2, 2, 0.0f, 1.0f, 4, 2, &tc[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_TEXTURE_2D);
    /* The grid covers both maps' domains in its own coordinates: (u, v)
     * of the vertex map; the texture map sees the same (u, v), so only its
     * [0,1] x [-1,1] part, the lower half of v's [0,1], is used. */
    glMapGrid2f(12, 0.0f, 1.0f, 10, -1.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 12, 0, 10);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_VERTEX_3);

    /* ---- top right: a rational patch as lines and points ---- */
    glViewport(160, 128, 96, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.6, 1.6, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLdouble rat[3][3][4] = {
        {{-1, -1, 0, 1}, {0, -2, 0, 2}, {1, -1, 0, 1}},
        {{-2, 0, 0, 2}, {0, 0, 0, 2}, {2, 0, 0, 2}},
        {{-1, 1, 0, 1}, {0, 2, 0, 2}, {1, 1, 0, 1}},
    };
    glMap2d(GL_MAP2_VERTEX_4, 0.0, 1.0, 4, 3, 0.0, 1.0, 12, 3, &rat[0][0][0]);
    static const GLfloat rc[2][2][4] = {{{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}},
                                        {{0.2f, 0.4f, 1, 1}, {1, 1, 0.3f, 1}}};
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &rc[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2d(16, 0.0, 1.0, 16, 0.0, 1.0);
    glEvalMesh2(GL_LINE, 2, 14, 1, 15);
    glDisable(GL_DEPTH_TEST);
    glPointSize(3.0f);
    glMapGrid2f(4, 0.0f, 1.0f, 4, 0.0f, 1.0f);
    glEvalMesh2(GL_POINT, 0, 4, 0, 4);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_4);

    /* ---- bottom: curves ---- */
    glViewport(0, 0, 256, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 4.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const GLfloat curve[4][3] = {{0.2f, 0.1f, 0}, {1.0f, 1.4f, 0}, {2.6f, -0.6f, 0}, {3.8f, 0.9f, 0}};
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    /* Colour points 5 floats apart (the 5th is padding). */
    static const GLfloat ccol[3][5] = {{1, 0.1f, 0.1f, 1, -9}, {0.1f, 1, 0.2f, 1, -9}, {0.3f, 0.4f, 1, 1, -9}};
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 5, 3, &ccol[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(40, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glColor3f(0.9f, 0.9f, 0.9f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 8; i++)
        glEvalCoord1f(i / 8.0f);
    glEnd();
    glDisable(GL_MAP1_COLOR_4);
    /* A rational curve below it, white (the current colour): a half
     * ellipse from glEvalCoord1d and glEvalPoint1 points. */
    static const GLdouble half[3][4] = {{0.5, 0.15, 0, 1}, {0, 0.5, 0, 0}, {3.5, 0.15, 0, 1}};
    glMap1d(GL_MAP1_VERTEX_4, 0.0, 1.0, 4, 3, &half[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glPointSize(2.0f);
    glMapGrid1d(24, 0.0, 1.0);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 24; i += 2)
        glEvalPoint1(i);
    glEvalCoord1d(0.25);
    glEnd();
    glDisable(GL_MAP1_VERTEX_4);
    glDisable(GL_MAP1_VERTEX_3);
    /* The current colour is still the one glColor3f set. */
    glRectf(3.85f, 0.8f, 3.97f, 0.97f);

    return example_end(&ex);
}
