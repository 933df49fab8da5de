/* polygon_stipple.c - glPolygonStipple patterns, 256x256.
 *
 * Written for the softgl project.  Four 32x32 stipple patterns, each handed
 * to glPolygonStipple under different unpack parameters: a 4x4 checker
 * (defaults), diagonal stripes with GL_UNPACK_LSB_FIRST, a ring cut from a
 * wider bitmap with GL_UNPACK_ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS and
 * alignment 1, and a brick pattern in rows padded to GL_UNPACK_ALIGNMENT 8.
 * They mask a smooth-shaded quad, a textured (GL_MODULATE) quad, blended
 * translucent discs over a striped background, a lit sphere and glRect
 * rectangles in two viewports (the pattern stays window-aligned); lines and
 * points drawn with the stipple on are not stippled.  The program checks
 * glGetPolygonStipple against the patterns (GL_PACK_LSB_FIRST too).
 *
 * Usage: polygon_stipple OUTPUT.pam */
#include "common.h"
#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846

static GLubyte checker[128], stripes_lsb[128], ring_wide[48 * 5 + 4 * 48], bricks[32 * 8];
static GLubyte want_checker[128], want_stripes[128], want_ring[128], want_bricks[128];

static void set_bit(GLubyte *row, int x, int lsb)
{
    row[x / 8] |= (GLubyte)(lsb ? 1 << (x % 8) : 0x80 >> (x % 8));
}

static void make_patterns(void)
{
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            if (((x / 4) + (y / 4)) % 2 == 0) {
                set_bit(checker + y * 4, x, 0);
                set_bit(want_checker + y * 4, x, 0);
            }
            if ((x + y) % 8 < 3) {
                set_bit(stripes_lsb + y * 4, x, 1);
                set_bit(want_stripes + y * 4, x, 0);
            }
            double r = sqrt((x - 15.5) * (x - 15.5) + (y - 15.5) * (y - 15.5));
            if (r > 6.0 && r < 13.0) {
                /* 40-bit rows of 5 bytes, 3 pixels and 2 rows skipped. */
                set_bit(ring_wide + (y + 2) * 5, x + 3, 0);
                set_bit(want_ring + y * 4, x, 0);
            }
            int off = (y / 4) % 2 ? 4 : 0;
            if (y % 4 != 0 && (x + off) % 8 != 0) {
                /* 33-pixel rows padded to 8 bytes. */
                set_bit(bricks + y * 8, x, 0);
                set_bit(want_bricks + y * 4, x, 0);
            }
        }
}

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.2f, 1.0f); glTexCoord2f(0, 0); glVertex2f(x0, y0);
    glColor4f(0.2f, 1.0f, 0.2f, 1.0f); glTexCoord2f(1, 0); glVertex2f(x1, y0);
    glColor4f(0.2f, 0.2f, 1.0f, 1.0f); glTexCoord2f(1, 1); glVertex2f(x1, y1);
    glColor4f(1.0f, 1.0f, 0.2f, 1.0f); glTexCoord2f(0, 1); glVertex2f(x0, y1);
    glEnd();
}

static void disc(float cx, float cy, float r, float red, float green, float blue)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(red, green, blue, 0.6f);
    glVertex2f(cx, cy);
    for (int i = 0; i <= 24; i++) {
        double a = 2 * PI * i / 24;
        glColor4f(red, green, blue, 0.3f);
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
    glEnd();
}

