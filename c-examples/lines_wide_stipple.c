/* lines_wide_stipple.c - wide and stippled lines, 320x240.
 *
 * Written for the softgl project.  Top left: a fan of lines in every
 * direction at widths 1 .. 10 (fractional ones too: 1.5, 2.5, 3.49, 4.5),
 * with sub-pixel end points.  Top right: stippled GL_LINE_STRIP,
 * GL_LINE_LOOP and GL_LINES with factors 1 .. 4 and several patterns, at
 * widths 1 and 3; the pattern continues across strip and loop vertices,
 * restarts at every GL_LINES segment and at every glBegin.  Bottom:
 * smooth-shaded wide lines (colour across their length), GL_FLAT ones
 * (the provoking last vertex), wide lines in depth over a grey quad with
 * the depth test, textured wide lines (a 16x16 checker, GL_NEAREST and
 * GL_LINEAR, through a perspective projection) and fogged wide lines.
 *
 * Usage: lines_wide_stipple OUTPUT.pam */
#include "common.h"
#include <math.h>

static void fan(float cx, float cy)
{
    static const float widths[10] = {1.0f, 1.5f, 2.0f, 2.5f, 3.0f,
                                     3.49f, 4.5f, 6.0f, 8.0f, 10.0f};
    for (int i = 0; i < 20; i++) {
        float a = (float)i * 6.2831853f / 20.0f + 0.05f;
        glLineWidth(widths[i % 10]);
        glColor3f(0.4f + 0.03f * (float)i, 1.0f - 0.04f * (float)i, 0.3f);
        glBegin(GL_LINES);
        glVertex2f(cx + 14.0f * cosf(a) + 0.25f, cy + 14.0f * sinf(a) + 0.1f);
        glVertex2f(cx + 70.0f * cosf(a), cy + 50.0f * sinf(a) - 0.3f);
        glEnd();
    }
}

static void stipples(void)
{
    static const unsigned short pats[4] = {0x00FF, 0x0F0F, 0xAAAA, 0x1C47};
    for (int k = 0; k < 4; k++) {
        float y = 228.0f - 14.0f * (float)k;
        glLineStipple(k + 1, pats[k]);
        glLineWidth(k % 2 ? 3.0f : 1.0f);
        glColor3f(1.0f, 0.8f - 0.15f * (float)k, 0.2f);
        /* A strip: the pattern runs on through the inner vertices. */
        glBegin(GL_LINE_STRIP);
        glVertex2f(170.5f, y);
        glVertex2f(205.25f, y - 5.0f);
        glVertex2f(240.75f, y);
        glVertex2f(312.5f, y - 3.0f);
        glEnd();
    }
    /* GL_LINES: each segment restarts the pattern. */
    glLineStipple(2, 0x33FF);
    glLineWidth(2.0f);
    glColor3f(0.3f, 0.9f, 1.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 5; i++) {
        glVertex2f(172.0f + 28.0f * (float)i, 160.5f);
        glVertex2f(196.0f + 28.0f * (float)i, 172.5f);
    }
    glEnd();
    /* A loop, steep and shallow edges, factor 1. */
    glLineStipple(1, 0x3F3F);
    glLineWidth(1.0f);
    glColor3f(1.0f, 0.4f, 0.9f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(180.5f, 125.5f);
    glVertex2f(250.2f, 120.3f);
    glVertex2f(300.5f, 150.5f);
    glVertex2f(230.4f, 152.7f);
    glEnd();
    /* The same loop wide, factor 3, shifted. */
    glLineStipple(3, 0x5F5F);
    glLineWidth(4.0f);
    glColor3f(0.6f, 0.5f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(185.5f, 100.5f);
    glVertex2f(240.2f, 95.3f);
    glVertex2f(305.5f, 110.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 240, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    fan(80.0f, 175.0f);
    glEnable(GL_LINE_STIPPLE);
    stipples();
    glDisable(GL_LINE_STIPPLE);

    /* Smooth-shaded wide lines, then flat ones. */
    for (int i = 0; i < 6; i++) {
        float y = 20.0f + 12.0f * (float)i;
        glLineWidth(1.0f + 1.5f * (float)i);
        glShadeModel(i < 3 ? GL_SMOOTH : GL_FLAT);
        glBegin(GL_LINE_STRIP);
        glColor3f(1.0f, 0.0f, 0.0f);
        glVertex2f(6.5f, y);
        glColor3f(0.0f, 1.0f, 0.0f);
        glVertex2f(50.3f, y + 6.0f);
        glColor3f(0.0f, 0.0f, 1.0f);
        glVertex2f(96.0f, y - 2.0f);
        glEnd();
    }
    glShadeModel(GL_SMOOTH);

    /* Depth: wide lines through a tilted quad. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.5f, 0.5f, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(105.0f, 10.0f, -0.5f);
    glVertex3f(160.0f, 10.0f, 0.5f);
    glVertex3f(160.0f, 90.0f, 0.5f);
    glVertex3f(105.0f, 90.0f, -0.5f);
    glEnd();
    glLineWidth(5.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(100.0f, 30.0f, 0.9f);
    glVertex3f(165.0f, 40.0f, -0.9f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex3f(110.0f, 80.0f, -0.9f);
    glVertex3f(150.0f, 15.0f, 0.9f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Textured wide lines in perspective. */
    static unsigned char tex[16 * 16 * 4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *t = tex + (y * 16 + x) * 4;
            int on = ((x / 2) + (y / 2)) & 1;
            t[0] = on ? 250 : 30;
            t[1] = on ? 220 : 60;
            t[2] = (unsigned char)(x * 16);
            t[3] = 255;
        }
    GLuint name;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glViewport(170, 0, 150, 95);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.7, 0.7, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 6; i++) {
        if (i == 3) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        }
        glLineWidth(2.0f + 2.0f * (float)(i % 3));
        glBegin(GL_LINES);
        glColor3f(1.0f, 1.0f, 1.0f);
        glTexCoord2f(0.0f, 0.1f * (float)i);
        glVertex3f(-1.6f + 0.5f * (float)i, -0.8f, -1.5f);
        glColor3f(0.6f, 0.9f, 1.0f);
        glTexCoord2f(3.0f, 0.1f * (float)i + 0.5f);
        glVertex3f(-0.8f + 0.45f * (float)i, 1.2f, -7.0f);
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);

    /* Fogged wide lines receding. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 9.0f);
    GLfloat fogc[4] = {0.05f, 0.05f, 0.1f, 1.0f};
    glFogfv(GL_FOG_COLOR, fogc);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    for (int i = 0; i < 4; i++) {
        glColor3f(1.0f, 0.5f, 0.2f);
        glVertex3f(0.5f + 0.25f * (float)i, -0.6f, -1.2f);
        glVertex3f(0.9f + 0.3f * (float)i, 0.6f, -9.0f);
    }
    glEnd();
    glDisable(GL_FOG);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "lines_wide_stipple: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
