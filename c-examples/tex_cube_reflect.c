/* tex_cube_reflect.c - a cube map with GL_REFLECTION_MAP and GL_NORMAL_MAP texgen, 320x240.
 *
 * Written for the softgl project.  A GL_TEXTURE_CUBE_MAP with six 16x16
 * GL_RGB faces, each its own colour (+X red, -X cyan, +Y green, -Y
 * magenta, +Z blue, -Z yellow) with a brightness ramp along s, a darker
 * ramp along t and dark grid lines every 4 texels, so the orientation of
 * each face can be read.  GL_LINEAR, GL_CLAMP_TO_EDGE.
 *
 * Left: a sphere (48 x 32 quad strips) in perspective with GL_REFLECTION_MAP
 * texgen on S, T and R; the texture matrix turns the reflected vectors
 * (rotation about y then x), so several faces meet on the sphere.  Right: a
 * sphere with GL_NORMAL_MAP texgen under another texture-matrix rotation.
 * Bottom strip: six quads with explicit glTexCoord3f directions pointing
 * at +X, -X, +Y, -Y, +Z, -Z, each showing the middle of one face.
 *
 * Usage: tex_cube_reflect OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846
#define F 16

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

static void texgen(GLint mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
}

static void perspective_view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLubyte base[6][3] = {
        {230, 50, 40}, {40, 210, 220}, {50, 210, 60}, {210, 50, 200}, {50, 80, 235}, {235, 215, 40}};
    static GLubyte img[F * F * 3];

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < 6; f++) {
        for (int y = 0; y < F; y++)
            for (int x = 0; x < F; x++) {
                double k = (0.45 + 0.55 * x / (F - 1)) * (1.0 - 0.4 * y / (F - 1));
                if ((x & 3) == 0 || (y & 3) == 0)
                    k *= 0.45;
                for (int c = 0; c < 3; c++)
                    img[3 * (y * F + x) + c] = (GLubyte)(k * base[f][c]);
            }
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_RGB, F, F, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     img);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);

    /* Left: reflection map. */
    texgen(GL_REFLECTION_MAP);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    perspective_view(0, 72, 160, 168);
    sphere(1.0, 48, 32);

    /* Right: normal map. */
    texgen(GL_NORMAL_MAP);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
    perspective_view(160, 72, 160, 168);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f); /* a turned sphere: same image, other vertices */
    sphere(1.0, 48, 32);

    /* Bottom: explicit directions, one face each. */
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glViewport(0, 0, 320, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static const float axis[6][3][3] = {
        /* major axis, u direction, v direction */
        {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},
    };
    static const float cu[4] = {-1, 1, 1, -1}, cv[4] = {1, 1, -1, -1};
    for (int f = 0; f < 6; f++) {
        float x0 = 53.0f * (float)f + 5.37f, y0 = 8.21f;
        glBegin(GL_QUADS);
        for (int c = 0; c < 4; c++) {
            float d[3];
            for (int i = 0; i < 3; i++)
                d[i] = axis[f][0][i] + 0.93f * (cu[c] * axis[f][1][i] + cv[c] * axis[f][2][i]);
            glTexCoord3fv(d);
            glVertex2f(x0 + 24.0f * (cu[c] + 1.0f), y0 + 24.0f * (1.0f - cv[c]));
        }
        glEnd();
    }

    glDeleteTextures(1, &tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_cube_reflect: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
