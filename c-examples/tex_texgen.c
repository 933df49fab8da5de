/* tex_texgen.c - texture coordinate generation and the texture matrix, 320x240.
 *
 * Written for the softgl project.  Four 160x120 panels in perspective, lit
 * (one directional light, white material) with GL_MODULATE:
 *
 *   top left:     GL_SPHERE_MAP on S and T over a torus; the texture is a
 *                 32x32 "environment" (sky-blue top, brown bottom, a grid)
 *   top right:    GL_OBJECT_LINEAR on S and T (planes x + 0.3z and y, set
 *                 with glTexGenfv GL_OBJECT_PLANE) on two spheres turned
 *                 differently: the checker follows each object
 *   bottom left:  GL_EYE_LINEAR, the same numbers given as GL_EYE_PLANE
 *                 under a modelview rotated 30 degrees about z (so the
 *                 planes are transformed by its inverse); the checker stays
 *                 put in eye space, tilted, whatever the spheres' rotation
 *   bottom right: OBJECT_LINEAR on a torus, then glMatrixMode(GL_TEXTURE):
 *                 rotate 25 degrees, scale (1.3, 0.4), translate - applied
 *                 after generation, the checker becomes slanted bars
 *
 * The checker is a 16x16 GL_RGB texture, 4-texel squares, LINEAR, REPEAT.
 *
 * Usage: tex_texgen OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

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
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

/* Torus around z, major radius R, minor r. */
static void torus(double R, double r, int nu, int nv)
{
    for (int i = 0; i < nu; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= nv; j++) {
            double v = 2.0 * PI * j / nv;
            for (int k = 1; k >= 0; k--) {
                double u = 2.0 * PI * (i + k) / nu;
                double n[3] = {cos(v) * cos(u), cos(v) * sin(u), sin(v)};
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)((R + r * cos(v)) * cos(u)), (float)((R + r * cos(v)) * sin(u)),
                           (float)(r * sin(v)));
            }
        }
        glEnd();
    }
}

static void panel(int x, int y)
{
    glViewport(x, y, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.53, 0.53, -0.4, 0.4, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void gen(GLint mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
}

static void two_spheres(void)
{
    glPushMatrix();
    glTranslatef(-0.95f, 0.0f, -4.0f);
    glRotatef(40.0f, 0.3f, 1.0f, 0.1f);
    sphere(0.85, 40, 28);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.95f, 0.0f, -4.0f);
    glRotatef(-65.0f, 1.0f, 0.4f, 0.0f);
    sphere(0.85, 40, 28);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte env[32 * 32 * 3], chk[16 * 16 * 3];
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 32; x++) {
            GLubyte *p = env + 3 * (y * 32 + x);
            int sky = y >= 16, line = (x % 8) == 3 || (y % 8) == 3;
            p[0] = (GLubyte)(sky ? 90 + 4 * y : 150 - 3 * y);
            p[1] = (GLubyte)(sky ? 140 + 3 * y : 90 - 2 * y);
            p[2] = (GLubyte)(sky ? 255 : 40);
            if (line)
                p[0] = p[1] = p[2] = 250;
        }
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            GLubyte *p = chk + 3 * (y * 16 + x);
            int on = ((x >> 2) ^ (y >> 2)) & 1;
            p[0] = on ? 250 : 200;
            p[1] = on ? 220 : 40;
            p[2] = on ? 80 : 60;
        }
    GLuint tex[2];
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, i ? 16 : 32, i ? 16 : 32, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     i ? chk : env);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    }

    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat ldir[4] = {-0.4f, 0.6f, 1.0f, 0.0f}, white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, ldir);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);

    /* Sphere map on a torus. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    gen(GL_SPHERE_MAP);
    panel(0, 120);
    glTranslatef(0.0f, 0.0f, -4.2f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    torus(1.05, 0.45, 40, 24);

    /* Object linear. */
    static const GLfloat ps[4] = {1.6f, 0.0f, 0.5f, 0.03f}, pt[4] = {0.0f, 1.6f, 0.0f, 0.07f};
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    gen(GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, ps);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, pt);
    panel(160, 120);
    two_spheres();

    /* Eye linear: planes given under a rotated modelview. */
    gen(GL_EYE_LINEAR);
    panel(0, 0);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTexGenfv(GL_S, GL_EYE_PLANE, ps);
    glTexGenfv(GL_T, GL_EYE_PLANE, pt);
    glLoadIdentity();
    two_spheres();

    /* Object linear through the texture matrix. */
    gen(GL_OBJECT_LINEAR);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(0.13f, 0.29f, 0.0f);
    glScalef(1.3f, 0.4f, 1.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    panel(160, 0);
    glTranslatef(0.0f, 0.0f, -4.2f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    torus(1.05, 0.45, 40, 24);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    glDeleteTextures(2, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_texgen: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
