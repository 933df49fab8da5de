/* fog_modes.c - fog three ways, and from fog coordinates, 320x240.
 *
 * Written for the softgl project.  Four 160x120 panels, each a receding
 * checkered floor (a 2-unit grid of quads, vertex colours) and a row of
 * lit spheres walking away from the viewer, under glFrustum:
 *
 *   top left:  GL_LINEAR fog, start 2, end 14, bluish-grey fog colour
 *   top right: GL_EXP, density 0.18
 *   bottom left:  GL_EXP2, density 0.12, and the spheres textured
 *                 (MODULATE with an 8x8 checker): fog follows texturing
 *   bottom right: GL_FOG_COORD_SRC = GL_FOG_COORD, the fog coordinate set
 *                 per vertex with glFogCoordf (a left-to-right ramp), LINEAR
 *
 * Fog is evaluated per fragment from |z_eye| (the approximation the spec
 * allows and llvmpipe uses) or the interpolated fog coordinate.
 *
 * Usage: fog_modes OUTPUT.pam */
#include "common.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(double r, int slices, int stacks)
{
    for (int j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= slices; i++) {
            double p = 2.0 * PI * i / slices;
            for (int m = 0; m < 2; m++) {
                double t = PI * (j + m) / stacks;
                double n[3] = {sin(t) * sin(p), cos(t), sin(t) * cos(p)};
                glTexCoord2f((float)(i * 4.0 / slices), (float)((j + m) * 2.0 / stacks));
                glNormal3f((float)n[0], (float)n[1], (float)n[2]);
                glVertex3f((float)(r * n[0]), (float)(r * n[1]), (float)(r * n[2]));
            }
        }
        glEnd();
    }
}

static void floor_grid(int fog_coords)
{
    glBegin(GL_QUADS);
    for (int z = 0; z < 12; z++) {
        for (int x = -4; x < 4; x++) {
            float c = ((x + z) & 1) ? 0.85f : 0.35f;
            glColor3f(c, c * 0.9f, c * 0.7f);
            int corners[4][2] = {{x, z}, {x + 1, z}, {x + 1, z + 1}, {x, z + 1}};
            for (int k = 0; k < 4; k++) {
                if (fog_coords)
                    glFogCoordf(1.0f + 1.5f * (float)(corners[k][0] + 4));
                glVertex3f(1.5f * (float)corners[k][0] + 0.13f, -1.0f,
                           -1.5f * (float)corners[k][1] - 0.7f);
            }
        }
    }
    glEnd();
}

static void spheres(int textured, int fog_coords)
{
    static const GLfloat red[4] = {0.9f, 0.25f, 0.2f, 1.0f};
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    if (textured)
        glEnable(GL_TEXTURE_2D);
    for (int i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(-1.8f + 0.9f * (float)i, -0.3f, -2.5f - 3.0f * (float)i);
        if (fog_coords)
            glFogCoordf(2.0f + 2.5f * (float)i);
        sphere(0.7, 24, 16);
        glPopMatrix();
    }
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
}

static void panel(int col, int row, GLenum mode, float a, float b, int textured, int fog_coords)
{
    static const GLfloat fog_color[4] = {0.55f, 0.6f, 0.7f, 1.0f};
    glViewport(160 * col, 120 * (1 - row), 160, 120);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)mode);
    glFogfv(GL_FOG_COLOR, fog_color);
    if (mode == GL_LINEAR) {
        glFogf(GL_FOG_START, a);
        glFogf(GL_FOG_END, b);
    } else {
        glFogf(GL_FOG_DENSITY, a);
    }
    glFogi(GL_FOG_COORD_SRC, fog_coords ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
    floor_grid(fog_coords);
    spheres(textured, fog_coords);
    glDisable(GL_FOG);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLfloat light_pos[4] = {0.4f, 1.0f, 0.8f, 0.0f};
    GLubyte tex[8 * 8 * 3];
    for (int i = 0; i < 64; i++) {
        GLubyte v = (GLubyte)((((i & 7) ^ (i >> 3)) & 1) ? 255 : 90);
        tex[3 * i] = v;
        tex[3 * i + 1] = v;
        tex[3 * i + 2] = 255;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glClearColor(0.55f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    panel(0, 0, GL_LINEAR, 2.0f, 14.0f, 0, 0);
    panel(1, 0, GL_EXP, 0.18f, 0.0f, 0, 0);
    panel(0, 1, GL_EXP2, 0.12f, 0.0f, 1, 0);
    panel(1, 1, GL_LINEAR, 1.0f, 13.0f, 0, 1);

    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "fog_modes: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
