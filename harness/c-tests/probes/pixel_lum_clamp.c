/* pixel_lum_clamp.c - order of "conversion to L" and the clamp in Mesa's
 * glReadPixels when a pixel transfer bias pushes a component out of [0,1]:
 * (0.2, 0.6, 0.2) with GL_RED_BIAS -0.5. GL 1.5 §4.3.2 sums first
 * (L = 0.5); clamping first gives 0.8. Also whether GL_FLOAT RGBA results
 * are clamped.
 * Build: gcc -O1 pixel_lum_clamp.c -o /tmp/pixel_lum_clamp -lOSMesa -lm */
#include "probe.h"

int main(void)
{
    probe_init();
    glClearColor(51 / 255.0f, 153 / 255.0f, 51 / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelTransferf(GL_RED_BIAS, -0.5f);
    float f[4];
    unsigned char b[4];
    glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_FLOAT, f);
    glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, b);
    printf("L of (0.2,0.6,0.2) with RED_BIAS -0.5: FLOAT %.9g, UNSIGNED_BYTE %u "
           "(sum then clamp: 0.5; clamp then sum: 0.8)\n", f[0], b[0]);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, f);
    printf("RGBA FLOAT: %g %g %g %g (%s)\n", f[0], f[1], f[2], f[3], probe_err());
    return 0;
}
