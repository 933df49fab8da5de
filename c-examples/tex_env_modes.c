/* tex_env_modes.c - the five classic texture environments x six base formats, 320x240.
 *
 * Written for the softgl project.  Columns: GL_MODULATE, GL_DECAL,
 * GL_REPLACE, GL_BLEND (GL_TEXTURE_ENV_COLOR a light green, alpha 0.6) and
 * GL_ADD.  Rows, top to bottom: internal formats GL_RGBA, GL_RGB,
 * GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA, all uploaded
 * from the same 8x8 GL_RGBA image (red ramp along s, green ramp along t,
 * blue ramp down along s, alpha 2x2-texel checker of 1.0 and 0.27), so L
 * and I take the red ramp and A the alpha checker.  NEAREST, magnified to
 * 7 x 4 pixels per texel, vertices off the pixel grid.
 *
 * Each cell is a lit quad (one directional light, GL_COLOR_MATERIAL on
 * ambient and diffuse, a different colour and alpha per corner, tilted
 * normals), so the fragment colour the environment combines with is smooth
 * and not constant.  Cells are blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
 * over grey/black stripes, so the resulting alpha is visible too.  DECAL
 * with the L/A/I/LA formats is undefined in GL 1.5; included to pin down
 * what the reference does.
 *
 * Usage: tex_env_modes OUTPUT.pam */
#include "common.h"

int main(int argc, char **argv)
{
    Example ex = example_begin(argc, argv, 320, 240);
    static const GLenum modes[5] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD};
    static const GLenum fmts[6] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY, GL_LUMINANCE_ALPHA};

    static GLubyte img[8 * 8 * 4];
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            GLubyte *p = img + 4 * (y * 8 + x);
            p[0] = (GLubyte)(30 + 31 * x);
            p[1] = (GLubyte)(30 + 31 * y);
            p[2] = (GLubyte)(240 - 28 * x);
            p[3] = (((x >> 1) ^ (y >> 1)) & 1) ? 255 : 70;
        }
    GLuint tex[6];
    glGenTextures(6, tex);
    for (int f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint)fmts[f], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 320.0, 0.0, 240.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Background: grey stripes 3 px wide every 10 px, off the pixel grid. */
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_QUADS);
    for (int i = 0; i < 32; i++) {
        float x = 10.0f * (float)i + 0.37f;
        glVertex2f(x, 0.0f);
        glVertex2f(x + 3.0f, 0.0f);
        glVertex2f(x + 3.0f, 240.0f);
        glVertex2f(x, 240.0f);
    }
    glEnd();

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const GLfloat ldir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat amb[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, ldir);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    static const GLfloat envc[4] = {0.3f, 0.95f, 0.4f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);

    static const GLfloat corner_col[4][4] = {
        {0.95f, 0.3f, 0.25f, 1.0f},
        {0.3f, 0.9f, 0.3f, 0.75f},
        {0.3f, 0.4f, 0.95f, 0.45f},
        {0.95f, 0.9f, 0.3f, 0.9f},
    };
    static const GLfloat corner_nrm[4][3] = {
        {-0.5f, -0.4f, 1.0f}, {0.6f, -0.3f, 1.0f}, {0.4f, 0.5f, 1.0f}, {-0.3f, 0.6f, 1.0f}};
    static const GLfloat cs[4] = {0.0f, 1.0f, 1.0f, 0.0f}, ct[4] = {0.0f, 0.0f, 1.0f, 1.0f};
    glEnable(GL_NORMALIZE);
    for (int f = 0; f < 6; f++) {
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        for (int m = 0; m < 5; m++) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
            float x0 = 64.0f * (float)m + 3.37f, y0 = 240.0f - 40.0f * (float)(f + 1) + 3.21f;
            glBegin(GL_QUADS);
            for (int c = 0; c < 4; c++) {
                glColor4fv(corner_col[c]);
                glNormal3fv(corner_nrm[c]);
                glTexCoord2f(cs[c], ct[c]);
                glVertex2f(x0 + 56.0f * cs[c], y0 + 32.0f * ct[c]);
            }
            glEnd();
        }
    }

    glDeleteTextures(6, tex);
    GLenum err = glGetError();
    int rc = example_end(&ex);
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "tex_env_modes: GL error 0x%04x\n", (unsigned)err);
        return 1;
    }
    return rc;
}
