/* feedback_tokens.c - GL_FEEDBACK mode (GL 1.5 section 5.3), printed.
 *
 * Written for the softgl project.  One set of primitives - every glBegin
 * mode, glRect, a polygon and a triangle cut by the clip volume, a culled
 * and a kept triangle, lit and textured vertices - is fed back with each of
 * the five feedback types, glPassThrough markers between the groups, and the
 * feedback array is printed token by token with a fixed format.  A buffer
 * too small for the values shows the overflow (-1).  Then the same set is
 * rendered normally for the image; a perspective part in a viewport of its
 * own shows clip w. */
#include "common.h"

#define W 256
#define H 256
#define H2 192 /* the orthographic part; the perspective part is above */

static GLfloat buf[16384];

static void group(float marker)
{
    glPassThrough(marker);
}

static void scene(void)
{
    GLubyte tex[4 * 4] = {255, 255, 255, 255, 40, 40, 200, 255, 40, 40, 200, 255, 255, 255, 255, 255};

    glViewport(0, 0, W, H2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H2, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    group(1); /* points, coloured, one outside the volume */
    glPointSize(3);
    glBegin(GL_POINTS);
    glColor3f(1, 0.5f, 0);
    glVertex3f(16, 176, 2);
    glColor3f(0, 1, 0.25f);
    glVertex3f(32, 176, -4);
    glVertex3f(-8, 176, 0); /* clipped away */
    glEnd();

    group(2); /* lines: separate, strip, loop; one segment cut by the right edge */
    glBegin(GL_LINES);
    glColor3f(1, 0, 0);
    glVertex2f(48, 168);
    glColor3f(0, 0, 1);
    glVertex2f(80, 184);
    glVertex2f(240, 180);
    glVertex2f(272, 172);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_LINE_STRIP);
    glVertex2f(96, 168);
    glVertex2f(112, 184);
    glVertex2f(128, 168);
    glEnd();
    glColor3f(0, 1, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(144, 168);
    glVertex2f(176, 168);
    glVertex2f(160, 184);
    glEnd();

    group(3); /* triangles, strip, fan */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(8, 120);
    glColor3f(0, 1, 0);
    glVertex2f(40, 120);
    glColor3f(0, 0, 1);
    glVertex2f(24, 152);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 5; i++) {
        glColor3f(i / 4.0f, 0.5f, 1 - i / 4.0f);
        glVertex2f(48 + 12 * i, (i & 1) ? 152 : 120);
    }
    glEnd();
    glColor3f(0.75f, 0.25f, 0.5f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(136, 136);
    glVertex2f(160, 136);
    glVertex2f(152, 152);
    glVertex2f(136, 160);
    glVertex2f(120, 152);
    glEnd();

    group(4); /* quads, quad strip, polygon, glRect */
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.5f, 1);
    glVertex2f(176, 120);
    glVertex2f(200, 120);
    glColor3f(1, 1, 1);
    glVertex2f(200, 152);
    glVertex2f(176, 152);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 3; i++) {
        glColor3f(0.25f * i, 1, 0.25f);
        glVertex2f(208 + 16 * i, 120);
        glVertex2f(208 + 16 * i, 152);
    }
    glEnd();
    glColor3f(1, 0.5f, 0.5f);
    glBegin(GL_POLYGON);
    glVertex2f(16, 72);
    glVertex2f(48, 72);
    glVertex2f(56, 96);
    glVertex2f(32, 112);
    glVertex2f(8, 96);
    glEnd();
    glColor3f(0.5f, 0.25f, 0);
    glRectf(64, 72, 96, 104);

    group(5); /* clipped: a polygon across the left edge, a triangle across
                 the near plane (eye z = 15 is nearer than glOrtho's -10) */
    glColor3f(0.25f, 0.75f, 1);
    glBegin(GL_POLYGON);
    glVertex2f(-24, 8);
    glVertex2f(24, 8);
    glVertex2f(32, 40);
    glVertex2f(8, 56);
    glVertex2f(-16, 40);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(48, 8, -5);
    glColor3f(0, 1, 0);
    glVertex3f(96, 8, 15);
    glColor3f(0, 0, 1);
    glVertex3f(72, 56, 5);
    glEnd();

    group(6); /* culling: the clockwise triangle is not fed back */
    glEnable(GL_CULL_FACE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(112, 8);
    glVertex2f(128, 40);
    glVertex2f(144, 8); /* clockwise: culled */
    glVertex2f(112, 48);
    glVertex2f(144, 48);
    glVertex2f(128, 72); /* counter-clockwise: kept */
    glEnd();
    glDisable(GL_CULL_FACE);

    group(7); /* texture coordinates: unit 0 enabled with a texture matrix,
                 clamped colours */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 1);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor4f(2, -1, 0.5f, 0.75f);
    glTexCoord2f(0, 0);
    glVertex2f(160, 8);
    glTexCoord2f(1, 0);
    glVertex2f(208, 8);
    glTexCoord4f(0.5f, 1, 0, 2);
    glVertex2f(184, 56);
    glEnd();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);

    group(8); /* lit, two-sided: a front- and a back-facing triangle */
    {
        GLfloat front[4] = {1, 0.5f, 0.25f, 1}, back[4] = {0.25f, 0.5f, 1, 1};
        GLfloat dir[4] = {0, 0, 1, 0};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
        glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
        glNormal3f(0, 0, 1);
        glBegin(GL_TRIANGLES);
        glVertex2f(216, 16);
        glVertex2f(248, 16);
        glVertex2f(232, 40);
        glNormal3f(0, 0, -1);
        glVertex2f(216, 48);
        glVertex2f(232, 72);
        glVertex2f(248, 48);
        glEnd();
        glDisable(GL_LIGHTING);
    }

    group(9); /* perspective: clip w in the 4D type, a triangle through the
                 near plane, a receding quad strip, in a viewport above */
    glViewport(0, H2, W, H - H2);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.25, 0.25, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.3f, -0.2f, -3);
    glRotatef(30, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.25f, 0.25f);
    glTexCoord2f(0, 0);
    glVertex3f(-1, -1, 0);
    glColor3f(0.25f, 1, 0.25f);
    glTexCoord2f(1, 0);
    glVertex3f(1, -1, 2.8f);
    glColor3f(0.25f, 0.25f, 1);
    glTexCoord2f(0, 1);
    glVertex3f(0, 0.5f, -1);
    glEnd();
    glColor3f(0.6f, 0.6f, 0.2f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; i++) {
        glVertex3f(-2 + 1.5f * i, 0.6f, -1 - 1.5f * i);
        glVertex3f(-2 + 1.5f * i, 1.0f, -1 - 1.5f * i);
    }
    glEnd();
    glPassThrough(10);
}