static void sphere(float r, int slices, int stacks)
{
    for (int i = 0; i < stacks; i++) {
        double t0 = PI * i / stacks - PI / 2, t1 = PI * (i + 1) / stacks - PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            double p = 2 * PI * j / slices;
            float x0 = (float)(cos(t0) * cos(p)), y0 = (float)sin(t0), z0 = (float)(cos(t0) * sin(p));
            float x1 = (float)(cos(t1) * cos(p)), y1 = (float)sin(t1), z1 = (float)(cos(t1) * sin(p));
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static int check(const GLubyte *want, const char *what)
{
    GLubyte got[128];
    memset(got, 0xAA, sizeof got);
    glGetPolygonStipple(got);
    if (memcmp(got, want, 128) != 0 || glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "glGetPolygonStipple differs: %s\n", what);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 256, 256);
    int bad = 0;
    make_patterns();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Background stripes for the blended discs. */
    for (int i = 0; i < 8; i++) {
        glColor3f(i % 2 ? 0.8f : 0.3f, 0.3f, i % 2 ? 0.3f : 0.7f);
        glRectf(128.0f + 16.0f * (float)i, 128.0f, 144.0f + 16.0f * (float)i, 256.0f);
    }

    glEnable(GL_POLYGON_STIPPLE);

    /* 1: checker, default unpack, over a smooth quad. */
    glPolygonStipple(checker);
    bad |= check(want_checker, "checker");
    quad(8.3f, 136.6f, 120.2f, 248.1f);

    /* 2: stripes given LSB first, over a textured quad. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(stripes_lsb);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    bad |= check(want_stripes, "stripes");
    {
        GLubyte lsb[128], expect[128];
        memset(expect, 0, sizeof expect);
        for (int y = 0; y < 32; y++)
            for (int x = 0; x < 32; x++)
                if ((x + y) % 8 < 3)
                    set_bit(expect + y * 4, x, 1);
        glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
        glGetPolygonStipple(lsb);
        glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
        if (memcmp(lsb, expect, 128) != 0) {
            fprintf(stderr, "glGetPolygonStipple LSB_FIRST differs\n");
            bad = 1;
        }
    }
    GLubyte tex[8][8][4];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            int on = (x + y) % 2;
            tex[y][x][0] = on ? 255 : 40;
            tex[y][x][1] = on ? 230 : 90;
            tex[y][x][2] = on ? 160 : 200;
            tex[y][x][3] = 255;
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    quad(8.3f, 8.6f, 120.2f, 120.1f);
    glDisable(GL_TEXTURE_2D);

    /* 3: ring from a wider bitmap (row length 40, skips, alignment 1),
     * blended discs. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 40);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPolygonStipple(ring_wide);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    bad |= check(want_ring, "ring");
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    disc(175.0f, 205.0f, 40.0f, 1.0f, 0.9f, 0.2f);
    disc(210.0f, 180.0f, 38.0f, 0.2f, 1.0f, 0.9f);
    glDisable(GL_BLEND);
    /* Lines and points are not stippled. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(132.3f, 132.6f); glVertex2f(250.2f, 250.7f);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    glVertex2f(140.5f, 240.5f);
    glEnd();
    glPointSize(1.0f);

    /* 4: bricks (rows padded to 8 bytes) on a lit sphere and on glRects in
     * a shifted viewport. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 33);
    glPolygonStipple(bricks);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    bad |= check(want_bricks, "bricks");
    glViewport(128, 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 1.0f, 0.4f, 0.0f);
    {
        static const float pos[4] = {0.3f, 0.6f, 1.0f, 0.0f};
        static const float diff[4] = {0.9f, 0.5f, 0.3f, 1.0f};
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diff);
        glEnable(GL_DEPTH_TEST);
        sphere(0.8f, 18, 12);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_LIGHTING);
    }
    glViewport(131, 5, 40, 30);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 40, 0, 30, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(0.3f, 0.9f, 0.4f);
    glRecti(0, 0, 40, 30);
    glDisable(GL_POLYGON_STIPPLE);

    GLboolean on = GL_TRUE;
    glGetBooleanv(GL_POLYGON_STIPPLE, &on);
    if (on || glIsEnabled(GL_POLYGON_STIPPLE) || glGetError() != GL_NO_ERROR)
        bad = 1;
    if (bad)
        return 1;
    return example_end(&ex);
}
