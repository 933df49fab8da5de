/* lines_points.c - the errors and queries of glLineWidth, glLineStipple,
 * glPointSize, glPointParameter{f,i}{,v}, GL_LINE_SMOOTH, GL_LINE_STIPPLE
 * and GL_POINT_SMOOTH (GL 1.5 §3.3, §3.4, tables 6.11, 6.12, 6.27; refpages
 * glLineWidth, glLineStipple, glPointParameter), through the C ABI.
 *
 * Written for softgl. Built twice by harness/tests/c_errors.rs: against
 * softgl, and (where installed) against Mesa's libOSMesa. Checks where
 * softgl follows the reference pages and Mesa does not are SPEC_ONLY,
 * skipped on Mesa (argv[1] == "mesa"). */
#include "check.h"
#include <GL/osmesa.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int on_mesa;

static GLfloat getf(GLenum pname)
{
    GLfloat f[4] = {-7, -7, -7, -7};
    glGetFloatv(pname, f);
    return f[0];
}

static GLint geti(GLenum pname)
{
    GLint i[4] = {-7, -7, -7, -7};
    glGetIntegerv(pname, i);
    return i[0];
}

static void errors(void)
{
    GLfloat f3[3] = {1, 2, 3};
    GLint i3[3] = {1, 2, 3};

    /* glLineWidth: width <= 0 is GL_INVALID_VALUE and changes nothing. */
    glLineWidth(2.5f);
    glLineWidth(0.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glLineWidth(0)");
    glLineWidth(-1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glLineWidth(-1)");
    CHECK(getf(GL_LINE_WIDTH) == 2.5f, "a refused width changes nothing");
    glLineWidth(300.0f);
    EXPECT_ERR(GL_NO_ERROR, "glLineWidth above the range is no error");
    CHECK(getf(GL_LINE_WIDTH) == 300.0f, "GL_LINE_WIDTH keeps the value asked for");
    glLineWidth(0.25f);
    EXPECT_ERR(GL_NO_ERROR, "glLineWidth(0.25)");
    glLineWidth(1.0f);

    /* glLineStipple has no errors outside glBegin/glEnd; factor clamps. */
    glLineStipple(0, 0x1234);
    EXPECT_ERR(GL_NO_ERROR, "glLineStipple(0, ...)");
    CHECK(geti(GL_LINE_STIPPLE_REPEAT) == 1, "factor 0 clamps to 1");
    CHECK(geti(GL_LINE_STIPPLE_PATTERN) == 0x1234, "GL_LINE_STIPPLE_PATTERN");
    glLineStipple(1000, 0xABCD);
    CHECK(geti(GL_LINE_STIPPLE_REPEAT) == 256, "factor 1000 clamps to 256");
    glLineStipple(-5, 0xFFFF);
    CHECK(geti(GL_LINE_STIPPLE_REPEAT) == 1, "factor -5 clamps to 1");
    glLineStipple(7, 0x00FF);
    CHECK(geti(GL_LINE_STIPPLE_REPEAT) == 7 && geti(GL_LINE_STIPPLE_PATTERN) == 0x00FF,
          "glLineStipple(7, 0x00FF)");

    /* glPointParameter */
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "GL_POINT_SIZE_MIN -1");
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f);
    EXPECT_ERR(GL_INVALID_VALUE, "GL_POINT_SIZE_MAX -0.5");
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    EXPECT_ERR(GL_INVALID_VALUE, "GL_POINT_FADE_THRESHOLD_SIZE -2");
    CHECK(getf(GL_POINT_SIZE_MIN) == 0.0f && getf(GL_POINT_FADE_THRESHOLD_SIZE) == 1.0f,
          "refused parameters change nothing");
    glPointParameterf(0x1234, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM, "glPointParameterf(bad pname)");
    glPointParameterfv(GL_POINT_SIZE, f3);
    EXPECT_ERR(GL_INVALID_ENUM, "glPointParameterfv(GL_POINT_SIZE)");
    glPointParameteriv(0x1234, i3);
    EXPECT_ERR(GL_INVALID_ENUM, "glPointParameteriv(bad pname)");
    if (!on_mesa) {
        /* SPEC_ONLY: the single-valued forms take no vector parameter
         * (refpage); Mesa stores (param, 0, 0). */
        glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0f);
        EXPECT_ERR(GL_INVALID_ENUM, "glPointParameterf(GL_POINT_DISTANCE_ATTENUATION)");
        glPointParameteri(GL_POINT_DISTANCE_ATTENUATION, 2);
        EXPECT_ERR(GL_INVALID_ENUM, "glPointParameteri(GL_POINT_DISTANCE_ATTENUATION)");
    }
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 2.0f);
    EXPECT_ERR(GL_NO_ERROR, "min > max is no error");
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);

    /* glPointSize */
    glPointSize(0.0f);
    EXPECT_ERR(GL_INVALID_VALUE, "glPointSize(0)");

    /* Inside glBegin/glEnd: GL_INVALID_OPERATION, nothing changes. */
    glBegin(GL_LINES);
    glLineWidth(4.0f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glLineWidth inside glBegin");
    glBegin(GL_LINES);
    glLineStipple(3, 0x0F0F);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glLineStipple inside glBegin");
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPointParameterf inside glBegin");
    glBegin(GL_POINTS);
    glPointParameteri(GL_POINT_SIZE_MAX, 2);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPointParameteri inside glBegin");
    glBegin(GL_POINTS);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, f3);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPointParameterfv inside glBegin");
    glBegin(GL_POINTS);
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, i3);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION, "glPointParameteriv inside glBegin");
    CHECK(getf(GL_LINE_WIDTH) == 1.0f && geti(GL_LINE_STIPPLE_REPEAT) == 7 &&
              getf(GL_POINT_SIZE_MIN) == 0.0f && getf(GL_POINT_SIZE_MAX) == 255.0f,
          "nothing changed inside glBegin/glEnd");
    GLfloat a[3] = {-1, -1, -1};
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, a);
    CHECK(a[0] == 1 && a[1] == 0 && a[2] == 0, "the attenuation is still (1, 0, 0)");
}

