/* lighting.c - the errors and queries of the lighting calls (GL 1.5 §2.14,
 * refpages glLight, glLightModel, glMaterial, glColorMaterial, glGetLight,
 * glGetMaterial), through the C ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa, so every expected
 * value here is checked on the reference too. Checks where softgl follows
 * the specification and Mesa does not are marked SPEC_ONLY and skipped on
 * Mesa (argv[1] == "mesa"). */
#include "check.h"
#include <GL/osmesa.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;

#define NEAR(a, b) (fabs((double)(a) - (double)(b)) < 1e-5)

static void check4f(const GLfloat *v, float a, float b, float c, float d, const char *what)
{
    CHECK(NEAR(v[0], a) && NEAR(v[1], b) && NEAR(v[2], c) && NEAR(v[3], d), what);
    if (!(NEAR(v[0], a) && NEAR(v[1], b) && NEAR(v[2], c) && NEAR(v[3], d)))
        printf("  got %g %g %g %g\n", v[0], v[1], v[2], v[3]);
}

static void errors(void)
{
    GLfloat f[4] = {1, 2, 3, 4};
    GLint iv[4] = {0, 0, 0, 0};

    /* glLight */
    glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glLightfv(GL_LIGHT8)");
    glLightfv(GL_LIGHT0, GL_SHININESS, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glLightfv(bad pname)");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "spot exponent -1");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "spot exponent 128.5");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
    EXPECT_ERR(GL_NO_ERROR, "spot exponent 128");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "spot cutoff 90.5");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -0.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "spot cutoff -0.5");
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 179);
    EXPECT_ERR(GL_INVALID_VALUE, "spot cutoff 179");
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 180);
    EXPECT_ERR(GL_NO_ERROR, "spot cutoff 180");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    EXPECT_ERR(GL_NO_ERROR, "spot cutoff 90");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.1f);
    EXPECT_ERR(GL_INVALID_VALUE, "negative constant attenuation");
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "negative linear attenuation");
    glLighti(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -1);
    EXPECT_ERR(GL_INVALID_VALUE, "negative quadratic attenuation");
    if (!on_mesa) { /* SPEC_ONLY: Mesa accepts vector pnames in glLightf */
        glLightf(GL_LIGHT0, GL_POSITION, 1.0f);
        EXPECT_ERR(GL_INVALID_ENUM, "glLightf(GL_POSITION)");
        glMaterialf(GL_FRONT, GL_DIFFUSE, 1.0f);
        EXPECT_ERR(GL_INVALID_ENUM, "glMaterialf(GL_DIFFUSE)");
    }
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetLightfv(GL_LIGHT8)");
    glGetLightiv(GL_LIGHT0, GL_SHININESS, iv);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetLightiv(bad pname)");

    /* glLightModel */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT);
    EXPECT_ERR(GL_INVALID_ENUM, "COLOR_CONTROL GL_FRONT");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    EXPECT_ERR(GL_NO_ERROR, "COLOR_CONTROL SEPARATE_SPECULAR");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModelf(GL_LIGHT0, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM, "glLightModelf(bad pname)");

    /* glMaterial */
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "shininess 128.5");
    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "shininess -1");
    glMateriali(GL_BACK, GL_SHININESS, 128);
    EXPECT_ERR(GL_NO_ERROR, "shininess 128");
    glMaterialfv(GL_LEFT, GL_DIFFUSE, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glMaterialfv(GL_LEFT)");
    glMaterialfv(GL_FRONT, GL_POSITION, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glMaterialfv(GL_POSITION)");
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetMaterialfv(GL_FRONT_AND_BACK)");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, f);
    EXPECT_ERR(GL_INVALID_ENUM, "glGetMaterialfv(AMBIENT_AND_DIFFUSE)");

    /* glColorMaterial */
    glColorMaterial(GL_FRONT, GL_SHININESS);
    EXPECT_ERR(GL_INVALID_ENUM, "glColorMaterial(GL_SHININESS)");
    glColorMaterial(GL_LEFT, GL_DIFFUSE);
    EXPECT_ERR(GL_INVALID_ENUM, "glColorMaterial(GL_LEFT)");

    /* Enables */
    glEnable(GL_LIGHT0 + 8);
    EXPECT_ERR(GL_INVALID_ENUM, "glEnable(GL_LIGHT8)");

    /* Between glBegin and glEnd only glMaterial is allowed. */
    glBegin(GL_TRIANGLES);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glLightfv inside begin/end");
    glBegin(GL_TRIANGLES);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glLightModelf inside begin/end");
    glBegin(GL_TRIANGLES);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glColorMaterial inside begin/end");
    glBegin(GL_TRIANGLES);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetLightfv inside begin/end");
    glBegin(GL_TRIANGLES);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glGetMaterialfv inside begin/end");
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    glMaterialf(GL_FRONT, GL_SHININESS, 3.0f);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR, "glMaterial inside begin/end");
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    check4f(f, 1, 2, 3, 4, "the material set inside begin/end stays");
}

