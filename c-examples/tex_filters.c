/* tex_filters.c - the six minification filters on a receding checker floor, 320x240.
 *
 * Written for the softgl project.  One 64x64 GL_RGB checkerboard (8-texel
 * squares, yellow and dark blue) with a full hand-built mip chain: each
 * level is the 2x2 box filter of the one above, uploaded with glTexImage2D
 * per level down to 1x1 (at 8x8 the squares are one texel wide, below that
 * the levels are flat blends of the two colours).  A floor quad 70 units
 * deep, repeating the texture every 1.67 units, seen from 1 unit above it with
 * glFrustum, in six viewports:
 *
 *   top:    GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST
 *   bottom: GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
 *           GL_LINEAR_MIPMAP_LINEAR
 *
 * The magnification filter follows the texel part of the name (NEAREST for
 * NEAREST and NEAREST_MIPMAP_*, LINEAR otherwise).  Without mipmaps the far
 * floor breaks into moire; with *_MIPMAP_NEAREST the level switches show as
 * bands; trilinear fades smoothly to the average colour.  The texture
 * coordinates are offset by fractions so that texel edges do not line up
 * with pixel centres.
 *
 * Usage: tex_filters OUTPUT.pam */
#include "common.h"

#define TS 64

/* Level 0: 8-texel checker; then each level is the 2x2 box filter (rounded)
 * of the previous one.  Uploads all seven levels. */
static void upload_checker_mips(void)
{
    static GLubyte lev[2][TS * TS * 3];
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS; x++) {
            GLubyte *p = lev[0] + 3 * (y * TS + x);
            int on = ((x >> 3) ^ (y >> 3)) & 1;
            p[0] = on ? 235 : 25;
            p[1] = on ? 205 : 40;
            p[2] = on ? 60 : 130;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    int size = TS, cur = 0;
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, lev[cur]);
        if (size == 1)
            break;
        int half = size / 2;
        const GLubyte *src = lev[cur];
        GLubyte *dst = lev[cur ^ 1];
        for (int y = 0; y < half; y++)
            for (int x = 0; x < half; x++)
                for (int c = 0; c < 3; c++) {
                    int s = src[3 * ((2 * y) * size + 2 * x) + c] + src[3 * ((2 * y) * size + 2 * x + 1) + c] +
                            src[3 * ((2 * y + 1) * size + 2 * x) + c] +
                            src[3 * ((2 * y + 1) * size + 2 * x + 1) + c];
                    dst[3 * (y * half + x) + c] = (GLubyte)((s + 2) / 4);
                }
        size = half;
        cur ^= 1;
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLenum minf[6] = {
        GL_NEAREST,
        GL_LINEAR,
        GL_NEAREST_MIPMAP_NEAREST,
        GL_LINEAR_MIPMAP_NEAREST,
        GL_NEAREST_MIPMAP_LINEAR,
        GL_LINEAR_MIPMAP_LINEAR,
    };
    static const GLenum magf[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST, GL_LINEAR, GL_NEAREST, GL_LINEAR};

    glClearColor(0.55f, 0.7f, 0.85f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    upload_checker_mips();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    const int vw = 104, vh = 116;
    for (int k = 0; k < 6; k++) {
        int col = k % 3, row = k / 3;
        glViewport(2 + 106 * col, 122 - 120 * row, vw, vh);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)minf[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)magf[k]);

        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        double asp = (double)vw / vh;
        glFrustum(-0.5 * asp, 0.5 * asp, -0.5, 0.5, 1.0, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(14.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(7.0f, 0.0f, 1.0f, 0.0f);
        glTranslatef(0.0f, -1.0f, 0.0f);

        /* Floor y = 0, x in [-20, 20], z in [-1, -71]; 1/0.6 world units per repeat. */
        const float x0 = -20.0f, x1 = 20.0f, z0 = -1.0f, z1 = -71.0f;
        glBegin(GL_QUADS);
        glTexCoord2f(x0 * 0.6f + 0.37f, -z0 * 0.6f + 0.13f);
        glVertex3f(x0, 0.0f, z0);
        glTexCoord2f(x1 * 0.6f + 0.37f, -z0 * 0.6f + 0.13f);
        glVertex3f(x1, 0.0f, z0);
        glTexCoord2f(x1 * 0.6f + 0.37f, -z1 * 0.6f + 0.13f);
        glVertex3f(x1, 0.0f, z1);
        glTexCoord2f(x0 * 0.6f + 0.37f, -z1 * 0.6f + 0.13f);
        glVertex3f(x0, 0.0f, z1);
        glEnd();
    }

    glDeleteTextures(1, &tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_filters: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
