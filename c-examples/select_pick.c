/* select_pick.c - picking with GL_SELECT mode (GL 1.5 section 5.2).
 *
 * Written for the softgl project.  A scene of named objects - a floor, a
 * tower whose body and roof carry hierarchical names (2 20 / 2 21, with the
 * name stack pushed, loaded and popped), a disc, a ring of lines, a cluster
 * of points and a glRect sign - is drawn in selection mode through a pick
 * matrix (the translate + scale of gluPickMatrix, written out, no GLU) at
 * several window positions.  Every hit record is printed (names, min and
 * max window z) and the nearest hit of each pick is checked against the
 * object that is really there.  A selection array too small for the hits
 * shows the overflow (-1).  Then the scene is rendered normally with the
 * picked objects highlighted, so the image shows the result. */
#include "common.h"
#include <math.h>

#define W 256
#define H 256

static GLuint sel[512];
/* Names picked (the innermost name of the nearest hit), highlighted. */
static GLuint picked[8];
static int npicked;

static int is_picked(GLuint name)
{
    for (int i = 0; i < npicked; i++)
        if (picked[i] == name)
            return 1;
    return 0;
}

static void color_of(GLuint name, float r, float g, float b)
{
    if (is_picked(name)) /* halfway to yellow */
        glColor3f(0.5f * r + 0.5f, 0.5f * g + 0.45f, 0.5f * b + 0.05f);
    else
        glColor3f(r, g, b);
}