static void queries(void)
{
    GLfloat f[4], p[4] = {0, 0, 0, 1};
    GLint iv[4];
    GLboolean bv[4];

    glGetIntegerv(GL_MAX_LIGHTS, iv);
    CHECK(iv[0] >= 8, "GL_MAX_LIGHTS >= 8");
    CHECK(glIsEnabled(GL_LIGHTING) == GL_FALSE, "lighting off initially");
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT3);
    CHECK(glIsEnabled(GL_LIGHTING) && glIsEnabled(GL_LIGHT3) && !glIsEnabled(GL_LIGHT2),
          "glIsEnabled of lighting and lights");
    glGetBooleanv(GL_LIGHT3, bv);
    CHECK(bv[0] == GL_TRUE, "glGetBooleanv(GL_LIGHT3)");
    glDisable(GL_LIGHT3);
    glDisable(GL_LIGHTING);

    /* Initial values (GL 1.5 tables 6.9-6.11). */
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    check4f(f, 1, 1, 1, 1, "light 0 diffuse is white");
    glGetLightfv(GL_LIGHT1, GL_SPECULAR, f);
    check4f(f, 0, 0, 0, 1, "light 1 specular is black");
    glGetLightfv(GL_LIGHT1, GL_POSITION, f);
    check4f(f, 0, 0, 1, 0, "initial position (0,0,1,0)");
    glGetLightfv(GL_LIGHT2, GL_SPOT_CUTOFF, f);
    CHECK(f[0] == 180.0f, "initial spot cutoff 180");
    glGetLightfv(GL_LIGHT2, GL_CONSTANT_ATTENUATION, f);
    CHECK(f[0] == 1.0f, "initial constant attenuation 1");
    glGetMaterialfv(GL_BACK, GL_AMBIENT, f);
    check4f(f, 0.2f, 0.2f, 0.2f, 1, "initial back ambient");
    glGetMaterialfv(GL_FRONT, GL_COLOR_INDEXES, f);
    CHECK(f[0] == 0 && f[1] == 1 && f[2] == 1, "initial colour indexes 0,1,1");
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
    check4f(f, 0.2f, 0.2f, 0.2f, 1, "initial model ambient");
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
    CHECK(iv[0] == GL_FRONT_AND_BACK, "GL_COLOR_MATERIAL_FACE initial");
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
    CHECK(iv[0] == GL_AMBIENT_AND_DIFFUSE, "GL_COLOR_MATERIAL_PARAMETER initial");
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    CHECK(iv[0] == GL_SINGLE_COLOR, "COLOR_CONTROL initial");

    /* GL_POSITION goes through the modelview of the call; the spot
     * direction through its upper 3x3. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glLightfv(GL_LIGHT1, GL_POSITION, p);
    glRotatef(90, 0, 0, 1);
    f[0] = 1; f[1] = 0; f[2] = 0;
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, f);
    glLoadIdentity();
    glGetLightfv(GL_LIGHT1, GL_POSITION, f);
    check4f(f, 1, 2, 3, 1, "position in eye coordinates");
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, f);
    f[3] = 0;
    check4f(f, 0, 1, 0, 0, "spot direction rotated, not translated");

    /* Integer colours map INT_MAX to 1.0 and back. */
    iv[0] = INT_MAX; iv[1] = 0; iv[2] = INT_MAX / 2; iv[3] = INT_MIN;
    glLightiv(GL_LIGHT2, GL_AMBIENT, iv);
    glGetLightfv(GL_LIGHT2, GL_AMBIENT, f);
    CHECK(NEAR(f[0], 1.0) && fabs(f[1]) < 1e-6 && NEAR(f[2], 0.5) && NEAR(f[3], -1.0),
          "glLightiv colours are normalized");
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    CHECK(iv[0] == INT_MAX, "glGetLightiv(1.0) is INT_MAX");
    iv[0] = 3; iv[1] = 4; iv[2] = 5; iv[3] = 1;
    glLightiv(GL_LIGHT2, GL_POSITION, iv);
    glGetLightfv(GL_LIGHT2, GL_POSITION, f);
    check4f(f, 3, 4, 5, 1, "glLightiv positions convert directly");
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 2.75f);
    glGetLightiv(GL_LIGHT2, GL_SPOT_EXPONENT, iv);
    if (!on_mesa) /* SPEC_ONLY: the refpage rounds; Mesa truncates to 2 */
        CHECK(iv[0] == 3, "glGetLightiv rounds the spot exponent");
    glMaterialf(GL_FRONT, GL_SHININESS, 10.6f);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
    CHECK(iv[0] == 11, "glGetMaterialiv rounds the shininess");
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, p);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, f);
    check4f(f, 0, 0, 0, 1, "AMBIENT_AND_DIFFUSE sets the diffuse");
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, f);
    check4f(f, 0, 0, 0, 1, "AMBIENT_AND_DIFFUSE sets the ambient");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 5);
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, bv);
    CHECK(bv[0] == GL_TRUE, "two-side set by a nonzero integer");

    /* Colour material: the tracked material follows the current colour. */
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glEnable(GL_COLOR_MATERIAL);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
    check4f(f, 0.25f, 0.5f, 0.75f, 1.0f, "enabling colour material copies the colour");
    glColor4f(0.5f, 0.25f, 0.0f, 0.5f);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
    check4f(f, 0.5f, 0.25f, 0.0f, 0.5f, "glColor updates the tracked emission");
    glGetMaterialfv(GL_BACK, GL_EMISSION, f);
    check4f(f, 0, 0, 0, 1, "the back face is not tracked");
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, f);
    check4f(f, 0.5f, 0.25f, 0.0f, 0.5f, "glColorMaterial while enabled copies the colour");
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1, 1, 1, 1);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, f);
    check4f(f, 0.5f, 0.25f, 0.0f, 0.5f, "no tracking once disabled");
    EXPECT_ERR(GL_NO_ERROR, "no error in the queries");
}

int main(int argc, char **argv)
{
    unsigned char *buf = calloc(64 * 64, 4);
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    on_mesa = argc > 1 && strcmp(argv[1], "mesa") == 0;
    if (!c || !buf || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("FAIL creating a context\n");
        return 2;
    }
    errors();
    queries();
    OSMesaDestroyContext(c);
    free(buf);
    return check_summary();
}
