/* tex_wrap.c - the five wrap modes with NEAREST and LINEAR, 320x240.
 *
 * Written for the softgl project.  An 8x8 GL_RGB texture (red ramp along s,
 * green ramp along t, a blue diagonal, so mirroring is visible) on quads
 * whose texture coordinates run from -1 to 2 in s and t: the middle ninth
 * is the texture itself, the rest shows the wrap mode.  Columns: GL_REPEAT,
 * GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT (both
 * s and t).  Rows: GL_NEAREST (min and mag), GL_LINEAR, and LINEAR with s
 * and t in different modes (s as the column, t two columns to the right).
 * Every texture has GL_TEXTURE_BORDER_COLOR magenta: CLAMP_TO_BORDER shows
 * it outside the texture, GL_CLAMP blends it into the edge texels with
 * LINEAR (and shows no border with NEAREST), CLAMP_TO_EDGE never does.
 * The texture is magnified about 2.4 x 3 pixels per texel, starting off
 * the pixel grid.
 *
 * Usage: tex_wrap OUTPUT.pam */
#include "common.h"

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLenum wraps[5] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                                    GL_MIRRORED_REPEAT};
    static GLubyte img[8 * 8 * 3];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            GLubyte *p = img + 3 * (y * 8 + x);
            p[0] = (GLubyte)(30 + 32 * x);
            p[1] = (GLubyte)(30 + 32 * y);
            p[2] = (x == y || x == 0) ? 250 : 50;
        }
    static const GLfloat border[4] = {0.9f, 0.1f, 0.8f, 1.0f};

    GLuint tex[15];
    glGenTextures(15, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 5; col++) {
            glBindTexture(GL_TEXTURE_2D, tex[row * 5 + col]);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
            GLint filt = row == 0 ? GL_NEAREST : GL_LINEAR;
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filt);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filt);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[col]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[row == 2 ? (col + 2) % 5 : col]);
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 5; col++) {
            glBindTexture(GL_TEXTURE_2D, tex[row * 5 + col]);
            float x0 = 64.0f * (float)col + 2.37f, y0 = 240.0f - 80.0f * (float)(row + 1) + 4.21f;
            const float w = 60.0f, h = 72.0f;
            glBegin(GL_QUADS);
            glTexCoord2f(-1.0f, -1.0f);
            glVertex2f(x0, y0);
            glTexCoord2f(2.0f, -1.0f);
            glVertex2f(x0 + w, y0);
            glTexCoord2f(2.0f, 2.0f);
            glVertex2f(x0 + w, y0 + h);
            glTexCoord2f(-1.0f, 2.0f);
            glVertex2f(x0, y0 + h);
            glEnd();
        }

    glDeleteTextures(15, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_wrap: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
