/* overdraw_10x_ftb: overdraw_10x drawn FRONT TO BACK: the nearest layer comes
 * first, and the 9 layers behind it fail the depth test (GL_LESS) at every
 * pixel. Measures how cheaply fragments that fail the depth test are thrown
 * away.
 */
#define FRONT_TO_BACK 1
#include "overdraw_10x.c"