static void queries(void)
{
    GLfloat r[2] = {-1, -1};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, r);
    CHECK(r[0] == 1 && r[1] == 255, "GL_ALIASED_LINE_WIDTH_RANGE 1..255");
    r[0] = r[1] = -1;
    glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, r);
    CHECK(r[0] == 1 && r[1] == 255, "GL_LINE_WIDTH_RANGE (smooth) 1..255");
    r[0] = r[1] = -1;
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, r);
    CHECK(r[0] == 1 && r[1] == 255, "GL_ALIASED_POINT_SIZE_RANGE 1..255");
    r[0] = r[1] = -1;
    glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, r);
    CHECK(r[0] == 1 && r[1] == 255, "GL_POINT_SIZE_RANGE (smooth) 1..255");
    CHECK(fabsf(getf(GL_LINE_WIDTH_GRANULARITY) - 0.1f) < 1e-6f, "GL_LINE_WIDTH_GRANULARITY");
    CHECK(fabsf(getf(GL_POINT_SIZE_GRANULARITY) - 0.1f) < 1e-6f, "GL_POINT_SIZE_GRANULARITY");
    EXPECT_ERR(GL_NO_ERROR, "range queries");

    /* Defaults of the point parameters (Mesa's GL_POINT_SIZE_MAX is the
     * largest size). */
    CHECK(getf(GL_POINT_SIZE_MAX) == 255.0f, "GL_POINT_SIZE_MAX default 255");
    CHECK(getf(GL_POINT_FADE_THRESHOLD_SIZE) == 1.0f, "GL_POINT_FADE_THRESHOLD_SIZE default 1");

    GLfloat f3[3] = {0.5f, 0.25f, 0.125f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, f3);
    GLfloat a[3] = {-1, -1, -1};
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, a);
    CHECK(a[0] == 0.5f && a[1] == 0.25f && a[2] == 0.125f, "glPointParameterfv(attenuation)");
    GLint i3[3] = {2, 3, 4};
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, i3);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, a);
    CHECK(a[0] == 2 && a[1] == 3 && a[2] == 4, "glPointParameteriv(attenuation)");
    glPointParameteri(GL_POINT_SIZE_MIN, 3);
    glPointParameterf(GL_POINT_SIZE_MAX, 40.5f);
    GLint one = 6;
    glPointParameteriv(GL_POINT_FADE_THRESHOLD_SIZE, &one);
    CHECK(getf(GL_POINT_SIZE_MIN) == 3.0f && getf(GL_POINT_SIZE_MAX) == 40.5f &&
              getf(GL_POINT_FADE_THRESHOLD_SIZE) == 6.0f,
          "point size min/max/fade threshold");
    GLfloat fade = 2.5f;
    glPointParameterfv(GL_POINT_FADE_THRESHOLD_SIZE, &fade);
    CHECK(getf(GL_POINT_FADE_THRESHOLD_SIZE) == 2.5f, "glPointParameterfv(fade threshold)");
    EXPECT_ERR(GL_NO_ERROR, "point parameter queries");

    /* The capabilities. */
    static const GLenum caps[3] = {GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_POINT_SMOOTH};
    for (int i = 0; i < 3; i++) {
        CHECK(glIsEnabled(caps[i]) == GL_FALSE, "disabled by default");
        glEnable(caps[i]);
        EXPECT_ERR(GL_NO_ERROR, "glEnable");
        CHECK(glIsEnabled(caps[i]) == GL_TRUE, "glIsEnabled after glEnable");
        GLboolean b = GL_FALSE;
        glGetBooleanv(caps[i], &b);
        CHECK(b == GL_TRUE, "glGetBooleanv of the capability");
        glDisable(caps[i]);
        CHECK(glIsEnabled(caps[i]) == GL_FALSE, "glIsEnabled after glDisable");
    }
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &one);
    GLdouble d = 0;
    glGetDoublev(GL_LINE_STIPPLE_REPEAT, &d);
    CHECK(d == 7.0, "glGetDoublev(GL_LINE_STIPPLE_REPEAT)");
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
