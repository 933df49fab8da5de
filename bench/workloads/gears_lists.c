/* gears_lists: the gears workload from display lists (see gears.h). */
#define GEARS_LISTS 1
#include "gears.h"