static void cube(GLuint name)
{
    static const float f[6][4][3] = {
        {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
        {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
        {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
        {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
        {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
        {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}},
    };
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++) {
        float s = 0.55f + 0.07f * i;
        color_of(name, 0.3f * s, 0.5f * s, 0.9f * s);
        for (int k = 0; k < 4; k++)
            glVertex3fv(f[i][k]);
    }
    glEnd();
}

static void scene(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, -1.2f, -10);
    glRotatef(20, 1, 0, 0);
    glRotatef(-25, 0, 1, 0);

    glLoadName(1); /* the floor */
    color_of(1, 0.35f, 0.3f, 0.25f);
    glBegin(GL_QUADS);
    glVertex3f(-3.5f, 0, 3.5f);
    glVertex3f(3.5f, 0, 3.5f);
    glVertex3f(3.5f, 0, -3.5f);
    glVertex3f(-3.5f, 0, -3.5f);
    glEnd();

    glLoadName(2); /* the tower: body 2 20, roof 2 21 */
    glPushName(20);
    glPushMatrix();
    glTranslatef(-1.5f, 1, -1);
    glEnable(GL_CULL_FACE);
    cube(20);
    glDisable(GL_CULL_FACE);
    glLoadName(21);
    color_of(21, 0.8f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0, 2.2f, 0);
    glVertex3f(-1.2f, 1, 1.2f);
    glVertex3f(1.2f, 1, 1.2f);
    glVertex3f(1.2f, 1, -1.2f);
    glVertex3f(-1.2f, 1, -1.2f);
    glVertex3f(-1.2f, 1, 1.2f);
    glEnd();
    glPopMatrix();
    glPopName();

    glLoadName(3); /* a disc lying on the floor */
    color_of(3, 0.2f, 0.7f, 0.3f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(1.8f, 0.05f, 1.5f);
    for (int i = 0; i <= 24; i++) {
        float a = 6.2831853f * i / 24;
        glVertex3f(1.8f + 1.1f * cosf(a), 0.05f, 1.5f + 1.1f * sinf(a));
    }
    glEnd();

    glLoadName(4); /* a ring of lines standing up */
    color_of(4, 0.9f, 0.6f, 0.9f);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 16; i++) {
        float a = 6.2831853f * i / 16;
        glVertex3f(2 + 0.8f * cosf(a), 1.6f + 0.8f * sinf(a), -2);
    }
    glEnd();

    glLoadName(5); /* points */
    color_of(5, 1, 1, 1);
    glPointSize(4);
    glBegin(GL_POINTS);
    for (int i = 0; i < 5; i++)
        glVertex3f(-2.6f + 0.25f * i, 0.4f + 0.1f * i, 2.2f);
    glEnd();
    glPointSize(1);

    glLoadName(6); /* a sign made with glRect, in its own frame */
    glPushMatrix();
    glTranslatef(0.2f, 0.3f, 2.6f);
    color_of(6, 0.2f, 0.6f, 0.8f);
    glRectf(-0.4f, 0, 0.4f, 0.5f);
    glPopMatrix();
}

static void projection(void)
{
    glFrustum(-1, 1, -1, 1, 2, 20);
}

/* gluPickMatrix(x, y, w, h, viewport) written out. */
static void pick_matrix(float x, float y, float w, float h, const GLint vp[4])
{
    glTranslatef((vp[2] - 2 * (x - vp[0])) / w, (vp[3] - 2 * (y - vp[1])) / h, 0);
    glScalef(vp[2] / w, vp[3] / h, 1);
}

static double zval(GLuint z)
{
    return z / 4294967295.0;
}

/* Picks at (x, y); prints the hits; returns the innermost name of the
 * nearest hit (0 for none), or -1 when the array overflowed. */
static long pick(const char *what, float x, float y, float size, int bufsize)
{
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glSelectBuffer(bufsize, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    pick_matrix(x, y, size, size, vp);
    projection();
    scene();
    int hits = glRenderMode(GL_RENDER);
    printf("pick %s at (%.1f, %.1f) size %.1f: %d hits\n", what, x, y, size, hits);
    if (hits < 0)
        return -1;
    GLuint *p = sel, best = 0, bestz = 0xffffffffu;
    for (int h = 0; h < hits; h++) {
        GLuint n = p[0];
        printf("  names [");
        for (GLuint k = 0; k < n; k++)
            printf(k ? " %u" : "%u", p[3 + k]);
        printf("] z %.5f .. %.5f\n", zval(p[1]), zval(p[2]));
        if (p[1] < bestz && n > 0) {
            bestz = p[1];
            best = p[3 + n - 1];
        }
        p += 3 + n;
    }
    return best;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    static const struct {
        const char *what;
        float x, y;
        GLuint expect;
    } picks[] = {
        {"tower body", 105, 130, 20},
        {"roof", 105, 167, 21},
        {"disc", 190, 70, 3},
        {"sign", 96, 75, 6},
        {"floor", 190, 30, 1},
        {"sky", 128, 240, 0},
    };
    int bad = 0;
    GLint v;

    glEnable(GL_DEPTH_TEST);
    for (unsigned i = 0; i < sizeof picks / sizeof picks[0]; i++) {
        long got = pick(picks[i].what, picks[i].x, picks[i].y, 5, 512);
        printf("  nearest: %ld (expected %u)\n", got, picks[i].expect);
        if (got != (long)picks[i].expect)
            bad = 1;
        else if (got > 1 && npicked < 8) /* the floor is not highlighted */
            picked[npicked++] = (GLuint)got;
    }
    /* The ring and the points: thin things need a bigger pick region. */
    long ring = pick("ring", 173, 145, 8, 512);
    long points = pick("points", 45, 98, 12, 512);
    printf("  ring nearest %ld, points nearest %ld\n", ring, points);
    bad |= ring != 4 || points != 5;
    if (!bad) {
        picked[npicked++] = 4;
        picked[npicked++] = 5;
    }
    /* Everything at once into an array too small: -1. */
    bad |= pick("everything, 10-value array", 128, 128, 256, 10) != -1;
    printf("  first values: %u %u\n", sel[0], sel[3]);

    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("name stack depth after glRenderMode: %d\n", v);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    printf("selection buffer size: %d\n", v);
    glGetIntegerv(GL_RENDER_MODE, &v);
    printf("render mode: 0x%x, error 0x%x\n", v, glGetError());

    /* The image: the scene rendered, picked objects highlighted. */
    glClearColor(0.55f, 0.7f, 0.9f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    projection();
    scene();
    if (bad)
        printf("SELECTION CHECK FAILED\n");
    int r = example_end(&ex);
    return r | bad;
}
