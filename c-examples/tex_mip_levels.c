/* tex_mip_levels.c - mip level selection made visible, 320x240.
 *
 * Written for the softgl project.  A 256x256 texture whose nine mip levels
 * are each one solid colour (0 red, 1 green, 2 blue, 3 yellow, 4 magenta,
 * 5 cyan, 6 white, 7 orange, 8 grey), on a receding floor, so the level
 * the sampler picks shows as coloured bands.  Six viewports:
 *
 *   top:    GL_NEAREST_MIPMAP_NEAREST (hard bands, stepped per 2x2 quad),
 *           GL_LINEAR_MIPMAP_LINEAR (blends between neighbouring levels),
 *           GL_TEXTURE_BASE_LEVEL 2 / GL_TEXTURE_MAX_LEVEL 5 (the near floor
 *           is blue, the far floor stops at cyan), NEAREST_MIPMAP_NEAREST
 *   bottom: GL_TEXTURE_MIN_LOD 1.5 / GL_TEXTURE_MAX_LOD 4.25, trilinear
 *           (no pure red or green, never beyond a magenta/cyan mix),
 *           glTexParameterf GL_TEXTURE_LOD_BIAS +1.5 on the object (bands
 *           move towards the viewer), and the object bias -0.5 plus
 *           glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2.5),
 *           a net +2, both NEAREST_MIPMAP_NEAREST.
 *
 * Each panel has its own texture object with the same levels; the texenv
 * bias is unit state and is reset to 0 afterwards.  The levels are solid,
 * so only the level of detail decides the colour, never the texel position.
 *
 * Usage: tex_mip_levels OUTPUT.pam */
#include "common.h"

#define TS 256
#define NLEV 9

static const GLubyte level_rgb[NLEV][3] = {
    {220, 40, 40},  {40, 200, 60},  {50, 70, 230},   {235, 220, 50}, {210, 60, 200},
    {60, 210, 220}, {245, 245, 245}, {240, 140, 30}, {110, 110, 110},
};

/* Uploads the nine solid-colour levels to the bound GL_TEXTURE_2D. */
static void upload_levels(void)
{
    static GLubyte buf[TS * TS * 3];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int level = 0, size = TS; level < NLEV; level++, size /= 2) {
        for (int i = 0; i < size * size; i++) {
            buf[3 * i + 0] = level_rgb[level][0];
            buf[3 * i + 1] = level_rgb[level][1];
            buf[3 * i + 2] = level_rgb[level][2];
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
    }
}

static void floor_quad(void)
{
    const float x0 = -12.0f, x1 = 12.0f, z0 = -1.0f, z1 = -60.0f, k = 0.17f;
    glBegin(GL_QUADS);
    glTexCoord2f(x0 * k + 0.37f, -z0 * k + 0.21f);
    glVertex3f(x0, 0.0f, z0);
    glTexCoord2f(x1 * k + 0.37f, -z0 * k + 0.21f);
    glVertex3f(x1, 0.0f, z0);
    glTexCoord2f(x1 * k + 0.37f, -z1 * k + 0.21f);
    glVertex3f(x1, 0.0f, z1);
    glTexCoord2f(x0 * k + 0.37f, -z1 * k + 0.21f);
    glVertex3f(x0, 0.0f, z1);
    glEnd();
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);

    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    GLuint tex[6];
    glGenTextures(6, tex);
    for (int k = 0; k < 6; k++) {
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        upload_levels();
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                        (k == 1 || k == 3) ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
    }
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 4.25f);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.5f);
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -0.5f);

    const int vw = 104, vh = 116;
    for (int k = 0; k < 6; k++) {
        int col = k % 3, row = k / 3;
        glViewport(2 + 106 * col, 122 - 120 * row, vw, vh);
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, k == 5 ? 2.5f : 0.0f);

        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        double asp = (double)vw / vh;
        glFrustum(-0.5 * asp, 0.5 * asp, -0.5, 0.5, 1.0, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(16.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(-11.0f, 0.0f, 1.0f, 0.0f);
        glTranslatef(0.0f, -1.0f, 0.0f);
        floor_quad();
    }
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);

    glDeleteTextures(6, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_mip_levels: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
