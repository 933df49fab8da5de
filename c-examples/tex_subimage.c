/* tex_subimage.c - glTexSubImage updates between draws, 320x240.
 *
 * Written for the softgl project.  A 16x16 GL_RGB texture (blue/white
 * 2-texel checker), NEAREST, magnified 4.5x, drawn four times left to
 * right with updates in between:
 *
 *   1. the original;
 *   2. after glTexSubImage2D of a red 7x4 block at the odd offset (3, 5),
 *      GL_RGB rows of 21 bytes at GL_UNPACK_ALIGNMENT 1;
 *   3. after a 5x9 yellow-to-green ramp at (10, 1), a 1x16 black column at
 *      x = 15 and a single magenta texel at (0, 15);
 *   4. after a 6x6 GL_RGBA (alpha ignored) orange block at (9, 9) that
 *      overlaps the ramp, at the default alignment 4.
 *
 * Each draw must show the texture as it was when it was issued, not the
 * final one.  Bottom row, the same for the other dimensions: a 16-texel 1D
 * grey ramp before and after glTexSubImage1D of 3 cyan texels at offset 5,
 * and a slice (r = 0.4) through an 8x8x8 3D texture before and after
 * glTexSubImage3D of a 3x2x4 red box at (1, 2, 2).
 *
 * Usage: tex_subimage OUTPUT.pam */
#include "common.h"

static void quad(float x, float y, float w, float h, float r)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0.0f, 0.0f, r);
    glVertex2f(x, y);
    glTexCoord3f(1.0f, 0.0f, r);
    glVertex2f(x + w, y);
    glTexCoord3f(1.0f, 1.0f, r);
    glVertex2f(x + w, y + h);
    glTexCoord3f(0.0f, 1.0f, r);
    glVertex2f(x, y + h);
    glEnd();
}

static void nearest(GLenum target)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte img[16 * 16 * 3], red[7 * 4 * 3], ramp[5 * 9 * 3], col[16 * 3], org[6 * 6 * 4];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            GLubyte *p = img + 3 * (y * 16 + x);
            int on = ((x >> 1) ^ (y >> 1)) & 1;
            p[0] = on ? 230 : 40;
            p[1] = on ? 230 : 60;
            p[2] = on ? 240 : 170;
        }
    for (int i = 0; i < 7 * 4; i++) {
        red[3 * i] = 220;
        red[3 * i + 1] = (GLubyte)(20 + 5 * i);
        red[3 * i + 2] = 30;
    }
    for (int y = 0; y < 9; y++)
        for (int x = 0; x < 5; x++) {
            GLubyte *p = ramp + 3 * (y * 5 + x);
            p[0] = (GLubyte)(240 - 25 * y);
            p[1] = (GLubyte)(200 + 10 * x);
            p[2] = 30;
        }
    for (int i = 0; i < 6 * 6; i++) {
        org[4 * i] = 250;
        org[4 * i + 1] = (GLubyte)(120 + 3 * i);
        org[4 * i + 2] = 10;
        org[4 * i + 3] = 0;
    }
    static const GLubyte magenta[3] = {230, 30, 220};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    GLuint tex[3];
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    nearest(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_2D);

    const float y2d = 130.21f, s = 72.0f;
    quad(6.37f, y2d, s, s, 0.0f);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 5, 7, 4, GL_RGB, GL_UNSIGNED_BYTE, red);
    quad(84.37f, y2d, s, s, 0.0f);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 10, 1, 5, 9, GL_RGB, GL_UNSIGNED_BYTE, ramp);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 15, 0, 1, 16, GL_RGB, GL_UNSIGNED_BYTE, col);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 15, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, magenta);
    quad(162.37f, y2d, s, s, 0.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 9, 9, 6, 6, GL_RGBA, GL_UNSIGNED_BYTE, org);
    quad(240.37f, y2d, s, s, 0.0f);
    glDisable(GL_TEXTURE_2D);

    /* 1D. */
    static GLubyte grey[16 * 3], cyan[3 * 3];
    for (int i = 0; i < 16; i++)
        grey[3 * i] = grey[3 * i + 1] = grey[3 * i + 2] = (GLubyte)(30 + 14 * i);
    for (int i = 0; i < 3; i++) {
        cyan[3 * i] = 20;
        cyan[3 * i + 1] = (GLubyte)(180 + 30 * i);
        cyan[3 * i + 2] = 230;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, grey);
    nearest(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_1D);
    quad(6.37f, 70.21f, 152.0f, 40.0f, 0.0f);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, cyan);
    quad(6.37f, 14.21f, 152.0f, 40.0f, 0.0f);
    glDisable(GL_TEXTURE_1D);

    /* 3D. */
    static GLubyte vol[8 * 8 * 8 * 3], box[3 * 2 * 4 * 3];
    for (int z = 0; z < 8; z++)
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                GLubyte *p = vol + 3 * ((z * 8 + y) * 8 + x);
                p[0] = (GLubyte)(20 + 10 * z);
                p[1] = (GLubyte)(60 + 24 * y);
                p[2] = (GLubyte)(60 + 24 * x);
            }
    for (int i = 0; i < 3 * 2 * 4; i++) {
        box[3 * i] = 240;
        box[3 * i + 1] = (GLubyte)(10 * i);
        box[3 * i + 2] = 40;
    }
    glBindTexture(GL_TEXTURE_3D, tex[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, vol);
    nearest(GL_TEXTURE_3D);
    glEnable(GL_TEXTURE_3D);
    quad(170.37f, 18.21f, 66.0f, 88.0f, 0.4f);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 2, 2, 3, 2, 4, GL_RGB, GL_UNSIGNED_BYTE, box);
    quad(246.37f, 18.21f, 66.0f, 88.0f, 0.4f);
    glDisable(GL_TEXTURE_3D);

    glDeleteTextures(3, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_subimage: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
