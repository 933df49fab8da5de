/* gears_imm: the gears workload in immediate mode (see gears.h). */
#define GEARS_LISTS 0
#include "gears.h"
