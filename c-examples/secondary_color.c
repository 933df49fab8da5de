/* secondary_color.c - GL_COLOR_SUM and glSecondaryColor, 320x240.
 *
 * Written for the softgl project.  Eight 80 x 120 panels (4 x 2):
 *
 *   top:    a textured quad (dark checker, GL_MODULATE) with per-vertex
 *           secondary colours, COLOR_SUM off (secondary ignored);
 *           the same with COLOR_SUM on (added after texturing, §3.9);
 *           untextured quad, primary + secondary saturating, every
 *           glSecondaryColor3 type (b, ub, s, us, i, ui, f, d and v forms);
 *           secondary colours from glSecondaryColorPointer (ubyte, then a
 *           float array) with glDrawArrays over the texture;
 *   bottom: a lit textured sphere, GL_SINGLE_COLOR, COLOR_SUM on and a
 *           bright current secondary colour (lighting replaces it: no
 *           change); the same with GL_SEPARATE_SPECULAR_COLOR and COLOR_SUM
 *           off (the specular is still added after texturing);
 *           linear fog over a COLOR_SUM quad (fog follows the sum);
 *           flat shading with COLOR_SUM (the provoking vertex's secondary).
 *
 * Usage: secondary_color OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

static void panel(int k)
{
    glViewport(80 * (k % 4), 120 * (1 - k / 4), 80, 120);
}

static void tex_quad(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.9f);
    glSecondaryColor3f(0.6f, 0.0f, 0.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(-0.8f, -0.8f);
    glSecondaryColor3f(0.0f, 0.5f, 0.0f);
    glTexCoord2f(3.0f, 0.0f);
    glVertex2f(0.8f, -0.8f);
    glSecondaryColor3f(0.0f, 0.0f, 0.7f);
    glTexCoord2f(3.0f, 4.0f);
    glVertex2f(0.8f, 0.8f);
    glSecondaryColor3f(0.4f, 0.4f, 0.0f);
    glTexCoord2f(0.0f, 4.0f);
    glVertex2f(-0.8f, 0.8f);
    glEnd();
}

static void sphere(double r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int k = 0; k < 2; k++) {
                double t = PI * (j + k) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glTexCoord2f((float)(4.0 * i / slices), (float)(3.0 * (j + k) / stacks));
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.5, 1.5, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    static GLubyte checker[8][8][3];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            GLubyte c = ((x ^ y) & 1) ? 200 : 40;
            checker[y][x][0] = c;
            checker[y][x][1] = (GLubyte)(c * 3 / 4);
            checker[y][x][2] = (GLubyte)(c / 2 + 20);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* 1, 2: the textured quad without and with the colour sum. */
    glEnable(GL_TEXTURE_2D);
    panel(0);
    tex_quad();
    panel(1);
    glEnable(GL_COLOR_SUM);
    tex_quad();

    /* 3: untextured, every glSecondaryColor3 form. */
    glDisable(GL_TEXTURE_2D);
    panel(2);
    glBegin(GL_TRIANGLES);
    glColor3f(0.5f, 0.2f, 0.2f);
    glSecondaryColor3b(127, 0, 40);
    glVertex2f(-0.8f, -1.2f);
    glSecondaryColor3ub(0, 200, 30);
    glVertex2f(0.8f, -1.2f);
    glSecondaryColor3s(0, 10000, 32767);
    glVertex2f(0.0f, -0.1f);
    glSecondaryColor3us(65535, 65535, 0);
    glVertex2f(-0.8f, 0.1f);
    glSecondaryColor3i(0, 2147483647, 1000000000);
    glVertex2f(0.8f, 0.1f);
    glSecondaryColor3ui(4000000000u, 0u, 2000000000u);
    glVertex2f(0.0f, 1.2f);
    static const GLfloat sf[3] = {0.3f, 0.3f, 0.9f};
    static const GLdouble sd[3] = {0.9, 0.1, 0.1};
    static const GLubyte sub[3] = {10, 250, 250};
    glSecondaryColor3fv(sf);
    glVertex2f(-0.9f, 1.3f);
    glSecondaryColor3dv(sd);
    glVertex2f(-0.9f, 0.3f);
    glSecondaryColor3d(0.0, 0.6, 0.0);
    glVertex2f(-0.2f, 0.8f);
    glSecondaryColor3ubv(sub);
    glVertex2f(0.9f, -1.3f);
    static const GLshort ss[3] = {-32768, 16000, 30000};
    glSecondaryColor3sv(ss);
    glVertex2f(0.9f, -0.3f);
    static const GLuint sui[3] = {0u, 0u, 4294967295u};
    glSecondaryColor3uiv(sui);
    glVertex2f(0.2f, -0.8f);
    glEnd();

    /* 4: secondary colours from arrays over the texture. */
    glEnable(GL_TEXTURE_2D);
    panel(3);
    static const GLfloat pos[8] = {-0.8f, -1.3f, 0.8f, -1.3f, -0.8f, -0.1f, 0.8f, -0.1f};
    static const GLfloat tc[8] = {0, 0, 3, 0, 0, 2, 3, 2};
    static const GLubyte sec_ub[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};
    static const GLfloat sec_f[12] = {0.1f, 0.1f, 0.5f, 0.5f, 0.1f, 0.1f, 0.1f, 0.5f, 0.1f, 0.4f, 0.4f, 0.4f};
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glTexCoordPointer(2, GL_FLOAT, 0, tc);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, sec_ub);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glTranslatef(0.0f, 1.4f, 0.0f);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sec_f);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glLoadIdentity();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);

    /* 5, 6: lit textured spheres. */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    static const GLfloat diff[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);
    glSecondaryColor3f(0.0f, 0.8f, 0.0f);
    panel(4);
    sphere(0.7, 24, 16);
    panel(5);
    glDisable(GL_COLOR_SUM);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    sphere(0.7, 24, 16);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);

    /* 7: fog after the colour sum. */
    glEnable(GL_COLOR_SUM);
    panel(6);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    static const GLfloat fogc[4] = {0.6f, 0.6f, 0.7f, 1.0f};
    glFogfv(GL_FOG_COLOR, fogc);
    glPushMatrix();
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    tex_quad();
    glPopMatrix();
    glDisable(GL_FOG);

    /* 8: flat shading takes the provoking vertex's secondary colour. */
    panel(7);
    glShadeModel(GL_FLAT);
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.2f, 0.2f, 0.2f);
    for (int i = 0; i < 8; i++) {
        glSecondaryColor3f(0.1f * (float)i, 0.7f - 0.08f * (float)i, (i % 2) ? 0.6f : 0.0f);
        glVertex2f((i % 2) ? 0.8f : -0.8f, -1.3f + 0.37f * (float)i);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);

    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, cur);
    if (fabsf(cur[0] - 0.7f) > 1e-6f || cur[3] != 1.0f || !glIsEnabled(GL_COLOR_SUM)) {
        fprintf(stderr, "secondary_color: current secondary %g %g %g %g\n", cur[0], cur[1], cur[2], cur[3]);
        return 1;
    }
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "secondary_color: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