static int values_per_vertex(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12;
    }
}

static int print_vertex(const GLfloat *v, int n)
{
    printf("   ");
    for (int i = 0; i < n; i++)
        printf(" %.3f", v[i]);
    printf("\n");
    return n;
}

/* Walks the feedback array; returns 0 if it parses to exactly n values. */
static int print_feedback(GLenum type, int n)
{
    int per = values_per_vertex(type), i = 0;
    while (i < n) {
        int tok = (int)buf[i++];
        switch (tok) {
        case GL_PASS_THROUGH_TOKEN:
            printf("PASS_THROUGH %.3f\n", buf[i++]);
            break;
        case GL_POINT_TOKEN:
            printf("POINT\n");
            i += print_vertex(buf + i, per);
            break;
        case GL_LINE_TOKEN:
        case GL_LINE_RESET_TOKEN:
            printf("%s\n", tok == GL_LINE_TOKEN ? "LINE" : "LINE_RESET");
            i += print_vertex(buf + i, per);
            i += print_vertex(buf + i, per);
            break;
        case GL_POLYGON_TOKEN: {
            int k = (int)buf[i++];
            printf("POLYGON %d\n", k);
            while (k-- > 0)
                i += print_vertex(buf + i, per);
            break;
        }
        default:
            printf("unknown token %.3f at %d\n", buf[i - 1], i - 1);
            return 1;
        }
    }
    return i != n;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, W, H);
    static const GLenum types[5] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
    static const char *names[5] = {"GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE"};
    int bad = 0;
    GLint v;

    for (int t = 0; t < 5; t++) {
        glFeedbackBuffer(16384, types[t], buf);
        glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
        bad |= v != (GLint)types[t];
        if (glRenderMode(GL_FEEDBACK) != 0)
            bad = 1;
        glGetIntegerv(GL_RENDER_MODE, &v);
        bad |= v != GL_FEEDBACK;
        scene();
        int n = glRenderMode(GL_RENDER);
        printf("== %s: %d values\n", names[t], n);
        bad |= n <= 0 || print_feedback(types[t], n);
        glPointSize(1);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    }

    /* Overflow: 20 values hold the first pass-through, the first point and
       part of the second; glRenderMode reports -1. */
    for (int i = 0; i < 32; i++)
        buf[i] = -2;
    glFeedbackBuffer(20, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    scene();
    int n = glRenderMode(GL_RENDER);
    printf("== overflow: glRenderMode returned %d\n", n);
    bad |= n != -1;
    for (int i = 0; i < 22; i++)
        printf(" %.3f", buf[i]);
    printf("\n");
    glPointSize(1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);

    /* glPassThrough outside feedback mode does nothing; errors leave no trace. */
    glPassThrough(42);
    printf("glGetError after the feedback runs: 0x%x\n", glGetError());

    /* The image: the same primitives rendered. */
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    scene();
    if (bad)
        printf("FEEDBACK CHECK FAILED\n");
    int r = example_end(&ex);
    return r | bad;
}
