/* tex_generate_mipmap.c - GL_GENERATE_MIPMAP on upload and on sub-image update, 320x240.
 *
 * Written for the softgl project.  glTexParameteri(GL_GENERATE_MIPMAP,
 * GL_TRUE) is set before a detailed 64x64 GL_RGB image is uploaded to level
 * 0 only (red one-texel checker, green ramp along s, blue 8-texel checker),
 * so GL builds levels 1..6 itself; GL_LINEAR_MIPMAP_LINEAR then needs them.
 *
 * Left half: drawn with the generated chain - a receding floor (the far part
 * fades to the averages: the fine red checker becomes mid red) and, below
 * it, five axis-aligned squares of 64, 32, 16, 8 and 4 pixels that select
 * levels 0, 1, 2, 3 and 4.  Then glTexSubImage2D replaces the left half of
 * level 0 (s < 0.5) with red/white one-texel stripes along t, which must
 * regenerate the levels below.  Right half: the same drawing again, now the
 * left half of the floor and of each square is the stripes or, in the
 * smaller levels, their pink average.  The left half must keep the old
 * texture: the update comes after those draws.
 *
 * Usage: tex_generate_mipmap OUTPUT.pam */
#include "common.h"

#define TS 64

static void draw_half(int x0)
{
    /* Receding floor, 156 x 140 at the top. */
    glViewport(x0 + 2, 98, 156, 140);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.56, 0.56, -0.5, 0.5, 1.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, -1.0f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.03f, 0.07f);
    glVertex3f(-2.0f, 0.0f, -1.2f);
    glTexCoord2f(2.03f, 0.07f);
    glVertex3f(2.0f, 0.0f, -1.2f);
    glTexCoord2f(2.03f, 12.07f);
    glVertex3f(2.0f, 0.0f, -25.0f);
    glTexCoord2f(0.03f, 12.07f);
    glVertex3f(-2.0f, 0.0f, -25.0f);
    glEnd();

    /* Squares of 64 .. 4 pixels in window coordinates, one texture each. */
    glViewport(x0, 0, 160, 96);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 160.0, 0.0, 96.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    float x = 4.37f;
    for (int size = 64; size >= 4; size /= 2) {
        float y = 14.29f;
        glBegin(GL_QUADS);
        glTexCoord2f(0.0f, 0.0f);
        glVertex2f(x, y);
        glTexCoord2f(1.0f, 0.0f);
        glVertex2f(x + (float)size, y);
        glTexCoord2f(1.0f, 1.0f);
        glVertex2f(x + (float)size, y + (float)size);
        glTexCoord2f(0.0f, 1.0f);
        glVertex2f(x, y + (float)size);
        glEnd();
        x += (float)size + 6.0f;
    }
}

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static GLubyte img[TS * TS * 3];
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS; x++) {
            GLubyte *p = img + 3 * (y * TS + x);
            p[0] = ((x ^ y) & 1) ? 235 : 15;
            p[1] = (GLubyte)(x * 4);
            p[2] = (((x >> 3) ^ (y >> 3)) & 1) ? 220 : 30;
        }

    glClearColor(0.12f, 0.12f, 0.14f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TS, TS, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    GLint gen = 0;
    glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &gen);
    if (gen != GL_TRUE) {
        fprintf(stderr, "tex_generate_mipmap: GL_GENERATE_MIPMAP reads back %d\n", gen);
        return 1;
    }

    draw_half(0);

    /* Left half of level 0: red/white stripes, one texel each, along t. */
    static GLubyte stripes[TS * (TS / 2) * 3];
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS / 2; x++) {
            GLubyte *p = stripes + 3 * (y * (TS / 2) + x);
            p[0] = 255;
            p[1] = p[2] = (y & 1) ? 250 : 10;
        }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, TS / 2, TS, GL_RGB, GL_UNSIGNED_BYTE, stripes);

    draw_half(160);

    glDeleteTextures(1, &tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_generate_mipmap: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
